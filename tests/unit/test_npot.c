/* test_npot.c [mesa]: textures whose sizes are not powers of two
 * (ARB_texture_non_power_of_two, GL 2.0's 3.8.1 rule), which MuJoCo and
 * dm_control upload without asking (800x800 skyboxes, 300x300 floors).
 *
 * Expected values are worked out here from 3.8.8's formulas, on a 3 x 5
 * RGBA texture whose texel (i, j) is a pattern of i and j, drawn onto a
 * 16 x 1 strip whose pixel x samples s = (x + 0.5) / 16 * 2 - 0.5 (so the
 * strip covers s from -0.5 to 1.5, a wrap on each side):
 *   NEAREST: texel floor(wrap(s) * w), clamped;
 *   LINEAR:  u = wrap(s) w - 1/2, i0 = floor(u), a = frac(u), and i0, i0 + 1
 *            wrapped (REPEAT: mod w) or clamped (CLAMP_TO_EDGE).
 * Also: the image sizes GL_TEXTURE_WIDTH reports, proxies, the mipmap
 * chain's sizes (floor(w / 2), 3.8.8) and its completeness, a cube map of
 * 6 x 6 faces, glCopyTexImage2D of 3 x 5 pixels, the limits' errors.
 * Built twice: against ilumina and against Mesa's libOSMesa ("mesa",
 * within 1 of each 8-bit value: llvmpipe's filter weights are 8-bit). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 16
#define H 8
static unsigned char fb[W * H * 4];
static int tolerance, mesa;

#define TW 3
#define TH 5
static unsigned char tex[TH][TW][4];

static void make_texture(void)
{
    for (int j = 0; j < TH; j++)
        for (int i = 0; i < TW; i++) {
            tex[j][i][0] = (unsigned char)(40 + 80 * i);
            tex[j][i][1] = (unsigned char)(10 + 50 * j);
            tex[j][i][2] = (unsigned char)(200 - 30 * i - 20 * j);
            tex[j][i][3] = 255;
        }
}

/* REPEAT's wrap, and CLAMP_TO_EDGE's clamp to [1/2n, 1 - 1/2n] */
static double wrap(GLenum mode, double s, int n)
{
    if (mode == GL_REPEAT)
        return s - floor(s);
    double h = 0.5 / n;
    return s < h ? h : s > 1 - h ? 1 - h : s;
}

static int wrap_index(GLenum mode, int i, int n)
{
    if (mode == GL_REPEAT)
        return ((i % n) + n) % n;
    return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/* the strip: row 0, s from -0.5 to 1.5 across it, t = t0 */
static void draw_strip(double t0)
{
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2d(-0.5, t0); glVertex2f(0, 0);
    glTexCoord2d(1.5, t0); glVertex2f(W, 0);
    glTexCoord2d(1.5, t0); glVertex2f(W, 1);
    glTexCoord2d(-0.5, t0); glVertex2f(0, 1);
    glEnd();
    glFinish();
}

static void test_sampling(void)
{
    static const GLenum modes[2] = { GL_REPEAT, GL_CLAMP_TO_EDGE };
    static const GLenum filters[2] = { GL_NEAREST, GL_LINEAR };
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    CHECK_ERROR(GL_NO_ERROR);
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    CHECK(w == TW && h == TH, "level 0 is %d x %d", w, h);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    const int row = 3; /* t at the centre of texel row 3: t = 3.5 / 5 */
    for (int m = 0; m < 2; m++)
        for (int f = 0; f < 2; f++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, modes[m]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, modes[m]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filters[f]);
            draw_strip((row + 0.5) / TH);
            for (int x = 0; x < W; x++) {
                double s = (x + 0.5) / W * 2.0 - 0.5, want[3];
                if (f == 0) {
                    int i = (int)floor(wrap(modes[m], s, TW) * TW);
                    i = i < 0 ? 0 : i >= TW ? TW - 1 : i;
                    for (int c = 0; c < 3; c++) want[c] = tex[row][i][c];
                } else {
                    double u = wrap(modes[m], s, TW) * TW - 0.5, fl = floor(u), a = u - fl;
                    int i0 = wrap_index(modes[m], (int)fl, TW), i1 = wrap_index(modes[m], (int)fl + 1, TW);
                    for (int c = 0; c < 3; c++) want[c] = (1 - a) * tex[row][i0][c] + a * tex[row][i1][c];
                }
                for (int c = 0; c < 3; c++) {
                    int got = fb[x * 4 + c], exp = (int)floor(want[c] + 0.5);
                    CHECK(abs(got - exp) <= tolerance, "%s %s, pixel %d channel %d: %d, expected %d (%.3f)",
                          m ? "CLAMP_TO_EDGE" : "REPEAT", f ? "LINEAR" : "NEAREST", x, c, got, exp, want[c]);
                }
            }
        }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
}

