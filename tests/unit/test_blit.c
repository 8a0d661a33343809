/* test_blit.c [mesa]: glBlitFramebuffer and glBlitFramebufferEXT
 * (EXT_framebuffer_blit, GL 3.0 4.3.3), single-sampled.
 *
 * The oracle is this file's own: for every blit the expected destination
 * is computed here from the source pixels read back before it, by the
 * rule src/api/blit.c documents (the pixel centre x + 1/2 mapped through
 * the rectangles' scale, u = s0 + (x + 1/2 - d0)(s1 - s0)/(d1 - d0);
 * NEAREST reads floor(u), LINEAR floor(u - 1/2) and the next, clamped to
 * the source rectangle, with the exact fraction as weight; destination
 * pixels outside the scissor box, the draw framebuffer, or whose source
 * pixel is outside the read framebuffer keep what they had). Cases:
 * copies, mirroring on either side and on both, scaling up and down by
 * whole and fractional factors, NEAREST and LINEAR, the scissor test,
 * rectangles partly outside either framebuffer, huge coordinates, the
 * write masks and fragment operations a blit ignores, depth and stencil,
 * every colour format of OSMesa's buffers (8-bit in three channel
 * orders, RGB, 5/6/5, 16-bit, float) as source and destination, RGB8
 * renderbuffers, colour attachments other than the first, a framebuffer
 * blitted onto itself with overlapping rectangles (as if the source were
 * read first), display lists (not compiled), every error and that an
 * error writes nothing.
 *
 * Built twice: against ilumina (every check exact), and with argument
 * "mesa" against Mesa's libOSMesa (llvmpipe), the differential run: the
 * same blits held to the same oracle, LINEAR within 2 steps (llvmpipe
 * filters in 8-bit fixed point), and where Mesa departs on purpose or
 * where the spec leaves the result undefined the check says so and
 * asserts what Mesa does instead (docs/mesa-differences.md). */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#ifndef BLIT_MESA
#include "ilumina/ilumina.h"
#endif

#define W 64
#define H 48
static int mesa;
static PFNGLBLITFRAMEBUFFERPROC blit, blit_ext;
static unsigned char winbuf[W * H * 4];

/* ---- the oracle ---- */

static long long fdiv(long long n, long long d) /* floor(n / d), d > 0 */
{
    long long q = n / d;
    return n % d != 0 && n < 0 ? q - 1 : q;
}

/* What destination pixel x reads along one axis: ok 0 when its source
 * pixel lies outside the source buffer (the pixel is left as it was). */
struct tap { int ok, i0, i1; double f; };

/* Mesa's variants (the differential run): tie_down, a u exactly on a
 * pixel edge reads the pixel before it (llvmpipe's float arithmetic may
 * land either side); buffer_clamp, LINEAR clamps at the source buffer's
 * edge only, not the rectangle's (GL 3.0 allows both). */
static int tie_down, tie_mask, buffer_clamp, report_only; /* tie_mask: bit 0 the x axis, bit 1 the y axis */

static struct tap tap_of(long long x, long long s0, long long s1, long long d0, long long d1, int size, int linear)
{
    struct tap t = { 0, 0, 0, 0.0 };
    long long S = s1 - s0, D = d1 - d0;
    /* u = s0 + (2x + 1 - 2 d0) S / (2 D) */
    long long num = (2 * x + 1 - 2 * d0) * S, den = 2 * D;
    if (den < 0) { num = -num; den = -den; }
    long long nearest = s0 + fdiv(num, den);
    if (tie_down && num % den == 0 && nearest > (s0 < s1 ? s0 : s1))
        nearest--;
    if (nearest < 0 || nearest >= size)
        return t;
    t.ok = 1;
    t.i0 = t.i1 = (int)nearest;
    if (!linear)
        return t;
    /* u - 1/2 = (2 s0 D + (2x + 1 - 2 d0) S - D) / (2 D) */
    long long ln = 2 * s0 * D + (2 * x + 1 - 2 * d0) * S - D, ld = 2 * D;
    if (ld < 0) { ln = -ln; ld = -ld; }
    long long i0 = fdiv(ln, ld), rem = ln - i0 * ld;
    long long lo = s0 < s1 ? s0 : s1, hi = (s0 < s1 ? s1 : s0) - 1;
    if (buffer_clamp) {
        lo = 0;
        hi = size - 1;
    }
    if (lo < 0) lo = 0;
    if (hi > size - 1) hi = size - 1;
    long long a = i0 < lo ? lo : i0 > hi ? hi : i0, b = i0 + 1 < lo ? lo : i0 + 1 > hi ? hi : i0 + 1;
    t.i0 = (int)a;
    t.i1 = (int)b;
    t.f = (double)rem / (double)ld;
    return t;
}

struct rect { int x0, y0, x1, y1; };

/* Whether destination pixel (x, y) is inside the destination rectangle,
 * the framebuffer (dw x dh) and the scissor box (NULL: off). */
static int in_dest(int x, int y, struct rect d, int dw, int dh, const int *sc)
{
    int lx = d.x0 < d.x1 ? d.x0 : d.x1, hx = d.x0 < d.x1 ? d.x1 : d.x0;
    int ly = d.y0 < d.y1 ? d.y0 : d.y1, hy = d.y0 < d.y1 ? d.y1 : d.y0;
    if (x < lx || x >= hx || y < ly || y >= hy || x < 0 || y < 0 || x >= dw || y >= dh)
        return 0;
    return !sc || (x >= sc[0] && y >= sc[1] && x < sc[0] + sc[2] && y < sc[1] + sc[3]);
}

/* The expected RGBA8 destination: src (sw x sh RGBA8, as read back),
 * before (dw x dh), the rectangles, the filter, the scissor box. */
static void oracle_rgba8(const unsigned char *src, int sw, int sh, const unsigned char *before, int dw, int dh,
                         struct rect s, struct rect d, int linear, const int *sc, unsigned char *want)
{
    memcpy(want, before, (size_t)dw * dh * 4);
    /* "If the source and destination dimensions are identical, no filtering is applied" */
    if (llabs((long long)s.x1 - s.x0) == llabs((long long)d.x1 - d.x0) && llabs((long long)s.y1 - s.y0) == llabs((long long)d.y1 - d.y0))
        linear = 0;
    for (int y = 0; y < dh; y++)
        for (int x = 0; x < dw; x++) {
            if (!in_dest(x, y, d, dw, dh, sc))
                continue;
            tie_down = tie_mask & 1;
            struct tap tx = tap_of(x, s.x0, s.x1, d.x0, d.x1, sw, linear);
            tie_down = tie_mask >> 1 & 1;
            struct tap ty = tap_of(y, s.y0, s.y1, d.y0, d.y1, sh, linear);
            tie_down = 0;
            if (!tx.ok || !ty.ok)
                continue;
            unsigned char *o = want + 4 * (y * dw + x);
            for (int k = 0; k < 4; k++) {
                double c00 = src[4 * (ty.i0 * sw + tx.i0) + k] / 255.0, c10 = src[4 * (ty.i0 * sw + tx.i1) + k] / 255.0;
                double c01 = src[4 * (ty.i1 * sw + tx.i0) + k] / 255.0, c11 = src[4 * (ty.i1 * sw + tx.i1) + k] / 255.0;
                double bottom = (1.0 - tx.f) * c00 + tx.f * c10, top = (1.0 - tx.f) * c01 + tx.f * c11;
                double c = bottom * (1.0 - ty.f) + top * ty.f;
                o[k] = (unsigned char)floor(c * 255.0 + 0.5);
            }
        }
}

