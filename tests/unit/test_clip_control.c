/* test_clip_control.c [mesa]: glClipControl (ARB_clip_control), which
 * MuJoCo uses for its reversed depth when the extension is listed.
 *
 * The expected values are worked out here from the extension's formulas,
 * on a 16 x 16 buffer with identity matrices, so clip = NDC = the vertex:
 *   y_d = f y_c / w_c, f = 1 for LOWER_LEFT and -1 for UPPER_LEFT;
 *   z_w = (f - n)/2 z_d + (n + f)/2 (NEGATIVE_ONE_TO_ONE),
 *   z_w = (f - n) z_d + n (ZERO_TO_ONE), whose clip volume has 0 <= z_c;
 *   the facing's area is negated for UPPER_LEFT, so a polygon's facing is
 *   the same under both origins.
 * Also: the state's defaults, its errors (the state unchanged), the
 * raster position, TRANSFORM_BIT, display lists, and a MuJoCo-style
 * reversed-depth scene. Built twice: against ilumina and against Mesa's
 * libOSMesa ("mesa": the same checks, except that Mesa tests the raster
 * position against the old clip volume, docs/mesa-differences.md). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 16
#define H 16
static unsigned char fb[W * H * 4];
static PFNGLCLIPCONTROLPROC clip_control;
static int mesa;

static void clear_all(void)
{
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* the quad x in [x0, x1], y in [y0, y1] (clip = NDC), z0 at x0 and z1 at x1 */
static void quad(float x0, float x1, float y0, float y1, float z0, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z0);
    glEnd();
}

static int red_at(int x, int y) { return fb[(y * W + x) * 4] == 255; }

static GLint get_int(GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
}

static void check_state(GLenum origin, GLenum depth, const char *when)
{
    CHECK(get_int(GL_CLIP_ORIGIN) == (GLint)origin, "%s: CLIP_ORIGIN 0x%x, expected 0x%x", when,
          (unsigned)get_int(GL_CLIP_ORIGIN), (unsigned)origin);
    CHECK(get_int(GL_CLIP_DEPTH_MODE) == (GLint)depth, "%s: CLIP_DEPTH_MODE 0x%x, expected 0x%x", when,
          (unsigned)get_int(GL_CLIP_DEPTH_MODE), (unsigned)depth);
}

