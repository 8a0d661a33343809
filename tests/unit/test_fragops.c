/* test_fragops.c: the per-fragment operations of 4.1 against values worked
 * out here: the alpha test, the stencil test and every operation, every
 * blend factor and equation, every logic op; their state, errors, display
 * lists and attribute groups. A 4 x 4 RGBA OSMesa buffer; each case clears
 * it to a known destination and draws one rectangle over all of it. */
#include "../common/check.h"
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>

static const float DST[4] = { 0.8f, 0.4f, 0.2f, 0.6f };
static const float SRC[4] = { 0.25f, 0.5f, 0.75f, 0.4f };
static const float CONST[4] = { 0.3f, 0.6f, 0.9f, 0.5f };

static unsigned char buf4[4 * 4 * 4];

static int unorm(double v) { return (int)floor((v < 0 ? 0 : v > 1 ? 1 : v) * 255.0 + 0.5); }

static void draw(const float c[4])
{
    glColor4fv(c);
    glRectf(-1, -1, 1, 1);
}

static void pixel(GLubyte px[4])
{
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
}

/* the oracle: table 4.1, written apart from the library's */
static double factor(GLenum f, int k, const double s[4], const double d[4])
{
    switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 1;
    case GL_SRC_COLOR: return s[k];
    case GL_ONE_MINUS_SRC_COLOR: return 1 - s[k];
    case GL_DST_COLOR: return d[k];
    case GL_ONE_MINUS_DST_COLOR: return 1 - d[k];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1 - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1 - d[3];
    case GL_CONSTANT_COLOR: return CONST[k];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1 - CONST[k];
    case GL_CONSTANT_ALPHA: return CONST[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1 - CONST[3];
    case GL_SRC_ALPHA_SATURATE: return k == 3 ? 1 : fmin(s[3], 1 - d[3]);
    }
    return NAN;
}

static void test_blend(void)
{
    static const GLenum factors[] = {
        GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
        GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR,
        GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE,
    };
    static const GLenum equations[] = { GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX };
    const int nf = (int)(sizeof factors / sizeof factors[0]);
    double s[4], d[4];
    for (int k = 0; k < 4; k++) {
        s[k] = SRC[k];
        d[k] = unorm(DST[k]) / 255.0; /* what the buffer holds */
    }
    glBlendColor(CONST[0], CONST[1], CONST[2], CONST[3]);
    glEnable(GL_BLEND);
    int worst = 0;
    for (unsigned e = 0; e < sizeof equations / sizeof equations[0]; e++)
        for (int i = 0; i < nf; i++)
            for (int j = 0; j < nf - 1; j++) { /* SRC_ALPHA_SATURATE is a source factor only */
                /* the alpha factors are the RGB ones rotated, so that separate functions differ */
                GLenum sa = factors[(i + 3) % nf], da = factors[(j + 5) % (nf - 1)];
                glBlendEquation(equations[e]);
                glBlendFuncSeparate(factors[i], factors[j], sa, da);
                glClearColor(DST[0], DST[1], DST[2], DST[3]);
                glClear(GL_COLOR_BUFFER_BIT);
                draw(SRC);
                GLubyte px[4];
                pixel(px);
                for (int k = 0; k < 4; k++) {
                    GLenum sf = k == 3 ? sa : factors[i], df = k == 3 ? da : factors[j];
                    double r;
                    switch (equations[e]) {
                    case GL_FUNC_SUBTRACT: r = s[k] * factor(sf, k, s, d) - d[k] * factor(df, k, s, d); break;
                    case GL_FUNC_REVERSE_SUBTRACT: r = d[k] * factor(df, k, s, d) - s[k] * factor(sf, k, s, d); break;
                    case GL_MIN: r = fmin(s[k], d[k]); break;
                    case GL_MAX: r = fmax(s[k], d[k]); break;
                    default: r = s[k] * factor(sf, k, s, d) + d[k] * factor(df, k, s, d); break;
                    }
                    int diff = abs(px[k] - unorm(r));
                    if (diff > worst) worst = diff;
                    CHECK(diff == 0, "equation 0x%x, factors 0x%x 0x%x / 0x%x 0x%x, channel %d: %d, want %d",
                          equations[e], factors[i], factors[j], sa, da, k, px[k], unorm(r));
                }
            }
    CHECK_ERROR(GL_NO_ERROR);
    glDisable(GL_BLEND);
    printf("test_fragops: %d blend cases, worst difference %d\n", 5 * nf * (nf - 1), worst);
}

