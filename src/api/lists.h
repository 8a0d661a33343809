/* lists.h: display lists (5.4).
 *
 * A list is a stream of ops, each a code and its arguments. The command
 * table (src/entry/commands.txt) says how each command is recorded; replay
 * calls the command's own function, il_glX, beneath the recorder the
 * exported entry point adds, so errors arise at execution, as 5.4 says.
 * Geometry is different: everything between
 * glBegin and glEnd in a list becomes one prebuilt vertex batch
 * (structure of arrays), appended to the context's batch in one go when the
 * list runs. Commands inside glBegin/glEnd other than vertex attributes
 * (glMaterial, glCallList, glEvalCoord, ...) are kept as events at their
 * vertex. An attribute a list never set before a vertex takes the current
 * value when the list runs. */
#ifndef IL_API_LISTS_H
#define IL_API_LISTS_H

#include "state/context.h"

#include "entry/commands.h"

union il_arg {
    GLfloat f;
    GLint i;
    GLuint u;
    GLenum e;
    GLdouble d;
    void *p;
};

/* The ops (enum il_op_code) are the command table's: entry/commands.h,
 * generated from src/entry/commands.txt. */

/* The kind of the lists' namespace (IL_NAMES_LISTS, state/names.h). */
extern const struct il_names_kind list_kind;
void lists_context_end(struct il_context *ctx); /* a context goes away mid-compile */
/* An empty list, one reference (NULL if memory is lacking): what a name
 * glGenLists reserved holds once it needs an object of its own (a debug
 * label, api/debug.c). Called like glCallList, it does nothing. */
struct il_named *list_create_empty(void);

/* Record an op (with n arguments; data, if any, is owned by the list from
 * now on: the recorder copies it first). */
void list_record(struct il_context *ctx, enum il_op_code code, int n, const union il_arg *args);
void *list_alloc(struct il_context *ctx, size_t bytes); /* memory the list being compiled owns */

/* Record an op one of whose arguments (args[slot]) is a copy of bytes of
 * data (NULL data: NULL), which the list owns. 1 if the command is then
 * done: compiled only, or compiled and executed inside glBegin/glEnd, which
 * is INVALID_OPERATION (5.4); 0 if the caller should execute it now. */
int list_record_blob(struct il_context *ctx, enum il_op_code code, int n, union il_arg *args, int slot,
                     const void *data, size_t bytes);

/* Geometry hooks, for glBegin/glEnd, glVertex and the current attributes. */
enum il_attr { IL_ATTR_COLOR, IL_ATTR_SECONDARY, IL_ATTR_NORMAL,
               IL_ATTR_TEXCOORD, /* one per texture unit, from here */
               IL_ATTR_FOG = IL_ATTR_TEXCOORD + IL_MAX_TEXTURE_UNITS, IL_ATTR_EDGE, IL_ATTR_COUNT };
void list_attr(struct il_context *ctx, enum il_attr a, const float *v);
void list_vertex(struct il_context *ctx, float x, float y, float z, float w);

void list_call(struct il_context *ctx, GLuint name);

/* Recording state: true while compiling and not replaying. */
static inline int il_recording(const struct il_context *ctx)
{
    return ctx->list_compiling && ctx->list_replaying == 0;
}

#endif