static void test_state(void)
{
    check_state(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE, "default");
    clip_control(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    CHECK_ERROR(GL_NO_ERROR);
    check_state(GL_UPPER_LEFT, GL_ZERO_TO_ONE, "set");
    /* errors change nothing, not even the valid half */
    clip_control(GL_FRONT, GL_NEGATIVE_ONE_TO_ONE);
    CHECK_ERROR(GL_INVALID_ENUM);
    clip_control(GL_LOWER_LEFT, GL_ONE);
    CHECK_ERROR(GL_INVALID_ENUM);
    check_state(GL_UPPER_LEFT, GL_ZERO_TO_ONE, "after errors");
    glBegin(GL_TRIANGLES);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    check_state(GL_UPPER_LEFT, GL_ZERO_TO_ONE, "after glBegin");
    /* TRANSFORM_BIT holds it */
    glPushAttrib(GL_TRANSFORM_BIT);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    check_state(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE, "pushed");
    glPopAttrib();
    check_state(GL_UPPER_LEFT, GL_ZERO_TO_ONE, "popped");
    glPushAttrib(GL_VIEWPORT_BIT); /* not this one */
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glPopAttrib();
    check_state(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE, "VIEWPORT_BIT popped");
    /* display lists: compiled (the spec does not list it among the
     * commands executed at once) */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    clip_control(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    glEndList();
    check_state(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE, "compiled");
    glCallList(list);
    check_state(GL_UPPER_LEFT, GL_ZERO_TO_ONE, "list called");
    glDeleteLists(list, 1);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    CHECK_ERROR(GL_NO_ERROR);
}

/* The upper half of NDC, y_c in [0, 1]: window rows 8..15, or 0..7 when
 * y_d is negated; a facing that culling sees the same under both. */
static void test_origin(void)
{
    static const GLenum origins[2] = { GL_LOWER_LEFT, GL_UPPER_LEFT };
    glColor3f(1, 0, 0);
    for (int o = 0; o < 2; o++) {
        for (int cull = 0; cull < 2; cull++) {
            clip_control(origins[o], GL_NEGATIVE_ONE_TO_ONE);
            clear_all();
            if (cull) {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            }
            quad(-1, 1, 0, 1, 0, 0); /* counter-clockwise in clip space: front */
            glDisable(GL_CULL_FACE);
            glFinish();
            int bad = 0;
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++) {
                    int want = o == 0 ? y >= 8 : y < 8;
                    bad += red_at(x, y) != want;
                }
            CHECK(bad == 0, "origin %s, cull %d: %d pixels wrong", o ? "UPPER_LEFT" : "LOWER_LEFT", cull, bad);
            /* the same quad wound clockwise is a back face under both */
            clear_all();
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
            glBegin(GL_QUADS);
            glVertex2f(-1, 0); glVertex2f(-1, 1); glVertex2f(1, 1); glVertex2f(1, 0);
            glEnd();
            glDisable(GL_CULL_FACE);
            glFinish();
            int drawn = 0;
            for (int i = 0; i < W * H; i++) drawn += fb[i * 4] == 255;
            CHECK(drawn == 0, "origin %s: a clockwise quad drew %d pixels with back faces culled",
                  o ? "UPPER_LEFT" : "LOWER_LEFT", drawn);
        }
    }
    /* two-sided lighting picks the back colour by the same facing */
    clip_control(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    clear_all();
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    float black[4] = { 0, 0, 0, 1 }, front[4] = { 1, 0, 0, 1 }, back[4] = { 0, 1, 0, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glMaterialfv(GL_FRONT, GL_EMISSION, front);
    glMaterialfv(GL_BACK, GL_EMISSION, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    quad(-1, 1, 0, 1, 0, 0);
    glFinish();
    CHECK(fb[(2 * W + 3) * 4] == 255 && fb[(2 * W + 3) * 4 + 1] == 0, "UPPER_LEFT two-sided: front colour expected, got %d %d",
          fb[(2 * W + 3) * 4], fb[(2 * W + 3) * 4 + 1]);
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

static double depth_at(int x, int y)
{
    GLuint z = 0;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    return z / 4294967295.0;
}

/* z_w for each mode, at the depth range [0.25, 0.75]; and the volume's
 * near plane: z_c < 0 clipped away with ZERO_TO_ONE */
static void test_depth(void)
{
    const double n = 0.25, f = 0.75, tol = 1.0 / (1 << 20);
    glDepthRange(n, f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (int m = 0; m < 2; m++) {
        clip_control(GL_LOWER_LEFT, m ? GL_ZERO_TO_ONE : GL_NEGATIVE_ONE_TO_ONE);
        for (int k = 0; k < 3; k++) {
            float z = k == 0 ? 0.5f : k == 1 ? 0.0f : 0.875f;
            clear_all();
            quad(-1, 1, -1, 1, z, z);
            glFinish();
            double want = m ? (f - n) * z + n : 0.5 * (f - n) * z + 0.5 * (n + f);
            CHECK_NEAR(depth_at(5, 9), want, tol);
        }
        /* a quad at z_c = -0.5: inside one volume only */
        clear_all();
        quad(-1, 1, -1, 1, -0.5f, -0.5f);
        glFinish();
        CHECK(red_at(5, 5) == !m, "z_c = -0.5 with %s: %s", m ? "ZERO_TO_ONE" : "NEGATIVE_ONE_TO_ONE",
              red_at(5, 5) ? "drawn" : "clipped");
        if (!m)
            CHECK_NEAR(depth_at(5, 5), 0.5 * (f - n) * -0.5 + 0.5 * (n + f), tol);
        /* z from -1 at x = -1 to 1 at x = 1: ZERO_TO_ONE clips the left half
         * (pixel centres x_d = (i + 0.5)/8 - 1: column 7 has z = -1/16) */
        clear_all();
        quad(-1, 1, -1, 1, -1, 1);
        glFinish();
        int bad = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                bad += red_at(x, y) != (m ? x >= 8 : 1);
        CHECK(bad == 0, "sloped quad, %s: %d pixels wrong", m ? "ZERO_TO_ONE" : "NEGATIVE_ONE_TO_ONE", bad);
        if (m) /* the clipped polygon keeps its interpolated depth */
            CHECK_NEAR(depth_at(12, 3), (f - n) * (12.5 / 8 - 1) + n, tol);
    }
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDepthRange(0, 1);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

/* 2.13: the raster position goes through the same transform and volume */
static void test_raster_pos(void)
{
    GLfloat p[4];
    GLint valid;
    clip_control(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    glRasterPos3f(0.25f, 0.5f, 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "raster position invalid");
    CHECK_NEAR(p[0], 10.0, 1e-6);         /* (0.25 + 1) 8 */
    CHECK_NEAR(p[1], 4.0, 1e-6);          /* (-0.5 + 1) 8 */
    CHECK_NEAR(p[2], 0.5, 1e-6);          /* z_d itself */
    glRasterPos3f(0.25f, 0.5f, -0.5f);    /* z_c < 0: outside */
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    /* 2.13 clips the raster position against the clip volume, the one
     * ARB_clip_control defines; Mesa tests it against -w_c <= z_c still
     * (docs/mesa-differences.md) */
    if (mesa)
        CHECK(valid, "Mesa's raster position at z_c = -0.5 with ZERO_TO_ONE: invalid (it clipped by -w_c before)");
    else
        CHECK(!valid, "raster position at z_c = -0.5 valid with ZERO_TO_ONE");
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glRasterPos3f(0.25f, 0.5f, -0.5f);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "raster position at z_c = -0.5 invalid with NEGATIVE_ONE_TO_ONE");
    CHECK_NEAR(p[1], 12.0, 1e-6);
    CHECK_NEAR(p[2], 0.25, 1e-6);
}

/* MuJoCo's reversed depth: ZERO_TO_ONE, a projection that sends the near
 * plane to 1 and the far plane to 0, glClearDepth(0), GEQUAL. Of two
 * overlapping quads the nearer wins whichever is drawn first. */
static void test_reversed(void)
{
    const double zn = 1.0, zf = 100.0;
    /* z_c = zn/(zf - zn) z_e + zf zn/(zf - zn), w_c = -z_e: z_d = 1 at -zn, 0 at -zf */
    GLdouble proj[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, zn / (zf - zn), -1, 0, 0, zf * zn / (zf - zn), 0 };
    clip_control(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(proj);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    for (int order = 0; order < 2; order++) {
        glClearColor(0, 0, 0, 0);
        glClearDepth(0.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (int i = 0; i < 2; i++) {
            int nearer = (i == 0) == (order == 0);
            float ze = nearer ? -2.0f : -50.0f, s = -ze;
            glColor3f(nearer ? 1.0f : 0.0f, nearer ? 0.0f : 1.0f, 0.0f);
            glBegin(GL_QUADS);
            glVertex3f(-s, -s, ze); glVertex3f(s, -s, ze); glVertex3f(s, s, ze); glVertex3f(-s, s, ze);
            glEnd();
        }
        glFinish();
        CHECK(fb[(8 * W + 8) * 4] == 255 && fb[(8 * W + 8) * 4 + 1] == 0, "reversed depth, order %d: %d %d", order,
              fb[(8 * W + 8) * 4], fb[(8 * W + 8) * 4 + 1]);
        /* z_d at z_e = -2: (zn z_e / (zf - zn) + zf zn / (zf - zn)) / -z_e */
        double want = (zn * -2.0 / (zf - zn) + zf * zn / (zf - zn)) / 2.0;
        CHECK_NEAR(depth_at(8, 8), want, 1.0 / (1 << 20));
    }
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    clip_control(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
}

int main(int argc, char **argv)
{
    mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_ARB_clip_control"), "GL_ARB_clip_control not listed");
    clip_control = (PFNGLCLIPCONTROLPROC)OSMesaGetProcAddress("glClipControl");
    CHECK(clip_control != NULL, "no glClipControl");
    if (!clip_control)
        return check_finish("clip_control");
    test_state();
    test_origin();
    test_depth();
    test_raster_pos();
    test_reversed();
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "clip_control_mesa" : "clip_control");
}
