/* texture_param.c: texture parameters (3.8.4) and the queries of an
 * object's parameters and of its images' sizes and formats
 * (glGetTexParameter, glGetTexLevelParameter, 6.1.4). */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"
#include "core/math.h"

/* ---- parameters (3.8.4) ---- */

static int is_min_filter(GLenum f)
{
    return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
           f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}

static int is_wrap(GLenum w)
{
    return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER ||
           w == GL_MIRRORED_REPEAT;
}

/* v: the values as given (1, or 4 for the border colour) */
void texture_parameter(struct il_context *ctx, GLenum target, GLenum pname, const double *v, int vector)
{
    int t = texture_target_index(target);
    if (t < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_texparams *p = &ctx->bound[ctx->s.texture.active][t]->p;
    GLenum e = (GLenum)(v[0] >= 0 && v[0] < 4294967296.0 ? (GLuint)v[0] : 0);
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        if (!is_min_filter(e)) break;
        p->min_filter = e;
        return;
    case GL_TEXTURE_MAG_FILTER:
        if (e != GL_NEAREST && e != GL_LINEAR) break;
        p->mag_filter = e;
        return;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
        if (!is_wrap(e)) break;
        p->wrap[pname == GL_TEXTURE_WRAP_S ? 0 : pname == GL_TEXTURE_WRAP_T ? 1 : 2] = e;
        return;
    case GL_TEXTURE_BORDER_COLOR:
        if (!vector) break;
        for (int k = 0; k < 4; k++)
            p->border_color[k] = (float)il_clamp01(v[k]);
        return;
    case GL_TEXTURE_PRIORITY:
        p->priority = (float)il_clamp01(v[0]);
        return;
    case GL_TEXTURE_LOD_BIAS: p->lod_bias = (float)v[0]; return;
    case GL_GENERATE_MIPMAP: p->generate_mipmap = v[0] != 0.0; return;
    case GL_DEPTH_TEXTURE_MODE:
        if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA) break;
        p->depth_mode = e;
        return;
    case GL_TEXTURE_COMPARE_MODE:
        if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) break;
        p->compare_mode = e;
        return;
    case GL_TEXTURE_COMPARE_FUNC: /* EXT_shadow_funcs: all eight */
        if (!is_compare_func(e)) break;
        p->compare_func = e;
        return;
    case GL_TEXTURE_MIN_LOD: p->min_lod = (float)v[0]; return;
    case GL_TEXTURE_MAX_LOD: p->max_lod = (float)v[0]; return;
    case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL: {
        if (!(v[0] >= 0.0)) { /* 3.8.4: negative levels are INVALID_VALUE */
            il_error(ctx, GL_INVALID_VALUE);
            return;
        }
        GLint l = v[0] > 2147483647.0 ? 2147483647 : (GLint)v[0];
        if (pname == GL_TEXTURE_BASE_LEVEL) p->base_level = l; else p->max_level = l;
        return;
    }
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    il_error(ctx, GL_INVALID_ENUM); /* a value the parameter does not take */
}

/* How many values a glTexParameter pname carries (commands.txt) */
int texparameter_pname_count(GLenum pname) { return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }

static void tex_parameter(GLenum target, GLenum pname, const double v[4], int vector)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    texture_parameter(ctx, target, pname, v, vector);
}

void il_glTexParameterf(GLenum target, GLenum pname, GLfloat param)
{ tex_parameter(target, pname, (const double[4]){ param, 0, 0, 0 }, 0); }
void il_glTexParameteri(GLenum target, GLenum pname, GLint param)
{ tex_parameter(target, pname, (const double[4]){ param, 0, 0, 0 }, 0); }

void il_glTexParameterfv(GLenum target, GLenum pname, const GLfloat *params)
{
    if (!params) return;
    int n = pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
    double v[4] = { 0, 0, 0, 0 };
    for (int k = 0; k < n; k++) v[k] = params[k];
    tex_parameter(target, pname, v, 1);
}

void il_glTexParameteriv(GLenum target, GLenum pname, const GLint *params)
{
    if (!params) return;
    double v[4] = { params[0], 0, 0, 0 };
    if (pname == GL_TEXTURE_BORDER_COLOR) /* 2.14.9-style: integers map to [-1, 1] */
        for (int k = 0; k < 4; k++) v[k] = il_int_to_float(params[k]);
    tex_parameter(target, pname, v, 1);
}

