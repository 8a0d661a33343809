/* error.c: the error flag (2.5) and the per-thread current context. */
#include "state/context.h"

#include "state/debug.h"

static _Thread_local struct il_context *current_context;

struct il_context *il_current(void) { return current_context; }

int il_claim(struct il_context *ctx)
{
    int free_ = IL_FREE;
    return ctx == current_context || atomic_compare_exchange_strong(&ctx->binding, &free_, IL_BOUND);
}

void il_unclaim(struct il_context *ctx)
{
    if (ctx != current_context)
        atomic_store(&ctx->binding, IL_FREE);
}

void il_set_current(struct il_context *ctx)
{
    struct il_context *old = current_context;
    current_context = ctx;
    if (!old || old == ctx)
        return;
    if (old->tris_pending) /* a context leaves the thread with its triangles drawn */
        old->draw_queued(old);
    if (atomic_exchange(&old->binding, IL_FREE) == IL_DOOMED)
        old->free_later(old);
}

int il_release_for_destroy(struct il_context *ctx, void (*free_later)(struct il_context *ctx))
{
    if (ctx == current_context) { /* let go here, and freed by the caller alone */
        current_context = NULL;
        atomic_store(&ctx->binding, IL_DOOMED);
        return 1;
    }
    ctx->free_later = free_later; /* before the exchange that hands it over */
    for (;;) {
        int state = atomic_load(&ctx->binding);
        if (state == IL_DOOMED)
            return 0; /* destroyed twice: the first one stands */
        if (atomic_compare_exchange_strong(&ctx->binding, &state, IL_DOOMED))
            return state == IL_FREE; /* bound: its thread frees it */
    }
}

void il_error(struct il_context *ctx, GLenum error)
{
    if (ctx->error == GL_NO_ERROR)
        ctx->error = error;
    /* every error generated, recorded or not, is also a debug message
     * (GL_KHR_debug, 2.3.1) */
    if (ctx->debug.output)
        debug_error(ctx, error);
}

GLenum il_glGetError(void)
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
