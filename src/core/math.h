/* math.h: deterministic elementary functions.
 *
 * Everything that can change a colour is computed here with IEEE-754
 * double arithmetic only (+ - * / and sqrt, all correctly rounded), so the
 * result is the same bits on every CPU and libc. No libm call reaches a
 * colour. Accuracy is a few ulps of double (il_pow with a whole exponent
 * e: about e ulps), far below what a float colour can show.
 *
 *   il_pow(x, y)     x >= 0, the lighting exponents (0^0 = 1); whole y in
 *                    [1, 128] by repeated squaring
 *   il_log2, il_exp2
 *   il_cos_deg, il_sin_deg   angles in degrees; multiples of 90 are exact
 *   il_sqrt          the correctly rounded square root
 *   mat3_inverse_of_upper   the normal matrix (state/derive.c)
 */
#ifndef IL_CORE_MATH_H
#define IL_CORE_MATH_H

#include <stdint.h>

double il_log2(double x);
double il_exp2(double x);
double il_pow(double x, double y);
double il_cos_deg(double degrees);
double il_sin_deg(double degrees);
void il_sincos_deg(double degrees, double *s, double *c);

static inline double il_sqrt(double x) { return __builtin_sqrt(x); }
/* x held to [0, 1]; NaN (a caller's, or Inf - Inf) is 0, so that every
 * conversion after it is defined */
static inline double il_clamp01(double x) { return x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0; }


/* A whole double as an integer, held to +-2^62 (NaN: 0): for converting
 * coordinates that a caller's huge or undefined values may have sent
 * beyond any integer type (the conversion would be undefined). */
static inline int64_t il_to_i64(double v)
{
    const double limit = 4611686018427387904.0;
    return v != v ? 0 : v <= -limit ? -(int64_t)4611686018427387904 : v >= limit ? (int64_t)4611686018427387904
                                                                                  : (int64_t)v;
}

/* floor without libm: exact for every double */
static inline double il_floor(double x)
{
    if (!(x > -4503599627370496.0 && x < 4503599627370496.0))
        return x; /* already whole, or NaN/Inf */
    double t = (double)(long long)x;
    return t > x ? t - 1.0 : t;
}

/* The inverse of the upper-left 3x3 of a column-major 4x4 m, row-major
 * in out[9]; 0 (and out zero) if singular. */
int mat3_inverse_of_upper(const double m[16], double out[9]);

#endif
