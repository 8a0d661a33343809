/* osmesa_types.c: OSMesaMakeCurrent with GL_UNSIGNED_SHORT and GL_FLOAT
 * buffers, as MuJoCo's and dm_control's Python packages bind them
 * (python/mujoco/osmesa/__init__.py: OSMesaCreateContextExt(OSMESA_RGBA,
 * 24, 8, 0, NULL), a zeroed height x width x 4 float array, made current
 * with GL_FLOAT, released with OSMesaMakeCurrent(NULL, NULL, GL_FLOAT, 0,
 * 0)).
 *
 * Built twice, against ilumina and against Mesa's libOSMesa (-DTYPES_MESA),
 * and every value checked exactly in both: the conversions of GL 2.1
 * 2.14.9 (a 16-bit component stores round(c * 65535), read back as
 * v / 65535; a float component the colour itself), blending that reads
 * the destination back at the buffer's precision, glReadPixels, the
 * queries and the errors. Where the two differ (docs/mesa-differences.md)
 * each build checks its own side, so the list stays true. */
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>
#ifndef TYPES_MESA
#include "ilumina/ilumina.h"
#endif

enum { W = 8, H = 4 };

static void quad(float x0, float x1, float r, float g, float b, float a)
{
    glColor4f(r, g, b, a);
    glBegin(GL_QUADS);
    glVertex2f(x0, -1); glVertex2f(x1, -1); glVertex2f(x1, 1); glVertex2f(x0, 1);
    glEnd();
}

/* round(c * 65535) of a float colour, computed apart from the library */
static unsigned u16(float c) { return (unsigned)floor((double)c * 65535.0 + 0.5); }

