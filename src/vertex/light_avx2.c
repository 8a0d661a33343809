/* light_avx2.c: the lighting kernel four vertices at a time, for
 * processors with AVX2 (compiled with -mavx2 and nothing more: no FMA).
 * See light_kernel.h. */
#include "vertex/light.h"

#if defined(__x86_64__)
#include <immintrin.h>

typedef __m256d VD;
typedef __m256d VM;
#define VN 4
#define v_set1 _mm256_set1_pd
#define v_load _mm256_loadu_pd
#define v_store _mm256_storeu_pd
#define v_add _mm256_add_pd
#define v_sub _mm256_sub_pd
#define v_mul _mm256_mul_pd
#define v_div _mm256_div_pd
#define v_sqrt _mm256_sqrt_pd
#define v_neg(a) _mm256_xor_pd((a), _mm256_set1_pd(-0.0))
#define v_gt(a, b) _mm256_cmp_pd((a), (b), _CMP_GT_OQ)
#define v_ge(a, b) _mm256_cmp_pd((a), (b), _CMP_GE_OQ)
#define v_lt(a, b) _mm256_cmp_pd((a), (b), _CMP_LT_OQ)
#define v_eq(a, b) _mm256_cmp_pd((a), (b), _CMP_EQ_OQ)
#define v_sel(m, a, b) _mm256_blendv_pd((b), (a), (m))
#define v_any(m) (_mm256_movemask_pd(m) != 0)
#define v_store_f(p, a) _mm_storeu_ps((p), _mm256_cvtpd_ps(a))
#define LIGHT_KERNEL light_eval_batch_avx2
#include "vertex/light_kernel.h"
#endif
