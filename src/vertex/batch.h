/* batch.h: the vertices of one glBegin/glEnd, structure of arrays.
 *
 * glVertex appends the vertex with the current attributes. Lighting runs
 * over pending vertices in one batch call; a state change that lighting
 * depends on (glMaterial, or glColor under COLOR_MATERIAL) first lights the
 * vertices already given, so each vertex is lit with the state in force
 * when it was specified. */
#ifndef IL_VERTEX_BATCH_H
#define IL_VERTEX_BATCH_H

#include "state/context.h"


struct il_batch {
    size_t n, cap, lit;          /* vertices; capacity; [0, lit) have colours */
    float *obj[4];               /* object coordinates */
    float *normal[3];
    float *color[4];             /* current colour at glVertex */
    float *secondary[3];
    float *fogc;                 /* current fog coordinate */
    float *tex[IL_MAX_TEXTURE_UNITS][4]; /* current texture coordinates, per unit */
    float *out[2][2][4];         /* lit colours [face][primary/secondary][rgba]; the back face's only under two-sided lighting */
    double *eye[4];              /* eye coordinates */
    unsigned char *edge;
    int failed;                  /* an allocation failed: the primitive is dropped */
    /* per vertex, once a draw begins (pipeline.c): the final texture
     * coordinates, computed once however often primitives share the
     * vertex (clip coordinates are not kept: a product of eye, computed
     * again where needed) */
    size_t post_cap;
    float *ttex[IL_MAX_TEXTURE_UNITS][4];
    /* and, for a vertex inside every clip plane, its window coordinates
     * (x, y, z, clip w), fog coordinate and point size (those two only
     * when the draw reads them): primitives of such vertices skip
     * clipping and projection */
    unsigned char *inside;
    uint32_t *outcode;           /* bit p: outside clip plane p (pipeline.c's numbering, at most 18) */
    double *win[5];
    float *psize;
    int32_t *snap[2];            /* x and y snapped to the sub-pixel grid (raster_snap_fixed) */
    /* A batch may hold several primitives of one mode, one after another
     * (a display list's glBegin/glEnd pairs with nothing between them,
     * lists.c): run r is the vertices [run_end[r - 1], run_end[r]), the
     * first from 0. With no runs the batch is one primitive. */
    size_t *run_end, nruns, runs_cap;
    /* The attributes besides position, normal, fog coordinate and edge
     * flag that the draw reads (ctx->draw_reads, which validate_draw keeps
     * from batch_reads, copied at begin_primitive): the
     * others need not be stored, and those who fill the batch may skip
     * them. stored_from: the first vertex from which every attribute is
     * stored (the inspector, begun inside glBegin/glEnd, reads colours). */
    unsigned reads;
    size_t stored_from;
};

enum {
    BATCH_READS_COLORS = 1,      /* primary and secondary: read when unlit */
    BATCH_READS_TEX0 = 2,        /* unit u's texture coordinates: BATCH_READS_TEX0 << u */
    BATCH_READS_ALL = ~0u,
};
/* Which of those attributes a draw made under the context's state reads
 * (validate_draw keeps it in ctx->draw_reads, on IL_NEW_LIGHTING_MODE,
 * IL_NEW_TEXTURE and IL_NEW_RENDER_MODE):
 * the colours unless lighting is on, a unit's texture coordinates when a
 * target of it is enabled; all of them in feedback and select modes and
 * while the inspector is on. None of it can change inside glBegin/glEnd. */
unsigned batch_reads(const struct il_context *ctx);
static inline int batch_reads_tex(const struct il_batch *b, unsigned u)
{
    return (b->reads & ((unsigned)BATCH_READS_TEX0 << u)) != 0;
}

struct il_batch *batch_create(void);
void batch_destroy(struct il_batch *b);
void batch_reset(struct il_batch *b);
/* Append a vertex with the context's current attributes. */
void batch_add(struct il_context *ctx, float x, float y, float z, float w);
/* Room for n more vertices, filled by the caller: returns the first new
 * index, or (size_t)-1 if memory ran out (the batch is then failed). */
size_t batch_reserve(struct il_context *ctx, size_t n);
/* The primitive begun at the last run's end (or at 0) ends here, and
 * the next vertices start another: 0 if memory ran out (nothing changes). */
int batch_end_run(struct il_batch *b);
/* Transform and light the vertices not lit yet. */
void batch_light_pending(struct il_context *ctx);
/* What lighting takes for lit vertex i: the eye-space point v (2.14.1:
 * divided by w), the normal n M^-1, and that normal after rescaling and
 * normalizing (the one lit with). */
void batch_lighting_inputs(struct il_context *ctx, size_t i, double v[3], double n_eye[3], double n_used[3]);
/* The eye-space point of homogeneous eye coordinates is xyz divided by this. */
static inline double batch_eye_divisor(double w) { return (w != 0.0 && w != 1.0) ? w : 1.0; }

#endif