/* 3.8.8's chain: each level floor(w / 2) of the one above, down to 1 x 1 */
static void test_mipmaps(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    static unsigned char big[7 * 13 * 4];
    for (int i = 0; i < (int)sizeof big; i++) big[i] = (unsigned char)(i * 13);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 13, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
    CHECK_ERROR(GL_NO_ERROR);
    static const int ws[4] = { 13, 6, 3, 1 }, hs[4] = { 7, 3, 1, 1 };
    for (int l = 0; l < 4; l++) {
        GLint w = -1, h = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &h);
        CHECK(w == ws[l] && h == hs[l], "level %d is %d x %d, expected %d x %d", l, w, h, ws[l], hs[l]);
    }
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 4, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 0, "level 4 exists (%d wide)", w);
    /* complete: a trilinear draw samples it (a 1 x 1 level of the chain's
     * last texel, drawn minified so far that only level 3 counts) */
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    unsigned char last[4];
    glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, last);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(64, 0); glVertex2f(1, 0);
    glTexCoord2f(64, 64); glVertex2f(1, 1);
    glTexCoord2f(0, 64); glVertex2f(0, 1);
    glEnd();
    glFinish();
    for (int c = 0; c < 3; c++)
        CHECK(abs(fb[c] - last[c]) <= tolerance, "minified far: channel %d %d, level 3's texel %d", c, fb[c], last[c]);
    /* a missing level makes it incomplete: the unit is off, the fragment
     * keeps its colour */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, big); /* 3 x 1 expected */
    glColor3f(0, 1, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(0, 0);
    glTexCoord2f(64, 0); glVertex2f(1, 0);
    glTexCoord2f(64, 64); glVertex2f(1, 1);
    glTexCoord2f(0, 64); glVertex2f(0, 1);
    glEnd();
    glFinish();
    CHECK(fb[0] == 0 && fb[1] == 255 && fb[2] == 0, "incomplete chain sampled: %d %d %d", fb[0], fb[1], fb[2]);
    glColor3f(1, 1, 1);
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &t);
}

static void test_sizes(void)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    /* proxies answer the size asked */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 300, 17, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 300, "proxy 300 x 17: width %d", w);
    GLint max = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    /* 1D, 3D and bordered images of any size; the errors that stay */
    static unsigned char img[7 * 7 * 7 * 4];
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 5, 6, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 7, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE, img); /* 5 x 3 inside */
    CHECK_ERROR(GL_NO_ERROR);
    /* (Mesa's gallium drivers strip borders, and report the inner 5: docs/mesa-differences.md) */
    int bordered = mesa ? 5 : 7;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, max + 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -3, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK(w == bordered, "after the errors: width %d, expected %d", w, bordered);
    /* a cube map of 6 x 6 faces is cube complete; faces must be square */
    GLuint c;
    glGenTextures(1, &c);
    glBindTexture(GL_TEXTURE_CUBE_MAP, c);
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 6, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP); /* MuJoCo's skybox */
    CHECK_ERROR(GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 1, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 3, "cube level 1: width %d, expected 3", w);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 2, GL_TEXTURE_WIDTH, &w);
    CHECK(w == 1, "cube level 2: width %d, expected 1", w);
    /* glCopyTexImage2D of a 3 x 5 block of the framebuffer */
    glBindTexture(GL_TEXTURE_2D, t);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 3, 5, 0);
    CHECK_ERROR(GL_NO_ERROR);
    unsigned char back[5][3][4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    CHECK(back[4][2][0] == 51 && back[4][2][1] == 102 && back[4][2][2] == 153, "copied texel %d %d %d",
          back[4][2][0], back[4][2][1], back[4][2][2]);
    glClearColor(0, 0, 0, 0);
    glDeleteTextures(1, &t);
    glDeleteTextures(1, &c);
}

int main(int argc, char **argv)
{
    mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    tolerance = mesa ? 1 : 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_ARB_texture_non_power_of_two"), "GL_ARB_texture_non_power_of_two not listed");
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    make_texture();
    test_sampling();
    test_mipmaps();
    test_sizes();
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "npot_mesa" : "npot");
}
