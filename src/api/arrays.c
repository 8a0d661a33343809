/* arrays.c: client vertex arrays (2.8), GL 1.1 with 1.2's
 * glDrawRangeElements, 1.4's glMultiDraw* and glSecondaryColorPointer, and
 * EXT_vertex_array; GL 1.5's arrays in buffer objects (2.9.1) and indices
 * in them (2.9.2); glPushClientAttrib/glPopClientAttrib (6.1.14).
 *
 * glArrayElement(i) is, as 2.8 defines it, the sequence glEdgeFlag,
 * glTexCoord, glColor, glSecondaryColor, glNormal, glVertex with the i-th
 * elements: it goes through those same entry points, so display lists
 * dereference arrays when they compile them and colour material tracks a
 * colour array. Array contents are the caller's memory, or a buffer
 * object's when the array's pointer command was made with a buffer bound
 * to ARRAY_BUFFER (its pointer is then an offset in the buffer); each draw
 * first checks that every element it reads lies inside its buffer
 * (arrays_prepare) and finds where each array starts (il_array.addr). */
#include "api/api.h"
#include "api/buffer.h"

#include "core/threads.h"
#include "vertex/batch.h"
#include "vertex/pipeline.h"

#include <stdlib.h>
#include <string.h>

static int type_bytes(GLenum type)
{
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
    }
}

/* Component k of element i; normalized integer types map by table 2.9. */
static float fetch(const struct il_array *a, size_t i, int k, int normalized)
{
    int tb = type_bytes(a->type);
    size_t stride = a->stride ? (size_t)a->stride : (size_t)(a->size * tb);
    const unsigned char *p = (const unsigned char *)a->addr + i * stride + (size_t)k * (size_t)tb;
    switch (a->type) {
    case GL_BYTE: { GLbyte v; memcpy(&v, p, 1); return normalized ? il_byte_to_float(v) : v; }
    case GL_UNSIGNED_BYTE: return normalized ? il_ubyte_to_float(*p) : *p;
    case GL_SHORT: { GLshort v; memcpy(&v, p, 2); return normalized ? il_short_to_float(v) : v; }
    case GL_UNSIGNED_SHORT: { GLushort v; memcpy(&v, p, 2); return normalized ? il_ushort_to_float(v) : v; }
    case GL_INT: { GLint v; memcpy(&v, p, 4); return normalized ? il_int_to_float(v) : (float)v; }
    case GL_UNSIGNED_INT: { GLuint v; memcpy(&v, p, 4); return normalized ? il_uint_to_float(v) : (float)v; }
    case GL_FLOAT: { GLfloat v; memcpy(&v, p, 4); return v; }
    default: { GLdouble v; memcpy(&v, p, 8); return (float)v; }
    }
}

/* Element i of the enabled arrays, converted (2.8): what glArrayElement
 * hands the entry points. */
struct element {
    GLboolean edge;
    float tex[IL_MAX_TEXTURE_UNITS][4], color[4], secondary[3], normal[3], fog, vertex[4];
};

static void fetch_into(const struct il_array *a, size_t i, int n, int normalized, float *v)
{
    for (int k = 0; k < n; k++) v[k] = fetch(a, i, k, normalized);
}

static void fetch_element(const struct il_array *a, size_t i, struct element *e)
{
    static const float unset[4] = { 0, 0, 0, 1 };
    if (a[IL_ARRAY_EDGEFLAG].enabled) {
        size_t stride = a[IL_ARRAY_EDGEFLAG].stride ? (size_t)a[IL_ARRAY_EDGEFLAG].stride : 1;
        e->edge = ((const GLboolean *)a[IL_ARRAY_EDGEFLAG].addr)[i * stride];
    }
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        if (a[IL_ARRAY_TEXCOORD + u].enabled) {
            memcpy(e->tex[u], unset, sizeof unset);
            fetch_into(&a[IL_ARRAY_TEXCOORD + u], i, a[IL_ARRAY_TEXCOORD + u].size, 0, e->tex[u]);
        }
    if (a[IL_ARRAY_COLOR].enabled) {
        memcpy(e->color, unset, sizeof unset);
        fetch_into(&a[IL_ARRAY_COLOR], i, a[IL_ARRAY_COLOR].size, 1, e->color);
    }
    if (a[IL_ARRAY_SECONDARY].enabled)
        fetch_into(&a[IL_ARRAY_SECONDARY], i, 3, 1, e->secondary);
    if (a[IL_ARRAY_NORMAL].enabled)
        fetch_into(&a[IL_ARRAY_NORMAL], i, 3, 1, e->normal);
    if (a[IL_ARRAY_FOGCOORD].enabled)
        e->fog = fetch(&a[IL_ARRAY_FOGCOORD], i, 0, 0);
    /* INDEX_ARRAY: colour indices mean nothing in RGBA mode */
    if (a[IL_ARRAY_VERTEX].enabled) {
        memcpy(e->vertex, unset, sizeof unset);
        fetch_into(&a[IL_ARRAY_VERTEX], i, a[IL_ARRAY_VERTEX].size, 0, e->vertex);
    }
}

