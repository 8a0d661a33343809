/* line.c: line segments (3.4) and points (3.3), non-antialiased.
 *
 * Lines follow the diamond-exit rule of 3.4.1: the segment from a to b
 * produces the fragment of each pixel whose diamond |x - xc| + |y - yc| < 1/2
 * it leaves, and not the one b lies in. The diamond is closed at its top
 * (minor-axis) corner, so a line exactly on a pixel boundary still draws,
 * into the pixel below or to the left of it (as Mesa does). Wide lines
 * replicate each fragment across the minor axis (3.4.2): the w pixels whose
 * centres lie in [v - w/2, v + w/2), the same rule for every width.
 * Points are squares of the rounded size (3.3.1). */
#include "raster/raster.h"

#include "core/math.h"
#include "state/inspector.h"
#include "raster/texture.h"

#include <string.h>

static double round_size(double s, double max)
{
    double r = il_floor(s + 0.5);
    return r < 1.0 ? 1.0 : r > max ? max : r;
}

/* Texture coordinates at t along the segment, and their derivative along
 * it per pixel of its length len (3.8.8 for lines); nothing across it. */
static void line_texcoords(const struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                           double t, double len, struct il_texcoord tc[IL_MAX_TEXTURE_UNITS])
{
    double wa = 1.0 / a->w, wb = 1.0 / b->w;
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        if (!ctx->texactive[u].tex)
            continue;
        double n[4], g[4];
        for (int k = 0; k < 4; k++) {
            double pa = a->tex[u][k] * wa, pb = b->tex[u][k] * wb;
            n[k] = (1.0 - t) * pa + t * pb;
            g[k] = (pb - pa) / len;
        }
        double iq = 1.0 / n[3], c[3] = { n[0] * iq, n[1] * iq, n[2] * iq };
        tc[u].s = c[0]; tc[u].t = c[1]; tc[u].r = c[2];
        for (int k = 0; k < 3; k++) {
            tc[u].dx[k] = (g[k] - c[k] * g[3]) * iq;
            tc[u].dy[k] = 0.0;
        }
    }
}

/* The texture coordinates of a point or a pixel rectangle: constant, so
 * lambda is -infinity and the magnification filter applies. */
void raster_constant_texcoords(const struct il_context *ctx, const float tex[IL_MAX_TEXTURE_UNITS][4],
                               struct il_texcoord tc[IL_MAX_TEXTURE_UNITS])
{
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        if (!ctx->texactive[u].tex)
            continue;
        double iq = 1.0 / tex[u][3];
        tc[u].s = tex[u][0] * iq; tc[u].t = tex[u][1] * iq; tc[u].r = tex[u][2] * iq;
        for (int k = 0; k < 3; k++) tc[u].dx[k] = tc[u].dy[k] = 0.0;
    }
}

/* Perspective-correct along the segment, relative to a (see triangle.c). */
static void shade(const struct il_wvert *a, const struct il_wvert *b, double t, double zoff,
                  double *z, double *fog, float colors[2][4])
{
    double ia = (1.0 - t) / a->w, ib = t / b->w, q = ia + ib;
    *fog = a->fog + ib * (b->fog - a->fog) / q;
    for (int c = 0; c < 2; c++)
        for (int k = 0; k < 4; k++) {
            double ca = a->color[c][k];
            colors[c][k] = (float)(ca + ib * (b->color[c][k] - ca) / q);
        }
    *z = il_clamp01(a->z + t * (b->z - a->z) + zoff);
}

/* Where, past the column centre, a line of slope m through the centre's
 * column at minor offset d (-1/2 < d <= 1/2) leaves the diamond. */
static double diamond_exit(double d, double m)
{
    if (1.0 + m > 0.0) {
        double s = (0.5 - d) / (1.0 + m);
        if (d + m * s >= 0.0)
            return s;
    }
    return (0.5 + d) / (1.0 - m);
}

