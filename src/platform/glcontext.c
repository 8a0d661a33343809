/* glcontext.c: the GL part of making and ending a context. */
#include "platform/glcontext.h"

#include "api/api.h"
#include "api/buffer.h"
#include "api/fbo.h"
#include "api/texture.h"
#include "explain/explain.h"
#include "raster/raster.h"
#include "state/debug.h"
#include "vertex/batch.h"

#include <stdlib.h>

/* The kind of object each namespace of a share group names. */
static const struct il_names_kind *const name_kinds[IL_NAMES_COUNT] = {
    [IL_NAMES_LISTS] = &list_kind,
    [IL_NAMES_TEXTURES] = &texture_kind,
    [IL_NAMES_BUFFERS] = &buffer_kind,
    [IL_NAMES_RENDERBUFFERS] = &renderbuffer_kind,
    [IL_NAMES_FRAMEBUFFERS] = &framebuffer_kind,
};

int gl_context_setup(struct il_context *ctx, struct il_context *share)
{
    ctx->batch = batch_create();
    ctx->share = share ? share->share : share_group_create(name_kinds);
    int queries = query_context_init(ctx); /* the context's own: query objects are not shared */
    if (!ctx->batch || !ctx->share || !queries) {
        batch_destroy(ctx->batch);
        ctx->batch = NULL;
        query_context_end(ctx);
        if (!share)
            share_group_release(ctx->share);
        ctx->share = NULL;
        return 0;
    }
    if (share)
        share_group_retain(ctx->share);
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
    fbo_context_end(ctx);
    eval_free_maps(ctx);
    texture_context_end(ctx);
    buffer_context_end(ctx);
    query_context_end(ctx);
    debug_free(&ctx->debug);
    share_group_release(ctx->share);
    ctx->batch = NULL;
    ctx->share = NULL;
}
