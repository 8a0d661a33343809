/* readpixels.c: glPixelStore (3.6.1, 4.3.2) and glReadPixels (4.3.2), with
 * EXT_packed_depth_stencil's DEPTH_STENCIL / UNSIGNED_INT_24_8.
 *
 * Colours are read as [0,1] values from the framebuffer, then converted to
 * the requested type by table 4.7 (via 2.14.9's unsigned/signed maps) and
 * packed with the PACK_* modes. Pixels outside the framebuffer are left
 * untouched in the client's memory (4.3.2: their values are undefined). */
#include "api/api.h"

#include "api/fbo.h"
#include "api/pixelformat.h"

#include "core/math.h"
#include "raster/framebuffer.h"

#include <string.h>

static void pixel_store(GLenum pname, double v)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_pixel_store *p;
    switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_IMAGE_HEIGHT:
    case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS: case GL_PACK_SKIP_IMAGES: case GL_PACK_ALIGNMENT:
        p = &ctx->client.pack;
        break;
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH:
    case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_ROWS: case GL_UNPACK_SKIP_PIXELS:
    case GL_UNPACK_SKIP_IMAGES: case GL_UNPACK_ALIGNMENT:
        p = &ctx->client.unpack;
        break;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* 3.6.1: booleans take v != 0; integers round; ranges checked */
    GLint i = il_round_to_int(v);
    switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: p->swap_bytes = v != 0.0; return;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: p->lsb_first = v != 0.0; return;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
        if (i != 1 && i != 2 && i != 4 && i != 8) { il_error(ctx, GL_INVALID_VALUE); return; }
        p->alignment = i;
        return;
    }
    if (i < 0 || v != v) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    switch (pname) {
    case GL_PACK_ROW_LENGTH: case GL_UNPACK_ROW_LENGTH: p->row_length = i; return;
    case GL_PACK_IMAGE_HEIGHT: case GL_UNPACK_IMAGE_HEIGHT: p->image_height = i; return;
    case GL_PACK_SKIP_ROWS: case GL_UNPACK_SKIP_ROWS: p->skip_rows = i; return;
    case GL_PACK_SKIP_PIXELS: case GL_UNPACK_SKIP_PIXELS: p->skip_pixels = i; return;
    default: p->skip_images = i; return;
    }
}

void il_glPixelStoref(GLenum pname, GLfloat param) { pixel_store(pname, param); }
void il_glPixelStorei(GLenum pname, GLint param) { pixel_store(pname, (double)param); }

/* Components per pixel and which channel each is (0 R, 1 G, 2 B, 3 A,
 * 4 luminance = R + G + B, 5 depth, 6 stencil). */
static int format_layout(GLenum format, int comp[4])
{
    switch (format) {
    case GL_RGBA: comp[0] = 0; comp[1] = 1; comp[2] = 2; comp[3] = 3; return 4;
    case GL_BGRA: comp[0] = 2; comp[1] = 1; comp[2] = 0; comp[3] = 3; return 4;
    case GL_RGB: comp[0] = 0; comp[1] = 1; comp[2] = 2; return 3;
    case GL_BGR: comp[0] = 2; comp[1] = 1; comp[2] = 0; return 3;
    case GL_RED: comp[0] = 0; return 1;
    case GL_GREEN: comp[0] = 1; return 1;
    case GL_BLUE: comp[0] = 2; return 1;
    case GL_ALPHA: comp[0] = 3; return 1;
    case GL_LUMINANCE: comp[0] = 4; return 1;
    case GL_LUMINANCE_ALPHA: comp[0] = 4; comp[1] = 3; return 2;
    case GL_DEPTH_COMPONENT: comp[0] = 5; return 1;
    case GL_STENCIL_INDEX: comp[0] = 6; return 1;
    default: return 0;
    }
}

