/* pipeline.c: see pipeline.h. */
#include "vertex/pipeline.h"

#include "core/math.h"
#include "core/threads.h"
#include "state/inspector.h"
#include "raster/texture.h"
#include "vertex/batch.h"
#include "vertex/texgen.h"
#include "vertex/transform.h"
#include "vertex/validate.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Window coordinates beyond +-2^21 would overflow the rasterizer's fixed
 * point; a viewport reaching that far gets extra clip planes at the band. */
#define GUARD_BAND 2097152.0

struct stage {
    struct il_context *ctx;
    const struct il_sink *sink;
    struct il_batch *b;
    double planes[4 + IL_MAX_CLIP_PLANES][4];  /* user (eye space) and guard band (clip space) */
    int user_planes, guard_planes;
    double near_w;  /* the near plane is z_c + near_w w_c >= 0: 1, or 0 for ARB_clip_control's ZERO_TO_ONE */
    int flat, first_convention;
    /* the units whose texture coordinates a sink reads: those that
     * texture, and unit 0 for feedback; the others are not computed */
    int need[IL_MAX_TEXTURE_UNITS];
    /* a part of a draw walked by several threads at once (parallel_walk):
     * this thread rasterizes the row blocks b with b % part_count ==
     * part_index; part_count 0 when one thread draws through the sink */
    int part_index, part_count;
    const void *part;            /* for a part: the sink's state for it (il_sink.part_run) */
    /* filled polygons to a sink with a box test (always so for a part):
     * those of inside vertices that hold no pixel centre of the bounds,
     * or none in a part's rows, are dropped before any setup */
    int reject_empty;
    struct il_rect bounds;
    /* and (reject_empty, the inspector off) those of small boxes that
     * cover none of the centres there (raster_fan_misses): most of a
     * dense mesh's triangles. The inspector keeps them: it picks its
     * candidates by their boxes (explain_candidate). */
    int reject_uncovered;
    /* and (reject_empty, the inspector off, one thread, a sink with a
     * polygon slot) an inside polygon is written straight into the sink's
     * storage (the rasterizer's queue), not copied there from the stack */
    int direct, in_slot;         /* in_slot: this polygon's window vertices are the queue's */
    /* what the sink reads of an inside polygon's vertices besides
     * position, depth, w and the primary colour (ctx->sink_reads, which
     * validate_draw keeps from il_sink.reads; the others are set to 0, not
     * copied): everything for the inspector */
    int need_secondary, need_fog, need_edges;
    /* the inspector watches this draw (ctx->explain, and a sink it
     * explains), and what it is told of each primitive (inspector.h) */
    int explaining;
    struct il_explain_source src;
};

/* Batch vertex i's clip coordinates: computed again where they are
 * needed (clipping, the other sinks, the inspector) by the same product
 * prepare_range takes, rather than stored for every vertex. */
static inline void batch_clip(struct il_context *ctx, const struct il_batch *b, size_t i, double clip[4])
{
    double eye[4] = { b->eye[0][i], b->eye[1][i], b->eye[2][i], b->eye[3][i] };
    mat4_transform(il_top_projection(ctx), eye, clip);
}
static void vertex_clip(const struct stage *st, size_t i, double clip[4]) { batch_clip(st->ctx, st->b, i, clip); }
void pipeline_vertex_clip(struct il_context *ctx, size_t i, double clip[4]) { batch_clip(ctx, ctx->batch, i, clip); }

/* ---- clipping ---- */

static double plane_distance(const struct stage *st, int p, const struct il_cvert *v)
{
    const double *c = v->clip;
    switch (p) { /* 2.12: -w <= x, y, z <= w; ARB_clip_control's ZERO_TO_ONE: 0 <= z */
    case 0: return c[3] + c[0];
    case 1: return c[3] - c[0];
    case 2: return c[3] + c[1];
    case 3: return c[3] - c[1];
    case 4: return c[2] + st->near_w * c[3];
    case 5: return c[3] - c[2];
    }
    p -= 6;
    if (p < st->user_planes) { /* 2.12: (p1 p2 p3 p4) . eye >= 0 */
        const double *q = st->planes[p], *e = v->eye;
        return q[0] * e[0] + q[1] * e[1] + q[2] * e[2] + q[3] * e[3];
    }
    const double *q = st->planes[p];
    return q[0] * c[0] + q[1] * c[1] + q[2] * c[2] + q[3] * c[3];
}

static int plane_count(const struct stage *st) { return 6 + st->user_planes + st->guard_planes; }

/* The point where in -> out crosses the plane, always interpolated from the
 * inside vertex so that an edge shared by two primitives clips to the same
 * point whichever way it is traversed. */
static void clip_point(const struct il_cvert *in, const struct il_cvert *out, double din, double dout,
                       struct il_cvert *r)
{
    double t = din / (din - dout);
    for (int k = 0; k < 4; k++) {
        r->clip[k] = in->clip[k] + t * (out->clip[k] - in->clip[k]);
        r->eye[k] = in->eye[k] + t * (out->eye[k] - in->eye[k]);
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
            r->tex[u][k] = (float)(in->tex[u][k] + t * ((double)out->tex[u][k] - in->tex[u][k]));
    }
    r->fogc = (float)(in->fogc + t * ((double)out->fogc - in->fogc));
    for (int f = 0; f < 2; f++)
        for (int c = 0; c < 2; c++)
            for (int k = 0; k < 4; k++)
                r->color[f][c][k] = (float)(in->color[f][c][k] +
                                            t * ((double)out->color[f][c][k] - in->color[f][c][k]));
}

