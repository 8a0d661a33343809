/* test_arbfbo.c [mesa]: what GL_ARB_framebuffer_object asks beyond
 * EXT_framebuffer_object, checked against values written from the ARB
 * spec's text (its compatibility form, written against GL 2.1):
 * - 4.4.1, 4.4.2.1: glBindFramebuffer and glBindRenderbuffer take only
 *   names Gen returned; the EXT names, which are not their aliases, make
 *   an object of any name;
 * - 4.4.1, 4.4.4.2: attachments of different sizes (drawing, clearing and
 *   depth testing reach their intersection only) and formats are complete;
 * - 4.4.4: ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY renderbuffers
 *   and textures (and RGB textures) are colour-renderable, and 4.3.2 reads
 *   them back as (0, 0, 0, A), (L, 0, 0, 1), (L, 0, 0, A) and
 *   (I, 0, 0, 1); a texture drawn into samples as its base says;
 * - 4.4.2.3: glFramebufferTexture3D's and glFramebufferTextureLayer's
 *   errors, FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER;
 * - 6.1.15: glGetFramebufferAttachmentParameteriv's pnames, framebuffer
 *   0's FRAMEBUFFER_DEFAULT buffers, and its errors;
 * - 4.3.2: READ_BUFFER NONE, on an object and on framebuffer 0;
 * - 4.2.4: glAccum with the draw and read framebuffers apart.
 * Built twice: against ilumina, and with argument "mesa" against Mesa's
 * libOSMesa, where the cases docs/mesa-differences.md lists check Mesa's
 * documented answer instead (so that the list stays true). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 32
#define H 32
static int mesa;
static unsigned char winbuf[W * H * 4];

static GLenum status(void) { return glCheckFramebufferStatus(GL_FRAMEBUFFER); }

static GLint attachment_param(GLenum target, GLenum attachment, GLenum pname)
{
    GLint v = -12345;
    glGetFramebufferAttachmentParameteriv(target, attachment, pname, &v);
    return v;
}

static GLint rb_param(GLenum pname)
{
    GLint v = -12345;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, pname, &v);
    return v;
}

static GLuint renderbuffer(GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    return rb;
}

static void ortho(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* ---- names (4.4.1, 4.4.2.1; "Dependencies on EXT_framebuffer_object") ---- */

static void test_names(void)
{
    GLint v = -1;
    /* a name GenFramebuffers never returned: ARB's name refuses it and
     * binds nothing (Mesa's compatibility context takes it) */
    glBindFramebuffer(GL_FRAMEBUFFER, 4321);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, mesa ? 4321 : 0);
    CHECK(glIsFramebuffer(4321) == (mesa ? GL_TRUE : GL_FALSE), "glIsFramebuffer(4321) after glBindFramebuffer");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 4322);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    glGetIntegerv(GL_RENDERBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, mesa ? 4322 : 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    /* EXT's names make an object of it */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 4323);
    CHECK_ERROR(GL_NO_ERROR);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, 4323);
    CHECK(glIsFramebuffer(4323), "glBindFramebufferEXT(4323) made no framebuffer");
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, 4324);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glIsRenderbuffer(4324), "glBindRenderbufferEXT(4324) made no renderbuffer");
    /* ...which ARB's names then bind: it is an object now */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 4323);
    CHECK_ERROR(GL_NO_ERROR);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, 4323);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    /* a generated name binds; once deleted, ARB's name refuses it again */
    GLuint fb, rb;
    glGenFramebuffers(1, &fb);
    glGenRenderbuffers(1, &rb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    CHECK_ERROR(GL_NO_ERROR);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, fb);
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &rb);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &v);
    CHECK_EQ_INT(v, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    /* name 0 is always fine; the targets' errors come first */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_TEXTURE_2D, 4321);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBindRenderbuffer(GL_FRAMEBUFFER, 4322);
    CHECK_ERROR(GL_INVALID_ENUM);
    GLuint dead[4] = { 4321, 4322, 4323, 4324 };
    glDeleteFramebuffers(1, &dead[0]);
    glDeleteFramebuffers(1, &dead[2]);
    glDeleteRenderbuffers(1, &dead[1]);
    glDeleteRenderbuffers(1, &dead[3]);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- sizes and formats that differ (4.4.1, 4.4.4.2) ---- */

