/* light_kernel.h: the lighting kernel of light.c, VN vertices at a time.
 *
 * Included once by each SIMD translation unit (light_sse2.c, light_avx2.c,
 * light_neon.c), which first defines the vector of VN doubles and its
 * operations:
 *
 *   VD                     the vector type
 *   VM                     a mask of VN lanes
 *   VN                     its lanes
 *   v_set1(x) v_load(p) v_store(p, a)
 *   v_add v_sub v_mul v_div v_sqrt   IEEE, correctly rounded, lane by lane
 *   v_neg(a)               the sign flipped (as C's unary minus)
 *   v_gt v_ge v_lt v_eq    ordered comparisons: a mask, false for NaN
 *   v_sel(m, a, b)         m ? a : b, lane by lane
 *   v_any(m)               some lane of m is set
 *   v_store_f(p, a)        the lanes rounded to float (as C's cast)
 *   LIGHT_KERNEL           the name of the entry point to define
 *
 * Every lane does exactly the operations light.c does for one vertex, in
 * the same order, so the results are the same bits. Where light.c
 * branches on a vertex's value the lanes compute both ways and select;
 * where it divides only by a non-zero value the other lanes divide by 1,
 * so that no lane divides by zero where light.c does not. Branches on the
 * state (the kind of each light, the viewer) are uniform: kernel() is
 * instantiated for the configurations the issue names (an infinite light
 * and viewer, no spot, no attenuation, one light), with the tests that do
 * not apply compiled away. */

#include "core/math.h"

#include <string.h>

/* What the configuration is known to be, at compile time. */
enum {
    K_INFINITE = 1,   /* every light directional, and an infinite viewer */
    K_NO_SPOT = 2,    /* no light is a spotlight */
    K_NO_ATT = 4,     /* no light is attenuated */
    K_ONE = 8,        /* a single light */
};

static inline VD v_dot3(VD ax, VD ay, VD az, VD bx, VD by, VD bz)
{
    return v_add(v_add(v_mul(ax, bx), v_mul(ay, by)), v_mul(az, bz));
}

/* (x, y, z) times 1 / len on the lanes where len > 0, as light.c makes a
 * unit vector; the others keep theirs (and divide by 1, not 0). */
static inline void v_unit3(VD *x, VD *y, VD *z, VD len)
{
    VM m = v_gt(len, v_set1(0.0));
    VD inv = v_div(v_set1(1.0), v_sel(m, len, v_set1(1.0)));
    *x = v_sel(m, v_mul(*x, inv), *x);
    *y = v_sel(m, v_mul(*y, inv), *y);
    *z = v_sel(m, v_mul(*z, inv), *z);
}

/* il_pow(x, y) on each lane, y the same for all. */
static inline VD v_pow(VD x, double y)
{
    if (y == 0.0)
        return v_set1(1.0);
    if (y >= 1.0 && y <= 128.0 && y == il_floor(y)) {
        /* the squarings of il_pow, which give 1 for x = 1 as its early
         * return does; x <= 0 and NaN take its special values */
        unsigned k = (unsigned)y;
        VD r = v_set1(1.0), b = x;
        for (;;) {
            if (k & 1u)
                r = v_mul(r, b);
            k >>= 1;
            if (!k)
                break;
            b = v_mul(b, b);
        }
        VD special = v_sel(v_eq(x, v_set1(0.0)), v_set1(0.0), v_set1(0.0 / 0.0));
        return v_sel(v_gt(x, v_set1(0.0)), r, special);
    }
    double t[VN];
    v_store(t, x);
    for (int i = 0; i < VN; i++)
        t[i] = il_pow(t[i], y);
    return v_load(t);
}