/* Sutherland-Hodgman over every plane. The edge from v[i] to v[i+1] carries
 * v[i].edge; an edge created along a clip plane is not a boundary edge.
 * A convex polygon gains at most one vertex a plane, so cap (n + planes +
 * 1) always holds it; a non-convex one (whose drawing 2.6.1 leaves
 * undefined) can gain more, and is cut short at cap vertices. */
static int clip_polygon(const struct stage *st, struct il_cvert *v, int n, struct il_cvert *tmp, int cap)
{
    for (int p = 0; p < plane_count(st) && n > 0; p++) {
        int any_out = 0;
        for (int i = 0; i < n && !any_out; i++)
            any_out = !(plane_distance(st, p, &v[i]) >= 0.0);
        if (!any_out)
            continue;
        int m = 0;
        double d0 = plane_distance(st, p, &v[0]), di = d0;
        for (int i = 0; i < n; i++) {
            int j = i + 1 == n ? 0 : i + 1;
            double dj = j == 0 ? d0 : plane_distance(st, p, &v[j]);
            int in_i = di >= 0.0, in_j = dj >= 0.0;
            if (in_i && m < cap)
                tmp[m++] = v[i];
            if (in_i != in_j && m < cap) {
                struct il_cvert *r = &tmp[m++];
                if (in_i) {
                    clip_point(&v[i], &v[j], di, dj, r);
                    r->edge = 0;
                } else {
                    clip_point(&v[j], &v[i], dj, di, r);
                    r->edge = v[i].edge;
                }
            }
            di = dj;
        }
        memcpy(v, tmp, (size_t)m * sizeof *v);
        n = m;
    }
    return n;
}

/* Parametric clipping of a segment; 0 if nothing is left. */
static int clip_line(const struct stage *st, struct il_cvert *a, struct il_cvert *b)
{
    for (int p = 0; p < plane_count(st); p++) {
        double da = plane_distance(st, p, a), db = plane_distance(st, p, b);
        int ia = da >= 0.0, ib = db >= 0.0;
        if (ia && ib)
            continue;
        if (!ia && !ib)
            return 0;
        struct il_cvert r;
        if (ia) {
            clip_point(a, b, da, db, &r);
            *b = r;
        } else {
            clip_point(b, a, db, da, &r);
            *a = r;
        }
    }
    return 1;
}

/* Bit p set: v is outside plane p (or the distance is NaN). */
static uint32_t outcode(const struct stage *st, const struct il_cvert *v)
{
    uint32_t code = 0;
    for (int p = 0; p < plane_count(st); p++)
        if (!(plane_distance(st, p, v) >= 0.0))
            code |= 1u << p;
    return code;
}

/* ---- projection ---- */

/* 3.3: the derived point size, size sqrt(1 / (a + b d + c d^2)) clamped to
 * [POINT_SIZE_MIN, POINT_SIZE_MAX], d the eye's distance to the point.
 * (The fade of POINT_FADE_THRESHOLD_SIZE needs multisampling, which there
 * is none of.) */
static float point_size(const struct il_context *ctx, const double eye[4])
{
    const struct il_point_group *pg = &ctx->s.point;
    double s = pg->size;
    const float *a = pg->attenuation;
    if (a[0] != 1.0f || a[1] != 0.0f || a[2] != 0.0f) {
        double w = eye[3] != 0.0 ? eye[3] : 1.0;
        double x = eye[0] / w, y = eye[1] / w, z = eye[2] / w, d = il_sqrt(x * x + y * y + z * z);
        double q = a[0] + a[1] * d + a[2] * d * d;
        s = q > 0.0 ? s * il_sqrt(1.0 / q) : (double)pg->size_max;
    }
    if (s > pg->size_max) s = pg->size_max;
    if (s < pg->size_min) s = pg->size_min;
    return s == s ? (float)s : pg->size;
}

int pipeline_in_volume(const struct il_context *ctx, const double c[4])
{
    double zmin = ctx->s.transform.clip_depth_mode == GL_ZERO_TO_ONE ? 0.0 : -c[3];
    return c[0] >= -c[3] && c[0] <= c[3] && c[1] >= -c[3] && c[1] <= c[3] && c[2] >= zmin && c[2] <= c[3];
}

/* pipeline_window's body, inlined where every vertex is projected */
static inline __attribute__((always_inline)) void window_of(const struct il_context *ctx, const double clip[4],
                                                            double win[3])
{
    const struct il_viewport_group *vp = &ctx->s.viewport;
    double cw = clip[3];
    double nx = clip[0] / cw, ny = clip[1] / cw, nz = clip[2] / cw;
    if (ctx->s.transform.clip_origin == GL_UPPER_LEFT) /* ARB_clip_control: y_d = -y_c / w_c */
        ny = -ny;
    win[0] = (nx + 1.0) * (0.5 * vp->width) + vp->x;      /* 2.11.1 */
    win[1] = (ny + 1.0) * (0.5 * vp->height) + vp->y;
    if (ctx->s.transform.clip_depth_mode == GL_ZERO_TO_ONE) /* z_w = (f - n) z_d + n */
        win[2] = nz * (vp->far_val - vp->near_val) + vp->near_val;
    else
        win[2] = nz * (0.5 * (vp->far_val - vp->near_val)) + 0.5 * (vp->far_val + vp->near_val);
}

