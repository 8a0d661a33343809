/* texture.c: see texture.h.
 *
 * Texels are RGBA8 (api/texture_image.c); they are filtered in double, in a
 * fixed order, and the result is one double colour per unit. An sRGB
 * texel's red, green and blue (a luminance texel's L, which fills all
 * three) are decoded to linear before filtering, as GL 2.1 3.8.15 prefers
 * (EXT_texture_sRGB), by a table of the 256 values made once with the
 * project's own pow; alpha stays linear, and so does the border colour,
 * which the program gives as a linear colour. Nothing here depends on the
 * CPU or the libc. Completeness (3.8.10) is decided here
 * too, at each draw while a target is enabled (texture_prepare, called by
 * validate_draw). */
#include "raster/texture.h"

#include "core/math.h"

#include <pthread.h>
#include <string.h>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

/* ---- completeness (3.8.10) ---- */

/* The size of an image without its border, in the target's dimensions. */
static void inner_size(const struct il_teximage *im, int t, int *w, int *h, int *d)
{
    *w = im->width - 2 * im->border;
    *h = t >= IL_TEX_2D ? im->height - 2 * im->border : 1;
    *d = t == IL_TEX_3D ? im->depth - 2 * im->border : 1;
}

static int image_matches(const struct il_teximage *a, const struct il_teximage *base, int t, int w, int h, int d)
{
    int aw, ah, ad;
    inner_size(a, t, &aw, &ah, &ad);
    return a->texels && a->border == base->border && a->internal_format == base->internal_format &&
           aw == w && ah == h && ad == d;
}

/* The number of levels from base_level a unit samples (>= 1), or 0 if the
 * texture is not complete, which turns the unit off (3.8.15). */
int texture_complete(const struct il_texobj *o, int t)
{
    const struct il_texparams *p = &o->p;
    int nlev = texture_max_levels(t);
    if (p->base_level >= nlev || p->base_level > p->max_level)
        return 0;
    int faces = t == IL_TEX_CUBE ? 6 : 1;
    const struct il_teximage *base = &o->image[0][p->base_level];
    if (!base->texels)
        return 0;
    int w, h, d;
    inner_size(base, t, &w, &h, &d);
    for (int f = 1; f < faces; f++) /* cube completeness */
        if (!image_matches(&o->image[f][p->base_level], base, t, w, h, d) || w != h)
            return 0;
    int mip = p->min_filter != GL_NEAREST && p->min_filter != GL_LINEAR;
    if (!mip)
        return 1;
    /* 3.8.10: levels base .. q, each half the one before */
    int levels = 1, lw = w, lh = h, ld = d;
    while ((lw > 1 || lh > 1 || ld > 1) && p->base_level + levels <= p->max_level &&
           p->base_level + levels < nlev) {
        lw = lw > 1 ? lw / 2 : 1;
        lh = lh > 1 ? lh / 2 : 1;
        ld = ld > 1 ? ld / 2 : 1;
        for (int f = 0; f < faces; f++)
            if (!image_matches(&o->image[f][p->base_level + levels], base, t, lw, lh, ld))
                return 0;
        levels++;
    }
    return levels;
}

void texture_prepare(struct il_context *ctx)
{
    ctx->texturing = 0;
    ctx->texture_enabled = 0;
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        struct il_texactive *a = &ctx->texactive[u];
        const struct il_texunit *tu = &ctx->s.texture.unit[u];
        a->tex = NULL;
        /* 3.8.15: the enabled target of highest precedence decides, and an
         * incomplete texture turns the unit off */
        for (int t = IL_TEX_TARGETS - 1; t >= 0; t--)
            if (tu->enabled[t]) {
                const struct il_texobj *o = ctx->bound[u][t];
                ctx->texture_enabled = 1;
                int levels = texture_complete(o, t);
                if (levels) {
                    a->tex = o;
                    a->target = t;
                    a->levels = levels;
                    a->unit_bias = tu->lod_bias;
                    ctx->texturing = 1;
                }
                break;
            }
    }
}

/* ---- lookups ---- */

static const double inv255 = 1.0 / 255.0;

/* GL 2.1 3.8.15: c_l = c_s / 12.92 for c_s <= 0.04045, else
 * ((c_s + 0.055) / 1.055)^2.4, for each 8-bit c_s */
