/* pixels.c: pixel rectangles (3.6-3.7, 4.3): glPixelTransfer, glPixelZoom,
 * glDrawPixels, glCopyPixels, glBitmap; and glWindowPos (2.13, GL 1.4),
 * glRect (2.10) and glHint (5.6).
 *
 * glDrawPixels unpacks the client's image with the UNPACK modes into RGBA
 * (or depth, or stencil) values, applies the pixel transfer scale and bias,
 * then draws one zoomed rectangle of fragments per pixel at the raster
 * position. A display list keeps the unpacked image, so the unpack modes at
 * compile time apply, as 5.4 says. COLOR_INDEX images (BITMAP type
 * included) become RGBA through INDEX_SHIFT, INDEX_OFFSET and the I_TO_*
 * maps, as an RGBA context converts them (3.6.5). EXT_packed_depth_stencil's
 * DEPTH_STENCIL images (UNSIGNED_INT_24_8) and glCopyPixels(DEPTH_STENCIL)
 * write depth and stencil without fragments (ARB_framebuffer_object
 * 4.3.1): the scissor and the stencil and depth write masks apply, every
 * other test and the colour are bypassed; the depth takes DEPTH_SCALE and
 * BIAS, the index INDEX_SHIFT, INDEX_OFFSET and MAP_STENCIL. */
#include "api/api.h"

#include "api/fbo.h"
#include "api/pixelformat.h"

#include "core/math.h"
#include "core/threads.h"
#include "explain/explain.h"
#include "raster/framebuffer.h"
#include "raster/raster.h"
#include "vertex/validate.h"

#include <stdlib.h>
#include <string.h>

void select_raster_hit(struct il_context *ctx, double z);

/* ---- state ---- */

static void pixel_transfer(GLenum pname, double v)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_pixel_group *p = &ctx->s.pixel;
    switch (pname) {
    case GL_MAP_COLOR: p->map_color = v != 0.0; return;
    case GL_MAP_STENCIL: p->map_stencil = v != 0.0; return;
    case GL_INDEX_SHIFT: p->index_shift = (GLint)(v > 1e9 ? 1e9 : v < -1e9 ? -1e9 : v == v ? v : 0.0); return;
    case GL_INDEX_OFFSET: p->index_offset = (GLint)(v > 1e9 ? 1e9 : v < -1e9 ? -1e9 : v == v ? v : 0.0); return;
    case GL_RED_SCALE: p->scale[0] = (float)v; return;
    case GL_GREEN_SCALE: p->scale[1] = (float)v; return;
    case GL_BLUE_SCALE: p->scale[2] = (float)v; return;
    case GL_ALPHA_SCALE: p->scale[3] = (float)v; return;
    case GL_RED_BIAS: p->bias[0] = (float)v; return;
    case GL_GREEN_BIAS: p->bias[1] = (float)v; return;
    case GL_BLUE_BIAS: p->bias[2] = (float)v; return;
    case GL_ALPHA_BIAS: p->bias[3] = (float)v; return;
    case GL_DEPTH_SCALE: p->depth_scale = (float)v; return;
    case GL_DEPTH_BIAS: p->depth_bias = (float)v; return;
    }
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glPixelTransferf(GLenum pname, GLfloat param) { pixel_transfer(pname, param); }
void il_glPixelTransferi(GLenum pname, GLint param) { pixel_transfer(pname, param); }

void il_glPixelZoom(GLfloat x, GLfloat y)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.pixel.zoom_x = x;
    ctx->s.pixel.zoom_y = y;
}

/* ---- glPixelMap (3.6.3) ---- */

static int is_index_map(int m) { return m == 0 || m == 1; } /* I_TO_I, S_TO_S: their values are indices */
/* I_TO_I, S_TO_S and I_TO_R, G, B, A: tables an index addresses, whose
 * size must be a power of two (3.6.3) */
static int is_index_addressed(int m) { return m >= 0 && m <= 5; }

/* The map's number, or -1 */
static int map_number(GLenum map)
{
    return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A ? (int)(map - GL_PIXEL_MAP_I_TO_I) : -1;
}

