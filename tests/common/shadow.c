/* shadow.c: a shadow model of part of the GL 1.4 state, for the random
 * tests (test_stress, fuzz_replay, fuzz_gl). See shadow.h.
 *
 * Written from the specification (OpenGL 1.4: 2.5 errors, 2.6.3 what is
 * allowed between Begin and End, 2.14.1-2.14.3 lights and materials and
 * their ranges, 3.3-3.4 point and line width, 3.5.1 culling, 4.1.4-4.1.6
 * alpha, stencil and depth functions, 4.2.3 clear values, 5.4 display
 * lists, 6.1.11 the attribute stack, table 6.x the defaults and the
 * attribute groups), never from the library's code. The library's own
 * answers are read only through its getters, and only to compare them
 * with the model, or to learn a value the model cannot follow exactly
 * (a list's replay, colour material, NaN), after checking it is in its
 * valid range. */
#define GL_GLEXT_PROTOTYPES 1
#include "shadow.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the modelled values ---- */

enum kind { K_INT, K_FLOAT, K_ENABLE, K_LIGHT, K_MATERIAL };

struct slot {
    enum kind kind;
    GLenum pname;   /* the query (K_ENABLE: the capability) */
    GLenum target;  /* K_LIGHT: the light; K_MATERIAL: the face */
    int n;
    GLbitfield groups; /* the attribute groups that save it (6.1.11) */
    double def[4];
};

#define MAX_SLOTS 160
static struct slot slots[MAX_SLOTS];
static int nslots;

static int add(enum kind kind, GLenum pname, GLenum target, int n, GLbitfield groups, double a, double b, double c, double d)
{
    struct slot s = { kind, pname, target, n, groups, { a, b, c, d } };
    if (nslots == MAX_SLOTS)
        abort();
    slots[nslots] = s;
    return nslots++;
}

/* the capabilities modelled, with the group that saves each besides ENABLE_BIT */
static const struct { GLenum cap; GLbitfield group; int on; } caps[] = {
    { GL_LIGHTING, GL_LIGHTING_BIT, 0 }, { GL_COLOR_MATERIAL, GL_LIGHTING_BIT, 0 },
    { GL_DEPTH_TEST, GL_DEPTH_BUFFER_BIT, 0 }, { GL_CULL_FACE, GL_POLYGON_BIT, 0 },
    { GL_POLYGON_SMOOTH, GL_POLYGON_BIT, 0 }, { GL_POLYGON_STIPPLE, GL_POLYGON_BIT, 0 },
    { GL_POLYGON_OFFSET_FILL, GL_POLYGON_BIT, 0 }, { GL_POLYGON_OFFSET_LINE, GL_POLYGON_BIT, 0 },
    { GL_POLYGON_OFFSET_POINT, GL_POLYGON_BIT, 0 }, { GL_BLEND, GL_COLOR_BUFFER_BIT, 0 },
    { GL_ALPHA_TEST, GL_COLOR_BUFFER_BIT, 0 }, { GL_DITHER, GL_COLOR_BUFFER_BIT, 1 },
    { GL_COLOR_LOGIC_OP, GL_COLOR_BUFFER_BIT, 0 }, { GL_NORMALIZE, GL_TRANSFORM_BIT, 0 },
    { GL_RESCALE_NORMAL, GL_TRANSFORM_BIT, 0 }, { GL_FOG, GL_FOG_BIT, 0 },
    { GL_STENCIL_TEST, GL_STENCIL_BUFFER_BIT, 0 }, { GL_SCISSOR_TEST, GL_SCISSOR_BIT, 0 },
    { GL_LINE_SMOOTH, GL_LINE_BIT, 0 }, { GL_LINE_STIPPLE, GL_LINE_BIT, 0 },
    { GL_POINT_SMOOTH, GL_POINT_BIT, 0 }, { GL_AUTO_NORMAL, GL_EVAL_BIT, 0 },
};
#define NCAPS (int)(sizeof caps / sizeof caps[0])
/* GL 1.4's other capabilities (table 6.x), which glEnable must take but
 * the model does not follow (per texture unit, or evaluator state) */
static const GLenum other_caps[] = {
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_COLOR_SUM,
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_INDEX_LOGIC_OP,
};
#define NLIGHTS 8  /* GL_MAX_LIGHTS is at least 8; the model knows these */
#define NPLANES 6  /* GL_MAX_CLIP_PLANES is at least 6 */

static int s_clear_color, s_depth_func, s_depth_mask, s_cull, s_front, s_shade, s_line_width, s_point_size;
/* GL_STENCIL_REF is not modelled: 4.1.5 clamps the reference, and leaves
 * open whether the query gives it clamped (docs/design.md: as given). */
static int s_matrix_mode, s_alpha_func, s_alpha_ref, s_stencil_func;

static const GLenum material_params[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS };

