/* diff_calls.c: the differential run of issue 8. Built twice, against
 * ilumina and against Mesa's libOSMesa (-DFZ_MESA); each build replays
 * the same pseudo-random sessions through the fuzz interpreter in its
 * careful mode (fuzz.h: only what a careful program passes, GL 1.4's
 * enums, no OSMesa calls), and after every call prints one line:
 *
 *   SESSION CALL NAME error=0xERR result=R state D D D ...
 *
 * ERR is glGetError's answer for that call, R its return value, and each
 * D a digest of one state query made after it (matrices, stacks, lists,
 * modes, enables, current values, array parameters, pixel store, light
 * and material values), with the errors those queries themselves raise
 * (inside glBegin/glEnd) cleared. The first line names the queries.
 * diff_compare.py compares the two outputs.
 *
 *   diff_calls SESSIONS SEED [VERBOSE_SESSION]
 *
 * With VERBOSE_SESSION, that session's digests carry the values
 * themselves, to see how a query differs. DIFF_STOP=SESSION:CALL ends the
 * run right after that call, so that the last call a tracer (ltrace -e)
 * shows is that one, with its arguments. */
#define GL_GLEXT_PROTOTYPES 1
#include "fuzz.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct run { long session, call, stop_session, stop_call; int verbose; };

/* The state queried after each call, each query by name: the same on
 * both implementations. */
#define Q(e) { e, #e }
struct query { GLenum e; const char *name; };
static const struct query ints[] = {
    Q(GL_MATRIX_MODE), Q(GL_MODELVIEW_STACK_DEPTH), Q(GL_PROJECTION_STACK_DEPTH), Q(GL_TEXTURE_STACK_DEPTH),
    Q(GL_ATTRIB_STACK_DEPTH), Q(GL_CLIENT_ATTRIB_STACK_DEPTH), Q(GL_LIST_INDEX), Q(GL_LIST_MODE),
    Q(GL_LIST_BASE), Q(GL_RENDER_MODE), Q(GL_SHADE_MODEL), Q(GL_FRONT_FACE), Q(GL_CULL_FACE_MODE),
    Q(GL_DEPTH_FUNC), Q(GL_BLEND_SRC), Q(GL_BLEND_DST), Q(GL_ALPHA_TEST_FUNC), Q(GL_STENCIL_FUNC),
    Q(GL_LOGIC_OP_MODE), Q(GL_DRAW_BUFFER), Q(GL_READ_BUFFER), Q(GL_TEXTURE_BINDING_1D),
    Q(GL_TEXTURE_BINDING_2D), Q(GL_TEXTURE_BINDING_3D), Q(GL_ACTIVE_TEXTURE), Q(GL_CLIENT_ACTIVE_TEXTURE),
    Q(GL_VERTEX_ARRAY_SIZE), Q(GL_VERTEX_ARRAY_TYPE), Q(GL_VERTEX_ARRAY_STRIDE), Q(GL_NORMAL_ARRAY_TYPE),
    Q(GL_NORMAL_ARRAY_STRIDE), Q(GL_COLOR_ARRAY_SIZE), Q(GL_COLOR_ARRAY_TYPE), Q(GL_COLOR_ARRAY_STRIDE),
    Q(GL_TEXTURE_COORD_ARRAY_SIZE), Q(GL_TEXTURE_COORD_ARRAY_STRIDE), Q(GL_UNPACK_ALIGNMENT),
    Q(GL_UNPACK_ROW_LENGTH), Q(GL_PACK_ALIGNMENT), Q(GL_PACK_ROW_LENGTH), Q(GL_COLOR_MATERIAL_FACE),
    Q(GL_COLOR_MATERIAL_PARAMETER), Q(GL_FOG_MODE), Q(GL_POLYGON_MODE), Q(GL_NAME_STACK_DEPTH),
    Q(GL_MAP1_GRID_SEGMENTS), Q(GL_LIGHT_MODEL_COLOR_CONTROL), Q(GL_PERSPECTIVE_CORRECTION_HINT),
    Q(GL_STENCIL_CLEAR_VALUE), Q(GL_VIEWPORT), Q(GL_SCISSOR_BOX), Q(GL_CURRENT_RASTER_POSITION_VALID),
};
static const struct query floats[] = {
    Q(GL_CURRENT_COLOR), Q(GL_CURRENT_NORMAL), Q(GL_CURRENT_TEXTURE_COORDS), Q(GL_POINT_SIZE),
    Q(GL_LINE_WIDTH), Q(GL_FOG_DENSITY), Q(GL_FOG_START), Q(GL_FOG_END), Q(GL_FOG_COLOR), Q(GL_DEPTH_RANGE),
    Q(GL_COLOR_CLEAR_VALUE), Q(GL_DEPTH_CLEAR_VALUE), Q(GL_LIGHT_MODEL_AMBIENT), Q(GL_ALPHA_TEST_REF),
    Q(GL_POLYGON_OFFSET_FACTOR), Q(GL_POLYGON_OFFSET_UNITS), Q(GL_ZOOM_X), Q(GL_ZOOM_Y),
    Q(GL_MODELVIEW_MATRIX), Q(GL_PROJECTION_MATRIX),
    /* 2.13: while the raster position is invalid, these are undefined */
    Q(GL_CURRENT_RASTER_POSITION), Q(GL_CURRENT_RASTER_COLOR),
};
static const struct query caps[] = {
    Q(GL_LIGHTING), Q(GL_LIGHT0), Q(GL_LIGHT7), Q(GL_DEPTH_TEST), Q(GL_CULL_FACE), Q(GL_TEXTURE_2D),
    Q(GL_BLEND), Q(GL_NORMALIZE), Q(GL_COLOR_MATERIAL), Q(GL_FOG), Q(GL_ALPHA_TEST), Q(GL_STENCIL_TEST),
    Q(GL_SCISSOR_TEST), Q(GL_CLIP_PLANE0), Q(GL_VERTEX_ARRAY), Q(GL_NORMAL_ARRAY), Q(GL_COLOR_ARRAY),
    Q(GL_TEXTURE_COORD_ARRAY), Q(GL_MAP1_VERTEX_3), Q(GL_AUTO_NORMAL),
};
#define NINTS (sizeof ints / sizeof ints[0])
#define NFLOATS (sizeof floats / sizeof floats[0])
#define NCAPS (sizeof caps / sizeof caps[0])