/* values already converted to float; colour maps are clamped to [0, 1] */
static void pixel_map(GLenum map, GLsizei size, const GLfloat *values)
{
    IL_GET_CONTEXT();
    int m = map_number(map);
    int valid = m >= 0 && size >= 1 && size <= IL_MAX_PIXEL_MAP && !(is_index_addressed(m) && (size & (size - 1)));
    if (il_recording(ctx)) {
        /* a call that will fail when executed is recorded without reading its values */
        GLfloat *copy = NULL;
        if (values && valid && (copy = list_alloc(ctx, (size_t)size * sizeof *copy)))
            memcpy(copy, values, (size_t)size * sizeof *copy);
        union il_arg args[3] = { { .e = map }, { .i = size }, { .p = copy } };
        list_record(ctx, OP_PIXELMAP, 3, args);
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    IL_OUTSIDE_BEGIN_END();
    if (m < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!valid) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!values)
        return;
    struct il_pixel_group *p = &ctx->s.pixel;
    p->map_size[m] = size;
    for (GLsizei i = 0; i < size; i++) {
        float v = values[i];
        p->map[m][i] = is_index_map(m) ? v : v != v ? 0.0f : v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v;
    }
}

void il_glPixelMapfv(GLenum map, GLsizei size, const GLfloat *values)
{
    pixel_map(map, size, values);
}

/* integers: index maps take them as they are, colour maps as unsigned
 * fractions (table 2.9) */
static void pixel_map_integers(GLenum map, GLsizei size, const GLuint *ui, const GLushort *us)
{
    GLfloat v[IL_MAX_PIXEL_MAP];
    int m = map_number(map);
    int valid = m >= 0 && size >= 1 && size <= IL_MAX_PIXEL_MAP && !(is_index_addressed(m) && (size & (size - 1)));
    GLsizei n = valid ? size : 0; /* the values of a call that fails are not read */
    const void *src = ui ? (const void *)ui : (const void *)us;
    for (GLsizei i = 0; src && i < n; i++) {
        double x = ui ? (double)ui[i] : (double)us[i];
        v[i] = (GLfloat)(m >= 0 && is_index_map(m) ? x : x / (ui ? 4294967295.0 : 65535.0));
    }
    pixel_map(map, size, src ? v : NULL); /* an invalid size is refused before v is read */
}

void il_glPixelMapuiv(GLenum map, GLsizei size, const GLuint *values)
{
    pixel_map_integers(map, size, values, NULL);
}

void il_glPixelMapusv(GLenum map, GLsizei size, const GLushort *values)
{
    pixel_map_integers(map, size, NULL, values);
}

static const struct il_pixel_group *get_map(GLenum map, int *m)
{
    IL_GET_CONTEXT(NULL);
    IL_OUTSIDE_BEGIN_END(NULL);
    *m = map_number(map);
    if (*m < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    return &ctx->s.pixel;
}

void il_glGetPixelMapfv(GLenum map, GLfloat *values)
{
    int m;
    const struct il_pixel_group *p = get_map(map, &m);
    for (int i = 0; p && values && i < p->map_size[m]; i++)
        values[i] = p->map[m][i];
}

/* 6.1.2-like: colour entries map linearly onto the unsigned range */
static double map_entry_integer(const struct il_pixel_group *p, int m, int i, double max)
{
    double v = p->map[m][i];
    if (!is_index_map(m))
        return il_floor(il_clamp01(v) * max + 0.5);
    return v > 0.0 ? (v < max ? il_floor(v) : max) : 0.0; /* NaN: 0 */
}

void il_glGetPixelMapuiv(GLenum map, GLuint *values)
{
    int m;
    const struct il_pixel_group *p = get_map(map, &m);
    for (int i = 0; p && values && i < p->map_size[m]; i++)
        values[i] = (GLuint)map_entry_integer(p, m, i, 4294967295.0);
}

void il_glGetPixelMapusv(GLenum map, GLushort *values)
{
    int m;
    const struct il_pixel_group *p = get_map(map, &m);
    for (int i = 0; p && values && i < p->map_size[m]; i++)
        values[i] = (GLushort)map_entry_integer(p, m, i, 65535.0);
}

/* 3.6.5: colour scale and bias, then (MAP_COLOR) the R_TO_R .. A_TO_A
 * lookups at round(c * (size - 1)) of the clamped component, then the clamp */
void pixel_transfer_rgba(const struct il_context *ctx, float c[4])
{
    const struct il_pixel_group *p = &ctx->s.pixel;
    for (int k = 0; k < 4; k++) {
        double v = (double)c[k] * p->scale[k] + p->bias[k];
        if (p->map_color) {
            int m = (int)(GL_PIXEL_MAP_R_TO_R - GL_PIXEL_MAP_I_TO_I) + k;
            int i = (int)il_floor(il_clamp01(v) * (p->map_size[m] - 1) + 0.5);
            v = p->map[m][i];
        }
        c[k] = (float)il_clamp01(v);
    }
}

/* 3.6.5: MAP_STENCIL replaces an index by the S_TO_S entry it selects,
 * masked to the table's size (a power of two) */
long long pixel_map_stencil(const struct il_context *ctx, long long s)
{
    const struct il_pixel_group *p = &ctx->s.pixel;
    int m = (int)(GL_PIXEL_MAP_S_TO_S - GL_PIXEL_MAP_I_TO_I);
    return (long long)il_floor(p->map[m][s & (p->map_size[m] - 1)] + 0.5);
}

long long pixel_transfer_stencil(const struct il_context *ctx, long long s)
{
    const struct il_pixel_group *p = &ctx->s.pixel;
    s = p->index_shift >= 0 ? s << (p->index_shift & 31) : s >> ((-p->index_shift) & 31);
    s += p->index_offset;
    return p->map_stencil ? pixel_map_stencil(ctx, s) : s;
}

double pixel_transfer_depth(const struct il_context *ctx, double z)
{
    return il_clamp01(z * ctx->s.pixel.depth_scale + ctx->s.pixel.depth_bias);
}

/* ---- unpacking (3.6.4) ---- */

static int format_components(GLenum format)
{
    switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: return 1;
    default: return 0;
    }
}

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

