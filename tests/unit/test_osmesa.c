/* test_osmesa.c: the OSMesa API. Every colour format, Y_UP, ROW_LENGTH,
 * rebinding to another buffer and size, depth and stencil buffers,
 * OSMesaCreateContextAttribs (and the GL versions it takes), OSMesaGetProcAddress, and two threads each
 * with its own current context. Pixels are written by glClear, with the
 * scissor test to address single rows. */
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

/* Clear the whole buffer to one colour, then window row y = 0 to another. */
static void paint(float r, float g, float b, float a)
{
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 1 << 20, 1);
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

static void test_formats(void)
{
    static const struct { GLenum format; int bpp; uint8_t bytes[4]; } cases[] = {
        /* clear colour (1, 0.5, 0.25, 0.2) -> R 255, G 128, B 64, A 51 */
        { OSMESA_RGBA, 4, { 255, 128, 64, 51 } },
        { OSMESA_BGRA, 4, { 64, 128, 255, 51 } },
        { OSMESA_ARGB, 4, { 51, 255, 128, 64 } },
        { OSMESA_RGB, 3, { 255, 128, 64, 0 } },
        { OSMESA_BGR, 3, { 64, 128, 255, 0 } },
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        uint8_t buf[8 * 4 * 4 + 16]; /* a guard band after the largest image */
        memset(buf, 0xee, sizeof buf);
        OSMesaContext c = OSMesaCreateContext(cases[i].format, NULL);
        CHECK(c != NULL, "format 0x%x", cases[i].format);
        CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 4), "bind format 0x%x", cases[i].format);
        paint(1.0f, 0.5f, 0.25f, 0.2f);
        /* Y_UP (the default): window row 0 is the first row in memory */
        CHECK(memcmp(buf, cases[i].bytes, (size_t)cases[i].bpp) == 0,
              "format 0x%x bytes %d %d %d %d", cases[i].format, buf[0], buf[1], buf[2], buf[3]);
        CHECK(memcmp(buf + 7 * cases[i].bpp, cases[i].bytes, (size_t)cases[i].bpp) == 0, "last pixel of row 0");
        CHECK(buf[8 * cases[i].bpp] == 0, "row 1 is cleared to zero");
        CHECK(buf[8 * 4 * cases[i].bpp] == 0xee, "nothing written past the buffer");
        GLint bits[4];
        glGetIntegerv(GL_RED_BITS, &bits[0]);
        glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
        CHECK(bits[0] == 8 && bits[3] == (cases[i].bpp == 4 ? 8 : 0), "bits %d %d", bits[0], bits[3]);
        GLint w, h, fmt; void *p;
        CHECK(OSMesaGetColorBuffer(c, &w, &h, &fmt, &p) && w == 8 && h == 4 &&
              fmt == (GLint)cases[i].format && p == buf, "OSMesaGetColorBuffer");
        GLint v;
        OSMesaGetIntegerv(OSMESA_FORMAT, &v); CHECK_EQ_INT(v, cases[i].format);
        OSMesaGetIntegerv(OSMESA_TYPE, &v); CHECK_EQ_INT(v, GL_UNSIGNED_BYTE);
        OSMesaGetIntegerv(OSMESA_WIDTH, &v); CHECK_EQ_INT(v, 8);
        OSMesaGetIntegerv(OSMESA_HEIGHT, &v); CHECK_EQ_INT(v, 4);
        /* types no buffer of the format takes (osmesa_types has the
         * GL_UNSIGNED_SHORT and GL_FLOAT ones) */
        CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT_5_6_5, 8, 4), "5/6/5 refused");
        CHECK(!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_INT, 8, 4), "GL_UNSIGNED_INT refused");
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }

    /* RGB 565: R in the top five bits */
    uint16_t px[4 * 2];
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGB_565, NULL);
    CHECK(c != NULL, "RGB_565 context");
    CHECK(!OSMesaMakeCurrent(c, px, GL_UNSIGNED_BYTE, 4, 2), "565 wants GL_UNSIGNED_SHORT_5_6_5");
    CHECK(OSMesaMakeCurrent(c, px, GL_UNSIGNED_SHORT_5_6_5, 4, 2), "bind 565");
    paint(1.0f, 0.5f, 0.0f, 1.0f); /* R 31, G round(0.5 * 63) = 32, B 0 */
    CHECK_EQ_INT(px[0], (31 << 11) | (32 << 5));
    CHECK_EQ_INT(px[4], 0);
    GLint g; glGetIntegerv(GL_GREEN_BITS, &g); CHECK_EQ_INT(g, 6);
    OSMesaDestroyContext(c);
    CHECK(OSMesaGetCurrentContext() == NULL, "destroying the current context releases it");

    CHECK(OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL) == NULL, "colour index is refused");
    CHECK(OSMesaCreateContext(0x9999, NULL) == NULL, "an unknown format is refused");
}

