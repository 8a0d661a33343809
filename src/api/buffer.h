/* buffer.h: buffer objects (GL 1.5 section 2.9, ARB_vertex_buffer_object):
 * what api/arrays.c and the context's teardown need of api/buffer.c. */
#ifndef IL_API_BUFFER_H
#define IL_API_BUFFER_H

#include "state/context.h"

/* A buffer object (2.9, table 2.7). Named in the share group's
 * IL_NAMES_BUFFERS namespace; each binding (ARRAY_BUFFER,
 * ELEMENT_ARRAY_BUFFER, every array's *_ARRAY_BUFFER_BINDING, and each
 * glPushClientAttrib entry's copies of them) holds a reference. */
struct il_buffer {
    struct il_named named;
    GLuint name;
    unsigned char *data;   /* size bytes (at least one allocated), zeros until written */
    size_t size;           /* BUFFER_SIZE */
    GLenum usage;          /* BUFFER_USAGE */
    GLenum access;         /* BUFFER_ACCESS */
    GLboolean mapped;      /* BUFFER_MAPPED; BUFFER_MAP_POINTER is then data */
    GLboolean is_object;   /* bound once: a generated name alone is not a buffer (2.9) */
    GLboolean deleted;     /* its name was deleted: a restored binding to it becomes 0 */
};

extern const struct il_names_kind buffer_kind;

/* Take a reference to b (NULL: nothing), let go of one. */
void buffer_retain(struct il_buffer *b);
void buffer_release(struct il_buffer *b);

/* The name a binding to b reports (0 for NULL). */
static inline GLuint buffer_name(const struct il_buffer *b) { return b ? b->name : 0; }

/* Let go of every binding of the context's client state and of its client
 * attribute stack (the context ends). */
void buffer_context_end(struct il_context *ctx);

/* glPushClientAttrib: the pushed copy of the client state holds its own
 * references; glPopClientAttrib: the restored bindings (a deleted buffer's
 * become 0) replace the current ones, and the copy's others are let go. */
void buffer_client_pushed(struct il_client_state *saved);
void buffer_client_popped(struct il_context *ctx, struct il_client_state *saved, int vertex_array_bit);

#endif
