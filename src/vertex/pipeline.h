/* pipeline.h: from a batch of lit vertices to primitives in window space.
 *
 * pipeline_draw assembles the primitives of a glBegin mode (2.6.1),
 * applies flat shading (2.14.7), clips (2.12, 2.14.8), projects to window
 * coordinates (2.11.1), decides facing, culls and applies the polygon mode
 * (3.5), and hands what remains to a sink: the rasterizer, or the feedback
 * or selection recorder (5.2, 5.3). */
#ifndef IL_VERTEX_PIPELINE_H
#define IL_VERTEX_PIPELINE_H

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

struct il_sink {
    void (*point)(struct il_context *ctx, const struct il_wvert *v, double zoffset);
    /* first: the first segment of a strip or an independent segment, where
     * the line stipple restarts (and feedback writes LINE_RESET_TOKEN) */
    void (*line)(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                 int first, double zoffset);
    void (*polygon)(struct il_context *ctx, const struct il_wvert *v, int n, double zoffset);
};

extern const struct il_sink raster_sink, feedback_sink, select_sink;

/* Draw the context's batch as primitives of mode (GL_POINTS..GL_POLYGON). */
void pipeline_draw(struct il_context *ctx, GLenum mode);

/* The same, the primitives' vertices being elements[0 .. count) of the
 * batch (glDrawElements: each vertex is lit once, however often it is
 * used). */
void pipeline_draw_indexed(struct il_context *ctx, GLenum mode, const uint32_t *elements, size_t count);

/* Map one clip-space vertex to window coordinates. */
void pipeline_project(const struct il_context *ctx, const struct il_cvert *c, int face,
                      struct il_wvert *w);

#endif
