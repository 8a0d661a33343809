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
};

void light_eval_batch(const struct il_derived *d, size_t n,
                      const double *ex, const double *ey, const double *ez,
                      const double *nx, const double *ny, const double *nz,
                      const struct il_lit_out *out);

#endif
