/* fragment.c: the colour sum (3.9) and the per-fragment operations (4.1)
 * for one fragment, and the writes (4.2.2). The scissor test (4.1.2) is
 * applied by every rasterizer through raster_bounds. */
#include "raster/raster.h"

#include "core/math.h"
#include "state/inspector.h"
#include "raster/framebuffer.h"

#include <string.h>

struct il_rect raster_bounds(const struct il_context *ctx)
{
    struct il_rect r = { 0, 0, ctx->draw_planes.width, ctx->draw_planes.height };
    const struct il_scissor_group *s = &ctx->s.scissor;
    if (s->enabled) {
        long long x1 = (long long)s->x + s->width, y1 = (long long)s->y + s->height;
        if (s->x > r.x0) r.x0 = s->x;
        if (s->y > r.y0) r.y0 = s->y;
        if (x1 < r.x1) r.x1 = (int)(x1 < 0 ? 0 : x1);
        if (y1 < r.y1) r.y1 = (int)(y1 < 0 ? 0 : y1);
    }
    return r;
}

int raster_centres(const struct il_context *ctx)
{
    return !(ctx->draw_planes.samples && ctx->s.multisample.multisample);
}

static uint32_t unorm8(double v) { return (uint32_t)il_floor(il_clamp01(v) * 255.0 + 0.5); }

/* 4.1.5: apply a stencil operation to the stored value, through the
 * writemask; the buffer has 8 bits. */
static void stencil_apply(const struct il_context *ctx, uint8_t *sp, GLenum op)
{
    const struct il_stencil_group *st = &ctx->s.stencil;
    unsigned v = *sp, ref = st->ref < 0 ? 0u : st->ref > 255 ? 255u : (unsigned)st->ref;
    switch (op) {
    case GL_ZERO: v = 0; break;
    case GL_REPLACE: v = ref; break;
    case GL_INCR: v = v < 255 ? v + 1 : 255; break;
    case GL_DECR: v = v > 0 ? v - 1 : 0; break;
    case GL_INVERT: v = ~v & 0xff; break;
    case GL_INCR_WRAP: v = (v + 1) & 0xff; break;
    case GL_DECR_WRAP: v = (v - 1) & 0xff; break;
    default: return; /* GL_KEEP */
    }
    unsigned m = st->writemask & 0xff;
    *sp = (uint8_t)((*sp & ~m) | (v & m));
}