static void slots_init(void)
{
    if (nslots)
        return;
    s_clear_color = add(K_FLOAT, GL_COLOR_CLEAR_VALUE, 0, 4, GL_COLOR_BUFFER_BIT, 0, 0, 0, 0);
    s_depth_func = add(K_INT, GL_DEPTH_FUNC, 0, 1, GL_DEPTH_BUFFER_BIT, GL_LESS, 0, 0, 0);
    s_depth_mask = add(K_INT, GL_DEPTH_WRITEMASK, 0, 1, GL_DEPTH_BUFFER_BIT, GL_TRUE, 0, 0, 0);
    s_cull = add(K_INT, GL_CULL_FACE_MODE, 0, 1, GL_POLYGON_BIT, GL_BACK, 0, 0, 0);
    s_front = add(K_INT, GL_FRONT_FACE, 0, 1, GL_POLYGON_BIT, GL_CCW, 0, 0, 0);
    s_shade = add(K_INT, GL_SHADE_MODEL, 0, 1, GL_LIGHTING_BIT, GL_SMOOTH, 0, 0, 0);
    s_line_width = add(K_FLOAT, GL_LINE_WIDTH, 0, 1, GL_LINE_BIT, 1, 0, 0, 0);
    s_point_size = add(K_FLOAT, GL_POINT_SIZE, 0, 1, GL_POINT_BIT, 1, 0, 0, 0);
    s_matrix_mode = add(K_INT, GL_MATRIX_MODE, 0, 1, GL_TRANSFORM_BIT, GL_MODELVIEW, 0, 0, 0);
    s_alpha_func = add(K_INT, GL_ALPHA_TEST_FUNC, 0, 1, GL_COLOR_BUFFER_BIT, GL_ALWAYS, 0, 0, 0);
    s_alpha_ref = add(K_FLOAT, GL_ALPHA_TEST_REF, 0, 1, GL_COLOR_BUFFER_BIT, 0, 0, 0, 0);
    s_stencil_func = add(K_INT, GL_STENCIL_FUNC, 0, 1, GL_STENCIL_BUFFER_BIT, GL_ALWAYS, 0, 0, 0);
    for (int i = 0; i < NCAPS; i++)
        add(K_ENABLE, caps[i].cap, 0, 1, GL_ENABLE_BIT | caps[i].group, caps[i].on, 0, 0, 0);
    for (int i = 0; i < NLIGHTS; i++)
        add(K_ENABLE, GL_LIGHT0 + (GLenum)i, 0, 1, GL_ENABLE_BIT | GL_LIGHTING_BIT, 0, 0, 0, 0);
    for (int i = 0; i < NPLANES; i++)
        add(K_ENABLE, GL_CLIP_PLANE0 + (GLenum)i, 0, 1, GL_ENABLE_BIT | GL_TRANSFORM_BIT, 0, 0, 0, 0);
    for (int i = 0; i < NLIGHTS; i++) {
        GLenum l = GL_LIGHT0 + (GLenum)i;
        double c = i == 0 ? 1 : 0; /* LIGHT0's diffuse and specular are white */
        add(K_LIGHT, GL_AMBIENT, l, 4, GL_LIGHTING_BIT, 0, 0, 0, 1);
        add(K_LIGHT, GL_DIFFUSE, l, 4, GL_LIGHTING_BIT, c, c, c, 1);
        add(K_LIGHT, GL_SPECULAR, l, 4, GL_LIGHTING_BIT, c, c, c, 1);
        add(K_LIGHT, GL_SPOT_EXPONENT, l, 1, GL_LIGHTING_BIT, 0, 0, 0, 0);
        add(K_LIGHT, GL_SPOT_CUTOFF, l, 1, GL_LIGHTING_BIT, 180, 0, 0, 0);
        add(K_LIGHT, GL_CONSTANT_ATTENUATION, l, 1, GL_LIGHTING_BIT, 1, 0, 0, 0);
        add(K_LIGHT, GL_LINEAR_ATTENUATION, l, 1, GL_LIGHTING_BIT, 0, 0, 0, 0);
        add(K_LIGHT, GL_QUADRATIC_ATTENUATION, l, 1, GL_LIGHTING_BIT, 0, 0, 0, 0);
    }
    for (int f = 0; f < 2; f++) {
        GLenum face = f ? GL_BACK : GL_FRONT;
        add(K_MATERIAL, GL_AMBIENT, face, 4, GL_LIGHTING_BIT, 0.2, 0.2, 0.2, 1);
        add(K_MATERIAL, GL_DIFFUSE, face, 4, GL_LIGHTING_BIT, 0.8, 0.8, 0.8, 1);
        add(K_MATERIAL, GL_SPECULAR, face, 4, GL_LIGHTING_BIT, 0, 0, 0, 1);
        add(K_MATERIAL, GL_EMISSION, face, 4, GL_LIGHTING_BIT, 0, 0, 0, 1);
        add(K_MATERIAL, GL_SHININESS, face, 1, GL_LIGHTING_BIT, 0, 0, 0, 0);
    }
}

static int slot_find(enum kind kind, GLenum target, GLenum pname)
{
    for (int i = 0; i < nslots; i++)
        if (slots[i].kind == kind && slots[i].pname == pname && slots[i].target == target)
            return i;
    return -1;
}

/* ---- one model per context ---- */

struct values {
    double v[MAX_SLOTS][4];
    unsigned char known[MAX_SLOTS]; /* 0: learn it from the library at the next check */
    unsigned char near[MAX_SLOTS];  /* set through an integer colour: compare within 1e-6 */
};
struct frame { GLbitfield mask; int known; struct values saved; };
struct model {
    OSMesaContext ctx;
    struct values now;
    int inside;      /* between Begin and End */
    GLenum compiling; /* 0, GL_COMPILE or GL_COMPILE_AND_EXECUTE */
    int lost;        /* a list was replayed: the modes and the stack are learned again */
    int depth, max_depth, max_lights;
    struct frame *stack;
    int cursor;      /* the next slot of the round of checks */
};

#define MAX_MODELS 16
static struct model *models[MAX_MODELS];
static const char *current_call = "?";
static char current_args[96]; /* the modelled call's arguments, for the message */
static long calls_checked;

static void model_defaults(struct values *v)
{
    for (int i = 0; i < nslots; i++) {
        memcpy(v->v[i], slots[i].def, sizeof v->v[i]);
        v->known[i] = 1;
        v->near[i] = 0;
    }
}

static void model_add(OSMesaContext ctx)
{
    slots_init();
    for (int i = 0; i < MAX_MODELS; i++)
        if (!models[i]) {
            struct model *m = calloc(1, sizeof *m);
            if (!m)
                abort();
            m->ctx = ctx;
            model_defaults(&m->now);
            models[i] = m;
            return;
        }
}