/* ---- framebuffers ---- */

static GLuint renderbuffer(GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    return rb;
}

/* A framebuffer object of a colour renderbuffer (0: none) at attachment
 * 'at' and a depth format (0: none; DEPTH24_STENCIL8 attaches both). */
static GLuint fbo(GLenum color, GLenum at, GLenum depth, int w, int h)
{
    GLuint f;
    glGenFramebuffers(1, &f);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    if (color)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, at, GL_RENDERBUFFER, renderbuffer(color, w, h));
    if (depth == GL_DEPTH24_STENCIL8) {
        GLuint d = renderbuffer(depth, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, d);
    } else if (depth == GL_STENCIL_INDEX8) {
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffer(depth, w, h));
    } else if (depth) {
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffer(depth, w, h));
    }
    glDrawBuffer(color ? at : GL_NONE);
    glReadBuffer(color ? at : GL_NONE);
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "fbo 0x%x 0x%x: status 0x%x", color,
          depth, glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return f;
}

static unsigned char pattern(int x, int y, int k, int seed)
{
    switch (k) {
    case 0: return (unsigned char)(x * 37 + y * 11 + seed * 29);
    case 1: return (unsigned char)(x * 5 + y * 53 + 7 + seed * 61);
    case 2: return (unsigned char)((x ^ y) * 3 + seed);
    default: return (unsigned char)(255 - (x + 2 * y + seed * 13));
    }
}

