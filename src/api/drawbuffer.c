/* drawbuffer.c: glDrawBuffer (4.2.1) and glReadBuffer (4.3.2), and
 * framebuffer_select, which copies the planes they name from the bound
 * draw and read framebuffers into draw_planes and read_planes
 * (state/framebuffer.h).
 *
 * ilumina's drawables have a front (left) colour buffer and, when double-
 * buffered, a back one; no right buffers (no stereo) and no aux buffers.
 * Naming only buffers that do not exist is INVALID_OPERATION. A context
 * made for a double-buffered config may later draw to a single-buffered
 * drawable; then BACK means the front buffer, the only one there is.
 *
 * A framebuffer object (api/fbo.h) has colour attachments instead:
 * COLOR_ATTACHMENTi is its color[i] plane, and DRAW_BUFFER and READ_BUFFER
 * name one of them or NONE (EXT_framebuffer_object 4.2.1, 4.3.2); the
 * window system's buffers are INVALID_OPERATION there, as the attachments
 * are on framebuffer 0, and glDrawBuffer(COLOR_ATTACHMENTm) past the last
 * is INVALID_VALUE (ARB_framebuffer_object 4.2.1). ARB_framebuffer_object's
 * 4.3.2 lets framebuffer 0's READ_BUFFER be NONE (colour reads are then
 * INVALID_OPERATION) or FRONT_AND_BACK (the front left buffer). */
#include "api/api.h"

#include "api/fbo.h"
#include "api/lists.h"
#include "raster/framebuffer.h"

enum { BUF_FRONT = 1, BUF_BACK = 2 };

/* The buffers a name selects, or -1 if it names no colour buffer at all
 * (INVALID_ENUM). 0: only buffers that ilumina's drawables never have. */
static int buffers_named(GLenum mode)
{
    switch (mode) {
    case GL_NONE: return 0;
    case GL_FRONT: case GL_FRONT_LEFT: case GL_LEFT: return BUF_FRONT;
    case GL_BACK: case GL_BACK_LEFT: return BUF_BACK;
    case GL_FRONT_AND_BACK: return BUF_FRONT | BUF_BACK;
    case GL_FRONT_RIGHT: case GL_BACK_RIGHT: case GL_RIGHT: return 0;
    default:
        if (mode >= GL_AUX0 && mode <= GL_AUX3) /* the GL_AUXi the headers name */
            return 0;
        return -1;
    }
}

static int existing(const struct il_context *ctx, int bufs)
{
    return bufs & (ctx->doublebuffer ? BUF_FRONT | BUF_BACK : BUF_FRONT);
}

/* BACK on a drawable without one is its front buffer (see above). */
static const struct il_plane *plane_of(const struct il_framebuffer *fb, int buf)
{
    return buf == BUF_BACK && fb->color[IL_FB_BACK].data ? &fb->color[IL_FB_BACK] : &fb->color[IL_FB_FRONT];
}

/* The planes of fb, colour from color and color_also, laid out as the
 * colour plane layout says. */
static void planes_take(struct il_planes *p, const struct il_framebuffer *fb, const struct il_plane *layout,
                        void *color, void *color_also)
{
    p->color = color;
    p->color_also = color_also;
    p->format = layout->format;
    p->width = fb->width;
    p->height = fb->height;
    p->row_length = layout->row_length;
    p->y_up = layout->y_up;
    p->depth = fb->depth.data;
    p->depth_bits = fb->depth.bits;
    p->stencil = fb->stencil.data;
    /* framebuffer 0's are its width; an object's attachments keep theirs */
    p->depth_row_length = fb->name ? fb->depth.row_length : fb->width;
    p->stencil_row_length = fb->name ? fb->stencil.row_length : fb->width;
    /* a multisampled framebuffer's samples: whole planes one after the
     * other (state/framebuffer.h) */
    p->samples = fb->samples;
    p->color_sample = fb->samples ? layout->sample_stride : 0;
    p->depth_sample = fb->samples ? fb->depth.sample_stride : 0;
    p->stencil_sample = fb->samples ? fb->stencil.sample_stride : 0;
}

/* Each sample's planes of the draw planes, for the fragments of a
 * multisampled framebuffer (single-sampled ones: the draw planes four
 * times, the strides being 0). */
static void samples_take(struct il_context *ctx)
{
    for (int s = 0; s < IL_MAX_SAMPLES; s++)
        fb_sample_planes(&ctx->draw_planes, s, &ctx->draw_samples[s]);
}

