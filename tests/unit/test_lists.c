/* test_lists.c: display-list semantics (5.4): compile versus execute,
 * nesting to GL_MAX_LIST_NESTING, glCallLists with every type and the list
 * base, glMaterial between vertices inside a list, lists that change state,
 * errors at execution time, commands that execute immediately, attributes a
 * list never sets, glBegin/glEnd split across lists, deletion, sharing. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 32
static unsigned char buf[W * W * 4], buf2[W * W * 4];

static double tx(void)
{
    GLdouble m[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, m);
    return m[12];
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, W, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS); glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1); glEnd();
}

/* glFinish first: the client's buffer holds what was drawn once a command
 * that is not a vertex's has run (as with Mesa, which needs glFinish) */
static const unsigned char *px(int x, int y) { glFinish(); return buf + (y * W + x) * 4; }

/* Consecutive glBegin/glEnd pairs of one mode, which a list draws as one
 * draw (lists.c, run_joined): rows of quad strips over the window, the
 * normal given from the second vertex on in odd rows (the first then takes
 * the current normal), a colour only in the last row; then stippled line
 * strips, each restarting the pattern, polygons and points. rows * (2
 * slices + 2) vertices of strips. */
static void joined_primitives(int rows, int slices)
{
    for (int r = 0; r < rows; r++) {
        float y0 = (float)W * r / rows, y1 = (float)W * (r + 1) / rows;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            float x = (float)W * j / slices, a = (float)((j + r) % 7) / 7.0f - 0.5f;
            if (j > 0 || r % 2 == 0) glNormal3f(a, 0.3f, 0.8f);
            if (r == rows - 1) glColor3f(0.2f, 0.9f, 0.4f);
            glVertex2f(x, y1);
            glVertex2f(x, y0);
        }
        glEnd();
    }
    glBegin(GL_LINE_STRIP); glVertex2f(1, 5); glVertex2f(30, 5); glVertex2f(30, 9); glEnd();
    glBegin(GL_LINE_STRIP); glVertex2f(1, 11); glVertex2f(30, 11); glEnd();
    glBegin(GL_POLYGON); glVertex2f(3, 20); glVertex2f(9, 20); glVertex2f(11, 25); glVertex2f(6, 28); glEnd();
    glBegin(GL_POLYGON); glVertex2f(20, 20); glVertex2f(28, 21); glVertex2f(24, 29); glEnd();
    glBegin(GL_POINTS); glVertex2f(14.5f, 14.5f); glEnd();
    glBegin(GL_POINTS); glVertex2f(16.5f, 17.5f); glVertex2f(3.5f, 30.5f); glEnd();
}

/* joined_primitives from a list and immediately: the same pixels, and the
 * same current normal and colour afterwards; 0 on a difference */