/* The bytes one element of a takes: its last component's end. */
static uint64_t element_bytes(const struct il_array *a)
{
    return a->type == GL_UNSIGNED_BYTE && a->size == 1 ? 1 : (uint64_t)a->size * (uint64_t)type_bytes(a->type);
}

/* Whether a draw that reads elements 0 .. hi (hi < 0: none) may read the
 * enabled arrays, each of whose addr it sets; else GL_INVALID_OPERATION,
 * and it draws nothing. Colour indices are not read in RGBA.
 * - An array in a buffer object: the buffer must not be mapped (2.9: the
 *   results would be undefined), and element hi must end inside it (an
 *   offset or range past the end, which the specification leaves
 *   undefined, is this error, never a read outside: README,
 *   docs/mesa-differences.md).
 * - A client array whose pointer lies in the first page (NULL, or an
 *   offset meant for a buffer that is not bound) can only crash the
 *   program (the specification leaves it undefined too). */
static int arrays_prepare(struct il_context *ctx, int64_t hi)
{
    struct il_array *a = ctx->client.array;
    for (int k = 0; k < IL_ARRAY_COUNT; k++) {
        if (k == IL_ARRAY_INDEX || !a[k].enabled)
            continue;
        const struct il_buffer *b = a[k].buffer;
        if (!b) {
            if ((uintptr_t)a[k].pointer < 4096) {
                il_error(ctx, GL_INVALID_OPERATION);
                return 0;
            }
            a[k].addr = a[k].pointer;
            continue;
        }
        uint64_t offset = (uintptr_t)a[k].pointer, bytes = element_bytes(&a[k]);
        uint64_t stride = a[k].stride ? (uint64_t)a[k].stride : bytes;
        /* hi < 2^32 and stride < 2^31: no overflow */
        if (b->mapped || (hi >= 0 && (offset > b->size || (uint64_t)hi * stride + bytes > b->size - offset))) {
            il_error(ctx, GL_INVALID_OPERATION);
            return 0;
        }
        a[k].addr = b->data + offset;
    }
    return 1;
}

/* Whether some enabled array a draw reads is in a buffer object. */
static int arrays_in_buffers(const struct il_context *ctx)
{
    for (int k = 0; k < IL_ARRAY_COUNT; k++)
        if (k != IL_ARRAY_INDEX && ctx->client.array[k].enabled && ctx->client.array[k].buffer)
            return 1;
    return 0;
}

/* 2.8: the entry points, in the order glArrayElement calls them */
static void array_element(struct il_context *ctx, GLint i)
{
    const struct il_array *a = ctx->client.array;
    if (i < 0)
        return;
    struct element e;
    fetch_element(a, (size_t)i, &e);
    if (a[IL_ARRAY_EDGEFLAG].enabled) call_glEdgeFlag(e.edge);
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        if (a[IL_ARRAY_TEXCOORD + u].enabled) call_glMultiTexCoord4fv(GL_TEXTURE0 + u, e.tex[u]);
    if (a[IL_ARRAY_COLOR].enabled) call_glColor4fv(e.color);
    if (a[IL_ARRAY_SECONDARY].enabled) call_glSecondaryColor3fv(e.secondary);
    if (a[IL_ARRAY_NORMAL].enabled) call_glNormal3fv(e.normal);
    if (a[IL_ARRAY_FOGCOORD].enabled) call_glFogCoordf(e.fog);
    if (a[IL_ARRAY_VERTEX].enabled) call_glVertex4fv(e.vertex);
}

/* The same for a draw that goes straight to the batch: element i's
 * attributes become current as the entry points would make them, and
 * (vertex) the vertex joins the batch. Only when no display list compiles
 * and colour material does not follow a colour array (which re-lights at
 * each colour): see direct_ok. */
static void fill_vertex(struct il_context *ctx, size_t i, int vertex)
{
    const struct il_array *a = ctx->client.array;
    struct il_current_group *cur = &ctx->s.current;
    struct element e;
    fetch_element(a, i, &e);
    if (a[IL_ARRAY_EDGEFLAG].enabled) cur->edge_flag = e.edge != 0;
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        if (a[IL_ARRAY_TEXCOORD + u].enabled) memcpy(cur->texcoord[u], e.tex[u], sizeof e.tex[u]);
    if (a[IL_ARRAY_COLOR].enabled) memcpy(cur->color, e.color, sizeof e.color);
    if (a[IL_ARRAY_SECONDARY].enabled) {
        memcpy(cur->secondary_color, e.secondary, sizeof e.secondary);
        cur->secondary_color[3] = 1.0f;
    }
    if (a[IL_ARRAY_NORMAL].enabled) memcpy(cur->normal, e.normal, sizeof e.normal);
    if (a[IL_ARRAY_FOGCOORD].enabled) cur->fog_coord = e.fog;
    if (vertex)
        batch_add(ctx, e.vertex[0], e.vertex[1], e.vertex[2], e.vertex[3]);
}