/* One face of VN vertices: light_vertex_face of light.c. */
static inline __attribute__((always_inline)) void
kernel_face(const struct il_derived *d, const struct il_face_terms *f, const unsigned known,
            VD vx, VD vy, VD vz, VD nx, VD ny, VD nz, VD pri[3], VD sec[3])
{
    const VD zero = v_set1(0.0), one = v_set1(1.0);
    for (int k = 0; k < 3; k++) {
        pri[k] = v_set1(f->scene[k]);
        sec[k] = zero;
    }
    const int local = !(known & K_INFINITE) && d->local_viewer;
    VD ux = zero, uy = zero, uz = zero;
    if (local) {
        VD len = v_sqrt(v_dot3(vx, vy, vz, vx, vy, vz));
        VM m = v_gt(len, zero);
        VD safe = v_sel(m, len, one);
        VD inv = v_div(one, safe);
        ux = v_sel(m, v_mul(v_neg(vx), inv), zero);
        uy = v_sel(m, v_mul(v_neg(vy), inv), zero);
        uz = v_sel(m, v_mul(v_neg(vz), inv), zero);
    }
    const unsigned nlights = (known & K_ONE) ? 1 : d->nlights;
    for (unsigned j = 0; j < nlights; j++) {
        const struct il_light_terms *L = &d->light[j];
        const int positional = !(known & K_INFINITE) && L->positional;
        VD px, py, pz, att = one;
        if (positional) {
            px = v_sub(v_set1(L->position[0]), vx);
            py = v_sub(v_set1(L->position[1]), vy);
            pz = v_sub(v_set1(L->position[2]), vz);
            VD dist2 = v_dot3(px, py, pz, px, py, pz);
            VD dist = v_sqrt(dist2);
            v_unit3(&px, &py, &pz, dist);
            if (!(known & K_NO_ATT) && L->attenuated)
                att = v_div(one, v_add(v_add(v_set1(L->attenuation[0]), v_mul(v_set1(L->attenuation[1]), dist)),
                                       v_mul(v_set1(L->attenuation[2]), dist2)));
        } else {
            px = v_set1(L->direction[0]); py = v_set1(L->direction[1]); pz = v_set1(L->direction[2]);
        }

        VD scale = att;
        VM in_cone = v_gt(one, zero); /* every lane, unless a spot says otherwise */
        const int spot = !(known & K_NO_SPOT) && L->spot;
        if (spot) {
            VD c = v_neg(v_dot3(px, py, pz, v_set1(L->spot_direction[0]), v_set1(L->spot_direction[1]),
                                v_set1(L->spot_direction[2])));
            in_cone = v_ge(c, v_set1(L->spot_cos_cutoff));
            if (!v_any(in_cone))
                continue; /* outside the cone: the whole contribution is zero */
            VD s = v_pow(v_sel(v_lt(c, zero), zero, c), L->spot_exponent);
            scale = v_mul(att, s);
        }

        VD ndl = v_dot3(nx, ny, nz, px, py, pz);
        VM lit = v_gt(ndl, zero);
        VD diff = v_sel(lit, ndl, zero);
        VD spec = zero;
        if (v_any(lit)) {
            VD hx, hy, hz;
            if (!positional && !local) {
                hx = v_set1(L->half_infinite[0]); hy = v_set1(L->half_infinite[1]); hz = v_set1(L->half_infinite[2]);
            } else {
                hx = px; hy = py; hz = pz;
                if (local) { hx = v_add(hx, ux); hy = v_add(hy, uy); hz = v_add(hz, uz); }
                else hz = v_add(hz, one);
                v_unit3(&hx, &hy, &hz, v_sqrt(v_dot3(hx, hy, hz, hx, hy, hz)));
            }
            VD ndh = v_dot3(nx, ny, nz, hx, hy, hz);
            spec = v_sel(lit, v_pow(v_sel(v_gt(ndh, zero), ndh, zero), f->shininess), zero);
        }

        for (int k = 0; k < 3; k++) {
            VD a = v_add(v_set1(f->ambient[j][k]), v_mul(diff, v_set1(f->diffuse[j][k])));
            VD s = v_mul(spec, v_set1(f->specular[j][k]));
            if (d->separate_specular) {
                VD p = v_add(pri[k], v_mul(scale, a)), q = v_add(sec[k], v_mul(scale, s));
                pri[k] = spot ? v_sel(in_cone, p, pri[k]) : p;
                sec[k] = spot ? v_sel(in_cone, q, sec[k]) : q;
            } else {
                VD p = v_add(pri[k], v_mul(scale, v_add(a, s)));
                pri[k] = spot ? v_sel(in_cone, p, pri[k]) : p;
            }
        }
    }
}

/* il_clamp01: x in (0, 1) stays, 1 and above is 1, the rest (NaN too) 0 */
static inline VD v_clamp01(VD x)
{
    const VD zero = v_set1(0.0), one = v_set1(1.0);
    return v_sel(v_gt(x, zero), v_sel(v_lt(x, one), x, one), zero);
}

/* a[i] and a[i-1] the same bits, as light.c's same() */
static int same(const double *a, size_t i) { return memcmp(&a[i], &a[i - 1], sizeof *a) == 0; }

