/* test_texture.c: texturing (issue 6), exactly, against values worked out
 * here from the spec's equations (GL 2.1, 3.8), not from the library.
 *
 * Texels are sampled through one-pixel points: a point's texture
 * coordinates are constant, lambda is -infinity, so the magnification
 * filter applies (3.8.9) at exactly the coordinates given. Minification and
 * mipmap selection use screen-aligned quads whose lambda is known in
 * closed form: a w-texel texture over a p-pixel quad has rho = w / p.
 *
 *   objects and errors, images and queries, filters, wraps, borders,
 *   mipmaps and the LOD clamps, every environment and base format,
 *   COMBINE with every function and the crossbar, the colour sum after
 *   texturing, texgen and the texture matrix, two units, 1D / 3D / cube
 *   maps, display lists and glPushAttrib, textured pixel rectangles. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "../common/check.h"
#include "../common/osmesa_fixture.h"

#include <string.h>

static void clear(void)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void read_px(int x, int y, GLubyte out[4]) { glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out); }

static int ub(double v) { v = v < 0 ? 0 : v > 1 ? 1 : v; return (int)floor(v * 255.0 + 0.5); }

/* near: every channel within tol of the expected [0, 1] colour */
static int near4(const GLubyte *p, const double *e, int tol)
{
    for (int k = 0; k < 4; k++)
        if (abs(p[k] - ub(e[k])) > tol) return 0;
    return 1;
}

/* The colour a one-pixel point at pixel (8, 8) gets with these texture
 * coordinates (unit 0). */
static void sample_point(float s, float t, float r, GLubyte out[4])
{
    clear();
    glBegin(GL_POINTS);
    glTexCoord3f(s, t, r);
    glVertex2f(8.5f, 8.5f);
    glEnd();
    read_px(8, 8, out);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* texel (i, j) of the 4x4 test image: distinct values, alpha too */
static void texel4(int i, int j, double c[4])
{
    c[0] = (16 * i + 40) / 255.0;
    c[1] = (200 - 30 * j) / 255.0;
    c[2] = ((i + j) & 1 ? 230 : 20) / 255.0;
    c[3] = (255 - 10 * i - 40 * j) / 255.0;
}

static GLuint image4(GLenum min, GLenum mag)
{
    GLubyte img[4 * 4 * 4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            double c[4];
            texel4(i, j, c);
            for (int k = 0; k < 4; k++) img[4 * (j * 4 + i) + k] = (GLubyte)ub(c[k]);
        }
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
    return t;
}

/* ---- objects, images and their queries ---- */

/* tables 6.25 and 6.26: a unit's environment and texgen defaults */
static void test_unit_defaults(void)
{
    static const struct { GLenum pname; GLint want; } env[] = {
        { GL_TEXTURE_ENV_MODE, GL_MODULATE }, { GL_COMBINE_RGB, GL_MODULATE }, { GL_COMBINE_ALPHA, GL_MODULATE },
        { GL_SRC0_RGB, GL_TEXTURE }, { GL_SRC1_RGB, GL_PREVIOUS }, { GL_SRC2_RGB, GL_CONSTANT },
        { GL_SRC0_ALPHA, GL_TEXTURE }, { GL_SRC1_ALPHA, GL_PREVIOUS }, { GL_SRC2_ALPHA, GL_CONSTANT },
        { GL_OPERAND0_RGB, GL_SRC_COLOR }, { GL_OPERAND1_RGB, GL_SRC_COLOR }, { GL_OPERAND2_RGB, GL_SRC_ALPHA },
        { GL_OPERAND0_ALPHA, GL_SRC_ALPHA }, { GL_OPERAND2_ALPHA, GL_SRC_ALPHA }, { GL_RGB_SCALE, 1 },
        { GL_ALPHA_SCALE, 1 },
    };
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        for (unsigned i = 0; i < sizeof env / sizeof env[0]; i++) {
            GLint v = -1;
            glGetTexEnviv(GL_TEXTURE_ENV, env[i].pname, &v);
            CHECK(v == env[i].want, "unit %d env 0x%x: 0x%x", u, env[i].pname, v);
        }
        GLfloat c[4] = { 9, 9, 9, 9 }, bias = 9;
        glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
        CHECK(c[0] == 0 && c[3] == 0 && bias == 0, "env colour and LOD bias zero");
        for (GLenum coord = GL_S; coord <= GL_Q; coord++) {
            GLint mode = 0;
            GLfloat op[4], ep[4];
            glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
            glGetTexGenfv(coord, GL_OBJECT_PLANE, op);
            glGetTexGenfv(coord, GL_EYE_PLANE, ep);
            int c0 = (int)(coord - GL_S);
            for (int k = 0; k < 4; k++) {
                float want = c0 < 2 && k == c0 ? 1.0f : 0.0f;
                CHECK(op[k] == want && ep[k] == want, "unit %d plane %d[%d]", u, c0, k);
            }
            CHECK(mode == GL_EYE_LINEAR && !glIsEnabled(GL_TEXTURE_GEN_S + (GLenum)c0), "unit %d texgen %d", u, c0);
        }
        CHECK(!glIsEnabled(GL_TEXTURE_1D) && !glIsEnabled(GL_TEXTURE_2D) && !glIsEnabled(GL_TEXTURE_3D) &&
              !glIsEnabled(GL_TEXTURE_CUBE_MAP), "unit %d: no target enabled", u);
    }
    glActiveTexture(GL_TEXTURE0);
}

