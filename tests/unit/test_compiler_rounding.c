/* test_compiler_rounding.c: the build keeps float rounding.
 *
 * GCC 12.2 at -O2 with its SLP vectorizer compiles the copy below as if
 * (double)(float)x were x. The library stores GL state as float and relies
 * on that rounding being real, so the build disables the pass; this test
 * fails if a flag change or a new compiler brings the miscompile back. */
#include "../common/check.h"

#include <stdint.h>

static uint64_t state = 1;
static uint64_t next(void)
{
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
static double uniform(void) { return (double)(next() >> 11) * 0x1.0p-53 * 6.0 - 3.0; }
static float to_float(void) { return (float)uniform(); }

__attribute__((noinline)) static void check_pair(const float *f, const double *d)
{
    for (int k = 0; k < 4; k++)
        CHECK((double)f[k] == d[k], "component %d: float %.17g copied as %.17g", k, (double)f[k], d[k]);
}

int main(void)
{
    for (int i = 0; i < 1000; i++) {
        float v[4] = { to_float(), to_float(), to_float(), 1.0f };
        double d[4] = { v[0], v[1], v[2], v[3] };
        check_pair(v, d);
    }
    return check_finish("test_compiler_rounding");
}