/* Fills the colour buffer of framebuffer f (w x h) with pattern seed. */
static void fill(GLuint f, int w, int h, int seed)
{
    static unsigned char img[256 * 256 * 4];
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            for (int k = 0; k < 4; k++) img[4 * (y * w + x) + k] = pattern(x, y, k, seed);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, f);
    glDisable(GL_SCISSOR_TEST);
    glWindowPos2i(0, 0);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static void read_rgba(GLuint f, int w, int h, unsigned char *out)
{
    glBindFramebuffer(GL_READ_FRAMEBUFFER, f);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

static int max_diff(const unsigned char *a, const unsigned char *b, size_t n, size_t *where)
{
    int m = 0;
    for (size_t i = 0; i < n; i++) {
        int d = abs(a[i] - b[i]);
        if (d > m) {
            m = d;
            *where = i;
        }
    }
    return m;
}

/* One colour blit from src (sw x sh) to dst (dw x dh), checked against the
 * oracle: tolerance for the differential run's LINEAR. */
static void color_case(const char *name, GLuint src, int sw, int sh, GLuint dst, int dw, int dh, struct rect s,
                       struct rect d, GLenum filter, const int *sc)
{
    static unsigned char a[256 * 256 * 4], before[256 * 256 * 4], got[256 * 256 * 4], want[256 * 256 * 4];
    static unsigned char alt[4][256 * 256 * 4];
    fill(src, sw, sh, 1);
    if (dst != src)
        fill(dst, dw, dh, 2);
    read_rgba(src, sw, sh, a);
    read_rgba(dst, dw, dh, before);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, src);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst);
    if (sc) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(sc[0], sc[1], sc[2], sc[3]);
    }
    blit(s.x0, s.y0, s.x1, s.y1, d.x0, d.y0, d.x1, d.y1, GL_COLOR_BUFFER_BIT, filter);
    glDisable(GL_SCISSOR_TEST);
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(dst, dw, dh, got);
    oracle_rgba8(a, sw, sh, before, dw, dh, s, d, filter == GL_LINEAR, sc, want);
    size_t at = 0;
    int m = max_diff(got, want, (size_t)dw * dh * 4, &at);
    if (!mesa) {
        CHECK(m == 0, "%s: pixel (%d, %d) channel %d is %d, the oracle says %d (%d steps)", name,
              (int)(at / 4 % (size_t)dw), (int)(at / 4 / (size_t)dw), (int)(at % 4), got[at], want[at], m);
    } else if (report_only) {
        printf("Mesa, %s: %d steps from the oracle (not held to it: docs/mesa-differences.md)\n", name, m);
    } else {
        /* each pixel as one of Mesa's variants gives it, LINEAR within 2 steps */
        int tol = filter == GL_LINEAR ? 2 : 0, bad = -1;
        buffer_clamp = 1;
        for (int v = 0; v < 4; v++) {
            tie_mask = v;
            oracle_rgba8(a, sw, sh, before, dw, dh, s, d, filter == GL_LINEAR, sc, alt[v]);
        }
        tie_mask = buffer_clamp = 0;
        for (int p = 0; p < dw * dh && bad < 0; p++) {
            int ok = 0;
            for (int v = 0; v < 4 && !ok; v++) {
                int m2 = 0;
                for (int k = 0; k < 4; k++) {
                    int e = abs(got[4 * p + k] - alt[v][4 * p + k]);
                    m2 = e > m2 ? e : m2;
                }
                ok = m2 <= tol;
            }
            if (!ok) bad = p;
        }
        CHECK(bad < 0, "%s: pixel (%d, %d) is %d %d %d %d, no variant of the oracle gives it", name, bad % dw, bad / dw,
              got[4 * bad], got[4 * bad + 1], got[4 * bad + 2], got[4 * bad + 3]);
        if (m)
            printf("Mesa, %s: %d steps from the oracle\n", name, m);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static struct rect R(int x0, int y0, int x1, int y1) { return (struct rect){ x0, y0, x1, y1 }; }

/* ---- colour: mapping, filters, clipping ---- */

static void test_mapping(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    static const struct { const char *name; struct rect s, d; } cases[] = {
        { "copy", { 3, 2, 35, 22 }, { 10, 5, 42, 25 } },
        { "whole", { 0, 0, W, H }, { 0, 0, W, H } },
        { "mirror x (destination)", { 3, 2, 35, 22 }, { 42, 5, 10, 25 } },
        { "mirror y (source)", { 3, 22, 35, 2 }, { 10, 5, 42, 25 } },
        { "mirrored on both sides: no reversal", { 35, 22, 3, 2 }, { 42, 25, 10, 5 } },
        { "scale up 2", { 4, 4, 20, 16 }, { 2, 3, 34, 27 } },
        { "scale up 3/2 by 5/3", { 1, 1, 21, 13 }, { 0, 0, 30, 21 } },
        { "scale down 2", { 0, 0, 64, 48 }, { 5, 5, 37, 29 } },
        { "scale down 3/2 and 5/4", { 2, 3, 50, 43 }, { 1, 1, 33, 33 } },
        { "scale up x, down y, mirrored", { 10, 40, 20, 0 }, { 60, 4, 7, 24 } },
        { "one pixel stretched", { 7, 9, 8, 10 }, { 3, 3, 13, 9 } },
        { "destination partly outside", { 0, 0, 40, 30 }, { -10, 30, 30, 60 } },
        { "source partly outside", { -8, -6, 40, 30 }, { 0, 0, 48, 36 } },
        { "source partly outside, scaled and mirrored", { 70, -10, 30, 20 }, { 2, 2, 22, 62 } },
        { "source outside entirely", { 64, 0, 80, 10 }, { 0, 0, 16, 10 } },
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char name[128];
        snprintf(name, sizeof name, "%s, NEAREST", cases[i].name);
        color_case(name, a, W, H, b, W, H, cases[i].s, cases[i].d, GL_NEAREST, NULL);
        snprintf(name, sizeof name, "%s, LINEAR", cases[i].name);
        color_case(name, a, W, H, b, W, H, cases[i].s, cases[i].d, GL_LINEAR, NULL);
    }
    static const int sc[4] = { 9, 7, 20, 13 };
    color_case("scissor, NEAREST", a, W, H, b, W, H, R(0, 0, 32, 24), R(0, 0, 64, 48), GL_NEAREST, sc);
    color_case("scissor, LINEAR", a, W, H, b, W, H, R(0, 0, 32, 24), R(0, 0, 64, 48), GL_LINEAR, sc);
    /* LINEAR clamps to the source rectangle: a rectangle inside the buffer
     * whose neighbours differ; the edge pixels would take them in */
    color_case("LINEAR inside a larger buffer", a, W, H, b, W, H, R(20, 10, 28, 16), R(0, 0, 64, 48), GL_LINEAR, NULL);
    /* framebuffer 0 as destination and as source */
    color_case("object to the window", a, W, H, 0, W, H, R(0, 0, 64, 48), R(48, 40, 4, 0), GL_LINEAR, NULL);
    color_case("window to an object", 0, W, H, b, W, H, R(5, 5, 50, 40), R(0, 0, 30, 20), GL_NEAREST, NULL);
    /* the EXT name is the same command */
    fill(a, W, H, 1);
    fill(b, W, H, 2);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    blit_ext(0, 0, W, H, W, H, 0, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    static unsigned char pa[W * H * 4], pb[W * H * 4];
    read_rgba(a, W, H, pa);
    read_rgba(b, W, H, pb);
    int same = 1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            same &= !memcmp(pb + 4 * (y * W + x), pa + 4 * ((H - 1 - y) * W + (W - 1 - x)), 4);
    CHECK(same, "glBlitFramebufferEXT: the image turned round");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
}

/* Huge bounds: the mapping is exact however large they are. The source
 * spans 2^30 pixels, 2^24 a destination pixel, placed so that only
 * destination column 32 (row 20) reads inside the buffer: source (5, 7). */
static void test_huge(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    long long step = 1LL << 24;
    int sx0 = (int)(-(32 * step + step / 2) + 5), sy0 = (int)(-(20 * step + step / 2) + 7);
    struct rect s = R(sx0, sy0, (int)(sx0 + 64 * step), (int)(sy0 + 48 * step)), d = R(0, 0, 64, 48);
    report_only = 1; /* Mesa clips the rectangles in single-precision float (main/blit.c) */
    color_case("huge source bounds, NEAREST", a, W, H, b, W, H, s, d, GL_NEAREST, NULL);
    /* and the extreme ints, mirrored: nothing is read inside, nothing written */
    color_case("INT_MIN..INT_MAX", a, W, H, b, W, H, R(2147483647, 2147483647, -2147483647 - 1, -2147483647 - 1),
               R(0, 0, 64, 48), GL_NEAREST, NULL);
    color_case("INT_MIN..INT_MAX destination", a, W, H, b, W, H, R(0, 0, 64, 48),
               R(-2147483647 - 1, -2147483647 - 1, 2147483647, 2147483647), GL_NEAREST, NULL);
    report_only = 0;
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
}

/* ---- what a blit ignores: the masks and the fragment operations ---- */

static void test_ignored_state(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    GLuint b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    static unsigned char sa[W * H * 4], got[W * H * 4];
    fill(a, W, H, 3);
    fill(b, W, H, 4);
    read_rgba(a, W, H, sa);
    /* depth and stencil of a: a ramp; of b: cleared */
    static GLuint za[W * H], zb[W * H];
    static GLubyte sta[W * H], stb[W * H];
    static float zf[W * H];
    static GLubyte si[W * H];
    for (int i = 0; i < W * H; i++) {
        zf[i] = (float)(i % 97) / 97.0f;
        si[i] = (GLubyte)(i * 7);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, a);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, si);
    glDisable(GL_DEPTH_TEST);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, za);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sta);
    read_rgba(a, W, H, sa); /* a depth glDrawPixels writes the raster colour too */
    glBindFramebuffer(GL_FRAMEBUFFER, b);
    glClearDepth(0.5);
    glClearStencil(0x55);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* every mask off, every test failing, blending, logic op, fog, texturing */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glStencilMask(0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_NEVER, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_NOOP);
    glEnable(GL_FOG);
    glEnable(GL_DITHER);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xff);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_FOG);
    glDepthFunc(GL_LESS);
    read_rgba(b, W, H, got);
    size_t at = 0;
    int m = max_diff(got, sa, sizeof got, &at);
    CHECK(m == 0, "colour: the masks and fragment operations are ignored: pixel (%d, %d) channel %d is %d, the source %d",
          (int)(at / 4 % W), (int)(at / 4 / W), (int)(at % 4), got[at], sa[at]);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zb);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stb);
    CHECK(!memcmp(za, zb, sizeof za), "depth: the depth mask and test are ignored");
    CHECK(!memcmp(sta, stb, sizeof sta), "stencil: the stencil mask and test are ignored");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- depth and stencil: mapped as colour is, copied as stored ---- */