static void test_objects(void)
{
    GLuint t[3];
    glGenTextures(3, t);
    CHECK(t[0] && t[1] && t[2] && t[0] != t[1] && t[1] != t[2], "distinct names");
    CHECK(!glIsTexture(t[0]), "a generated name is no texture until bound");
    glBindTexture(GL_TEXTURE_2D, t[0]);
    CHECK(glIsTexture(t[0]), "bound");
    GLint b = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    CHECK_EQ_INT(b, t[0]);
    glBindTexture(GL_TEXTURE_1D, t[0]); CHECK_ERROR(GL_INVALID_OPERATION); /* 3.8.12: another target */
    glBindTexture(GL_TEXTURE_2D + 99, t[0]); CHECK_ERROR(GL_INVALID_ENUM);
    glGenTextures(-1, t); CHECK_ERROR(GL_INVALID_VALUE);
    /* table 6.23 defaults */
    GLint v;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v); CHECK_EQ_INT(v, GL_NEAREST_MIPMAP_LINEAR);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v); CHECK_EQ_INT(v, GL_LINEAR);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v); CHECK_EQ_INT(v, GL_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, &v); CHECK_EQ_INT(v, GL_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v); CHECK_EQ_INT(v, 1000);
    GLfloat f[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, f); CHECK(f[0] == -1000, "MIN_LOD");
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f); CHECK(f[0] == 1, "PRIORITY");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, &v); CHECK_EQ_INT(v, GL_TRUE);
    /* parameter errors */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); CHECK_ERROR(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); CHECK_ERROR(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1); CHECK_ERROR(GL_INVALID_VALUE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0); CHECK_ERROR(GL_INVALID_ENUM); /* a vector */
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); CHECK_ERROR(GL_INVALID_ENUM);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, &v); CHECK_ERROR(GL_INVALID_ENUM);
    static const GLfloat bc[4] = { 2, -1, 0.5f, 0.25f };
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
    CHECK(f[0] == 1 && f[1] == 0 && f[2] == 0.5f && f[3] == 0.25f, "border colour clamped: %g %g", f[0], f[1]);
    /* residency and priorities */
    GLboolean res[2] = { 7, 7 };
    CHECK(glAreTexturesResident(1, t, res) == GL_TRUE && res[0] == 7, "resident");
    glAreTexturesResident(2, t, res); CHECK_ERROR(GL_INVALID_VALUE); /* t[1] is not a texture yet */
    const GLclampf pr[1] = { 0.25f };
    glPrioritizeTextures(1, t, pr);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f); CHECK(f[0] == 0.25f, "priority");
    /* deleting a bound texture binds the default (3.8.12) */
    glDeleteTextures(1, t);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b); CHECK_EQ_INT(b, 0);
    CHECK(!glIsTexture(t[0]), "deleted");
    glDeleteTextures(2, t + 1);
    CHECK_ERROR(GL_NO_ERROR);
}

static void test_images(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    GLubyte img[8 * 8 * 4];
    for (int i = 0; i < (int)sizeof img; i++) img[i] = (GLubyte)(i * 7);
    /* 3.8.1's errors, none of which changes the image */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4097, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE); /* no inner texel */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img); CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img); CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_RGBA, GL_FLOAT, img); CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, img); CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); CHECK_ERROR(GL_INVALID_VALUE);
    GLint w, h, fmt, rb, lb;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &fmt);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &rb);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_LUMINANCE_SIZE, &lb);
    CHECK(w == 8 && h == 8 && fmt == GL_RGBA && rb == 8 && lb == 0, "level 0: %d %d 0x%x %d %d", w, h, fmt, rb, lb);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT, &fmt);
    CHECK(w == 0 && fmt == 1, "an undefined level: %d 0x%x", w, fmt); /* table 6.20 */
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 40, GL_TEXTURE_WIDTH, &w); CHECK_ERROR(GL_INVALID_VALUE);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &w); CHECK_ERROR(GL_INVALID_OPERATION);
    /* glGetTexImage gives the image back */
    GLubyte back[8 * 8 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(memcmp(back, img, sizeof img) == 0, "glGetTexImage");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, back); CHECK_ERROR(GL_INVALID_ENUM);
    /* glTexSubImage, BGRA, and its region errors */
    const GLubyte sub[2 * 4] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 7, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, sub);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 7, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub); CHECK_ERROR(GL_INVALID_VALUE);
    glTexSubImage2D(GL_TEXTURE_2D, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub); CHECK_ERROR(GL_INVALID_OPERATION);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    const GLubyte *p = back + 4 * 63;
    CHECK(p[0] == 3 && p[1] == 2 && p[2] == 1 && p[3] == 4, "sub-image in BGRA: %d %d %d %d", p[0], p[1], p[2], p[3]);
    /* packed types, both ways (table 3.8): 5_6_5 R in the high bits */
    const GLushort px565 = (GLushort)(31u << 11 | 0u << 5 | 16u);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &px565);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[0] == 255 && back[1] == 0 && back[2] == ub(16.0 / 31) && back[3] == 255, "5_6_5: %d %d %d", back[0], back[1], back[2]);
    GLushort out4444 = 0;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &out4444);
    CHECK(out4444 == (GLushort)(15u << 12 | 0u << 8 | 8u << 4 | 15u), "4_4_4_4 out: 0x%x", out4444);
    GLuint out8888r = 0;
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, &out8888r);
    CHECK(out8888r == (0xffu << 24 | 0xffu << 16 | 0u << 8 | (GLuint)ub(16.0 / 31)), "BGRA 8_8_8_8_REV: 0x%x", out8888r);
    /* base formats as glGetTexImage returns them (L and I in R, 6.1.4) */
    static const struct { GLenum internal; int r, g, b, a; } bases[] = {
        { GL_ALPHA, 0, 0, 0, 40 }, { GL_LUMINANCE, 200, 0, 0, 255 }, { GL_LUMINANCE_ALPHA, 200, 0, 0, 40 },
        { GL_INTENSITY, 200, 0, 0, 255 }, { GL_RGB, 200, 100, 50, 255 }, { 4, 200, 100, 50, 40 },
        { GL_R3_G3_B2, 200, 100, 50, 255 }, { GL_LUMINANCE12_ALPHA4, 200, 0, 0, 40 },
    };
    const GLubyte one[4] = { 200, 100, 50, 40 };
    for (unsigned i = 0; i < sizeof bases / sizeof bases[0]; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)bases[i].internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, one);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        CHECK(back[0] == bases[i].r && back[1] == bases[i].g && back[2] == bases[i].b && back[3] == bases[i].a,
              "base 0x%x: %d %d %d %d", bases[i].internal, back[0], back[1], back[2], back[3]);
    }
    /* proxies: a size the implementation cannot take reads back as 0, no error */
    GLint maxs = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxs);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 64);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 1, GL_RGBA, maxs, maxs, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 0, "a proxy too large for its level: %d", w);
    CHECK_ERROR(GL_NO_ERROR);
    glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back); CHECK_ERROR(GL_INVALID_ENUM);
    /* no compressed formats: each is refused */
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, img); CHECK_ERROR(GL_INVALID_ENUM);
    GLint ncf = -1;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &ncf); CHECK_EQ_INT(ncf, 0);
    glDeleteTextures(1, &t);
}

