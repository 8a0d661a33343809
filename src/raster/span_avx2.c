/* span_avx2.c: see span.h. Compiled with -mavx2 and nothing more (no FMA,
 * whose contraction would change results); called only where the
 * processor has AVX2. */
#include "raster/span.h"

#if defined(__x86_64__)
#include <immintrin.h>
#include <string.h>

/* int64 lanes to doubles, exactly, for |x| <= 2^51: the integer added to
 * the bits of 1.5 * 2^52 is that double's mantissa */
static inline __m256d exact_pd(__m256i x)
{
    const __m256i magic = _mm256_set1_epi64x(0x4338000000000000);
    return _mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(x, magic)), _mm256_set1_pd(6755399441055744.0));
}

static int fits(int64_t w, int64_t step, int64_t n)
{
    const int64_t lim = (int64_t)1 << 51;
    if (w < -lim || w > lim || step < -lim || step > lim || n > ((int64_t)1 << 20))
        return 0;
    int64_t last = w + (n - 1) * step; /* edge values are linear: the ends bound them */
    return last >= -lim && last <= lim;
}

static int finite(double x) { return x - x == 0.0; }

/* The occlusion count (ARB_occlusion_query) of a span: each group's pass
 * mask, whose set lanes are -1, subtracted from four lane counters (one
 * instruction a group; the file is built for AVX2 without POPCNT, where
 * a popcount of the mask is a dozen), summed once at the end. A span has
 * fewer than 2^31 pixels, so a lane cannot overflow. */
static inline uint64_t lanes_total(__m128i counts)
{
    uint32_t c[4];
    _mm_storeu_si128((__m128i *)c, counts);
    return (uint64_t)c[0] + c[1] + c[2] + c[3];
}

/* il_clamp01 on each lane: x in (0, 1) stays, 1 and above is 1, and the
 * rest (0 and below, NaN) is 0 */
static inline __m256d clamp01(__m256d x)
{
    const __m256d one = _mm256_set1_pd(1.0);
    __m256d below_one = _mm256_blendv_pd(one, x, _mm256_cmp_pd(x, one, _CMP_LT_OQ));
    return _mm256_and_pd(below_one, _mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_GT_OQ));
}

/* lanes 0 .. k-1 set (k >= 1; 4 and more: all) */
static inline __m128i lanes_before(int64_t k)
{
    return _mm_cmpgt_epi32(_mm_set1_epi32(k > 4 ? 4 : (int)k), _mm_setr_epi32(0, 1, 2, 3));
}

/* Four 32-bit values at p (any alignment), or those of the lanes before
 * k (k < 4: the rest of the span's group lies past its end). */
static inline __m128i load_group(const void *p, __m128i in, int64_t k)
{
    return k >= 4 ? _mm_loadu_si128((const __m128i *)p) : _mm_maskload_epi32((const int *)p, in);
}

/* v's lanes set in pass stored at p, the others left as they are. A
 * whole group (k >= 4) is the span's own: it is read, merged and stored
 * whole, because the masked store is slow on some processors (a dozen
 * cycles and more on AMD's); a last, shorter group uses it. */
static inline void store_group(void *p, __m128i pass, __m128i v, int64_t k)
{
    if (k < 4)
        _mm_maskstore_epi32((int *)p, pass, v);
    else if (_mm_movemask_epi8(pass) == 0xffff)
        _mm_storeu_si128((__m128i *)p, v);
    else
        _mm_storeu_si128((__m128i *)p, _mm_blendv_epi8(_mm_loadu_si128((const __m128i *)p), v, pass));
}

