/* span.h: one triangle's part of the plain fragment path (triangle.c),
 * and its SIMD spans. */
#ifndef IL_RASTER_SPAN_H
#define IL_RASTER_SPAN_H

#include "raster/raster.h"

struct plain_span {
    const struct il_raster_state *rs;
    double inv_area, z0, dz1, dz2, zoffset, iw[3];
    int64_t step0, step1, step2;
    double c0[4], d1[4], d2[4]; /* the primary colour at v0, and v1's and v2's less it */
    int constant;
    uint8_t packed[4];
};

#if defined(__x86_64__)
/* The constant-colour span with a 24-bit depth test LESS (le 0) or LEQUAL
 * (le 1) and depth writes, four pixels at a time (span_avx2.c): the
 * scalar loop's operations lane by lane, so the same bits. d and out are
 * the span's first depth value and pixel, n its length, w1 and w2 the
 * edge functions at its first pixel (a last group shorter than four is
 * done with the lanes past the span masked off). Returns how many pixels
 * it did: n, or 0 when the span's edge values or depth could leave the
 * range where the conversions are exact (the caller then does them). */
int64_t plain_span_constant_avx2(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w1,
                                 int64_t w2, int le, uint64_t *passed);
/* The interpolated-colour span, the same way: with that depth test and
 * writes (d), or no depth test (d NULL); bgra: the buffer's byte order
 * (RGBA8 else). Both add to *passed the number of the pixels they did
 * that passed the depth test (4.1.7's samples); passed NULL, while no
 * occlusion query counts, leaves the count out of their loops. */
int64_t plain_span_smooth_avx2(const struct plain_span *p, uint32_t *d, uint8_t *out, int64_t n, int64_t w0,
                               int64_t w1, int64_t w2, int le, int bgra, uint64_t *passed);
/* The rows of a triangle whose pixel-centre box is at most 8 columns wide,
 * by testing every column: for row r < nrows and column j < width,
 * pixel (j, r) is inside when, for each edge k, room[k] + r ystep[k] + j
 * xstep[k] >= 0 (room being the edge's value at the box's first pixel
 * less its bias). Since the inside of a row is an interval, row r's is
 * [s0[r], s1[r]) (s0[r] == s1[r] when empty): the pixels the scalar span
 * bounds give. The values must stay within int64, as the scalar ones. */
#define NARROW_COLUMNS 8
void narrow_spans_avx2(const int64_t room[3], const int64_t xstep[3], const int64_t ystep[3], int width, int nrows,
                       uint8_t *s0, uint8_t *s1);
#endif

#endif