void pipeline_window(const struct il_context *ctx, const double clip[4], double win[3])
{
    window_of(ctx, clip, win);
}

/* The position part of pipeline_project: window x, y, z, w, fog, size. */
static void project_position(const struct il_context *ctx, const struct il_cvert *c, struct il_wvert *w)
{
    double win[3];
    window_of(ctx, c->clip, win);
    w->x = win[0];
    w->y = win[1];
    w->z = win[2];
    w->w = c->clip[3];
    /* 3.10: the eye-space distance, approximated by |z_e| as the spec
     * allows; or the fog coordinate given */
    double ez = c->eye[3] != 0.0 ? c->eye[2] / c->eye[3] : c->eye[2];
    w->fog = ctx->s.fog.coord_src == GL_FOG_COORD ? c->fogc : ez < 0.0 ? -ez : ez;
    w->size = point_size(ctx, c->eye);
}

void pipeline_project(const struct il_context *ctx, const struct il_cvert *c, int face, struct il_wvert *w)
{
    project_position(ctx, c, w);
    memcpy(w->color, c->color[face], sizeof w->color);
    memcpy(w->tex, c->tex, sizeof w->tex);
    w->edge = c->edge;
}

/* ---- primitives ---- */

/* Vertices are prepared (and lit, batch.c) on every thread of the pool
 * when a draw has this many, in chunks dealt out by a fixed rule: each
 * vertex's results are its own, whoever computes them. */
enum { CHUNK = 1024, PARALLEL_VERTICES = 8192 };

struct prepare_job { const struct stage *st; size_t s, n; };
static void prepare_range(const struct stage *st, size_t s, size_t e);
static void prepare_job_run(void *arg, int index, int count);

/* The final texture coordinates of every batch vertex, once per draw, and
 * the window coordinates of those inside every clip plane: 2.11 and
 * 2.11.4. A unit's coordinates are computed when it textures, and unit
 * 0's for feedback too; the others stay as given. 0 if memory ran out. */
static int prepare_vertices(struct stage *st)
{
    struct il_batch *b = st->b;
    if (b->post_cap < b->n) {
        size_t cap = b->n;
        for (int k = 0; k < 4; k++) {
            for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
                float *t = realloc(b->ttex[u][k], cap * sizeof *t);
                if (!t) return 0;
                b->ttex[u][k] = t;
            }
        }
        for (int k = 0; k < 5; k++) {
            double *w = realloc(b->win[k], cap * sizeof *w);
            if (!w) return 0;
            b->win[k] = w;
        }
        unsigned char *in = realloc(b->inside, cap);
        if (!in) return 0;
        b->inside = in;
        uint32_t *oc = realloc(b->outcode, cap * sizeof *oc);
        if (!oc) return 0;
        b->outcode = oc;
        float *ps = realloc(b->psize, cap * sizeof *ps);
        if (!ps) return 0;
        b->psize = ps;
        for (int k = 0; k < 2; k++) {
            int32_t *sn = realloc(b->snap[k], cap * sizeof *sn);
            if (!sn) return 0;
            b->snap[k] = sn;
        }
        b->post_cap = cap;
    }
    struct prepare_job job = { st, 0, b->n };
    if (b->n >= PARALLEL_VERTICES || (b->n > CHUNK && threads_parallel_pixels() == 0.0)) {
        if (!threads_run(prepare_job_run, &job))
            prepare_range(st, 0, b->n);
    } else {
        prepare_range(st, 0, b->n);
    }
    return 1;
}

/* Vertices [s, e) of prepare_vertices. */
static void prepare_range(const struct stage *st, size_t s, size_t e)
{
    struct il_context *ctx = st->ctx;
    struct il_batch *b = st->b;
    const il_mat4 *p = il_top_projection(ctx);
    for (size_t i = s; i < e; i++) {
        double eye[4] = { b->eye[0][i], b->eye[1][i], b->eye[2][i], b->eye[3][i] }, clip[4];
        mat4_transform(p, eye, clip);
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
            if (!st->need[u])
                continue;
            float t[4] = { b->tex[u][0][i], b->tex[u][1][i], b->tex[u][2][i], b->tex[u][3][i] }, o[4];
            double obj[4] = { b->obj[0][i], b->obj[1][i], b->obj[2][i], b->obj[3][i] };
            float n[3] = { b->normal[0][i], b->normal[1][i], b->normal[2][i] };
            texcoord_compute(ctx, u, obj, eye, n, t, o);
            for (int k = 0; k < 4; k++) b->ttex[u][k][i] = o[k];
        }
        /* inside every plane, and in front of the eye: project it once */
        struct il_cvert c;
        memcpy(c.clip, clip, sizeof clip);
        memcpy(c.eye, eye, sizeof eye);
        c.fogc = b->fogc[i];
        uint32_t code = outcode(st, &c);
        b->outcode[i] = code;
        int in = code == 0 && clip[3] > 0.0;
        b->inside[i] = (unsigned char)in;
        if (in) {
            struct il_wvert w;
            project_position(ctx, &c, &w);
            b->win[0][i] = w.x; b->win[1][i] = w.y; b->win[2][i] = w.z; b->win[3][i] = w.w;
            if (st->need_fog)
                b->win[4][i] = w.fog;
            if (st->need_edges)
                b->psize[i] = w.size;
            b->snap[0][i] = raster_snap_fixed(w.x); /* for the box test (raster/coverage.h) */
            b->snap[1][i] = raster_snap_fixed(w.y);
        }
    }
}