static int joined_same(int rows, int slices)
{
    glNewList(40, GL_COMPILE);
    joined_primitives(rows, slices);
    glEndList();
    float after[2][8] = { { 0 } }; /* the normal's three, a float left 0, the colour's four */
    for (int pass = 0; pass < 2; pass++) {
        glColor3f(0.7f, 0.1f, 0.1f);
        glNormal3f(0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (pass == 0) glCallList(40); else joined_primitives(rows, slices);
        glFinish();
        if (pass == 0) memcpy(buf2, buf, sizeof buf);
        glGetFloatv(GL_CURRENT_NORMAL, after[pass]);
        glGetFloatv(GL_CURRENT_COLOR, after[pass] + 4);
    }
    glDeleteLists(40, 1);
    return memcmp(buf, buf2, sizeof buf) == 0 && memcmp(after[0], after[1], sizeof after[0]) == 0;
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, W)) return 2;
    ortho();

    /* compile does not execute; compile-and-execute does; both replay */
    glNewList(1, GL_COMPILE);
    glTranslatef(1, 0, 0);
    GLint idx, mode;
    glGetIntegerv(GL_LIST_INDEX, &idx);   /* queries run immediately */
    glGetIntegerv(GL_LIST_MODE, &mode);
    glEndList();
    CHECK(idx == 1 && mode == GL_COMPILE, "LIST_INDEX %d LIST_MODE 0x%x", idx, mode);
    CHECK(tx() == 0, "GL_COMPILE executed");
    glCallList(1);
    CHECK(tx() == 1, "replay");
    glNewList(2, GL_COMPILE_AND_EXECUTE);
    glTranslatef(2, 0, 0);
    glEndList();
    CHECK(tx() == 3, "GL_COMPILE_AND_EXECUTE");
    glCallList(2);
    CHECK(tx() == 5, "replay 2");
    CHECK(glIsList(1) && glIsList(2) && !glIsList(3), "glIsList");
    glLoadIdentity();

    /* nesting: a chain of 70 lists; calls deeper than 64 are ignored */
    GLint max = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &max);
    CHECK(max >= 64, "MAX_LIST_NESTING %d", max);
    GLuint chain = glGenLists(70);
    CHECK(chain != 0, "glGenLists");
    for (int i = 0; i < 70; i++) {
        glNewList(chain + (GLuint)i, GL_COMPILE);
        glTranslatef(1, 0, 0);
        if (i + 1 < 70) glCallList(chain + (GLuint)i + 1);
        glEndList();
    }
    glCallList(chain);
    CHECK(tx() == max, "nesting depth: translated %g, max %d", tx(), max);
    glLoadIdentity();

    /* glCallLists, every type, with the list base */
    GLuint base = glGenLists(300);
    for (int i = 0; i < 300; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        glTranslated(i, 0, 0);
        glEndList();
    }
    glListBase(base);
    const GLbyte b[3] = { 1, 2, 3 };
    const GLubyte ub[3] = { 1, 2, 250 };
    const GLshort s[3] = { 1, 2, 299 };
    const GLushort us[3] = { 1, 2, 3 };
    const GLint in[3] = { 1, 2, 3 };
    const GLuint ui[3] = { 1, 2, 3 };
    const GLfloat f[3] = { 1, 2, 3 };
    const GLubyte two[6] = { 0, 1, 0, 2, 1, 3 };        /* 1, 2, 259 */
    const GLubyte three[6] = { 0, 0, 1, 0, 1, 2 };      /* 1, 258 */
    const GLubyte four[8] = { 0, 0, 0, 5, 0, 0, 1, 0 }; /* 5, 256 */
    struct { GLenum type; const void *p; int n; double sum; } cl[] = {
        { GL_BYTE, b, 3, 6 }, { GL_UNSIGNED_BYTE, ub, 3, 253 }, { GL_SHORT, s, 3, 302 },
        { GL_UNSIGNED_SHORT, us, 3, 6 }, { GL_INT, in, 3, 6 }, { GL_UNSIGNED_INT, ui, 3, 6 },
        { GL_FLOAT, f, 3, 6 }, { GL_2_BYTES, two, 3, 262 }, { GL_3_BYTES, three, 2, 259 }, { GL_4_BYTES, four, 2, 261 },
    };
    for (unsigned i = 0; i < sizeof cl / sizeof cl[0]; i++) {
        glLoadIdentity();
        glCallLists(cl[i].n, cl[i].type, cl[i].p);
        CHECK(tx() == cl[i].sum, "glCallLists type 0x%x: %g, expected %g", cl[i].type, tx(), cl[i].sum);
    }
    /* a compiled glCallLists applies the base in force when it runs */
    glNewList(400, GL_COMPILE);
    glCallLists(3, GL_INT, in);
    glEndList();
    glListBase(base + 10);
    glLoadIdentity();
    glCallList(400);
    CHECK(tx() == 36, "the base at execution: %g", tx());
    glListBase(0);
    glLoadIdentity();

    /* lists that change state, and push/pop inside them */
    glNewList(3, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_DEPTH_TEST);
    glPopAttrib();
    float amb[4] = { 0.25f, 0.5f, 0.75f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glColor3f(0.1f, 0.2f, 0.3f);
    glEndList();
    CHECK(!glIsEnabled(GL_LIGHTING), "compiled, not executed");
    glCallList(3);
    GLfloat got[4];
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
    GLint sm;
    glGetIntegerv(GL_SHADE_MODEL, &sm);
    CHECK(glIsEnabled(GL_LIGHTING) && !glIsEnabled(GL_DEPTH_TEST) && sm == GL_FLAT && got[1] == 0.5f, "state from a list");
    glGetFloatv(GL_CURRENT_COLOR, got);
    CHECK(got[0] == 0.1f && got[2] == 0.3f, "current colour from a list");
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);

    /* errors of compiled commands arise when the list runs */
    glNewList(4, GL_COMPILE);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    glCallList(4);
    CHECK_ERROR(GL_INVALID_VALUE);

    /* commands that are not compiled execute at once */
    glNewList(5, GL_COMPILE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEndList();
    GLint al;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &al);
    CHECK(al == 2 && glIsEnabled(GL_VERTEX_ARRAY), "immediate commands during compile");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* an attribute the list never sets takes the current value at replay */
    glNewList(6, GL_COMPILE);
    quad(0, 0, 4, 4);
    glEndList();
    glColor3f(1, 0, 0);
    glCallList(6);
    CHECK(px(1, 1)[0] == 255 && px(1, 1)[2] == 0, "red at replay");
    glColor3f(0, 0, 1);
    glCallList(6);
    CHECK(px(1, 1)[0] == 0 && px(1, 1)[2] == 255, "blue at replay");

    /* glMaterial between vertices inside a list: the same pixels as immediate */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float red[4] = { 1, 0, 0, 1 }, green[4] = { 0, 1, 0, 1 };
    glNewList(7, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(2, 2); glVertex2f(14, 2); glVertex2f(2, 14);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glVertex2f(16, 16); glVertex2f(30, 16); glVertex2f(16, 30);
    glEnd();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(7);
    memcpy(buf2, buf, sizeof buf);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(2, 2); glVertex2f(14, 2); glVertex2f(2, 14);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glVertex2f(16, 16); glVertex2f(30, 16); glVertex2f(16, 30);
    glEnd();
    CHECK(memcmp(buf, buf2, sizeof buf) == 0 && px(4, 4)[0] > 100 && px(18, 18)[1] > 100, "glMaterial in a list");
    /* colour material with colours inside a list's glBegin/glEnd */
    glEnable(GL_COLOR_MATERIAL);
    glNewList(8, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(2, 2); glVertex2f(14, 2);
    glColor3f(0, 1, 1); glVertex2f(2, 14);
    glEnd();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(8);
    memcpy(buf2, buf, sizeof buf);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(2, 2); glVertex2f(14, 2);
    glColor3f(0, 1, 1); glVertex2f(2, 14);
    glEnd();
    CHECK(memcmp(buf, buf2, sizeof buf) == 0, "colour material in a list");
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    /* consecutive glBegin/glEnd pairs, drawn as one draw: small, and
     * large enough (9 * 1026 vertices of strips) for every thread */
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0f0f);
    glPointSize(3);
    CHECK(joined_same(4, 6), "consecutive primitives in a list, colour material");
    glDisable(GL_COLOR_MATERIAL);
    CHECK(joined_same(4, 6), "consecutive primitives in a list");
    glShadeModel(GL_FLAT);
    CHECK(joined_same(9, 512), "consecutive primitives in a list, 9234 vertices, flat");
    glShadeModel(GL_SMOOTH);
    CHECK(joined_same(9, 512), "consecutive primitives in a list, 9234 vertices");
    unsigned long lit = 0;
    for (int i = 0; i < W * W; i++) lit += buf[4 * i + 1] > 0;
    CHECK(lit > W * W / 2, "the joined primitives drew: %lu pixels", lit);
    glPointSize(1);
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_LIGHTING);

    /* glBegin in one list, vertices in a second, glEnd in a third */
    glNewList(9, GL_COMPILE); glColor3f(1, 1, 1); glBegin(GL_TRIANGLES); glEndList();
    glNewList(10, GL_COMPILE); glVertex2f(20, 2); glVertex2f(30, 2); glEndList();
    glNewList(11, GL_COMPILE); glVertex2f(20, 12); glEnd(); glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(9); glCallList(10); glCallList(11);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(px(22, 4)[0] == 255, "a triangle from three lists");

    /* a list replaced while being compiled keeps the old one until glEndList */
    glNewList(6, GL_COMPILE);
    glCallList(6); /* recorded: calls whatever list 6 is when it runs */
    glDeleteLists(6, 1);
    CHECK(!glIsList(6), "deleted while a new list 6 compiles");
    glEndList();
    CHECK(glIsList(6), "list 6 after glEndList");
    glCallList(6); /* calls itself to the nesting limit, then stops */
    CHECK_ERROR(GL_NO_ERROR);
    /* a list whose callee is deleted: the call does nothing */
    glNewList(12, GL_COMPILE); glCallList(13); glEndList();
    glNewList(13, GL_COMPILE); glTranslatef(5, 0, 0); glEndList();
    glLoadIdentity();
    glCallList(12);
    CHECK(tx() == 5, "callee runs");
    glDeleteLists(13, 1);
    glCallList(12);
    CHECK(tx() == 5, "deleted callee does nothing");

    /* shared lists */
    OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, c);
    CHECK(c2 != NULL, "shared context");
    OSMesaMakeCurrent(c2, buf2, GL_UNSIGNED_BYTE, W, W);
    CHECK(glIsList(12) && glIsList(1), "lists shared");
    glDeleteLists(12, 1);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, W);
    CHECK(!glIsList(12), "deleted through the other context");
    OSMesaDestroyContext(c2);
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, W);
    CHECK(glIsList(1), "lists outlive the sharing context");

    /* errors */
    glNewList(0, GL_COMPILE); CHECK_ERROR(GL_INVALID_VALUE);
    glNewList(20, GL_FRONT); CHECK_ERROR(GL_INVALID_ENUM);
    glEndList(); CHECK_ERROR(GL_INVALID_OPERATION);
    glNewList(20, GL_COMPILE);
    glNewList(21, GL_COMPILE); CHECK_ERROR(GL_INVALID_OPERATION);
    glEndList();
    CHECK(glGenLists(-1) == 0, "glGenLists(-1)"); CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(glGenLists(0) == 0, "glGenLists(0)"); CHECK_ERROR(GL_NO_ERROR);
    glDeleteLists(1, -1); CHECK_ERROR(GL_INVALID_VALUE);
    glCallLists(-1, GL_INT, in); CHECK_ERROR(GL_INVALID_VALUE);
    glCallLists(1, GL_DOUBLE, in); CHECK_ERROR(GL_INVALID_ENUM);
    glBegin(GL_POINTS); glNewList(30, GL_COMPILE); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glNewList(31, GL_COMPILE); glColor3f(1, 1, 1); glEndList();
    glBegin(GL_POINTS); glCallList(31); glEnd(); CHECK_ERROR(GL_NO_ERROR); /* allowed inside */
    glBegin(GL_POINTS); glCallList(1); glEnd(); /* but the list's glTranslatef is not */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCallList(12345); CHECK_ERROR(GL_NO_ERROR);   /* no such list: nothing */
    glDeleteLists(1, 100000);
    CHECK(!glIsList(1) && !glIsList(300), "glDeleteLists of a range");

    /* Names by the hundred million (issue 8: resource limits): glGenLists
     * makes every name of its range a list, at once, and glDeleteLists
     * takes ranges out whole, however large. (Before, both went name by
     * name: a billion allocations, or a loop of 2^31.) */
    GLuint big = glGenLists(300000000);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(big != 0 && glIsList(big) && glIsList(big + 299999999u) && !glIsList(big + 300000000u),
          "glGenLists(300000000): %u, its last name %d, the next %d", big, glIsList(big + 299999999u),
          glIsList(big + 300000000u));
    glDeleteLists(big + 10, 100);
    CHECK(glIsList(big + 9) && !glIsList(big + 10) && !glIsList(big + 109) && glIsList(big + 110),
          "a hole deleted in the middle of a reserved range");
    glNewList(big + 50, GL_COMPILE); glTranslatef(1, 0, 0); glEndList(); /* a list in the hole */
    glNewList(big + 5, GL_COMPILE); glTranslatef(2, 0, 0); glEndList(); /* one in the reserved names */
    CHECK(glIsList(big + 50) && glIsList(big + 5), "lists compiled into the hole and the reserved range");
    GLuint after = glGenLists(1000);
    CHECK(after >= big + 300000000u || after + 1000 <= big, "glGenLists after: %u (big %u)", after, big);
    GLuint small = glGenLists(20); /* 0x7fffffff more still fit below 2^32 with the rest */
    GLuint huge1 = glGenLists(0x7fffffff), huge2 = glGenLists(0x7fffffff);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(small != 0 && huge1 != 0 && huge2 == 0, "2^31 - 1 names fit once more, not twice: %u %u", huge1, huge2);
    glDeleteLists(1, 0x7fffffff);
    glDeleteLists(0x80000000u, 0x7fffffff);
    glDeleteLists(0xffffffffu, 1);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(!glIsList(big) && !glIsList(big + 5) && !glIsList(big + 50) && !glIsList(after) && !glIsList(huge1),
          "every name deleted");
    CHECK(glGenLists(0x7fffffff) != 0, "the names free again");
    glDeleteLists(1, 0x7fffffff);
    glDeleteLists(0x80000000u, 0x7fffffff);

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_lists");
}