/* Component k of elements first .. first + count - 1 of an array, converted
 * as fetch converts it (components past its size: dflt). */
static void fill_column(const struct il_array *a, size_t first, size_t count, int k, int normalized, float dflt,
                        float *dst)
{
    if (k >= a->size) {
        for (size_t i = 0; i < count; i++) dst[i] = dflt;
    } else if (a->type == GL_FLOAT) {
        size_t stride = a->stride ? (size_t)a->stride : (size_t)a->size * sizeof(GLfloat);
        const unsigned char *p = (const unsigned char *)a->addr + first * stride + (size_t)k * sizeof(GLfloat);
        for (size_t i = 0; i < count; i++, p += stride) memcpy(&dst[i], p, sizeof(GLfloat));
    } else {
        for (size_t i = 0; i < count; i++) dst[i] = fetch(a, first + i, k, normalized);
    }
}

static void fill_constant(float v, size_t count, float *dst)
{
    for (size_t i = 0; i < count; i++) dst[i] = v;
}

/* Component k of an attribute for those elements: its array's, or the
 * current value when it has none (which no element changes). */
static void fill_attr(const struct il_array *a, size_t first, size_t count, int k, int normalized, float dflt,
                      float current, float *dst)
{
    if (a->enabled)
        fill_column(a, first, count, k, normalized, dflt, dst);
    else
        fill_constant(current, count, dst);
}

/* What fill_vertex(ctx, first + i, 1) does for i = 0 .. count - 1, one
 * attribute at a time into the batch: an attribute with an array takes its
 * elements, one without the current value (which no element changes). The
 * current values become the last element's. 0 if memory ran out (the batch
 * is then failed). */
/* Elements first .. first + count - 1 into batch slots s ..: every
 * attribute, column by column. */
static void fill_columns(const struct il_context *ctx, size_t first, size_t s, size_t count)
{
    const struct il_array *a = ctx->client.array;
    const struct il_current_group *cur = &ctx->s.current;
    struct il_batch *b = ctx->batch;
    static const float unset[4] = { 0, 0, 0, 1 };
    for (int k = 0; k < 4; k++)
        fill_column(&a[IL_ARRAY_VERTEX], first, count, k, 0, unset[k], b->obj[k] + s);
    const int colors = (b->reads & BATCH_READS_COLORS) != 0; /* what the draw reads (batch.h) */
    for (int k = 0; k < 3; k++) {
        fill_attr(&a[IL_ARRAY_NORMAL], first, count, k, 1, 0.0f, cur->normal[k], b->normal[k] + s);
        if (colors)
            fill_attr(&a[IL_ARRAY_SECONDARY], first, count, k, 1, 0.0f, cur->secondary_color[k], b->secondary[k] + s);
    }
    for (int k = 0; k < 4; k++) {
        if (colors)
            fill_attr(&a[IL_ARRAY_COLOR], first, count, k, 1, unset[k], cur->color[k], b->color[k] + s);
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
            if (batch_reads_tex(b, u))
                fill_attr(&a[IL_ARRAY_TEXCOORD + u], first, count, k, 0, unset[k], cur->texcoord[u][k], b->tex[u][k] + s);
    }
    fill_attr(&a[IL_ARRAY_FOGCOORD], first, count, 0, 0, 0.0f, cur->fog_coord, b->fogc + s);
    if (a[IL_ARRAY_EDGEFLAG].enabled) {
        size_t stride = a[IL_ARRAY_EDGEFLAG].stride ? (size_t)a[IL_ARRAY_EDGEFLAG].stride : 1;
        const GLboolean *p = a[IL_ARRAY_EDGEFLAG].addr;
        for (size_t i = 0; i < count; i++) b->edge[s + i] = p[(first + i) * stride] != 0;
    } else {
        memset(b->edge + s, cur->edge_flag, count);
    }
}

/* Large ranges are filled by every thread of the pool, in chunks. */
enum { FILL_CHUNK = 4096, PARALLEL_FILL = 16384 };
struct fill_job { const struct il_context *ctx; size_t first, s, count; };

static void fill_job_run(void *arg, int index, int count)
{
    const struct fill_job *j = arg;
    for (size_t c = (size_t)index * FILL_CHUNK; c < j->count; c += (size_t)count * FILL_CHUNK)
        fill_columns(j->ctx, j->first + c, j->s + c, j->count - c < FILL_CHUNK ? j->count - c : FILL_CHUNK);
}

static int fill_range(struct il_context *ctx, size_t first, size_t count)
{
    if (count == 0) /* the batch's arrays may not exist yet */
        return 1;
    size_t s = batch_reserve(ctx, count);
    if (s == (size_t)-1)
        return 0;
    struct fill_job job = { ctx, first, s, count };
    if (!(count >= PARALLEL_FILL && threads_run(fill_job_run, &job)))
        fill_columns(ctx, first, s, count);
    fill_vertex(ctx, first + count - 1, 0);
    return 1;
}

