/* framebuffer.h: framebuffers, the planes they hold, and which planes a
 * draw writes and a read reads (GL 2.1 4.2.1 Selecting a Buffer for
 * Writing, 4.3.2 Reading Pixels; 4.4 of EXT_framebuffer_object next).
 *
 * A framebuffer is a set of planes: colour buffers, depth, stencil and
 * the accumulation buffer. The context holds two pointers, draw_fb and
 * read_fb (GL 3.0's DRAW_FRAMEBUFFER and READ_FRAMEBUFFER). Both point at
 * framebuffer 0, the window system's (il_context.winsys_fb), whose planes
 * the platform layer provides, or at a framebuffer object (api/fbo.h):
 * one more struct il_framebuffer whose planes are its attachments.
 *
 * glDrawBuffer and glReadBuffer name planes of the bound framebuffers;
 * framebuffer_select (api/drawbuffer.c) then copies what was named into
 * the context's draw_planes and read_planes. Everything that touches
 * pixels goes through those two: the rasterizer writes draw_planes (one
 * load from the context per access, as before there were framebuffers,
 * and raster_state_init copies them once per draw), glClear and glAccum
 * write draw_planes, and glReadPixels, glCopyPixels, glCopyTexImage*,
 * glAccum's reads and the inspector read read_planes (the inspector reads
 * what a fragment found in draw_planes). So a new render target changes
 * only what framebuffer_select copies, never the rasterizer's loops.
 * framebuffer_select runs whenever a plane, a binding or a selection
 * changes: after glDrawBuffer, glReadBuffer, glPopAttrib, and after the
 * platform binds, resizes or relays out (OSMesaPixelStore) a framebuffer.
 *
 * Who owns each buffer of framebuffer 0 (the one place this is written):
 *
 *   buffer        OSMesa (platform/osmesa.c)         GLX (platform/glx.c)
 *   ------------  ---------------------------------  ----------------------------------
 *   front colour  the application: OSMesaMakeCurrent the surface: surface_resize makes
 *                 is given its memory and never      it (an XShm segment, or calloc'd
 *                 frees it                           under an XImage); freed by
 *                                                    surface_release_buffers
 *   back colour   none                               the surface (double-buffered
 *                                                    configs), as the front
 *   depth,        the context: bind_buffers          the surface, shared by every
 *   stencil       allocates them at make-current     context bound to the drawable:
 *                 when the size changes (and frees   surface_resize / surface_release_
 *                 the old ones); context_free frees  buffers
 *   accumulation  the context, on both: accum_buffer (api/accum.c) allocates it
 *                 on first use at the framebuffer's size and again when that
 *                 changes; gl_context_teardown (platform/glcontext.c) frees it
 *   the struct    embedded in the context (il_context.winsys_fb), for both
 *
 * Nothing below platform/ frees a plane's memory except the accumulation
 * buffer's. A GLX context let go keeps pointers into its last surface,
 * which may then be freed: framebuffer 0's planes are read only while the
 * context is current, and binding it again replaces them. A framebuffer object's planes belong to its attached
 * renderbuffers and textures (names module), not to the framebuffer: each
 * attachment holds a reference to its object (api/fbo.c). */
#ifndef IL_STATE_FRAMEBUFFER_H
#define IL_STATE_FRAMEBUFFER_H

#include "core/glheaders.h"
#include <stddef.h>
#include <stdint.h>

/* The colour buffer format, as bound by the platform layer: the channel
 * order, then the component type, 8-bit unsigned normalized (the GLX
 * surfaces and OSMesa's GL_UNSIGNED_BYTE buffers), 5/6/5 packed in a
 * 16-bit word, 16-bit unsigned normalized (OSMesa's GL_UNSIGNED_SHORT)
 * or 32-bit float (OSMesa's GL_FLOAT). The components lie in memory in the
 * order the name gives, each in the machine's byte order. */
enum il_pixel_format {
    IL_FMT_RGBA8, IL_FMT_BGRA8, IL_FMT_ARGB8, IL_FMT_RGB8, IL_FMT_BGR8, IL_FMT_RGB565,
    IL_FMT_RGBA16, IL_FMT_BGRA16, IL_FMT_ARGB16, IL_FMT_RGB16, IL_FMT_BGR16,
    IL_FMT_RGBA32F, IL_FMT_BGRA32F, IL_FMT_ARGB32F, IL_FMT_RGB32F, IL_FMT_BGR32F,
    /* renderbuffers of base LUMINANCE or INTENSITY (L8: the value as red),
     * ALPHA (A8) and LUMINANCE_ALPHA (LA8), 8 bits each: what is not
     * stored reads 0 (red, green, blue) or 1 (alpha), as
     * ARB_framebuffer_object's 4.3.2 says */
    IL_FMT_L8, IL_FMT_A8, IL_FMT_LA8,
    /* texture images of those bases and of base RGB, attached to a
     * framebuffer object: RGBA8 texels holding table 3.15's expansion as
     * the sampler reads it ((R, G, B, 1), (L, L, L, 1), (0, 0, 0, A),
     * (L, L, L, A), (I, I, I, I)), read back as the renderbuffers above */
    IL_FMT_TEX_RGB, IL_FMT_TEX_L, IL_FMT_TEX_A, IL_FMT_TEX_LA, IL_FMT_TEX_I
};
/* The most bytes one pixel of any format takes (RGBA as four floats). */
#define IL_PIXEL_BYTES_MAX 16

