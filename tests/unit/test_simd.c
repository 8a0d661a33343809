/* test_simd.c: every SIMD lighting kernel the processor can run gives the
 * scalar reference's bits (issue 7, determinism at every SIMD width).
 *
 * Random lighting states (every kind of light, local and infinite viewers,
 * one and two faces, separate specular, whole and fractional exponents,
 * cutoffs that split a batch) and random vertices, with special values
 * mixed in: zeros of both signs, NaN, infinities, huge and tiny numbers,
 * a vertex at a light's position, runs of repeated vertices, and batch
 * lengths that are not a multiple of any vector width. Each kernel's
 * output, and its sums before clamping (in double, where a difference
 * in the last bit shows), are compared with light_eval_batch_scalar's,
 * bit for bit.
 *
 * The AVX2 spans (raster/span_avx2.c) are held the same way to the
 * scalar steps of the plain fragment path, written out here: random spans
 * whose depths straddle 0 and 1 and fall near the rounding points of the
 * 24-bit conversion, over random stored depths, with LESS and LEQUAL; and
 * perspective-interpolated colours, some at the 8-bit rounding points,
 * in both byte orders, with and without the depth test. The narrow
 * spans (every column of a row tested at once) are held to each pixel's
 * three edge tests. (The spans'
 * results are bytes: a last-bit change in an intermediate shows only when
 * it crosses a rounding point, so these checks catch a changed operation
 * often, not always; the scenes of the determinism test add millions of
 * fragments.) */
#include "../common/check.h"

#include "core/simd.h"
#include "raster/span.h"
#include "vertex/light.h"

#include <stdint.h>
#include <string.h>

static uint64_t rng = 0x243f6a8885a308d3ull;
static uint64_t next(void)
{
    rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17;
    return rng;
}
static double unit(void) { return (double)(next() >> 11) * 0x1.0p-53; }
static double range(double lo, double hi) { return lo + (hi - lo) * unit(); }

static double special(void)
{
    static const double s[] = { 0.0, -0.0, 1.0, -1.0, 1e300, -1e300, 1e-300, 0x1.0p-1074 };
    switch (next() % 11) {
    case 0: return 0.0 / 0.0;
    case 1: return 1.0 / 0.0;
    case 2: return -1.0 / 0.0;
    default: return s[next() % 8];
    }
}

/* mostly ordinary values, now and then a special one */
static double value(double lo, double hi, int specials)
{
    return specials && next() % 16 == 0 ? special() : range(lo, hi);
}

static void random_state(struct il_derived *d, int specials)
{
    memset(d, 0, sizeof *d);
    d->nlights = (unsigned)(next() % (IL_MAX_LIGHTS + 1));
    if (next() % 4 == 0) d->nlights = 1;
    d->local_viewer = next() % 2;
    d->separate_specular = next() % 2;
    d->two_side = next() % 2;
    int all_directional = next() % 3 == 0;
    for (unsigned j = 0; j < d->nlights; j++) {
        struct il_light_terms *L = &d->light[j];
        L->positional = !all_directional && next() % 3 != 0;
        for (int k = 0; k < 3; k++) {
            L->position[k] = value(-4, 4, specials);
            L->direction[k] = value(-1, 1, specials);
            L->half_infinite[k] = value(-1, 1, specials);
            L->spot_direction[k] = value(-1, 1, specials);
            L->attenuation[k] = value(0, 1, specials);
        }
        L->position[3] = 1.0;
        L->attenuated = next() % 2;
        L->spot = next() % 2;
        L->spot_cos_cutoff = next() % 4 == 0 ? -1.0 : range(-0.5, 0.99);
        static const double exps[] = { 0, 1, 2, 7, 8, 40, 128, 0.5, 3.25, 127.9 };
        L->spot_exponent = exps[next() % 10];
    }
    for (int f = 0; f < 2; f++) {
        struct il_face_terms *t = &d->face[f];
        for (int k = 0; k < 4; k++) t->scene[k] = value(-0.2, 1.2, specials);
        for (int j = 0; j < IL_MAX_LIGHTS; j++)
            for (int k = 0; k < 3; k++) {
                t->ambient[j][k] = value(0, 0.3, specials);
                t->diffuse[j][k] = value(0, 1, specials);
                t->specular[j][k] = value(0, 1, specials);
            }
        static const double shin[] = { 0, 1, 5, 40, 128, 10.5, 0.25 };
        t->shininess = shin[next() % 7];
    }
}