static inline __attribute__((always_inline)) int64_t
constant_span(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w1, int64_t w2, int le,
              uint64_t *passed, int counting)
{
    int64_t n4 = (n + 3) & ~(int64_t)3; /* the last group's lanes past n are computed, not stored */
    if (n < 1 || !fits(w1, p->step1, n4) || !fits(w2, p->step2, n4) || !finite(p->z0) || !finite(p->dz1) ||
        !finite(p->dz2) || !finite(p->zoffset) || !finite(p->inv_area))
        return 0;
    const __m256d inv = _mm256_set1_pd(p->inv_area), z0 = _mm256_set1_pd(p->z0), dz1 = _mm256_set1_pd(p->dz1);
    const __m256d dz2 = _mm256_set1_pd(p->dz2), zoff = _mm256_set1_pd(p->zoffset);
    const __m256d max = _mm256_set1_pd(p->rs->max);
    const __m256d half = _mm256_set1_pd(0.5);
    const __m128i maxi = _mm_set1_epi32((int)p->rs->max);
    int32_t c;
    memcpy(&c, p->packed, 4);
    const __m128i color = _mm_set1_epi32(c), all = _mm_set1_epi32(-1);
    __m256i a = _mm256_setr_epi64x(w1, w1 + p->step1, w1 + 2 * p->step1, w1 + 3 * p->step1);
    __m256i b = _mm256_setr_epi64x(w2, w2 + p->step2, w2 + 2 * p->step2, w2 + 3 * p->step2);
    const __m256i sa = _mm256_set1_epi64x(4 * p->step1), sb = _mm256_set1_epi64x(4 * p->step2);
    int64_t j = 0;
    __m128i count = _mm_setzero_si128();
    for (; j < n; j += 4, a = _mm256_add_epi64(a, sa), b = _mm256_add_epi64(b, sb)) {
        __m128i in = lanes_before(n - j);
        __m256d l1 = _mm256_mul_pd(exact_pd(a), inv), l2 = _mm256_mul_pd(exact_pd(b), inv);
        /* ((z0 + l1 dz1) + l2 dz2) + zoffset, then il_clamp01 */
        __m256d z = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(z0, _mm256_mul_pd(l1, dz1)), _mm256_mul_pd(l2, dz2)), zoff);
        z = clamp01(z);
        __m256d v = _mm256_add_pd(_mm256_mul_pd(z, max), half);
        __m128i high = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
            _mm256_castpd_si256(_mm256_cmp_pd(v, max, _CMP_GE_OQ)), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
        __m128i zi = _mm_blendv_epi8(_mm256_cvttpd_epi32(v), maxi, high);
        __m128i stored = load_group(d + j, in, n - j);
        __m128i pass = le ? _mm_andnot_si128(_mm_cmpgt_epi32(zi, stored), all) : _mm_cmplt_epi32(zi, stored);
        pass = _mm_and_si128(pass, in);
        if (_mm_testz_si128(pass, pass))
            continue;
        if (counting)
            count = _mm_sub_epi32(count, pass);
        store_group(d + j, pass, zi, n - j);
        store_group(out + 4 * j, pass, color, n - j);
    }
    if (counting)
        *passed += lanes_total(count);
    return n;
}

/* passed NULL: no occlusion query is counting, and the loop has no count */
int64_t plain_span_constant_avx2(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w1,
                                 int64_t w2, int le, uint64_t *passed)
{
    return passed ? constant_span(p, d, out, n, w1, w2, le, passed, 1) : constant_span(p, d, out, n, w1, w2, le, NULL, 0);
}
#endif

#if defined(__x86_64__)
static inline __attribute__((always_inline)) int64_t
smooth_span(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w0, int64_t w1, int64_t w2,
            int le, int bgra, uint64_t *passed, int counting)
{
    int64_t n4 = (n + 3) & ~(int64_t)3; /* the last group's lanes past n are computed, not stored */
    if (n < 1 || !fits(w0, p->step0, n4) || !fits(w1, p->step1, n4) || !fits(w2, p->step2, n4) ||
        (d && (!finite(p->z0) || !finite(p->dz1) || !finite(p->dz2) || !finite(p->zoffset))) || !finite(p->inv_area))
        return 0;
    const __m256d inv = _mm256_set1_pd(p->inv_area), z0 = _mm256_set1_pd(p->z0), dz1 = _mm256_set1_pd(p->dz1);
    const __m256d dz2 = _mm256_set1_pd(p->dz2), zoff = _mm256_set1_pd(p->zoffset);
    const __m256d one = _mm256_set1_pd(1.0), max = _mm256_set1_pd(p->rs->max);
    const __m256d half = _mm256_set1_pd(0.5), c255 = _mm256_set1_pd(255.0);
    const __m256d iw0 = _mm256_set1_pd(p->iw[0]), iw1 = _mm256_set1_pd(p->iw[1]), iw2 = _mm256_set1_pd(p->iw[2]);
    const __m128i maxi = _mm_set1_epi32((int)p->rs->max), all = _mm_set1_epi32(-1);
    __m256d c0[4], d1[4], d2[4];
    for (int k = 0; k < 4; k++) {
        c0[k] = _mm256_set1_pd(p->c0[k]);
        d1[k] = _mm256_set1_pd(p->d1[k]);
        d2[k] = _mm256_set1_pd(p->d2[k]);
    }
    /* the byte each channel goes to in a pixel's 32 bits (little-endian) */
    const int shift[4] = { bgra ? 16 : 0, 8, bgra ? 0 : 16, 24 };
    __m256i a0 = _mm256_setr_epi64x(w0, w0 + p->step0, w0 + 2 * p->step0, w0 + 3 * p->step0);
    __m256i a1 = _mm256_setr_epi64x(w1, w1 + p->step1, w1 + 2 * p->step1, w1 + 3 * p->step1);
    __m256i a2 = _mm256_setr_epi64x(w2, w2 + p->step2, w2 + 2 * p->step2, w2 + 3 * p->step2);
    const __m256i s0 = _mm256_set1_epi64x(4 * p->step0), s1 = _mm256_set1_epi64x(4 * p->step1);
    const __m256i s2 = _mm256_set1_epi64x(4 * p->step2);
    int64_t j = 0;
    __m128i count = _mm_setzero_si128();
    for (; j < n; j += 4, a0 = _mm256_add_epi64(a0, s0), a1 = _mm256_add_epi64(a1, s1),
                 a2 = _mm256_add_epi64(a2, s2)) {
        __m128i in = lanes_before(n - j);
        __m256d l1 = _mm256_mul_pd(exact_pd(a1), inv), l2 = _mm256_mul_pd(exact_pd(a2), inv);
        __m128i pass = in, zi = all;
        if (d) { /* the depth test first, as the scalar loop */
            __m256d z = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(z0, _mm256_mul_pd(l1, dz1)), _mm256_mul_pd(l2, dz2)),
                                      zoff);
            z = clamp01(z);
            __m256d v = _mm256_add_pd(_mm256_mul_pd(z, max), half);
            __m128i high = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(
                _mm256_castpd_si256(_mm256_cmp_pd(v, max, _CMP_GE_OQ)), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
            zi = _mm_blendv_epi8(_mm256_cvttpd_epi32(v), maxi, high);
            __m128i stored = load_group(d + j, in, n - j);
            pass = le ? _mm_andnot_si128(_mm_cmpgt_epi32(zi, stored), all) : _mm_cmplt_epi32(zi, stored);
            pass = _mm_and_si128(pass, in);
            if (_mm_testz_si128(pass, pass))
                continue;
        }
        /* c0 + (p1 d1 + p2 d2) r, rounded to float; then to 8 bits as
         * fragment_to8: clamped, times 255, plus 1/2, truncated */
        __m256d l0 = _mm256_mul_pd(exact_pd(a0), inv);
        __m256d p1 = _mm256_mul_pd(l1, iw1), p2 = _mm256_mul_pd(l2, iw2);
        __m256d r = _mm256_div_pd(one, _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(l0, iw0), p1), p2));
        __m128i px = _mm_setzero_si128();
        for (int k = 0; k < 4; k++) {
            __m256d c = _mm256_add_pd(c0[k], _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(p1, d1[k]),
                                                                         _mm256_mul_pd(p2, d2[k])), r));
            c = _mm256_cvtps_pd(_mm256_cvtpd_ps(c));
            c = clamp01(c);
            __m128i b = _mm256_cvttpd_epi32(_mm256_add_pd(_mm256_mul_pd(c, c255), half));
            px = _mm_or_si128(px, _mm_slli_epi32(_mm_and_si128(b, _mm_set1_epi32(0xff)), shift[k]));
        }
        if (counting)
            count = _mm_sub_epi32(count, pass);
        if (d)
            store_group(d + j, pass, zi, n - j);
        store_group(out + 4 * j, pass, px, n - j);
    }
    if (counting)
        *passed += lanes_total(count);
    return n;
}

