/* test_math.c: the library's own elementary functions (src/core/math.c).
 * Accuracy against libm in double, exact special values, and golden bit
 * patterns: these results must be the same on every CPU and libc, so a
 * change in them is a change in rendered colours. */
#include "../common/check.h"

#include "core/math.h"

#include <stdint.h>
#include <string.h>

static uint64_t bits(double x) { uint64_t u; memcpy(&u, &x, sizeof u); return u; }

int main(void)
{
    uint64_t s = 12345;
    double worst_pow = 0, worst_trig = 0;
    for (int i = 0; i < 200000; i++) {
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        double x = (double)(s >> 11) * 0x1.0p-53;
        double y = 128.0 * (double)((s * 0x9e3779b97f4a7c15ull) >> 11) * 0x1.0p-53;
        double p = il_pow(x, y), q = pow(x, y);
        double e = q > 1e-300 ? fabs(p - q) / q : fabs(p - q);
        if (e > worst_pow) worst_pow = e;
        double deg = 1440.0 * x - 720.0, sn, cs;
        il_sincos_deg(deg, &sn, &cs);
        double es = fabs(sn - sin(deg * M_PI / 180.0)), ec = fabs(cs - cos(deg * M_PI / 180.0));
        if (es > worst_trig) worst_trig = es;
        if (ec > worst_trig) worst_trig = ec;
    }
    CHECK(worst_pow < 1e-12, "pow relative error %g", worst_pow);
    CHECK(worst_trig < 1e-14, "sin/cos error %g", worst_trig);

    /* exact values */
    CHECK(il_pow(0.0, 0.0) == 1.0, "0^0");
    CHECK(il_pow(0.0, 3.0) == 0.0, "0^3");
    CHECK(il_pow(0.7, 0.0) == 1.0, "x^0");
    CHECK(il_pow(1.0, 128.0) == 1.0, "1^y");
    CHECK(il_pow(0.5, 2.0) == 0.25, "0.5^2 = %.17g", il_pow(0.5, 2.0));
    CHECK(il_pow(2.0, 10.0) == 1024.0, "2^10 = %.17g", il_pow(2.0, 10.0));
    for (int k = -1074; k <= 1023; k += 7) {
        CHECK(il_exp2((double)k) == ldexp(1.0, k), "exp2(%d)", k);
        CHECK(il_log2(ldexp(1.0, k)) == (double)k, "log2(2^%d)", k);
    }
    CHECK(il_exp2(2000.0) == INFINITY && il_exp2(-2000.0) == 0.0, "exp2 range");
    CHECK(il_cos_deg(90.0) == 0.0 && il_cos_deg(-270.0) == 0.0, "cos 90");
    CHECK(il_cos_deg(0.0) == 1.0 && il_cos_deg(180.0) == -1.0 && il_cos_deg(360.0) == 1.0, "cos 0/180/360");
    CHECK(il_sin_deg(90.0) == 1.0 && il_sin_deg(-90.0) == -1.0 && il_sin_deg(720.0) == 0.0, "sin");
    CHECK(fabs(il_sin_deg(30.0) - 0.5) < 1e-16, "sin 30");
    CHECK(fabs(il_cos_deg(1e10) - cos(fmod(1e10, 360.0) * M_PI / 180.0)) < 1e-12, "large angle reduction");
    double nan_s, nan_c;
    il_sincos_deg(NAN, &nan_s, &nan_c);
    CHECK(isnan(nan_s) && isnan(nan_c), "sincos NaN");
    il_sincos_deg(INFINITY, &nan_s, &nan_c);
    CHECK(isnan(nan_s), "sincos Inf");
    /* Huge angles (a fuzzed glRotate): every double from 2^52 on is a whole
     * number of degrees, reduced modulo 360 exactly. The remainders were
     * computed apart, in Python's integers. */
    static const struct { double deg, rem; } huge[] = {
        { 1e30, 16 }, { -8.3e34, -216 }, { 1152921504606847232.0, 32 }, { 13510798882114008.0, 48 },
        { 1.7976931348623157e308, 128 }, { 4503599627370495.0, 15 }, { 4503599627370497.0, 17 },
    };
    for (size_t i = 0; i < sizeof huge / sizeof huge[0]; i++) {
        double s1, c1, s2, c2;
        il_sincos_deg(huge[i].deg, &s1, &c1);
        il_sincos_deg(huge[i].rem, &s2, &c2);
        CHECK(s1 == s2 && c1 == c2, "sincos of %g: (%g, %g), of its remainder %g: (%g, %g)", huge[i].deg, s1, c1,
              huge[i].rem, s2, c2);
    }
    CHECK(isnan(il_log2(-1.0)) && il_log2(0.0) == -INFINITY, "log2 domain");
    CHECK(il_pow(5e-324, 2.0) == 0.0, "subnormal base");

    /* whole exponents go by repeated squaring: each squaring doubles the
     * relative error, so x^e is within about e ulps (1.5e-14 at 128) */
    for (int e = 1; e <= 128; e++)
        for (double x = 0.013; x < 1.0; x += 0.0731) {
            double want = pow(x, e), got = il_pow(x, e);
            CHECK(fabs(got - want) <= 1.2e-16 * (e + 2) * want, "pow(%g, %d): %.17g vs %.17g", x, e, got, want);
        }

    /* golden bits: the same on every machine (the exact 0x3fdcfee579a9824d
     * lies between this whole-exponent result and exp2(y log2 x)'s 24c) */
    CHECK(bits(il_pow(0.9238795325112867, 10.0)) == 0x3fdcfee579a9824eull, "golden pow %016llx",
          (unsigned long long)bits(il_pow(0.9238795325112867, 10.0)));
    CHECK(bits(il_pow(0.3, 127.5)) == 0x321736a23ac366d4ull, "golden pow 2 %016llx",
          (unsigned long long)bits(il_pow(0.3, 127.5)));
    CHECK(bits(il_cos_deg(24.7216)) == 0x3fed11353cba30ceull, "golden cos %016llx",
          (unsigned long long)bits(il_cos_deg(24.7216)));
    return check_finish("test_math");
}
