/* debug.c: GL_KHR_debug's commands (GL 4.6 compatibility profile, chapter
 * 20: 20.2 the callback, 20.3 and 20.9 the log, 20.4 DebugMessageControl,
 * 20.5 DebugMessageInsert, 20.6 debug groups, 20.7 labels).
 *
 * Each command validates, then stores with functions that cannot fail
 * (memory is found first: OUT_OF_MEMORY leaves the state as it was). The
 * messages themselves, their log and the volume control are state/debug.c.
 *
 * None of these commands is compiled into a display list (commands.txt:
 * exec). KHR_debug names DebugMessageControl, DebugMessageInsert,
 * DebugMessageCallback and GetDebugMessageLog; the label and group queries
 * return values; and groups and labels, as in Mesa, act on the command
 * stream and the objects as the program issues them. Like every command
 * outside 2.6.3's list, each is INVALID_OPERATION between glBegin and
 * glEnd; none reads what the rasterizer reads, so none draws the queued
 * triangles first. */
#include "api/api.h"
#include "api/buffer.h"
#include "api/fbo.h"

#include "api/texture.h"
#include "state/debug.h"

#include <stdlib.h>
#include <string.h>

#define DEBUG_OUTSIDE_BEGIN_END(ret) \
    do { \
        if (ctx->in_begin) { il_error(ctx, GL_INVALID_OPERATION); return ret; } \
    } while (0)

/* The length of a string given as (length, s): length itself, or for a
 * negative length the characters before the NUL, counted up to limit at
 * most (a longer string is an error, whose length need not be known). */
static GLsizei given_length(GLsizei length, const char *s, GLsizei limit)
{
    if (length >= 0)
        return length;
    GLsizei n = 0;
    while (n < limit && s[n])
        n++;
    return n;
}

static struct il_debug_control *active_control(struct il_context *ctx)
{
    return &ctx->debug.group[ctx->debug.depth - 1].control;
}

/* ---- 20.2, 20.4, 20.5 ---- */

void il_glDebugMessageCallback(GLDEBUGPROC callback, const void *userParam)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    ctx->debug.callback = callback;
    ctx->debug.user_param = userParam;
}

