/* coverage.h: which pixels a polygon covers (3.5.1): the sub-pixel grid
 * window coordinates snap to, the box of pixel centres a snapped polygon
 * can reach, the exact edge functions, and the row blocks the threads own.
 * The rasterizer draws by these rules, and the pipeline (a sink's box
 * test, pipeline.h) drops by them the polygons that would draw nothing,
 * before any setup: both see the same pixels. Inline, since a large draw
 * asks them of every triangle on every thread. */
#ifndef IL_RASTER_COVERAGE_H
#define IL_RASTER_COVERAGE_H

#include <stdint.h>

/* Sub-pixel precision: every primitive's window x and y snap to 1/256 pixel
 * before rasterization. */
#define IL_SUBPIXEL_BITS 8

/* v snapped to the sub-pixel grid: as a double, and in sub-pixel units */
double raster_snap(double v);
int32_t raster_snap_fixed(double v);

/* The sample positions of a multisampled framebuffer (3.2.1), the same
 * in every pixel: sample s lies RASTER_SAMPLE_X[s], RASTER_SAMPLE_Y[s]
 * sub-pixel units right of and above the pixel's lower left corner. They
 * are the standard 4x pattern, llvmpipe's (lp_sample_pos_4x, measured
 * from the top left of a framebuffer whose row 0 is GL's y = 0, so the
 * same pixels): (0.375, 0.125), (0.875, 0.375), (0.125, 0.625) and
 * (0.625, 0.875) of a pixel, each exact on the sub-pixel grid. The
 * pixel's centre is (ONE / 2, ONE / 2). */
#define RASTER_SAMPLES 4
static const int32_t RASTER_SAMPLE_X[RASTER_SAMPLES] = { 96, 224, 32, 160 };
static const int32_t RASTER_SAMPLE_Y[RASTER_SAMPLES] = { 32, 96, 160, 224 };
#define RASTER_SAMPLE_MIN 32   /* the least and greatest offset, in x and in y */
#define RASTER_SAMPLE_MAX 224

/* The pixels some sample of which (p ONE + an offset in [RASTER_SAMPLE_MIN,
 * RASTER_SAMPLE_MAX]) can lie in [min, max] (sub-pixel units): [*p0,
 * *p1), cut to [lo, hi). raster_centre_range's rule for samples. */
static inline void raster_sample_range(int64_t min, int64_t max, int lo, int hi, int64_t *p0, int64_t *p1)
{
    const int64_t one = (int64_t)1 << IL_SUBPIXEL_BITS;
    int64_t a = (min - RASTER_SAMPLE_MAX + one - 1) >> IL_SUBPIXEL_BITS,
            b = ((max - RASTER_SAMPLE_MIN) >> IL_SUBPIXEL_BITS) + 1;
    *p0 = a < lo ? lo : a;
    *p1 = b > hi ? hi : b;
}

/* The region fragments may land in (raster_bounds). */
struct il_rect { int x0, y0, x1, y1; };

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

#endif
