/* begin.c: glBegin and glEnd (2.6.1, 2.6.3).
 *
 * glBegin brings the derived state up to date (validate_draw) and starts a
 * batch; glVertex fills it; glEnd lights what is still unlit and sends the
 * batch through the pipeline. Vertex arrays and
 * display lists draw through begin_primitive/end_primitive. */
#include "api/api.h"

#include "api/fbo.h"

#include "api/lists.h"

#include "vertex/batch.h"
#include "vertex/pipeline.h"
#include "vertex/validate.h"

int begin_primitive(struct il_context *ctx, GLenum mode)
{
    if (mode > GL_POLYGON) { /* GL_POINTS (0) .. GL_POLYGON (9) */
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    if (fbo_draw_error(ctx)) /* an incomplete framebuffer object */
        return 0;
    validate_draw(ctx);
    ctx->in_begin = GL_TRUE;
    ctx->begin_mode = mode;
    batch_reset(ctx->batch);
    ctx->batch->reads = ctx->draw_reads;
    return 1;
}

void end_primitive(struct il_context *ctx)
{
    ctx->in_begin = GL_FALSE;
    if (ctx->batch->failed) {
        il_error(ctx, GL_OUT_OF_MEMORY);
    } else if (ctx->batch->n > 0 && framebuffer_ready(ctx->draw_fb)) {
        batch_light_pending(ctx);
        pipeline_draw(ctx, ctx->begin_mode);
    }
    batch_reset(ctx->batch);
}

void il_glBegin(GLenum mode)
{
    IL_GET_CONTEXT();
    if (ctx->in_begin) { /* queued triangles may wait: a primitive only adds to them */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    begin_primitive(ctx, mode);
}

void il_glEnd(void)
{
    IL_GET_CONTEXT();
    if (!ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    end_primitive(ctx);
}