/* ---- filters and wraps, through points ---- */

static void test_filters_and_wraps(void)
{
    GLuint t = image4(GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLubyte p[4];
    double c[4];
    /* NEAREST: the texel containing (u, v) = (4 s, 4 t) */
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            sample_point((i + 0.3f) / 4, (j + 0.8f) / 4, 0, p);
            texel4(i, j, c);
            CHECK(near4(p, c, 0), "NEAREST texel %d,%d: %d %d %d %d", i, j, p[0], p[1], p[2], p[3]);
        }
    /* LINEAR: the four texels around (u - 1/2, v - 1/2) with weights
     * alpha = frac(u - 1/2), beta = frac(v - 1/2) (3.8.8) */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const double s = 0.4, tt = 0.7; /* u - 1/2 = 1.1, v - 1/2 = 2.3 */
    sample_point((float)s, (float)tt, 0, p);
    double a = 4 * (double)(float)s - 0.5 - 1, b = 4 * (double)(float)tt - 0.5 - 2, t00[4], t10[4], t01[4], t11[4];
    texel4(1, 2, t00); texel4(2, 2, t10); texel4(1, 3, t01); texel4(2, 3, t11);
    for (int k = 0; k < 4; k++)
        c[k] = (1 - a) * (1 - b) * t00[k] + a * (1 - b) * t10[k] + (1 - a) * b * t01[k] + a * b * t11[k];
    CHECK(near4(p, c, 0), "LINEAR: %d %d %d %d vs %d %d %d %d", p[0], p[1], p[2], p[3], ub(c[0]), ub(c[1]), ub(c[2]), ub(c[3]));

    /* wraps at s = -0.1 (u - 1/2 = -0.9: texels -1 and 0, alpha 0.1) and t = 0.5 */
    static const GLfloat border[4] = { 1, 0, 1, 0.5f };
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    double bord[4] = { 1, 0, 1, 0.5 };
    struct { GLenum mode; double s; int i0, i1; double alpha; int border0; } w[] = {
        /* REPEAT: s = 0.9, u - 1/2 = 3.1: texels 3 and 0 (mod 4) */
        { GL_REPEAT, -0.1, 3, 0, 0.1, 0 },
        /* CLAMP: s = 0, u - 1/2 = -0.5: the border colour and texel 0, half each */
        { GL_CLAMP, -0.1, -1, 0, 0.5, 1 },
        /* CLAMP_TO_EDGE: s = 1/8, u - 1/2 = 0: texel 0 */
        { GL_CLAMP_TO_EDGE, -0.1, 0, 1, 0.0, 0 },
        /* CLAMP_TO_BORDER: s = -0.1 stays (>= -1/8): u - 1/2 = -0.9, border and texel 0 */
        { GL_CLAMP_TO_BORDER, -0.1, -1, 0, 0.1, 1 },
        /* MIRRORED_REPEAT: s = 0.1, u - 1/2 = -0.1 clamped to the edge: texel 0 */
        { GL_MIRRORED_REPEAT, -0.1, 0, 0, 0.0, 0 },
    };
    for (unsigned m = 0; m < sizeof w / sizeof w[0]; m++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)w[m].mode);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        sample_point((float)w[m].s, 0.5f, 0, p);
        /* t = 0.5: v - 1/2 = 1.5, rows 1 and 2 half each */
        double e[4], x0[4], x1[4], y0[4], y1[4];
        if (w[m].border0) { memcpy(x0, bord, sizeof x0); memcpy(x1, bord, sizeof x1); }
        else { texel4(w[m].i0, 1, x0); texel4(w[m].i0, 2, x1); }
        texel4(w[m].i1, 1, y0); texel4(w[m].i1, 2, y1);
        double al = (double)(float)w[m].alpha;
        if (w[m].mode == GL_REPEAT) al = 4 * ((double)(float)-0.1 + 1.0) - 3.5; /* frac(4 frac(s) - 1/2) */
        if (w[m].mode == GL_CLAMP_TO_BORDER) al = 4 * (double)(float)-0.1 - 0.5 + 1.0;
        for (int k = 0; k < 4; k++)
            e[k] = (1 - al) * 0.5 * (x0[k] + x1[k]) + al * 0.5 * (y0[k] + y1[k]);
        CHECK(near4(p, e, 1), "wrap 0x%x: %d %d %d %d vs %d %d %d %d", w[m].mode, p[0], p[1], p[2], p[3],
              ub(e[0]), ub(e[1]), ub(e[2]), ub(e[3]));
    }
    /* NEAREST at the edges: s = 1 is the last texel under CLAMP; beyond
     * [-1/8, 9/8] clamps to the border colour under CLAMP_TO_BORDER */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    sample_point(1.0f, 0.1f, 0, p);
    texel4(3, 0, c);
    CHECK(near4(p, c, 0), "CLAMP, s = 1: the last texel");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    sample_point(1.5f, 0.1f, 0, p);
    CHECK(near4(p, bord, 0), "CLAMP_TO_BORDER beyond: the border colour %d %d %d %d", p[0], p[1], p[2], p[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    sample_point(-2.6f, 0.1f, 0, p); /* frac = 0.4: texel 1 */
    texel4(1, 0, c);
    CHECK(near4(p, c, 0), "REPEAT of a negative s");
    glDeleteTextures(1, &t);

    /* a border: texels at i = -1 and i = 4 are the image's own (3.8.8) */
    GLubyte bimg[6 * 6 * 4];
    for (int j = 0; j < 6; j++)
        for (int i = 0; i < 6; i++) {
            GLubyte *q = bimg + 4 * (j * 6 + i);
            int edge = i == 0 || j == 0 || i == 5 || j == 5;
            q[0] = (GLubyte)(edge ? 250 : 10 * i); q[1] = (GLubyte)(edge ? 5 : 20 * j); q[2] = 77; q[3] = 255;
        }
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, bimg);
    GLint bw = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &bw);
    CHECK_EQ_INT(bw, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    sample_point(0.0f, 0.375f, 0, p); /* u - 1/2 = -0.5: border texel and texel 0; v - 1/2 = 1 */
    double e[4] = { (0.5 * 250 + 0.5 * 10) / 255.0, (0.5 * 5 + 0.5 * 40) / 255.0, 77 / 255.0, 1 };
    CHECK(near4(p, e, 1), "border texels: %d %d %d vs %d %d", p[0], p[1], p[2], ub(e[0]), ub(e[1]));
    glDeleteTextures(1, &t);
    glDisable(GL_TEXTURE_2D);
}

