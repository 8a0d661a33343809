/* test_defaults.c: every initial value against the GL 2.1 state tables.
 *
 * The expected values below are transcribed from the spec's tables 6.5
 * (current values), 6.7 (transformation), 6.10-6.13 (lighting), 6.20-6.23
 * (pixel operations and framebuffer control). They are deliberately not
 * taken from the library's defaults.c. Where the reference pages disagree
 * with the spec (lights 1..7 diffuse/specular alpha), the spec wins. */
#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <GL/glext.h>
#include <string.h>

static void expect_floats(GLenum pname, int n, const float *want)
{
    GLfloat got[16];
    memset(got, 0xff, sizeof got);
    glGetFloatv(pname, got);
    for (int i = 0; i < n; i++)
        CHECK(got[i] == want[i], "pname 0x%x [%d]: %g, expected %g", pname, i, got[i], want[i]);
}

static void expect_int(GLenum pname, GLint want)
{
    GLint got = -12345;
    glGetIntegerv(pname, &got);
    CHECK(got == want, "pname 0x%x: %d, expected %d", pname, got, want);
}

static void expect_bool(GLenum pname, GLboolean want)
{
    GLboolean got = 99;
    glGetBooleanv(pname, &got);
    CHECK(got == want, "pname 0x%x: %d, expected %d", pname, got, want);
}

static void expect_light(GLenum light, GLenum pname, int n, const float *want)
{
    GLfloat got[4] = { -9, -9, -9, -9 };
    glGetLightfv(light, pname, got);
    for (int i = 0; i < n; i++)
        CHECK(got[i] == want[i], "light %d pname 0x%x [%d]: %g, expected %g",
              (int)(light - GL_LIGHT0), pname, i, got[i], want[i]);
}

static void expect_material(GLenum face, GLenum pname, int n, const float *want)
{
    GLfloat got[4] = { -9, -9, -9, -9 };
    glGetMaterialfv(face, pname, got);
    for (int i = 0; i < n; i++)
        CHECK(got[i] == want[i], "material 0x%x pname 0x%x [%d]: %g, expected %g", face, pname, i, got[i], want[i]);
}

