/* pixelformat.c: see pixelformat.h.
 *
 * EXT_packed_depth_stencil's DEPTH_STENCIL groups (ARB_framebuffer_object
 * 3.6.4, table 3.11's UNSIGNED_INT_24_8): one uint32_t a pixel, the depth
 * the 24 high bits (c = (2^24 - 1) d), the stencil index the 8 low; the
 * byte swap turns the whole word, the alignment pads rows of words. */
#include "api/pixelformat.h"

#include "api/api.h"
#include "core/math.h"

#include <string.h>

/* The components of a format in memory order: 0 R, 1 G, 2 B, 3 A, 4 L. */
static int format_order(GLenum format, int c[4])
{
    switch (format) {
    case GL_RED: c[0] = 0; return 1;
    case GL_GREEN: c[0] = 1; return 1;
    case GL_BLUE: c[0] = 2; return 1;
    case GL_ALPHA: c[0] = 3; return 1;
    case GL_LUMINANCE: c[0] = 4; return 1;
    case GL_LUMINANCE_ALPHA: c[0] = 4; c[1] = 3; return 2;
    case GL_RGB: c[0] = 0; c[1] = 1; c[2] = 2; return 3;
    case GL_BGR: c[0] = 2; c[1] = 1; c[2] = 0; return 3;
    case GL_RGBA: c[0] = 0; c[1] = 1; c[2] = 2; c[3] = 3; return 4;
    case GL_BGRA: c[0] = 2; c[1] = 1; c[2] = 0; c[3] = 3; return 4;
    default: return 0;
    }
}

/* A packed type (table 3.8): its size and, per component in order, the
 * lowest bit and the width. */
struct packing { int bytes, n; unsigned char shift[4], bits[4]; };

static int packed(GLenum type, struct packing *p)
{
    static const struct { GLenum t; struct packing p; } tab[] = {
        { GL_UNSIGNED_BYTE_3_3_2, { 1, 3, { 5, 2, 0 }, { 3, 3, 2 } } },
        { GL_UNSIGNED_BYTE_2_3_3_REV, { 1, 3, { 0, 3, 6 }, { 3, 3, 2 } } },
        { GL_UNSIGNED_SHORT_5_6_5, { 2, 3, { 11, 5, 0 }, { 5, 6, 5 } } },
        { GL_UNSIGNED_SHORT_5_6_5_REV, { 2, 3, { 0, 5, 11 }, { 5, 6, 5 } } },
        { GL_UNSIGNED_SHORT_4_4_4_4, { 2, 4, { 12, 8, 4, 0 }, { 4, 4, 4, 4 } } },
        { GL_UNSIGNED_SHORT_4_4_4_4_REV, { 2, 4, { 0, 4, 8, 12 }, { 4, 4, 4, 4 } } },
        { GL_UNSIGNED_SHORT_5_5_5_1, { 2, 4, { 11, 6, 1, 0 }, { 5, 5, 5, 1 } } },
        { GL_UNSIGNED_SHORT_1_5_5_5_REV, { 2, 4, { 0, 5, 10, 15 }, { 5, 5, 5, 1 } } },
        { GL_UNSIGNED_INT_8_8_8_8, { 4, 4, { 24, 16, 8, 0 }, { 8, 8, 8, 8 } } },
        { GL_UNSIGNED_INT_8_8_8_8_REV, { 4, 4, { 0, 8, 16, 24 }, { 8, 8, 8, 8 } } },
        { GL_UNSIGNED_INT_10_10_10_2, { 4, 4, { 22, 12, 2, 0 }, { 10, 10, 10, 2 } } },
        { GL_UNSIGNED_INT_2_10_10_10_REV, { 4, 4, { 0, 10, 20, 30 }, { 10, 10, 10, 2 } } },
    };
    for (unsigned i = 0; i < sizeof tab / sizeof tab[0]; i++)
        if (tab[i].t == type) {
            *p = tab[i].p;
            return 1;
        }
    return 0;
}

static int component_bytes(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
    }
}

GLenum pixel_check_color(GLenum format, GLenum type)
{
    int c[4];
    struct packing p;
    if (type == GL_UNSIGNED_INT_24_8) /* a packed type of DEPTH_STENCIL only */
        return format == GL_COLOR_INDEX || format_order(format, c) ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
    if (format == GL_COLOR_INDEX) {
        if (type == GL_BITMAP || component_bytes(type))
            return 0;
        return packed(type, &p) ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
    }
    if (type == GL_BITMAP) /* bitmaps are indices (or stencil) */
        return GL_INVALID_ENUM;
    int n = format_order(format, c);
    int known_type = component_bytes(type) || packed(type, &p);
    if (!known_type || !n)
        return GL_INVALID_ENUM;
    if (packed(type, &p) && p.n != n)
        return GL_INVALID_OPERATION;
    return 0;
}