/* ---- mipmaps: lambda from screen-aligned quads ---- */

static const GLubyte level_color[7][4] = {
    { 255, 0, 0, 255 }, { 0, 255, 0, 255 }, { 0, 0, 255, 255 }, { 255, 255, 0, 255 },
    { 0, 255, 255, 255 }, { 255, 0, 255, 255 }, { 128, 128, 128, 255 },
};

/* A 64x64 texture whose level k is the flat colour level_color[k]. */
static GLuint tinted_mipmaps(void)
{
    static GLubyte img[64 * 64 * 4];
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int level = 0, n = 64; n >= 1; level++, n /= 2) {
        for (int i = 0; i < n * n; i++) memcpy(img + 4 * i, level_color[level], 4);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    return t;
}

/* The colour at the centre of a p x p quad mapping the whole texture. */
static void quad_center(int p, GLubyte out[4])
{
    clear();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(1, 0); glVertex2f((float)p, 0);
    glTexCoord2f(1, 1); glVertex2f((float)p, (float)p);
    glTexCoord2f(0, 1); glVertex2f(0, (float)p);
    glEnd();
    read_px(p / 2, p / 2, out);
}

static void mix(int a, int b, double f, double out[4])
{
    for (int k = 0; k < 4; k++)
        out[k] = ((1 - f) * level_color[a][k] + f * level_color[b][k]) / 255.0;
}

