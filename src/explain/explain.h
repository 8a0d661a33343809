/* explain.h: the lighting inspector's record of one pixel (ilumina.h): what
 * api/ and platform/ call. The record's types and the hooks the pipeline
 * and the rasterizer call are below it, in state/inspector.h.
 *
 * How it works. A context explaining pixel (x, y) keeps:
 *  - per vertex of the batch being drawn, the materials it was lit with
 *    (glMaterial and GL_COLOR_MATERIAL change them between vertices);
 *  - candidates: each primitive whose window bounding box holds the
 *    pixel gets a tag, and its vertices' colours are broken down term by
 *    term when it is assembled (the lighting state is the one it was lit
 *    with, and the reference kernel recomputes it);
 *  - the hit: the rasterizer, before drawing a tagged triangle, computes
 *    the pixel's fragment with its own arithmetic and runs the fragment
 *    operations without writing (fragment_apply); a fragment that would be
 *    written becomes the hit, with its tag. Lines, points and pixel
 *    rectangles do the same in fragment_write, clears and glAccum note
 *    themselves.
 * Exactly one thread draws the pixel, in submission order, so the last hit
 * is the last write. Candidates older than the hit are dropped whenever
 * nothing is being drawn (explain_prune). */
#ifndef IL_EXPLAIN_EXPLAIN_H
#define IL_EXPLAIN_EXPLAIN_H

#include "state/inspector.h"

/* The context starts (or stops, x < 0) explaining (x, y). 0 on no memory. */
int explain_start(struct il_context *ctx, int x, int y);
void explain_free(struct il_context *ctx);

/* The pipeline's hooks' common part: a primitive of n window vertices w;
 * orig[i] is the batch index each came from, or -1 when clipping made
 * it. Returns its tag (for ctx->explain_tag) if its box may hold the
 * pixel, else 0. */
uint32_t explain_candidate(struct il_context *ctx, enum il_explain_writer writer, const struct il_wvert *w,
                           int n, const long *orig, const struct ilumina_primitive *prim);
/* clear.c, accum.c: the pixel was written with no fragment. */
void explain_note_write(struct il_context *ctx, enum il_explain_writer writer, const double color[4]);
/* Drop candidates the hit has passed (nothing may be drawing). */
void explain_prune(struct il_context *ctx);
/* Fill the public record. live: draw what is queued first, and read the
 * pixel from the buffer (else its colour is the last one written). */
int explain_get(struct il_context *ctx, struct ilumina_explanation *out, int live);
const char *explain_mode_name(unsigned mode);
/* ILUMINA_EXPLAIN: at context creation, and when a frame ends. */
void explain_from_environment(struct il_context *ctx);
void explain_emit(struct il_context *ctx, int final);
void explain_context_gone(struct il_context *ctx);

/* report.c: the record as JSON or text, in a new string (NULL: no memory). */
char *explain_json(const struct ilumina_explanation *e);
char *explain_text(const struct ilumina_explanation *e);


#endif
