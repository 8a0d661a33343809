/* current.c: the current colour, secondary colour and normal (2.7).
 * Every variant converts with table 2.9 and lands in one setter. These are
 * allowed between glBegin and glEnd. A NULL vector pointer is ignored. */
#include "api/api.h"

#include "api/lists.h"

#include "vertex/batch.h"

static void set_color(float r, float g, float b, float a)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_attr(ctx, IL_ATTR_COLOR, (const float[4]){ r, g, b, a });
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    float *c = ctx->s.current.color;
    c[0] = r; c[1] = g; c[2] = b; c[3] = a;
    if (ctx->s.lighting.color_material) {
        if (ctx->in_begin) /* earlier vertices keep the material they had */
            batch_light_pending(ctx);
        material_track_color(ctx);
    }
}

static void set_secondary(float r, float g, float b)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_attr(ctx, IL_ATTR_SECONDARY, (const float[3]){ r, g, b });
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    float *c = ctx->s.current.secondary_color;
    c[0] = r; c[1] = g; c[2] = b; c[3] = 1.0f;
}

static void set_normal(float x, float y, float z)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_attr(ctx, IL_ATTR_NORMAL, (const float[3]){ x, y, z });
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    float *n = ctx->s.current.normal;
    n[0] = x; n[1] = y; n[2] = z;
}

#define CONV_F(c) ((float)(c))

#define COLOR_FUNCS(S, T, CONV)                                           \
    void il_glColor3##S(T r, T g, T b)                                    \
    { set_color(CONV(r), CONV(g), CONV(b), 1.0f); }                       \
    void il_glColor3##S##v(const T *v)                                    \
    { if (v) set_color(CONV(v[0]), CONV(v[1]), CONV(v[2]), 1.0f); }       \
    void il_glColor4##S(T r, T g, T b, T a)                               \
    { set_color(CONV(r), CONV(g), CONV(b), CONV(a)); }                    \
    void il_glColor4##S##v(const T *v)                                    \
    { if (v) set_color(CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3])); } \
    void il_glSecondaryColor3##S(T r, T g, T b)                           \
    { set_secondary(CONV(r), CONV(g), CONV(b)); }                         \
    void il_glSecondaryColor3##S##v(const T *v)                           \
    { if (v) set_secondary(CONV(v[0]), CONV(v[1]), CONV(v[2])); }

COLOR_FUNCS(b, GLbyte, il_byte_to_float)
COLOR_FUNCS(ub, GLubyte, il_ubyte_to_float)
COLOR_FUNCS(s, GLshort, il_short_to_float)
COLOR_FUNCS(us, GLushort, il_ushort_to_float)
COLOR_FUNCS(i, GLint, il_int_to_float)
COLOR_FUNCS(ui, GLuint, il_uint_to_float)
COLOR_FUNCS(f, GLfloat, CONV_F)
COLOR_FUNCS(d, GLdouble, CONV_F)

#define NORMAL_FUNCS(S, T, CONV)               \
    void il_glNormal3##S(T x, T y, T z)        \
    { set_normal(CONV(x), CONV(y), CONV(z)); } \
    void il_glNormal3##S##v(const T *v)        \
    { if (v) set_normal(CONV(v[0]), CONV(v[1]), CONV(v[2])); }

NORMAL_FUNCS(b, GLbyte, il_byte_to_float)
NORMAL_FUNCS(s, GLshort, il_short_to_float)
NORMAL_FUNCS(i, GLint, il_int_to_float)
NORMAL_FUNCS(f, GLfloat, CONV_F)
NORMAL_FUNCS(d, GLdouble, CONV_F)

/* A current attribute set directly (display-list replay), without the
 * colour-material tracking glColor does. */
void current_attr_set(struct il_context *ctx, enum il_attr a, const float *v)
{
    struct il_current_group *c = &ctx->s.current;
    switch (a) {
    case IL_ATTR_COLOR: for (int k = 0; k < 4; k++) c->color[k] = v[k]; break;
    case IL_ATTR_SECONDARY: for (int k = 0; k < 3; k++) c->secondary_color[k] = v[k]; break;
    case IL_ATTR_NORMAL: for (int k = 0; k < 3; k++) c->normal[k] = v[k]; break;
    case IL_ATTR_EDGE: c->edge_flag = v[0] != 0.0f; break;
    case IL_ATTR_FOG: c->fog_coord = v[0]; break;
    default: for (int k = 0; k < 4; k++) c->texcoord[a - IL_ATTR_TEXCOORD][k] = v[k]; break;
    }
}

/* ---- the fog coordinate (2.7, GL 1.4) ---- */

static void set_fog_coord(float f)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_attr(ctx, IL_ATTR_FOG, &f);
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    ctx->s.current.fog_coord = f;
}

void il_glFogCoordf(GLfloat c) { set_fog_coord(c); }
void il_glFogCoordd(GLdouble c) { set_fog_coord((float)c); }
void il_glFogCoordfv(const GLfloat *c) { if (c) set_fog_coord(c[0]); }
void il_glFogCoorddv(const GLdouble *c) { if (c) set_fog_coord((float)c[0]); }
void il_glFogCoordfEXT(GLfloat c) { set_fog_coord(c); }
void il_glFogCoorddEXT(GLdouble c) { set_fog_coord((float)c); }
void il_glFogCoordfvEXT(const GLfloat *c) { if (c) set_fog_coord(c[0]); }
void il_glFogCoorddvEXT(const GLdouble *c) { if (c) set_fog_coord((float)c[0]); }

/* ---- colour indices (2.7, 4.2.2, 4.2.3) ----
 * ilumina is RGBA only: the current index, the index writemask and the
 * index clear value are state that is set, saved and queried, and that
 * changes no pixel. */

void il_glIndexf(GLfloat c)
{
    IL_GET_CONTEXT();
    ctx->s.current.index = c; /* allowed between glBegin and glEnd */
}

void il_glIndexd(GLdouble c) { call_glIndexf((GLfloat)c); }
void il_glIndexi(GLint c) { call_glIndexf((GLfloat)c); }
void il_glIndexs(GLshort c) { call_glIndexf((GLfloat)c); }
void il_glIndexub(GLubyte c) { call_glIndexf((GLfloat)c); }
void il_glIndexfv(const GLfloat *c) { if (c) call_glIndexf(c[0]); }
void il_glIndexdv(const GLdouble *c) { if (c) call_glIndexf((GLfloat)c[0]); }
void il_glIndexiv(const GLint *c) { if (c) call_glIndexf((GLfloat)c[0]); }
void il_glIndexsv(const GLshort *c) { if (c) call_glIndexf((GLfloat)c[0]); }
void il_glIndexubv(const GLubyte *c) { if (c) call_glIndexf((GLfloat)c[0]); }

void il_glIndexMask(GLuint mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.color.index_mask = mask;
}

void il_glClearIndex(GLfloat c)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.color.clear_index = c;
}
