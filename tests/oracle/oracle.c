/* oracle.c: see oracle.h. Straight from the equations, no precomputation. */
#include "oracle.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#include <math.h>
#include <string.h>

void omat_identity(omat *m)
{
    memset(m, 0, sizeof *m);
    for (int i = 0; i < 4; i++) m->a[i][i] = 1.0;
}

void omat_mul(omat *out, const omat *a, const omat *b)
{
    omat r;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++) s += a->a[i][k] * b->a[k][j];
            r.a[i][j] = s;
        }
    *out = r;
}

void omat_translate(omat *m, double x, double y, double z)
{
    omat t; omat_identity(&t);
    t.a[0][3] = x; t.a[1][3] = y; t.a[2][3] = z;
    omat_mul(m, m, &t);
}

void omat_scale(omat *m, double x, double y, double z)
{
    omat t; omat_identity(&t);
    t.a[0][0] = x; t.a[1][1] = y; t.a[2][2] = z;
    omat_mul(m, m, &t);
}

void omat_rotate(omat *m, double deg, double x, double y, double z)
{
    double len = sqrt(x * x + y * y + z * z);
    x /= len; y /= len; z /= len;
    double r = deg * M_PI / 180.0, c = cos(r), s = sin(r), t = 1.0 - c;
    omat R; omat_identity(&R);
    /* Rodrigues: R = c I + s [u]x + t u u^T */
    double u[3] = { x, y, z };
    double cross[3][3] = { { 0, -z, y }, { z, 0, -x }, { -y, x, 0 } };
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R.a[i][j] = (i == j ? c : 0.0) + s * cross[i][j] + t * u[i] * u[j];
    omat_mul(m, m, &R);
}

void omat_from_gl(omat *m, const float gl[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) m->a[r][c] = gl[c * 4 + r];
}

void omat_apply(const omat *m, const double in[4], double out[4])
{
    double r[4];
    for (int i = 0; i < 4; i++)
        r[i] = m->a[i][0] * in[0] + m->a[i][1] * in[1] + m->a[i][2] * in[2] + m->a[i][3] * in[3];
    memcpy(out, r, sizeof r);
}

/* Gauss-Jordan inverse of a 3x3 with partial pivoting. */
static void inverse3(const double in[3][3], double out[3][3])
{
    double a[3][6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            a[i][j] = in[i][j];
            a[i][j + 3] = i == j ? 1.0 : 0.0;
        }
    for (int col = 0; col < 3; col++) {
        int piv = col;
        for (int r = col + 1; r < 3; r++)
            if (fabs(a[r][col]) > fabs(a[piv][col])) piv = r;
        if (piv != col)
            for (int j = 0; j < 6; j++) { double t = a[col][j]; a[col][j] = a[piv][j]; a[piv][j] = t; }
        double p = a[col][col];
        for (int j = 0; j < 6; j++) a[col][j] /= p;
        for (int r = 0; r < 3; r++) {
            if (r == col) continue;
            double f = a[r][col];
            for (int j = 0; j < 6; j++) a[r][j] -= f * a[col][j];
        }
    }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) out[i][j] = a[i][j + 3];
}

void oracle_light_to_eye(const omat *mv, const double pos_obj[4], const double dir_obj[3],
                         double pos_eye[4], double dir_eye[3])
{
    omat_apply(mv, pos_obj, pos_eye);
    for (int i = 0; i < 3; i++)
        dir_eye[i] = mv->a[i][0] * dir_obj[0] + mv->a[i][1] * dir_obj[1] + mv->a[i][2] * dir_obj[2];
}

