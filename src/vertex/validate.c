/* validate.c: see validate.h. */
#include "vertex/validate.h"

#include "raster/raster.h"
#include "vertex/batch.h"

void validate_draw(struct il_context *ctx)
{
    unsigned ns = ctx->new_state;
    if (ns & (IL_NEW_LIGHTING | IL_NEW_MODELVIEW))
        derive_update(ctx);
    /* Which units texture (3.8.10, 3.8.15) cannot be kept by bits alone:
     * texture objects are shared between contexts, and a glTexImage or
     * glTexParameter in another one changes a bound object's completeness
     * without setting this context's bits. So while some target is
     * enabled, completeness is decided again at every draw, as cheaply as
     * before; with none enabled, nothing is textured whatever the objects
     * hold, and only an enable (IL_NEW_TEXTURE) can change that. Inside
     * glBegin/glEnd (glMaterial, glColor under COLOR_MATERIAL: lighting
     * only) the units stay as glBegin decided. */
    if ((ns & IL_NEW_TEXTURE) || (ctx->texture_enabled && !ctx->in_begin)) {
        int was = ctx->texturing;
        texture_prepare(ctx);
        if (ctx->texturing != was)
            ns |= IL_NEW_RASTER;
    }
    if (ns & (IL_NEW_LIGHTING_MODE | IL_NEW_TEXTURE | IL_NEW_RENDER_MODE))
        ctx->draw_reads = batch_reads(ctx);
    if (ns & (IL_NEW_LIGHTING_MODE | IL_NEW_FOG | IL_NEW_POLYGON | IL_NEW_RENDER_MODE)) {
        const struct il_sink *sink = ctx->sink ? ctx->sink : &raster_sink;
        unsigned r = sink->reads ? sink->reads(ctx) : IL_SINK_READS_ALL;
        if (ctx->explain) /* the inspector reads every vertex whole */
            r |= IL_SINK_READS_ALL;
        ctx->sink_reads = r;
    }
    /* The queued triangles are drawn with the state the rasterizer read
     * when the first came. A command that changes that state draws them
     * first, except those named under IL_NEW_RASTER: then the state now is
     * read again and compared with the queue's (raster.h). */
    if (ns & IL_NEW_RASTER)
        raster_check_queue(ctx);
    ctx->new_state = 0;
}
