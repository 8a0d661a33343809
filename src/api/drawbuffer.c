/* drawbuffer.c: glDrawBuffer (4.2.1) and glReadBuffer (4.3.2), and
 * framebuffer_select, which copies the planes they name from the bound
 * draw and read framebuffers into draw_planes and read_planes
 * (state/framebuffer.h).
 *
 * ilumina's drawables have a front (left) colour buffer and, when double-
 * buffered, a back one; no right buffers (no stereo) and no aux buffers.
 * Naming only buffers that do not exist is INVALID_OPERATION. A context
 * made for a double-buffered config may later draw to a single-buffered
 * drawable; then BACK means the front buffer, the only one there is. */
#include "api/api.h"

#include "api/lists.h"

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
}

void framebuffer_select(struct il_context *ctx)
{
    const struct il_framebuffer *dfb = ctx->draw_fb, *rfb = ctx->read_fb;
    int draw = buffers_named(ctx->s.color.draw_buffer);
    int read = buffers_named(ctx->s.pixel.read_buffer);
    const struct il_plane *first = plane_of(dfb, draw > 0 && !(draw & BUF_FRONT) ? BUF_BACK : BUF_FRONT);
    void *also = draw == (BUF_FRONT | BUF_BACK) ? dfb->color[IL_FB_BACK].data : NULL;
    planes_take(&ctx->draw_planes, dfb, first, draw > 0 ? first->data : NULL, also);
    const struct il_plane *source = plane_of(rfb, read > 0 ? read : BUF_FRONT);
    planes_take(&ctx->read_planes, rfb, source, source->data, NULL);
    ctx->new_state |= IL_NEW_RASTER; /* the window systems call it too, with triangles queued */
}

void il_glDrawBuffer(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int bufs = buffers_named(mode);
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
    /* NONE and FRONT_AND_BACK are not sources (4.3.2) */
    if (bufs < 0 || mode == GL_NONE || mode == GL_FRONT_AND_BACK) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!existing(ctx, bufs)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->s.pixel.read_buffer = mode;
    framebuffer_select(ctx);
}
