/* blit.c: glBlitFramebuffer and its alias glBlitFramebufferEXT, for
 * single-sampled framebuffers: EXT_framebuffer_blit (its addition to
 * 4.3.3, "BlitFramebufferEXT transfers a rectangle of pixel values...",
 * and its Errors), GL 3.0's 4.3.3 "Copying Pixels" (Blitting Pixel
 * Rectangles), whose text ARB_framebuffer_object gives under the name
 * glBlitFramebuffer, with GL 3.2's correction of its format rule (bug
 * 5577), and GL 3.0's 5.4: BlitFramebuffer is not compiled into display
 * lists, it runs at once (commands.txt's exec).
 *
 * What a blit does here, exactly (README, docs/design.md):
 *
 * - Errors, in Mesa's order (the spec gives none): inside glBegin/glEnd
 *   INVALID_OPERATION; a read or draw framebuffer that is not complete
 *   (an incomplete object, or framebuffer 0 without a drawable)
 *   INVALID_FRAMEBUFFER_OPERATION; a filter other than NEAREST and LINEAR
 *   INVALID_ENUM; a mask bit other than COLOR, DEPTH and STENCIL_BUFFER_BIT
 *   INVALID_VALUE; DEPTH or STENCIL with LINEAR INVALID_OPERATION; then a
 *   buffer named in mask that the read or the draw framebuffer lacks is
 *   dropped from mask ("silently ignored": READ_BUFFER or DRAW_BUFFER
 *   NONE, no depth or no stencil buffer), and of the buffers left, depth
 *   buffers of different bits, or stencil buffers of different bits, are
 *   INVALID_OPERATION. A call with an error changes nothing. Colour needs
 *   no format check: every ilumina colour buffer is fixed-point in GL's
 *   sense (OSMesa's GL_FLOAT buffers hold colours clamped to [0, 1], as
 *   GL 1.5's buffers do), and GL 3.2 allows any conversion between
 *   fixed-point and floating-point buffers (GL 3.0's and ARB's text
 *   refused float to fixed; 3.2 corrected it, and Mesa allows it too).
 * - The mapping. Along each axis the destination pixel x, whose centre is
 *   x + 1/2, reads the source at u = s0 + (x + 1/2 - d0) (s1 - s0) / (d1 - d0),
 *   with (s0, s1) and (d0, d1) the rectangle's bounds as given, in either
 *   order: so a rectangle with X1 < X0 on either side mirrors, one
 *   reversed on both does not, and scaling up or down is this one line.
 *   It is computed exactly, in 128-bit integers (the bounds are any
 *   GLint: products reach 2^67), so the same pixels are read on every
 *   machine at every thread count. Clipping the rectangles (below) never
 *   changes u: GL 3.0 says the scaling and offset are those of the
 *   rectangles as given.
 * - NEAREST reads the source pixel floor(u) (a u exactly on a pixel edge
 *   reads the pixel that edge begins). LINEAR reads the pixels floor(u - 1/2)
 *   and floor(u - 1/2) + 1 with weights 1 - f and f, f = u - 1/2 -
 *   floor(u - 1/2) (the exact fraction, then one correctly rounded double
 *   division), each pixel clamped to the source rectangle (intersected
 *   with the source buffer): GL 3.0 asks CLAMP_TO_EDGE at the buffer's
 *   edge and lets the implementation clamp at the rectangle's; ilumina
 *   does, so that nothing beside the rectangle bleeds in. The colour is
 *   ((1 - fx) c00 + fx c10) (1 - fy) + ((1 - fx) c01 + fx c11) fy per
 *   component, in double, in that order, from the source components
 *   as [0, 1] values (fb_read_buffer_double, clamped), then packed into
 *   the destination's format (fb_pack_double: clamped and rounded). With
 *   rectangles of the same size on both axes no filtering is applied
 *   (the spec's words): LINEAR is NEAREST.
 * - Conversion: NEAREST between buffers of one format copies the stored
 *   bytes; between formats (8-bit, 5/6/5, 16-bit, float; RGB and RGBA; any
 *   channel order) each pixel is read as [0, 1] values and packed into
 *   the destination's format, as CopyPixels converts, with no pixel
 *   transfer; an alpha the source lacks reads 1. Depth and stencil values
 *   are copied as stored (their formats match: above).
 * - What is written: only the scissor test and the pixel ownership test
 *   apply to a blit (EXT_framebuffer_blit, GL 3.0: "Blit operations
 *   bypass the fragment pipeline"), so the colour, depth and stencil
 *   write masks, the depth and stencil tests, blending, the logic op,
 *   dithering and fog change nothing, and no fragment is counted by an
 *   occlusion query. (ilumina has no sRGB framebuffers, EXT_framebuffer_
 *   sRGB, so an sRGB texture attached is copied as stored, undecoded.)
 *   The destination pixels are those of the destination rectangle inside
 *   the draw framebuffer (ownership: all of ilumina's pixels are its own)
 *   and inside the scissor box when the test is on. Colour goes to every
 *   colour buffer DRAW_BUFFER selects: FRONT_AND_BACK's two, or the
 *   object's COLOR_ATTACHMENTi.
 * - A source outside the read framebuffer: the spec leaves undefined the
 *   destination pixels whose source pixel (floor(u), floor(v): the one
 *   NEAREST reads, for LINEAR too) lies outside the read buffer; ilumina
 *   leaves them untouched, as a user expects, and writes the others.
 * - The same buffer as source and destination, the rectangles
 *   overlapping: undefined in the spec; here it is as if the whole
 *   source were read first, then written (blit_read_source copies the
 *   pixels the blit reads before any is written).
 *
 * Memory: the per-column and per-row tables (the destination pixels
 * inside the draw buffer) and, when a copy is made, the source pixels the
 * blit reads (at most the read buffer's, at most twice the destination's
 * columns and rows); GL_OUT_OF_MEMORY, with nothing written, when they
 * cannot be had. */
