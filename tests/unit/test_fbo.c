/* test_fbo.c [mesa]: framebuffer objects and renderbuffers
 * (EXT_framebuffer_object, the ARB names, EXT_packed_depth_stencil's
 * DEPTH24_STENCIL8, EXT_framebuffer_blit's READ_ and DRAW_FRAMEBUFFER).
 *
 * The oracle for rendering is the window-system framebuffer: one scene
 * (a large lit vertex-array draw, immediate-mode blended triangles, lines,
 * points, stencil, fog, a mipmapped texture, glBitmap, glDrawPixels,
 * glCopyPixels) is drawn into OSMesa's buffer and into framebuffer
 * objects made of renderbuffers and of texture images, and the colour,
 * depth and stencil read back must be the same bytes (ctest runs it at
 * several ILUMINA_THREADS). The other checks are written from the specs:
 * every completeness status, every error, deletion while bound, the
 * attachments of cube faces, 3D layers and mip levels, glGenerateMipmap's
 * box filter. Built twice: against ilumina, and with argument "mesa"
 * against Mesa's libOSMesa, which runs the checks the specs decide (not
 * ilumina's own choices: MAX_COLOR_ATTACHMENTS, which formats are
 * unsupported). ARB_framebuffer_object's own rules: test_arbfbo.c. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>
#ifndef FBO_MESA
#include "ilumina/ilumina.h"
#endif

#define W 128
#define H 64
static int mesa;
static unsigned char winbuf[W * H * 4];

/* ---- the scene ---- */

static GLuint scene_texture;

static void make_scene_texture(void)
{
    unsigned char t[16 * 16 * 4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *p = t + 4 * (y * 16 + x);
            int on = ((x >> 2) ^ (y >> 2)) & 1;
            p[0] = on ? 240 : 20;
            p[1] = (unsigned char)(x * 16);
            p[2] = (unsigned char)(y * 16);
            p[3] = 255;
        }
    glGenTextures(1, &scene_texture);
    glBindTexture(GL_TEXTURE_2D, scene_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glBindTexture(GL_TEXTURE_2D, 0);
}

#define GRID 64
static float grid_v[GRID * GRID * 6][3], grid_n[GRID * GRID * 6][3];

static void make_grid(void)
{
    int k = 0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++) {
            static const int corner[6][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 0 }, { 1, 1 }, { 0, 1 } };
            for (int c = 0; c < 6; c++) {
                double u = (double)(i + corner[c][0]) / GRID, v = (double)(j + corner[c][1]) / GRID;
                double a = (u - 0.5) * 2.2, b = (v - 0.5) * 2.2;
                double z = 0.4 * sin(3.0 * a) * cos(2.0 * b);
                grid_v[k][0] = (float)a;
                grid_v[k][1] = (float)b;
                grid_v[k][2] = (float)z;
                grid_n[k][0] = (float)(-1.2 * cos(3.0 * a) * cos(2.0 * b));
                grid_n[k][1] = (float)(0.8 * sin(3.0 * a) * sin(2.0 * b));
                grid_n[k][2] = 1.0f;
                k++;
            }
        }
}

/* Draws the scene into whatever is bound; with_stencil: the stencil part. */
static void draw_scene(int with_stencil)
{
    glViewport(0, 0, W, H);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | (with_stencil ? GL_STENCIL_BUFFER_BIT : 0));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3.0f);
    glRotatef(-35.0f, 1, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* a large lit draw: walked by every thread */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    const float pos[4] = { 0.5f, 1.0f, 2.0f, 0.0f }, dif[4] = { 0.9f, 0.7f, 0.4f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, grid_v);
    glNormalPointer(GL_FLOAT, 0, grid_n);
    glDrawArrays(GL_TRIANGLES, 0, GRID * GRID * 6);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);

    /* immediate mode, blended, fogged */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 5.0f);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.6f); glVertex3f(-1.0f, -0.8f, 0.5f);
    glColor4f(0, 1, 0, 0.3f); glVertex3f(0.9f, -0.6f, 0.2f);
    glColor4f(0, 0, 1, 0.9f); glVertex3f(0.0f, 0.9f, 0.6f);
    glEnd();
    glDisable(GL_FOG);
    glDisable(GL_BLEND);

    /* textured, mipmapped */
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, scene_texture);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-0.9f, 0.2f, 0.3f);
    glTexCoord2f(3, 0); glVertex3f(-0.1f, 0.2f, 0.1f);
    glTexCoord2f(3, 3); glVertex3f(-0.1f, 0.9f, -0.4f);
    glTexCoord2f(0, 3); glVertex3f(-0.9f, 0.9f, -0.2f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);

    /* lines and points */
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex3f(-1, -1, 0.8f);
    glColor3f(0, 1, 1); glVertex3f(1, 0.7f, -0.3f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 0, 1); glVertex3f(0.5f, 0.5f, 0.5f);
    glVertex3f(-0.5f, -0.3f, 0.7f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(1.0f);

    if (with_stencil) { /* a mask, then a quad only where it is set */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_FALSE);
        glBegin(GL_TRIANGLES);
        glVertex3f(-0.2f, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 0.5f, 1);
        glEnd();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
        glColor3f(0.9f, 0.9f, 0.9f);
        glBegin(GL_QUADS);
        glVertex3f(0, -0.9f, 0.4f); glVertex3f(0.9f, -0.9f, 0.4f);
        glVertex3f(0.9f, 0.9f, 0.4f); glVertex3f(0, 0.9f, 0.4f);
        glEnd();
        glDisable(GL_STENCIL_TEST);
    }
    glDisable(GL_DEPTH_TEST);

    /* pixel rectangles: a bitmap, an image, a copy */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLubyte bits[8] = { 0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff };
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(3, 3);
    glBitmap(8, 8, 0, 0, 10, 0, bits);
    glBitmap(8, 8, 0, 0, 10, 0, bits);
    unsigned char img[6 * 5 * 4];
    for (int i = 0; i < 6 * 5; i++) {
        img[4 * i] = (unsigned char)(i * 8);
        img[4 * i + 1] = 200;
        img[4 * i + 2] = (unsigned char)(255 - i * 8);
        img[4 * i + 3] = 255;
    }
    glRasterPos2i(W - 10, 2);
    glPixelZoom(1.5f, 1.0f);
    glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(1, 1);
    glRasterPos2i(W - 20, H - 12);
    glCopyPixels(30, 30, 16, 10, GL_COLOR);
    glFinish();
}

