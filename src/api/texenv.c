/* texenv.c: texture units (2.7, 3.8.16): glActiveTexture and
 * glClientActiveTexture; the texture environment (3.8.13, glTexEnv) with
 * GL 1.3's COMBINE and 1.4's crossbar; texture coordinate generation
 * (2.11.4, glTexGen). All of it is per unit: the active unit's. */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"
#include "core/math.h"
#include "vertex/transform.h"

GLboolean *texture_enable_flag(struct il_state *s, GLenum cap)
{
    struct il_texunit *u = &s->texture.unit[s->texture.active];
    switch (cap) {
    case GL_TEXTURE_1D: return &u->enabled[IL_TEX_1D];
    case GL_TEXTURE_2D: return &u->enabled[IL_TEX_2D];
    case GL_TEXTURE_3D: return &u->enabled[IL_TEX_3D];
    case GL_TEXTURE_CUBE_MAP: return &u->enabled[IL_TEX_CUBE];
    case GL_TEXTURE_GEN_S: return &u->gen_enabled[0];
    case GL_TEXTURE_GEN_T: return &u->gen_enabled[1];
    case GL_TEXTURE_GEN_R: return &u->gen_enabled[2];
    case GL_TEXTURE_GEN_Q: return &u->gen_enabled[3];
    default: return NULL;
    }
}

/* ---- units ---- */

void il_glActiveTexture(GLenum unit)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + IL_MAX_TEXTURE_UNITS) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.texture.active = unit - GL_TEXTURE0;
}

void il_glClientActiveTexture(GLenum unit)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (unit < GL_TEXTURE0 || unit >= GL_TEXTURE0 + IL_MAX_TEXTURE_UNITS) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->client.active_texture = unit - GL_TEXTURE0;
}

void il_glActiveTextureARB(GLenum unit) { call_glActiveTexture(unit); }
void il_glClientActiveTextureARB(GLenum unit) { call_glClientActiveTexture(unit); }

/* ---- the environment (3.8.13) ---- */

static int is_source(GLenum s)
{
    return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS ||
           (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + IL_MAX_TEXTURE_UNITS);
}

static int is_combine(GLenum c, int rgb)
{
    switch (c) {
    case GL_REPLACE: case GL_MODULATE: case GL_ADD: case GL_ADD_SIGNED: case GL_INTERPOLATE: case GL_SUBTRACT:
        return 1;
    case GL_DOT3_RGB: case GL_DOT3_RGBA:
        return rgb;
    default:
        return 0;
    }
}

/* How many values a glTexEnv pname carries (commands.txt) */
int texenv_pname_count(GLenum pname) { return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1; }

static void tex_env(GLenum target, GLenum pname, const double *v, int vector)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_texunit *u = &ctx->s.texture.unit[ctx->s.texture.active];
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) { /* GL 1.4 */
        u->lod_bias = (float)v[0];
        return;
    }
    if (target != GL_TEXTURE_ENV) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLenum e = (GLenum)(v[0] >= 0 && v[0] < 4294967296.0 ? (GLuint)v[0] : 0);
    switch (pname) {
    case GL_TEXTURE_ENV_MODE:
        if (e != GL_MODULATE && e != GL_DECAL && e != GL_BLEND && e != GL_REPLACE && e != GL_ADD &&
            e != GL_COMBINE)
            break;
        u->env_mode = e;
        return;
    case GL_TEXTURE_ENV_COLOR:
        if (!vector)
            break;
        for (int k = 0; k < 4; k++) /* clamped when specified (3.8.13) */
            u->env_color[k] = (float)(v[k] < 0.0 ? 0.0 : v[k] > 1.0 ? 1.0 : v[k]);
        return;
    case GL_COMBINE_RGB: case GL_COMBINE_ALPHA:
        if (!is_combine(e, pname == GL_COMBINE_RGB))
            break;
        if (pname == GL_COMBINE_RGB) u->combine_rgb = e; else u->combine_alpha = e;
        return;
    case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB:
        if (!is_source(e)) break;
        u->source_rgb[pname - GL_SRC0_RGB] = e;
        return;
    case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
        if (!is_source(e)) break;
        u->source_alpha[pname - GL_SRC0_ALPHA] = e;
        return;
    case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
        if (e != GL_SRC_COLOR && e != GL_ONE_MINUS_SRC_COLOR && e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA)
            break;
        u->operand_rgb[pname - GL_OPERAND0_RGB] = e;
        return;
    case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
        if (e != GL_SRC_ALPHA && e != GL_ONE_MINUS_SRC_ALPHA)
            break;
        u->operand_alpha[pname - GL_OPERAND0_ALPHA] = e;
        return;
    case GL_RGB_SCALE: case GL_ALPHA_SCALE:
        if (v[0] != 1.0 && v[0] != 2.0 && v[0] != 4.0) { /* 3.8.13 */
            il_error(ctx, GL_INVALID_VALUE);
            return;
        }
        if (pname == GL_RGB_SCALE) u->rgb_scale = (float)v[0]; else u->alpha_scale = (float)v[0];
        return;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glTexEnvf(GLenum target, GLenum pname, GLfloat param)
{ tex_env(target, pname, (const double[4]){ param, 0, 0, 0 }, 0); }
void il_glTexEnvi(GLenum target, GLenum pname, GLint param)
{ tex_env(target, pname, (const double[4]){ param, 0, 0, 0 }, 0); }

void il_glTexEnvfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params) return;
    double v[4] = { params[0], 0, 0, 0 };
    if (pname == GL_TEXTURE_ENV_COLOR)
        for (int k = 0; k < 4; k++) v[k] = params[k];
    tex_env(target, pname, v, 1);
}

