/* texture_image.c: texture images (3.8.1-3.8.3; GENERATE_MIPMAP, 3.8.8;
 * glGetTexImage, 6.1.4).
 *
 * Images are kept as RGBA8 after table 3.15's expansion, whatever the
 * internal format asked for: the GL chooses the resolution (3.8.1), and
 * glGetTexLevelParameter reports 8 bits for each component the base format
 * has. Every GL 1.1 internal format is accepted, with the 1.3 generic
 * compressed formats as uncompressed storage (no compressed formats are
 * listed, so glCompressedTexImage refuses every one). Images are specified
 * from every 1.2 client format and type (pixelformat.c), after the pixel
 * transfer operations of 3.6.5 (COLOR_INDEX images through the I_TO_*
 * maps).
 *
 * Depth images keep a 32-bit fixed-point depth in each texel's four bytes.
 * EXT_packed_depth_stencil's DEPTH_STENCIL images (DEPTH_STENCIL and
 * DEPTH24_STENCIL8, 1D and 2D like depth textures, ARB_framebuffer_object
 * 3.8.1) keep a 24-bit depth there (the low 24 bits of the word: a 24-bit
 * depth plane, which the rasterizer writes in place when the image is a
 * framebuffer attachment) and their stencil indices in il_teximage.stencil,
 * one byte a texel in the same order (a stencil plane). So a depth-only
 * pass into a depth-stencil texture and the depth sampling of it touch the
 * words alone, as for a depth texture. In the unpacked form every image
 * takes (4 floats a texel, also in display lists) a depth-stencil group is
 * the depth in [0] and the stencil index in [1] (pixelformat.h); DEPTH_STENCIL
 * and DEPTH_COMPONENT client images each fill either depth base format
 * (a stencil not given is 0), and glGetTexImage returns either from a
 * depth-stencil image. */
#include "api/api.h"

#include "api/fbo.h"
#include "api/lists.h"
#include "api/pixelformat.h"
#include "api/texture.h"
#include "core/math.h"
#include "raster/framebuffer.h"

#include <stdlib.h>
#include <string.h>

/* ---- image targets ---- */

/* An image target of glTexImage*D (dims 1, 2, 3) and glGetTexLevelParameter
 * (dims 0: any): the target's IL_TEX_*, the cube face and whether it is a
 * proxy; -1 if not accepted. */
int texture_image_target(GLenum target, int dims, int *face, int *proxy)
{
    *face = 0;
    *proxy = 0;
    int t = -1, d = 0;
    switch (target) {
    case GL_TEXTURE_1D: t = IL_TEX_1D; d = 1; break;
    case GL_PROXY_TEXTURE_1D: t = IL_TEX_1D; d = 1; *proxy = 1; break;
    case GL_TEXTURE_2D: t = IL_TEX_2D; d = 2; break;
    case GL_PROXY_TEXTURE_2D: t = IL_TEX_2D; d = 2; *proxy = 1; break;
    case GL_TEXTURE_3D: t = IL_TEX_3D; d = 3; break;
    case GL_PROXY_TEXTURE_3D: t = IL_TEX_3D; d = 3; *proxy = 1; break;
    case GL_PROXY_TEXTURE_CUBE_MAP: t = IL_TEX_CUBE; d = 2; *proxy = 1; break;
    default:
        if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
            t = IL_TEX_CUBE;
            d = 2;
            *face = (int)(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
        }
    }
    if (t < 0 || (dims && d != dims))
        return -1;
    return t;
}

struct il_teximage *texture_image_of(struct il_context *ctx, int t, int face, int proxy, int level)
{
    struct il_texobj *o = proxy ? &ctx->proxy[t] : ctx->bound[ctx->s.texture.active][t];
    return &o->image[face][level];
}

/* ---- internal formats (tables 3.16, 3.17) ---- */

GLenum texture_base_format(GLenum internal)
{
    switch (internal) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: case GL_COMPRESSED_ALPHA:
        return GL_ALPHA;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12:
    case GL_LUMINANCE16: case GL_COMPRESSED_LUMINANCE:
    case GL_SLUMINANCE: case GL_SLUMINANCE8: case GL_COMPRESSED_SLUMINANCE: /* EXT_texture_sRGB */
        return GL_LUMINANCE;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8: case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16: case GL_COMPRESSED_LUMINANCE_ALPHA:
    case GL_SLUMINANCE_ALPHA: case GL_SLUMINANCE8_ALPHA8: case GL_COMPRESSED_SLUMINANCE_ALPHA:
        return GL_LUMINANCE_ALPHA;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
        return GL_INTENSITY;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10:
    case GL_RGB12: case GL_RGB16: case GL_COMPRESSED_RGB:
    case GL_SRGB: case GL_SRGB8: case GL_COMPRESSED_SRGB:
        return GL_RGB;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16: case GL_COMPRESSED_RGBA:
    case GL_SRGB_ALPHA: case GL_SRGB8_ALPHA8: case GL_COMPRESSED_SRGB_ALPHA:
        return GL_RGBA;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT16: case GL_DEPTH_COMPONENT24: case GL_DEPTH_COMPONENT32:
        return GL_DEPTH_COMPONENT; /* GL 1.4 */
    case GL_DEPTH_STENCIL: case GL_DEPTH24_STENCIL8:
        return GL_DEPTH_STENCIL; /* EXT_packed_depth_stencil */
    default:
        return 0;
    }
}

