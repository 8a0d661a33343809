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

struct il_named *list_create_empty(void)
{
    struct il_list *l = calloc(1, sizeof *l);
    if (!l)
        return NULL;
    named_init(&l->named);
    return &l->named;
}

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
    if (code == OP_glBegin) { /* vertices given before it are a run of their own */
        close_geometry(l);
        open_geometry(ctx, args[0].e, 1);
        return;
    }
    if (code == OP_glEnd && l->open) {
        l->open->has_end = 1;
        close_geometry(l);
        return;
    }
    /* anything else inside glBegin/glEnd ends the run of vertices: it runs
     * between them when the list is executed */
    close_geometry(l);
    push_op(l, code, n, args);
    if (il_op_changes_current[code])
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
    /* between runs, the attribute is its command's op (commands.txt's attr rows) */
    static const enum il_op_code op[IL_ATTR_COUNT] = { OP_glColor4f, OP_glSecondaryColor3f, OP_glNormal3f,
                                                       OP_glTexCoord4f, OP_glMultiTexCoord4f, OP_glFogCoordf,
                                                       OP_glEdgeFlag };
    union il_arg args[5];
    int n = 0;
    if (a > IL_ATTR_TEXCOORD && a < IL_ATTR_FOG) /* glMultiTexCoord: the unit first */
        args[n++].e = GL_TEXTURE0 + (GLenum)(a - IL_ATTR_TEXCOORD);
    if (a == IL_ATTR_EDGE) /* glEdgeFlag's argument is a GLboolean */
        args[n++].u = v[0] != 0.0f;
    else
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
                    il_glColor4f(g->attr[0][0][i], g->attr[0][1][i], g->attr[0][2][i], g->attr[0][3][i]);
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

/* The custom recorders' ops (commands.txt): the commands replayed beneath
 * their entry points check Begin/End here. */
void replay_teximage(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    texture_image_unpacked(ctx, a[8].i, a[0].e, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].i, a[7].p);
}

void replay_texsubimage(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    texture_subimage_unpacked(ctx, a[9].i, a[0].e, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].i, a[7].i, a[8].p);
}

void replay_bitmap(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    bitmap_draw(ctx, a[0].i, a[1].i, a[2].f, a[3].f, a[4].f, a[5].f, a[6].p);
}

void replay_drawpixels(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    pixels_draw_unpacked(ctx, a[0].i, a[1].i, a[2].e, a[3].p);
}

void replay_polygonstipple(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    memcpy(ctx->s.stipple.pattern, a[0].p, sizeof ctx->s.stipple.pattern);
}

void replay_map1(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    eval_map1(ctx, a[0].e, a[1].d, a[2].d, a[3].i, a[4].p);
}

void replay_map2(struct il_context *ctx, const union il_arg *a)
{
    IL_OUTSIDE_BEGIN_END();
    eval_map2(ctx, a[0].e, a[1].d, a[2].d, a[3].i, a[4].d, a[5].d, a[6].i, a[7].p);
}

void replay_pixelmap(struct il_context *ctx, const union il_arg *a)
{
    (void)ctx;
    il_glPixelMapfv(a[0].e, a[1].i, a[2].p);
}

void replay_prioritizetextures(struct il_context *ctx, const union il_arg *a)
{
    (void)ctx;
    il_glPrioritizeTextures(a[0].i, a[1].p, a[2].p);
}

void replay_calllists(struct il_context *ctx, const union il_arg *a)
{
    const GLuint *names = a[1].p; /* names as unsigned offsets; the base applies now */
    for (GLint i = 0; i < a[0].i; i++)
        list_call(ctx, ctx->s.list.base + names[i]);
}

static void run_op(struct il_context *ctx, enum il_op_code code, const union il_arg *a)
{
    /* as the entry point's IL_OUTSIDE_BEGIN_END would: an op whose effect is
     * not all in the vertex stage draws the triangles queued before it */
    if (ctx->tris_pending && !ctx->in_begin && !il_op_vertex_stage[code])
        raster_flush(ctx);
    if (code == OP_GEOMETRY)
        run_geometry(ctx, a[0].p);
    else
        commands_replay(ctx, code, a);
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

void il_glNewList(GLuint list, GLenum mode)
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

void il_glEndList(void)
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

void il_glCallList(GLuint list)
{
    IL_GET_CONTEXT();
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

void il_glCallLists(GLsizei n, GLenum type, const void *lists)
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

void il_glListBase(GLuint base)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.list.base = base;
}

GLuint il_glGenLists(GLsizei range)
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

void il_glDeleteLists(GLuint list, GLsizei range)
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

GLboolean il_glIsList(GLuint list)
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
