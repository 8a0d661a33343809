/* lists.c: display lists (5.4). See lists.h for how they are kept. */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"
#include "vertex/batch.h"

#include <pthread.h>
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
    int executing;              /* how many glCallList are running it */
    int orphaned;               /* deleted or replaced while running */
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

/* ---- the shared table ---- */

/* A name is used (5.4) when it has a list in the hash table, or lies in
 * one of the ranges glGenLists reserved: an empty list each, kept as a
 * range, so that reserving (or deleting) a billion names costs no more
 * than one. A name may be in both; glDeleteLists takes it from both. */
struct il_name_range { uint64_t first, end; }; /* [first, end) */

struct il_lists {
    /* The table is shared by the contexts of a share group, which may be
     * current on different threads: every use of it holds the lock, and a
     * list runs outside it (its contents never change once installed; a
     * list replaced or deleted while running is freed by its last
     * glCallList). */
    pthread_mutex_t lock;
    int refs;
    GLuint *names;              /* open addressing; 0 = empty */
    struct il_list **lists;
    size_t cap, count;
    struct il_name_range *reserved; /* sorted, disjoint */
    size_t nreserved, capreserved;
    GLuint next;                /* where glGenLists starts looking */
};

struct il_lists *lists_create(void)
{
    struct il_lists *t = calloc(1, sizeof *t);
    if (t && pthread_mutex_init(&t->lock, NULL) != 0) {
        free(t);
        return NULL;
    }
    if (t) {
        t->refs = 1;
        t->next = 1;
    }
    return t;
}

void lists_retain(struct il_lists *t)
{
    pthread_mutex_lock(&t->lock);
    t->refs++;
    pthread_mutex_unlock(&t->lock);
}

void lists_release(struct il_lists *t)
{
    if (!t)
        return;
    pthread_mutex_lock(&t->lock);
    int last = --t->refs == 0;
    pthread_mutex_unlock(&t->lock);
    if (!last)
        return;
    pthread_mutex_destroy(&t->lock);
    for (size_t i = 0; i < t->cap; i++)
        if (t->names[i])
            list_free(t->lists[i]);
    free(t->names);
    free(t->lists);
    free(t->reserved);
    free(t);
}

static size_t slot(const struct il_lists *t, GLuint name)
{
    size_t mask = t->cap - 1, i = (name * 2654435761u) & mask;
    while (t->names[i] && t->names[i] != name)
        i = (i + 1) & mask;
    return i;
}

static struct il_list *lookup(const struct il_lists *t, GLuint name)
{
    if (!t->cap || !name)
        return NULL;
    size_t i = slot(t, name);
    return t->names[i] ? t->lists[i] : NULL;
}

static int grow_table(struct il_lists *t)
{
    size_t cap = t->cap ? t->cap * 2 : 64;
    GLuint *names = calloc(cap, sizeof *names);
    struct il_list **lists = calloc(cap, sizeof *lists);
    if (!names || !lists) {
        free(names);
        free(lists);
        return 0;
    }
    struct il_lists old = *t;
    t->names = names;
    t->lists = lists;
    t->cap = cap;
    for (size_t i = 0; i < old.cap; i++)
        if (old.names[i]) {
            size_t j = slot(t, old.names[i]);
            t->names[j] = old.names[i];
            t->lists[j] = old.lists[i];
        }
    free(old.names);
    free(old.lists);
    return 1;
}

/* A list that is running is freed when its last glCallList returns. */
static void retire(struct il_list *l)
{
    if (!l)
        return;
    if (l->executing)
        l->orphaned = 1;
    else
        list_free(l);
}

