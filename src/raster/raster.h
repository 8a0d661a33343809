/* raster.h: rasterization (chapter 3) and the per-fragment operations
 * (chapter 4) into the bound framebuffer. */
#ifndef IL_RASTER_RASTER_H
#define IL_RASTER_RASTER_H

#include "core/math.h"
#include "raster/texture.h"
#include "vertex/pipeline.h"

/* Sub-pixel precision: every primitive's window x and y snap to 1/256 pixel
 * before rasterization. */
#define IL_SUBPIXEL_BITS 8

/* v snapped to the sub-pixel grid: as a double, and in sub-pixel units */
double raster_snap(double v);
int32_t raster_snap_fixed(double v);

/* Triangles join the context's queue. raster_flush draws everything
 * queued before it returns, on the worker pool when that is large
 * enough: each thread owns the rows of every (ROW_BLOCK)-row block whose
 * number modulo the thread count is its index, and draws the queued
 * triangles in order there (those that can reach its blocks: the queue
 * is binned by thread first), so every pixel sees the same
 * fragments in the same order whatever the thread count.
 * A queue is drawn with the state the rasterizer read when its first
 * triangle came (struct il_raster_state). raster_end_draw, at the end of
 * each draw, keeps a few untextured triangles for the next draw's, or
 * hands the queue to the pool's other threads and returns at once (the
 * next draw's vertices are then processed while it is drawn);
 * raster_begin_draw, at the start of a draw, draws the queue first if the
 * state it was made under has changed. Everything else that draws, reads
 * the buffers or changes the state flushes first: IL_OUTSIDE_BEGIN_END,
 * lines and points, list replay, and the window systems (platform/). raster_discard forgets the queue (a context being
 * destroyed, whose buffer may be gone). */
/* The polygon v[0], v[1], ..., v[n - 1] (n 3 or 4), drawn as the fan of
 * triangles (v[0], v[i], v[i + 1]) whose fan indices (the inspector's)
 * start at fan, joins the queue as one entry. */
void raster_fan(struct il_context *ctx, const struct il_wvert *const *v, int n, double zoffset, int fan);
/* The same in place: raster_fan_slot gives the queue's next entry (NULL:
 * no memory for a queue; then raster_fan), whose vertices the caller
 * writes; raster_fan_commit queues them as raster_fan would, their
 * snapped x and y given (as raster_snap_fixed makes them) or NULL. Nothing
 * may draw, flush or queue between the two; without a commit the entry
 * is not queued. */
struct il_wvert *raster_fan_slot(struct il_context *ctx);
void raster_fan_commit(struct il_context *ctx, int n, const int32_t *sx, const int32_t *sy, double zoffset, int fan);
void raster_flush(struct il_context *ctx);
void raster_begin_draw(struct il_context *ctx);
void raster_end_draw(struct il_context *ctx);
void raster_discard(struct il_context *ctx);
/* The region fragments may land in: the framebuffer, cut by the scissor. */
struct il_rect { int x0, y0, x1, y1; };
struct il_rect raster_bounds(const struct il_context *ctx);

/* The pixels whose centres (p + 1/2 pixel, in sub-pixel units) can lie
 * in [min, max] (sub-pixel units): [*p0, *p1), cut to [lo, hi). */
static inline void raster_centre_range(int64_t min, int64_t max, int lo, int hi, int64_t *p0, int64_t *p1)
{
    const int64_t one = (int64_t)1 << IL_SUBPIXEL_BITS;
    int64_t a = (min - one / 2 + one - 1) >> IL_SUBPIXEL_BITS, b = ((max - one / 2) >> IL_SUBPIXEL_BITS) + 1;
    *p0 = a < lo ? lo : a;
    *p1 = b > hi ? hi : b;
}

/* 1 if a triangle whose snapped vertices (sub-pixel units) have this
 * bounding box holds no pixel centre inside r: the rasterizer's first
 * test, for rejecting polygons before any setup (inline: a large draw
 * asks it of every triangle on every thread) */
static inline int raster_box_empty(const struct il_rect *r, int32_t minx, int32_t maxx, int32_t miny, int32_t maxy)
{
    int64_t bx0, bx1, by0, by1;
    raster_centre_range(minx, maxx, r->x0, r->x1, &bx0, &bx1);
    raster_centre_range(miny, maxy, r->y0, r->y1, &by0, &by1);
    return bx0 >= bx1 || by0 >= by1;
}

/* Rows belong to threads by blocks of 2^RASTER_ROW_BLOCK_SHIFT: thread
 * index of count draws the blocks b with b mod count == index. */
#define RASTER_ROW_BLOCK_SHIFT 4
/* b mod count, for b >= 0 (a power of two, the usual count, by a mask:
 * an integer division costs tens of cycles, and the question is asked
 * per triangle and per row) */