static void test_mipmaps(void)
{
    GLuint t = tinted_mipmaps();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLubyte p[4];
    double e[4];
    /* a 24-pixel quad: rho = 64/24, lambda = log2(8/3) = 1.415 */
    double lambda = log2(64.0 / 24.0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    quad_center(24, p); /* d = ceil(lambda + 1/2) - 1 = 1 */
    mix(1, 1, 0, e);
    CHECK(near4(p, e, 0), "NEAREST_MIPMAP_NEAREST, lambda 1.415: level 1 (%d %d %d)", p[0], p[1], p[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    quad_center(24, p); /* levels 1 and 2, weight frac(lambda) */
    mix(1, 2, lambda - 1, e);
    CHECK(near4(p, e, 1), "LINEAR_MIPMAP_LINEAR: %d %d %d vs %d %d %d", p[0], p[1], p[2], ub(e[0]), ub(e[1]), ub(e[2]));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    quad_center(24, p);
    CHECK(near4(p, e, 1), "NEAREST_MIPMAP_LINEAR: %d %d %d", p[0], p[1], p[2]);
    /* a 10-pixel quad: lambda = log2(6.4) = 2.678; d = ceil(3.178) - 1 = 3 */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    quad_center(10, p);
    mix(3, 3, 0, e);
    CHECK(near4(p, e, 0), "LINEAR_MIPMAP_NEAREST, lambda 2.678: level 3 (%d %d %d)", p[0], p[1], p[2]);
    /* the LOD clamps (3.8.8) and the level range (3.8.9) */
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.25f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    quad_center(10, p);
    mix(1, 2, 0.25, e);
    CHECK(near4(p, e, 1), "MAX_LOD 1.25: %d %d %d", p[0], p[1], p[2]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    quad_center(10, p); /* rho comes from the base level: 16 / 10 */
    mix(2, 3, log2(16.0 / 10.0), e);
    CHECK(near4(p, e, 1), "BASE_LEVEL 2: %d %d %d vs %d %d %d", p[0], p[1], p[2], ub(e[0]), ub(e[1]), ub(e[2]));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2);
    quad_center(10, p);
    mix(2, 2, 0, e);
    CHECK(near4(p, e, 0), "MAX_LEVEL 2: level 2 only");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    /* magnification: lambda <= c; c = 1/2 for LINEAR with NEAREST_MIPMAP_NEAREST */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    quad_center(48, p); /* lambda = log2(4/3) = 0.415 <= 1/2: magnified, level 0 */
    mix(0, 0, 0, e);
    CHECK(near4(p, e, 0), "c = 1/2: magnification at lambda 0.415");
    /* incomplete: a level missing turns the unit off (3.8.10) */
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    quad_center(24, p);
    double cf[4] = { 0.2, 0.4, 0.6, 0.8 };
    CHECK(near4(p, cf, 1), "incomplete: untextured %d %d %d %d", p[0], p[1], p[2], p[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); /* complete again: one level */
    quad_center(24, p);
    mix(0, 0, 0, e);
    CHECK(near4(p, e, 0), "NEAREST needs the base level only");
    glColor4f(1, 1, 1, 1);
    glDeleteTextures(1, &t);
    glDisable(GL_TEXTURE_2D);
}

/* ---- environments (tables 3.22, 3.23) and COMBINE (3.8.13) ---- */

static void env_expect(GLenum mode, GLenum base, const double cf[4], const double ct[4], const double cc[4],
                       double out[4])
{
    int has_c = base != GL_ALPHA, has_a = base == GL_ALPHA || base == GL_LUMINANCE_ALPHA || base == GL_RGBA;
    memcpy(out, cf, 4 * sizeof *out);
    double l = ct[0]; /* L and I come from R of the RGBA texel given */
    double tc[4] = { base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY ? l : ct[0],
                     base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY ? l : ct[1],
                     base == GL_LUMINANCE || base == GL_LUMINANCE_ALPHA || base == GL_INTENSITY ? l : ct[2],
                     base == GL_INTENSITY ? l : ct[3] };
    if (base == GL_INTENSITY) {
        for (int k = 0; k < 4; k++)
            switch (mode) {
            case GL_REPLACE: out[k] = tc[k]; break;
            case GL_MODULATE: out[k] = cf[k] * tc[k]; break;
            case GL_BLEND: out[k] = cf[k] * (1 - tc[k]) + cc[k] * tc[k]; break;
            case GL_ADD: out[k] = fmin(1, cf[k] + tc[k]); break;
            }
        return;
    }
    for (int k = 0; k < 3 && has_c; k++)
        switch (mode) {
        case GL_REPLACE: out[k] = tc[k]; break;
        case GL_MODULATE: out[k] = cf[k] * tc[k]; break;
        case GL_DECAL: out[k] = base == GL_RGB ? tc[k] : cf[k] * (1 - tc[3]) + tc[k] * tc[3]; break;
        case GL_BLEND: out[k] = cf[k] * (1 - tc[k]) + cc[k] * tc[k]; break;
        case GL_ADD: out[k] = fmin(1, cf[k] + tc[k]); break;
        }
    if (has_a && mode != GL_DECAL)
        out[3] = mode == GL_REPLACE ? tc[3] : cf[3] * tc[3];
}

static void test_environments(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    const GLubyte texel[4] = { 200, 60, 140, 100 };
    const double ct[4] = { 200 / 255.0, 60 / 255.0, 140 / 255.0, 100 / 255.0 };
    const double cf[4] = { 0.8, 0.5, 0.25, 0.6 }, cc[4] = { 0.1, 0.9, 0.3, 0.7 };
    const GLfloat ccf[4] = { 0.1f, 0.9f, 0.3f, 0.7f };
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ccf);
    static const GLenum bases[6] = { GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA };
    static const GLenum modes[5] = { GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD };
    GLubyte p[4];
    for (int b = 0; b < 6; b++) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)bases[b], 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        for (int m = 0; m < 5; m++) {
            if (modes[m] == GL_DECAL && bases[b] != GL_RGB && bases[b] != GL_RGBA)
                continue; /* undefined */
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            glColor4d(cf[0], cf[1], cf[2], cf[3]);
            sample_point(0.5f, 0.5f, 0, p);
            double e[4];
            env_expect(modes[m], bases[b], cf, ct, cc, e);
            CHECK(near4(p, e, 1), "env 0x%x on 0x%x: %d %d %d %d vs %d %d %d %d", modes[m], bases[b],
                  p[0], p[1], p[2], p[3], ub(e[0]), ub(e[1]), ub(e[2]), ub(e[3]));
        }
    }
    /* COMBINE: each function, with the PRIMARY_COLOR, CONSTANT and TEXTURE
     * sources and each operand */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_RGB, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_ALPHA, GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, GL_SRC_ALPHA);
    double a0[4], a1[4], a2[4];
    for (int k = 0; k < 3; k++) { a0[k] = ct[k]; a1[k] = 1 - cf[k]; a2[k] = cc[3]; }
    a0[3] = ct[3]; a1[3] = 1 - cf[3]; a2[3] = cc[3];
    static const GLenum funcs[8] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                                     GL_DOT3_RGB, GL_DOT3_RGBA };
    for (int f = 0; f < 8; f++)
        for (int scale = 1; scale <= 4; scale *= 2) {
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)funcs[f]);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)(f < 6 ? funcs[f] : GL_MODULATE));
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, (float)scale);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, (float)(scale == 4 ? 2 : 1));
            glColor4d(cf[0], cf[1], cf[2], cf[3]);
            sample_point(0.5f, 0.5f, 0, p);
            double e[4];
            for (int k = 0; k < 4; k++) {
                GLenum fn = k == 3 && f >= 6 ? GL_MODULATE : funcs[f];
                double v;
                switch (fn) {
                case GL_REPLACE: v = a0[k]; break;
                case GL_MODULATE: v = a0[k] * a1[k]; break;
                case GL_ADD: v = a0[k] + a1[k]; break;
                case GL_ADD_SIGNED: v = a0[k] + a1[k] - 0.5; break;
                case GL_INTERPOLATE: v = a0[k] * a2[k] + a1[k] * (1 - a2[k]); break;
                case GL_SUBTRACT: v = a0[k] - a1[k]; break;
                default: v = 4 * ((a0[0] - 0.5) * (a1[0] - 0.5) + (a0[1] - 0.5) * (a1[1] - 0.5) + (a0[2] - 0.5) * (a1[2] - 0.5));
                }
                if (k == 3 && funcs[f] == GL_DOT3_RGBA) /* the dot product is the alpha too */
                    v = 4 * ((a0[0] - 0.5) * (a1[0] - 0.5) + (a0[1] - 0.5) * (a1[1] - 0.5) + (a0[2] - 0.5) * (a1[2] - 0.5));
                e[k] = v * (k < 3 ? scale : (scale == 4 ? 2 : 1));
            }
            CHECK(near4(p, e, 1), "combine 0x%x scale %d: %d %d %d %d vs %d %d %d %d", funcs[f], scale,
                  p[0], p[1], p[2], p[3], ub(e[0]), ub(e[1]), ub(e[2]), ub(e[3]));
        }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); CHECK_ERROR(GL_INVALID_VALUE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); CHECK_ERROR(GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE0 + 5); CHECK_ERROR(GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV + 1, GL_TEXTURE_ENV_MODE, GL_ADD); CHECK_ERROR(GL_INVALID_ENUM);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0); CHECK_ERROR(GL_INVALID_ENUM);
    GLint mode;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode); CHECK_EQ_INT(mode, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
    glColor4f(1, 1, 1, 1);
    glDeleteTextures(1, &t);
    glDisable(GL_TEXTURE_2D);
}

/* ---- the colour sum after texturing (3.9) ---- */

