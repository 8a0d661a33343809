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

/* ---- coverage, counted by an occlusion query ----
 *
 * With SAMPLE_BUFFERS 1, SAMPLES_PASSED counts the samples that pass the
 * depth test (4.1.7), so a query of a draw with no depth test counts the
 * samples it covers: this oracle's count is made here, from 3.2.1's fixed
 * positions (llvmpipe's 4x pattern) and the top-left rule, in exact
 * integers of 1/256 pixel. Vertices lie on that grid, and the orthographic
 * projection onto a power-of-two viewport keeps them there. */

#define MW 64
#define MH 32
static const int sample_x[4] = { 96, 224, 32, 160 }, sample_y[4] = { 32, 96, 160, 224 }; /* in 1/256 */

struct tri { long x[3], y[3]; }; /* in 1/256 pixel */

/* Is the point (px, py) (1/256 units) inside: left of every edge of the
 * counter-clockwise triangle, or on an edge that is a left edge (going
 * down) or a top edge (horizontal, going left)? Mesa's llvmpipe takes a
 * point on a horizontal edge for the polygon above it instead (a bottom
 * edge, going right), pixel centres as well as samples, in the window as
 * in objects (docs/mesa-differences.md). */
#ifdef MS_MESA
static const int bottom_rule = 1;
#else
static const int bottom_rule = 0;
#endif
static int inside(const struct tri *t, long px, long py)
{
    long x[3] = { t->x[0], t->x[1], t->x[2] }, y[3] = { t->y[0], t->y[1], t->y[2] };
    long long area = (long long)(x[1] - x[0]) * (y[2] - y[0]) - (long long)(x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0)
        return 0;
    if (area < 0) {
        long tx = x[1], ty = y[1];
        x[1] = x[2]; y[1] = y[2]; x[2] = tx; y[2] = ty;
    }
    for (int i = 0; i < 3; i++) {
        long ax = x[i], ay = y[i], bx = x[(i + 1) % 3], by = y[(i + 1) % 3];
        long long e = (long long)(bx - ax) * (py - ay) - (long long)(by - ay) * (px - ax);
        if (e < 0)
            return 0;
        if (e == 0 && !(by < ay || (by == ay && (bottom_rule ? bx > ax : bx < ax))))
            return 0;
    }
    return 1;
}

/* The samples (per_sample) or the pixel centres, times 4, it covers in
 * the MW x MH framebuffer. */
static long oracle_count(const struct tri *t, int per_sample)
{
    long n = 0;
    for (int py = 0; py < MH; py++)
        for (int px = 0; px < MW; px++) {
            if (!per_sample) {
                n += 4 * inside(t, px * 256L + 128, py * 256L + 128);
                continue;
            }
            for (int s = 0; s < 4; s++)
                n += inside(t, px * 256L + sample_x[s], py * 256L + sample_y[s]);
        }
    return n;
}

static GLuint query;

static void begin_count(void) { glBeginQuery(GL_SAMPLES_PASSED, query); }

static long end_count(void)
{
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint n = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
    return (long)n;
}

/* the count, read once (a failed CHECK_EQ_INT evaluates its argument again) */
#define CHECK_COUNT(want) do { long got_ = end_count(); CHECK_EQ_INT(got_, want); } while (0)
#define CHECK_ALPHA_COUNT(alpha, want) do { long got_ = count_rect_alpha(alpha); CHECK_EQ_INT(got_, want); } while (0)

/* Where Mesa's llvmpipe departs (docs/mesa-differences.md), the Mesa
 * build checks what it measured: a fragment that covers every sample
 * without per-sample rasterization (MULTISAMPLE off; bitmaps and pixel
 * rectangles) counts one sample, not four; lines are rasterized with
 * multisample coverage (ilumina's cover every sample of the pixels of
 * single-sample rasterization); glDrawPixels(GL_STENCIL_INDEX) writes one
 * sample of each pixel. */
#ifdef MS_MESA
#define ILUMINA_OR_MESA(il, mesa) (mesa)
#else
#define ILUMINA_OR_MESA(il, mesa) (il)
#endif