static void test_logic_op(void)
{
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_BLEND); /* the logic op replaces blending */
    glBlendFunc(GL_ZERO, GL_ZERO);
    for (GLenum op = GL_CLEAR; op <= GL_SET; op++) {
        glLogicOp(op);
        glClearColor(DST[0], DST[1], DST[2], DST[3]);
        glClear(GL_COLOR_BUFFER_BIT);
        draw(SRC);
        GLubyte px[4];
        pixel(px);
        for (int k = 0; k < 4; k++) {
            unsigned s = (unsigned)unorm(SRC[k]), d = (unsigned)unorm(DST[k]), r = 0;
            switch (op) { /* table 4.2 */
            case GL_CLEAR: r = 0; break;
            case GL_AND: r = s & d; break;
            case GL_AND_REVERSE: r = s & ~d; break;
            case GL_COPY: r = s; break;
            case GL_AND_INVERTED: r = ~s & d; break;
            case GL_NOOP: r = d; break;
            case GL_XOR: r = s ^ d; break;
            case GL_OR: r = s | d; break;
            case GL_NOR: r = ~(s | d); break;
            case GL_EQUIV: r = ~(s ^ d); break;
            case GL_INVERT: r = ~d; break;
            case GL_OR_REVERSE: r = s | ~d; break;
            case GL_COPY_INVERTED: r = ~s; break;
            case GL_OR_INVERTED: r = ~s | d; break;
            case GL_NAND: r = ~(s & d); break;
            case GL_SET: r = 255; break;
            }
            CHECK_EQ_INT(px[k], r & 255);
        }
    }
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_BLEND);
    glLogicOp(GL_COPY);
}

static void test_alpha(void)
{
    static const GLenum funcs[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    static const float alphas[] = { 0.2f, 0.4f, 0.6f };
    glEnable(GL_ALPHA_TEST);
    for (int f = 0; f < 8; f++)
        for (int a = 0; a < 3; a++) {
            glAlphaFunc(funcs[f], 0.4f);
            glClearColor(0, 0, 0, 0);
            glClear(GL_COLOR_BUFFER_BIT);
            const float c[4] = { 1, 1, 1, alphas[a] };
            draw(c);
            GLubyte px[4];
            pixel(px);
            int cmp = a - 1; /* alpha against 0.4: less, equal, greater */
            int pass = funcs[f] == GL_ALWAYS || (funcs[f] == GL_LESS && cmp < 0) || (funcs[f] == GL_EQUAL && cmp == 0) ||
                       (funcs[f] == GL_LEQUAL && cmp <= 0) || (funcs[f] == GL_GREATER && cmp > 0) ||
                       (funcs[f] == GL_NOTEQUAL && cmp != 0) || (funcs[f] == GL_GEQUAL && cmp >= 0);
            CHECK(px[0] == (pass ? 255 : 0), "alpha func 0x%x, alpha %g: %u", funcs[f], alphas[a], px[0]);
        }
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
}

static GLubyte stencil_at(void)
{
    GLubyte v = 0;
    glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &v);
    return v;
}