int64_t plain_span_smooth_avx2(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w0,
                               int64_t w1, int64_t w2, int le, int bgra, uint64_t *passed)
{
    return passed ? smooth_span(p, d, out, n, w0, w1, w2, le, bgra, passed, 1)
                  : smooth_span(p, d, out, n, w0, w1, w2, le, bgra, NULL, 0);
}
#endif

#if defined(__x86_64__)
void narrow_spans_avx2(const int64_t room[3], const int64_t xstep[3], const int64_t ystep[3], int width, int nrows,
                       uint8_t *s0, uint8_t *s1)
{
    __m256i lo[3], hi[3], dy[3]; /* columns 0-3 and 4-7 */
    for (int k = 0; k < 3; k++) {
        int64_t r = room[k], x = xstep[k];
        lo[k] = _mm256_setr_epi64x(r, r + x, r + 2 * x, r + 3 * x);
        hi[k] = _mm256_add_epi64(lo[k], _mm256_set1_epi64x(4 * x));
        dy[k] = _mm256_set1_epi64x(ystep[k]);
    }
    const __m256i below = _mm256_set1_epi64x(-1); /* v >= 0: v > -1 */
    const unsigned columns = (1u << width) - 1;
    for (int r = 0; r < nrows; r++) {
        __m256i a = _mm256_and_si256(_mm256_and_si256(_mm256_cmpgt_epi64(lo[0], below), _mm256_cmpgt_epi64(lo[1], below)),
                                     _mm256_cmpgt_epi64(lo[2], below));
        __m256i b = _mm256_and_si256(_mm256_and_si256(_mm256_cmpgt_epi64(hi[0], below), _mm256_cmpgt_epi64(hi[1], below)),
                                     _mm256_cmpgt_epi64(hi[2], below));
        unsigned m = ((unsigned)_mm256_movemask_pd(_mm256_castsi256_pd(a)) |
                      (unsigned)_mm256_movemask_pd(_mm256_castsi256_pd(b)) << 4) & columns;
        s0[r] = m ? (uint8_t)__builtin_ctz(m) : 0;
        s1[r] = m ? (uint8_t)(32 - __builtin_clz(m)) : 0;
        for (int k = 0; k < 3; k++) {
            lo[k] = _mm256_add_epi64(lo[k], dy[k]);
            hi[k] = _mm256_add_epi64(hi[k], dy[k]);
        }
    }
}
#endif