static void model_remove(OSMesaContext ctx)
{
    for (int i = 0; i < MAX_MODELS; i++)
        if (models[i] && models[i]->ctx == ctx) {
            free(models[i]->stack);
            free(models[i]);
            models[i] = NULL;
        }
}

static unsigned read_error(void);
static void relearn(struct model *m);

/* The limits, at the context's first use (they are the implementation's:
 * at least 16 and 8). Inside Begin/End they cannot be asked; what came
 * before is then learned. */
static int first_use(struct model *m)
{
    GLint max = -1, lights = -1;
    glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
    if (max == -1) { /* not written: between Begin and End, where glGetError may not be called either */
        m->inside = m->lost = 1;
        return 0;
    }
    read_error();
    glGetIntegerv(GL_MAX_LIGHTS, &lights);
    if (max < 16 || max > 4096 || lights < NLIGHTS) {
        fprintf(stderr, "shadow: GL_MAX_ATTRIB_STACK_DEPTH %d, GL_MAX_LIGHTS %d: below the minimums\n", max, lights);
        abort();
    }
    m->max_depth = max;
    m->max_lights = lights;
    m->stack = calloc((size_t)max, sizeof *m->stack);
    if (!m->stack)
        abort();
    return 1;
}

/* the current context's model, or NULL: no check without one */
static struct model *model_current(void)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    if (!c)
        return NULL;
    for (int i = 0; i < MAX_MODELS; i++)
        if (models[i] && models[i]->ctx == c) {
            struct model *m = models[i];
            if (!m->stack && !first_use(m))
                return NULL;
            return m;
        }
    return NULL;
}

/* ---- errors ---- */

#define E_NONE 1u
#define E_ENUM 2u
#define E_VALUE 4u
#define E_OP 8u
#define E_OVERFLOW 16u
#define E_UNDERFLOW 32u
#define E_MEMORY 64u
#define E_FRAMEBUFFER 128u /* INVALID_FRAMEBUFFER_OPERATION (EXT_framebuffer_object) */
#define E_ANY 255u

static void fail(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
static void fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "shadow: after %s%s (call %ld): ", current_call, current_args, calls_checked);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    GLint index = -1, mode = 0, depth = -1;
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &mode);
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    fprintf(stderr, "\nshadow: the library's list %d, mode 0x%x, attribute stack depth %d (0x%x)\n", index, mode, depth,
            glGetError());
    abort(); /* a crash, so that libFuzzer keeps the input */
}

static unsigned error_bit(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return E_NONE;
    case GL_INVALID_ENUM: return E_ENUM;
    case GL_INVALID_VALUE: return E_VALUE;
    case GL_INVALID_OPERATION: return E_OP;
    case GL_STACK_OVERFLOW: return E_OVERFLOW;
    case GL_STACK_UNDERFLOW: return E_UNDERFLOW;
    case GL_OUT_OF_MEMORY: return E_MEMORY;
    case GL_INVALID_FRAMEBUFFER_OPERATION: return E_FRAMEBUFFER;
    default: fail("glGetError returned 0x%x, which is not a GL error", e);
    }
}

/* the error flag, which must hold a GL error */
static unsigned read_error(void) { return error_bit(glGetError()); }

/* ---- comparing and learning ---- */

static const char *kind_name(enum kind k)
{
    static const char *n[] = { "glGetIntegerv", "glGetFloatv", "glIsEnabled", "glGetLightfv", "glGetMaterialfv" };
    return n[k];
}

static void get(int i, double out[4])
{
    const struct slot *s = &slots[i];
    GLfloat f[4] = { 0 };
    GLint n[4] = { 0 };
    switch (s->kind) {
    case K_INT: glGetIntegerv(s->pname, n); for (int k = 0; k < 4; k++) out[k] = n[k]; return;
    case K_ENABLE: out[0] = glIsEnabled(s->pname); return;
    case K_FLOAT: glGetFloatv(s->pname, f); break;
    case K_LIGHT: glGetLightfv(s->target, s->pname, f); break;
    case K_MATERIAL: glGetMaterialfv(s->target, s->pname, f); break;
    }
    for (int k = 0; k < 4; k++) out[k] = f[k];
}

/* Is v a value slot i can hold (its valid range, table 6.x)? */
static int in_range(int i, const double *v)
{
    const struct slot *s = &slots[i];
    switch (s->kind) {
    case K_ENABLE: return v[0] == 0 || v[0] == 1;
    case K_INT:
        if (i == s_depth_mask) return v[0] == 0 || v[0] == 1;
        if (i == s_cull) return v[0] == GL_FRONT || v[0] == GL_BACK || v[0] == GL_FRONT_AND_BACK;
        if (i == s_front) return v[0] == GL_CW || v[0] == GL_CCW;
        if (i == s_shade) return v[0] == GL_FLAT || v[0] == GL_SMOOTH;
        if (i == s_matrix_mode) return v[0] == GL_MODELVIEW || v[0] == GL_PROJECTION || v[0] == GL_TEXTURE || v[0] == GL_COLOR;
        return v[0] >= GL_NEVER && v[0] <= GL_ALWAYS; /* the comparison functions */
    case K_FLOAT:
        if (i == s_line_width || i == s_point_size) return !(v[0] <= 0);
        for (int k = 0; k < s->n; k++)
            if (!(v[k] >= 0 && v[k] <= 1)) return 0; /* clamped colours and references */
        return 1;
    case K_LIGHT:
        if (s->pname == GL_SPOT_EXPONENT) return !(v[0] < 0 || v[0] > 128);
        if (s->pname == GL_SPOT_CUTOFF) return isnan(v[0]) || (v[0] >= 0 && v[0] <= 90) || v[0] == 180;
        if (s->n == 1) return !(v[0] < 0);
        return 1;
    case K_MATERIAL: return s->pname != GL_SHININESS || !(v[0] < 0 || v[0] > 128);
    }
    return 1;
}

