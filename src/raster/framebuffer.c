/* framebuffer.c: see framebuffer.h. */
#include "raster/framebuffer.h"

#include "core/math.h"

#include <string.h>

int fb_bytes_per_pixel(enum il_pixel_format f)
{
    switch (f) {
    case IL_FMT_RGB8: case IL_FMT_BGR8: return 3;
    case IL_FMT_RGB565: return 2;
    default: return 4;
    }
}

static uint32_t to_unorm(double c, int bits)
{
    double max = (double)((1u << bits) - 1);
    double x = il_floor(il_clamp01(c) * max + 0.5);
    return (uint32_t)x;
}

void fb_pack(enum il_pixel_format f, const float c[4], uint8_t out[4])
{
    const double d[4] = { c[0], c[1], c[2], c[3] };
    fb_pack_double(f, d, out);
}

void fb_pack_double(enum il_pixel_format f, const double c[4], uint8_t out[4])
{
    uint8_t r = (uint8_t)to_unorm(c[0], 8), g = (uint8_t)to_unorm(c[1], 8);
    uint8_t b = (uint8_t)to_unorm(c[2], 8), a = (uint8_t)to_unorm(c[3], 8);
    switch (f) {
    case IL_FMT_RGBA8: out[0] = r; out[1] = g; out[2] = b; out[3] = a; break;
    case IL_FMT_BGRA8: out[0] = b; out[1] = g; out[2] = r; out[3] = a; break;
    case IL_FMT_ARGB8: out[0] = a; out[1] = r; out[2] = g; out[3] = b; break;
    case IL_FMT_RGB8: out[0] = r; out[1] = g; out[2] = b; out[3] = 0; break;
    case IL_FMT_BGR8: out[0] = b; out[1] = g; out[2] = r; out[3] = 0; break;
    case IL_FMT_RGB565: {
        uint16_t v = (uint16_t)(to_unorm(c[0], 5) << 11 | to_unorm(c[1], 6) << 5 | to_unorm(c[2], 5));
        memcpy(out, &v, 2);
        out[2] = out[3] = 0;
        break;
    }
    }
}

static uint8_t *address(const struct il_planes *fb, const void *buffer, int x, int y)
{
    int row = fb->y_up ? y : fb->height - 1 - y;
    return (uint8_t *)buffer +
           ((size_t)row * (size_t)fb->row_length + (size_t)x) * (size_t)fb_bytes_per_pixel(fb->format);
}

/* Writes go to the draw buffer and, for FRONT_AND_BACK, the other one too;
 * with DRAW_BUFFER NONE to neither. */
void fb_write_span(const struct il_planes *fb, int x0, int x1, int y, const uint8_t px[4])
{
    int bpp = fb_bytes_per_pixel(fb->format);
    void *bufs[2] = { fb->color, fb->color_also };
    for (int b = 0; b < 2 && bufs[b]; b++) {
        uint8_t *p = address(fb, bufs[b], x0, y);
        if (x1 <= x0)
            continue;
        /* the first pixel, then doubling copies of what is written */
        size_t total = (size_t)(x1 - x0) * (size_t)bpp, done = (size_t)bpp;
        memcpy(p, px, (size_t)bpp);
        while (done < total) {
            size_t n = done < total - done ? done : total - done;
            memcpy(p + done, p, n);
            done += n;
        }
    }
}

/* Which bytes of a pixel each of R, G, B, A lands in (-1: not stored). */
static void channel_bytes(enum il_pixel_format f, int where[4])
{
    static const int rgba[4] = { 0, 1, 2, 3 }, bgra[4] = { 2, 1, 0, 3 }, argb[4] = { 1, 2, 3, 0 };
    static const int rgb[4] = { 0, 1, 2, -1 }, bgr[4] = { 2, 1, 0, -1 };
    const int *w = f == IL_FMT_RGBA8 ? rgba : f == IL_FMT_BGRA8 ? bgra : f == IL_FMT_ARGB8 ? argb
                 : f == IL_FMT_RGB8 ? rgb : bgr;
    memcpy(where, w, sizeof rgba);
}

static void write_one(const struct il_planes *fb, uint8_t *p, const uint8_t px[4], const GLboolean mask[4])
{
    int bpp = fb_bytes_per_pixel(fb->format);
    if (mask[0] && mask[1] && mask[2] && mask[3]) {
        memcpy(p, px, (size_t)bpp);
        return;
    }
    if (fb->format == IL_FMT_RGB565) {
        uint16_t old, v;
        memcpy(&old, p, 2);
        memcpy(&v, px, 2);
        uint16_t keep = (uint16_t)((mask[0] ? 0 : 0xf800) | (mask[1] ? 0 : 0x07e0) | (mask[2] ? 0 : 0x001f));
        v = (uint16_t)((v & ~keep) | (old & keep));
        memcpy(p, &v, 2);
        return;
    }
    int where[4];
    channel_bytes(fb->format, where);
    /* px is already in the format's byte order: byte where[c] holds channel c */
    for (int c = 0; c < 4; c++)
        if (mask[c] && where[c] >= 0)
            p[where[c]] = px[where[c]];
}

void fb_write(const struct il_planes *fb, int x, int y, const uint8_t px[4], const GLboolean mask[4])
{
    if (fb->color)
        write_one(fb, address(fb, fb->color, x, y), px, mask);
    if (fb->color_also)
        write_one(fb, address(fb, fb->color_also, x, y), px, mask);
}

void fb_write_buffer(const struct il_planes *fb, void *buffer, int x, int y, const uint8_t px[4],
                     const GLboolean mask[4])
{
    write_one(fb, address(fb, buffer, x, y), px, mask);
}

void fb_load_buffer(const struct il_planes *fb, const void *buffer, int x, int y, uint8_t px[4])
{
    px[0] = px[1] = px[2] = px[3] = 0;
    memcpy(px, address(fb, buffer, x, y), (size_t)fb_bytes_per_pixel(fb->format));
}

void fb_read(const struct il_planes *fb, int x, int y, float c[4])
{
    fb_read_buffer(fb, fb->color, x, y, c);
}

void fb_read_buffer(const struct il_planes *fb, const void *buffer, int x, int y, float c[4])
{
    double d[4];
    fb_read_buffer_double(fb, buffer, x, y, d);
    for (int k = 0; k < 4; k++)
        c[k] = (float)d[k];
}

void fb_read_buffer_double(const struct il_planes *fb, const void *buffer, int x, int y, double c[4])
{
    const uint8_t *p = address(fb, buffer, x, y);
    if (fb->format == IL_FMT_RGB565) {
        uint16_t v;
        memcpy(&v, p, 2);
        c[0] = (v >> 11) / 31.0;
        c[1] = ((v >> 5) & 63) / 63.0;
        c[2] = (v & 31) / 31.0;
        c[3] = 1.0;
        return;
    }
    int where[4];
    channel_bytes(fb->format, where);
    for (int k = 0; k < 4; k++)
        c[k] = where[k] < 0 ? 1.0 : p[where[k]] / 255.0;
}

