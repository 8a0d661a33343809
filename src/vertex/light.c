/* light.c: the reference lighting kernel, OpenGL 2.1 section 2.14.1.
 *
 *   c_pri = e_cm + a_cm a_cs
 *         + sum_i att_i spot_i (a_cm a_cli + (n.VP_i) d_cm d_cli)
 *   c_sec = sum_i att_i spot_i f_i (n.h_i)^s_rm s_cm s_cli
 *
 * With SINGLE_COLOR the specular sum goes into c_pri and c_sec is zero.
 * Arithmetic is double and written out in a fixed order; SIMD variants must
 * reproduce it bit for bit. A vector is made a unit vector by one division
 * and three products (the divider is the kernel's bottleneck; the result
 * is within an ulp or two of three quotients). */
#include "vertex/light.h"

#include "core/math.h"
#include "core/simd.h"
#include "ilumina/ilumina.h"

#include <string.h>

static double dot3(double ax, double ay, double az, double bx, double by, double bz)
{
    return ax * bx + ay * by + az * bz;
}

static float clampf(double v) { return (float)il_clamp01(v); }

/* rec (NULL when drawing, where the call inlines without it): every term
 * as it is added, for the inspector */
static inline void light_vertex_face(const struct il_derived *d, const struct il_face_terms *f,
                                     double vx, double vy, double vz,
                                     double nx, double ny, double nz,
                                     double pri[4], double sec[4], struct ilumina_color_terms *rec)
{
    pri[0] = f->scene[0]; pri[1] = f->scene[1]; pri[2] = f->scene[2]; pri[3] = f->scene[3];
    sec[0] = sec[1] = sec[2] = sec[3] = 0.0;

    /* unit(-V): the direction to a local viewer at the eye-space origin */
    double ux = 0.0, uy = 0.0, uz = 0.0;
    if (d->local_viewer) {
        double len = il_sqrt(vx * vx + vy * vy + vz * vz);
        if (len > 0.0) {
            double inv = 1.0 / len;
            ux = -vx * inv; uy = -vy * inv; uz = -vz * inv;
        }
    }

    for (unsigned j = 0; j < d->nlights; j++) {
        const struct il_light_terms *L = &d->light[j];
        double px, py, pz, att = 1.0;
        if (L->positional) {
            px = L->position[0] - vx; py = L->position[1] - vy; pz = L->position[2] - vz;
            double dist2 = dot3(px, py, pz, px, py, pz);
            double dist = il_sqrt(dist2);
            if (dist > 0.0) {
                double inv = 1.0 / dist;
                px *= inv; py *= inv; pz *= inv;
            }
            if (L->attenuated) /* 2.14.1, attenuation */
                att = 1.0 / (L->attenuation[0] + L->attenuation[1] * dist + L->attenuation[2] * dist2);
        } else {
            px = L->direction[0]; py = L->direction[1]; pz = L->direction[2];
        }

        struct ilumina_light_term *R = rec ? &rec->light[j] : NULL;
        if (R) {
            memset(R, 0, sizeof *R);
            R->index = d->light_index[j];
            R->positional = L->positional;
            R->vp[0] = px; R->vp[1] = py; R->vp[2] = pz;
            R->distance = L->positional ? il_sqrt(dot3(L->position[0] - vx, L->position[1] - vy, L->position[2] - vz,
                                                       L->position[0] - vx, L->position[1] - vy, L->position[2] - vz)) : 0.0;
            R->attenuation = att;
            R->n_dot_vp = dot3(nx, ny, nz, px, py, pz);
        }
        double spot = 1.0;
        if (L->spot) { /* 2.14.1, spotlight factor: PV . s_dl */
            double c = -dot3(px, py, pz, L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]);
            if (!(c >= L->spot_cos_cutoff)) {
                if (R) R->outside_cone = 1;
                continue; /* outside the cone: the whole contribution is zero */
            }
            spot = il_pow(c < 0.0 ? 0.0 : c, L->spot_exponent);
        }
        double scale = att * spot;

        double ndl = dot3(nx, ny, nz, px, py, pz);
        double diff = ndl > 0.0 ? ndl : 0.0;
        double spec = 0.0;
        if (ndl > 0.0) { /* f_i = 1 */
            double hx, hy, hz;
            if (!L->positional && !d->local_viewer) {
                hx = L->half_infinite[0]; hy = L->half_infinite[1]; hz = L->half_infinite[2];
            } else {
                hx = px; hy = py; hz = pz;
                if (d->local_viewer) { hx += ux; hy += uy; hz += uz; }
                else hz += 1.0;
                double hl = il_sqrt(dot3(hx, hy, hz, hx, hy, hz));
                if (hl > 0.0) {
                    double inv = 1.0 / hl;
                    hx *= inv; hy *= inv; hz *= inv;
                }
            }
            double ndh = dot3(nx, ny, nz, hx, hy, hz);
            spec = il_pow(ndh > 0.0 ? ndh : 0.0, f->shininess);
            if (R) {
                R->f = 1;
                R->h[0] = hx; R->h[1] = hy; R->h[2] = hz;
                R->n_dot_h = ndh;
            }
        }
        if (R)
            R->spot = spot;

        for (int k = 0; k < 3; k++) {
            double a = f->ambient[j][k] + diff * f->diffuse[j][k];
            double s = spec * f->specular[j][k];
            if (d->separate_specular) {
                pri[k] += scale * a;
                sec[k] += scale * s;
            } else {
                pri[k] += scale * (a + s);
            }
            if (R) {
                R->ambient[k] = f->ambient[j][k];
                R->diffuse[k] = diff * f->diffuse[j][k];
                R->specular[k] = s;
                R->primary[k] = d->separate_specular ? scale * a : scale * (a + s);
                R->secondary[k] = d->separate_specular ? scale * s : 0.0;
            }
        }
    }
}