static int same(double a, double b, int near)
{
    if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
    return near ? fabs(a - b) <= 1e-6 : (float)a == (float)b;
}

/* Compare slot i with the library (or learn it): outside Begin/End only. */
static void check_slot(struct model *m, int i)
{
    const struct slot *s = &slots[i];
    double got[4] = { 0 };
    get(i, got);
    if (read_error() != E_NONE)
        fail("%s(0x%x, 0x%x) raised an error outside glBegin/glEnd", kind_name(s->kind), s->target, s->pname);
    if (!m->now.known[i]) {
        if (!in_range(i, got))
            fail("%s(0x%x, 0x%x) gives (%g, %g, %g, %g), outside its valid range", kind_name(s->kind), s->target,
                 s->pname, got[0], got[1], got[2], got[3]);
        memcpy(m->now.v[i], got, sizeof got);
        m->now.known[i] = 1;
        m->now.near[i] = 0;
        return;
    }
    for (int k = 0; k < s->n; k++)
        if (!same(got[k], m->now.v[i][k], m->now.near[i]))
            fail("%s(0x%x, 0x%x) gives (%.9g, %.9g, %.9g, %.9g), the model (%.9g, %.9g, %.9g, %.9g)",
                 kind_name(s->kind), s->target, s->pname, got[0], got[1], got[2], got[3], m->now.v[i][0],
                 m->now.v[i][1], m->now.v[i][2], m->now.v[i][3]);
}

static void check_all(struct model *m)
{
    for (int i = 0; i < nslots; i++) check_slot(m, i);
}

static void forget_all(struct values *v) { memset(v->known, 0, sizeof v->known); }

static void forget_materials(struct model *m)
{
    for (int i = 0; i < nslots; i++)
        if (slots[i].kind == K_MATERIAL) m->now.known[i] = 0;
}

static int enabled(struct model *m, GLenum cap)
{
    int i = slot_find(K_ENABLE, 0, cap);
    return !m->now.known[i] || m->now.v[i][0] != 0;
}

/* After a list's replay: the modes, the stack depth and every value are
 * learned from the library when next outside Begin/End. */
static void relearn(struct model *m)
{
    GLint depth = -1, index = -1, mode = 0;
    if (!m->stack && !first_use(m))
        return;
    glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &depth);
    if (depth == -1) { /* not written: between Begin and End (2.6.3), where the flag cannot be read */
        m->inside = 1;
        return;
    }
    read_error();
    glGetIntegerv(GL_LIST_INDEX, &index);
    glGetIntegerv(GL_LIST_MODE, &mode);
    if (read_error() != E_NONE || depth < 0 || depth > m->max_depth)
        fail("the attribute stack depth %d is outside [0, %d]", depth, m->max_depth);
    m->inside = 0;
    m->compiling = index ? (GLenum)mode : 0;
    m->depth = depth;
    for (int i = 0; i < depth; i++) m->stack[i].known = 0;
    forget_all(&m->now);
    m->lost = 0;
}

/* ---- the changes a setter makes ---- */

struct change {
    int n;
    int slot[16];
    double v[16][4];
    unsigned char how[16]; /* 0 exactly, 1 within 1e-6, 2 unknown: learned */
};

static void change(struct change *c, int slot, const double *v, int how)
{
    if (slot < 0) return;
    if (c->n == 16) abort();
    c->slot[c->n] = slot;
    for (int k = 0; k < 4; k++) c->v[c->n][k] = v ? v[k] : 0;
    c->how[c->n++] = (unsigned char)how;
}

/* Before a modelled call: the flag left by the calls before it. */
static struct model *before(const char *name)
{
    struct model *m = model_current();
    current_call = name;
    current_args[0] = 0;
    calls_checked++;
    if (m && m->lost)
        relearn(m);
    if (m && !m->inside) /* 2.6.3: glGetError is not allowed between Begin and End */
        read_error();
    return m;
}

/* After a setter: `allowed` are the errors the specification allows for
 * its arguments outside Begin/End; `in_begin` says it may be called
 * between Begin and End (2.6.3); c is what it sets when it raises none. */
static void after_setter(struct model *m, unsigned allowed, int in_begin, struct change *c)
{
    if (m->lost) { /* nothing is predicted; what it may set is learned */
        for (int i = 0; i < c->n; i++) m->now.known[c->slot[i]] = 0;
        return;
    }
    if (m->inside) {
        /* The flag cannot be read here (2.6.3): a setter that may not be
         * called here is ignored; a material is set if its arguments are
         * valid, and learned if they may be. */
        if (!in_begin || !(allowed & E_NONE))
            return;
        for (int i = 0; i < c->n; i++) {
            int s = c->slot[i];
            memcpy(m->now.v[s], c->v[i], sizeof c->v[i]);
            m->now.known[s] = allowed == E_NONE && c->how[i] != 2;
            m->now.near[s] = c->how[i] == 1;
        }
        return;
    }
    unsigned e = read_error();
    if (getenv("SHADOW_TRACE"))
        fprintf(stderr, "shadow: %ld %s%s: error bit 0x%x, allowed 0x%x, compiling 0x%x\n", calls_checked, current_call,
                current_args, e, allowed, m->compiling);
    if (m->compiling == GL_COMPILE) {
        /* 5.4: recorded, not executed: the state is unchanged (the errors are the replay's) */
        for (int i = 0; i < c->n; i++) check_slot(m, c->slot[i]);
        return;
    }
    if (!(e & allowed))
        fail("it raised error bit 0x%x, the specification allows only 0x%x (1 none, 2 enum, 4 value, 8 operation)", e,
             allowed);
    if (e == E_NONE)
        for (int i = 0; i < c->n; i++) {
            int s = c->slot[i];
            memcpy(m->now.v[s], c->v[i], sizeof c->v[i]);
            m->now.known[s] = c->how[i] != 2;
            m->now.near[s] = c->how[i] == 1;
        }
    for (int i = 0; i < c->n; i++) check_slot(m, c->slot[i]);
}