static void test_mixed_sizes(void)
{
    GLuint fb, c16 = renderbuffer(GL_RGBA8, 16, 12), d8 = renderbuffer(GL_DEPTH_COMPONENT24, 8, 10);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c16);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* the whole 16 x 12 image, blue */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE); /* not EXT's DIMENSIONS */
    /* the framebuffer is 8 x 10: a clear and a quad over 16 x 12 reach
     * the intersection only */
    glClearColor(1, 0, 0, 1);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ortho(16, 12);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0, 1, 0);
    quad(0, 0, 16, 12, 0.5f); /* window z 0.25, in front of the cleared 0.5 */
    glDisable(GL_DEPTH_TEST);
    CHECK_ERROR(GL_NO_ERROR);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    unsigned char px[16 * 12 * 4];
    glReadPixels(0, 0, 16, 12, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int bad = 0;
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            const unsigned char *p = px + 4 * (y * 16 + x);
            int in = x < 8 && y < 10;
            bad += p[0] != 0 || p[1] != (in ? 255 : 0) || p[2] != (in ? 0 : 255);
        }
    CHECK(bad == 0, "a 16 x 12 colour and an 8 x 10 depth image: %d pixels outside the rule", bad);
    /* the depth image was written where the quad passed: 0.25 */
    GLuint fb2;
    glGenFramebuffers(1, &fb2);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    GLfloat z[8 * 10];
    glReadPixels(0, 0, 8, 10, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    bad = 0;
    for (int i = 0; i < 8 * 10; i++)
        bad += fabs(z[i] - 0.25) > 1e-6;
    CHECK(bad == 0, "%d depths are not 0.25 (first %g)", bad, z[0]);
    /* now the colour image smaller than the depth one: a 4 x 4 colour and
     * the 8 x 10 depth; the depth past 4 x 4 stays as it was */
    GLuint c4 = renderbuffer(GL_RGBA8, 4, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d8);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, fb2);
    glReadPixels(0, 0, 8, 10, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    bad = 0;
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 8; x++)
            bad += fabs(z[y * 8 + x] - (x < 4 && y < 4 ? 1.0 : 0.25)) > 1e-6;
    CHECK(bad == 0, "a depth clear through a 4 x 4 colour image: %d depths outside the rule", bad);
    /* a stencil image wider than the colour one (10 x 12): the framebuffer
     * is 10 x 6, the stencil's rows 12 long */
    GLuint s8 = renderbuffer(GL_STENCIL_INDEX8, 12, 6), c10 = renderbuffer(GL_RGBA8, 10, 12);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c10);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, s8);
    GLenum st = status();
    if (mesa && st == GL_FRAMEBUFFER_UNSUPPORTED) {
        printf("Mesa: a lone stencil renderbuffer is unsupported; skipped\n");
    } else {
        CHECK_EQ_INT(st, GL_FRAMEBUFFER_COMPLETE);
        glClearStencil(0);
        glClear(GL_STENCIL_BUFFER_BIT);
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glStencilOp(GL_INCR, GL_INCR, GL_INCR);
        quad(0, 0, 16, 12, 0);
        quad(2, 0, 16, 12, 0);
        glDisable(GL_STENCIL_TEST);
        GLubyte s[10 * 6];
        glPixelStorei(GL_PACK_ALIGNMENT, 1); /* rows of 10 bytes */
        glReadPixels(0, 0, 10, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        bad = 0;
        for (int y = 0; y < 6; y++)
            for (int x = 0; x < 10; x++)
                bad += s[y * 10 + x] != (x < 2 ? 1 : 2);
        CHECK(bad == 0, "stencil of a 10 x 12 colour and a 12 x 6 stencil image: %d values wrong", bad);
        /* blitted to the window's stencil buffer, by rows of the image's
         * own length */
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glClear(GL_STENCIL_BUFFER_BIT);
        glBlitFramebuffer(0, 0, 10, 6, 0, 0, 10, 6, GL_STENCIL_BUFFER_BIT, GL_NEAREST);
        CHECK_ERROR(GL_NO_ERROR);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        memset(s, 9, sizeof s);
        glReadPixels(0, 0, 10, 6, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
        bad = 0;
        for (int y = 0; y < 6; y++)
            for (int x = 0; x < 10; x++)
                bad += s[y * 10 + x] != (x < 2 ? 1 : 2);
        CHECK(bad == 0, "the 12 x 6 stencil image blitted to the window: %d values wrong", bad);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glDeleteFramebuffers(1, &fb2);
    GLuint rbs[5] = { c16, d8, c4, s8, c10 };
    glDeleteRenderbuffers(5, rbs);
    glViewport(0, 0, W, H);
    CHECK_ERROR(GL_NO_ERROR);
}

static void test_mixed_formats(void)
{
    GLuint fb, rgba = renderbuffer(GL_RGBA8, 4, 4), rgb = renderbuffer(GL_RGB8, 4, 4);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rgba);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, rgb);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE); /* not EXT's FORMATS */
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_COLOR_ATTACHMENT1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char a[4], b[4];
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, a);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, b);
    CHECK(a[0] == 51 && a[1] == 102 && a[2] == 153 && a[3] == 204, "RGBA8 attachment %d %d %d %d", a[0], a[1], a[2],
          a[3]);
    CHECK(b[0] == 51 && b[1] == 102 && b[2] == 153 && b[3] == 255, "RGB8 attachment %d %d %d %d (alpha reads 1)",
          b[0], b[1], b[2], b[3]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[2] = { rgba, rgb };
    glDeleteRenderbuffers(2, rbs);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- the compatibility profile's colour-renderable formats (4.4.4) ---- */

static void test_formats(void)
{
    /* ReadPixels (4.3.2): the components the base format has, G, B and A
     * absent read 0, 0 and 1 */
    static const struct {
        GLenum format;
        int r, g, b, a; /* what a clear to (0.2, 0.4, 0.6, 0.8) reads */
        int rbits, abits; /* RENDERBUFFER_RED_SIZE, _ALPHA_SIZE as ilumina answers */
    } f[] = {
        { GL_ALPHA8, 0, 0, 0, 204, 0, 8 },           { GL_ALPHA, 0, 0, 0, 204, 0, 8 },
        { GL_LUMINANCE8, 51, 0, 0, 255, 0, 0 },      { GL_LUMINANCE, 51, 0, 0, 255, 0, 0 },
        { GL_LUMINANCE8_ALPHA8, 51, 0, 0, 204, 0, 8 }, { GL_LUMINANCE_ALPHA, 51, 0, 0, 204, 0, 8 },
        { GL_INTENSITY8, 51, 0, 0, 255, 0, 0 },      { GL_INTENSITY, 51, 0, 0, 255, 0, 0 },
        { GL_RGB5, 51, 102, 153, 255, 8, 0 },        { GL_RGBA4, 51, 102, 153, 204, 8, 8 },
        { GL_RGB10_A2, 51, 102, 153, 204, 8, 8 },    { GL_RGBA16, 51, 102, 153, 204, 8, 8 },
    };
    GLuint fb;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glDisable(GL_SCISSOR_TEST);
    for (size_t i = 0; i < sizeof f / sizeof *f; i++) {
        GLuint rb = renderbuffer(f[i].format, 4, 4);
        CHECK(glGetError() == GL_NO_ERROR, "glRenderbufferStorage(0x%x) refused", f[i].format);
        CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_INTERNAL_FORMAT), f[i].format);
        if (!mesa) { /* the bits are the implementation's (Mesa may store more) */
            CHECK(rb_param(GL_RENDERBUFFER_RED_SIZE) == f[i].rbits && rb_param(GL_RENDERBUFFER_ALPHA_SIZE) == f[i].abits &&
                      rb_param(GL_RENDERBUFFER_DEPTH_SIZE) == 0 && rb_param(GL_RENDERBUFFER_STENCIL_SIZE) == 0,
                  "format 0x%x: red %d alpha %d", f[i].format, rb_param(GL_RENDERBUFFER_RED_SIZE),
                  rb_param(GL_RENDERBUFFER_ALPHA_SIZE));
        }
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
        GLenum st = status();
        if (mesa && st == GL_FRAMEBUFFER_UNSUPPORTED) {
            printf("Mesa: format 0x%x unsupported as a colour attachment\n", f[i].format);
            glDeleteRenderbuffers(1, &rb);
            continue;
        }
        CHECK(st == GL_FRAMEBUFFER_COMPLETE, "format 0x%x: status 0x%x", f[i].format, st);
        if (!mesa)
            CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE),
                         f[i].abits);
        glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
        glClear(GL_COLOR_BUFFER_BIT);
        unsigned char px[4] = { 1, 2, 3, 4 };
        glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        int slack = f[i].format == GL_RGBA4 || f[i].format == GL_RGB5 || f[i].format == GL_RGB10_A2 ? 20 : 0;
        if (mesa && (f[i].format == GL_RGB5 || f[i].format == GL_RGBA4 || f[i].format == GL_RGB10_A2))
            slack = 40; /* Mesa's fewer bits */
        CHECK(abs(px[0] - f[i].r) <= slack && abs(px[1] - f[i].g) <= slack && abs(px[2] - f[i].b) <= slack &&
                  abs(px[3] - f[i].a) <= slack,
              "format 0x%x reads %d %d %d %d, expected %d %d %d %d", f[i].format, px[0], px[1], px[2], px[3], f[i].r,
              f[i].g, f[i].b, f[i].a);
        /* blending reads the destination the same way: ONE, ONE adds to
         * the components present, the others stay 0 (alpha 1) */
        if (!slack) {
            ortho(4, 4);
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
            glColor4f(0.2f, 0.2f, 0.2f, 0.1f);
            quad(0, 0, 4, 4, 0);
            glDisable(GL_BLEND);
            glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            const int was[4] = { f[i].r, f[i].g, f[i].b, f[i].a }, add[4] = { 51, 51, 51, 26 };
            int want[4];
            for (int k = 0; k < 4; k++)
                want[k] = k < 3 ? (was[k] ? was[k] + add[k] : 0) : was[k] == 255 ? 255 : was[k] + add[k];
            CHECK(px[0] == want[0] && px[1] == want[1] && px[2] == want[2] && px[3] == want[3],
                  "format 0x%x after blending reads %d %d %d %d, expected %d %d %d %d", f[i].format, px[0], px[1],
                  px[2], px[3], want[0], want[1], want[2], want[3]);
        }
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
        glDeleteRenderbuffers(1, &rb);
    }
    /* still not renderable: a colour index, a compressed format, 3 */
    static const GLenum not_renderable[] = { GL_COLOR_INDEX8_EXT, GL_COMPRESSED_RGBA, 3 };
    GLuint rb = renderbuffer(GL_RGBA8, 2, 2);
    for (size_t i = 0; i < sizeof not_renderable / sizeof *not_renderable; i++) {
        glRenderbufferStorage(GL_RENDERBUFFER, not_renderable[i], 4, 4);
        CHECK(glGetError() == GL_INVALID_ENUM, "glRenderbufferStorage(0x%x) taken", not_renderable[i]);
    }
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_WIDTH), 2); /* unchanged */
    glDeleteRenderbuffers(1, &rb);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glViewport(0, 0, W, H);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Texture images of every colour-renderable base: drawn into, read back
 * as 4.3.2 says (as the renderbuffers above), and sampled as 3.8.13's
 * tables say of the base (MODULATE by white: (L, L, L, 1), (I, I, I, I),
 * (1, 1, 1, A)...), so the texels keep the base's expansion. */
