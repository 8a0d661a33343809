/* test_departures.c: ilumina's side of each case where the differential
 * run (tests/fuzz/diff_calls.c) found Mesa departing from the GL 2.1
 * specification. Each check is the specification's answer, written from
 * its text (docs/mesa-differences.md has the table); the differential run
 * only shows that the two implementations differ. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glext.h>

static void current_texcoord(GLfloat t[4])
{
    t[0] = t[1] = t[2] = t[3] = -7.0f;
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
}

static int same4(const GLfloat *a, float x, float y, float z, float w)
{
    return a[0] == x && a[1] == y && a[2] == z && a[3] == w;
}

int main(void)
{
    OSMesaContext c = fixture_begin(16, 0);
    GLfloat t[4];

    /* 2.7: TexCoord1 sets (s, 0, 0, 1), whatever came before it, inside
     * glBegin/glEnd or after */
    glTexCoord3f(5, 6, 7);
    glTexCoord1f(2);
    current_texcoord(t);
    CHECK(same4(t, 2, 0, 0, 1), "glTexCoord1 after glTexCoord3: %g %g %g %g", t[0], t[1], t[2], t[3]);
    glBegin(GL_POINTS);
    glTexCoord3f(5, 6, 7);
    glTexCoord1f(3);
    glEnd();
    current_texcoord(t);
    CHECK(same4(t, 3, 0, 0, 1), "inside glBegin/glEnd: %g %g %g %g", t[0], t[1], t[2], t[3]);
    glTexCoord3f(5, 6, 7);
    glTexCoord1f(2);
    current_texcoord(t);
    CHECK(same4(t, 2, 0, 0, 1), "after glBegin/glEnd: %g %g %g %g", t[0], t[1], t[2], t[3]);
    glMultiTexCoord4f(GL_TEXTURE0, 1, 2, 3, 4);
    glMultiTexCoord2f(GL_TEXTURE0, 8, 9);
    current_texcoord(t);
    CHECK(same4(t, 8, 9, 0, 1), "glMultiTexCoord2 after glMultiTexCoord4: %g %g %g %g", t[0], t[1], t[2], t[3]);

    /* glMultiTexCoord with a target that names no unit (past the two
     * units, or no unit at all) is rejected and writes no unit */
    glMultiTexCoord4f(GL_TEXTURE0 + 8, 1, 1, 1, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMultiTexCoord4f(GL_LIGHTING, 1, 1, 1, 1); /* Mesa writes unit (target & 7) */
    CHECK_ERROR(GL_INVALID_ENUM);
    current_texcoord(t);
    CHECK(same4(t, 8, 9, 0, 1), "a rejected glMultiTexCoord wrote: %g %g %g %g", t[0], t[1], t[2], t[3]);

    /* 5.1: the values a map evaluates do not update the current ones */
    static const GLfloat points[2][4] = { { 10, 20, 30, 1 }, { 40, 50, 60, 1 } };
    glMap1f(GL_MAP1_TEXTURE_COORD_4, 0, 1, 4, 2, &points[0][0]);
    glEnable(GL_MAP1_TEXTURE_COORD_4);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glColor3f(0.5f, 0.5f, 0.5f); /* an attribute call after it (where Mesa's leak shows) */
    CHECK_ERROR(GL_NO_ERROR);
    current_texcoord(t);
    CHECK(same4(t, 8, 9, 0, 1), "glEvalCoord updated the current coordinates: %g %g %g %g", t[0], t[1], t[2], t[3]);
    glDisable(GL_MAP1_TEXTURE_COORD_4);

    /* 6.1.2: glIsEnabled of a value that is no capability */
    CHECK(glIsEnabled(GL_SAMPLE_COVERAGE_INVERT) == GL_FALSE, "glIsEnabled");
    CHECK_ERROR(GL_INVALID_ENUM);
    glEnable(GL_SAMPLE_COVERAGE_INVERT); /* nor in glEnable (Mesa enables it) */
    CHECK_ERROR(GL_INVALID_ENUM);

    /* 2.11.2: four matrix modes (with the imaging subset's colour matrix) */
    glMatrixMode(GL_TEXTURE1);
    CHECK_ERROR(GL_INVALID_ENUM);
    GLint mode = 0;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    CHECK_EQ_INT(mode, GL_MODELVIEW);

    /* 2.6.1: the ten primitives; 10 to 13 (GL 3.2's adjacency) and 14
     * (GL 4.0's patches) are none */
    for (GLenum m = GL_POLYGON + 1; m <= GL_POLYGON + 6; m++) {
        glBegin(m);
        CHECK_ERROR(GL_INVALID_ENUM);
        glEnd();
        CHECK_ERROR(GL_INVALID_OPERATION); /* no glBegin took */
        glDrawArrays(m, 0, 0);
        CHECK_ERROR(GL_INVALID_ENUM);
    }

    /* 5.4: calling a list that is not defined does nothing, 0 included */
    glCallList(0);
    CHECK_ERROR(GL_NO_ERROR);

    /* 3.8.13: a name that is no texture; a generated name is none until
     * it is first bound (3.8.12, glIsTexture) */
    GLuint names[2] = { 0, 0 };
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    CHECK(glIsTexture(names[0]) && !glIsTexture(names[1]), "glIsTexture");
    GLboolean resident[2] = { 7, 7 };
    CHECK(glAreTexturesResident(2, names, resident) == GL_FALSE, "glAreTexturesResident");
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(resident[0] == 7 && resident[1] == 7, "a rejected glAreTexturesResident wrote");
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(2, names);

    /* glMaterial's scalar forms take GL_SHININESS only */
    glMaterialf(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.25f);
    CHECK_ERROR(GL_INVALID_ENUM);

    /* 2.11.1: only the width and height are bounded; x and y are kept */
    glViewport(-1000000000, 2000000000, 4, 4);
    GLint vp[4] = { 0, 0, 0, 0 };
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[0] == -1000000000 && vp[1] == 2000000000 && vp[2] == 4 && vp[3] == 4, "viewport %d %d %d %d", vp[0],
          vp[1], vp[2], vp[3]);
    glViewport(0, 0, 16, 16);

    /* 2.13 and 2.14.6: with lighting off the raster colour is the current
     * colour, clamped to [0, 1] like every vertex colour */
    glColor4f(-0.5f, 2.0f, 0.25f, -1.0f);
    glRasterPos2f(0, 0);
    GLfloat rc[4] = { -7, -7, -7, -7 };
    glGetFloatv(GL_CURRENT_RASTER_COLOR, rc);
    CHECK(same4(rc, 0, 1, 0.25f, 0), "raster colour %g %g %g %g", rc[0], rc[1], rc[2], rc[3]);

    /* 2.13: a raster position with a NaN coordinate is not inside the
     * clip volume */
    glRasterPos2f(0.0f / 0.0f, 0);
    GLboolean valid = GL_TRUE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid == GL_FALSE, "a NaN raster position is valid");

    /* 4.2.1, 4.3.2: a buffer the context does not have; a source that is
     * no buffer */
    glDrawBuffer(GL_FRONT_RIGHT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(GL_FRONT_RIGHT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(GL_FRONT_AND_BACK);
    CHECK_ERROR(GL_INVALID_ENUM);

    /* EXT_vertex_array: a negative count is GL_INVALID_VALUE */
    static const GLboolean edges[4] = { 1, 1, 1, 1 };
    glEdgeFlagPointerEXT(0, -1, edges);
    CHECK_ERROR(GL_INVALID_VALUE);

    /* 6.1.20: glPopAttrib restores the groups its glPushAttrib saved,
     * whatever was pushed after them and popped since (stress's shadow
     * model found Mesa keeping the capability enabled here) */
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_DEPTH_TEST);
    glPushAttrib(GL_ENABLE_BIT);
    glPushAttrib(GL_LIGHTING_BIT);
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_DEPTH_TEST);
    glPopAttrib();
    CHECK(glIsEnabled(GL_ALPHA_TEST) && glIsEnabled(GL_DEPTH_TEST), "LIGHTING_BIT's pop changed the enables");
    glPopAttrib();
    CHECK(!glIsEnabled(GL_ALPHA_TEST) && !glIsEnabled(GL_DEPTH_TEST), "ENABLE_BIT's pop under a nested push kept: alpha %d depth %d",
          glIsEnabled(GL_ALPHA_TEST), glIsEnabled(GL_DEPTH_TEST));
    CHECK_ERROR(GL_NO_ERROR);

    fixture_end(c);
    return check_finish("departures");
}