static double srgb_to_linear[256];
static pthread_once_t srgb_once = PTHREAD_ONCE_INIT;

static void srgb_table(void)
{
    for (int i = 0; i < 256; i++) {
        double cs = i * inv255;
        srgb_to_linear[i] = cs <= 0.04045 ? cs / 12.92 : il_pow((cs + 0.055) / 1.055, 2.4);
    }
}

/* 3.8.14 (ARB_shadow): a depth texel compared with the coordinate r */
static int compare(GLenum func, double r, double d)
{
    switch (func) {
    case GL_LEQUAL: return r <= d;
    case GL_GEQUAL: return r >= d;
    case GL_LESS: return r < d;
    case GL_GREATER: return r > d;
    case GL_EQUAL: return r == d;
    case GL_NOTEQUAL: return r != d;
    case GL_ALWAYS: return 1;
    default: return 0; /* GL_NEVER */
    }
}

/* Texel (i, j, k) of an image, indices without the border; outside the
 * image (and its border) the border colour (3.8.8). A depth texel is
 * (D, D, D, D), or with TEXTURE_COMPARE_MODE the comparison's 0 or 1
 * against ref; the depth mode makes RGBA of it after filtering. */
/* One level's geometry, as texel() needs it: the size without the border
 * (w, h, d) and the border in each of the target's dimensions. */
struct level {
    const struct il_teximage *im;
    long b, w, h, d, bj, bk;
    int srgb;
};

static struct level level_of(const struct il_teximage *im, int target)
{
    struct level l;
    l.im = im;
    l.b = im->border;
    l.w = im->width - 2 * l.b;
    l.h = target >= IL_TEX_2D ? im->height - 2 * l.b : 1;
    l.d = target == IL_TEX_3D ? im->depth - 2 * l.b : 1;
    l.bj = target >= IL_TEX_2D ? l.b : 0;
    l.bk = target == IL_TEX_3D ? l.b : 0;
    l.srgb = texture_srgb(im->internal_format);
    if (l.srgb)
        pthread_once(&srgb_once, srgb_table);
    return l;
}

static void texel(const struct level *l, const struct il_texparams *p, long i, long j, long k, double ref,
                  double out[4])
{
    const struct il_teximage *im = l->im;
    long b = l->b, bj = l->bj, bk = l->bk;
    int inside = !(i < -b || i >= l->w + b || j < -bj || j >= l->h + bj || k < -bk || k >= l->d + bk);
    const uint8_t *t = inside ? im->texels + 4 * (((size_t)(k + bk) * (size_t)im->height + (size_t)(j + bj)) *
                                                  (size_t)im->width + (size_t)(i + b))
                              : NULL;
    if (texture_base_is_depth(im->base)) {
        double z = p->border_color[0];
        if (t) {
            uint32_t u;
            memcpy(&u, t, 4);
            z = u / texture_depth_max(im->base);
        }
        if (p->compare_mode == GL_COMPARE_R_TO_TEXTURE)
            z = compare(p->compare_func, ref, z) ? 1.0 : 0.0;
        out[0] = out[1] = out[2] = out[3] = z;
        return;
    }
    if (!t) {
        for (int c = 0; c < 4; c++) out[c] = p->border_color[c];
        return;
    }
    if (l->srgb) {
        for (int c = 0; c < 3; c++) out[c] = srgb_to_linear[t[c]];
        out[3] = t[3] * inv255;
        return;
    }
    for (int c = 0; c < 4; c++) out[c] = t[c] * inv255;
}

/* 3.8.8: a coordinate wrapped or clamped, before it is scaled by n
 * (inlined, so that a constant mode leaves only its own case) */
static inline __attribute__((always_inline)) double wrap_coord(GLenum mode, double s, long n)
{
    if (s != s)
        s = 0.0;
    double half = 0.5 / (double)n;
    switch (mode) {
    case GL_REPEAT: {
        double f = s - il_floor(s);
        return f >= 0.0 && f < 1.0 ? f : 0.0;
    }
    case GL_MIRRORED_REPEAT: {
        double fl = il_floor(s), f = s - fl;
        if (!(f >= 0.0 && f < 1.0))
            return half;
        double odd = fl - 2.0 * il_floor(fl * 0.5); /* 0 or 1 */
        if (odd != 0.0)
            f = 1.0 - f;
        return f < half ? half : f > 1.0 - half ? 1.0 - half : f;
    }
    case GL_CLAMP_TO_EDGE:
        return s < half ? half : s > 1.0 - half ? 1.0 - half : s;
    case GL_CLAMP_TO_BORDER:
        return s < -half ? -half : s > 1.0 + half ? 1.0 + half : s;
    default: /* GL_CLAMP */
        return s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
    }
}

