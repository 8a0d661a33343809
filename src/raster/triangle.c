/* triangle.c: polygon rasterization (3.5.1).
 *
 * Vertices snap to 1/256 pixel (IL_SUBPIXEL_BITS); edge functions are exact
 * 64-bit integers evaluated at pixel centres (x + 1/2, y + 1/2). A centre on
 * an edge belongs to the triangle only if the edge is a top or a left edge,
 * so triangles sharing an edge never both draw, nor both miss, a pixel.
 * Colours are interpolated perspective-correctly; depth linearly in window
 * space, as 3.5.1 prescribes. */
#include "raster/raster.h"

#include "core/math.h"
#include "core/simd.h"
#include "core/threads.h"
#include "state/inspector.h"
#include "raster/framebuffer.h"
#include "raster/span.h"
#include "raster/texture.h"

#include <float.h>
#include <stdlib.h>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

#include <string.h>

#define ONE (1 << IL_SUBPIXEL_BITS)

/* Clipping keeps window coordinates within the guard band (pipeline.c),
 * but a vertex of enormous coordinates clips to a point whose rounding
 * can land far outside it: such coordinates (and NaN) are held to
 * +-2^22 pixels, so that the 64-bit edge arithmetic cannot overflow. */
static int64_t snap(double v)
{
    const double limit = 4194304.0;
    v = v != v ? 0.0 : v < -limit ? -limit : v > limit ? limit : v;
    return (int64_t)il_floor(v * ONE + 0.5);
}

double raster_snap(double v) { return (double)snap(v) / ONE; }
int32_t raster_snap_fixed(double v) { return (int32_t)snap(v); } /* within +-2^30 */

/* floor(n / d) for n >= 0 and d >= ONE (a step of an edge function), inv
 * being 1.0 / d: in exact integers without a division per row (an integer
 * division costs tens of cycles, several times a row). The estimate from
 * the reciprocal (or, inv 0, a double division) is within one of the
 * quotient (it is below 2^55), and the products decide. */
static int64_t floor_div(int64_t n, int64_t d, double inv)
{
    int64_t q = (int64_t)(inv != 0.0 ? (double)n * inv : (double)n / (double)d);
    while (q > 0 && q * d > n) q--;
    while ((q + 1) * d <= n) q++;
    return q;
}

/* The rows a thread draws: those of the blocks b with b % count == index. */
#define ROW_BLOCK_SHIFT RASTER_ROW_BLOCK_SHIFT
/* the most rows a triangle's narrow spans (narrow_spans_avx2) are found for at once */
#define NARROW_ROWS 64
struct rows { int index, count; };

/* The first block from b that is the thread's (count > 1). */
static int64_t own_block_from(int64_t b, struct rows rows)
{
    return raster_own_block_from(b, rows.index, rows.count);
}

/* Rows [*y0, *y1) cut to the first and last row of the thread's blocks
 * there (count > 1); 0 if it has none of them. */
static inline __attribute__((always_inline)) int own_rows(struct rows rows, int64_t *y0, int64_t *y1)
{
    if (rows.count <= 1)
        return 1;
    int64_t b0 = *y0 >> ROW_BLOCK_SHIFT, b1 = (*y1 - 1) >> ROW_BLOCK_SHIFT;
    int64_t b = own_block_from(b0, rows);
    if (b > b1)
        return 0;
    if (b > b0)
        *y0 = b << ROW_BLOCK_SHIFT;
    int64_t d = raster_block_mod(b1, rows.count) - rows.index, last = b1 - (d < 0 ? d + rows.count : d);
    if (last < b1)
        *y1 = (last + 1) << ROW_BLOCK_SHIFT;
    return 1;
}


/* The plain fragment path (fragment_plain) for a whole span, with what
 * fragment_write_plain reads from the state taken once per triangle: the
 * same depth values, tests and writes, pixel by pixel. The depth test
 * comes first, so that the colour of a fragment it rejects is not
 * interpolated (early depth rejection, which changes nothing: the colour
 * has no other use). */
unsigned raster_reads(const struct il_context *ctx)
{
    const struct il_lighting_group *lg = &ctx->s.lighting;
    unsigned r = 0;
    if (ctx->s.fog.color_sum || (lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR))
        r |= IL_SINK_READS_SECONDARY;
    if (ctx->s.fog.enabled)
        r |= IL_SINK_READS_FOG;
    if (ctx->s.polygon.mode[0] != GL_FILL || ctx->s.polygon.mode[1] != GL_FILL)
        r |= IL_SINK_READS_EDGES;
    return r;
}

void raster_state_init(struct il_context *ctx, struct il_raster_state *rs)
{
    memset(rs, 0, sizeof *rs); /* padding too: raster_check_queue compares them whole */
    const struct il_planes *fb = &ctx->draw_planes;
    const struct il_depth_group *dg = &ctx->s.depth;
    const struct il_lighting_group *lg = &ctx->s.lighting;
    rs->bounds = raster_bounds(ctx);
    rs->stipple = ctx->s.polygon.stipple;
    rs->fogged = ctx->s.fog.enabled;
    rs->plain = fragment_plain(ctx);
    rs->texturing = ctx->texturing;
    /* the secondary colour is interpolated only when the colour sum will add it */
    rs->ncolors = ctx->s.fog.color_sum || (lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR) ? 2 : 1;
    rs->pairs = simd_level() != IL_SIMD_SCALAR;
    rs->avx2 = simd_level() == IL_SIMD_AVX2;
    rs->depth_bits = dg->test && fb->depth ? fb->depth_bits : 0;
    rs->func = dg->func;
    rs->mask = dg->mask;
    rs->max = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
    rs->depth = fb->depth;
    rs->width = (size_t)fb->depth_row_length;
    rs->color = fb->color;
    rs->row_length = (size_t)fb->row_length;
    rs->height = fb->height;
    rs->y_up = fb->y_up;
    rs->format = fb->format;
    rs->early_depth = !rs->plain && rs->depth_bits && !(ctx->s.stencil.test && fb->stencil);
    rs->samples = ctx->occlusion != NULL;
    rs->ms = fb->samples ? (ctx->s.multisample.multisample ? 2 : 1) : 0;
    rs->ms_plain = rs->ms && fragment_plain_samples(ctx);
}