#include "api/api.h"

#include "api/fbo.h"

#include "explain/explain.h"
#include "raster/framebuffer.h"
#include "raster/raster.h"

#include <stdlib.h>
#include <string.h>

#ifndef __SIZEOF_INT128__
#error "blit.c maps coordinates in 128-bit integers (GCC and Clang on 64-bit targets have them)"
#endif
__extension__ typedef __int128 i128;

/* floor(n / d) for d > 0 */
static i128 floor_div(i128 n, i128 d)
{
    i128 q = n / d;
    return n % d != 0 && n < 0 ? q - 1 : q;
}

/* ---- one axis of the mapping ---- */

/* The destination pixels written along one axis, first .. first + n - 1,
 * and for each the two source pixels it reads (tap[2i], tap[2i + 1], as
 * indices into used) and the second's weight (0 for NEAREST). used holds
 * the source coordinates read, ascending. */
struct axis {
    int first, n;
    int *tap;
    double *weight;
    int *used;
    int nused;
    int identity;    /* the source pixels read are used[0] + i, one a destination pixel, in order */
};

static void axis_free(struct axis *a)
{
    free(a->tap);
    free(a->weight);
    free(a->used);
    memset(a, 0, sizeof *a);
}

/* The axis of source bounds s0, s1 (a buffer of src_size pixels) and
 * destination bounds d0, d1, the destination clipped to [clip_lo, clip_hi):
 * 0 when memory is lacking. s0 != s1, d0 != d1. */
