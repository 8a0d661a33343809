/* simd.c: see simd.h. */
#include "core/simd.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

static pthread_once_t once = PTHREAD_ONCE_INIT;
static enum il_simd level;

static int supported(enum il_simd l)
{
    switch (l) {
    case IL_SIMD_SCALAR: return 1;
#if defined(__x86_64__)
    case IL_SIMD_SSE2: return 1;
    case IL_SIMD_AVX2: __builtin_cpu_init(); return __builtin_cpu_supports("avx2");
#elif defined(__aarch64__)
    case IL_SIMD_NEON: return 1;
#endif
    default: return 0;
    }
}

static void choose(void)
{
    static const enum il_simd best_first[] = { IL_SIMD_AVX2, IL_SIMD_NEON, IL_SIMD_SSE2, IL_SIMD_SCALAR };
    for (size_t i = 0; i < sizeof best_first / sizeof best_first[0]; i++)
        if (supported(best_first[i])) {
            level = best_first[i];
            break;
        }
    const char *env = getenv("ILUMINA_SIMD");
    if (env)
        for (int l = IL_SIMD_SCALAR; l <= IL_SIMD_NEON; l++)
            if (strcmp(env, simd_name((enum il_simd)l)) == 0 && supported((enum il_simd)l))
                level = (enum il_simd)l;
}

enum il_simd simd_level(void)
{
    pthread_once(&once, choose);
    return level;
}

const char *simd_name(enum il_simd l)
{
    static const char *const names[] = { "scalar", "sse2", "avx2", "neon" };
    return names[l];
}