/* Returns how many of the span's fragments passed the depth test. */
static uint64_t plain_span(struct il_context *ctx, const struct plain_span *p, int64_t py, int64_t s0, int64_t s1,
                           int64_t w0, int64_t w1, int64_t w2)
{
    uint64_t passed = 0;
    int row = p->rs->y_up ? (int)py : p->rs->height - 1 - (int)py;
    uint8_t *out = p->rs->color + ((size_t)row * p->rs->row_length + (size_t)s0) * 4;
    size_t zi0 = (size_t)py * p->rs->width + (size_t)s0;
    if (p->constant && p->rs->depth_bits > 16 && p->rs->mask && (p->rs->func == GL_LESS || p->rs->func == GL_LEQUAL)) {
        /* the usual case, the same steps with the tests decided once */
        uint32_t *d = (uint32_t *)p->rs->depth + zi0;
        const int le = p->rs->func == GL_LEQUAL;
        int64_t j = 0, n = s1 - s0;
#if defined(__x86_64__)
        if (p->rs->avx2 && p->rs->depth_bits == 24 && n >= 4) { /* four at a time, the same operations */
            j = plain_span_constant_avx2(p, d, out, n, w1, w2, le, p->rs->samples ? &passed : NULL);
            w1 += j * p->step1;
            w2 += j * p->step2;
        }
#endif
        for (; j < n; j++, w1 += p->step1, w2 += p->step2) {
            double l1 = (double)w1 * p->inv_area, l2 = (double)w2 * p->inv_area;
            double z = p->z0 + l1 * p->dz1 + l2 * p->dz2 + p->zoffset;
            double v = il_clamp01(z) * p->rs->max + 0.5;
            uint32_t zi = v >= p->rs->max ? (uint32_t)p->rs->max : (uint32_t)v;
            if (zi < d[j] || (le && zi == d[j])) {
                d[j] = zi;
                memcpy(out + 4 * j, p->packed, 4); /* the client's buffer: any alignment */
                passed++;
            }
        }
        return passed;
    }
    int64_t from = s0;
#if defined(__x86_64__)
    if (p->rs->avx2 && !p->constant && s1 - s0 >= 4 &&
        (p->rs->depth_bits == 0 ||
         (p->rs->depth_bits == 24 && p->rs->mask && (p->rs->func == GL_LESS || p->rs->func == GL_LEQUAL)))) {
        /* four at a time, the same operations */
        int64_t j = plain_span_smooth_avx2(p, p->rs->depth_bits ? (uint32_t *)p->rs->depth + zi0 : NULL, out, s1 - s0,
                                           w0, w1, w2, p->rs->func == GL_LEQUAL, p->rs->format == IL_FMT_BGRA8,
                                           p->rs->samples ? &passed : NULL);
        from += j;
        w0 += j * p->step0;
        w1 += j * p->step1;
        w2 += j * p->step2;
        out += 4 * j;
    }
#endif
    for (int64_t px = from; px < s1; px++, w0 += p->step0, w1 += p->step1, w2 += p->step2, out += 4) {
        double l1 = (double)w1 * p->inv_area, l2 = (double)w2 * p->inv_area;
        if (p->rs->depth_bits) {
            double z = p->z0 + l1 * p->dz1 + l2 * p->dz2 + p->zoffset;
            double v = il_clamp01(z) * p->rs->max + 0.5;
            uint32_t zi = v >= p->rs->max ? (uint32_t)p->rs->max : (uint32_t)v;
            size_t i = zi0 + (size_t)(px - s0);
            if (p->rs->depth_bits == 16) {
                uint16_t *d = (uint16_t *)p->rs->depth + i;
                if (!fragment_compare(p->rs->func, zi, *d))
                    continue;
                if (p->rs->mask)
                    *d = (uint16_t)zi;
            } else {
                uint32_t *d = (uint32_t *)p->rs->depth + i;
                if (!fragment_compare(p->rs->func, zi, *d))
                    continue;
                if (p->rs->mask)
                    *d = zi;
            }
        }
        passed++;
        if (p->constant) {
            memcpy(out, p->packed, 4);
            continue;
        }
        double l0 = (double)w0 * p->inv_area;
        double p1 = l1 * p->iw[1], p2 = l2 * p->iw[2], r = 1.0 / (l0 * p->iw[0] + p1 + p2);
        float color[4];
#if defined(__x86_64__)
        if (p->rs->pairs) {
            __m128d P1 = _mm_set1_pd(p1), P2 = _mm_set1_pd(p2), R = _mm_set1_pd(r);
            for (int k = 0; k < 4; k += 2) {
                __m128d c = _mm_add_pd(_mm_loadu_pd(p->c0 + k),
                                       _mm_mul_pd(_mm_add_pd(_mm_mul_pd(P1, _mm_loadu_pd(p->d1 + k)),
                                                             _mm_mul_pd(P2, _mm_loadu_pd(p->d2 + k))), R));
                float t[4];
                _mm_storeu_ps(t, _mm_cvtpd_ps(c));
                color[k] = t[0];
                color[k + 1] = t[1];
            }
        } else
#endif
        for (int k = 0; k < 4; k++)
            color[k] = (float)(p->c0[k] + (p1 * p->d1[k] + p2 * p->d2[k]) * r);
        uint8_t packed[4];
        fragment_pack_plain(ctx, color, packed);
        memcpy(out, packed, 4);
    }
    return passed;
}

/* A triangle's vertices snapped (sub-pixel units), and twice its signed area. */
struct snapped { int32_t x[3], y[3]; int64_t area; };

static struct snapped snapped_of(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t x2, int32_t y2)
{
    struct snapped s = { { x0, x1, x2 }, { y0, y1, y2 }, 0 };
    s.area = ((int64_t)s.x[1] - s.x[0]) * ((int64_t)s.y[2] - s.y[0]) - ((int64_t)s.x[2] - s.x[0]) * ((int64_t)s.y[1] - s.y[0]);
    return s;
}

static struct snapped snap_triangle(const struct il_wvert *a, const struct il_wvert *b, const struct il_wvert *c)
{
    return snapped_of((int32_t)snap(a->x), (int32_t)snap(a->y), (int32_t)snap(b->x), (int32_t)snap(b->y),
                      (int32_t)snap(c->x), (int32_t)snap(c->y));
}

/* A triangle's interpolation (3.5.1), set up once by draw_triangle: its
 * fragment loop and the inspector's probe compute a fragment with these
 * same functions. */
struct interp {
    const struct il_wvert *v[3];
    double iw[3], inv_area, zoffset;
    int ncolors, constant;
    /* texture coordinates: (s, t, r, q)/w interpolate linearly, so each
     * N_k = sum l_i tex_ik / w_i has constant derivatives (the barycentric
     * weights' are e.a ONE / area per pixel in x, e.b ONE / area in y), and
     * s = N_s / N_q has the derivatives of a quotient */
    struct { double a[3][4], gx[4], gy[4]; } tx[IL_MAX_TEXTURE_UNITS];
};

/* The weights at edge values w0, w1, w2: written relative to v0, so that
 * an attribute equal at the three vertices (a flat colour, a constant
 * depth) is that value exactly; perspective: p_i = l_i / w_i over their
 * sum, by its reciprocal r, once per fragment. */
struct weights { double l0, l1, l2, p1, p2, r, z; };

static inline void interp_weights(const struct interp *t, int64_t w0, int64_t w1, int64_t w2, struct weights *o)
{
    o->l1 = (double)w1 * t->inv_area;
    o->l2 = (double)w2 * t->inv_area;
    o->l0 = (double)w0 * t->inv_area;
    o->z = t->v[0]->z + o->l1 * (t->v[1]->z - t->v[0]->z) + o->l2 * (t->v[2]->z - t->v[0]->z) + t->zoffset;
    o->p1 = o->l1 * t->iw[1];
    o->p2 = o->l2 * t->iw[2];
    o->r = 1.0 / (o->l0 * t->iw[0] + o->p1 + o->p2);
}