static int pixel_is_f(const float *p, float r, float g, float b, float a)
{
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

static void test_mujoco_float(void)
{
    /* exactly what the Python package does */
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(c != NULL, "context");
    static float buf[H][W][4]; /* zeros */
    CHECK(OSMesaMakeCurrent(c, buf, GL_FLOAT, W, H), "GL_FLOAT buffer made current");
    GLint v;
    OSMesaGetIntegerv(OSMESA_TYPE, &v); CHECK_EQ_INT(v, GL_FLOAT);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v); CHECK_EQ_INT(v, OSMESA_RGBA);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v); CHECK_EQ_INT(v, W);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v); CHECK_EQ_INT(v, H);
    GLint bits[4];
    glGetIntegerv(GL_RED_BITS, &bits[0]); glGetIntegerv(GL_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_BLUE_BITS, &bits[2]); glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
    CHECK(bits[0] == 32 && bits[1] == 32 && bits[2] == 32 && bits[3] == 32, "bits %d %d %d %d", bits[0], bits[1],
          bits[2], bits[3]);
    GLint w, h, fmt;
    void *p;
    CHECK(OSMesaGetColorBuffer(c, &w, &h, &fmt, &p) && w == W && h == H && fmt == OSMESA_RGBA && p == buf,
          "OSMesaGetColorBuffer");

    /* the clear colour itself, not an 8-bit step */
    glClearColor(0.1f, 0.3f, 0.7f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFinish();
    CHECK(pixel_is_f(buf[0][0], 0.1f, 0.3f, 0.7f, 0.9f), "clear %.9g %.9g %.9g %.9g", buf[0][0][0], buf[0][0][1],
          buf[0][0][2], buf[0][0][3]);
    CHECK(pixel_is_f(buf[H - 1][W - 1], 0.1f, 0.3f, 0.7f, 0.9f), "last pixel cleared");

    /* a flat colour drawn over the left half; the right keeps the clear */
    glShadeModel(GL_FLAT);
    quad(-1, 0, 0.2f, 0.6f, 0.125f, 1.0f);
    glFinish();
    CHECK(pixel_is_f(buf[1][1], 0.2f, 0.6f, 0.125f, 1.0f), "drawn %.9g %.9g %.9g %.9g", buf[1][1][0], buf[1][1][1],
          buf[1][1][2], buf[1][1][3]);
    CHECK(pixel_is_f(buf[1][W - 1], 0.1f, 0.3f, 0.7f, 0.9f), "outside the quad");

    /* read back in the buffer's precision */
    float rp[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, rp);
    CHECK(pixel_is_f(rp, 0.2f, 0.6f, 0.125f, 1.0f), "glReadPixels GL_FLOAT %.9g %.9g %.9g %.9g", rp[0], rp[1], rp[2],
          rp[3]);
    uint8_t ub[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, ub); /* 51, 153, 31.875 -> 32, 255 */
    CHECK(ub[0] == 51 && ub[1] == 153 && ub[2] == 32 && ub[3] == 255, "glReadPixels ubyte %d %d %d %d", ub[0], ub[1],
          ub[2], ub[3]);
    CHECK_ERROR(GL_NO_ERROR);

    /* blending reads the float destination: 0.3f + 0 is 0.3f again, not
     * 77/255; 0.3f + 0.25 is the float nearest the exact sum; 0.3f * 0.5
     * exact */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    quad(0, 0.5f, 0.0f, 0.25f, 0.0f, 0.0f);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    quad(0.5f, 1, 0.5f, 0.5f, 0.5f, 0.5f);
    glDisable(GL_BLEND);
    glFinish();
    CHECK(pixel_is_f(buf[1][4], 0.1f, (float)((double)0.3f + 0.25), 0.7f, 0.9f), "blend add %.9g %.9g %.9g %.9g",
          buf[1][4][0], buf[1][4][1], buf[1][4][2], buf[1][4][3]);
    CHECK(pixel_is_f(buf[1][7], 0.05f, 0.15f, 0.35f, 0.45f), "blend modulate %.9g %.9g %.9g %.9g", buf[1][7][0],
          buf[1][7][1], buf[1][7][2], buf[1][7][3]);

    /* released as the package releases it; the buffer keeps what was drawn */
    CHECK(OSMesaMakeCurrent(NULL, NULL, GL_FLOAT, 0, 0), "release");
    CHECK(OSMesaGetCurrentContext() == NULL, "released");
    CHECK(pixel_is_f(buf[1][1], 0.2f, 0.6f, 0.125f, 1.0f), "kept after release");
    CHECK(OSMesaMakeCurrent(c, buf, GL_FLOAT, W, H), "current again");
    CHECK(OSMesaGetCurrentContext() == c, "current again");
    glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(pixel_is_f(buf[2][3], 0.5f, 0.25f, 0.75f, 1.0f), "cleared after making current again");
    CHECK(OSMesaMakeCurrent(NULL, NULL, GL_FLOAT, 0, 0), "release");
    OSMesaDestroyContext(c);
}