/* ---- reading back ---- */

struct image {
    unsigned char color[W * H * 4];
    GLuint depth[W * H];
    GLubyte stencil[W * H];
};
static struct image want, got;

static void read_back(struct image *im, int depth, int stencil)
{
    memset(im, 0, sizeof *im);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, im->color);
    if (depth)
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, im->depth);
    if (stencil)
        glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, im->stencil);
}

static int count_diff(const void *a, const void *b, size_t n, size_t unit)
{
    int d = 0;
    for (size_t i = 0; i < n; i += unit)
        d += memcmp((const char *)a + i, (const char *)b + i, unit) != 0;
    return d;
}

static void compare(const char *what, int depth, int stencil)
{
    int dc = count_diff(want.color, got.color, sizeof want.color, 4);
    CHECK(dc == 0, "%s: %d colour pixels differ from the window's", what, dc);
    if (depth) {
        int dd = count_diff(want.depth, got.depth, sizeof want.depth, 4);
        CHECK(dd == 0, "%s: %d depth values differ", what, dd);
    }
    if (stencil) {
        int ds = count_diff(want.stencil, got.stencil, sizeof want.stencil, 1);
        CHECK(ds == 0, "%s: %d stencil values differ", what, ds);
    }
}

/* The window's image is a real scene (else a comparison proves nothing). */
static void check_scene_drawn(void)
{
    int background = 0, distinct = 0, stencil2 = 0;
    static unsigned seen[4096];
    memset(seen, 0, sizeof seen);
    for (int i = 0; i < W * H; i++) {
        const unsigned char *p = want.color + 4 * i;
        if (p[0] == 51 && p[1] == 102 && p[2] == 153)
            background++;
        unsigned key = (unsigned)(p[0] >> 4) << 8 | (unsigned)(p[1] >> 4) << 4 | (unsigned)(p[2] >> 4);
        if (!seen[key]++)
            distinct++;
        stencil2 += want.stencil[i] == 2;
    }
    CHECK(background > 50 && background < W * H * 3 / 4, "background pixels %d", background);
    CHECK(distinct > 40, "only %d distinct colours", distinct);
    CHECK(stencil2 > 100, "stencil 2 at %d pixels", stencil2);
}

/* ---- helpers ---- */

static GLuint renderbuffer(GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffersEXT(1, &rb);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, format, w, h);
    return rb;
}

static GLuint texture2d(GLenum internal, GLenum format, GLenum type, int w, int h)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, NULL);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

static GLenum status(void) { return glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT); }