static void test_color_sum(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const GLubyte half[4] = { 128, 128, 128, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, half);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    GLubyte p[4];
    /* lighting off: COLOR_SUM adds glSecondaryColor after the texture */
    glEnable(GL_COLOR_SUM);
    glColor4f(0.8f, 0.6f, 0.4f, 1);
    glSecondaryColor3f(0.3f, 0.1f, 0.0f);
    sample_point(0.5f, 0.5f, 0, p);
    double m = 128 / 255.0, e[4] = { (double)0.8f * m + 0.3, (double)0.6f * m + 0.1, (double)0.4f * m, 1 };
    CHECK(near4(p, e, 1), "COLOR_SUM after MODULATE: %d %d %d", p[0], p[1], p[2]);
    glDisable(GL_COLOR_SUM);
    sample_point(0.5f, 0.5f, 0, p);
    double e2[4] = { (double)0.8f * m, (double)0.6f * m, (double)0.4f * m, 1 };
    CHECK(near4(p, e2, 1), "no COLOR_SUM: %d %d %d", p[0], p[1], p[2]);
    /* lighting on: the specular term is the secondary colour under
     * SEPARATE_SPECULAR_COLOR, so the texture does not darken it */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat zero[4] = { 0, 0, 0, 1 }, dif[4] = { 0.6f, 0.6f, 0.6f, 1 }, spec[4] = { 0.5f, 0.5f, 0.5f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 0);
    glNormal3f(0, 0, 1); /* light (0,0,1) and eye: n.VP = n.h = 1 */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    sample_point(0.5f, 0.5f, 0, p);
    double s1[4] = { (double)0.6f * m + 0.5, (double)0.6f * m + 0.5, (double)0.6f * m + 0.5, 1 };
    CHECK(near4(p, s1, 1), "separate specular after texturing: %d vs %d", p[0], ub(s1[0]));
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    sample_point(0.5f, 0.5f, 0, p);
    double s2[4] = { m, m, m, 1 }; /* diffuse 0.6 + specular 0.5 clamps to 1 before MODULATE */
    CHECK(near4(p, s2, 1), "single colour: the texture scales the specular too: %d vs %d", p[0], ub(s2[0]));
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT0);
    glColor4f(1, 1, 1, 1);
    glSecondaryColor3f(0, 0, 0);
    glDeleteTextures(1, &t);
    glDisable(GL_TEXTURE_2D);
}

/* ---- texgen and the texture matrix, through the raster position ---- */

static void raster_tex(float x, float y, float z, GLfloat out[4])
{
    glRasterPos3f(x, y, z);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, out);
}

static void test_texgen(void)
{
    GLfloat tc[4];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexCoord4f(0.1f, 0.2f, 0.3f, 1);
    /* OBJECT_LINEAR: g = p . (x y z w) */
    static const GLfloat ps[4] = { 2, 0, 1, 0.5f };
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glEnable(GL_TEXTURE_GEN_S);
    glTranslatef(0.1f, 0, 0); /* object coordinates: the modelview does not matter */
    raster_tex(0.25f, 0.5f, -0.5f, tc);
    CHECK_NEAR(tc[0], 2 * 0.25 - 0.5 + 0.5, 1e-6);
    CHECK_NEAR(tc[1], 0.2, 1e-7);
    /* EYE_LINEAR: the plane p M^-1, M the modelview when it was given */
    glLoadIdentity();
    glTranslatef(0.5f, 0, 0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    static const GLfloat pe[4] = { 1, 0, 0, 0 };
    glTexGenfv(GL_S, GL_EYE_PLANE, pe); /* stored as (1, 0, 0, -0.5) */
    GLfloat stored[4];
    glGetTexGenfv(GL_S, GL_EYE_PLANE, stored);
    CHECK(stored[0] == 1 && stored[3] == -0.5f, "eye plane stored in eye space: %g %g", stored[0], stored[3]);
    glLoadIdentity();
    raster_tex(0.25f, 0, 0, tc); /* eye x 0.25: 0.25 - 0.5 */
    CHECK_NEAR(tc[0], -0.25, 1e-6);
    /* SPHERE_MAP: u = (0,0,-1) at the eye's axis... take a vertex at
     * (0.3, 0, -0.5) with normal (0, 0, 1) */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_T);
    glNormal3f(0, 0, 1);
    raster_tex(0.3f, 0, -0.5f, tc);
    double len = sqrt(0.3 * 0.3 + 0.25), u[3] = { 0.3 / len, 0, -0.5 / len };
    double r[3] = { u[0], u[1], u[2] - 2 * u[2] }; /* u - 2 n (n.u), n = z */
    double mm = 2 * sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
    CHECK_NEAR(tc[0], r[0] / mm + 0.5, 1e-6);
    CHECK_NEAR(tc[1], 0.5, 1e-6);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); CHECK_ERROR(GL_INVALID_ENUM);
    glTexGenf(GL_S, GL_OBJECT_PLANE, 1); CHECK_ERROR(GL_INVALID_ENUM); /* a vector: 2.11.4 */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINE); CHECK_ERROR(GL_INVALID_ENUM);
    glTexGeni(GL_S + 9, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR); CHECK_ERROR(GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP); CHECK_ERROR(GL_INVALID_ENUM);
    /* REFLECTION_MAP and NORMAL_MAP for s, t, r */
    glEnable(GL_TEXTURE_GEN_R);
    for (int mode = 0; mode < 2; mode++) {
        GLint gm = mode ? GL_NORMAL_MAP : GL_REFLECTION_MAP;
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, gm);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, gm);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, gm);
        glNormal3f(0.6f, 0, 0.8f);
        raster_tex(0.3f, 0, -0.5f, tc);
        double n[3] = { (double)0.6f, 0, (double)0.8f }, nu = n[0] * u[0] + n[2] * u[2];
        double want[3] = { mode ? n[0] : u[0] - 2 * n[0] * nu, 0, mode ? n[2] : u[2] - 2 * n[2] * nu };
        CHECK(fabs(tc[0] - want[0]) < 1e-6 && fabs(tc[1] - want[1]) < 1e-6 && fabs(tc[2] - want[2]) < 1e-6,
              "%s: %g %g %g vs %g %g %g", mode ? "NORMAL_MAP" : "REFLECTION_MAP", tc[0], tc[1], tc[2], want[0], want[1], want[2]);
    }
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    /* the texture matrix, after generation */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4f(0.5f, 0.25f, 0, 1);
    raster_tex(0, 0, 0, tc);
    CHECK(tc[0] == 2 && tc[1] == 2.5f && tc[2] == 3 && tc[3] == 1, "texture matrix: %g %g %g %g", tc[0], tc[1], tc[2], tc[3]);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glNormal3f(0, 0, 1);
}

/* ---- two units: state per unit, the crossbar, arrays ---- */

