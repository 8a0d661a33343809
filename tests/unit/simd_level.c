/* simd_level.c: prints the SIMD level ilumina runs (ilumina_simd()), so
 * that tests/diff/determinism.sh knows which levels ILUMINA_SIMD can
 * choose on this processor. */
#include <ilumina/ilumina.h>
#include <stdio.h>

int main(void)
{
    puts(ilumina_simd());
    return 0;
}
