/* probe.c: one GL program, built twice (against ilumina and against Mesa's
 * libOSMesa), that prints what it observes as lines "key value...":
 *
 *   state.*   defaults and values after setters, through glGet*
 *   error.*   the error code of each call in a list of bad calls
 *   lit.*     lit colours of seeded random scenes, via glRasterPos
 *
 * Keys name the kind of case, so that documented Mesa departures from the
 * spec (tests/diff/known-differences.txt) can be matched by pattern. The
 * comparison is done by compare.c. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static void put(const char *key, int n, const float *v)
{
    printf("%s", key);
    for (int i = 0; i < n; i++)
        printf(" %.9g", v[i]);
    printf("\n");
}

static void getf(const char *key, GLenum pname, int n)
{
    float v[16] = { 0 };
    glGetFloatv(pname, v);
    put(key, n, v);
}

static void geti(const char *key, GLenum pname, int n)
{
    GLint iv[16] = { 0 };
    float v[16];
    glGetIntegerv(pname, iv);
    for (int i = 0; i < n; i++) v[i] = (float)iv[i];
    put(key, n, v);
}

static void err(const char *key)
{
    float e = (float)glGetError();
    put(key, 1, &e);
}

static uint64_t rng = 7;
static float uni(float lo, float hi)
{
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (float)((rng >> 40) * (1.0 / 16777216.0));
}

static void state_defaults(void)
{
    getf("state.current_color", GL_CURRENT_COLOR, 4);
    getf("state.current_secondary_color", GL_CURRENT_SECONDARY_COLOR, 4);
    getf("state.current_normal", GL_CURRENT_NORMAL, 3);
    getf("state.raster_position", GL_CURRENT_RASTER_POSITION, 4);
    getf("state.raster_color", GL_CURRENT_RASTER_COLOR, 4);
    getf("state.raster_secondary_color", GL_CURRENT_RASTER_SECONDARY_COLOR, 4);
    getf("state.raster_distance", GL_CURRENT_RASTER_DISTANCE, 1);
    geti("state.raster_valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
    geti("state.lighting", GL_LIGHTING, 1);
    geti("state.normalize", GL_NORMALIZE, 1);
    geti("state.rescale_normal", GL_RESCALE_NORMAL, 1);
    geti("state.color_material", GL_COLOR_MATERIAL, 1);
    geti("state.color_material_face", GL_COLOR_MATERIAL_FACE, 1);
    geti("state.color_material_parameter", GL_COLOR_MATERIAL_PARAMETER, 1);
    geti("state.shade_model", GL_SHADE_MODEL, 1);
    getf("state.light_model_ambient", GL_LIGHT_MODEL_AMBIENT, 4);
    geti("state.light_model_ambient_int", GL_LIGHT_MODEL_AMBIENT, 4);
    geti("state.light_model_local_viewer", GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    geti("state.light_model_two_side", GL_LIGHT_MODEL_TWO_SIDE, 1);
    geti("state.light_model_color_control", GL_LIGHT_MODEL_COLOR_CONTROL, 1);
    geti("state.matrix_mode", GL_MATRIX_MODE, 1);
    getf("state.modelview", GL_MODELVIEW_MATRIX, 16);
    getf("state.projection", GL_PROJECTION_MATRIX, 16);
    geti("state.modelview_depth", GL_MODELVIEW_STACK_DEPTH, 1);
    geti("state.projection_depth", GL_PROJECTION_STACK_DEPTH, 1);
    geti("state.viewport", GL_VIEWPORT, 4);
    getf("state.depth_range", GL_DEPTH_RANGE, 2);
    geti("state.scissor_test", GL_SCISSOR_TEST, 1);
    geti("state.scissor_box", GL_SCISSOR_BOX, 4);
    getf("state.color_clear", GL_COLOR_CLEAR_VALUE, 4);
    getf("state.depth_clear", GL_DEPTH_CLEAR_VALUE, 1);
    geti("state.stencil_clear", GL_STENCIL_CLEAR_VALUE, 1);
    geti("state.attrib_depth", GL_ATTRIB_STACK_DEPTH, 1);
    geti("state.red_bits", GL_RED_BITS, 1);
    geti("state.alpha_bits", GL_ALPHA_BITS, 1);
    geti("state.depth_bits", GL_DEPTH_BITS, 1);
    geti("state.stencil_bits", GL_STENCIL_BITS, 1);
    geti("state.current_color_int", GL_CURRENT_COLOR, 4);
    geti("state.quads_follow_provoking_vertex", GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, 1);
    geti("state.provoking_vertex", GL_PROVOKING_VERTEX, 1);
    geti("state.cull_face_mode", GL_CULL_FACE_MODE, 1);
    geti("state.front_face", GL_FRONT_FACE, 1);
    geti("state.polygon_mode", GL_POLYGON_MODE, 2);
    getf("state.polygon_offset", GL_POLYGON_OFFSET_FACTOR, 1);
    getf("state.line_width", GL_LINE_WIDTH, 1);
    geti("state.line_stipple_pattern", GL_LINE_STIPPLE_PATTERN, 1);
    geti("state.line_stipple_repeat", GL_LINE_STIPPLE_REPEAT, 1);
    getf("state.point_size", GL_POINT_SIZE, 1);
    geti("state.depth_func", GL_DEPTH_FUNC, 1);
    geti("state.depth_writemask", GL_DEPTH_WRITEMASK, 1);
    geti("state.color_writemask", GL_COLOR_WRITEMASK, 4);
    geti("state.render_mode", GL_RENDER_MODE, 1);
    geti("state.edge_flag", GL_EDGE_FLAG, 1);
    getf("state.current_texcoord", GL_CURRENT_TEXTURE_COORDS, 4);
    geti("state.pack_alignment", GL_PACK_ALIGNMENT, 1);
    geti("state.unpack_alignment", GL_UNPACK_ALIGNMENT, 1);
    geti("state.texture_stack_depth", GL_TEXTURE_STACK_DEPTH, 1);
    geti("state.name_stack_depth", GL_NAME_STACK_DEPTH, 1);
    geti("state.clip_plane0", GL_CLIP_PLANE0, 1);
    geti("state.cull_face", GL_CULL_FACE, 1);
    geti("state.depth_test", GL_DEPTH_TEST, 1);
    static const GLenum lp[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION,
                                 GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                                 GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION };
    static const int ln[] = { 4, 4, 4, 4, 3, 1, 1, 1, 1, 1 };
    for (int l = 0; l < 8; l++)
        for (int k = 0; k < 10; k++) {
            char key[64];
            float v[4];
            snprintf(key, sizeof key, "state.light%d.0x%04x", l, lp[k]);
            glGetLightfv(GL_LIGHT0 + l, lp[k], v);
            put(key, ln[k], v);
            GLint iv[4];
            glGetLightiv(GL_LIGHT0 + l, lp[k], iv);
            for (int i = 0; i < ln[k]; i++) v[i] = (float)iv[i];
            snprintf(key, sizeof key, "state.light%d.0x%04x.int", l, lp[k]);
            put(key, ln[k], v);
        }
    static const GLenum mp[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES };
    static const int mn[] = { 4, 4, 4, 4, 1, 3 };
    for (int f = 0; f < 2; f++)
        for (int k = 0; k < 6; k++) {
            char key[64];
            float v[4];
            snprintf(key, sizeof key, "state.material%d.0x%04x", f, mp[k]);
            glGetMaterialfv(f ? GL_BACK : GL_FRONT, mp[k], v);
            put(key, mn[k], v);
        }
    err("error.after_defaults");
}

static void state_setters(void)
{
    /* positions and directions through a modelview; matrices from the
     * matrix commands; integer conversions */
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(1, 2, 3);
    glRotatef(30, 1, 1, 0);
    glScalef(2, 0.5f, 1);
    getf("state.set.modelview", GL_MODELVIEW_MATRIX, 16);
    float p[4] = { 1, -2, 0.5f, 1 }, d[3] = { 0, 1, -1 };
    glLightfv(GL_LIGHT1, GL_POSITION, p);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
    float v[4];
    glGetLightfv(GL_LIGHT1, GL_POSITION, v); put("state.set.light_position", 4, v);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v); put("state.set.spot_direction", 3, v);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glFrustum(-1, 2, -3, 4, 1, 10);
    getf("state.set.frustum", GL_PROJECTION_MATRIX, 16);
    glLoadIdentity();
    glOrtho(-1, 2, -3, 4, -5, 6);
    getf("state.set.ortho", GL_PROJECTION_MATRIX, 16);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glColor4ub(255, 128, 7, 0);
    getf("state.set.color_ub", GL_CURRENT_COLOR, 4);
    glColor4s(32767, -32768, 100, 0);
    getf("state.set.color_s", GL_CURRENT_COLOR, 4);
    glNormal3b(127, -128, 3);
    getf("state.set.normal_b", GL_CURRENT_NORMAL, 3);
    glNormal3i(2147483647, -5, 0);
    getf("state.set.normal_i", GL_CURRENT_NORMAL, 3);
    GLint ia[4] = { 2147483647, 1073741824, 0, -2147483647 };
    glLightiv(GL_LIGHT2, GL_AMBIENT, ia);
    glGetLightfv(GL_LIGHT2, GL_AMBIENT, v); put("state.set.light_ambient_int", 4, v);
    glMateriali(GL_FRONT, GL_SHININESS, 64);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v); put("state.set.shininess", 1, v);
    glClearColor(2, -1, 0.5f, 0.25f);
    getf("state.set.clear_color", GL_COLOR_CLEAR_VALUE, 4);
    glDepthRange(-1, 0.5);
    getf("state.set.depth_range", GL_DEPTH_RANGE, 2);
    glDepthRange(0, 1);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glColor3f(0.25f, 0.5f, 0.75f);
    glEnable(GL_COLOR_MATERIAL);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v); put("state.set.color_material_tracked", 4, v);
    float blue[4] = { 0, 0, 1, 1 };
    glMaterialfv(GL_BACK, GL_SPECULAR, blue);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v); put("state.set.color_material_ignores_material", 4, v);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1, 1, 1);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v); put("state.set.color_material_persists", 4, v);
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_LIGHT5);
    glShadeModel(GL_FLAT);
    glPopAttrib();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION);
    glPopAttrib();
    geti("state.set.pop_provoking_vertex", GL_PROVOKING_VERTEX, 1);
    glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
    geti("state.set.pop_light5", GL_LIGHT5, 1);
    geti("state.set.pop_shade_model", GL_SHADE_MODEL, 1);
    err("error.after_setters");
}

