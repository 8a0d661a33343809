/* test_queries.c: the GL 1.1 state tables (6.2), walked through all four
 * glGet forms. For each variable of an implemented feature: the number of
 * values written (and none past it), and 6.1.2's conversions between the
 * forms: floats are the doubles rounded to float; booleans are value != 0;
 * integers are rounded, except colours, normals and depth values, which map
 * [-1, 1] linearly onto the integer range. The state is first moved off
 * its defaults so the conversions see varied values. Variables of features
 * ilumina does not have yet (texturing, fog, stencil and alpha tests,
 * blending, ...) must be GL_INVALID_ENUM in every form: the queries tell
 * the truth. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

struct q { GLenum pname; int count; int normalized; };

static const struct q table[] = {
    /* 6.5 current values */
    { GL_CURRENT_COLOR, 4, 1 }, { GL_CURRENT_SECONDARY_COLOR, 4, 1 }, { GL_CURRENT_TEXTURE_COORDS, 4, 0 },
    { GL_CURRENT_NORMAL, 3, 1 }, { GL_CURRENT_RASTER_POSITION, 4, 0 }, { GL_CURRENT_RASTER_DISTANCE, 1, 0 }, { GL_CURRENT_RASTER_INDEX, 1, 0 },
    { GL_CURRENT_RASTER_COLOR, 4, 1 }, { GL_CURRENT_RASTER_SECONDARY_COLOR, 4, 1 },
    { GL_CURRENT_RASTER_TEXTURE_COORDS, 4, 0 }, { GL_CURRENT_RASTER_POSITION_VALID, 1, 0 }, { GL_EDGE_FLAG, 1, 0 },
    /* 6.6 vertex arrays, GL 1.5's 6.8 buffer bindings */
    { GL_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_ELEMENT_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_VERTEX_ARRAY_BUFFER_BINDING, 1, 0 },
    { GL_NORMAL_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_COLOR_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_INDEX_ARRAY_BUFFER_BINDING, 1, 0 },
    { GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1, 0 },
    { GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1, 0 }, { GL_FOG_COORD_ARRAY_BUFFER_BINDING, 1, 0 },
    { GL_VERTEX_ARRAY, 1, 0 }, { GL_VERTEX_ARRAY_SIZE, 1, 0 }, { GL_VERTEX_ARRAY_TYPE, 1, 0 }, { GL_VERTEX_ARRAY_STRIDE, 1, 0 },
    { GL_NORMAL_ARRAY, 1, 0 }, { GL_NORMAL_ARRAY_TYPE, 1, 0 }, { GL_NORMAL_ARRAY_STRIDE, 1, 0 },
    { GL_COLOR_ARRAY, 1, 0 }, { GL_COLOR_ARRAY_SIZE, 1, 0 }, { GL_COLOR_ARRAY_TYPE, 1, 0 }, { GL_COLOR_ARRAY_STRIDE, 1, 0 },
    { GL_INDEX_ARRAY, 1, 0 }, { GL_INDEX_ARRAY_TYPE, 1, 0 }, { GL_INDEX_ARRAY_STRIDE, 1, 0 },
    { GL_TEXTURE_COORD_ARRAY, 1, 0 }, { GL_TEXTURE_COORD_ARRAY_SIZE, 1, 0 }, { GL_TEXTURE_COORD_ARRAY_TYPE, 1, 0 },
    { GL_TEXTURE_COORD_ARRAY_STRIDE, 1, 0 }, { GL_EDGE_FLAG_ARRAY, 1, 0 }, { GL_EDGE_FLAG_ARRAY_STRIDE, 1, 0 },
    /* 6.7 transformation */
    { GL_MODELVIEW_MATRIX, 16, 0 }, { GL_PROJECTION_MATRIX, 16, 0 }, { GL_TEXTURE_MATRIX, 16, 0 },
    { GL_VIEWPORT, 4, 0 }, { GL_DEPTH_RANGE, 2, 1 }, { GL_MODELVIEW_STACK_DEPTH, 1, 0 },
    { GL_PROJECTION_STACK_DEPTH, 1, 0 }, { GL_TEXTURE_STACK_DEPTH, 1, 0 }, { GL_MATRIX_MODE, 1, 0 },
    { GL_NORMALIZE, 1, 0 }, { GL_RESCALE_NORMAL, 1, 0 }, { GL_CLIP_PLANE0, 1, 0 }, { GL_CLIP_PLANE5, 1, 0 },
    /* 6.9, 6.10 lighting */
    { GL_SHADE_MODEL, 1, 0 }, { GL_LIGHTING, 1, 0 }, { GL_COLOR_MATERIAL, 1, 0 },
    { GL_COLOR_MATERIAL_PARAMETER, 1, 0 }, { GL_COLOR_MATERIAL_FACE, 1, 0 }, { GL_LIGHT_MODEL_AMBIENT, 4, 1 },
    { GL_LIGHT_MODEL_LOCAL_VIEWER, 1, 0 }, { GL_LIGHT_MODEL_TWO_SIDE, 1, 0 }, { GL_LIGHT_MODEL_COLOR_CONTROL, 1, 0 },
    { GL_LIGHT0, 1, 0 }, { GL_LIGHT7, 1, 0 }, { GL_COLOR_SUM, 1, 0 },
    /* 6.12-6.14 rasterization */
    { GL_POINT_SIZE, 1, 0 }, { GL_LINE_WIDTH, 1, 0 }, { GL_LINE_STIPPLE_PATTERN, 1, 0 }, { GL_LINE_STIPPLE_REPEAT, 1, 0 },
    { GL_LINE_STIPPLE, 1, 0 }, { GL_CULL_FACE, 1, 0 }, { GL_CULL_FACE_MODE, 1, 0 }, { GL_FRONT_FACE, 1, 0 },
    { GL_POLYGON_MODE, 2, 0 }, { GL_POLYGON_OFFSET_FACTOR, 1, 0 }, { GL_POLYGON_OFFSET_UNITS, 1, 0 },
    { GL_POLYGON_OFFSET_POINT, 1, 0 }, { GL_POLYGON_OFFSET_LINE, 1, 0 }, { GL_POLYGON_OFFSET_FILL, 1, 0 },
    { GL_POLYGON_STIPPLE, 1, 0 },
    /* 6.20-6.23 pixel operations and framebuffer control */
    { GL_SCISSOR_TEST, 1, 0 }, { GL_SCISSOR_BOX, 4, 0 }, { GL_DEPTH_TEST, 1, 0 }, { GL_DEPTH_FUNC, 1, 0 },
    { GL_ALPHA_TEST, 1, 0 }, { GL_ALPHA_TEST_FUNC, 1, 0 }, { GL_ALPHA_TEST_REF, 1, 1 },
    { GL_STENCIL_TEST, 1, 0 }, { GL_STENCIL_FUNC, 1, 0 }, { GL_STENCIL_VALUE_MASK, 1, 2 },
    { GL_STENCIL_REF, 1, 0 }, { GL_STENCIL_FAIL, 1, 0 }, { GL_STENCIL_PASS_DEPTH_FAIL, 1, 0 },
    { GL_STENCIL_PASS_DEPTH_PASS, 1, 0 }, { GL_STENCIL_WRITEMASK, 1, 2 }, { GL_BLEND, 1, 0 },
    { GL_BLEND_SRC, 1, 0 }, { GL_BLEND_DST, 1, 0 }, { GL_BLEND_SRC_RGB, 1, 0 }, { GL_BLEND_DST_RGB, 1, 0 }, { GL_BLEND_SRC_ALPHA, 1, 0 }, { GL_BLEND_DST_ALPHA, 1, 0 },
    { GL_BLEND_EQUATION, 1, 0 }, { GL_BLEND_COLOR, 4, 1 }, { GL_COLOR_LOGIC_OP, 1, 0 },
    { GL_FOG, 1, 0 }, { GL_FOG_MODE, 1, 0 }, { GL_FOG_DENSITY, 1, 0 }, { GL_FOG_START, 1, 0 },
    { GL_FOG_END, 1, 0 }, { GL_FOG_INDEX, 1, 0 }, { GL_FOG_COLOR, 4, 1 },
    { GL_ACCUM_CLEAR_VALUE, 4, 1 }, { GL_PIXEL_MAP_I_TO_I_SIZE, 1, 0 }, { GL_PIXEL_MAP_S_TO_S_SIZE, 1, 0 },
    { GL_PIXEL_MAP_I_TO_R_SIZE, 1, 0 }, { GL_PIXEL_MAP_A_TO_A_SIZE, 1, 0 }, { GL_MAX_PIXEL_MAP_TABLE, 1, 0 }, { GL_INDEX_LOGIC_OP, 1, 0 }, { GL_CURRENT_INDEX, 1, 0 }, { GL_INDEX_WRITEMASK, 1, 2 }, { GL_INDEX_CLEAR_VALUE, 1, 0 }, { GL_LOGIC_OP_MODE, 1, 0 }, { GL_DITHER, 1, 0 },
    { GL_COLOR_WRITEMASK, 4, 0 }, { GL_DRAW_BUFFER, 1, 0 }, { GL_DEPTH_WRITEMASK, 1, 0 }, { GL_COLOR_CLEAR_VALUE, 4, 1 },
    { GL_DEPTH_CLEAR_VALUE, 1, 1 }, { GL_STENCIL_CLEAR_VALUE, 1, 0 },
    /* 6.17, 6.18 pixels */
    { GL_UNPACK_SWAP_BYTES, 1, 0 }, { GL_UNPACK_LSB_FIRST, 1, 0 }, { GL_UNPACK_ROW_LENGTH, 1, 0 },
    { GL_UNPACK_SKIP_ROWS, 1, 0 }, { GL_UNPACK_SKIP_PIXELS, 1, 0 }, { GL_UNPACK_ALIGNMENT, 1, 0 },
    { GL_PACK_SWAP_BYTES, 1, 0 }, { GL_PACK_LSB_FIRST, 1, 0 }, { GL_PACK_ROW_LENGTH, 1, 0 },
    { GL_PACK_SKIP_ROWS, 1, 0 }, { GL_PACK_SKIP_PIXELS, 1, 0 }, { GL_PACK_ALIGNMENT, 1, 0 },
    { GL_MAP_COLOR, 1, 0 }, { GL_MAP_STENCIL, 1, 0 }, { GL_INDEX_SHIFT, 1, 0 }, { GL_INDEX_OFFSET, 1, 0 },
    { GL_RED_SCALE, 1, 0 }, { GL_GREEN_SCALE, 1, 0 }, { GL_BLUE_SCALE, 1, 0 }, { GL_ALPHA_SCALE, 1, 0 },
    { GL_DEPTH_SCALE, 1, 0 }, { GL_RED_BIAS, 1, 0 }, { GL_GREEN_BIAS, 1, 0 }, { GL_BLUE_BIAS, 1, 0 },
    { GL_ALPHA_BIAS, 1, 0 }, { GL_DEPTH_BIAS, 1, 0 }, { GL_ZOOM_X, 1, 0 }, { GL_ZOOM_Y, 1, 0 },
    { GL_READ_BUFFER, 1, 0 },
    /* 6.25 evaluators */
    { GL_MAP1_VERTEX_3, 1, 0 }, { GL_MAP2_TEXTURE_COORD_4, 1, 0 }, { GL_AUTO_NORMAL, 1, 0 },
    { GL_MAP1_GRID_DOMAIN, 2, 0 }, { GL_MAP2_GRID_DOMAIN, 4, 0 }, { GL_MAP1_GRID_SEGMENTS, 1, 0 },
    { GL_MAP2_GRID_SEGMENTS, 2, 0 },
    /* 6.26 hints */
    { GL_PERSPECTIVE_CORRECTION_HINT, 1, 0 }, { GL_POINT_SMOOTH_HINT, 1, 0 }, { GL_LINE_SMOOTH_HINT, 1, 0 },
    { GL_POLYGON_SMOOTH_HINT, 1, 0 }, { GL_FOG_HINT, 1, 0 },
    /* 6.27, 6.28 implementation-dependent values */
    { GL_MAX_LIGHTS, 1, 0 }, { GL_MAX_CLIP_PLANES, 1, 0 }, { GL_MAX_MODELVIEW_STACK_DEPTH, 1, 0 },
    { GL_MAX_PROJECTION_STACK_DEPTH, 1, 0 }, { GL_MAX_TEXTURE_STACK_DEPTH, 1, 0 }, { GL_SUBPIXEL_BITS, 1, 0 },
    { GL_MAX_LIST_NESTING, 1, 0 }, { GL_MAX_EVAL_ORDER, 1, 0 }, { GL_MAX_VIEWPORT_DIMS, 2, 0 },
    { GL_MAX_ATTRIB_STACK_DEPTH, 1, 0 }, { GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1, 0 }, { GL_MAX_NAME_STACK_DEPTH, 1, 0 },
    { GL_ALIASED_POINT_SIZE_RANGE, 2, 0 }, { GL_POINT_SIZE_RANGE, 2, 0 }, { GL_POINT_SIZE_GRANULARITY, 1, 0 },
    { GL_ALIASED_LINE_WIDTH_RANGE, 2, 0 }, { GL_LINE_WIDTH_RANGE, 2, 0 }, { GL_LINE_WIDTH_GRANULARITY, 1, 0 },
    { GL_RGBA_MODE, 1, 0 }, { GL_INDEX_MODE, 1, 0 }, { GL_DOUBLEBUFFER, 1, 0 }, { GL_STEREO, 1, 0 },
    { GL_AUX_BUFFERS, 1, 0 }, { GL_RED_BITS, 1, 0 }, { GL_GREEN_BITS, 1, 0 }, { GL_BLUE_BITS, 1, 0 },
    { GL_ALPHA_BITS, 1, 0 }, { GL_INDEX_BITS, 1, 0 }, { GL_DEPTH_BITS, 1, 0 }, { GL_STENCIL_BITS, 1, 0 },
    { GL_ACCUM_RED_BITS, 1, 0 },
    /* 6.29-6.31 miscellaneous */
    { GL_LIST_BASE, 1, 0 }, { GL_LIST_INDEX, 1, 0 }, { GL_LIST_MODE, 1, 0 }, { GL_ATTRIB_STACK_DEPTH, 1, 0 },
    { GL_CLIENT_ATTRIB_STACK_DEPTH, 1, 0 }, { GL_NAME_STACK_DEPTH, 1, 0 }, { GL_RENDER_MODE, 1, 0 },
    { GL_FEEDBACK_BUFFER_SIZE, 1, 0 }, { GL_FEEDBACK_BUFFER_TYPE, 1, 0 }, { GL_SELECTION_BUFFER_SIZE, 1, 0 },
    /* 6.15, 6.22-6.26 multisample and texturing */
    { GL_TEXTURE_1D, 1, 0 }, { GL_TEXTURE_2D, 1, 0 }, { GL_TEXTURE_3D, 1, 0 }, { GL_TEXTURE_CUBE_MAP, 1, 0 },
    { GL_TEXTURE_BINDING_1D, 1, 0 }, { GL_TEXTURE_BINDING_2D, 1, 0 }, { GL_TEXTURE_BINDING_3D, 1, 0 },
    { GL_TEXTURE_BINDING_CUBE_MAP, 1, 0 }, { GL_TEXTURE_GEN_S, 1, 0 }, { GL_TEXTURE_GEN_Q, 1, 0 },
    { GL_ACTIVE_TEXTURE, 1, 0 }, { GL_CLIENT_ACTIVE_TEXTURE, 1, 0 }, { GL_MAX_TEXTURE_UNITS, 1, 0 },
    { GL_MAX_TEXTURE_SIZE, 1, 0 }, { GL_MAX_3D_TEXTURE_SIZE, 1, 0 }, { GL_MAX_CUBE_MAP_TEXTURE_SIZE, 1, 0 },
    { GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1, 0 }, { GL_TEXTURE_COMPRESSION_HINT, 1, 0 },
    { GL_MULTISAMPLE, 1, 0 }, { GL_SAMPLE_COVERAGE, 1, 0 }, { GL_SAMPLE_COVERAGE_VALUE, 1, 0 },
    { GL_SAMPLE_COVERAGE_INVERT, 1, 0 }, { GL_SAMPLE_BUFFERS, 1, 0 }, { GL_SAMPLES, 1, 0 },
    { GL_POINT_SMOOTH, 1, 0 }, { GL_LINE_SMOOTH, 1, 0 }, { GL_POLYGON_SMOOTH, 1, 0 },
    { GL_MAX_ELEMENTS_VERTICES, 1, 0 }, { GL_MAX_ELEMENTS_INDICES, 1, 0 },
    /* GL 1.4 */
    { GL_FOG_COORD_SRC, 1, 0 }, { GL_CURRENT_FOG_COORD, 1, 0 }, { GL_FOG_COORD_ARRAY, 1, 0 },
    { GL_FOG_COORD_ARRAY_TYPE, 1, 0 }, { GL_FOG_COORD_ARRAY_STRIDE, 1, 0 }, { GL_POINT_SIZE_MIN, 1, 0 },
    { GL_POINT_SIZE_MAX, 1, 0 }, { GL_POINT_FADE_THRESHOLD_SIZE, 1, 0 }, { GL_POINT_DISTANCE_ATTENUATION, 3, 0 },
    { GL_MAX_TEXTURE_LOD_BIAS, 1, 0 }, { GL_GENERATE_MIPMAP_HINT, 1, 0 }, { GL_BLEND_EQUATION_ALPHA, 1, 0 },
};