static void depth_stencil_case(const char *name, GLuint a, GLuint b, struct rect s, struct rect d, const int *sc,
                               GLbitfield mask)
{
    static float zf[W * H];
    static GLubyte si[W * H];
    static GLuint za[W * H], zb[W * H], zwant[W * H];
    static GLubyte sta[W * H], stb[W * H], swant[W * H];
    for (int i = 0; i < W * H; i++) {
        zf[i] = (float)((i * 13) % 101) / 100.0f;
        si[i] = (GLubyte)(i * 5 + 1);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, a);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glDrawPixels(W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, si);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, za);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sta);
    glBindFramebuffer(GL_FRAMEBUFFER, b);
    glClearDepth(0.25);
    glClearStencil(0x33);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zwant);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, swant);
    static GLuint zalt[4][W * H];
    static GLubyte salt[4][W * H];
    for (int v = 0; v < 4; v++) {
        memcpy(zalt[v], zwant, sizeof zwant);
        memcpy(salt[v], swant, sizeof swant);
    }
    for (int v = mesa ? 3 : 0; v >= 0; v--) /* the exact oracle last, into zwant and swant */
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (!in_dest(x, y, d, W, H, sc))
                    continue;
                tie_down = v & 1;
                struct tap tx = tap_of(x, s.x0, s.x1, d.x0, d.x1, W, 0);
                tie_down = v >> 1 & 1;
                struct tap ty = tap_of(y, s.y0, s.y1, d.y0, d.y1, H, 0);
                tie_down = 0;
                if (!tx.ok || !ty.ok)
                    continue;
                if (mask & GL_DEPTH_BUFFER_BIT)
                    zalt[v][y * W + x] = za[ty.i0 * W + tx.i0];
                if (mask & GL_STENCIL_BUFFER_BIT)
                    salt[v][y * W + x] = sta[ty.i0 * W + tx.i0];
            }
    memcpy(zwant, zalt[0], sizeof zwant);
    memcpy(swant, salt[0], sizeof swant);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    if (sc) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(sc[0], sc[1], sc[2], sc[3]);
    }
    blit(s.x0, s.y0, s.x1, s.y1, d.x0, d.y0, d.x1, d.y1, mask, GL_NEAREST);
    glDisable(GL_SCISSOR_TEST);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, b);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zb);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stb);
    int zbad = -1, sbad = -1;
    for (int i = 0; i < W * H; i++) {
        int zok = zb[i] == zwant[i], sok = stb[i] == swant[i];
        /* Mesa: a tie read either side; a scaled depth blit (llvmpipe's
         * shader takes depth through float) one step of 24 bits off */
        for (int v = 0; mesa && v < 4; v++) {
            long long dz = (long long)(zb[i] >> 8) - (long long)(zalt[v][i] >> 8);
            zok |= dz >= -1 && dz <= 1;
            sok |= stb[i] == salt[v][i];
        }
        if (zbad < 0 && !zok) zbad = i;
        if (sbad < 0 && !sok) sbad = i;
    }
    CHECK(zbad < 0, "%s: depth at (%d, %d) is 0x%x, the oracle says 0x%x", name, zbad % W, zbad / W,
          zbad < 0 ? 0 : zb[zbad], zbad < 0 ? 0 : zwant[zbad]);
    CHECK(sbad < 0, "%s: stencil at (%d, %d) is %d, the oracle says %d", name, sbad % W, sbad / W,
          sbad < 0 ? 0 : stb[sbad], sbad < 0 ? 0 : swant[sbad]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

static void test_depth_stencil(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    GLuint b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    GLbitfield ds = GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT;
    depth_stencil_case("depth and stencil copied", a, b, R(0, 0, W, H), R(0, 0, W, H), NULL, ds);
    depth_stencil_case("depth scaled and mirrored", a, b, R(4, 40, 30, 2), R(60, 1, 3, 45), NULL, GL_DEPTH_BUFFER_BIT);
    depth_stencil_case("stencil scaled down", a, b, R(0, 0, 64, 48), R(10, 10, 31, 26), NULL, GL_STENCIL_BUFFER_BIT);
    static const int sc[4] = { 5, 6, 30, 20 };
    depth_stencil_case("depth and stencil, scissored and clipped", a, b, R(-20, -10, 50, 40), R(0, 0, 70, 50), sc, ds);
    /* into the window's depth and stencil (24 and 8 bits, as the objects') */
    depth_stencil_case("into the window", a, 0, R(0, 0, W, H), R(W, 0, 0, H), NULL, ds);
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
}

/* ---- formats ---- */

/* An OSMesa buffer of another type or format as framebuffer 0: colour
 * blitted into it from an RGBA8 object and out of it into one. */
static void test_window_formats(void)
{
    static const struct {
        GLenum format, type;
        const char *name;
    } kinds[] = {
        { OSMESA_RGBA, GL_UNSIGNED_SHORT, "RGBA 16-bit" }, { OSMESA_RGBA, GL_FLOAT, "RGBA float" },
        { OSMESA_BGRA, GL_UNSIGNED_BYTE, "BGRA 8-bit" },   { OSMESA_ARGB, GL_UNSIGNED_BYTE, "ARGB 8-bit" },
        { OSMESA_RGB, GL_UNSIGNED_BYTE, "RGB 8-bit" },     { OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, "RGB 5/6/5" },
        { OSMESA_BGRA, GL_FLOAT, "BGRA float" },
    };
    static unsigned char buf[W * H * 16];
    for (unsigned k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        OSMesaContext c = OSMesaCreateContextExt(kinds[k].format, 0, 0, 0, NULL);
        if (!c || !OSMesaMakeCurrent(c, buf, kinds[k].type, W, H)) {
            CHECK(0, "%s: no context", kinds[k].name);
            if (c) OSMesaDestroyContext(c);
            continue;
        }
        int is_float = kinds[k].type == GL_FLOAT, is16 = kinds[k].type == GL_UNSIGNED_SHORT;
        int is565 = kinds[k].format == OSMESA_RGB_565, rgb = kinds[k].format == OSMESA_RGB || is565;
        int n = rgb ? 3 : 4;
        if (mesa && kinds[k].format == OSMESA_BGRA && is_float) {
            /* Mesa lays a BGRA float buffer out as RGBA (a glClear shows it): not a blit's matter */
            printf("Mesa: %s skipped (its buffer is RGBA)\n", kinds[k].name);
            OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
            OSMesaDestroyContext(c);
            continue;
        }
        int order[4] = { 0, 1, 2, 3 }; /* memory slot of R, G, B, A */
        if (kinds[k].format == OSMESA_BGRA) { order[0] = 2; order[2] = 0; }
        if (kinds[k].format == OSMESA_ARGB) { order[0] = 1; order[1] = 2; order[2] = 3; order[3] = 0; }
        GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
        static unsigned char sa[W * H * 4];
        fill(a, W, H, 5);
        read_rgba(a, W, H, sa);
        /* into the window, mirrored in y: each component converted to the buffer's type */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        if (mesa && kinds[k].format == OSMESA_RGB) {
            /* llvmpipe blits nothing into an R8G8B8 buffer: it is no render target of its blitter */
            memset(buf, 0x5a, sizeof buf);
            glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            unsigned char first[3] = { buf[0], buf[1], buf[2] };
            blit(0, 0, W, H, 0, H, W, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            CHECK_ERROR(GL_NO_ERROR);
            glFinish();
            CHECK(buf[0] == first[0] && buf[1] == first[1] && buf[2] == first[2] && first[0] == 51,
                  "Mesa: a blit into an OSMESA_RGB buffer writes nothing (%d %d %d)", buf[0], buf[1], buf[2]);
            glDeleteFramebuffers(1, &a);
            OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
            OSMesaDestroyContext(c);
            continue;
        }
        blit(0, 0, W, H, 0, H, W, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        CHECK_ERROR(GL_NO_ERROR);
        glFinish();
        int bad = 0;
        double worst = 0;
        for (int y = 0; y < H && !bad; y++)
            for (int x = 0; x < W && !bad; x++) {
                const unsigned char *s = sa + 4 * ((H - 1 - y) * W + x);
                int p = y * W + x;
                for (int ch = 0; ch < (is565 ? 3 : n); ch++) {
                    double got, want, tol;
                    if (is565) {
                        uint16_t v;
                        memcpy(&v, buf + 2 * p, 2);
                        int bits = ch == 1 ? 6 : 5, shift = ch == 0 ? 11 : ch == 1 ? 5 : 0;
                        got = (v >> shift) & ((1 << bits) - 1);
                        want = floor(s[ch] / 255.0 * ((1 << bits) - 1) + 0.5);
                        tol = mesa ? 1 : 0; /* llvmpipe rounds to 5 and 6 bits its own way */
                    } else if (is_float) {
                        float v;
                        memcpy(&v, buf + 4 * (p * n + order[ch]), 4);
                        got = v;
                        want = (float)(s[ch] / 255.0);
                        tol = mesa ? 1e-6 : 0;
                    } else if (is16) {
                        uint16_t v;
                        memcpy(&v, buf + 2 * (p * n + order[ch]), 2);
                        got = v;
                        want = s[ch] * 257.0;
                        tol = 0;
                    } else {
                        got = buf[p * n + order[ch]];
                        want = s[ch];
                        tol = 0;
                    }
                    if (fabs(got - want) > worst) worst = fabs(got - want);
                    if (fabs(got - want) > tol) {
                        CHECK(0, "%s: into the window at (%d, %d) channel %d: %.9g, the oracle says %.9g", kinds[k].name,
                              x, y, ch, got, want);
                        bad = 1;
                        break;
                    }
                }
            }
        /* out of the window into the object: the window drawn with
         * glDrawPixels in the buffer's own type, then (ilumina, whose
         * buffer is the client's memory itself) out-of-range floats
         * written into it, which a blit clamps for a fixed-point
         * destination; the oracle reads what the buffer then holds */
        static unsigned char img[W * H * 16];
        for (int p = 0; p < W * H; p++)
            for (int ch = 0; ch < 4; ch++) {
                int x = p % W, y = p / W;
                if (is_float)
                    ((float *)img)[4 * p + ch] = (float)((x * 31 + y * 17 + ch * 7) % 1000) / 999.0f;
                else if (is16)
                    ((uint16_t *)img)[4 * p + ch] = (uint16_t)(x * 1031 + y * 977 + ch * 12345);
                else
                    img[4 * p + ch] = (unsigned char)(x * 13 + y * 7 + ch * 50);
            }
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glWindowPos2i(0, 0);
        glDrawPixels(W, H, GL_RGBA, is_float ? GL_FLOAT : is16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE, img);
        glFinish();
        if (is_float && !mesa) {
            static const float special[] = { 2.0f, -0.5f, 1.0f, 0.0f, 0.3f, 0.999f, 1e30f, -0.0f, NAN, INFINITY };
            for (int p = 0; p < W * H; p += 5)
                for (int ch = 0; ch < n; ch++)
                    memcpy(buf + 4 * (p * n + ch), &special[(p / 5 + ch) % 10], 4);
        }
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, a);
        blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        CHECK_ERROR(GL_NO_ERROR);
        static unsigned char got8[W * H * 4];
        read_rgba(a, W, H, got8);
        bad = 0;
        for (int p = 0; p < W * H && !bad; p++)
            for (int ch = 0; ch < 4; ch++) {
                double c;
                if (is565) {
                    uint16_t v;
                    memcpy(&v, buf + 2 * p, 2);
                    c = ch == 0 ? (v >> 11) / 31.0 : ch == 1 ? ((v >> 5) & 63) / 63.0 : ch == 2 ? (v & 31) / 31.0 : 1.0;
                } else if (ch >= n) {
                    c = 1.0; /* no alpha: 1 */
                } else if (is_float) {
                    float v;
                    memcpy(&v, buf + 4 * (p * n + order[ch]), 4);
                    c = v > 1.0f ? 1.0 : v > 0.0f ? v : 0.0;
                } else if (is16) {
                    uint16_t v;
                    memcpy(&v, buf + 2 * (p * n + order[ch]), 2);
                    c = v / 65535.0;
                } else {
                    c = buf[p * n + order[ch]] / 255.0;
                }
                int want = (int)floor(c * 255.0 + 0.5), got = got8[4 * p + ch];
                int tol = mesa && (is16 || is565 || is_float) ? 1 : 0; /* llvmpipe's own conversions round differently */
                if (abs(got - want) > tol) {
                    CHECK(0, "%s: out of the window at (%d, %d) channel %d: %d, the oracle says %d", kinds[k].name,
                          p % W, p / W, ch, got, want);
                    bad = 1;
                    break;
                }
            }
        /* LINEAR, scaled, into the window: the filtered value in the buffer's precision */
        fill(a, W, H, 6);
        read_rgba(a, W, H, sa);
        static unsigned char before8[W * H * 4], want8[W * H * 4];
        memset(before8, 0, sizeof before8);
        buffer_clamp = mesa; /* Mesa clamps at the buffer's edge only */
        oracle_rgba8(sa, W, H, before8, W, H, R(8, 8, 24, 20), R(0, 0, W, H), 1, NULL, want8);
        buffer_clamp = 0;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        blit(8, 8, 24, 20, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_LINEAR);
        CHECK_ERROR(GL_NO_ERROR);
        glFinish();
        if (!is565 && !rgb) {
            /* compare at 8 bits: the oracle's 8-bit result, the buffer's value scaled */
            double maxd = 0;
            for (int p = 0; p < W * H; p++)
                for (int ch = 0; ch < 4; ch++) {
                    double v;
                    if (is_float) {
                        float f;
                        memcpy(&f, buf + 4 * (p * n + order[ch]), 4);
                        v = f * 255.0;
                    } else if (is16) {
                        uint16_t u;
                        memcpy(&u, buf + 2 * (p * n + order[ch]), 2);
                        v = u / 257.0;
                    } else {
                        v = buf[p * n + order[ch]];
                    }
                    double d = fabs(v - want8[4 * p + ch]);
                    if (d > maxd) maxd = d;
                }
            /* the float and 16-bit buffers keep what 8 bits round away: within half a step */
            double tol = (is_float || is16) ? 0.5 + 0.005 : 0.0; /* and the 16-bit scale's 1/257 or a float's rounding */
            if (mesa) tol += 2.0;
            CHECK(maxd <= tol + 1e-9, "%s: LINEAR into the window: %.4g steps from the oracle's 8-bit result (tolerance %g)",
                  kinds[k].name, maxd, tol);
        }
        (void)worst;
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &a);
        CHECK_ERROR(GL_NO_ERROR);
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c);
    }
}

