/* test_oracle.c: ilumina's lighting against the independent oracle.
 *
 * Thousands of seeded random scenes: 1-8 lights of every kind (directional,
 * positional, spot, attenuated), local and infinite viewer, NORMALIZE and
 * RESCALE_NORMAL, two-sided lighting, colour material, separate specular,
 * random modelviews both when the lights are specified and when the vertex
 * is drawn. Each scene is set up through the public GL API.
 *
 *  - The front colour is read back through glRasterPos and
 *    GL_CURRENT_RASTER_COLOR / GL_CURRENT_RASTER_SECONDARY_COLOR.
 *  - Both faces are also lit by the library's batch kernel (white box: the
 *    same code that lights primitives) and compared, front and back.
 *  - A small triangle at the vertex is drawn in GL_FEEDBACK mode
 *    (GL_3D_COLOR): its first vertex's colour is the front or, for a back
 *    face under two-sided lighting, the back primary colour.
 *
 * Required: max error <= 1e-5, which is also below half a colour step.
 * Usage: test_oracle [cases] [seed] */
#include "oracle.h"
#include "../common/check.h"

#include "state/context.h"
#include "vertex/light.h"
#include "vertex/transform.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>

static uint64_t rng_state;
static uint64_t next_u64(void)
{ /* splitmix64 */
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}
static double uni(double lo, double hi) { return lo + (hi - lo) * (double)(next_u64() >> 11) * 0x1.0p-53; }
static int chance(double p) { return uni(0, 1) < p; }
static float fl(double lo, double hi) { return (float)uni(lo, hi); }

static void random_color(float c[4], int wide)
{
    for (int k = 0; k < 4; k++)
        c[k] = wide && chance(0.15) ? fl(-0.3, 1.6) : fl(0, 1);
}

/* A random modelview, applied with the GL calls and mirrored in the oracle. */
static void random_modelview(omat *m, int uniform_scale)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    omat_identity(m);
    int steps = 1 + (int)(next_u64() % 4);
    for (int i = 0; i < steps; i++) {
        switch (next_u64() % 4) {
        case 0: {
            double x = uni(-4, 4), y = uni(-4, 4), z = uni(-4, 4);
            glTranslated(x, y, z); omat_translate(m, x, y, z);
            break;
        }
        case 1: case 2: {
            double a = uni(-360, 360), x = uni(-1, 1), y = uni(-1, 1), z = uni(-1, 1);
            if (x * x + y * y + z * z < 0.01) x = 1;
            glRotated(a, x, y, z); omat_rotate(m, a, x, y, z);
            break;
        }
        default: {
            double s = uni(0.4, 2.5);
            double x = s, y = s, z = s;
            if (!uniform_scale) { y = uni(0.4, 2.5); z = uni(0.4, 2.5); }
            glScaled(x, y, z); omat_scale(m, x, y, z);
            break;
        }
        }
    }
}

static const GLenum cm_modes[5] = { GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE };
static const GLenum faces[3] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };

static void copy4(double d[4], const float s[4]) { for (int k = 0; k < 4; k++) d[k] = s[k]; }

