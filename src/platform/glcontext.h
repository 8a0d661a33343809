/* glcontext.h: what every window-system binding does to make and end a GL
 * context. The binding provides framebuffer 0's planes and owns their
 * memory, all but the accumulation buffer, which is the context's and
 * freed here (the table in state/framebuffer.h). */
#ifndef IL_PLATFORM_GLCONTEXT_H
#define IL_PLATFORM_GLCONTEXT_H

#include "state/context.h"

/* Initialises ctx (zeroed by the caller) with the default state, its own
 * vertex batch and either a new share group (state/names.h: the
 * namespaces of display lists and objects) or share's (5.4: contexts
 * created sharing lists share all of them). 0 on no memory. */
int gl_context_setup(struct il_context *ctx, struct il_context *share);

/* Releases what gl_context_setup made; ctx must not be current. */
void gl_context_teardown(struct il_context *ctx);

#endif