/* A float buffer blitted onto itself (rectangles apart) with NEAREST: the
 * same format, so the stored floats are copied, out-of-range ones too. */
static void test_float_same_format(void)
{
    static float fbuf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, fbuf, GL_FLOAT, W, H), "float context");
    static float img[W * H * 4];
    for (int i = 0; i < W * H * 4; i++) img[i] = (float)(i % 13) / 12.0f;
    glWindowPos2i(0, 0);
    glDrawPixels(W, H, GL_RGBA, GL_FLOAT, img);
    glFinish();
    if (!mesa) /* the buffer is the client's memory: stored values beyond [0, 1] are copied as they are */
        for (int i = 0; i < W * H * 4; i++)
            if (i % 7 == 0) fbuf[i] = i % 2 ? 2.5f : -1.0f;
    blit(0, 0, 16, 16, 32, 16, 64, 48, GL_COLOR_BUFFER_BIT, GL_NEAREST); /* scaled by 2 */
    CHECK_ERROR(GL_NO_ERROR);
    glFinish();
    int bad = 0;
    for (int y = 16; y < 48 && !bad; y++)
        for (int x = 32; x < 64 && !bad; x++) {
            int sx = (x - 32) / 2, sy = (y - 16) / 2;
            bad = memcmp(fbuf + 4 * (y * W + x), fbuf + 4 * (sy * W + sx), 16) != 0;
            CHECK(!bad, "float to float at (%d, %d): %g, the source holds %g", x, y, fbuf[4 * (y * W + x)],
                  fbuf[4 * (sy * W + sx)]);
        }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c);
}

