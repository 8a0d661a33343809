/* test_lighting.c: the lesson's concepts, one by one, with expected colours
 * worked out by hand from OpenGL 2.1 section 2.14.1 (the arithmetic is
 * written next to each case). Colours are read back through glRasterPos,
 * which is lit like any vertex, with the front colour. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <GL/glext.h>
#include <math.h>
#include <string.h>

#define TOL 1e-6

static void reset(void)
{
    /* a known baseline: lighting on, LIGHT0 only, black global ambient */
    static const float zero[4] = { 0, 0, 0, 1 };
    glPopAttrib();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
}

static void lit(float x, float y, float z, float out[4])
{
    glRasterPos3f(x, y, z);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, out);
}

static void expect_rgba(const float got[4], double r, double g, double b, double a, const char *what)
{
    CHECK(fabs(got[0] - r) <= TOL && fabs(got[1] - g) <= TOL && fabs(got[2] - b) <= TOL &&
          fabs(got[3] - a) <= TOL,
          "%s: got (%.7f %.7f %.7f %.7f), expected (%.7f %.7f %.7f %.7f)", what,
          got[0], got[1], got[2], got[3], r, g, b, a);
}

static void lightv(GLenum l, GLenum p, float a, float b, float c, float d)
{
    float v[4] = { a, b, c, d };
    glLightfv(l, p, v);
}

static void materialv(GLenum p, float a, float b, float c, float d)
{
    float v[4] = { a, b, c, d };
    glMaterialfv(GL_FRONT_AND_BACK, p, v);
}