/* a[i] and a[i-1] the same bits (so -0 and 0 differ, as they may in a result) */
static int same(const double *a, size_t i) { return memcmp(&a[i], &a[i - 1], sizeof *a) == 0; }

void light_eval_batch_scalar(const struct il_derived *d, size_t n,
                             const double *ex, const double *ey, const double *ez,
                             const double *nx, const double *ny, const double *nz,
                             const struct il_lit_out *out)
{
    int faces = out->want_back ? 2 : 1;
    /* a vertex whose inputs equal the previous one's gets its colours: a
     * constant normal is lit once (with only directional lights and an
     * infinite viewer the position does not matter) */
    int by_normal = !d->local_viewer;
    for (unsigned j = 0; j < d->nlights; j++)
        by_normal &= !d->light[j].positional;
    for (size_t i = 0; i < n; i++) {
        if (i > 0 && same(nx, i) && same(ny, i) && same(nz, i) &&
            (by_normal || (same(ex, i) && same(ey, i) && same(ez, i)))) {
            for (int face = 0; face < faces; face++)
                for (int c = 0; c < 2; c++) {
                    for (int k = 0; k < 4; k++)
                        out->color[face][c][k][i] = out->color[face][c][k][i - 1];
                    if (out->sum[face][c][0])
                        for (int k = 0; k < 3; k++)
                            out->sum[face][c][k][i] = out->sum[face][c][k][i - 1];
                }
            continue;
        }
        for (int face = 0; face < faces; face++) {
            double sign = face == IL_FRONT ? 1.0 : -1.0;
            double pri[4], sec[4];
            light_vertex_face(d, &d->face[face], ex[i], ey[i], ez[i],
                              sign * nx[i], sign * ny[i], sign * nz[i], pri, sec, NULL);
            for (int k = 0; k < 4; k++) {
                out->color[face][0][k][i] = clampf(pri[k]);
                out->color[face][1][k][i] = clampf(sec[k]);
            }
            if (out->sum[face][0][0])
                for (int k = 0; k < 3; k++) {
                    out->sum[face][0][k][i] = pri[k];
                    out->sum[face][1][k][i] = sec[k];
                }
        }
    }
}

void light_explain_vertex(const struct il_derived *d, const struct il_face_terms *f, const double v[3],
                          const double n[3], struct ilumina_color_terms *out)
{
    double pri[4], sec[4];
    out->nlights = (int)d->nlights;
    out->separate_specular = d->separate_specular;
    light_vertex_face(d, f, v[0], v[1], v[2], n[0], n[1], n[2], pri, sec, out);
    for (int k = 0; k < 4; k++) {
        if (k < 3) {
            out->scene[k] = f->scene[k];
            out->sum[k] = pri[k];
            out->secondary_sum[k] = sec[k];
        }
        out->clamped[k] = clampf(pri[k]);
        out->secondary[k] = clampf(sec[k]);
    }
    out->sum[3] = pri[3];
}

void light_eval_batch(const struct il_derived *d, size_t n,
                      const double *ex, const double *ey, const double *ez,
                      const double *nx, const double *ny, const double *nz,
                      const struct il_lit_out *out)
{
    il_light_kernel *k = light_eval_batch_scalar;
    switch (simd_level()) {
#if defined(__x86_64__)
    case IL_SIMD_SSE2: k = light_eval_batch_sse2; break;
    case IL_SIMD_AVX2: k = light_eval_batch_avx2; break;
#elif defined(__aarch64__)
    case IL_SIMD_NEON: k = light_eval_batch_neon; break;
#endif
    default: break;
    }
    k(d, n, ex, ey, ez, nx, ny, nz, out);
}
