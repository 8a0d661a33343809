/* explain.h: the lighting inspector's record of one pixel (ilumina.h).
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

#include "ilumina/ilumina.h"
#include "state/context.h"

struct il_wvert;

enum il_explain_writer {
    IL_WRITER_TRIANGLE, IL_WRITER_LINE, IL_WRITER_POINT, IL_WRITER_CLEAR, IL_WRITER_BITMAP,
    IL_WRITER_DRAW_PIXELS, IL_WRITER_COPY_PIXELS, IL_WRITER_ACCUM
};

struct il_explain_candidate {
    uint32_t tag;
    enum il_explain_writer writer;
    struct ilumina_primitive prim;
    int n;                       /* vertices as rasterized */
    struct ilumina_vertex *v;    /* n of them, or those map keeps */
    int *map;                    /* NULL, or for each of the n: its place in v, -1 if not kept */
};

/* in a hit's fan: the rasterizer swapped the triangle's last two vertices
 * to make it counter-clockwise */
#define EXPLAIN_SWAPPED 0x10000

struct il_explain_hit {
    uint32_t tag;                /* 0: none (a clear, pixels) */
    enum il_explain_writer writer;
    int fan;
    double linear[3], weight[3]; /* of the fan triangle's vertices (v0, v[fan+1], v[fan+2]) */
    struct ilumina_fragment frag;
};

struct il_explain {
    int x, y;
    long draws, fragments, writes;
    /* the batch's vertices: the material snapshot each was lit with */
    uint32_t *vertex_material;
    size_t vertex_cap;
    struct il_material (*material)[2];
    size_t nmaterial, material_cap;
    struct il_explain_candidate *cand;
    size_t ncand, cand_cap;
    uint32_t next_tag;
    int have_hit;
    struct il_explain_hit hit;
    /* set by whoever draws, for fragment_write's hook */
    enum il_explain_writer writer;
    double line_weight, line_linear; /* of a line's second vertex */
    int textured;                /* explain_note_texturing */
    float untextured[4];
    double texcoord[2][3];
    char *out;                   /* the last JSON or text made */
};

/* The context starts (or stops, x < 0) explaining (x, y). 0 on no memory. */
int explain_start(struct il_context *ctx, int x, int y);
void explain_free(struct il_context *ctx);

/* batch.c: vertices [s, e) are being lit with the current materials. */
void explain_note_lighting(struct il_context *ctx, size_t s, size_t e);
/* pipeline.c: a draw begins. */
void explain_note_draw(struct il_context *ctx);
/* pipeline.c: a primitive of n window vertices w; orig[i] is the batch
 * index each came from, or -1 when clipping made it. Returns its tag
 * (for ctx->explain_tag) if its box may hold the pixel, else 0. */
uint32_t explain_candidate(struct il_context *ctx, enum il_explain_writer writer, const struct il_wvert *w,
                           int n, const long *orig, const struct ilumina_primitive *prim);
/* raster/: a fragment at the pixel that passed every test (rec filled by
 * fragment_apply). fan, linear and weight for triangles. */
void explain_hit(struct il_context *ctx, uint32_t tag, enum il_explain_writer writer, int fan,
                 const double linear[3], const double weight[3], const struct ilumina_fragment *rec);
/* A line's, point's or pixel rectangle's next fragments: their primary
 * colour before texturing and their texture coordinates (untextured
 * NULL: not textured), for fragment_write's hook. */
struct il_texcoord;
void explain_note_texturing(struct il_context *ctx, const float untextured[4], const struct il_texcoord *tc);
/* fragment_write's hook: lines, points and pixel rectangles. */
void explain_fragment(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);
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

/* Is (x, y) the pixel? (one comparison's worth, inline in the hooks) */
static inline int explain_at(const struct il_context *ctx, int x, int y)
{
    return ctx->explain && ctx->explain->x == x && ctx->explain->y == y;
}

#endif