static inline int64_t raster_block_mod(int64_t b, int count)
{
    return (count & (count - 1)) == 0 ? (b & (count - 1)) : b % count;
}
/* The first block from b >= 0 that is thread index's. */
static inline int64_t raster_own_block_from(int64_t b, int index, int count)
{
    int64_t d = index - raster_block_mod(b, count);
    return b + (d < 0 ? d + count : d);
}

/* A triangle's edge function E(x, y) = a x + b y + c, exact in 64-bit
 * integers of sub-pixel units. */
struct il_edge {
    int64_t a, b, c;
    int64_t bias;        /* 0 for top-left edges, 1 otherwise: E - bias >= 0 is inside */
    double inv;          /* 1 / |a ONE|, for the span bounds (triangle.c; 0 until set) */
};

/* The edge from p to q of a counter-clockwise triangle (window y up): the
 * inside is on the left. Left edges go down (dy < 0); top edges are
 * horizontal and go left (dy == 0, dx < 0). A pixel centre on an edge
 * belongs to the triangle only if the edge is a top or a left edge, so
 * triangles sharing an edge never both draw, nor both miss, a pixel. */
static inline void raster_edge_setup(struct il_edge *e, int64_t px, int64_t py, int64_t qx, int64_t qy)
{
    int64_t dx = qx - px, dy = qy - py;
    e->a = -dy;
    e->b = dx;
    e->c = dy * px - dx * py;
    e->bias = (dy < 0 || (dy == 0 && dx < 0)) ? 0 : 1;
    e->inv = 0.0;
}

/* The edges of the triangle of snapped vertices 0, 1, 2, made
 * counter-clockwise (swap: its signed area is negative, and vertices 1
 * and 2 are taken the other way round); e0 is opposite vertex 0, and so
 * on. */
static inline void raster_triangle_edges(int64_t x0, int64_t y0, int64_t x1, int64_t y1, int64_t x2, int64_t y2,
                                         int swap, struct il_edge *e0, struct il_edge *e1, struct il_edge *e2)
{
    if (swap) {
        int64_t tx = x1, ty = y1;
        x1 = x2; y1 = y2; x2 = tx; y2 = ty;
    }
    raster_edge_setup(e0, x1, y1, x2, y2);
    raster_edge_setup(e1, x2, y2, x0, y0);
    raster_edge_setup(e2, x0, y0, x1, y1);
}

/* A box holding at most this many pixel centres is small enough for
 * raster_fan_misses to test each one. */
#define RASTER_FEW_CENTRES 4

/* 1 if the fan (v0, vi, vi+1) of a polygon's snapped vertices sx, sy (n
 * of them, their box minx .. maxy) covers no pixel centre inside r in the
 * rows of the blocks b with b mod count == index (count 0: every row),
 * found by testing each centre of a small box with the rasterizer's own
 * edge functions: such a polygon would draw nothing, and is dropped
 * before any setup. 0 when it covers one, or its box is not small. */
static inline int raster_fan_misses(const struct il_rect *r, const int32_t *sx, const int32_t *sy, int n,
                                    int32_t minx, int32_t maxx, int32_t miny, int32_t maxy, int index, int count)
{
    const int64_t one = (int64_t)1 << IL_SUBPIXEL_BITS;
    int64_t bx0, bx1, by0, by1;
    raster_centre_range(minx, maxx, r->x0, r->x1, &bx0, &bx1);
    raster_centre_range(miny, maxy, r->y0, r->y1, &by0, &by1);
    if (bx0 >= bx1 || by0 >= by1)
        return 1;
    if ((bx1 - bx0) * (by1 - by0) > RASTER_FEW_CENTRES)
        return 0;
    for (int i = 1; i + 1 < n; i++) {
        int64_t x0 = sx[0], y0 = sy[0], x1 = sx[i], y1 = sy[i], x2 = sx[i + 1], y2 = sy[i + 1];
        int64_t area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        if (area == 0)
            continue;
        struct il_edge e[3]; /* as the rasterizer makes them */
        raster_triangle_edges(x0, y0, x1, y1, x2, y2, area < 0, &e[0], &e[1], &e[2]);
        for (int64_t py = by0; py < by1; py++) {
            if (count > 1 && raster_block_mod(py >> RASTER_ROW_BLOCK_SHIFT, count) != index)
                continue;
            int64_t cy = py * one + one / 2;
            for (int64_t px = bx0; px < bx1; px++) {
                int64_t cx = px * one + one / 2;
                if (e[0].a * cx + e[0].b * cy + e[0].c - e[0].bias >= 0 &&
                    e[1].a * cx + e[1].b * cy + e[1].c - e[1].bias >= 0 &&
                    e[2].a * cx + e[2].b * cy + e[2].c - e[2].bias >= 0)
                    return 0;
            }
        }
    }
    return 1;
}

/* What the rasterizer reads from the state: the same for every triangle
 * drawn until the state changes, so read once (raster_state_init). */
