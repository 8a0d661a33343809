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

    /* the groups issues 3 and 4 added: each restored by its bit alone */
    struct { GLbitfield bit; const char *name; } groups[] = {
        { GL_POLYGON_BIT, "POLYGON" }, { GL_LINE_BIT, "LINE" }, { GL_POINT_BIT, "POINT" },
        { GL_DEPTH_BUFFER_BIT, "DEPTH_BUFFER" }, { GL_COLOR_BUFFER_BIT, "COLOR_BUFFER" },
        { GL_HINT_BIT, "HINT" }, { GL_LIST_BIT, "LIST" }, { GL_PIXEL_MODE_BIT, "PIXEL_MODE" },
        { GL_EVAL_BIT, "EVAL" }, { GL_FOG_BIT, "FOG" }, { GL_TRANSFORM_BIT, "TRANSFORM" },
    };
    for (unsigned g = 0; g < sizeof groups / sizeof groups[0]; g++) {
        glPushAttrib(groups[g].bit);
        glCullFace(GL_FRONT); glFrontFace(GL_CW); glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glPolygonOffset(1, 2); glEnable(GL_CULL_FACE); glEnable(GL_POLYGON_OFFSET_FILL);
        glLineWidth(3); glLineStipple(2, 0x0f0f); glEnable(GL_LINE_STIPPLE);
        glPointSize(4);
        glDepthFunc(GL_GEQUAL); glDepthMask(GL_FALSE); glEnable(GL_DEPTH_TEST); glClearDepth(0.25);
        glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE); glClearColor(1, 0, 1, 0);
        glHint(GL_FOG_HINT, GL_NICEST);
        glListBase(77);
        glPixelZoom(2, 2); glPixelTransferf(GL_RED_SCALE, 3); glPixelTransferi(GL_MAP_COLOR, 1);
        glEnable(GL_MAP2_VERTEX_4); glMapGrid1f(5, 0, 2);
        glEnable(GL_COLOR_SUM);
        GLdouble plane[4] = { 1, 2, 3, 4 };
        glClipPlane(GL_CLIP_PLANE3, plane); glEnable(GL_CLIP_PLANE3);
        glPopAttrib();
        GLint iv[4]; GLfloat fv[4]; GLboolean bv[4];
        GLbitfield b = groups[g].bit;
        glGetIntegerv(GL_CULL_FACE_MODE, iv);
        CHECK((iv[0] == GL_BACK) == !!(b & GL_POLYGON_BIT), "%s: cull face mode", groups[g].name);
        glGetIntegerv(GL_POLYGON_MODE, iv);
        CHECK((iv[0] == GL_FILL) == !!(b & GL_POLYGON_BIT), "%s: polygon mode", groups[g].name);
        CHECK(glIsEnabled(GL_CULL_FACE) == !(b & GL_POLYGON_BIT), "%s: cull enable", groups[g].name);
        glGetFloatv(GL_LINE_WIDTH, fv);
        CHECK((fv[0] == 1) == !!(b & GL_LINE_BIT), "%s: line width", groups[g].name);
        CHECK(glIsEnabled(GL_LINE_STIPPLE) == !(b & GL_LINE_BIT), "%s: stipple enable", groups[g].name);
        glGetFloatv(GL_POINT_SIZE, fv);
        CHECK((fv[0] == 1) == !!(b & GL_POINT_BIT), "%s: point size", groups[g].name);
        glGetIntegerv(GL_DEPTH_FUNC, iv);
        glGetBooleanv(GL_DEPTH_WRITEMASK, bv);
        CHECK((iv[0] == GL_LESS && bv[0]) == !!(b & GL_DEPTH_BUFFER_BIT), "%s: depth", groups[g].name);
        glGetBooleanv(GL_COLOR_WRITEMASK, bv);
        CHECK((bv[0] == GL_TRUE) == !!(b & GL_COLOR_BUFFER_BIT), "%s: colour mask", groups[g].name);
        glGetIntegerv(GL_FOG_HINT, iv);
        CHECK((iv[0] == GL_DONT_CARE) == !!(b & GL_HINT_BIT), "%s: hint", groups[g].name);
        glGetIntegerv(GL_LIST_BASE, iv);
        CHECK((iv[0] == 0) == !!(b & GL_LIST_BIT), "%s: list base", groups[g].name);
        glGetFloatv(GL_ZOOM_X, fv);
        GLboolean mc; glGetBooleanv(GL_MAP_COLOR, &mc);
        CHECK((fv[0] == 1 && !mc) == !!(b & GL_PIXEL_MODE_BIT), "%s: pixel mode", groups[g].name);
        glGetIntegerv(GL_MAP1_GRID_SEGMENTS, iv);
        CHECK((iv[0] == 1 && !glIsEnabled(GL_MAP2_VERTEX_4)) == !!(b & GL_EVAL_BIT), "%s: eval", groups[g].name);
        CHECK(glIsEnabled(GL_COLOR_SUM) == !(b & GL_FOG_BIT), "%s: colour sum", groups[g].name);
        GLdouble eq[4]; glGetClipPlane(GL_CLIP_PLANE3, eq);
        CHECK((eq[0] == 0 && !glIsEnabled(GL_CLIP_PLANE3)) == !!(b & GL_TRANSFORM_BIT), "%s: clip plane", groups[g].name);
        CHECK_ERROR(GL_NO_ERROR);
        /* back to the defaults */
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