/* The values of a texture parameter; 0 if pname is unknown. */
static int get_parameter(const struct il_texparams *p, GLenum pname, double v[4], int *is_color)
{
    *is_color = 0;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER: v[0] = p->min_filter; return 1;
    case GL_TEXTURE_MAG_FILTER: v[0] = p->mag_filter; return 1;
    case GL_TEXTURE_WRAP_S: v[0] = p->wrap[0]; return 1;
    case GL_TEXTURE_WRAP_T: v[0] = p->wrap[1]; return 1;
    case GL_TEXTURE_WRAP_R: v[0] = p->wrap[2]; return 1;
    case GL_TEXTURE_BORDER_COLOR:
        *is_color = 1;
        for (int k = 0; k < 4; k++) v[k] = p->border_color[k];
        return 4;
    case GL_TEXTURE_PRIORITY: v[0] = p->priority; return 1;
    case GL_TEXTURE_RESIDENT: v[0] = GL_TRUE; return 1;
    case GL_TEXTURE_LOD_BIAS: v[0] = p->lod_bias; return 1;
    case GL_GENERATE_MIPMAP: v[0] = p->generate_mipmap; return 1;
    case GL_DEPTH_TEXTURE_MODE: v[0] = p->depth_mode; return 1;
    case GL_TEXTURE_COMPARE_MODE: v[0] = p->compare_mode; return 1;
    case GL_TEXTURE_COMPARE_FUNC: v[0] = p->compare_func; return 1;
    case GL_TEXTURE_MIN_LOD: v[0] = p->min_lod; return 1;
    case GL_TEXTURE_MAX_LOD: v[0] = p->max_lod; return 1;
    case GL_TEXTURE_BASE_LEVEL: v[0] = p->base_level; return 1;
    case GL_TEXTURE_MAX_LEVEL: v[0] = p->max_level; return 1;
    default: return 0;
    }
}

static int get_tex_parameter(GLenum target, GLenum pname, double v[4], int *is_color)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int t = texture_target_index(target);
    int n = t < 0 ? 0 : get_parameter(&ctx->bound[ctx->s.texture.active][t]->p, pname, v, is_color);
    if (!n)
        il_error(ctx, GL_INVALID_ENUM);
    return n;
}

void il_glGetTexParameterfv(GLenum target, GLenum pname, GLfloat *params)
{
    double v[4];
    int c, n = get_tex_parameter(target, pname, v, &c);
    for (int k = 0; params && k < n; k++) params[k] = (GLfloat)v[k];
}

void il_glGetTexParameteriv(GLenum target, GLenum pname, GLint *params)
{
    double v[4];
    int c, n = get_tex_parameter(target, pname, v, &c);
    for (int k = 0; params && k < n; k++) /* 6.1.2: colours map linearly onto the integers */
        params[k] = c ? il_norm_to_int(v[k]) : il_round_to_int(v[k]);
}

/* ---- level parameters (6.1.4) ---- */

static int get_level_parameter(GLenum target, GLint level, GLenum pname, double *v)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int face, proxy, t = texture_image_target(target, 0, &face, &proxy);
    if (t < 0 || target == GL_TEXTURE_CUBE_MAP) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    if (level < 0 || level >= texture_max_levels(t)) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    const struct il_teximage *im = texture_image_of(ctx, t, face, proxy, level);
    GLenum b = im->base;
    int has_rgb = b == GL_RGB || b == GL_RGBA, has_a = b == GL_ALPHA || b == GL_LUMINANCE_ALPHA || b == GL_RGBA;
    int has_l = b == GL_LUMINANCE || b == GL_LUMINANCE_ALPHA, has_i = b == GL_INTENSITY;
    switch (pname) {
    case GL_TEXTURE_WIDTH: v[0] = im->width; return 1;
    case GL_TEXTURE_HEIGHT: v[0] = im->height; return 1;
    case GL_TEXTURE_DEPTH: v[0] = im->depth; return 1;
    case GL_TEXTURE_BORDER: v[0] = im->border; return 1;
    case GL_TEXTURE_INTERNAL_FORMAT: v[0] = im->internal_format; return 1;
    case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: v[0] = has_rgb ? 8 : 0; return 1;
    case GL_TEXTURE_ALPHA_SIZE: v[0] = has_a ? 8 : 0; return 1;
    case GL_TEXTURE_LUMINANCE_SIZE: v[0] = has_l ? 8 : 0; return 1;
    case GL_TEXTURE_INTENSITY_SIZE: v[0] = has_i ? 8 : 0; return 1;
    case GL_TEXTURE_DEPTH_SIZE: v[0] = b == GL_DEPTH_COMPONENT ? 32 : b == GL_DEPTH_STENCIL ? 24 : 0; return 1;
    case GL_TEXTURE_STENCIL_SIZE: v[0] = b == GL_DEPTH_STENCIL ? 8 : 0; return 1; /* EXT_packed_depth_stencil */
    case GL_TEXTURE_COMPRESSED: v[0] = GL_FALSE; return 1;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
        il_error(ctx, GL_INVALID_OPERATION); /* 6.1.4: not a compressed image */
        return 0;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
}

void il_glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat *params)
{
    double v[1];
    if (get_level_parameter(target, level, pname, v) && params)
        params[0] = (GLfloat)v[0];
}

void il_glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint *params)
{
    double v[1];
    if (get_level_parameter(target, level, pname, v) && params)
        params[0] = (GLint)v[0];
}