static int direct_ok(const struct il_context *ctx)
{
    return !il_recording(ctx) && ctx->client.array[IL_ARRAY_VERTEX].enabled &&
           !(ctx->s.lighting.color_material && ctx->client.array[IL_ARRAY_COLOR].enabled);
}

/* ---- pointers ---- */

/* TEXTURE_COORD_ARRAY: the client active unit's */
#define TEXCOORD_ARRAY (IL_ARRAY_TEXCOORD + (int)ctx->client.active_texture)
#define CLIENT_TEXCOORD (-2)

/* 2.9.1: a pointer command makes the array's buffer binding the
 * ARRAY_BUFFER binding of that moment (a reference of its own). */
static void array_take_buffer(struct il_context *ctx, struct il_array *a)
{
    struct il_buffer *old = a->buffer;
    buffer_retain(ctx->client.array_buffer);
    a->buffer = ctx->client.array_buffer;
    buffer_release(old);
    a->addr = a->pointer;
}

static void set_pointer(int which, GLint size, GLenum type, GLsizei stride, GLsizei count, const void *ptr,
                        int size_ok, int type_ok)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!size_ok || stride < 0 || count < 0) { /* 2.8: and nothing changes */
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!type_ok) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (which == CLIENT_TEXCOORD)
        which = TEXCOORD_ARRAY;
    struct il_array *a = &ctx->client.array[which];
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->count = count;
    a->pointer = ptr;
    array_take_buffer(ctx, a);
}

#define ONE_OF2(t, a, b) ((t) == (a) || (t) == (b))
static int vertex_type(GLenum t) { return ONE_OF2(t, GL_SHORT, GL_INT) || ONE_OF2(t, GL_FLOAT, GL_DOUBLE); }
static int normal_type(GLenum t) { return t == GL_BYTE || vertex_type(t); }
static int color_type(GLenum t) { return type_bytes(t) != 0; }
static int index_type(GLenum t) { return t == GL_UNSIGNED_BYTE || vertex_type(t); }

void il_glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_VERTEX, size, type, stride, 0, ptr, size >= 2 && size <= 4, vertex_type(type)); }
void il_glNormalPointer(GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_NORMAL, 3, type, stride, 0, ptr, 1, normal_type(type)); }
void il_glColorPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_COLOR, size, type, stride, 0, ptr, size == 3 || size == 4, color_type(type)); }
void il_glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_SECONDARY, size, type, stride, 0, ptr, size == 3, color_type(type)); }
void il_glIndexPointer(GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_INDEX, 1, type, stride, 0, ptr, 1, index_type(type)); }
void il_glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(CLIENT_TEXCOORD, size, type, stride, 0, ptr, size >= 1 && size <= 4, vertex_type(type)); }
void il_glFogCoordPointer(GLenum type, GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_FOGCOORD, 1, type, stride, 0, ptr, 1, type == GL_FLOAT || type == GL_DOUBLE); }
void il_glFogCoordPointerEXT(GLenum type, GLsizei stride, const void *ptr)
{ call_glFogCoordPointer(type, stride, ptr); }
void il_glEdgeFlagPointer(GLsizei stride, const void *ptr)
{ set_pointer(IL_ARRAY_EDGEFLAG, 1, GL_UNSIGNED_BYTE, stride, 0, ptr, 1, 1); }

/* EXT_vertex_array: the same, with a count of elements */
void il_glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *ptr)
{ set_pointer(IL_ARRAY_VERTEX, size, type, stride, count, ptr, size >= 2 && size <= 4, vertex_type(type)); }
void il_glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void *ptr)
{ set_pointer(IL_ARRAY_NORMAL, 3, type, stride, count, ptr, 1, normal_type(type)); }
void il_glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *ptr)
{ set_pointer(IL_ARRAY_COLOR, size, type, stride, count, ptr, size == 3 || size == 4, color_type(type)); }
void il_glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei count, const void *ptr)
{ set_pointer(IL_ARRAY_INDEX, 1, type, stride, count, ptr, 1, index_type(type)); }
void il_glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei count, const void *ptr)
{ set_pointer(CLIENT_TEXCOORD, size, type, stride, count, ptr, size >= 1 && size <= 4, vertex_type(type)); }
void il_glEdgeFlagPointerEXT(GLsizei stride, GLsizei count, const GLboolean *ptr)
{ set_pointer(IL_ARRAY_EDGEFLAG, 1, GL_UNSIGNED_BYTE, stride, count, ptr, 1, 1); }

