/* lists.c: display lists (5.4). See lists.h for how they are kept. */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"
#include "vertex/batch.h"

#include <stdlib.h>
#include <string.h>

#define MAX_NESTING 64

/* ---- a list ---- */

/* One run of vertices: from glBegin (or the first vertex) to glEnd (or the
 * first command that is not a vertex attribute). */
struct il_geom {
    GLenum mode;
    unsigned char has_begin, has_end, sets_color;
    unsigned char whole_primitive;            /* from glRect, glDrawArrays, ...: all or nothing */
    size_t n, cap;
    float *obj[4], *attr[IL_ATTR_COUNT][4];   /* attribute k's components */
    size_t known_from[IL_ATTR_COUNT];         /* earlier vertices take the value current at replay */
    float last[IL_ATTR_COUNT][4];             /* the current values after the run */
    unsigned char sets[IL_ATTR_COUNT];
};

static const int attr_size[IL_ATTR_COUNT] = { 4, 3, 3, 4, 4, 1, 1 };
_Static_assert(IL_MAX_TEXTURE_UNITS == 2, "attr_size lists two texture units");

struct il_list {
    union il_arg *ops;          /* header .u = code | nargs << 16, then the arguments */
    size_t n, cap;
    void **owned;               /* blobs and geometry, freed with the list */
    size_t n_owned, cap_owned;
    struct il_named named;      /* the namespace's reference and each running glCallList's */
    /* compile-time state */
    struct il_geom *open;
    float cur[IL_ATTR_COUNT][4];
    unsigned char known[IL_ATTR_COUNT];
    int failed;                 /* an allocation failed: GL_OUT_OF_MEMORY at glEndList */
};

static void geom_free(struct il_geom *g);

/* A list, its geometry's arrays, and the blobs it owns. */
static void list_free(struct il_list *l)
{
    if (!l)
        return;
    for (size_t i = 0; i < l->n;) {
        GLuint h = l->ops[i].u;
        if ((h & 0xffff) == OP_GEOMETRY)
            geom_free(l->ops[i + 1].p);
        i += (h >> 16) + 1;
    }
    for (size_t i = 0; i < l->n_owned; i++)
        free(l->owned[i]);
    free(l->owned);
    free(l->ops);
    free(l);
}

static int own(struct il_list *l, void *p)
{
    if (l->n_owned == l->cap_owned) {
        size_t cap = l->cap_owned ? l->cap_owned * 2 : 16;
        void **q = realloc(l->owned, cap * sizeof *q);
        if (!q)
            return 0;
        l->owned = q;
        l->cap_owned = cap;
    }
    l->owned[l->n_owned++] = p;
    return 1;
}

void *list_alloc(struct il_context *ctx, size_t bytes)
{
    struct il_list *l = ctx->list_new;
    void *p = malloc(bytes ? bytes : 1);
    if (!p || !own(l, p)) {
        free(p);
        l->failed = 1;
        return NULL;
    }
    return p;
}

static void push_op(struct il_list *l, enum il_op_code code, int n, const union il_arg *args)
{
    if (l->n + (size_t)n + 1 > l->cap) {
        size_t cap = l->cap ? l->cap * 2 : 64;
        while (cap < l->n + (size_t)n + 1)
            cap *= 2;
        union il_arg *q = realloc(l->ops, cap * sizeof *q);
        if (!q) {
            l->failed = 1;
            return;
        }
        l->ops = q;
        l->cap = cap;
    }
    l->ops[l->n++].u = (GLuint)code | (GLuint)n << 16;
    for (int i = 0; i < n; i++)
        l->ops[l->n++] = args[i];
}

/* ---- the namespace ---- */

/* The lists are named in the share group's namespace (state/names.h); a
 * list runs outside its lock (its contents never change once installed),
 * holding a reference: a list deleted or replaced while it runs is freed
 * by its last glCallList. */
static struct il_names *list_names(const struct il_context *ctx) { return ctx->share->names[IL_NAMES_LISTS]; }

static void list_destroy(struct il_named *o) { list_free(IL_CONTAINER_OF(o, struct il_list, named)); }

const struct il_names_kind list_kind = { .free = list_destroy };

/* ---- compiling ---- */

static void close_geometry(struct il_list *l)
{
    l->open = NULL;
}

