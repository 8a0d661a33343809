/* glcontext.c: the GL part of making and ending a context. */
#include "platform/glcontext.h"

#include "api/api.h"
#include "vertex/batch.h"

#include <stdlib.h>

int gl_context_setup(struct il_context *ctx, struct il_context *share)
{
    ctx->batch = batch_create();
    ctx->lists = share ? share->lists : lists_create();
    if (!ctx->batch || !ctx->lists) {
        batch_destroy(ctx->batch);
        ctx->batch = NULL;
        return 0;
    }
    if (share)
        lists_retain(share->lists);
    context_init(ctx);
    return 1;
}

void gl_context_teardown(struct il_context *ctx)
{
    batch_destroy(ctx->batch);
    free(ctx->fb.accum);
    ctx->fb.accum = NULL;
    lists_context_end(ctx);
    eval_free_maps(ctx);
    lists_release(ctx->lists);
    ctx->batch = NULL;
    ctx->lists = NULL;
}