static void vertex256(long x, long y, float z) { glVertex3f((float)x / 256.0f, (float)y / 256.0f, z); }

static void draw_tri(const struct tri *t, float z)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++)
        vertex256(t->x[i], t->y[i], z);
    glEnd();
}

static void draw_rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static uint32_t rng = 12345;
static long rnd(long n)
{
    rng = rng * 1664525u + 1013904223u;
    return (long)((rng >> 8) % (uint32_t)n);
}

/* A multisampled framebuffer object of colour, depth and stencil, bound. */
static GLuint ms_fb, ms_color, ms_depth;

static void bind_ms_framebuffer(void)
{
    ms_color = renderbuffer_ms(4, GL_RGBA8, MW, MH);
    ms_depth = renderbuffer_ms(4, GL_DEPTH24_STENCIL8, MW, MH);
    glGenFramebuffers(1, &ms_fb);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ms_depth);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glViewport(0, 0, MW, MH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, MW, 0, MH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

static void unbind_ms_framebuffer(void)
{
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &ms_fb);
    GLuint rbs[2] = { ms_color, ms_depth };
    glDeleteRenderbuffers(2, rbs);
    glViewport(0, 0, W, H);
}

static void test_coverage(void)
{
    glGenQueries(1, &query);
    bind_ms_framebuffer();
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    /* random triangles of both windings, some of them slivers */
    int bad = 0, bad_centre = 0;
    long total = 0;
    for (int i = 0; i < 300; i++) {
        struct tri t; /* inside the framebuffer: clipping would move the edges by its rounding */
        for (int k = 0; k < 3; k++) {
            t.x[k] = rnd(MW * 256L + 1);
            t.y[k] = rnd(MH * 256L + 1);
        }
        if (i % 3 == 0) { /* thin: the third vertex near the first edge */
            t.x[2] = (t.x[0] + t.x[1]) / 2 + rnd(64) - 32;
            t.y[2] = (t.y[0] + t.y[1]) / 2 + rnd(64) - 32;
        }
        if (i % 7 == 0) { /* small: within a pixel or two */
            t.x[0] = 256 + rnd(MW * 256L - 512); t.y[0] = 256 + rnd(MH * 256L - 512);
            t.x[1] = t.x[0] + rnd(400) - 200; t.y[1] = t.y[0] + rnd(400) - 200;
            t.x[2] = t.x[0] + rnd(400) - 200; t.y[2] = t.y[0] + rnd(400) - 200;
        }
        if (i % 11 == 0) { /* vertices on the sample grid (eighths of a pixel): many samples on edges */
            for (int k = 0; k < 3; k++) {
                t.x[k] &= ~31L;
                t.y[k] &= ~31L;
            }
        }
        for (int k = 0; k < 3; k++) {
            t.x[k] = t.x[k] < 0 ? 0 : t.x[k] > MW * 256L ? MW * 256L : t.x[k];
            t.y[k] = t.y[k] < 0 ? 0 : t.y[k] > MH * 256L ? MH * 256L : t.y[k];
        }
        long want = oracle_count(&t, 1);
        begin_count();
        draw_tri(&t, 0);
        long got = end_count();
        if (got != want && bad++ < 5)
            fprintf(stderr, "triangle %d (%ld,%ld %ld,%ld %ld,%ld)/256: %ld samples covered, expected %ld\n", i, t.x[0],
                    t.y[0], t.x[1], t.y[1], t.x[2], t.y[2], got, want);
        total += want;
        /* MULTISAMPLE off: single-sample coverage, every sample of the pixel */
        glDisable(GL_MULTISAMPLE);
        want = oracle_count(&t, 0) / ILUMINA_OR_MESA(1, 4);
        begin_count();
        draw_tri(&t, 0);
        got = end_count();
        glEnable(GL_MULTISAMPLE);
        if (got != want && bad_centre++ < 5)
            fprintf(stderr, "triangle %d, MULTISAMPLE off: %ld samples, expected %ld\n", i, got, want);
    }
    CHECK(bad == 0, "%d of 300 triangles covered other samples than the oracle's", bad);
    CHECK(bad_centre == 0, "%d of 300 triangles, MULTISAMPLE off, covered other pixels", bad_centre);
    CHECK(total > 20000, "the triangles covered %ld samples in all", total);

    /* edges through the sample positions: a rectangle whose left edge
     * passes through sample 0 of its pixels (x .375), bottom edge through
     * sample 0 (y .125), right edge through sample 3 (x .625), top edge
     * through sample 3 (y .875); as two triangles and as one quad */
    struct tri a = { { 2 * 256 + 96, 10 * 256 + 160, 10 * 256 + 160 }, { 1 * 256 + 32, 1 * 256 + 32, 9 * 256 + 224 } };
    struct tri b = { { 2 * 256 + 96, 10 * 256 + 160, 2 * 256 + 96 }, { 1 * 256 + 32, 9 * 256 + 224, 9 * 256 + 224 } };
    long want = oracle_count(&a, 1) + oracle_count(&b, 1);
    /* by hand: columns 2..10 and rows 1..9; on the edges, the left and top
     * ones' samples are in, the right and bottom ones' out (Mesa: bottom in,
     * top out) */
    long by_hand = 0;
    for (int py = 1; py <= 9; py++)
        for (int px = 2; px <= 10; px++)
            for (int s = 0; s < 4; s++) {
                long sx = px * 256L + sample_x[s], sy = py * 256L + sample_y[s];
                int in_x = sx >= 2 * 256 + 96 && sx < 10 * 256 + 160;
                int in_y = bottom_rule ? sy >= 1 * 256 + 32 && sy < 9 * 256 + 224 : sy > 1 * 256 + 32 && sy <= 9 * 256 + 224;
                by_hand += in_x && in_y;
            }
    CHECK_EQ_INT(by_hand, bottom_rule ? 289 : 288);
    CHECK_EQ_INT(want, by_hand);
    begin_count();
    draw_tri(&a, 0);
    draw_tri(&b, 0);
    CHECK_COUNT(want);
    begin_count();
    draw_rect(2.375f, 1.125f, 10.625f, 9.875f, 0);
    CHECK_COUNT(want);
    /* a fan around a point on a sample: each sample once */
    begin_count();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(20.375f, 10.125f);
    for (int k = 0; k <= 8; k++) {
        static const float ring[9][2] = { { 4, 0 }, { 4, 4 }, { 0, 4 }, { -4, 4 }, { -4, 0 }, { -4, -4 }, { 0, -4 }, { 4, -4 }, { 4, 0 } };
        glVertex2f(20.375f + ring[k][0], 10.125f + ring[k][1]);
    }
    glEnd();
    CHECK_COUNT(8L * 8 * 4);
    /* a sliver between the pixel centres still covers samples: the rows y
     * 5.1 to 5.2 hold sample 0 (y 5.125) of every pixel it crosses */
    begin_count();
    draw_rect(4.0f, 5.1f, 12.0f, 5.2f, 0);
    CHECK_COUNT(8);
    glDisable(GL_MULTISAMPLE);
    begin_count();
    draw_rect(4.0f, 5.1f, 12.0f, 5.2f, 0);
    CHECK_COUNT(0);
    glEnable(GL_MULTISAMPLE);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* A draw large enough to be walked by every thread at once (8192 vertices
 * and more): a grid of small triangles, many between the pixel centres. */
static void test_large_draw(void)
{
    bind_ms_framebuffer();
    glDisable(GL_DEPTH_TEST);
    enum { N = 3000 };
    static float v[N * 3][2];
    long want = 0;
    for (int i = 0; i < N; i++) {
        struct tri t;
        long cx = rnd(MW * 256L), cy = rnd(MH * 256L);
        for (int k = 0; k < 3; k++) {
            t.x[k] = cx + rnd(300) - 150;
            t.y[k] = cy + rnd(300) - 150;
            v[i * 3 + k][0] = (float)t.x[k] / 256.0f;
            v[i * 3 + k][1] = (float)t.y[k] / 256.0f;
        }
        want += oracle_count(&t, 1);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    begin_count();
    glDrawArrays(GL_TRIANGLES, 0, N * 3);
    CHECK_COUNT(want);
    glDisableClientState(GL_VERTEX_ARRAY);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- depth and stencil per sample ---- */

static void test_depth_stencil(void)
{
    bind_ms_framebuffer();
    const long all = 4L * MW * MH;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    /* a plane at window depth 0.5, then one whose depth rises with x and
     * meets it at x = 20.5, between sample columns: it passes at the
     * samples left of there (columns 0..19, and samples 0 and 2 of
     * column 20, at x offsets .375 and .125) */
    draw_rect(0, 0, MW, MH, 0.0f); /* object z 0: window 0.5 */
    glBegin(GL_QUADS); /* window z = 0.5 + (x - 20.5) / 128, object z = 1 - 2 window z */
    glVertex3f(0, 0, 0.3203125f); glVertex3f(MW, 0, -0.6796875f);
    glVertex3f(MW, MH, -0.6796875f); glVertex3f(0, MH, 0.3203125f);
    glEnd();
    begin_count();
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.3203125f); glVertex3f(MW, 0, -0.6796875f);
    glVertex3f(MW, MH, -0.6796875f); glVertex3f(0, MH, 0.3203125f);
    glEnd();
    CHECK_COUNT(0); /* LESS: equal depths do not pass */
    glClear(GL_DEPTH_BUFFER_BIT);
    draw_rect(0, 0, MW, MH, 0.0f);
    begin_count();
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.3203125f); glVertex3f(MW, 0, -0.6796875f);
    glVertex3f(MW, MH, -0.6796875f); glVertex3f(0, MH, 0.3203125f);
    glEnd();
    CHECK_COUNT((20L * 4 + 2) * MH);
    /* with MULTISAMPLE off every sample takes the centre's depth: columns 0..19 */
    glDisable(GL_MULTISAMPLE);
    glClear(GL_DEPTH_BUFFER_BIT);
    draw_rect(0, 0, MW, MH, 0.0f);
    begin_count();
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.3203125f); glVertex3f(MW, 0, -0.6796875f);
    glVertex3f(MW, MH, -0.6796875f); glVertex3f(0, MH, 0.3203125f);
    glEnd();
    CHECK_COUNT(ILUMINA_OR_MESA(20L * 4 * MH, 20L * MH));
    glEnable(GL_MULTISAMPLE);

    /* glClear clears every sample, inside the scissor box */
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 4, 10, 6);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f); /* 0.5: passes where 1.0 was cleared */
    CHECK_COUNT(4L * 10 * 6);
    glClear(GL_DEPTH_BUFFER_BIT);

    /* stencil per sample: a triangle's samples marked, then counted */
    struct tri t = { { 5 * 256 + 17, 40 * 256 + 3, 22 * 256 + 200 }, { 3 * 256 + 9, 11 * 256 + 130, 29 * 256 + 77 } };
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    draw_tri(&t, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f);
    CHECK_COUNT(oracle_count(&t, 1));
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f);
    CHECK_COUNT(all - oracle_count(&t, 1));
    /* glClear(STENCIL) clears every sample */
    glClear(GL_STENCIL_BUFFER_BIT);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f);
    CHECK_COUNT(all);
    /* glDrawPixels(GL_STENCIL_INDEX) writes every sample of its pixels */
    GLubyte ones[6 * 3];
    memset(ones, 1, sizeof ones);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(30, 20);
    glDrawPixels(6, 3, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ones);
    CHECK_ERROR(GL_NO_ERROR);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f);
    CHECK_COUNT(ILUMINA_OR_MESA(4L * 6 * 3, 6L * 3));
    glDisable(GL_STENCIL_TEST);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- 4.1.3: sample coverage and alpha to coverage ---- */