static void test_texture_formats(void)
{
    static const struct {
        GLenum internal, base;
        int read[4], sampled[4];
    } f[] = {
        { GL_RGB8, GL_RGB, { 51, 102, 153, 255 }, { 51, 102, 153, 255 } },
        { GL_LUMINANCE8, GL_LUMINANCE, { 51, 0, 0, 255 }, { 51, 51, 51, 255 } },
        { GL_ALPHA8, GL_ALPHA, { 0, 0, 0, 204 }, { 255, 255, 255, 204 } },
        { GL_LUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, { 51, 0, 0, 204 }, { 51, 51, 51, 204 } },
        { GL_INTENSITY8, GL_INTENSITY, { 51, 0, 0, 255 }, { 51, 51, 51, 51 } },
        { GL_RGBA8, GL_RGBA, { 51, 102, 153, 204 }, { 51, 102, 153, 204 } },
    };
    GLuint fb, t;
    glGenFramebuffers(1, &fb);
    glGenTextures(1, &t);
    glDisable(GL_SCISSOR_TEST);
    for (size_t i = 0; i < sizeof f / sizeof *f; i++) {
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, f[i].internal, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glBindFramebuffer(GL_FRAMEBUFFER, fb);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
        GLenum st = status();
        CHECK(st == GL_FRAMEBUFFER_COMPLETE, "texture base 0x%x: status 0x%x", f[i].base, st);
        if (st != GL_FRAMEBUFFER_COMPLETE)
            continue;
        /* a clear, then a quad with the green and blue channels masked
         * off (a luminance texel's copies of L move with red) */
        glClearColor(0.9f, 0.9f, 0.9f, 0.9f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
        glClearColor(0.2f, 0.0f, 0.0f, 0.8f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        ortho(4, 4);
        glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
        glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE);
        quad(0, 0, 4, 4, 0);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        unsigned char px[4] = { 1, 2, 3, 4 };
        glReadPixels(1, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == f[i].read[0] && px[1] == f[i].read[1] && px[2] == f[i].read[2] && px[3] == f[i].read[3],
              "texture base 0x%x reads %d %d %d %d, expected %d %d %d %d", f[i].base, px[0], px[1], px[2], px[3],
              f[i].read[0], f[i].read[1], f[i].read[2], f[i].read[3]);
        /* sampled into the window */
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        ortho(W, H);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glColor4f(1, 1, 1, 1);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex2f(0, 0);
        glTexCoord2f(1, 0); glVertex2f(4, 0);
        glTexCoord2f(1, 1); glVertex2f(4, 4);
        glTexCoord2f(0, 1); glVertex2f(0, 4);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        glReadPixels(1, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == f[i].sampled[0] && px[1] == f[i].sampled[1] && px[2] == f[i].sampled[2] &&
                  px[3] == f[i].sampled[3],
              "texture base 0x%x samples %d %d %d %d, expected %d %d %d %d", f[i].base, px[0], px[1], px[2], px[3],
              f[i].sampled[0], f[i].sampled[1], f[i].sampled[2], f[i].sampled[3]);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(1, &t);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glViewport(0, 0, W, H);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- FramebufferTexture3D and FramebufferTextureLayer (4.4.2.3) ---- */

static void test_layers(void)
{
    GLuint fb, t3, t2, cube;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexImage3D(GL_TEXTURE_3D, 1, GL_RGBA8, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexImage3D(GL_TEXTURE_3D, 2, GL_RGBA8, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); /* mipmap complete:
                                                   later GL (Mesa) asks it of a level other than the base */
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_ERROR(GL_NO_ERROR);
    /* each layer its own colour (the fourth stays 0) */
    for (int z = 0; z < 3; z++) {
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, z);
        CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER), z);
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL), 0);
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE),
                     0);
        glClearColor(z == 0, z == 1, z == 2, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    unsigned char texels[4 * 4 * 4 * 4];
    glBindTexture(GL_TEXTURE_3D, t3);
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    int bad = 0;
    for (int z = 0; z < 4; z++)
        for (int i = 0; i < 16; i++) {
            const unsigned char *p = texels + 4 * (z * 16 + i);
            bad += p[0] != (z == 0 ? 255 : 0) || p[1] != (z == 1 ? 255 : 0) || p[2] != (z == 2 ? 255 : 0) ||
                   p[3] != (z < 3 ? 255 : 0);
        }
    CHECK(bad == 0, "3D layers through glFramebufferTextureLayer: %d texels wrong", bad);
    /* a layer past the image's depth: attachment incomplete; level 1 has one */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, 4);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 1, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 1, 2);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 1, 1);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    /* errors: each leaves the attachment as it was (t3, level 1, layer 1) */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t2, 0, 0);
    CHECK_ERROR(GL_INVALID_OPERATION); /* not a 3D texture */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 9999, 0, 0);
    CHECK_ERROR(GL_INVALID_OPERATION); /* no texture */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    GLint max3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, max3d);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 0, max3d);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, -1, 0);
    CHECK_ERROR(GL_INVALID_VALUE);
    int levels3d = 0;
    while ((1 << levels3d) <= max3d)
        levels3d++; /* log2(MAX_3D_TEXTURE_SIZE) + 1 */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, levels3d, 0);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFramebufferTextureLayer(GL_TEXTURE_3D, GL_COLOR_ATTACHMENT0, t3, 0, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_FRONT_LEFT, t3, 0, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* textarget: a texture target not the command's is INVALID_OPERATION,
     * the texture's own target must match */
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2, 0, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t3, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP, cube, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture1D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t2, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X, t2, 0);
    CHECK_ERROR(GL_INVALID_OPERATION); /* a 2D texture is no cube map */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RGBA, t2, 0);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), t3);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL), 1);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER), 1);
    /* a cube face and a 2D texture: LAYER reads 0 */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, cube, 0);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE),
                 GL_TEXTURE_CUBE_MAP_NEGATIVE_Y);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER), 0);
    /* a cube map: no 3D texture (Mesa, following GL 4, attaches the face) */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, cube, 0, 0);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    /* texture 0 detaches, whatever the layer and level */
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, -5, -7);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_NONE);
    /* a level past the base of a texture that is not mipmap complete: ARB
     * asks only that the image exist (Mesa, as GL 4.5's 9.4.1, that the
     * texture be mipmap complete) */
    GLuint t3b;
    glGenTextures(1, &t3b);
    glBindTexture(GL_TEXTURE_3D, t3b);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexImage3D(GL_TEXTURE_3D, 1, GL_RGBA8, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3b, 1, 1);
    CHECK_EQ_INT(status(), mesa ? GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT : GL_FRAMEBUFFER_COMPLETE);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0, 0, 0);
    glDeleteTextures(1, &t3b);
    /* framebuffer 0 takes none */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t3, 0, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDeleteFramebuffers(1, &fb);
    GLuint ts[3] = { t3, t2, cube };
    glDeleteTextures(3, ts);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- GetFramebufferAttachmentParameteriv (6.1.15) ---- */

