/* begin.c: glBegin and glEnd (2.6.1, 2.6.3).
 *
 * glBegin starts a batch; glVertex fills it; glEnd lights what is still
 * unlit and sends the batch through the pipeline. */
#include "api/api.h"

#include "vertex/batch.h"
#include "vertex/pipeline.h"

IL_EXPORT void GLAPIENTRY glBegin(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode > GL_POLYGON) { /* GL_POINTS (0) .. GL_POLYGON (9) */
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->in_begin = GL_TRUE;
    ctx->begin_mode = mode;
    batch_reset(ctx->batch);
}

IL_EXPORT void GLAPIENTRY glEnd(void)
{
    IL_GET_CONTEXT();
    if (!ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->in_begin = GL_FALSE;
    if (ctx->batch->failed) {
        il_error(ctx, GL_OUT_OF_MEMORY);
    } else if (ctx->batch->n > 0 && ctx->fb.color) {
        batch_light_pending(ctx);
        pipeline_draw(ctx, ctx->begin_mode);
    }
    batch_reset(ctx->batch);
}