static inline __attribute__((always_inline)) void
kernel(const struct il_derived *d, size_t n, const double *ex, const double *ey, const double *ez,
       const double *nx, const double *ny, const double *nz, const struct il_lit_out *out, const unsigned known)
{
    const int faces = out->want_back ? 2 : 1;
    int by_normal = !d->local_viewer;
    for (unsigned j = 0; j < d->nlights; j++)
        by_normal &= !d->light[j].positional;
    float alpha[2][2]; /* a face's alpha: the scene's, clamped, and 0 */
    for (int face = 0; face < faces; face++) {
        alpha[face][0] = (float)il_clamp01(d->face[face].scene[3]);
        alpha[face][1] = (float)il_clamp01(0.0);
    }
    for (size_t i = 0; i < n; i += VN) {
        size_t m = n - i < VN ? n - i : VN;
        /* vertices equal to the one before take its colours, as in light.c
         * (which gives the same bits as lighting them again) */
        size_t g = 0;
        while (g < m && i + g > 0 && same(nx, i + g) && same(ny, i + g) && same(nz, i + g) &&
               (by_normal || (same(ex, i + g) && same(ey, i + g) && same(ez, i + g))))
            g++;
        if (g == m) {
            for (size_t l = i; l < i + m; l++)
                for (int face = 0; face < faces; face++)
                    for (int c = 0; c < 2; c++) {
                        for (int k = 0; k < 4; k++)
                            out->color[face][c][k][l] = out->color[face][c][k][l - 1];
                        if (out->sum[face][c][0])
                            for (int k = 0; k < 3; k++)
                                out->sum[face][c][k][l] = out->sum[face][c][k][l - 1];
                    }
            continue;
        }
        VD vx, vy, vz, wx, wy, wz;
        if (m == VN) {
            vx = v_load(ex + i); vy = v_load(ey + i); vz = v_load(ez + i);
            wx = v_load(nx + i); wy = v_load(ny + i); wz = v_load(nz + i);
        } else { /* the last few: the lanes past n repeat the last vertex */
            double t[6][VN];
            for (int l = 0; l < VN; l++) {
                size_t s = i + ((size_t)l < m ? (size_t)l : m - 1);
                t[0][l] = ex[s]; t[1][l] = ey[s]; t[2][l] = ez[s];
                t[3][l] = nx[s]; t[4][l] = ny[s]; t[5][l] = nz[s];
            }
            vx = v_load(t[0]); vy = v_load(t[1]); vz = v_load(t[2]);
            wx = v_load(t[3]); wy = v_load(t[4]); wz = v_load(t[5]);
        }
        for (int face = 0; face < faces; face++) {
            VD sign = v_set1(face == IL_FRONT ? 1.0 : -1.0), pri[3], sec[3];
            kernel_face(d, &d->face[face], known, vx, vy, vz, v_mul(sign, wx), v_mul(sign, wy), v_mul(sign, wz),
                        pri, sec);
            for (int c = 0; c < 2; c++)
                for (int k = 0; k < 4; k++) {
                    float *o = out->color[face][c][k] + i;
                    if (k == 3) {
                        for (size_t l = 0; l < m; l++) o[l] = alpha[face][c];
                        continue;
                    }
                    VD raw = c == 0 ? pri[k] : sec[k], v = v_clamp01(raw);
                    if (out->sum[face][c][0]) {
                        double t[VN];
                        v_store(t, raw);
                        memcpy(out->sum[face][c][k] + i, t, m * sizeof t[0]);
                    }
                    if (m == VN) {
                        v_store_f(o, v);
                    } else {
                        float t[VN];
                        v_store_f(t, v);
                        memcpy(o, t, m * sizeof *o);
                    }
                }
        }
    }
}

/* The instances, and the choice among them. */
#define INSTANCE(name, known)                                                                        \
    static void name(const struct il_derived *d, size_t n, const double *ex, const double *ey,       \
                     const double *ez, const double *nx, const double *ny, const double *nz,         \
                     const struct il_lit_out *out)                                                   \
    { kernel(d, n, ex, ey, ez, nx, ny, nz, out, known); }
INSTANCE(k_general, 0)
INSTANCE(k_infinite, K_INFINITE | K_NO_SPOT | K_NO_ATT)
INSTANCE(k_infinite_one, K_INFINITE | K_NO_SPOT | K_NO_ATT | K_ONE)
INSTANCE(k_plain, K_NO_SPOT | K_NO_ATT)
INSTANCE(k_plain_one, K_NO_SPOT | K_NO_ATT | K_ONE)
#undef INSTANCE

void LIGHT_KERNEL(const struct il_derived *d, size_t n, const double *ex, const double *ey, const double *ez,
                  const double *nx, const double *ny, const double *nz, const struct il_lit_out *out)
{
    int infinite = !d->local_viewer, spot = 0, att = 0;
    for (unsigned j = 0; j < d->nlights; j++) {
        infinite &= !d->light[j].positional;
        spot |= d->light[j].spot;
        att |= d->light[j].positional && d->light[j].attenuated;
    }
    if (spot || att)
        k_general(d, n, ex, ey, ez, nx, ny, nz, out);
    else if (infinite)
        (d->nlights == 1 ? k_infinite_one : k_infinite)(d, n, ex, ey, ez, nx, ny, nz, out);
    else
        (d->nlights == 1 ? k_plain_one : k_plain)(d, n, ex, ey, ez, nx, ny, nz, out);
}
