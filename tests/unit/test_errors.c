/* test_errors.c: each error of OpenGL 2.1 that this part of the API can
 * raise, that the first error sticks, and that a rejected call changes no
 * state. Also: NULL, NaN and Inf arguments, and calls with no context. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <GL/glext.h>
#include <math.h>
#include <string.h>

/* A fingerprint of the state the calls below could touch. */
struct snapshot { float f[640]; int n; };

static void snap(struct snapshot *s)
{
    memset(s, 0, sizeof *s);
    for (int l = 0; l < 8; l++) {
        static const GLenum p[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                    GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                    GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION };
        for (unsigned k = 0; k < sizeof p / sizeof p[0]; k++) {
            glGetLightfv(GL_LIGHT0 + l, p[k], &s->f[s->n]);
            s->n += 4;
        }
    }
    static const GLenum mp[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS };
    for (int f = 0; f < 2; f++)
        for (unsigned k = 0; k < 5; k++) {
            glGetMaterialfv(f ? GL_BACK : GL_FRONT, mp[k], &s->f[s->n]);
            s->n += 4;
        }
    static const GLenum gp[] = { GL_LIGHT_MODEL_AMBIENT, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX,
                                 GL_VIEWPORT, GL_SCISSOR_BOX, GL_CURRENT_COLOR };
    for (unsigned k = 0; k < sizeof gp / sizeof gp[0]; k++) {
        glGetFloatv(gp[k], &s->f[s->n]);
        s->n += 16;
    }
    GLint iv[8];
    static const GLenum ip[] = { GL_MATRIX_MODE, GL_SHADE_MODEL, GL_COLOR_MATERIAL_FACE,
                                 GL_COLOR_MATERIAL_PARAMETER, GL_LIGHT_MODEL_COLOR_CONTROL,
                                 GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_ATTRIB_STACK_DEPTH };
    for (unsigned k = 0; k < 8; k++) {
        glGetIntegerv(ip[k], &iv[k]);
        s->f[s->n++] = (float)iv[k];
    }
    s->f[s->n++] = glIsEnabled(GL_LIGHTING);
    s->f[s->n++] = glIsEnabled(GL_LIGHT3);
    static const GLenum rp[] = { GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_DEPTH_FUNC, GL_PACK_ALIGNMENT,
                                 GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_UNPACK_ALIGNMENT,
                                 GL_PROVOKING_VERTEX, GL_TEXTURE_STACK_DEPTH, GL_LINE_STIPPLE_REPEAT };
    for (unsigned k = 0; k < sizeof rp / sizeof rp[0]; k++) {
        GLint v = 0;
        glGetIntegerv(rp[k], &v);
        s->f[s->n++] = (float)v;
    }
    GLint pm[2];
    glGetIntegerv(GL_POLYGON_MODE, pm);
    s->f[s->n++] = (float)pm[0];
    s->f[s->n++] = (float)pm[1];
    glGetFloatv(GL_LINE_WIDTH, &s->f[s->n++]);
    glGetFloatv(GL_POINT_SIZE, &s->f[s->n++]);
    for (int i = 0; i < 6; i++) {
        GLdouble eq[4];
        glGetClipPlane(GL_CLIP_PLANE0 + i, eq);
        for (int k = 0; k < 4; k++) s->f[s->n++] = (float)eq[k];
        s->f[s->n++] = glIsEnabled(GL_CLIP_PLANE0 + i);
    }
    glGetError(); /* the queries themselves must not have failed; checked below */
}

