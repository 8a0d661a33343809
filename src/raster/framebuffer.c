/* framebuffer.c: see framebuffer.h. The conversions of GL 2.1 2.14.9
 * (table 2.9's inverse for the normalized formats) and 4.1.8. */
#include "raster/framebuffer.h"

#include "core/math.h"

#include <string.h>

/* A format's layout: bytes per component (1, 2, 4; 0 for 5/6/5), the
 * component slot each of R, G, B, A takes in a pixel (-1: not stored),
 * and the bytes of a pixel. A table by format, since every fragment
 * written asks it. */
struct layout {
    int size;
    int where[4];
    int bpp;
};

#define RGBA_ { 0, 1, 2, 3 }
#define BGRA_ { 2, 1, 0, 3 }
#define ARGB_ { 1, 2, 3, 0 }
#define RGB_ { 0, 1, 2, -1 }
#define BGR_ { 2, 1, 0, -1 }
static const struct layout layouts[] = {
    [IL_FMT_RGBA8] = { 1, RGBA_, 4 },    [IL_FMT_BGRA8] = { 1, BGRA_, 4 },    [IL_FMT_ARGB8] = { 1, ARGB_, 4 },
    [IL_FMT_RGB8] = { 1, RGB_, 3 },      [IL_FMT_BGR8] = { 1, BGR_, 3 },      [IL_FMT_RGB565] = { 0, RGB_, 2 },
    [IL_FMT_RGBA16] = { 2, RGBA_, 8 },   [IL_FMT_BGRA16] = { 2, BGRA_, 8 },   [IL_FMT_ARGB16] = { 2, ARGB_, 8 },
    [IL_FMT_RGB16] = { 2, RGB_, 6 },     [IL_FMT_BGR16] = { 2, BGR_, 6 },
    [IL_FMT_RGBA32F] = { 4, RGBA_, 16 }, [IL_FMT_BGRA32F] = { 4, BGRA_, 16 }, [IL_FMT_ARGB32F] = { 4, ARGB_, 16 },
    [IL_FMT_RGB32F] = { 4, RGB_, 12 },   [IL_FMT_BGR32F] = { 4, BGR_, 12 },
};
#undef RGBA_
#undef BGRA_
#undef ARGB_
#undef RGB_
#undef BGR_

static const struct layout *layout_of(enum il_pixel_format f) { return &layouts[f]; }

int fb_bytes_per_pixel(enum il_pixel_format f)
{
    return layout_of(f)->bpp;
}

int fb_is_float(enum il_pixel_format f)
{
    return layout_of(f)->size == 4;
}

void fb_channel_bits(enum il_pixel_format f, int bits[4])
{
    const struct layout *l = layout_of(f);
    static const int r565[4] = { 5, 6, 5, 0 };
    for (int k = 0; k < 4; k++)
        bits[k] = l->size == 0 ? r565[k] : l->where[k] < 0 ? 0 : 8 * l->size;
}

static uint32_t to_unorm(double c, int bits)
{
    double max = (double)((1u << bits) - 1);
    double x = il_floor(il_clamp01(c) * max + 0.5);
    return (uint32_t)x;
}

void fb_pack(enum il_pixel_format f, const float c[4], uint8_t out[IL_PIXEL_BYTES_MAX])
{
    const double d[4] = { c[0], c[1], c[2], c[3] };
    fb_pack_double(f, d, out);
}

