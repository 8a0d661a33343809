/* clear.c: glClear and the clear values (4.2.3), glFlush and glFinish (5.5).
 *
 * Clearing honours the scissor test. ilumina draws synchronously, so when
 * a command returns its pixels are in the client's buffer: glFlush and
 * glFinish have no queue to drain. */
#include "api/api.h"

#include "core/math.h"

#include <string.h>

IL_EXPORT void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    float *c = ctx->s.clear.color;
    c[0] = (float)il_clamp01(r); c[1] = (float)il_clamp01(g);
    c[2] = (float)il_clamp01(b); c[3] = (float)il_clamp01(a);
}

IL_EXPORT void GLAPIENTRY glClearDepth(GLclampd depth)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.clear.depth = il_clamp01(depth);
}

IL_EXPORT void GLAPIENTRY glClearStencil(GLint s)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.clear.stencil = s;
}

/* Round a [0,1] value to an unsigned fixed-point integer of `bits` bits. */
static uint32_t to_fixed(double v, int bits)
{
    double max = (double)((1ull << bits) - 1);
    double x = il_clamp01(v) * max + 0.5;
    return (uint32_t)(x >= max ? max : x);
}

struct rect { int x0, y0, x1, y1; };

static void put_color_span(const struct il_framebuffer *fb, int x0, int x1, int y, const uint8_t px[4], int bpp)
{
    int row = fb->y_up ? y : fb->height - 1 - y;
    uint8_t *p = (uint8_t *)fb->color + ((size_t)row * (size_t)fb->row_length + (size_t)x0) * (size_t)bpp;
    for (int x = x0; x < x1; x++, p += bpp)
        memcpy(p, px, (size_t)bpp);
}

static void clear_color(struct il_context *ctx, struct rect r)
{
    const struct il_framebuffer *fb = &ctx->fb;
    const float *c = ctx->s.clear.color;
    uint8_t R = (uint8_t)to_fixed(c[0], 8), G = (uint8_t)to_fixed(c[1], 8);
    uint8_t B = (uint8_t)to_fixed(c[2], 8), A = (uint8_t)to_fixed(c[3], 8);
    uint8_t px[4];
    int bpp = 4;
    switch (fb->format) {
    case IL_FMT_RGBA8: px[0] = R; px[1] = G; px[2] = B; px[3] = A; break;
    case IL_FMT_BGRA8: px[0] = B; px[1] = G; px[2] = R; px[3] = A; break;
    case IL_FMT_ARGB8: px[0] = A; px[1] = R; px[2] = G; px[3] = B; break;
    case IL_FMT_RGB8: px[0] = R; px[1] = G; px[2] = B; bpp = 3; break;
    case IL_FMT_BGR8: px[0] = B; px[1] = G; px[2] = R; bpp = 3; break;
    case IL_FMT_RGB565: {
        uint16_t v = (uint16_t)(to_fixed(c[0], 5) << 11 | to_fixed(c[1], 6) << 5 | to_fixed(c[2], 5));
        memcpy(px, &v, 2);
        bpp = 2;
        break;
    }
    }
    for (int y = r.y0; y < r.y1; y++)
        put_color_span(fb, r.x0, r.x1, y, px, bpp);
}

static void clear_depth(struct il_context *ctx, struct rect r)
{
    const struct il_framebuffer *fb = &ctx->fb;
    if (!fb->depth)
        return;
    uint32_t z = to_fixed(ctx->s.clear.depth, fb->depth_bits);
    for (int y = r.y0; y < r.y1; y++) {
        size_t base = (size_t)y * (size_t)fb->width;
        if (fb->depth_bits == 16) {
            uint16_t *d = (uint16_t *)fb->depth + base;
            for (int x = r.x0; x < r.x1; x++) d[x] = (uint16_t)z;
        } else {
            uint32_t *d = (uint32_t *)fb->depth + base;
            for (int x = r.x0; x < r.x1; x++) d[x] = z;
        }
    }
}

static void clear_stencil(struct il_context *ctx, struct rect r)
{
    const struct il_framebuffer *fb = &ctx->fb;
    if (!fb->stencil)
        return;
    uint8_t v = (uint8_t)(ctx->s.clear.stencil & 0xff); /* masked to the buffer's bits */
    for (int y = r.y0; y < r.y1; y++)
        memset(fb->stencil + (size_t)y * (size_t)fb->width + (size_t)r.x0, v, (size_t)(r.x1 - r.x0));
}

IL_EXPORT void GLAPIENTRY glClear(GLbitfield mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mask & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT |
                             GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    const struct il_framebuffer *fb = &ctx->fb;
    struct rect r = { 0, 0, fb->width, fb->height };
    if (ctx->s.scissor.enabled) {
        const struct il_scissor_group *s = &ctx->s.scissor;
        long long x1 = (long long)s->x + s->width, y1 = (long long)s->y + s->height;
        if (s->x > r.x0) r.x0 = s->x;
        if (s->y > r.y0) r.y0 = s->y;
        if (x1 < r.x1) r.x1 = (int)x1;
        if (y1 < r.y1) r.y1 = (int)y1;
    }
    if (!fb->color || r.x0 >= r.x1 || r.y0 >= r.y1)
        return;
    if (mask & GL_COLOR_BUFFER_BIT) clear_color(ctx, r);
    if (mask & GL_DEPTH_BUFFER_BIT) clear_depth(ctx, r);
    if (mask & GL_STENCIL_BUFFER_BIT) clear_stencil(ctx, r);
    /* GL_ACCUM_BUFFER_BIT: the context has no accumulation buffer yet */
}

IL_EXPORT void GLAPIENTRY glFlush(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
}

IL_EXPORT void GLAPIENTRY glFinish(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
}
