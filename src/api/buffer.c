/* buffer.c: buffer objects (GL 1.5 section 2.9; ARB_vertex_buffer_object,
 * whose ARB names are the same commands).
 *
 * Objects are named in the share group's namespace (state/names.h), so
 * contexts created with a share list share them, as they share textures.
 * Every binding holds a reference: ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER
 * (2.9), each vertex array's own *_ARRAY_BUFFER_BINDING, taken when its
 * pointer command is made (2.9.1, api/arrays.c), and the copies of them a
 * glPushClientAttrib entry keeps. A buffer deleted while another context
 * has it bound lives until that context lets go; deleting it unbinds it
 * from every binding of the current context (2.9) and unmaps it.
 *
 * A buffer's data store is plain memory of BUFFER_SIZE bytes (zeros where
 * nothing was written); glMapBuffer hands out that memory itself. The
 * draws that read from buffers, and their bounds (an offset or range past
 * a buffer's end is GL_INVALID_OPERATION, never a read outside it), are in
 * api/arrays.c. */
#include "api/buffer.h"

#include "api/api.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- objects ---- */

static struct il_names *buffer_names(const struct il_context *ctx) { return ctx->share->names[IL_NAMES_BUFFERS]; }

static void buffer_free(struct il_named *o)
{
    struct il_buffer *b = IL_CONTAINER_OF(o, struct il_buffer, named);
    free(b->data);
    free(b);
}

/* table 2.7's initial state: no data store yet (size 0) */
static struct il_named *buffer_create(GLuint name)
{
    struct il_buffer *b = calloc(1, sizeof *b);
    if (!b)
        return NULL;
    named_init(&b->named);
    b->name = name;
    b->usage = GL_STATIC_DRAW;
    b->access = GL_READ_WRITE;
    return &b->named;
}

const struct il_names_kind buffer_kind = { .free = buffer_free, .create = buffer_create };

void buffer_retain(struct il_buffer *b)
{
    if (b)
        named_retain(&b->named);
}

void buffer_release(struct il_buffer *b)
{
    if (b)
        named_release(&buffer_kind, &b->named);
}

static struct il_buffer *lookup(const struct il_names *ns, GLuint name)
{
    struct il_named *o = names_lookup(ns, name);
    return o ? IL_CONTAINER_OF(o, struct il_buffer, named) : NULL;
}

/* *slot takes b (a reference of its own), the buffer it held is let go */
static void rebind(struct il_buffer **slot, struct il_buffer *b)
{
    buffer_retain(b);
    struct il_buffer *old = *slot;
    *slot = b;
    buffer_release(old);
}

/* ---- client state ---- */

static void client_bindings(struct il_client_state *c, struct il_buffer ***slots, int *n)
{
    int k = 0;
    slots[k++] = &c->array_buffer;
    slots[k++] = &c->element_buffer;
    for (int a = 0; a < IL_ARRAY_COUNT; a++)
        slots[k++] = &c->array[a].buffer;
    *n = k;
}

enum { BINDINGS = 2 + IL_ARRAY_COUNT };

void buffer_client_pushed(struct il_client_state *saved)
{
    struct il_buffer **slots[BINDINGS];
    int n;
    client_bindings(saved, slots, &n);
    for (int i = 0; i < n; i++)
        buffer_retain(*slots[i]);
}

void buffer_client_popped(struct il_context *ctx, struct il_client_state *saved, int vertex_array_bit)
{
    struct il_buffer **from[BINDINGS], **to[BINDINGS];
    int n;
    client_bindings(saved, from, &n);
    client_bindings(&ctx->client, to, &n);
    for (int i = 0; i < n; i++) {
        struct il_buffer *b = *from[i];
        *from[i] = NULL;
        if (vertex_array_bit) {
            /* a binding to a buffer deleted since the push is 0 now, as
             * deleting it made the current context's */
            rebind(to[i], b && !b->deleted ? b : NULL);
        }
        buffer_release(b);
    }
}

void buffer_context_end(struct il_context *ctx)
{
    for (int d = 0; d < ctx->client_attrib_depth; d++) {
        struct il_buffer **slots[BINDINGS];
        int n;
        client_bindings(&ctx->client_attrib[d].saved, slots, &n);
        for (int i = 0; i < n; i++) {
            buffer_release(*slots[i]);
            *slots[i] = NULL;
        }
    }
    ctx->client_attrib_depth = 0;
    struct il_buffer **slots[BINDINGS];
    int n;
    client_bindings(&ctx->client, slots, &n);
    for (int i = 0; i < n; i++)
        rebind(slots[i], NULL);
}

