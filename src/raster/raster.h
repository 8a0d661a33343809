/* raster.h: rasterization (chapter 3) and the per-fragment operations
 * (chapter 4) into the bound framebuffer. */
#ifndef IL_RASTER_RASTER_H
#define IL_RASTER_RASTER_H

#include "core/math.h"
#include "raster/coverage.h"
#include "raster/texture.h"
#include "vertex/pipeline.h"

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
 * raster_check_queue, called by validate_draw at the start of a draw when
 * IL_NEW_RASTER is set (state/context.h), draws the queue first if the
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
void raster_check_queue(struct il_context *ctx);
void raster_end_draw(struct il_context *ctx);
void raster_discard(struct il_context *ctx);
/* The region fragments may land in: the framebuffer, cut by the scissor. */
struct il_rect raster_bounds(const struct il_context *ctx);
/* Whether polygons cover pixels by their centres now (the sink's box
 * test, vertex/pipeline.h): not while samples decide (a multisampled draw
 * framebuffer with MULTISAMPLE on). */
int raster_centres(const struct il_context *ctx);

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
    size_t width;                /* depth values between rows */
    uint8_t *color;
    size_t row_length;
    int height, y_up;
    enum il_pixel_format format;
    /* an occlusion query is active: each draw adds the fragments that
     * pass the depth test to its thread's counter (ctx->samples) */
    int samples;
    /* the general path (not plain, which tests depth first anyway) may
     * test depth before texturing and colouring a fragment: the depth
     * test is on and the stencil test off, so a fragment it rejects
     * changes nothing, whichever test comes first */
    int early_depth;
    /* a multisampled draw framebuffer: 2 with MULTISAMPLE on (coverage of
     * each sample, 3.5.6), 1 with it off (the pixel centre's coverage,
     * every sample written); 0 single-sampled. Not plain either way. */
    int ms;
    /* ... and the plain path's state but for that (fragment_plain's, and
     * with MULTISAMPLE on none of 4.1.3's operations): each sample is only
     * depth-tested and written, the colour packed once a pixel */
    int ms_plain;
};
void raster_state_init(struct il_context *ctx, struct il_raster_state *rs);
/* What the rasterizer reads of a vertex (il_sink.reads), as
 * raster_state_init decides ncolors and fogged; edge flags and point
 * sizes only when a polygon mode is not GL_FILL. */
unsigned raster_reads(const struct il_context *ctx);

/* A convex polygon drawn now (not queued), only the rows of the blocks b
 * with b % count == index: one thread's part of a draw that several walk
 * at once (pipeline.c). sx and sy: the vertices' raster_snap_fixed x and
 * y when known (NULL: they are computed). */
void raster_polygon_rows(struct il_context *ctx, const struct il_raster_state *rs, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count);
/* The sink's parallel walk (pipeline.h): walk runs with a thread's own
 * il_raster_state, which raster_part_polygon draws with. */
void raster_part_run(struct il_context *ctx, void (*walk)(void *arg, const void *part), void *arg);
void raster_part_polygon(struct il_context *ctx, const void *part, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count);
void raster_context_end(struct il_context *ctx); /* frees the queue */
void raster_line(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                 int first, double zoffset);
void raster_point(struct il_context *ctx, const struct il_wvert *v, double zoffset);

/* line.c: constant texture coordinates (points, pixel rectangles) */
void raster_constant_texcoords(const struct il_context *ctx, const float tex[IL_MAX_TEXTURE_UNITS][4],
                               struct il_texcoord tc[IL_MAX_TEXTURE_UNITS]);

/* One fragment at window (x, y), inside raster_bounds: colour sum, fog,
 * the per-fragment operations, the writes. colors: primary and secondary,
 * in [0,1]; fog: the fog coordinate (3.10). A fragment that passes the
 * depth test is counted while an occlusion query is active (4.1.7), in
 * the calling thread's counter: only a draw on one thread calls this. */
void fragment_write(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);
/* fragment_write without the inspector's hook (triangles explain
 * themselves): with rec, nothing is written, and rec gets every step. 1
 * if the fragment is (or would be) written to a colour buffer. */
struct ilumina_fragment;
int fragment_apply(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4],
                   struct ilumina_fragment *rec);
/* fragment_write_unexplained and fragment_write_plain count nothing: they
 * return 1 if the fragment passed the depth test (4.1.7), for their
 * caller to count. */
int fragment_write_unexplained(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4]);
/* A fragment of a multisampled draw framebuffer (draw_planes.samples):
 * covering the samples of mask (bit s: sample s, raster/coverage.h's
 * positions), whose depths are z[s] (in [0, 1]). Its colour is computed
 * once (the colour sum, fog); then, with MULTISAMPLE on, 4.1.3 (alpha to
 * coverage, alpha to one, sample coverage); the alpha test; and for each
 * sample left the stencil and depth tests, blending and the writes of
 * 4.1.5 - 4.1.10 on that sample's planes. Returns the number of samples
 * that passed the depth test (4.1.7 counts them), for the caller to
 * count. */
int fragment_write_samples(struct il_context *ctx, int x, int y, unsigned mask, const double z[IL_MAX_SAMPLES],
                           double fog, const float colors[2][4]);

/* The common case in one step: 1 if the state leaves a fragment only the
 * depth test and a write of its primary colour to one RGBA8 or BGRA8
 * buffer (no texture, colour sum, fog, alpha or stencil test, blending,
 * logic op, colour mask or second buffer; not multisampled). fragment_write_plain then does
 * exactly what fragment_write would, with the colour packed beforehand by
 * fragment_pack_plain (once, for a constant colour). */
int fragment_plain(const struct il_context *ctx);
/* The same for a multisampled draw framebuffer, where fragment_plain is 0:
 * also none of 4.1.3's operations (with MULTISAMPLE on). */
int fragment_plain_samples(const struct il_context *ctx);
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
int fragment_write_plain(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4]);
/* The same, recording into rec (and writing nothing) when rec is set. */
int fragment_plain_apply(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4],
                         struct ilumina_fragment *rec);

#endif
