/* test_clear_round.c: glClearColor's conversion to an 8-bit colour buffer
 * (2.14.9, 4.2.3: a clamped float component f becomes round(f * 255) in
 * an 8-bit buffer), for floats whose product with 255 lies just off a
 * half: 0.9f * 255 = 229.49999392, 0.3f * 255 = 76.50000304. Found by
 * g3dviewer in tests/programs (its background is glClearColor(0.9, 0.8,
 * 0.6)): Mesa's llvmpipe multiplies in float, where both products round
 * to the half itself, then rounds the half to even, and clears to 230 and
 * 76; ilumina's 229 and 77 are the nearest integers (docs/mesa-differences.md). */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <math.h>

int main(void)
{
    OSMesaContext c = fixture_begin(0, 0);
    static const float f[4] = { 0.9f, 0.1f, 0.3f, 0.7f };
    static const int want[4] = { 229, 26, 77, 178 }; /* round of the exact products, worked out by hand */
    glClearColor(f[0], f[1], f[2], f[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (int k = 0; k < 4; k++) {
        CHECK_EQ_INT(floor((double)f[k] * 255.0 + 0.5), want[k]); /* the products are not halves */
        for (int i = 0; i < 64 * 64; i += 97)
            CHECK_EQ_INT(fixture_buffer[i * 4 + k], want[k]);
    }
    unsigned char px[4] = { 0 };
    glReadPixels(3, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (int k = 0; k < 4; k++)
        CHECK_EQ_INT(px[k], want[k]);
    CHECK_ERROR(GL_NO_ERROR);
    fixture_end(c);
    return check_finish("test_clear_round");
}
