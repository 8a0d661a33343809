/* validate.h: the one place derived state is brought up to date.
 *
 * Setters store the state and set the IL_NEW_* bits of what they changed
 * (state/context.h); validate_draw, at the start of every draw (glBegin's
 * begin_primitive, so the array draws and display lists too; glRasterPos;
 * glBitmap, glDrawPixels and glCopyPixels), turns the bits into the
 * derived caches and clears them. A new derived cache is a field of the
 * context, a bit (or bits) naming the state it reads, set by every store
 * function of that state, and its rebuild here. */
#ifndef IL_VERTEX_VALIDATE_H
#define IL_VERTEX_VALIDATE_H

#include "state/context.h"

void validate_draw(struct il_context *ctx);

#endif