static int axis_map(struct axis *a, long long s0, long long s1, long long d0, long long d1, int src_size,
                    int clip_lo, int clip_hi, int linear)
{
    memset(a, 0, sizeof *a);
    long long S = s1 - s0, D = d1 - d0;
    long long lo = d0 < d1 ? d0 : d1, hi = d0 < d1 ? d1 : d0;
    if (lo < clip_lo) lo = clip_lo;
    if (hi > clip_hi) hi = clip_hi;
    /* the source pixels LINEAR may read: the rectangle inside the buffer */
    long long slo = s0 < s1 ? s0 : s1, shi = (s0 < s1 ? s1 : s0) - 1;
    if (slo < 0) slo = 0;
    if (shi > src_size - 1) shi = src_size - 1;
    if (lo >= hi || slo > shi)
        return 1; /* nothing written */
    int count = (int)(hi - lo);
    a->tap = malloc(2 * (size_t)count * sizeof *a->tap);
    a->weight = malloc((size_t)count * sizeof *a->weight);
    int *mark = calloc((size_t)(shi - slo + 1), sizeof *mark);
    if (!a->tap || !a->weight || !mark) {
        free(mark);
        axis_free(a);
        return 0;
    }
    const i128 den = 2 * (i128)D; /* u = s0 + (2x + 1 - 2 d0) S / den */
    int first = -1, n = 0;
    for (long long x = lo; x < hi; x++) {
        i128 A = 2 * (i128)x + 1 - 2 * (i128)d0;
        i128 num = A * S, dd = den;
        if (dd < 0) {
            num = -num;
            dd = -dd;
        }
        i128 nearest = s0 + floor_div(num, dd);
        if (nearest < slo || nearest > shi) { /* outside the read buffer (never the rectangle): untouched */
            if (first >= 0)
                break; /* u is monotonic in x: the pixels written are contiguous */
            continue;
        }
        long long t0 = (long long)nearest, t1 = t0;
        double w = 0.0;
        if (linear) { /* u - 1/2 = s0 + (A S - D) / (2 D) */
            i128 ln = A * S - D, ld = den;
            if (ld < 0) {
                ln = -ln;
                ld = -ld;
            }
            i128 q = floor_div(ln, ld), r = ln - q * ld;
            i128 c0 = s0 + q;
            long long l0 = c0 < slo ? slo : c0 > shi ? shi : (long long)c0;
            long long l1 = c0 + 1 < slo ? slo : c0 + 1 > shi ? shi : (long long)(c0 + 1);
            w = (double)r / (double)ld; /* both below 2^35: exact, one rounding */
            t0 = l0;
            t1 = w != 0.0 ? l1 : l0;
        }
        if (first < 0)
            first = (int)x;
        int i = (int)(x - first);
        a->tap[2 * i] = (int)t0;
        a->tap[2 * i + 1] = (int)t1;
        a->weight[i] = w;
        mark[t0 - slo] = mark[t1 - slo] = 1;
        n = i + 1;
    }
    a->first = first;
    a->n = n;
    int nused = 0;
    for (long long k = 0; k <= shi - slo; k++)
        nused += mark[k] != 0;
    a->used = malloc(((size_t)nused + 1) * sizeof *a->used);
    if (!a->used) {
        free(mark);
        axis_free(a);
        return 0;
    }
    for (long long k = 0, j = 0; k <= shi - slo; k++)
        if (mark[k]) {
            a->used[j] = (int)(slo + k);
            mark[k] = (int)j++; /* from a coordinate to its index in used */
        }
    a->nused = nused;
    for (int i = 0; i < 2 * n; i++)
        a->tap[i] = mark[a->tap[i] - slo];
    a->identity = S == D && !linear;
    free(mark);
    return 1;
}

/* ---- the source ---- */

/* The source pixels a blit reads, as single-sampled pixels: the read
 * framebuffer's own planes (p is read_planes, a used index k is read at
 * used[k]) or a copy of just the pixels read (p holds nused x nused
 * pixels, y up, k read at k). */
struct source {
    struct il_planes p;
    const int *col, *row;   /* NULL: the copy's own index */
    void *copy_color, *copy_depth;
    uint8_t *copy_stencil;
};

static int src_x(const struct source *s, int k) { return s->col ? s->col[k] : k; }
static int src_y(const struct source *s, int k) { return s->row ? s->row[k] : k; }