#if defined(__x86_64__) /* the AVX2 spans' tests */
/* The plain path's scalar steps for one fragment's depth, written out:
 * the barycentric weights l1, l2 to a 24-bit depth. */
static uint32_t scalar_depth(const struct plain_span *p, double l1, double l2)
{
    double z = p->z0 + l1 * p->dz1 + l2 * p->dz2 + p->zoffset;
    double c = z < 0.0 ? 0.0 : (z > 1.0 ? 1.0 : z);
    double v = c * p->rs->max + 0.5;
    return v >= p->rs->max ? (uint32_t)p->rs->max : (uint32_t)v;
}

/* and the constant-colour span's, from pixel `from` on */
static long scalar_constant_span(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t from, int64_t n,
                                 int64_t w1, int64_t w2, int le)
{
    long written = 0;
    for (int64_t j = from; j < n; j++) {
        uint32_t zi = scalar_depth(p, (double)(w1 + j * p->step1) * p->inv_area, (double)(w2 + j * p->step2) * p->inv_area);
        if (zi < d[j] || (le && zi == d[j])) {
            d[j] = zi;
            memcpy(out + 4 * j, p->packed, 4);
            written++;
        }
    }
    return written;
}

/* Random stored depths and colours, the same in both copies. */
static void span_buffers(int64_t n, uint32_t *dref, uint32_t *dgot, uint8_t *cref, uint8_t *cgot)
{
    for (int64_t j = 0; j < n; j++) {
        dref[j] = dgot[j] = (uint32_t)(next() % 16777216);
        uint32_t c0 = (uint32_t)next();
        memcpy(cref + 4 * j, &c0, 4);
        memcpy(cgot + 4 * j, &c0, 4);
    }
}
#endif

enum { MAXN = 67 };
struct outputs { float c[2][2][4][MAXN]; double sum[2][2][3][MAXN]; };

static void run(il_light_kernel *k, const struct il_derived *d, size_t n, double *const in[6], struct outputs *o,
                int want_back)
{
    memset(o, 0x5a, sizeof *o); /* what a kernel does not write stays this */
    struct il_lit_out out = { .want_back = want_back };
    for (int f = 0; f < 2; f++)
        for (int c = 0; c < 2; c++)
            for (int ch = 0; ch < 4; ch++) {
                out.color[f][c][ch] = o->c[f][c][ch];
                if (ch < 3)
                    out.sum[f][c][ch] = o->sum[f][c][ch];
            }
    k(d, n, in[0], in[1], in[2], in[3], in[4], in[5], &out);
}