static void test_y_up_and_row_length(void)
{
    enum { W = 4, H = 3, ROW = 6 };
    uint8_t buf[ROW * H * 4];
    memset(buf, 0xee, sizeof buf);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), "bind");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, ROW);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint v;
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v); CHECK_EQ_INT(v, ROW);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v); CHECK_EQ_INT(v, 0);
    paint(1, 1, 1, 1);
    /* Y_UP off: window row 0 is the last row in memory */
    for (int row = 0; row < H; row++)
        for (int x = 0; x < ROW; x++) {
            uint8_t want = x >= W ? 0xee : row == H - 1 ? 255 : 0;
            CHECK(buf[(row * ROW + x) * 4] == want, "row %d x %d: %d, expected %d",
                  row, x, buf[(row * ROW + x) * 4], want);
        }
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 2); /* shorter than the width */
    CHECK_ERROR(GL_INVALID_VALUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    OSMesaPixelStore(0x777, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
    CHECK(v >= 4096, "max width %d", v);

    /* rebinding: another buffer and size; the viewport keeps its value,
     * as GL initialises it only the first time a context is current */
    uint8_t big[10 * 7 * 4];
    memset(big, 0, sizeof big);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    CHECK(OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 10, 7), "rebind");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == W && vp[3] == H, "viewport after rebind %d %d", vp[2], vp[3]);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    paint(0, 1, 0, 1);
    CHECK(big[1] == 255 && big[(10 * 1) * 4 + 1] == 0 && big[(10 * 7 - 1) * 4 + 1] == 0, "rebound buffer");
    CHECK(big[9 * 4 + 1] == 255, "row 0 spans the new width");
    CHECK(!OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 0, 7), "zero width refused");
    CHECK(!OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, 10, 7), "NULL buffer refused");
    CHECK(!OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, 1 << 20, 7), "huge width refused");
    CHECK(OSMesaGetCurrentContext() == c, "still current after refused binds");
    OSMesaDestroyContext(c);
}