/* The state after a call: for each query, four hex digits of a digest of
 * its values (FNV-1a, folded), after a ~ when one of them is not finite,
 * so that the comparison can tell arithmetic the specification leaves
 * unspecified (2.1.1) from a real difference; in verbose mode, the
 * values themselves after a colon. */
struct out { char *s; size_t cap, n; int verbose; };
static void put(struct out *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (o->n < o->cap) {
        int k = vsnprintf(o->s + o->n, o->cap - o->n, fmt, ap);
        o->n = k < 0 ? o->cap : o->n + (size_t)k;
    }
    va_end(ap);
}
static void query(struct out *o, const double *v, int count)
{
    char text[512];
    size_t n = 0;
    int finite = 1;
    for (int k = 0; k < count && n < sizeof text; k++) {
        double x = v[k] == 0.0 ? 0.0 : v[k]; /* -0 and 0 are one value */
        finite &= x - x == 0.0;
        n += (size_t)snprintf(text + n, sizeof text - n, "%.4g,", x); /* ilumina's matrices are double, Mesa's float */
    }
    uint32_t h = 2166136261u;
    for (size_t i = 0; i < n && i < sizeof text; i++) h = (h ^ (unsigned char)text[i]) * 16777619u;
    put(o, " %s%04x", finite ? "" : "~", (unsigned)((h >> 16 ^ h) & 0xffff));
    if (o->verbose)
        put(o, ":%s", text);
}