/* ---- targets ---- */

/* The binding target names (2.9: ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER), or
 * NULL after GL_INVALID_ENUM. */
static struct il_buffer **target_slot(struct il_context *ctx, GLenum target)
{
    switch (target) {
    case GL_ARRAY_BUFFER: return &ctx->client.array_buffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx->client.element_buffer;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
}

/* The buffer bound to target, or NULL after the error: INVALID_ENUM for a
 * bad target, INVALID_OPERATION when 0 is bound (2.9: the data commands
 * act on the bound buffer, and there is none). */
static struct il_buffer *bound(struct il_context *ctx, GLenum target)
{
    struct il_buffer **slot = target_slot(ctx, target);
    if (!slot)
        return NULL;
    if (!*slot)
        il_error(ctx, GL_INVALID_OPERATION);
    return *slot;
}

/* ---- objects (2.9) ---- */

void il_glGenBuffers(GLsizei n, GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    generate_names(ctx, buffer_names(ctx), n, names);
}

void il_glDeleteBuffers(GLsizei n, const GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_names *ns = buffer_names(ctx);
    names_lock(ns);
    for (GLsizei i = 0; names && i < n; i++) {
        struct il_buffer *b = lookup(ns, names[i]);
        if (!b)
            continue; /* 0 and unused names are silently ignored */
        /* 2.9: a mapped buffer is unmapped; the current context's bindings
         * to it revert to 0 (other contexts' keep it until they let go) */
        b->mapped = GL_FALSE;
        struct il_buffer **slots[BINDINGS];
        int k;
        client_bindings(&ctx->client, slots, &k);
        for (int j = 0; j < k; j++)
            if (*slots[j] == b)
                rebind(slots[j], NULL);
        b->deleted = GL_TRUE;
        names_remove(ns, names[i]);
    }
    names_unlock(ns);
}

GLboolean il_glIsBuffer(GLuint name)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    struct il_names *ns = buffer_names(ctx);
    names_lock(ns);
    const struct il_buffer *b = lookup(ns, name);
    GLboolean is = b && b->is_object; /* a name only generated is not yet a buffer */
    names_unlock(ns);
    return is;
}

void il_glBindBuffer(GLenum target, GLuint name)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_buffer **slot = target_slot(ctx, target);
    if (!slot)
        return;
    if (name == 0) {
        rebind(slot, NULL);
        return;
    }
    struct il_names *ns = buffer_names(ctx);
    names_lock(ns);
    struct il_named *o = names_obtain(ns, name); /* 2.9: binding an unused name creates its buffer */
    struct il_buffer *b = o ? IL_CONTAINER_OF(o, struct il_buffer, named) : NULL;
    if (b) {
        b->is_object = GL_TRUE;
        rebind(slot, b);
    } else {
        il_error(ctx, GL_OUT_OF_MEMORY);
    }
    names_unlock(ns);
}

/* ---- data (2.9) ---- */

static int usage_ok(GLenum usage)
{
    switch (usage) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY:
        return 1;
    default:
        return 0;
    }
}

void il_glBufferData(GLenum target, GLsizeiptr size, const void *data, GLenum usage)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    /* the errors in Mesa's order (the specification gives none) */
    struct il_buffer *b = bound(ctx, target);
    if (!b)
        return;
    if (size < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!usage_ok(usage)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* a new store, the old one kept until it exists; zeros where no data */
    unsigned char *store = (uint64_t)size <= SIZE_MAX ? calloc((size_t)size ? (size_t)size : 1, 1) : NULL;
    if (!store) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    if (data && size)
        memcpy(store, data, (size_t)size);
    free(b->data);
    b->data = store;
    b->size = (size_t)size;
    b->usage = usage;
    /* table 2.8: the buffer is unmapped, its access READ_WRITE */
    b->access = GL_READ_WRITE;
    b->mapped = GL_FALSE;
}