static void test_units(void)
{
    GLint n = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &n);
    CHECK(n >= 2, "MAX_TEXTURE_UNITS %d", n);
    glActiveTexture(GL_TEXTURE0 + (GLenum)n); CHECK_ERROR(GL_INVALID_ENUM);
    glClientActiveTexture(GL_TEXTURE0 + (GLenum)n); CHECK_ERROR(GL_INVALID_ENUM);
    glMultiTexCoord2f(GL_TEXTURE0 + (GLenum)n, 1, 1); CHECK_ERROR(GL_INVALID_ENUM);
    glMultiTexCoord4f(GL_TEXTURE1, 0.5f, 0.25f, 0.125f, 2);
    glTexCoord2f(0.75f, 0.5f);
    GLfloat c[4];
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    CHECK(c[0] == 0.5f && c[3] == 2, "unit 1's coordinates: %g %g", c[0], c[3]);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 2);
    GLint depth;
    glPushMatrix();
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth); CHECK_EQ_INT(depth, 2);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth); CHECK_EQ_INT(depth, 1);
    GLfloat m[16];
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    CHECK(m[0] == 1, "unit 0's texture matrix is its own");
    glActiveTexture(GL_TEXTURE1);
    glPopMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* unit 0: a red texture, REPLACE; unit 1: green texture, COMBINE that
     * adds unit 0's texel through the crossbar and the unit's own */
    GLuint t[2];
    glGenTextures(2, t);
    const GLubyte red[4] = { 200, 0, 0, 255 }, green[4] = { 0, 100, 0, 128 };
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        glBindTexture(GL_TEXTURE_2D, t[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, u ? green : red);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
    }
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_TEXTURE);
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
    GLubyte p[4];
    sample_point(0.5f, 0.5f, 0, p); /* unit 1's coordinates are current (0.5, 0.25, ...) */
    CHECK(p[0] == 200 && p[1] == 100 && p[2] == 0 && p[3] == ub(0.5 * 128 / 255.0), "two units: %d %d %d %d", p[0], p[1], p[2], p[3]);
    /* the crossbar names a unit that does not texture: unit 1 is as if off */
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    sample_point(0.5f, 0.5f, 0, p);
    CHECK(p[0] == 128 && p[1] == 128 && p[3] == 128, "crossbar to a disabled unit: %d %d %d %d", p[0], p[1], p[2], p[3]);
    /* texture coordinate arrays per unit, chosen by glClientActiveTexture */
    glEnable(GL_TEXTURE_2D);
    static const GLfloat v2[2] = { 8.5f, 8.5f }, tc1[2] = { 0.5f, 0.5f };
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, tc1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    GLint on0 = 1, on1 = 0;
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY, &on1);
    glClientActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY, &on0);
    CHECK(on1 == 1 && on0 == 0, "per-unit array enables: %d %d", on0, on1);
    glVertexPointer(2, GL_FLOAT, 0, v2);
    glEnableClientState(GL_VERTEX_ARRAY);
    clear();
    glDrawArrays(GL_POINTS, 0, 1);
    CHECK_ERROR(GL_NO_ERROR);
    glDisableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    for (int u = 1; u >= 0; u--) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        glDisable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glDeleteTextures(2, t);
    glColor4f(1, 1, 1, 1);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- 1D, 3D and cube maps ---- */

static void test_targets(void)
{
    GLuint t[3];
    glGenTextures(3, t);
    GLubyte p[4];
    const GLubyte line[4 * 4] = { 10, 0, 0, 255, 20, 0, 0, 255, 30, 0, 0, 255, 40, 0, 0, 255 };
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    sample_point(0.6f, 0.9f, 0, p);
    CHECK(p[0] == 30, "1D texel 2: %d", p[0]);
    /* 3D: texel (i, j, k) = (40 i, 40 j, 40 k) */
    GLubyte vol[4 * 4 * 4 * 4];
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < 4; i++) {
                GLubyte *q = vol + 4 * ((k * 4 + j) * 4 + i);
                q[0] = (GLubyte)(40 * i); q[1] = (GLubyte)(40 * j); q[2] = (GLubyte)(40 * k); q[3] = 255;
            }
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_3D); /* 3D takes precedence over 1D (3.8.15) */
    sample_point(0.375f, 0.625f, 0.5f, p); /* u - 1/2 = 1, v - 1/2 = 2, w - 1/2 = 1.5 */
    CHECK(p[0] == 40 && p[1] == 80 && p[2] == 60, "3D LINEAR: %d %d %d", p[0], p[1], p[2]);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, line);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    sample_point(0.3f, 0.6f, 0.3f, p);
    CHECK(p[0] == 10 && p[1] == 0, "3D sub-image: %d %d", p[0], p[1]);
    /* cube map: each face one colour; a direction picks the face by its
     * major axis (table 3.19) */
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[2]);
    for (int f = 0; f < 6; f++) {
        GLubyte face[4] = { (GLubyte)(40 * f + 10), 0, 0, 255 };
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    static const float dirs[6][3] = { { 1, 0.2f, 0.3f }, { -1, 0.5f, 0.1f }, { 0.2f, 1, 0.4f },
                                      { 0.1f, -1, -0.3f }, { 0.3f, -0.2f, 1 }, { -0.4f, 0.1f, -1 } };
    for (int f = 0; f < 6; f++) {
        sample_point(dirs[f][0], dirs[f][1], dirs[f][2], p);
        CHECK(p[0] == 40 * f + 10, "cube face %d: %d", f, p[0]);
    }
    /* an incomplete cube (a face missing) turns it off: 3D shows again */
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    sample_point(0.3f, 0.6f, 0.3f, p);
    CHECK(p[0] == 255 && p[1] == 255 && p[3] == 255, "incomplete cube: the unit is off, not the next target: %d %d %d", p[0], p[1], p[3]);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glDeleteTextures(3, t);
}

/* ---- display lists, glPushAttrib, copies, pixel rectangles ---- */