static double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }
static int is_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

/* ---- the wrapped entry points (-Wl,--wrap=NAME: shadow.h) ---- */

#define REAL(ret, name, params) ret __real_##name params; ret __wrap_##name params;
REAL(void, glClearColor, (GLclampf, GLclampf, GLclampf, GLclampf))
REAL(void, glDepthFunc, (GLenum))
REAL(void, glDepthMask, (GLboolean))
REAL(void, glCullFace, (GLenum))
REAL(void, glFrontFace, (GLenum))
REAL(void, glShadeModel, (GLenum))
REAL(void, glLineWidth, (GLfloat))
REAL(void, glPointSize, (GLfloat))
REAL(void, glMatrixMode, (GLenum))
REAL(void, glAlphaFunc, (GLenum, GLclampf))
REAL(void, glStencilFunc, (GLenum, GLint, GLuint))
REAL(void, glEnable, (GLenum))
REAL(void, glDisable, (GLenum))
REAL(void, glLightf, (GLenum, GLenum, GLfloat))
REAL(void, glLighti, (GLenum, GLenum, GLint))
REAL(void, glLightfv, (GLenum, GLenum, const GLfloat *))
REAL(void, glLightiv, (GLenum, GLenum, const GLint *))
REAL(void, glMaterialf, (GLenum, GLenum, GLfloat))
REAL(void, glMateriali, (GLenum, GLenum, GLint))
REAL(void, glMaterialfv, (GLenum, GLenum, const GLfloat *))
REAL(void, glMaterialiv, (GLenum, GLenum, const GLint *))
REAL(void, glPushAttrib, (GLbitfield))
REAL(void, glPopAttrib, (void))
REAL(void, glBegin, (GLenum))
REAL(void, glEnd, (void))
REAL(void, glNewList, (GLuint, GLenum))
REAL(void, glEndList, (void))
REAL(void, glCallList, (GLuint))
REAL(void, glCallLists, (GLsizei, GLenum, const GLvoid *))
REAL(OSMesaContext, OSMesaCreateContext, (GLenum, OSMesaContext))
REAL(OSMesaContext, OSMesaCreateContextExt, (GLenum, GLint, GLint, GLint, OSMesaContext))
REAL(OSMesaContext, OSMesaCreateContextAttribs, (const int *, OSMesaContext))
REAL(void, OSMesaDestroyContext, (OSMesaContext))

static void set_enum(int slot, GLenum value, int valid, const char *name, void (*real)(GLenum))
{
    struct model *m = before(name);
    snprintf(current_args, sizeof current_args, "(0x%x)", value);
    real(value);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { value };
    change(&c, slot, v, 0);
    after_setter(m, valid ? E_NONE : E_ENUM, 0, &c);
}
void __wrap_glDepthFunc(GLenum f) { set_enum(s_depth_func, f, is_func(f), "glDepthFunc", __real_glDepthFunc); }
void __wrap_glCullFace(GLenum f)
{
    set_enum(s_cull, f, f == GL_FRONT || f == GL_BACK || f == GL_FRONT_AND_BACK, "glCullFace", __real_glCullFace);
}
void __wrap_glFrontFace(GLenum f) { set_enum(s_front, f, f == GL_CW || f == GL_CCW, "glFrontFace", __real_glFrontFace); }
void __wrap_glShadeModel(GLenum f) { set_enum(s_shade, f, f == GL_FLAT || f == GL_SMOOTH, "glShadeModel", __real_glShadeModel); }

void __wrap_glMatrixMode(GLenum f)
{
    struct model *m = before("glMatrixMode");
    __real_glMatrixMode(f);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { f };
    change(&c, s_matrix_mode, v, 0);
    /* GL_COLOR is the imaging subset's, which an implementation may lack */
    unsigned allowed = f == GL_MODELVIEW || f == GL_PROJECTION || f == GL_TEXTURE ? E_NONE
                       : f == GL_COLOR ? E_NONE | E_ENUM : E_ENUM;
    after_setter(m, allowed, 0, &c);
}

void __wrap_glDepthMask(GLboolean flag)
{
    struct model *m = before("glDepthMask");
    __real_glDepthMask(flag);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { flag ? 1 : 0 };
    change(&c, s_depth_mask, v, 0);
    after_setter(m, E_NONE, 0, &c);
}

void __wrap_glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    struct model *m = before("glClearColor");
    __real_glClearColor(r, g, b, a);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { clamp01(r), clamp01(g), clamp01(b), clamp01(a) };
    /* a NaN has no clamped value (2.1.1): learned, in range */
    change(&c, s_clear_color, v, isnan(r) || isnan(g) || isnan(b) || isnan(a) ? 2 : 0);
    after_setter(m, E_NONE, 0, &c);
}

static void set_width(int slot, GLfloat w, const char *name, void (*real)(GLfloat))
{
    struct model *m = before(name);
    snprintf(current_args, sizeof current_args, "(%g)", w);
    real(w);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { w };
    change(&c, slot, v, isnan(w) ? 2 : 0);
    /* 3.3, 3.4: a width or size not above zero is an error; NaN is neither */
    after_setter(m, isnan(w) ? E_NONE | E_VALUE : w <= 0 ? E_VALUE : E_NONE, 0, &c);
}
void __wrap_glLineWidth(GLfloat w) { set_width(s_line_width, w, "glLineWidth", __real_glLineWidth); }
void __wrap_glPointSize(GLfloat w) { set_width(s_point_size, w, "glPointSize", __real_glPointSize); }