/* Table 4.1: the factor for channel k (3 = alpha) of source s, destination d. */
static double blend_factor(GLenum f, int k, const double s[4], const double d[4], const float c[4])
{
    switch (f) {
    case GL_ZERO: return 0.0;
    case GL_ONE: return 1.0;
    case GL_SRC_COLOR: return s[k];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0 - s[k];
    case GL_DST_COLOR: return d[k];
    case GL_ONE_MINUS_DST_COLOR: return 1.0 - d[k];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0 - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0 - d[3];
    case GL_CONSTANT_COLOR: return c[k];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0 - c[k];
    case GL_CONSTANT_ALPHA: return c[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0 - c[3];
    default: /* GL_SRC_ALPHA_SATURATE */
        return k == 3 ? 1.0 : (s[3] < 1.0 - d[3] ? s[3] : 1.0 - d[3]);
    }
}

/* 4.1.8: the blended colour, clamped to [0, 1] (kept in double until it
 * is converted to the buffer's fixed point: one rounding, not two) */
static void blend(const struct il_color_buffer_group *cg, const double s[4], const double d[4], double out[4])
{
    for (int k = 0; k < 4; k++) {
        GLenum sf = k == 3 ? cg->blend_src_alpha : cg->blend_src_rgb;
        GLenum df = k == 3 ? cg->blend_dst_alpha : cg->blend_dst_rgb;
        double a = s[k], b = d[k], r;
        switch (k == 3 ? cg->blend_equation_alpha : cg->blend_equation) {
        case GL_MIN: r = a < b ? a : b; break;
        case GL_MAX: r = a > b ? a : b; break;
        case GL_FUNC_SUBTRACT:
            r = a * blend_factor(sf, k, s, d, cg->blend_color) - b * blend_factor(df, k, s, d, cg->blend_color);
            break;
        case GL_FUNC_REVERSE_SUBTRACT:
            r = b * blend_factor(df, k, s, d, cg->blend_color) - a * blend_factor(sf, k, s, d, cg->blend_color);
            break;
        default: /* GL_FUNC_ADD */
            r = a * blend_factor(sf, k, s, d, cg->blend_color) + b * blend_factor(df, k, s, d, cg->blend_color);
            break;
        }
        out[k] = il_clamp01(r);
    }
}

/* 4.1.10: the logic operation on the stored bits (the same for every
 * format, since it works bit by bit) */
static uint8_t logic(GLenum op, uint8_t s, uint8_t d)
{
    unsigned r;
    switch (op) {
    case GL_CLEAR: r = 0; break;
    case GL_AND: r = s & d; break;
    case GL_AND_REVERSE: r = s & ~d; break;
    case GL_AND_INVERTED: r = ~s & d; break;
    case GL_NOOP: r = d; break;
    case GL_XOR: r = s ^ d; break;
    case GL_OR: r = s | d; break;
    case GL_NOR: r = ~(s | d); break;
    case GL_EQUIV: r = ~(s ^ d); break;
    case GL_INVERT: r = ~d; break;
    case GL_OR_REVERSE: r = s | ~d; break;
    case GL_COPY_INVERTED: r = ~s; break;
    case GL_OR_INVERTED: r = ~s | d; break;
    case GL_NAND: r = ~(s & d); break;
    case GL_SET: r = 0xff; break;
    default: r = s; break; /* GL_COPY */
    }
    return (uint8_t)r;
}

/* Blending or the logic op, then the masked write, into one colour
 * buffer; with rec, only what would be written is recorded. */
static inline void write_buffer(const struct il_context *ctx, const struct il_planes *fb, void *buffer, int x, int y,
                                const double c[4], struct ilumina_fragment *rec)
{
    const struct il_color_buffer_group *cg = &ctx->s.color;
    uint8_t px[IL_PIXEL_BYTES_MAX];
    double out[4] = { c[0], c[1], c[2], c[3] };
    if (cg->logic_op) { /* 4.1.10: it replaces blending */
        uint8_t d[IL_PIXEL_BYTES_MAX];
        fb_pack_double(fb->format, c, px);
        fb_load_buffer(fb, buffer, x, y, d);
        /* on the stored bits, every byte of the pixel; a float buffer (GL
         * 3.0 4.1.11: the logic op has no effect on a floating-point
         * destination) takes the colour as it is, still unblended */
        for (int k = 0; k < IL_PIXEL_BYTES_MAX && !fb_is_float(fb->format); k++)
            px[k] = logic(cg->logic_opcode, px[k], d[k]);
    } else if (cg->blend) {
        double d[4];
        fb_read_buffer_double(fb, buffer, x, y, d);
        blend(cg, c, d, out);
        fb_pack_double(fb->format, out, px);
        if (rec) {
            rec->blended = 1;
            memcpy(rec->blend_src, c, sizeof rec->blend_src);
            memcpy(rec->blend_dst, d, sizeof rec->blend_dst);
            memcpy(rec->blend_result, out, sizeof rec->blend_result);
        }
    } else {
        fb_pack_double(fb->format, c, px);
    }
    if (!rec) {
        fb_write_buffer(fb, buffer, x, y, px, cg->mask);
        return;
    }
    /* what the buffer would hold, as R G B A in 8 bits */
    double now[4];
    fb_read_buffer_double(fb, buffer, x, y, now);
    rec->logic_op = cg->logic_op != GL_FALSE;
    for (int k = 0; k < 4; k++)
        rec->color_mask[k] = cg->mask[k] != GL_FALSE;
    for (int k = 0; k < 4; k++)
        rec->written[k] = cg->mask[k] && !cg->logic_op ? (uint8_t)unorm8(out[k]) : (uint8_t)unorm8(now[k]);
    if (cg->logic_op) { /* the bytes themselves, in RGBA8 and BGRA8 order */
        uint8_t d[IL_PIXEL_BYTES_MAX];
        fb_load_buffer(fb, buffer, x, y, d);
        for (int k = 0; k < 4 && (fb->format == IL_FMT_RGBA8 || fb->format == IL_FMT_BGRA8); k++) {
            int byte = fb->format == IL_FMT_BGRA8 && k < 3 ? 2 - k : k;
            rec->written[k] = cg->mask[k] ? px[byte] : d[byte];
        }
    }
}

/* 4.1.4 - 4.1.10, in the spec's order: the alpha test, the stencil test,
 * the depth test, then for each colour buffer drawn to blending or the
 * logic op and the masked write. Dithering (4.1.9) selects the nearest
 * representable colour: enabled or not, ilumina does not dither. */
/* 3.10: the fog factor for fog coordinate c, in [0, 1] */
static double fog_factor(const struct il_fog_group *fg, double c)
{
    double f;
    switch (fg->mode) {
    case GL_LINEAR:
        /* start = end leaves the ratio undefined: no fog before it, all after */
        f = fg->end != fg->start ? (fg->end - c) / (fg->end - fg->start) : (c <= fg->start ? 1.0 : 0.0);
        break;
    case GL_EXP2: {
        double dc = fg->density * c;
        f = il_exp2(-(dc * dc) * 1.4426950408889634); /* e^-(dc)^2 */
        break;
    }
    default: /* GL_EXP */
        f = il_exp2(-(fg->density * c) * 1.4426950408889634);
        break;
    }
    return il_clamp01(f);
}

/* What fragment_run did with a fragment: it passed the depth test (and
 * so the alpha and stencil tests before it; 4.1.7: an occlusion query
 * counts it), and it was (or would be) written to a colour buffer. */
enum { FRAGMENT_PASSED = 1, FRAGMENT_WRITTEN = 2 };

/* The fragment's colour from here on (3.9, 3.10), in double, rounded
 * once when it is written: the colour sum, then fog. */
static inline void fragment_shade(const struct il_context *ctx, double fogc, const float colors[2][4], double c[4],
                                  struct ilumina_fragment *rec)
{
    const struct il_lighting_group *lg = &ctx->s.lighting;
    for (int k = 0; k < 4; k++)
        c[k] = colors[0][k];
    if (ctx->s.fog.color_sum || (lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR)) {
        for (int k = 0; k < 3; k++) /* 3.9: the sum is clamped to [0,1] (and kept as a float) */
            c[k] = (float)il_clamp01(c[k] + colors[1][k]);
        if (rec) rec->color_sum = 1;
    }
    if (rec) memcpy(rec->after_sum, c, 4 * sizeof *c);
    const struct il_fog_group *fg = &ctx->s.fog;
    if (fg->enabled) { /* 3.10: after the colour sum; alpha is not fogged */
        double f = fog_factor(fg, fogc);
        for (int k = 0; k < 3; k++)
            c[k] = f * c[k] + (1.0 - f) * fg->color[k];
        if (rec) {
            rec->fogged = 1;
            rec->fog_factor = f;
        }
    }
    if (rec) memcpy(rec->after_fog, c, 4 * sizeof *c);
}

/* 4.1.4: alpha and reference compared as 8-bit fixed-point values */
static inline int fragment_alpha_passes(const struct il_context *ctx, const double c[4], struct ilumina_fragment *rec)
{
    const struct il_color_buffer_group *cg = &ctx->s.color;
    if (!cg->alpha_test)
        return 1;
    int pass = fragment_compare(cg->alpha_func, unorm8(c[3]), unorm8(cg->alpha_ref));
    if (rec) rec->alpha_test = pass;
    return pass;
}

/* 4.1.5 - 4.1.7 in planes fb (the draw planes, or one sample's): the
 * stencil and depth tests at depth z, with their stencil operations and
 * the depth write. 1 if the fragment passed the depth test. */
static inline int fragment_tests(struct il_context *ctx, const struct il_planes *fb, int x, int y, double z,
                                 struct ilumina_fragment *rec)
{
    /* 4.1.5: with no stencil buffer the test always passes and nothing is written */
    const struct il_stencil_group *st = &ctx->s.stencil;
    uint8_t *sp = st->test && fb->stencil ? &fb->stencil[(size_t)y * (size_t)fb->stencil_row_length + (size_t)x] : NULL;
    if (sp) {
        uint32_t m = st->value_mask & 0xff;
        uint32_t ref = st->ref < 0 ? 0u : st->ref > 255 ? 255u : (uint32_t)st->ref;
        int pass = fragment_compare(st->func, ref & m, *sp & m);
        if (rec) rec->stencil_test = pass;
        if (!pass) {
            if (!rec)
                stencil_apply(ctx, sp, st->fail);
            return 0;
        }
    }

    /* 4.1.6: with no depth buffer the test always passes */
    const struct il_depth_group *dg = &ctx->s.depth;
    if (dg->test && fb->depth) {
        uint32_t zi = fb_depth_fixed(fb, z), stored = fb_depth_get(fb, x, y);
        int pass = fragment_compare(dg->func, zi, stored);
        if (rec) {
            rec->depth_test = pass;
            rec->depth_value = zi;
            rec->depth_stored = stored;
        }
        if (!pass) {
            if (sp && !rec)
                stencil_apply(ctx, sp, st->zfail);
            return 0;
        }
        if (dg->mask && !rec)
            fb_depth_put(fb, x, y, zi);
    }
    if (sp && !rec)
        stencil_apply(ctx, sp, st->zpass);
    return 1;
}

/* 4.1.5 - 4.1.10 in planes fb: fragment_tests, then blending or the logic
 * op and the masked writes of colour c. FRAGMENT_PASSED and
 * FRAGMENT_WRITTEN. */
static inline int fragment_tail(struct il_context *ctx, const struct il_planes *fb, int x, int y, double z,
                                const double c[4], struct ilumina_fragment *rec)
{
    const struct il_color_buffer_group *cg = &ctx->s.color;
    if (!fragment_tests(ctx, fb, x, y, z, rec))
        return 0;
    /* 4.1.7: the fragment passed the depth test (whatever is written of it) */
    const GLboolean *m = cg->mask;
    if (!m[0] && !m[1] && !m[2] && !m[3])
        return FRAGMENT_PASSED;
    if (fb->color)
        write_buffer(ctx, fb, fb->color, x, y, c, rec);
    if (fb->color_also && !(rec && fb->color)) /* a record describes the first buffer, and writes neither */
        write_buffer(ctx, fb, fb->color_also, x, y, c, rec);
    return FRAGMENT_PASSED | (fb->color || fb->color_also ? FRAGMENT_WRITTEN : 0);
}

/* fragment_apply's body; with rec NULL (a constant) it inlines to the plain writes */
static inline int fragment_run(struct il_context *ctx, int x, int y, double z, double fogc, const float colors[2][4],
                               struct ilumina_fragment *rec)
{
    if (rec) {
        memset(rec, 0, sizeof *rec);
        rec->z = z;
        memcpy(rec->interpolated, colors, sizeof rec->interpolated);
        memcpy(rec->textured_color, colors[0], sizeof rec->textured_color);
        rec->alpha_test = rec->stencil_test = rec->depth_test = -1;
        rec->fog_coord = fogc;
    }
    double c[4];
    fragment_shade(ctx, fogc, colors, c, rec);
    if (!fragment_alpha_passes(ctx, c, rec))
        return 0;
    return fragment_tail(ctx, &ctx->draw_planes, x, y, z, c, rec);
}

/* ---- multisampled framebuffers (3.2.1, 4.1.3) ---- */

/* 4.1.3, with MULTISAMPLE on: the samples mask keeps of the fragment's
 * colour c, and its alpha (c[3]) after SAMPLE_ALPHA_TO_ONE. The masks are
 * fixed, the same at every pixel (no dither), and llvmpipe's:
 * - SAMPLE_ALPHA_TO_COVERAGE keeps sample s (0 .. 3) where alpha > s / 4,
 *   so alpha 0 keeps none, (0, 1/4] sample 0, (1/4, 1/2] samples 0 and 1,
 *   (1/2, 3/4] samples 0 to 2, above 3/4 all four;
 * - SAMPLE_COVERAGE keeps the first floor(SAMPLE_COVERAGE_VALUE * 4)
 *   samples (the value as a float times 4), or with SAMPLE_COVERAGE_INVERT
 *   the others. */
static unsigned multisample_mask(const struct il_context *ctx, double c[4], unsigned mask)
{
    const struct il_multisample_group *ms = &ctx->s.multisample;
    if (ms->alpha_to_coverage) {
        double a = il_clamp01(c[3]);
        unsigned keep = 0;
        for (int s = 0; s < IL_MAX_SAMPLES; s++)
            if (a > s * (1.0 / IL_MAX_SAMPLES))
                keep |= 1u << s;
        mask &= keep;
    }
    if (ms->alpha_to_one)
        c[3] = 1.0;
    if (ms->coverage) {
        unsigned n = (unsigned)(ms->coverage_value * (float)IL_MAX_SAMPLES); /* coverage_value is in [0, 1] */
        unsigned keep = (1u << n) - 1;
        mask &= ms->coverage_invert ? ~keep : keep;
    }
    return mask & ((1u << IL_MAX_SAMPLES) - 1);
}

int fragment_write_samples(struct il_context *ctx, int x, int y, unsigned mask, const double z[IL_MAX_SAMPLES],
                           double fogc, const float colors[2][4])
{
    double c[4];
    fragment_shade(ctx, fogc, colors, c, NULL);
    if (ctx->s.multisample.multisample)
        mask = multisample_mask(ctx, c, mask);
    if (!mask || !fragment_alpha_passes(ctx, c, NULL))
        return 0;
    const struct il_color_buffer_group *cg = &ctx->s.color;
    int passed = 0;
    if (cg->blend || cg->logic_op) { /* each sample's own destination */
        for (int s = 0; s < IL_MAX_SAMPLES; s++)
            if (mask & (1u << s))
                passed += fragment_tail(ctx, &ctx->draw_samples[s], x, y, z[s], c, NULL) & FRAGMENT_PASSED;
        return passed;
    }
    /* the same colour for every sample: packed once, and with every
     * component written, stored as it is */
    const struct il_planes *fb = &ctx->draw_planes;
    uint8_t px[IL_PIXEL_BYTES_MAX];
    fb_pack_double(fb->format, c, px);
    const GLboolean *m = cg->mask;
    const int writes = m[0] || m[1] || m[2] || m[3], whole = m[0] && m[1] && m[2] && m[3];
    const size_t bpp = (size_t)fb_bytes_per_pixel(fb->format);
    const size_t at = ((size_t)(fb->y_up ? y : fb->height - 1 - y) * (size_t)fb->row_length + (size_t)x) * bpp;
    for (int s = 0; s < IL_MAX_SAMPLES; s++) {
        const struct il_planes *one = &ctx->draw_samples[s];
        if (!(mask & (1u << s)) || !fragment_tests(ctx, one, x, y, z[s], NULL))
            continue;
        passed++;
        if (!writes)
            continue;
        void *bufs[2] = { one->color, one->color_also };
        for (int b = 0; b < 2; b++) {
            if (!bufs[b])
                continue;
            if (whole)
                memcpy((uint8_t *)bufs[b] + at, px, bpp);
            else
                fb_write_buffer(one, bufs[b], x, y, px, m);
        }
    }
    return passed;
}

int fragment_apply(struct il_context *ctx, int x, int y, double z, double fogc, const float colors[2][4],
                   struct ilumina_fragment *rec)
{
    return (fragment_run(ctx, x, y, z, fogc, colors, rec) & FRAGMENT_WRITTEN) != 0;
}

int fragment_write_unexplained(struct il_context *ctx, int x, int y, double z, double fogc, const float colors[2][4])
{
    return fragment_run(ctx, x, y, z, fogc, colors, NULL) & FRAGMENT_PASSED;
}

void fragment_write(struct il_context *ctx, int x, int y, double z, double fogc, const float colors[2][4])
{
    if (explain_at(ctx, x, y))
        explain_fragment(ctx, x, y, z, fogc, colors);
    if (ctx->draw_planes.samples) { /* a fragment of a line, a point or a pixel rectangle covers every sample */
        const double zs[IL_MAX_SAMPLES] = { z, z, z, z };
        int n = fragment_write_samples(ctx, x, y, (1u << IL_MAX_SAMPLES) - 1, zs, fogc, colors);
        if (ctx->occlusion) /* 4.1.7: with SAMPLE_BUFFERS 1, the samples that pass */
            ctx->samples[0].n += (uint64_t)n;
        return;
    }
    int r = fragment_run(ctx, x, y, z, fogc, colors, NULL);
    if ((r & FRAGMENT_PASSED) && ctx->occlusion) /* on the calling thread alone: its counter is 0 */
        ctx->samples[0].n++;
}

int fragment_plain_samples(const struct il_context *ctx)
{
    const struct il_planes *fb = &ctx->draw_planes;
    const struct il_color_buffer_group *cg = &ctx->s.color;
    const struct il_lighting_group *lg = &ctx->s.lighting;
    const struct il_multisample_group *ms = &ctx->s.multisample;
    return fb->samples && !ctx->texturing && !ctx->s.fog.enabled && !ctx->s.fog.color_sum &&
           !(lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR) && !cg->alpha_test &&
           !(ctx->s.stencil.test && fb->stencil) && !cg->blend && !cg->logic_op &&
           cg->mask[0] && cg->mask[1] && cg->mask[2] && cg->mask[3] && fb->color && !fb->color_also &&
           (fb->format == IL_FMT_RGBA8 || fb->format == IL_FMT_BGRA8) &&
           !(ms->multisample && (ms->alpha_to_coverage || ms->alpha_to_one || ms->coverage));
}

int fragment_plain(const struct il_context *ctx)
{
    const struct il_planes *fb = &ctx->draw_planes;
    const struct il_color_buffer_group *cg = &ctx->s.color;
    const struct il_lighting_group *lg = &ctx->s.lighting;
    return !ctx->texturing && !ctx->s.fog.enabled && !ctx->s.fog.color_sum &&
           !(lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR) && !cg->alpha_test &&
           !(ctx->s.stencil.test && fb->stencil) && !cg->blend && !cg->logic_op &&
           cg->mask[0] && cg->mask[1] && cg->mask[2] && cg->mask[3] && fb->color && !fb->color_also &&
           (fb->format == IL_FMT_RGBA8 || fb->format == IL_FMT_BGRA8) && !fb->samples;
}

static inline int fragment_plain_run(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4],
                                     struct ilumina_fragment *rec)
{
    const struct il_planes *fb = &ctx->draw_planes;
    const struct il_depth_group *dg = &ctx->s.depth;
    if (rec) { /* as fragment_run starts one; the caller adds the colours */
        memset(rec, 0, sizeof *rec);
        rec->z = z;
        rec->alpha_test = rec->stencil_test = rec->depth_test = -1;
    }
    if (dg->test && fb->depth) { /* 4.1.6, as in fragment_write */
        double max = fb->depth_bits >= 32 ? 4294967295.0 : (double)((1ull << fb->depth_bits) - 1);
        double v = il_clamp01(z) * max + 0.5;
        uint32_t zi = v >= max ? (uint32_t)max : (uint32_t)v;
        size_t i = (size_t)y * (size_t)fb->depth_row_length + (size_t)x;
        uint32_t stored = fb->depth_bits == 16 ? ((const uint16_t *)fb->depth)[i] : ((const uint32_t *)fb->depth)[i];
        int pass = fragment_compare(dg->func, zi, stored);
        if (rec) {
            rec->depth_test = pass;
            rec->depth_value = zi;
            rec->depth_stored = stored;
        }
        if (!pass)
            return 0;
        if (dg->mask && !rec) {
            if (fb->depth_bits == 16) ((uint16_t *)fb->depth)[i] = (uint16_t)zi;
            else ((uint32_t *)fb->depth)[i] = zi;
        }
    }
    if (rec) { /* px is RGBA8 or BGRA8 (fragment_plain), every channel written */
        int bgra = fb->format == IL_FMT_BGRA8;
        for (int k = 0; k < 4; k++) {
            rec->written[k] = px[bgra && k < 3 ? 2 - k : k];
            rec->color_mask[k] = 1;
        }
        return 1;
    }
    int row = fb->y_up ? y : fb->height - 1 - y;
    memcpy((uint8_t *)fb->color + ((size_t)row * (size_t)fb->row_length + (size_t)x) * 4, px, 4);
    return 1;
}

int fragment_plain_apply(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4],
                         struct ilumina_fragment *rec)
{
    return fragment_plain_run(ctx, x, y, z, px, rec);
}

int fragment_write_plain(const struct il_context *ctx, int x, int y, double z, const uint8_t px[4])
{
    return fragment_plain_run(ctx, x, y, z, px, NULL);
}