static inline void interp_colors(const struct interp *t, const struct weights *w, float colors[2][4])
{
    for (int c = 0; c < t->ncolors; c++)
        for (int k = 0; k < 4; k++) {
            double c0 = t->v[0]->color[c][k];
            colors[c][k] = t->constant ? (float)c0
                         : (float)(c0 + (w->p1 * (t->v[1]->color[c][k] - c0) + w->p2 * (t->v[2]->color[c][k] - c0)) * w->r);
        }
}

static inline void interp_texcoords(const struct il_context *ctx, const struct interp *t, const struct weights *w,
                                    struct il_texcoord tc[IL_MAX_TEXTURE_UNITS])
{
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        if (!ctx->texactive[u].tex)
            continue;
        double nk[4];
        for (int k = 0; k < 4; k++)
            nk[k] = w->l0 * t->tx[u].a[0][k] + w->l1 * t->tx[u].a[1][k] + w->l2 * t->tx[u].a[2][k];
        double iq = 1.0 / nk[3];
        double c3[3] = { nk[0] * iq, nk[1] * iq, nk[2] * iq };
        tc[u].s = c3[0]; tc[u].t = c3[1]; tc[u].r = c3[2];
        for (int k = 0; k < 3; k++) { /* (N_k' - s N_q') / N_q */
            tc[u].dx[k] = (t->tx[u].gx[k] - c3[k] * t->tx[u].gx[3]) * iq;
            tc[u].dy[k] = (t->tx[u].gy[k] - c3[k] * t->tx[u].gy[3]) * iq;
        }
    }
}

/* the fog coordinate, interpolated only when fog will use it */
static inline double interp_fog(const struct interp *t, const struct weights *w, int fogged)
{
    double f0 = t->v[0]->fog;
    return fogged ? f0 + (w->p1 * (t->v[1]->fog - f0) + w->p2 * (t->v[2]->fog - f0)) * w->r : f0;
}

static int stipple_passes(const struct il_context *ctx, int64_t px, int64_t py)
{
    unsigned sx = (unsigned)px & 31, sy = (unsigned)py & 31; /* 3.5.2: bit (x mod 32, y mod 32) */
    return (ctx->s.stipple.pattern[sy * 4 + sx / 8] >> (7 - sx % 8)) & 1;
}

/* The inspector (state/inspector.h): the fragment this triangle gives the
 * explained pixel, if it has one in this thread's rows, computed as the
 * loop below computes it and taken through the fragment operations
 * without a write, before the triangle is drawn. Its vertices are listed
 * in the order drawn (order: the fan's 0, 1, 2 as v[0..2] hold them). */
static void triangle_probe(struct il_context *ctx, const struct il_raster_state *rs, const struct interp *t,
                           const struct il_edge *const es[3], int64_t bx0, int64_t bx1, int64_t by0, int64_t by1,
                           struct rows rows, const uint8_t packed[4], uint32_t tag, int fan, int swapped)
{
    struct il_explain *e = ctx->explain;
    int64_t px = e->x, py = e->y;
    if (px < bx0 || px >= bx1 || py < by0 || py >= by1 ||
        (rows.count > 1 && raster_block_mod(py >> ROW_BLOCK_SHIFT, rows.count) != rows.index))
        return;
    int64_t cx = px * ONE + ONE / 2, cy = py * ONE + ONE / 2, w[3];
    for (int k = 0; k < 3; k++) {
        w[k] = es[k]->a * cx + es[k]->b * cy + es[k]->c;
        if (w[k] - es[k]->bias < 0)
            return;
    }
    if (rs->stipple && !stipple_passes(ctx, px, py))
        return;
    e->fragments++;
    struct weights wt;
    interp_weights(t, w[0], w[1], w[2], &wt);
    float colors[2][4], interpolated[2][4];
    memcpy(colors, t->v[0]->color, sizeof colors);
    interp_colors(t, &wt, colors);
    memcpy(interpolated, colors, sizeof colors);
    double texcoord[2][3] = { { 0 } };
    if (rs->texturing) {
        struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
        interp_texcoords(ctx, t, &wt, tc);
        texture_fragment(ctx, tc, colors[0]);
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS && u < 2; u++)
            if (ctx->texactive[u].tex) {
                texcoord[u][0] = tc[u].s; texcoord[u][1] = tc[u].t; texcoord[u][2] = tc[u].r;
            }
    }
    struct ilumina_fragment rec;
    int written;
    if (rs->plain) {
        uint8_t pk[4];
        if (t->constant) memcpy(pk, packed, 4);
        else fragment_pack_plain(ctx, colors[0], pk);
        written = fragment_plain_apply(ctx, (int)px, (int)py, il_clamp01(wt.z), pk, &rec);
        for (int k = 0; k < 4; k++) rec.after_sum[k] = rec.after_fog[k] = colors[0][k]; /* no sum, no fog */
    } else {
        written = fragment_apply(ctx, (int)px, (int)py, il_clamp01(wt.z), interp_fog(t, &wt, rs->fogged), colors, &rec);
    }
    memcpy(rec.interpolated, interpolated, sizeof interpolated);
    memcpy(rec.textured_color, colors[0], sizeof rec.textured_color);
    rec.textured = rs->texturing;
    memcpy(rec.texcoord, texcoord, sizeof texcoord);
    if (!written)
        return;
    double lin[3] = { wt.l0, wt.l1, wt.l2 };
    double per[3] = { wt.l0 * t->iw[0] * wt.r, wt.p1 * wt.r, wt.p2 * wt.r };
    explain_hit(ctx, tag, IL_WRITER_TRIANGLE, fan | (swapped ? EXPLAIN_SWAPPED : 0), lin, per, &rec);
}

/* ---- multisampled framebuffers (3.5.6) ---- */

_Static_assert(RASTER_SAMPLES == IL_MAX_SAMPLES, "a multisampled pixel's samples");

/* The columns [*s0, *s1) of [bx0, bx1) where each edge function, whose
 * values at column bx0 are w (less nothing: the bias is applied here), is
 * inside; in exact integers, as draw_triangle's rows find them. */
static void row_span(const struct il_edge *const es[3], const int64_t w[3], int64_t bx0, int64_t bx1, int64_t *s0,
                     int64_t *s1)
{
    int64_t a = bx0, b = bx1;
    for (int k = 0; k < 3 && a < b; k++) {
        int64_t step = es[k]->a * ONE, room = w[k] - es[k]->bias; /* room + step j >= 0 */
        if (step > 0) {
            int64_t j = room >= 0 ? 0 : floor_div(-room + step - 1, step, es[k]->inv);
            if (bx0 + j > a) a = bx0 + j;
        } else if (step < 0) {
            if (room < 0) { b = a; break; }
            int64_t j = floor_div(room, -step, es[k]->inv);
            if (bx0 + j + 1 < b) b = bx0 + j + 1;
        } else if (room < 0) {
            b = a;
        }
    }
    *s0 = a;
    *s1 = b;
}