int main(void)
{
    struct { const char *name; il_light_kernel *k; int level; } kernels[] = {
#if defined(__x86_64__)
        { "sse2", light_eval_batch_sse2, IL_SIMD_SSE2 },
        { "avx2", light_eval_batch_avx2, IL_SIMD_AVX2 },
#elif defined(__aarch64__)
        { "neon", light_eval_batch_neon, IL_SIMD_NEON },
#endif
        { NULL, NULL, 0 },
    };
    int tested = 0;
    for (int ki = 0; kernels[ki].name; ki++) {
#if defined(__x86_64__)
        __builtin_cpu_init();
        if (kernels[ki].level == IL_SIMD_AVX2 && !__builtin_cpu_supports("avx2")) {
            printf("%s: the processor lacks it, not tested\n", kernels[ki].name);
            continue;
        }
#endif
        tested++;
        rng = 0x243f6a8885a308d3ull;
        long mismatches = 0, cases = 0;
        for (int trial = 0; trial < 4000; trial++) {
            int specials = trial % 3 == 0;
            struct il_derived d;
            random_state(&d, specials);
            size_t n = 1 + next() % MAXN;
            static double buf[6][MAXN];
            double *in[6];
            for (int a = 0; a < 6; a++) in[a] = buf[a];
            for (size_t i = 0; i < n; i++) {
                if (i > 0 && next() % 5 == 0) { /* a repeated vertex, or a repeated normal */
                    int what = (int)(next() % 2);
                    for (int a = what ? 3 : 0; a < 6; a++) buf[a][i] = buf[a][i - 1];
                    if (what)
                        for (int a = 0; a < 3; a++) buf[a][i] = value(-3, 3, specials);
                    continue;
                }
                for (int a = 0; a < 3; a++) buf[a][i] = value(-3, 3, specials);
                for (int a = 3; a < 6; a++) buf[a][i] = value(-1, 1, specials);
                if (d.nlights && next() % 20 == 0) /* at a light */
                    for (int a = 0; a < 3; a++) buf[a][i] = d.light[0].position[a];
            }
            int want_back = d.two_side;
            static struct outputs ref, got;
            run(light_eval_batch_scalar, &d, n, in, &ref, want_back);
            run(kernels[ki].k, &d, n, in, &got, want_back);
            cases++;
            if (memcmp(&ref, &got, sizeof ref) != 0) {
                if (mismatches++ < 5)
                    for (int f = 0; f < 2; f++)
                        for (int c = 0; c < 2; c++)
                            for (int ch = 0; ch < 4; ch++)
                                for (size_t i = 0; i < n; i++)
                                    if (memcmp(&ref.c[f][c][ch][i], &got.c[f][c][ch][i], sizeof(float)))
                                        fprintf(stderr, "%s trial %d: face %d %s ch %d vertex %zu: %a vs %a\n",
                                                kernels[ki].name, trial, f, c ? "sec" : "pri", ch, i,
                                                ref.c[f][c][ch][i], got.c[f][c][ch][i]);
                for (int f = 0; f < 2 && mismatches <= 5; f++)
                    for (int c = 0; c < 2; c++)
                        for (int ch = 0; ch < 3; ch++)
                            for (size_t i = 0; i < n; i++)
                                if (memcmp(&ref.sum[f][c][ch][i], &got.sum[f][c][ch][i], sizeof(double)))
                                    fprintf(stderr, "%s trial %d: face %d %s sum %d vertex %zu: %a vs %a\n",
                                            kernels[ki].name, trial, f, c ? "sec" : "pri", ch, i,
                                            ref.sum[f][c][ch][i], got.sum[f][c][ch][i]);
            }
        }
        CHECK(mismatches == 0, "%s: %ld of %ld batches differ from the scalar kernel", kernels[ki].name, mismatches,
              cases);
        printf("%s: %ld batches, %ld differ from scalar\n", kernels[ki].name, cases, mismatches);
    }
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx2")) {
        enum { SPAN = 203 };
        long bad = 0, spans = 0, written = 0;
        for (int trial = 0; trial < 3000; trial++) {
            struct il_raster_state rs = { .max = 16777215.0, .depth_bits = 24 };
            struct plain_span p = { .rs = &rs };
            int64_t n = 1 + (int64_t)(next() % SPAN);
            int64_t area = 1 + (int64_t)(next() % (1ull << 40));
            p.inv_area = 1.0 / (double)area;
            p.step1 = (int64_t)(next() % (1ull << 30)) - (1 << 29);
            p.step2 = (int64_t)(next() % (1ull << 30)) - (1 << 29);
            int64_t w1 = (int64_t)(next() % (uint64_t)area), w2 = (int64_t)(next() % (uint64_t)area);
            p.z0 = range(-0.2, 1.2);
            p.dz1 = range(-1, 1);
            p.dz2 = range(-1, 1);
            p.zoffset = next() % 4 == 0 ? range(-1e-6, 1e-6) : 0.0;
            if (trial % 3 == 0) { /* near the rounding points: z max + 1/2 within an ulp or two of a whole k */
                double k = (double)(1 + next() % 16777214);
                p.z0 = (k - 0.5 + 1e-8 * range(-1, 1)) / 16777215.0;
                p.dz1 = p.dz2 = 1e-17 * range(-1, 1);
            }
            uint32_t col = (uint32_t)next();
            memcpy(p.packed, &col, 4);
            p.constant = 1;
            int le = (int)(next() % 2);
            static uint32_t dref[SPAN], dgot[SPAN];
            static uint8_t cref[SPAN * 4], cgot[SPAN * 4];
            span_buffers(n, dref, dgot, cref, cgot);
            long want = scalar_constant_span(&p, dref, cref, 0, n, w1, w2, le);
            written += want;
            uint64_t passed = 7; /* added to: the span's passes come on top */
            int64_t done = plain_span_constant_avx2(&p, dgot, cgot, n, w1, w2, le, &passed);
            CHECK(done == n, "span of %lld: %lld done", (long long)n, (long long)done);
            /* the rest, as the caller does it */
            passed += (uint64_t)scalar_constant_span(&p, dgot, cgot, done, n, w1, w2, le);
            spans++;
            if (memcmp(dref, dgot, (size_t)n * 4) || memcmp(cref, cgot, (size_t)n * 4) || passed != 7 + (uint64_t)want)
                bad++;
        }
        CHECK(bad == 0, "avx2 depth span: %ld of %ld spans differ (pixels or fragments passed)", bad, spans);
        printf("avx2 depth span: %ld spans (%ld fragments written), %ld differ from scalar\n", spans, written, bad);
        bad = spans = written = 0;
        for (int trial = 0; trial < 3000; trial++) { /* interpolated colours, with and without the depth test */
            struct il_raster_state rs = { .max = 16777215.0, .depth_bits = 24 };
            struct plain_span p = { .rs = &rs };
            int64_t n = 1 + (int64_t)(next() % SPAN);
            int64_t area = 1 + (int64_t)(next() % (1ull << 40));
            p.inv_area = 1.0 / (double)area;
            p.step0 = (int64_t)(next() % (1ull << 30)) - (1 << 29);
            p.step1 = (int64_t)(next() % (1ull << 30)) - (1 << 29);
            p.step2 = -p.step0 - p.step1; /* the weights sum to the area */
            int64_t w1 = (int64_t)(next() % (uint64_t)area), w2 = (int64_t)(next() % (uint64_t)(area - w1 + 1));
            int64_t w0 = area - w1 - w2;
            p.z0 = range(-0.2, 1.2);
            p.dz1 = range(-1, 1);
            p.dz2 = range(-1, 1);
            for (int k = 0; k < 3; k++) p.iw[k] = next() % 5 == 0 ? 1.0 : range(0.01, 10);
            for (int k = 0; k < 4; k++) {
                float c0 = (float)unit(), c1 = (float)unit(), c2 = (float)unit();
                if (trial % 3 == 0) { /* near the rounding points of 8 bits */
                    c0 = (float)(((double)(next() % 255) + 0.5) / 255.0);
                    c1 = c2 = c0;
                }
                p.c0[k] = c0;
                p.d1[k] = c1 - p.c0[k];
                p.d2[k] = c2 - p.c0[k];
            }
            int le = (int)(next() % 2), depth = (int)(next() % 3 != 0), bgra = (int)(next() % 2);
            static uint32_t dref[SPAN], dgot[SPAN];
            static uint8_t cref[SPAN * 4], cgot[SPAN * 4];
            span_buffers(n, dref, dgot, cref, cgot);
            uint64_t passed = 0, want = 0;
            int64_t done = plain_span_smooth_avx2(&p, depth ? dgot : NULL, cgot, n, w0, w1, w2, le, bgra, &passed);
            for (int64_t j = 0; j < n; j++) { /* the scalar steps (for the rest, as the caller does them) */
                uint32_t *dd = j < done ? dref : dgot;
                uint8_t *cc = j < done ? cref : cgot;
                double l1 = (double)(w1 + j * p.step1) * p.inv_area, l2 = (double)(w2 + j * p.step2) * p.inv_area;
                if (depth) {
                    uint32_t zi = scalar_depth(&p, l1, l2);
                    if (!(zi < dd[j] || (le && zi == dd[j])))
                        continue;
                    dd[j] = zi;
                }
                double l0 = (double)(w0 + j * p.step0) * p.inv_area;
                double p1 = l1 * p.iw[1], p2 = l2 * p.iw[2], r = 1.0 / (l0 * p.iw[0] + p1 + p2);
                uint8_t px[4];
                for (int k = 0; k < 4; k++) {
                    double c = (float)(p.c0[k] + (p1 * p.d1[k] + p2 * p.d2[k]) * r);
                    c = c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
                    px[k] = (uint8_t)(uint32_t)(c * 255.0 + 0.5);
                }
                uint8_t o[4] = { bgra ? px[2] : px[0], px[1], bgra ? px[0] : px[2], px[3] };
                memcpy(cc + 4 * j, o, 4);
                if (j < done) {
                    written++;
                    want++; /* the fragments that passed (all of them without the depth test) */
                }
            }
            /* the reference did the vector part's pixels in dref/cref, the rest in dgot/cgot: merge */
            for (int64_t j = done; j < n; j++) {
                dref[j] = dgot[j];
                memcpy(cref + 4 * j, cgot + 4 * j, 4);
            }
            spans++;
            CHECK(done == n, "smooth span of %lld: %lld done", (long long)n, (long long)done);
            if (memcmp(dref, dgot, (size_t)n * 4) || memcmp(cref, cgot, (size_t)n * 4) || passed != want)
                bad++;
        }
        CHECK(bad == 0, "avx2 smooth span: %ld of %ld spans differ (pixels or fragments passed)", bad, spans);
        printf("avx2 smooth span: %ld spans (%ld fragments written), %ld differ from scalar\n", spans, written, bad);
        /* the narrow spans: random edges through a box of at most 8
         * columns, many of them through pixel centres (vertices on the
         * 1/256 grid's half-pixel points) and horizontal or vertical, held
         * to each pixel's three tests */
        long rows = 0, inside = 0;
        bad = 0;
        for (int trial = 0; trial < 20000; trial++) {
            int width = 1 + (int)(next() % NARROW_COLUMNS), nrows = 1 + (int)(next() % 64);
            int64_t room[3], xs[3], ys[3];
            for (int k = 0; k < 3; k++) {
                int64_t a = (int64_t)(next() % 2001) - 1000, b = (int64_t)(next() % 2001) - 1000;
                if (next() % 4 == 0) a = 0;
                else if (next() % 4 == 0) b = 0;
                xs[k] = a * 256;
                ys[k] = b * 256;
                /* the value at the first pixel: often exactly on the edge */
                int64_t c = (int64_t)(next() % 4000001) - 2000000;
                room[k] = (next() % 3 == 0 ? 0 : c * 128) - (int64_t)(next() % 2);
            }
            uint8_t s0[64], s1[64];
            narrow_spans_avx2(room, xs, ys, width, nrows, s0, s1);
            for (int r = 0; r < nrows; r++, rows++) {
                int first = -1, last = -1;
                for (int j = 0; j < width; j++) {
                    int in = 1;
                    for (int k = 0; k < 3; k++)
                        in &= room[k] + r * ys[k] + j * xs[k] >= 0;
                    if (in) {
                        if (first < 0) first = j;
                        last = j;
                    }
                }
                int e0 = first < 0 ? 0 : first, e1 = first < 0 ? 0 : last + 1;
                inside += e1 - e0;
                if (!(s0[r] == e0 && s1[r] == e1) && !(e0 == e1 && s0[r] >= s1[r]) && bad++ < 5)
                    fprintf(stderr, "narrow trial %d row %d: [%d, %d) for [%d, %d)\n", trial, r, s0[r], s1[r], e0, e1);
            }
        }
        CHECK(bad == 0, "narrow spans: %ld of %ld rows differ", bad, rows);
        printf("narrow spans: %ld rows (%ld pixels inside), %ld differ from the pixels' tests\n", rows, inside, bad);
    }
#endif
    printf("level in use: %s; %d SIMD kernels tested\n", simd_name(simd_level()), tested);
    return check_finish("simd");
}