static int type_size(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

/* One component: c is a [0,1] value (colour, depth) or an index (stencil). */
static void put_component(uint8_t *dst, GLenum type, double c, int is_index, int swap)
{
    uint8_t b[4];
    int n = type_size(type);
    if (type == GL_FLOAT) {
        float f = (float)c;
        memcpy(b, &f, 4);
    } else if (is_index) { /* 4.3.2: indices are masked to the type's bits */
        uint32_t v = (uint32_t)(int64_t)c;
        if (n == 1) { b[0] = (uint8_t)v; }
        else if (n == 2) { uint16_t s = (uint16_t)v; memcpy(b, &s, 2); }
        else memcpy(b, &v, 4);
    } else {
        double x = il_clamp01(c);
        switch (type) { /* table 4.7, the inverses of table 2.9 */
        case GL_UNSIGNED_BYTE: b[0] = (uint8_t)il_floor(x * 255.0 + 0.5); break;
        case GL_BYTE: b[0] = (uint8_t)(int8_t)il_floor(x * 127.0 + 0.5); break;
        case GL_UNSIGNED_SHORT: { uint16_t s = (uint16_t)il_floor(x * 65535.0 + 0.5); memcpy(b, &s, 2); break; }
        case GL_SHORT: { int16_t s = (int16_t)il_floor(x * 32767.0 + 0.5); memcpy(b, &s, 2); break; }
        case GL_UNSIGNED_INT: {
            double v = il_floor(x * 4294967295.0 + 0.5);
            uint32_t u = v >= 4294967295.0 ? 0xffffffffu : (uint32_t)v;
            memcpy(b, &u, 4);
            break;
        }
        default: { int32_t s = (int32_t)il_floor(x * 2147483647.0 + 0.5); memcpy(b, &s, 4); break; }
        }
    }
    if (swap)
        for (int i = 0; i < n / 2; i++) { uint8_t t = b[i]; b[i] = b[n - 1 - i]; b[n - 1 - i] = t; }
    memcpy(dst, b, (size_t)n);
}

/* Colour: pixels outside the framebuffer are left as they are in the
 * client's memory, so the rectangle is packed one pixel at a time. */
static void read_color(struct il_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                       GLenum type, void *pixels)
{
    const struct il_planes *fb = &ctx->read_planes;
    struct il_image_layout l;
    pixel_layout(&ctx->client.pack, width, height, format, type, &l);
    struct il_pixel_store one = ctx->client.pack;
    one.row_length = one.image_height = one.skip_rows = one.skip_pixels = one.skip_images = 0;
    for (GLsizei j = 0; j < height; j++) {
        long long wy = (long long)y + j;
        if (wy < 0 || wy >= fb->height)
            continue;
        for (GLsizei i = 0; i < width; i++) {
            long long wx = (long long)x + i;
            if (wx < 0 || wx >= fb->width)
                continue;
            float c[4];
            fb_read(fb, (int)wx, (int)wy, c);
            pixel_transfer_rgba(ctx, c); /* 4.3.2: the transfer operations apply */
            pixel_pack_rgba(&one, 1, 1, 1, format, type, c,
                            (uint8_t *)pixels + l.skip + (size_t)j * l.row + (size_t)i * l.group, 1);
        }
    }
}

/* DEPTH_STENCIL (EXT_packed_depth_stencil 4.3.2): each pixel one
 * UNSIGNED_INT_24_8 word of its depth (depth scale and bias, clamped,
 * c = (2^24 - 1) d) and its stencil index (shift, offset, MAP_STENCIL,
 * masked to 8 bits: table 4.6); outside the framebuffer left alone. */
static void read_depth_stencil(struct il_context *ctx, GLint x, GLint y, GLsizei width, GLsizei height,
                               void *pixels)
{
    const struct il_planes *fb = &ctx->read_planes;
    const struct il_pixel_store *p = &ctx->client.pack;
    struct il_image_layout l;
    pixel_layout(p, width, height, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &l);
    double zmax = (double)fb_depth_max(fb);
    for (GLsizei j = 0; j < height; j++) {
        long long wy = (long long)y + j;
        if (wy < 0 || wy >= fb->height)
            continue;
        for (GLsizei i = 0; i < width; i++) {
            long long wx = (long long)x + i;
            if (wx < 0 || wx >= fb->width)
                continue;
            double z = pixel_transfer_depth(ctx, fb_depth_get(fb, (int)wx, (int)wy) / zmax);
            long long s = pixel_transfer_stencil(ctx, fb->stencil[(size_t)wy * (size_t)fb->stencil_row_length + (size_t)wx]);
            uint32_t e = pixel_depth_stencil_word(z, s);
            uint8_t b[4];
            memcpy(b, &e, 4);
            if (p->swap_bytes) {
                uint8_t t = b[0]; b[0] = b[3]; b[3] = t;
                t = b[1]; b[1] = b[2]; b[2] = t;
            }
            memcpy((uint8_t *)pixels + l.skip + (size_t)j * l.row + (size_t)i * l.group, b, 4);
        }
    }
}

void il_glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                       GLenum type, void *pixels)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int comp[4];
    int ncomp = format_layout(format, comp), size = type_size(type);
    int ds = format == GL_DEPTH_STENCIL;
    int color = format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX && !ds;
    GLenum e = ds ? pixel_check_depth_stencil(type)
             : color ? pixel_check_color(format, type)
             : type == GL_UNSIGNED_INT_24_8 ? GL_INVALID_OPERATION /* DEPTH_STENCIL's packed type */
             : (!ncomp || !size) ? GL_INVALID_ENUM : 0;
    if (!e && format == GL_COLOR_INDEX) /* 4.3.2: no indices to read in RGBA mode */
        e = GL_INVALID_OPERATION;
    if (e) {
        il_error(ctx, e);
        return;
    }
    if (width < 0 || height < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (fbo_read_error(ctx) || fbo_read_multisample_error(ctx))
        return;
    const struct il_planes *fb = &ctx->read_planes;
    if ((format == GL_DEPTH_COMPONENT && !fb->depth) || (format == GL_STENCIL_INDEX && !fb->stencil) ||
        (ds && (!fb->depth || !fb->stencil)) ||
        (color && ctx->s.pixel.read_buffer == GL_NONE)) { /* READ_BUFFER NONE (ARB_framebuffer_object 4.3.2) */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!pixels || width == 0 || height == 0 || !framebuffer_ready(ctx->read_fb))
        return;
    if (color) { /* read, transfer, then pack with every 1.2 format and type */
        read_color(ctx, x, y, width, height, format, type, pixels);
        return;
    }
    if (ds) {
        read_depth_stencil(ctx, x, y, width, height, pixels);
        return;
    }
    /* 4.3.2 / 3.6.1: the layout of the client's rectangle */
    const struct il_pixel_store *p = &ctx->client.pack;
    size_t group = (size_t)ncomp * (size_t)size;
    size_t row_pixels = p->row_length > 0 ? (size_t)p->row_length : (size_t)width;
    size_t a = (size_t)p->alignment, row_bytes = row_pixels * group;
    if ((size_t)size < a)
        row_bytes = (row_bytes + a - 1) / a * a;
    uint8_t *base = (uint8_t *)pixels + (size_t)p->skip_rows * row_bytes + (size_t)p->skip_pixels * group;
    int swap = p->swap_bytes && size > 1;
    double zmax = fb->depth ? (double)fb_depth_max(fb) : 1.0;
    for (GLsizei j = 0; j < height; j++) {
        long long wy = (long long)y + j;
        if (wy < 0 || wy >= fb->height)
            continue;
        uint8_t *row = base + (size_t)j * row_bytes;
        for (GLsizei i = 0; i < width; i++) {
            long long wx = (long long)x + i;
            if (wx < 0 || wx >= fb->width)
                continue;
            uint8_t *dst = row + (size_t)i * group;
            float c[4];
            if (comp[0] < 5) {
                fb_read(fb, (int)wx, (int)wy, c);
                pixel_transfer_rgba(ctx, c); /* 4.3.2: the transfer operations apply */
            }
            for (int k = 0; k < ncomp; k++) {
                double v;
                int idx = 0;
                switch (comp[k]) {
                case 4: v = il_clamp01((double)c[0] + c[1] + c[2]); break;
                case 5: v = pixel_transfer_depth(ctx, fb_depth_get(fb, (int)wx, (int)wy) / zmax); break;
                case 6: /* 4.3.2: the index arithmetic and MAP_STENCIL apply to stencil indices */
                    v = (double)pixel_transfer_stencil(ctx, fb->stencil[(size_t)wy * (size_t)fb->stencil_row_length + (size_t)wx]);
                    idx = 1;
                    break;
                default: v = c[comp[k]];
                }
                put_component(dst + (size_t)k * (size_t)size, type, v, idx, swap);
            }
        }
    }
}