static uint8_t unorm8(double v) { return (uint8_t)il_floor(il_clamp01(v) * 255.0 + 0.5); }

/* A [0, 1] depth as an unsigned word of the image's depth resolution. */
static uint32_t depth_word(GLenum base, double z)
{
    double max = texture_depth_max(base);
    double v = il_floor(il_clamp01(z) * max + 0.5);
    return v >= max ? (uint32_t)max : (uint32_t)v;
}

/* 3.8.1, table 3.15: an RGBA colour as the base format keeps it, expanded
 * back to RGBA the way the texture environments read it. A depth-stencil
 * pixel group is c[0] the depth, c[1] the stencil index (pixelformat.h). */
static void texel_store(GLenum base, const float c[4], uint8_t *t, uint8_t *stencil)
{
    switch (base) {
    case GL_DEPTH_STENCIL: { /* the depth in 24 bits; the index masked to 8 (3.8.1) */
        uint32_t z = depth_word(base, c[0]);
        memcpy(t, &z, 4);
        *stencil = (uint8_t)((long long)c[1] & 0xff);
        break;
    }
    case GL_ALPHA: t[0] = t[1] = t[2] = 0; t[3] = unorm8(c[3]); break;
    case GL_LUMINANCE: t[0] = t[1] = t[2] = unorm8(c[0]); t[3] = 255; break;
    case GL_LUMINANCE_ALPHA: t[0] = t[1] = t[2] = unorm8(c[0]); t[3] = unorm8(c[3]); break;
    case GL_INTENSITY: t[0] = t[1] = t[2] = t[3] = unorm8(c[0]); break;
    case GL_RGB: t[0] = unorm8(c[0]); t[1] = unorm8(c[1]); t[2] = unorm8(c[2]); t[3] = 255; break;
    case GL_DEPTH_COMPONENT: { /* the depth in R, as 32-bit fixed point in all four bytes */
        double v = il_floor(il_clamp01(c[0]) * 4294967295.0 + 0.5);
        uint32_t z = v >= 4294967295.0 ? 0xffffffffu : (uint32_t)v;
        memcpy(t, &z, 4);
        break;
    }
    default: t[0] = unorm8(c[0]); t[1] = unorm8(c[1]); t[2] = unorm8(c[2]); t[3] = unorm8(c[3]); break;
    }
}

/* Texel i of an image (texels and, for DEPTH_STENCIL, stencil) */
static void texel_put(struct il_teximage *im, size_t i, const float c[4])
{
    uint8_t none;
    texel_store(im->base, c, im->texels + 4 * i, im->stencil ? im->stencil + i : &none);
}

/* 6.1.4: a texel as glGetTexImage returns it (table 6.x: L and I in R; a
 * depth in R, with a depth-stencil texel's index in G) */
static void texel_load(GLenum base, const uint8_t *t, const uint8_t *stencil, float c[4])
{
    if (texture_base_is_depth(base)) {
        uint32_t z;
        memcpy(&z, t, 4);
        c[0] = (float)(z / texture_depth_max(base));
        c[1] = stencil ? (float)*stencil : 0.0f;
        c[2] = 0.0f;
        c[3] = 1.0f;
        return;
    }
    for (int k = 0; k < 4; k++)
        c[k] = (float)(t[k] / 255.0);
    switch (base) {
    case GL_ALPHA: c[0] = c[1] = c[2] = 0.0f; break;
    case GL_LUMINANCE: case GL_INTENSITY: c[1] = c[2] = 0.0f; c[3] = 1.0f; break;
    case GL_LUMINANCE_ALPHA: c[1] = c[2] = 0.0f; break;
    case GL_RGB: c[3] = 1.0f; break;
    default: break;
    }
}

/* ---- image specification ---- */

void texture_image_clear(struct il_teximage *im)
{
    free(im->texels);
    free(im->stencil);
    memset(im, 0, sizeof *im);
    im->internal_format = 1;
}

/* 3.8.1 with ARB_texture_non_power_of_two (GL 2.0's rule): the size of
 * each dimension, border included, is any w_t + 2 border with 1 <= w_t <=
 * max; GL 1.5 asked w_t to be a power of two. 0 is an empty image. */
static int size_ok(GLsizei s, GLint border, int max)
{
    long long inner = (long long)s - 2LL * border;
    return s >= 0 && (s == 0 || (inner >= 1 && inner <= max));
}

static int max_size(int t)
{
    return t == IL_TEX_3D ? IL_MAX_3D_TEXTURE_SIZE : t == IL_TEX_CUBE ? IL_MAX_CUBE_MAP_SIZE : IL_MAX_TEXTURE_SIZE;
}