static long count_rect_alpha(float alpha)
{
    glColor4f(1, 1, 1, alpha);
    begin_count();
    draw_rect(0, 0, MW, MH, 0.0f);
    return end_count();
}

static void test_sample_masks(void)
{
    bind_ms_framebuffer();
    const long px = (long)MW * MH;
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SAMPLE_COVERAGE);
    static const struct { float value; GLboolean invert; long samples; } cov[] = {
        { 1.0f, 0, 4 }, { 0.75f, 0, 3 }, { 0.5f, 0, 2 }, { 0.3f, 0, 1 }, { 0.2f, 0, 0 }, { 0.0f, 0, 0 },
        { 0.5f, 1, 2 }, { 0.25f, 1, 3 }, { 1.0f, 1, 0 }, { 0.0f, 1, 4 }, { 0.99f, 0, 3 },
    };
    for (unsigned i = 0; i < sizeof cov / sizeof cov[0]; i++) {
        glSampleCoverage(cov[i].value, cov[i].invert);
        long got = count_rect_alpha(1.0f);
        CHECK(got == cov[i].samples * px, "SAMPLE_COVERAGE_VALUE %g%s: %ld samples a pixel, expected %ld", cov[i].value,
              cov[i].invert ? " inverted" : "", got / px, cov[i].samples);
    }
    /* the mask and its inverse are complementary: with depth, one pass
     * each, every sample written once */
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glSampleCoverage(0.5f, GL_FALSE);
    CHECK_ALPHA_COUNT(1.0f, 2 * px);
    glSampleCoverage(0.5f, GL_TRUE);
    CHECK_ALPHA_COUNT(1.0f, 2 * px); /* the other two samples: depth 1.0 there */
    glDisable(GL_SAMPLE_COVERAGE);
    CHECK_ALPHA_COUNT(1.0f, 0);      /* every sample at 0.5 now */
    glDisable(GL_DEPTH_TEST);
    glSampleCoverage(1.0f, GL_FALSE);

    /* alpha to coverage: sample s kept where alpha > s / 4 */
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    static const struct { float alpha; long samples; } a2c[] = {
        { 1.0f, 4 }, { 0.8f, 4 }, { 0.75f, 3 }, { 0.6f, 3 }, { 0.5f, 2 }, { 0.3f, 2 }, { 0.25f, 1 }, { 0.1f, 1 }, { 0.0f, 0 },
    };
    for (unsigned i = 0; i < sizeof a2c / sizeof a2c[0]; i++) {
        long got = count_rect_alpha(a2c[i].alpha);
        CHECK(got == a2c[i].samples * px, "alpha %g to coverage: %ld samples a pixel, expected %ld", a2c[i].alpha,
              got / px, a2c[i].samples);
    }
    /* with sample coverage too: the two masks ANDed */
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.5f, GL_TRUE); /* samples 2 and 3 */
    CHECK_ALPHA_COUNT(0.6f, 1 * px); /* samples 0..2 and 2..3: sample 2 */
    CHECK_ALPHA_COUNT(0.4f, 0);
    glDisable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(1.0f, GL_FALSE);
    /* MULTISAMPLE off: 4.1.3 does not apply */
    glDisable(GL_MULTISAMPLE);
    CHECK_ALPHA_COUNT(0.1f, ILUMINA_OR_MESA(4 * px, px));
    glEnable(GL_MULTISAMPLE);
    /* lines, points and pixel rectangles meet it too */
    glColor4f(1, 1, 1, 0.3f);
    begin_count();
    glBegin(GL_POINTS);
    glVertex2f(10.5f, 10.5f);
    glEnd();
    CHECK_COUNT(2);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColor4f(1, 1, 1, 1);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- lines, points, bitmaps and pixel rectangles cover every sample of
 * their pixels ---- */