void fb_pack_double(enum il_pixel_format f, const double c[4], uint8_t out[IL_PIXEL_BYTES_MAX])
{
    memset(out, 0, IL_PIXEL_BYTES_MAX);
    const struct layout l = *layout_of(f);
    if (l.size == 0) { /* 5/6/5: each component rounded to its own bits */
        uint16_t v = (uint16_t)(to_unorm(c[0], 5) << 11 | to_unorm(c[1], 6) << 5 | to_unorm(c[2], 5));
        memcpy(out, &v, 2);
        return;
    }
    for (int k = 0; k < 4; k++) {
        if (l.where[k] < 0)
            continue;
        uint8_t *p = out + l.where[k] * l.size;
        if (l.size == 1) {
            *p = (uint8_t)to_unorm(c[k], 8);
        } else if (l.size == 2) {
            uint16_t v = (uint16_t)to_unorm(c[k], 16);
            memcpy(p, &v, 2);
        } else { /* the clamped colour itself, as the nearest float */
            float v = (float)il_clamp01(c[k]);
            memcpy(p, &v, 4);
        }
    }
}

uint8_t *fb_address(const struct il_planes *fb, const void *buffer, int x, int y)
{
    int row = fb->y_up ? y : fb->height - 1 - y;
    return (uint8_t *)buffer +
           ((size_t)row * (size_t)fb->row_length + (size_t)x) * (size_t)fb_bytes_per_pixel(fb->format);
}

/* Writes go to the draw buffer and, for FRONT_AND_BACK, the other one too;
 * with DRAW_BUFFER NONE to neither. */
void fb_write_span(const struct il_planes *fb, int x0, int x1, int y, const uint8_t px[IL_PIXEL_BYTES_MAX])
{
    int bpp = fb_bytes_per_pixel(fb->format);
    void *bufs[2] = { fb->color, fb->color_also };
    for (int b = 0; b < 2 && bufs[b]; b++) {
        uint8_t *p = fb_address(fb, bufs[b], x0, y);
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

static void write_one(const struct il_planes *fb, uint8_t *p, const uint8_t px[IL_PIXEL_BYTES_MAX],
                      const GLboolean mask[4])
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
    const struct layout l = *layout_of(fb->format);
    /* px is already in the format's order: slot where[c] holds channel c */
    for (int c = 0; c < 4; c++)
        if (mask[c] && l.where[c] >= 0)
            memcpy(p + l.where[c] * l.size, px + l.where[c] * l.size, (size_t)l.size);
}

void fb_write(const struct il_planes *fb, int x, int y, const uint8_t px[IL_PIXEL_BYTES_MAX], const GLboolean mask[4])
{
    if (fb->color)
        write_one(fb, fb_address(fb, fb->color, x, y), px, mask);
    if (fb->color_also)
        write_one(fb, fb_address(fb, fb->color_also, x, y), px, mask);
}

void fb_write_buffer(const struct il_planes *fb, void *buffer, int x, int y, const uint8_t px[IL_PIXEL_BYTES_MAX],
                     const GLboolean mask[4])
{
    write_one(fb, fb_address(fb, buffer, x, y), px, mask);
}

void fb_load_buffer(const struct il_planes *fb, const void *buffer, int x, int y, uint8_t px[IL_PIXEL_BYTES_MAX])
{
    memset(px, 0, IL_PIXEL_BYTES_MAX);
    memcpy(px, fb_address(fb, buffer, x, y), (size_t)fb_bytes_per_pixel(fb->format));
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
    const uint8_t *p = fb_address(fb, buffer, x, y);
    if (fb->format == IL_FMT_RGB565) {
        uint16_t v;
        memcpy(&v, p, 2);
        c[0] = (v >> 11) / 31.0;
        c[1] = ((v >> 5) & 63) / 63.0;
        c[2] = (v & 31) / 31.0;
        c[3] = 1.0;
        return;
    }
    const struct layout l = *layout_of(fb->format);
    for (int k = 0; k < 4; k++) {
        if (l.where[k] < 0) {
            c[k] = 1.0;
            continue;
        }
        const uint8_t *q = p + l.where[k] * l.size;
        if (l.size == 1) {
            c[k] = *q / 255.0;
        } else if (l.size == 2) {
            uint16_t v;
            memcpy(&v, q, 2);
            c[k] = v / 65535.0;
        } else {
            float v;
            memcpy(&v, q, 4);
            c[k] = v;
        }
    }
}