/* One component as [0,1] (or [-1,1]) by table 2.9, or raw for indices. */
static double get_component(const unsigned char *p, GLenum type, int swap, int index)
{
    unsigned char b[4];
    int n = type_bytes(type);
    memcpy(b, p, (size_t)n);
    if (swap)
        for (int i = 0; i < n / 2; i++) { unsigned char t = b[i]; b[i] = b[n - 1 - i]; b[n - 1 - i] = t; }
    switch (type) {
    case GL_UNSIGNED_BYTE: return index ? b[0] : b[0] / 255.0;
    case GL_BYTE: { int8_t v = (int8_t)b[0]; return index ? v : (2.0 * v + 1.0) / 255.0; }
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, b, 2); return index ? v : v / 65535.0; }
    case GL_SHORT: { int16_t v; memcpy(&v, b, 2); return index ? v : (2.0 * v + 1.0) / 65535.0; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, b, 4); return index ? v : v / 4294967295.0; }
    case GL_INT: { int32_t v; memcpy(&v, b, 4); return index ? v : (2.0 * v + 1.0) / 4294967295.0; }
    default: { float v; memcpy(&v, b, 4); return v; }
    }
}

/* Unpack a client image into floats: RGBA per pixel for colour formats,
 * one value per pixel for depth and stencil. NULL if out of memory. */
static float *unpack_image(struct il_context *ctx, GLsizei w, GLsizei h, GLenum format, GLenum type,
                           const void *pixels)
{
    int nc = format_components(format), size = type_bytes(type);
    int out_c = (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) ? 1 : 4;
    float *img = malloc((size_t)w * (size_t)h * (size_t)out_c * sizeof *img + 1);
    if (!img)
        return NULL;
    if (format == GL_DEPTH_STENCIL) { /* depth and index, kept 2 a pixel (draw_image) */
        pixel_unpack_depth_stencil(&ctx->client.unpack, w, h, 1, pixels, img);
        for (size_t k = 0; k < (size_t)w * (size_t)h; k++) {
            img[2 * k] = img[4 * k];
            img[2 * k + 1] = img[4 * k + 1];
        }
        return img;
    }
    if (out_c == 4) { /* colour: every format and type of 1.2, packed ones included */
        pixel_unpack_rgba(&ctx->client.unpack, &ctx->s.pixel, w, h, 1, format, type, pixels, img);
        return img;
    }
    const struct il_pixel_store *u = &ctx->client.unpack;
    size_t group = (size_t)nc * (size_t)size;
    size_t row_pixels = u->row_length > 0 ? (size_t)u->row_length : (size_t)w;
    size_t a = (size_t)u->alignment, row_bytes = row_pixels * group;
    if ((size_t)size < a)
        row_bytes = (row_bytes + a - 1) / a * a;
    const unsigned char *base = (const unsigned char *)pixels + (size_t)u->skip_rows * row_bytes +
                                (size_t)u->skip_pixels * group;
    int swap = u->swap_bytes && size > 1, idx = format == GL_STENCIL_INDEX;
    for (GLsizei j = 0; j < h; j++)
        for (GLsizei i = 0; i < w; i++) {
            const unsigned char *p = base + (size_t)j * row_bytes + (size_t)i * group;
            float *o = img + ((size_t)j * (size_t)w + (size_t)i) * (size_t)out_c;
            double v[4];
            for (int k = 0; k < nc; k++)
                v[k] = get_component(p + (size_t)k * (size_t)size, type, swap, idx);
            switch (format) {
            case GL_RGBA: o[0] = (float)v[0]; o[1] = (float)v[1]; o[2] = (float)v[2]; o[3] = (float)v[3]; break;
            case GL_BGRA: o[0] = (float)v[2]; o[1] = (float)v[1]; o[2] = (float)v[0]; o[3] = (float)v[3]; break;
            case GL_RGB: o[0] = (float)v[0]; o[1] = (float)v[1]; o[2] = (float)v[2]; o[3] = 1; break;
            case GL_BGR: o[0] = (float)v[2]; o[1] = (float)v[1]; o[2] = (float)v[0]; o[3] = 1; break;
            case GL_RED: o[0] = (float)v[0]; o[1] = o[2] = 0; o[3] = 1; break;
            case GL_GREEN: o[1] = (float)v[0]; o[0] = o[2] = 0; o[3] = 1; break;
            case GL_BLUE: o[2] = (float)v[0]; o[0] = o[1] = 0; o[3] = 1; break;
            case GL_ALPHA: o[0] = o[1] = o[2] = 0; o[3] = (float)v[0]; break;
            case GL_LUMINANCE: o[0] = o[1] = o[2] = (float)v[0]; o[3] = 1; break;
            case GL_LUMINANCE_ALPHA: o[0] = o[1] = o[2] = (float)v[0]; o[3] = (float)v[1]; break;
            default: o[0] = (float)v[0]; break; /* depth, stencil */
            }
        }
    return img;
}