/* GL 1.5 and 2.0 state of features not present: every form must say so */
static const GLenum absent[] = {
    GL_POINT_SPRITE, GL_MAX_DRAW_BUFFERS, GL_CURRENT_PROGRAM,
};

static void move_state(void)
{
    glColor4f(0.25f, -0.5f, 1.5f, 0.75f);
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glNormal3f(0.3f, -0.6f, 0.2f);
    glTexCoord4f(1.5f, -2.25f, 3, 1);
    glRasterPos3f(0.25f, 0.5f, 0.1f);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(33, 1, 2, 3);
    glTranslatef(0.4f, -2.6f, 7.5f);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1.5, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glDepthRange(0.2, 0.7);
    float amb[4] = { 0.3f, -0.2f, 0.9f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glPolygonOffset(1.5f, -2.5f);
    glLineWidth(2.5f);
    glPointSize(3.5f);
    glClearColor(0.1f, 0.6f, 0.35f, 0.9f);
    glClearDepth(0.3);
    glPixelTransferf(GL_RED_SCALE, -1.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.75f);
    glPixelZoom(-2.5f, 0.5f);
    glMapGrid2d(3, -0.5, 2.5, 4, 1, 2);
    glEnable(GL_CULL_FACE);
    glAlphaFunc(GL_GEQUAL, 0.35f);
    glStencilFunc(GL_NOTEQUAL, 3, 0x7f);
    glStencilOp(GL_INCR, GL_DECR_WRAP, GL_INVERT);
    glStencilMask(0x0f);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_DST_ALPHA);
    glBlendEquation(GL_MAX);
    glBlendColor(0.2f, 0.4f, 0.6f, 0.8f);
    glLogicOp(GL_XOR);
    glIndexf(3.5f);
    glIndexMask(0xf0f0);
    glClearIndex(2.25f);
    glClearAccum(-0.5f, 0.25f, 1.5f, -3);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -2.5f);
    glFogf(GL_FOG_END, 12.75f);
    glFogf(GL_FOG_DENSITY, 0.3f);
    glFogf(GL_FOG_INDEX, 4);
    static const GLfloat fogc[4] = { 0.1f, 0.5f, 0.9f, 0.7f };
    glFogfv(GL_FOG_COLOR, fogc);
    static const GLfloat map8[8] = { 0, 0.25f, 0.5f, 1, 1, 0.5f, 0.25f, 0 };
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, map8);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, map8);
    glEnable(GL_BLEND);
    glDisable(GL_DITHER);
    static float va[12];
    glVertexPointer(3, GL_FLOAT, 16, va);
    glEnableClientState(GL_VERTEX_ARRAY);
}