/* An object's colour plane a DRAW_BUFFER or READ_BUFFER names, or NULL. */
static const struct il_plane *attachment_plane(const struct il_framebuffer *fb, GLenum mode)
{
    int i = fbo_color_index(mode);
    return i >= 0 && i < IL_MAX_COLOR_ATTACHMENTS ? &fb->color[i] : NULL;
}

void framebuffer_select(struct il_context *ctx)
{
    struct il_framebuffer *dfb = ctx->draw_fb, *rfb = ctx->read_fb;
    if (dfb->name)
        fbo_refresh(ctx, dfb);
    if (rfb->name && rfb != dfb)
        fbo_refresh(ctx, rfb);
    if (dfb->name || rfb->name) {
        const struct il_plane *d = dfb->name ? attachment_plane(dfb, ctx->s.color.draw_buffer) : NULL;
        const struct il_plane *r = rfb->name ? attachment_plane(rfb, ctx->s.pixel.read_buffer) : NULL;
        if (dfb->name)
            planes_take(&ctx->draw_planes, dfb, d ? d : &dfb->color[0], d ? d->data : NULL, NULL);
        if (rfb->name)
            planes_take(&ctx->read_planes, rfb, r ? r : &rfb->color[0], r ? r->data : NULL, NULL);
        if (dfb->name && rfb->name) {
            samples_take(ctx);
            ctx->new_state |= IL_NEW_RASTER;
            return;
        }
    }
    int draw = buffers_named(ctx->s.color.draw_buffer);
    int read = buffers_named(ctx->s.pixel.read_buffer);
    if (!dfb->name) {
        const struct il_plane *first = plane_of(dfb, draw > 0 && !(draw & BUF_FRONT) ? BUF_BACK : BUF_FRONT);
        void *also = draw == (BUF_FRONT | BUF_BACK) ? dfb->color[IL_FB_BACK].data : NULL;
        planes_take(&ctx->draw_planes, dfb, first, draw > 0 ? first->data : NULL, also);
    }
    if (!rfb->name) {
        const struct il_plane *source = plane_of(rfb, read > 0 ? read : BUF_FRONT);
        planes_take(&ctx->read_planes, rfb, source, read > 0 ? source->data : NULL, NULL); /* NONE: none */
    }
    samples_take(ctx);
    ctx->new_state |= IL_NEW_RASTER; /* the window systems call it too, with triangles queued */
}

/* A buffer of a framebuffer object (or NONE, none_ok): 0 if accepted,
 * else the error. */
static GLenum object_buffer_error(GLenum mode, int none_ok)
{
    int i = fbo_color_index(mode);
    if (i >= 0)
        return i < IL_MAX_COLOR_ATTACHMENTS ? 0 : GL_INVALID_OPERATION;
    if (mode == GL_NONE)
        return none_ok ? 0 : GL_INVALID_ENUM;
    return buffers_named(mode) < 0 ? GL_INVALID_ENUM : GL_INVALID_OPERATION;
}

void il_glDrawBuffer(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int bufs = buffers_named(mode);
    if (ctx->draw_fb->name) {
        GLenum e = object_buffer_error(mode, 1);
        if (e == GL_INVALID_OPERATION && fbo_color_index(mode) >= 0)
            e = GL_INVALID_VALUE; /* ARB_framebuffer_object 4.2.1: COLOR_ATTACHMENTm, m >= MAX */
        if (e)
            il_error(ctx, e);
        else {
            ctx->s.color.draw_buffer = mode;
            framebuffer_select(ctx);
        }
        return;
    }
    if (bufs < 0 && fbo_color_index(mode) >= 0) {
        il_error(ctx, GL_INVALID_OPERATION); /* an attachment of framebuffer 0 */
        return;
    }
    if (bufs < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (mode != GL_NONE && !existing(ctx, bufs)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->s.color.draw_buffer = mode;
    framebuffer_select(ctx);
}

void il_glReadBuffer(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int bufs = buffers_named(mode);
    if (ctx->read_fb->name) {
        GLenum e = object_buffer_error(mode, 1);
        if (e)
            il_error(ctx, e);
        else {
            ctx->s.pixel.read_buffer = mode;
            framebuffer_select(ctx);
        }
        return;
    }
    if (bufs < 0 && fbo_color_index(mode) >= 0) {
        il_error(ctx, GL_INVALID_OPERATION); /* an attachment of framebuffer 0 */
        return;
    }
    /* ARB_framebuffer_object's 4.3.2: table 4.4's names, "including NONE"
     * (a read of colour is then INVALID_OPERATION), and FRONT_AND_BACK
     * reads the front left buffer */
    if (bufs < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (mode != GL_NONE && !existing(ctx, bufs)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->s.pixel.read_buffer = mode;
    framebuffer_select(ctx);
}
