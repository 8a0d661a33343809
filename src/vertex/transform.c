/* transform.c: see transform.h. */
#include "vertex/transform.h"

#include "core/math.h"
#include <string.h>

void mat4_identity(il_mat4 *m)
{
    memset(m, 0, sizeof *m);
    m->m[0] = m->m[5] = m->m[10] = m->m[15] = 1.0;
}

void mat4_mul(il_mat4 *out, const il_mat4 *a, const il_mat4 *b)
{
    il_mat4 r;
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = a->m[0 * 4 + row] * b->m[c * 4 + 0];
            s += a->m[1 * 4 + row] * b->m[c * 4 + 1];
            s += a->m[2 * 4 + row] * b->m[c * 4 + 2];
            s += a->m[3 * 4 + row] * b->m[c * 4 + 3];
            r.m[c * 4 + row] = s;
        }
    *out = r;
}

void mat4_transform(const il_mat4 *m, const double in[4], double out[4])
{
    double r[4];
    for (int row = 0; row < 4; row++) {
        double s = m->m[0 * 4 + row] * in[0];
        s += m->m[1 * 4 + row] * in[1];
        s += m->m[2 * 4 + row] * in[2];
        s += m->m[3 * 4 + row] * in[3];
        r[row] = s;
    }
    memcpy(out, r, sizeof r);
}

void transform_points(const il_mat4 *m, size_t n,
                      const float *x, const float *y, const float *z, const float *w,
                      double *ox, double *oy, double *oz, double *ow)
{
    const double *a = m->m;
    for (size_t i = 0; i < n; i++) {
        double px = x[i], py = y[i], pz = z[i], pw = w[i];
        double rx = a[0] * px + a[4] * py + a[8] * pz + a[12] * pw;
        double ry = a[1] * px + a[5] * py + a[9] * pz + a[13] * pw;
        double rz = a[2] * px + a[6] * py + a[10] * pz + a[14] * pw;
        double rw = a[3] * px + a[7] * py + a[11] * pz + a[15] * pw;
        ox[i] = rx; oy[i] = ry; oz[i] = rz; ow[i] = rw;
    }
}

void transform_normals(const struct il_derived *d, int rescale, int normalize, size_t n,
                       const float *nx, const float *ny, const float *nz,
                       double *ox, double *oy, double *oz)
{
    const double *q = d->normal_matrix; /* row-major inverse */
    for (size_t i = 0; i < n; i++) {
        double a = nx[i], b = ny[i], c = nz[i];
        double x = a * q[0] + b * q[3] + c * q[6];
        double y = a * q[1] + b * q[4] + c * q[7];
        double z = a * q[2] + b * q[5] + c * q[8];
        if (rescale) {
            x *= d->rescale; y *= d->rescale; z *= d->rescale;
        }
        if (normalize) {
            double len = il_sqrt(x * x + y * y + z * z);
            if (len > 0.0) { /* one division, as the lighting kernels do it */
                double inv = 1.0 / len;
                x *= inv; y *= inv; z *= inv;
            }
        }
        ox[i] = x; oy[i] = y; oz[i] = z;
    }
}

int mat4_inverse(const il_mat4 *m, il_mat4 *out)
{
    /* Gauss-Jordan with partial pivoting on [M | I], rows r: a[r][c] = m[c*4+r] */
    double a[4][8];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            a[r][c] = m->m[c * 4 + r];
            a[r][c + 4] = r == c ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; c++) {
        int piv = c;
        for (int r = c + 1; r < 4; r++) {
            double x = a[r][c] < 0 ? -a[r][c] : a[r][c], y = a[piv][c] < 0 ? -a[piv][c] : a[piv][c];
            if (x > y) piv = r;
        }
        if (a[piv][c] == 0.0 || a[piv][c] != a[piv][c])
            return 0;
        if (piv != c)
            for (int k = 0; k < 8; k++) { double t = a[c][k]; a[c][k] = a[piv][k]; a[piv][k] = t; }
        double p = a[c][c];
        for (int k = 0; k < 8; k++) a[c][k] /= p;
        for (int r = 0; r < 4; r++) {
            if (r == c) continue;
            double f = a[r][c];
            for (int k = 0; k < 8; k++) a[r][k] -= f * a[c][k];
        }
    }
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) out->m[c * 4 + r] = a[r][c + 4];
    return 1;
}