static void test_unsigned_short(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    static uint16_t buf[H][W][4];
    memset(buf, 0xee, sizeof buf);
    CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT, W, H), "GL_UNSIGNED_SHORT buffer");
    GLint v;
    OSMesaGetIntegerv(OSMESA_TYPE, &v); CHECK_EQ_INT(v, GL_UNSIGNED_SHORT);
    glGetIntegerv(GL_RED_BITS, &v); CHECK_EQ_INT(v, 16);
    glGetIntegerv(GL_ALPHA_BITS, &v); CHECK_EQ_INT(v, 16);
    const float cc[4] = { 0.3f, 0.1f, 1.0f / 3.0f, 0.8f };
    glClearColor(cc[0], cc[1], cc[2], cc[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    for (int k = 0; k < 4; k++)
        CHECK(buf[0][0][k] == u16(cc[k]), "clear %d: %u, expected %u", k, buf[0][0][k], u16(cc[k]));
    CHECK(buf[0][0][0] == 19661 && buf[0][0][2] == 21845, "round(0.3f * 65535), round(65535 / 3)");

    /* blending at 16 bits: (19661 / 65535 + 0.25) * 65535 = 36044.75 */
    glShadeModel(GL_FLAT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    quad(-1, 0, 0.25f, 0.0f, 0.0f, 0.0f);
    glDisable(GL_BLEND);
    glFinish();
    CHECK_EQ_INT(buf[1][1][0], 36045);
    CHECK_EQ_INT(buf[1][1][1], u16(0.1f));
    CHECK_EQ_INT(buf[1][W - 1][0], 19661);

    uint16_t us[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
    CHECK(us[0] == 36045 && us[1] == 6554 && us[2] == 21845 && us[3] == 52428, "glReadPixels ushort %u %u %u %u",
          us[0], us[1], us[2], us[3]);
    float f[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_FLOAT, f);
    CHECK_NEAR(f[0], 36045.0 / 65535.0, 1e-7);

    /* a flat colour at 16 bits */
    glShadeModel(GL_FLAT);
    quad(0, 1, 0.2f, 0.6f, 0.0f, 1.0f);
    glFinish();
    CHECK(buf[1][6][0] == u16(0.2f) && buf[1][6][1] == u16(0.6f) && buf[1][6][2] == 0 && buf[1][6][3] == 65535,
          "drawn %u %u %u %u", buf[1][6][0], buf[1][6][1], buf[1][6][2], buf[1][6][3]);
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_SHORT, 0, 0);
    OSMesaDestroyContext(c);
}

/* The buffer types each format takes: the same in both. */
static void test_types_taken(void)
{
    static const GLenum formats[] = { OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_RGB_565 };
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5, GL_BYTE,
                                    GL_SHORT, GL_INT, GL_UNSIGNED_INT, 0x9999 };
    static float buf[4 * 4 * 4];
    for (unsigned i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        OSMesaContext c = OSMesaCreateContextExt(formats[i], 0, 0, 0, NULL);
        CHECK(c != NULL, "format 0x%x", formats[i]);
        for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
            int want = formats[i] == OSMESA_RGB_565 ? types[t] == GL_UNSIGNED_SHORT_5_6_5
                       : t < 3;
            GLboolean got = OSMesaMakeCurrent(c, buf, types[t], 4, 4);
            CHECK(got == want, "format 0x%x type 0x%x: %d", formats[i], types[t], got);
            if (got) {
                GLint v;
                OSMesaGetIntegerv(OSMESA_TYPE, &v);
                CHECK_EQ_INT(v, types[t]);
            }
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        }
        OSMesaDestroyContext(c);
    }
}

