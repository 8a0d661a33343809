/* light.h: the lighting kernel (2.14.1), reference version.
 *
 * In: eye-space positions (dehomogenized) and final eye-space normals, as
 * structure-of-arrays doubles, and the derived lighting state. Out: clamped
 * float colours, per face, primary and secondary, one array per channel.
 * The back face is lit only when out->want_back is set (two-sided lighting):
 * it uses -n and the back material. */
#ifndef IL_VERTEX_LIGHT_H
#define IL_VERTEX_LIGHT_H

#include "state/context.h"

struct il_lit_out {
    float *color[2][2][4];   /* [face][0 primary, 1 secondary][r g b a] */
    int want_back;
    /* optional (NULL: not wanted): the sums before clamping, r g b, in
     * double, for the tests that hold the kernels to the same bits and for
     * explaining a colour */
    double *sum[2][2][3];
};

/* The kernel of the SIMD level in use (core/simd.h). */
void light_eval_batch(const struct il_derived *d, size_t n,
                      const double *ex, const double *ey, const double *ez,
                      const double *nx, const double *ny, const double *nz,
                      const struct il_lit_out *out);

/* The reference kernel's terms for one face of one vertex at eye-space
 * point v with normal n (the inspector: ilumina.h). The sums and clamped
 * colours are the bits every kernel gives; emission and scene_ambient are
 * the caller's (f->scene is their sum). */
struct ilumina_color_terms;
void light_explain_vertex(const struct il_derived *d, const struct il_face_terms *f, const double v[3],
                          const double n[3], struct ilumina_color_terms *out);

/* The kernels, each giving the same bits: the scalar reference (light.c)
 * and its SIMD copies (light_kernel.h), present where the target has them. */
typedef void il_light_kernel(const struct il_derived *d, size_t n,
                             const double *ex, const double *ey, const double *ez,
                             const double *nx, const double *ny, const double *nz,
                             const struct il_lit_out *out);
il_light_kernel light_eval_batch_scalar;
#if defined(__x86_64__)
il_light_kernel light_eval_batch_sse2, light_eval_batch_avx2;
#elif defined(__aarch64__)
il_light_kernel light_eval_batch_neon;
#endif

#endif
