/* transform.h: matrices and the batched position/normal transforms (2.11).
 * Matrices are column-major doubles; batches are structure-of-arrays. */
#ifndef IL_VERTEX_TRANSFORM_H
#define IL_VERTEX_TRANSFORM_H

#include "state/context.h"

void mat4_identity(il_mat4 *m);
void mat4_mul(il_mat4 *out, const il_mat4 *a, const il_mat4 *b); /* out = a b */
void mat4_transform(const il_mat4 *m, const double in[4], double out[4]);
/* The inverse of a 4x4; 0 if singular. */
int mat4_inverse(const il_mat4 *m, il_mat4 *out);

/* Object-space positions through M: out = M (x y z w). */
void transform_points(const il_mat4 *m, size_t n,
                      const float *x, const float *y, const float *z, const float *w,
                      double *ox, double *oy, double *oz, double *ow);

/* Normals to eye space: n' = n M^-1, then the rescale factor and/or
 * normalization when enabled (2.11.3). */
void transform_normals(const struct il_derived *d, int rescale, int normalize, size_t n,
                       const float *nx, const float *ny, const float *nz,
                       double *ox, double *oy, double *oz);

#endif
