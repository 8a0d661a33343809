/* fog_clip.c: linear fog (3.10, FOG_COORD_SRC = FRAGMENT_DEPTH) on a floor
 * that starts behind the eye, so that the near plane clips it (2.12). One
 * program built twice, against ilumina and (FOG_CLIP_MESA) against Mesa's
 * libOSMesa; docs/mesa-differences.md has the row.
 *
 * The expected colour of a pixel is computed here from the geometry alone:
 * the ray through the pixel centre meets the floor plane at eye depth z_e,
 * and c = |z_e| (3.10: the eye distance to the fragment centre, which "may
 * be approximated by |z_e|"; ilumina and Mesa both take |z_e|). Every
 * post-clipping vertex lies in front of the eye, where |z_e| = -z_e is
 * affine, so interpolating it perspective-correctly from the clipped
 * vertices gives each fragment its own |z_e|: ilumina must match within
 * one level.
 *
 * Mesa computes |z_e| at the vertices the program gave, one of them behind
 * the eye, and its clipper interpolates that value to the new vertex on
 * the near plane as if |z_e| were affine along the edge. It is not: it
 * folds at z_e = 0. The new vertex, at eye distance n, gets the value of
 * the fold instead, and every fragment inherits a share of the error.
 * The Mesa build checks its pixels against a model of exactly that
 * (the affine interpolation through the wrongly valued clip vertex), and
 * that near the viewer they differ from the spec by the amount measured,
 * so this test fails if Mesa changes, as well as if ilumina does.
 *
 * 3.10 also lets f "be computed at each vertex and interpolated as other
 * data are"; read with the vertices before clipping, that allowance covers
 * Mesa's result, which is why this is a difference and not a departure.
 *
 * With an argument, writes ARG/fog_clip_{ilumina,mesa}.rgba (160x120 RGBA,
 * bottom row first). */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#ifdef FOG_CLIP_MESA
#define IMPL "mesa"
#else
#define IMPL "ilumina"
#endif

#define W 160
#define H 120

/* The scene: the eye at the origin, 1 above the floor (y = -1), which runs
 * from 1 behind the eye (z = +1) to 90 in front; the frustum's slopes are
 * 0.8 across and 0.6 up, near 0.5, far 100; linear fog from 0 to 25, white,
 * over a black floor, so a pixel's grey level is 255 c / 25. */
static const double NEAR = 0.5, FAR = 100, SX = 0.8, SY = 0.6;
static const double Z_BEHIND = 1, Z_FAR = -90, HALF_WIDTH = 60, FOG_END = 25;

static unsigned char pixels[W * H * 4];

static void draw(void)
{
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-SX * NEAR, SX * NEAR, -SY * NEAR, SY * NEAR, NEAR, FAR);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLfloat white[4] = { 1, 1, 1, 1 };
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, (GLfloat)FOG_END);
    glFogfv(GL_FOG_COLOR, white);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH); /* the default, said */
    glColor3f(0, 0, 0);
    glBegin(GL_QUADS);
    glVertex3d(-HALF_WIDTH, -1, Z_BEHIND);
    glVertex3d(HALF_WIDTH, -1, Z_BEHIND);
    glVertex3d(HALF_WIDTH, -1, Z_FAR);
    glVertex3d(-HALF_WIDTH, -1, Z_FAR);
    glEnd();
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

/* c = |z_e| of the floor point seen through the centre of window row y
 * (0 if that ray does not meet the floor) */
static double floor_distance(int y)
{
    double yn = 2.0 * (y + 0.5) / H - 1.0; /* 2.11.1, the viewport inverted */
    double dy = yn * SY;                   /* the ray (xn SX, yn SY, -1) */
    return dy < 0 ? 1.0 / -dy : 0.0;       /* y_e = -1 at z_e = -1/(-dy) */
}

