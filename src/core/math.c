/* math.c: see math.h. Series are evaluated in a fixed order (Horner), so the
 * compiler has no freedom to reassociate; -ffp-contract=off forbids FMA. */
#include "core/math.h"

#include <stdint.h>
#include <string.h>

static const double LN2 = 0.69314718055994530941723212145817657;
static const double INV_LN2 = 1.44269504088896340735992468100189214;
static const double PI_OVER_180 = 0.01745329251994329576923690768488613;

static uint64_t bits_of(double x) { uint64_t u; memcpy(&u, &x, sizeof u); return u; }
static double of_bits(uint64_t u) { double x; memcpy(&x, &u, sizeof x); return x; }

/* 2^k for an integer k in [-1074, 1023], built exactly. */
static double pow2i(int k)
{
    if (k >= -1022)
        return of_bits((uint64_t)(k + 1023) << 52);
    return of_bits((uint64_t)1 << (k + 1074)); /* subnormal */
}

double il_log2(double x)
{
    if (!(x > 0.0)) /* 0, negative or NaN */
        return x == 0.0 ? -1.0 / 0.0 : 0.0 / 0.0;
    if (x == 1.0 / 0.0)
        return x;
    int e = 0;
    if (x < 2.2250738585072014e-308) { /* subnormal: scale into range */
        x *= 18014398509481984.0;       /* 2^54 */
        e = -54;
    }
    uint64_t u = bits_of(x);
    e += (int)((u >> 52) & 0x7ff) - 1023;
    double m = of_bits((u & 0x000fffffffffffffull) | 0x3ff0000000000000ull); /* [1,2) */
    if (m > 1.4142135623730951) { /* keep m in [sqrt(1/2), sqrt(2)) */
        m *= 0.5;
        e += 1;
    }
    /* ln(m) = 2 atanh(t), t = (m-1)/(m+1), |t| < 0.1716 */
    double t = (m - 1.0) / (m + 1.0);
    double t2 = t * t;
    double s = 1.0 / 25.0;
    s = s * t2 + 1.0 / 23.0;
    s = s * t2 + 1.0 / 21.0;
    s = s * t2 + 1.0 / 19.0;
    s = s * t2 + 1.0 / 17.0;
    s = s * t2 + 1.0 / 15.0;
    s = s * t2 + 1.0 / 13.0;
    s = s * t2 + 1.0 / 11.0;
    s = s * t2 + 1.0 / 9.0;
    s = s * t2 + 1.0 / 7.0;
    s = s * t2 + 1.0 / 5.0;
    s = s * t2 + 1.0 / 3.0;
    s = s * t2 + 1.0;
    double ln_m = 2.0 * t * s;
    return (double)e + ln_m * INV_LN2;
}

double il_exp2(double x)
{
    if (x != x)
        return x;
    if (x >= 1024.0)
        return 1.0 / 0.0;
    if (x < -1075.0)
        return 0.0;
    /* x = k + f, f in [-0.5, 0.5]; 2^f = e^(f ln2) by its Taylor series */
    double kf = (double)(int64_t)(x < 0.0 ? x - 0.5 : x + 0.5);
    int k = (int)kf;
    double r = (x - kf) * LN2; /* |r| <= 0.347 */
    double p = 1.0 / 6227020800.0; /* 1/13! */
    p = p * r + 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0; /* p = 2^f in [0.707, 1.415] */
    if (k > 1023) /* only reachable for k == 1024 with f < 0 */
        return p * 2.0 * pow2i(1023);
    if (k < -1022) /* scale in two steps so the subnormal rounds once */
        return (p * pow2i(k + 60)) * pow2i(-60);
    return p * pow2i(k);
}

double il_pow(double x, double y)
{
    if (y == 0.0)
        return 1.0;
    if (x == 1.0)
        return 1.0;
    if (!(x > 0.0))
        return x == 0.0 ? (y > 0.0 ? 0.0 : 1.0 / 0.0) : 0.0 / 0.0;
    if (y >= 1.0 && y <= 128.0 && y == il_floor(y)) {
        /* whole exponents (the usual shininess and spot exponents, which GL
         * limits to 128) by repeated squaring, in a fixed order: within
         * about y ulps, and several times faster than exp2(y log2 x) */
        unsigned k = (unsigned)y;
        double r = 1.0, b = x;
        for (;;) {
            if (k & 1u)
                r *= b;
            k >>= 1;
            if (!k)
                return r;
            b *= b;
        }
    }
    return il_exp2(y * il_log2(x));
}