static void prepare_job_run(void *arg, int index, int count)
{
    const struct prepare_job *j = arg;
    for (size_t c = (size_t)index * CHUNK; c < j->n; c += (size_t)count * CHUNK)
        prepare_range(j->st, c, c + CHUNK < j->n ? c + CHUNK : j->n);
}

static void load(const struct stage *st, size_t i, struct il_cvert *c)
{
    const struct il_batch *b = st->b;
    for (int k = 0; k < 4; k++)
        c->eye[k] = b->eye[k][i];
    vertex_clip(st, i, c->clip);
    for (int k = 0; k < 4; k++) {
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) /* unread ones zero, for clipping */
            c->tex[u][k] = st->need[u] ? b->ttex[u][k][i] : 0.0f;
    }
    for (int f = 0; f < 2; f++)
        for (int k2 = 0; k2 < 2; k2++)
            for (int k = 0; k < 4; k++) c->color[f][k2][k] = b->out[f][k2][k][i];
    c->edge = b->edge[i];
    c->fogc = b->fogc[i];
}

/* 2.14.7: flat shading gives every vertex the provoking vertex's colours. */
static void take_colors(struct il_cvert *c, const struct il_cvert *provoking)
{
    memcpy(c->color, provoking->color, sizeof c->color);
}

static void stage_point(struct stage *st, size_t i)
{
    st->src.index++;
    struct il_cvert c;
    load(st, i, &c);
    if (outcode(st, &c) || !(c.clip[3] > 0.0))
        return;
    struct il_wvert w;
    pipeline_project(st->ctx, &c, IL_FRONT, &w);
    if (st->explaining)
        explain_point(st->ctx, &st->src, &w, i);
    st->sink->point(st->ctx, &w, 0.0);
    if (st->explaining)
        st->ctx->explain_tag = 0;
}

static void stage_line(struct stage *st, size_t i, size_t j, size_t provoking, int first)
{
    st->src.index++;
    struct il_cvert a, b;
    load(st, i, &a);
    load(st, j, &b);
    if (st->flat) {
        const struct il_cvert *p = provoking == i ? &a : &b;
        struct il_cvert pc = *p;
        take_colors(&a, &pc);
        take_colors(&b, &pc);
    }
    if (!clip_line(st, &a, &b) || !(a.clip[3] > 0.0) || !(b.clip[3] > 0.0))
        return;
    struct il_wvert wa, wb;
    pipeline_project(st->ctx, &a, IL_FRONT, &wa);
    pipeline_project(st->ctx, &b, IL_FRONT, &wb);
    if (st->explaining)
        explain_line(st->ctx, &st->src, &a, &b, &wa, &wb, (size_t[2]){ i, j }, provoking);
    st->sink->line(st->ctx, &wa, &wb, first, 0.0);
    if (st->explaining)
        st->ctx->explain_tag = 0;
}

/* 3.5.5: the depth slope of a polygon, for glPolygonOffset. */
static double polygon_offset(const struct il_context *ctx, const struct il_wvert *v, int n, int enabled)
{
    if (!enabled)
        return 0.0;
    double m = 0.0;
    for (int i = 1; i + 1 < n; i++) { /* the first triangle with an area */
        double ax = v[i].x - v[0].x, ay = v[i].y - v[0].y, az = v[i].z - v[0].z;
        double bx = v[i + 1].x - v[0].x, by = v[i + 1].y - v[0].y, bz = v[i + 1].z - v[0].z;
        double area = ax * by - ay * bx;
        if (area == 0.0)
            continue;
        double dzdx = (az * by - ay * bz) / area, dzdy = (ax * bz - az * bx) / area;
        dzdx = dzdx < 0 ? -dzdx : dzdx;
        dzdy = dzdy < 0 ? -dzdy : dzdy;
        m = dzdx > dzdy ? dzdx : dzdy;
        break;
    }
    int bits = ctx->draw_planes.depth_bits ? ctx->draw_planes.depth_bits : 16;
    double r = 1.0 / (double)((1ull << bits) - 1); /* one step of the depth buffer */
    return m * ctx->s.polygon.offset_factor + r * ctx->s.polygon.offset_units;
}

/* finish_polygon and stage_polygon_inside are inlined into stage_polygon,
 * where they run once per polygon: GCC stopped doing so on its own when the
 * inspector's hooks made them larger, and the calls cost the largest draws
 * a few per cent */
#define IL_INLINE static inline __attribute__((always_inline))
IL_INLINE void finish_polygon(struct stage *st, struct il_wvert *w, int n, const struct il_cvert *v,
                              const size_t *idx, size_t provoking);

/* A triangle or quad whose vertices are all inside (the usual case): their
 * window coordinates were computed once per vertex (prepare_vertices), so
 * neither clipping nor projection runs; the same values result. */