void il_glTexEnviv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params) return;
    double v[4] = { params[0], 0, 0, 0 };
    if (pname == GL_TEXTURE_ENV_COLOR) /* integers map to [-1, 1] (table 2.9) */
        for (int k = 0; k < 4; k++) v[k] = il_int_to_float(params[k]);
    tex_env(target, pname, v, 1);
}

/* The values of an environment parameter; 0 if unknown. */
static int get_env(GLenum target, GLenum pname, double v[4], int *is_color)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    *is_color = 0;
    const struct il_texunit *u = &ctx->s.texture.unit[ctx->s.texture.active];
    if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
        v[0] = u->lod_bias;
        return 1;
    }
    if (target == GL_TEXTURE_ENV) {
        switch (pname) {
        case GL_TEXTURE_ENV_MODE: v[0] = u->env_mode; return 1;
        case GL_TEXTURE_ENV_COLOR:
            *is_color = 1;
            for (int k = 0; k < 4; k++) v[k] = u->env_color[k];
            return 4;
        case GL_COMBINE_RGB: v[0] = u->combine_rgb; return 1;
        case GL_COMBINE_ALPHA: v[0] = u->combine_alpha; return 1;
        case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: v[0] = u->source_rgb[pname - GL_SRC0_RGB]; return 1;
        case GL_SRC0_ALPHA: case GL_SRC1_ALPHA: case GL_SRC2_ALPHA:
            v[0] = u->source_alpha[pname - GL_SRC0_ALPHA];
            return 1;
        case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
            v[0] = u->operand_rgb[pname - GL_OPERAND0_RGB];
            return 1;
        case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA:
            v[0] = u->operand_alpha[pname - GL_OPERAND0_ALPHA];
            return 1;
        case GL_RGB_SCALE: v[0] = u->rgb_scale; return 1;
        case GL_ALPHA_SCALE: v[0] = u->alpha_scale; return 1;
        }
    }
    il_error(ctx, GL_INVALID_ENUM);
    return 0;
}

void il_glGetTexEnvfv(GLenum target, GLenum pname, GLfloat *params)
{
    double v[4];
    int c, n = get_env(target, pname, v, &c);
    for (int k = 0; params && k < n; k++) params[k] = (GLfloat)v[k];
}

void il_glGetTexEnviv(GLenum target, GLenum pname, GLint *params)
{
    double v[4];
    int c, n = get_env(target, pname, v, &c);
    for (int k = 0; params && k < n; k++)
        params[k] = c ? il_norm_to_int(v[k]) : il_round_to_int(v[k]); /* 6.1.2 */
}

/* ---- coordinate generation (2.11.4) ---- */

/* How many values a glTexGen pname carries (commands.txt) */
int texgen_pname_count(GLenum pname) { return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1; }