/* OSMesaMakeCurrent's failures leave the current context as it was. */
static void test_errors(void)
{
    static float a[4 * 4 * 4], b[4 * 4 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    OSMesaContext d = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(OSMesaMakeCurrent(c, a, GL_FLOAT, 4, 4), "bind");
    CHECK(!OSMesaMakeCurrent(d, NULL, GL_FLOAT, 4, 4), "a context without a buffer");
    CHECK(!OSMesaMakeCurrent(NULL, b, GL_FLOAT, 4, 4), "a buffer without a context");
    CHECK(!OSMesaMakeCurrent(d, b, GL_FLOAT, 0, 4), "width 0");
    CHECK(!OSMesaMakeCurrent(d, b, GL_FLOAT, 4, -1), "height -1");
    CHECK(!OSMesaMakeCurrent(d, b, GL_INT, 4, 4), "GL_INT");
    CHECK(OSMesaGetCurrentContext() == c, "still the first context");
    GLint v;
    OSMesaGetIntegerv(OSMESA_TYPE, &v); CHECK_EQ_INT(v, GL_FLOAT);
    /* release whatever type is named, even one no buffer takes */
    CHECK(OSMesaMakeCurrent(NULL, NULL, GL_INT, 0, 0), "release with GL_INT");
    CHECK(OSMesaGetCurrentContext() == NULL, "released");
    CHECK(OSMesaMakeCurrent(NULL, NULL, GL_FLOAT, 0, 0), "releasing nothing");
    /* a context current with one type, then another */
    static uint8_t u[4 * 4 * 4];
    CHECK(OSMesaMakeCurrent(d, b, GL_FLOAT, 4, 4), "float");
    CHECK(OSMesaMakeCurrent(d, u, GL_UNSIGNED_BYTE, 4, 4), "then ubyte");
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(u[0] == 64 && u[1] == 128 && u[2] == 191 && u[3] == 255, "ubyte %d %d %d %d", u[0], u[1], u[2], u[3]);
    CHECK(b[0] == 0.0f, "the float buffer is left alone");
    glGetIntegerv(GL_RED_BITS, &v); CHECK_EQ_INT(v, 8);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    OSMesaDestroyContext(d);
}

/* RGB as floats: 12 bytes a pixel, no alpha. */
static void test_rgb_float(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    static float buf[H][W][3];
    static float guard[4];
    CHECK(OSMesaMakeCurrent(c, buf, GL_FLOAT, W, H), "RGB float");
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    CHECK(buf[0][0][0] == 0.1f && buf[0][0][1] == 0.2f && buf[0][0][2] == 0.3f && buf[0][1][0] == 0.1f,
          "RGB float %.9g %.9g %.9g %.9g", buf[0][0][0], buf[0][0][1], buf[0][0][2], buf[0][1][0]);
    CHECK(buf[H - 1][W - 1][2] == 0.3f, "last pixel");
    GLint v;
    glGetIntegerv(GL_ALPHA_BITS, &v); CHECK_EQ_INT(v, 0);
    float rp[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, rp);
    CHECK(pixel_is_f(rp, 0.1f, 0.2f, 0.3f, 1.0f), "read %.9g %.9g %.9g %.9g", rp[0], rp[1], rp[2], rp[3]);
    (void)guard;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* The logic op works on the stored bits of a 16-bit buffer (0.5 XOR
 * 0.25: 32768 ^ 16384) and has no effect on a float one (GL 3.0 4.1.11),
 * whose colour is then written unblended. */
static void test_logic_op(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static uint16_t s[4 * 4 * 4];
    static float f[4 * 4 * 4];
    CHECK(OSMesaMakeCurrent(c, s, GL_UNSIGNED_SHORT, 4, 4), "ushort");
    glShadeModel(GL_FLAT);
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    quad(-1, 1, 0.25f, 0.25f, 0.25f, 0.25f);
    glFinish();
    CHECK(s[0] == 49152 && s[3] == 49152, "XOR at 16 bits %u %u", s[0], s[3]);
    CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "float");
    glDisable(GL_COLOR_LOGIC_OP);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE); /* the logic op enabled still disables blending */
    quad(-1, 1, 0.25f, 0.25f, 0.25f, 0.25f);
    glLogicOp(GL_SET);
    quad(-1, 0, 0.125f, 0.125f, 0.125f, 0.125f);
    glFinish();
    CHECK(pixel_is_f(f + 12, 0.25f, 0.25f, 0.25f, 0.25f), "float XOR %.9g %.9g", f[12], f[15]);
    CHECK(pixel_is_f(f, 0.125f, 0.125f, 0.125f, 0.125f), "float SET %.9g %.9g", f[0], f[3]);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* Where ilumina and Mesa differ (docs/mesa-differences.md): each side. */
static void test_differences(void)
{
    /* 1. BGRA and ARGB with GL_UNSIGNED_SHORT and GL_FLOAT: ilumina keeps
     * the format's order, Mesa writes R, G, B, A */
    static const GLenum formats[2] = { OSMESA_BGRA, OSMESA_ARGB };
    for (int i = 0; i < 2; i++) {
        OSMesaContext c = OSMesaCreateContextExt(formats[i], 0, 0, 0, NULL);
        static float f[4 * 4 * 4];
        static uint16_t s[4 * 4 * 4];
        CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "float");
        glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHECK(OSMesaMakeCurrent(c, s, GL_UNSIGNED_SHORT, 4, 4), "ushort");
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
#ifdef TYPES_MESA
        CHECK(pixel_is_f(f, 0.25f, 0.5f, 0.75f, 1.0f), "Mesa: RGBA order %.9g %.9g %.9g %.9g", f[0], f[1], f[2], f[3]);
        CHECK(s[0] == 16384 && s[1] == 32768 && s[2] == 49151 && s[3] == 65535, "Mesa: RGBA order %u %u %u %u", s[0],
              s[1], s[2], s[3]);
#else
        if (formats[i] == OSMESA_BGRA) {
            CHECK(pixel_is_f(f, 0.75f, 0.5f, 0.25f, 1.0f), "BGRA float %.9g %.9g %.9g %.9g", f[0], f[1], f[2], f[3]);
            CHECK(s[0] == 49151 && s[1] == 32768 && s[2] == 16384 && s[3] == 65535, "BGRA ushort %u %u %u %u", s[0],
                  s[1], s[2], s[3]);
        } else {
            CHECK(pixel_is_f(f, 1.0f, 0.25f, 0.5f, 0.75f), "ARGB float %.9g %.9g %.9g %.9g", f[0], f[1], f[2], f[3]);
            CHECK(s[0] == 65535 && s[1] == 16384 && s[2] == 32768 && s[3] == 49151, "ARGB ushort %u %u %u %u", s[0],
                  s[1], s[2], s[3]);
        }
        float rp[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, rp); /* from the ushort buffer */
        CHECK_NEAR(rp[0], 16384.0 / 65535.0, 1e-7);
        CHECK_NEAR(rp[2], 49151.0 / 65535.0, 1e-7);
#endif
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }

    /* 2. a float buffer holds colours in [0,1] (GL 1.5: 4.2.3 clamps the
     * clear colour, 4.1.8 the blend); Mesa's keeps an unclamped clear
     * colour and blend, whatever OSMesaColorClamp says */
    {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        static float f[4 * 4 * 4];
        CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "float");
        glClearColor(2.0f, -0.5f, 0.25f, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        float cleared[4];
        memcpy(cleared, f, sizeof cleared);
        glClearColor(0.75f, 0.5f, 0.25f, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
        glShadeModel(GL_FLAT);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        quad(-1, 1, 0.75f, 0.25f, 0.0f, 0.75f);
        glDisable(GL_BLEND);
        glFinish();
#ifdef TYPES_MESA
        CHECK(pixel_is_f(cleared, 2.0f, -0.5f, 0.25f, 0.5f), "Mesa: unclamped clear %.9g %.9g", cleared[0],
              cleared[1]);
        CHECK(pixel_is_f(f, 1.5f, 0.75f, 0.25f, 1.25f), "Mesa: unclamped blend %.9g %.9g %.9g %.9g", f[0], f[1], f[2],
              f[3]);
#else
        CHECK(pixel_is_f(cleared, 1.0f, 0.0f, 0.25f, 0.5f), "clamped clear %.9g %.9g", cleared[0], cleared[1]);
        CHECK(pixel_is_f(f, 1.0f, 0.75f, 0.25f, 1.0f), "clamped blend %.9g %.9g %.9g %.9g", f[0], f[1], f[2], f[3]);
#endif
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }

    /* 3. OSMESA_RGB with GL_UNSIGNED_SHORT: taken by both; Mesa writes
     * nothing into the buffer */
    {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
        static uint16_t s[4 * 4 * 3 + 1];
        s[4 * 4 * 3] = 0x5a5a;
        CHECK(OSMesaMakeCurrent(c, s, GL_UNSIGNED_SHORT, 4, 4), "RGB ushort");
        glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
#ifdef TYPES_MESA
        CHECK(s[0] == 0 && s[1] == 0 && s[2] == 0, "Mesa: nothing written %u %u %u", s[0], s[1], s[2]);
#else
        CHECK(s[0] == 16384 && s[1] == 32768 && s[2] == 49151 && s[3] == 16384, "RGB ushort %u %u %u %u", s[0], s[1],
              s[2], s[3]);
        CHECK(s[4 * 4 * 3 - 1] == 49151 && s[4 * 4 * 3] == 0x5a5a, "the last pixel, nothing past it");
#endif
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }

    /* 4. a clear colour whose product with 65535 lies just off a half:
     * 0.7f * 65535 = 45874.4992, so round() gives 45874; Mesa takes the
     * product in float, where it is 45874.5 exactly, and gives 45875 (the
     * 8-bit case of glClearColor's row) */
    {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        static uint16_t s[4 * 4 * 4];
        CHECK(OSMesaMakeCurrent(c, s, GL_UNSIGNED_SHORT, 4, 4), "ushort");
        glClearColor(0.7f, 0.7f, 0.7f, 0.7f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
#ifdef TYPES_MESA
        CHECK(s[0] == 45875, "Mesa: %u", s[0]);
#else
        CHECK(s[0] == 45874 && s[0] == u16(0.7f), "0.7f at 16 bits: %u", s[0]);
#endif
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(c);
    }

    /* 5. OSMESA_BGR with every type: ilumina takes them, Mesa none */
    {
        OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGR, 0, 0, 0, NULL);
        static float f[4 * 4 * 3];
#ifdef TYPES_MESA
        CHECK(c == NULL || !OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "Mesa: BGR float refused");
#else
        CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "BGR float");
        glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        CHECK(f[0] == 0.75f && f[1] == 0.5f && f[2] == 0.25f && f[3] == 0.75f, "BGR float %.9g %.9g %.9g", f[0], f[1],
              f[2]);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
#endif
        if (c)
            OSMesaDestroyContext(c);
    }
}