/* A triangle into a multisampled framebuffer (rs->ms), on its own scalar
 * path. With MULTISAMPLE on (3.5.6) a sample is covered when its position
 * (coverage.h) is inside by the same exact edge functions and top-left
 * rule as a pixel centre; a pixel with a sample covered is a fragment.
 * Its colour, texture coordinates and fog coordinate are interpolated once,
 * at the pixel centre (3.2.1 allows any location in the pixel; llvmpipe
 * takes the centre too), or at its first covered sample when the centre
 * lies so far outside a steep perspective triangle that the
 * interpolation's denominator is not positive there; its depth at each
 * covered sample's position. With MULTISAMPLE off the pixel centres decide
 * coverage, as single-sampled, and a fragment covers every sample at the
 * centre's depth. fragment_write_samples does the rest, sample by sample.
 * The rows are this thread's (rows), so every thread count writes the
 * same bytes; there is no SIMD, so every level does. The inspector does
 * not explain these pixels. */
static void draw_triangle_ms(struct il_context *ctx, const struct il_raster_state *rs, const struct il_wvert *v0,
                             const struct il_wvert *v1, const struct il_wvert *v2, const struct snapped *sn,
                             double zoffset, struct rows rows)
{
    int64_t x0 = sn->x[0], y0 = sn->y[0], x1 = sn->x[1], y1 = sn->y[1], x2 = sn->x[2], y2 = sn->y[2];
    int64_t area = sn->area;
    const int per_sample = rs->ms == 2;
    const struct il_rect r = rs->bounds;
    int64_t minx = x0 < x1 ? (x0 < x2 ? x0 : x2) : (x1 < x2 ? x1 : x2);
    int64_t maxx = x0 > x1 ? (x0 > x2 ? x0 : x2) : (x1 > x2 ? x1 : x2);
    int64_t miny = y0 < y1 ? (y0 < y2 ? y0 : y2) : (y1 < y2 ? y1 : y2);
    int64_t maxy = y0 > y1 ? (y0 > y2 ? y0 : y2) : (y1 > y2 ? y1 : y2);
    int64_t bx0, bx1, by0, by1; /* the pixels whose samples (or centres) can lie inside */
    if (per_sample) {
        raster_sample_range(minx, maxx, r.x0, r.x1, &bx0, &bx1);
        raster_sample_range(miny, maxy, r.y0, r.y1, &by0, &by1);
    } else {
        raster_centre_range(minx, maxx, r.x0, r.x1, &bx0, &bx1);
        raster_centre_range(miny, maxy, r.y0, r.y1, &by0, &by1);
    }
    if (bx0 >= bx1 || by0 >= by1)
        return;
    if (!own_rows(rows, &by0, &by1))
        return;
    int swapped = area < 0;
    struct il_edge e0, e1, e2;
    raster_triangle_edges(x0, y0, x1, y1, x2, y2, swapped, &e0, &e1, &e2);
    if (swapped) {
        const struct il_wvert *t = v1; v1 = v2; v2 = t;
        area = -area;
    }
    for (struct il_edge *e = &e0; e; e = e == &e0 ? &e1 : e == &e1 ? &e2 : NULL)
        if (e->a != 0) /* the rows' span bounds by reciprocals */
            e->inv = 1.0 / (double)((e->a < 0 ? -e->a : e->a) * ONE);
    const struct il_edge *const es[3] = { &e0, &e1, &e2 };
    struct interp ti;
    ti.v[0] = v0; ti.v[1] = v1; ti.v[2] = v2;
    ti.iw[0] = 1.0 / v0->w; ti.iw[1] = 1.0 / v1->w; ti.iw[2] = 1.0 / v2->w;
    ti.inv_area = 1.0 / (double)area;
    ti.zoffset = zoffset;
    ti.ncolors = rs->ncolors;
    const int texturing = rs->texturing;
    if (texturing) {
        double dlx[3], dly[3];
        for (int i = 0; i < 3; i++) {
            dlx[i] = (double)(es[i]->a * ONE) * ti.inv_area;
            dly[i] = (double)(es[i]->b * ONE) * ti.inv_area;
        }
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
            if (!ctx->texactive[u].tex)
                continue;
            for (int k = 0; k < 4; k++) {
                ti.tx[u].gx[k] = ti.tx[u].gy[k] = 0.0;
                for (int i = 0; i < 3; i++) {
                    ti.tx[u].a[i][k] = ti.v[i]->tex[u][k] * ti.iw[i];
                    ti.tx[u].gx[k] += dlx[i] * ti.tx[u].a[i][k];
                    ti.tx[u].gy[k] += dly[i] * ti.tx[u].a[i][k];
                }
            }
        }
    }
    int constant = 1;
    for (int c = 0; c < ti.ncolors; c++)
        for (int k = 0; k < 4; k++)
            constant &= v0->color[c][k] == v1->color[c][k] && v0->color[c][k] == v2->color[c][k];
    ti.constant = constant;
    const double dz1 = v1->z - v0->z, dz2 = v2->z - v0->z;
    /* the positions coverage is taken at: the samples', or the centre's four times */
    int32_t ox[RASTER_SAMPLES], oy[RASTER_SAMPLES];
    for (int k = 0; k < RASTER_SAMPLES; k++) {
        ox[k] = per_sample ? RASTER_SAMPLE_X[k] : ONE / 2;
        oy[k] = per_sample ? RASTER_SAMPLE_Y[k] : ONE / 2;
    }
    const int positions = per_sample ? RASTER_SAMPLES : 1;
    const int ms_plain = rs->ms_plain;
    /* a constant colour on the plain path is packed once */
    uint8_t packed[4] = { 0, 0, 0, 0 };
    if (ms_plain && constant)
        fragment_pack_plain(ctx, v0->color[0], packed);
    const int64_t step[3] = { e0.a * ONE, e1.a * ONE, e2.a * ONE };
    const double inv_area = ti.inv_area, zbase = v0->z + zoffset;
    uint64_t passed = 0;
    for (int64_t py = by0; py < by1; py++) {
        if (rows.count > 1 && raster_block_mod(py >> ROW_BLOCK_SHIFT, rows.count) != rows.index) {
            py = (own_block_from(py >> ROW_BLOCK_SHIFT, rows) << ROW_BLOCK_SHIFT) - 1;
            continue;
        }
        /* each position's span in this row, and their union */
        int64_t s0[RASTER_SAMPLES], s1[RASTER_SAMPLES], ws[RASTER_SAMPLES][3], u0 = bx1, u1 = bx0;
        for (int k = 0; k < positions; k++) {
            int64_t cx = bx0 * ONE + ox[k], cy = py * ONE + oy[k];
            for (int i = 0; i < 3; i++)
                ws[k][i] = es[i]->a * cx + es[i]->b * cy + es[i]->c;
            row_span(es, ws[k], bx0, bx1, &s0[k], &s1[k]);
            if (s0[k] < s1[k]) {
                u0 = s0[k] < u0 ? s0[k] : u0;
                u1 = s1[k] > u1 ? s1[k] : u1;
            }
        }
        if (u0 >= u1)
            continue;
        /* the edge values at the span's first pixel: at each position and at the centre */
        int64_t wc[3];
        for (int i = 0; i < 3; i++) {
            for (int k = 0; k < positions; k++)
                ws[k][i] += (u0 - bx0) * step[i];
            wc[i] = es[i]->a * (u0 * ONE + ONE / 2) + es[i]->b * (py * ONE + ONE / 2) + es[i]->c;
        }
        const int row = rs->y_up ? (int)py : rs->height - 1 - (int)py;
        for (int64_t px = u0; px < u1; px++) {
            if (px > u0)
                for (int i = 0; i < 3; i++) {
                    for (int k = 0; k < positions; k++)
                        ws[k][i] += step[i];
                    wc[i] += step[i];
                }
            unsigned mask = 0;
            for (int k = 0; k < positions; k++)
                mask |= (unsigned)(px >= s0[k] && px < s1[k]) << k;
            if (!mask)
                continue;
            if (rs->stipple && !stipple_passes(ctx, px, py))
                continue;
            int first = 0;
            while (!(mask & (1u << first)))
                first++;
            if (!per_sample)
                mask = (1u << RASTER_SAMPLES) - 1;
            double z[RASTER_SAMPLES];
            for (int k = 0; k < RASTER_SAMPLES; k++)
                if (mask & (1u << k)) {
                    const int64_t *w = ws[per_sample ? k : 0];
                    z[k] = il_clamp01(zbase + (double)w[1] * inv_area * dz1 + (double)w[2] * inv_area * dz2);
                }
            const size_t zi0 = (size_t)py * rs->width + (size_t)px;
            if (ms_plain && rs->depth_bits) { /* the depth test per sample first, as the plain path does */
                for (int k = 0; k < RASTER_SAMPLES; k++) {
                    if (!(mask & (1u << k)))
                        continue;
                    double v = z[k] * rs->max + 0.5; /* fb_depth_fixed's value */
                    uint32_t zi = v >= rs->max ? (uint32_t)rs->max : (uint32_t)v;
                    void *d = ctx->draw_samples[k].depth;
                    uint32_t stored = rs->depth_bits == 16 ? ((uint16_t *)d)[zi0] : ((uint32_t *)d)[zi0];
                    if (!fragment_compare(rs->func, zi, stored)) {
                        mask &= ~(1u << k);
                        continue;
                    }
                    if (rs->mask) {
                        if (rs->depth_bits == 16) ((uint16_t *)d)[zi0] = (uint16_t)zi;
                        else ((uint32_t *)d)[zi0] = zi;
                    }
                }
                if (!mask)
                    continue;
            }
            float colors[2][4];
            struct weights wt;
            if (!(ms_plain && constant)) {
                /* colour, texture and fog at the centre (or the first covered sample) */
                interp_weights(&ti, wc[0], wc[1], wc[2], &wt);
                if (!(wt.r > 0.0 && wt.r <= DBL_MAX))
                    interp_weights(&ti, ws[first][0], ws[first][1], ws[first][2], &wt);
                memcpy(colors, v0->color, sizeof colors);
                interp_colors(&ti, &wt, colors);
            }
            if (ms_plain) { /* packed once, written to the samples that passed */
                uint8_t pk[4];
                if (constant)
                    memcpy(pk, packed, 4);
                else
                    fragment_pack_plain(ctx, colors[0], pk);
                size_t at = ((size_t)row * rs->row_length + (size_t)px) * 4;
                for (int k = 0; k < RASTER_SAMPLES; k++)
                    if (mask & (1u << k)) {
                        memcpy((uint8_t *)ctx->draw_samples[k].color + at, pk, 4);
                        passed++;
                    }
                continue;
            }
            if (texturing) {
                struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
                interp_texcoords(ctx, &ti, &wt, tc);
                texture_fragment(ctx, tc, colors[0]);
            }
            passed += (uint64_t)fragment_write_samples(ctx, (int)px, (int)py, mask, z, interp_fog(&ti, &wt, rs->fogged),
                                                       (const float (*)[4])colors);
        }
    }
    if (rs->samples) /* this thread's own counter, as draw_triangle's */
        ctx->samples[rows.index].n += passed;
}

