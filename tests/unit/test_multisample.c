/* test_multisample.c [mesa]: multisampling (ARB_multisample, GL 2.1 3.2.1
 * and 4.1.3; EXT_framebuffer_multisample's multisampled renderbuffers).
 *
 * The checks are written from the specs, apart from the code: the
 * renderbuffer's samples and every error of glRenderbufferStorageMultisample,
 * FRAMEBUFFER_INCOMPLETE_MULTISAMPLE, MAX_SAMPLES, SAMPLES and SAMPLE_BUFFERS
 * of the draw framebuffer, the multisample state (enables, glSampleCoverage,
 * MULTISAMPLE_BIT, display lists). Built twice: against ilumina, and with
 * MS_MESA against Mesa's libOSMesa (llvmpipe), which runs the checks the
 * specs decide and not ilumina's own choices (exactly 4 samples for every
 * request of 1 to 4). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>

#ifdef MS_MESA
#define TOO_MANY_SAMPLES GL_INVALID_OPERATION
#else
#define TOO_MANY_SAMPLES GL_INVALID_VALUE
#endif

#define W 64
#define H 48
static unsigned char winbuf[W * H * 4];

static GLint get_int(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static GLint rb_param(GLenum pname)
{
    GLint v = -12345;
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, pname, &v);
    return v;
}

/* A renderbuffer of samples samples (left bound). */
static GLuint renderbuffer_ms(GLsizei samples, GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    return rb;
}

/* ---- storage: samples and their errors ---- */

static void test_storage(void)
{
    CHECK_EQ_INT(get_int(GL_MAX_SAMPLES), 4);
    CHECK_EQ_INT(get_int(GL_MAX_SAMPLES_EXT), 4);
    GLuint rb = renderbuffer_ms(0, GL_RGBA8, 8, 4);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_SAMPLES), 0);
    /* every request of 1 to MAX_SAMPLES gets a count from it to MAX_SAMPLES;
     * ilumina's is always 4 */
    for (int s = 1; s <= 4; s++) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, 8, 4);
        CHECK_ERROR(GL_NO_ERROR);
        GLint got = rb_param(GL_RENDERBUFFER_SAMPLES);
        CHECK(got >= s && got <= 4, "%d samples asked for, %d given", s, got);
#ifndef MS_MESA
        CHECK_EQ_INT(got, 4);
#endif
        CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_WIDTH), 8);
        CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_HEIGHT), 4);
        CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_INTERNAL_FORMAT), GL_RGBA8);
        CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_RED_SIZE), 8);
    }
    /* the EXT name, and the other formats */
    glRenderbufferStorageMultisampleEXT(GL_RENDERBUFFER_EXT, 2, GL_DEPTH_COMPONENT24, 5, 6);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(rb_param(GL_RENDERBUFFER_SAMPLES_EXT) >= 2, "EXT: %d samples", rb_param(GL_RENDERBUFFER_SAMPLES_EXT));
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_DEPTH_SIZE), 24);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_WIDTH), 5);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, 5, 6);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_STENCIL_SIZE), 8);
    /* glRenderbufferStorage is samples 0 */
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 3, 3);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_SAMPLES), 0);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 7, 7);
    CHECK_ERROR(GL_NO_ERROR);

    /* errors change nothing. More than MAX_SAMPLES is INVALID_VALUE
     * (EXT_framebuffer_multisample, GL 3.0 4.4.2.1); Mesa, which has
     * ARB_internalformat_query, gives GL 4.2's INVALID_OPERATION for more
     * than the format supports (docs/mesa-differences.md) */
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 5, GL_RGBA8, 2, 2);
    CHECK_ERROR(TOO_MANY_SAMPLES);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, -1, GL_RGBA8, 2, 2);
    CHECK_ERROR(GL_INVALID_VALUE);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, -1, 2);
    CHECK_ERROR(GL_INVALID_VALUE);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 2, get_int(GL_MAX_RENDERBUFFER_SIZE) + 1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 2, 2);
    CHECK_ERROR(GL_NO_ERROR);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 7, 7);
    glRenderbufferStorageMultisample(GL_TEXTURE_2D, 4, GL_RGBA8, 2, 2);
    CHECK_ERROR(GL_INVALID_ENUM);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_TEXTURE_2D, 2, 2); /* no internal format */
    CHECK_ERROR(GL_INVALID_ENUM);
    glRenderbufferStorageMultisampleEXT(GL_RENDERBUFFER, 5, GL_RGBA8, 2, 2);
    CHECK_ERROR(TOO_MANY_SAMPLES);
    CHECK(rb_param(GL_RENDERBUFFER_SAMPLES) >= 4, "samples %d after the errors", rb_param(GL_RENDERBUFFER_SAMPLES));
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_WIDTH), 7);
    CHECK_EQ_INT(rb_param(GL_RENDERBUFFER_INTERNAL_FORMAT), GL_RGBA8);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 2, 2); /* none bound */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDeleteRenderbuffers(1, &rb);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- completeness, SAMPLES and SAMPLE_BUFFERS ---- */

static GLenum status(void) { return glCheckFramebufferStatus(GL_FRAMEBUFFER); }