/* ---- drawing the fragments of a rectangle (3.6.5) ---- */

/* Pixel (i, j) of a w x h image covers the window rectangle from
 * (xr + zx i, yr + zy j) to (xr + zx (i+1), yr + zy (j+1)): the fragments
 * whose centres lie inside. A centre on the boundary belongs to the pixel
 * it starts, in the direction of drawing (so a negative zoom mirrors the
 * rule, as llvmpipe does). The result is [*a, *b). */
static void pixel_span(double start, double end, int64_t *a, int64_t *b)
{
    if (start <= end) { /* centres c with start <= c < end */
        *a = il_to_i64(-il_floor(-(start - 0.5)));
        *b = il_to_i64(-il_floor(-(end - 0.5)));
    } else {            /* centres c with end < c <= start */
        *a = il_to_i64(il_floor(end - 0.5)) + 1;
        *b = il_to_i64(il_floor(start - 0.5)) + 1;
    }
}

/* Floats a pixel of an unpacked image draw_image takes: RGBA 4, a depth
 * or an index 1, DEPTH_STENCIL 2 (the depth, then the index). */
static int pixel_floats(GLenum format)
{
    return format == GL_DEPTH_STENCIL ? 2 : format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX ? 1 : 4;
}

static void draw_image(struct il_context *ctx, GLsizei w, GLsizei h, GLenum format, const float *img,
                       enum il_explain_writer writer)
{
    if (ctx->explain)
        ctx->explain->writer = writer;
    struct il_current_group *cur = &ctx->s.current;
    if (!cur->raster_valid)
        return;
    if (ctx->render_mode != GL_RENDER) { /* 5.2, 5.3 */
        if (ctx->render_mode == GL_SELECT)
            select_raster_hit(ctx, cur->raster_position[2]);
        else
            feedback_raster_token(ctx, GL_DRAW_PIXEL_TOKEN);
        return;
    }
    const struct il_planes *fb = &ctx->draw_planes;
    if ((format == GL_DEPTH_COMPONENT && !fb->depth) || (format == GL_STENCIL_INDEX && !fb->stencil) ||
        (format == GL_DEPTH_STENCIL && (!fb->depth || !fb->stencil)))
        return;
    struct il_rect r = raster_bounds(ctx);
    double xr = cur->raster_position[0], yr = cur->raster_position[1];
    double zx = ctx->s.pixel.zoom_x, zy = ctx->s.pixel.zoom_y;
    float colors[2][4] = { { 0 } };
    memcpy(colors[1], cur->raster_secondary, sizeof colors[1]);
    /* 3.6.5: the fragments take the raster texture coordinates */
    struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
    validate_draw(ctx);
    if (ctx->texturing)
        raster_constant_texcoords(ctx, (const float (*)[4])cur->raster_texcoord, tc);
    for (GLsizei j = 0; j < h; j++) {
        int64_t y0, y1;
        pixel_span(yr + zy * j, yr + zy * (j + 1), &y0, &y1);
        if (y0 < r.y0) y0 = r.y0;
        if (y1 > r.y1) y1 = r.y1;
        for (GLsizei i = 0; i < w && y0 < y1; i++) {
            int64_t x0, x1;
            pixel_span(xr + zx * i, xr + zx * (i + 1), &x0, &x1);
            if (x0 < r.x0) x0 = r.x0;
            if (x1 > r.x1) x1 = r.x1;
            const float *px = img + ((size_t)j * (size_t)w + (size_t)i) * (size_t)pixel_floats(format);
            double z = cur->raster_position[2];
            if (format == GL_DEPTH_STENCIL) {
                /* ARB_framebuffer_object 4.3.1: the scissor (raster bounds), the
                 * stencil writemask and DEPTH_WRITEMASK; no other test applies;
                 * every sample of the pixel */
                uint32_t zw = fb_depth_fixed(fb, pixel_transfer_depth(ctx, px[0]));
                long long s = pixel_transfer_stencil(ctx, (long long)px[1]);
                unsigned keep = ~ctx->s.stencil.writemask & 0xffu;
                for (int k = 0; k < (fb->samples ? fb->samples : 1); k++) {
                    struct il_planes one;
                    fb_sample_planes(fb, k, &one);
                    for (int64_t y = y0; y < y1; y++)
                        for (int64_t x = x0; x < x1; x++) {
                            uint8_t *sp = &one.stencil[(size_t)y * (size_t)one.stencil_row_length + (size_t)x];
                            *sp = (uint8_t)((*sp & keep) | ((unsigned)s & 0xffu & ~keep));
                            if (ctx->s.depth.mask)
                                fb_depth_put(&one, (int)x, (int)y, zw);
                        }
                }
                continue;
            }
            if (format == GL_STENCIL_INDEX) {
                long long s = pixel_transfer_stencil(ctx, (long long)px[0]);
                unsigned keep = ~ctx->s.stencil.writemask & 0xffu; /* 4.3.1: the writemask applies */
                for (int k = 0; k < (fb->samples ? fb->samples : 1); k++) /* every sample of the pixel */
                    for (int64_t y = y0; y < y1; y++)
                        for (int64_t x = x0; x < x1; x++) {
                            uint8_t *sp = &fb->stencil[(size_t)k * fb->stencil_sample +
                                                       (size_t)y * (size_t)fb->stencil_row_length + (size_t)x];
                            *sp = (uint8_t)((*sp & keep) | ((unsigned)s & 0xffu & ~keep));
                        }
                continue;
            }
            if (format == GL_DEPTH_COMPONENT) {
                z = pixel_transfer_depth(ctx, px[0]);
                memcpy(colors[0], cur->raster_color, sizeof colors[0]);
            } else {
                memcpy(colors[0], px, sizeof colors[0]);
            }
            if (ctx->explain)
                explain_note_texturing(ctx, ctx->texturing ? colors[0] : NULL, tc);
            if (ctx->texturing)
                texture_fragment(ctx, tc, colors[0]);
            for (int64_t y = y0; y < y1; y++)
                for (int64_t x = x0; x < x1; x++)
                    fragment_write(ctx, (int)x, (int)y, z, ctx->s.current.raster_distance, colors);
        }
    }
}

