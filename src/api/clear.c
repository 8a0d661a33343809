/* clear.c: glClear and the clear values (4.2.3), glFlush and glFinish (5.5).
 *
 * Clearing honours the scissor test. Triangles may still be queued, or
 * being drawn by the worker pool, when a draw returns (raster/raster.h);
 * every command that is not a vertex's draws them first, glFlush and
 * glFinish among them (IL_OUTSIDE_BEGIN_END), so after glFinish the
 * client's buffer holds everything. Then come the window system's
 * presentation of a single-buffered window (platform/glx.c). */
#include "api/api.h"

#include "api/fbo.h"

#include "api/lists.h"

#include "core/math.h"
#include "explain/explain.h"
#include "raster/framebuffer.h"
#include "raster/raster.h"

#include <string.h>

void il_glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    float *c = ctx->s.clear.color;
    c[0] = (float)il_clamp01(r); c[1] = (float)il_clamp01(g);
    c[2] = (float)il_clamp01(b); c[3] = (float)il_clamp01(a);
}

void il_glClearDepth(GLclampd depth)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.clear.depth = il_clamp01(depth);
}

void il_glClearStencil(GLint s)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.clear.stencil = s;
}

/* 4.2.3: the colour, depth and stencil writemasks apply to glClear. Each
 * clears planes fb: the draw planes, or one sample's of a multisampled
 * framebuffer (glClear clears every sample). */
static void clear_color(struct il_context *ctx, const struct il_planes *fb, struct il_rect r)
{
    const GLboolean *m = ctx->s.color.mask;
    uint8_t px[IL_PIXEL_BYTES_MAX];
    fb_pack(fb->format, ctx->s.clear.color, px);
    for (int y = r.y0; y < r.y1; y++) {
        if (m[0] && m[1] && m[2] && m[3])
            fb_write_span(fb, r.x0, r.x1, y, px);
        else
            for (int x = r.x0; x < r.x1; x++)
                fb_write(fb, x, y, px, m);
    }
    struct il_explain *e = ctx->explain;
    if (e && e->x >= r.x0 && e->x < r.x1 && e->y >= r.y0 && e->y < r.y1 && fb->color && (m[0] || m[1] || m[2] || m[3])) {
        double c[4];
        fb_read_buffer_double(fb, fb->color, e->x, e->y, c);
        explain_note_write(ctx, IL_WRITER_CLEAR, c);
    }
}

static void clear_depth(struct il_context *ctx, const struct il_planes *fb, struct il_rect r)
{
    if (!fb->depth || !ctx->s.depth.mask)
        return;
    uint32_t z = fb_depth_fixed(fb, ctx->s.clear.depth);
    size_t n = (size_t)(r.x1 - r.x0), w = (size_t)fb->depth_row_length;
    if (fb->depth_bits == 16) {
        uint16_t *first = (uint16_t *)fb->depth + (size_t)r.y0 * w + (size_t)r.x0;
        for (size_t i = 0; i < n; i++) first[i] = (uint16_t)z;
        for (int y = r.y0 + 1; y < r.y1; y++) /* the other rows copy the first */
            memcpy((uint16_t *)fb->depth + (size_t)y * w + (size_t)r.x0, first, n * sizeof *first);
    } else {
        uint32_t *first = (uint32_t *)fb->depth + (size_t)r.y0 * w + (size_t)r.x0;
        for (size_t i = 0; i < n; i++) first[i] = z;
        for (int y = r.y0 + 1; y < r.y1; y++)
            memcpy((uint32_t *)fb->depth + (size_t)y * w + (size_t)r.x0, first, n * sizeof *first);
    }
}

static void clear_stencil(struct il_context *ctx, const struct il_planes *fb, struct il_rect r)
{
    if (!fb->stencil)
        return;
    uint8_t v = (uint8_t)(ctx->s.clear.stencil & 0xff); /* masked to the buffer's bits */
    uint8_t keep = (uint8_t)~(ctx->s.stencil.writemask & 0xff); /* 4.2.3: the writemask applies */
    for (int y = r.y0; y < r.y1; y++) {
        uint8_t *p = fb->stencil + (size_t)y * (size_t)fb->stencil_row_length + (size_t)r.x0;
        if (keep == 0)
            memset(p, v, (size_t)(r.x1 - r.x0));
        else
            for (int x = r.x0; x < r.x1; x++, p++)
                *p = (uint8_t)((*p & keep) | (v & ~keep));
    }
}

void il_glClear(GLbitfield mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mask & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT |
                             GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (fbo_draw_error(ctx))
        return;
    struct il_rect r = raster_bounds(ctx);
    if (!framebuffer_ready(ctx->draw_fb) || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    const struct il_planes *fb = &ctx->draw_planes;
    for (int s = 0; s < (fb->samples ? fb->samples : 1); s++) {
        struct il_planes one = *fb;
        if (fb->samples)
            fb_sample_planes(fb, s, &one);
        if (mask & GL_COLOR_BUFFER_BIT) clear_color(ctx, &one, r);
        if (mask & GL_DEPTH_BUFFER_BIT) clear_depth(ctx, &one, r);
        if (mask & GL_STENCIL_BUFFER_BIT) clear_stencil(ctx, &one, r);
    }
    if (mask & GL_ACCUM_BUFFER_BIT) accum_clear(ctx, &r);
}

void il_glFlush(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->winsys && ctx->winsys->flush)
        ctx->winsys->flush(ctx, 0);
    if (ctx->explain)
        explain_emit(ctx, 0); /* a single-buffered frame may end here */
}

void il_glFinish(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->winsys && ctx->winsys->flush)
        ctx->winsys->flush(ctx, 1);
    if (ctx->explain)
        explain_emit(ctx, 0); /* ILUMINA_EXPLAIN's report of the frame */
}