static void test_attachment_queries(void)
{
    /* framebuffer 0 (single-buffered, 24 depth bits, 8 stencil) */
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                 GL_FRAMEBUFFER_DEFAULT);
    CHECK_EQ_INT(attachment_param(GL_DRAW_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE), 8);
    CHECK_EQ_INT(attachment_param(GL_READ_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE), 8);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 0);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
                 GL_UNSIGNED_NORMALIZED);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING), GL_LINEAR);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_FRAMEBUFFER_DEFAULT);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 24);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE), 0);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                 GL_FRAMEBUFFER_DEFAULT);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE), 8);
    if (!mesa) /* Mesa's is UNSIGNED_INT for its packed Z24_S8 winsys buffer */
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE), GL_INDEX);
    CHECK_ERROR(GL_NO_ERROR);
    /* buffers the drawable does not have are NONE: other queries fail
     * (Mesa answers a single-buffered drawable's BACK_LEFT with its front
     * buffer) */
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                 mesa ? GL_FRAMEBUFFER_DEFAULT : GL_NONE);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_FRONT_RIGHT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_NONE);
    CHECK_ERROR(GL_NO_ERROR);
    attachment_param(GL_FRAMEBUFFER, GL_FRONT_RIGHT, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* AUXi: AUX_BUFFERS is 0, so there is no i */
    attachment_param(GL_FRAMEBUFFER, GL_AUX0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* OBJECT_NAME is not described for FRAMEBUFFER_DEFAULT */
    attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* FRONT and BACK are not in 6.1.15's list (GL 4.5 adds them; Mesa
     * takes them) */
    attachment_param(GL_FRAMEBUFFER, GL_FRONT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_ENUM);
    /* an object's attachment names are no buffers of framebuffer 0 */
    attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_TEXTURE_WIDTH);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_TEXTURE_2D, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);

    /* an object: a renderbuffer, a texture, packed depth-stencil, empty */
    GLuint fb, c = renderbuffer(GL_RGB8, 4, 4), ds = renderbuffer(GL_DEPTH24_STENCIL8, 4, 4), d = renderbuffer(GL_DEPTH_COMPONENT16, 4, 4), t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ds);
    CHECK_ERROR(GL_NO_ERROR);
    static const GLenum sizes[6] = { GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
                                     GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                                     GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE };
    static const int rgb8[6] = { 8, 8, 8, 0, 0, 0 }, rgba8[6] = { 8, 8, 8, 8, 0, 0 }, d24s8[6] = { 0, 0, 0, 0, 24, 8 };
    for (int k = 0; k < 6; k++) {
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, sizes[k]), rgb8[k]);
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, sizes[k]), rgba8[k]);
        CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, sizes[k]), d24s8[k]);
    }
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
                 GL_UNSIGNED_NORMALIZED);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
                 GL_UNSIGNED_NORMALIZED);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE),
                 GL_UNSIGNED_NORMALIZED);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING),
                 GL_LINEAR);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), ds);
    CHECK_ERROR(GL_NO_ERROR);
    /* DEPTH_STENCIL_ATTACHMENT has no one component type (GL 4.4) */
    attachment_param(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* ...nor any answer when depth and stencil are different objects */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), 16);
    attachment_param(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* a renderbuffer has no level, layer or face */
    attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* an empty attachment: TYPE NONE, NAME 0, the rest INVALID_OPERATION */
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE), GL_NONE);
    CHECK_EQ_INT(attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), 0);
    CHECK_ERROR(GL_NO_ERROR);
    static const GLenum others[] = { GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER,
                                     GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
                                     GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING };
    for (size_t i = 0; i < sizeof others / sizeof *others; i++) {
        GLint v = attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, others[i]);
        GLenum e = glGetError();
        CHECK(e == GL_INVALID_OPERATION && v == -12345, "empty attachment, pname 0x%x: error 0x%x, value %d", others[i],
              e, v);
    }
    /* no such attachment point: past the last colour attachment
     * INVALID_OPERATION, a name of framebuffer 0 INVALID_ENUM */
    attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 15, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_OPERATION);
    attachment_param(GL_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_DEPTH, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE);
    CHECK_ERROR(GL_INVALID_ENUM);
    attachment_param(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, 0x1234);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* READ_FRAMEBUFFER asks the read binding: framebuffer 0 there */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    CHECK_EQ_INT(attachment_param(GL_READ_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                 GL_FRAMEBUFFER_DEFAULT);
    CHECK_EQ_INT(attachment_param(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
                 GL_RENDERBUFFER);
    CHECK_ERROR(GL_NO_ERROR);
    /* the renderbuffer's own queries */
    glBindRenderbuffer(GL_RENDERBUFFER, ds);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_DEPTH_SIZE), 24);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_STENCIL_SIZE), 8);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_RED_SIZE), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[3] = { c, ds, d };
    glDeleteRenderbuffers(3, rbs);
    glDeleteTextures(1, &t);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- READ_BUFFER NONE (4.3.2) ---- */

