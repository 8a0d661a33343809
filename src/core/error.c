/* error.c: the error flag (2.5) and the per-thread current context. */
#include "state/context.h"

static _Thread_local struct il_context *current_context;

struct il_context *il_current(void) { return current_context; }
void il_set_current(struct il_context *ctx)
{
    /* a context leaves the thread with its triangles drawn */
    if (current_context && current_context != ctx && current_context->tris_pending)
        raster_flush(current_context);
    current_context = ctx;
}

void il_error(struct il_context *ctx, GLenum error)
{
    if (ctx->error == GL_NO_ERROR)
        ctx->error = error;
}

IL_EXPORT GLenum GLAPIENTRY glGetError(void)
{
    IL_GET_CONTEXT(GL_NO_ERROR);
    if (ctx->in_begin) { /* 2.6.3: not allowed between Begin and End */
        il_error(ctx, GL_INVALID_OPERATION);
        return GL_NO_ERROR;
    }
    GLenum e = ctx->error;
    ctx->error = GL_NO_ERROR;
    return e;
}