/* The image, unpacked and transferred, drawn (also from display lists). */
void pixels_draw_unpacked(struct il_context *ctx, GLsizei w, GLsizei h, GLenum format, const void *image)
{
    draw_image(ctx, w, h, format, image, IL_WRITER_DRAW_PIXELS);
}

void il_glDrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const void *pixels)
{
    IL_GET_CONTEXT();
    if (w < 0 || h < 0) { /* these errors arise when compiling too (5.4) */
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    int depth_stencil = format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX;
    GLenum e = format == GL_DEPTH_STENCIL ? pixel_check_depth_stencil(type)
             : depth_stencil ? (type_bytes(type) ? 0 : type == GL_UNSIGNED_INT_24_8 ? GL_INVALID_OPERATION : GL_INVALID_ENUM)
             : pixel_check_color(format, type);
    if (e) {
        il_error(ctx, e);
        return;
    }
    if (!il_recording(ctx))
        IL_OUTSIDE_BEGIN_END();
    if (!il_recording(ctx) && fbo_draw_error(ctx))
        return;
    if (!il_recording(ctx) && ((format == GL_DEPTH_STENCIL && (!ctx->draw_planes.depth || !ctx->draw_planes.stencil)) ||
                               (format == GL_STENCIL_INDEX && !ctx->draw_planes.stencil))) {
        il_error(ctx, GL_INVALID_OPERATION); /* 4.3.1: no stencil buffer (for DEPTH_STENCIL, both are needed) */
        return;
    }
    if (!pixels || w == 0 || h == 0)
        return;
    float *img = unpack_image(ctx, w, h, format, type, pixels);
    if (!img) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    if (format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && format != GL_COLOR_INDEX &&
        format != GL_DEPTH_STENCIL)
        for (size_t k = 0; k < (size_t)w * (size_t)h; k++)
            pixel_transfer_rgba(ctx, img + 4 * k);
    GLenum kind = depth_stencil || format == GL_DEPTH_STENCIL ? format : GL_RGBA;
    union il_arg args[4] = { { .i = w }, { .i = h }, { .e = kind }, { .p = NULL } };
    if (!il_recording(ctx) ||
        !list_record_blob(ctx, OP_DRAWPIXELS, 4, args, 3, img,
                          (size_t)w * (size_t)h * (size_t)pixel_floats(kind) * sizeof(float)))
        draw_image(ctx, w, h, kind, img, IL_WRITER_DRAW_PIXELS);
    free(img);
}

void il_glCopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (w < 0 || h < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL && type != GL_DEPTH_STENCIL) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (fbo_draw_error(ctx) || fbo_read_error(ctx) || fbo_read_multisample_error(ctx))
        return;
    const struct il_planes *fb = &ctx->read_planes;
    /* EXT_packed_depth_stencil: DEPTH_STENCIL copies need depth and stencil
     * buffers in the read framebuffer and in the draw one (as Mesa) */
    int ds = type == GL_DEPTH_STENCIL;
    if ((type == GL_DEPTH && !fb->depth) || (type == GL_STENCIL && !fb->stencil) ||
        (ds && (!fb->depth || !fb->stencil || !ctx->draw_planes.depth || !ctx->draw_planes.stencil)) ||
        (type == GL_COLOR && ctx->s.pixel.read_buffer == GL_NONE)) { /* READ_BUFFER NONE */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (w == 0 || h == 0 || !ctx->s.current.raster_valid)
        return;
    int nc = type == GL_COLOR ? 4 : ds ? 2 : 1;
    size_t n = (size_t)w * (size_t)h * (size_t)nc;
    float *img = n > memory_budget() / sizeof *img ? NULL : calloc(n + 1, sizeof *img);
    if (!img) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    /* 4.3.3: read the whole rectangle first, then draw it (they may overlap);
     * pixels outside the window read as 0 */
    double zmax = fb->depth ? (double)fb_depth_max(fb) : 1.0;
    for (GLsizei j = 0; j < h; j++)
        for (GLsizei i = 0; i < w; i++) {
            long long wx = (long long)x + i, wy = (long long)y + j;
            float *o = img + ((size_t)j * (size_t)w + (size_t)i) * (size_t)nc;
            if (wx < 0 || wy < 0 || wx >= fb->width || wy >= fb->height)
                continue;
            if (type == GL_COLOR) {
                fb_read(fb, (int)wx, (int)wy, o);
                pixel_transfer_rgba(ctx, o);
            } else if (type == GL_DEPTH || ds) {
                o[0] = (float)(fb_depth_get(fb, (int)wx, (int)wy) / zmax);
                if (ds)
                    o[1] = fb->stencil[(size_t)wy * (size_t)fb->stencil_row_length + (size_t)wx];
            } else {
                o[0] = fb->stencil[(size_t)wy * (size_t)fb->stencil_row_length + (size_t)wx];
            }
        }
    draw_image(ctx, w, h,
               type == GL_COLOR ? GL_RGBA : type == GL_DEPTH ? GL_DEPTH_COMPONENT : ds ? GL_DEPTH_STENCIL : GL_STENCIL_INDEX,
               img, IL_WRITER_COPY_PIXELS);
    free(img);
}

/* ---- glBitmap (3.7) ---- */

void bitmap_draw(struct il_context *ctx, GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                 GLfloat ymove, const GLubyte *bits)
{
    struct il_current_group *cur = &ctx->s.current;
    if (!cur->raster_valid)
        return;
    if (ctx->render_mode == GL_SELECT) {
        select_raster_hit(ctx, cur->raster_position[2]);
    } else if (ctx->render_mode == GL_FEEDBACK) {
        feedback_raster_token(ctx, GL_BITMAP_TOKEN);
    } else if (bits) {
        if (ctx->explain)
            ctx->explain->writer = IL_WRITER_BITMAP;
        struct il_rect r = raster_bounds(ctx);
        int64_t x0 = il_to_i64(il_floor(cur->raster_position[0] - xorig));
        int64_t y0 = il_to_i64(il_floor(cur->raster_position[1] - yorig));
        float colors[2][4];
        memcpy(colors[0], cur->raster_color, sizeof colors[0]);
        memcpy(colors[1], cur->raster_secondary, sizeof colors[1]);
        validate_draw(ctx); /* 3.7: bitmap fragments are textured with the raster texture coordinates */
        struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
        if (ctx->texturing)
            raster_constant_texcoords(ctx, (const float (*)[4])cur->raster_texcoord, tc);
        if (ctx->explain)
            explain_note_texturing(ctx, ctx->texturing ? colors[0] : NULL, tc);
        if (ctx->texturing)
            texture_fragment(ctx, tc, colors[0]);
        size_t row = ((size_t)w + 7) / 8;
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                if (!((bits[(size_t)j * row + (size_t)i / 8] >> (7 - i % 8)) & 1))
                    continue;
                int64_t x = x0 + i, y = y0 + j;
                if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1)
                    fragment_write(ctx, (int)x, (int)y, cur->raster_position[2], cur->raster_distance, colors);
            }
    }
    cur->raster_position[0] += xmove;
    cur->raster_position[1] += ymove;
}