static int geom_grow(struct il_geom *g)
{
    size_t cap = g->cap ? g->cap * 2 : 64;
    for (int k = 0; k < 4; k++) {
        float *q = realloc(g->obj[k], cap * sizeof *q);
        if (!q) return 0;
        g->obj[k] = q;
    }
    for (int a = 0; a < IL_ATTR_COUNT; a++)
        for (int k = 0; k < attr_size[a]; k++) {
            float *q = realloc(g->attr[a][k], cap * sizeof *q);
            if (!q) return 0;
            g->attr[a][k] = q;
        }
    g->cap = cap;
    return 1;
}

static void geom_free(struct il_geom *g)
{
    for (int k = 0; k < 4; k++) free(g->obj[k]);
    for (int a = 0; a < IL_ATTR_COUNT; a++)
        for (int k = 0; k < 4; k++) free(g->attr[a][k]);
}

static struct il_geom *open_geometry(struct il_context *ctx, GLenum mode, int has_begin)
{
    struct il_list *l = ctx->list_new;
    struct il_geom *g = list_alloc(ctx, sizeof *g);
    if (!g)
        return NULL;
    memset(g, 0, sizeof *g);
    /* the arrays are freed by geom_free, through a destructor op below */
    g->mode = mode;
    g->has_begin = (unsigned char)has_begin;
    g->whole_primitive = ctx->whole_primitive;
    for (int a = 0; a < IL_ATTR_COUNT; a++)
        g->known_from[a] = l->known[a] ? 0 : (size_t)-1;
    union il_arg arg = { .p = g };
    push_op(l, OP_GEOMETRY, 1, &arg);
    l->open = g;
    return g;
}

int list_record_blob(struct il_context *ctx, enum il_op_code code, int n, union il_arg *args, int slot,
                     const void *data, size_t bytes)
{
    void *copy = data && bytes ? list_alloc(ctx, bytes) : NULL;
    if (copy)
        memcpy(copy, data, bytes);
    args[slot].p = copy;
    if (!data || !bytes || copy) /* else the list is failed: OUT_OF_MEMORY at glEndList */
        list_record(ctx, code, n, args);
    if (ctx->list_mode == GL_COMPILE)
        return 1;
    if (ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return 1;
    }
    return 0;
}

void list_record(struct il_context *ctx, enum il_op_code code, int n, const union il_arg *args)
{
    struct il_list *l = ctx->list_new;
    if (code == OP_BEGIN) { /* vertices given before it are a run of their own */
        close_geometry(l);
        open_geometry(ctx, args[0].e, 1);
        return;
    }
    if (code == OP_END && l->open) {
        l->open->has_end = 1;
        close_geometry(l);
        return;
    }
    /* anything else inside glBegin/glEnd ends the run of vertices: it runs
     * between them when the list is executed */
    close_geometry(l);
    push_op(l, code, n, args);
    if (code == OP_CALLLIST || code == OP_CALLLISTS || code == OP_POPATTRIB ||
        code == OP_EVALCOORD1 || code == OP_EVALCOORD2 || code == OP_EVALPOINT1 ||
        code == OP_EVALPOINT2 || code == OP_EVALMESH1 || code == OP_EVALMESH2)
        memset(l->known, 0, sizeof l->known); /* they may change the current values */
}

void list_attr(struct il_context *ctx, enum il_attr a, const float *v)
{
    struct il_list *l = ctx->list_new;
    memcpy(l->cur[a], v, (size_t)attr_size[a] * sizeof *v);
    l->known[a] = 1;
    struct il_geom *g = l->open;
    if (g) {
        g->sets[a] = 1;
        memcpy(g->last[a], v, (size_t)attr_size[a] * sizeof *v);
        if (a == IL_ATTR_COLOR)
            g->sets_color = 1;
        if (g->known_from[a] > g->n)
            g->known_from[a] = g->n;
        return;
    }
    static const enum il_op_code op[IL_ATTR_COUNT] = { OP_COLOR, OP_SECONDARYCOLOR, OP_NORMAL, OP_TEXCOORD,
                                                       OP_MULTITEXCOORD, OP_FOGCOORD, OP_EDGEFLAG };
    union il_arg args[5];
    int n = 0;
    if (a > IL_ATTR_TEXCOORD && a < IL_ATTR_FOG) /* glMultiTexCoord: the unit first */
        args[n++].e = GL_TEXTURE0 + (GLenum)(a - IL_ATTR_TEXCOORD);
    for (int k = 0; k < attr_size[a]; k++)
        args[n++].f = v[k];
    push_op(l, op[a], n, args);
}