static void remove_name(struct il_lists *t, GLuint name)
{
    if (!t->cap)
        return;
    size_t i = slot(t, name), mask = t->cap - 1;
    if (!t->names[i])
        return;
    retire(t->lists[i]);
    t->names[i] = 0;
    t->lists[i] = NULL;
    t->count--;
    /* re-seat the cluster after the hole */
    for (size_t j = (i + 1) & mask; t->names[j]; j = (j + 1) & mask) {
        GLuint n = t->names[j];
        struct il_list *l = t->lists[j];
        t->names[j] = 0;
        t->lists[j] = NULL;
        size_t k = slot(t, n);
        t->names[k] = n;
        t->lists[k] = l;
    }
}

static int install(struct il_lists *t, GLuint name, struct il_list *l)
{
    if ((t->count + 1) * 2 > t->cap && !grow_table(t))
        return 0;
    size_t i = slot(t, name);
    if (t->names[i]) {
        retire(t->lists[i]);
    } else {
        t->names[i] = name;
        t->count++;
    }
    t->lists[i] = l;
    return 1;
}

static int reserved_has(const struct il_lists *t, uint64_t name)
{
    size_t lo = 0, hi = t->nreserved; /* the first range ending after name */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (t->reserved[mid].end <= name) lo = mid + 1;
        else hi = mid;
    }
    return lo < t->nreserved && t->reserved[lo].first <= name;
}

static int reserve_room(struct il_lists *t, size_t more)
{
    if (t->nreserved + more <= t->capreserved)
        return 1;
    size_t cap = t->capreserved ? 2 * t->capreserved : 8;
    while (cap < t->nreserved + more)
        cap *= 2;
    struct il_name_range *r = realloc(t->reserved, cap * sizeof *r);
    if (!r)
        return 0;
    t->reserved = r;
    t->capreserved = cap;
    return 1;
}

/* [first, end) leaves the reserved ranges. A range holding it inside is
 * split in two (0 if there is no memory for the second); any other range
 * it meets loses its part in it. */
static int unreserve(struct il_lists *t, uint64_t first, uint64_t end)
{
    struct il_name_range *r = t->reserved;
    for (size_t i = 0; i < t->nreserved; i++)
        if (r[i].first < first && r[i].end > end) {
            if (!reserve_room(t, 1))
                return 0;
            r = t->reserved;
            memmove(r + i + 2, r + i + 1, (t->nreserved - i - 1) * sizeof *r);
            r[i + 1] = (struct il_name_range){ end, r[i].end };
            r[i].end = first;
            t->nreserved++;
            return 1;
        }
    size_t out = 0;
    for (size_t i = 0; i < t->nreserved; i++) {
        struct il_name_range a = r[i];
        if (a.first < first && a.end > first) a.end = first;      /* its tail is cut */
        else if (a.first >= first && a.first < end) a.first = end; /* its head, or all of it */
        if (a.first < a.end)
            r[out++] = a;
    }
    t->nreserved = out;
    return 1;
}

/* [first, end), unused, becomes reserved */
static int reserve(struct il_lists *t, uint64_t first, uint64_t end)
{
    if (!reserve_room(t, 1))
        return 0;
    size_t i = 0;
    while (i < t->nreserved && t->reserved[i].first < first)
        i++;
    memmove(t->reserved + i + 1, t->reserved + i, (t->nreserved - i) * sizeof *t->reserved);
    t->reserved[i] = (struct il_name_range){ first, end };
    t->nreserved++;
    return 1;
}

static int range_order(const void *a, const void *b)
{
    const struct il_name_range *x = a, *y = b;
    return x->first < y->first ? -1 : x->first > y->first;
}

/* The first name n >= from with [n, n + range) unused and below 2^32, or
 * 0; -1 when memory for the search is lacking. */