/* RGB8 renderbuffers (alpha reads 1), other colour attachments */
static void test_attachments(void)
{
    GLuint rgb = fbo(GL_RGB8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    color_case("RGB8 to RGBA8", rgb, W, H, b, W, H, R(0, 0, W, H), R(0, 0, W, H), GL_NEAREST, NULL);
    color_case("RGB8 to RGBA8, LINEAR", rgb, W, H, b, W, H, R(0, 0, 20, 20), R(0, 0, W, H), GL_LINEAR, NULL);
    /* the object's READ_BUFFER COLOR_ATTACHMENT1, DRAW_BUFFER COLOR_ATTACHMENT2 */
    GLuint multi;
    glGenFramebuffers(1, &multi);
    glBindFramebuffer(GL_FRAMEBUFFER, multi);
    GLuint c0 = renderbuffer(GL_RGBA8, W, H), c1 = renderbuffer(GL_RGBA8, W, H), c2 = renderbuffer(GL_RGBA8, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, c1);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER, c2);
    static unsigned char p0[W * H * 4], p1[W * H * 4], p2[W * H * 4];
    for (int i = 0; i < 3; i++) {
        glDrawBuffer(GL_COLOR_ATTACHMENT0 + (GLenum)i);
        glClearColor(0.1f * (float)i, 0.2f, 0.3f, 0.4f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDrawBuffer(GL_COLOR_ATTACHMENT1);
    glWindowPos2i(0, 0);
    fill(multi, W, H, 7); /* into attachment 1 */
    glBindFramebuffer(GL_FRAMEBUFFER, multi);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, p0);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, p1);
    glDrawBuffer(GL_COLOR_ATTACHMENT2);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, p2);
    CHECK(!memcmp(p2, p1, sizeof p1), "COLOR_ATTACHMENT1 blitted into COLOR_ATTACHMENT2");
    static unsigned char q0[W * H * 4];
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, q0);
    CHECK(!memcmp(q0, p0, sizeof p0), "COLOR_ATTACHMENT0 untouched");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[3] = { rgb, b, multi };
    glDeleteFramebuffers(3, fs);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Texture images attached (drawn in place): level 1 of a 2D texture as
 * destination and source; a depth texture to a 32-bit depth renderbuffer. */
static void test_textures(void)
{
    enum { TH = 32 };
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    GLuint t, ft;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2 * W, 2 * TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL); /* powers of two */
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, W, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    glGenFramebuffers(1, &ft);
    glBindFramebuffer(GL_FRAMEBUFFER, ft);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 1);
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "texture level 1 attached: 0x%x", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    color_case("into a texture's level 1", a, W, H, ft, W, TH, R(0, 0, 40, 30), R(W, 0, 0, TH), GL_LINEAR, NULL);
    static unsigned char via_fb[W * TH * 4], via_tex[W * TH * 4];
    read_rgba(ft, W, TH, via_fb);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, via_tex);
    CHECK(!memcmp(via_fb, via_tex, sizeof via_fb), "the texture holds what the blit wrote");
    color_case("out of a texture's level 1", ft, W, TH, b, W, H, R(3, 4, 60, 30), R(0, 0, 30, 20), GL_NEAREST, NULL);
    /* depth: a DEPTH_COMPONENT texture and a DEPTH_COMPONENT32 renderbuffer, 32 bits both on ilumina */
    GLuint dt, fdt, rb32 = fbo(0, GL_COLOR_ATTACHMENT0, GL_DEPTH_COMPONENT32, W, H);
    glGenTextures(1, &dt);
    glBindTexture(GL_TEXTURE_2D, dt);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, W, TH, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &fdt);
    glBindFramebuffer(GL_FRAMEBUFFER, fdt);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, dt, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "depth texture attached: 0x%x", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    static float zf[W * TH];
    static GLuint z0[W * TH], z1[W * H], zbefore[W * H];
    for (int i = 0; i < W * TH; i++) zf[i] = (float)((i * 29) % 211) / 210.0f;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    glDrawPixels(W, TH, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glReadPixels(0, 0, W, TH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z0);
    GLint bits_t = 0, bits_r = 0;
    glGetIntegerv(GL_DEPTH_BITS, &bits_t);
    glBindFramebuffer(GL_FRAMEBUFFER, rb32);
    glGetIntegerv(GL_DEPTH_BITS, &bits_r);
    glClear(GL_DEPTH_BUFFER_BIT);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zbefore);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fdt);
    blit(0, 0, W, TH, 10, H, 40, 0, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    GLenum e = glGetError();
    if (bits_t != bits_r) { /* Mesa's depth textures may have other bits: then the formats differ */
        CHECK(e == GL_INVALID_OPERATION, "depth texture of %d bits, renderbuffer of %d: error 0x%x", bits_t, bits_r, e);
    } else {
        CHECK(e == GL_NO_ERROR, "depth texture to renderbuffer: error 0x%x", e);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, rb32);
        glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z1);
        int bad = 0;
        long long worst = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                long long best = -1;
                for (int v = 0; v < (mesa ? 4 : 1); v++) { /* Mesa: a tie read either side */
                    tie_down = v & 1;
                    struct tap tx = tap_of(x, 0, W, 10, 40, W, 0);
                    tie_down = v >> 1 & 1;
                    struct tap ty = tap_of(y, 0, TH, H, 0, TH, 0);
                    tie_down = 0;
                    GLuint want = x >= 10 && x < 40 && tx.ok && ty.ok ? z0[ty.i0 * W + tx.i0] : zbefore[y * W + x];
                    long long d = (long long)z1[y * W + x] - (long long)want;
                    d = d > 0 ? d : -d;
                    best = best < 0 || d < best ? d : best;
                }
                if (best > worst) worst = best;
                bad += best != 0;
            }
        CHECK(bad == 0, "depth texture to renderbuffer: %d pixels differ from the oracle", bad);
        (void)worst;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[5] = { a, b, ft, fdt, rb32 };
    glDeleteFramebuffers(5, fs);
    GLuint ts[2] = { t, dt };
    glDeleteTextures(2, ts);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- one framebuffer, overlapping rectangles: as if read first ---- */