IL_INLINE int stage_polygon_inside(struct stage *st, const size_t *idx, int n, size_t provoking, int all_edges)
{
    const struct il_batch *b = st->b;
    for (int i = 0; i < n; i++)
        if (!b->inside[idx[i]])
            return 0;
    if (st->reject_empty) { /* from the snapped box, before any setup */
        int32_t sx[4], sy[4];
        for (int i = 0; i < n; i++) {
            sx[i] = b->snap[0][idx[i]];
            sy[i] = b->snap[1][idx[i]];
        }
        int32_t x0 = sx[0], x1 = x0, y0 = sy[0], y1 = y0;
        for (int i = 1; i < n; i++) {
            x0 = sx[i] < x0 ? sx[i] : x0; x1 = sx[i] > x1 ? sx[i] : x1;
            y0 = sy[i] < y0 ? sy[i] : y0; y1 = sy[i] > y1 ? sy[i] : y1;
        }
        if (raster_box_empty(&st->bounds, x0, x1, y0, y1))
            return 1; /* the rasterizer would draw nothing */
        if (st->part_count && !raster_box_touches(&st->bounds, y0, y1, st->part_index, st->part_count))
            return 1; /* none of this thread's rows */
        if (st->reject_uncovered &&
            raster_fan_misses(&st->bounds, sx, sy, n, x0, x1, y0, y1, st->part_index, st->part_count))
            return 1; /* a small polygon between the pixel centres */
    }
    struct il_wvert local[4], *w = st->direct ? st->sink->polygon_slot(st->ctx) : NULL;
    st->in_slot = w != NULL;
    if (!w)
        w = local;
    for (int i = 0; i < n; i++) {
        size_t j = idx[i], c = st->flat ? provoking : j;
        w[i].x = b->win[0][j]; w[i].y = b->win[1][j]; w[i].z = b->win[2][j]; w[i].w = b->win[3][j];
        w[i].fog = st->need_fog ? b->win[4][j] : 0.0;
        w[i].size = st->need_edges ? b->psize[j] : 0.0f;
        for (int k = 0; k < 4; k++)
            w[i].color[0][k] = b->out[IL_FRONT][0][k][c];
        for (int k = 0; k < 4; k++)
            w[i].color[1][k] = st->need_secondary ? b->out[IL_FRONT][1][k][c] : 0.0f;
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
            if (st->need[u])
                for (int k = 0; k < 4; k++) w[i].tex[u][k] = b->ttex[u][k][j];
        w[i].edge = all_edges || !st->need_edges ? 1 : b->edge[j];
    }
    finish_polygon(st, w, n, NULL, idx, provoking);
    return 1;
}

/* A polygon with a vertex outside a clip plane (or more than four):
 * clipped, then projected. Not inlined: its buffers make a frame of
 * kilobytes, which the usual polygon, all inside, should not pay for. */
static __attribute__((noinline)) void stage_polygon_clipped(struct stage *st, const size_t *idx, int n,
                                                            size_t provoking, int all_edges)
{
    if (n <= 4) { /* every vertex outside one plane: clipping leaves nothing */
        uint32_t all = 0xffffffffu;
        for (int i = 0; i < n; i++) all &= st->b->outcode[idx[i]];
        if (all)
            return;
    }
    enum { SMALL = 32 };
    struct il_cvert small[2][SMALL], *v = small[0], *tmp = small[1];
    struct il_wvert wsmall[SMALL], *w = wsmall;
    void *heap = NULL;
    int cap = n + plane_count(st) + 1;
    if (cap > SMALL) {
        heap = malloc((size_t)cap * (2 * sizeof *v + sizeof *w));
        if (!heap) {
            il_error(st->ctx, GL_OUT_OF_MEMORY);
            return;
        }
        v = heap;
        tmp = v + cap;
        w = (struct il_wvert *)(tmp + cap);
    }
    for (int i = 0; i < n; i++) {
        load(st, idx[i], &v[i]);
        if (all_edges)
            v[i].edge = 1;
    }
    if (st->flat) {
        struct il_cvert pc;
        load(st, provoking, &pc);
        for (int i = 0; i < n; i++)
            take_colors(&v[i], &pc);
    }
    n = clip_polygon(st, v, n, tmp, cap);
    for (int i = 0; i < n; i++)
        if (!(v[i].clip[3] > 0.0))
            n = 0;
    if (n >= 3) {
        for (int i = 0; i < n; i++)
            pipeline_project(st->ctx, &v[i], IL_FRONT, &w[i]);
        finish_polygon(st, w, n, v, NULL, provoking);
    }
    free(heap);
}

/* all_edges: strips and fans, whose edges are all boundary edges (2.6.2) */
static void stage_polygon(struct stage *st, const size_t *idx, int n, size_t provoking, int all_edges)
{
    st->src.index++;
    st->src.poly_idx = idx;
    st->src.poly_n = n;
    if (n <= 4 && stage_polygon_inside(st, idx, n, provoking, all_edges))
        return;
    stage_polygon_clipped(st, idx, n, provoking, all_edges);
}

/* Facing, culling and the polygon mode (3.5), from window coordinates;
 * back colours from the clipped vertices v, or from the batch (idx). */