static GLint get_int(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

/* ---- objects ---- */

static void test_objects(void)
{
    GLuint rb[2], fb[2];
    glGenRenderbuffers(2, rb);
    glGenFramebuffers(2, fb);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(rb[0] && rb[1] && rb[0] != rb[1], "renderbuffer names %u %u", rb[0], rb[1]);
    CHECK(fb[0] && fb[1] && fb[0] != fb[1], "framebuffer names %u %u", fb[0], fb[1]);
    /* a generated name is no object until bound */
    CHECK(!glIsRenderbuffer(rb[0]) && !glIsFramebuffer(fb[0]), "generated names are objects already");
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glBindFramebuffer(GL_FRAMEBUFFER, fb[0]);
    CHECK(glIsRenderbufferEXT(rb[0]) && glIsFramebufferEXT(fb[0]), "bound names are not objects");
    CHECK(!glIsRenderbuffer(0) && !glIsFramebuffer(0), "0 is an object");
    CHECK_EQ_INT(get_int(GL_RENDERBUFFER_BINDING), rb[0]);
    CHECK_EQ_INT(get_int(GL_FRAMEBUFFER_BINDING), fb[0]);
    CHECK_EQ_INT(get_int(GL_DRAW_FRAMEBUFFER_BINDING), fb[0]);
    CHECK_EQ_INT(get_int(GL_READ_FRAMEBUFFER_BINDING), fb[0]);
    /* the two targets apart */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb[1]);
    CHECK_EQ_INT(get_int(GL_DRAW_FRAMEBUFFER_BINDING), fb[0]);
    CHECK_EQ_INT(get_int(GL_READ_FRAMEBUFFER_BINDING), fb[1]);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    CHECK_EQ_INT(get_int(GL_DRAW_FRAMEBUFFER_BINDING), 0);
    CHECK_EQ_INT(get_int(GL_READ_FRAMEBUFFER_BINDING), fb[1]);
    /* a name never generated becomes an object when bound */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 777);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glIsFramebuffer(777), "bound name 777 is no framebuffer");
    /* deleting the bound ones binds 0 */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb[0]);
    glDeleteFramebuffers(1, &fb[0]);
    CHECK_EQ_INT(get_int(GL_DRAW_FRAMEBUFFER_BINDING), 0);
    CHECK_EQ_INT(get_int(GL_READ_FRAMEBUFFER_BINDING), 777);
    GLuint n777 = 777;
    glDeleteFramebuffersEXT(1, &n777);
    CHECK_EQ_INT(get_int(GL_READ_FRAMEBUFFER_BINDING), 0);
    glDeleteRenderbuffersEXT(1, &rb[0]);
    CHECK_EQ_INT(get_int(GL_RENDERBUFFER_BINDING), 0);
    CHECK(!glIsRenderbuffer(rb[0]) && !glIsFramebuffer(fb[0]) && !glIsFramebuffer(777), "deleted names still objects");
    glDeleteRenderbuffers(1, &rb[1]);
    glDeleteFramebuffers(1, &fb[1]);
    CHECK_ERROR(GL_NO_ERROR);
    /* errors */
    glGenRenderbuffers(-1, rb);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGenFramebuffers(-1, fb);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDeleteRenderbuffers(-1, rb);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDeleteFramebuffers(-1, fb);
    CHECK_ERROR(GL_INVALID_VALUE);
    glBindRenderbuffer(GL_FRAMEBUFFER, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBindFramebuffer(GL_RENDERBUFFER, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    glCheckFramebufferStatus(GL_TEXTURE_2D);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_EQ_INT(get_int(GL_MAX_RENDERBUFFER_SIZE) >= 1024, 1);
    if (!mesa)
        CHECK_EQ_INT(get_int(GL_MAX_COLOR_ATTACHMENTS), 4);
}

/* ---- renderbuffer storage and its queries ---- */

static void test_storage(void)
{
    static const struct { GLenum f; int r, g, b, a, d, s; } formats[] = {
        { GL_RGBA8, 8, 8, 8, 8, 0, 0 }, { GL_RGB8, 8, 8, 8, 0, 0, 0 }, { GL_RGBA, 8, 8, 8, 8, 0, 0 },
        { GL_RGB, 8, 8, 8, 0, 0, 0 }, { GL_DEPTH_COMPONENT16, 0, 0, 0, 0, 16, 0 },
        { GL_DEPTH_COMPONENT24, 0, 0, 0, 0, 24, 0 }, { GL_DEPTH_COMPONENT32, 0, 0, 0, 0, 32, 0 },
        { GL_DEPTH24_STENCIL8_EXT, 0, 0, 0, 0, 24, 8 }, { GL_STENCIL_INDEX8_EXT, 0, 0, 0, 0, 0, 8 },
    };
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    GLint v = -1;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    CHECK_EQ_INT(v, 0);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &v);
    CHECK_EQ_INT(v, GL_RGBA); /* the initial value */
    for (size_t i = 0; i < sizeof formats / sizeof *formats; i++) {
        glRenderbufferStorage(GL_RENDERBUFFER, formats[i].f, 33, 17);
        CHECK_ERROR(GL_NO_ERROR);
        static const GLenum pn[8] = { GL_RENDERBUFFER_WIDTH, GL_RENDERBUFFER_HEIGHT,
                                      GL_RENDERBUFFER_RED_SIZE, GL_RENDERBUFFER_GREEN_SIZE,
                                      GL_RENDERBUFFER_BLUE_SIZE, GL_RENDERBUFFER_ALPHA_SIZE,
                                      GL_RENDERBUFFER_DEPTH_SIZE, GL_RENDERBUFFER_STENCIL_SIZE };
        const int wantv[8] = { 33, 17, formats[i].r, formats[i].g, formats[i].b, formats[i].a, formats[i].d,
                               formats[i].s };
        for (int k = 0; k < 8; k++) {
            v = -1;
            glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, pn[k], &v);
            /* Mesa may give more bits than asked for a generic format */
            CHECK(mesa && k >= 2 ? v >= wantv[k] : v == wantv[k], "format 0x%x pname 0x%x: %d, expected %d",
                  formats[i].f, pn[k], v, wantv[k]);
        }
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &v);
        CHECK(v == (GLint)formats[i].f, "internal format 0x%x, expected 0x%x", v, formats[i].f);
    }
    /* errors, each leaving the storage as it was */
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 5, 6);
    glRenderbufferStorage(GL_TEXTURE_2D, GL_RGBA8, 8, 8);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* (LUMINANCE8 and ALPHA are colour-renderable in ARB's compatibility
     * profile: test_arbfbo) */
    glRenderbufferStorage(GL_RENDERBUFFER, GL_COLOR_INDEX8_EXT, 8, 8);
    CHECK_ERROR(GL_INVALID_ENUM);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, -1, 8);
    CHECK_ERROR(GL_INVALID_VALUE);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, get_int(GL_MAX_RENDERBUFFER_SIZE) + 1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    CHECK_EQ_INT(v, 5);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_TEXTURE_WIDTH, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetRenderbufferParameteriv(GL_TEXTURE_2D, GL_RENDERBUFFER_WIDTH, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 8, 8);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDeleteRenderbuffers(1, &rb);
}