static void test_read_none(void)
{
    GLuint fb, c = renderbuffer(GL_RGBA8, 4, 4), d = renderbuffer(GL_DEPTH_COMPONENT24, 4, 4), t;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    glReadBuffer(GL_NONE);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    unsigned char px[64];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glRasterPos2i(0, 0);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1);
    CHECK_ERROR(GL_INVALID_OPERATION);
    if (!mesa) { /* Mesa 22.3's glCopyTexImage2D crashes reading NONE */
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0);
        CHECK_ERROR(GL_INVALID_OPERATION);
    }
    GLint w = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 2); /* the failed copy made no image */
    /* depth is no colour buffer: it still reads and copies */
    GLfloat z = -1;
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(fabs(z - 0.75) < 1e-6, "depth %g", z);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 2, 2, 0);
    CHECK_ERROR(GL_NO_ERROR);
    /* no stencil buffer: stencil reads are INVALID_OPERATION */
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* without a depth buffer, depth reads and copies fail too */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 2, 2, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* a read buffer again: the copy works */
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 0);
    CHECK_ERROR(GL_NO_ERROR);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[2] = { c, d };
    glDeleteRenderbuffers(2, rbs);
    glDeleteTextures(1, &t);
    /* glAccum with the draw and read framebuffers apart (4.2.4): an
     * object read, framebuffer 0 (with its accumulation buffer) drawn */
    {
        GLuint rfb, rc = renderbuffer(GL_RGBA8, 4, 4);
        glGenFramebuffers(1, &rfb);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, rfb);
        glFramebufferRenderbuffer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rc);
        CHECK_EQ_INT(glCheckFramebufferStatus(GL_READ_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
        glAccum(GL_LOAD, 1.0f);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glAccum(GL_LOAD, 1.0f);
        CHECK_ERROR(GL_NO_ERROR);
        glDeleteFramebuffers(1, &rfb);
        glDeleteRenderbuffers(1, &rc);
    }
    /* framebuffer 0: NONE is a read buffer too */
    glReadBuffer(GL_NONE);
    CHECK_ERROR(GL_NO_ERROR);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    CHECK_ERROR(GL_NO_ERROR);
    glReadBuffer(GL_FRONT);
    glClearDepth(1.0);
    CHECK_ERROR(GL_NO_ERROR);
}

int main(int argc, char **argv)
{
    mesa = argc > 1 && !strcmp(argv[1], "mesa");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL); /* with an accumulation buffer */
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    if (!ctx)
        return check_finish("arbfbo");
    CHECK(OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    test_names();
    test_mixed_sizes();
    test_mixed_formats();
    test_formats();
    test_texture_formats();
    test_layers();
    test_attachment_queries();
    test_read_none();
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "arbfbo (Mesa)" : "arbfbo");
}