/* Checks shared by glTexImage and glCopyTexImage; 0 or the error. */
static GLenum check_image(int t, GLint level, GLint internal, GLsizei w, GLsizei h, GLsizei d, GLint border,
                          int dims, int copy)
{
    if (level < 0 || level >= texture_max_levels(t))
        return GL_INVALID_VALUE;
    if (!texture_base_format((GLenum)internal) || (copy && internal >= 1 && internal <= 4))
        return GL_INVALID_VALUE;
    if (border != 0 && border != 1)
        return GL_INVALID_VALUE;
    int m = max_size(t);
    if (!size_ok(w, border, m) || (dims >= 2 && !size_ok(h, border, m)) || (dims >= 3 && !size_ok(d, border, m)))
        return GL_INVALID_VALUE;
    if (t == IL_TEX_CUBE && w != h) /* 3.8.1: cube faces are square */
        return GL_INVALID_VALUE;
    if (texture_base_is_depth(texture_base_format((GLenum)internal)) && t != IL_TEX_1D && t != IL_TEX_2D)
        return GL_INVALID_OPERATION; /* 3.8.1: depth and depth-stencil textures are 1D or 2D */
    return 0;
}

/* Would a level-`level` image of this size fit the implementation? (the
 * proxy answer, 3.8.1): each dimension within the maximum for the level. */
static int image_fits(int t, GLint level, GLsizei w, GLsizei h, GLsizei d, GLint border)
{
    long long m = (long long)max_size(t) >> level;
    if (m < 1)
        m = 1;
    return (long long)w - 2 * border <= m && (long long)h - 2 * border <= m && (long long)d - 2 * border <= m;
}

/* Define image (level, face) of the bound (or proxy) object from RGBA
 * floats (NULL: contents undefined, ilumina zeroes them). */