void __wrap_glAlphaFunc(GLenum f, GLclampf ref)
{
    struct model *m = before("glAlphaFunc");
    __real_glAlphaFunc(f, ref);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { f }, r[4] = { clamp01(ref) };
    change(&c, s_alpha_func, v, 0);
    change(&c, s_alpha_ref, r, isnan(ref) ? 2 : 0);
    after_setter(m, is_func(f) ? E_NONE : E_ENUM, 0, &c);
}

void __wrap_glStencilFunc(GLenum f, GLint ref, GLuint mask)
{
    struct model *m = before("glStencilFunc");
    __real_glStencilFunc(f, ref, mask);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { f };
    change(&c, s_stencil_func, v, 0);
    after_setter(m, is_func(f) ? E_NONE : E_ENUM, 0, &c);
}

/* glEnable and glDisable: the capabilities modelled are checked; the
 * other GL 1.4 ones and an extension's are not modelled (either answer). */
static void set_cap(GLenum cap, int on, const char *name, void (*real)(GLenum))
{
    struct model *m = before(name);
    snprintf(current_args, sizeof current_args, "(0x%x)", cap);
    real(cap);
    if (!m) return;
    struct change c = { 0 };
    double v[4] = { on };
    int slot = slot_find(K_ENABLE, 0, cap);
    change(&c, slot, v, 0);
    int known = slot >= 0;
    for (size_t i = 0; i < sizeof other_caps / sizeof other_caps[0]; i++)
        known |= cap == other_caps[i];
    int was = enabled(m, GL_COLOR_MATERIAL);
    /* any other: an extension's, or not a capability */
    after_setter(m, known ? E_NONE : E_NONE | E_ENUM, 0, &c);
    if (cap == GL_COLOR_MATERIAL && (was || on)) /* 2.14.3: the material follows the colour */
        forget_materials(m);
}
void __wrap_glEnable(GLenum cap) { set_cap(cap, 1, "glEnable", __real_glEnable); }
void __wrap_glDisable(GLenum cap) { set_cap(cap, 0, "glDisable", __real_glDisable); }

/* lights: 2.14.1 and table 2.10 */
static int light_param(GLenum p, int vector)
{
    switch (p) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return vector ? 4 : 0;
    case GL_SPOT_DIRECTION: return vector ? 3 : 0;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
    }
}
/* v: the values as given; from_int: they were integers, and colours are
 * mapped (table 2.6). GL_POSITION and GL_SPOT_DIRECTION are checked for
 * their errors only: the modelview matrix transforms them. */
static void set_light(GLenum light, GLenum p, const double *v, int vector, int from_int)
{
    struct model *m = model_current();
    if (!m) return;
    struct change c = { 0 };
    unsigned allowed = E_NONE;
    int n = light_param(p, vector);
    snprintf(current_args, sizeof current_args, "(0x%x, 0x%x, %g...)", light, p, v ? v[0] : 0.0);
    if (!v) {
        allowed = E_ANY; /* NULL: not the specification's to say */
        change(&c, slot_find(K_LIGHT, light, p), NULL, 2);
    } else if (!(light >= GL_LIGHT0 && light < GL_LIGHT0 + NLIGHTS)) {
        /* past the implementation's lights; those it has past 8 are not modelled */
        allowed = light >= GL_LIGHT0 && light < GL_LIGHT0 + (GLenum)m->max_lights ? E_ANY : E_ENUM;
    } else if (!n) {
        allowed = E_ENUM;
    } else {
        double w[4] = { v[0], n > 1 ? v[1] : 0, n > 2 ? v[2] : 0, n > 3 ? v[3] : 0 };
        int nan = isnan(w[0]) || isnan(w[1]) || isnan(w[2]) || isnan(w[3]);
        if (p == GL_SPOT_EXPONENT && (w[0] < 0 || w[0] > 128)) allowed = E_VALUE;
        if (p == GL_SPOT_CUTOFF && (w[0] < 0 || (w[0] > 90 && w[0] != 180))) allowed = E_VALUE;
        if (n == 1 && p != GL_SPOT_EXPONENT && p != GL_SPOT_CUTOFF && w[0] < 0) allowed = E_VALUE;
        if (nan) allowed |= E_NONE | E_VALUE;
        int colour = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR;
        if (from_int && colour)
            for (int k = 0; k < 4; k++) w[k] = (2 * w[k] + 1) / 4294967295.0;
        change(&c, slot_find(K_LIGHT, light, p), w, nan ? 2 : from_int && colour ? 1 : 0);
    }
    after_setter(m, allowed, 0, &c);
}
void __wrap_glLightf(GLenum l, GLenum p, GLfloat x)
{
    before("glLightf");
    __real_glLightf(l, p, x);
    double v[4] = { x };
    set_light(l, p, v, 0, 0);
}
void __wrap_glLighti(GLenum l, GLenum p, GLint x)
{
    before("glLighti");
    __real_glLighti(l, p, x);
    double v[4] = { (GLfloat)x };
    set_light(l, p, v, 0, 0);
}
void __wrap_glLightfv(GLenum l, GLenum p, const GLfloat *x)
{
    before("glLightfv");
    int n = light_param(p, 1);
    double v[4] = { 0 };
    for (int k = 0; x && k < n; k++) v[k] = x[k];
    __real_glLightfv(l, p, x);
    set_light(l, p, x ? v : NULL, 1, 0);
}
void __wrap_glLightiv(GLenum l, GLenum p, const GLint *x)
{
    before("glLightiv");
    int n = light_param(p, 1);
    double v[4] = { 0 };
    int colour = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR;
    for (int k = 0; x && k < n; k++) v[k] = colour ? (double)x[k] : (double)(GLfloat)x[k];
    __real_glLightiv(l, p, x);
    set_light(l, p, x ? v : NULL, 1, 1);
}