/* ---- completeness (4.4.4.2) ---- */

static void test_completeness(void)
{
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE); /* framebuffer 0 with a buffer bound */
    GLuint fb;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    CHECK_EQ_INT(get_int(GL_DRAW_BUFFER), GL_COLOR_ATTACHMENT0);
    CHECK_EQ_INT(get_int(GL_READ_BUFFER), GL_COLOR_ATTACHMENT0);
    GLuint c8 = renderbuffer(GL_RGBA8, 8, 8), c4 = renderbuffer(GL_RGBA8, 4, 4), rgb = renderbuffer(GL_RGB8, 8, 8);
    GLuint d8 = renderbuffer(GL_DEPTH_COMPONENT24, 8, 8), empty = renderbuffer(GL_RGBA8, 0, 0);
    GLuint s8 = renderbuffer(GL_STENCIL_INDEX8_EXT, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, s8);
    if (!mesa) /* Mesa: separate depth and stencil images are UNSUPPORTED */
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* a colour image at the depth attachment, a depth one at a colour one */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, c8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, d8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    /* an image of no size */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, empty);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    /* sizes that differ: EXT's DIMENSIONS, which ARB_framebuffer_object
     * drops (the framebuffer is the intersection: test_arbfbo) */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c4);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* colour attachments of two formats: EXT's FORMATS, which ARB drops */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rgb);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, c8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* the draw and read buffers name attachments with nothing attached */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
    if (!mesa) /* EXT's statuses; Mesa checks them only for GL 3 contexts' rules */
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER);
    glDrawBuffer(GL_COLOR_ATTACHMENT1);
    CHECK_ERROR(GL_NO_ERROR);
    if (!mesa)
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* depth alone with NONE: a shadow map's framebuffer */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    /* draw and read buffers are the framebuffer's own: 0's come back */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK_EQ_INT(get_int(GL_DRAW_BUFFER), GL_FRONT);
    CHECK_EQ_INT(get_int(GL_READ_BUFFER), GL_FRONT);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    CHECK_EQ_INT(get_int(GL_DRAW_BUFFER), GL_NONE);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    /* an RGB texture: complete (drawn and sampled: test_arbfbo) */
    {
        GLuint t = texture2d(GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE, 8, 8);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
        glDeleteTextures(1, &t);
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    }
    /* a texture level with no image */
    GLuint t = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 8, 8);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 2);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* a texture image made later or remade: completeness follows */
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, 8, 8, 0, GL_ALPHA, GL_UNSIGNED_BYTE, NULL);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE); /* colour-renderable in ARB's compatibility profile */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glBindTexture(GL_TEXTURE_2D, 0);
    /* deleting an attached renderbuffer detaches it from the bound framebuffer */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    glDeleteRenderbuffers(1, &d8);
    GLint type = -1;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    CHECK_EQ_INT(type, GL_NONE);
    glDeleteTextures(1, &t);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    CHECK_EQ_INT(type, GL_NONE);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[5] = { c8, c4, rgb, empty, s8 };
    glDeleteRenderbuffers(5, rbs);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- the errors of attaching, querying, and using an incomplete one ---- */

