/* texgen.h: a vertex's texture coordinates for one unit: generated
 * (2.11.4, glTexGen) where TEXTURE_GEN_x is on, then through the unit's
 * texture matrix. */
#ifndef IL_VERTEX_TEXGEN_H
#define IL_VERTEX_TEXGEN_H

#include "state/context.h"

/* obj: object coordinates; eye: eye coordinates; normal: the object-space
 * normal; in: the vertex's texture coordinates. The derived state must be
 * up to date (derive_update). */
void texcoord_compute(struct il_context *ctx, unsigned unit, const double obj[4], const double eye[4],
                      const float normal[3], const float in[4], float out[4]);

#endif
