/* fuzz_gl.c: the libFuzzer target (clang -fsanitize=fuzzer,address,undefined):
 * each input is one session of GL and OSMesa calls (fuzz.h), checked
 * against the shadow model after every call (tests/common/shadow.h),
 * which aborts on a broken invariant: libFuzzer keeps it as a crash. */
#include "fuzz.h"
#include "../common/shadow.h"

static void check(void *data, const char *name, long long result)
{
    (void)data;
    (void)result;
    shadow_after_call(name);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const struct fz_options options = { .after = check };
    fz_run(data, size, &options);
    return 0;
}
