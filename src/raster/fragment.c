/* fragment.c: the colour sum (3.9), the depth buffer test (4.1.5) and the
 * writes (4.2.2) for one fragment. The scissor test (4.1.2) is applied by
 * every rasterizer through raster_bounds. */
#include "raster/raster.h"

#include "core/math.h"
#include "raster/framebuffer.h"

struct il_rect raster_bounds(const struct il_context *ctx)
{
    struct il_rect r = { 0, 0, ctx->fb.width, ctx->fb.height };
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

static int depth_passes(GLenum func, uint32_t z, uint32_t stored)
{
    switch (func) {
    case GL_NEVER: return 0;
    case GL_LESS: return z < stored;
    case GL_EQUAL: return z == stored;
    case GL_LEQUAL: return z <= stored;
    case GL_GREATER: return z > stored;
    case GL_NOTEQUAL: return z != stored;
    case GL_GEQUAL: return z >= stored;
    default: return 1; /* GL_ALWAYS */
    }
}

void fragment_write(struct il_context *ctx, int x, int y, double z, const float colors[2][4])
{
    const struct il_framebuffer *fb = &ctx->fb;
    const struct il_depth_group *dg = &ctx->s.depth;
    /* 4.1.5: with no depth buffer the test always passes */
    if (dg->test && fb->depth) {
        uint32_t zi = fb_depth_fixed(fb, z);
        if (!depth_passes(dg->func, zi, fb_depth_get(fb, x, y)))
            return;
        if (dg->mask)
            fb_depth_put(fb, x, y, zi);
    }
    const struct il_lighting_group *lg = &ctx->s.lighting;
    float c[4] = { colors[0][0], colors[0][1], colors[0][2], colors[0][3] };
    if (ctx->s.fog.color_sum || (lg->lighting && lg->color_control == GL_SEPARATE_SPECULAR_COLOR))
        for (int k = 0; k < 3; k++) /* 3.9: the sum is clamped to [0,1] */
            c[k] = (float)il_clamp01((double)c[k] + colors[1][k]);
    const GLboolean *m = ctx->s.color.mask;
    if (!m[0] && !m[1] && !m[2] && !m[3])
        return;
    uint8_t px[4];
    fb_pack(fb->format, c, px);
    fb_write(fb, x, y, px, m);
}