static int64_t find_unused(const struct il_lists *t, uint64_t from, uint64_t range)
{
    size_t n = t->nreserved + t->count;
    struct il_name_range *used = malloc((n ? n : 1) * sizeof *used);
    if (!used)
        return -1;
    if (t->nreserved)
        memcpy(used, t->reserved, t->nreserved * sizeof *used);
    size_t k = t->nreserved;
    for (size_t i = 0; i < t->cap; i++)
        if (t->names[i])
            used[k++] = (struct il_name_range){ t->names[i], (uint64_t)t->names[i] + 1 };
    qsort(used, k, sizeof *used, range_order);
    uint64_t start = from;
    for (size_t i = 0; i < k && used[i].first < start + range; i++)
        if (used[i].end > start)
            start = used[i].end;
    free(used);
    return start + range - 1 <= 0xffffffffull ? (int64_t)start : 0;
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
    struct il_lists *t = ctx->lists;
    if (ctx->list_replaying >= MAX_NESTING) /* 5.4: deeper calls are ignored */
        return;
    pthread_mutex_lock(&t->lock);
    struct il_list *l = lookup(t, name);
    if (l)
        l->executing++;
    pthread_mutex_unlock(&t->lock);
    if (!l)
        return;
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
    pthread_mutex_lock(&t->lock);
    int done = --l->executing == 0 && l->orphaned;
    pthread_mutex_unlock(&t->lock);
    if (done)
        list_free(l);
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
    pthread_mutex_lock(&ctx->lists->lock);
    int installed = !l->failed && install(ctx->lists, ctx->list_new_name, l);
    pthread_mutex_unlock(&ctx->lists->lock);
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

/* The first run of range unused names from t->next on, then from 1, now
 * reserved: its first name; 0 if there is none (5.4: no error); -1 when
 * memory is lacking. */
static int64_t gen_names(struct il_lists *t, GLsizei range)
{
    int64_t start = find_unused(t, t->next, (uint64_t)range);
    if (start == 0 && t->next > 1)
        start = find_unused(t, 1, (uint64_t)range);
    if (start < 0 || (start > 0 && !reserve(t, (uint64_t)start, (uint64_t)start + (uint64_t)range)))
        return -1;
    if (start > 0)
        t->next = (GLuint)(((uint64_t)start + (uint64_t)range) & 0xffffffffu);
    if (t->next == 0)
        t->next = 1;
    return start;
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
    pthread_mutex_lock(&ctx->lists->lock);
    int64_t start = gen_names(ctx->lists, range);
    pthread_mutex_unlock(&ctx->lists->lock);
    if (start < 0) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return 0;
    }
    return (GLuint)start;
}

/* Names [first, end) are unused now; 0 if memory is lacking (nothing changed). */
static int delete_names(struct il_lists *t, uint64_t first, uint64_t end)
{
    if (!unreserve(t, first, end))
        return 0;
    if (end - first <= t->cap) {
        for (uint64_t n = first; n < end && t->count > 0; n++)
            remove_name(t, (GLuint)n);
        return 1;
    }
    /* more names than the table has slots: through the table instead (a
     * removal only moves entries into the slot it emptied or later ones,
     * so the emptied slot is looked at again) */
    for (size_t i = 0; i < t->cap && t->count > 0;) {
        if (t->names[i] && t->names[i] >= first && t->names[i] < end)
            remove_name(t, t->names[i]);
        else
            i++;
    }
    return 1;
}

void il_glDeleteLists(GLuint list, GLsizei range)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (range < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    pthread_mutex_lock(&ctx->lists->lock);
    int done = delete_names(ctx->lists, list, (uint64_t)list + (uint64_t)range);
    pthread_mutex_unlock(&ctx->lists->lock);
    if (!done)
        il_error(ctx, GL_OUT_OF_MEMORY);
}

GLboolean il_glIsList(GLuint list)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    pthread_mutex_lock(&ctx->lists->lock);
    GLboolean is = list != 0 && (lookup(ctx->lists, list) != NULL || reserved_has(ctx->lists, list));
    pthread_mutex_unlock(&ctx->lists->lock);
    return is;
}

void lists_context_end(struct il_context *ctx)
{
    if (ctx->list_new) {
        list_free(ctx->list_new);
        ctx->list_new = NULL;
    }
}