int main(void)
{
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16)) return 2;
    for (int pass = 0; pass < 2; pass++) {
        if (pass) move_state();
        for (unsigned i = 0; i < sizeof table / sizeof table[0]; i++) {
            const struct q *t = &table[i];
            GLdouble d[20]; GLfloat f[20]; GLint n[20]; GLboolean b[20];
            for (int k = 0; k < 20; k++) { d[k] = -12345.5; f[k] = -12345.5f; n[k] = -12345; b[k] = 77; }
            glGetDoublev(t->pname, d);
            glGetFloatv(t->pname, f);
            glGetIntegerv(t->pname, n);
            glGetBooleanv(t->pname, b);
            GLenum e = glGetError();
            CHECK(e == GL_NO_ERROR, "pname 0x%x: error 0x%x", t->pname, e);
            for (int k = 0; k < 20; k++) {
                int inside = k < t->count;
                CHECK(inside ? d[k] != -12345.5 : d[k] == -12345.5, "pname 0x%x: value %d %s", t->pname, k,
                      inside ? "not written" : "written past the count");
                CHECK(inside ? b[k] != 77 : b[k] == 77, "pname 0x%x: boolean %d", t->pname, k);
                if (!inside) continue;
                CHECK(f[k] == (GLfloat)d[k], "pname 0x%x[%d]: float %g, double %g", t->pname, k, f[k], d[k]);
                CHECK(b[k] == (d[k] != 0.0 ? GL_TRUE : GL_FALSE), "pname 0x%x[%d]: boolean", t->pname, k);
                /* normalized 1: linear onto the integers; 2: an unsigned mask, its bits */
                double want = t->normalized == 1 ? d[k] * 2147483647.0
                            : t->normalized == 2 && d[k] > 2147483647.0 ? d[k] - 4294967296.0 : d[k];
                double tol = t->normalized == 1 ? 1.0 : 0.5;
                if (want > 2147483647.0) want = 2147483647.0;
                if (want < -2147483648.0) want = -2147483648.0;
                CHECK(fabs((double)n[k] - want) <= tol, "pname 0x%x[%d]: integer %d for %.9g", t->pname, k, n[k], d[k]);
            }
        }
    }
    for (unsigned i = 0; i < sizeof absent / sizeof absent[0]; i++) {
        GLdouble d = 9; GLfloat f = 9; GLint n = 9; GLboolean b = 9;
        glGetDoublev(absent[i], &d); CHECK_ERROR(GL_INVALID_ENUM);
        glGetFloatv(absent[i], &f); CHECK_ERROR(GL_INVALID_ENUM);
        glGetIntegerv(absent[i], &n); CHECK_ERROR(GL_INVALID_ENUM);
        glGetBooleanv(absent[i], &b); CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(d == 9 && f == 9 && n == 9 && b == 9, "0x%x: an absent query wrote", absent[i]);
        glIsEnabled(absent[i]);
        glGetError();
    }
    /* the raster index keeps its initial value in RGBA mode (2.13; found
     * missing by the differential run) */
    glIndexf(5);
    glRasterPos2f(0, 0);
    GLfloat raster_index = 0;
    glGetFloatv(GL_CURRENT_RASTER_INDEX, &raster_index);
    CHECK(raster_index == 1.0f, "GL_CURRENT_RASTER_INDEX %g", raster_index);
    /* the extension string names what exists, and nothing of what does not */
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_EXT_vertex_array") && strstr(ext, "GL_ARB_window_pos") &&
          strstr(ext, "GL_EXT_blend_minmax") && strstr(ext, "GL_EXT_stencil_wrap") &&
          strstr(ext, "GL_ARB_multitexture") && strstr(ext, "GL_ARB_texture_env_combine") &&
          strstr(ext, "GL_ARB_depth_texture") && strstr(ext, "GL_EXT_fog_coord") &&
          strstr(ext, "GL_ARB_vertex_buffer_object") && !strstr(ext, "pixel_buffer_object") &&
          !strstr(ext, "compression") && strstr(ext, "GL_ARB_multisample") && strstr(ext, "GL_EXT_framebuffer_multisample") &&
          strstr(ext, "GL_ARB_occlusion_query") && strstr(ext, "GL_EXT_framebuffer_object"), "extensions: %s", ext ? ext : "");
    /* each claimed extension's entry points resolve */
    static const struct { const char *ext, *fn; } needs[] = {
        { "GL_ARB_multitexture", "glActiveTextureARB" }, { "GL_ARB_multitexture", "glClientActiveTextureARB" },
        { "GL_ARB_multitexture", "glMultiTexCoord4fvARB" }, { "GL_ARB_multitexture", "glMultiTexCoord1sARB" },
        { "GL_ARB_transpose_matrix", "glLoadTransposeMatrixfARB" }, { "GL_ARB_transpose_matrix", "glMultTransposeMatrixdARB" },
        { "GL_EXT_texture3D", "glTexImage3DEXT" }, { "GL_EXT_texture3D", "glTexSubImage3DEXT" }, { "GL_ARB_window_pos", "glWindowPos3fARB" },
        { "GL_EXT_vertex_array", "glColorPointerEXT" }, { "GL_EXT_fog_coord", "glFogCoordfEXT" },
        { "GL_EXT_fog_coord", "glFogCoordPointerEXT" }, { "GL_ARB_point_parameters", "glPointParameterfvARB" },
        { "GL_EXT_point_parameters", "glPointParameterfEXT" }, { "GL_EXT_blend_equation_separate", "glBlendEquationSeparateEXT" },
        { "GL_ARB_multisample", "glSampleCoverageARB" }, { "GL_EXT_framebuffer_multisample", "glRenderbufferStorageMultisampleEXT" },
        { "GL_ARB_vertex_buffer_object", "glBindBufferARB" }, { "GL_ARB_vertex_buffer_object", "glMapBufferARB" },
        { "GL_ARB_vertex_buffer_object", "glGetBufferPointervARB" }, { "GL_ARB_vertex_buffer_object", "glGetBufferSubDataARB" },
        { "GL_ARB_occlusion_query", "glGenQueriesARB" }, { "GL_ARB_occlusion_query", "glDeleteQueriesARB" },
        { "GL_ARB_occlusion_query", "glIsQueryARB" }, { "GL_ARB_occlusion_query", "glBeginQueryARB" },
        { "GL_ARB_occlusion_query", "glEndQueryARB" }, { "GL_ARB_occlusion_query", "glGetQueryivARB" },
        { "GL_ARB_occlusion_query", "glGetQueryObjectivARB" }, { "GL_ARB_occlusion_query", "glGetQueryObjectuivARB" },
        { "GL_EXT_framebuffer_object", "glGenFramebuffersEXT" }, { "GL_EXT_framebuffer_object", "glRenderbufferStorageEXT" },
        { "GL_EXT_framebuffer_object", "glFramebufferTexture3DEXT" }, { "GL_EXT_framebuffer_object", "glGenerateMipmapEXT" },
    };
    for (unsigned i = 0; i < sizeof needs / sizeof needs[0]; i++)
        CHECK(!ext || !strstr(ext, needs[i].ext) || OSMesaGetProcAddress(needs[i].fn), "%s without %s", needs[i].ext, needs[i].fn);
    /* the blend extensions' entry points exist and are the core ones */
    void (*eq)(GLenum) = (void (*)(GLenum))OSMesaGetProcAddress("glBlendEquationEXT");
    void (*col)(GLfloat, GLfloat, GLfloat, GLfloat) =
        (void (*)(GLfloat, GLfloat, GLfloat, GLfloat))OSMesaGetProcAddress("glBlendColorEXT");
    void (*sep)(GLenum, GLenum, GLenum, GLenum) =
        (void (*)(GLenum, GLenum, GLenum, GLenum))OSMesaGetProcAddress("glBlendFuncSeparateEXT");
    CHECK(eq && col && sep, "EXT_blend_* entry points");
    if (eq && col && sep) {
        eq(GL_MIN_EXT);
        col(0.5f, 0, 0, 0);
        sep(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);
        GLint e = 0, da = 0;
        GLfloat bc[4];
        glGetIntegerv(GL_BLEND_EQUATION_EXT, &e);
        glGetIntegerv(GL_BLEND_DST_ALPHA_EXT, &da);
        glGetFloatv(GL_BLEND_COLOR_EXT, bc);
        CHECK(e == GL_MIN && da == GL_ONE && bc[0] == 0.5f, "through the EXT names");
    }
    const char *ver = (const char *)glGetString(GL_VERSION);
    CHECK(ver && strncmp(ver, "1.5 ", 4) == 0, "GL_VERSION %s: 1.5, buffer objects and occlusion queries", ver ? ver : "");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_queries");
}
