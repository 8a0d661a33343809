/* fuzz_gl.c: the libFuzzer target (clang -fsanitize=fuzzer,address,undefined):
 * each input is one session of GL and OSMesa calls (fuzz.h). */
#include "fuzz.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_run(data, size, NULL);
    return 0;
}