/* NEAREST: the texel index along one axis */
static long nearest_index(GLenum mode, double s, long n)
{
    double sw = wrap_coord(mode, s, n);
    long i = (long)il_floor(sw * (double)n);
    if (mode == GL_REPEAT || mode == GL_MIRRORED_REPEAT || mode == GL_CLAMP_TO_EDGE || mode == GL_CLAMP)
        i = i < 0 ? 0 : i >= n ? n - 1 : i; /* s = 1 is the last texel */
    return i;
}

/* LINEAR: the two indices along one axis and the weight of the second */
static inline __attribute__((always_inline)) void linear_index(GLenum mode, double s, long n, long *i0, long *i1,
                                                              double *a)
{
    double u = wrap_coord(mode, s, n) * (double)n - 0.5;
    double fl = il_floor(u);
    *a = u - fl;
    *i0 = (long)fl;
    *i1 = *i0 + 1;
    if (mode == GL_REPEAT) { /* indices mod n: u is in [-0.5, n - 0.5), so only -1 and n wrap */
        *i0 = *i0 < 0 ? n - 1 : *i0;
        *i1 = *i1 >= n ? 0 : *i1;
    } else if (mode == GL_CLAMP_TO_EDGE || mode == GL_MIRRORED_REPEAT) {
        *i0 = *i0 < 0 ? 0 : *i0 >= n ? n - 1 : *i0;
        *i1 = *i1 < 0 ? 0 : *i1 >= n ? n - 1 : *i1;
    }
}

/* LINEAR on a 2D image with no border, REPEAT on both axes (the usual
 * case): sample_level's arithmetic in its order (the four weights, the
 * texels by rows, the sum from 0), with the addressing worked out once.
 * test_sampler holds the two to the same bits. */
static void sample_linear_2d_repeat(const struct il_teximage *im, double s, double t, double out[4])
{
    long w = im->width, h = im->height, i0, i1, j0, j1;
    double a, b;
    linear_index(GL_REPEAT, s, w, &i0, &i1, &a);
    linear_index(GL_REPEAT, t, h, &j0, &j1, &b);
    const uint8_t *r0 = im->texels + 4 * (size_t)j0 * (size_t)w, *r1 = im->texels + 4 * (size_t)j1 * (size_t)w;
    const uint8_t *q[4] = { r0 + 4 * i0, r0 + 4 * i1, r1 + 4 * i0, r1 + 4 * i1 };
    const double wg[4] = { (1.0 - a) * (1.0 - b), a * (1.0 - b), (1.0 - a) * b, a * b };
#if defined(__x86_64__)
    /* two channels at a time: the same products and sums (SSE2 is every
     * x86-64's, and rounds each operation as the scalar code does) */
    const __m128i zero = _mm_setzero_si128();
    const __m128d k = _mm_set1_pd(inv255);
    __m128d acc01 = _mm_setzero_pd(), acc23 = _mm_setzero_pd();
    for (int n = 0; n < 4; n++) {
        int32_t v;
        memcpy(&v, q[n], 4);
        __m128i w32 = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(v), zero), zero);
        __m128d lo = _mm_cvtepi32_pd(w32), hi = _mm_cvtepi32_pd(_mm_srli_si128(w32, 8)), wn = _mm_set1_pd(wg[n]);
        acc01 = _mm_add_pd(acc01, _mm_mul_pd(wn, _mm_mul_pd(lo, k)));
        acc23 = _mm_add_pd(acc23, _mm_mul_pd(wn, _mm_mul_pd(hi, k)));
    }
    _mm_storeu_pd(out, acc01);
    _mm_storeu_pd(out + 2, acc23);
