/* test_attrib.c: glPushAttrib/glPopAttrib restore exactly the groups named
 * in the mask (6.1.14, table 6.x "attribute" column), and nothing else. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <GL/glext.h>

static float light_value(GLenum light, GLenum pname)
{
    GLfloat v[4] = { -1, -1, -1, -1 };
    glGetLightfv(light, pname, v);
    return v[0];
}

static float get1(GLenum pname)
{
    GLfloat v[16] = { -1 };
    glGetFloatv(pname, v);
    return v[0];
}

/* Put every piece of state the groups hold into a recognisable "B" state. */
static void change_everything(void)
{
    float red[4] = { 1, 0, 0, 1 }, half[4] = { 0.5f, 0.5f, 0.5f, 0.5f };
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT3); glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL); glEnable(GL_COLOR_MATERIAL); glEnable(GL_SCISSOR_TEST);
    glLightfv(GL_LIGHT3, GL_DIFFUSE, red);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 45);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, half);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glColorMaterial(GL_BACK, GL_EMISSION);
    glMaterialf(GL_FRONT, GL_SHININESS, 77);
    glShadeModel(GL_FLAT);
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glNormal3f(1, 0, 0);
    glRasterPos2f(0.5f, 0.5f);
    glMatrixMode(GL_PROJECTION);
    glViewport(1, 2, 3, 4);
    glDepthRange(0.25, 0.75);
    glScissor(5, 6, 7, 8);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClearDepth(0.5);
    glClearStencil(3);
}