static void test_errors(void)
{
    GLuint rb = renderbuffer(GL_RGBA8, 8, 8), t1d, t2d = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 8, 8);
    glGenTextures(1, &t1d);
    glBindTexture(GL_TEXTURE_1D, t1d);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBindTexture(GL_TEXTURE_1D, 0);
    GLint v;
    /* framebuffer 0 takes no attachments and answers no attachment queries */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2d, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLuint fb;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_TEXTURE_2D, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_FRONT, GL_RENDERBUFFER, rb);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rb);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 4242);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 4242, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t1d, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture1D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_1D, t2d, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2d, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2d, 40);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    CHECK_EQ_INT(v, GL_NONE); /* nothing changed */
    if (!mesa) {
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 4, GL_RENDERBUFFER, rb);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glDrawBuffer(GL_COLOR_ATTACHMENT0 + 4); /* ARB 4.2.1 (Mesa: INVALID_OPERATION) */
        CHECK_ERROR(GL_INVALID_VALUE);
    }
    glDrawBuffer(GL_BACK);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawBuffer(GL_FRONT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(GL_FRONT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawBuffer(GL_TEXTURE_2D);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(get_int(GL_DRAW_BUFFER), GL_COLOR_ATTACHMENT0);
    /* an incomplete framebuffer: draws, clears and reads fail */
    unsigned char px[4 * 64];
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glBegin(GL_TRIANGLES);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION); /* the glBegin did not begin */
    float va[9] = { 0 };
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, va);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glDisableClientState(GL_VERTEX_ARRAY);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glRasterPos2i(0, 0);
    glGetError();
    /* (Mesa gives INVALID_OPERATION for these three: no colour buffer) */
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(mesa ? GL_INVALID_OPERATION : GL_INVALID_FRAMEBUFFER_OPERATION);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    CHECK_ERROR(mesa ? GL_INVALID_OPERATION : GL_INVALID_FRAMEBUFFER_OPERATION);
    glBitmap(0, 0, 0, 0, 1, 0, NULL);
    CHECK_ERROR(mesa ? GL_INVALID_OPERATION : GL_INVALID_FRAMEBUFFER_OPERATION);
    glBindTexture(GL_TEXTURE_2D, t2d);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 8); /* the failed copy left the image alone */
    glBindTexture(GL_TEXTURE_2D, 0);
    /* attachment queries */
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb);
    glGetFramebufferAttachmentParameterivEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE_EXT, &v);
    CHECK_EQ_INT(v, GL_RENDERBUFFER);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
    CHECK_EQ_INT(v, rb);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &v);
    CHECK_ERROR(GL_INVALID_ENUM); /* a renderbuffer has no level */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2d, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    CHECK_EQ_INT(v, GL_TEXTURE);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
    CHECK_EQ_INT(v, t2d);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, &v);
    CHECK_EQ_INT(v, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_WIDTH, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_FRONT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    CHECK_ERROR(GL_INVALID_ENUM); /* ARB: framebuffer 0 has no COLOR_ATTACHMENT0 (EXT: INVALID_OPERATION) */
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &rb);
    glDeleteTextures(1, &t1d);
    glDeleteTextures(1, &t2d);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- rendering: the same bytes as the window ---- */

static void test_rendering(void)
{
    draw_scene(1);
    read_back(&want, 1, 1);
    check_scene_drawn();

    /* renderbuffers: colour and packed depth-stencil */
    GLuint fb, c = renderbuffer(GL_RGBA8, W, H), ds = renderbuffer(GL_DEPTH24_STENCIL8_EXT, W, H);
    glGenFramebuffersEXT(1, &fb);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, c);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, ds);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    CHECK_EQ_INT(get_int(GL_DEPTH_BITS), 24);
    CHECK_EQ_INT(get_int(GL_STENCIL_BITS), 8);
    CHECK_EQ_INT(get_int(GL_ALPHA_BITS), 8);
    draw_scene(1);
    read_back(&got, 1, 1);
    compare("RGBA8 + DEPTH24_STENCIL8 renderbuffers", !mesa, 1); /* Mesa's Z24_S8 depths differ */
    /* the window's pixels were not touched by the object's drawing */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    read_back(&got, 1, 1);
    compare("the window after drawing to an object", 1, 1);

    /* a texture for colour, separate depth and stencil renderbuffers */
    GLuint tex = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, W, H);
    GLuint d = renderbuffer(GL_DEPTH_COMPONENT24, W, H), s = renderbuffer(GL_STENCIL_INDEX8_EXT, W, H);
    GLuint fb2;
    glGenFramebuffers(1, &fb2);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, s);
    GLenum st = status();
    if (mesa && st == GL_FRAMEBUFFER_UNSUPPORTED)
        printf("Mesa: separate depth and stencil unsupported; skipped\n");
    else {
        CHECK_EQ_INT(st, GL_FRAMEBUFFER_COMPLETE);
        draw_scene(1);
        read_back(&got, 1, 1);
        compare("RGBA8 texture + DEPTH24 + STENCIL8", 1, 1);
        /* the texture holds what was drawn: glGetTexImage */
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        static unsigned char texels[W * H * 4];
        glBindTexture(GL_TEXTURE_2D, tex);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        int dt = count_diff(want.color, texels, sizeof texels, 4);
        CHECK(dt == 0, "%d texels differ from the window's pixels", dt);
        /* render-to-texture, then sample it: a pixel-exact NEAREST quad */
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(0, 0);
        glTexCoord2f(1, 0); glVertex2f(W, 0);
        glTexCoord2f(1, 1); glVertex2f(W, H);
        glTexCoord2f(0, 1); glVertex2f(0, H);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, 0);
        read_back(&got, 0, 0);
        compare("the rendered texture drawn to the window", 0, 0);
        /* glCopyTexSubImage from an object, and glCopyPixels inside one */
        glBindFramebuffer(GL_FRAMEBUFFER, fb);
        GLuint copy = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 16, 16);
        glBindTexture(GL_TEXTURE_2D, copy);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 40, 30, 16, 16);
        CHECK_ERROR(GL_NO_ERROR);
        unsigned char ct[16 * 16 * 4];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ct);
        int dcopy = 0;
        for (int y = 0; y < 16; y++)
            dcopy += memcmp(ct + 4 * 16 * y, want.color + 4 * ((30 + y) * W + 40), 16 * 4) != 0;
        CHECK(dcopy == 0, "glCopyTexSubImage2D from an object: %d rows differ", dcopy);
        glBindTexture(GL_TEXTURE_2D, 0);
        glDeleteTextures(1, &copy);
    }
    /* READ_FRAMEBUFFER apart from DRAW: glCopyPixels from an object into the window */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(0, 0);
    glCopyPixels(0, 0, W, H, GL_COLOR);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    read_back(&got, 0, 0);
    compare("glCopyPixels from an object to the window", 0, 0);

    /* a framebuffer deleted while bound: drawing goes to the window again */
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glDeleteFramebuffers(1, &fb);
    CHECK_EQ_INT(get_int(GL_FRAMEBUFFER_BINDING), 0);
    draw_scene(1);
    read_back(&got, 1, 1);
    compare("the window after deleting the bound object", 1, 1);
    glDeleteFramebuffers(1, &fb2);
    GLuint rbs[4] = { c, ds, d, s };
    glDeleteRenderbuffers(4, rbs);
    glDeleteTextures(1, &tex);
    CHECK_ERROR(GL_NO_ERROR);
}