static void test_depth_stencil(void)
{
    static const int depths[] = { 16, 24, 32 };
    for (int i = 0; i < 3; i++) {
        uint8_t buf[4 * 4 * 4];
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, depths[i], 8, 0, NULL);
        CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 4), "bind");
        GLint bits; glGetIntegerv(GL_DEPTH_BITS, &bits); CHECK_EQ_INT(bits, depths[i]);
        glGetIntegerv(GL_STENCIL_BITS, &bits); CHECK_EQ_INT(bits, 8);
        glClearDepth(0.5);
        glClearStencil(0x1ab); /* masked to the 8 stencil bits */
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        GLint w, h, bpv; void *p;
        CHECK(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p) && w == 4 && h == 4, "depth buffer");
        CHECK_EQ_INT(bpv, depths[i] == 16 ? 2 : 4);
        uint64_t max = (1ull << depths[i]) - 1, want = (max + 1) / 2; /* round(0.5 max) */
        uint64_t got = bpv == 2 ? ((uint16_t *)p)[15] : ((uint32_t *)p)[15];
        CHECK(got == want, "depth %d: %llu, expected %llu", depths[i], (unsigned long long)got,
              (unsigned long long)want);
        glClearDepth(1.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        got = bpv == 2 ? ((uint16_t *)p)[0] : ((uint32_t *)p)[0];
        CHECK(got == max, "depth 1.0 is the maximum");
        OSMesaDestroyContext(c);
    }
    uint8_t buf[4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 1, 1), "bind");
    GLint bits; glGetIntegerv(GL_DEPTH_BITS, &bits); CHECK_EQ_INT(bits, 0);
    void *p = (void *)1;
    CHECK(!OSMesaGetDepthBuffer(c, NULL, NULL, NULL, &p) && p == NULL, "no depth buffer");
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaDestroyContext(c);
    CHECK(OSMesaCreateContextExt(OSMESA_RGBA, 33, 0, 0, NULL) == NULL, "depth 33 refused");
    CHECK(OSMesaCreateContextExt(OSMESA_RGBA, 16, 9, 0, NULL) == NULL, "stencil 9 refused");
}

static void test_attribs(void)
{
    int ok[] = { OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                 OSMESA_ACCUM_BITS, 16, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                 OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 0, 0 };
    OSMesaContext c = OSMesaCreateContextAttribs(ok, NULL);
    CHECK(c != NULL, "compatible attribs");
    uint8_t buf[4];
    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 1, 1), "bind");
    GLint bits; glGetIntegerv(GL_DEPTH_BITS, &bits); CHECK_EQ_INT(bits, 24);
    OSMesaDestroyContext(c);
    CHECK((c = OSMesaCreateContextAttribs(NULL, NULL)) != NULL, "no attribs: defaults");
    OSMesaDestroyContext(c);
    int core[] = { OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0 };
    CHECK(OSMesaCreateContextAttribs(core, NULL) == NULL, "core profile refused");
    int unknown[] = { 0x4242, 1, 0 };
    CHECK(OSMesaCreateContextAttribs(unknown, NULL) == NULL, "unknown attribute refused");
}

/* 1 if a context made from attribs becomes current and says GL_VERSION
 * "major.minor ..."; *out gets the whole string */
static int version_context(const int *attribs, int *major, int *minor, char *out, size_t n)
{
    OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
    uint8_t buf[4];
    int ok = c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 1, 1);
    const char *v = ok ? (const char *)glGetString(GL_VERSION) : NULL;
    ok = v && sscanf(v, "%d.%d ", major, minor) == 2;
    snprintf(out, n, "%s", v ? v : "(none)");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return ok;
}

/* osmesa.h: a context of at least the version asked for, in the profile
 * asked for, or NULL. ilumina's version (GL_VERSION's) takes every
 * compatibility request from 1.0 up to it; nothing later, no core profile. */