#ifndef TYPES_MESA
/* The inspector on a float buffer: the destination blended with is the
 * stored float, the colours it reports are 8-bit roundings of it. */
static void test_inspector(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static float f[4 * 4 * 4];
    CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 4, 4), "float");
    CHECK(ilumina_explain_pixel(1, 1), "explain");
    glClearColor(0.3f, 0.1f, 0.7f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    quad(-1, 1, 0.25f, 0.0f, 0.0f, 0.0f);
    glDisable(GL_BLEND);
    struct ilumina_explanation e;
    CHECK(ilumina_explain_get(&e) && e.written, "explained");
    CHECK(e.fragment.blended, "blended");
    CHECK(e.fragment.blend_dst[0] == (double)0.3f && e.fragment.blend_dst[1] == (double)0.1f,
          "destination at float precision %.17g %.17g", e.fragment.blend_dst[0], e.fragment.blend_dst[1]);
    CHECK(e.fragment.blend_result[0] == (double)0.3f + 0.25, "result %.17g", e.fragment.blend_result[0]);
    /* (0.3f + 0.25) * 255 = 140.25..., 0.1f * 255 = 25.5000004, 0.7f * 255 = 178.499997 */
    CHECK(e.color[0] == 140 && e.color[1] == 26 && e.color[2] == 178 && e.color[3] == 51, "colour %u %u %u %u",
          e.color[0], e.color[1], e.color[2], e.color[3]);
    CHECK(e.fragment.written[0] == 140, "written %u", e.fragment.written[0]);
    ilumina_explain_off();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}