static void define_image(struct il_context *ctx, int t, int face, int proxy, GLint level, GLint internal,
                         GLsizei w, GLsizei h, GLsizei d, GLint border, const float *rgba)
{
    struct il_teximage *im = texture_image_of(ctx, t, face, proxy, level);
    if (proxy) {
        texture_image_clear(im);
        if (image_fits(t, level, w, h, d, border)) {
            im->width = w; im->height = h; im->depth = d;
            im->border = border;
            im->internal_format = (GLenum)internal;
            im->base = texture_base_format((GLenum)internal);
        }
        return;
    }
    size_t n = (size_t)w * (size_t)h * (size_t)d;
    GLenum base = texture_base_format((GLenum)internal);
    uint8_t *texels = NULL, *stencil = NULL;
    if (n) {
        texels = calloc(n, 4);
        stencil = base == GL_DEPTH_STENCIL ? calloc(n, 1) : NULL;
        if (!texels || (base == GL_DEPTH_STENCIL && !stencil)) {
            free(texels);
            free(stencil);
            il_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
    }
    texture_image_clear(im);
    im->width = n ? w : 0; im->height = n ? h : 0; im->depth = n ? d : 0;
    im->border = border;
    im->internal_format = (GLenum)internal;
    im->base = base;
    im->texels = texels;
    im->stencil = stencil;
    if (rgba)
        for (size_t i = 0; i < n; i++)
            texel_put(im, i, rgba + 4 * i);
    fbo_texture_changed(ctx); /* the image may be attached to a bound framebuffer */
}

/* ---- GENERATE_MIPMAP (GL 1.4, 3.8.8) ---- */

/* Along one axis: the 1 or 2 texels (bordered indices) of a level of inner
 * size n that a texel (bordered index i) of the next level covers. The
 * border keeps to the border, halved along the edge with the rest. A
 * level of odd size n > 1 has floor(n / 2) texels below it (3.8.8), each
 * the box of texels 2k and 2k + 1: the last texel of the row is left out,
 * as Mesa leaves it (the spec lets the filter be any). */
static int parents(int i, int b, int n, int half, int out[2])
{
    if (b && (i == 0 || i == half + 1)) {
        out[0] = i == 0 ? 0 : n + 1;
        return 1;
    }
    int k = i - b; /* inner index */
    if (n == 1) {
        out[0] = b;
        return 1;
    }
    out[0] = b + 2 * k;
    out[1] = b + 2 * k + 1;
    return 2;
}

/* Levels base + 1 ... down to 1x1 from the base level of one face, each the
 * 2x2 (2x2x2) box filter of the one above, with its format and border. A
 * depth texel is one word (32- or 24-bit fixed point), averaged as the
 * number it is; a stencil index (DEPTH_STENCIL) is no value to average:
 * each texel takes its first parent's (GL 3.0 3.8.8 asks for no particular
 * filter). */
static void generate_mipmaps(struct il_context *ctx, struct il_texobj *o, int t, int face)
{
    int base = o->p.base_level, nlev = texture_max_levels(t);
    for (int level = base; level + 1 < nlev; level++) {
        const struct il_teximage *src = &o->image[face][level];
        int b = src->border;
        int w = src->width - 2 * b, h = t >= IL_TEX_2D ? src->height - 2 * b : 1;
        int d = t == IL_TEX_3D ? src->depth - 2 * b : 1;
        if (!src->texels || (w <= 1 && h <= 1 && d <= 1))
            return;
        int w2 = w > 1 ? w / 2 : 1, h2 = h > 1 ? h / 2 : 1, d2 = d > 1 ? d / 2 : 1;
        int bh = t >= IL_TEX_2D ? b : 0, bd = t == IL_TEX_3D ? b : 0;
        int W = w2 + 2 * b, H = h2 + 2 * bh, D = d2 + 2 * bd;
        int depth = texture_base_is_depth(src->base);
        uint8_t *texels = malloc((size_t)W * (size_t)H * (size_t)D * 4);
        uint8_t *stencil = src->stencil ? malloc((size_t)W * (size_t)H * (size_t)D) : NULL;
        if (!texels || (src->stencil && !stencil)) {
            free(texels);
            free(stencil);
            il_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        for (int k = 0; k < D; k++)
            for (int j = 0; j < H; j++)
                for (int i = 0; i < W; i++) {
                    int pi[2], pj[2] = { 0, 0 }, pk[2] = { 0, 0 };
                    int ni = parents(i, b, w, w2, pi);
                    int nj = t >= IL_TEX_2D ? parents(j, bh, h, h2, pj) : 1;
                    int nk = t == IL_TEX_3D ? parents(k, bd, d, d2, pk) : 1;
                    double sum[4] = { 0, 0, 0, 0 };
                    for (int c = 0; c < nk; c++)
                        for (int bb = 0; bb < nj; bb++)
                            for (int a = 0; a < ni; a++) {
                                const uint8_t *s = src->texels + 4 * (((size_t)pk[c] * (size_t)src->height + (size_t)pj[bb]) *
                                                                      (size_t)src->width + (size_t)pi[a]);
                                if (depth) {
                                    uint32_t z;
                                    memcpy(&z, s, 4);
                                    sum[0] += z;
                                    continue;
                                }
                                for (int q = 0; q < 4; q++) sum[q] += s[q];
                            }
                    size_t at = ((size_t)k * (size_t)H + (size_t)j) * (size_t)W + (size_t)i;
                    uint8_t *o8 = texels + 4 * at;
                    int n = ni * nj * nk;
                    if (depth) {
                        double z = il_floor(sum[0] / n + 0.5);
                        uint32_t zw = z >= texture_depth_max(src->base) ? (uint32_t)texture_depth_max(src->base)
                                                                          : (uint32_t)z;
                        memcpy(o8, &zw, 4);
                        if (stencil)
                            stencil[at] = src->stencil[((size_t)pk[0] * (size_t)src->height + (size_t)pj[0]) *
                                                       (size_t)src->width + (size_t)pi[0]];
                        continue;
                    }
                    for (int q = 0; q < 4; q++) o8[q] = (uint8_t)il_floor(sum[q] / n + 0.5);
                }
        struct il_teximage *dst = &o->image[face][level + 1];
        GLenum internal = src->internal_format, basefmt = src->base;
        texture_image_clear(dst);
        dst->width = W; dst->height = H; dst->depth = D;
        dst->border = b;
        dst->internal_format = internal;
        dst->base = basefmt;
        dst->texels = texels;
        dst->stencil = stencil;
        fbo_texture_changed(ctx);
    }
}

/* After an image of the bound object changed: regenerate its mipmaps if it
 * is the base level and GENERATE_MIPMAP is on. */
static void image_changed(struct il_context *ctx, int t, int face, GLint level)
{
    struct il_texobj *o = ctx->bound[ctx->s.texture.active][t];
    if (o->p.generate_mipmap && level == o->p.base_level)
        generate_mipmaps(ctx, o, t, face);
}

/* glGenerateMipmap (EXT_framebuffer_object; GL 3.0 3.8.8): the levels
 * below the base of the bound object's every face, as GENERATE_MIPMAP
 * makes them; a cube map's six base images must agree (cube complete).
 * A base level with no image was "not specified with" a colour format
 * (GL 3.0 3.8.8, ARB_framebuffer_object): GL_INVALID_OPERATION, as Mesa
 * gives; EXT_framebuffer_object names no error for it. */
void il_glGenerateMipmap(GLenum target)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int t = texture_target_index(target);
    if (t < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_texobj *o = ctx->bound[ctx->s.texture.active][t];
    int faces = t == IL_TEX_CUBE ? 6 : 1, base = o->p.base_level;
    if (base >= texture_max_levels(t) || !o->image[0][base].texels) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (t == IL_TEX_CUBE) {
        const struct il_teximage *a = &o->image[0][base];
        for (int f = 0; f < 6; f++) {
            const struct il_teximage *b = &o->image[f][base];
            if (!b->texels || b->width != a->width || b->height != a->height || b->width != b->height ||
                b->internal_format != a->internal_format || b->border != a->border) {
                il_error(ctx, GL_INVALID_OPERATION);
                return;
            }
        }
    }
    for (int f = 0; f < faces; f++)
        generate_mipmaps(ctx, o, t, f);
}

/* ---- glTexImage (3.8.1) ---- */

/* Unpack the client's image and apply the pixel transfer operations;
 * NULL with *oom set if memory ran out, NULL if pixels is NULL. */
static float *unpack(struct il_context *ctx, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                     const void *pixels, int *oom)
{
    *oom = 0;
    size_t n = (size_t)w * (size_t)h * (size_t)d;
    if (!pixels || !n)
        return NULL;
    float *img = malloc(n * 4 * sizeof *img);
    if (!img) {
        *oom = 1;
        return NULL;
    }
    if (format == GL_DEPTH_COMPONENT) { /* 3.6.5: depth scale and bias, clamped */
        pixel_unpack_depth(&ctx->client.unpack, w, h, d, type, pixels, img);
        for (size_t i = 0; i < n; i++)
            img[4 * i] = (float)pixel_transfer_depth(ctx, img[4 * i]);
        return img;
    }
    if (format == GL_DEPTH_STENCIL) { /* the depth as above; the index shifted, offset, mapped */
        pixel_unpack_depth_stencil(&ctx->client.unpack, w, h, d, pixels, img);
        for (size_t i = 0; i < n; i++) {
            img[4 * i] = (float)pixel_transfer_depth(ctx, img[4 * i]);
            img[4 * i + 1] = (float)(pixel_transfer_stencil(ctx, (long long)img[4 * i + 1]) & 0xff);
        }
        return img;
    }
    pixel_unpack_rgba(&ctx->client.unpack, &ctx->s.pixel, w, h, d, format, type, pixels, img);
    for (size_t i = 0; format != GL_COLOR_INDEX && i < n; i++) /* an index has had its own */
        pixel_transfer_rgba(ctx, img + 4 * i);
    return img;
}

/* The client-side half of glTexImage and glTexSubImage: the format's and
 * size's errors, then the image unpacked (NULL for a NULL pointer). 0
 * with the error recorded if there is none to draw. target_error is the
 * command's own error (its target, level, size or region), which a
 * command executed at once raises before anything of the client's image
 * is read: a size the image does not have is never unpacked. */
static int unpack_checked(struct il_context *ctx, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                          const void *pixels, float **img, GLenum target_error)
{
    *img = NULL;
    GLenum e = pixel_check_format(format, type);
    if (!e)
        e = target_error;
    if (e) {
        il_error(ctx, e);
        return 0;
    }
    if (w < 0 || h < 0 || d < 0 || w > IL_MAX_TEXTURE_SIZE + 2 || h > IL_MAX_TEXTURE_SIZE + 2 ||
        d > IL_MAX_TEXTURE_SIZE + 2) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    int oom;
    *img = unpack(ctx, w, h, d, format, type, pixels, &oom);
    if (oom) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return 0;
    }
    return 1;
}

/* glTexImage from an unpacked image (also from display lists): the
 * target's, level's, format's and size's errors, then the image. */
void texture_image_unpacked(struct il_context *ctx, int dims, GLenum target, GLint level, GLint internal,
                            GLsizei w, GLsizei h, GLsizei d, GLint border, const float *rgba)
{
    int face, proxy, t = texture_image_target(target, dims, &face, &proxy);
    if (t < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLenum e = check_image(t, level, internal, w, h, d, border, dims, 0);
    if (e) {
        il_error(ctx, e);
        return;
    }
    define_image(ctx, t, face, proxy, level, internal, w, h, d, border, rgba);
    if (!proxy)
        image_changed(ctx, t, face, level);
}

/* The client's image is unpacked when the command is given, also into a
 * display list (5.4); every other error arises when it executes. Proxy
 * commands are not compiled. */
static void tex_image(int dims, GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLsizei d,
                      GLint border, GLenum format, GLenum type, const void *pixels)
{
    IL_GET_CONTEXT();
    int face, proxy;
    int compile = il_recording(ctx) && texture_image_target(target, dims, &face, &proxy) >= 0 && !proxy;
    if (!compile)
        IL_OUTSIDE_BEGIN_END();
    /* GL 1.4: depth images for depth formats only, and the other way round;
     * DEPTH_STENCIL counts as depth on both sides (EXT_packed_depth_stencil
     * 3.8.1: either depth format fills either depth base format) */
    GLenum base = texture_base_format((GLenum)internal);
    if (base && texture_base_is_depth(base) != texture_base_is_depth(format) && !pixel_check_format(format, type)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    GLenum te = 0;
    if (!compile) {
        int t = texture_image_target(target, dims, &face, &proxy);
        te = t < 0 ? GL_INVALID_ENUM : check_image(t, level, internal, w, h, d, border, dims, 0);
    }
    float *img;
    if (!unpack_checked(ctx, w, h, d, format, type, pixels, &img, te))
        return;
    union il_arg args[9] = { { .e = target }, { .i = level }, { .i = internal }, { .i = w }, { .i = h },
                             { .i = d }, { .i = border }, { .p = NULL }, { .i = dims } };
    if (!compile || !list_record_blob(ctx, OP_TEXIMAGE, 9, args, 7, img, (size_t)w * (size_t)h * (size_t)d * 4 * sizeof(float)))
        texture_image_unpacked(ctx, dims, target, level, internal, w, h, d, border, img);
    free(img);
}

void il_glTexImage1D(GLenum target, GLint level, GLint internal, GLsizei w, GLint border,
                                       GLenum format, GLenum type, const void *pixels)
{ tex_image(1, target, level, internal, w, 1, 1, border, format, type, pixels); }

void il_glTexImage2D(GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h,
                                       GLint border, GLenum format, GLenum type, const void *pixels)
{ tex_image(2, target, level, internal, w, h, 1, border, format, type, pixels); }

void il_glTexImage3D(GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h,
                                       GLsizei d, GLint border, GLenum format, GLenum type, const void *pixels)
{ tex_image(3, target, level, internal, w, h, d, border, format, type, pixels); }

void il_glTexImage3DEXT(GLenum target, GLint level, GLenum internal, GLsizei w, GLsizei h,
                                          GLsizei d, GLint border, GLenum format, GLenum type, const void *pixels)
{ tex_image(3, target, level, (GLint)internal, w, h, d, border, format, type, pixels); }

/* ---- sub-images (3.8.2) ---- */

/* Store RGBA floats into the region of an image. */
/* (A 1D image has height 1 and a 2D one depth 1, border or not; in the
 * dimensions a target has, a border makes the size at least 3.) */
static void store_region(struct il_teximage *im, GLint x, GLint y, GLint z, GLsizei w, GLsizei h, GLsizei d,
                         const float *rgba)
{
    int b = im->border;
    for (GLsizei k = 0; k < d; k++)
        for (GLsizei j = 0; j < h; j++)
            for (GLsizei i = 0; i < w; i++) {
                size_t at = (((size_t)(z + k + (im->depth > 1 ? b : 0)) * (size_t)im->height +
                              (size_t)(y + j + (im->height > 1 ? b : 0))) * (size_t)im->width +
                             (size_t)(x + i + b));
                texel_put(im, at, rgba + 4 * (((size_t)k * (size_t)h + (size_t)j) * (size_t)w + (size_t)i));
            }
}

/* 3.8.2: the region must lie inside the image, border included */
static GLenum check_region(const struct il_teximage *im, int dims, GLint x, GLint y, GLint z, GLsizei w,
                           GLsizei h, GLsizei d)
{
    long long b = im->border;
    if (w < 0 || h < 0 || d < 0)
        return GL_INVALID_VALUE;
    if (x < -b || (long long)x + w > im->width - b)
        return GL_INVALID_VALUE;
    if (dims >= 2 && (y < -b || (long long)y + h > im->height - b))
        return GL_INVALID_VALUE;
    if (dims >= 3 && (z < -b || (long long)z + d > im->depth - b))
        return GL_INVALID_VALUE;
    return 0;
}

/* The image a sub-image command names, with its errors (0 or error). */
static GLenum sub_target(struct il_context *ctx, int dims, GLenum target, GLint level, int *t, int *face,
                         struct il_teximage **im)
{
    int proxy;
    *t = texture_image_target(target, dims, face, &proxy);
    if (*t < 0 || proxy)
        return GL_INVALID_ENUM;
    if (level < 0 || level >= texture_max_levels(*t))
        return GL_INVALID_VALUE;
    *im = texture_image_of(ctx, *t, *face, 0, level);
    if (!(*im)->width && !(*im)->base) /* never specified */
        return GL_INVALID_OPERATION;
    return 0;
}

/* glTexSubImage from an unpacked image (also from display lists) */
void texture_subimage_unpacked(struct il_context *ctx, int dims, GLenum target, GLint level, GLint x, GLint y,
                               GLint z, GLsizei w, GLsizei h, GLsizei d, const float *rgba)
{
    int t, face;
    struct il_teximage *im;
    GLenum e = sub_target(ctx, dims, target, level, &t, &face, &im);
    if (!e)
        e = check_region(im, dims, x, y, z, w, h, d);
    if (e) {
        il_error(ctx, e);
        return;
    }
    if (im->texels && rgba) {
        store_region(im, x, y, z, w, h, d, rgba);
        image_changed(ctx, t, face, level);
    }
}

static void tex_subimage(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                         GLsizei d, GLenum format, GLenum type, const void *pixels)
{
    IL_GET_CONTEXT();
    int compile = il_recording(ctx);
    if (!compile)
        IL_OUTSIDE_BEGIN_END();
    GLenum te = 0;
    if (!compile) { /* the image's kind must be the format's (GL 1.4) */
        int t, face;
        struct il_teximage *im;
        GLenum fe = pixel_check_format(format, type);
        te = sub_target(ctx, dims, target, level, &t, &face, &im);
        if (!fe && !te && texture_base_is_depth(im->base) != texture_base_is_depth(format)) {
            il_error(ctx, GL_INVALID_OPERATION);
            return;
        }
        if (!te)
            te = check_region(im, dims, x, y, z, w, h, d);
    }
    float *img;
    if (!unpack_checked(ctx, w, h, d, format, type, pixels, &img, te))
        return;
    union il_arg args[10] = { { .e = target }, { .i = level }, { .i = x }, { .i = y }, { .i = z },
                              { .i = w }, { .i = h }, { .i = d }, { .p = NULL }, { .i = dims } };
    if (!compile || !list_record_blob(ctx, OP_TEXSUBIMAGE, 10, args, 8, img, (size_t)w * (size_t)h * (size_t)d * 4 * sizeof(float)))
        texture_subimage_unpacked(ctx, dims, target, level, x, y, z, w, h, d, img);
    free(img);
}

void il_glTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei w, GLenum format,
                                          GLenum type, const void *pixels)
{ tex_subimage(1, target, level, x, 0, 0, w, 1, 1, format, type, pixels); }

void il_glTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                                          GLenum format, GLenum type, const void *pixels)
{ tex_subimage(2, target, level, x, y, 0, w, h, 1, format, type, pixels); }

void il_glTexSubImage3D(GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                          GLsizei h, GLsizei d, GLenum format, GLenum type, const void *pixels)
{ tex_subimage(3, target, level, x, y, z, w, h, d, format, type, pixels); }

void il_glTexSubImage3DEXT(GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w,
                                             GLsizei h, GLsizei d, GLenum format, GLenum type, const void *pixels)
{ tex_subimage(3, target, level, x, y, z, w, h, d, format, type, pixels); }

/* ---- copies from the framebuffer (3.8.2) ---- */

/* The read buffer's w x h rectangle at (x, y) as RGBA floats, after the
 * pixel transfer operations; pixels outside the window read as 0. depth:
 * 0 colour, 1 the depth buffer (in R), 2 depth and stencil (the index,
 * transferred and masked to 8 bits, in G: as CopyPixels' DEPTH_STENCIL). */
static float *read_rect(struct il_context *ctx, GLint x, GLint y, GLsizei w, GLsizei h, int depth)
{
    float *img = calloc((size_t)w * (size_t)h * 4 + 4, sizeof *img);
    if (!img)
        return NULL;
    const struct il_planes *fb = &ctx->read_planes;
    double zmax = fb->depth ? (double)fb_depth_max(fb) : 1.0;
    for (GLsizei j = 0; j < h; j++)
        for (GLsizei i = 0; i < w; i++) {
            long long wx = (long long)x + i, wy = (long long)y + j;
            float *o = img + 4 * ((size_t)j * (size_t)w + (size_t)i);
            int inside = wx >= 0 && wy >= 0 && wx < fb->width && wy < fb->height;
            if (depth) { /* a depth texture copies the depth buffer (GL 1.4) */
                o[0] = inside ? (float)pixel_transfer_depth(ctx, fb_depth_get(fb, (int)wx, (int)wy) / zmax) : 0.0f;
                if (depth == 2 && inside)
                    o[1] = (float)(pixel_transfer_stencil(
                                       ctx, fb->stencil[(size_t)wy * (size_t)fb->width + (size_t)wx]) & 0xff);
                continue;
            }
            if (fb->color && inside)
                fb_read(fb, (int)wx, (int)wy, o);
            pixel_transfer_rgba(ctx, o);
        }
    return img;
}

/* read_rect for a copy into an image: a depth image needs a depth
 * buffer, a depth-stencil one a stencil buffer too (INVALID_OPERATION);
 * NULL with the error recorded. */
static float *read_for_copy(struct il_context *ctx, GLint x, GLint y, GLsizei w, GLsizei h, int depth)
{
    if (fbo_read_error(ctx)) /* an incomplete framebuffer object */
        return NULL;
    if ((depth && !ctx->read_planes.depth) || (depth == 2 && !ctx->read_planes.stencil)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    float *img = read_rect(ctx, x, y, w, h, depth);
    if (!img)
        il_error(ctx, GL_OUT_OF_MEMORY);
    return img;
}

/* What a copy into an image of this base format reads (read_rect's depth) */
static int copy_kind(GLenum base) { return base == GL_DEPTH_STENCIL ? 2 : base == GL_DEPTH_COMPONENT ? 1 : 0; }

void texture_copy_image(struct il_context *ctx, GLenum target, GLint level, GLenum internal, GLint x, GLint y,
                        GLsizei w, GLsizei h, GLint border)
{
    int face, proxy, t = texture_image_target(target, 0, &face, &proxy);
    int dims = t == IL_TEX_1D ? 1 : 2;
    GLenum e = check_image(t, level, (GLint)internal, w, dims == 2 ? h : 1, 1, border, dims, 1);
    if (e) {
        il_error(ctx, e);
        return;
    }
    GLsizei hh = dims == 2 ? h : 1;
    float *img = read_for_copy(ctx, x, y, w, hh, copy_kind(texture_base_format(internal)));
    if (!img)
        return;
    define_image(ctx, t, face, 0, level, (GLint)internal, w, hh, 1, border, img);
    image_changed(ctx, t, face, level);
    free(img);
}

void texture_copy_subimage(struct il_context *ctx, int dims, GLenum target, GLint level, GLint xo, GLint yo,
                           GLint zo, GLint x, GLint y, GLsizei w, GLsizei h)
{
    int t, face;
    struct il_teximage *im;
    GLenum e = sub_target(ctx, dims, target, level, &t, &face, &im);
    GLsizei hh = dims >= 2 ? h : 1;
    if (!e)
        e = check_region(im, dims, xo, yo, zo, w, hh, 1);
    if (e) {
        il_error(ctx, e);
        return;
    }
    float *img = read_for_copy(ctx, x, y, w, hh, copy_kind(im->base));
    if (!img)
        return;
    store_region(im, xo, yo, zo, w, hh, 1, img);
    image_changed(ctx, t, face, level);
    free(img);
}

static void copy_tex_image(int dims, GLenum target, GLint level, GLenum internal, GLint x, GLint y, GLsizei w,
                           GLsizei h, GLint border)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int face, proxy, t = texture_image_target(target, dims, &face, &proxy);
    if (t < 0 || proxy) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    texture_copy_image(ctx, target, level, internal, x, y, w, h, border);
}

void il_glCopyTexImage1D(GLenum target, GLint level, GLenum internal, GLint x, GLint y,
                                           GLsizei w, GLint border)
{ copy_tex_image(1, target, level, internal, x, y, w, 1, border); }

void il_glCopyTexImage2D(GLenum target, GLint level, GLenum internal, GLint x, GLint y,
                                           GLsizei w, GLsizei h, GLint border)
{ copy_tex_image(2, target, level, internal, x, y, w, h, border); }

static void copy_tex_subimage(int dims, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x,
                              GLint y, GLsizei w, GLsizei h)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    texture_copy_subimage(ctx, dims, target, level, xo, yo, zo, x, y, w, h);
}