/* Unpack a bitmap (3.6.4 with LSB_FIRST) into rows of bytes, most
 * significant bit first, each row (w + 7) / 8 bytes. */
/* A w x h bitmap from client memory through the unpack modes (3.6.4), as
 * rows of (w + 7) / 8 bytes, MSB first; NULL on no memory. */
GLubyte *unpack_bitmap(const struct il_pixel_store *u, GLsizei w, GLsizei h, const GLubyte *src)
{
    size_t row = ((size_t)w + 7) / 8;
    GLubyte *out = calloc(row * (size_t)h + 1, 1);
    if (!out)
        return NULL;
    size_t row_bits = u->row_length > 0 ? (size_t)u->row_length : (size_t)w;
    size_t a = (size_t)u->alignment, stride = (row_bits + 7) / 8;
    stride = (stride + a - 1) / a * a;
    for (GLsizei j = 0; j < h; j++) {
        const GLubyte *s = src + ((size_t)u->skip_rows + (size_t)j) * stride;
        for (GLsizei i = 0; i < w; i++) {
            size_t bit = (size_t)u->skip_pixels + (size_t)i;
            int v = u->lsb_first ? (s[bit / 8] >> (bit % 8)) & 1 : (s[bit / 8] >> (7 - bit % 8)) & 1;
            if (v)
                out[(size_t)j * row + (size_t)i / 8] |= (GLubyte)(0x80 >> (i % 8));
        }
    }
    return out;
}

