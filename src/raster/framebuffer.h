/* framebuffer.h: reading and writing the selected planes (struct
 * il_planes, state/framebuffer.h: the context's draw_planes or
 * read_planes), in the client's pixel format (OSMesa) and orientation.
 * Window y = 0 is the bottom row; with Y_UP off it is the last row in
 * memory. */
#ifndef IL_RASTER_FRAMEBUFFER_H
#define IL_RASTER_FRAMEBUFFER_H

#include "core/math.h"
#include "state/context.h"

int fb_bytes_per_pixel(enum il_pixel_format f);
/* The bits of R, G, B and A each pixel stores (0: not stored); a float
 * component counts its 32. */
void fb_channel_bits(enum il_pixel_format f, int bits[4]);
/* A colour as the buffer stores it (GL 2.1 2.14.9, 4.1.8): each component
 * clamped to [0,1], then for the unsigned normalized formats round(c * (2^m
 * - 1)) in m bits (8, 16, or 5/6/5), for the float formats the clamped
 * value itself as the nearest float. out holds fb_bytes_per_pixel bytes
 * in the format's order (the rest zero). */
void fb_pack(enum il_pixel_format f, const float c[4], uint8_t out[IL_PIXEL_BYTES_MAX]);
void fb_pack_double(enum il_pixel_format f, const double c[4], uint8_t out[IL_PIXEL_BYTES_MAX]);
void fb_write(const struct il_planes *fb, int x, int y, const uint8_t px[IL_PIXEL_BYTES_MAX], const GLboolean mask[4]);
void fb_write_span(const struct il_planes *fb, int x0, int x1, int y, const uint8_t px[IL_PIXEL_BYTES_MAX]);
/* The stored colour as [0,1] values (alpha 1 where the format has none),
 * from the planes' colour buffer (the read buffer, in read_planes) or from
 * a given one: v / (2^m - 1) for the normalized formats, the float itself
 * for the float ones, so a 16-bit or float destination is read back at its
 * own precision. */
void fb_read(const struct il_planes *fb, int x, int y, float c[4]);
void fb_read_buffer(const struct il_planes *fb, const void *buffer, int x, int y, float c[4]);
void fb_read_buffer_double(const struct il_planes *fb, const void *buffer, int x, int y, double c[4]);
/* Where pixel (x, y) of a colour buffer laid out as fb says lies. */
uint8_t *fb_address(const struct il_planes *fb, const void *buffer, int x, int y);
/* One buffer's pixel: written (masked) or loaded, as fb_pack's bytes. */
void fb_write_buffer(const struct il_planes *fb, void *buffer, int x, int y, const uint8_t px[IL_PIXEL_BYTES_MAX],
                     const GLboolean mask[4]);
void fb_load_buffer(const struct il_planes *fb, const void *buffer, int x, int y, uint8_t px[IL_PIXEL_BYTES_MAX]);
/* Whether the format's components are floats (the logic op leaves those
 * alone: fragment.c). */
int fb_is_float(enum il_pixel_format f);

/* The depth buffer, inline: every fragment tested asks them. */
static inline uint32_t fb_depth_max(const struct il_planes *fb) /* 2^bits - 1 */
{
    return fb->depth_bits >= 32 ? 0xffffffffu : (uint32_t)((1ull << fb->depth_bits) - 1);
}

static inline uint32_t fb_depth_fixed(const struct il_planes *fb, double z) /* z in [0,1] */
{
    double max = (double)fb_depth_max(fb);
    double v = il_floor(il_clamp01(z) * max + 0.5);
    return v >= max ? (uint32_t)max : (uint32_t)v;
}

static inline uint32_t fb_depth_get(const struct il_planes *fb, int x, int y)
{
    size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
    return fb->depth_bits == 16 ? ((const uint16_t *)fb->depth)[i] : ((const uint32_t *)fb->depth)[i];
}

static inline void fb_depth_put(const struct il_planes *fb, int x, int y, uint32_t z)
{
    size_t i = (size_t)y * (size_t)fb->width + (size_t)x;
    if (fb->depth_bits == 16)
        ((uint16_t *)fb->depth)[i] = (uint16_t)z;
    else
        ((uint32_t *)fb->depth)[i] = z;
}

#endif