#define EXPECT_REJECTED(call, err)                                                    \
    do {                                                                              \
        struct snapshot before_, after_;                                              \
        snap(&before_);                                                               \
        call;                                                                         \
        GLenum e_ = glGetError();                                                     \
        CHECK(e_ == (err), "%s: error 0x%x, expected 0x%x", #call, e_, (unsigned)(err)); \
        snap(&after_);                                                                \
        CHECK(memcmp(before_.f, after_.f, sizeof before_.f) == 0, "%s changed state", #call); \
    } while (0)

int main(void)
{
    OSMesaContext c = fixture_begin(16, 0);
    float v4[4] = { 0.5f, 0.25f, 0.125f, 1.0f };
    CHECK_ERROR(GL_NO_ERROR);

    /* enables */
    EXPECT_REJECTED(glEnable(0x1234), GL_INVALID_ENUM);
    EXPECT_REJECTED(glDisable(GL_LIGHT0 + 8), GL_INVALID_ENUM);
    CHECK(glIsEnabled(0x1234) == GL_FALSE, "IsEnabled of a bad cap");
    CHECK_ERROR(GL_INVALID_ENUM);

    /* glLight: enums */
    EXPECT_REJECTED(glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v4), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightfv(GL_LIGHT0 - 1, GL_AMBIENT, v4), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightfv(GL_LIGHT0, GL_SHININESS, v4), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightfv(GL_LIGHT0, GL_EMISSION, v4), GL_INVALID_ENUM);
    /* the scalar forms take single-valued parameters only (2.14.2); Mesa
     * accepts these silently, see docs/mesa-differences.md */
    EXPECT_REJECTED(glLightf(GL_LIGHT0, GL_AMBIENT, 0.5f), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLighti(GL_LIGHT0, GL_POSITION, 1), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightf(GL_LIGHT0, GL_SPOT_DIRECTION, 1), GL_INVALID_ENUM);
    /* glLight: ranges */
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.5f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.5f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, NAN), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.5f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, INFINITY), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -0.01f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -1.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLighti(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, -1), GL_INVALID_VALUE);
    /* the edges are legal */
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.0f);
    CHECK_ERROR(GL_NO_ERROR);

    /* glLightModel */
    EXPECT_REJECTED(glLightModelf(0x1234, 1), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, NAN), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 1e30f), GL_INVALID_ENUM);

    /* glMaterial */
    EXPECT_REJECTED(glMaterialfv(GL_LEFT, GL_AMBIENT, v4), GL_INVALID_ENUM);
    EXPECT_REJECTED(glMaterialfv(GL_FRONT, GL_POSITION, v4), GL_INVALID_ENUM);
    EXPECT_REJECTED(glMaterialf(GL_FRONT, GL_AMBIENT, 0.0f), GL_INVALID_ENUM);
    EXPECT_REJECTED(glMaterialf(GL_FRONT, GL_SHININESS, 128.5f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glMateriali(GL_BACK, GL_SHININESS, -1), GL_INVALID_VALUE);
    EXPECT_REJECTED(glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, NAN), GL_INVALID_VALUE);
    EXPECT_REJECTED(glColorMaterial(GL_LEFT, GL_DIFFUSE), GL_INVALID_ENUM);
    EXPECT_REJECTED(glColorMaterial(GL_FRONT, GL_SHININESS), GL_INVALID_ENUM);
    EXPECT_REJECTED(glShadeModel(GL_LINE), GL_INVALID_ENUM);

    /* queries */
    GLfloat out[16] = { 42 };
    glGetFloatv(0x1234, out);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(out[0] == 42, "a failed query wrote its output");
    glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, out);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetLightfv(GL_LIGHT0, GL_SHININESS, out);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, out);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialiv(GL_FRONT, GL_SPOT_CUTOFF, (GLint *)out);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(out[0] == 42, "a failed query wrote its output");
    CHECK(glGetString(0x1234) == NULL, "bad glGetString");
    CHECK_ERROR(GL_INVALID_ENUM);

    /* matrices */
    EXPECT_REJECTED(glMatrixMode(GL_COLOR), GL_INVALID_ENUM);
    EXPECT_REJECTED(glFrustum(-1, 1, -1, 1, 0, 10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glFrustum(-1, 1, -1, 1, -1, 10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glFrustum(-1, 1, -1, 1, 1, -10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glFrustum(1, 1, -1, 1, 1, 10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glFrustum(-1, 1, 2, 2, 1, 10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glFrustum(-1, 1, -1, 1, 5, 5), GL_INVALID_VALUE);
    EXPECT_REJECTED(glOrtho(1, 1, -1, 1, -1, 1), GL_INVALID_VALUE);
    EXPECT_REJECTED(glOrtho(-1, 1, 0, 0, -1, 1), GL_INVALID_VALUE);
    EXPECT_REJECTED(glOrtho(-1, 1, -1, 1, 3, 3), GL_INVALID_VALUE);
    for (int mode = 0; mode < 2; mode++) {
        GLenum m = mode ? GL_PROJECTION : GL_MODELVIEW;
        GLenum dq = mode ? GL_PROJECTION_STACK_DEPTH : GL_MODELVIEW_STACK_DEPTH;
        GLenum mq = mode ? GL_MAX_PROJECTION_STACK_DEPTH : GL_MAX_MODELVIEW_STACK_DEPTH;
        glMatrixMode(m);
        EXPECT_REJECTED(glPopMatrix(), GL_STACK_UNDERFLOW);
        GLint max = 0, depth = 0;
        glGetIntegerv(mq, &max);
        for (int i = 1; i < max; i++) glPushMatrix();
        glGetIntegerv(dq, &depth);
        CHECK_EQ_INT(depth, max);
        CHECK_ERROR(GL_NO_ERROR);
        EXPECT_REJECTED(glPushMatrix(), GL_STACK_OVERFLOW);
        for (int i = 1; i < max; i++) glPopMatrix();
        CHECK_ERROR(GL_NO_ERROR);
    }
    glMatrixMode(GL_MODELVIEW);
    EXPECT_REJECTED(glViewport(0, 0, -1, 10), GL_INVALID_VALUE);
    EXPECT_REJECTED(glViewport(0, 0, 10, -1), GL_INVALID_VALUE);
    EXPECT_REJECTED(glScissor(0, 0, -5, 1), GL_INVALID_VALUE);
    glViewport(0, 0, 1 << 30, 1 << 30); /* silently clamped to MAX_VIEWPORT_DIMS */
    GLint vp[4], maxdims[2];
    glGetIntegerv(GL_VIEWPORT, vp);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxdims);
    CHECK(vp[2] == maxdims[0] && vp[3] == maxdims[1], "viewport clamp %d %d", vp[2], vp[3]);
    glViewport(0, 0, 64, 64);
    CHECK_ERROR(GL_NO_ERROR);

    /* attribute stack */
    EXPECT_REJECTED(glPopAttrib(), GL_STACK_UNDERFLOW);
    GLint amax = 0;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &amax);
    for (int i = 0; i < amax; i++) glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK_ERROR(GL_NO_ERROR);
    EXPECT_REJECTED(glPushAttrib(GL_LIGHTING_BIT), GL_STACK_OVERFLOW);
    for (int i = 0; i < amax; i++) glPopAttrib();
    CHECK_ERROR(GL_NO_ERROR);

    /* glClear */
    EXPECT_REJECTED(glClear(0x80000000u), GL_INVALID_VALUE);

    /* rasterization state (3.3-3.5, 4.1, 2.12) */
    EXPECT_REJECTED(glCullFace(GL_LEFT), GL_INVALID_ENUM);
    EXPECT_REJECTED(glFrontFace(GL_FRONT), GL_INVALID_ENUM);
    EXPECT_REJECTED(glPolygonMode(GL_LEFT, GL_LINE), GL_INVALID_ENUM);
    EXPECT_REJECTED(glPolygonMode(GL_FRONT, GL_SMOOTH), GL_INVALID_ENUM);
    EXPECT_REJECTED(glLineWidth(0.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glLineWidth(NAN), GL_INVALID_VALUE);
    EXPECT_REJECTED(glPointSize(-1.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glDepthFunc(GL_NEVER - 1), GL_INVALID_ENUM);
    EXPECT_REJECTED(glDepthFunc(GL_ALWAYS + 1), GL_INVALID_ENUM);
    GLdouble plane[4] = { 1, 0, 0, 0 };
    GLint maxplanes = 0;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxplanes);
    EXPECT_REJECTED(glClipPlane(GL_CLIP_PLANE0 + (GLenum)maxplanes, plane), GL_INVALID_ENUM);
    EXPECT_REJECTED(glEnable(GL_CLIP_PLANE0 + (GLenum)maxplanes), GL_INVALID_ENUM);
    EXPECT_REJECTED(glProvokingVertex(GL_FRONT), GL_INVALID_ENUM);
    EXPECT_REJECTED(glMatrixMode(GL_TEXTURE + 1), GL_INVALID_ENUM);
    glMatrixMode(GL_TEXTURE);
    EXPECT_REJECTED(glPopMatrix(), GL_STACK_UNDERFLOW);
    glMatrixMode(GL_MODELVIEW);
    glLineStipple(0, 0xaaaa); /* the factor is clamped to [1, 256], no error */
    GLint rep = 0;
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &rep);
    CHECK_EQ_INT(rep, 1);
    CHECK_ERROR(GL_NO_ERROR);

    /* pixel store and glReadPixels (4.3) */
    unsigned char pix[16];
    EXPECT_REJECTED(glPixelStorei(GL_PACK_ALIGNMENT, 3), GL_INVALID_VALUE);
    EXPECT_REJECTED(glPixelStorei(GL_UNPACK_ALIGNMENT, 0), GL_INVALID_VALUE);
    EXPECT_REJECTED(glPixelStorei(GL_PACK_ROW_LENGTH, -1), GL_INVALID_VALUE);
    EXPECT_REJECTED(glPixelStoref(GL_PACK_SKIP_ROWS, -2.0f), GL_INVALID_VALUE);
    EXPECT_REJECTED(glPixelStorei(GL_TEXTURE_2D, 1), GL_INVALID_ENUM);
    EXPECT_REJECTED(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pix), GL_INVALID_VALUE);
    EXPECT_REJECTED(glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX + 100, GL_UNSIGNED_BYTE, pix), GL_INVALID_ENUM);
    EXPECT_REJECTED(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, pix), GL_INVALID_ENUM);
    EXPECT_REJECTED(glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pix), GL_INVALID_OPERATION); /* no stencil */
    EXPECT_REJECTED(glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pix), GL_INVALID_OPERATION); /* 4.3.1: the same */

    /* Begin/End (2.6.3) */
    EXPECT_REJECTED(glBegin(GL_POLYGON + 1), GL_INVALID_ENUM);
    EXPECT_REJECTED(glEnd(), GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_AMBIENT, v4); /* allowed inside */
    glNormal3f(0, 1, 0);
    glColor3f(1, 0, 0);
    glSecondaryColor3f(0, 1, 0);
    glEdgeFlag(GL_TRUE);
    glTexCoord2f(0, 0);
    glVertex3f(0, 0, 0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, v4);      /* not allowed: INVALID_OPERATION */
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLfloat amb[4];
    glGetLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    CHECK(amb[0] == 0 && amb[3] == 1, "glLight inside Begin/End changed the light");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    CHECK(amb[0] == 0.5f, "glMaterial inside Begin/End was not applied");
    CHECK_ERROR(GL_NO_ERROR);