static void tex_gen(GLenum coord, GLenum pname, const double *v, int vector)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (coord < GL_S || coord > GL_Q) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    int c = (int)(coord - GL_S);
    struct il_texunit *u = &ctx->s.texture.unit[ctx->s.texture.active];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
        GLenum m = (GLenum)(v[0] >= 0 && v[0] < 4294967296.0 ? (GLuint)v[0] : 0);
        int ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR ||
                 (m == GL_SPHERE_MAP && c < 2) || ((m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) && c < 3);
        if (!ok) {
            il_error(ctx, GL_INVALID_ENUM);
            return;
        }
        u->gen_mode[c] = m;
        return;
    }
    case GL_OBJECT_PLANE:
        if (!vector) break;
        for (int k = 0; k < 4; k++) u->object_plane[c][k] = v[k];
        return;
    case GL_EYE_PLANE: {
        if (!vector) break;
        /* 2.11.4: (p1' p2' p3' p4') = (p1 p2 p3 p4) M^-1, M the modelview
         * when the plane is given */
        il_mat4 inv;
        if (!mat4_inverse(il_top_modelview(ctx), &inv))
            for (int k = 0; k < 16; k++) inv.m[k] = k % 5 == 0 ? 1.0 : 0.0;
        for (int k = 0; k < 4; k++)
            u->eye_plane[c][k] = v[0] * inv.m[k * 4 + 0] + v[1] * inv.m[k * 4 + 1] + v[2] * inv.m[k * 4 + 2] +
                                 v[3] * inv.m[k * 4 + 3];
        return;
    }
    default:
        break;
    }
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glTexGeni(GLenum coord, GLenum pname, GLint param)
{ tex_gen(coord, pname, (const double[4]){ param, 0, 0, 0 }, 0); }
void il_glTexGenf(GLenum coord, GLenum pname, GLfloat param)
{ tex_gen(coord, pname, (const double[4]){ param, 0, 0, 0 }, 0); }
void il_glTexGend(GLenum coord, GLenum pname, GLdouble param)
{ tex_gen(coord, pname, (const double[4]){ param, 0, 0, 0 }, 0); }

#define TEXGEN_V(S, T)                                                                     \
    void il_glTexGen##S##v(GLenum coord, GLenum pname, const T *params)                    \
    {                                                                                      \
        if (!params) return;                                                               \
        double v[4] = { params[0], 0, 0, 0 };                                              \
        if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE) /* only planes have four */ \
            for (int k = 1; k < 4; k++) v[k] = params[k];                                  \
        tex_gen(coord, pname, v, 1);                                                       \
    }
TEXGEN_V(i, GLint)
TEXGEN_V(f, GLfloat)
TEXGEN_V(d, GLdouble)

static int get_gen(GLenum coord, GLenum pname, double v[4])
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    if (coord >= GL_S && coord <= GL_Q) {
        int c = (int)(coord - GL_S);
        const struct il_texunit *u = &ctx->s.texture.unit[ctx->s.texture.active];
        switch (pname) {
        case GL_TEXTURE_GEN_MODE: v[0] = u->gen_mode[c]; return 1;
        case GL_OBJECT_PLANE: for (int k = 0; k < 4; k++) v[k] = u->object_plane[c][k]; return 4;
        case GL_EYE_PLANE: for (int k = 0; k < 4; k++) v[k] = u->eye_plane[c][k]; return 4;
        }
    }
    il_error(ctx, GL_INVALID_ENUM);
    return 0;
}

void il_glGetTexGendv(GLenum coord, GLenum pname, GLdouble *params)
{
    double v[4];
    int n = get_gen(coord, pname, v);
    for (int k = 0; params && k < n; k++) params[k] = v[k];
}

void il_glGetTexGenfv(GLenum coord, GLenum pname, GLfloat *params)
{
    double v[4];
    int n = get_gen(coord, pname, v);
    for (int k = 0; params && k < n; k++) params[k] = (GLfloat)v[k];
}

void il_glGetTexGeniv(GLenum coord, GLenum pname, GLint *params)
{
    double v[4];
    int n = get_gen(coord, pname, v);
    for (int k = 0; params && k < n; k++)
        params[k] = il_round_to_int(v[k]);
}

/* ---- multisample (3.2.1, 4.1.3): the coverage value, which fragments
 * of a multisampled draw framebuffer meet (raster/fragment.c) ---- */

void il_glSampleCoverage(GLclampf value, GLboolean invert)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.multisample.coverage_value = (float)il_clamp01(value); /* clamped to [0, 1] (NaN: 0) */
    ctx->s.multisample.coverage_invert = invert ? GL_TRUE : GL_FALSE;
}

void il_glSampleCoverageARB(GLclampf value, GLboolean invert) { call_glSampleCoverage(value, invert); }