IL_INLINE void finish_polygon(struct stage *st, struct il_wvert *w, int n, const struct il_cvert *v,
                              const size_t *idx, size_t provoking)
{
    {
        struct il_context *ctx = st->ctx;
        const struct il_polygon_group *pg = &ctx->s.polygon;
        /* 3.5.1: facing from the signed area in window coordinates */
        double area = 0.0;
        for (int i = 1; i + 1 < n; i++) /* relative to w[0], so small polygons far out keep their sign */
            area += (w[i].x - w[0].x) * (w[i + 1].y - w[0].y) - (w[i + 1].x - w[0].x) * (w[i].y - w[0].y);
        if (ctx->s.transform.clip_origin == GL_UPPER_LEFT) /* ARB_clip_control negates it */
            area = -area;
        int front = (area >= 0.0) == (pg->front_face == GL_CCW);
        int culled = pg->cull && (pg->cull_mode == GL_FRONT_AND_BACK ||
                                  (pg->cull_mode == GL_FRONT) == front);
        if (!culled) {
            /* 2.14.1: a back-facing polygon takes the back colours when
             * two-sided lighting is on */
            if (!front && ctx->s.lighting.lighting && ctx->s.lighting.two_side)
                for (int i = 0; i < n; i++) {
                    if (v) {
                        memcpy(w[i].color, v[i].color[IL_BACK], sizeof w[i].color);
                    } else {
                        size_t c = st->flat ? provoking : idx[i];
                        for (int k = 0; k < 4; k++) {
                            w[i].color[0][k] = st->b->out[IL_BACK][0][k][c];
                            w[i].color[1][k] = st->b->out[IL_BACK][1][k][c];
                        }
                    }
                }
            GLenum mode = pg->mode[front ? 0 : 1];
            long *orig = st->explaining ? explain_polygon(ctx, &st->src, w, n, v, idx, mode, front, provoking) : NULL;
            int32_t sx[4], sy[4]; /* the batch's snapped vertices, of polygons that were not clipped */
            int given = idx && n <= 4 && mode == GL_FILL;
            for (int i = 0; given && i < n; i++) {
                sx[i] = st->b->snap[0][idx[i]];
                sy[i] = st->b->snap[1][idx[i]];
            }
            if (mode == GL_FILL && st->part_count) {
                st->sink->part_polygon(ctx, st->part, w, n, given ? sx : NULL, given ? sy : NULL,
                                       polygon_offset(ctx, w, n, pg->offset_fill), st->part_index, st->part_count);
            } else if (mode == GL_FILL && idx && st->in_slot) { /* w is the sink's slot */
                st->sink->polygon_commit(ctx, n, sx, sy, polygon_offset(ctx, w, n, pg->offset_fill), 0);
            } else if (mode == GL_FILL) {
                st->sink->polygon(ctx, w, n, polygon_offset(ctx, w, n, pg->offset_fill));
            } else if (mode == GL_LINE) { /* 3.5.4: boundary edges as independent lines */
                double zoff = polygon_offset(ctx, w, n, pg->offset_line);
                for (int i = 0; i < n; i++)
                    if (w[i].edge) {
                        int i1 = i + 1 == n ? 0 : i + 1;
                        if (orig)
                            explain_edge(ctx, &st->src, w, orig, i, i1, front, v != NULL, provoking);
                        st->sink->line(ctx, &w[i], &w[i1], 1, zoff);
                    }
            } else { /* GL_POINT: vertices that start a boundary edge */
                double zoff = polygon_offset(ctx, w, n, pg->offset_point);
                for (int i = 0; i < n; i++)
                    if (w[i].edge) {
                        if (orig)
                            explain_edge(ctx, &st->src, w, orig, i, -1, front, v != NULL, provoking);
                        st->sink->point(ctx, &w[i], zoff);
                    }
            }
            if (orig) { /* only then: the threads of a parallel walk share ctx, and a store costs them */
                ctx->explain_tag = 0;
                free(orig);
            }
        }
    }
}

/* The polygons of the modes GL_TRIANGLES .. GL_QUAD_STRIP, numbered in
 * the order they are drawn (2.6.1, table 2.12 and ARB_provoking_vertex):
 * how many n vertices make, and polygon k's vertices (their count
 * returned), provoking vertex, and whether all its edges are boundary
 * edges (strips and fans, 2.6.2). The vertices are base + j, or el[j]. */
static size_t polygon_count(GLenum mode, size_t n)
{
    switch (mode) {
    case GL_TRIANGLES: return n / 3;
    case GL_TRIANGLE_STRIP:
    case GL_TRIANGLE_FAN: return n >= 3 ? n - 2 : 0;
    case GL_QUADS: return n / 4;
    case GL_QUAD_STRIP: return n >= 4 ? (n - 2) / 2 : 0;
    }
    return 0;
}