static void test_stencil(void)
{
    static const GLenum ops[] = { GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP };
    static const int starts[] = { 0, 7, 255 };
    const float white[4] = { 1, 1, 1, 1 };
    glEnable(GL_STENCIL_TEST);
    for (unsigned o = 0; o < 8; o++)
        for (int st = 0; st < 3; st++)
            for (int where = 0; where < 3; where++) { /* the op applies on stencil fail, depth fail, pass */
                int v0 = starts[st];
                glStencilMask(0xff);
                glClearStencil(v0);
                glClearDepth(0.5);
                glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                glStencilFunc(where == 0 ? GL_NEVER : GL_ALWAYS, 0x5a, 0xff);
                glStencilOp(where == 0 ? ops[o] : GL_KEEP, where == 1 ? ops[o] : GL_KEEP, where == 2 ? ops[o] : GL_KEEP);
                glStencilMask(0xf3); /* the writemask applies to every op */
                glEnable(GL_DEPTH_TEST);
                glDepthFunc(where == 1 ? GL_NEVER : GL_ALWAYS);
                draw(white);
                glDisable(GL_DEPTH_TEST);
                int r = v0;
                switch (ops[o]) {
                case GL_ZERO: r = 0; break;
                case GL_REPLACE: r = 0x5a; break;
                case GL_INCR: r = v0 < 255 ? v0 + 1 : 255; break;
                case GL_DECR: r = v0 > 0 ? v0 - 1 : 0; break;
                case GL_INVERT: r = 255 - v0; break;
                case GL_INCR_WRAP: r = (v0 + 1) % 256; break;
                case GL_DECR_WRAP: r = (v0 + 255) % 256; break;
                }
                r = (v0 & ~0xf3) | (r & 0xf3);
                CHECK(stencil_at() == r, "op 0x%x from %d (case %d): %u, want %d", ops[o], v0, where, stencil_at(), r);
            }
    /* the comparison: (ref & mask) func (stored & mask), ref clamped to [0, 255] */
    static const GLenum funcs[] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xff);
    static const struct { int ref; unsigned mask; int stored; } cases[] = {
        { 3, 0xff, 5 }, { 5, 0xff, 5 }, { 9, 0xff, 5 }, { 0x13, 0x0f, 0x25 }, { 300, 0xff, 255 }, { -4, 0xff, 0 },
    };
    for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++)
        for (int f = 0; f < 8; f++) {
            glClearStencil(cases[c].stored);
            glClearColor(0, 0, 0, 0);
            glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
            glStencilFunc(funcs[f], cases[c].ref, cases[c].mask);
            draw(white);
            GLubyte px[4];
            pixel(px);
            int ref = cases[c].ref < 0 ? 0 : cases[c].ref > 255 ? 255 : cases[c].ref;
            int a = ref & (int)cases[c].mask, b = cases[c].stored & (int)cases[c].mask;
            int pass = funcs[f] == GL_ALWAYS || (funcs[f] == GL_LESS && a < b) || (funcs[f] == GL_EQUAL && a == b) ||
                       (funcs[f] == GL_LEQUAL && a <= b) || (funcs[f] == GL_GREATER && a > b) ||
                       (funcs[f] == GL_NOTEQUAL && a != b) || (funcs[f] == GL_GEQUAL && a >= b);
            CHECK(px[0] == (pass ? 255 : 0), "stencil func 0x%x ref %d mask 0x%x stored %d", funcs[f],
                  cases[c].ref, cases[c].mask, cases[c].stored);
        }
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, ~0u);
    /* glClear honours the stencil writemask (4.2.3) */
    glStencilMask(0xff);
    glClearStencil(0xff);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilMask(0x0f);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    CHECK_EQ_INT(stencil_at(), 0xf0);
    glStencilMask(~0u);
}

static GLint geti(GLenum p)
{
    GLint v = -7;
    glGetIntegerv(p, &v);
    return v;
}