GLenum pixel_check_depth(GLenum type)
{
    struct packing p;
    return component_bytes(type) ? 0
         : packed(type, &p) || type == GL_UNSIGNED_INT_24_8 ? GL_INVALID_OPERATION : GL_INVALID_ENUM;
}

GLenum pixel_check_depth_stencil(GLenum type)
{
    return type == GL_UNSIGNED_INT_24_8 ? 0 : GL_INVALID_ENUM;
}

GLenum pixel_check_format(GLenum format, GLenum type)
{
    switch (format) {
    case GL_DEPTH_COMPONENT: return pixel_check_depth(type);
    case GL_DEPTH_STENCIL: return pixel_check_depth_stencil(type);
    default: return pixel_check_color(format, type);
    }
}

void pixel_layout(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLenum format, GLenum type,
                  struct il_image_layout *l)
{
    int c[4];
    struct packing p;
    int n = format == GL_COLOR_INDEX || format == GL_DEPTH_COMPONENT ? 1 : format_order(format, c);
    int one_word = packed(type, &p) || type == GL_UNSIGNED_INT_24_8; /* a group is one element */
    size_t elem = type == GL_UNSIGNED_INT_24_8 ? 4 : one_word ? (size_t)p.bytes : (size_t)component_bytes(type);
    if (type == GL_BITMAP) { /* 3.6.4: rows of bits, padded to the alignment in bytes */
        size_t row_bits = st->row_length > 0 ? (size_t)st->row_length : (size_t)w;
        size_t a = (size_t)st->alignment;
        l->group = 0;
        l->row = ((row_bits + 7) / 8 + a - 1) / a * a;
        l->image = (st->image_height > 0 ? (size_t)st->image_height : (size_t)h) * l->row;
        l->skip = (size_t)st->skip_images * l->image + (size_t)st->skip_rows * l->row;
        return;
    }
    l->group = one_word ? elem : elem * (size_t)n;
    size_t row_pixels = st->row_length > 0 ? (size_t)st->row_length : (size_t)w;
    size_t a = (size_t)st->alignment;
    l->row = row_pixels * l->group;
    if (elem < a)
        l->row = (l->row + a - 1) / a * a;
    size_t rows = st->image_height > 0 ? (size_t)st->image_height : (size_t)h;
    l->image = rows * l->row;
    l->skip = (size_t)st->skip_images * l->image + (size_t)st->skip_rows * l->row +
              (size_t)st->skip_pixels * l->group;
}

static void swap(unsigned char *b, int n)
{
    for (int i = 0; i < n / 2; i++) { unsigned char t = b[i]; b[i] = b[n - 1 - i]; b[n - 1 - i] = t; }
}

/* One component of a non-packed type: as [0, 1] (or [-1, 1]) by table
 * 2.9, or (an index) as the integer it is; FLOAT as it is. */
static double load_value(const unsigned char *q, GLenum type, int sw, int normalized)
{
    unsigned char b[4] = { 0, 0, 0, 0 };
    int n = component_bytes(type);
    memcpy(b, q, (size_t)n);
    if (sw)
        swap(b, n);
    switch (type) {
    case GL_UNSIGNED_BYTE: return normalized ? b[0] / 255.0 : b[0];
    case GL_BYTE: { int8_t v = (int8_t)b[0]; return normalized ? (2.0 * v + 1.0) / 255.0 : v; }
    case GL_UNSIGNED_SHORT: { uint16_t v; memcpy(&v, b, 2); return normalized ? v / 65535.0 : v; }
    case GL_SHORT: { int16_t v; memcpy(&v, b, 2); return normalized ? (2.0 * v + 1.0) / 65535.0 : v; }
    case GL_UNSIGNED_INT: { uint32_t v; memcpy(&v, b, 4); return normalized ? v / 4294967295.0 : v; }
    case GL_INT: { int32_t v; memcpy(&v, b, 4); return normalized ? (2.0 * v + 1.0) / 4294967295.0 : v; }
    default: { float v; memcpy(&v, b, 4); return v; }
    }
}

static double load_component(const unsigned char *q, GLenum type, int sw) { return load_value(q, type, sw, 1); }