/* One random scene; returns 0 if it was too close to a discontinuity. */
static int run_case(struct oscene *os, double front[2][4], double back[2][4],
                    float got_raster[2][4], float got_kernel[2][2][4], int *two_side_out,
                    float got_feedback[4], int *feedback_back)
{
    memset(os, 0, sizeof *os);
    glDisable(GL_COLOR_MATERIAL);

    /* lights, each under its own modelview */
    int nl = 1 + (int)(next_u64() % 8);
    int enabled[8] = { 0 };
    for (int i = 0; i < nl; ) { int k = (int)(next_u64() % 8); if (!enabled[k]) { enabled[k] = 1; i++; } }
    for (int i = 0; i < 8; i++) {
        struct olight *L = &os->light[i];
        GLenum li = GL_LIGHT0 + i;
        omat mv;
        random_modelview(&mv, 0);
        float a[4], d[4], s[4], p[4], sd[3];
        random_color(a, 1); random_color(d, 1); random_color(s, 1);
        if (chance(0.3)) { /* directional */
            p[0] = fl(-1, 1); p[1] = fl(-1, 1); p[2] = fl(-1, 1); p[3] = 0;
        } else {
            p[0] = fl(-8, 8); p[1] = fl(-8, 8); p[2] = fl(-8, 8);
            p[3] = chance(0.7) ? 1.0f : fl(0.5, 2.0);
        }
        sd[0] = fl(-1, 1); sd[1] = fl(-1, 1); sd[2] = fl(-1, 1);
        float cutoff = 180, expo = 0;
        if (chance(0.5)) {
            cutoff = chance(0.1) ? 90.0f : fl(5, 90);
            expo = chance(0.2) ? 0.0f : chance(0.1) ? 128.0f : fl(0, 128);
        }
        float k0 = 1, k1 = 0, k2 = 0;
        if (chance(0.5)) { k0 = fl(0.2, 2); k1 = fl(0, 0.5); k2 = fl(0, 0.2); }
        glLightfv(li, GL_AMBIENT, a);
        glLightfv(li, GL_DIFFUSE, d);
        glLightfv(li, GL_SPECULAR, s);
        glLightfv(li, GL_POSITION, p);
        glLightfv(li, GL_SPOT_DIRECTION, sd);
        glLightf(li, GL_SPOT_CUTOFF, cutoff);
        glLightf(li, GL_SPOT_EXPONENT, expo);
        glLightf(li, GL_CONSTANT_ATTENUATION, k0);
        glLightf(li, GL_LINEAR_ATTENUATION, k1);
        glLightf(li, GL_QUADRATIC_ATTENUATION, k2);
        if (enabled[i]) glEnable(li); else glDisable(li);
        L->enabled = enabled[i];
        copy4(L->ambient, a); copy4(L->diffuse, d); copy4(L->specular, s);
        double po[4] = { p[0], p[1], p[2], p[3] }, dobj[3] = { sd[0], sd[1], sd[2] };
        oracle_light_to_eye(&mv, po, dobj, L->position, L->spot_direction);
        L->spot_cutoff = cutoff; L->spot_exponent = expo;
        L->k0 = k0; L->k1 = k1; L->k2 = k2;
    }

    /* materials and light model */
    for (int f = 0; f < 2; f++) {
        GLenum face = f ? GL_BACK : GL_FRONT;
        float a[4], d[4], s[4], e[4];
        random_color(a, 1); random_color(d, 1); random_color(s, 1); random_color(e, 0);
        for (int k = 0; k < 3; k++) e[k] *= 0.3f;
        float sh = chance(0.1) ? 0.0f : chance(0.1) ? 128.0f : fl(0, 128);
        glMaterialfv(face, GL_AMBIENT, a);
        glMaterialfv(face, GL_DIFFUSE, d);
        glMaterialfv(face, GL_SPECULAR, s);
        glMaterialfv(face, GL_EMISSION, e);
        glMaterialf(face, GL_SHININESS, sh);
        struct omaterial *m = &os->material[f];
        copy4(m->ambient, a); copy4(m->diffuse, d); copy4(m->specular, s); copy4(m->emission, e);
        m->shininess = sh;
    }
    float ga[4];
    random_color(ga, 0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ga);
    copy4(os->model_ambient, ga);
    os->local_viewer = chance(0.5);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, os->local_viewer);
    int two_side = chance(0.5);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    *two_side_out = two_side;
    os->separate_specular = chance(0.5);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  os->separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);

    /* colour material: the tracked parameters take the current colour, and
     * a glMaterial on them afterwards has no effect */
    if (chance(0.3)) {
        GLenum cf = faces[next_u64() % 3], cmode = cm_modes[next_u64() % 5];
        float col[4], other[4];
        random_color(col, 0); random_color(other, 0);
        glColorMaterial(cf, cmode);
        glColor4fv(col);
        glEnable(GL_COLOR_MATERIAL);
        glMaterialfv(cf, cmode, other); /* ignored while tracking */
        for (int f = 0; f < 2; f++) {
            if (cf != GL_FRONT_AND_BACK && (cf == GL_BACK) != f) continue;
            struct omaterial *m = &os->material[f];
            if (cmode == GL_EMISSION) copy4(m->emission, col);
            if (cmode == GL_AMBIENT || cmode == GL_AMBIENT_AND_DIFFUSE) copy4(m->ambient, col);
            if (cmode == GL_DIFFUSE || cmode == GL_AMBIENT_AND_DIFFUSE) copy4(m->diffuse, col);
            if (cmode == GL_SPECULAR) copy4(m->specular, col);
        }
    }

    /* normal processing and the draw-time modelview */
    int normalize = chance(0.5), rescale = chance(0.5);
    if (normalize) glEnable(GL_NORMALIZE); else glDisable(GL_NORMALIZE);
    if (rescale) glEnable(GL_RESCALE_NORMAL); else glDisable(GL_RESCALE_NORMAL);
    omat mv;
    random_modelview(&mv, rescale && !normalize && chance(0.8));
    float n[3] = { fl(-1, 1), fl(-1, 1), fl(-1, 1) };
    if (!normalize && !rescale && chance(0.5)) { /* a unit normal, as most programs give */
        double l = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
        for (int k = 0; k < 3; k++) n[k] = (float)(n[k] / l);
    }
    glNormal3fv(n);
    float v[4] = { fl(-3, 3), fl(-3, 3), fl(-3, 3), chance(0.8) ? 1.0f : fl(0.5, 2) };

    double veye4[4], vobj[4] = { v[0], v[1], v[2], v[3] }, veye[3], neye[3];
    omat_apply(&mv, vobj, veye4);
    for (int k = 0; k < 3; k++) veye[k] = veye4[k] / veye4[3];
    double nd[3] = { n[0], n[1], n[2] };
    oracle_normal(&mv, nd, rescale, normalize, neye);
    double nlen = sqrt(neye[0] * neye[0] + neye[1] * neye[1] + neye[2] * neye[2]);
    if (nlen < 0.05 || nlen > 20)
        return 0;
    if (oracle_margin(os, veye, neye, 0) < 1e-3 || oracle_margin(os, veye, neye, 1) < 1e-3)
        return 0;

    oracle_light(os, veye, neye, 0, front[0], front[1]);
    oracle_light(os, veye, neye, 1, back[0], back[1]);

    /* black box: glRasterPos */
    glRasterPos4fv(v);
    GLboolean valid = GL_FALSE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "raster position unexpectedly invalid");
    glGetFloatv(GL_CURRENT_RASTER_COLOR, got_raster[0]);
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, got_raster[1]);

    /* white box: the batch kernel, both faces, from the library's transform */
    struct il_context *ctx = il_current();
    derive_update(ctx);
    double ex, ey, ez, ew, nx, ny, nz;
    transform_points(il_top_modelview(ctx), 1, &v[0], &v[1], &v[2], &v[3], &ex, &ey, &ez, &ew);
    ex /= ew; ey /= ew; ez /= ew;
    transform_normals(&ctx->derived, rescale, normalize, 1, &n[0], &n[1], &n[2], &nx, &ny, &nz);
    struct il_lit_out out = { .want_back = 1 };
    for (int f = 0; f < 2; f++)
        for (int c = 0; c < 2; c++)
            for (int k = 0; k < 4; k++) out.color[f][c][k] = &got_kernel[f][c][k];
    light_eval_batch(&ctx->derived, 1, &ex, &ey, &ez, &nx, &ny, &nz, &out);

    /* feedback: a small triangle whose first vertex is v */
    static GLfloat fb[64];
    glFeedbackBuffer(64, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex4fv(v);
    glVertex4f(v[0] + 0.05f * v[3], v[1], v[2], v[3]);
    glVertex4f(v[0], v[1] + 0.05f * v[3], v[2], v[3]);
    glEnd();
    int nfb = glRenderMode(GL_RENDER);
    /* POLYGON_TOKEN 3, then x y z r g b a per vertex */
    CHECK(nfb == 23 && fb[0] == GL_POLYGON_TOKEN && fb[1] == 3, "feedback polygon: %d values", nfb);
    if (nfb != 23)
        return 0;
    /* relative to vertex 0: the triangle is a thousandth of a pixel */
    double area = ((double)fb[9] - fb[2]) * ((double)fb[17] - fb[3]) - ((double)fb[16] - fb[2]) * ((double)fb[10] - fb[3]);
    *feedback_back = two_side && area < 0;
    memcpy(got_feedback, &fb[5], 4 * sizeof(float));
    return 1;
}