void il_glCopyTexSubImage1D(GLenum target, GLint level, GLint xo, GLint x, GLint y, GLsizei w)
{ copy_tex_subimage(1, target, level, xo, 0, 0, x, y, w, 1); }

void il_glCopyTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLint x, GLint y,
                                              GLsizei w, GLsizei h)
{ copy_tex_subimage(2, target, level, xo, yo, 0, x, y, w, h); }

void il_glCopyTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x,
                                              GLint y, GLsizei w, GLsizei h)
{ copy_tex_subimage(3, target, level, xo, yo, zo, x, y, w, h); }

/* ---- compressed images (3.8.3): no compressed formats are offered
 * (NUM_COMPRESSED_TEXTURE_FORMATS is 0), so each internal format a program
 * names is refused; the generic ones are not allowed here by 3.8.3 ---- */

static void compressed(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glCompressedTexImage1D(GLenum target, GLint level, GLenum internal, GLsizei w,
                                                 GLint border, GLsizei size, const void *data)
{ (void)target; (void)level; (void)internal; (void)w; (void)border; (void)size; (void)data; compressed(); }

void il_glCompressedTexImage2D(GLenum target, GLint level, GLenum internal, GLsizei w,
                                                 GLsizei h, GLint border, GLsizei size, const void *data)
{ (void)target; (void)level; (void)internal; (void)w; (void)h; (void)border; (void)size; (void)data; compressed(); }

void il_glCompressedTexImage3D(GLenum target, GLint level, GLenum internal, GLsizei w,
                                                 GLsizei h, GLsizei d, GLint border, GLsizei size, const void *data)
{
    (void)target; (void)level; (void)internal; (void)w; (void)h; (void)d; (void)border; (void)size; (void)data;
    compressed();
}

/* a sub-image of an uncompressed image: INVALID_OPERATION (3.8.3) once the
 * target is known; every format a program could name is refused first */
void il_glCompressedTexSubImage1D(GLenum target, GLint level, GLint x, GLsizei w,
                                                    GLenum format, GLsizei size, const void *data)
{ (void)target; (void)level; (void)x; (void)w; (void)format; (void)size; (void)data; compressed(); }

void il_glCompressedTexSubImage2D(GLenum target, GLint level, GLint x, GLint y, GLsizei w,
                                                    GLsizei h, GLenum format, GLsizei size, const void *data)
{ (void)target; (void)level; (void)x; (void)y; (void)w; (void)h; (void)format; (void)size; (void)data; compressed(); }

void il_glCompressedTexSubImage3D(GLenum target, GLint level, GLint x, GLint y, GLint z,
                                                    GLsizei w, GLsizei h, GLsizei d, GLenum format, GLsizei size,
                                                    const void *data)
{
    (void)target; (void)level; (void)x; (void)y; (void)z; (void)w; (void)h; (void)d; (void)format; (void)size;
    (void)data;
    compressed();
}

/* The image a glGetTexImage-like query names (no proxies): its target
 * and face, or 0 with the error recorded. */
static int query_target(struct il_context *ctx, GLenum target, GLint level, int *t, int *face)
{
    int proxy;
    *t = texture_image_target(target, 0, face, &proxy);
    if (*t < 0 || proxy) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    if (level < 0 || level >= texture_max_levels(*t)) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    return 1;
}

void il_glGetCompressedTexImage(GLenum target, GLint level, void *img)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    (void)img;
    int t, face;
    if (query_target(ctx, target, level, &t, &face))
        il_error(ctx, GL_INVALID_OPERATION); /* 6.1.4: the image is not compressed */
}