int main(void)
{
    OSMesaContext ctx = fixture_begin(16, 0);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-10, 10, -10, 10, -10, 10);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    float c[4];

    /* 1. emission alone: no light enabled, no global ambient */
    reset();
    materialv(GL_EMISSION, 0.3f, 0.2f, 0.1f, 1);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.3, 0.2, 0.1, 1.0, "emission; alpha is the material diffuse alpha");

    /* 2. global ambient x material ambient: 0.5 * 0.2 */
    reset();
    lightv(GL_LIGHT0, GL_AMBIENT, 0, 0, 0, 1);
    float ga[4] = { 0.5f, 0.25f, 1.0f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ga);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.1, 0.05, 0.2, 1.0, "scene ambient");

    /* 3. a light's ambient term: a_cl * a_cm = 0.5 * 0.2, with the light enabled
     *    and facing away (n.L < 0), so diffuse and specular are zero */
    reset();
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1);
    glNormal3f(0, 0, -1);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.1, 0.1, 0.1, 1.0, "light ambient");

    /* 4. diffuse: n at 60 degrees from the directional light (0,0,1):
     *    n.L = cos 60 = 0.5, times d_cm 0.8 times d_cl 1 = 0.4 */
    reset();
    glEnable(GL_LIGHT0);
    glNormal3f((float)sin(M_PI / 3), 0, (float)cos(M_PI / 3));
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.8 * cos(M_PI / 3), 0.8 * cos(M_PI / 3), 0.8 * cos(M_PI / 3), 1.0, "diffuse");

    /* 5. specular uses the half vector h = VP + (0,0,1) (infinite viewer):
     *    light at 45 degrees in x-z, n = (0,0,1): n.h = cos 22.5 deg.
     *    d_cm 0.2, s_cm 0.5, shininess 10:
     *    0.2 cos 45 + 0.5 cos(22.5)^10 */
    reset();
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 1, 0, 1, 0);
    materialv(GL_DIFFUSE, 0.2f, 0.2f, 0.2f, 1);
    materialv(GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    glNormal3f(0, 0, 1);
    lit(0, 0, 0, c);
    double want = 0.2 * cos(M_PI / 4) + 0.5 * pow(cos(M_PI / 8), 10);
    expect_rgba(c, want, want, want, 1.0, "specular, half vector");
    /*    the lesson's simplification (reflection vector, R.E = cos 45) would
     *    give 0.2 cos 45 + 0.5 cos(45)^10 instead: not what GL computes */
    CHECK(fabs(c[0] - (0.2 * cos(M_PI / 4) + 0.5 * pow(cos(M_PI / 4), 10))) > 0.1, "not Phong");

    /* 6. shininess 0: (n.h)^0 = 1 wherever n.L > 0, even with n.h small */
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    lit(0, 0, 0, c);
    want = 0.2 * cos(M_PI / 4) + 0.5;
    expect_rgba(c, want, want, want, 1.0, "shininess 0");

    /* 7. local viewer: h = VP + unit(-V). Vertex at (0,0,-5) and a directional
     *    light along +x: VP = (1,0,0), unit(-V) = (0,0,1), h = unit(1,0,1).
     *    With n = unit(1,0,1) (diffuse off): n.VP = cos 45 > 0 and n.h = 1 */
    reset();
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    lightv(GL_LIGHT0, GL_POSITION, 1, 0, 0, 0);
    materialv(GL_DIFFUSE, 0, 0, 0, 1);
    materialv(GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 50);
    glNormal3f(1, 0, 1);
    glEnable(GL_NORMALIZE);
    lit(0, 0, -5, c);
    expect_rgba(c, 0.5, 0.5, 0.5, 1.0, "local viewer, n on the half vector");
    /*    an infinite viewer would give the same h there, so move the vertex
     *    sideways: V = (3,0,-4), unit(-V) = (-0.6, 0, 0.8) */
    lit(3, 0, -4, c);
    {
        double h[3] = { 1 - 0.6, 0, 0.8 }, l = sqrt(h[0] * h[0] + h[2] * h[2]);
        double ndh = (h[0] + h[2]) / l / sqrt(2.0);
        want = 0.5 * pow(ndh, 50);
    }
    expect_rgba(c, want, want, want, 1.0, "local viewer, off-axis vertex");

    /* 8. attenuation scales the whole contribution, ambient included:
     *    light at (0,0,5), vertex at 0: d = 5, att = 1/(1 + 0.5*5 + 0.1*25) = 1/6 */
    reset();
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 5, 1);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.6f, 0.6f, 0.6f, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    glNormal3f(0, 0, 1);
    lit(0, 0, 0, c);
    want = (0.6 * 0.2 + 1.0 * 0.8) / 6.0;
    expect_rgba(c, want, want, want, 1.0, "attenuation");
    /*    a directional light is never attenuated */
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 5, 0);
    lit(0, 0, 0, c);
    want = 0.6 * 0.2 + 0.8;
    expect_rgba(c, want, want, want, 1.0, "no attenuation for w = 0");

    /* 9. spot: light at (0,0,5) pointing down -z, cutoff 30, exponent 10 */
    reset();
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 5, 1);
    lightv(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    glNormal3f(0, 0, 1);
    lit(0, 0, 0, c);                          /* on the axis: spot = 1 */
    want = 0.5 * 0.2 + 0.8;
    expect_rgba(c, want, want, want, 1.0, "spot, on axis");
    lit(1, 0, 0, c);                          /* cos = 5/sqrt 26, inside the cone */
    {
        double cs = 5 / sqrt(26.0), spot = pow(cs, 10);
        want = spot * (0.5 * 0.2 + cs * 0.8);
    }
    expect_rgba(c, want, want, want, 1.0, "spot, inside the cone");
    lit(4, 0, 0, c);                          /* atan(4/5) = 38.7 deg: outside */
    expect_rgba(c, 0, 0, 0, 1.0, "spot, outside the cone: no ambient either");

    /* 10. the spot factor applies to a directional light too */
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lit(4, 0, 0, c);                          /* PV = (0,0,-1) = spot direction */
    want = 0.5 * 0.2 + 0.8;
    expect_rgba(c, want, want, want, 1.0, "directional spot, inside");
    lightv(GL_LIGHT0, GL_SPOT_DIRECTION, 1, 0, 0, 0);
    lit(0, 0, 0, c);
    expect_rgba(c, 0, 0, 0, 1.0, "directional spot, outside");

    /* 11. directional vs positional at the same place, vertex at (3,0,0) */
    reset();
    glEnable(GL_LIGHT0);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    glNormal3f(0, 0, 1);
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lit(3, 0, 0, c);
    expect_rgba(c, 0.8, 0.8, 0.8, 1.0, "directional: n.L = 1 everywhere");
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 1, 1);
    lit(3, 0, 0, c);
    want = 0.8 / sqrt(10.0);
    expect_rgba(c, want, want, want, 1.0, "positional: L = unit(-3,0,1)");
    /*    w other than 1: the light is at (x/w, y/w, z/w) = (0, 0, 1) again */
    lightv(GL_LIGHT0, GL_POSITION, 0, 0, 2, 2);
    lit(3, 0, 0, c);
    expect_rgba(c, want, want, want, 1.0, "positional, w = 2");

    /* 12. GL_NORMALIZE: a normal of length 2 doubles the diffuse term
     *     unless normalized (d_cm 0.3 keeps it below the clamp) */
    reset();
    glEnable(GL_LIGHT0);
    materialv(GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    glNormal3f(0, 0, 2);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.6, 0.6, 0.6, 1.0, "unnormalized normal");
    glEnable(GL_NORMALIZE);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.3, 0.3, 0.3, 1.0, "GL_NORMALIZE");
    /*     a uniformly scaled modelview shrinks normals by the inverse transpose:
     *     glScalef(2) makes the unit normal 0.5 long; RESCALE_NORMAL undoes it */
    glDisable(GL_NORMALIZE);
    glNormal3f(0, 0, 1);
    glScalef(2, 2, 2);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.15, 0.15, 0.15, 1.0, "scaled modelview");
    glEnable(GL_RESCALE_NORMAL);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.3, 0.3, 0.3, 1.0, "GL_RESCALE_NORMAL");

    /* 13. light positions are fixed in eye space when specified: a light put
     *     at (0,0,5) under glTranslatef(0,0,-5) sits at the eye, and a vertex
     *     at the object origin, drawn under the same modelview, is 5 below it.
     *     (Mesa 22.3's raster position gets this wrong; see
     *     docs/mesa-differences.md.) */
    reset();
    glEnable(GL_LIGHT0);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    glTranslatef(0, 0, -5);
    lightv(GL_LIGHT0, GL_POSITION, 3, 0, 5, 1); /* eye (3, 0, 0) */
    GLfloat eye[4];
    glGetLightfv(GL_LIGHT0, GL_POSITION, eye);
    CHECK(eye[0] == 3 && eye[1] == 0 && eye[2] == 0 && eye[3] == 1, "eye position %g %g %g %g", eye[0], eye[1], eye[2], eye[3]);
    glNormal3f(0, 0, 1);
    lit(0, 0, 0, c);                      /* eye V = (0,0,-5): L = unit(3,0,5) */
    want = 0.8 * 5 / sqrt(34.0);
    expect_rgba(c, want, want, want, 1.0, "positional light under a modelview");
    /*     changing the modelview later does not move the light */
    glLoadIdentity();
    lit(0, 0, -5, c);
    expect_rgba(c, want, want, want, 1.0, "light stays in eye space");
    /*     the spot direction goes through the modelview's 3x3 */
    glRotatef(90, 0, 1, 0);
    lightv(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, eye);
    CHECK(eye[0] == -1 && eye[1] == 0 && eye[2] == 0, "spot direction %g %g %g", eye[0], eye[1], eye[2]);

    /* 14. colour material: replacements persist, and glMaterial on a tracked
     *     parameter has no effect while tracking is on */
    reset();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glColor3f(1, 0, 0);
    glEnable(GL_COLOR_MATERIAL);           /* tracking starts: diffuse = red */
    GLfloat m[4];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    CHECK(m[0] == 1 && m[1] == 0 && m[2] == 0, "tracked at glEnable");
    materialv(GL_DIFFUSE, 0, 0, 1, 1);     /* ignored for the front face */
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    CHECK(m[0] == 1 && m[2] == 0, "glMaterial on a tracked parameter is ignored");
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, m);
    CHECK(m[2] == 1, "the untracked back face takes it");
    glColor3f(0, 1, 0);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    CHECK(m[1] == 1 && m[0] == 0, "tracks glColor");
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0, 0, 1);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    CHECK(m[1] == 1 && m[2] == 0, "the replacement persists after tracking stops");
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    materialv(GL_SPECULAR, 0, 0, 0, 1);
    lit(0, 0, 0, c);
    expect_rgba(c, 0, 1, 0, 1.0, "lit with the tracked diffuse");

    /* 15. separate specular: the specular sum goes to the secondary colour */
    reset();
    glEnable(GL_LIGHT0);
    materialv(GL_DIFFUSE, 0.25f, 0.25f, 0.25f, 0.5f);
    materialv(GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glNormal3f(0, 0, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.25, 0.25, 0.25, 0.5, "primary without specular; alpha = diffuse alpha");
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, c);
    expect_rgba(c, 0.5, 0.5, 0.5, 0.0, "secondary = specular, alpha 0");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.75, 0.75, 0.75, 0.5, "single colour: all in the primary");
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, c);
    expect_rgba(c, 0, 0, 0, 0, "single colour: secondary is zero");

    /* 16. two-sided lighting leaves the front (raster) colour alone */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit(0, 0, 0, c);
    expect_rgba(c, 0.75, 0.75, 0.75, 0.5, "two-sided: the raster position takes the front colour");

    /* 17. clamping: each colour is clamped to [0, 1] */
    reset();
    materialv(GL_EMISSION, 2.0f, -1.0f, 0.5f, 1);
    lit(0, 0, 0, c);
    expect_rgba(c, 1, 0, 0.5, 1.0, "clamped");

    /* 18. lighting off: the raster colour is the clamped current colour */
    reset();
    glDisable(GL_LIGHTING);
    glColor4f(2, -1, 0.5f, 0.25f);
    glSecondaryColor3f(0.25f, 3, 0);
    lit(0, 0, 0, c);
    expect_rgba(c, 1, 0, 0.5, 0.25, "unlit raster colour");
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, c);
    expect_rgba(c, 0.25, 1, 0, 1, "unlit raster secondary colour");

    /* 19. integer arguments map by table 2.9 */
    glNormal3b(127, -128, 0);
    glGetFloatv(GL_CURRENT_NORMAL, c);
    CHECK(c[0] == 1.0f && c[1] == -1.0f && fabsf(c[2] - 1.0f / 255) < 1e-9f, "byte normal %g %g %g", c[0], c[1], c[2]);
    glNormal3s(32767, -32768, 0);
    glGetFloatv(GL_CURRENT_NORMAL, c);
    CHECK(c[0] == 1.0f && c[1] == -1.0f, "short normal");
    glColor4ub(255, 128, 0, 51);
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 1.0f && c[1] == 128.0f / 255 && c[2] == 0 && c[3] == 0.2f, "ubyte colour");
    glColor3ui(0xffffffffu, 0, 0);
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 1.0f && c[3] == 1.0f, "uint colour");
    GLint imax[4] = { 2147483647, 0, 2147483647, 2147483647 };
    glLightiv(GL_LIGHT2, GL_AMBIENT, imax);
    glGetLightfv(GL_LIGHT2, GL_AMBIENT, c);
    CHECK(c[0] == 1.0f && fabsf(c[1] - 1.0f / 4294967295.0f) < 1e-9f && c[3] == 1.0f, "int light colour %g %g", c[0], c[1]);
    GLint ipos[4] = { 1, 2, 3, 1 };
    glLoadIdentity();
    glLightiv(GL_LIGHT2, GL_POSITION, ipos);
    glGetLightfv(GL_LIGHT2, GL_POSITION, c);
    CHECK(c[0] == 1 && c[1] == 2 && c[2] == 3 && c[3] == 1, "int position is not normalized");

    /* 20. the raster position: window coordinates, validity, distance */
    reset();
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glViewport(10, 20, 40, 30);
    glDepthRange(0.2, 0.6);
    glRasterPos3f(0.5f, -0.5f, 0.5f);
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(fabsf(rp[0] - 40) < 1e-5f && fabsf(rp[1] - 27.5f) < 1e-5f && fabsf(rp[2] - 0.5f) < 1e-6f && rp[3] == 1,
          "window position %g %g %g %g", rp[0], rp[1], rp[2], rp[3]);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, rp);
    CHECK(fabsf(rp[0] - sqrtf(0.75f)) < 1e-6f, "distance %g", rp[0]);
    GLboolean valid;
    glRasterPos3f(1.5f, 0, 0);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(!valid, "outside the clip volume: invalid");
    glRasterPos3f(0, 0, 0);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "valid again");
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* 21. glRotate is exact at multiples of 90 degrees */
    glLoadIdentity();
    glRotatef(90, 0, 0, 1);
    GLdouble r[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, r);
    CHECK(r[0] == 0 && r[1] == 1 && r[4] == -1 && r[5] == 0 && r[10] == 1, "rotate 90: %g %g %g %g", r[0], r[1], r[4], r[5]);
    glLoadIdentity();
    glRotated(-270, 0, 0, 2);
    glGetDoublev(GL_MODELVIEW_MATRIX, r);
    CHECK(r[0] == 0 && r[1] == 1 && r[4] == -1, "rotate -270 about a non-unit axis");
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 3);
    glGetDoublev(GL_MODELVIEW_MATRIX, r);
    CHECK(r[0] == 1 && r[10] == -2 && r[11] == -1 && r[14] == -3 && r[15] == 0, "frustum");

    CHECK_ERROR(GL_NO_ERROR);
    fixture_end(ctx);
    return check_finish("test_lighting");
}