void list_vertex(struct il_context *ctx, float x, float y, float z, float w)
{
    struct il_list *l = ctx->list_new;
    struct il_geom *g = l->open ? l->open : open_geometry(ctx, GL_POINTS, 0);
    if (!g)
        return;
    if (g->n == g->cap && !geom_grow(g)) {
        l->failed = 1;
        return;
    }
    size_t i = g->n++;
    g->obj[0][i] = x; g->obj[1][i] = y; g->obj[2][i] = z; g->obj[3][i] = w;
    for (int a = 0; a < IL_ATTR_COUNT; a++)
        for (int k = 0; k < attr_size[a]; k++)
            g->attr[a][k][i] = l->known[a] ? l->cur[a][k] : 0.0f;
}

/* ---- executing ---- */

/* A run's vertices into the batch, with the current values for the
 * attributes it gives only later (or never), and the current values it
 * leaves (inside glBegin/glEnd). */
static void geometry_vertices(struct il_context *ctx, const struct il_geom *g)
{
    struct il_current_group *cur = &ctx->s.current;
    if (ctx->in_begin && g->n) {
        int cm = ctx->s.lighting.color_material && g->sets_color;
        if (cm) {
            /* colour material tracks each colour: replay vertex by vertex */
            for (size_t i = 0; i < g->n; i++) {
                if (i >= g->known_from[IL_ATTR_COLOR])
                    glColor4f(g->attr[0][0][i], g->attr[0][1][i], g->attr[0][2][i], g->attr[0][3][i]);
                for (int a = 1; a < IL_ATTR_COUNT; a++)
                    if (i >= g->known_from[a]) {
                        float v[4];
                        for (int k = 0; k < attr_size[a]; k++) v[k] = g->attr[a][k][i];
                        current_attr_set(ctx, (enum il_attr)a, v);
                    }
                batch_add(ctx, g->obj[0][i], g->obj[1][i], g->obj[2][i], g->obj[3][i]);
            }
        } else {
            struct il_batch *b = ctx->batch;
            size_t s = batch_reserve(ctx, g->n);
            if (s != (size_t)-1) {
                for (int k = 0; k < 4; k++) memcpy(b->obj[k] + s, g->obj[k], g->n * sizeof(float));
                float *dst[IL_ATTR_COUNT][4] = {
                    { b->color[0], b->color[1], b->color[2], b->color[3] },
                    { b->secondary[0], b->secondary[1], b->secondary[2], NULL },
                    { b->normal[0], b->normal[1], b->normal[2], NULL },
                    { b->tex[0][0], b->tex[0][1], b->tex[0][2], b->tex[0][3] },
                    { b->tex[1][0], b->tex[1][1], b->tex[1][2], b->tex[1][3] },
                    { b->fogc, NULL, NULL, NULL },
                    { NULL, NULL, NULL, NULL },
                };
                const float *now[IL_ATTR_COUNT] = { cur->color, cur->secondary_color, cur->normal,
                                                    cur->texcoord[0], cur->texcoord[1], &cur->fog_coord, NULL };
                for (int a = 0; a < IL_ATTR_EDGE; a++) {
                    int unit = a - IL_ATTR_TEXCOORD;
                    if (((a == IL_ATTR_COLOR || a == IL_ATTR_SECONDARY) && !(b->reads & BATCH_READS_COLORS)) ||
                        (unit >= 0 && unit < IL_MAX_TEXTURE_UNITS && !batch_reads_tex(b, (unsigned)unit)))
                        continue; /* the draw does not read them (batch.h) */
                    size_t from = g->known_from[a] < g->n ? g->known_from[a] : g->n;
                    for (int k = 0; k < attr_size[a]; k++) {
                        for (size_t i = 0; i < from; i++) dst[a][k][s + i] = now[a][k];
                        memcpy(dst[a][k] + s + from, g->attr[a][k] + from, (g->n - from) * sizeof(float));
                    }
                }
                size_t from = g->known_from[IL_ATTR_EDGE] < g->n ? g->known_from[IL_ATTR_EDGE] : g->n;
                for (size_t i = 0; i < g->n; i++)
                    b->edge[s + i] = i < from ? cur->edge_flag : g->attr[IL_ATTR_EDGE][0][i] != 0.0f;
            }
        }
    }
    for (int a = 0; a < IL_ATTR_COUNT; a++) /* the current values the run leaves */
        if (g->sets[a])
            current_attr_set(ctx, (enum il_attr)a, g->last[a]);
}