IL_INLINE int polygon_of(GLenum mode, const uint32_t *el, size_t base, size_t k, int first, size_t idx[4],
                         size_t *provoking, int *all_edges)
{
#define V(j) (el ? (size_t)el[j] : base + (size_t)(j))
    switch (mode) {
    case GL_TRIANGLES:
        idx[0] = V(3 * k); idx[1] = V(3 * k + 1); idx[2] = V(3 * k + 2);
        *provoking = first ? idx[0] : idx[2];
        *all_edges = 0;
        return 3;
    case GL_TRIANGLE_STRIP: /* every other one turned back to the strip's winding */
        idx[k & 1] = V(k); idx[!(k & 1)] = V(k + 1); idx[2] = V(k + 2);
        *provoking = first ? V(k) : idx[2];
        *all_edges = 1;
        return 3;
    case GL_TRIANGLE_FAN:
        idx[0] = V(0); idx[1] = V(k + 1); idx[2] = V(k + 2);
        *provoking = first ? idx[1] : idx[2];
        *all_edges = 1;
        return 3;
    case GL_QUADS:
        idx[0] = V(4 * k); idx[1] = V(4 * k + 1); idx[2] = V(4 * k + 2); idx[3] = V(4 * k + 3);
        *provoking = first ? idx[0] : idx[3];
        *all_edges = 0;
        return 4;
    default: /* GL_QUAD_STRIP */
        idx[0] = V(2 * k); idx[1] = V(2 * k + 1); idx[2] = V(2 * k + 3); idx[3] = V(2 * k + 2);
        *provoking = first ? idx[0] : idx[2];
        *all_edges = 1;
        return 4;
    }
#undef V
}

static void setup_planes(struct stage *st)
{
    struct il_context *ctx = st->ctx;
    st->near_w = ctx->s.transform.clip_depth_mode == GL_ZERO_TO_ONE ? 0.0 : 1.0;
    st->user_planes = 0;
    for (int i = 0; i < IL_MAX_CLIP_PLANES; i++)
        if (ctx->s.transform.clip_enabled[i])
            memcpy(st->planes[st->user_planes++], ctx->s.transform.clip_plane[i], sizeof st->planes[0]);
    /* guard band: x_w >= -G, x_w <= G, likewise y, written in clip space */
    const struct il_viewport_group *vp = &ctx->s.viewport;
    st->guard_planes = 0;
    double hw = 0.5 * vp->width, hh = 0.5 * vp->height;
    /* y_w = (s y_c / w_c + 1) hh + y, s = -1 for ARB_clip_control's UPPER_LEFT */
    double sy = ctx->s.transform.clip_origin == GL_UPPER_LEFT ? -1.0 : 1.0;
    double lo_x = vp->x, hi_x = vp->x + (double)vp->width, lo_y = vp->y, hi_y = vp->y + (double)vp->height;
    double *q;
    if (lo_x < -GUARD_BAND) { q = st->planes[st->user_planes + st->guard_planes++]; q[0] = hw; q[1] = 0; q[2] = 0; q[3] = hw + vp->x + GUARD_BAND; }
    if (hi_x > GUARD_BAND) { q = st->planes[st->user_planes + st->guard_planes++]; q[0] = -hw; q[1] = 0; q[2] = 0; q[3] = GUARD_BAND - vp->x - hw; }
    if (lo_y < -GUARD_BAND) { q = st->planes[st->user_planes + st->guard_planes++]; q[0] = 0; q[1] = sy * hh; q[2] = 0; q[3] = hh + vp->y + GUARD_BAND; }
    if (hi_y > GUARD_BAND) { q = st->planes[st->user_planes + st->guard_planes++]; q[0] = 0; q[1] = -sy * hh; q[2] = 0; q[3] = GUARD_BAND - vp->y - hh; }
}

static void walk_draw(struct stage *st, GLenum mode, const uint32_t *el, size_t n);
static int parallel_walk(struct stage *st, GLenum mode, const uint32_t *el, size_t n);

void pipeline_draw(struct il_context *ctx, GLenum mode)
{
    pipeline_draw_indexed(ctx, mode, NULL, ctx->batch->n);
}

void pipeline_draw_indexed(struct il_context *ctx, GLenum mode, const uint32_t *el, size_t n)
{
    struct il_batch *b = ctx->batch;
    struct stage st = { .ctx = ctx, .b = b, .src = { .mode = mode, .index = -1 } };
    if (ctx->new_state) /* set inside glBegin/glEnd (the inspector begun there) */
        validate_draw(ctx);
    const struct il_sink *sink = ctx->sink ? ctx->sink : &raster_sink;
    st.sink = sink;
    st.explaining = ctx->explain && sink->explained;
    if (st.explaining)
        explain_note_draw(ctx);
    st.flat = st.src.flat = ctx->s.lighting.shade_model == GL_FLAT;
    st.first_convention = ctx->s.lighting.provoking_vertex == GL_FIRST_VERTEX_CONVENTION;
    setup_planes(&st);
    unsigned reads = ctx->sink_reads; /* validate_draw's */
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        st.need[u] = ctx->texactive[u].tex || (u == 0 && (reads & IL_SINK_READS_TEX0));
    st.need_secondary = (reads & IL_SINK_READS_SECONDARY) != 0;
    st.need_fog = (reads & IL_SINK_READS_FOG) != 0;
    st.need_edges = (reads & IL_SINK_READS_EDGES) != 0;
    if (sink->bounds) {
        st.reject_empty = ctx->s.polygon.mode[0] == GL_FILL && ctx->s.polygon.mode[1] == GL_FILL &&
                          (!sink->centres || sink->centres(ctx));
        st.bounds = sink->bounds(ctx);
        st.reject_uncovered = st.reject_empty && !ctx->explain;
        /* walk_job_run's parts turn it off */
        st.direct = st.reject_empty && !ctx->explain && sink->polygon_slot && sink->polygon_commit;
    }
    if (!prepare_vertices(&st)) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    if (!parallel_walk(&st, mode, el, n))
        walk_draw(&st, mode, el, n);
    if (sink->end_draw) /* (the recorders: nothing is queued, glRenderMode drew the queue) */
        sink->end_draw(ctx);
}