/* 3.6.5 for an index: shift and offset, then the I_TO_* lookups (the maps'
 * sizes are powers of two; the index is masked to them) */
static void index_to_rgba(const struct il_pixel_group *pm, double index, float *o)
{
    double v = il_floor(index);
    if (pm->index_shift >= 0)
        for (int k = 0; k < pm->index_shift && k < 64; k++) v *= 2.0;
    else
        for (int k = 0; k < -pm->index_shift && k < 64; k++) v *= 0.5;
    v = il_floor(v) + pm->index_offset;
    if (!(v > -9.0e15 && v < 9.0e15))
        v = 0.0;
    long long i = (long long)v;
    for (int k = 0; k < 4; k++) {
        int m = (int)(GL_PIXEL_MAP_I_TO_R - GL_PIXEL_MAP_I_TO_I) + k;
        long long size = pm->map_size[m];
        o[k] = (float)il_clamp01(pm->map[m][i & (size - 1)]);
    }
}

static double load_index(const unsigned char *q, GLenum type, int sw) { return load_value(q, type, sw, 0); }

static void unpack_index(const struct il_pixel_store *st, const struct il_pixel_group *pm, GLsizei w, GLsizei h,
                         GLsizei d, GLenum type, const void *src, float *out)
{
    struct il_image_layout l;
    pixel_layout(st, w, h, GL_COLOR_INDEX, type, &l);
    int sw = st->swap_bytes && component_bytes(type) > 1;
    const unsigned char *base = (const unsigned char *)src + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                const unsigned char *row = base + (size_t)k * l.image + (size_t)j * l.row;
                double index;
                if (type == GL_BITMAP) {
                    size_t bit = (size_t)st->skip_pixels + (size_t)i;
                    index = st->lsb_first ? (row[bit / 8] >> (bit % 8)) & 1 : (row[bit / 8] >> (7 - bit % 8)) & 1;
                } else {
                    index = load_index(row + (size_t)i * l.group, type, sw);
                }
                index_to_rgba(pm, index, out + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i));
            }
}

void pixel_unpack_rgba(const struct il_pixel_store *st, const struct il_pixel_group *pm, GLsizei w, GLsizei h,
                       GLsizei d, GLenum format, GLenum type, const void *src, float *out)
{
    if (format == GL_COLOR_INDEX) {
        unpack_index(st, pm, w, h, d, type, src, out);
        return;
    }
    int c[4];
    struct packing p;
    int n = format_order(format, c), is_packed = packed(type, &p);
    int size = is_packed ? p.bytes : component_bytes(type);
    int sw = st->swap_bytes && size > 1;
    struct il_image_layout l;
    pixel_layout(st, w, h, format, type, &l);
    const unsigned char *base = (const unsigned char *)src + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                const unsigned char *q = base + (size_t)k * l.image + (size_t)j * l.row + (size_t)i * l.group;
                double v[4];
                if (is_packed) {
                    unsigned char b[4];
                    memcpy(b, q, (size_t)size);
                    if (sw)
                        swap(b, size);
                    uint32_t e = b[0];
                    if (size == 2) { uint16_t s; memcpy(&s, b, 2); e = s; }
                    if (size == 4) memcpy(&e, b, 4);
                    for (int m = 0; m < n; m++) {
                        uint32_t max = (1u << p.bits[m]) - 1u;
                        v[m] = (double)((e >> p.shift[m]) & max) / (double)max;
                    }
                } else {
                    for (int m = 0; m < n; m++)
                        v[m] = load_component(q + (size_t)m * (size_t)size, type, sw);
                }
                float *o = out + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i);
                o[0] = o[1] = o[2] = 0.0f;
                o[3] = 1.0f;
                for (int m = 0; m < n; m++) {
                    if (c[m] == 4)
                        o[0] = o[1] = o[2] = (float)v[m];
                    else
                        o[c[m]] = (float)v[m];
                }
            }
}

void pixel_unpack_depth(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, GLenum type,
                        const void *src, float *out)
{
    struct il_image_layout l;
    pixel_layout(st, w, h, GL_DEPTH_COMPONENT, type, &l);
    int sw = st->swap_bytes && component_bytes(type) > 1;
    const unsigned char *base = (const unsigned char *)src + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                float *o = out + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i);
                o[0] = (float)load_component(base + (size_t)k * l.image + (size_t)j * l.row + (size_t)i * l.group,
                                             type, sw);
                o[1] = o[2] = o[3] = 0.0f;
            }
}

