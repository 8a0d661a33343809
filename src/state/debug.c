/* debug.c: debug output's messages, their log and their volume control
 * (GL_KHR_debug; GL 4.6 compatibility profile, 2.3.1 and 20.1-20.6).
 * See debug.h. */
#include "state/debug.h"

#include <stdlib.h>
#include <string.h>

int debug_source_index(GLenum source)
{
    return source >= GL_DEBUG_SOURCE_API && source <= GL_DEBUG_SOURCE_OTHER ? (int)(source - GL_DEBUG_SOURCE_API) : -1;
}

int debug_type_index(GLenum type)
{
    if (type >= GL_DEBUG_TYPE_ERROR && type <= GL_DEBUG_TYPE_OTHER)
        return (int)(type - GL_DEBUG_TYPE_ERROR);
    if (type >= GL_DEBUG_TYPE_MARKER && type <= GL_DEBUG_TYPE_POP_GROUP)
        return 6 + (int)(type - GL_DEBUG_TYPE_MARKER);
    return -1;
}

int debug_severity_index(GLenum severity)
{
    switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH: return 0;
    case GL_DEBUG_SEVERITY_MEDIUM: return 1;
    case GL_DEBUG_SEVERITY_LOW: return 2;
    case GL_DEBUG_SEVERITY_NOTIFICATION: return 3;
    default: return -1;
    }
}

void debug_init(struct il_debug *d)
{
    memset(d, 0, sizeof *d);
    d->depth = 1;
    /* 20.1: "all messages are initially enabled unless their assigned
     * severity is DEBUG_SEVERITY_LOW" */
    memset(d->group[0].control.mask, IL_DEBUG_ALL_SEVERITIES & ~(1 << 2), sizeof d->group[0].control.mask);
}

void debug_control_free(struct il_debug_control *c)
{
    free(c->ids);
    c->ids = NULL;
    c->n = c->cap = 0;
}

void debug_free(struct il_debug *d)
{
    for (int i = 0; i < d->log_count; i++)
        free(d->log[(d->log_first + i) % IL_MAX_DEBUG_LOGGED_MESSAGES].text);
    d->log_count = 0;
    for (int g = 0; g < d->depth; g++) {
        free(d->group[g].message);
        d->group[g].message = NULL;
        debug_control_free(&d->group[g].control);
    }
    d->depth = 1;
}

/* ---- volume control ---- */