static void errors(void)
{
    float v4[4] = { 1, 1, 1, 1 };
    glEnable(0x1234); err("error.enable_bad_cap");
    glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v4); err("error.light_bad_light");
    glLightfv(GL_LIGHT0, GL_SHININESS, v4); err("error.light_bad_pname");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129); err("error.light_exponent_high");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1); err("error.light_exponent_low");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91); err("error.light_cutoff_91");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180); err("error.light_cutoff_180");
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1); err("error.light_attenuation_negative");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT); err("error.light_model_bad_control");
    glLightModelf(0x1234, 0); err("error.light_model_bad_pname");
    glMaterialf(GL_FRONT, GL_SHININESS, 200); err("error.material_shininess_high");
    glMaterialfv(GL_LEFT, GL_AMBIENT, v4); err("error.material_bad_face");
    glMaterialfv(GL_FRONT, GL_SPOT_CUTOFF, v4); err("error.material_bad_pname");
    glColorMaterial(GL_FRONT, GL_SHININESS); err("error.color_material_bad_mode");
    glShadeModel(GL_LINE); err("error.shade_model_bad");
    glMatrixMode(GL_COLOR); err("error.matrix_mode_bad");
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix(); err("error.pop_matrix_underflow");
    for (int i = 0; i < 40; i++) glPushMatrix();
    err("error.push_matrix_overflow");
    for (int i = 0; i < 40; i++) glPopMatrix();
    glGetError();
    glPopAttrib(); err("error.pop_attrib_underflow");
    glFrustum(-1, 1, -1, 1, 0, 1); err("error.frustum_near_zero");
    glOrtho(0, 0, -1, 1, -1, 1); err("error.ortho_degenerate");
    glViewport(0, 0, -1, 1); err("error.viewport_negative");
    glScissor(0, 0, 1, -1); err("error.scissor_negative");
    glClear(0x80000000u); err("error.clear_bad_bits");
    glCullFace(GL_LINE); err("error.cull_face_bad");
    glFrontFace(GL_FRONT); err("error.front_face_bad");
    glPolygonMode(GL_LEFT, GL_LINE); err("error.polygon_mode_bad_face");
    glPolygonMode(GL_FRONT, GL_FRONT); err("error.polygon_mode_bad_mode");
    glLineWidth(0); err("error.line_width_zero");
    glLineWidth(-1); err("error.line_width_negative");
    glPointSize(0); err("error.point_size_zero");
    glDepthFunc(GL_FRONT); err("error.depth_func_bad");
    glClipPlane(GL_CLIP_PLANE0 + 8, (const GLdouble[4]){ 0, 0, 0, 0 }); err("error.clip_plane_bad");
    glRenderMode(GL_FRONT); err("error.render_mode_bad");
    glFeedbackBuffer(-1, GL_3D, NULL); err("error.feedback_size_negative");
    static GLfloat fbuf[8]; glFeedbackBuffer(4, GL_FRONT, fbuf); err("error.feedback_type_bad");
    glSelectBuffer(-1, NULL); err("error.select_size_negative");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL); err("error.read_pixels_negative");
    glReadPixels(0, 0, 1, 1, GL_FRONT, GL_UNSIGNED_BYTE, NULL); err("error.read_pixels_bad_format");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FRONT, NULL); err("error.read_pixels_bad_type");
    glPixelStorei(GL_PACK_ALIGNMENT, 3); err("error.pixel_store_alignment");
    glPixelStorei(GL_PACK_ROW_LENGTH, -1); err("error.pixel_store_negative");
    glPixelStorei(0x1234, 1); err("error.pixel_store_bad");
    glMatrixMode(GL_TEXTURE); glPopMatrix(); err("error.texture_pop_underflow"); glMatrixMode(GL_MODELVIEW);
    glBegin(GL_POINTS); glCullFace(GL_BACK); glEnd(); err("error.cull_face_inside_begin");
    glBegin(GL_POINTS); glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL); glEnd(); err("error.read_pixels_inside_begin");
    glBegin(GL_POINTS); glRenderMode(GL_RENDER); glEnd(); err("error.render_mode_inside_begin");
    glBegin(GL_POINTS); glVertex2f(0, 0); glEdgeFlag(GL_FALSE); glTexCoord2f(1, 1); glEnd(); err("error.vertex_attribs_inside_begin");
    static float va[16];
    glVertexPointer(3, GL_FLOAT, 16, va);
    glVertexPointer(3, GL_FLOAT, -8, va); err("error.vertex_pointer_negative_stride");
    geti("state.vertex_array_stride_after_rejected", GL_VERTEX_ARRAY_STRIDE, 1);
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glNewList(0, GL_COMPILE); err("error.new_list_zero");
    glEndList(); err("error.end_list_outside");
    glCallLists(-1, GL_INT, NULL); err("error.call_lists_negative");
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL); err("error.draw_pixels_negative");
    glCopyPixels(0, 0, 1, 1, GL_RGBA); err("error.copy_pixels_bad_type");
    glMap1f(GL_MAP1_VERTEX_3, 0, 0, 3, 2, va); err("error.map1_empty_domain");
    glMapGrid1f(0, 0, 1); err("error.mapgrid_zero");
    glHint(GL_FOG_HINT, GL_RGBA); err("error.hint_bad_mode");
    glInterleavedArrays(GL_RGBA, 0, va); err("error.interleaved_bad_format");
    glPopClientAttrib(); err("error.pop_client_attrib_underflow");
    glEdgeFlag(GL_TRUE); glTexCoord4f(0, 0, 0, 1);
    float out[16];
    glGetFloatv(0x1234, out); err("error.get_bad_pname");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, out); err("error.get_material_both_faces");
    glGetString(0x1234); err("error.get_string_bad");
    glEnd(); err("error.end_outside");
    glBegin(0x20); err("error.begin_bad_mode");
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v4);
    glNormal3f(0, 0, 1);
    glColor3f(1, 1, 1);
    glEnd(); err("error.material_inside_begin");
    glBegin(GL_TRIANGLES); glLightfv(GL_LIGHT0, GL_AMBIENT, v4); glEnd(); err("error.light_inside_begin");
    glBegin(GL_TRIANGLES); glEnable(GL_LIGHTING); glEnd(); err("error.enable_inside_begin");
    glBegin(GL_TRIANGLES); glPushMatrix(); glEnd(); err("error.push_matrix_inside_begin");
    glBegin(GL_TRIANGLES); glShadeModel(GL_FLAT); glEnd(); err("error.shade_model_inside_begin");
    glBegin(GL_TRIANGLES); glRasterPos2f(0, 0); glEnd(); err("error.raster_pos_inside_begin");
    glBegin(GL_TRIANGLES); glBegin(GL_TRIANGLES); glEnd(); err("error.begin_inside_begin");
    glEnable(0x1234); glPopAttrib(); err("error.first_error_sticks");
    err("error.cleared");
    /* the scalar setters given a vector pname (spec: INVALID_ENUM) */
    glLightf(GL_LIGHT3, GL_AMBIENT, 0.5f); err("error.scalar_light_vector_pname");
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f); err("error.scalar_material_vector_pname");
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5f); err("error.scalar_light_model_vector_pname");
    float v[4];
    glGetLightfv(GL_LIGHT3, GL_AMBIENT, v); put("state.after_scalar_light_vector_pname", 4, v);
}