#else
    double acc[4] = { 0, 0, 0, 0 };
    for (int n = 0; n < 4; n++)
        for (int c = 0; c < 4; c++) acc[c] += wg[n] * (q[n][c] * inv255);
    memcpy(out, acc, sizeof acc);
#endif
}

/* One level, one filter (NEAREST or LINEAR), at (s, t, r); general
 * chooses the general path always (for the test that compares). */
static void sample_level_path(const struct il_teximage *im, int target, const struct il_texparams *p, GLenum filter,
                              double s, double t, double r, double out[4], int general)
{
    if (!general && filter == GL_LINEAR && target == IL_TEX_2D && im->border == 0 && p->wrap[0] == GL_REPEAT &&
        p->wrap[1] == GL_REPEAT && !texture_base_is_depth(im->base) &&
        !texture_srgb(im->internal_format)) {
        sample_linear_2d_repeat(im, s, t, out);
        return;
    }
    /* the reference a depth comparison takes: r clamped to [0, 1] */
    double ref = r != r ? 0.0 : r < 0.0 ? 0.0 : r > 1.0 ? 1.0 : r;
    const struct level lv = level_of(im, target);
    long w = lv.w, h = lv.h, d = lv.d;
    if (filter == GL_NEAREST) {
        long i = nearest_index(p->wrap[0], s, w);
        long j = target >= IL_TEX_2D ? nearest_index(p->wrap[1], t, h) : 0;
        long k = target == IL_TEX_3D ? nearest_index(p->wrap[2], r, d) : 0;
        texel(&lv, p, i, j, k, ref, out);
        return;
    }
    long i0, i1, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
    double a, bw = 0.0, g = 0.0;
    linear_index(p->wrap[0], s, w, &i0, &i1, &a);
    if (target >= IL_TEX_2D)
        linear_index(p->wrap[1], t, h, &j0, &j1, &bw);
    if (target == IL_TEX_3D)
        linear_index(p->wrap[2], r, d, &k0, &k1, &g);
    /* 3.8.8: the weighted sum of the 2, 4 or 8 texels */
    double acc[4] = { 0, 0, 0, 0 }, tx[4];
    int nk = target == IL_TEX_3D ? 2 : 1, nj = target >= IL_TEX_2D ? 2 : 1;
    for (int kk = 0; kk < nk; kk++)
        for (int jj = 0; jj < nj; jj++)
            for (int ii = 0; ii < 2; ii++) {
                double wgt = (ii ? a : 1.0 - a) * (nj == 2 ? (jj ? bw : 1.0 - bw) : 1.0) *
                             (nk == 2 ? (kk ? g : 1.0 - g) : 1.0);
                texel(&lv, p, ii ? i1 : i0, jj ? j1 : j0, kk ? k1 : k0, ref, tx);
                for (int c = 0; c < 4; c++) acc[c] += wgt * tx[c];
            }
    for (int c = 0; c < 4; c++) out[c] = acc[c];
}

static void sample_level(const struct il_teximage *im, int target, const struct il_texparams *p, GLenum filter,
                         double s, double t, double r, double out[4])
{
    sample_level_path(im, target, p, filter, s, t, r, out, 0);
}

void texture_sample_level_test(const struct il_teximage *im, int target, const struct il_texparams *p,
                               GLenum filter, double s, double t, double r, double out[4], int general)
{
    sample_level_path(im, target, p, filter, s, t, r, out, general);
}

/* 3.8.6, table 3.19: the face a direction selects, and its (s, t) */
static int cube_face(double rx, double ry, double rz, double *s, double *t, double *ma)
{
    double ax = rx < 0 ? -rx : rx, ay = ry < 0 ? -ry : ry, az = rz < 0 ? -rz : rz;
    double sc, tc;
    int face;
    if (ax >= ay && ax >= az) {
        face = rx >= 0 ? 0 : 1;
        sc = rx >= 0 ? -rz : rz; tc = -ry; *ma = ax;
    } else if (ay >= az) {
        face = ry >= 0 ? 2 : 3;
        sc = rx; tc = ry >= 0 ? rz : -rz; *ma = ay;
    } else {
        face = rz >= 0 ? 4 : 5;
        sc = rz >= 0 ? rx : -rx; tc = -ry; *ma = az;
    }
    if (!(*ma > 0.0)) { /* no direction (or NaN): the +X face's centre */
        *s = *t = 0.5;
        *ma = 1.0;
        return 0;
    }
    *s = 0.5 * (sc / *ma + 1.0);
    *t = 0.5 * (tc / *ma + 1.0);
    return face;
}

