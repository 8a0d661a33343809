/* accum.c: the accumulation buffer (4.2.4): glAccum, glClearAccum and
 * glClear's part.
 *
 * Values are 16-bit signed fixed point, v * 32767 in [-32767, 32767]
 * (ACCUM_*_BITS 16), each operation rounding once to the nearest. The
 * buffer is the draw framebuffer's accum plane, made here on first use at
 * the framebuffer's size and owned by the context (state/framebuffer.h);
 * the operations apply inside the scissor box, reading read_planes and
 * writing draw_planes. */
#include "api/api.h"

#include "api/fbo.h"

#include "api/lists.h"
#include "core/math.h"
#include "explain/explain.h"
#include "raster/framebuffer.h"
#include "raster/raster.h"

#include <stdlib.h>

/* The buffer at the drawable's size (zeroed when made), or NULL. */
static int16_t *accum_buffer(struct il_context *ctx)
{
    struct il_framebuffer *fb = ctx->draw_fb;
    struct il_plane *accum = &fb->accum;
    if (!accum->bits || !framebuffer_ready(fb))
        return NULL;
    if (!accum->data || accum->width != fb->width || accum->height != fb->height) {
        int16_t *a = calloc((size_t)fb->width * (size_t)fb->height * 4, sizeof *a);
        if (!a)
            return NULL;
        free(accum->data);
        accum->data = a;
        accum->width = accum->row_length = fb->width;
        accum->height = fb->height;
        accum->y_up = 1;
    }
    return accum->data;
}

static int16_t to_fixed(double v)
{
    /* held to [-1, 1] (4.2.4); NaN is 0 */
    double x = il_floor((v < -1.0 ? -1.0 : v > 1.0 ? 1.0 : v == v ? v : 0.0) * 32767.0 + 0.5);
    return (int16_t)x;
}

void accum_clear(struct il_context *ctx, const struct il_rect *r)
{
    const struct il_plane *accum = &ctx->draw_fb->accum;
    if (!accum->bits)
        return; /* 4.2.3: clearing a buffer that is not there does nothing */
    int16_t *a = accum_buffer(ctx);
    if (!a) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    int16_t v[4];
    for (int k = 0; k < 4; k++)
        v[k] = to_fixed(ctx->s.clear.accum[k]);
    for (int y = r->y0; y < r->y1; y++)
        for (int x = r->x0; x < r->x1; x++)
            for (int k = 0; k < 4; k++)
                a[((size_t)y * (size_t)accum->row_length + (size_t)x) * 4 + (size_t)k] = v[k];
}

void il_glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat al)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    const GLfloat v[4] = { r, g, b, al };
    for (int k = 0; k < 4; k++) /* clamped to [-1, 1]; NaN to 0 */
        ctx->s.clear.accum[k] = v[k] != v[k] ? 0.0f : v[k] < -1.0f ? -1.0f : v[k] > 1.0f ? 1.0f : v[k];
}

void il_glAccum(GLenum op, GLfloat value)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (fbo_draw_error(ctx) || fbo_read_error(ctx))
        return;
    const struct il_plane *accum = &ctx->draw_fb->accum;
    /* framebuffer objects have none; and ARB_framebuffer_object's 4.2.4:
     * the draw and read framebuffers must be one */
    if (!accum->bits || ctx->draw_fb != ctx->read_fb) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    if (!framebuffer_ready(ctx->draw_fb))
        return;
    const struct il_planes *fb = &ctx->draw_planes, *src = &ctx->read_planes;
    int16_t *a = accum_buffer(ctx);
    if (!a) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    struct il_rect r = raster_bounds(ctx);
    const double v = value;
    for (int y = r.y0; y < r.y1; y++)
        for (int x = r.x0; x < r.x1; x++) {
            int16_t *p = &a[((size_t)y * (size_t)accum->row_length + (size_t)x) * 4];
            double c[4] = { 0, 0, 0, 0 };
            /* from the read buffer; a framebuffer object bound for reading
             * may be smaller, or read NONE: 0 where it has no pixel */
            if ((op == GL_ACCUM || op == GL_LOAD) && src->color && x < src->width && y < src->height)
                fb_read_buffer_double(src, src->color, x, y, c);
            switch (op) {
            case GL_ACCUM:
                for (int k = 0; k < 4; k++) p[k] = to_fixed(p[k] / 32767.0 + v * c[k]);
                break;
            case GL_LOAD:
                for (int k = 0; k < 4; k++) p[k] = to_fixed(v * c[k]);
                break;
            case GL_MULT:
                for (int k = 0; k < 4; k++) p[k] = to_fixed(p[k] / 32767.0 * v);
                break;
            case GL_ADD:
                for (int k = 0; k < 4; k++) p[k] = to_fixed(p[k] / 32767.0 + v);
                break;
            default: { /* GL_RETURN: to the draw buffers, through the colour mask only */
                double out[4];
                uint8_t px[IL_PIXEL_BYTES_MAX];
                for (int k = 0; k < 4; k++) out[k] = il_clamp01(p[k] / 32767.0 * v);
                fb_pack_double(fb->format, out, px);
                fb_write(fb, x, y, px, ctx->s.color.mask);
                if (explain_at(ctx, x, y) && fb->color)
                    explain_note_write(ctx, IL_WRITER_ACCUM, out);
                break;
            }
            }
        }
}