static int client_cap(const struct il_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return IL_ARRAY_VERTEX;
    case GL_NORMAL_ARRAY: return IL_ARRAY_NORMAL;
    case GL_COLOR_ARRAY: return IL_ARRAY_COLOR;
    case GL_SECONDARY_COLOR_ARRAY: return IL_ARRAY_SECONDARY;
    case GL_INDEX_ARRAY: return IL_ARRAY_INDEX;
    case GL_TEXTURE_COORD_ARRAY: return TEXCOORD_ARRAY;
    case GL_EDGE_FLAG_ARRAY: return IL_ARRAY_EDGEFLAG;
    case GL_FOG_COORD_ARRAY: return IL_ARRAY_FOGCOORD;
    default: return -1;
    }
}

int client_array_enabled(const struct il_context *ctx, GLenum cap)
{
    int w = client_cap(ctx, cap);
    return w < 0 ? -1 : ctx->client.array[w].enabled;
}

static void client_state(GLenum cap, GLboolean on)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int w = client_cap(ctx, cap);
    if (w < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->client.array[w].enabled = on;
}

void il_glEnableClientState(GLenum cap) { client_state(cap, GL_TRUE); }
void il_glDisableClientState(GLenum cap) { client_state(cap, GL_FALSE); }

void il_glGetPointerv(GLenum pname, void **params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    const struct il_array *a = ctx->client.array;
    void *p;
    switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: p = (void *)a[IL_ARRAY_VERTEX].pointer; break;
    case GL_NORMAL_ARRAY_POINTER: p = (void *)a[IL_ARRAY_NORMAL].pointer; break;
    case GL_COLOR_ARRAY_POINTER: p = (void *)a[IL_ARRAY_COLOR].pointer; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: p = (void *)a[IL_ARRAY_SECONDARY].pointer; break;
    case GL_INDEX_ARRAY_POINTER: p = (void *)a[IL_ARRAY_INDEX].pointer; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: p = (void *)a[TEXCOORD_ARRAY].pointer; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: p = (void *)a[IL_ARRAY_EDGEFLAG].pointer; break;
    case GL_FOG_COORD_ARRAY_POINTER: p = (void *)a[IL_ARRAY_FOGCOORD].pointer; break;
    case GL_FEEDBACK_BUFFER_POINTER: p = ctx->feedback.buffer; break;
    case GL_SELECTION_BUFFER_POINTER: p = ctx->select.buffer; break;
    /* GL_KHR_debug (20.2); a function pointer travels as a data pointer on
     * every platform ilumina builds for (POSIX requires it of dlsym) */
    case GL_DEBUG_CALLBACK_FUNCTION: p = (void *)(uintptr_t)ctx->debug.callback; break;
    case GL_DEBUG_CALLBACK_USER_PARAM: p = (void *)ctx->debug.user_param; break;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (params)
        *params = p;
}

void il_glGetPointervEXT(GLenum pname, void **params) { call_glGetPointerv(pname, params); }

/* ---- drawing ---- */

void il_glArrayElement(GLint i)
{
    IL_GET_CONTEXT();
    if (arrays_prepare(ctx, i))
        array_element(ctx, i);
}

void il_glArrayElementEXT(GLint i) { call_glArrayElement(i); }

static int draw_check(struct il_context *ctx, GLenum mode, GLsizei count)
{
    if (mode > GL_POLYGON) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    if (count < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    if (ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return 0;
    }
    return 1;
}

/* Inside glBegin/glEnd while a list compiles and executes (5.4): the draw
 * is compiled all the same, then its execution fails. 1 if it was. */
static int compile_in_begin(struct il_context *ctx, void (*draw)(struct il_context *, const void *), const void *arg)
{
    if (!ctx->in_begin || !il_recording(ctx))
        return 0;
    ctx->list_mode = GL_COMPILE;
    draw(ctx, arg);
    ctx->list_mode = GL_COMPILE_AND_EXECUTE;
    il_error(ctx, GL_INVALID_OPERATION);
    return 1;
}

/* A display list compiles an array draw as one command (5.4): whole_primitive
 * marks its vertices so that replaying it inside glBegin/glEnd is an error
 * that draws nothing, as calling it there would be. */
/* Without a vertex array a draw makes no vertex (2.8): of its elements
 * only the last one's attributes remain current, so only it is read (the
 * same as reading them all, and a count of hundreds of millions costs
 * nothing). Still a primitive of its own, as the draw is. */
static void draw_without_vertices(struct il_context *ctx, GLenum mode, int64_t last)
{
    ctx->whole_primitive = GL_TRUE;
    call_glBegin(mode);
    if (last >= 0)
        array_element(ctx, (GLint)last);
    call_glEnd();
    ctx->whole_primitive = GL_FALSE;
}

static void draw_arrays(struct il_context *ctx, GLenum mode, GLint first, GLsizei count)
{
    if (!arrays_prepare(ctx, count > 0 ? (int64_t)first + count - 1 : -1))
        return;
    if (!ctx->client.array[IL_ARRAY_VERTEX].enabled) {
        draw_without_vertices(ctx, mode, count > 0 ? (int64_t)first + count - 1 : -1);
        return;
    }
    if (direct_ok(ctx)) {
        if (!begin_primitive(ctx, mode))
            return;
        fill_range(ctx, (size_t)first, (size_t)count);
        end_primitive(ctx);
        return;
    }
    ctx->whole_primitive = GL_TRUE;
    call_glBegin(mode);
    for (GLsizei i = 0; i < count; i++)
        array_element(ctx, first + i);
    call_glEnd();
    ctx->whole_primitive = GL_FALSE;
}

struct arrays_args { GLenum mode; GLint first; GLsizei count; };
static void draw_arrays_args(struct il_context *ctx, const void *p)
{
    const struct arrays_args *a = p;
    draw_arrays(ctx, a->mode, a->first, a->count);
}

void il_glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    IL_GET_CONTEXT();
    struct arrays_args args = { mode, first, count };
    if (mode <= GL_POLYGON && count >= 0 && first >= 0 && compile_in_begin(ctx, draw_arrays_args, &args))
        return;
    if (!draw_check(ctx, mode, count) || first < 0)
        return;
    draw_arrays(ctx, mode, first, count);
}