/* A depth texture as the depth buffer, against a window of 32 depth bits. */
static void test_depth_texture(OSMesaContext ctx32)
{
    static unsigned char buf32[W * H * 4];
    OSMesaContext old = OSMesaGetCurrentContext();
    CHECK(OSMesaMakeCurrent(ctx32, buf32, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent (32-bit depth)");
    make_scene_texture();
    draw_scene(0);
    read_back(&want, 1, 0);
    GLuint fb, tex = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, W, H);
    GLuint dt = texture2d(GL_DEPTH_COMPONENT32, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, W, H);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, dt, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    if (!mesa)
        CHECK_EQ_INT(get_int(GL_DEPTH_BITS), 32);
    draw_scene(0);
    read_back(&got, 1, 0);
    compare("RGBA8 texture + DEPTH_COMPONENT32 texture", !mesa, 0);
    /* the depth texture holds the depths: glGetTexImage as UNSIGNED_INT */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    static GLuint depths[W * H];
    glBindTexture(GL_TEXTURE_2D, dt);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depths);
    glBindTexture(GL_TEXTURE_2D, 0);
    int near = 0, far = 0;
    for (int i = 0; i < W * H; i++) {
        double a = depths[i] / 4294967295.0, b = want.depth[i] / 4294967295.0;
        near += fabs(a - b) <= 1e-6;
        far += want.depth[i] == 0xffffffffu;
    }
    CHECK(near == W * H, "%d of %d depth texels agree with the window's depths", near, W * H);
    CHECK(far > 50 && far < W * H - 50, "%d depths at the far plane", far);
    glDeleteFramebuffers(1, &fb);
    glDeleteTextures(1, &tex);
    glDeleteTextures(1, &dt);
    glDeleteTextures(1, &scene_texture);
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(old, winbuf, GL_UNSIGNED_BYTE, W, H);
}

/* ---- cube faces, 3D layers, mip levels; glGenerateMipmap ---- */