static void run_geometry(struct il_context *ctx, const struct il_geom *g)
{
    if (g->whole_primitive && ctx->in_begin) { /* 2.8, 2.10: such a command inside glBegin/glEnd */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (g->has_begin) {
        if (ctx->in_begin)
            il_error(ctx, GL_INVALID_OPERATION);
        else
            begin_primitive(ctx, g->mode);
    }
    geometry_vertices(ctx, g);
    if (g->has_end) {
        if (ctx->in_begin)
            end_primitive(ctx);
        else
            il_error(ctx, GL_INVALID_OPERATION);
    }
}

/* A whole glBegin/glEnd of mode that can join a draw of several: its
 * vertices are copied, not replayed one by one (no colour material). */
static const struct il_geom *joinable(const struct il_context *ctx, const struct il_list *l, size_t i, GLenum mode)
{
    if (i >= l->n || (l->ops[i].u & 0xffff) != OP_GEOMETRY)
        return NULL;
    const struct il_geom *g = l->ops[i + 1].p;
    int cm = ctx->s.lighting.color_material && g->sets_color;
    return g->has_begin && g->has_end && g->mode == mode && g->mode <= GL_POLYGON && g->n > 0 && !cm ? g : NULL;
}

/* The list's glBegin/glEnd pairs of one mode from op i on, with nothing
 * between them (a sphere's strips, say), drawn as one draw whose batch
 * holds each as a run (batch.h): the primitives, vertices and current
 * values of drawing them one by one, with one draw's cost, and a large
 * one lit and walked by every thread (pipeline.c). Not while the
 * inspector numbers draws. Returns the op after them; i itself if there
 * is no such pair of pairs. */
static size_t run_joined(struct il_context *ctx, const struct il_list *l, size_t i)
{
    const struct il_geom *g = l->ops[i + 1].p;
    size_t next = i + 2; /* an OP_GEOMETRY has one argument */
    if (ctx->in_begin || ctx->explain || !joinable(ctx, l, i, g->mode) || !joinable(ctx, l, next, g->mode))
        return i;
    begin_primitive(ctx, g->mode);
    for (; joinable(ctx, l, i, g->mode); i += 2) {
        geometry_vertices(ctx, l->ops[i + 1].p);
        if (!batch_end_run(ctx->batch)) { /* no memory for the runs: draw these, and go on */
            end_primitive(ctx);
            return i + 2;
        }
    }
    end_primitive(ctx);
    return i;
}

/* The commands a list may run between primitives without drawing the
 * triangles queued before them: those of a vertex, the primitives, and
 * those whose effect is all in the vertex stage (as their entry points'
 * IL_OUTSIDE_BEGIN_END_VERTEX_STAGE). */
static int vertex_op(enum il_op_code code)
{
    switch (code) {
    case OP_GEOMETRY: case OP_BEGIN: case OP_END: case OP_COLOR: case OP_SECONDARYCOLOR: case OP_NORMAL:
    case OP_TEXCOORD: case OP_MULTITEXCOORD: case OP_FOGCOORD: case OP_EDGEFLAG: case OP_MATERIALFV:
    case OP_MATERIALIV: case OP_MATERIALF: case OP_CALLLIST: case OP_CALLLISTS: case OP_EVALCOORD1:
    case OP_EVALCOORD2: case OP_EVALPOINT1: case OP_EVALPOINT2:
    case OP_MATRIXMODE: case OP_LOADIDENTITY: case OP_LOADMATRIX: case OP_MULTMATRIX: case OP_TRANSLATE:
    case OP_ROTATE: case OP_SCALE: case OP_FRUSTUM: case OP_ORTHO: case OP_PUSHMATRIX: case OP_POPMATRIX:
    case OP_LIGHTFV: case OP_LIGHTIV: case OP_LIGHTF: case OP_COLORMATERIAL: case OP_SHADEMODEL:
    case OP_CULLFACE: case OP_FRONTFACE: case OP_POLYGONMODE: case OP_POLYGONOFFSET: case OP_CLIPPLANE:
        return 1;
    default:
        return 0;
    }
}

static void run_op(struct il_context *ctx, enum il_op_code code, const union il_arg *a)
{
#define F4(n) ((const GLfloat[4]){ a[n].f, a[n + 1].f, a[n + 2].f, a[n + 3].f })
#define I4(n) ((const GLint[4]){ a[n].i, a[n + 1].i, a[n + 2].i, a[n + 3].i })
    /* as the entry points' IL_OUTSIDE_BEGIN_END would (some below run
     * beneath their entry points) */
    if (ctx->tris_pending && !ctx->in_begin && !vertex_op(code))
        raster_flush(ctx);
    switch (code) {
    case OP_ENABLE: glEnable(a[0].e); break;
    case OP_DISABLE: glDisable(a[0].e); break;
    case OP_LIGHTFV: glLightfv(a[0].e, a[1].e, F4(2)); break;
    case OP_LIGHTIV: glLightiv(a[0].e, a[1].e, I4(2)); break;
    case OP_LIGHTMODELFV: glLightModelfv(a[0].e, F4(2)); break; /* a[1] is unused */
    case OP_LIGHTMODELIV: glLightModeliv(a[0].e, I4(2)); break;
    case OP_MATERIALFV: glMaterialfv(a[0].e, a[1].e, F4(2)); break;
    case OP_MATERIALIV: glMaterialiv(a[0].e, a[1].e, I4(2)); break;
    case OP_COLORMATERIAL: glColorMaterial(a[0].e, a[1].e); break;
    case OP_SHADEMODEL: glShadeModel(a[0].e); break;
    case OP_MATRIXMODE: glMatrixMode(a[0].e); break;
    case OP_LOADIDENTITY: glLoadIdentity(); break;
    case OP_LOADMATRIX: case OP_MULTMATRIX: {
        GLdouble m[16];
        for (int k = 0; k < 16; k++) m[k] = a[k].d;
        if (code == OP_LOADMATRIX) glLoadMatrixd(m); else glMultMatrixd(m);
        break;
    }
    case OP_TRANSLATE: glTranslated(a[0].d, a[1].d, a[2].d); break;
    case OP_ROTATE: glRotated(a[0].d, a[1].d, a[2].d, a[3].d); break;
    case OP_SCALE: glScaled(a[0].d, a[1].d, a[2].d); break;
    case OP_FRUSTUM: glFrustum(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d); break;
    case OP_ORTHO: glOrtho(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d); break;
    case OP_PUSHMATRIX: glPushMatrix(); break;
    case OP_POPMATRIX: glPopMatrix(); break;
    case OP_VIEWPORT: glViewport(a[0].i, a[1].i, a[2].i, a[3].i); break;
    case OP_DEPTHRANGE: glDepthRange(a[0].d, a[1].d); break;
    case OP_SCISSOR: glScissor(a[0].i, a[1].i, a[2].i, a[3].i); break;
    case OP_DRAWBUFFER: glDrawBuffer(a[0].e); break;
    case OP_READBUFFER: glReadBuffer(a[0].e); break;
    case OP_CLEAR: glClear(a[0].u); break;
    case OP_CLEARCOLOR: glClearColor(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_CLEARDEPTH: glClearDepth(a[0].d); break;
    case OP_CLEARSTENCIL: glClearStencil(a[0].i); break;
    case OP_ALPHAFUNC: glAlphaFunc(a[0].e, a[1].f); break;
    case OP_STENCILFUNC: glStencilFunc(a[0].e, a[1].i, a[2].u); break;
    case OP_STENCILOP: glStencilOp(a[0].e, a[1].e, a[2].e); break;
    case OP_STENCILMASK: glStencilMask(a[0].u); break;
    case OP_BLENDFUNCSEPARATE: glBlendFuncSeparate(a[0].e, a[1].e, a[2].e, a[3].e); break;
    case OP_BLENDEQUATION: glBlendEquationSeparateEXT(a[0].e, a[1].e); break;
    case OP_BLENDCOLOR: glBlendColor(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_LOGICOP: glLogicOp(a[0].e); break;
    case OP_INDEX: glIndexf(a[0].f); break;
    case OP_INDEXMASK: glIndexMask(a[0].u); break;
    case OP_CLEARINDEX: glClearIndex(a[0].f); break;
    case OP_ACCUM: glAccum(a[0].e, a[1].f); break;
    case OP_CLEARACCUM: glClearAccum(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_PIXELMAP: glPixelMapfv(a[0].e, a[1].i, a[2].p); break;
    case OP_FOGFV: { /* scalar calls replay as scalar calls, with their errors */
        const GLfloat v[4] = { a[2].f, a[3].f, a[4].f, a[5].f };
        if (a[1].i)
            glFogfv(a[0].e, v);
        else
            glFogf(a[0].e, v[0]);
        break;
    }
    case OP_POLYGONSTIPPLE:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else memcpy(ctx->s.stipple.pattern, a[0].p, sizeof ctx->s.stipple.pattern);
        break;
    case OP_CULLFACE: glCullFace(a[0].e); break;
    case OP_FRONTFACE: glFrontFace(a[0].e); break;
    case OP_POLYGONMODE: glPolygonMode(a[0].e, a[1].e); break;
    case OP_POLYGONOFFSET: glPolygonOffset(a[0].f, a[1].f); break;
    case OP_LINEWIDTH: glLineWidth(a[0].f); break;
    case OP_LINESTIPPLE: glLineStipple(a[0].i, (GLushort)a[1].u); break;
    case OP_POINTSIZE: glPointSize(a[0].f); break;
    case OP_DEPTHFUNC: glDepthFunc(a[0].e); break;
    case OP_DEPTHMASK: glDepthMask((GLboolean)a[0].u); break;
    case OP_COLORMASK: glColorMask((GLboolean)a[0].u, (GLboolean)a[1].u, (GLboolean)a[2].u, (GLboolean)a[3].u); break;
    case OP_CLIPPLANE: glClipPlane(a[0].e, (const GLdouble[4]){ a[1].d, a[2].d, a[3].d, a[4].d }); break;
    case OP_PROVOKINGVERTEX: glProvokingVertex(a[0].e); break;
    case OP_PUSHATTRIB: glPushAttrib(a[0].u); break;
    case OP_POPATTRIB: glPopAttrib(); break;
    case OP_PASSTHROUGH: glPassThrough(a[0].f); break;
    case OP_INITNAMES: glInitNames(); break;
    case OP_LOADNAME: glLoadName(a[0].u); break;
    case OP_PUSHNAME: glPushName(a[0].u); break;
    case OP_POPNAME: glPopName(); break;
    case OP_CALLLIST: list_call(ctx, a[0].u); break;
    case OP_CALLLISTS: { /* names as unsigned offsets; the base applies now */
        const GLuint *names = a[1].p;
        for (GLint i = 0; i < a[0].i; i++)
            list_call(ctx, ctx->s.list.base + names[i]);
        break;
    }
    case OP_LISTBASE: glListBase(a[0].u); break;
    case OP_RASTERPOS: glRasterPos4f(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_WINDOWPOS: glWindowPos3f(a[0].f, a[1].f, a[2].f); break;
    case OP_COLOR: glColor4f(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_SECONDARYCOLOR: glSecondaryColor3f(a[0].f, a[1].f, a[2].f); break;
    case OP_NORMAL: glNormal3f(a[0].f, a[1].f, a[2].f); break;
    case OP_TEXCOORD: glTexCoord4f(a[0].f, a[1].f, a[2].f, a[3].f); break;
    case OP_MULTITEXCOORD: glMultiTexCoord4f(a[0].e, a[1].f, a[2].f, a[3].f, a[4].f); break;
    case OP_ACTIVETEXTURE: glActiveTexture(a[0].e); break;
    case OP_BINDTEXTURE: glBindTexture(a[0].e, a[1].u); break;
    case OP_TEXPARAMETER: { /* scalar calls replay as scalar calls, with their errors */
        const GLfloat v[4] = { a[3].f, a[4].f, a[5].f, a[6].f };
        if (a[2].i) glTexParameterfv(a[0].e, a[1].e, v); else glTexParameterf(a[0].e, a[1].e, v[0]);
        break;
    }
    case OP_TEXENV: {
        const GLfloat v[4] = { a[3].f, a[4].f, a[5].f, a[6].f };
        if (a[2].i) glTexEnvfv(a[0].e, a[1].e, v); else glTexEnvf(a[0].e, a[1].e, v[0]);
        break;
    }
    case OP_TEXGEN: {
        const GLdouble v[4] = { a[3].d, a[4].d, a[5].d, a[6].d };
        if (a[2].i) glTexGendv(a[0].e, a[1].e, v); else glTexGend(a[0].e, a[1].e, v[0]);
        break;
    }
    case OP_TEXIMAGE:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else texture_image_unpacked(ctx, a[8].i, a[0].e, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].i, a[7].p);
        break;
    case OP_TEXSUBIMAGE:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else texture_subimage_unpacked(ctx, a[9].i, a[0].e, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].i, a[7].i, a[8].p);
        break;
    case OP_COPYTEXIMAGE:
        if (a[8].i == 1) glCopyTexImage1D(a[0].e, a[1].i, a[2].e, a[3].i, a[4].i, a[5].i, a[7].i);
        else glCopyTexImage2D(a[0].e, a[1].i, a[2].e, a[3].i, a[4].i, a[5].i, a[6].i, a[7].i);
        break;
    case OP_COPYTEXSUBIMAGE:
        if (a[0].i == 1) glCopyTexSubImage1D(a[1].e, a[2].i, a[3].i, a[6].i, a[7].i, a[8].i);
        else if (a[0].i == 2) glCopyTexSubImage2D(a[1].e, a[2].i, a[3].i, a[4].i, a[6].i, a[7].i, a[8].i, a[9].i);
        else glCopyTexSubImage3D(a[1].e, a[2].i, a[3].i, a[4].i, a[5].i, a[6].i, a[7].i, a[8].i, a[9].i);
        break;
    case OP_PRIORITIZETEXTURES: glPrioritizeTextures(a[0].i, a[1].p, a[2].p); break;
    case OP_SAMPLECOVERAGE: glSampleCoverage(a[0].f, (GLboolean)a[1].u); break;
    case OP_FOGCOORD: glFogCoordf(a[0].f); break;
    case OP_POINTPARAMETER: {
        const GLfloat v[3] = { a[2].f, a[3].f, a[4].f };
        if (a[1].i) glPointParameterfv(a[0].e, v); else glPointParameterf(a[0].e, v[0]);
        break;
    }
    case OP_EDGEFLAG: glEdgeFlag(a[0].f != 0.0f); break;
    /* the commands replayed below their entry points check Begin/End here */
    case OP_BITMAP:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else bitmap_draw(ctx, a[0].i, a[1].i, a[2].f, a[3].f, a[4].f, a[5].f, a[6].p);
        break;
    case OP_DRAWPIXELS:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else pixels_draw_unpacked(ctx, a[0].i, a[1].i, a[2].e, a[3].p);
        break;
    case OP_COPYPIXELS: glCopyPixels(a[0].i, a[1].i, a[2].i, a[3].i, a[4].e); break;
    case OP_PIXELZOOM: glPixelZoom(a[0].f, a[1].f); break;
    case OP_PIXELTRANSFER: glPixelTransferf(a[0].e, a[1].f); break;
    case OP_HINT: glHint(a[0].e, a[1].e); break;
    case OP_MAP1:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else eval_map1(ctx, a[0].e, a[1].d, a[2].d, a[3].i, a[4].p);
        break;
    case OP_MAP2:
        if (ctx->in_begin) il_error(ctx, GL_INVALID_OPERATION);
        else eval_map2(ctx, a[0].e, a[1].d, a[2].d, a[3].i, a[4].d, a[5].d, a[6].i, a[7].p);
        break;
    case OP_MAPGRID1: glMapGrid1d(a[0].i, a[1].d, a[2].d); break;
    case OP_MAPGRID2: glMapGrid2d(a[0].i, a[1].d, a[2].d, a[3].i, a[4].d, a[5].d); break;
    case OP_EVALCOORD1: glEvalCoord1d(a[0].d); break;
    case OP_EVALCOORD2: glEvalCoord2d(a[0].d, a[1].d); break;
    case OP_EVALPOINT1: glEvalPoint1(a[0].i); break;
    case OP_EVALPOINT2: glEvalPoint2(a[0].i, a[1].i); break;
    case OP_EVALMESH1: glEvalMesh1(a[0].e, a[1].i, a[2].i); break;
    case OP_EVALMESH2: glEvalMesh2(a[0].e, a[1].i, a[2].i, a[3].i, a[4].i); break;
    case OP_BEGIN: glBegin(a[0].e); break;
    case OP_END: glEnd(); break;
    case OP_LIGHTF: glLightf(a[0].e, a[1].e, a[2].f); break;
    case OP_LIGHTMODELF: glLightModelf(a[0].e, a[1].f); break;
    case OP_MATERIALF: glMaterialf(a[0].e, a[1].e, a[2].f); break;
    case OP_GEOMETRY: run_geometry(ctx, a[0].p); break;
    }
#undef F4
#undef I4
}

void list_call(struct il_context *ctx, GLuint name)
{
    struct il_names *ns = list_names(ctx);
    if (ctx->list_replaying >= MAX_NESTING) /* 5.4: deeper calls are ignored */
        return;
    names_lock(ns);
    struct il_named *o = names_lookup(ns, name);
    if (o)
        named_retain(o);
    names_unlock(ns);
    if (!o)
        return;
    struct il_list *l = IL_CONTAINER_OF(o, struct il_list, named);
    ctx->list_replaying++;
    for (size_t i = 0; i < l->n;) {
        GLuint h = l->ops[i].u;
        int n = (int)(h >> 16);
        if ((h & 0xffff) == OP_GEOMETRY) {
            size_t j = run_joined(ctx, l, i);
            if (j != i) {
                i = j;
                continue;
            }
        }
        run_op(ctx, (enum il_op_code)(h & 0xffff), &l->ops[i + 1]);
        i += (size_t)n + 1;
    }
    ctx->list_replaying--;
    named_release(&list_kind, o);
}

/* ---- API ---- */

IL_EXPORT void GLAPIENTRY glNewList(GLuint list, GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (list == 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->list_compiling) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    struct il_list *l = calloc(1, sizeof *l);
    if (!l) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    named_init(&l->named);
    ctx->list_new = l;
    ctx->list_new_name = list;
    ctx->list_mode = mode;
    ctx->list_compiling = GL_TRUE;
}

IL_EXPORT void GLAPIENTRY glEndList(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!ctx->list_compiling) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    struct il_list *l = ctx->list_new;
    ctx->list_compiling = GL_FALSE;
    ctx->list_new = NULL;
    close_geometry(l);
    struct il_names *ns = list_names(ctx);
    names_lock(ns);
    int installed = !l->failed && names_insert(ns, ctx->list_new_name, &l->named);
    names_unlock(ns);
    if (!installed) {
        list_free(l);
        il_error(ctx, GL_OUT_OF_MEMORY);
    }
}

IL_EXPORT void GLAPIENTRY glCallList(GLuint list)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_CALLLIST, IL_A_U(list));
    list_call(ctx, list);
}

/* The offset of the i-th name of a glCallLists array, or -1 for a bad type. */
static int64_t list_name(GLenum type, const void *lists, GLsizei i)
{
    const unsigned char *b = lists;
    switch (type) {
    case GL_BYTE: return ((const GLbyte *)lists)[i];
    case GL_UNSIGNED_BYTE: return b[i];
    case GL_SHORT: return ((const GLshort *)lists)[i];
    case GL_UNSIGNED_SHORT: return ((const GLushort *)lists)[i];
    case GL_INT: return ((const GLint *)lists)[i];
    case GL_UNSIGNED_INT: return ((const GLuint *)lists)[i];
    case GL_FLOAT: { float f = ((const GLfloat *)lists)[i]; return f >= 0 && f < 4294967296.0f ? (int64_t)f : 0; }
    case GL_2_BYTES: return (int64_t)b[2 * i] << 8 | b[2 * i + 1];
    case GL_3_BYTES: return (int64_t)b[3 * i] << 16 | (int64_t)b[3 * i + 1] << 8 | b[3 * i + 2];
    case GL_4_BYTES:
        return (int64_t)((uint32_t)b[4 * i] << 24 | (uint32_t)b[4 * i + 1] << 16 | (uint32_t)b[4 * i + 2] << 8 | b[4 * i + 3]);
    default: return -1;
    }
}

IL_EXPORT void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const void *lists)
{
    IL_GET_CONTEXT();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (list_name(type, &(GLint){ 0 }, 0) < 0 && type != GL_FLOAT) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!lists || n == 0)
        return;
    if (il_recording(ctx)) { /* the names are dereferenced now, the base applied later */
        GLuint *names = list_alloc(ctx, (size_t)n * sizeof *names);
        if (names) {
            for (GLsizei i = 0; i < n; i++) names[i] = (GLuint)list_name(type, lists, i);
            union il_arg args[2] = { { .i = n }, { .p = names } };
            list_record(ctx, OP_CALLLISTS, 2, args);
        }
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    for (GLsizei i = 0; i < n; i++)
        list_call(ctx, ctx->s.list.base + (GLuint)list_name(type, lists, i));
}

