/* texture.h: texturing one fragment (3.8): the lookup of each unit's
 * texture (3.8.8 filters and wraps, 3.8.9 mipmaps chosen by lambda) and the
 * texture environments (3.8.13) from the first unit to the last.
 *
 * The rasterizers give each fragment, for each unit, its texture
 * coordinates (s, t, r already divided by q) and their derivatives with
 * respect to window x and y; lambda comes from those (3.8.8, equation
 * 3.18's rho, without approximation). */
#ifndef IL_RASTER_TEXTURE_H
#define IL_RASTER_TEXTURE_H

#include "state/context.h"

/* How many mipmap levels a target's images have room for. */
static inline int texture_max_levels(int t)
{
    return t == IL_TEX_3D ? IL_MAX_3D_TEXTURE_LEVELS : t == IL_TEX_CUBE ? IL_MAX_CUBE_LEVELS : IL_MAX_TEXTURE_LEVELS;
}
/* Whether an internal format's texels are sRGB encoded (EXT_texture_sRGB;
 * GL 2.1 3.8.15): stored as given, decoded to linear when sampled. */
static inline int texture_srgb(GLenum internal)
{
    /* GL_SRGB (0x8C40) ... GL_COMPRESSED_SLUMINANCE_ALPHA (0x8C4B): the
     * twelve are consecutive */
    return internal - GL_SRGB <= GL_COMPRESSED_SLUMINANCE_ALPHA - GL_SRGB;
}

/* Whether a base internal format is sampled as depth (3.8.14): DEPTH_COMPONENT,
 * or EXT_packed_depth_stencil's DEPTH_STENCIL, whose stencil is ignored
 * (ARB_framebuffer_object 3.8.10 "DEPTH_STENCIL Textures"). */
static inline int texture_base_is_depth(GLenum base)
{
    return base == GL_DEPTH_COMPONENT || base == GL_DEPTH_STENCIL;
}
/* The largest depth word of such an image: DEPTH_COMPONENT texels are
 * 32-bit fixed point, DEPTH_STENCIL ones 24-bit (context.h, il_teximage). */
static inline double texture_depth_max(GLenum base)
{
    return base == GL_DEPTH_STENCIL ? 16777215.0 : 4294967295.0;
}

/* levels a unit samples from base_level, 0 if incomplete (3.8.10) */
int texture_complete(const struct il_texobj *o, int target);

/* Decide which units texture at the next draw: ctx->texactive,
 * ctx->texturing and ctx->texture_enabled. validate_draw
 * (vertex/validate.h) calls it. */
void texture_prepare(struct il_context *ctx);

struct il_texcoord {
    double s, t, r;              /* divided by q */
    double dx[3], dy[3];         /* d(s, t, r)/dx and /dy in window pixels */
};

/* For test_texture: one level sampled by the path drawing takes, or (general)
 * by the general one, which must give the same bits. */
struct il_teximage;
struct il_texparams;
void texture_sample_level_test(const struct il_teximage *im, int target, const struct il_texparams *p,
                               GLenum filter, double s, double t, double r, double out[4], int general);

/* Replace the fragment's primary colour by the last unit's result. */
void texture_fragment(const struct il_context *ctx, const struct il_texcoord tc[IL_MAX_TEXTURE_UNITS],
                      float color[4]);

#endif