static void expect_defaults_for(GLbitfield groups)
{
    if (groups & GL_LIGHTING_BIT) {
        CHECK(light_value(GL_LIGHT3, GL_DIFFUSE) == 0, "light diffuse restored");
        CHECK(light_value(GL_LIGHT3, GL_SPOT_CUTOFF) == 180, "spot cutoff restored");
        CHECK(get1(GL_LIGHT_MODEL_AMBIENT) == 0.2f, "model ambient restored");
        CHECK(get1(GL_LIGHT_MODEL_TWO_SIDE) == 0, "two side restored");
        CHECK(get1(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK, "colour material face restored");
        CHECK(get1(GL_SHADE_MODEL) == GL_SMOOTH, "shade model restored");
        GLfloat s; glGetMaterialfv(GL_FRONT, GL_SHININESS, &s);
        CHECK(s == 0, "shininess restored");
    }
    if (groups & (GL_LIGHTING_BIT | GL_ENABLE_BIT)) {
        CHECK(!glIsEnabled(GL_LIGHTING), "lighting enable restored");
        CHECK(!glIsEnabled(GL_LIGHT3), "light enable restored");
        CHECK(!glIsEnabled(GL_COLOR_MATERIAL), "colour material enable restored");
    }
    if (groups & (GL_TRANSFORM_BIT | GL_ENABLE_BIT)) {
        CHECK(!glIsEnabled(GL_NORMALIZE), "normalize restored");
        CHECK(!glIsEnabled(GL_RESCALE_NORMAL), "rescale restored");
    }
    if (groups & (GL_SCISSOR_BIT | GL_ENABLE_BIT))
        CHECK(!glIsEnabled(GL_SCISSOR_TEST), "scissor enable restored");
    if (groups & GL_TRANSFORM_BIT)
        CHECK(get1(GL_MATRIX_MODE) == GL_MODELVIEW, "matrix mode restored");
    if (groups & GL_CURRENT_BIT) {
        CHECK(get1(GL_CURRENT_COLOR) == 1, "current colour restored");
        GLfloat n[3]; glGetFloatv(GL_CURRENT_NORMAL, n);
        CHECK(n[0] == 0 && n[2] == 1, "current normal restored");
        CHECK(get1(GL_CURRENT_RASTER_POSITION) == 0, "raster position restored");
    }
    if (groups & GL_VIEWPORT_BIT) {
        CHECK(get1(GL_VIEWPORT) == 0 && get1(GL_DEPTH_RANGE) == 0, "viewport restored");
    }
    if (groups & GL_SCISSOR_BIT)
        CHECK(get1(GL_SCISSOR_BOX) == 0, "scissor box restored");
    if (groups & GL_COLOR_BUFFER_BIT)
        CHECK(get1(GL_COLOR_CLEAR_VALUE) == 0, "clear colour restored");
    if (groups & GL_DEPTH_BUFFER_BIT)
        CHECK(get1(GL_DEPTH_CLEAR_VALUE) == 1, "clear depth restored");
    if (groups & GL_STENCIL_BUFFER_BIT)
        CHECK(get1(GL_STENCIL_CLEAR_VALUE) == 0, "clear stencil restored");
}

static void expect_changed_for(GLbitfield kept)
{
    /* groups not in the pop's mask keep the "B" state */
    if (!(kept & GL_LIGHTING_BIT)) CHECK(light_value(GL_LIGHT3, GL_DIFFUSE) == 1, "light diffuse kept");
    if (!(kept & (GL_LIGHTING_BIT | GL_ENABLE_BIT))) CHECK(glIsEnabled(GL_LIGHTING), "lighting kept");
    if (!(kept & GL_CURRENT_BIT)) CHECK(get1(GL_CURRENT_COLOR) == 0.25f, "colour kept");
    if (!(kept & GL_TRANSFORM_BIT)) CHECK(get1(GL_MATRIX_MODE) == GL_PROJECTION, "matrix mode kept");
    if (!(kept & GL_VIEWPORT_BIT)) CHECK(get1(GL_VIEWPORT) == 1, "viewport kept");
    if (!(kept & GL_COLOR_BUFFER_BIT)) CHECK(get1(GL_COLOR_CLEAR_VALUE) == 0.1f, "clear colour kept");
}

int main(void)
{
    OSMesaContext c = fixture_begin(16, 8);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    static const GLbitfield masks[] = {
        GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_CURRENT_BIT, GL_TRANSFORM_BIT, GL_VIEWPORT_BIT,
        GL_SCISSOR_BIT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT,
        GL_LIGHTING_BIT | GL_CURRENT_BIT, GL_ALL_ATTRIB_BITS,
    };
    for (unsigned i = 0; i < sizeof masks / sizeof masks[0]; i++) {
        glViewport(0, 0, 0, 0); /* make the "A" state's viewport recognisable */
        glScissor(0, 0, 0, 0);
        glPushAttrib(masks[i]);
        GLint d; glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &d);
        CHECK_EQ_INT(d, 1);
        change_everything();
        glPopAttrib();
        CHECK_ERROR(GL_NO_ERROR);
        expect_defaults_for(masks[i]);
        expect_changed_for(masks[i]);
        /* back to the defaults for the next round */
        glPushAttrib(GL_ALL_ATTRIB_BITS);
        glPopAttrib();
        OSMesaDestroyContext(c);
        c = fixture_begin(16, 8);
    }

    /* nesting: each level restores its own state */
    glShadeModel(GL_FLAT);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_SMOOTH);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    glPopAttrib();
    CHECK(get1(GL_SHADE_MODEL) == GL_SMOOTH, "inner pop");
    glPopAttrib();
    CHECK(get1(GL_SHADE_MODEL) == GL_FLAT, "outer pop");

    /* the matrix stacks are not attribute state */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glTranslatef(1, 2, 3);
    glPopAttrib();
    GLfloat m[16]; glGetFloatv(GL_MODELVIEW_MATRIX, m);
    CHECK(m[12] == 1 && m[13] == 2 && m[14] == 3, "modelview untouched by glPopAttrib");

    /* a pop that turns COLOR_MATERIAL back on makes the tracked material
     * the current colour, even though the colour itself was not popped */
    glColorMaterial(GL_FRONT, GL_AMBIENT);
    glEnable(GL_COLOR_MATERIAL);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.125f, 0.25f, 0.5f);
    glPopAttrib();
    GLfloat ma[4]; glGetMaterialfv(GL_FRONT, GL_AMBIENT, ma);
    CHECK(ma[0] == 0.125f && ma[2] == 0.5f, "tracking resumes after pop: %g %g", ma[0], ma[2]);
    glDisable(GL_COLOR_MATERIAL);

    /* a light restored by glPopAttrib lights with its restored values */
    glLoadIdentity();
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);
    glRasterPos3f(0, 0, 0);
    GLfloat before[4]; glGetFloatv(GL_CURRENT_RASTER_COLOR, before);
    glPushAttrib(GL_LIGHTING_BIT);
    float blue[4] = { 0, 0, 1, 1 };
    glLightfv(GL_LIGHT0, GL_DIFFUSE, blue);
    glPopAttrib();
    glRasterPos3f(0, 0, 0);
    GLfloat after[4]; glGetFloatv(GL_CURRENT_RASTER_COLOR, after);
    CHECK(before[0] == after[0] && before[2] == after[2], "lighting after pop %g %g", before[0], after[0]);
    CHECK_ERROR(GL_NO_ERROR);

    fixture_end(c);
    return check_finish("test_attrib");
}