/* Seeded random scenes through glRasterPos, in families that keep apart
 * what Mesa's raster position computes differently. */
static void scene(const char *key, int lights, int positional, int spot, int modelview, int normalize,
                  int local_viewer)
{
    float black[4] = { 0, 0, 0, 1 };
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer);
    /* lights specified under the modelview in force (the *_modelview
     * families: a non-identity one) */
    if (modelview) {
        glTranslatef(0.5f, -0.25f, -2);
        glRotatef(20, 1, 0, 0);
    }
    float k = 0.9f / (float)lights; /* keep the sum below 1: no saturation */
    for (int i = 0; i < lights; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a[4] = { uni(0, 0.3f) * k, uni(0, 0.3f) * k, uni(0, 0.3f) * k, 1 };
        float d[4] = { uni(0, 1) * k, uni(0, 1) * k, uni(0, 1) * k, 1 };
        float s[4] = { uni(0, 1) * k, uni(0, 1) * k, uni(0, 1) * k, 1 };
        float p[4] = { uni(-5, 5), uni(-5, 5), uni(2, 6), positional ? 1.0f : 0.0f };
        glLightfv(l, GL_AMBIENT, a);
        glLightfv(l, GL_DIFFUSE, d);
        glLightfv(l, GL_SPECULAR, s);
        glLightfv(l, GL_POSITION, p);
        if (spot) {
            float sd[3] = { -p[0] * 0.2f, -p[1] * 0.2f, -1 };
            glLightfv(l, GL_SPOT_DIRECTION, sd);
            glLightf(l, GL_SPOT_CUTOFF, uni(40, 90));
            glLightf(l, GL_SPOT_EXPONENT, uni(0, 20));
        }
        if (positional) {
            glLightf(l, GL_CONSTANT_ATTENUATION, uni(0.5f, 1.5f));
            glLightf(l, GL_LINEAR_ATTENUATION, uni(0, 0.2f));
            glLightf(l, GL_QUADRATIC_ATTENUATION, uni(0, 0.05f));
        }
        glEnable(l);
    }
    float ma[4] = { uni(0, 1), uni(0, 1), uni(0, 1), 1 };
    float md[4] = { uni(0, 1), uni(0, 1), uni(0, 1), uni(0, 1) };
    float ms[4] = { uni(0, 1), uni(0, 1), uni(0, 1), 1 };
    glMaterialfv(GL_FRONT, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT, GL_SHININESS, uni(1, 100));
    glLoadIdentity();
    if (modelview) { /* 1: rigid; 2: rigid and a uniform scale */
        glTranslatef(uni(-1, 1), uni(-1, 1), uni(-3, -1));
        glRotatef(uni(-40, 40), 0, 1, 0);
        if (modelview == 2)
            glScalef(1.75f, 1.75f, 1.75f);
    }
    if (normalize)
        glEnable(GL_NORMALIZE);
    float len = normalize ? uni(0.5f, 0.9f) : 1.0f;
    float nx = uni(-0.3f, 0.3f), ny = uni(-0.3f, 0.3f), nz = 1;
    float nl = len / sqrtf(nx * nx + ny * ny + nz * nz);
    glNormal3f(nx * nl, ny * nl, nz * nl);
    glRasterPos3f(uni(-1, 1), uni(-1, 1), uni(-1, 1));
    /* read before glPopAttrib, which restores the raster state (CURRENT_BIT) */
    char k2[80];
    snprintf(k2, sizeof k2, "%s.primary", key);
    getf(k2, GL_CURRENT_RASTER_COLOR, 4);
    float sec[4];
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, sec);
    snprintf(k2, sizeof k2, "%s.secondary_rgb", key);
    put(k2, 3, sec);
    snprintf(k2, sizeof k2, "%s.secondary_alpha", key);
    put(k2, 1, &sec[3]);
    snprintf(k2, sizeof k2, "%s.valid", key);
    geti(k2, GL_CURRENT_RASTER_POSITION_VALID, 1);
    glPopAttrib();
}