/* The bound buffer for a glBufferSubData/glGetBufferSubData of size bytes
 * at offset, or NULL after the error (2.9: INVALID_VALUE for a negative
 * offset or size or a range past the end; INVALID_OPERATION while
 * mapped). */
static struct il_buffer *sub_range(struct il_context *ctx, GLenum target, GLintptr offset, GLsizeiptr size)
{
    struct il_buffer *b = bound(ctx, target);
    if (!b)
        return NULL;
    if (offset < 0 || size < 0 || (uint64_t)offset > b->size || (uint64_t)size > b->size - (uint64_t)offset) {
        il_error(ctx, GL_INVALID_VALUE);
        return NULL;
    }
    if (b->mapped) {
        il_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    return b;
}

void il_glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void *data)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_buffer *b = sub_range(ctx, target, offset, size);
    if (b && data && size) /* a NULL pointer is ignored */
        memcpy(b->data + offset, data, (size_t)size);
}

void il_glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void *data)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_buffer *b = sub_range(ctx, target, offset, size);
    if (b && data && size)
        memcpy(data, b->data + offset, (size_t)size);
}

void *il_glMapBuffer(GLenum target, GLenum access)
{
    IL_GET_CONTEXT(NULL);
    IL_OUTSIDE_BEGIN_END(NULL);
    if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE) {
        il_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    struct il_buffer *b = bound(ctx, target);
    if (!b)
        return NULL;
    if (b->mapped) { /* 2.9: mapped already */
        il_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    if (!b->data && !(b->data = calloc(1, 1))) { /* a buffer never given a store */
        il_error(ctx, GL_OUT_OF_MEMORY);
        return NULL;
    }
    b->mapped = GL_TRUE;
    b->access = access;
    return b->data;
}

GLboolean il_glUnmapBuffer(GLenum target)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    struct il_buffer *b = bound(ctx, target);
    if (!b)
        return GL_FALSE;
    if (!b->mapped) {
        il_error(ctx, GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    b->mapped = GL_FALSE;
    return GL_TRUE; /* the store is memory: never corrupted */
}

void il_glGetBufferParameteriv(GLenum target, GLenum pname, GLint *params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    const struct il_buffer *b = bound(ctx, target);
    if (!b)
        return;
    if (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE && pname != GL_BUFFER_ACCESS && pname != GL_BUFFER_MAPPED) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    GLint v;
    switch (pname) {
    case GL_BUFFER_SIZE: v = b->size > INT32_MAX ? INT32_MAX : (GLint)b->size; break;
    case GL_BUFFER_USAGE: v = (GLint)b->usage; break;
    case GL_BUFFER_ACCESS: v = (GLint)b->access; break;
    default: v = b->mapped; break;
    }
    if (params)
        *params = v;
}

void il_glGetBufferPointerv(GLenum target, GLenum pname, void **params)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (pname != GL_BUFFER_MAP_POINTER) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct il_buffer *b = bound(ctx, target);
    if (!b)
        return;
    if (params)
        *params = b->mapped ? b->data : NULL;
}

/* ---- ARB_vertex_buffer_object's names ---- */

void il_glGenBuffersARB(GLsizei n, GLuint *names) { call_glGenBuffers(n, names); }
void il_glDeleteBuffersARB(GLsizei n, const GLuint *names) { call_glDeleteBuffers(n, names); }
GLboolean il_glIsBufferARB(GLuint name) { return call_glIsBuffer(name); }
void il_glBindBufferARB(GLenum target, GLuint name) { call_glBindBuffer(target, name); }
void il_glBufferDataARB(GLenum target, GLsizeiptrARB size, const void *data, GLenum usage)
{ call_glBufferData(target, size, data, usage); }
void il_glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, const void *data)
{ call_glBufferSubData(target, offset, size, data); }
void il_glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, void *data)
{ call_glGetBufferSubData(target, offset, size, data); }
void *il_glMapBufferARB(GLenum target, GLenum access) { return call_glMapBuffer(target, access); }
GLboolean il_glUnmapBufferARB(GLenum target) { return call_glUnmapBuffer(target); }
void il_glGetBufferParameterivARB(GLenum target, GLenum pname, GLint *params)
{ call_glGetBufferParameteriv(target, pname, params); }
void il_glGetBufferPointervARB(GLenum target, GLenum pname, void **params)
{ call_glGetBufferPointerv(target, pname, params); }