/* The texels of unit a at tc: the level(s) lambda selects, filtered. */
static void lookup(const struct il_texactive *a, const struct il_texcoord *tc, double out[4])
{
    const struct il_texobj *o = a->tex;
    const struct il_texparams *p = &o->p;
    int face = 0, target = a->target;
    double s = tc->s, t = tc->t, r = tc->r, ma = 1.0;
    if (target == IL_TEX_CUBE) {
        face = cube_face(s, t, r, &s, &t, &ma);
        target = IL_TEX_2D; /* a face samples as a 2D image */
    }
    const struct il_teximage *base = &o->image[face][p->base_level];
    double w = base->width - 2 * base->border;
    double h = target >= IL_TEX_2D ? base->height - 2 * base->border : 0.0;
    double d = target == IL_TEX_3D ? base->depth - 2 * base->border : 0.0;
    /* 3.8.8, equation 3.18: rho from the derivatives of u, v, w; for a
     * cube face the derivatives of the face coordinates, which the
     * direction's derivatives over 2|ma| bound */
    double sx = 1.0;
    if (a->target == IL_TEX_CUBE) {
        sx = 0.5 / ma;
        h = w;
    }
    double ux = tc->dx[0] * w * sx, vx = tc->dx[1] * h * sx, wx = tc->dx[2] * (a->target == IL_TEX_CUBE ? w * sx : d);
    double uy = tc->dy[0] * w * sx, vy = tc->dy[1] * h * sx, wy = tc->dy[2] * (a->target == IL_TEX_CUBE ? w * sx : d);
    double rx = ux * ux + vx * vx + wx * wx, ry = uy * uy + vy * vy + wy * wy;
    double rho2 = rx > ry ? rx : ry;
    /* 3.8.9: c = 1/2 when magnifying with LINEAR might meet a NEAREST
     * minification between two levels; else 0 */
    int mip = p->min_filter != GL_NEAREST && p->min_filter != GL_LINEAR;
    double c = p->mag_filter == GL_LINEAR &&
               (p->min_filter == GL_NEAREST_MIPMAP_NEAREST || p->min_filter == GL_NEAREST_MIPMAP_LINEAR) ? 0.5 : 0.0;
    /* 3.8.8: the object's and the unit's LOD biases, their sum clamped */
    double bias = (double)p->lod_bias + a->unit_bias;
    bias = bias > IL_MAX_TEXTURE_LOD_BIAS ? IL_MAX_TEXTURE_LOD_BIAS : bias < -IL_MAX_TEXTURE_LOD_BIAS ? -IL_MAX_TEXTURE_LOD_BIAS : bias;
    double lambda;
    if (!mip && p->min_lod <= 0.0f && p->max_lod >= 0.0f && bias == 0.0) {
        /* only the sign of lambda - c (c = 0) matters: no logarithm */
        lambda = rho2 > 1.0 ? 1.0 : 0.0;
    } else {
        lambda = rho2 > 0.0 ? 0.5 * il_log2(rho2) + bias : -1e30;
        if (lambda != lambda)
            lambda = 0.0;
        if (lambda > p->max_lod) lambda = p->max_lod; /* 3.8.8: the LOD clamps */
        if (lambda < p->min_lod) lambda = p->min_lod;
    }
    int bl = p->base_level;
    if (lambda <= c || !mip) { /* magnification, or a filter without mipmaps */
        GLenum f = lambda <= c ? p->mag_filter : p->min_filter;
        sample_level(base, target, p, f, s, t, r, out);
        return;
    }
    int q = a->levels - 1; /* the last level, relative to the base */
    GLenum f = p->min_filter == GL_NEAREST_MIPMAP_NEAREST || p->min_filter == GL_NEAREST_MIPMAP_LINEAR
             ? GL_NEAREST : GL_LINEAR;
    if (p->min_filter == GL_NEAREST_MIPMAP_NEAREST || p->min_filter == GL_LINEAR_MIPMAP_NEAREST) {
        /* 3.8.9: d = ceil(lambda + 1/2) - 1 past lambda = 1/2 */
        double dl = lambda <= 0.5 ? 0.0 : -il_floor(-(lambda + 0.5)) - 1.0;
        int lev = dl > q ? q : (int)dl;
        sample_level(&o->image[face][bl + lev], target, p, f, s, t, r, out);
        return;
    }
    if (lambda >= q) {
        sample_level(&o->image[face][bl + q], target, p, f, s, t, r, out);
        return;
    }
    int d1 = (int)il_floor(lambda);
    double fr = lambda - d1, t1[4], t2[4];
    sample_level(&o->image[face][bl + d1], target, p, f, s, t, r, t1);
    sample_level(&o->image[face][bl + d1 + 1], target, p, f, s, t, r, t2);
    for (int k = 0; k < 4; k++)
        out[k] = (1.0 - fr) * t1[k] + fr * t2[k];
}

