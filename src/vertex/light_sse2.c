/* light_sse2.c: the lighting kernel two vertices at a time (SSE2, which
 * every x86-64 processor has). See light_kernel.h. */
#include "vertex/light.h"

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>

typedef __m128d VD;
typedef __m128d VM;
#define VN 2
#define v_set1 _mm_set1_pd
#define v_load _mm_loadu_pd
#define v_store _mm_storeu_pd
#define v_add _mm_add_pd
#define v_sub _mm_sub_pd
#define v_mul _mm_mul_pd
#define v_div _mm_div_pd
#define v_sqrt _mm_sqrt_pd
#define v_neg(a) _mm_xor_pd((a), _mm_set1_pd(-0.0))
#define v_gt _mm_cmpgt_pd
#define v_ge _mm_cmpge_pd
#define v_lt _mm_cmplt_pd
#define v_eq _mm_cmpeq_pd
#define v_sel(m, a, b) _mm_or_pd(_mm_and_pd((m), (a)), _mm_andnot_pd((m), (b)))
#define v_any(m) (_mm_movemask_pd(m) != 0)
static inline void v_store_f(float *p, VD a)
{
    float t[4];
    _mm_storeu_ps(t, _mm_cvtpd_ps(a));
    p[0] = t[0];
    p[1] = t[1];
}
#define LIGHT_KERNEL light_eval_batch_sse2
#include "vertex/light_kernel.h"
#endif