static void draw_triangle(struct il_context *ctx, const struct il_raster_state *rs, const struct il_wvert *v0,
                          const struct il_wvert *v1, const struct il_wvert *v2, const struct snapped *sn,
                          double zoffset, struct rows rows, uint32_t tag, int fan)
{
    int64_t x0 = sn->x[0], y0 = sn->y[0], x1 = sn->x[1], y1 = sn->y[1], x2 = sn->x[2], y2 = sn->y[2];
    /* rejected before setup: no area, or no pixel centre of this thread's
     * rows in the bounding box */
    int64_t area = sn->area;
    if (area == 0)
        return;
    if (rs->ms) { /* a multisampled framebuffer: its own path */
        draw_triangle_ms(ctx, rs, v0, v1, v2, sn, zoffset, rows);
        return;
    }
    const struct il_rect r = rs->bounds;
    int64_t minx = x0 < x1 ? (x0 < x2 ? x0 : x2) : (x1 < x2 ? x1 : x2);
    int64_t maxx = x0 > x1 ? (x0 > x2 ? x0 : x2) : (x1 > x2 ? x1 : x2);
    int64_t miny = y0 < y1 ? (y0 < y2 ? y0 : y2) : (y1 < y2 ? y1 : y2);
    int64_t maxy = y0 > y1 ? (y0 > y2 ? y0 : y2) : (y1 > y2 ? y1 : y2);
    int64_t bx0, bx1, by0, by1; /* the pixels whose centres can lie inside */
    raster_centre_range(minx, maxx, r.x0, r.x1, &bx0, &bx1);
    raster_centre_range(miny, maxy, r.y0, r.y1, &by0, &by1);
    if (bx0 >= bx1 || by0 >= by1)
        return;
    if (!own_rows(rows, &by0, &by1))
        return;
    int swapped = area < 0;
    struct il_edge e0, e1, e2; /* e0 is opposite v0, and so on */
    raster_triangle_edges(x0, y0, x1, y1, x2, y2, swapped, &e0, &e1, &e2);
    if (swapped) { /* make it counter-clockwise */
        const struct il_wvert *t = v1; v1 = v2; v2 = t;
        area = -area;
    }
    if (by1 - by0 >= 4) /* the rows' span bounds by reciprocals: three divisions, once */
        for (struct il_edge *e = &e0; e; e = e == &e0 ? &e1 : e == &e1 ? &e2 : NULL)
            if (e->a != 0)
                e->inv = 1.0 / (double)((e->a < 0 ? -e->a : e->a) * ONE);
    const int stipple = rs->stipple, fogged = rs->fogged, plain = rs->plain, early_depth = rs->early_depth;

    /* perspective: interpolate c/w and 1/w */
    struct interp ti; /* filled field by field: the texture part only when texturing */
    ti.v[0] = v0; ti.v[1] = v1; ti.v[2] = v2;
    ti.iw[0] = 1.0 / v0->w; ti.iw[1] = 1.0 / v1->w; ti.iw[2] = 1.0 / v2->w;
    ti.inv_area = 1.0 / (double)area;
    ti.zoffset = zoffset;
    ti.ncolors = rs->ncolors;
    const double inv_area = ti.inv_area;
    const struct il_wvert *const *v = ti.v;
    const int texturing = rs->texturing;
    if (texturing) {
        double dlx[3] = { (double)(e0.a * ONE) * inv_area, (double)(e1.a * ONE) * inv_area, (double)(e2.a * ONE) * inv_area };
        double dly[3] = { (double)(e0.b * ONE) * inv_area, (double)(e1.b * ONE) * inv_area, (double)(e2.b * ONE) * inv_area };
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
            if (!ctx->texactive[u].tex)
                continue;
            for (int k = 0; k < 4; k++) {
                ti.tx[u].gx[k] = ti.tx[u].gy[k] = 0.0;
                for (int i = 0; i < 3; i++) {
                    ti.tx[u].a[i][k] = v[i]->tex[u][k] * ti.iw[i];
                    ti.tx[u].gx[k] += dlx[i] * ti.tx[u].a[i][k];
                    ti.tx[u].gy[k] += dly[i] * ti.tx[u].a[i][k];
                }
            }
        }
    }
    /* colours the same at the three vertices (flat shading, or a constant
     * colour) are that colour everywhere: no interpolation. The secondary
     * colour is interpolated only when the colour sum will add it. */
    const int ncolors = rs->ncolors;
    int constant = 1;
    for (int c = 0; c < ncolors; c++)
        for (int k = 0; k < 4; k++)
            constant &= v0->color[c][k] == v1->color[c][k] && v0->color[c][k] == v2->color[c][k];
    ti.constant = constant;
    float colors[2][4];
    memcpy(colors, v0->color, sizeof colors);
    uint8_t packed[4] = { 0, 0, 0, 0 };
    if (plain && constant) /* else each fragment packs its own */
        fragment_pack_plain(ctx, colors[0], packed);
    const int fast = plain && !stipple;
    struct plain_span ps = {
        .rs = rs, .inv_area = inv_area, .z0 = v0->z, .dz1 = v1->z - v0->z, .dz2 = v2->z - v0->z,
        .zoffset = zoffset, .iw = { ti.iw[0], ti.iw[1], ti.iw[2] },
        .step0 = e0.a * ONE, .step1 = e1.a * ONE, .step2 = e2.a * ONE, .constant = constant,
    };
    memcpy(ps.packed, packed, 4);
    for (int k = 0; k < 4; k++) { /* (double)c1 - c0, as the general loop computes it */
        ps.c0[k] = v0->color[0][k];
        ps.d1[k] = v1->color[0][k] - ps.c0[k];
        ps.d2[k] = v2->color[0][k] - ps.c0[k];
    }
    const struct il_edge *const es[3] = { &e0, &e1, &e2 };
    if (tag && ctx->explain)
        triangle_probe(ctx, rs, &ti, es, bx0, bx1, by0, by1, rows, packed, tag, fan, swapped);
    /* a narrow triangle's spans: every column tested at once */
    uint8_t ns0[NARROW_ROWS], ns1[NARROW_ROWS];
    int narrow = 0;