int main(void)
{
    OSMesaContext c = fixture_begin(24, 8);
    const float zero4[4] = { 0, 0, 0, 0 }, black[4] = { 0, 0, 0, 1 }, white[4] = { 1, 1, 1, 1 };

    /* table 6.5: current values and associated data */
    expect_floats(GL_CURRENT_COLOR, 4, white);
    expect_floats(GL_CURRENT_SECONDARY_COLOR, 4, black);
    const float n001[3] = { 0, 0, 1 };
    expect_floats(GL_CURRENT_NORMAL, 3, n001);
    expect_floats(GL_CURRENT_RASTER_POSITION, 4, black); /* (0,0,0,1) */
    expect_floats(GL_CURRENT_RASTER_COLOR, 4, white);
    expect_floats(GL_CURRENT_RASTER_SECONDARY_COLOR, 4, black);
    const float zero1[1] = { 0 };
    expect_floats(GL_CURRENT_RASTER_DISTANCE, 1, zero1);
    expect_bool(GL_CURRENT_RASTER_POSITION_VALID, GL_TRUE);

    /* table 6.7: transformation state */
    expect_int(GL_MATRIX_MODE, GL_MODELVIEW);
    const float ident[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    expect_floats(GL_MODELVIEW_MATRIX, 16, ident);
    expect_floats(GL_PROJECTION_MATRIX, 16, ident);
    expect_int(GL_MODELVIEW_STACK_DEPTH, 1);
    expect_int(GL_PROJECTION_STACK_DEPTH, 1);
    expect_bool(GL_NORMALIZE, GL_FALSE);
    expect_bool(GL_RESCALE_NORMAL, GL_FALSE);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp); /* the window's size at the first bind */
    CHECK(vp[0] == 0 && vp[1] == 0 && vp[2] == 64 && vp[3] == 64, "viewport %d %d %d %d", vp[0], vp[1], vp[2], vp[3]);
    const float dr[2] = { 0, 1 };
    expect_floats(GL_DEPTH_RANGE, 2, dr);

    /* table 6.10, 6.11: lighting and materials */
    expect_bool(GL_LIGHTING, GL_FALSE);
    expect_bool(GL_COLOR_MATERIAL, GL_FALSE);
    expect_int(GL_COLOR_MATERIAL_PARAMETER, GL_AMBIENT_AND_DIFFUSE);
    expect_int(GL_COLOR_MATERIAL_FACE, GL_FRONT_AND_BACK);
    expect_int(GL_SHADE_MODEL, GL_SMOOTH);
    const float ga[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
    expect_floats(GL_LIGHT_MODEL_AMBIENT, 4, ga);
    expect_bool(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    expect_bool(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    expect_int(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    const float ma[4] = { 0.2f, 0.2f, 0.2f, 1.0f }, md[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    const float sh[1] = { 0 }, ci[3] = { 0, 1, 1 };
    for (int f = 0; f < 2; f++) {
        GLenum face = f ? GL_BACK : GL_FRONT;
        expect_material(face, GL_AMBIENT, 4, ma);
        expect_material(face, GL_DIFFUSE, 4, md);
        expect_material(face, GL_SPECULAR, 4, black);
        expect_material(face, GL_EMISSION, 4, black);
        expect_material(face, GL_SHININESS, 1, sh);
        expect_material(face, GL_COLOR_INDEXES, 3, ci);
    }

    /* table 6.12, 6.13: each light */
    GLint max_lights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    CHECK(max_lights >= 8, "GL_MAX_LIGHTS %d", max_lights);
    for (int i = 0; i < max_lights; i++) {
        GLenum l = GL_LIGHT0 + i;
        expect_light(l, GL_AMBIENT, 4, black);
        expect_light(l, GL_DIFFUSE, 4, i == 0 ? white : black);
        expect_light(l, GL_SPECULAR, 4, i == 0 ? white : black);
        const float pos[4] = { 0, 0, 1, 0 }, dir[3] = { 0, 0, -1 };
        expect_light(l, GL_POSITION, 4, pos);
        expect_light(l, GL_SPOT_DIRECTION, 3, dir);
        const float e0[1] = { 0 }, c180[1] = { 180 }, one[1] = { 1 };
        expect_light(l, GL_SPOT_EXPONENT, 1, e0);
        expect_light(l, GL_SPOT_CUTOFF, 1, c180);
        expect_light(l, GL_CONSTANT_ATTENUATION, 1, one);
        expect_light(l, GL_LINEAR_ATTENUATION, 1, e0);
        expect_light(l, GL_QUADRATIC_ATTENUATION, 1, e0);
        CHECK(glIsEnabled(l) == GL_FALSE, "light %d enabled", i);
    }

    /* table 6.20-6.23: scissor and clear values */
    expect_bool(GL_SCISSOR_TEST, GL_FALSE);
    GLint sb[4];
    glGetIntegerv(GL_SCISSOR_BOX, sb);
    CHECK(sb[0] == 0 && sb[1] == 0 && sb[2] == 64 && sb[3] == 64, "scissor box %d %d %d %d", sb[0], sb[1], sb[2], sb[3]);
    expect_floats(GL_COLOR_CLEAR_VALUE, 4, zero4);
    const float one1[1] = { 1 };
    expect_floats(GL_DEPTH_CLEAR_VALUE, 1, one1);
    expect_int(GL_STENCIL_CLEAR_VALUE, 0);

    /* implementation limits and framebuffer description */
    GLint v;
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &v); CHECK(v >= 32, "modelview depth %d", v);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &v); CHECK(v >= 2, "projection depth %d", v);
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &v); CHECK(v >= 16, "attrib depth %d", v);
    expect_int(GL_ATTRIB_STACK_DEPTH, 0);
    expect_int(GL_RED_BITS, 8); expect_int(GL_GREEN_BITS, 8);
    expect_int(GL_BLUE_BITS, 8); expect_int(GL_ALPHA_BITS, 8);
    expect_int(GL_DEPTH_BITS, 24); expect_int(GL_STENCIL_BITS, 8);
    expect_bool(GL_RGBA_MODE, GL_TRUE);
    expect_bool(GL_DOUBLEBUFFER, GL_FALSE);

    /* integer forms map colours linearly (6.1.2): 1.0 -> the largest int */
    GLint ci4[4];
    glGetIntegerv(GL_CURRENT_COLOR, ci4);
    CHECK(ci4[0] == 2147483647 && ci4[3] == 2147483647, "integer white %d %d", ci4[0], ci4[3]);
    GLint li[4];
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, li);
    CHECK_EQ_INT(li[0], 180);
    glGetMaterialiv(GL_FRONT, GL_DIFFUSE, li);
    CHECK_EQ_INT(li[3], 2147483647);
    GLdouble dm[16];
    glGetDoublev(GL_MODELVIEW_MATRIX, dm);
    CHECK(dm[0] == 1.0 && dm[1] == 0.0 && dm[15] == 1.0, "double identity");

    /* issue 3's state: tables 6.5, 6.7, 6.12-6.14, 6.17, 6.21, 6.22, 6.31 */
    const float tc[4] = { 0, 0, 0, 1 };
    expect_floats(GL_CURRENT_TEXTURE_COORDS, 4, tc);
    expect_floats(GL_CURRENT_RASTER_TEXTURE_COORDS, 4, tc);
    expect_bool(GL_EDGE_FLAG, GL_TRUE);
    expect_floats(GL_TEXTURE_MATRIX, 16, ident);
    expect_int(GL_TEXTURE_STACK_DEPTH, 1);
    GLint maxplanes = 0;
    glGetIntegerv(GL_MAX_CLIP_PLANES, &maxplanes);
    CHECK(maxplanes >= 6, "GL_MAX_CLIP_PLANES %d", maxplanes);
    for (int i = 0; i < maxplanes; i++) {
        GLdouble eq[4] = { 9, 9, 9, 9 };
        glGetClipPlane(GL_CLIP_PLANE0 + i, eq);
        CHECK(eq[0] == 0 && eq[1] == 0 && eq[2] == 0 && eq[3] == 0, "clip plane %d", i);
        CHECK(!glIsEnabled(GL_CLIP_PLANE0 + i), "clip plane %d enabled", i);
    }
    expect_bool(GL_CULL_FACE, GL_FALSE);
    expect_int(GL_CULL_FACE_MODE, GL_BACK);
    expect_int(GL_FRONT_FACE, GL_CCW);
    GLint pm[2];
    glGetIntegerv(GL_POLYGON_MODE, pm);
    CHECK(pm[0] == GL_FILL && pm[1] == GL_FILL, "polygon mode");
    expect_floats(GL_POLYGON_OFFSET_FACTOR, 1, zero1);
    expect_floats(GL_POLYGON_OFFSET_UNITS, 1, zero1);
    expect_bool(GL_POLYGON_OFFSET_FILL, GL_FALSE);
    expect_bool(GL_POLYGON_OFFSET_LINE, GL_FALSE);
    expect_bool(GL_POLYGON_OFFSET_POINT, GL_FALSE);
    expect_floats(GL_LINE_WIDTH, 1, one1);
    expect_bool(GL_LINE_STIPPLE, GL_FALSE);
    expect_int(GL_LINE_STIPPLE_PATTERN, 0xffff);
    expect_int(GL_LINE_STIPPLE_REPEAT, 1);
    expect_floats(GL_POINT_SIZE, 1, one1);
    expect_bool(GL_DEPTH_TEST, GL_FALSE);
    expect_int(GL_DEPTH_FUNC, GL_LESS);
    expect_bool(GL_DEPTH_WRITEMASK, GL_TRUE);
    GLboolean cm[4] = { 0, 0, 0, 0 };
    glGetBooleanv(GL_COLOR_WRITEMASK, cm);
    CHECK(cm[0] && cm[1] && cm[2] && cm[3], "colour writemask");
    expect_bool(GL_COLOR_SUM, GL_FALSE);
    /* tables 6.9, 6.14, 6.19-6.22: fog, stipple, pixel maps, fragment operations */
    expect_bool(GL_FOG, GL_FALSE);
    expect_int(GL_FOG_MODE, GL_EXP);
    expect_floats(GL_FOG_DENSITY, 1, one1);
    expect_floats(GL_FOG_START, 1, zero1);
    expect_floats(GL_FOG_END, 1, one1);
    expect_floats(GL_FOG_INDEX, 1, zero1);
    expect_floats(GL_FOG_COLOR, 4, zero4);
    expect_bool(GL_POLYGON_STIPPLE, GL_FALSE);
    GLubyte stipple[128];
    glGetPolygonStipple(stipple);
    int ones = 1;
    for (int i = 0; i < 128; i++) ones &= stipple[i] == 0xff;
    CHECK(ones, "the stipple is all 1s");
    expect_int(GL_PIXEL_MAP_I_TO_I_SIZE, 1);
    expect_int(GL_PIXEL_MAP_A_TO_A_SIZE, 1);
    GLfloat entry = -1;
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, &entry);
    CHECK(entry == 0, "pixel maps hold one 0");
    expect_bool(GL_ALPHA_TEST, GL_FALSE);
    expect_int(GL_ALPHA_TEST_FUNC, GL_ALWAYS);
    expect_floats(GL_ALPHA_TEST_REF, 1, zero1);
    expect_bool(GL_STENCIL_TEST, GL_FALSE);
    expect_int(GL_STENCIL_FUNC, GL_ALWAYS);
    expect_int(GL_STENCIL_REF, 0);
    expect_int(GL_STENCIL_VALUE_MASK, -1);
    expect_int(GL_STENCIL_FAIL, GL_KEEP);
    expect_int(GL_STENCIL_PASS_DEPTH_FAIL, GL_KEEP);
    expect_int(GL_STENCIL_PASS_DEPTH_PASS, GL_KEEP);
    expect_int(GL_STENCIL_WRITEMASK, -1);
    expect_bool(GL_BLEND, GL_FALSE);
    expect_int(GL_BLEND_SRC, GL_ONE);
    expect_int(GL_BLEND_DST, GL_ZERO);
    expect_int(GL_BLEND_EQUATION, GL_FUNC_ADD);
    expect_floats(GL_BLEND_COLOR, 4, zero4);
    expect_bool(GL_DITHER, GL_TRUE);
    expect_bool(GL_COLOR_LOGIC_OP, GL_FALSE);
    expect_int(GL_LOGIC_OP_MODE, GL_COPY);
    expect_floats(GL_ACCUM_CLEAR_VALUE, 4, zero4);
    expect_int(GL_DRAW_BUFFER, GL_FRONT); /* OSMesa: single-buffered */
    expect_int(GL_READ_BUFFER, GL_FRONT);
    expect_floats(GL_CURRENT_INDEX, 1, one1);
    expect_int(GL_INDEX_WRITEMASK, -1);
    expect_int(GL_RENDER_MODE, GL_RENDER);
    expect_int(GL_NAME_STACK_DEPTH, 0);
    expect_int(GL_PROVOKING_VERTEX, GL_LAST_VERTEX_CONVENTION);
    expect_int(GL_PACK_ALIGNMENT, 4); expect_int(GL_UNPACK_ALIGNMENT, 4);
    expect_int(GL_PACK_ROW_LENGTH, 0); expect_int(GL_UNPACK_ROW_LENGTH, 0);
    expect_int(GL_PACK_SKIP_ROWS, 0); expect_int(GL_PACK_SKIP_PIXELS, 0);
    expect_bool(GL_PACK_SWAP_BYTES, GL_FALSE); expect_bool(GL_UNPACK_LSB_FIRST, GL_FALSE);
    expect_int(GL_SUBPIXEL_BITS, 8);

    /* strings */
    const char *ver = (const char *)glGetString(GL_VERSION);
    CHECK(ver && strncmp(ver, "1.", 2) == 0, "GL_VERSION %s", ver ? ver : "(null)");
    CHECK(glGetString(GL_VENDOR) && glGetString(GL_RENDERER) && glGetString(GL_EXTENSIONS), "strings");
    CHECK_ERROR(GL_NO_ERROR);

    fixture_end(c);
    return check_finish("test_defaults");
}