void il_glDrawArraysEXT(GLenum mode, GLint first, GLsizei count) { call_glDrawArrays(mode, first, count); }

static int index_size(GLenum type)
{
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
}

static GLuint element(GLenum type, const void *indices, GLsizei i)
{
    if (type == GL_UNSIGNED_BYTE) return ((const GLubyte *)indices)[i];
    if (type == GL_UNSIGNED_SHORT) return ((const GLushort *)indices)[i];
    return ((const GLuint *)indices)[i];
}

/* Each vertex the elements name once into the batch (those from the
 * lowest to the highest index), lit once, then the primitives by index.
 * 0 if the range is too sparse for that to pay (or memory is short): the
 * caller draws element by element. */
/* The lowest and highest of count indices (count >= 1). */
static void index_range(GLenum type, const void *indices, GLsizei count, GLuint *lo, GLuint *hi)
{
    GLuint l = 0xffffffffu, h = 0;
    if (type == GL_UNSIGNED_INT && ((uintptr_t)indices & 3) == 0) {
        const GLuint *p = indices;
        for (GLsizei i = 0; i < count; i++) {
            l = p[i] < l ? p[i] : l;
            h = p[i] > h ? p[i] : h;
        }
    } else {
        for (GLsizei i = 0; i < count; i++) {
            GLuint e = element(type, indices, i);
            l = e < l ? e : l;
            h = e > h ? e : h;
        }
    }
    *lo = l;
    *hi = h;
}

static int draw_elements_direct(struct il_context *ctx, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    if (count == 0)
        return 0;
    GLuint lo, hi;
    index_range(type, indices, count, &lo, &hi);
    if (hi > 0x7fffffffu || (size_t)(hi - lo) > 4 * (size_t)count + 1024)
        return 0;
    /* the indices relative to the lowest: the caller's own when they are
     * already (aligned 32-bit indices from 0), else in the context's
     * buffer, kept from draw to draw */
    const uint32_t *el;
    if (type == GL_UNSIGNED_INT && lo == 0 && ((uintptr_t)indices & 3) == 0) {
        el = indices;
    } else {
        if (ctx->element_cap < (size_t)count) {
            uint32_t *buf = realloc(ctx->element_buf, (size_t)count * sizeof *buf);
            if (!buf)
                return 0;
            ctx->element_buf = buf;
            ctx->element_cap = (size_t)count;
        }
        for (GLsizei i = 0; i < count; i++)
            ctx->element_buf[i] = element(type, indices, i) - lo;
        el = ctx->element_buf;
    }
    if (begin_primitive(ctx, mode)) {
        fill_range(ctx, lo, (size_t)(hi - lo) + 1);
        /* the current values are those of the last element drawn */
        fill_vertex(ctx, element(type, indices, count - 1), 0);
        struct il_batch *b = ctx->batch;
        ctx->in_begin = GL_FALSE;
        if (b->failed) {
            il_error(ctx, GL_OUT_OF_MEMORY);
        } else if (framebuffer_ready(ctx->draw_fb)) {
            batch_light_pending(ctx);
            pipeline_draw_indexed(ctx, mode, el, (size_t)count);
        }
        batch_reset(b);
    }
    return 1;
}

/* 2.9.2: with a buffer bound to ELEMENT_ARRAY_BUFFER, indices is an
 * offset in it: where the count indices are, or NULL after
 * GL_INVALID_OPERATION when the buffer is mapped or they do not all lie
 * inside it (README: never a read outside). Without, the caller's
 * pointer (NULL: nothing is drawn). */