#endif

#ifndef TYPES_MESA
/* Every 16-bit value, and a spread of floats, put in the buffer by the
 * client, read back exactly by glReadPixels and by blending (a blend
 * that adds zero leaves each value as it was; read at 8 bits it would
 * not). Mesa reads the client's buffer only when it is made current
 * for the first time, so this is ilumina's side alone. */
static void test_precision(void)
{
    enum { N = 256 };
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    static uint16_t s[N][N][4], back[N][N][4];
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++)
            for (int k = 0; k < 4; k++)
                s[y][x][k] = (uint16_t)((y * N + x + k * 4099) & 0xffff);
    CHECK(OSMesaMakeCurrent(c, s, GL_UNSIGNED_SHORT, N, N), "ushort");
    glReadPixels(0, 0, N, N, GL_RGBA, GL_UNSIGNED_SHORT, back);
    CHECK(memcmp(s, back, sizeof s) == 0, "every 16-bit value read back");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glShadeModel(GL_FLAT);
    quad(-1, 1, 0, 0, 0, 0);
    glFinish();
    int same = 1;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++)
            for (int k = 0; k < 4; k++)
                same &= s[y][x][k] == (uint16_t)((y * N + x + k * 4099) & 0xffff);
    CHECK(same, "every 16-bit destination blended with zero is itself");
    glDisable(GL_BLEND);

    static float f[64][64][4], fb[64][64][4];
    uint32_t r = 12345;
    for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++)
            for (int k = 0; k < 4; k++) {
                r = r * 1103515245u + 12345u;
                f[y][x][k] = (float)(r >> 8) / 16777216.0f; /* in [0, 1) */
            }
    memcpy(fb, f, sizeof f);
    CHECK(OSMesaMakeCurrent(c, f, GL_FLOAT, 64, 64), "float");
    static float rb[64][64][4];
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_FLOAT, rb);
    CHECK(memcmp(rb, fb, sizeof fb) == 0, "every float read back");
    glEnable(GL_BLEND);
    quad(-1, 1, 0, 0, 0, 0);
    glDisable(GL_BLEND);
    glFinish();
    CHECK(memcmp(f, fb, sizeof fb) == 0, "every float destination blended with zero is itself");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}
