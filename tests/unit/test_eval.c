/* test_eval.c: evaluators (5.1). Points from glEvalCoord, read back through
 * feedback, against the Bernstein form written out here independently;
 * AUTO_NORMAL through lighting; the current values are untouched;
 * glEvalMesh's primitives; glGetMap; the initial maps; errors. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

static double bernstein(int n, int i, double t)
{
    double c = 1;
    for (int k = 1; k <= i; k++) c = c * (n - k + 1) / k;
    return c * pow(t, i) * pow(1 - t, n - i);
}

static unsigned char fb[64 * 64 * 4];

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 64, 64)) return 2;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 64, 0, 64, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    GLfloat fbuf[4096];

    /* a cubic over [2, 6] with a stride larger than the point */
    const GLfloat cp[4][5] = { { 4, 4, 0, 9, 9 }, { 20, 60, 5, 9, 9 }, { 44, 2, -5, 9, 9 }, { 60, 50, 0, 9, 9 } };
    glMap1f(GL_MAP1_VERTEX_3, 2, 6, 5, 4, &cp[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glFeedbackBuffer(4096, GL_3D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 10; i++) glEvalCoord1f(2 + 0.4f * i);
    glEnd();
    int n = glRenderMode(GL_RENDER);
    CHECK_EQ_INT(n, 11 * 4);
    double worst = 0;
    for (int i = 0; i <= 10 && n == 44; i++) {
        double t = (0.4f * i) / 4.0, x = 0, y = 0;
        for (int k = 0; k < 4; k++) { x += bernstein(3, k, t) * cp[k][0]; y += bernstein(3, k, t) * cp[k][1]; }
        double e = fmax(fabs(fbuf[4 * i + 1] - x), fabs(fbuf[4 * i + 2] - y));
        if (e > worst) worst = e;
    }
    CHECK(worst < 1e-4, "curve error %g", worst);

    /* a bicubic patch; glEvalMesh2 on a grid; the vertex count and positions */
    GLfloat patch[4][4][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            patch[i][j][0] = 8 + 16 * j;  /* along u */
            patch[i][j][1] = 8 + 16 * i;  /* along v */
            patch[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? 20 : 0;
        }
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &patch[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(4, 0, 1, 2, 0, 1);
    glFeedbackBuffer(4096, GL_3D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_POINT, 0, 4, 0, 2);
    n = glRenderMode(GL_RENDER);
    CHECK_EQ_INT(n, 15 * 4);
    worst = 0;
    for (int j = 0, p = 0; j <= 2 && n == 60; j++)
        for (int i = 0; i <= 4; i++, p++) {
            double u = i / 4.0, v = j / 2.0, x = 0, y = 0, z = 0;
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    double w = bernstein(3, a, u) * bernstein(3, b, v);
                    x += w * patch[b][a][0]; y += w * patch[b][a][1]; z += w * patch[b][a][2];
                }
            double wz = 0.5 - z / 200.0; /* glOrtho(-100, 100): window z */
            double e = fmax(fmax(fabs(fbuf[4 * p + 1] - x), fabs(fbuf[4 * p + 2] - y)), fabs(fbuf[4 * p + 3] - wz) * 100);
            if (e > worst) worst = e;
        }
    CHECK(worst < 1e-4, "patch error %g", worst);
    /* FILL is quad strips: in LINE polygon mode one cell shows its 4 edges */
    glMapGrid2f(1, 0, 1, 1, 0, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glFeedbackBuffer(4096, GL_2D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    n = glRenderMode(GL_RENDER);
    int lines = 0;
    for (int i = 0; i < n; i += 5) lines += fbuf[i] == GL_LINE_RESET_TOKEN || fbuf[i] == GL_LINE_TOKEN;
    CHECK(n == 20 && lines == 4, "one cell: %d values, %d edges", n, lines);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* GL_LINE meshes: 2 rows and 2 columns of one segment for one cell */
    glFeedbackBuffer(4096, GL_2D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_LINE, 0, 1, 0, 1);
    n = glRenderMode(GL_RENDER);
    CHECK_EQ_INT(n, 20);
    glFeedbackBuffer(4096, GL_2D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glMapGrid1f(3, 2, 6);
    glEvalMesh1(GL_LINE, 0, 3);
    n = glRenderMode(GL_RENDER);
    CHECK_EQ_INT(n, 15); /* 3 segments */

    /* AUTO_NORMAL: a flat patch facing +z lights exactly as normal (0,0,1) */
    glDisable(GL_MAP1_VERTEX_3);
    GLfloat flat[2][2][3] = { { { 8, 8, 0 }, { 56, 8, 0 } }, { { 8, 56, 0 }, { 56, 56, 0 } } };
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &flat[0][0][0]);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glNormal3f(1, 0, 0); /* would light it black */
    glFeedbackBuffer(4096, GL_3D_COLOR, fbuf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.5f, 0.5f);
    glEnd();
    glRenderMode(GL_RENDER);
    CHECK(fabsf(fbuf[4] - (0.04f + 0.8f)) < 1e-6f, "auto normal lighting %g", fbuf[4]);
    GLfloat cn[3];
    glGetFloatv(GL_CURRENT_NORMAL, cn);
    CHECK(cn[0] == 1 && cn[2] == 0, "the current normal is not changed");
    glDisable(GL_LIGHTING);

    /* a colour map drives the colour; the current colour stays */
    const GLfloat cols[2][4] = { { 1, 0, 0, 1 }, { 0, 0, 1, 1 } };
    glMap1f(GL_MAP1_COLOR_4, 2, 6, 4, 2, &cols[0][0]); /* each map has its own domain */
    glEnable(GL_MAP1_COLOR_4);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(0, 1, 0);
    glFeedbackBuffer(4096, GL_3D_COLOR, fbuf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glEvalCoord1f(4); /* t = 0.5 in both maps */
    glEnd();
    glRenderMode(GL_RENDER);
    GLfloat cc[4];
    glGetFloatv(GL_CURRENT_COLOR, cc);
    CHECK(fabsf(fbuf[4] - 0.5f) < 1e-6f && fabsf(fbuf[6] - 0.5f) < 1e-6f && cc[1] == 1, "colour map %g %g", fbuf[4], fbuf[6]);

    /* glGetMap */
    GLint order[2];
    GLdouble dom[4], coeff[12];
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, order);
    glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN, dom);
    glGetMapdv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
    CHECK(order[0] == 4 && dom[0] == 2 && dom[1] == 6 && coeff[3] == 20 && coeff[4] == 60, "glGetMap");
    glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, order);
    GLfloat init[3];
    glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, init);
    CHECK(order[0] == 1 && order[1] == 1 && init[2] == 1, "initial map (0,0,1), order 1");
    GLfloat gd[4];
    glGetFloatv(GL_MAP2_GRID_DOMAIN, gd);
    GLint seg[2];
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
    CHECK(gd[1] == 1 && seg[0] == 1 && seg[1] == 1, "grid state");
    GLint maxorder;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &maxorder);
    CHECK(maxorder >= 8, "MAX_EVAL_ORDER %d", maxorder);

    /* errors */
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, &cp[0][0]); CHECK_ERROR(GL_INVALID_ENUM);
    glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, &cp[0][0]); CHECK_ERROR(GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, &cp[0][0]); CHECK_ERROR(GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, &cp[0][0]); CHECK_ERROR(GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, maxorder + 1, &cp[0][0]); CHECK_ERROR(GL_INVALID_VALUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 0, 6, 2, &flat[0][0][0]); CHECK_ERROR(GL_INVALID_VALUE);
    glMapGrid1f(0, 0, 1); CHECK_ERROR(GL_INVALID_VALUE);
    glMapGrid2f(1, 0, 1, -1, 0, 1); CHECK_ERROR(GL_INVALID_VALUE);
    glEvalMesh1(GL_FILL, 0, 1); CHECK_ERROR(GL_INVALID_ENUM);
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1); CHECK_ERROR(GL_INVALID_ENUM);
    glGetMapfv(GL_MAP1_VERTEX_3, GL_VERTEX_ARRAY, init); CHECK_ERROR(GL_INVALID_ENUM);
    glBegin(GL_POINTS); glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &cp[0][0]); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glEvalMesh1(GL_POINT, 0, 1); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glEvalCoord1f(0); glEvalPoint1(0); glEnd(); CHECK_ERROR(GL_NO_ERROR); /* allowed */

    /* evaluators in a display list, and the EVAL attribute group */
    glNewList(1, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &cp[0][0]); /* the points are copied now */
    glEndList();
    glCallList(1);
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, order);
    CHECK_EQ_INT(order[0], 2);
    glPushAttrib(GL_EVAL_BIT);
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(9, 0, 2);
    glPopAttrib();
    GLint g1;
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &g1);
    CHECK(glIsEnabled(GL_MAP1_VERTEX_3) && g1 == 3, "EVAL_BIT restored");
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_eval");
}