/* The inverse, into client memory through the pack modes (4.3.2): only the
 * bits of the image are written; the rest of each byte is kept. */
void pack_bitmap(const struct il_pixel_store *p, GLsizei w, GLsizei h, const GLubyte *bits, GLubyte *dst)
{
    size_t row = ((size_t)w + 7) / 8;
    size_t row_bits = p->row_length > 0 ? (size_t)p->row_length : (size_t)w;
    size_t a = (size_t)p->alignment, stride = (row_bits + 7) / 8;
    stride = (stride + a - 1) / a * a;
    for (GLsizei j = 0; j < h; j++) {
        GLubyte *d = dst + ((size_t)p->skip_rows + (size_t)j) * stride;
        for (GLsizei i = 0; i < w; i++) {
            size_t bit = (size_t)p->skip_pixels + (size_t)i;
            GLubyte m = (GLubyte)(p->lsb_first ? 1u << (bit % 8) : 0x80u >> (bit % 8));
            if ((bits[(size_t)j * row + (size_t)i / 8] >> (7 - i % 8)) & 1)
                d[bit / 8] |= m;
            else
                d[bit / 8] &= (GLubyte)~m;
        }
    }
}

void il_glBitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                                   GLfloat ymove, const GLubyte *bitmap)
{
    IL_GET_CONTEXT();
    if (w < 0 || h < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!il_recording(ctx))
        IL_OUTSIDE_BEGIN_END();
    if (!il_recording(ctx) && fbo_draw_error(ctx))
        return;
    GLubyte *bits = NULL;
    if (bitmap && w > 0 && h > 0) {
        bits = unpack_bitmap(&ctx->client.unpack, w, h, bitmap);
        if (!bits) {
            il_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
    }
    union il_arg args[7] = { { .i = w }, { .i = h }, { .f = xorig }, { .f = yorig }, { .f = xmove },
                             { .f = ymove }, { .p = NULL } };
    if (!il_recording(ctx) || !list_record_blob(ctx, OP_BITMAP, 7, args, 6, bits, ((size_t)w + 7) / 8 * (size_t)h))
        bitmap_draw(ctx, w, h, xorig, yorig, xmove, ymove, bits);
    free(bits);
}

/* ---- glWindowPos (2.13, ARB_window_pos) ---- */

static void window_pos(float x, float y, float z)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_current_group *c = &ctx->s.current;
    const struct il_viewport_group *vp = &ctx->s.viewport;
    c->raster_position[0] = x;
    c->raster_position[1] = y;
    c->raster_position[2] = (float)(vp->near_val + il_clamp01(z) * (vp->far_val - vp->near_val));
    c->raster_position[3] = 1.0f;
    c->raster_valid = GL_TRUE;
    c->raster_distance = 0.0f; /* no fog coordinate yet */
    for (int k = 0; k < 4; k++) {
        c->raster_color[k] = (float)il_clamp01(c->color[k]);
        c->raster_secondary[k] = (float)il_clamp01(c->secondary_color[k]);
    }
    memcpy(c->raster_texcoord, c->texcoord, sizeof c->texcoord); /* 2.13: unchanged */
    if (ctx->render_mode == GL_SELECT)
        select_raster_hit(ctx, c->raster_position[2]);
}