static void test_completeness(void)
{
    /* framebuffer 0: no multisample buffer */
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 0);
    CHECK_EQ_INT(get_int(GL_SAMPLES), 0);
    GLuint c4 = renderbuffer_ms(4, GL_RGBA8, 16, 16), d4 = renderbuffer_ms(4, GL_DEPTH24_STENCIL8, 16, 16);
    GLuint c0 = renderbuffer_ms(0, GL_RGBA8, 16, 16), d0 = renderbuffer_ms(0, GL_DEPTH_COMPONENT24, 16, 16);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLuint fb;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c4);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    GLint samples = get_int(GL_SAMPLES);
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 1);
    CHECK(samples >= 4, "SAMPLES %d", samples);
#ifndef MS_MESA
    CHECK_EQ_INT(samples, 4);
#endif
    /* and a multisampled depth-stencil buffer with it */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, d4);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    CHECK_EQ_INT(get_int(GL_DEPTH_BITS), 24);
    CHECK_EQ_INT(get_int(GL_STENCIL_BITS), 8);
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 1);
    /* a single-sampled depth buffer with multisampled colour */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    CHECK_EQ_INT(glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT), GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE_EXT);
    /* two colour attachments, one multisampled */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, c0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    /* a texture (no samples) with a multisampled renderbuffer */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, tex, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    /* an incomplete draw framebuffer draws nothing */
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    /* single-sampled throughout: complete, no sample buffer */
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 0);
    CHECK_EQ_INT(get_int(GL_SAMPLES), 0);
    /* new storage of an attached renderbuffer changes the framebuffer's samples */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, 0, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, c0);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 3, GL_RGBA8, 16, 16);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 1);
    /* only the draw framebuffer counts */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_BUFFERS), 0);
    CHECK_EQ_INT(get_int(GL_SAMPLES), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    GLuint rbs[4] = { c4, d4, c0, d0 };
    glDeleteRenderbuffers(4, rbs);
    glDeleteTextures(1, &tex);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- the multisample state (table 6.15) ---- */

static GLfloat get_float(GLenum pname)
{
    GLfloat v = -1;
    glGetFloatv(pname, &v);
    return v;
}

static void test_state(void)
{
    CHECK(glIsEnabled(GL_MULTISAMPLE), "MULTISAMPLE is enabled at first");
    CHECK(!glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE), "SAMPLE_ALPHA_TO_COVERAGE");
    CHECK(!glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), "SAMPLE_ALPHA_TO_ONE");
    CHECK(!glIsEnabled(GL_SAMPLE_COVERAGE), "SAMPLE_COVERAGE");
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 1.0, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_COVERAGE_INVERT), GL_FALSE);
    glSampleCoverage(0.25f, GL_TRUE);
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.25, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_COVERAGE_INVERT), GL_TRUE);
    glSampleCoverage(7.0f, GL_FALSE); /* clamped to [0, 1] */
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 1.0, 0);
    glSampleCoverageARB(-3.0f, GL_TRUE);
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.0, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_COVERAGE_INVERT), GL_TRUE);
    glBegin(GL_POINTS);
    glSampleCoverage(0.5f, GL_FALSE); /* not between glBegin and glEnd */
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.0, 0);

    /* MULTISAMPLE_BIT keeps all of it; ENABLE_BIT the enables */
    glSampleCoverage(0.75f, GL_FALSE);
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.5f, GL_TRUE);
    glPopAttrib();
    CHECK(glIsEnabled(GL_MULTISAMPLE) && !glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE) &&
          !glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE) && !glIsEnabled(GL_SAMPLE_COVERAGE), "MULTISAMPLE_BIT's enables");
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.75, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_COVERAGE_INVERT), GL_FALSE);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.5f, GL_TRUE);
    glPopAttrib();
    CHECK(glIsEnabled(GL_MULTISAMPLE) && !glIsEnabled(GL_SAMPLE_COVERAGE), "ENABLE_BIT's multisample enables");
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.5, 0); /* not ENABLE_BIT's */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glSampleCoverage(0.125f, GL_FALSE);
    glDisable(GL_MULTISAMPLE);
    glPopAttrib();
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.5, 0);
    CHECK(glIsEnabled(GL_MULTISAMPLE), "ALL_ATTRIB_BITS");

    /* display lists compile glSampleCoverage and the enables */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glSampleCoverage(0.375f, GL_FALSE);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEndList();
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.5, 0); /* compiled, not run */
    CHECK(glIsEnabled(GL_MULTISAMPLE), "compiling ran glDisable");
    glCallList(list);
    CHECK_NEAR(get_float(GL_SAMPLE_COVERAGE_VALUE), 0.375, 0);
    CHECK_EQ_INT(get_int(GL_SAMPLE_COVERAGE_INVERT), GL_FALSE);
    CHECK(!glIsEnabled(GL_MULTISAMPLE) && glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), "the list's enables");
    glDeleteLists(list, 1);
    /* the defaults again */
    glEnable(GL_MULTISAMPLE);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glSampleCoverage(1.0f, GL_FALSE);
    CHECK_ERROR(GL_NO_ERROR);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    if (!ctx)
        return check_finish("multisample");
    CHECK(OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    test_storage();
    test_completeness();
    test_state();
    OSMesaDestroyContext(ctx);
#ifdef MS_MESA
    return check_finish("multisample (Mesa)");
#else
    return check_finish("multisample");
#endif
}