static void lit(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10, 10, -10, 10, -10, 10);
    static const struct { const char *family; int positional, spot, modelview, normalize, local_viewer; } fam[] = {
        { "lit.directional", 0, 0, 0, 0, 0 },
        { "lit.directional_spot", 0, 1, 0, 0, 0 },
        { "lit.directional_modelview", 0, 0, 1, 0, 0 },
        { "lit.positional", 1, 0, 0, 0, 0 },
        { "lit.positional_spot", 1, 1, 0, 0, 0 },
        { "lit.local_viewer", 1, 1, 0, 0, 1 },
        { "lit.normalize", 0, 0, 0, 1, 0 },
        { "lit.positional_modelview", 1, 1, 1, 0, 0 },
        { "lit.directional_scaled", 0, 0, 2, 1, 0 },
        { "lit.positional_scaled", 1, 0, 2, 1, 0 },
        { "lit.positional_spot_scaled", 1, 1, 2, 1, 0 },
        { "lit.local_viewer_scaled", 0, 0, 2, 1, 1 },
        { "lit.scaled_unnormalized", 0, 0, 2, 0, 0 },
    };
    char key[64];
    for (unsigned f = 0; f < sizeof fam / sizeof fam[0]; f++)
        for (int i = 0; i < 25; i++) {
            snprintf(key, sizeof key, "%s.%02d", fam[f].family, i);
            scene(key, 1 + i % 8, fam[f].positional, fam[f].spot, fam[f].modelview, fam[f].normalize,
                  fam[f].local_viewer);
        }
    /* separate specular: the secondary raster colour carries the specular sum */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    for (int i = 0; i < 25; i++) {
        snprintf(key, sizeof key, "lit.separate.%02d", i);
        scene(key, 1 + i % 8, 1, 1, 0, 0, 0);
    }
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRasterPos3f(20, 0, 0);
    geti("lit.outside.valid", GL_CURRENT_RASTER_POSITION_VALID, 1);
    err("error.after_lit");
}

