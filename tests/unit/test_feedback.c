/* test_feedback.c: feedback (5.3) and selection (5.2).
 *
 * Token streams are checked value by value for every feedback type; the
 * buffer overflows as the spec says; hit records carry the name stack and
 * the minimum and maximum window depth. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

static unsigned char buf[32 * 32 * 4];

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 32, 0, 32, -1, 1); /* window = object x, y; window z = (1 - z) / 2 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static int expect(const GLfloat *got, int n, const float *want, int m, const char *what)
{
    int ok = n == m;
    for (int i = 0; ok && i < n; i++)
        ok = fabsf(got[i] - want[i]) < 1e-5f;
    CHECK(ok, "%s: %d values, expected %d; first difference at %d", what, n, m, n);
    if (!ok)
        for (int i = 0; i < n && i < m; i++)
            if (fabsf(got[i] - want[i]) >= 1e-5f) {
                fprintf(stderr, "  [%d] %g vs %g\n", i, got[i], want[i]);
                break;
            }
    return ok;
}

static void test_types(void)
{
    GLfloat fb[256];
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glTexCoord4f(1, 2, 3, 4);
    /* one point of each type */
    struct { GLenum type; int n; float v[16]; } cases[] = {
        { GL_2D, 3, { GL_POINT_TOKEN, 4, 5 } },
        { GL_3D, 4, { GL_POINT_TOKEN, 4, 5, 0.25f } },
        { GL_3D_COLOR, 8, { GL_POINT_TOKEN, 4, 5, 0.25f, 0.25f, 0.5f, 0.75f, 1 } },
        { GL_3D_COLOR_TEXTURE, 12, { GL_POINT_TOKEN, 4, 5, 0.25f, 0.25f, 0.5f, 0.75f, 1, 1, 2, 3, 4 } },
        { GL_4D_COLOR_TEXTURE, 13, { GL_POINT_TOKEN, 4, 5, 0.25f, 1, 0.25f, 0.5f, 0.75f, 1, 1, 2, 3, 4 } },
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glFeedbackBuffer(256, cases[i].type, fb);
        glRenderMode(GL_FEEDBACK);
        glBegin(GL_POINTS); glVertex3f(4, 5, 0.5f); glEnd();
        int n = glRenderMode(GL_RENDER);
        expect(fb, n, cases[i].v, cases[i].n, "feedback type");
    }
    glTexCoord4f(0, 0, 0, 1);
}

static void test_primitives(void)
{
    GLfloat fb[512];
    glFeedbackBuffer(512, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(7);
    glBegin(GL_LINE_STRIP); glVertex2f(1, 1); glVertex2f(2, 2); glVertex2f(3, 1); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(9, 1); glVertex2f(1, 9); glEnd();
    glBegin(GL_QUADS); glVertex2f(10, 10); glVertex2f(20, 10); glVertex2f(20, 20); glVertex2f(10, 20); glEnd();
    glBegin(GL_TRIANGLES); glVertex2f(-10, 1); glVertex2f(10, 1); glVertex2f(-10, 20); glEnd(); /* clipped at x = 0 */
    int n = glRenderMode(GL_RENDER);
    const float want[] = {
        GL_PASS_THROUGH_TOKEN, 7,
        GL_LINE_RESET_TOKEN, 1, 1, 2, 2, GL_LINE_TOKEN, 2, 2, 3, 1,
        GL_POLYGON_TOKEN, 3, 1, 1, 9, 1, 1, 9,
        GL_POLYGON_TOKEN, 4, 10, 10, 20, 10, 20, 20, 10, 20,
    };
    /* then the triangle clipped at x = 0: (0, 1), (10, 1), (0, 1 + 19/2) */
    float clipped[] = { GL_POLYGON_TOKEN, 3, 10, 1, 0, 10.5f, 0, 1 };
    int head = (int)(sizeof want / sizeof want[0]);
    CHECK(n == head + 8, "%d values", n);
    expect(fb, head, want, head, "tokens");
    /* the clipped polygon starts where clipping put it; compare as a set of vertices */
    CHECK(n >= head + 8 && fb[head] == GL_POLYGON_TOKEN && fb[head + 1] == 3, "clipped triangle token");
    int found = 0;
    for (int v = 0; v < 3 && n >= head + 8; v++)
        for (int w = 0; w < 3; w++)
            if (fabsf(fb[head + 2 + 2 * v] - clipped[2 + 2 * w]) < 1e-4f &&
                fabsf(fb[head + 3 + 2 * v] - clipped[3 + 2 * w]) < 1e-4f) found++;
    CHECK_EQ_INT(found, 3);

    /* a line loop closes with a LINE_TOKEN: the stipple pattern continues */
    glFeedbackBuffer(512, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINE_LOOP); glVertex2f(1, 1); glVertex2f(5, 1); glEnd();
    n = glRenderMode(GL_RENDER);
    const float loop[] = { GL_LINE_RESET_TOKEN, 1, 1, 5, 1, GL_LINE_TOKEN, 5, 1, 1, 1 };
    expect(fb, n, loop, 10, "two-vertex line loop");

    /* polygon mode and culling shape what feedback sees */
    glFeedbackBuffer(512, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(9, 1); glVertex2f(1, 9); glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES); glVertex2f(1, 1); glVertex2f(1, 9); glVertex2f(9, 1); glEnd(); /* back: culled */
    glDisable(GL_CULL_FACE);
    n = glRenderMode(GL_RENDER);
    const float lines[] = { GL_LINE_RESET_TOKEN, 1, 1, 9, 1, GL_LINE_RESET_TOKEN, 9, 1, 1, 9,
                            GL_LINE_RESET_TOKEN, 1, 9, 1, 1 };
    expect(fb, n, lines, 15, "LINE mode in feedback");

    /* overflow: values beyond the buffer are dropped and glRenderMode returns -1 */
    GLfloat small[5];
    memset(small, 0, sizeof small);
    glFeedbackBuffer(5, GL_3D, small);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS); glVertex2f(1, 2); glVertex2f(3, 4); glEnd();
    CHECK_EQ_INT(glRenderMode(GL_RENDER), -1);
    CHECK(small[0] == GL_POINT_TOKEN && small[1] == 1 && small[2] == 2 && small[4] == GL_POINT_TOKEN, "partial buffer");
    /* nothing is drawn in feedback mode */
    memset(buf, 0, sizeof buf);
    glFeedbackBuffer(512, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES); glVertex2f(0, 0); glVertex2f(32, 0); glVertex2f(0, 32); glEnd();
    glRenderMode(GL_RENDER);
    CHECK(buf[0] == 0 && buf[4 * 33] == 0, "feedback mode drew pixels");
    GLint mode;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    CHECK_EQ_INT(mode, GL_RENDER);
}