static void state(struct out *o)
{
    double v[16];
    GLboolean valid = GL_FALSE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    for (size_t i = 0; i < NINTS; i++) {
        GLint x[4] = { -7, -7, -7, -7 };
        glGetIntegerv(ints[i].e, x);
        for (int k = 0; k < 4; k++) v[k] = x[k];
        query(o, v, 4);
    }
    for (size_t i = 0; i < NFLOATS; i++) {
        GLfloat x[16];
        for (int k = 0; k < 16; k++) x[k] = -7.0f;
        int undefined = !valid && (floats[i].e == GL_CURRENT_RASTER_POSITION || floats[i].e == GL_CURRENT_RASTER_COLOR);
        if (!undefined)
            glGetFloatv(floats[i].e, x);
        for (int k = 0; k < 16; k++) v[k] = x[k];
        query(o, v, 16);
    }
    for (size_t i = 0; i < NCAPS; i++) {
        v[0] = glIsEnabled(caps[i].e);
        query(o, v, 1);
    }
    /* each unit's current coordinates, not only the active one's; not
     * while a list is being made (glActiveTexture would go into it) */
    GLint active = 0, list = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_LIST_INDEX, &list);
    for (int u = 0; u < 2; u++) {
        GLfloat x[4] = { -7, -7, -7, -7 };
        if (!list) {
            glActiveTexture(GL_TEXTURE0 + (GLenum)u);
            glGetFloatv(GL_CURRENT_TEXTURE_COORDS, x);
        }
        for (int k = 0; k < 4; k++) v[k] = x[k];
        query(o, v, 4);
    }
    if (!list)
        glActiveTexture((GLenum)active);
    GLfloat x[4] = { -7, -7, -7, -7 };
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, x);
    for (int k = 0; k < 4; k++) v[k] = x[k];
    query(o, v, 4);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, x);
    v[0] = x[0];
    query(o, v, 1);
    while (glGetError() != GL_NO_ERROR) /* the queries' own errors (inside glBegin/glEnd) */
        ;
}

static void after(void *data, const char *name, long long result)
{
    struct run *r = data;
    if (r->session == r->stop_session && r->call == r->stop_call)
        exit(0); /* DIFF_STOP: the call just made is the last one a tracer sees */
    GLenum e = glGetError();
    static char s[65536];
    struct out o = { s, sizeof s, 0, r->verbose };
    state(&o);
    printf("%ld %ld %s error=0x%x result=%lld state%s\n", r->session, r->call++, name, e, result, s);
}

/* The first line names the queries, in the order of each line's digests. */
static void header(void)
{
    printf("# queries");
    for (size_t i = 0; i < NINTS; i++) printf(" %s", ints[i].name + 3);
    for (size_t i = 0; i < NFLOATS; i++) printf(" %s", floats[i].name + 3);
    for (size_t i = 0; i < NCAPS; i++) printf(" IsEnabled(%s)", caps[i].name + 3);
    printf(" CURRENT_TEXTURE_COORDS(0) CURRENT_TEXTURE_COORDS(1) LIGHT0_DIFFUSE FRONT_SHININESS\n");
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: diff_calls SESSIONS SEED [VERBOSE_SESSION]\n");
        return 2;
    }
    long sessions = atol(argv[1]), verbose = argc > 3 ? atol(argv[3]) : -1;
    uint64_t s = strtoull(argv[2], NULL, 10) * 0x9e3779b97f4a7c15ull + 1;
    static uint8_t data[4096];
    struct run r = { 0, 0, -1, -1, 0 };
    const char *stop = getenv("DIFF_STOP");
    if (stop && sscanf(stop, "%ld:%ld", &r.stop_session, &r.stop_call) != 2)
        r.stop_session = -1;
    struct fz_options o = { .safe = 1, .after = after, .data = &r, .max_calls = 400 };
    setvbuf(stdout, NULL, _IOLBF, 0); /* a crash leaves every line before it */
    header();
    for (long i = 0; i < sessions; i++) {
        size_t n = 64 + (size_t)(s >> 40) % (sizeof data - 64);
        for (size_t j = 0; j < n; j++) {
            s ^= s << 13; s ^= s >> 7; s ^= s << 17;
            data[j] = (uint8_t)(s >> 24);
        }
        r.session = i;
        r.call = 0;
        r.verbose = i == verbose;
        fz_run(data, n, &o);
    }
    return 0;
}
