/* query.c: occlusion queries (GL 1.5 and 2.1, 4.1.7; their state queries
 * 6.1.12; ARB_occlusion_query, whose ARB names are aliases here).
 *
 * Query objects are each context's own (ARB_occlusion_query: query
 * objects are not shared between contexts), named in ctx->queries, a
 * namespace of the names module (state/names.h) that the context makes
 * and frees itself, outside the share group. A name glGenQueries returns
 * holds an object that is not yet a query object: 4.1.7 associates no
 * object with it until its first glBeginQuery (so glIsQuery is FALSE and
 * glGetQueryObject an error until then). glBeginQuery with a name never
 * generated makes the object on the spot, as 4.1.7 allows.
 *
 * While a query is active the rasterizer counts every fragment that
 * passes the depth test (and so the scissor, alpha and stencil tests
 * before it; with the depth test disabled or no depth buffer, every
 * fragment that reaches it), whatever is then written of it: triangles
 * (raster/triangle.c, each thread in its own counter of ctx->samples),
 * lines, points, bitmaps and the pixel rectangles of glDrawPixels and
 * glCopyPixels (raster/fragment.c, fragment_write). Cleared pixels are
 * no fragments; nor are the stencil indices glDrawPixels and glCopyPixels
 * write, which never meet the depth test (4.3.1). With SAMPLE_BUFFERS 0
 * each fragment counts one; into a multisampled framebuffer object
 * (SAMPLE_BUFFERS 1) each fragment counts the samples of it that pass.
 *
 * glEndQuery's prologue (IL_OUTSIDE_BEGIN_END) draws the queued triangles
 * and waits for the pool, so the counters are complete when it sums them:
 * a result is available as soon as its query ends (QUERY_RESULT_AVAILABLE
 * is always TRUE, and reading QUERY_RESULT never waits). The count is 64
 * bits (QUERY_COUNTER_BITS, as Mesa's); a result beyond what GLint or
 * GLuint holds reads as the largest value it holds.
 *
 * glBeginQuery and glEndQuery are compiled into display lists (5.4 names
 * only glGenQueries, glDeleteQueries, glIsQuery and the glGetQuery* as
 * executed at once); their errors arise when the list runs. */
#include "api/api.h"

#include <limits.h>
#include <stdlib.h>

/* ---- objects ---- */

struct il_query {
    struct il_named named;
    GLuint name;
    int begun;          /* a query object: glBeginQuery has used the name */
    uint64_t result;    /* QUERY_RESULT: the samples-passed count of its last query */
};

static void query_free(struct il_named *o) { free(IL_CONTAINER_OF(o, struct il_query, named)); }

/* A generated name's object: no query object until its first glBeginQuery. */
static struct il_named *query_create(GLuint name)
{
    struct il_query *q = calloc(1, sizeof *q);
    if (!q)
        return NULL;
    named_init(&q->named);
    q->name = name;
    return &q->named;
}

const struct il_names_kind query_kind = { .free = query_free, .create = query_create };

static struct il_query *lookup(const struct il_context *ctx, GLuint name)
{
    struct il_named *o = names_lookup(ctx->queries, name);
    return o ? IL_CONTAINER_OF(o, struct il_query, named) : NULL;
}

int query_context_init(struct il_context *ctx)
{
    ctx->occlusion = NULL;
    ctx->queries = names_create(&query_kind);
    return ctx->queries != NULL;
}

void query_context_end(struct il_context *ctx)
{
    ctx->occlusion = NULL;
    names_destroy(ctx->queries);
    ctx->queries = NULL;
}

int query_is_object(const struct il_named *o)
{
    return IL_CONTAINER_OF(o, const struct il_query, named)->begun;
}

/* ---- 4.1.7 ---- */

void il_glGenQueries(GLsizei n, GLuint *ids)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->occlusion) { /* 4.1.7: while any query is active */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!ids || n == 0)
        return;
    names_lock(ctx->queries);
    GLsizei made = names_generate(ctx->queries, n, ids);
    names_unlock(ctx->queries);
    if (made < n)
        il_error(ctx, GL_OUT_OF_MEMORY);
}

void il_glDeleteQueries(GLsizei n, const GLuint *ids)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->occlusion) { /* 4.1.7: while any query is active (so the active one is never deleted) */
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    names_lock(ctx->queries);
    for (GLsizei i = 0; ids && i < n; i++)
        if (ids[i]) /* 0 and unused names are ignored */
            names_remove(ctx->queries, ids[i]);
    names_unlock(ctx->queries);
}

