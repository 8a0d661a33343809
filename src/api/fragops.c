/* fragops.c: the per-fragment tests and operations' state (4.1.4 alpha
 * test, 4.1.5 stencil test, 4.1.8 blending, 4.1.10 logic op); the
 * operations themselves are in raster/fragment.c. */
#include "api/api.h"

#include "api/lists.h"
#include "core/math.h"

/* a clamped value in [0, 1]; NaN becomes 0 */
static float clampf01(GLfloat v) { return v == v ? (float)il_clamp01(v) : 0.0f; }

void il_glAlphaFunc(GLenum func, GLclampf ref)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_compare_func(func)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.color.alpha_func = func;
    ctx->s.color.alpha_ref = clampf01(ref);
}

void il_glStencilFunc(GLenum func, GLint ref, GLuint mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_compare_func(func)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.stencil.func = func;
    ctx->s.stencil.ref = ref;
    ctx->s.stencil.value_mask = mask;
}

static int is_stencil_op(GLenum op)
{
    switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR:
    case GL_INVERT: case GL_INCR_WRAP: case GL_DECR_WRAP:
        return 1;
    default:
        return 0;
    }
}

void il_glStencilOp(GLenum fail, GLenum zfail, GLenum zpass)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_stencil_op(fail) || !is_stencil_op(zfail) || !is_stencil_op(zpass)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.stencil.fail = fail;
    ctx->s.stencil.zfail = zfail;
    ctx->s.stencil.zpass = zpass;
}

void il_glStencilMask(GLuint mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.stencil.writemask = mask;
}

/* Table 4.1 (GL 1.4): every factor serves source and destination, except
 * SRC_ALPHA_SATURATE, a source factor only. */
static int is_blend_factor(GLenum f, int source)
{
    switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR: case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA: case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR: case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA:
        return 1;
    case GL_SRC_ALPHA_SATURATE:
        return source;
    default:
        return 0;
    }
}

void il_glBlendFuncSeparate(GLenum srgb, GLenum drgb, GLenum salpha, GLenum dalpha)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_blend_factor(srgb, 1) || !is_blend_factor(drgb, 0) ||
        !is_blend_factor(salpha, 1) || !is_blend_factor(dalpha, 0)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_color_buffer_group *c = &ctx->s.color;
    c->blend_src_rgb = srgb;
    c->blend_dst_rgb = drgb;
    c->blend_src_alpha = salpha;
    c->blend_dst_alpha = dalpha;
}

void il_glBlendFunc(GLenum sfactor, GLenum dfactor)
{
    call_glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor);
}

static int is_blend_equation(GLenum m)
{
    return m == GL_FUNC_ADD || m == GL_FUNC_SUBTRACT || m == GL_FUNC_REVERSE_SUBTRACT || m == GL_MIN || m == GL_MAX;
}

/* EXT_blend_equation_separate (GL 2.0's glBlendEquationSeparate) */
void il_glBlendEquationSeparateEXT(GLenum rgb, GLenum alpha)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_blend_equation(rgb) || !is_blend_equation(alpha)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.color.blend_equation = rgb;
    ctx->s.color.blend_equation_alpha = alpha;
}

void il_glBlendEquation(GLenum mode) { call_glBlendEquationSeparateEXT(mode, mode); }

void il_glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    const GLclampf v[4] = { r, g, b, a };
    for (int k = 0; k < 4; k++)
        ctx->s.color.blend_color[k] = clampf01(v[k]);
}

/* EXT_blend_color, EXT_blend_minmax/EXT_blend_subtract, EXT_blend_func_separate:
 * the same functions under their extension names */
void il_glBlendColorEXT(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { call_glBlendColor(r, g, b, a); }
void il_glBlendEquationEXT(GLenum mode) { call_glBlendEquation(mode); }
void il_glBlendFuncSeparateEXT(GLenum srgb, GLenum drgb, GLenum salpha, GLenum dalpha)
{
    call_glBlendFuncSeparate(srgb, drgb, salpha, dalpha);
}

void il_glLogicOp(GLenum opcode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (opcode < GL_CLEAR || opcode > GL_SET) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.color.logic_opcode = opcode;
}