#if defined(__x86_64__)
    if (rs->avx2 && bx1 - bx0 <= NARROW_COLUMNS && by1 - by0 >= 2 && by1 - by0 <= NARROW_ROWS) {
        int64_t cy = by0 * ONE + ONE / 2, cx = bx0 * ONE + ONE / 2, room[3], xstep[3], ystep[3];
        for (int k = 0; k < 3; k++) {
            room[k] = es[k]->a * cx + es[k]->b * cy + es[k]->c - es[k]->bias;
            xstep[k] = es[k]->a * ONE;
            ystep[k] = es[k]->b * ONE;
        }
        narrow_spans_avx2(room, xstep, ystep, (int)(bx1 - bx0), (int)(by1 - by0), ns0, ns1);
        narrow = 1;
    }
#endif
    uint64_t passed = 0; /* fragments that pass the depth test (4.1.7) */
    for (int64_t py = by0; py < by1; py++) {
        if (rows.count > 1 && raster_block_mod(py >> ROW_BLOCK_SHIFT, rows.count) != rows.index) {
            /* on to the first row of this thread's next block */
            py = (own_block_from(py >> ROW_BLOCK_SHIFT, rows) << ROW_BLOCK_SHIFT) - 1;
            continue;
        }
        int64_t cy = py * ONE + ONE / 2, cx = bx0 * ONE + ONE / 2;
        int64_t w0 = e0.a * cx + e0.b * cy + e0.c;
        int64_t w1 = e1.a * cx + e1.b * cy + e1.c;
        int64_t w2 = e2.a * cx + e2.b * cy + e2.c;
        /* the row's span: the columns where every edge function, linear in
         * x, passes its test, in exact integers (the same pixels as testing
         * each one) */
        int64_t s0 = bx0, s1 = bx1;
        const int64_t wv[3] = { w0, w1, w2 };
        if (narrow) {
            s0 = bx0 + ns0[py - by0];
            s1 = bx0 + ns1[py - by0];
        } else if (bx1 - bx0 == 1) { /* one column (a tiny triangle): the loop below's bounds, directly */
            if (w0 - e0.bias < 0 || w1 - e1.bias < 0 || w2 - e2.bias < 0)
                continue;
        } else for (int k = 0; k < 3 && s0 < s1; k++) {
            int64_t step = es[k]->a * ONE, room = wv[k] - es[k]->bias; /* room + step j >= 0 */
            if (step > 0) { /* the first j: ceil(-room / step) */
                int64_t j = room >= 0 ? 0 : floor_div(-room + step - 1, step, es[k]->inv);
                if (bx0 + j > s0) s0 = bx0 + j;
            } else if (step < 0) {
                if (room < 0) { s1 = s0; break; }
                int64_t j = floor_div(room, -step, es[k]->inv); /* the last j with room + step j >= 0 */
                if (bx0 + j + 1 < s1) s1 = bx0 + j + 1;
            } else if (room < 0) {
                s1 = s0;
            }
        }
        if (s0 >= s1)
            continue;
        w0 += (s0 - bx0) * e0.a * ONE;
        w1 += (s0 - bx0) * e1.a * ONE;
        w2 += (s0 - bx0) * e2.a * ONE;
        if (fast) {
            passed += plain_span(ctx, &ps, py, s0, s1, w0, w1, w2);
            continue;
        }
        for (int64_t px = s0; px < s1; px++, w0 += e0.a * ONE, w1 += e1.a * ONE, w2 += e2.a * ONE) {
            struct weights wt;
            interp_weights(&ti, w0, w1, w2, &wt);
            if (stipple && !stipple_passes(ctx, px, py))
                continue;
            /* early depth rejection: the test fragment_write makes, before the work it would discard */
            if (early_depth && !fragment_compare(rs->func, fb_depth_fixed(&ctx->draw_planes, il_clamp01(wt.z)),
                                                 fb_depth_get(&ctx->draw_planes, (int)px, (int)py)))
                continue;
            if (!constant || texturing) /* texturing replaced the last fragment's primary colour */
                interp_colors(&ti, &wt, colors);
            if (texturing) {
                struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
                interp_texcoords(ctx, &ti, &wt, tc);
                texture_fragment(ctx, tc, colors[0]);
            }
            if (plain) {
                if (!constant)
                    fragment_pack_plain(ctx, colors[0], packed);
                passed += (uint64_t)fragment_write_plain(ctx, (int)px, (int)py, il_clamp01(wt.z), packed);
                continue;
            }
            passed += (uint64_t)fragment_write_unexplained(ctx, (int)px, (int)py, il_clamp01(wt.z),
                                                           interp_fog(&ti, &wt, fogged), colors);
        }
    }
    if (rs->samples) /* this thread's own counter: no other thread writes it during this draw */
        ctx->samples[rows.index].n += passed;
}