/* The grey level linear fog gives for fog coordinate c (3.10, f clamped) */
static double fog_level(double c)
{
    double f = (FOG_END - c) / FOG_END;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    return 255.0 * (1.0 - f); /* f black + (1 - f) white */
}

/* Mesa's value of c at eye distance d: the vertex behind the eye carries
 * |z_e| = Z_BEHIND, the far one |Z_FAR|; the clipper gives the near-plane
 * vertex their affine mix at the crossing's t, and fragments interpolate
 * affinely in eye space between that vertex (at distance NEAR) and the far
 * ones. */
static double mesa_model_c(double d)
{
    double t = (Z_BEHIND + NEAR) / (Z_BEHIND - Z_FAR); /* z = -NEAR on the edge */
    double c_clip = Z_BEHIND + t * (-Z_FAR - Z_BEHIND);
    return c_clip + (-Z_FAR - c_clip) * (d - NEAR) / (-Z_FAR - NEAR);
}

int main(int argc, char **argv)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "fog_clip: no OSMesa context\n");
        return 2;
    }
    draw();
    CHECK_ERROR(GL_NO_ERROR);
    if (argc > 1) {
        char path[512];
        snprintf(path, sizeof path, "%s/fog_clip_%s.rgba", argv[1], IMPL);
        FILE *f = fopen(path, "wb");
        CHECK(f && fwrite(pixels, 1, sizeof pixels, f) == sizeof pixels, "writing %s", path);
        if (f)
            fclose(f);
    }

    /* Rows whose floor point lies within 60 of the eye: there the floor
     * spans the whole width (60 > 60 SX), so every pixel of the middle
     * three quarters is floor. */
    double worst_spec = 0, worst_model = 0, near_dev = 0;
    int rows = 0;
    for (int y = 0; y < H; y++) {
        double d = floor_distance(y);
        if (d <= 0 || d > 60)
            continue;
        rows++;
        double spec = fog_level(d), model = fog_level(mesa_model_c(d));
        for (int x = W / 8; x < W - W / 8; x++) {
            const unsigned char *p = pixels + ((size_t)y * W + (size_t)x) * 4;
            double got = p[0];
            CHECK(p[0] == p[1] && p[1] == p[2] && p[3] == 255, "(%d, %d) is no fogged floor: %d %d %d %d", x, y,
                  p[0], p[1], p[2], p[3]);
            if (fabs(got - spec) > fabs(worst_spec)) worst_spec = got - spec;
            if (fabs(got - model) > fabs(worst_model)) worst_model = got - model;
        }
        if (y == 0) /* the floor point nearest the eye that is seen */
            near_dev = pixels[(size_t)(W / 2) * 4] - spec;
    }
    printf("fog_clip (%s): %d rows; the bottom row's floor point at c = %.3f: spec %.2f, Mesa's model %.2f, "
           "got %d; largest difference from the spec %+.2f, from Mesa's model %+.2f levels\n",
           IMPL, rows, floor_distance(0), fog_level(floor_distance(0)), fog_level(mesa_model_c(floor_distance(0))),
           pixels[(size_t)(W / 2) * 4], worst_spec, worst_model);
    CHECK(rows >= 40, "%d floor rows", rows);
#ifdef FOG_CLIP_MESA
    /* measured with Mesa 22.3 (llvmpipe): 20 levels too much fog at the
     * bottom row, shrinking with distance; exactly its model everywhere */
    CHECK(fabs(worst_model) <= 1.0, "Mesa departs from its model by %+.2f levels", worst_model);
    CHECK(near_dev >= 19 && near_dev <= 21, "Mesa's bottom row is %+.2f levels from the spec (measured +20)", near_dev);
#else
    CHECK(fabs(worst_spec) <= 1.0, "ilumina departs from the spec by %+.2f levels", worst_spec);
    CHECK(fabs(near_dev) <= 1.0, "ilumina's bottom row is %+.2f levels from the spec", near_dev);
#endif
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return check_finish("fog_clip (" IMPL ")");
}