static void test_overlap(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    static const struct { const char *name; struct rect s, d; GLenum filter; } cases[] = {
        { "overlapping copy", { 0, 0, 40, 30 }, { 8, 6, 48, 36 }, GL_NEAREST },
        { "overlapping copy, backwards", { 8, 6, 48, 36 }, { 0, 0, 40, 30 }, GL_NEAREST },
        { "overlapping, scaled", { 0, 0, 32, 24 }, { 4, 4, 52, 40 }, GL_NEAREST },
        { "overlapping, mirrored", { 0, 0, 40, 30 }, { 50, 36, 10, 6 }, GL_NEAREST },
        { "overlapping, LINEAR", { 2, 2, 30, 22 }, { 0, 0, 56, 44 }, GL_LINEAR },
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        static unsigned char before[W * H * 4], got[W * H * 4], want[W * H * 4];
        fill(a, W, H, 8);
        read_rgba(a, W, H, before);
        glBindFramebuffer(GL_FRAMEBUFFER, a);
        blit(cases[i].s.x0, cases[i].s.y0, cases[i].s.x1, cases[i].s.y1, cases[i].d.x0, cases[i].d.y0, cases[i].d.x1,
             cases[i].d.y1, GL_COLOR_BUFFER_BIT, cases[i].filter);
        CHECK_ERROR(GL_NO_ERROR);
        read_rgba(a, W, H, got);
        oracle_rgba8(before, W, H, before, W, H, cases[i].s, cases[i].d, cases[i].filter == GL_LINEAR, NULL, want);
        size_t at = 0;
        int m = max_diff(got, want, sizeof got, &at);
        if (mesa)
            printf("Mesa, %s: %d steps from reading the source first (the spec: undefined)\n", cases[i].name, m);
        else
            CHECK(m == 0, "%s: pixel (%d, %d) channel %d is %d, reading the source first gives %d", cases[i].name,
                  (int)(at / 4 % W), (int)(at / 4 / W), (int)(at % 4), got[at], want[at]);
    }
    /* depth and stencil onto themselves */
    static GLuint z0[W * H], z1[W * H];
    static float zf[W * H];
    for (int i = 0; i < W * H; i++) zf[i] = (float)(i % 89) / 89.0f;
    glBindFramebuffer(GL_FRAMEBUFFER, a);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glWindowPos2i(0, 0);
    glDrawPixels(W, H, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z0);
    blit(0, 0, 40, 30, 4, 3, 44, 33, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z1);
    int zbad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            GLuint want = x >= 4 && x < 44 && y >= 3 && y < 33 ? z0[(y - 3) * W + (x - 4)] : z0[y * W + x];
            zbad += z1[y * W + x] != want;
        }
    if (mesa)
        printf("Mesa, overlapping depth: %d pixels differ from reading the source first\n", zbad);
    else
        CHECK(zbad == 0, "overlapping depth: %d pixels differ from reading the source first", zbad);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &a);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- errors, each writing nothing; buffers that are missing ---- */