/* table 4.7: [0, 1] to an unsigned field of `bits` bits */
static uint32_t to_unsigned(double x, int bits)
{
    double max = bits >= 32 ? 4294967295.0 : (double)((1ull << bits) - 1);
    double v = il_floor(il_clamp01(x) * max + 0.5);
    return v >= max ? (uint32_t)max : (uint32_t)v;
}

static void store_component(unsigned char *q, GLenum type, double x, int sw)
{
    unsigned char b[4] = { 0, 0, 0, 0 };
    int n = component_bytes(type);
    x = il_clamp01(x);
    switch (type) {
    case GL_UNSIGNED_BYTE: b[0] = (uint8_t)to_unsigned(x, 8); break;
    case GL_BYTE: b[0] = (uint8_t)(int8_t)il_floor(x * 127.0 + 0.5); break;
    case GL_UNSIGNED_SHORT: { uint16_t s = (uint16_t)to_unsigned(x, 16); memcpy(b, &s, 2); break; }
    case GL_SHORT: { int16_t s = (int16_t)il_floor(x * 32767.0 + 0.5); memcpy(b, &s, 2); break; }
    case GL_UNSIGNED_INT: { uint32_t u = to_unsigned(x, 32); memcpy(b, &u, 4); break; }
    case GL_INT: { int32_t s = (int32_t)il_floor(x * 2147483647.0 + 0.5); memcpy(b, &s, 4); break; }
    default: { float f = (float)x; memcpy(b, &f, 4); break; }
    }
    if (sw)
        swap(b, n);
    memcpy(q, b, (size_t)n);
}

void pixel_pack_rgba(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, GLenum format,
                     GLenum type, const float *in, void *dst, int luminance_sum)
{
    int c[4];
    struct packing p;
    int n = format_order(format, c), is_packed = packed(type, &p);
    int size = is_packed ? p.bytes : component_bytes(type);
    int sw = st->swap_bytes && size > 1;
    struct il_image_layout l;
    pixel_layout(st, w, h, format, type, &l);
    unsigned char *base = (unsigned char *)dst + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                unsigned char *q = base + (size_t)k * l.image + (size_t)j * l.row + (size_t)i * l.group;
                const float *s = in + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i);
                double v[4];
                for (int m = 0; m < n; m++)
                    v[m] = c[m] < 4 ? s[c[m]]
                         : luminance_sum ? il_clamp01((double)s[0] + s[1] + s[2]) : s[0];
                if (is_packed) {
                    uint32_t e = 0;
                    for (int m = 0; m < n; m++)
                        e |= to_unsigned(v[m], p.bits[m]) << p.shift[m];
                    unsigned char b[4];
                    if (size == 1) b[0] = (uint8_t)e;
                    else if (size == 2) { uint16_t s16 = (uint16_t)e; memcpy(b, &s16, 2); }
                    else memcpy(b, &e, 4);
                    if (sw)
                        swap(b, size);
                    memcpy(q, b, (size_t)size);
                } else {
                    for (int m = 0; m < n; m++)
                        store_component(q + (size_t)m * (size_t)size, type, v[m], sw);
                }
            }
}

void pixel_unpack_depth_stencil(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, const void *src,
                                float *out)
{
    struct il_image_layout l;
    pixel_layout(st, w, h, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &l);
    const unsigned char *base = (const unsigned char *)src + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                unsigned char b[4];
                memcpy(b, base + (size_t)k * l.image + (size_t)j * l.row + (size_t)i * l.group, 4);
                if (st->swap_bytes)
                    swap(b, 4);
                uint32_t e;
                memcpy(&e, b, 4);
                float *o = out + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i);
                o[0] = (float)((e >> 8) / 16777215.0);
                o[1] = (float)(e & 0xffu);
                o[2] = 0.0f;
                o[3] = 1.0f;
            }
}

uint32_t pixel_depth_stencil_word(double depth, long long stencil)
{
    return to_unsigned(depth, 24) << 8 | (uint32_t)(stencil & 0xff);
}

void pixel_pack_depth_stencil(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, const float *in,
                              void *dst)
{
    struct il_image_layout l;
    pixel_layout(st, w, h, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &l);
    unsigned char *base = (unsigned char *)dst + l.skip;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                const float *s = in + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i);
                uint32_t e = pixel_depth_stencil_word(s[0], (long long)s[1]);
                unsigned char b[4];
                memcpy(b, &e, 4);
                if (st->swap_bytes)
                    swap(b, 4);
                memcpy(base + (size_t)k * l.image + (size_t)j * l.row + (size_t)i * l.group, b, 4);
            }
}