/* materials: 2.14.2; allowed between Begin and End */
static void set_material(GLenum face, GLenum p, const double *v, int vector, int from_int)
{
    struct model *m = model_current();
    if (!m) return;
    struct change c = { 0 };
    unsigned allowed = E_NONE;
    snprintf(current_args, sizeof current_args, "(0x%x, 0x%x, %g...)", face, p, v ? v[0] : 0.0);
    int colour = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION || p == GL_AMBIENT_AND_DIFFUSE;
    int faces = face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
    if (!v) {
        allowed = E_ANY; /* NULL: not the specification's to say */
    } else if (!faces || !(p == GL_SHININESS || (vector && (colour || p == GL_COLOR_INDEXES)))) {
        allowed = E_ENUM;
    } else if (p != GL_COLOR_INDEXES) {
        double w[4] = { v[0], v[1], v[2], v[3] };
        if (p == GL_SHININESS) w[1] = w[2] = w[3] = 0;
        int nan = isnan(w[0]) || isnan(w[1]) || isnan(w[2]) || isnan(w[3]);
        if (p == GL_SHININESS && (w[0] < 0 || w[0] > 128)) allowed = E_VALUE;
        if (nan) allowed |= E_NONE | E_VALUE;
        if (from_int && colour)
            for (int k = 0; k < 4; k++) w[k] = (2 * w[k] + 1) / 4294967295.0;
        int how = nan ? 2 : from_int && colour ? 1 : 0;
        if (colour && enabled(m, GL_COLOR_MATERIAL))
            how = 2; /* 2.14.3 leaves open whether it sets what the colour tracks */
        for (int f = 0; f < 2; f++) {
            GLenum one = f ? GL_BACK : GL_FRONT;
            if (face != GL_FRONT_AND_BACK && face != one) continue;
            if (p == GL_AMBIENT_AND_DIFFUSE) {
                change(&c, slot_find(K_MATERIAL, one, GL_AMBIENT), w, how);
                change(&c, slot_find(K_MATERIAL, one, GL_DIFFUSE), w, how);
            } else {
                change(&c, slot_find(K_MATERIAL, one, p), w, how);
            }
        }
    }
    if (!v) /* what a NULL vector sets is unknown */
        for (int f = 0; f < 2; f++)
            for (size_t k = 0; k < sizeof material_params / sizeof material_params[0]; k++)
                change(&c, slot_find(K_MATERIAL, f ? GL_BACK : GL_FRONT, material_params[k]), NULL, 2);
    after_setter(m, allowed, 1, &c);
}
void __wrap_glMaterialf(GLenum face, GLenum p, GLfloat x)
{
    before("glMaterialf");
    __real_glMaterialf(face, p, x);
    double v[4] = { x };
    set_material(face, p, v, 0, 0);
}
void __wrap_glMateriali(GLenum face, GLenum p, GLint x)
{
    before("glMateriali");
    __real_glMateriali(face, p, x);
    double v[4] = { (GLfloat)x };
    set_material(face, p, v, 0, 0);
}
static int material_count(GLenum p)
{
    return p == GL_SHININESS ? 1 : p == GL_COLOR_INDEXES ? 3
         : p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION || p == GL_AMBIENT_AND_DIFFUSE ? 4 : 0;
}
void __wrap_glMaterialfv(GLenum face, GLenum p, const GLfloat *x)
{
    before("glMaterialfv");
    double v[4] = { 0 };
    for (int k = 0; x && k < material_count(p); k++) v[k] = x[k];
    __real_glMaterialfv(face, p, x);
    set_material(face, p, x ? v : NULL, 1, 0);
}
void __wrap_glMaterialiv(GLenum face, GLenum p, const GLint *x)
{
    before("glMaterialiv");
    double v[4] = { 0 };
    for (int k = 0; x && k < material_count(p); k++) v[k] = p == GL_SHININESS ? (double)(GLfloat)x[k] : x[k];
    __real_glMaterialiv(face, p, x);
    set_material(face, p, x ? v : NULL, 1, 1);
}

/* 6.1.11: the attribute stack */
void __wrap_glPushAttrib(GLbitfield mask)
{
    struct model *m = before("glPushAttrib");
    __real_glPushAttrib(mask);
    if (!m || m->lost || m->inside) return; /* inside: an error, ignored */
    unsigned e = read_error();
    if (m->compiling == GL_COMPILE) return;
    unsigned allowed = m->depth == m->max_depth ? E_OVERFLOW : E_NONE | E_MEMORY;
    if (!(e & allowed))
        fail("it raised error bit 0x%x at depth %d of %d, the specification allows 0x%x", e, m->depth, m->max_depth, allowed);
    if (getenv("SHADOW_TRACE"))
        fprintf(stderr, "shadow: %ld glPushAttrib(0x%x): error bit 0x%x at depth %d\n", calls_checked, mask, e, m->depth);
    if (e == E_NONE) {
        struct frame *fr = &m->stack[m->depth++];
        fr->mask = mask;
        fr->known = 1;
        fr->saved = m->now;
    }
}
void __wrap_glPopAttrib(void)
{
    struct model *m = before("glPopAttrib");
    __real_glPopAttrib();
    if (!m || m->lost || m->inside) return; /* inside: an error, ignored */
    unsigned e = read_error();
    if (m->compiling == GL_COMPILE) return;
    unsigned allowed = m->depth == 0 ? E_UNDERFLOW : E_NONE;
    if (!(e & allowed))
        fail("it raised error bit 0x%x at depth %d, the specification allows 0x%x", e, m->depth, allowed);
    if (getenv("SHADOW_TRACE"))
        fprintf(stderr, "shadow: %ld glPopAttrib: error bit 0x%x at depth %d, mask 0x%x\n", calls_checked, e, m->depth,
                m->depth ? m->stack[m->depth - 1].mask : 0);
    if (e != E_NONE) return;
    int was = enabled(m, GL_COLOR_MATERIAL);
    struct frame *fr = &m->stack[--m->depth];
    for (int i = 0; i < nslots; i++)
        if (slots[i].groups & fr->mask) {
            memcpy(m->now.v[i], fr->saved.v[i], sizeof m->now.v[i]);
            m->now.known[i] = fr->known && fr->saved.known[i];
            m->now.near[i] = fr->saved.near[i];
        }
    if (was || enabled(m, GL_COLOR_MATERIAL))
        forget_materials(m);
    check_all(m);
}