/* The texture of unit a at tc, as RGBA (table 3.15's expansion; a depth
 * texture by its DEPTH_TEXTURE_MODE, 3.8.14). */
static void sample(const struct il_texactive *a, const struct il_texcoord *tc, double out[4])
{
    lookup(a, tc, out);
    const struct il_texobj *o = a->tex;
    if (!texture_base_is_depth(o->image[0][o->p.base_level].base))
        return;
    double v = out[0];
    switch (o->p.depth_mode) {
    case GL_LUMINANCE: out[0] = out[1] = out[2] = v; out[3] = 1.0; break;
    case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = v; break;
    default: out[0] = out[1] = out[2] = 0.0; out[3] = v; break; /* GL_ALPHA */
    }
}

/* ---- environments (3.8.13) ---- */

static double clamp01(double x) { return il_clamp01(x); }

/* Tables 3.22 and 3.23: REPLACE, MODULATE, DECAL, BLEND, ADD by base format.
 * ct is the texel with table 3.15's expansion. */
static void env_classic(const struct il_texunit *u, GLenum base, const double cf[4], const double ct[4],
                        double out[4])
{
    int color = base != GL_ALPHA;
    int alpha = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA || base == GL_INTENSITY;
    int intensity = base == GL_INTENSITY;
    const float *cc = u->env_color;
    for (int k = 0; k < 4; k++)
        out[k] = cf[k];
    switch (u->env_mode) {
    case GL_REPLACE:
        if (color) for (int k = 0; k < 3; k++) out[k] = ct[k];
        if (alpha) out[3] = ct[3];
        break;
    case GL_MODULATE:
        if (color) for (int k = 0; k < 3; k++) out[k] = cf[k] * ct[k];
        if (alpha) out[3] = cf[3] * ct[3];
        break;
    case GL_DECAL: /* defined for RGB and RGBA; other formats leave the colour */
        if (base == GL_RGB)
            for (int k = 0; k < 3; k++) out[k] = ct[k];
        else if (base == GL_RGBA)
            for (int k = 0; k < 3; k++) out[k] = cf[k] * (1.0 - ct[3]) + ct[k] * ct[3];
        break;
    case GL_BLEND:
        if (color) for (int k = 0; k < 3; k++) out[k] = cf[k] * (1.0 - ct[k]) + cc[k] * ct[k];
        if (intensity) out[3] = cf[3] * (1.0 - ct[3]) + cc[3] * ct[3];
        else if (alpha) out[3] = cf[3] * ct[3];
        break;
    default: /* GL_ADD */
        if (color) for (int k = 0; k < 3; k++) out[k] = clamp01(cf[k] + ct[k]);
        if (intensity) out[3] = clamp01(cf[3] + ct[3]);
        else if (alpha) out[3] = cf[3] * ct[3];
        break;
    }
}

/* One argument of COMBINE (tables 3.24, 3.25): NULL if it names a unit that
 * does not texture. */
static const double *combine_source(GLenum src, const double *tex, const double (*units)[4], const int *on,
                                    const double *primary, const double *previous, const double *constant)
{
    switch (src) {
    case GL_TEXTURE: return tex;
    case GL_CONSTANT: return constant;
    case GL_PRIMARY_COLOR: return primary;
    case GL_PREVIOUS: return previous;
    default: { /* GL_TEXTUREn, the crossbar */
        unsigned n = src - GL_TEXTURE0;
        return on[n] ? units[n] : NULL;
    }
    }
}