static void source_free(struct source *s)
{
    free(s->copy_color);
    free(s->copy_depth);
    free(s->copy_stencil);
}

/* Reads the source of a blit: the pixels the axes ax and ay read from the
 * read framebuffer, of the buffers in mask, as single-sampled pixels in
 * the read buffer's format (depth in its bits), before anything is
 * written. 0 when memory is lacking.
 *
 * A copy is made when a buffer read is also written (the same colour,
 * depth or stencil memory: a framebuffer blitted onto itself, or one
 * image attached to both), so that overlapping rectangles read what was
 * there before the blit; otherwise the read planes are read in place.
 *
 * Multisampled read framebuffers (EXT_framebuffer_multisample, GL 3.0
 * 4.3.3) are read here and nowhere else. Such a source must always be
 * copied, and this function must then resolve it: each copied colour
 * pixel the average of its samples (each sample read as [0, 1] values by
 * fb_read_buffer_double, summed in sample order in double, divided by the
 * sample count, then stored in the copy's format, or the copy made in a
 * float format so that the average is rounded once, by the destination's
 * packing), each depth and stencil pixel one sample's value (GL 3.0 says
 * only that the samples are "converted to a single sample"; sample 0, as
 * Mesa's llvmpipe does). Its errors belong in il_glBlitFramebuffer's
 * validation, at the place marked there. A multisampled draw framebuffer
 * instead needs the writes (put_pixels) to store each value in every
 * sample of the destination pixel ("replicated in each of the destination
 * samples"). */
static int blit_read_source(const struct il_context *ctx, GLbitfield mask, const struct axis *ax,
                            const struct axis *ay, struct source *s)
{
    const struct il_planes *r = &ctx->read_planes, *d = &ctx->draw_planes;
    memset(s, 0, sizeof *s);
    int alias = ((mask & GL_COLOR_BUFFER_BIT) && (r->color == d->color || r->color == d->color_also)) ||
                ((mask & GL_DEPTH_BUFFER_BIT) && r->depth == d->depth) ||
                ((mask & GL_STENCIL_BUFFER_BIT) && r->stencil == d->stencil);
    if (!alias) {
        s->p = *r;
        s->col = ax->used;
        s->row = ay->used;
        return 1;
    }
    int w = ax->nused, h = ay->nused;
    size_t n = (size_t)w * (size_t)h;
    s->p = *r;
    s->p.width = s->p.row_length = w;
    s->p.height = h;
    s->p.y_up = 1;
    s->p.color = s->p.color_also = NULL;
    s->p.depth = NULL;
    s->p.stencil = NULL;
    size_t bpp = (size_t)fb_bytes_per_pixel(r->format), zb = r->depth_bits == 16 ? 2 : 4;
    int failed = 0;
    if (mask & GL_COLOR_BUFFER_BIT) failed |= !(s->copy_color = malloc(n * bpp + 1));
    if (mask & GL_DEPTH_BUFFER_BIT) failed |= !(s->copy_depth = malloc(n * zb + 1));
    if (mask & GL_STENCIL_BUFFER_BIT) failed |= !(s->copy_stencil = malloc(n + 1));
    if (failed) {
        source_free(s);
        return 0;
    }
    s->p.color = s->copy_color;
    s->p.depth = s->copy_depth;
    s->p.stencil = s->copy_stencil;
    for (int j = 0; j < h; j++) {
        int y = ay->used[j];
        for (int i = 0; i < w; i++) {
            int x = ax->used[i];
            if (s->copy_color)
                memcpy(fb_address(&s->p, s->copy_color, i, j), fb_address(r, r->color, x, y), bpp);
            if (s->copy_depth)
                fb_depth_put(&s->p, i, j, fb_depth_get(r, x, y));
            if (s->copy_stencil)
                s->copy_stencil[(size_t)j * (size_t)w + (size_t)i] = r->stencil[(size_t)y * (size_t)r->width + (size_t)x];
        }
    }
    return 1;
}