static void test_other_primitives(void)
{
    bind_ms_framebuffer();
    glDisable(GL_DEPTH_TEST);
    begin_count();
    glBegin(GL_POINTS);
    glVertex2f(3.5f, 4.5f);
    glVertex2f(30.5f, 20.5f);
    glEnd();
    CHECK_COUNT(8);
    CHECK_ERROR(GL_NO_ERROR);
    begin_count();
    glBegin(GL_LINES); /* x-major: one pixel a column, 20 columns */
    glVertex2f(5.5f, 6.5f);
    glVertex2f(25.5f, 9.5f);
    glEnd();
    CHECK_COUNT(ILUMINA_OR_MESA(4 * 20, 82));
    CHECK_ERROR(GL_NO_ERROR);
    static const GLubyte bits[2] = { 0xa5, 0xff }; /* 4 + 8 bits set */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(10, 10);
    begin_count();
    glBitmap(8, 2, 0, 0, 0, 0, bits);
    CHECK_COUNT(ILUMINA_OR_MESA(4 * 12, 12));
    CHECK_ERROR(GL_NO_ERROR);
    GLubyte img[5 * 4 * 4];
    memset(img, 200, sizeof img);
    glRasterPos2i(40, 2);
    begin_count();
    glDrawPixels(5, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    CHECK_COUNT(ILUMINA_OR_MESA(4 * 20, 20));
    CHECK_ERROR(GL_NO_ERROR);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- reading a multisampled framebuffer: INVALID_OPERATION (GL 3.0
 * 4.3.2, 4.3.3, 3.8.2); copying into one is drawing ---- */

static void test_reads(void)
{
    bind_ms_framebuffer();
    GLubyte px[4 * 4 * 4] = { 0 };
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glRasterPos2i(10, 10);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 2, 2, GL_DEPTH);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 2, 2, GL_STENCIL);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    GLubyte texels[4 * 4 * 4];
    memset(texels, 77, sizeof texels);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 2, 2, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLint w = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    CHECK_EQ_INT(w, 4); /* the image as it was */
    /* only the read framebuffer counts: reading the window while drawing here */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_NO_ERROR);
    glDisable(GL_DEPTH_TEST);
    begin_count();
    glCopyPixels(0, 0, 3, 2, GL_COLOR); /* from the window into every sample here */
    CHECK_COUNT(ILUMINA_OR_MESA(4 * 6, 6));
    CHECK_ERROR(GL_NO_ERROR);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
    CHECK_ERROR(GL_NO_ERROR);
    /* and reading here while drawing to the window */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDeleteTextures(1, &tex);
    unbind_ms_framebuffer();
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- the resolve by glBlitFramebuffer (GL 3.0 4.3.3, EXT_framebuffer_
 * multisample): each pixel the average of its samples; depth and stencil
 * one sample's (sample 0's, here and on llvmpipe) ---- */