IL_EXPORT void GLAPIENTRY glListBase(GLuint base)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_LISTBASE, IL_A_U(base));
    IL_OUTSIDE_BEGIN_END();
    ctx->s.list.base = base;
}

IL_EXPORT GLuint GLAPIENTRY glGenLists(GLsizei range)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    if (range < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    if (range == 0)
        return 0;
    struct il_names *ns = list_names(ctx);
    names_lock(ns);
    int64_t start = names_generate_range(ns, (uint64_t)range);
    names_unlock(ns);
    if (start < 0) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return 0;
    }
    return (GLuint)start;
}

IL_EXPORT void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (range < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_names *ns = list_names(ctx);
    names_lock(ns);
    int done = names_delete(ns, list, (uint64_t)list + (uint64_t)range);
    names_unlock(ns);
    if (!done)
        il_error(ctx, GL_OUT_OF_MEMORY);
}

IL_EXPORT GLboolean GLAPIENTRY glIsList(GLuint list)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    struct il_names *ns = list_names(ctx);
    names_lock(ns);
    GLboolean is = list != 0 && names_used(ns, list);
    names_unlock(ns);
    return is;
}

void lists_context_end(struct il_context *ctx)
{
    if (ctx->list_new) {
        list_free(ctx->list_new);
        ctx->list_new = NULL;
    }
}