/* The primitives of vertices base .. base + n - 1 (el NULL), or of
 * elements el[0 .. n), in order, to the stage's sink. */
static void walk(struct stage *st_, GLenum mode, const uint32_t *el, size_t base, size_t n)
{
    struct stage st = *st_;
    struct il_context *ctx = st.ctx;
    size_t i;
    int first = st.first_convention;
#define V(k) (el ? (size_t)el[k] : base + (size_t)(k))
    switch (mode) { /* 2.6.1, table 2.12 and ARB_provoking_vertex */
    case GL_POINTS:
        for (i = 0; i < n; i++) stage_point(&st, V(i));
        break;
    case GL_LINES:
        for (i = 0; i + 1 < n; i += 2) stage_line(&st, V(i), V(i + 1), first ? V(i) : V(i + 1), 1);
        break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
        for (i = 0; i + 1 < n; i++) stage_line(&st, V(i), V(i + 1), first ? V(i) : V(i + 1), i == 0);
        if (mode == GL_LINE_LOOP && n >= 2)
            stage_line(&st, V(n - 1), V(0), first ? V(n - 1) : V(0), 0); /* the pattern continues */
        break;
    /* each mode its own loop, polygon_of inlined for it */
#define POLYGONS(M)                                                                        \
    for (size_t k = 0, count = polygon_count(M, n); k < count; k++) {                      \
        size_t idx[4], provoking;                                                          \
        int all_edges, nv = polygon_of(M, el, base, k, first, idx, &provoking, &all_edges); \
        stage_polygon(&st, idx, nv, provoking, all_edges);                                 \
    }
    case GL_TRIANGLES: POLYGONS(GL_TRIANGLES) break;
    case GL_TRIANGLE_STRIP: POLYGONS(GL_TRIANGLE_STRIP) break;
    case GL_TRIANGLE_FAN: POLYGONS(GL_TRIANGLE_FAN) break;
    case GL_QUADS: POLYGONS(GL_QUADS) break;
    case GL_QUAD_STRIP: POLYGONS(GL_QUAD_STRIP) break;
#undef POLYGONS
    case GL_POLYGON:
        if (n >= 3 && n < ((size_t)1 << 28)) {
            size_t small[64], *idx = n <= 64 ? small : malloc(n * sizeof *idx);
            if (!idx) {
                il_error(ctx, GL_OUT_OF_MEMORY);
                break;
            }
            for (i = 0; i < n; i++) idx[i] = V(i);
            stage_polygon(&st, idx, (int)n, V(0), 0);
            if (idx != small) free(idx);
        }
        break;
    }
#undef V
}

/* A draw's primitives: the batch's runs one after the other (batch.h),
 * each as its own glBegin/glEnd would draw it. */
static void walk_draw(struct stage *st, GLenum mode, const uint32_t *el, size_t n)
{
    const struct il_batch *b = st->b;
    if (el || b->nruns == 0) {
        walk(st, mode, el, 0, n);
        return;
    }
    size_t from = 0;
    for (size_t r = 0; r < b->nruns; from = b->run_end[r++])
        walk(st, mode, NULL, from, b->run_end[r] - from);
    if (from < n) /* vertices after the last run's end are one more */
        walk(st, mode, NULL, from, n - from);
}

/* A large draw of filled polygons to the framebuffer is walked by every
 * thread of the pool at once, each drawing only its own row blocks, the
 * rasterizer's rule: a pixel is written by one thread, in primitive order,
 * as a single thread would write it. Each thread sets up only the
 * primitives that reach its rows (raster_box_touches). 0 if the draw is
 * not one of those (or the pool is busy): the caller walks it alone; so
 * too when the inspector is on, which counts primitives in order (the
 * pixels are the same either way). */
struct walk_job { const struct stage *st; GLenum mode; const uint32_t *el; size_t n; };

struct walk_part { const struct walk_job *j; struct stage st; };

static void walk_part_run(void *arg, const void *part)
{
    struct walk_part *p = arg;
    p->st.part = part;
    walk_draw(&p->st, p->j->mode, p->j->el, p->j->n);
}

static void walk_job_run(void *arg, int index, int count)
{
    struct walk_part p = { arg, *((const struct walk_job *)arg)->st };
    p.st.part_index = index;
    p.st.part_count = count;
    p.st.direct = 0; /* the slot is the calling thread's */
    p.st.sink->part_run(p.st.ctx, walk_part_run, &p);
}

static int parallel_walk(struct stage *st, GLenum mode, const uint32_t *el, size_t n)
{
    struct il_context *ctx = st->ctx;
    const struct il_polygon_group *pg = &ctx->s.polygon;
    if (!st->sink->part_run || !st->sink->bounds || mode < GL_TRIANGLES || mode == GL_POLYGON || ctx->explain ||
        pg->mode[0] != GL_FILL || pg->mode[1] != GL_FILL || threads_count() < 2)
        return 0;
    if (!(n >= PARALLEL_VERTICES || (n > 3 && threads_parallel_pixels() == 0.0)))
        return 0;
    st->sink->flush(ctx); /* earlier triangles first */
    struct walk_job job = { st, mode, el, n };
    return threads_run(walk_job_run, &job);
}
