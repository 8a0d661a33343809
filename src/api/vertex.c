/* vertex.c: glVertex, glEdgeFlag and glTexCoord (2.7).
 * glVertex outside glBegin/glEnd has no effect (2.6.3). */
#include "api/api.h"

#include "api/lists.h"

#include "vertex/batch.h"

static void vertex(float x, float y, float z, float w)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_vertex(ctx, x, y, z, w);
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    if (ctx->in_begin)
        batch_add(ctx, x, y, z, w);
}

#define VERTEX_FUNCS(S, T)                                                                       \
    void il_glVertex2##S(T x, T y) { vertex((float)x, (float)y, 0.0f, 1.0f); }                   \
    void il_glVertex3##S(T x, T y, T z) { vertex((float)x, (float)y, (float)z, 1.0f); }          \
    void il_glVertex4##S(T x, T y, T z, T w)                                                     \
    { vertex((float)x, (float)y, (float)z, (float)w); }                                          \
    void il_glVertex2##S##v(const T *v) { if (v) vertex((float)v[0], (float)v[1], 0.0f, 1.0f); } \
    void il_glVertex3##S##v(const T *v)                                                          \
    { if (v) vertex((float)v[0], (float)v[1], (float)v[2], 1.0f); }                              \
    void il_glVertex4##S##v(const T *v)                                                          \
    { if (v) vertex((float)v[0], (float)v[1], (float)v[2], (float)v[3]); }

VERTEX_FUNCS(s, GLshort)
VERTEX_FUNCS(i, GLint)
VERTEX_FUNCS(f, GLfloat)
VERTEX_FUNCS(d, GLdouble)