/* The first entry of c->ids not before (ns, id). */
static size_t find_id(const struct il_debug_control *c, unsigned ns, GLuint id)
{
    size_t lo = 0, hi = c->n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        const struct il_debug_id *e = &c->ids[mid];
        if (e->ns < ns || (e->ns == ns && e->id < id))
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

int debug_enabled(const struct il_debug_control *c, int source, int type, GLuint id, int severity)
{
    unsigned ns = (unsigned)(source * IL_DEBUG_TYPES + type);
    unsigned mask = c->mask[ns];
    if (c->n) {
        size_t i = find_id(c, ns, id);
        if (i < c->n && c->ids[i].ns == ns && c->ids[i].id == id)
            mask = c->ids[i].mask;
    }
    return (mask >> severity) & 1;
}

void debug_control_set(struct il_debug_control *c, int source, int type, int severity, GLboolean enabled)
{
    int s0 = source < 0 ? 0 : source, s1 = source < 0 ? IL_DEBUG_SOURCES : source + 1;
    int t0 = type < 0 ? 0 : type, t1 = type < 0 ? IL_DEBUG_TYPES : type + 1;
    unsigned bits = severity < 0 ? IL_DEBUG_ALL_SEVERITIES : 1u << severity;
    for (int s = s0; s < s1; s++)
        for (int t = t0; t < t1; t++) {
            uint8_t *m = &c->mask[s * IL_DEBUG_TYPES + t];
            *m = (uint8_t)(enabled ? *m | bits : *m & ~bits);
        }
    /* the messages set by id change the same way; at every severity, they
     * become like the rest of their namespace and need no entry */
    size_t kept = 0;
    for (size_t i = 0; i < c->n; i++) {
        struct il_debug_id e = c->ids[i];
        int s = e.ns / IL_DEBUG_TYPES, t = e.ns % IL_DEBUG_TYPES;
        if (s >= s0 && s < s1 && t >= t0 && t < t1) {
            if (severity < 0)
                continue;
            e.mask = (uint8_t)(enabled ? e.mask | bits : e.mask & ~bits);
        }
        c->ids[kept++] = e;
    }
    c->n = kept;
}

int debug_control_reserve(struct il_debug_control *c, size_t more)
{
    if (c->cap - c->n >= more)
        return 1;
    size_t cap = c->cap ? c->cap : 8;
    while (cap - c->n < more) {
        if (cap > SIZE_MAX / 2 / sizeof *c->ids)
            return 0;
        cap *= 2;
    }
    struct il_debug_id *p = realloc(c->ids, cap * sizeof *p);
    if (!p)
        return 0;
    c->ids = p;
    c->cap = cap;
    return 1;
}

void debug_control_set_ids(struct il_debug_control *c, int source, int type, const GLuint *ids, GLsizei count,
                           GLboolean enabled)
{
    unsigned ns = (unsigned)(source * IL_DEBUG_TYPES + type);
    uint8_t mask = enabled ? IL_DEBUG_ALL_SEVERITIES : 0;
    for (GLsizei k = 0; k < count; k++) {
        size_t i = find_id(c, ns, ids[k]);
        if (i < c->n && c->ids[i].ns == ns && c->ids[i].id == ids[k]) {
            c->ids[i].mask = mask;
            continue;
        }
        memmove(&c->ids[i + 1], &c->ids[i], (c->n - i) * sizeof c->ids[0]);
        c->ids[i] = (struct il_debug_id){ .ns = (uint16_t)ns, .mask = mask, .id = ids[k] };
        c->n++;
    }
}

int debug_control_copy(struct il_debug_control *dst, const struct il_debug_control *src)
{
    memcpy(dst->mask, src->mask, sizeof dst->mask);
    dst->ids = NULL;
    dst->n = dst->cap = 0;
    if (!src->n)
        return 1;
    dst->ids = malloc(src->n * sizeof *dst->ids);
    if (!dst->ids)
        return 0;
    memcpy(dst->ids, src->ids, src->n * sizeof *dst->ids);
    dst->n = dst->cap = src->n;
    return 1;
}

/* ---- messages ---- */

static void log_message(struct il_debug *d, GLenum source, GLenum type, GLuint id, GLenum severity,
                        GLsizei length, const char *text)
{
    if (d->log_count == IL_MAX_DEBUG_LOGGED_MESSAGES)
        return; /* 20.3: discarded until the log is read */
    char *copy = malloc((size_t)length + 1);
    if (!copy)
        return; /* the extension lets an implementation log nothing */
    memcpy(copy, text, (size_t)length);
    copy[length] = '\0';
    struct il_debug_message *m = &d->log[(d->log_first + d->log_count) % IL_MAX_DEBUG_LOGGED_MESSAGES];
    *m = (struct il_debug_message){ source, type, severity, id, length + 1, copy };
    d->log_count++;
}

void debug_message(struct il_context *ctx, GLenum source, GLenum type, GLuint id, GLenum severity,
                   GLsizei length, const char *text)
{
    struct il_debug *d = &ctx->debug;
    if (!d->output || d->delivering)
        return;
    if (!debug_enabled(&d->group[d->depth - 1].control, debug_source_index(source), debug_type_index(type), id,
                       debug_severity_index(severity)))
        return;
    if (!d->callback) {
        log_message(d, source, type, id, severity, length, text);
        return;
    }
    /* the callback is given a NUL-terminated copy it may read during the
     * call (20.2), on this thread, before the command returns (20.8) */
    char buf[IL_MAX_DEBUG_MESSAGE_LENGTH];
    memcpy(buf, text, (size_t)length);
    buf[length] = '\0';
    d->delivering = 1;
    d->callback(source, type, id, severity, length, buf, d->user_param);
    d->delivering = 0;
}

void debug_error(struct il_context *ctx, GLenum error)
{
    const char *text; /* the error's name and its description in table 2.3 */
    switch (error) {
    case GL_INVALID_ENUM: text = "GL_INVALID_ENUM: enum argument out of range"; break;
    case GL_INVALID_VALUE: text = "GL_INVALID_VALUE: numeric argument out of range"; break;
    case GL_INVALID_OPERATION: text = "GL_INVALID_OPERATION: operation illegal in current state"; break;
    case GL_STACK_OVERFLOW: text = "GL_STACK_OVERFLOW: command would cause a stack overflow"; break;
    case GL_STACK_UNDERFLOW: text = "GL_STACK_UNDERFLOW: command would cause a stack underflow"; break;
    case GL_OUT_OF_MEMORY: text = "GL_OUT_OF_MEMORY: not enough memory left to execute command"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION:
        text = "GL_INVALID_FRAMEBUFFER_OPERATION: framebuffer is not complete"; break;
    default: text = "GL error"; break;
    }
    debug_message(ctx, GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_ERROR, error, GL_DEBUG_SEVERITY_HIGH,
                  (GLsizei)strlen(text), text);
}