void raster_polygon_rows(struct il_context *ctx, const struct il_raster_state *rs, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count)
{
    for (int i = 1; i + 1 < n; i++) { /* a fan, as raster_polygon */
        struct snapped sn = sx ? snapped_of(sx[0], sy[0], sx[i], sy[i], sx[i + 1], sy[i + 1]) /* given */
                               : snap_triangle(&v[0], &v[i], &v[i + 1]);
        draw_triangle(ctx, rs, &v[0], &v[i], &v[i + 1], &sn, zoffset, (struct rows){ index, count }, 0, 0);
    }
}

void raster_part_run(struct il_context *ctx, void (*walk)(void *arg, const void *part), void *arg)
{
    struct il_raster_state rs;
    raster_state_init(ctx, &rs);
    walk(arg, &rs);
}

void raster_part_polygon(struct il_context *ctx, const void *part, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count)
{
    raster_polygon_rows(ctx, part, v, n, sx, sy, zoffset, index, count);
}

/* The row blocks holding the pixel-centre rows inside r of a polygon
 * whose snapped vertices span miny .. maxy (ms 2: the rows of its
 * samples, rs->ms): [*b0, *b1]; 0 if none. */
static int box_blocks(const struct il_rect *r, int64_t miny, int64_t maxy, int ms, int64_t *b0, int64_t *b1)
{
    int64_t by0, by1;
    if (ms == 2)
        raster_sample_range(miny, maxy, r->y0, r->y1, &by0, &by1);
    else
        raster_centre_range(miny, maxy, r->y0, r->y1, &by0, &by1);
    if (by0 >= by1)
        return 0;
    *b0 = by0 >> ROW_BLOCK_SHIFT;
    *b1 = (by1 - 1) >> ROW_BLOCK_SHIFT;
    return 1;
}

/* ---- the queue ---- */

#define QUEUE_MAX 2048

/* A queue drawn while the caller goes on (raster_end_draw) holds fewer
 * pixels than this; a larger one is worth every thread at once. */
#define ASYNC_PIXELS 131072.0
/* A draw that ends with fewer triangles than this queued (and fewer
 * pixels than ASYNC_PIXELS) leaves them for the next draw's: handing
 * over so little would cost more than it overlaps. */
#define HANDOFF_TRIANGLES 512
/* How many untextured fragments a textured one costs, roughly: a
 * textured queue is worth every thread at this fraction of the pixels. */
#define TEXTURED_PIXEL_COST 8.0

/* The queue keeps, besides the triangles, the state to draw them with
 * (read when the first came), and, when every thread draws it at once,
 * each thread's list of those that can reach its row blocks, so that a
 * thread sets up only its own. */
struct il_tri_queue {
    struct queued {              /* a fan of one or two triangles: a triangle or a quad */
        struct il_wvert v[4];
        int32_t sx[4], sy[4];    /* snapped (raster_snap_fixed) */
        double zoffset;
        uint32_t tag;            /* the inspector's candidate, or 0 (state/inspector.h) */
        int fan;                 /* the fan index of its first triangle in the polygon */
        int n;                   /* 3 or 4 */
    } t[QUEUE_MAX];
    int n;
    double pixels;               /* the bounding boxes' areas, roughly */
    int threads;                 /* the pool's, when the queue was made */
    int binned;                  /* bin and nbin are made (queue_bin) */
    int nbin[IL_MAX_THREADS];
    uint16_t bin[IL_MAX_THREADS][QUEUE_MAX];
    struct il_context *ctx;
    struct il_raster_state rs;
};

static struct il_tri_queue *queue_new(void)
{
    struct il_tri_queue *q = calloc(1, sizeof *q);
    if (q)
        q->threads = threads_count();
    return q;
}

static void queue_reset(struct il_tri_queue *q)
{
    q->n = 0;
    q->pixels = 0.0;
    q->binned = 0;
}

static void pending_update(struct il_context *ctx)
{
    ctx->tris_pending = ctx->tris_async || (ctx->tris && ctx->tris->n > 0);
}

static void raster_handoff(struct il_context *ctx);

/* Entries ahead of the one being drawn are fetched into the cache: one
 * thread queues them and another draws them, and without this each
 * entry's first read waits for its lines to come across from the other
 * core. */
#define QUEUE_PREFETCH 2
static inline void queued_prefetch(const struct queued *t)
{
    for (size_t b = 0; b < sizeof *t; b += 64)
        __builtin_prefetch((const char *)t + b, 0);
}

/* An entry's fan triangles, in order, in the rows of thread index of count. */
static void draw_queued(struct il_context *ctx, const struct il_raster_state *rs, const struct queued *t,
                        struct rows rows)
{
    for (int i = 1; i + 1 < t->n; i++) {
        struct snapped sn = snapped_of(t->sx[0], t->sy[0], t->sx[i], t->sy[i], t->sx[i + 1], t->sy[i + 1]);
        draw_triangle(ctx, rs, &t->v[0], &t->v[i], &t->v[i + 1], &sn, t->zoffset, rows, t->tag, t->fan + i - 1);
    }
}

struct il_wvert *raster_fan_slot(struct il_context *ctx)
{
    struct il_tri_queue *q = ctx->tris;
    if (!q)
        q = ctx->tris = queue_new();
    if (!q)
        return NULL;
    if (q->n == QUEUE_MAX) {
        raster_handoff(ctx);
        q = ctx->tris; /* the handoff may have swapped the queues */
    }
    return q->t[q->n].v;
}

void raster_fan_commit(struct il_context *ctx, int n, const int32_t *given_x, const int32_t *given_y, double zoffset,
                       int fan)
{
    struct il_tri_queue *q = ctx->tris;
    struct queued *t = &q->t[q->n];
    for (int i = 0; i < n; i++) { /* snapped here (or given), so that a polygon of no area is not queued */
        t->sx[i] = given_x ? given_x[i] : (int32_t)snap(t->v[i].x);
        t->sy[i] = given_y ? given_y[i] : (int32_t)snap(t->v[i].y);
    }
    int area = 0;
    for (int i = 1; i + 1 < n; i++)
        area |= snapped_of(t->sx[0], t->sy[0], t->sx[i], t->sy[i], t->sx[i + 1], t->sy[i + 1]).area != 0;
    if (!area)
        return;
    if (q->n == 0) { /* the state its triangles are drawn with */
        q->ctx = ctx;
        raster_state_init(ctx, &q->rs);
    }
    q->n++;
    ctx->tris_pending = 1;
    int32_t minx = t->sx[0], maxx = t->sx[0], miny = t->sy[0], maxy = t->sy[0];
    for (int i = 1; i < n; i++) {
        minx = t->sx[i] < minx ? t->sx[i] : minx; maxx = t->sx[i] > maxx ? t->sx[i] : maxx;
        miny = t->sy[i] < miny ? t->sy[i] : miny; maxy = t->sy[i] > maxy ? t->sy[i] : maxy;
    }
    t->n = n;
    t->zoffset = zoffset;
    t->tag = ctx->explain_tag;
    t->fan = fan;
    q->pixels += ((double)(maxx - minx) / ONE + 1) * ((double)(maxy - miny) / ONE + 1);
}