static void test_state(void)
{
    /* defaults, tables 6.20 and 6.21 */
    CHECK_EQ_INT(geti(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
    CHECK_EQ_INT(geti(GL_STENCIL_FUNC), GL_ALWAYS);
    CHECK_EQ_INT(geti(GL_STENCIL_VALUE_MASK), -1);
    CHECK_EQ_INT(geti(GL_STENCIL_WRITEMASK), -1);
    CHECK_EQ_INT(geti(GL_BLEND_SRC), GL_ONE);
    CHECK_EQ_INT(geti(GL_BLEND_DST), GL_ZERO);
    CHECK_EQ_INT(geti(GL_BLEND_EQUATION), GL_FUNC_ADD);
    CHECK_EQ_INT(geti(GL_LOGIC_OP_MODE), GL_COPY);
    CHECK(glIsEnabled(GL_DITHER) && !glIsEnabled(GL_BLEND) && !glIsEnabled(GL_STENCIL_TEST), "enables");

    /* errors change nothing */
    glAlphaFunc(GL_LINE, 0.5f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glStencilFunc(GL_KEEP, 1, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); /* a source factor only */
    CHECK_ERROR(GL_INVALID_ENUM);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_TEXTURE_2D);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBlendEquation(GL_LOGIC_OP);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLogicOp(GL_SET + 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(geti(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
    CHECK_EQ_INT(geti(GL_BLEND_DST_ALPHA), GL_ZERO);
    CHECK_EQ_INT(geti(GL_LOGIC_OP_MODE), GL_COPY);
    glBegin(GL_POINTS);
    glAlphaFunc(GL_LESS, 0);
    glStencilMask(0);
    glBlendColor(1, 1, 1, 1);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_EQ_INT(geti(GL_STENCIL_WRITEMASK), -1);

    /* clamping */
    glAlphaFunc(GL_LESS, 2.5f);
    GLfloat f[4];
    glGetFloatv(GL_ALPHA_TEST_REF, f);
    CHECK(f[0] == 1.0f, "ALPHA_TEST_REF clamped: %g", f[0]);
    glBlendColor(-1, 0.5f, 7, NAN);
    glGetFloatv(GL_BLEND_COLOR, f);
    CHECK(f[0] == 0 && f[1] == 0.5f && f[2] == 1 && f[3] == 0, "BLEND_COLOR clamped");

    /* lists and attribute groups */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAlphaFunc(GL_GREATER, 0.25f);
    glStencilFunc(GL_EQUAL, 4, 0x0f);
    glStencilOp(GL_ZERO, GL_INCR, GL_DECR);
    glStencilMask(0x3c);
    glBlendFunc(GL_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_MIN);
    glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
    glLogicOp(GL_NAND);
    glEndList();
    CHECK_EQ_INT(geti(GL_ALPHA_TEST_FUNC), GL_LESS); /* compiled, not executed */
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glCallList(list);
    CHECK_EQ_INT(geti(GL_ALPHA_TEST_FUNC), GL_GREATER);
    CHECK_EQ_INT(geti(GL_STENCIL_REF), 4);
    CHECK_EQ_INT(geti(GL_STENCIL_PASS_DEPTH_FAIL), GL_INCR);
    CHECK_EQ_INT(geti(GL_STENCIL_WRITEMASK), 0x3c);
    CHECK_EQ_INT(geti(GL_BLEND_SRC_ALPHA), GL_DST_COLOR);
    CHECK_EQ_INT(geti(GL_BLEND_EQUATION), GL_MIN);
    CHECK_EQ_INT(geti(GL_LOGIC_OP_MODE), GL_NAND);
    glPopAttrib();
    CHECK_EQ_INT(geti(GL_ALPHA_TEST_FUNC), GL_LESS);
    CHECK_EQ_INT(geti(GL_STENCIL_FUNC), GL_ALWAYS);
    CHECK_EQ_INT(geti(GL_BLEND_EQUATION), GL_FUNC_ADD);
    CHECK_EQ_INT(geti(GL_LOGIC_OP_MODE), GL_COPY);
    glAlphaFunc(GL_ALWAYS, 0);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Colour indices are state only in RGBA mode (2.7, 4.2.2, 4.2.3). */
static void test_index_state(void)
{
    GLfloat f = -1;
    glGetFloatv(GL_CURRENT_INDEX, &f);
    CHECK(f == 1.0f, "CURRENT_INDEX starts at 1: %g", f);
    CHECK_EQ_INT(geti(GL_INDEX_WRITEMASK), -1);
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &f);
    CHECK(f == 0.0f, "INDEX_CLEAR_VALUE");
    static const GLdouble d = 7;
    static const GLint i = 8;
    static const GLshort s = 9;
    static const GLubyte ub = 200;
    static const GLfloat fv = 10.5f;
    glIndexd(2); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 2, "glIndexd");
    glIndexi(3); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 3, "glIndexi");
    glIndexs(4); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 4, "glIndexs");
    glIndexub(5); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 5, "glIndexub");
    glIndexdv(&d); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 7, "glIndexdv");
    glIndexiv(&i); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 8, "glIndexiv");
    glIndexsv(&s); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 9, "glIndexsv");
    glIndexubv(&ub); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 200, "glIndexubv");
    glIndexfv(&fv); glGetFloatv(GL_CURRENT_INDEX, &f); CHECK(f == 10.5f, "glIndexfv");
    glBegin(GL_POINTS);
    glIndexf(11);
    glEnd();
    CHECK_ERROR(GL_NO_ERROR); /* glIndex is allowed between glBegin and glEnd */
    glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
    glIndexf(12);
    glIndexMask(0x0f);
    glClearIndex(3);
    CHECK_EQ_INT(geti(GL_INDEX_WRITEMASK), 0x0f);
    glPopAttrib();
    glGetFloatv(GL_CURRENT_INDEX, &f);
    CHECK(f == 11, "CURRENT_BIT holds the index: %g", f);
    CHECK_EQ_INT(geti(GL_INDEX_WRITEMASK), -1);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glIndexf(13);
    glClearIndex(4);
    glEndList();
    glCallList(list);
    glGetFloatv(GL_CURRENT_INDEX, &f);
    CHECK(f == 13, "compiled");
    glGetFloatv(GL_INDEX_CLEAR_VALUE, &f);
    CHECK(f == 4, "compiled");
    glBegin(GL_POINTS);
    glIndexMask(0);
    glClearIndex(1);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
}

