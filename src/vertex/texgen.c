/* texgen.c: see texgen.h. */
#include "vertex/texgen.h"

#include "core/math.h"
#include "vertex/transform.h"

void texcoord_compute(struct il_context *ctx, unsigned unit, const double obj[4], const double eye[4],
                      const float normal[3], const float in[4], float out[4])
{
    const struct il_texunit *tu = &ctx->s.texture.unit[unit];
    double t[4] = { in[0], in[1], in[2], in[3] };
    if (tu->gen_enabled[0] | tu->gen_enabled[1] | tu->gen_enabled[2] | tu->gen_enabled[3]) {
        double n[3] = { 0, 0, 0 }, u[3] = { 0, 0, 0 }, r[3] = { 0, 0, 0 }, m = 0.0;
        int need_n = 0;
        for (int c = 0; c < 4; c++)
            if (tu->gen_enabled[c] && tu->gen_mode[c] != GL_OBJECT_LINEAR && tu->gen_mode[c] != GL_EYE_LINEAR)
                need_n = 1;
        if (need_n) {
            /* n': the normal in eye coordinates, rescaled and normalized
             * as lighting sees it (2.11.3) */
            transform_normals(&ctx->derived, ctx->s.transform.rescale_normal, ctx->s.transform.normalize, 1,
                              &normal[0], &normal[1], &normal[2], &n[0], &n[1], &n[2]);
            /* u: the unit vector from the origin to the vertex */
            double w = eye[3] != 0.0 ? eye[3] : 1.0;
            double e[3] = { eye[0] / w, eye[1] / w, eye[2] / w };
            double len = il_sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            if (len > 0.0)
                for (int k = 0; k < 3; k++) u[k] = e[k] / len;
            /* r = u - 2 n' (n' . u) */
            double nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
            for (int k = 0; k < 3; k++) r[k] = u[k] - 2.0 * n[k] * nu;
            /* m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2) */
            m = 2.0 * il_sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0) * (r[2] + 1.0));
        }
        for (int c = 0; c < 4; c++) {
            if (!tu->gen_enabled[c])
                continue;
            switch (tu->gen_mode[c]) {
            case GL_OBJECT_LINEAR: {
                const double *p = tu->object_plane[c];
                t[c] = p[0] * obj[0] + p[1] * obj[1] + p[2] * obj[2] + p[3] * obj[3];
                break;
            }
            case GL_EYE_LINEAR: { /* the plane was taken to eye space by glTexGen */
                const double *p = tu->eye_plane[c];
                t[c] = p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] + p[3] * eye[3];
                break;
            }
            case GL_SPHERE_MAP: /* s and t only (glTexGen refuses it for r and q) */
                t[c] = m != 0.0 ? r[c] / m + 0.5 : 0.5;
                break;
            case GL_REFLECTION_MAP:
                t[c] = r[c];
                break;
            default: /* GL_NORMAL_MAP */
                t[c] = n[c];
                break;
            }
        }
    }
    double tt[4];
    mat4_transform(il_unit_texture(ctx, unit), t, tt);
    for (int k = 0; k < 4; k++)
        out[k] = (float)tt[k];
}
