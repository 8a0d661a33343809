/* viewport.c: glViewport and glDepthRange (2.11.1), glScissor (4.1.2),
 * and glClipControl (ARB_clip_control): where the clip volume's near plane
 * lies (z_c >= -w_c, or z_c >= 0) and whether y_d is negated, both used by
 * the vertex stage (vertex/pipeline.c's clip planes, facing and viewport
 * transform, api/rasterpos.c). */
#include "api/api.h"

#include "api/lists.h"

static GLsizei clamp_dim(GLsizei v) { return v > IL_MAX_VIEWPORT_DIM ? IL_MAX_VIEWPORT_DIM : v; }

void il_glViewport(GLint x, GLint y, GLsizei width, GLsizei height)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (width < 0 || height < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->winsys && ctx->winsys->viewport)
        ctx->winsys->viewport(ctx); /* the window may have been resized */
    struct il_viewport_group *v = &ctx->s.viewport;
    v->x = x;
    v->y = y;
    v->width = clamp_dim(width);   /* silently clamped to MAX_VIEWPORT_DIMS */
    v->height = clamp_dim(height);
}

static double clamp01(GLclampd v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }

void il_glDepthRange(GLclampd n, GLclampd f)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.viewport.near_val = clamp01(n);
    ctx->s.viewport.far_val = clamp01(f);
}

/* ARB_clip_control. The state is TRANSFORM_BIT's (GL 4.5's table 23.10),
 * and the command is compiled into display lists like glDepthRange: the
 * spec does not list it among the commands executed at once. */
void il_glClipControl(GLenum origin, GLenum depth)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if ((origin != GL_LOWER_LEFT && origin != GL_UPPER_LEFT) ||
        (depth != GL_NEGATIVE_ONE_TO_ONE && depth != GL_ZERO_TO_ONE)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.transform.clip_origin = origin;
    ctx->s.transform.clip_depth_mode = depth;
}

void il_glScissor(GLint x, GLint y, GLsizei width, GLsizei height)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (width < 0 || height < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_scissor_group *s = &ctx->s.scissor;
    s->x = x; s->y = y; s->width = width; s->height = height;
}