/* 2.6.1 and 2.6.3: Begin and End */
void __wrap_glBegin(GLenum mode)
{
    struct model *m = before("glBegin");
    __real_glBegin(mode);
    if (!m || m->lost || m->inside) return; /* inside: an error, ignored */
    unsigned e = read_error();
    if (m->compiling == GL_COMPILE) return;
    unsigned allowed = mode <= GL_POLYGON ? E_NONE : E_ENUM;
    /* EXT_framebuffer_object: drawing to an incomplete framebuffer object
     * (the model learns completeness from the library's own answer) */
    if (allowed == E_NONE && e == E_FRAMEBUFFER &&
        glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        allowed = E_FRAMEBUFFER;
    if (!(e & allowed))
        fail("glBegin(0x%x) raised error bit 0x%x, the specification allows 0x%x", mode, e, allowed);
    if (e == E_NONE) m->inside = 1;
}
void __wrap_glEnd(void)
{
    struct model *m = before("glEnd");
    int inside = m && m->inside;
    __real_glEnd();
    if (!m || m->lost) return;
    if (inside && m->compiling != GL_COMPILE) {
        /* the flag holds the first error of the calls since glBegin */
        read_error();
        m->inside = 0;
        return;
    }
    unsigned e = read_error();
    if (m->compiling == GL_COMPILE) return;
    if (e != E_OP)
        fail("glEnd without glBegin raised error bit 0x%x, not INVALID_OPERATION", e);
}

/* 5.4: display lists */
void __wrap_glNewList(GLuint list, GLenum mode)
{
    struct model *m = before("glNewList");
    __real_glNewList(list, mode);
    if (!m || m->lost || m->inside) return; /* inside: an error, ignored */
    unsigned e = read_error();
    unsigned allowed = E_NONE;
    if (m->compiling) allowed = E_OP;
    else if (list == 0) allowed = E_VALUE;
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) allowed = (allowed & ~E_NONE) | E_ENUM;
    if (list == 0) allowed = (allowed & ~E_NONE) | E_VALUE;
    if (!(e & allowed))
        fail("glNewList(%u, 0x%x) raised error bit 0x%x, the specification allows 0x%x", list, mode, e, allowed);
    if (e == E_NONE) m->compiling = mode;
}
void __wrap_glEndList(void)
{
    struct model *m = before("glEndList");
    __real_glEndList();
    if (!m || m->lost || m->inside) return; /* inside: an error, ignored */
    unsigned e = read_error();
    unsigned allowed = !m->compiling ? E_OP : E_NONE;
    if (!(e & allowed))
        fail("glEndList raised error bit 0x%x, the specification allows 0x%x", e, allowed);
    if (e == E_NONE) m->compiling = 0;
}
static void replayed(struct model *m)
{
    if (m->compiling == GL_COMPILE && !m->inside) return; /* recorded only */
    m->lost = 1;
    relearn(m);
}
void __wrap_glCallList(GLuint list)
{
    struct model *m = before("glCallList");
    __real_glCallList(list);
    if (m) replayed(m);
}
void __wrap_glCallLists(GLsizei n, GLenum type, const GLvoid *lists)
{
    struct model *m = before("glCallLists");
    __real_glCallLists(n, type, lists);
    if (m) replayed(m);
}

/* contexts: each has its own model, from the defaults */
OSMesaContext __wrap_OSMesaCreateContext(GLenum format, OSMesaContext share)
{
    OSMesaContext c = __real_OSMesaCreateContext(format, share);
    if (c) model_add(c);
    return c;
}
OSMesaContext __wrap_OSMesaCreateContextExt(GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext share)
{
    OSMesaContext c = __real_OSMesaCreateContextExt(format, depth, stencil, accum, share);
    if (c) model_add(c);
    return c;
}
OSMesaContext __wrap_OSMesaCreateContextAttribs(const int *attribs, OSMesaContext share)
{
    OSMesaContext c = __real_OSMesaCreateContextAttribs(attribs, share);
    if (c) model_add(c);
    return c;
}
void __wrap_OSMesaDestroyContext(OSMesaContext c)
{
    struct model *m = model_current();
    if (m && m->lost)
        relearn(m);
    if (m && m->ctx == c && !m->inside && !m->lost) {
        current_call = "OSMesaDestroyContext";
        check_all(m); /* the whole model, once more, at the end of its life */
    }
    __real_OSMesaDestroyContext(c);
    model_remove(c);
}

/* ---- after every call ---- */

void shadow_after_call(const char *name)
{
    struct model *m = model_current();
    if (!m)
        return;
    current_call = name;
    current_args[0] = 0;
    calls_checked++;
    if (m->lost)
        relearn(m);
    if (m->inside || m->lost)
        return;
    read_error();
    /* the colour may have changed a material (2.14.3) */
    if (enabled(m, GL_COLOR_MATERIAL))
        forget_materials(m);
    /* a share of the model each call: every value is compared within
     * a few calls of any change, at little cost */
    for (int k = 0; k < 8; k++) {
        check_slot(m, m->cursor);
        m->cursor = (m->cursor + 1) % nslots;
    }
}

long shadow_checked(void) { return calls_checked; }