/* sin and cos of r radians, |r| <= pi/4, by their Taylor series. */
static void sincos_reduced(double r, double *s, double *c)
{
    double r2 = r * r;
    double ps = -1.0 / 1307674368000.0;           /* -1/15! */
    ps = ps * r2 + 1.0 / 6227020800.0;
    ps = ps * r2 - 1.0 / 39916800.0;
    ps = ps * r2 + 1.0 / 362880.0;
    ps = ps * r2 - 1.0 / 5040.0;
    ps = ps * r2 + 1.0 / 120.0;
    ps = ps * r2 - 1.0 / 6.0;
    ps = ps * r2 + 1.0;
    double pc = 1.0 / 20922789888000.0;           /* 1/16! */
    pc = pc * r2 - 1.0 / 87178291200.0;
    pc = pc * r2 + 1.0 / 479001600.0;
    pc = pc * r2 - 1.0 / 3628800.0;
    pc = pc * r2 + 1.0 / 40320.0;
    pc = pc * r2 - 1.0 / 720.0;
    pc = pc * r2 + 1.0 / 24.0;
    pc = pc * r2 - 0.5;
    pc = pc * r2 + 1.0;
    *s = r * ps;
    *c = pc;
}

void il_sincos_deg(double deg, double *s, double *c)
{
    if (deg != deg || deg - deg != 0.0) { /* NaN or infinite */
        *s = *c = 0.0 / 0.0;
        return;
    }
    /* Reduce in degrees, where 90 is exact: deg = 90 q + r, |r| <= 45. */
    double d; /* deg less whole turns: (-360, 360) */
    if (deg >= 4503599627370496.0 || deg <= -4503599627370496.0) {
        /* |deg| >= 2^52 is a whole number, m 2^k (m < 2^53): its remainder
         * modulo 360, exactly, in integers */
        uint64_t bits;
        memcpy(&bits, &deg, sizeof bits);
        uint64_t m = (bits & 0xfffffffffffffull) | 0x10000000000000ull;
        int k = (int)((bits >> 52) & 0x7ff) - 1075;
        uint64_t r = m % 360, p = 1;
        for (; k > 0; k--) p = p * 2 % 360;
        d = (double)(r * p % 360);
        if (deg < 0.0)
            d = -d;
    } else {
        double turns = deg / 360.0;
        d = deg - (double)(int64_t)turns * 360.0;
    }
    double qf = (double)(int64_t)(d < 0.0 ? d / 90.0 - 0.5 : d / 90.0 + 0.5);
    double r = d - qf * 90.0;
    int q = ((int)qf % 4 + 4) % 4;
    double sr, cr;
    sincos_reduced(r * PI_OVER_180, &sr, &cr);
    switch (q) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
    }
}

double il_cos_deg(double deg) { double s, c; il_sincos_deg(deg, &s, &c); return c; }
double il_sin_deg(double deg) { double s, c; il_sincos_deg(deg, &s, &c); return s; }

/* The normal matrix's inverse (2.11.3): cofactors over the determinant. */
int mat3_inverse_of_upper(const double m[16], double out[9])
{
    /* a[r][c] = m[c*4 + r] */
#define A(r, c) (m[(c) * 4 + (r)])
    double c00 = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    double c01 = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
    double c02 = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
    double det = A(0, 0) * c00 + A(0, 1) * c01 + A(0, 2) * c02;
    if (det == 0.0 || det != det) {
        memset(out, 0, 9 * sizeof *out);
        return 0;
    }
    out[0] = c00 / det;
    out[1] = (A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2)) / det;
    out[2] = (A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1)) / det;
    out[3] = c01 / det;
    out[4] = (A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0)) / det;
    out[5] = (A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2)) / det;
    out[6] = c02 / det;
    out[7] = (A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1)) / det;
    out[8] = (A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)) / det;
#undef A
    return 1;
}