/* ---- the writes ---- */

/* A source pixel's components as [0, 1] values */
static void src_color(const struct source *s, int i, int j, double c[4])
{
    fb_read_buffer_double(&s->p, s->p.color, src_x(s, i), src_y(s, j), c);
    for (int k = 0; k < 4; k++)
        c[k] = il_clamp01(c[k]);
}

/* The colour of destination column i, row j, packed in the draw buffer's
 * format (see the opening comment for the filter's arithmetic). */
static void blit_color(const struct source *s, enum il_pixel_format to, int raw, const struct axis *ax,
                       const struct axis *ay, int i, int j, uint8_t px[IL_PIXEL_BYTES_MAX])
{
    int x0 = ax->tap[2 * i], x1 = ax->tap[2 * i + 1], y0 = ay->tap[2 * j], y1 = ay->tap[2 * j + 1];
    if (raw) {
        fb_load_buffer(&s->p, s->p.color, src_x(s, x0), src_y(s, y0), px);
        return;
    }
    double c00[4], c[4];
    src_color(s, x0, y0, c00);
    double fx = ax->weight[i], fy = ay->weight[j];
    if (fx == 0.0 && fy == 0.0) {
        memcpy(c, c00, sizeof c);
    } else {
        double c10[4], c01[4], c11[4];
        src_color(s, x1, y0, c10);
        src_color(s, x0, y1, c01);
        src_color(s, x1, y1, c11);
        for (int k = 0; k < 4; k++) {
            double bottom = (1.0 - fx) * c00[k] + fx * c10[k];
            double top = (1.0 - fx) * c01[k] + fx * c11[k];
            c[k] = bottom * (1.0 - fy) + top * fy;
        }
    }
    fb_pack_double(to, c, px);
}

/* Every destination pixel of the axes: colour into every drawn buffer,
 * depth and stencil as stored. No mask, test or blending applies. */
static void put_pixels(struct il_context *ctx, GLbitfield mask, const struct source *s, const struct axis *ax,
                       const struct axis *ay, int linear)
{
    const struct il_planes *d = &ctx->draw_planes;
    static const GLboolean all[4] = { GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE };
    int raw = !linear && s->p.format == d->format;
    size_t bpp = (size_t)fb_bytes_per_pixel(d->format);
    void *bufs[2] = { d->color, d->color_also };
    for (int j = 0; j < ay->n; j++) {
        int y = ay->first + j;
        if (mask & GL_COLOR_BUFFER_BIT) {
            if (raw && ax->identity) { /* a row's span, as stored */
                const uint8_t *from = fb_address(&s->p, s->p.color, src_x(s, ax->tap[0]), src_y(s, ay->tap[2 * j]));
                for (int b = 0; b < 2; b++)
                    if (bufs[b])
                        memcpy(fb_address(d, bufs[b], ax->first, y), from, (size_t)ax->n * bpp);
            } else {
                for (int i = 0; i < ax->n; i++) {
                    uint8_t px[IL_PIXEL_BYTES_MAX];
                    blit_color(s, d->format, raw, ax, ay, i, j, px);
                    fb_write(d, ax->first + i, y, px, all);
                }
            }
        }
        if (mask & GL_DEPTH_BUFFER_BIT)
            for (int i = 0; i < ax->n; i++)
                fb_depth_put(d, ax->first + i, y,
                             fb_depth_get(&s->p, src_x(s, ax->tap[2 * i]), src_y(s, ay->tap[2 * j])));
        if (mask & GL_STENCIL_BUFFER_BIT)
            for (int i = 0; i < ax->n; i++) {
                size_t at = (size_t)src_y(s, ay->tap[2 * j]) * (size_t)s->p.width + (size_t)src_x(s, ax->tap[2 * i]);
                d->stencil[(size_t)y * (size_t)d->width + (size_t)(ax->first + i)] = s->p.stencil[at];
            }
    }
    struct il_explain *e = ctx->explain;
    void *shown = d->color ? d->color : d->color_also;
    if (e && (mask & GL_COLOR_BUFFER_BIT) && shown && e->x >= ax->first && e->x < ax->first + ax->n &&
        e->y >= ay->first && e->y < ay->first + ay->n) {
        double c[4];
        fb_read_buffer_double(d, shown, e->x, e->y, c);
        explain_note_write(ctx, IL_WRITER_BLIT, c);
    }
}