/* Every variant is glWindowPos3f, which a list compiles (commands.txt). */
void il_glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) { window_pos(x, y, z); }

#define WINDOWPOS_FUNCS(S, T)                                                                             \
    void il_glWindowPos2##S(T x, T y) { call_glWindowPos3f((float)x, (float)y, 0.0f); }                   \
    void il_glWindowPos2##S##v(const T *v) { if (v) call_glWindowPos3f((float)v[0], (float)v[1], 0.0f); } \
    void il_glWindowPos3##S##v(const T *v)                                                                \
    { if (v) call_glWindowPos3f((float)v[0], (float)v[1], (float)v[2]); }                                 \
    void il_glWindowPos2##S##ARB(T x, T y) { call_glWindowPos2##S(x, y); }                                \
    void il_glWindowPos3##S##ARB(T x, T y, T z) { call_glWindowPos3##S(x, y, z); }                        \
    void il_glWindowPos2##S##vARB(const T *v) { call_glWindowPos2##S##v(v); }                             \
    void il_glWindowPos3##S##vARB(const T *v) { call_glWindowPos3##S##v(v); }
#define WINDOWPOS_3(S, T)                                                                        \
    void il_glWindowPos3##S(T x, T y, T z) { call_glWindowPos3f((float)x, (float)y, (float)z); }

WINDOWPOS_FUNCS(s, GLshort)
WINDOWPOS_FUNCS(i, GLint)
WINDOWPOS_FUNCS(f, GLfloat)
WINDOWPOS_FUNCS(d, GLdouble)
WINDOWPOS_3(s, GLshort)
WINDOWPOS_3(i, GLint)
WINDOWPOS_3(d, GLdouble)

/* ---- glRect (2.10): a polygon of four vertices at z = 0 ---- */

static void rect(float x1, float y1, float x2, float y2)
{
    IL_GET_CONTEXT();
    if (!il_recording(ctx) && ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->whole_primitive = GL_TRUE; /* one command in a display list (see arrays.c) */
    call_glBegin(GL_POLYGON);
    call_glVertex2f(x1, y1);
    call_glVertex2f(x2, y1);
    call_glVertex2f(x2, y2);
    call_glVertex2f(x1, y2);
    call_glEnd();
    ctx->whole_primitive = GL_FALSE;
}

#define RECT_FUNCS(S, T)                                                                            \
    void il_glRect##S(T x1, T y1, T x2, T y2) { rect((float)x1, (float)y1, (float)x2, (float)y2); } \
    void il_glRect##S##v(const T *a, const T *b)                                                    \
    { if (a && b) rect((float)a[0], (float)a[1], (float)b[0], (float)b[1]); }

RECT_FUNCS(s, GLshort)
RECT_FUNCS(i, GLint)
RECT_FUNCS(f, GLfloat)
RECT_FUNCS(d, GLdouble)

/* ---- glHint (5.6): recorded; ilumina has one way of doing each ---- */

void il_glHint(GLenum target, GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_DONT_CARE && mode != GL_FASTEST && mode != GL_NICEST) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_hint_group *h = &ctx->s.hint;
    switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: h->perspective = mode; return;
    case GL_POINT_SMOOTH_HINT: h->point = mode; return;
    case GL_LINE_SMOOTH_HINT: h->line = mode; return;
    case GL_POLYGON_SMOOTH_HINT: h->polygon = mode; return;
    case GL_FOG_HINT: h->fog = mode; return;
    case GL_GENERATE_MIPMAP_HINT: h->mipmap = mode; return;
    case GL_TEXTURE_COMPRESSION_HINT: h->compression = mode; return;
    }
    il_error(ctx, GL_INVALID_ENUM);
}