static const void *resolve_indices(struct il_context *ctx, GLsizei count, GLenum type, const void *indices)
{
    const struct il_buffer *b = ctx->client.element_buffer;
    if (!b)
        return indices;
    uint64_t offset = (uintptr_t)indices, bytes = (uint64_t)count * (uint64_t)index_size(type);
    if (b->mapped || (bytes && (offset > b->size || bytes > b->size - offset))) { /* no index: none read */
        il_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    return b->data + offset;
}

static void draw_elements(struct il_context *ctx, GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    if (!(indices = resolve_indices(ctx, count, type, indices)))
        return;
    int64_t hi = -1; /* the highest index, when arrays in buffers must hold it */
    if (count > 0 && arrays_in_buffers(ctx)) {
        GLuint lo, h;
        index_range(type, indices, count, &lo, &h);
        hi = h;
    }
    if (!arrays_prepare(ctx, hi))
        return;
    if (!ctx->client.array[IL_ARRAY_VERTEX].enabled) {
        draw_without_vertices(ctx, mode, count > 0 ? (int64_t)element(type, indices, count - 1) : -1);
        return;
    }
    if (direct_ok(ctx) && draw_elements_direct(ctx, mode, count, type, indices))
        return;
    ctx->whole_primitive = GL_TRUE;
    call_glBegin(mode);
    for (GLsizei i = 0; i < count; i++) {
        GLuint e;
        if (type == GL_UNSIGNED_BYTE) e = ((const GLubyte *)indices)[i];
        else if (type == GL_UNSIGNED_SHORT) e = ((const GLushort *)indices)[i];
        else e = ((const GLuint *)indices)[i];
        array_element(ctx, e > 0x7fffffffu ? -1 : (GLint)e);
    }
    call_glEnd();
    ctx->whole_primitive = GL_FALSE;
}

struct elements_args { GLenum mode; GLsizei count; GLenum type; const void *indices; };
static void draw_elements_args(struct il_context *ctx, const void *p)
{
    const struct elements_args *a = p;
    draw_elements(ctx, a->mode, a->count, a->type, a->indices);
}

void il_glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    IL_GET_CONTEXT();
    struct elements_args args = { mode, count, type, indices };
    if (mode <= GL_POLYGON && count >= 0 && index_size(type) && compile_in_begin(ctx, draw_elements_args, &args))
        return;
    if (!draw_check(ctx, mode, count))
        return;
    if (!index_size(type)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    draw_elements(ctx, mode, count, type, indices);
}

void il_glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                              const void *indices)
{
    IL_GET_CONTEXT();
    if (!draw_check(ctx, mode, count))
        return;
    if (end < start) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!index_size(type)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* indices outside [start, end] are drawn all the same */
    draw_elements(ctx, mode, count, type, indices);
}

void il_glMultiDrawArrays(GLenum mode, const GLint *first, const GLsizei *count, GLsizei primcount)
{
    IL_GET_CONTEXT();
    if (!draw_check(ctx, mode, primcount)) /* the mode's and glBegin's errors, whatever primcount is */
        return;
    for (GLsizei p = 0; first && count && p < primcount; p++)
        if (draw_check(ctx, mode, count[p]) && first[p] >= 0)
            draw_arrays(ctx, mode, first[p], count[p]);
}