static void unit_texcoord(struct il_context *ctx, unsigned unit, float s, float t, float r, float q)
{
    if (il_recording(ctx)) {
        list_attr(ctx, (enum il_attr)(IL_ATTR_TEXCOORD + unit), (const float[4]){ s, t, r, q });
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    float *c = ctx->s.current.texcoord[unit];
    c[0] = s; c[1] = t; c[2] = r; c[3] = q;
}

static void texcoord(float s, float t, float r, float q)
{
    IL_GET_CONTEXT();
    unit_texcoord(ctx, 0, s, t, r, q);
}

/* 2.7: glMultiTexCoord names its unit; an unknown one is INVALID_ENUM */
static void multi_texcoord(GLenum target, float s, float t, float r, float q)
{
    IL_GET_CONTEXT();
    if (target < GL_TEXTURE0 || target >= GL_TEXTURE0 + IL_MAX_TEXTURE_UNITS) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    unit_texcoord(ctx, target - GL_TEXTURE0, s, t, r, q);
}

#define TEXCOORD_FUNCS(S, T)                                                                  \
    void il_glTexCoord1##S(T s) { texcoord((float)s, 0.0f, 0.0f, 1.0f); }                     \
    void il_glTexCoord2##S(T s, T t) { texcoord((float)s, (float)t, 0.0f, 1.0f); }            \
    void il_glTexCoord3##S(T s, T t, T r) { texcoord((float)s, (float)t, (float)r, 1.0f); }   \
    void il_glTexCoord4##S(T s, T t, T r, T q)                                                \
    { texcoord((float)s, (float)t, (float)r, (float)q); }                                     \
    void il_glTexCoord1##S##v(const T *v) { if (v) texcoord((float)v[0], 0.0f, 0.0f, 1.0f); } \
    void il_glTexCoord2##S##v(const T *v)                                                     \
    { if (v) texcoord((float)v[0], (float)v[1], 0.0f, 1.0f); }                                \
    void il_glTexCoord3##S##v(const T *v)                                                     \
    { if (v) texcoord((float)v[0], (float)v[1], (float)v[2], 1.0f); }                         \
    void il_glTexCoord4##S##v(const T *v)                                                     \
    { if (v) texcoord((float)v[0], (float)v[1], (float)v[2], (float)v[3]); }

TEXCOORD_FUNCS(s, GLshort)
TEXCOORD_FUNCS(i, GLint)
TEXCOORD_FUNCS(f, GLfloat)
TEXCOORD_FUNCS(d, GLdouble)

#define MULTITEXCOORD_FUNCS(S, T)                                                                               \
    void il_glMultiTexCoord1##S(GLenum u, T s) { multi_texcoord(u, (float)s, 0.0f, 0.0f, 1.0f); }               \
    void il_glMultiTexCoord2##S(GLenum u, T s, T t)                                                             \
    { multi_texcoord(u, (float)s, (float)t, 0.0f, 1.0f); }                                                      \
    void il_glMultiTexCoord3##S(GLenum u, T s, T t, T r)                                                        \
    { multi_texcoord(u, (float)s, (float)t, (float)r, 1.0f); }                                                  \
    void il_glMultiTexCoord4##S(GLenum u, T s, T t, T r, T q)                                                   \
    { multi_texcoord(u, (float)s, (float)t, (float)r, (float)q); }                                              \
    void il_glMultiTexCoord1##S##v(GLenum u, const T *v)                                                        \
    { if (v) multi_texcoord(u, (float)v[0], 0.0f, 0.0f, 1.0f); }                                                \
    void il_glMultiTexCoord2##S##v(GLenum u, const T *v)                                                        \
    { if (v) multi_texcoord(u, (float)v[0], (float)v[1], 0.0f, 1.0f); }                                         \
    void il_glMultiTexCoord3##S##v(GLenum u, const T *v)                                                        \
    { if (v) multi_texcoord(u, (float)v[0], (float)v[1], (float)v[2], 1.0f); }                                  \
    void il_glMultiTexCoord4##S##v(GLenum u, const T *v)                                                        \
    { if (v) multi_texcoord(u, (float)v[0], (float)v[1], (float)v[2], (float)v[3]); }                           \
    void il_glMultiTexCoord1##S##ARB(GLenum u, T s) { call_glMultiTexCoord1##S(u, s); }                         \
    void il_glMultiTexCoord2##S##ARB(GLenum u, T s, T t) { call_glMultiTexCoord2##S(u, s, t); }                 \
    void il_glMultiTexCoord3##S##ARB(GLenum u, T s, T t, T r) { call_glMultiTexCoord3##S(u, s, t, r); }         \
    void il_glMultiTexCoord4##S##ARB(GLenum u, T s, T t, T r, T q) { call_glMultiTexCoord4##S(u, s, t, r, q); } \
    void il_glMultiTexCoord1##S##vARB(GLenum u, const T *v) { call_glMultiTexCoord1##S##v(u, v); }              \
    void il_glMultiTexCoord2##S##vARB(GLenum u, const T *v) { call_glMultiTexCoord2##S##v(u, v); }              \
    void il_glMultiTexCoord3##S##vARB(GLenum u, const T *v) { call_glMultiTexCoord3##S##v(u, v); }              \
    void il_glMultiTexCoord4##S##vARB(GLenum u, const T *v) { call_glMultiTexCoord4##S##v(u, v); }

MULTITEXCOORD_FUNCS(s, GLshort)
MULTITEXCOORD_FUNCS(i, GLint)
MULTITEXCOORD_FUNCS(f, GLfloat)
MULTITEXCOORD_FUNCS(d, GLdouble)

void il_glEdgeFlag(GLboolean flag)
{
    IL_GET_CONTEXT();
    if (il_recording(ctx)) {
        list_attr(ctx, IL_ATTR_EDGE, (const float[1]){ flag ? 1.0f : 0.0f });
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    ctx->s.current.edge_flag = flag ? GL_TRUE : GL_FALSE;
}

void il_glEdgeFlagv(const GLboolean *flag)
{
    if (flag)
        call_glEdgeFlag(*flag);
}