GLboolean il_glIsQuery(GLuint id)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    names_lock(ctx->queries);
    const struct il_query *q = id ? lookup(ctx, id) : NULL;
    GLboolean is = q && q->begun;
    names_unlock(ctx->queries);
    return is;
}

void il_glBeginQuery(GLenum target, GLuint id)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END(); /* the triangles queued before it are drawn uncounted */
    if (target != GL_SAMPLES_PASSED) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* id 0; a query already active on the target (which is also the only
     * way id can be the active query's) */
    if (id == 0 || ctx->occlusion) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    names_lock(ctx->queries);
    struct il_named *o = names_obtain(ctx->queries, id); /* an unused name becomes used, with a new object */
    if (!o) {
        names_unlock(ctx->queries);
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    struct il_query *q = IL_CONTAINER_OF(o, struct il_query, named);
    q->begun = 1;
    names_unlock(ctx->queries);
    for (int t = 0; t < IL_MAX_THREADS; t++) /* the samples-passed count starts at 0 */
        ctx->samples[t].n = 0;
    ctx->occlusion = q;
}

void il_glEndQuery(GLenum target)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END(); /* the query's triangles drawn, the pool done: the counters are complete */
    if (target != GL_SAMPLES_PASSED) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!ctx->occlusion) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    uint64_t n = 0;
    for (int t = 0; t < IL_MAX_THREADS; t++)
        n += ctx->samples[t].n;
    ctx->occlusion->result = n;
    ctx->occlusion = NULL;
}

/* ---- 6.1.12 ---- */

void il_glGetQueryiv(GLenum target, GLenum pname, GLint *params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (target != GL_SAMPLES_PASSED) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLint v;
    switch (pname) {
    case GL_CURRENT_QUERY: v = ctx->occlusion ? (GLint)ctx->occlusion->name : 0; break;
    case GL_QUERY_COUNTER_BITS: v = 64; break;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (params)
        *params = v;
}

/* The value of pname for query id, or 0 with the error recorded. */
static int query_object(struct il_context *ctx, GLuint id, GLenum pname, uint64_t *v)
{
    names_lock(ctx->queries);
    const struct il_query *q = id ? lookup(ctx, id) : NULL;
    int ok = q && q->begun && q != ctx->occlusion; /* a query object, and not the active one */
    uint64_t result = ok ? q->result : 0;
    names_unlock(ctx->queries);
    if (!ok) {
        il_error(ctx, GL_INVALID_OPERATION);
        return 0;
    }
    switch (pname) {
    case GL_QUERY_RESULT: *v = result; return 1;
    case GL_QUERY_RESULT_AVAILABLE: *v = GL_TRUE; return 1; /* counted when it ended */
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
}

void il_glGetQueryObjectiv(GLuint id, GLenum pname, GLint *params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    uint64_t v;
    if (query_object(ctx, id, pname, &v) && params)
        *params = v > INT_MAX ? INT_MAX : (GLint)v;
}

void il_glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint *params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    uint64_t v;
    if (query_object(ctx, id, pname, &v) && params)
        *params = v > UINT_MAX ? UINT_MAX : (GLuint)v;
}

/* ---- ARB_occlusion_query's names ---- */

void il_glGenQueriesARB(GLsizei n, GLuint *ids) { call_glGenQueries(n, ids); }
void il_glDeleteQueriesARB(GLsizei n, const GLuint *ids) { call_glDeleteQueries(n, ids); }
GLboolean il_glIsQueryARB(GLuint id) { return call_glIsQuery(id); }
void il_glBeginQueryARB(GLenum target, GLuint id) { call_glBeginQuery(target, id); }
void il_glEndQueryARB(GLenum target) { call_glEndQuery(target); }
void il_glGetQueryivARB(GLenum target, GLenum pname, GLint *params) { call_glGetQueryiv(target, pname, params); }
void il_glGetQueryObjectivARB(GLuint id, GLenum pname, GLint *params) { call_glGetQueryObjectiv(id, pname, params); }
void il_glGetQueryObjectuivARB(GLuint id, GLenum pname, GLuint *params)
{
    call_glGetQueryObjectuiv(id, pname, params);
}