/* MAX_SAMPLES (EXT_framebuffer_multisample): a multisampled renderbuffer
 * has 4 samples a pixel, whatever number from 1 to 4 was asked for. */
#define IL_MAX_SAMPLES 4

/* One buffer of a framebuffer. Colour planes are in format, with rows
 * row_length pixels apart, window y = 0 the first row in memory with y_up
 * and the last without. Depth (bits 16: uint16_t; 24, 32: uint32_t) and
 * stencil (bits 8: uint8_t) are always y_up with row_length = width; the
 * accumulation buffer (bits 16) is RGBA as 16-bit signed fixed point,
 * v * 32767, y_up, width values a row. data NULL: the framebuffer has no
 * such buffer, or it is not made yet (bits still say what it will have).
 *
 * A multisampled plane (samples IL_MAX_SAMPLES; only renderbuffers are:
 * framebuffer 0 and textures have samples 0) holds its samples as that
 * many single-sample planes one after the other: sample s of the plane is
 * the plane of the layout above whose memory starts s whole planes (the
 * bytes of height rows of row_length pixels) after data. Sample s of pixel
 * (x, y) is thus at the single-sample place of (x, y) in plane s, and the
 * sample positions (raster/coverage.h) are sample s's in every pixel. So
 * anything that reads or writes one plane reads or writes one sample,
 * given that plane's address (fb_sample_planes, raster/framebuffer.h). */
struct il_plane {
    void *data;
    enum il_pixel_format format;   /* colour planes only */
    int width, height;
    int row_length;                /* pixels between rows */
    int y_up;                      /* row 0 of memory is window y = 0 */
    int bits;                      /* depth, stencil, accumulation (per channel) */
    int samples;                   /* 0, or IL_MAX_SAMPLES planes of samples (above) */
    size_t sample_stride;          /* bytes from one sample's plane to the next: the whole image's
                                    * (its height rows of row_length), which may be larger than the
                                    * framebuffer (ARB_framebuffer_object: the attachments' intersection) */
};

/* The colour planes. Framebuffer 0 has FRONT_LEFT always and BACK_LEFT
 * when double-buffered (no stereo, no aux buffers); an object's colour
 * attachment COLOR_ATTACHMENTi is color[i] (api/fbo.h: four of them). */
enum il_color_plane { IL_FB_FRONT, IL_FB_BACK, IL_FB_COLOR_PLANES = 4 };

struct il_framebuffer {
    GLuint name;                   /* 0: the window system's */
    int width, height;             /* every plane's (EXT_framebuffer_object's
                                    * completeness asks the same of objects) */
    struct il_plane color[IL_FB_COLOR_PLANES];
    struct il_plane depth, stencil, accum;
    int complete;                  /* an object's completeness (api/fbo.c's fbo_refresh) */
    int samples;                   /* SAMPLES: every plane's samples (0 for framebuffer 0, and
                                    * for an object that is not complete) */
    /* DRAW_BUFFER and READ_BUFFER are each framebuffer's own (EXT_framebuffer_object):
     * the bound draw framebuffer's is ctx->s.color.draw_buffer, the bound read
     * framebuffer's ctx->s.pixel.read_buffer; these hold the values of one not
     * bound, given back when it is bound again (api/fbo.c) */
    GLenum draw_buffer, read_buffer;
};

/* The planes a draw writes or a read reads, copied by framebuffer_select
 * from the bound framebuffer: color is the first colour buffer drawn to
 * (NULL for GL_NONE) or the one read, color_also the second one drawn to
 * (FRONT_AND_BACK), NULL for reads. The colour buffers of one framebuffer
 * share format and layout (framebuffer 0's do; EXT_framebuffer_object asks
 * the same), so one format, row_length and y_up serve both. Depth is
 * indexed y * depth_row_length + x, stencil y * stencil_row_length + x. */
struct il_planes {
    void *color, *color_also;
    enum il_pixel_format format;
    int width, height;
    int row_length;
    int y_up;
    void *depth;
    int depth_bits;
    uint8_t *stencil;
    /* values between rows of depth and of stencil: width for framebuffer 0;
     * an object's attachments may be larger than the framebuffer
     * (ARB_framebuffer_object: it is their intersection) */
    int depth_row_length, stencil_row_length;
    /* multisampled planes (samples IL_MAX_SAMPLES, else 0): every plane's
     * samples one after the other, sample s of the colour buffers
     * s * color_sample bytes after color (and color_also), of depth s *
     * depth_sample after depth, of stencil s * stencil_sample after
     * stencil. color, depth and stencil are then sample 0's planes. */
    int samples;
    size_t color_sample, depth_sample, stencil_sample;
};

/* Whether a framebuffer has pixels: framebuffer 0 once the platform has
 * bound a buffer, an object when it is complete (EXT_framebuffer_object
 * 4.4.4). Draws, clears and reads of one without do nothing. */
static inline int framebuffer_ready(const struct il_framebuffer *fb)
{
    return fb->name ? fb->complete : fb->color[IL_FB_FRONT].data != NULL;
}

#endif
