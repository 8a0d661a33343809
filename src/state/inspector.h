/* inspector.h: the lighting inspector's record (explain/explain.h has
 * the full account) and the hooks that the layers below it call: the
 * vertex stage (vertex/batch.c, vertex/pipeline.c) and the rasterizer
 * (raster/). The hooks are explain/'s, above the pipeline, reached
 * through a table the inspector sets when it starts; every call to one
 * is behind a test of ctx->explain (once per draw, per primitive and per
 * triangle) and in a cold path, so that off, the pipeline and the
 * rasterizer are untouched. */
#ifndef IL_STATE_INSPECTOR_H
#define IL_STATE_INSPECTOR_H

#include "ilumina/ilumina.h"
#include "state/context.h"

struct il_wvert;

enum il_explain_writer {
    IL_WRITER_TRIANGLE, IL_WRITER_LINE, IL_WRITER_POINT, IL_WRITER_CLEAR, IL_WRITER_BITMAP,
    IL_WRITER_DRAW_PIXELS, IL_WRITER_COPY_PIXELS, IL_WRITER_ACCUM, IL_WRITER_BLIT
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

struct il_explain_hooks;
struct il_explain {
    const struct il_explain_hooks *hooks;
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

/* What the pipeline knows of the primitive it hands the rasterizer: the
 * draw's mode, the primitive's number in it, flat shading, and a
 * polygon's vertices in the batch (ctx->batch). */
struct il_explain_source {
    GLenum mode;
    long index;
    int flat;
    const size_t *poly_idx;
    int poly_n;
};

/* The hooks, set by explain_start (explain/explain.c): the layers below
 * reach the inspector through these, and name none of its functions.
 * Each is called through the inline explain_* below, only while
 * ctx->explain is set. */
struct il_cvert;
struct il_texcoord;
struct il_explain_hooks {
    void (*note_lighting)(struct il_context *ctx, size_t s, size_t e);
    void (*note_draw)(struct il_context *ctx);
    void (*point)(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w, size_t i);
    void (*line)(struct il_context *ctx, const struct il_explain_source *src, const struct il_cvert *a,
                 const struct il_cvert *b, const struct il_wvert *wa, const struct il_wvert *wb, const size_t idx[2],
                 size_t provoking);
    long *(*polygon)(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w, int n,
                     const struct il_cvert *v, const size_t *idx, GLenum mode, int front, size_t provoking);
    void (*edge)(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w,
                 const long *orig, int i, int j, int front, int clipped, size_t provoking);
    void (*hit)(struct il_context *ctx, uint32_t tag, enum il_explain_writer writer, int fan, const double linear[3],
                const double weight[3], const struct ilumina_fragment *rec);
    void (*note_texturing)(struct il_context *ctx, const float untextured[4], const struct il_texcoord *tc);
    void (*fragment)(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);
};

/* batch.c: vertices [s, e) are being lit with the current materials. */
static inline void explain_note_lighting(struct il_context *ctx, size_t s, size_t e)
{ ctx->explain->hooks->note_lighting(ctx, s, e); }
/* pipeline.c: a draw to the rasterizer begins. */
static inline void explain_note_draw(struct il_context *ctx) { ctx->explain->hooks->note_draw(ctx); }
/* pipeline.c: a point (batch vertex i) or a line (batch vertices idx,
 * clipped to a and b, wa and wb in window coordinates) goes to the
 * rasterizer: ctx->explain_tag becomes its tag if its box may hold the
 * pixel, else 0. */
static inline void explain_point(struct il_context *ctx, const struct il_explain_source *src,
                                 const struct il_wvert *w, size_t i)
{ ctx->explain->hooks->point(ctx, src, w, i); }
static inline void explain_line(struct il_context *ctx, const struct il_explain_source *src, const struct il_cvert *a,
                                const struct il_cvert *b, const struct il_wvert *wa, const struct il_wvert *wb,
                                const size_t idx[2], size_t provoking)
{ ctx->explain->hooks->line(ctx, src, a, b, wa, wb, idx, provoking); }
/* pipeline.c: a polygon of n window vertices w (clipped vertices v, or
 * NULL and its batch vertices idx) drawn in polygon mode `mode`: the
 * batch vertex of each of w (for its edges and points too), in a new
 * array the caller frees (NULL: no memory); a filled one becomes a
 * candidate. explain_edge: its edge i-j drawn as a line, or its vertex i
 * as a point (j < 0), is a candidate. */
static inline long *explain_polygon(struct il_context *ctx, const struct il_explain_source *src,
                                    const struct il_wvert *w, int n, const struct il_cvert *v, const size_t *idx,
                                    GLenum mode, int front, size_t provoking)
{ return ctx->explain->hooks->polygon(ctx, src, w, n, v, idx, mode, front, provoking); }
static inline void explain_edge(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w,
                                const long *orig, int i, int j, int front, int clipped, size_t provoking)
{ ctx->explain->hooks->edge(ctx, src, w, orig, i, j, front, clipped, provoking); }
/* raster/: a fragment at the pixel that passed every test (rec filled by
 * fragment_apply). fan, linear and weight for triangles. */
static inline void explain_hit(struct il_context *ctx, uint32_t tag, enum il_explain_writer writer, int fan,
                               const double linear[3], const double weight[3], const struct ilumina_fragment *rec)
{ ctx->explain->hooks->hit(ctx, tag, writer, fan, linear, weight, rec); }
/* A line's, point's or pixel rectangle's next fragments: their primary
 * colour before texturing and their texture coordinates (untextured
 * NULL: not textured), for fragment_write's hook. */
static inline void explain_note_texturing(struct il_context *ctx, const float untextured[4],
                                          const struct il_texcoord *tc)
{ ctx->explain->hooks->note_texturing(ctx, untextured, tc); }
/* fragment_write's hook: lines, points and pixel rectangles. */
static inline void explain_fragment(struct il_context *ctx, int x, int y, double z, double fog,
                                    const float colors[2][4])
{ ctx->explain->hooks->fragment(ctx, x, y, z, fog, colors); }

/* Is (x, y) the pixel? (one comparison's worth, inline in the hooks) */
static inline int explain_at(const struct il_context *ctx, int x, int y)
{
    return ctx->explain && ctx->explain->x == x && ctx->explain->y == y;
}

#endif