void oracle_normal(const omat *mv, const double n[3], int rescale, int normalize, double out[3])
{
    double m3[3][3], inv[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) m3[i][j] = mv->a[i][j];
    inverse3(m3, inv);
    /* n' = (nx ny nz) M^-1: a row vector times the inverse */
    double r[3];
    for (int j = 0; j < 3; j++) r[j] = n[0] * inv[0][j] + n[1] * inv[1][j] + n[2] * inv[2][j];
    if (rescale) {
        double f = 1.0 / sqrt(inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1] + inv[2][2] * inv[2][2]);
        for (int j = 0; j < 3; j++) r[j] *= f;
    }
    if (normalize) {
        double l = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        for (int j = 0; j < 3; j++) r[j] /= l;
    }
    memcpy(out, r, sizeof r);
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static double odot(const double a[3], const double b[3]) { double d = dot(a, b); return d > 0 ? d : 0; }
static void unit(double v[3]) { double l = sqrt(dot(v, v)); if (l > 0) for (int i = 0; i < 3; i++) v[i] /= l; }
static double clamp(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

/* VP (unit vector from the vertex to the light) and the distance. */
static void vp_of(const struct olight *L, const double v[3], double vp[3], double *dist)
{
    if (L->position[3] != 0.0) {
        for (int i = 0; i < 3; i++) vp[i] = L->position[i] / L->position[3] - v[i];
        *dist = sqrt(dot(vp, vp));
    } else {
        for (int i = 0; i < 3; i++) vp[i] = L->position[i];
        *dist = 0.0;
    }
    unit(vp);
}

void oracle_light(const struct oscene *s, const double v[3], const double n_in[3], int face,
                  double pri[4], double sec[4])
{
    const struct omaterial *m = &s->material[face];
    double n[3] = { n_in[0], n_in[1], n_in[2] };
    if (face) for (int i = 0; i < 3; i++) n[i] = -n[i];
    double acc[3], spec[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; k++) acc[k] = m->emission[k] + m->ambient[k] * s->model_ambient[k];
    for (int i = 0; i < 8; i++) {
        const struct olight *L = &s->light[i];
        if (!L->enabled) continue;
        double vp[3], d;
        vp_of(L, v, vp, &d);
        double att = L->position[3] != 0.0 ? 1.0 / (L->k0 + L->k1 * d + L->k2 * d * d) : 1.0;
        double spot = 1.0;
        if (L->spot_cutoff != 180.0) {
            double pv[3] = { -vp[0], -vp[1], -vp[2] }, sd[3];
            memcpy(sd, L->spot_direction, sizeof sd);
            unit(sd);
            double c = odot(pv, sd);
            spot = c >= cos(L->spot_cutoff * M_PI / 180.0) ? pow(c, L->spot_exponent) : 0.0;
        }
        double ndvp = odot(n, vp);
        double f = ndvp != 0.0 ? 1.0 : 0.0;
        double h[3];
        if (s->local_viewer) {
            double e[3] = { -v[0], -v[1], -v[2] };
            unit(e);
            for (int k = 0; k < 3; k++) h[k] = vp[k] + e[k];
        } else {
            h[0] = vp[0]; h[1] = vp[1]; h[2] = vp[2] + 1.0;
        }
        unit(h);
        double sp = f * pow(odot(n, h), m->shininess);
        for (int k = 0; k < 3; k++) {
            acc[k] += att * spot * (m->ambient[k] * L->ambient[k] + ndvp * m->diffuse[k] * L->diffuse[k]);
            spec[k] += att * spot * sp * m->specular[k] * L->specular[k];
        }
    }
    for (int k = 0; k < 3; k++) {
        if (s->separate_specular) {
            pri[k] = clamp(acc[k]);
            sec[k] = clamp(spec[k]);
        } else {
            pri[k] = clamp(acc[k] + spec[k]);
            sec[k] = 0.0;
        }
    }
    pri[3] = clamp(m->diffuse[3]);
    sec[3] = 0.0;
}

double oracle_margin(const struct oscene *s, const double v[3], const double n_in[3], int face)
{
    double n[3] = { n_in[0], n_in[1], n_in[2] };
    if (face) for (int i = 0; i < 3; i++) n[i] = -n[i];
    double nl = sqrt(dot(n, n));
    double margin = 1e300;
    for (int i = 0; i < 8; i++) {
        const struct olight *L = &s->light[i];
        if (!L->enabled) continue;
        double vp[3], d;
        vp_of(L, v, vp, &d);
        if (L->position[3] != 0.0 && d < margin) margin = d;
        double ndl = fabs(dot(n, vp)) / (nl > 0 ? nl : 1);
        if (ndl < margin) margin = ndl;
        if (L->spot_cutoff != 180.0) {
            double sd[3]; memcpy(sd, L->spot_direction, sizeof sd); unit(sd);
            double c = -dot(vp, sd);
            double e = fabs(c - cos(L->spot_cutoff * M_PI / 180.0));
            if (e < margin) margin = e;
        }
    }
    return margin;
}
