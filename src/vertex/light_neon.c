/* light_neon.c: the lighting kernel two vertices at a time, for AArch64
 * (Advanced SIMD is part of the architecture). See light_kernel.h. */
#include "vertex/light.h"

#if defined(__aarch64__)
#include <arm_neon.h>

typedef float64x2_t VD;
typedef uint64x2_t VM;
#define VN 2
#define v_set1 vdupq_n_f64
#define v_load vld1q_f64
#define v_store vst1q_f64
#define v_add vaddq_f64
#define v_sub vsubq_f64
#define v_mul vmulq_f64
#define v_div vdivq_f64
#define v_sqrt vsqrtq_f64
#define v_neg vnegq_f64
#define v_gt vcgtq_f64
#define v_ge vcgeq_f64
#define v_lt vcltq_f64
#define v_eq vceqq_f64
#define v_sel(m, a, b) vbslq_f64((m), (a), (b))
#define v_any(m) (vmaxvq_u32(vreinterpretq_u32_u64(m)) != 0)
#define v_store_f(p, a) vst1_f32((p), vcvt_f32_f64(a))
#define LIGHT_KERNEL light_eval_batch_neon
#include "vertex/light_kernel.h"
#endif