#endif

#ifndef TYPES_MESA
/* --hash: a scene of smooth-shaded, depth-tested and blended triangles
 * in a float and a 16-bit buffer, hashed (FNV-1a), for the same bytes at
 * every thread count and SIMD level (ctest osmesa_types_threads). */
static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        h = (h ^ ((const uint8_t *)p)[i]) * 1099511628211ull;
    return h;
}

static uint64_t scene_hash(void *buf, GLenum type)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!OSMesaMakeCurrent(c, buf, type, 301, 203))
        return 0;
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 40; i++) {
        if (i == 20) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        float a = (float)i * 0.37f;
        glBegin(GL_TRIANGLES);
        glColor4f(0.9f, 0.1f * (float)(i % 7), 0.3f, 0.6f);
        glVertex3f(-1.1f + 0.05f * (float)i, -0.9f, 0.5f - 0.02f * (float)i);
        glColor4f(0.2f, 0.8f, 0.05f * (float)(i % 11), 0.4f);
        glVertex3f(1.0f - 0.03f * a, -0.7f + 0.04f * (float)i, -0.3f);
        glColor4f(0.4f, 0.3f, 0.9f, 0.8f);
        glVertex3f(0.1f * a - 0.8f, 1.05f, 0.2f);
        glEnd();
    }
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return 1;
}

static int print_hash(void)
{
    static float f[203][301][4];
    static uint16_t s[203][301][4];
    if (!scene_hash(f, GL_FLOAT) || !scene_hash(s, GL_UNSIGNED_SHORT))
        return 1;
    /* the scene has more than a few colours, or the hash proves little */
    int varied = 0;
    for (int x = 1; x < 301; x++)
        varied += f[100][x][1] != f[100][x - 1][1];
    if (varied < 50) {
        printf("the scene is flat (%d changes along a row)\n", varied);
        return 1;
    }
    uint64_t h = fnv(14695981039346656037ull, f, sizeof f);
    printf("%016llx\n", (unsigned long long)fnv(h, s, sizeof s));
    return 0;
}
#endif

int main(int argc, char **argv)
{
#ifndef TYPES_MESA
    if (argc > 1 && strcmp(argv[1], "--hash") == 0)
        return print_hash();
#else
    (void)argc, (void)argv;
#endif
    test_mujoco_float();
    test_unsigned_short();
    test_types_taken();
    test_errors();
    test_rgb_float();
    test_logic_op();
    test_differences();
#ifndef TYPES_MESA
    test_inspector();
    test_precision();
    return check_finish("osmesa_types");
#else
    return check_finish("osmesa_types_mesa");
#endif
}
