/* simd.h: which SIMD kernels run.
 *
 * The best level the processor has (AVX2, else SSE2 on x86-64; NEON on
 * AArch64), or the one ILUMINA_SIMD names (scalar, sse2, avx2, neon) when
 * the processor has it; a level it lacks, or a name it does not know,
 * falls back to the best it has. Every level gives the same bits: the
 * kernels repeat the scalar reference's operations lane by lane. */
#ifndef IL_CORE_SIMD_H
#define IL_CORE_SIMD_H

enum il_simd { IL_SIMD_SCALAR, IL_SIMD_SSE2, IL_SIMD_AVX2, IL_SIMD_NEON };

enum il_simd simd_level(void);
const char *simd_name(enum il_simd level);

#endif