static void test_select(void)
{
    GLuint sel[64];
    memset(sel, 0, sizeof sel);
    glSelectBuffer(64, sel);
    CHECK_EQ_INT(glRenderMode(GL_SELECT), 0);
    glInitNames();
    glPushName(1);
    glBegin(GL_TRIANGLES); glVertex3f(1, 1, 0.5f); glVertex3f(9, 1, 0); glVertex3f(1, 9, -0.5f); glEnd();
    glLoadName(2);                                        /* writes the record for name 1 */
    glBegin(GL_POINTS); glVertex3f(-5, -5, 0); glEnd();   /* clipped away: no hit */
    glPushName(3);
    glBegin(GL_LINES); glVertex3f(2, 2, 0); glVertex3f(30, 30, 0); glEnd();
    glRasterPos3f(5, 5, 1);                               /* a valid raster position is a hit */
    int hits = glRenderMode(GL_RENDER);
    CHECK_EQ_INT(hits, 2);
    /* record 1: one name, z from 0.25 to 0.75 (as unsigned ints), name 1 */
    CHECK(sel[0] == 1 && sel[3] == 1, "record 1: %u names, name %u", sel[0], sel[3]);
    CHECK(sel[1] > 1073741000u && sel[1] < 1073742000u && sel[2] > 3221225000u && sel[2] < 3221226000u,
          "record 1 depths %u %u", sel[1], sel[2]);
    /* record 2: names 2, 3; z from 0 (raster position at z = 1) to 0.5 */
    CHECK(sel[4] == 2 && sel[7] == 2 && sel[8] == 3, "record 2: %u names %u %u", sel[4], sel[7], sel[8]);
    CHECK(sel[5] == 0 && sel[6] > 2147483000u && sel[6] < 2147484000u, "record 2 depths %u %u", sel[5], sel[6]);

    /* overflow: -1, and the buffer holds what fit */
    GLuint tiny[4];
    glSelectBuffer(4, tiny);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(10);
    glPushName(11);
    glBegin(GL_POINTS); glVertex2f(4, 4); glEnd();
    CHECK_EQ_INT(glRenderMode(GL_RENDER), -1);
    CHECK(tiny[0] == 2 && tiny[3] == 10, "partial record");

    /* name-stack errors, only in SELECT mode */
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glLoadName(5);
    CHECK_ERROR(GL_INVALID_OPERATION); /* empty stack */
    glPopName();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    GLint max = 0;
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max);
    CHECK(max >= 64, "max name stack %d", max);
    for (int i = 0; i < max; i++) glPushName((GLuint)i);
    CHECK_ERROR(GL_NO_ERROR);
    GLint depth = 0;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    CHECK_EQ_INT(depth, max);
    glPushName(99);
    CHECK_ERROR(GL_STACK_OVERFLOW);
    glSelectBuffer(64, sel); /* not while selecting */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glRenderMode(GL_RENDER);
    glPopName(); /* outside SELECT: ignored */
    CHECK_ERROR(GL_NO_ERROR);

    /* errors of the mode commands */
    glRenderMode(0x1234);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFeedbackBuffer(-1, GL_2D, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFeedbackBuffer(8, 0x1234, NULL);
    CHECK_ERROR(GL_INVALID_ENUM);
    GLfloat fb[8];
    glFeedbackBuffer(8, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(8, GL_2D, fb);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glPassThrough(1); glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glRenderMode(GL_RENDER);
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 32, 32))
        return 2;
    /* entering a mode without its buffer */
    CHECK(glRenderMode(GL_FEEDBACK) == 0, "feedback without a buffer");
    CHECK_ERROR(GL_INVALID_OPERATION);
    setup();
    test_types();
    test_primitives();
    test_select();
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_feedback");
}