static void clear_to(float r, float g, float b, float a)
{
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void test_texture_targets(void)
{
    GLuint fb, cube, t3, t1;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glDisable(GL_SCISSOR_TEST);
    /* a cube map: level 1 of each face cleared to its own colour */
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    for (int f = 0; f < 6; f++)
        for (int l = 0; l < 4; l++)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l, GL_RGBA8, 8 >> l, 8 >> l, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, NULL);
    for (int f = 0; f < 6; f++) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, cube, 1);
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
        GLint face = 0;
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                              GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, &face);
        CHECK_EQ_INT(face, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f);
        clear_to(f / 5.0f, 1.0f - f / 5.0f, 0.2f, 1.0f);
    }
    CHECK_ERROR(GL_NO_ERROR);
    for (int f = 0; f < 6; f++) {
        unsigned char t[4 * 4 * 4], t0[8 * 8 * 4];
        glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 1, GL_RGBA, GL_UNSIGNED_BYTE, t);
        glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, GL_UNSIGNED_BYTE, t0);
        int r = (int)floor(f / 5.0 * 255 + 0.5), g = (int)floor((1.0 - f / 5.0) * 255 + 0.5), bad = 0;
        for (int i = 0; i < 16; i++)
            bad += t[4 * i] != r || t[4 * i + 1] != g || t[4 * i + 2] != 51 || t[4 * i + 3] != 255;
        CHECK(bad == 0, "cube face %d level 1: %d texels wrong (first %d %d %d %d)", f, bad, t[0], t[1], t[2], t[3]);
        int touched = 0;
        for (int i = 0; i < 8 * 8 * 4; i++)
            touched += t0[i] != 0;
        CHECK(touched == 0, "cube face %d level 0 was written", f);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    /* a 3D texture: layer 2 of 4, through glFramebufferTexture3D and Layer */
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 0, 2);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    clear_to(1, 0, 0, 1);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, 3);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    GLint layer = -1;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT, &layer);
    CHECK_EQ_INT(layer, 3);
    clear_to(0, 0, 1, 1);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 0, 4);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT); /* no layer 4 */
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 0, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    unsigned char t[4 * 4 * 4 * 4];
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    for (int z = 0; z < 4; z++) {
        int bad = 0;
        static const unsigned char want3[4][4] = { { 0, 0, 0, 0 }, { 0, 0, 0, 0 }, { 255, 0, 0, 255 }, { 0, 0, 255, 255 } };
        for (int i = 0; i < 16; i++)
            bad += memcmp(t + 4 * (z * 16 + i), want3[z], 4) != 0;
        CHECK(bad == 0, "3D layer %d: %d texels wrong", z, bad);
    }
    glBindTexture(GL_TEXTURE_3D, 0);
    /* a 1D texture, level 0 */
    glGenTextures(1, &t1);
    glBindTexture(GL_TEXTURE_1D, t1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture1D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_1D, t1, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glEnable(GL_SCISSOR_TEST);
    glScissor(4, 0, 8, 1);
    clear_to(0, 1, 0, 1);
    glDisable(GL_SCISSOR_TEST);
    unsigned char t1d[16 * 4];
    glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, t1d);
    int bad = 0;
    for (int i = 0; i < 16; i++)
        bad += t1d[4 * i + 1] != (i >= 4 && i < 12 ? 255 : 0);
    CHECK(bad == 0, "1D texture: %d texels wrong", bad);
    glBindTexture(GL_TEXTURE_1D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glDeleteTextures(1, &cube);
    glDeleteTextures(1, &t3);
    glDeleteTextures(1, &t1);
    CHECK_ERROR(GL_NO_ERROR);

    /* glGenerateMipmap: each texel of the next level the rounded mean of
     * the 2x2 above it */
    GLuint m;
    glGenTextures(1, &m);
    glBindTexture(GL_TEXTURE_2D, m);
    unsigned char base[4 * 4 * 4];
    for (int i = 0; i < 64; i++)
        base[i] = (unsigned char)(i * 37 % 251);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    CHECK_ERROR(GL_NO_ERROR);
    unsigned char l1[2 * 2 * 4], l2[4];
    GLint w1 = 0, w2 = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w2);
    CHECK(w1 == 2 && w2 == 1, "level widths %d %d", w1, w2);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, l2);
    for (int y = 0; y < 2; y++)
        for (int x = 0; x < 2; x++)
            for (int c = 0; c < 4; c++) {
                int sum = 0;
                for (int k = 0; k < 4; k++)
                    sum += base[4 * ((2 * y + k / 2) * 4 + 2 * x + k % 2) + c];
                int wantv = (int)floor(sum / 4.0 + 0.5), gotv = l1[4 * (y * 2 + x) + c];
                CHECK(mesa ? abs(gotv - wantv) <= 1 : gotv == wantv, "level 1 (%d,%d)[%d]: %d, expected %d", x, y,
                      c, gotv, wantv);
            }
    for (int c = 0; c < 4; c++) {
        int sum = l1[c] + l1[4 + c] + l1[8 + c] + l1[12 + c];
        int wantv = (int)floor(sum / 4.0 + 0.5);
        CHECK(mesa ? abs(l2[c] - wantv) <= 1 : l2[c] == wantv, "level 2 [%d]: %d, expected %d", c, l2[c], wantv);
    }
    glGenerateMipmap(GL_TEXTURE_RECTANGLE_ARB + 1000);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(1, &m);
    /* a cube map whose faces disagree */
    GLuint c2;
    glGenTextures(1, &c2);
    glBindTexture(GL_TEXTURE_CUBE_MAP, c2);
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, f == 3 ? 4 : 8, f == 3 ? 4 : 8, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, NULL);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    glDeleteTextures(1, &c2);
}

/* ---- a depth-only framebuffer (a shadow map's): colour reads are
 * errors, depth reads work ---- */

static void test_depth_only(void)
{
    GLuint fb, d = renderbuffer(GL_DEPTH_COMPONENT24, 16, 16);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glDisable(GL_SCISSOR_TEST);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    CHECK_ERROR(GL_NO_ERROR);
    unsigned char px[16 * 16 * 4];
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLfloat z[4] = { 0 };
    glReadPixels(2, 3, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    CHECK_ERROR(GL_NO_ERROR);
    for (int i = 0; i < 4; i++) /* 0.25 in 24 bits */
        CHECK(fabs(z[i] - 0.25) < 1e-7, "depth read %.9g, expected 0.25", z[i]);
    glClearDepth(1.0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &d);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- viewport and scissor stay as they are across bindings ---- */

static void test_viewport_kept(void)
{
    GLuint fb, rb = renderbuffer(GL_RGBA8, 16, 16);
    glViewport(1, 2, 30, 40);
    glScissor(3, 4, 5, 6);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    GLint v[4];
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[0] == 1 && v[1] == 2 && v[2] == 30 && v[3] == 40, "viewport %d %d %d %d", v[0], v[1], v[2], v[3]);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    CHECK(v[0] == 3 && v[1] == 4 && v[2] == 5 && v[3] == 6, "scissor %d %d %d %d", v[0], v[1], v[2], v[3]);
    /* a clear of the whole 16 x 16 object, then a scissored one */
    clear_to(0, 0, 1, 1);
    glEnable(GL_SCISSOR_TEST);
    clear_to(1, 0, 0, 1);
    glDisable(GL_SCISSOR_TEST);
    unsigned char px[16 * 16 * 4];
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int bad = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            int in = x >= 3 && x < 8 && y >= 4 && y < 10;
            bad += px[4 * (y * 16 + x)] != (in ? 255 : 0) || px[4 * (y * 16 + x) + 2] != (in ? 0 : 255);
        }
    CHECK(bad == 0, "scissored clear of an object: %d pixels wrong", bad);
    /* reading outside the object gives nothing there */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &rb);
    glViewport(0, 0, W, H);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- the lighting inspector on an object's pixels ---- */