void raster_fan(struct il_context *ctx, const struct il_wvert *const *v, int n, double zoffset, int fan)
{
    struct il_wvert *slot = raster_fan_slot(ctx);
    if (!slot) { /* no memory for a queue: draw now */
        int32_t sx[4], sy[4];
        for (int i = 0; i < n; i++) {
            sx[i] = (int32_t)snap(v[i]->x);
            sy[i] = (int32_t)snap(v[i]->y);
        }
        struct il_raster_state rs;
        raster_state_init(ctx, &rs);
        for (int i = 1; i + 1 < n; i++) {
            struct snapped sn = snapped_of(sx[0], sy[0], sx[i], sy[i], sx[i + 1], sy[i + 1]);
            draw_triangle(ctx, &rs, v[0], v[i], v[i + 1], &sn, zoffset, (struct rows){ 0, 1 }, ctx->explain_tag,
                          fan + i - 1);
        }
        return;
    }
    for (int i = 0; i < n; i++) slot[i] = *v[i];
    raster_fan_commit(ctx, n, NULL, NULL, zoffset, fan);
}

/* Each thread's list of the triangles that can reach its row blocks, for
 * a queue drawn by all of them at once. */
static void queue_bin(struct il_tri_queue *q)
{
    memset(q->nbin, 0, sizeof q->nbin);
    for (int i = 0; i < q->n; i++) {
        const int32_t *y = q->t[i].sy;
        int64_t lo = y[0], hi = y[0], b0, b1;
        for (int k = 1; k < q->t[i].n; k++) {
            lo = y[k] < lo ? y[k] : lo;
            hi = y[k] > hi ? y[k] : hi;
        }
        if (!box_blocks(&q->rs.bounds, lo, hi, q->rs.ms, &b0, &b1))
            continue;
        if (b1 - b0 + 1 >= q->threads)
            for (int k = 0; k < q->threads; k++) q->bin[k][q->nbin[k]++] = (uint16_t)i;
        else
            for (int64_t bl = b0; bl <= b1; bl++) { /* distinct threads */
                int k = (int)(bl % q->threads);
                q->bin[k][q->nbin[k]++] = (uint16_t)i;
            }
    }
    q->binned = 1;
}

/* A queue's triangles in order, in the rows of thread index of count. */
static void queue_job(void *arg, int index, int count)
{
    const struct il_tri_queue *q = arg;
    if (q->binned && count == q->threads && count > 1) { /* this thread's bin */
        const uint16_t *bin = q->bin[index];
        for (int j = 0; j < q->nbin[index]; j++) {
            if (j + QUEUE_PREFETCH < q->nbin[index])
                queued_prefetch(&q->t[bin[j + QUEUE_PREFETCH]]);
            draw_queued(q->ctx, &q->rs, &q->t[bin[j]], (struct rows){ index, count });
        }
        return;
    }
    for (int i = 0; i < q->n; i++) {
        if (i + QUEUE_PREFETCH < q->n)
            queued_prefetch(&q->t[i + QUEUE_PREFETCH]);
        draw_queued(q->ctx, &q->rs, &q->t[i], (struct rows){ index, count });
    }
}

/* The queue handed over last is drawn. */
static void finish_async(struct il_context *ctx)
{
    if (!ctx->tris_async)
        return;
    threads_finish();
    queue_reset(ctx->tris_spare);
    ctx->tris_async = 0;
}

/* Draw the queue now: on every thread when it is large enough (a small
 * one draws on the calling thread: waking the pool would cost more than
 * it saves). */
static void draw_now(struct il_tri_queue *q)
{
    /* a textured fragment costs several untextured ones */
    double enough = q->rs.texturing ? threads_parallel_pixels() / TEXTURED_PIXEL_COST : threads_parallel_pixels();
    int parallel = q->pixels >= enough && q->threads > 1;
    if (parallel)
        queue_bin(q);
    if (!(parallel && threads_run(queue_job, q)))
        queue_job(q, 0, 1);
    queue_reset(q);
}

void raster_flush(struct il_context *ctx)
{
    finish_async(ctx);
    if (ctx->tris && ctx->tris->n > 0)
        draw_now(ctx->tris);
    pending_update(ctx);
}

/* The queue is handed to the pool's other threads, which draw it while
 * this one goes on assembling the next (into the spare queue): the vertex
 * stage and the rasterizer overlap. Queues are drawn one after the
 * other, in order, so every pixel still sees its fragments in submission
 * order. Drawn at once instead: large queues (every thread at once pays
 * more), and textured ones (their texture objects may be shared with
 * contexts on other threads, and the draw that follows rewrites the
 * units' derived state). */
static void raster_handoff(struct il_context *ctx)
{
    finish_async(ctx);
    struct il_tri_queue *q = ctx->tris;
    if (!q || q->n == 0) {
        pending_update(ctx);
        return;
    }
    if (q->rs.texturing || q->pixels >= ASYNC_PIXELS || q->threads < 2 ||
        (!ctx->tris_spare && !(ctx->tris_spare = queue_new()))) {
        draw_now(q);
        pending_update(ctx);
        return;
    }
    ctx->tris = ctx->tris_spare;
    ctx->tris_spare = q;
    if (threads_start(queue_job, q)) {
        ctx->tris_async = 1;
    } else { /* the pool is busy: draw it here */
        ctx->tris_spare = ctx->tris;
        ctx->tris = q;
        draw_now(q);
    }
    pending_update(ctx);
}

void raster_check_queue(struct il_context *ctx)
{
    struct il_tri_queue *q = ctx->tris;
    if (!q || q->n == 0)
        return;
    struct il_raster_state now;
    raster_state_init(ctx, &now);
    if (memcmp(&now, &q->rs, sizeof now) != 0) /* the queue was made under other state */
        raster_handoff(ctx);
}

void raster_end_draw(struct il_context *ctx)
{
    /* a few untextured triangles wait for the next draw's (the next
     * command that is not a vertex's draws them, IL_OUTSIDE_BEGIN_END):
     * handing over every small draw would cost more than it overlaps */
    struct il_tri_queue *q = ctx->tris;
    if (q && q->n > 0 && (q->n < HANDOFF_TRIANGLES || q->rs.texturing) && q->pixels < ASYNC_PIXELS && q->threads > 1)
        return;
    raster_handoff(ctx);
}

void raster_discard(struct il_context *ctx)
{
    finish_async(ctx);
    if (ctx->tris)
        queue_reset(ctx->tris);
    pending_update(ctx);
}

void raster_context_end(struct il_context *ctx)
{
    finish_async(ctx);
    free(ctx->tris);
    free(ctx->tris_spare);
    ctx->tris = ctx->tris_spare = NULL;
    ctx->tris_pending = 0;
}
