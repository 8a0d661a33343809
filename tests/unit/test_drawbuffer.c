/* test_drawbuffer.c: glDrawBuffer and glReadBuffer (4.2.1, 4.3.2) on a
 * single-buffered OSMesa context. The double-buffered cases (BACK as the
 * default, FRONT_AND_BACK) are in tests/glx/test_glx.c. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <string.h>

static GLint get_enum(GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
}

int main(void)
{
    OSMesaContext c = fixture_begin(16, 0);
    CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), GL_FRONT); /* no back buffer */
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_FRONT);

    /* errors change nothing */
    static const GLenum absent[] = { GL_BACK, GL_BACK_LEFT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_RIGHT, GL_AUX0, GL_AUX3 };
    for (unsigned i = 0; i < sizeof absent / sizeof absent[0]; i++) {
        glDrawBuffer(absent[i]);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glReadBuffer(absent[i]);
        CHECK_ERROR(GL_INVALID_OPERATION);
    }
    glDrawBuffer(GL_TEXTURE_2D);
    CHECK_ERROR(GL_INVALID_ENUM);
    glDrawBuffer(GL_AUX3 + 1); /* past the GL_AUXi the headers name: no buffer (found by the differential run) */
    CHECK_ERROR(GL_INVALID_ENUM);
    glReadBuffer(GL_AUX3 + 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* ARB_framebuffer_object's 4.3.2: NONE and FRONT_AND_BACK (the front
     * left buffer) are read buffers of framebuffer 0; reading colour from
     * NONE is INVALID_OPERATION, depth still reads */
    glReadBuffer(GL_FRONT_AND_BACK);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_FRONT_AND_BACK);
    {
        GLubyte px[4] = { 7, 7, 7, 7 };
        static const unsigned char known[4] = { 0x44, 0x33, 0x22, 0x11 };
        memcpy(fixture_buffer, known, 4); /* pixel (0, 0): OSMesa's rows are y up */
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK_ERROR(GL_NO_ERROR);
        CHECK(px[0] == 0x44 && px[3] == 0x11, "FRONT_AND_BACK read %d %d %d %d", px[0], px[1], px[2], px[3]);
        glReadBuffer(GL_NONE);
        CHECK_ERROR(GL_NO_ERROR);
        CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_NONE);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glCopyPixels(0, 0, 1, 1, GL_COLOR);
        CHECK_ERROR(GL_INVALID_OPERATION);
        GLfloat z = -1;
        glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
        CHECK_ERROR(GL_NO_ERROR);
        CHECK(z >= 0 && z <= 1, "depth read with READ_BUFFER NONE: %g", z);
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 2, 2, 0);
        CHECK_ERROR(GL_INVALID_OPERATION);
        GLint w = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
        CHECK_EQ_INT(w, 0); /* nothing made */
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glDeleteTextures(1, &t);
        glReadBuffer(GL_FRONT);
    }
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), GL_FRONT);
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_FRONT);

    /* the names of the front buffer are accepted; FRONT_AND_BACK draws to
     * the buffers that exist */
    static const GLenum front[] = { GL_FRONT_LEFT, GL_LEFT, GL_FRONT_AND_BACK, GL_FRONT };
    for (unsigned i = 0; i < sizeof front / sizeof front[0]; i++) {
        glDrawBuffer(front[i]);
        CHECK_ERROR(GL_NO_ERROR);
        CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), front[i]);
        glClearColor(0.2f * (float)i, 0.5f, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        CHECK(fixture_buffer[0] == (unsigned char)(0.2f * (float)i * 255 + 0.5f), "draws: %u", fixture_buffer[0]);
    }

    /* NONE: colour is discarded, the depth buffer is still written */
    glClearColor(0, 0, 0, 1);
    glClearDepth(1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    CHECK_ERROR(GL_NO_ERROR);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    glRectf(-1, -1, 1, 1); /* z = 0: window depth 0.5 */
    int untouched = 1;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            untouched &= fixture_buffer[(y * 64 + x) * 4] == 0;
    CHECK(untouched, "nothing drawn with GL_NONE");
    GLfloat z = 0;
    glReadPixels(10, 10, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    CHECK_NEAR(z, 0.5, 1e-4);
    GLubyte px[4] = { 9, 9, 9, 9 };
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); /* reads still come from FRONT */
    CHECK(px[0] == 0 && px[3] == 255, "%u %u", px[0], px[3]);
    glDisable(GL_DEPTH_TEST);

    /* COLOR_BUFFER_BIT holds DRAW_BUFFER, PIXEL_MODE_BIT READ_BUFFER */
    glDrawBuffer(GL_FRONT);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_NONE);
    glPopAttrib();
    CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), GL_FRONT);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glReadBuffer(GL_LEFT);
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_LEFT);
    glPopAttrib();
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_FRONT);
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK(fixture_buffer[0] == 0, "after the pop, drawing reaches the front again");

    /* both are compiled into display lists */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_LEFT);
    glEndList();
    CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), GL_FRONT);
    glCallList(list);
    CHECK_EQ_INT(get_enum(GL_DRAW_BUFFER), GL_NONE);
    CHECK_EQ_INT(get_enum(GL_READ_BUFFER), GL_LEFT);
    CHECK_ERROR(GL_NO_ERROR);

    fixture_end(c);
    return check_finish("test_drawbuffer");
}