int main(int argc, char **argv)
{
    int cases = argc > 1 ? atoi(argv[1]) : 20000;
    rng_state = argc > 2 ? strtoull(argv[2], NULL, 0) : 20261212;

    static unsigned char buf[4 * 4 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4), "context");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-100, 100, -100, 100, -100, 100);
    glEnable(GL_LIGHTING);

    double max_err = 0, max_err_back = 0, max_err_feedback = 0;
    int feedback_backs = 0;
    int done = 0, skipped = 0, over_half_step = 0;
    while (done < cases) {
        struct oscene os;
        double front[2][4], back[2][4];
        float raster[2][4], kernel[2][2][4], feedback[4];
        int two_side, feedback_back;
        if (!run_case(&os, front, back, raster, kernel, &two_side, feedback, &feedback_back)) {
            skipped++;
            continue;
        }
        done++;
        double case_err = 0;
        for (int cidx = 0; cidx < 2; cidx++)
            for (int k = 0; k < 4; k++) {
                double e1 = fabs(raster[cidx][k] - front[cidx][k]);
                double e2 = fabs(kernel[0][cidx][k] - front[cidx][k]);
                double e3 = fabs(kernel[1][cidx][k] - back[cidx][k]);
                if (e1 > case_err) case_err = e1;
                if (e2 > case_err) case_err = e2;
                if (e1 > max_err) max_err = e1;
                if (e2 > max_err) max_err = e2;
                if (e3 > max_err_back) max_err_back = e3;
                if (e1 > 0.5 / 255 || e2 > 0.5 / 255 || e3 > 0.5 / 255) over_half_step++;
            }
        const double *want = feedback_back ? back[0] : front[0];
        for (int k = 0; k < 4; k++) {
            double e = fabs(feedback[k] - want[k]);
            if (e > max_err_feedback) max_err_feedback = e;
            if (e > 0.5 / 255) over_half_step++;
        }
        feedback_backs += feedback_back;
        CHECK(case_err <= 1e-5, "case %d: front error %g (raster %g %g %g %g, oracle %g %g %g %g)",
              done, case_err, raster[0][0], raster[0][1], raster[0][2], raster[0][3],
              front[0][0], front[0][1], front[0][2], front[0][3]);
        (void)two_side;
    }
    CHECK(max_err_back <= 1e-5, "back-face max error %g", max_err_back);
    CHECK(max_err_feedback <= 1e-5, "feedback max error %g", max_err_feedback);
    CHECK(feedback_backs > cases / 10, "only %d back faces through feedback", feedback_backs);
    CHECK_EQ_INT(over_half_step, 0);
    CHECK_EQ_INT(glGetError(), GL_NO_ERROR);
    printf("oracle: %d cases (%d near-discontinuity draws redrawn), max error: raster position and "
           "kernel front %.3g, kernel back %.3g, feedback %.3g (%d back faces)\n",
           done, skipped, max_err, max_err_back, max_err_feedback, feedback_backs);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_oracle");
}