void raster_line(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b, int first,
                 double zoffset)
{
    raster_flush(ctx); /* queued triangles come first */
    if (first)
        ctx->line_stipple_counter = 0;
    double ax = raster_snap(a->x), ay = raster_snap(a->y), bx = raster_snap(b->x), by = raster_snap(b->y);
    double dx = bx - ax, dy = by - ay;
    int xmajor = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    /* major axis u, minor axis v; mirror u so that the line runs to +u */
    double ua = xmajor ? ax : ay, ub = xmajor ? bx : by;
    double va = xmajor ? ay : ax, vb = xmajor ? by : bx;
    double sign = ub >= ua ? 1.0 : -1.0;
    ua *= sign;
    ub *= sign;
    double du = ub - ua;
    if (!(du > 0.0))
        return; /* a point: b is in the diamond a leaves, so nothing */
    double m = (vb - va) / du;
    double len = il_sqrt(dx * dx + dy * dy);

    const struct il_line_group *lg = &ctx->s.line;
    int width = (int)round_size(lg->width, IL_MAX_LINE_WIDTH);
    struct il_rect r = raster_bounds(ctx);
    int64_t ilo = (int64_t)il_floor(ua - 0.5), ihi = (int64_t)il_floor(ub + 0.5);
    for (int64_t i = ilo; i <= ihi; i++) {
        double uc = (double)i + 0.5;
        double vline = va + (uc - ua) * m;
        double j = -il_floor(-(vline - 1.0)); /* ceil(v - 1): the centre in [v - 1/2, v + 1/2) */
        double e = uc + diamond_exit(vline - (j + 0.5), m);
        if (!(ua < e && ub >= e))
            continue;
        if (lg->stipple) { /* 3.4.2: one stipple bit per major-axis step */
            int bit = (int)((ctx->line_stipple_counter / (unsigned)lg->stipple_repeat) & 15u);
            ctx->line_stipple_counter++;
            if (!((lg->stipple_pattern >> bit) & 1))
                continue;
        }
        double t = (uc - ua) / du;
        t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
        double z, fog;
        float colors[2][4];
        shade(a, b, t, zoffset, &z, &fog, colors);
        struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
        if (ctx->texturing)
            line_texcoords(ctx, a, b, t, len, tc);
        if (ctx->explain) { /* the inspector: b's weights, for fragment_write's hook */
            double ia = (1.0 - t) / a->w, ib = t / b->w;
            ctx->explain->line_weight = ib / (ia + ib);
            ctx->explain->line_linear = t;
            ctx->explain->writer = IL_WRITER_LINE;
            explain_note_texturing(ctx, ctx->texturing ? colors[0] : NULL, tc);
        }
        if (ctx->texturing)
            texture_fragment(ctx, tc, colors[0]);
        int64_t col = sign > 0 ? i : -i - 1; /* back from the mirrored column */
        int64_t j0 = width == 1 ? (int64_t)j : (int64_t)-il_floor(-(vline - width * 0.5 - 0.5));
        for (int64_t k = j0; k < j0 + width; k++) {
            int64_t x = xmajor ? col : k, y = xmajor ? k : col;
            if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1)
                fragment_write(ctx, (int)x, (int)y, z, fog, colors);
        }
    }
}

void raster_point(struct il_context *ctx, const struct il_wvert *v, double zoffset)
{
    raster_flush(ctx);
    int size = (int)round_size(v->size, IL_MAX_POINT_SIZE);
    /* 3.3.1: odd sizes centre on the pixel the point is in, even sizes on
     * the nearest pixel corner */
    double vx = raster_snap(v->x), vy = raster_snap(v->y);
    double x0 = size & 1 ? il_floor(vx) - (size - 1) / 2 : il_floor(vx + 0.5) - size / 2;
    double y0 = size & 1 ? il_floor(vy) - (size - 1) / 2 : il_floor(vy + 0.5) - size / 2;
    struct il_rect r = raster_bounds(ctx);
    double z = il_clamp01(v->z + zoffset);
    float colors[2][4];
    memcpy(colors, v->color, sizeof colors);
    struct il_texcoord tc[IL_MAX_TEXTURE_UNITS];
    if (ctx->texturing)
        raster_constant_texcoords(ctx, v->tex, tc);
    if (ctx->explain) {
        ctx->explain->writer = IL_WRITER_POINT;
        explain_note_texturing(ctx, ctx->texturing ? colors[0] : NULL, tc);
    }
    if (ctx->texturing)
        texture_fragment(ctx, tc, colors[0]);
    for (int dy = 0; dy < size; dy++)
        for (int dx = 0; dx < size; dx++) {
            double x = x0 + dx, y = y0 + dy;
            if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1)
                fragment_write(ctx, (int)x, (int)y, z, v->fog, (const float (*)[4])colors);
        }
}

static void raster_polygon(struct il_context *ctx, const struct il_wvert *v, int n, double zoffset)
{
    if (n <= 4) { /* a triangle or a quad: one entry of the queue */
        const struct il_wvert *p[4] = { &v[0], &v[1], &v[2], n == 4 ? &v[3] : NULL };
        raster_fan(ctx, p, n, zoffset, 0);
        return;
    }
    for (int i = 1; i + 1 < n; i++) { /* a fan: polygons are convex (2.6.1) */
        const struct il_wvert *p[3] = { &v[0], &v[i], &v[i + 1] };
        raster_fan(ctx, p, 3, zoffset, i - 1);
    }
}

const struct il_sink raster_sink = {
    .point = raster_point, .line = raster_line, .polygon = raster_polygon,
    .reads = raster_reads,
    .explained = 1,
    .end_draw = raster_end_draw,
    .bounds = raster_bounds,
    .centres = raster_centres,
    .polygon_slot = raster_fan_slot,
    .polygon_commit = raster_fan_commit,
    .flush = raster_flush,
    .part_run = raster_part_run,
    .part_polygon = raster_part_polygon,
};