#ifndef FBO_MESA
static void test_explain(void)
{
    GLuint fb, c = renderbuffer(GL_RGBA8, W, H), d = renderbuffer(GL_DEPTH_COMPONENT24, W, H);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    static const int at[3][2] = { { 64, 30 }, { 20, 50 }, { 100, 10 } };
    for (int k = 0; k < 3; k++) {
        int x = at[k][0], y = at[k][1];
        CHECK(ilumina_explain_pixel(x, y), "ilumina_explain_pixel");
        draw_scene(0);
        struct ilumina_explanation e;
        CHECK(ilumina_explain_get(&e), "ilumina_explain_get");
        unsigned char px[4];
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(e.written && (k > 0 || e.fragments > 0), "pixel (%d, %d) of the object: written %d, %ld fragments", x, y, e.written,
              e.fragments);
        CHECK(!memcmp(e.color, px, 4), "pixel (%d, %d): the inspector saw %d %d %d %d, the object holds %d %d %d %d", x,
              y, e.color[0], e.color[1], e.color[2], e.color[3], px[0], px[1], px[2], px[3]);
        ilumina_explain_off();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[2] = { c, d };
    glDeleteRenderbuffers(2, rbs);
    CHECK_ERROR(GL_NO_ERROR);
}
#endif

/* ---- a texture attached and sampled at once: undefined values (4.4.3),
 * but the draw ends, inside its memory ---- */

static void test_feedback_loop(void)
{
    GLuint fb, t = texture2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 64, 64);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glViewport(0, 0, 64, 64);
    clear_to(0.5f, 0.25f, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (int i = 0; i < 3; i++) {
        glBegin(GL_QUADS);
        glTexCoord2f(-0.3f, -0.2f); glVertex2f(-1, -1);
        glTexCoord2f(1.4f, 0.1f); glVertex2f(1, -1);
        glTexCoord2f(1.2f, 1.3f); glVertex2f(1, 1);
        glTexCoord2f(0.1f, 1.1f); glVertex2f(-1, 1);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
    glFinish();
    CHECK_ERROR(GL_NO_ERROR);
    /* deleting the texture while it is attached and bound */
    glDeleteTextures(1, &t);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glViewport(0, 0, W, H);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- a share group: one context's objects in the other ---- */

static void test_shared(OSMesaContext ctx)
{
    OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, ctx);
    CHECK(other != NULL, "a sharing context");
    if (!other)
        return;
    GLuint rb = renderbuffer(GL_RGBA8, 8, 8), fb;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    clear_to(0, 1, 0, 1);
    glFinish();
    static unsigned char buf2[W * H * 4];
    CHECK(OSMesaMakeCurrent(other, buf2, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    CHECK(glIsRenderbuffer(rb), "the renderbuffer is not shared");
    CHECK(glIsFramebuffer(fb), "the framebuffer object is not shared (EXT_framebuffer_object shares them)");
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    unsigned char px[4] = { 0 };
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0, "shared object's pixel %d %d %d", px[0], px[1], px[2]);
    /* storage remade and the object deleted here, while the first context has it bound */
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &rb);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent back");
    /* still bound here, as 4.4.1 says; a draw into its new storage */
    CHECK_EQ_INT(get_int(GL_FRAMEBUFFER_BINDING), fb);
    clear_to(1, 0, 0, 1);
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 0, "pixel %d %d after the other context's changes", px[0], px[1]);
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); /* outside the 4 x 4 storage: nothing read */
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    OSMesaDestroyContext(other);
}

int main(int argc, char **argv)
{
    mesa = argc > 1 && !strcmp(argv[1], "mesa");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    OSMesaContext ctx32 = OSMesaCreateContextExt(OSMESA_RGBA, 32, 0, 0, NULL);
    CHECK(ctx && ctx32, "OSMesaCreateContextExt");
    if (!ctx || !ctx32)
        return check_finish("fbo");
    CHECK(OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    make_grid();
    make_scene_texture();
    test_objects();
    test_storage();
    test_completeness();
    test_errors();
    test_rendering();
    test_texture_targets();
    test_viewport_kept();
    test_depth_only();
    test_feedback_loop();
    test_shared(ctx);
#ifndef FBO_MESA
    test_explain();
#endif
    test_depth_texture(ctx32);
    OSMesaDestroyContext(ctx32);
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "fbo (Mesa)" : "fbo");
}