/* Occlusion queries (GL 1.5, 4.1.7): the samples-passed counts of small
 * scenes in every raster path, and the errors. Through
 * OSMesaGetProcAddress: GL 1.5 entry points. */
static PFNGLGENQUERIESPROC gen_queries;
static PFNGLDELETEQUERIESPROC delete_queries;
static PFNGLBEGINQUERYPROC begin_query;
static PFNGLENDQUERYPROC end_query;
static PFNGLGETQUERYIVPROC get_queryiv;
static PFNGLGETQUERYOBJECTUIVPROC get_query_objectuiv;
static GLuint occlusion_query;

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void count_begin(void) { begin_query(GL_SAMPLES_PASSED, occlusion_query); }
static void count_end(const char *key)
{
    end_query(GL_SAMPLES_PASSED);
    GLuint n = 0;
    get_query_objectuiv(occlusion_query, GL_QUERY_RESULT, &n);
    float v = (float)n;
    put(key, 1, &v);
}

static void occlusion(void)
{
    gen_queries = (PFNGLGENQUERIESPROC)OSMesaGetProcAddress("glGenQueries");
    delete_queries = (PFNGLDELETEQUERIESPROC)OSMesaGetProcAddress("glDeleteQueries");
    begin_query = (PFNGLBEGINQUERYPROC)OSMesaGetProcAddress("glBeginQuery");
    end_query = (PFNGLENDQUERYPROC)OSMesaGetProcAddress("glEndQuery");
    get_queryiv = (PFNGLGETQUERYIVPROC)OSMesaGetProcAddress("glGetQueryiv");
    get_query_objectuiv = (PFNGLGETQUERYOBJECTUIVPROC)OSMesaGetProcAddress("glGetQueryObjectuiv");
    if (!gen_queries || !delete_queries || !begin_query || !end_query || !get_queryiv || !get_query_objectuiv) {
        printf("occlusion.entry_points missing\n");
        return;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 32, 0, 32, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gen_queries(1, &occlusion_query);
    GLint bits = 0;
    get_queryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    float b = (float)bits;
    put("occlusion.counter_bits", 1, &b);
    count_begin(); quad(2, 3, 12, 9, 0); count_end("occlusion.quad");
    glEnable(GL_DEPTH_TEST);
    quad(8, 0, 32, 6, 0.5f);
    count_begin(); quad(2, 3, 12, 9, 0); count_end("occlusion.half_occluded");
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    count_begin(); quad(0, 0, 32, 32, -0.5f); count_end("occlusion.masked");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    count_begin(); glBegin(GL_LINES); glVertex2f(1, 20.5f); glVertex2f(30, 20.5f); glEnd(); count_end("occlusion.line");
    glPointSize(3);
    count_begin(); glBegin(GL_POINTS); glVertex2f(5.5f, 25.5f); glVertex2f(0.5f, 0.5f); glEnd(); count_end("occlusion.points");
    glPointSize(1);
    static const GLubyte bits8[8] = { 0xf0, 0x0f, 0xf0, 0x0f, 0xf0, 0x0f, 0xf0, 0x0f };
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(20, 20);
    count_begin(); glBitmap(8, 8, 0, 0, 0, 0, bits8); count_end("occlusion.bitmap");
    static GLubyte image[6 * 4 * 4];
    memset(image, 0x80, sizeof image);
    glRasterPos2i(3, 25);
    count_begin(); glDrawPixels(6, 4, GL_RGBA, GL_UNSIGNED_BYTE, image); count_end("occlusion.draw_pixels");
    count_begin(); glCopyPixels(0, 0, 5, 5, GL_COLOR); count_end("occlusion.copy_pixels");
    count_begin(); glClear(GL_COLOR_BUFFER_BIT); count_end("occlusion.clear");
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    quad(0, 0, 16, 32, 0);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    count_begin(); quad(10, 10, 20, 20, 0); count_end("occlusion.stencil");
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 1, 1, 0.25f);
    count_begin(); quad(10, 10, 20, 20, 0); count_end("occlusion.alpha");
    glDisable(GL_ALPHA_TEST);
    glColor4f(1, 1, 1, 1);
    /* errors */
    end_query(GL_SAMPLES_PASSED); err("error.query_end_inactive");
    begin_query(GL_SAMPLES_PASSED, 0); err("error.query_begin_zero");
    begin_query(GL_SAMPLES_PASSED + 1, occlusion_query); err("error.query_begin_bad_target");
    count_begin(); err("error.query_begin");
    count_begin(); err("error.query_begin_active");
    GLuint other = 0;
    gen_queries(1, &other); err("error.query_gen_active");
    delete_queries(1, &other); err("error.query_delete_active");
    get_query_objectuiv(occlusion_query, GL_QUERY_RESULT, &other); err("error.query_result_active");
    end_query(GL_SAMPLES_PASSED); err("error.query_end");
    get_query_objectuiv(occlusion_query, GL_QUERY_RESULT + 2, &other); err("error.query_result_bad_pname");
    get_queryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &bits); err("error.query_iv_bad_pname");
    delete_queries(1, &occlusion_query);
    get_query_objectuiv(occlusion_query, GL_QUERY_RESULT, &other); err("error.query_result_deleted");
    glDisable(GL_DEPTH_TEST);
}

int main(void)
{
    static unsigned char buf[32 * 32 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 32, 32)) {
        fprintf(stderr, "no context\n");
        return 2;
    }
    state_defaults();
    state_setters();
    errors();
    lit();
    occlusion();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return 0;
}