static GLuint ss_fb, ss_color, ss_depth;

static void make_single_framebuffer(GLenum color_format)
{
    ss_color = renderbuffer_ms(0, color_format, MW, MH);
    ss_depth = renderbuffer_ms(0, GL_DEPTH24_STENCIL8, MW, MH);
    glGenFramebuffers(1, &ss_fb);
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ss_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ss_depth);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ss_depth);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glClearColor(0.1f, 0.1f, 0.1f, 0.1f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0, 0, 0, 0);
}

static void free_single_framebuffer(void)
{
    glDeleteFramebuffers(1, &ss_fb);
    GLuint rbs[2] = { ss_color, ss_depth };
    glDeleteRenderbuffers(2, rbs);
}

/* ms_fb resolved into ss_fb, read back; ms_fb bound again */
static void resolve_and_read(GLbitfield mask, GLenum filter, GLubyte *px, GLfloat *z)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ss_fb);
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW, MH, mask, filter);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (px)
        glReadPixels(0, 0, MW, MH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (z)
        glReadPixels(0, 0, MW, MH, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
}

static void test_resolve(void)
{
    bind_ms_framebuffer();
    make_single_framebuffer(GL_RGBA8);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    glDisable(GL_DEPTH_TEST);
    static GLubyte px[MW * MH * 4];
    static GLfloat z[MW * MH];
    /* a flat colour over a triangle's samples: each channel stored as v
     * (255, 128, 64, 255), the pixel round(v n / 4) for n samples covered */
    struct tri t = { { 3 * 256 + 40, 57 * 256 + 11, 21 * 256 + 133 }, { 2 * 256 + 77, 9 * 256 + 200, 30 * 256 + 5 } };
    glColor4f(1.0f, 0.5f, 0.25f, 1.0f);
    draw_tri(&t, 0);
    for (int pass = 0; pass < 2; pass++) {
        resolve_and_read(GL_COLOR_BUFFER_BIT, pass ? GL_LINEAR : GL_NEAREST, px, NULL);
        int bad = 0, partial = 0;
        for (int y = 0; y < MH; y++)
            for (int x = 0; x < MW; x++) {
                int n = 0;
                for (int s = 0; s < 4; s++)
                    n += inside(&t, x * 256L + sample_x[s], y * 256L + sample_y[s]);
                partial += n > 0 && n < 4;
                static const int v[4] = { 255, 128, 64, 255 };
                for (int k = 0; k < 4; k++) {
                    int want = (int)floor(v[k] * n / 4.0 + 0.5), got = px[4 * (y * MW + x) + k];
                    if (abs(got - want) > ILUMINA_OR_MESA(0, 1) && bad++ < 5)
                        fprintf(stderr, "resolved pixel (%d, %d)[%d]: %d, expected %d (%d samples)\n", x, y, k, got, want, n);
                }
            }
        CHECK(bad == 0, "%d resolved components differ from the samples' average", bad);
        CHECK(partial > 50, "only %d pixels partly covered", partial);
    }
    /* depth: sample 0's. The plane rises with x: window z 0.5 + (x - 20.5) / 128 */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.3203125f); glVertex3f(MW, 0, -0.6796875f);
    glVertex3f(MW, MH, -0.6796875f); glVertex3f(0, MH, 0.3203125f);
    glEnd();
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    resolve_and_read(GL_DEPTH_BUFFER_BIT, GL_NEAREST, NULL, z);
    int bad = 0;
    for (int y = 0; y < MH; y++)
        for (int x = 0; x < MW; x++) {
            double want = 0.5 + (x + 0.375 - 20.5) / 128.0;
            if (fabs(z[y * MW + x] - want) > 2e-6 && bad++ < 5)
                fprintf(stderr, "resolved depth (%d, %d): %.9g, expected sample 0's %.9g\n", x, y, z[y * MW + x], want);
        }
    CHECK(bad == 0, "%d resolved depths are not sample 0's", bad);

    /* a single-sampled source into every sample of a multisampled destination */
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0, 0, 0, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ss_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ms_fb);
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW, MH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    resolve_and_read(GL_COLOR_BUFFER_BIT, GL_NEAREST, px, NULL);
    bad = 0;
    for (int i = 0; i < MW * MH; i++)
        bad += abs(px[4 * i] - 51) > 0 || abs(px[4 * i + 1] - 102) > 0 || abs(px[4 * i + 2] - 153) > 0 ||
               abs(px[4 * i + 3] - 204) > 0;
    CHECK(bad == 0, "%d pixels of a colour replicated in every sample, then resolved, are not that colour", bad);

    /* the errors, each changing nothing */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ss_fb);
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW / 2, MH, GL_COLOR_BUFFER_BIT, GL_NEAREST); /* scaled */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 9, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBlitFramebuffer(0, 0, 8, 8, 4, 4, 12, 12, GL_COLOR_BUFFER_BIT, GL_NEAREST); /* offset, the same size: fine */
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    free_single_framebuffer();
    make_single_framebuffer(GL_RGB8); /* another format */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ss_fb);
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW, MH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(ILUMINA_OR_MESA(GL_INVALID_OPERATION, GL_NO_ERROR)); /* Mesa resolves RGBA8 into RGB8 */
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW, MH, GL_DEPTH_BUFFER_BIT, GL_NEAREST); /* depth alone: fine */
    CHECK_ERROR(GL_NO_ERROR);
    /* multisampled into multisampled, as many samples: copied sample by sample */
    GLuint c2 = renderbuffer_ms(4, GL_RGBA8, MW, MH), fb2;
    glGenFramebuffers(1, &fb2);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb2);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c2);
    glBlitFramebuffer(0, 0, MW, MH, 0, 0, MW, MH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb2);
    glDeleteRenderbuffers(1, &c2);
    free_single_framebuffer();
    unbind_ms_framebuffer();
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
    test_coverage();
    test_large_draw();
    test_depth_stencil();
    test_sample_masks();
    test_other_primitives();
    test_reads();
    test_resolve();
    OSMesaDestroyContext(ctx);
#ifdef MS_MESA
    return check_finish("multisample (Mesa)");
#else
    return check_finish("multisample");
#endif
}
