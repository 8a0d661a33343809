/* test_sampler.c: the sampler's specialised path (LINEAR on a borderless 2D
 * image, REPEAT on both axes) gives the general path's bits, on random
 * images and coordinates: large, negative, near texel centres and edges,
 * NaN and infinities. (White-box: linked with the library's objects.) */
#include "raster/texture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long long rng_state = 88172645463325252ull;
static unsigned long long rng(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return rng_state;
}
static double uniform(void) { return (double)(rng() >> 11) / 9007199254740992.0; }

static double coordinate(long n)
{
    switch (rng() % 8) {
    case 0: return (double)(long)(rng() % 4096) / (double)n - 16.0;             /* on a texel edge */
    case 1: return ((double)(long)(rng() % 4096) + 0.5) / (double)n - 16.0;     /* on a centre */
    case 2: return (uniform() - 0.5) * 1e9;
    case 3: { static const double special[] = { NAN, INFINITY, -INFINITY, 0.0, -0.0, 1.0, -1.0, 1e300 };
              return special[rng() % 8]; }
    default: return (uniform() - 0.5) * 8.0;
    }
}

int main(void)
{
    long checked = 0, failures = 0;
    for (int img = 0; img < 200; img++) {
        struct il_teximage im;
        memset(&im, 0, sizeof im);
        im.width = 1 << (rng() % 7);
        im.height = 1 << (rng() % 7);
        im.depth = 1;
        im.base = GL_RGBA;
        im.internal_format = GL_RGBA8;
        im.texels = malloc((size_t)im.width * (size_t)im.height * 4);
        for (long i = 0; i < (long)im.width * im.height * 4; i++) im.texels[i] = (uint8_t)rng();
        struct il_texparams p;
        memset(&p, 0, sizeof p);
        p.min_filter = GL_LINEAR;
        p.mag_filter = GL_LINEAR;
        p.wrap[0] = p.wrap[1] = p.wrap[2] = GL_REPEAT;
        for (int n = 0; n < 2000; n++) {
            double s = coordinate(im.width), t = coordinate(im.height), fast[4], general[4];
            texture_sample_level_test(&im, IL_TEX_2D, &p, GL_LINEAR, s, t, 0.0, fast, 0);
            texture_sample_level_test(&im, IL_TEX_2D, &p, GL_LINEAR, s, t, 0.0, general, 1);
            checked++;
            if (memcmp(fast, general, sizeof fast) != 0) {
                if (failures++ < 10)
                    fprintf(stderr, "FAIL %dx%d at (%.17g, %.17g): %.17g vs %.17g\n", im.width, im.height, s, t,
                            fast[0], general[0]);
            }
        }
        free(im.texels);
    }
    printf("%ld lookups: the specialised sampler gives the general one's bits, %ld failures\n", checked, failures);
    return failures != 0;
}