/* ---- the command ---- */

void il_glBlitFramebuffer(GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,
                          GLbitfield mask, GLenum filter)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->draw_fb->name || ctx->read_fb->name)
        framebuffer_select(ctx); /* completeness and planes now (another context may have changed storage) */
    if (!framebuffer_ready(ctx->draw_fb) || !framebuffer_ready(ctx->read_fb)) {
        il_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION);
        return;
    }
    if (filter != GL_NEAREST && filter != GL_LINEAR) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (mask & ~(GLbitfield)(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if ((mask & (GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) && filter != GL_NEAREST) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    /* Multisampled framebuffers' errors go here (Mesa's order): SAMPLES of
     * a multisampled read and a multisampled draw framebuffer differing,
     * and with either multisampled, rectangles of different sizes
     * (|X1 - X0| or |Y1 - Y0|), are INVALID_OPERATION (GL 3.0 4.3.3). */
    const struct il_planes *r = &ctx->read_planes, *d = &ctx->draw_planes;
    /* a buffer either framebuffer lacks: its bit is silently ignored */
    if (!r->color || (!d->color && !d->color_also))
        mask &= ~(GLbitfield)GL_COLOR_BUFFER_BIT;
    if (!r->stencil || !d->stencil)
        mask &= ~(GLbitfield)GL_STENCIL_BUFFER_BIT;
    if ((mask & GL_STENCIL_BUFFER_BIT) && ctx->read_fb->stencil.bits != ctx->draw_fb->stencil.bits) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!r->depth || !d->depth)
        mask &= ~(GLbitfield)GL_DEPTH_BUFFER_BIT;
    if ((mask & GL_DEPTH_BUFFER_BIT) && r->depth_bits != d->depth_bits) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!mask || sx0 == sx1 || sy0 == sy1 || dx0 == dx1 || dy0 == dy1)
        return;
    /* "If the source and destination dimensions are identical, no filtering is applied" */
    long long sw = (long long)sx1 - sx0, sh = (long long)sy1 - sy0, dw = (long long)dx1 - dx0,
              dh = (long long)dy1 - dy0;
    int linear = filter == GL_LINEAR && !((sw == dw || sw == -dw) && (sh == dh || sh == -dh));
    struct il_rect clip = raster_bounds(ctx); /* the draw framebuffer and the scissor box */
    struct axis ax, ay;
    struct source s;
    int ok = axis_map(&ax, sx0, sx1, dx0, dx1, r->width, clip.x0, clip.x1, linear);
    ok = axis_map(&ay, sy0, sy1, dy0, dy1, r->height, clip.y0, clip.y1, linear) && ok;
    if (ok && ax.n > 0 && ay.n > 0) {
        ok = blit_read_source(ctx, mask, &ax, &ay, &s);
        if (ok) {
            put_pixels(ctx, mask, &s, &ax, &ay, linear);
            source_free(&s);
        }
    }
    axis_free(&ax);
    axis_free(&ay);
    if (!ok)
        il_error(ctx, GL_OUT_OF_MEMORY);
}

void il_glBlitFramebufferEXT(GLint sx0, GLint sy0, GLint sx1, GLint sy1, GLint dx0, GLint dy0, GLint dx1, GLint dy1,
                             GLbitfield mask, GLenum filter)
{
    call_glBlitFramebuffer(sx0, sy0, sx1, sy1, dx0, dy0, dx1, dy1, mask, filter);
}
