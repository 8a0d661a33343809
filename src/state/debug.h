/* debug.h: debug output's messages and volume control (GL_KHR_debug; GL
 * 4.6 compatibility profile, 20.1-20.6). The state is struct il_debug
 * (state/context.h); the commands that set and query it are api/debug.c.
 *
 * Kept in state/ because every GL error becomes a message (2.3.1, "when an
 * error is generated, the GL will also generate a debug output message"):
 * il_error (error.c) calls debug_error. */
#ifndef IL_STATE_DEBUG_H
#define IL_STATE_DEBUG_H

#include "state/context.h"

/* A token's index in its table (20.1's sources and types, 20.3's
 * severities), or -1 if it is none of them. */
int debug_source_index(GLenum source);
int debug_type_index(GLenum type);
int debug_severity_index(GLenum severity);

/* Defaults (KHR_debug table 6.55): DEBUG_OUTPUT off, no callback, an empty
 * log, the default group alone, every message enabled but the LOW ones
 * (20.4). */
void debug_init(struct il_debug *d);
void debug_free(struct il_debug *d); /* the log, the groups' messages and controls */

/* Generate a message (20.1): nothing when DEBUG_OUTPUT is off or the
 * active group disables it (20.4); else to the callback, at once (20.8),
 * or with no callback into the log, unless the log is full (20.3: the new
 * message is dropped) or memory is lacking. text holds length characters,
 * fewer than IL_MAX_DEBUG_MESSAGE_LENGTH, not necessarily NUL-terminated.
 * A message a callback causes while it runs (a GL call from inside it,
 * which 20.2 leaves undefined) is dropped. */
void debug_message(struct il_context *ctx, GLenum source, GLenum type, GLuint id, GLenum severity,
                   GLsizei length, const char *text);

/* A GL error's message: source API, type ERROR, severity HIGH, the id the
 * error's own value (GL_INVALID_ENUM is 0x0500), and its description. */
void debug_error(struct il_context *ctx, GLenum error);

/* Whether a message is enabled in control c (20.4). */
int debug_enabled(const struct il_debug_control *c, int source, int type, GLuint id, int severity);

/* DebugMessageControl with count 0: the messages of the sources, types
 * and severities given (-1: all of them) are enabled or disabled. */
void debug_control_set(struct il_debug_control *c, int source, int type, int severity, GLboolean enabled);
/* Room for `more` entries in c->ids; 0 if memory is lacking (nothing changed). */
int debug_control_reserve(struct il_debug_control *c, size_t more);
/* DebugMessageControl with ids: those messages of (source, type), at every
 * severity. Needs room for count entries (debug_control_reserve). */
void debug_control_set_ids(struct il_debug_control *c, int source, int type, const GLuint *ids, GLsizei count,
                           GLboolean enabled);
/* dst (empty) becomes a copy of src; 0 if memory is lacking (dst stays empty). */
int debug_control_copy(struct il_debug_control *dst, const struct il_debug_control *src);
void debug_control_free(struct il_debug_control *c);

#endif
