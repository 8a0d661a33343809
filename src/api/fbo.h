/* fbo.h: framebuffer and renderbuffer objects (EXT_framebuffer_object,
 * GL 3.0 4.4 under ARB_framebuffer_object's names): the objects, what the
 * other api/ files and the platform layer ask of them.
 *
 * A framebuffer object is a struct il_framebuffer (state/framebuffer.h)
 * with attachments; fbo_refresh fills its planes from them (a
 * renderbuffer's memory, or a texture image's texels in place) and decides
 * its completeness, which framebuffer_ready then reads. Both kinds are
 * named in the share group (EXT_framebuffer_object shares framebuffer
 * objects as well as renderbuffers; GL 3.0 would not share framebuffer
 * objects, nor ARB_framebuffer_object those its glBindFramebuffer made;
 * Mesa shares all, and so does ilumina). */
#ifndef IL_API_FBO_H
#define IL_API_FBO_H

#include "state/context.h"

#define IL_MAX_COLOR_ATTACHMENTS 4   /* MAX_COLOR_ATTACHMENTS; glDrawBuffer draws to one */
#define IL_MAX_RENDERBUFFER_SIZE 4096

/* A renderbuffer (4.4.2.1). Colour is rows (y up) of RGBA8 or RGB8, or
 * of L8, A8 or LA8 for the luminance, intensity and alpha formats
 * ARB_framebuffer_object makes colour-renderable; depth uint16_t (16
 * bits) or uint32_t (24, 32), stencil uint8_t; a packed depth-stencil one
 * holds both, apart. A multisampled one (EXT_framebuffer_multisample:
 * samples IL_MAX_SAMPLES) holds that many such images of each, one after
 * the other (state/framebuffer.h). */
struct il_renderbuffer {
    GLuint name;
    struct il_named named;
    int used;                    /* bound once: a renderbuffer (glIsRenderbuffer) */
    GLenum internal_format;      /* RENDERBUFFER_INTERNAL_FORMAT, as given */
    int width, height;
    int samples;                 /* RENDERBUFFER_SAMPLES: 0 or IL_MAX_SAMPLES */
    int bits[6];                 /* RED, GREEN, BLUE, ALPHA, DEPTH, STENCIL _SIZE */
    enum il_pixel_format format; /* the colour storage's (when bits has colour) */
    void *color, *depth;
    uint8_t *stencil;
};

/* One attachment point (table 6.35 of GL 3.0; EXT_framebuffer_object
 * table 6.nnn): what is attached, with a reference held. */
struct il_attachment {
    GLenum type;                 /* NONE, RENDERBUFFER or TEXTURE */
    struct il_renderbuffer *rb;
    struct il_texobj *tex;
    int level, face, layer;      /* TEXTURE_LEVEL, the cube face (0..5), 3D ZOFFSET / LAYER */
};

struct il_fbo {
    struct il_framebuffer fb;    /* name, size, planes (filled by fbo_refresh) */
    struct il_named named;
    int used;                    /* bound once (glIsFramebuffer) */
    GLenum status;               /* the last fbo_refresh's */
    struct il_attachment color[IL_MAX_COLOR_ATTACHMENTS], depth, stencil;
};

extern const struct il_names_kind renderbuffer_kind, framebuffer_kind;

/* The context's bindings let go (gl_context_teardown). */
void fbo_context_end(struct il_context *ctx);

/* Completeness and the planes of framebuffer object fb from its
 * attachments, with the draw and read buffers it has (framebuffer_select
 * calls it for bound objects). */
void fbo_refresh(struct il_context *ctx, struct il_framebuffer *fb);

/* The status of fb as glCheckFramebufferStatus gives it. */
GLenum fbo_status(struct il_context *ctx, struct il_framebuffer *fb);

/* Draws, clears and pixel writes (fbo_draw_error) and reads (fbo_read_error):
 * 1, with INVALID_FRAMEBUFFER_OPERATION recorded, when the bound
 * framebuffer is an incomplete object; else 0, with its planes refreshed
 * (another context of the share group may have given an attached image
 * new storage). */
int fbo_draw_error(struct il_context *ctx);
int fbo_read_error(struct il_context *ctx);
/* glReadPixels, glCopyPixels and glCopyTex[Sub]Image read pixels of the
 * read framebuffer, which cannot be multisampled (GL 3.0 4.3.2, 4.3.3,
 * 3.8.2: its samples are resolved by glBlitFramebuffer): 1, with
 * INVALID_OPERATION recorded, when it is (after fbo_read_error). */
int fbo_read_multisample_error(struct il_context *ctx);

/* texture_image.c: a texture image got new storage; texture_object.c: t
 * is deleted (detached from the bound framebuffers, 4.4.2.3's rule). */
void fbo_texture_changed(struct il_context *ctx);
void fbo_texture_deleted(struct il_context *ctx, struct il_texobj *t);

/* drawbuffer.c: GL_COLOR_ATTACHMENTi's index, or -1 */
static inline int fbo_color_index(GLenum mode)
{
    return mode >= GL_COLOR_ATTACHMENT0 && mode < GL_COLOR_ATTACHMENT0 + 16 ? (int)(mode - GL_COLOR_ATTACHMENT0) : -1;
}

#endif
