/* pixelformat.h: client images of colour pixels, in every format and type
 * of GL 1.2 (3.6.4, 4.3.2): RED .. LUMINANCE_ALPHA, BGR and BGRA; the
 * component types and the packed types of table 3.8; and the depth and
 * EXT_packed_depth_stencil's DEPTH_STENCIL / UNSIGNED_INT_24_8 groups. Used by glTexImage,
 * glTexSubImage and glGetTexImage; glDrawPixels and glReadPixels keep
 * their own paths for depth and stencil and use this one for colour. */
#ifndef IL_API_PIXELFORMAT_H
#define IL_API_PIXELFORMAT_H

#include "state/context.h"

/* 0 if format and type describe colour pixels (COLOR_INDEX included,
 * with the BITMAP type too); else the error: INVALID_ENUM for an unknown
 * one, INVALID_OPERATION for a packed type whose component count is not the
 * format's. Packing callers refuse COLOR_INDEX themselves: in RGBA mode
 * there are no indices to return. */
GLenum pixel_check_color(GLenum format, GLenum type);

/* 0 if type suits DEPTH_COMPONENT pixels; else INVALID_ENUM (or
 * INVALID_OPERATION for a packed type). */
GLenum pixel_check_depth(GLenum type);

/* 0 if type suits DEPTH_STENCIL pixels (UNSIGNED_INT_24_8 only); else
 * INVALID_ENUM (EXT_packed_depth_stencil). */
GLenum pixel_check_depth_stencil(GLenum type);

/* The check of whichever kind format is: colour, DEPTH_COMPONENT or
 * DEPTH_STENCIL (UNSIGNED_INT_24_8 with any other format is
 * INVALID_OPERATION, as a packed type of another format). */
GLenum pixel_check_format(GLenum format, GLenum type);

/* DEPTH_STENCIL / UNSIGNED_INT_24_8 pixels (one word each: depth in bits
 * 31..8, stencil index in 7..0) unpacked as 4 floats a pixel: the depth
 * as [0, 1] in [0], the index as the integer it is in [1]; and packed
 * back (the depth clamped, c = round((2^24 - 1) d), the index masked to
 * 8 bits, table 4.6). pixel_depth_stencil_word is one pixel's word. */
void pixel_unpack_depth_stencil(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, const void *src,
                                float *out);
void pixel_pack_depth_stencil(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, const float *in,
                              void *dst);
uint32_t pixel_depth_stencil_word(double depth, long long stencil);

/* Unpack DEPTH_COMPONENT pixels: each value (table 2.9; FLOAT as it is)
 * into out[4 i], 4 floats a pixel like the colour images. */
void pixel_unpack_depth(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, GLenum type,
                        const void *src, float *out);

/* Where the rows and images of a w x h x d image begin, per the store's
 * modes (3.6.4, and 3.8.1 for IMAGE_HEIGHT / SKIP_IMAGES). */
struct il_image_layout {
    size_t group;                /* bytes per pixel */
    size_t row;                  /* bytes from one row to the next */
    size_t image;                /* bytes from one image to the next */
    size_t skip;                 /* bytes before the first pixel */
};
void pixel_layout(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLenum format, GLenum type,
                  struct il_image_layout *l);

/* Unpack into RGBA floats (4 per pixel, rows then images), components the
 * format lacks as table 3.14 fills them (0, 0, 0, 1); luminance goes to R.
 * COLOR_INDEX pixels go all the way through 3.6.5 here, since an index
 * takes its own path: INDEX_SHIFT and INDEX_OFFSET, then the I_TO_R ..
 * I_TO_A maps of pm; the caller applies the RGBA transfer operations to
 * the other formats only. */
void pixel_unpack_rgba(const struct il_pixel_store *st, const struct il_pixel_group *pm, GLsizei w, GLsizei h,
                       GLsizei d, GLenum format, GLenum type, const void *src, float *out);

/* Pack RGBA floats (clamped to [0, 1] first) into the client's memory.
 * Luminance is R, or (luminance_sum) R + G + B clamped as glReadPixels
 * defines it. */
void pixel_pack_rgba(const struct il_pixel_store *st, GLsizei w, GLsizei h, GLsizei d, GLenum format,
                     GLenum type, const float *in, void *dst, int luminance_sum);

#endif