static void test_versions(void)
{
    char want[128], got[128];
    int major = 0, minor = 0;
    CHECK(version_context(NULL, &major, &minor, want, sizeof want), "default context: %s", want);
    CHECK(major == 1 && minor >= 4, "GL_VERSION %s", want); /* test_queries holds the exact value */
    for (int m = 0; m <= minor; m++) {
        int a[] = { OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 1,
                    OSMESA_CONTEXT_MINOR_VERSION, m, 0 };
        int gm = 0, gn = 0;
        CHECK(version_context(a, &gm, &gn, got, sizeof got) && strcmp(got, want) == 0,
              "GL 1.%d asked: %s (GL_VERSION %s)", m, got, want);
        int b[] = { OSMESA_CONTEXT_MINOR_VERSION, m, 0 }; /* the major's default is 1 */
        CHECK(version_context(b, &gm, &gn, got, sizeof got) && strcmp(got, want) == 0,
              "minor %d alone: %s", m, got);
    }
    static const struct { int major, minor, profile; const char *what; } refused[] = {
        { 2, 0, OSMESA_COMPAT_PROFILE, "2.0 beyond 1.5" },
        { 2, 1, OSMESA_COMPAT_PROFILE, "2.1" }, { 3, 2, OSMESA_COMPAT_PROFILE, "3.2 compatibility" },
        { 3, 2, OSMESA_CORE_PROFILE, "3.2 core" }, { 1, 0, OSMESA_CORE_PROFILE, "1.0 core" },
        { 0, 0, OSMESA_COMPAT_PROFILE, "0.0" }, { 1, -1, OSMESA_COMPAT_PROFILE, "1.-1" },
        { 1, 9, OSMESA_COMPAT_PROFILE, "1.9" },
    };
    for (unsigned i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        int a[] = { OSMESA_PROFILE, refused[i].profile, OSMESA_CONTEXT_MAJOR_VERSION, refused[i].major,
                    OSMESA_CONTEXT_MINOR_VERSION, refused[i].minor, 0 };
        OSMesaContext c = OSMesaCreateContextAttribs(a, NULL);
        CHECK(c == NULL, "%s refused", refused[i].what);
        OSMesaDestroyContext(c);
    }
    /* the next version up from GL_VERSION's, whatever it is */
    int next[] = { OSMESA_CONTEXT_MAJOR_VERSION, major, OSMESA_CONTEXT_MINOR_VERSION, minor + 1, 0 };
    CHECK(OSMesaCreateContextAttribs(next, NULL) == NULL, "%d.%d refused", major, minor + 1);
    int bad_profile[] = { OSMESA_PROFILE, 0x1234, 0 };
    CHECK(OSMesaCreateContextAttribs(bad_profile, NULL) == NULL, "unknown profile refused");
}

static void test_proc_address(void)
{
    static const char *names[] = { "glLightfv", "glGetError", "glRasterPos4dv", "glMaterialiv",
                                   "glSecondaryColor3ub", "OSMesaMakeCurrent", "OSMesaGetProcAddress" };
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; i++)
        CHECK(OSMesaGetProcAddress(names[i]) != NULL, "%s", names[i]);
    CHECK(OSMesaGetProcAddress("glLightfv") == (OSMESAproc)(void (*)(void))glLightfv, "same function");
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL, "unknown name");
    CHECK(OSMesaGetProcAddress(NULL) == NULL, "NULL name");
}

/* Two threads, each with its own current context, clearing at once. */
struct job { GLenum format; float level; int ok; };

static void *worker(void *arg)
{
    struct job *j = arg;
    uint8_t buf[16 * 16 * 4];
    OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    j->ok = c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16);
    for (int i = 0; i < 2000 && j->ok; i++) {
        glClearColor(j->level, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        GLfloat cc[4];
        glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
        j->ok = OSMesaGetCurrentContext() == c && cc[0] == j->level &&
                buf[(16 * 16 - 1) * 4] == (uint8_t)(j->level * 255.0f + 0.5f);
    }
    OSMesaDestroyContext(c);
    return NULL;
}

static void test_threads(void)
{
    pthread_t t[2];
    struct job jobs[2] = { { OSMESA_RGBA, 0.2f, 0 }, { OSMESA_RGBA, 0.8f, 0 } };
    for (int i = 0; i < 2; i++) pthread_create(&t[i], NULL, worker, &jobs[i]);
    for (int i = 0; i < 2; i++) pthread_join(t[i], NULL);
    CHECK(jobs[0].ok && jobs[1].ok, "two threads, two current contexts");
    CHECK(OSMesaGetCurrentContext() == NULL, "the main thread has no current context");
}

int main(void)
{
    test_formats();
    test_y_up_and_row_length();
    test_depth_stencil();
    test_attribs();
    test_versions();
    test_proc_address();
    test_threads();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    return check_finish("test_osmesa");
}
