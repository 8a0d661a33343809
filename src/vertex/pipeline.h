/* pipeline.h: from a batch of lit vertices to primitives in window space.
 *
 * pipeline_draw assembles the primitives of a glBegin mode (2.6.1),
 * applies flat shading (2.14.7), clips (2.12, 2.14.8), projects to window
 * coordinates (2.11.1), decides facing, culls and applies the polygon mode
 * (3.5), and hands what remains to a sink: the rasterizer, or the feedback
 * or selection recorder (5.2, 5.3). */
#ifndef IL_VERTEX_PIPELINE_H
#define IL_VERTEX_PIPELINE_H

#include "raster/coverage.h"
#include "state/context.h"

/* A vertex being clipped: both faces' colours travel until facing is known. */
struct il_cvert {
    double clip[4];
    double eye[4];
    float color[2][2][4];        /* [face][primary/secondary][rgba] */
    float tex[IL_MAX_TEXTURE_UNITS][4]; /* after texgen and the texture matrix */
    float fogc;                  /* the fog coordinate (GL 1.4) */
    unsigned char edge;
};

/* A vertex in window coordinates, its face's colours chosen. */
struct il_wvert {
    double x, y, z;              /* window x, y; z after the depth range */
    double w;                    /* clip w, for perspective correction */
    float color[2][4];           /* primary, secondary */
    float tex[IL_MAX_TEXTURE_UNITS][4];
    double fog;                  /* 3.10: the fog coordinate: |z_e / w_e|, or glFogCoord's */
    float size;                  /* a point's derived size (3.3, point parameters) */
    unsigned char edge;
};

/* Where primitives go: the rasterizer (raster/), or the feedback or
 * selection recorder (api/feedback.c). Every sink takes points, lines and
 * polygons; the members after those say what else a sink can take, and
 * the pipeline asks them, never which sink it has. NULL (or 0): the sink
 * has no such thing, and takes each primitive through point, line and
 * polygon. */
struct il_sink {
    void (*point)(struct il_context *ctx, const struct il_wvert *v, double zoffset);
    /* first: the first segment of a strip or an independent segment, where
     * the line stipple restarts (and feedback writes LINE_RESET_TOKEN) */
    void (*line)(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                 int first, double zoffset);
    void (*polygon)(struct il_context *ctx, const struct il_wvert *v, int n, double zoffset);
    /* What the sink reads of a vertex besides window x, y, z, w, the
     * primary colour and the texture coordinates of the units that
     * texture (IL_SINK_READS_*; the others are 0, not computed). NULL:
     * IL_SINK_READS_ALL. validate_draw keeps it in ctx->sink_reads: it may
     * read only state whose setters set IL_NEW_LIGHTING_MODE, IL_NEW_FOG or
     * IL_NEW_POLYGON (state/context.h). */
    unsigned (*reads)(const struct il_context *ctx);
    /* The inspector (state/inspector.h) explains what this sink draws:
     * its primitives are candidates. */
    int explained;
    /* A draw ends (the rasterizer's queue, raster.h). */
    void (*end_draw)(struct il_context *ctx);
    /* The box test: the region fragments may land in. The pipeline drops
     * a filled polygon of inside vertices that covers no pixel centre
     * there by raster/coverage.h's rule, before any setup, from the
     * vertices' snapped coordinates (raster_snap_fixed). */
    struct il_rect (*bounds)(const struct il_context *ctx);
    /* A polygon slot: room in the sink's own storage for the window
     * vertices of a polygon of at most 4 (NULL: none now), which the
     * pipeline writes in place and then commits, with their snapped x and
     * y (or NULL). Nothing may reach the sink between the two. */
    struct il_wvert *(*polygon_slot)(struct il_context *ctx);
    void (*polygon_commit)(struct il_context *ctx, int n, const int32_t *sx, const int32_t *sy, double zoffset,
                           int fan);
    /* Walked in parallel: a large draw of filled polygons is walked by
     * every thread at once, each drawing its own rows. flush draws what
     * the sink holds first; on each thread, part_run calls walk with the
     * sink's state for that thread's part, which part_polygon then takes
     * with the polygons that reach the rows of the blocks b with
     * b % count == index (sx, sy: snapped, or NULL). */
    void (*flush)(struct il_context *ctx);
    void (*part_run)(struct il_context *ctx, void (*walk)(void *arg, const void *part), void *arg);
    void (*part_polygon)(struct il_context *ctx, const void *part, const struct il_wvert *v, int n,
                         const int32_t *sx, const int32_t *sy, double zoffset, int index, int count);
};
/* What a sink reads (il_sink.reads): the secondary colour, the fog
 * coordinate, point sizes and edge flags, and unit 0's texture
 * coordinates even when it textures nothing (feedback). */
enum {
    IL_SINK_READS_SECONDARY = 1, IL_SINK_READS_FOG = 2, IL_SINK_READS_EDGES = 4, IL_SINK_READS_TEX0 = 8,
    IL_SINK_READS_ALL = 7
};

/* The rasterizer's (raster/line.c), where primitives go unless
 * glRenderMode chose another (ctx->sink). */
extern const struct il_sink raster_sink;

/* Draw the context's batch as primitives of mode (GL_POINTS..GL_POLYGON). */
void pipeline_draw(struct il_context *ctx, GLenum mode);

/* The same, the primitives' vertices being elements[0 .. count) of the
 * batch (glDrawElements: each vertex is lit once, however often it is
 * used). */
void pipeline_draw_indexed(struct il_context *ctx, GLenum mode, const uint32_t *elements, size_t count);

/* Batch vertex i's clip coordinates, as clipping computes them (the
 * inspector's explain_origins compares with them). */
void pipeline_vertex_clip(struct il_context *ctx, size_t i, double clip[4]);

/* Whether clip coordinates lie in the clip volume (2.12; ARB_clip_control's
 * ZERO_TO_ONE moves its near plane to z_c = 0), and their window x, y, z
 * (2.11.1, with ARB_clip_control's origin and depth mode): the one place
 * both are computed, for vertices and for the raster position (2.13). */
int pipeline_in_volume(const struct il_context *ctx, const double clip[4]);
void pipeline_window(const struct il_context *ctx, const double clip[4], double win[3]);

/* Map one clip-space vertex to window coordinates. */
void pipeline_project(const struct il_context *ctx, const struct il_cvert *c, int face,
                      struct il_wvert *w);

#endif
