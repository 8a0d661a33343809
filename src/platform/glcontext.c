/* glcontext.c: the GL part of making and ending a context. */
#include "platform/glcontext.h"

#include "api/api.h"
#include "api/texture.h"
#include "explain/explain.h"
#include "raster/raster.h"
#include "vertex/batch.h"

#include <stdlib.h>

int gl_context_setup(struct il_context *ctx, struct il_context *share)
{
    ctx->batch = batch_create();
    ctx->lists = share ? share->lists : lists_create();
    ctx->textures = share ? share->textures : textures_create();
    if (!ctx->batch || !ctx->lists || !ctx->textures) {
        batch_destroy(ctx->batch);
        ctx->batch = NULL;
        if (!share) {
            lists_release(ctx->lists);
            textures_release(ctx->textures);
        }
        ctx->lists = NULL;
        ctx->textures = NULL;
        return 0;
    }
    if (share) {
        lists_retain(share->lists);
        textures_retain(share->textures);
    }
    context_init(ctx);
    ctx->draw_queued = raster_flush;
    texture_context_init(ctx);
    explain_from_environment(ctx);
    return 1;
}

void gl_context_teardown(struct il_context *ctx)
{
    batch_destroy(ctx->batch);
    raster_context_end(ctx);
    explain_emit(ctx, 1); /* ILUMINA_EXPLAIN's last report */
    explain_free(ctx);
    free(ctx->element_buf);
    ctx->element_buf = NULL;
    ctx->element_cap = 0;
    free(ctx->winsys_fb.accum.data); /* the context's (state/framebuffer.h) */
    ctx->winsys_fb.accum.data = NULL;
    lists_context_end(ctx);
    eval_free_maps(ctx);
    lists_release(ctx->lists);
    texture_context_end(ctx);
    textures_release(ctx->textures);
    ctx->batch = NULL;
    ctx->lists = NULL;
    ctx->textures = NULL;
}