static double operand(GLenum op, const double *c, int k)
{
    switch (op) {
    case GL_SRC_COLOR: return c[k];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0 - c[k];
    case GL_SRC_ALPHA: return c[3];
    default: return 1.0 - c[3]; /* GL_ONE_MINUS_SRC_ALPHA */
    }
}

static double combine_fn(GLenum f, double a0, double a1, double a2)
{
    switch (f) {
    case GL_REPLACE: return a0;
    case GL_MODULATE: return a0 * a1;
    case GL_ADD: return a0 + a1;
    case GL_ADD_SIGNED: return a0 + a1 - 0.5;
    case GL_INTERPOLATE: return a0 * a2 + a1 * (1.0 - a2);
    default: return a0 - a1; /* GL_SUBTRACT */
    }
}

/* 0 if an argument names a unit that does not texture: then the unit is
 * as if disabled (3.8.13, ARB_texture_env_crossbar). */
static int env_combine(const struct il_texunit *u, const double *tex, const double (*units)[4], const int *on,
                       const double *primary, const double *prev, double out[4])
{
    double constant[4] = { u->env_color[0], u->env_color[1], u->env_color[2], u->env_color[3] };
    double arg[3][4];
    for (int i = 0; i < 3; i++) {
        const double *cr = combine_source(u->source_rgb[i], tex, units, on, primary, prev, constant);
        const double *ca = combine_source(u->source_alpha[i], tex, units, on, primary, prev, constant);
        if (!cr || !ca)
            return 0;
        for (int k = 0; k < 3; k++) arg[i][k] = operand(u->operand_rgb[i], cr, k);
        arg[i][3] = operand(u->operand_alpha[i], ca, 3);
    }
    if (u->combine_rgb == GL_DOT3_RGB || u->combine_rgb == GL_DOT3_RGBA) {
        double dot = 4.0 * ((arg[0][0] - 0.5) * (arg[1][0] - 0.5) + (arg[0][1] - 0.5) * (arg[1][1] - 0.5) +
                            (arg[0][2] - 0.5) * (arg[1][2] - 0.5));
        for (int k = 0; k < 3; k++) out[k] = clamp01(dot * u->rgb_scale);
        /* DOT3_RGBA: the dot product is the alpha result too */
        out[3] = u->combine_rgb == GL_DOT3_RGBA ? clamp01(dot * u->alpha_scale)
               : clamp01(combine_fn(u->combine_alpha, arg[0][3], arg[1][3], arg[2][3]) * u->alpha_scale);
        return 1;
    }
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(combine_fn(u->combine_rgb, arg[0][k], arg[1][k], arg[2][k]) * u->rgb_scale);
    out[3] = clamp01(combine_fn(u->combine_alpha, arg[0][3], arg[1][3], arg[2][3]) * u->alpha_scale);
    return 1;
}

void texture_fragment(const struct il_context *ctx, const struct il_texcoord tc[IL_MAX_TEXTURE_UNITS],
                      float color[4])
{
    double texels[IL_MAX_TEXTURE_UNITS][4];
    int on[IL_MAX_TEXTURE_UNITS];
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        on[u] = ctx->texactive[u].tex != NULL;
        if (on[u])
            sample(&ctx->texactive[u], &tc[u], texels[u]);
    }
    double primary[4] = { color[0], color[1], color[2], color[3] }, prev[4], out[4];
    for (int k = 0; k < 4; k++)
        prev[k] = primary[k];
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        if (!on[u])
            continue;
        const struct il_texunit *tu = &ctx->s.texture.unit[u];
        const struct il_texactive *a = &ctx->texactive[u];
        if (tu->env_mode == GL_COMBINE) {
            if (!env_combine(tu, texels[u], (const double (*)[4])texels, on, primary, prev, out))
                continue;
        } else {
            GLenum base = a->tex->image[0][a->tex->p.base_level].base;
            if (texture_base_is_depth(base)) /* the environment sees the depth mode's format */
                base = a->tex->p.depth_mode;
            env_classic(tu, base, prev, texels[u], out);
        }
        for (int k = 0; k < 4; k++)
            prev[k] = out[k];
    }
    for (int k = 0; k < 4; k++)
        color[k] = (float)prev[k];
}