void il_glMultiDrawElements(GLenum mode, const GLsizei *count, GLenum type,
                                              const void *const *indices, GLsizei primcount)
{
    IL_GET_CONTEXT();
    if (!draw_check(ctx, mode, primcount)) /* the mode's and glBegin's errors, whatever primcount is */
        return;
    if (!index_size(type)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    for (GLsizei p = 0; count && indices && p < primcount; p++)
        if (draw_check(ctx, mode, count[p]))
            draw_elements(ctx, mode, count[p], type, indices[p]);
}

/* ---- glInterleavedArrays (2.8, table 2.5) ---- */

void il_glInterleavedArrays(GLenum format, GLsizei stride, const void *pointer)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    /* et ec en, st sc sv, tc, pc pn pv (in bytes), s (bytes) */
    static const struct { GLenum f; int et, ec, en, st, sc, sv; GLenum tc; int pc, pn, pv, s; } t[] = {
        { GL_V2F, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 8 },
        { GL_V3F, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 12 },
        { GL_C4UB_V2F, 0, 1, 0, 0, 4, 2, GL_UNSIGNED_BYTE, 0, 0, 4, 12 },
        { GL_C4UB_V3F, 0, 1, 0, 0, 4, 3, GL_UNSIGNED_BYTE, 0, 0, 4, 16 },
        { GL_C3F_V3F, 0, 1, 0, 0, 3, 3, GL_FLOAT, 0, 0, 12, 24 },
        { GL_N3F_V3F, 0, 0, 1, 0, 0, 3, 0, 0, 0, 12, 24 },
        { GL_C4F_N3F_V3F, 0, 1, 1, 0, 4, 3, GL_FLOAT, 0, 16, 28, 40 },
        { GL_T2F_V3F, 1, 0, 0, 2, 0, 3, 0, 0, 0, 8, 20 },
        { GL_T4F_V4F, 1, 0, 0, 4, 0, 4, 0, 0, 0, 16, 32 },
        { GL_T2F_C4UB_V3F, 1, 1, 0, 2, 4, 3, GL_UNSIGNED_BYTE, 8, 0, 12, 24 },
        { GL_T2F_C3F_V3F, 1, 1, 0, 2, 3, 3, GL_FLOAT, 8, 0, 20, 32 },
        { GL_T2F_N3F_V3F, 1, 0, 1, 2, 0, 3, 0, 0, 8, 20, 32 },
        { GL_T2F_C4F_N3F_V3F, 1, 1, 1, 2, 4, 3, GL_FLOAT, 8, 24, 36, 48 },
        { GL_T4F_C4F_N3F_V4F, 1, 1, 1, 4, 4, 4, GL_FLOAT, 16, 32, 44, 60 },
    };
    int k = -1;
    for (int i = 0; i < (int)(sizeof t / sizeof t[0]); i++)
        if (t[i].f == format) k = i;
    if (k < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (stride < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    GLsizei s = stride ? stride : t[k].s;
    /* with a buffer bound, pointer is an offset: integer arithmetic */
    uintptr_t p = (uintptr_t)pointer;
    struct il_array *a = ctx->client.array;
    a[IL_ARRAY_EDGEFLAG].enabled = a[IL_ARRAY_INDEX].enabled = a[IL_ARRAY_SECONDARY].enabled = GL_FALSE;
    a[IL_ARRAY_FOGCOORD].enabled = GL_FALSE;
    struct il_array *tc = &a[TEXCOORD_ARRAY];
    tc->enabled = (GLboolean)t[k].et;
    if (t[k].et) { tc->size = t[k].st; tc->type = GL_FLOAT; tc->stride = s; tc->pointer = (const void *)p; array_take_buffer(ctx, tc); }
    a[IL_ARRAY_COLOR].enabled = (GLboolean)t[k].ec;
    if (t[k].ec) { a[IL_ARRAY_COLOR].size = t[k].sc; a[IL_ARRAY_COLOR].type = t[k].tc; a[IL_ARRAY_COLOR].stride = s; a[IL_ARRAY_COLOR].pointer = (const void *)(p + (uintptr_t)t[k].pc); array_take_buffer(ctx, &a[IL_ARRAY_COLOR]); }
    a[IL_ARRAY_NORMAL].enabled = (GLboolean)t[k].en;
    if (t[k].en) { a[IL_ARRAY_NORMAL].size = 3; a[IL_ARRAY_NORMAL].type = GL_FLOAT; a[IL_ARRAY_NORMAL].stride = s; a[IL_ARRAY_NORMAL].pointer = (const void *)(p + (uintptr_t)t[k].pn); array_take_buffer(ctx, &a[IL_ARRAY_NORMAL]); }
    a[IL_ARRAY_VERTEX].enabled = GL_TRUE;
    a[IL_ARRAY_VERTEX].size = t[k].sv; a[IL_ARRAY_VERTEX].type = GL_FLOAT; a[IL_ARRAY_VERTEX].stride = s;
    a[IL_ARRAY_VERTEX].pointer = (const void *)(p + (uintptr_t)t[k].pv);
    array_take_buffer(ctx, &a[IL_ARRAY_VERTEX]);
}

/* ---- the client attribute stack ---- */

void il_glPushClientAttrib(GLbitfield mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->client_attrib_depth >= IL_MAX_CLIENT_ATTRIB_DEPTH) {
        il_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    ctx->client_attrib[ctx->client_attrib_depth].mask = mask;
    ctx->client_attrib[ctx->client_attrib_depth].saved = ctx->client;
    buffer_client_pushed(&ctx->client_attrib[ctx->client_attrib_depth].saved); /* its own references */
    ctx->client_attrib_depth++;
}

void il_glPopClientAttrib(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->client_attrib_depth <= 0) {
        il_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    ctx->client_attrib_depth--;
    GLbitfield m = ctx->client_attrib[ctx->client_attrib_depth].mask;
    struct il_client_state *o = &ctx->client_attrib[ctx->client_attrib_depth].saved;
    if (m & GL_CLIENT_PIXEL_STORE_BIT) {
        ctx->client.pack = o->pack;
        ctx->client.unpack = o->unpack;
    }
    if (m & GL_CLIENT_VERTEX_ARRAY_BIT)
        for (int k = 0; k < IL_ARRAY_COUNT; k++) { /* the buffer bindings below, with their references */
            struct il_buffer *b = ctx->client.array[k].buffer;
            ctx->client.array[k] = o->array[k];
            ctx->client.array[k].buffer = b;
        }
    /* the bindings of the vertex array group (GL 1.5 table 6.8): the
     * arrays', ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER */
    buffer_client_popped(ctx, o, (m & GL_CLIENT_VERTEX_ARRAY_BIT) != 0);
}