static void test_errors(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    GLuint b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH24_STENCIL8, W, H);
    GLuint d16 = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, GL_DEPTH_COMPONENT16, W, H);
    GLuint nodepth = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    GLuint onlydepth = fbo(0, GL_COLOR_ATTACHMENT0, GL_DEPTH_COMPONENT24, W, H);
    GLuint incomplete;
    glGenFramebuffers(1, &incomplete);
    glBindFramebuffer(GL_FRAMEBUFFER, incomplete); /* no attachment: incomplete */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    static unsigned char before[W * H * 4], after[W * H * 4];
    fill(a, W, H, 9);
    fill(b, W, H, 10);
    read_rgba(b, W, H, before);
    const GLbitfield C = GL_COLOR_BUFFER_BIT, D = GL_DEPTH_BUFFER_BIT, S = GL_STENCIL_BUFFER_BIT;
    static const struct { GLbitfield mask; GLenum filter, error; const char *what; } bad[] = {
        { GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT, GL_NEAREST, GL_INVALID_VALUE, "ACCUM_BUFFER_BIT" },
        { 0x80000000u, GL_NEAREST, GL_INVALID_VALUE, "bit 31" },
        { GL_COLOR_BUFFER_BIT, GL_LINEAR_MIPMAP_LINEAR, GL_INVALID_ENUM, "filter LINEAR_MIPMAP_LINEAR" },
        { GL_COLOR_BUFFER_BIT, 0, GL_INVALID_ENUM, "filter 0" },
        { GL_DEPTH_BUFFER_BIT, GL_LINEAR, GL_INVALID_OPERATION, "DEPTH with LINEAR" },
        { GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT, GL_LINEAR, GL_INVALID_OPERATION, "STENCIL with LINEAR" },
    };
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    for (unsigned i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        blit(0, 0, W, H, W, 0, 0, H, bad[i].mask, bad[i].filter);
        GLenum e = glGetError();
        CHECK(e == bad[i].error, "%s: error 0x%x, expected 0x%x", bad[i].what, e, bad[i].error);
    }
    /* a LINEAR depth blit of rectangles of one size is still an error (EXT rev. 14) */
    blit(0, 0, W, H, 0, 0, W, H, D, GL_LINEAR);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* depth formats that differ: 24 and 16 bits */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d16);
    blit(0, 0, W, H, 0, 0, W, H, D, GL_NEAREST);
    CHECK_ERROR(GL_INVALID_OPERATION);
    blit(0, 0, W, H, 0, 0, W, H, C | D, GL_NEAREST);
    CHECK_ERROR(GL_INVALID_OPERATION);
    blit(0, 0, W, H, 0, 0, W, H, C | S, GL_NEAREST); /* d16 has no stencil: STENCIL ignored, colour copied */
    CHECK_ERROR(GL_NO_ERROR);
    /* incomplete framebuffers */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, incomplete);
    blit(0, 0, W, H, 0, 0, W, H, C, GL_NEAREST);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, incomplete);
    blit(0, 0, W, H, 0, 0, W, H, C, GL_NEAREST);
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    blit(0, 0, W, H, 0, 0, W, H, 0x80000000u, 7); /* the framebuffer's error first, as Mesa */
    CHECK_ERROR(GL_INVALID_FRAMEBUFFER_OPERATION);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    /* inside glBegin/glEnd */
    glBegin(GL_POINTS);
    blit(0, 0, W, H, 0, 0, W, H, C, GL_NEAREST);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    read_rgba(b, W, H, after);
    CHECK(!memcmp(before, after, sizeof before), "a blit with an error writes nothing");
    /* empty rectangles and an empty mask: no error, nothing */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    blit(5, 5, 5, 20, 0, 0, W, H, C, GL_NEAREST);
    blit(0, 0, W, H, 3, 9, 30, 9, C, GL_LINEAR);
    blit(0, 0, W, H, 0, 0, W, H, 0, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(b, W, H, after);
    CHECK(!memcmp(before, after, sizeof before), "empty rectangles write nothing");
    /* a buffer the read or the draw framebuffer lacks: its bit is ignored */
    GLuint zb[W * H], zafter[W * H];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, b);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zb);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, nodepth);
    blit(0, 0, W, H, 0, 0, W, H, D | S, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, b);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, zafter);
    CHECK(!memcmp(zb, zafter, sizeof zb), "DEPTH from a framebuffer without depth: ignored");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, onlydepth); /* READ_BUFFER NONE: COLOR ignored */
    blit(0, 0, W, H, 0, 0, W, H, C, GL_LINEAR);
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(b, W, H, after);
    CHECK(!memcmp(before, after, sizeof before), "COLOR from a framebuffer reading NONE: ignored");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    glDrawBuffer(GL_NONE); /* DRAW_BUFFER NONE: COLOR ignored */
    blit(0, 0, W, H, 0, 0, W, H, C, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    read_rgba(b, W, H, after);
    CHECK(!memcmp(before, after, sizeof before), "COLOR into a framebuffer drawing NONE: ignored");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[6] = { a, b, d16, nodepth, onlydepth, incomplete };
    glDeleteFramebuffers(6, fs);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Triangles still queued (or drawn on a pool thread) when the blit comes
 * are drawn first: the blit reads what they drew. */
static void test_after_drawing(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    static unsigned char pa[W * H * 4], pb[W * H * 4];
    glBindFramebuffer(GL_FRAMEBUFFER, a);
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES); /* 2000 small triangles: more than one queue, handed to the pool */
    for (int i = 0; i < 2000; i++) {
        float x = (float)(i * 7 % W), y = (float)(i * 13 % H);
        glColor3ub((GLubyte)(i * 3), (GLubyte)(i * 5), (GLubyte)(i * 11));
        glVertex2f(x, y);
        glVertex2f(x + 6.5f, y + 0.5f);
        glVertex2f(x + 2.0f, y + 5.5f);
    }
    glEnd();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(a, W, H, pa);
    read_rgba(b, W, H, pb);
    CHECK(!memcmp(pa, pb, sizeof pa), "the blit reads what the queued triangles drew");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
}

/* ---- display lists: not compiled, executed at once (GL 3.0 5.4) ---- */

static void test_lists(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H), b = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    static unsigned char sa[W * H * 4], got[W * H * 4], cleared[W * H * 4];
    fill(a, W, H, 11);
    fill(b, W, H, 12);
    read_rgba(a, W, H, sa);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(b, W, H, got);
    if (mesa) {
        /* Mesa compiles it into the list (dlist.c's save_BlitFramebuffer), where GL 3.0 5.4 runs it at once */
        CHECK(memcmp(got, sa, sizeof sa) != 0, "Mesa: glBlitFramebuffer is compiled, not run");
        glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
        glCallList(list);
        read_rgba(b, W, H, got);
        CHECK(!memcmp(got, sa, sizeof sa), "Mesa: the list holds the blit");
        glDeleteLists(list, 1);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        GLuint ms[2] = { a, b };
        glDeleteFramebuffers(2, ms);
        return;
    }
    CHECK(!memcmp(got, sa, sizeof sa), "glBlitFramebuffer inside glNewList(GL_COMPILE) runs at once");
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    read_rgba(b, W, H, cleared);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glCallList(list);
    CHECK_ERROR(GL_NO_ERROR);
    read_rgba(b, W, H, got);
    CHECK(!memcmp(got, cleared, sizeof got), "the list holds no blit");
    glDeleteLists(list, 1);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    GLuint fs[2] = { a, b };
    glDeleteFramebuffers(2, fs);
}

#ifndef BLIT_MESA
/* The inspector names the blit as the pixel's last writer. */
static void test_explain(void)
{
    GLuint a = fbo(GL_RGBA8, GL_COLOR_ATTACHMENT0, 0, W, H);
    fill(a, W, H, 13);
    unsigned char px[4];
    CHECK(ilumina_explain_pixel(10, 12), "ilumina_explain_pixel");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    struct ilumina_explanation e;
    CHECK(ilumina_explain_get(&e), "ilumina_explain_get");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadPixels(10, 12, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(e.written && !strcmp(e.writer, "blit"), "writer %s", e.writer);
    CHECK(!memcmp(e.color, px, 4) && px[0] == pattern(10, 12, 0, 13), "the inspector saw %d %d %d %d, the window holds %d %d %d %d",
          e.color[0], e.color[1], e.color[2], e.color[3], px[0], px[1], px[2], px[3]);
    ilumina_explain_off();
    glDeleteFramebuffers(1, &a);
    CHECK_ERROR(GL_NO_ERROR);
}
#endif

int main(int argc, char **argv)
{
    mesa = argc > 1 && !strcmp(argv[1], "mesa");
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H), "OSMesaMakeCurrent");
    blit = (PFNGLBLITFRAMEBUFFERPROC)OSMesaGetProcAddress("glBlitFramebuffer");
    blit_ext = (PFNGLBLITFRAMEBUFFERPROC)OSMesaGetProcAddress("glBlitFramebufferEXT");
    CHECK(blit && blit_ext, "glBlitFramebuffer and glBlitFramebufferEXT resolve");
    if (!ctx || !blit || !blit_ext)
        return check_finish("blit");
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_EXT_framebuffer_blit"), "GL_EXT_framebuffer_blit advertised");
    test_mapping();
    test_huge();
    test_ignored_state();
    test_depth_stencil();
    test_attachments();
    test_textures();
    test_overlap();
    test_errors();
    test_lists();
    test_after_drawing();
#ifndef BLIT_MESA
    test_explain();
#endif
    test_window_formats();
    test_float_same_format();
    OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H);
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "blit (Mesa)" : "blit");
}