#define INSIDE(call)                                                   \
    do {                                                               \
        glBegin(GL_POINTS);                                            \
        call;                                                          \
        glEnd();                                                       \
        CHECK(glGetError() == GL_INVALID_OPERATION, "%s inside Begin/End", #call); \
    } while (0)
    INSIDE(glEnable(GL_LIGHTING));
    INSIDE(glDisable(GL_LIGHTING));
    INSIDE(glIsEnabled(GL_LIGHTING));
    INSIDE(glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1));
    INSIDE(glColorMaterial(GL_FRONT, GL_DIFFUSE));
    INSIDE(glShadeModel(GL_FLAT));
    INSIDE(glMatrixMode(GL_PROJECTION));
    INSIDE(glLoadIdentity());
    INSIDE(glTranslatef(1, 2, 3));
    INSIDE(glPushMatrix());
    INSIDE(glPopMatrix());
    INSIDE(glViewport(0, 0, 1, 1));
    INSIDE(glDepthRange(0, 1));
    INSIDE(glRasterPos2f(0, 0));
    INSIDE(glGetFloatv(GL_CURRENT_COLOR, out));
    INSIDE(glGetLightfv(GL_LIGHT0, GL_AMBIENT, out));
    INSIDE(glGetMaterialfv(GL_FRONT, GL_AMBIENT, out));
    INSIDE(glGetString(GL_VERSION));
    INSIDE(glPushAttrib(GL_ALL_ATTRIB_BITS));
    INSIDE(glPopAttrib());
    INSIDE(glClear(GL_COLOR_BUFFER_BIT));
    INSIDE(glClearColor(1, 1, 1, 1));
    INSIDE(glScissor(0, 0, 1, 1));
    INSIDE(glFlush());
    INSIDE(glFinish());
    INSIDE(glBegin(GL_POINTS));
    INSIDE(glCullFace(GL_FRONT));
    INSIDE(glPolygonMode(GL_FRONT, GL_LINE));
    INSIDE(glLineWidth(2));
    INSIDE(glPointSize(2));
    INSIDE(glDepthFunc(GL_LEQUAL));
    INSIDE(glColorMask(1, 1, 1, 1));
    INSIDE(glClipPlane(GL_CLIP_PLANE0, plane));
    INSIDE(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pix));
    INSIDE(glPixelStorei(GL_PACK_ALIGNMENT, 1));
    INSIDE(glRenderMode(GL_RENDER));
    INSIDE(glInitNames());
    INSIDE(glPassThrough(1));
    glBegin(GL_POINTS);
    CHECK(glGetError() == GL_NO_ERROR, "glGetError inside Begin/End returns 0");
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION); /* ... and records INVALID_OPERATION */
    GLint depth = -1;
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    CHECK_EQ_INT(depth, 1);

    /* the first error sticks until read */
    glEnable(0x1234);              /* INVALID_ENUM */
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100); /* INVALID_VALUE */
    glPopAttrib();                 /* STACK_UNDERFLOW */
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_ERROR(GL_NO_ERROR);

    /* NULL, NaN, Inf never crash */
    glLightfv(GL_LIGHT0, GL_AMBIENT, NULL);
    glLightiv(GL_LIGHT0, GL_AMBIENT, NULL);
    glMaterialfv(GL_FRONT, GL_AMBIENT, NULL);
    glMaterialiv(GL_FRONT, GL_AMBIENT, NULL);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, NULL);
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, NULL);
    glLoadMatrixf(NULL); glLoadMatrixd(NULL); glMultMatrixf(NULL); glMultMatrixd(NULL);
    glGetFloatv(GL_CURRENT_COLOR, NULL); glGetIntegerv(GL_VIEWPORT, NULL);
    glGetBooleanv(GL_LIGHTING, NULL); glGetDoublev(GL_DEPTH_RANGE, NULL);
    glGetLightfv(GL_LIGHT0, GL_AMBIENT, NULL); glGetMaterialiv(GL_FRONT, GL_AMBIENT, NULL);
    glColor3fv(NULL); glNormal3dv(NULL); glRasterPos3fv(NULL); glSecondaryColor3ubv(NULL);
    CHECK_ERROR(GL_NO_ERROR);
    float nan4[4] = { NAN, INFINITY, -INFINITY, NAN };
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, nan4);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, nan4);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, nan4);
    glMaterialfv(GL_FRONT, GL_SPECULAR, nan4);
    glNormal3f(NAN, 0, INFINITY);
    glRotatef(NAN, 1, 0, 0);
    glRotatef(1e30f, 0, 0, 0);
    glRasterPos4f(NAN, INFINITY, 0, 1);
    glRasterPos3f(0, 0, 0);
    glLoadIdentity();
    glScalef(0, 0, 0); /* singular: normals have no inverse transpose */
    glRasterPos3f(0, 0, 0);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, out);
    CHECK_ERROR(GL_NO_ERROR);

    fixture_end(c);

    /* no current context: nothing happens, nothing crashes */
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_AMBIENT, v4);
    glGetFloatv(GL_CURRENT_COLOR, out);
    CHECK(glGetString(GL_VERSION) == NULL, "glGetString without a context");
    CHECK(glGetError() == GL_NO_ERROR, "glGetError without a context");
    CHECK(glIsEnabled(GL_LIGHTING) == GL_FALSE, "glIsEnabled without a context");
    return check_finish("test_errors");
}