/* ---- glGetTexImage (6.1.4) ---- */

void il_glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void *pixels)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int t, face;
    if (!query_target(ctx, target, level, &t, &face))
        return;
    GLenum e = format == GL_COLOR_INDEX ? GL_INVALID_ENUM : pixel_check_format(format, type);
    if (e) {
        il_error(ctx, e);
        return;
    }
    const struct il_teximage *im = texture_image_of(ctx, t, face, 0, level);
    /* 6.1.4 (GL 1.4; ARB_framebuffer_object): colour formats of colour
     * images, DEPTH_COMPONENT of depth and depth-stencil ones, DEPTH_STENCIL
     * of depth-stencil ones */
    if (im->base && (texture_base_is_depth(im->base) != texture_base_is_depth(format) ||
                     (format == GL_DEPTH_STENCIL && im->base != GL_DEPTH_STENCIL))) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!im->texels || !pixels)
        return;
    size_t n = (size_t)im->width * (size_t)im->height * (size_t)im->depth;
    float *img = malloc(n * 4 * sizeof *img);
    if (!img) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    for (size_t i = 0; i < n; i++)
        texel_load(im->base, im->texels + 4 * i, im->stencil ? im->stencil + i : NULL, img + 4 * i);
    /* the whole image, border included, with the PACK modes; no pixel
     * transfer operations */
    /* a depth image packs as the single component it is: the layout of RED */
    if (format == GL_DEPTH_STENCIL)
        pixel_pack_depth_stencil(&ctx->client.pack, im->width, im->height, im->depth, img, pixels);
    else
        pixel_pack_rgba(&ctx->client.pack, im->width, im->height, im->depth,
                        format == GL_DEPTH_COMPONENT ? GL_RED : format, type, img, pixels, 0);
    free(img);
}