/* 4.2.4, with ilumina's 16-bit signed fixed point: q(v) is what the
 * buffer holds after an operation gives v */
static double q(double v)
{
    v = v < -1 ? -1 : v > 1 ? 1 : v;
    return floor(v * 32767.0 + 0.5) / 32767.0;
}

static void test_accum(void)
{
    GLint bits = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    CHECK_EQ_INT(bits, 0);
    glAccum(GL_LOAD, 1);
    CHECK_ERROR(GL_INVALID_OPERATION); /* no accumulation buffer */
    glClear(GL_ACCUM_BUFFER_BIT);
    CHECK_ERROR(GL_NO_ERROR);          /* clearing an absent buffer is no error */

    static unsigned char mem[4 * 4 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 16, NULL);
    OSMesaContext prev = OSMesaGetCurrentContext();
    if (!c || !OSMesaMakeCurrent(c, mem, GL_UNSIGNED_BYTE, 4, 4)) {
        CHECK(0, "an OSMesa context with an accumulation buffer");
        return;
    }
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits);
    CHECK_EQ_INT(bits, 16);
    glAccum(GL_RETURN + 7, 1);
    CHECK_ERROR(GL_INVALID_ENUM);

    const float c1[4] = { 0.8f, 0.2f, 0.6f, 1.0f }, c2[4] = { 0.4f, 1.0f, 0.0f, 0.5f };
    glClearColor(c1[0], c1[1], c1[2], c1[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 0.5f);
    glClearColor(c2[0], c2[1], c2[2], c2[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_ACCUM, -0.25f);
    glAccum(GL_MULT, 1.5f);
    glAccum(GL_ADD, 0.125f);
    glAccum(GL_RETURN, 1.75f);
    GLubyte px[4];
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (int k = 0; k < 4; k++) {
        double a = q(0.5 * (unorm(c1[k]) / 255.0));
        a = q(a + -0.25 * (unorm(c2[k]) / 255.0));
        a = q(a * 1.5);
        a = q(a + 0.125);
        CHECK(px[k] == unorm(a * 1.75), "channel %d: %u, want %d", k, px[k], unorm(a * 1.75));
    }

    /* the clear value (clamped), the scissor box, the colour mask on RETURN */
    glClearAccum(-2, 0.5f, 0.25f, 1);
    GLfloat cv[4];
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    CHECK(cv[0] == -1 && cv[1] == 0.5f, "ACCUM_CLEAR_VALUE clamped to [-1, 1]");
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
    glAccum(GL_RETURN, 1);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == unorm(q(0.5)) && px[2] == 0 && px[3] == 255,
          "RETURN clamps, honours the mask: %u %u %u %u", px[0], px[1], px[2], px[3]);
    glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[1] == 0, "and the scissor box");

    /* a value that reaches 1.0 is 1.0 (4.2.4: the range is [-1, 1]); Mesa
     * 22.3's llvmpipe wraps it to -1 and returns 0 */
    glClearAccum(0.25f, 0.25f, 0.25f, 0.25f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ADD, 0.75f);
    glAccum(GL_RETURN, 1);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[3] == 255, "1.0 returns 255: %u", px[0]);
    glAccum(GL_ADD, 0.75f); /* and beyond it saturates */
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_RETURN, 1);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == unorm(q(0.5)), "saturated at 1, then halved: %u", px[0]);
    glClearAccum(-1, 0.5f, 0.25f, 1);
    glClear(GL_ACCUM_BUFFER_BIT);

    /* ACCUM_BUFFER_BIT; lists */
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
    glPopAttrib();
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    CHECK(cv[0] == -1 && cv[2] == 0.25f, "restored");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClearAccum(0, 0, 0, 0);
    glAccum(GL_ADD, 0.5f);
    glEndList();
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    CHECK(cv[0] == -1, "compiled, not executed");
    glCallList(list);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, cv);
    CHECK(cv[0] == 0, "executed from the list");
    glAccum(GL_RETURN, 1);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == unorm(q(-1 + 0.5) * 1) && px[1] == unorm(q(q(0.5) + 0.5)), "ADD from the list: %u %u", px[0], px[1]);
    glBegin(GL_POINTS);
    glAccum(GL_ADD, 0);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    OSMesaMakeCurrent(prev, buf4, GL_UNSIGNED_BYTE, 4, 4);
}