void il_glDebugMessageControl(GLenum source, GLenum type, GLenum severity, GLsizei count, const GLuint *ids,
                              GLboolean enabled)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    /* the spec orders no errors; Mesa's order: the count, then the enums */
    if (count < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    int s = source == GL_DONT_CARE ? -1 : debug_source_index(source);
    int t = type == GL_DONT_CARE ? -1 : debug_type_index(type);
    int v = severity == GL_DONT_CARE ? -1 : debug_severity_index(severity);
    if ((source != GL_DONT_CARE && s < 0) || (type != GL_DONT_CARE && t < 0) ||
        (severity != GL_DONT_CARE && v < 0)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    /* ids name messages of one (source, type), at any severity */
    if (count > 0 && (s < 0 || t < 0 || v >= 0)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    struct il_debug_control *c = active_control(ctx);
    if (count == 0) {
        debug_control_set(c, s, t, v, enabled ? GL_TRUE : GL_FALSE);
        return;
    }
    if (!ids)
        return; /* nothing to read: ilumina's choice, where a driver would crash */
    if (!debug_control_reserve(c, (size_t)count)) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    debug_control_set_ids(c, s, t, ids, count, enabled ? GL_TRUE : GL_FALSE);
}

void il_glDebugMessageInsert(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                             const GLchar *buf)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    /* the program's sources only, and any type but the groups' (KHR_debug's
     * New Tokens), whatever DEBUG_OUTPUT is: 20.5's "discarded and do not
     * generate an error" is of the discarding, as in Mesa */
    int t = debug_type_index(type);
    if ((source != GL_DEBUG_SOURCE_APPLICATION && source != GL_DEBUG_SOURCE_THIRD_PARTY) || t < 0 ||
        type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP || debug_severity_index(severity) < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!buf) { /* ilumina's choice: no message to read */
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    GLsizei n = given_length(length, buf, IL_MAX_DEBUG_MESSAGE_LENGTH);
    if (n >= IL_MAX_DEBUG_MESSAGE_LENGTH) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    debug_message(ctx, source, type, id, severity, n, buf);
}

/* ---- 20.9: the log ---- */

GLuint il_glGetDebugMessageLog(GLuint count, GLsizei bufSize, GLenum *sources, GLenum *types, GLuint *ids,
                               GLenum *severities, GLsizei *lengths, GLchar *messageLog)
{
    IL_GET_CONTEXT(0);
    DEBUG_OUTSIDE_BEGIN_END(0);
    if (bufSize < 0 && messageLog) {
        il_error(ctx, GL_INVALID_VALUE);
        return 0;
    }
    struct il_debug *d = &ctx->debug;
    GLuint fetched = 0;
    size_t used = 0;
    while (fetched < count && d->log_count > 0) {
        struct il_debug_message *m = &d->log[d->log_first];
        if (messageLog) {
            /* a message that does not fit, NUL included, stays, and so do
             * those after it */
            if ((size_t)bufSize - used < (size_t)m->length)
                break;
            memcpy(messageLog + used, m->text, (size_t)m->length);
            used += (size_t)m->length;
        }
        if (sources) sources[fetched] = m->source;
        if (types) types[fetched] = m->type;
        if (ids) ids[fetched] = m->id;
        if (severities) severities[fetched] = m->severity;
        if (lengths) lengths[fetched] = m->length;
        free(m->text);
        m->text = NULL;
        d->log_first = (d->log_first + 1) % IL_MAX_DEBUG_LOGGED_MESSAGES;
        d->log_count--;
        fetched++;
    }
    return fetched;
}

/* ---- 20.6: debug groups ---- */

void il_glPushDebugGroup(GLenum source, GLuint id, GLsizei length, const GLchar *message)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    if (source != GL_DEBUG_SOURCE_APPLICATION && source != GL_DEBUG_SOURCE_THIRD_PARTY) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!message) { /* ilumina's choice, as for DebugMessageInsert */
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    /* GL 4.6 checks every length, as Mesa does; KHR_debug names only the
     * NUL-terminated one */
    GLsizei n = given_length(length, message, IL_MAX_DEBUG_MESSAGE_LENGTH);
    if (n >= IL_MAX_DEBUG_MESSAGE_LENGTH) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_debug *d = &ctx->debug;
    if (d->depth == IL_MAX_DEBUG_GROUP_STACK_DEPTH) {
        il_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    struct il_debug_group *g = &d->group[d->depth];
    char *copy = malloc((size_t)n + 1);
    if (!copy || !debug_control_copy(&g->control, active_control(ctx))) {
        free(copy);
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    memcpy(copy, message, (size_t)n);
    copy[n] = '\0';
    /* the message goes out under the control of the group it leaves, as
     * the pop's goes out under the group it returns to (KHR_debug's first
     * example shows both) */
    debug_message(ctx, source, GL_DEBUG_TYPE_PUSH_GROUP, id, GL_DEBUG_SEVERITY_NOTIFICATION, n, copy);
    g->source = source;
    g->id = id;
    g->message = copy;
    g->length = n;
    d->depth++;
}

void il_glPopDebugGroup(void)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    struct il_debug *d = &ctx->debug;
    if (d->depth == 1) {
        il_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    struct il_debug_group *g = &d->group[--d->depth];
    debug_control_free(&g->control);
    debug_message(ctx, g->source, GL_DEBUG_TYPE_POP_GROUP, g->id, GL_DEBUG_SEVERITY_NOTIFICATION, g->length,
                  g->message);
    free(g->message);
    g->message = NULL;
}

/* ---- 20.7: labels ---- */

/* The object name names in ns (lock held), or NULL: a generated texture
 * name is no object until first bound (3.8.12, as glAreTexturesResident
 * and Mesa have it), nor a buffer, renderbuffer or framebuffer name
 * (2.9, ARB_framebuffer_object 4.4.1, 4.4.2.1: they "acquire state and
 * type only when they are first bound"), a generated query name none until
 * its first glBeginQuery (4.1.7). */
static struct il_named *label_object(struct il_names *ns, GLenum identifier, GLuint name)
{
    struct il_named *o = name ? names_lookup(ns, name) : NULL;
    if (o && identifier == GL_BUFFER && !IL_CONTAINER_OF(o, struct il_buffer, named)->is_object)
        return NULL; /* the same for a buffer (GL 1.5 2.9) */
    if (o && identifier == GL_QUERY && !query_is_object(o)) /* a name only generated (4.1.7) */
        return NULL;
    if (o && identifier == GL_RENDERBUFFER && !IL_CONTAINER_OF(o, struct il_renderbuffer, named)->used)
        return NULL;
    if (o && identifier == GL_FRAMEBUFFER && !IL_CONTAINER_OF(o, struct il_fbo, named)->used)
        return NULL;
    return o && identifier == GL_TEXTURE && !texture_is_object(o) ? NULL : o;
}

/* The namespace of the objects identifier names; NULL with *error set
 * when it names none: INVALID_ENUM for a token outside table 20.4 (and
 * PROGRAM_PIPELINE, which KHR_debug removes from it where program pipelines
 * are not supported), INVALID_VALUE for a kind of object ilumina does not
 * have, so that no name is the name of one. */
static struct il_names *label_names(struct il_context *ctx, GLenum identifier, GLenum *error)
{
    switch (identifier) {
    case GL_TEXTURE: return ctx->share->names[IL_NAMES_TEXTURES];
    case GL_DISPLAY_LIST: return ctx->share->names[IL_NAMES_LISTS];
    case GL_BUFFER: return ctx->share->names[IL_NAMES_BUFFERS];
    case GL_QUERY: return ctx->queries; /* the context's own */
    case GL_RENDERBUFFER: return ctx->share->names[IL_NAMES_RENDERBUFFERS];
    case GL_FRAMEBUFFER: return ctx->share->names[IL_NAMES_FRAMEBUFFERS];
    case GL_SHADER: case GL_PROGRAM: case GL_VERTEX_ARRAY:
    case GL_TRANSFORM_FEEDBACK: case GL_SAMPLER:
        *error = GL_INVALID_VALUE;
        return NULL;
    default:
        *error = GL_INVALID_ENUM;
        return NULL;
    }
}

void il_glObjectLabel(GLenum identifier, GLuint name, GLsizei length, const GLchar *label)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    GLenum error = GL_NO_ERROR;
    struct il_names *ns = label_names(ctx, identifier, &error);
    if (!ns) {
        il_error(ctx, error);
        return;
    }
    GLsizei n = label ? given_length(length, label, IL_MAX_LABEL_LENGTH) : 0;
    if (n >= IL_MAX_LABEL_LENGTH) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    char *copy = NULL; /* a NULL label, or an empty one, is the empty label */
    if (n > 0) {
        copy = malloc((size_t)n + 1);
        if (!copy) {
            il_error(ctx, GL_OUT_OF_MEMORY);
            return;
        }
        memcpy(copy, label, (size_t)n);
        copy[n] = '\0';
    }
    names_lock(ns);
    struct il_named *o = label_object(ns, identifier, name);
    error = o || (identifier == GL_DISPLAY_LIST && name && names_used(ns, name)) ? GL_NO_ERROR : GL_INVALID_VALUE;
    if (!o && !error && copy) {
        /* a name glGenLists reserved is an empty list (5.4), which now
         * needs an object to hold its label */
        o = list_create_empty();
        if (o && !names_insert(ns, name, o)) {
            named_release(&list_kind, o);
            o = NULL;
        }
        if (!o)
            error = GL_OUT_OF_MEMORY;
    }
    if (o && !error) {
        free(o->label);
        o->label = copy;
        copy = NULL;
    }
    names_unlock(ns);
    free(copy);
    if (error)
        il_error(ctx, error);
}

/* 20.9: at most bufSize - 1 characters and a NUL into label; their number
 * into length; with no label buffer, the whole label's length. */
static void copy_label(const char *src, GLsizei bufSize, GLsizei *length, GLchar *label)
{
    GLsizei n = src ? (GLsizei)strlen(src) : 0;
    if (label) {
        if (bufSize == 0) {
            n = 0; /* nothing written, not even the NUL */
        } else {
            if (n > bufSize - 1)
                n = bufSize - 1;
            memcpy(label, src ? src : "", (size_t)n);
            label[n] = '\0';
        }
    }
    if (length)
        *length = n;
}

void il_glGetObjectLabel(GLenum identifier, GLuint name, GLsizei bufSize, GLsizei *length, GLchar *label)
{
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    if (bufSize < 0) { /* GL 4.6, 20.9; before the identifier, as in Mesa */
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    GLenum error = GL_NO_ERROR;
    struct il_names *ns = label_names(ctx, identifier, &error);
    if (!ns) {
        il_error(ctx, error);
        return;
    }
    names_lock(ns);
    struct il_named *o = label_object(ns, identifier, name);
    int exists = o || (identifier == GL_DISPLAY_LIST && name && names_used(ns, name));
    if (exists)
        copy_label(o ? o->label : NULL, bufSize, length, label);
    names_unlock(ns);
    if (!exists)
        il_error(ctx, GL_INVALID_VALUE);
}

/* ilumina has no sync objects, so no pointer names one (20.7) */
void il_glObjectPtrLabel(const void *ptr, GLsizei length, const GLchar *label)
{
    (void)ptr; (void)length; (void)label;
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    il_error(ctx, GL_INVALID_VALUE);
}

void il_glGetObjectPtrLabel(const void *ptr, GLsizei bufSize, GLsizei *length, GLchar *label)
{
    (void)ptr; (void)bufSize; (void)length; (void)label;
    IL_GET_CONTEXT();
    DEBUG_OUTSIDE_BEGIN_END();
    il_error(ctx, GL_INVALID_VALUE);
}