struct il_raster_state {
    struct il_rect bounds;
    int stipple, fogged, plain, texturing, ncolors;
    int pairs, avx2;             /* the SIMD level allows: SSE2, AVX2 */
    /* the plain path's buffers and depth test */
    int depth_bits;              /* 0: no depth test */
    GLenum func;
    int mask;
    double max;
    void *depth;
    size_t width;
    uint8_t *color;
    size_t row_length;
    int height, y_up;
    enum il_pixel_format format;
    /* the general path (not plain, which tests depth first anyway) may
     * test depth before texturing and colouring a fragment: the depth
     * test is on and the stencil test off, so a fragment it rejects
     * changes nothing, whichever test comes first */
    int early_depth;
};
void raster_state_init(struct il_context *ctx, struct il_raster_state *rs);

/* A convex polygon drawn now (not queued), only the rows of the blocks b
 * with b % count == index: one thread's part of a draw that several walk
 * at once (pipeline.c). sx and sy: the vertices' raster_snap_fixed x and
 * y when known (NULL: they are computed). */
void raster_polygon_rows(struct il_context *ctx, const struct il_raster_state *rs, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count);
/* Does a polygon whose snapped vertices span miny .. maxy (sub-pixel
 * units) have a pixel-centre row inside r in a block b with b % count ==
 * index? (a cheap test before setting it up, for one thread's part) */
static inline int raster_box_touches(const struct il_rect *r, int32_t miny, int32_t maxy, int index, int count)
{
    int64_t by0, by1;
    raster_centre_range(miny, maxy, r->y0, r->y1, &by0, &by1);
    if (by0 >= by1)
        return 0;
    int64_t b0 = by0 >> RASTER_ROW_BLOCK_SHIFT, b1 = (by1 - 1) >> RASTER_ROW_BLOCK_SHIFT;
    return raster_own_block_from(b0, index, count) <= b1;
}
void raster_context_end(struct il_context *ctx); /* frees the queue */
void raster_line(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                 int first, double zoffset);
void raster_point(struct il_context *ctx, const struct il_wvert *v, double zoffset);

/* line.c: constant texture coordinates (points, pixel rectangles) */
void raster_constant_texcoords(const struct il_context *ctx, const float tex[IL_MAX_TEXTURE_UNITS][4],
                               struct il_texcoord tc[IL_MAX_TEXTURE_UNITS]);

/* One fragment at window (x, y), inside raster_bounds: colour sum, fog,
 * the per-fragment operations, the writes. colors: primary and secondary,
 * in [0,1]; fog: the fog coordinate (3.10). */
void fragment_write(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);
/* fragment_write without the inspector's hook (triangles explain
 * themselves): with rec, nothing is written, and rec gets every step. 1
 * if the fragment is (or would be) written to a colour buffer. */
struct ilumina_fragment;
int fragment_apply(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4],
                   struct ilumina_fragment *rec);
void fragment_write_unexplained(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);

/* The common case in one step: 1 if the state leaves a fragment only the
 * depth test and a write of its primary colour to one RGBA8 or BGRA8
 * buffer (no texture, colour sum, fog, alpha or stencil test, blending,
 * logic op, colour mask or second buffer). fragment_write_plain then does
 * exactly what fragment_write would, with the colour packed beforehand by
 * fragment_pack_plain (once, for a constant colour). */
int fragment_plain(const struct il_context *ctx);
/* The comparison of the alpha, stencil and depth tests: does value pass
 * against the stored (or reference) one? */
static inline int fragment_compare(GLenum func, uint32_t value, uint32_t against)
{
    switch (func) {
    case GL_NEVER: return 0;
    case GL_LESS: return value < against;
    case GL_EQUAL: return value == against;
    case GL_LEQUAL: return value <= against;
    case GL_GREATER: return value > against;
    case GL_NOTEQUAL: return value != against;
    case GL_GEQUAL: return value >= against;
    default: return 1; /* GL_ALWAYS */
    }
}

static inline uint8_t fragment_to8(double c)
{
    /* floor(v) of a v in [0, 2^32) is its truncation: the same value
     * fb_pack_double and fb_depth_fixed compute, without the general floor */
    return (uint8_t)(uint32_t)(il_clamp01(c) * 255.0 + 0.5);
}
static inline void fragment_pack_plain(const struct il_context *ctx, const float color[4], uint8_t px[4])
{
    uint8_t r = fragment_to8(color[0]), g = fragment_to8(color[1]), b = fragment_to8(color[2]),
            a = fragment_to8(color[3]);
    if (ctx->draw_planes.format == IL_FMT_RGBA8) { px[0] = r; px[1] = g; px[2] = b; px[3] = a; }
    else { px[0] = b; px[1] = g; px[2] = r; px[3] = a; }
}
void fragment_write_plain(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4]);
/* The same, recording into rec (and writing nothing) when rec is set. */
int fragment_plain_apply(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4],
                         struct ilumina_fragment *rec);

#endif