/* 3.10: C' = f C + (1 - f) C_fog on RGB, with f from the eye distance */
static void test_fog(void)
{
    const float col[4] = { 0.8f, 0.4f, 0.2f, 0.6f };
    static const GLfloat fogc[4] = { 0.1f, 0.5f, 0.9f, 0.7f };
    glFogfv(GL_FOG_COLOR, fogc);
    glEnable(GL_FOG);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, 0, 10);
    glMatrixMode(GL_MODELVIEW);
    static const GLenum modes[3] = { GL_LINEAR, GL_EXP, GL_EXP2 };
    static const double dists[3] = { 0.5, 3, 8.5 };
    for (int m = 0; m < 3; m++)
        for (int d = 0; d < 3; d++) {
            glFogi(GL_FOG_MODE, (GLint)modes[m]);
            glFogf(GL_FOG_START, 1);
            glFogf(GL_FOG_END, 7);
            glFogf(GL_FOG_DENSITY, 0.35f);
            glLoadIdentity();
            glTranslatef(0, 0, (float)-dists[d]);
            glClearColor(0, 0, 0, 0);
            glClear(GL_COLOR_BUFFER_BIT);
            draw(col);
            GLubyte px[4];
            pixel(px);
            double c = dists[d], f = modes[m] == GL_LINEAR ? (7 - c) / (7 - 1)
                                   : modes[m] == GL_EXP ? exp(-0.35f * c) : exp(-pow(0.35f * c, 2));
            f = f < 0 ? 0 : f > 1 ? 1 : f;
            for (int k = 0; k < 3; k++)
                CHECK(abs(px[k] - unorm(f * col[k] + (1 - f) * fogc[k])) <= 0, "mode 0x%x at %g, channel %d: %u, want %d",
                      modes[m], c, k, px[k], unorm(f * col[k] + (1 - f) * fogc[k]));
            CHECK(px[3] == unorm(col[3]), "alpha is not fogged");
        }
    /* the distance is interpolated: a quad from eye z -1 (left) to -7 (right), LINEAR 1..7 */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glLoadIdentity();
    glColor4fv(col);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, -1); glVertex3f(1, -1, -7); glVertex3f(1, 1, -7); glVertex3f(-1, 1, -1);
    glEnd();
    GLubyte row[4 * 4];
    glReadPixels(0, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    for (int x = 0; x < 4; x++) {
        double c = 1 + 6 * (x + 0.5) / 4, f = (7 - c) / 6;
        CHECK(abs(row[x * 4] - unorm(f * col[0] + (1 - f) * fogc[0])) <= 1, "pixel %d: %u, want %d", x, row[x * 4],
              unorm(f * col[0] + (1 - f) * fogc[0]));
    }
    /* pixel rectangles are fogged by the raster distance (3.6.5, 3.10) */
    glTranslatef(0, 0, -4);
    glRasterPos2f(0, 0); /* the raster distance is the true distance: here 4 */
    GLfloat dist = 0;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &dist);
    CHECK_NEAR(dist, 4, 1e-6);
    const GLubyte white[4] = { 255, 255, 255, 255 };
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    GLubyte px[4];
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == unorm(0.5 * 1 + 0.5 * fogc[0]), "glDrawPixels fogged at distance 4: %u", px[0]);
    glLoadIdentity();

    /* state: errors, the scalar/vector split, lists, FOG_BIT */
    glFogf(GL_FOG_DENSITY, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glFogi(GL_FOG_MODE, GL_LINE);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFogf(GL_FOG_COLOR, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glFogf(GL_FOG_COORDINATE_SOURCE, (GLfloat)GL_FRAGMENT_DEPTH);
    CHECK_ERROR(GL_NO_ERROR); /* GL 1.4 */
    glFogi(GL_FOG_COORD_SRC, GL_LINE);
    CHECK_ERROR(GL_INVALID_ENUM);
    GLint iv[4] = { 0x7fffffff, 0, -0x7fffffff - 1, 0x7fffffff };
    glFogiv(GL_FOG_COLOR, iv);
    GLfloat fc[4];
    glGetFloatv(GL_FOG_COLOR, fc);
    CHECK(fc[0] == 1 && fabs(fc[1] - 1.0 / 4294967295.0) < 1e-9 && fc[2] == 0 && fc[3] == 1, "FOG_COLOR from integers");
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogf(GL_FOG_COLOR, 1);  /* an error when executed */
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogfv(GL_FOG_COLOR, fogc);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    glPushAttrib(GL_FOG_BIT);
    glCallList(list);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK_EQ_INT(geti(GL_FOG_MODE), GL_EXP2);
    glGetFloatv(GL_FOG_COLOR, fc);
    CHECK(fc[2] == fogc[2], "from the list");
    glPopAttrib();
    CHECK_EQ_INT(geti(GL_FOG_MODE), GL_LINEAR);
    CHECK(glIsEnabled(GL_FOG), "FOG_BIT keeps the enable");
    glDisable(GL_FOG);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    CHECK_ERROR(GL_NO_ERROR);
}

/* GL 1.4: FOG_COORD_SRC = FOG_COORD takes the fog coordinate as c,
 * interpolated, from glFogCoord, arrays and display lists alike. */
static void test_fog_coord(void)
{
    const float col[4] = { 0.8f, 0.4f, 0.2f, 0.6f };
    static const GLfloat fogc[4] = { 0.1f, 0.5f, 0.9f, 0.7f };
    glFogfv(GL_FOG_COLOR, fogc);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 2);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLubyte px[4];
    /* a constant coordinate: f = (2 - 0.5) / 2, whatever the depth */
    glClear(GL_COLOR_BUFFER_BIT);
    glFogCoordf(0.5f);
    glColor4fv(col);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 0.9f); glVertex3f(1, -1, -0.9f); glVertex3f(1, 1, 0); glVertex3f(-1, 1, 0.3f);
    glEnd();
    pixel(px);
    double f = 0.75;
    for (int k = 0; k < 3; k++)
        CHECK(px[k] == unorm(f * col[k] + (1 - f) * fogc[k]), "fog coordinate 0.5, channel %d: %d", k, px[k]);
    GLfloat cur = 0;
    glGetFloatv(GL_CURRENT_FOG_COORD, &cur);
    CHECK(cur == 0.5f, "CURRENT_FOG_COORD %g", cur);
    /* interpolated from an array, left 0 to right 2: pixel column 1 of 4
     * has its centre at x = -0.25, so c = 0.75 */
    static const GLfloat v[8] = { -1, -1, 1, -1, 1, 1, -1, 1 }, fc[4] = { 0, 2, 2, 0 };
    glVertexPointer(2, GL_FLOAT, 0, v);
    glFogCoordPointer(GL_FLOAT, 0, fc);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    pixel(px);
    f = (2 - 0.75) / 2;
    CHECK(abs(px[0] - unorm(f * col[0] + (1 - f) * fogc[0])) <= 1, "interpolated fog coordinate: %d vs %d", px[0],
          unorm(f * col[0] + (1 - f) * fogc[0]));
    glFogCoordPointer(GL_INT, 0, fc); CHECK_ERROR(GL_INVALID_ENUM);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* a display list keeps the coordinate with its vertices */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_QUADS);
    glFogCoordf(2); glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glEndList();
    glFogCoordf(0);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(l);
    pixel(px);
    CHECK(px[0] == unorm(fogc[0]) && px[2] == unorm(fogc[2]), "the list's fog coordinate 2: all fog: %d", px[0]);
    glDeleteLists(l, 1);
    /* the raster position's distance is the fog coordinate (2.13) */
    glFogCoordf(1.5f);
    glRasterPos2f(0, 0);
    GLfloat dist = 0;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &dist);
    CHECK(dist == 1.5f, "raster distance %g", dist);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glDisable(GL_FOG);
    glFogCoordf(0);
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf4, GL_UNSIGNED_BYTE, 4, 4))
        return 2;
    test_state();
    test_index_state();
    test_alpha();
    test_blend();
    test_logic_op();
    test_stencil();
    test_accum();
    test_fog();
    test_fog_coord();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_fragops");
}