static void test_lists_attribs_copies(void)
{
    GLuint t;
    glGenTextures(1, &t);
    const GLubyte a[4] = { 50, 60, 70, 255 }, b[4] = { 150, 160, 170, 255 };
    glBindTexture(GL_TEXTURE_2D, t);
    /* glTexImage compiles with the image unpacked at compile time (5.4) */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEndList();
    GLint w = 5;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 0); /* compiled only */
    glCallList(l);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLubyte p[4];
    sample_point(0.5f, 0.5f, 0, p);
    CHECK(p[0] == 50, "the list's image: %d", p[0]);
    glDeleteLists(l, 1);
    /* TEXTURE_BIT: the binding, the environment and the bound object's
     * parameters come back */
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_TEXTURE_2D);
    glPopAttrib();
    GLint v, bound, en;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &en);
    CHECK(bound == (GLint)t && v == GL_LINEAR && en == GL_REPLACE && glIsEnabled(GL_TEXTURE_2D),
          "TEXTURE_BIT: bound %d, mag 0x%x, env 0x%x", bound, v, en);
    /* glCopyTexImage2D and glCopyTexSubImage2D from the framebuffer */
    glDisable(GL_TEXTURE_2D);
    clear();
    glRasterPos2f(3, 4);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 4, 2, 2, 0);
    GLubyte back[2 * 2 * 4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[4] == 150 && back[5] == 160 && back[7] == 255 && back[0] == 0, "glCopyTexImage2D: %d %d %d", back[0], back[4], back[7]);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 3, 4, 1, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[8] == 150, "glCopyTexSubImage2D: %d", back[8]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 2, 2, 0); CHECK_ERROR(GL_INVALID_VALUE); /* no 1..4 here */
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2); CHECK_ERROR(GL_INVALID_VALUE);
    /* a textured glDrawPixels takes the raster texture coordinates */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    const GLubyte white[4] = { 255, 255, 255, 255 };
    clear();
    glRasterPos2f(5, 5);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    read_px(5, 5, p);
    CHECK(p[0] == 50 && p[1] == 60, "textured pixels: %d %d", p[0], p[1]);
    static const GLubyte bit[1] = { 0x80 };
    glColor4f(1, 1, 1, 1);
    glRasterPos2f(7, 7);
    glBitmap(1, 1, 0, 0, 0, 0, bit);
    read_px(7, 7, p);
    CHECK(p[0] == 50 && p[1] == 60, "textured bitmap: %d %d", p[0], p[1]);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- GL 1.4: depth textures and comparisons, GENERATE_MIPMAP, LOD bias ---- */

static void test_gl14(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    /* a 2x1 depth texture: 0.25 and 0.75 */
    const GLfloat z[2] = { 0.25f, 0.75f };
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    CHECK_ERROR(GL_NO_ERROR);
    GLint bits = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
    CHECK(bits >= 24, "TEXTURE_DEPTH_SIZE %d", bits);
    GLfloat back[2] = { 0, 0 };
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, back);
    CHECK(fabs(back[0] - 0.25) < 1e-7 && fabs(back[1] - 0.75) < 1e-7, "depth texels back: %g %g", back[0], back[1]);
    GLubyte rgba[8];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba); CHECK_ERROR(GL_INVALID_OPERATION);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLubyte p[4];
    /* no comparison: DEPTH_TEXTURE_MODE LUMINANCE, (D, D, D, 1) */
    sample_point(0.25f, 0.5f, 0, p);
    CHECK(p[0] == 64 && p[1] == 64 && p[3] == 255, "depth as luminance: %d %d", p[0], p[3]);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    sample_point(0.75f, 0.5f, 0, p);
    CHECK(p[0] == 255 && p[3] == 191, "depth as alpha: %d %d", p[0], p[3]); /* REPLACE on ALPHA keeps Cf (white) */
    /* COMPARE_R_TO_TEXTURE, LEQUAL: 1 where r <= D */
    glColor4f(1, 1, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    sample_point(0.25f, 0.5f, 0.2f, p);
    CHECK(p[0] == 255 && p[3] == 255, "0.2 <= 0.25: %d", p[0]);
    sample_point(0.25f, 0.5f, 0.3f, p);
    CHECK(p[0] == 0 && p[3] == 0, "0.3 > 0.25: %d", p[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    sample_point(0.75f, 0.5f, 0.8f, p);
    CHECK(p[0] == 255, "0.8 >= 0.75: %d", p[0]);
    /* LINEAR filters the comparisons: half the texels pass */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    sample_point(0.5f, 0.5f, 0.5f, p); /* texels 0 (0.25) and 1 (0.75), half each; GEQUAL passes for 0.25 */
    CHECK(p[0] == 128, "filtered comparison: %d", p[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LINE); CHECK_ERROR(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGB); CHECK_ERROR(GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);

    /* GENERATE_MIPMAP: a new base level regenerates the others, box filtered */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    GLint g = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &g);
    CHECK_EQ_INT(g, GL_TRUE);
    const GLubyte four[4 * 4] = { 0, 0, 0, 255, 100, 0, 0, 255, 200, 0, 0, 255, 40, 0, 0, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, four);
    GLint w1 = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(w1 == 1 && rgba[0] == 85 && rgba[3] == 255, "generated level 1: %d wide, %d", w1, rgba[0]);
    const GLubyte one[4] = { 255, 0, 0, 255 };
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(rgba[0] == 149, "regenerated after glTexSubImage: %d", rgba[0]); /* (255 + 100 + 200 + 40) / 4 */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    glDeleteTextures(1, &t);

    /* LOD bias: the object's and the unit's add to lambda (3.8.8) */
    t = tinted_mipmaps();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.5f);
    GLfloat ub_ = 0;
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &ub_);
    CHECK(ub_ == 0.5f, "unit LOD bias %g", ub_);
    quad_center(24, p); /* lambda 1.415 + 1.5 = 2.915: d = ceil(3.415) - 1 = 3 */
    CHECK(p[0] == level_color[3][0] && p[1] == level_color[3][1] && p[2] == level_color[3][2],
          "biased lambda picks level 3: %d %d %d", p[0], p[1], p[2]);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
    glDeleteTextures(1, &t);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    CHECK_ERROR(GL_NO_ERROR);
}

int main(void)
{
    OSMesaContext c = fixture_begin(0, 0);
    ortho();
    test_unit_defaults();
    test_objects();
    test_images();
    test_filters_and_wraps();
    test_mipmaps();
    test_environments();
    test_color_sum();
    test_texgen();
    ortho();
    test_units();
    test_targets();
    test_lists_attribs_copies();
    test_gl14();
    CHECK_ERROR(GL_NO_ERROR);
    fixture_end(c);
    return check_finish("test_texture");
}
