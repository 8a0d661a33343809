/* fbo.c: framebuffer objects and renderbuffers (EXT_framebuffer_object
 * 4.4, and ARB_framebuffer_object's 4.4.1-4.4.6 and 6.1.15-6.1.16 in its
 * compatibility form: names Gen did not return refused by ARB's binds,
 * attachments of different sizes and formats, the compatibility
 * profile's colour-renderable formats, ARB's attachment queries), with
 * EXT_packed_depth_stencil's DEPTH24_STENCIL8 renderbuffers and
 * EXT_framebuffer_blit's separate READ_ and DRAW_FRAMEBUFFER bindings (the
 * blit itself is not here), and EXT_framebuffer_multisample's
 * multisampled renderbuffers (GL 3.0 4.4.2.1's
 * RenderbufferStorageMultisample; FRAMEBUFFER_INCOMPLETE_MULTISAMPLE).
 *
 * The objects (api/fbo.h) are named in the share group; a binding and an
 * attachment each hold a reference, so an object deleted while another
 * context uses it lives on. An object's planes are its attachments'
 * memory in place: a renderbuffer's storage, or a texture image's texels
 * (RGBA8 rows, a depth texel 32-bit fixed point: the layouts of the
 * RGBA8 colour plane and of a 32-bit depth plane). fbo_refresh, which
 * framebuffer_select calls for a bound object, finds them and the
 * completeness (4.4.4.2); everything that touches pixels then sees only
 * draw_planes and read_planes, as for framebuffer 0.
 *
 * Choices where the spec leaves room (README, docs/design.md):
 * - MAX_COLOR_ATTACHMENTS is 4; glDrawBuffer draws to one of them.
 * - MAX_SAMPLES is 4, and a multisampled renderbuffer has 4 samples
 *   whatever number from 1 to 4 is asked for (EXT_framebuffer_multisample
 *   allows any count from the one asked for up to the next supported).
 * - Colour renderbuffers of base RGBA are RGBA8, of base RGB RGB8 (alpha
 *   reads 1), of base ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY A8,
 *   L8, LA8 and L8 (renderbuffer_bits); depth ones 16, 24 or 32 bits;
 *   every STENCIL_INDEX size is 8 bits. DEPTH_COMPONENT and
 *   DEPTH24_STENCIL8 have 24 depth bits.
 * - A texture image is drawn into in place: RGBA8 texels, or for the
 *   bases RGB, LUMINANCE, ALPHA, LUMINANCE_ALPHA and INTENSITY the same
 *   texels written with table 3.15's expansion kept (IL_FMT_TEX_*), and
 *   DEPTH_COMPONENT ones as 32-bit depth. DEPTH_STENCIL textures
 *   (EXT_packed_depth_stencil) are depth-, stencil- and depth-stencil-
 *   renderable: their texels are a 24-bit depth plane and their stencil
 *   array (il_teximage.stencil, in the same order) an 8-bit stencil plane,
 *   each attached in place.
 * - A texture image both attached to the draw framebuffer and sampled
 *   gives undefined values (4.4.3's feedback loop), never a crash: the
 *   texels are only read and written inside their storage. */
#include "api/fbo.h"

#include "api/api.h"
#include "api/texture.h"
#include "raster/framebuffer.h"

#include <stdlib.h>
#include <string.h>

/* ---- the objects ---- */

static struct il_names *rb_names(const struct il_context *ctx) { return ctx->share->names[IL_NAMES_RENDERBUFFERS]; }
static struct il_names *fb_names(const struct il_context *ctx) { return ctx->share->names[IL_NAMES_FRAMEBUFFERS]; }

static void rb_free_storage(struct il_renderbuffer *rb)
{
    free(rb->color);
    free(rb->depth);
    free(rb->stencil);
    rb->color = rb->depth = NULL;
    rb->stencil = NULL;
}

static void rb_free(struct il_named *o)
{
    struct il_renderbuffer *rb = IL_CONTAINER_OF(o, struct il_renderbuffer, named);
    rb_free_storage(rb);
    free(rb);
}

static struct il_named *rb_create(GLuint name)
{
    struct il_renderbuffer *rb = calloc(1, sizeof *rb);
    if (!rb)
        return NULL;
    rb->name = name;
    named_init(&rb->named);
    rb->internal_format = GL_RGBA; /* RENDERBUFFER_INTERNAL_FORMAT's initial value */
    return &rb->named;
}

const struct il_names_kind renderbuffer_kind = { .free = rb_free, .create = rb_create };

static void attachment_clear(struct il_attachment *a)
{
    if (a->rb)
        named_release(&renderbuffer_kind, &a->rb->named);
    if (a->tex)
        named_release(&texture_kind, &a->tex->named);
    memset(a, 0, sizeof *a);
    a->type = GL_NONE;
}

static void fbo_free(struct il_named *o)
{
    struct il_fbo *f = IL_CONTAINER_OF(o, struct il_fbo, named);
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++)
        attachment_clear(&f->color[i]);
    attachment_clear(&f->depth);
    attachment_clear(&f->stencil);
    free(f);
}

static struct il_named *fbo_create(GLuint name)
{
    struct il_fbo *f = calloc(1, sizeof *f);
    if (!f)
        return NULL;
    f->fb.name = name;
    f->fb.draw_buffer = f->fb.read_buffer = GL_COLOR_ATTACHMENT0; /* 4.2.1, 4.3.2 of GL 3.0 */
    named_init(&f->named);
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++)
        f->color[i].type = GL_NONE;
    f->depth.type = f->stencil.type = GL_NONE;
    f->status = GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
    return &f->named;
}

const struct il_names_kind framebuffer_kind = { .free = fbo_free, .create = fbo_create };

static struct il_fbo *fbo_of(struct il_framebuffer *fb)
{
    return fb->name ? IL_CONTAINER_OF(fb, struct il_fbo, fb) : NULL;
}

static struct il_renderbuffer *rb_lookup(const struct il_names *ns, GLuint name)
{
    struct il_named *o = names_lookup(ns, name);
    return o ? IL_CONTAINER_OF(o, struct il_renderbuffer, named) : NULL;
}

static struct il_fbo *fbo_lookup(const struct il_names *ns, GLuint name)
{
    struct il_named *o = names_lookup(ns, name);
    return o ? IL_CONTAINER_OF(o, struct il_fbo, named) : NULL;
}

/* ---- completeness and planes (4.4.4) ---- */

/* What one attachment gives: a plane, its size, and what it can be. */
struct image {
    int width, height;
    void *color, *depth;
    uint8_t *stencil;
    enum il_pixel_format format;
    int row_length, depth_bits;
    int unsupported;
    int samples;                 /* RENDERBUFFER_SAMPLES (a texture's: 0) */
};

/* 0 when nothing is attached. A texture image is mapped as 4.4.6 says:
 * window (x, y) is texel (x - b, y - b) of an image with border b, so the
 * framebuffer has the border's rows and columns too, and a 3D layer counts
 * the border slice as its first. */
static int image_of(const struct il_attachment *a, struct image *im)
{
    memset(im, 0, sizeof *im);
    if (a->type == GL_RENDERBUFFER) {
        const struct il_renderbuffer *rb = a->rb;
        im->width = rb->width;
        im->height = rb->height;
        im->color = rb->color;
        im->depth = rb->depth;
        im->stencil = rb->stencil;
        im->format = rb->format;
        im->row_length = rb->width;
        im->depth_bits = rb->bits[4];
        im->samples = rb->samples;
        return 1;
    }
    if (a->type == GL_TEXTURE) {
        const struct il_texobj *t = a->tex;
        const struct il_teximage *ti = &t->image[a->face][a->level];
        if (!ti->texels)
            return 1; /* no image: width 0, incomplete */
        int W = ti->width, H = ti->height, D = ti->depth;
        int layer = t->target == IL_TEX_3D ? a->layer : 0;
        if (layer >= D)
            return 1; /* a layer the image does not have */
        size_t first = (size_t)layer * (size_t)H * (size_t)W;
        uint8_t *at = ti->texels + 4 * first;
        im->width = W;
        im->height = H;
        im->row_length = W;
        if (ti->base == GL_RGBA) {
            im->color = at;
            im->format = IL_FMT_RGBA8;
        } else if (ti->base == GL_DEPTH_COMPONENT) {
            im->depth = at;
            im->depth_bits = 32;
        } else if (ti->base == GL_DEPTH_STENCIL) { /* depth- and stencil-renderable */
            im->depth = at;
            im->depth_bits = 24;
            im->stencil = ti->stencil + first;
        } else {
            /* the other colour-renderable bases: texels that keep table
             * 3.15's expansion as they are written (state/framebuffer.h) */
            static const struct { GLenum base; enum il_pixel_format f; } tex[] = {
                { GL_RGB, IL_FMT_TEX_RGB }, { GL_LUMINANCE, IL_FMT_TEX_L }, { GL_ALPHA, IL_FMT_TEX_A },
                { GL_LUMINANCE_ALPHA, IL_FMT_TEX_LA }, { GL_INTENSITY, IL_FMT_TEX_I },
            };
            for (size_t k = 0; k < sizeof tex / sizeof *tex; k++)
                if (ti->base == tex[k].base) {
                    im->color = at;
                    im->format = tex[k].f;
                }
        }
        return 1;
    }
    return 0;
}

/* DRAW_BUFFER and READ_BUFFER of fb, bound or not. */
static GLenum draw_buffer_of(const struct il_context *ctx, const struct il_framebuffer *fb)
{
    return fb == ctx->draw_fb ? ctx->s.color.draw_buffer : fb->draw_buffer;
}
static GLenum read_buffer_of(const struct il_context *ctx, const struct il_framebuffer *fb)
{
    return fb == ctx->read_fb ? ctx->s.pixel.read_buffer : fb->read_buffer;
}

/* ARB_framebuffer_object's 4.4.4.2, in its order. Attachments may differ
 * in size (the framebuffer is their intersection) and colour attachments
 * in format: EXT's DIMENSIONS and FORMATS statuses are not returned. */
static GLenum completeness(struct il_context *ctx, struct il_fbo *f, struct image color[], struct image *depth,
                           struct image *stencil)
{
    int any = 0, unsupported = 0, attach = 0, samples = -1, mixed = 0;
    struct image *all[IL_MAX_COLOR_ATTACHMENTS + 2];
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++) {
        all[i] = image_of(&f->color[i], &color[i]) ? &color[i] : NULL;
        if (all[i] && !color[i].color)
            attach = 1; /* not colour-renderable */
    }
    all[IL_MAX_COLOR_ATTACHMENTS] = image_of(&f->depth, depth) ? depth : NULL;
    all[IL_MAX_COLOR_ATTACHMENTS + 1] = image_of(&f->stencil, stencil) ? stencil : NULL;
    if (all[IL_MAX_COLOR_ATTACHMENTS] && !depth->depth)
        attach = 1;
    if (all[IL_MAX_COLOR_ATTACHMENTS + 1] && !stencil->stencil)
        attach = 1;
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS + 2; i++) {
        if (!all[i])
            continue;
        any = 1;
        if (all[i]->width <= 0 || all[i]->height <= 0)
            attach = 1;
        unsupported |= all[i]->unsupported;
        if (samples >= 0 && all[i]->samples != samples) /* EXT_framebuffer_multisample */
            mixed = 1;
        samples = all[i]->samples;
    }
    if (attach)
        return GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
    if (!any)
        return GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
    if (mixed) /* RENDERBUFFER_SAMPLES differs between the attached images */
        return GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
    int d = fbo_color_index(draw_buffer_of(ctx, &f->fb));
    if (draw_buffer_of(ctx, &f->fb) != GL_NONE && (d < 0 || d >= IL_MAX_COLOR_ATTACHMENTS || !all[d]))
        return GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    int r = fbo_color_index(read_buffer_of(ctx, &f->fb));
    if (read_buffer_of(ctx, &f->fb) != GL_NONE && (r < 0 || r >= IL_MAX_COLOR_ATTACHMENTS || !all[r]))
        return GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
    if (unsupported)
        return GL_FRAMEBUFFER_UNSUPPORTED;
    return GL_FRAMEBUFFER_COMPLETE;
}

void fbo_refresh(struct il_context *ctx, struct il_framebuffer *fb)
{
    struct il_fbo *f = fbo_of(fb);
    if (!f)
        return;
    struct image color[IL_MAX_COLOR_ATTACHMENTS], depth, stencil;
    f->status = completeness(ctx, f, color, &depth, &stencil);
    int ok = f->status == GL_FRAMEBUFFER_COMPLETE;
    fb->complete = ok;
    memset(fb->color, 0, sizeof fb->color);
    memset(&fb->depth, 0, sizeof fb->depth);
    memset(&fb->stencil, 0, sizeof fb->stencil);
    memset(&fb->accum, 0, sizeof fb->accum); /* objects have no accumulation buffer */
    fb->width = fb->height = 0;
    fb->samples = 0;
    if (!ok)
        return; /* no planes: nothing is drawn or read */
    /* the size is the intersection of the attachments' (4.4.1): each plane
     * keeps its own row length, and nothing reaches past the smallest */
    int w = -1, h = -1;
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS + 2; i++) {
        const struct il_attachment *a = i < IL_MAX_COLOR_ATTACHMENTS ? &f->color[i]
                                      : i == IL_MAX_COLOR_ATTACHMENTS ? &f->depth : &f->stencil;
        const struct image *im = i < IL_MAX_COLOR_ATTACHMENTS ? &color[i] : i == IL_MAX_COLOR_ATTACHMENTS ? &depth : &stencil;
        if (a->type == GL_NONE)
            continue;
        if (w < 0 || im->width < w)
            w = im->width;
        if (h < 0 || im->height < h)
            h = im->height;
    }
    fb->width = w;
    fb->height = h;
    int samples = 0; /* every attached image's (completeness) */
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++)
        if (f->color[i].type != GL_NONE)
            samples = color[i].samples;
    if (f->depth.type != GL_NONE)
        samples = depth.samples;
    if (f->stencil.type != GL_NONE)
        samples = stencil.samples;
    fb->samples = samples;
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++) {
        struct il_plane *p = &fb->color[i];
        const struct image *im = &color[i];
        p->format = im->format;
        p->row_length = im->row_length;
        p->y_up = 1;
        p->samples = samples;
        if (f->color[i].type != GL_NONE) {
            p->data = im->color;
            p->width = w;
            p->height = h;
            /* a multisampled renderbuffer's samples are whole images of its own size */
            p->sample_stride = samples ? (size_t)im->row_length * (size_t)im->height *
                                             (size_t)fb_bytes_per_pixel(im->format) : 0;
        }
    }
    if (f->depth.type != GL_NONE)
        fb->depth = (struct il_plane){ .data = depth.depth, .width = w, .height = h,
                                       .row_length = depth.row_length, .y_up = 1, .bits = depth.depth_bits,
                                       .samples = samples,
                                       .sample_stride = samples ? (size_t)depth.row_length * (size_t)depth.height *
                                                                      (depth.depth_bits == 16 ? 2u : 4u) : 0 };
    if (f->stencil.type != GL_NONE)
        fb->stencil = (struct il_plane){ .data = stencil.stencil, .width = w, .height = h,
                                         .row_length = stencil.row_length, .y_up = 1, .bits = 8,
                                         .samples = samples,
                                         .sample_stride = samples ? (size_t)stencil.row_length * (size_t)stencil.height : 0 };
}

GLenum fbo_status(struct il_context *ctx, struct il_framebuffer *fb)
{
    if (!fb->name)
        return fb->color[IL_FB_FRONT].data ? GL_FRAMEBUFFER_COMPLETE : GL_FRAMEBUFFER_UNDEFINED;
    fbo_refresh(ctx, fb);
    return fbo_of(fb)->status;
}

/* GL_INVALID_FRAMEBUFFER_OPERATION when the draw (or read) framebuffer is
 * an object that is not complete */
static int incomplete_error(struct il_context *ctx, int read)
{
    if (!ctx->draw_fb->name && !ctx->read_fb->name)
        return 0;
    framebuffer_select(ctx);
    const struct il_framebuffer *fb = read ? ctx->read_fb : ctx->draw_fb;
    if (fb->name && !fb->complete) {
        il_error(ctx, GL_INVALID_FRAMEBUFFER_OPERATION);
        return 1;
    }
    return 0;
}

int fbo_draw_error(struct il_context *ctx) { return incomplete_error(ctx, 0); }

int fbo_read_error(struct il_context *ctx) { return incomplete_error(ctx, 1); }

int fbo_read_multisample_error(struct il_context *ctx)
{
    if (!ctx->read_fb->samples) /* framebuffer 0, single-sampled or incomplete objects */
        return 0;
    il_error(ctx, GL_INVALID_OPERATION);
    return 1;
}

void fbo_texture_changed(struct il_context *ctx)
{
    if (ctx->draw_fb->name || ctx->read_fb->name)
        framebuffer_select(ctx);
}

static void detach_texture(struct il_fbo *f, const struct il_texobj *t)
{
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++)
        if (f->color[i].tex == t)
            attachment_clear(&f->color[i]);
    if (f->depth.tex == t)
        attachment_clear(&f->depth);
    if (f->stencil.tex == t)
        attachment_clear(&f->stencil);
}

static void detach_renderbuffer(struct il_fbo *f, const struct il_renderbuffer *rb)
{
    for (int i = 0; i < IL_MAX_COLOR_ATTACHMENTS; i++)
        if (f->color[i].rb == rb)
            attachment_clear(&f->color[i]);
    if (f->depth.rb == rb)
        attachment_clear(&f->depth);
    if (f->stencil.rb == rb)
        attachment_clear(&f->stencil);
}

void fbo_texture_deleted(struct il_context *ctx, struct il_texobj *t)
{
    int any = 0;
    struct il_fbo *fs[2] = { fbo_of(ctx->draw_fb), fbo_of(ctx->read_fb) };
    for (int k = 0; k < 2; k++)
        if (fs[k]) {
            detach_texture(fs[k], t);
            any = 1;
        }
    if (any)
        framebuffer_select(ctx);
}

/* ---- bindings ---- */

static void bind_draw(struct il_context *ctx, struct il_framebuffer *fb)
{
    struct il_framebuffer *old = ctx->draw_fb;
    if (old == fb)
        return;
    struct il_fbo *n = fbo_of(fb), *o = fbo_of(old);
    if (n)
        named_retain(&n->named);
    old->draw_buffer = ctx->s.color.draw_buffer; /* each framebuffer's own */
    ctx->s.color.draw_buffer = fb->draw_buffer;
    ctx->draw_fb = fb;
    if (o)
        named_release(&framebuffer_kind, &o->named);
}

static void bind_read(struct il_context *ctx, struct il_framebuffer *fb)
{
    struct il_framebuffer *old = ctx->read_fb;
    if (old == fb)
        return;
    struct il_fbo *n = fbo_of(fb), *o = fbo_of(old);
    if (n)
        named_retain(&n->named);
    old->read_buffer = ctx->s.pixel.read_buffer;
    ctx->s.pixel.read_buffer = fb->read_buffer;
    ctx->read_fb = fb;
    if (o)
        named_release(&framebuffer_kind, &o->named);
}

static void bind_renderbuffer(struct il_context *ctx, struct il_renderbuffer *rb)
{
    struct il_renderbuffer *old = ctx->renderbuffer;
    if (rb)
        named_retain(&rb->named);
    ctx->renderbuffer = rb;
    if (old)
        named_release(&renderbuffer_kind, &old->named);
}

void fbo_context_end(struct il_context *ctx)
{
    if (ctx->draw_fb->name || ctx->read_fb->name) {
        /* framebuffer 0's draw and read buffers are given back on the way */
        bind_draw(ctx, &ctx->winsys_fb);
        bind_read(ctx, &ctx->winsys_fb);
    }
    bind_renderbuffer(ctx, NULL);
}

/* ---- renderbuffers (4.4.2.1) ---- */

void il_glGenRenderbuffers(GLsizei n, GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    generate_names(ctx, rb_names(ctx), n, names);
}

/* The object glBindRenderbuffer or glBindFramebuffer names, made if the
 * name was only reserved (names_obtain), with ns locked; *ok 0, ns
 * unlocked and the error recorded when ARB's bind (ext 0) names what
 * glGen* did not return (INVALID_OPERATION) or memory ran out. Name 0
 * gives NULL with *ok 1. */
static struct il_named *bind_obtain(struct il_context *ctx, struct il_names *ns, GLuint name, int ext, int *ok)
{
    *ok = 0;
    names_lock(ns);
    if (name && !ext && !names_lookup(ns, name)) {
        names_unlock(ns);
        il_error(ctx, GL_INVALID_OPERATION);
        return NULL;
    }
    struct il_named *o = names_obtain(ns, name);
    if (name && !o) {
        names_unlock(ns);
        il_error(ctx, GL_OUT_OF_MEMORY);
        return NULL;
    }
    *ok = 1;
    return o;
}

/* glBindRenderbuffer (ext 0) and glBindRenderbufferEXT (ext 1), which
 * ARB_framebuffer_object says are not aliases: a name GenRenderbuffers did
 * not return (never, or deleted since) is INVALID_OPERATION under ARB's
 * name (4.4.2.1) and becomes a renderbuffer under EXT's. */
static void bind_renderbuffer_named(GLenum target, GLuint name, int ext)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (target != GL_RENDERBUFFER) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_names *ns = rb_names(ctx);
    int ok;
    struct il_named *o = bind_obtain(ctx, ns, name, ext, &ok);
    if (!ok)
        return;
    struct il_renderbuffer *rb = o ? IL_CONTAINER_OF(o, struct il_renderbuffer, named) : NULL;
    if (rb)
        rb->used = 1;
    bind_renderbuffer(ctx, rb);
    names_unlock(ns);
}

void il_glBindRenderbuffer(GLenum target, GLuint name) { bind_renderbuffer_named(target, name, 0); }

void il_glDeleteRenderbuffers(GLsizei n, const GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_names *ns = rb_names(ctx);
    int detached = 0;
    names_lock(ns);
    for (GLsizei i = 0; names && i < n; i++) {
        struct il_renderbuffer *rb = names[i] ? rb_lookup(ns, names[i]) : NULL;
        if (!rb)
            continue;
        if (ctx->renderbuffer == rb)
            bind_renderbuffer(ctx, NULL);
        /* 4.4.2.1: detached from the bound framebuffers; others keep it */
        struct il_fbo *fs[2] = { fbo_of(ctx->draw_fb), fbo_of(ctx->read_fb) };
        for (int k = 0; k < 2; k++)
            if (fs[k]) {
                detach_renderbuffer(fs[k], rb);
                detached = 1;
            }
        names_remove(ns, names[i]);
    }
    names_unlock(ns);
    if (detached)
        framebuffer_select(ctx);
}

GLboolean il_glIsRenderbuffer(GLuint name)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    names_lock(rb_names(ctx));
    const struct il_renderbuffer *rb = name ? rb_lookup(rb_names(ctx), name) : NULL;
    GLboolean is = rb && rb->used;
    names_unlock(rb_names(ctx));
    return is;
}

/* The storage an internal format takes: the bits of R, G, B, A, depth
 * and stencil RENDERBUFFER_*_SIZE reports, and the colour plane's format;
 * 0 if it is not renderable (INVALID_ENUM). ARB_framebuffer_object's 4.4.4
 * in a compatibility context: the base formats ALPHA, LUMINANCE,
 * LUMINANCE_ALPHA, INTENSITY, RGB, RGBA and table 3.16's sized ones of
 * those bases are colour-renderable, DEPTH_COMPONENT and its sized ones
 * depth-renderable, STENCIL_INDEX and its sized ones stencil-renderable.
 * Each colour component is stored in 8 bits (RGB8, RGBA8, and for the
 * others L8, A8 or LA8: an intensity is stored as a luminance, and both
 * read back as red, 4.3.2); the sizes reported are the components the
 * base format has, so a luminance or intensity buffer reports no R, G, B
 * or A bits (Mesa does the same). */
static int renderbuffer_bits(GLenum f, int bits[6], enum il_pixel_format *format)
{
    memset(bits, 0, 6 * sizeof *bits);
    *format = IL_FMT_RGBA8;
    switch (f) {
    case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16:
        bits[0] = bits[1] = bits[2] = 8;
        *format = IL_FMT_RGB8;
        return 1;
    case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16:
        bits[0] = bits[1] = bits[2] = bits[3] = 8;
        return 1;
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
        bits[3] = 8;
        *format = IL_FMT_A8;
        return 1;
    case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
        *format = IL_FMT_L8;
        return 1;
    case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
        bits[3] = 8;
        *format = IL_FMT_LA8;
        return 1;
    case GL_DEPTH_COMPONENT16: bits[4] = 16; return 1;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT24: bits[4] = 24; return 1;
    case GL_DEPTH_COMPONENT32: bits[4] = 32; return 1;
    case GL_DEPTH_STENCIL_EXT: case GL_DEPTH24_STENCIL8_EXT: bits[4] = 24; bits[5] = 8; return 1;
    case GL_STENCIL_INDEX: case GL_STENCIL_INDEX1_EXT: case GL_STENCIL_INDEX4_EXT: case GL_STENCIL_INDEX8_EXT:
    case GL_STENCIL_INDEX16_EXT:
        bits[5] = 8;
        return 1;
    default: return 0;
    }
}

/* Whether the format is colour-renderable (its storage is a colour plane). */
static int renderbuffer_has_color(GLenum f)
{
    int bits[6];
    enum il_pixel_format fmt;
    return renderbuffer_bits(f, bits, &fmt) && !bits[4] && !bits[5];
}

/* glRenderbufferStorageMultisample (GL 3.0 4.4.2.1, EXT_framebuffer_multisample);
 * glRenderbufferStorage is the same with samples 0. A request of 1 to
 * MAX_SAMPLES samples gets MAX_SAMPLES, each a whole image (fbo.h). */
void il_glRenderbufferStorageMultisample(GLenum target, GLsizei samples, GLenum internal, GLsizei w, GLsizei h)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int bits[6];
    enum il_pixel_format format;
    if (target != GL_RENDERBUFFER || !renderbuffer_bits(internal, bits, &format)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (w < 0 || h < 0 || w > IL_MAX_RENDERBUFFER_SIZE || h > IL_MAX_RENDERBUFFER_SIZE || samples < 0 ||
        samples > IL_MAX_SAMPLES) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_renderbuffer *rb = ctx->renderbuffer;
    if (!rb) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    int given = samples ? IL_MAX_SAMPLES : 0;
    size_t n = (size_t)w * (size_t)h * (size_t)(given ? given : 1);
    void *color = NULL, *depth = NULL;
    uint8_t *stencil = NULL;
    int failed = 0;
    if (n && renderbuffer_has_color(internal))
        failed |= !(color = calloc(n, (size_t)fb_bytes_per_pixel(format)));
    if (n && bits[4]) failed |= !(depth = calloc(n, bits[4] == 16 ? 2 : 4));
    if (n && bits[5]) failed |= !(stencil = calloc(n, 1));
    if (failed) {
        free(color);
        free(depth);
        free(stencil);
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    names_lock(rb_names(ctx));
    rb_free_storage(rb);
    rb->color = color;
    rb->depth = depth;
    rb->stencil = stencil;
    rb->width = w;
    rb->height = h;
    rb->samples = given;
    rb->internal_format = internal;
    rb->format = format;
    memcpy(rb->bits, bits, sizeof bits);
    names_unlock(rb_names(ctx));
    framebuffer_select(ctx); /* it may be attached to a bound framebuffer */
}

void il_glRenderbufferStorage(GLenum target, GLenum internal, GLsizei w, GLsizei h)
{
    il_glRenderbufferStorageMultisample(target, 0, internal, w, h);
}

void il_glGetRenderbufferParameteriv(GLenum target, GLenum pname, GLint *v)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (target != GL_RENDERBUFFER) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct il_renderbuffer *rb = ctx->renderbuffer;
    GLint r;
    switch (pname) {
    case GL_RENDERBUFFER_WIDTH: case GL_RENDERBUFFER_HEIGHT: case GL_RENDERBUFFER_INTERNAL_FORMAT:
    case GL_RENDERBUFFER_RED_SIZE: case GL_RENDERBUFFER_GREEN_SIZE: case GL_RENDERBUFFER_BLUE_SIZE:
    case GL_RENDERBUFFER_ALPHA_SIZE: case GL_RENDERBUFFER_DEPTH_SIZE: case GL_RENDERBUFFER_STENCIL_SIZE:
    case GL_RENDERBUFFER_SAMPLES:
        break;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!rb) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    switch (pname) {
    case GL_RENDERBUFFER_WIDTH: r = rb->width; break;
    case GL_RENDERBUFFER_HEIGHT: r = rb->height; break;
    case GL_RENDERBUFFER_INTERNAL_FORMAT: r = (GLint)rb->internal_format; break;
    case GL_RENDERBUFFER_RED_SIZE: r = rb->bits[0]; break;
    case GL_RENDERBUFFER_GREEN_SIZE: r = rb->bits[1]; break;
    case GL_RENDERBUFFER_BLUE_SIZE: r = rb->bits[2]; break;
    case GL_RENDERBUFFER_ALPHA_SIZE: r = rb->bits[3]; break;
    case GL_RENDERBUFFER_DEPTH_SIZE: r = rb->bits[4]; break;
    case GL_RENDERBUFFER_SAMPLES: r = rb->samples; break;
    default: r = rb->bits[5]; break;
    }
    if (v)
        *v = r;
}

/* ---- framebuffer objects (4.4.1) ---- */

void il_glGenFramebuffers(GLsizei n, GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    generate_names(ctx, fb_names(ctx), n, names);
}

/* Which bindings a target names: 1 draw, 2 read, 0 not a target. */
static int targets_of(GLenum target)
{
    switch (target) {
    case GL_FRAMEBUFFER: return 3;
    case GL_DRAW_FRAMEBUFFER: return 1;
    case GL_READ_FRAMEBUFFER: return 2;
    default: return 0;
    }
}

/* glBindFramebuffer (ext 0) and glBindFramebufferEXT (ext 1): not
 * aliases either (ARB_framebuffer_object, "Dependencies on
 * EXT_framebuffer_object"). Under ARB's name a name GenFramebuffers did not
 * return is INVALID_OPERATION (4.4.1); under EXT's it becomes a framebuffer
 * object. Objects made by either are shared alike (api/fbo.h). */
static void bind_framebuffer_named(GLenum target, GLuint name, int ext)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int which = targets_of(target);
    if (!which) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_names *ns = fb_names(ctx);
    int ok;
    struct il_named *o = bind_obtain(ctx, ns, name, ext, &ok);
    if (!ok)
        return;
    struct il_fbo *f = o ? IL_CONTAINER_OF(o, struct il_fbo, named) : NULL;
    struct il_framebuffer *fb = f ? &f->fb : &ctx->winsys_fb;
    if (f)
        f->used = 1;
    if (which & 1)
        bind_draw(ctx, fb);
    if (which & 2)
        bind_read(ctx, fb);
    names_unlock(ns);
    framebuffer_select(ctx); /* viewport and scissor stay as they are */
}

void il_glBindFramebuffer(GLenum target, GLuint name) { bind_framebuffer_named(target, name, 0); }

void il_glDeleteFramebuffers(GLsizei n, const GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_names *ns = fb_names(ctx);
    names_lock(ns);
    for (GLsizei i = 0; names && i < n; i++) {
        struct il_fbo *f = names[i] ? fbo_lookup(ns, names[i]) : NULL;
        if (!f)
            continue;
        /* deleting a bound framebuffer binds 0 in its place */
        if (ctx->draw_fb == &f->fb)
            bind_draw(ctx, &ctx->winsys_fb);
        if (ctx->read_fb == &f->fb)
            bind_read(ctx, &ctx->winsys_fb);
        names_remove(ns, names[i]);
    }
    names_unlock(ns);
    framebuffer_select(ctx);
}

GLboolean il_glIsFramebuffer(GLuint name)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    names_lock(fb_names(ctx));
    const struct il_fbo *f = name ? fbo_lookup(fb_names(ctx), name) : NULL;
    GLboolean is = f && f->used;
    names_unlock(fb_names(ctx));
    return is;
}

GLenum il_glCheckFramebufferStatus(GLenum target)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int which = targets_of(target);
    if (!which) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    return fbo_status(ctx, which == 2 ? ctx->read_fb : ctx->draw_fb);
}

/* The bound object a target names for attaching and querying: NULL with
 * the error recorded (INVALID_ENUM, or INVALID_OPERATION for framebuffer
 * 0). */
static struct il_fbo *target_object(struct il_context *ctx, GLenum target)
{
    int which = targets_of(target);
    if (!which) {
        il_error(ctx, GL_INVALID_ENUM);
        return NULL;
    }
    struct il_fbo *f = fbo_of(which == 2 ? ctx->read_fb : ctx->draw_fb);
    if (!f)
        il_error(ctx, GL_INVALID_OPERATION);
    return f;
}

/* The attachment point (and for DEPTH_STENCIL_ATTACHMENT the second one),
 * or NULL with 0 for an unknown name (INVALID_ENUM) or 1 for a colour
 * attachment past the last (INVALID_OPERATION). */
static struct il_attachment *attachment_point(struct il_fbo *f, GLenum a, struct il_attachment **also, GLenum *err)
{
    *also = NULL;
    int c = fbo_color_index(a);
    if (c >= 0) {
        if (c < IL_MAX_COLOR_ATTACHMENTS)
            return &f->color[c];
        *err = GL_INVALID_OPERATION;
        return NULL;
    }
    switch (a) {
    case GL_DEPTH_ATTACHMENT: return &f->depth;
    case GL_STENCIL_ATTACHMENT: return &f->stencil;
    case GL_DEPTH_STENCIL_ATTACHMENT: *also = &f->stencil; return &f->depth;
    default: *err = GL_INVALID_ENUM; return NULL;
    }
}

void il_glFramebufferRenderbuffer(GLenum target, GLenum attachment, GLenum rbtarget, GLuint name)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_fbo *f = target_object(ctx, target);
    if (!f)
        return;
    struct il_attachment *a, *also;
    GLenum err = 0;
    if (!(a = attachment_point(f, attachment, &also, &err))) {
        il_error(ctx, err);
        return;
    }
    if (rbtarget != GL_RENDERBUFFER) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_names *ns = rb_names(ctx);
    names_lock(ns);
    struct il_renderbuffer *rb = name ? rb_lookup(ns, name) : NULL;
    if (name && (!rb || !rb->used)) {
        names_unlock(ns);
        il_error(ctx, GL_INVALID_OPERATION); /* not a renderbuffer */
        return;
    }
    for (int k = 0; k < 2; k++) {
        struct il_attachment *p = k ? also : a;
        if (!p)
            continue;
        attachment_clear(p);
        if (rb) {
            named_retain(&rb->named);
            p->type = GL_RENDERBUFFER;
            p->rb = rb;
        }
    }
    names_unlock(ns);
    framebuffer_select(ctx);
}

/* glFramebufferTexture1D/2D/3D and glFramebufferTextureLayer: dims 1, 2,
 * 3, or 0 for a layer (textarget ignored). */
static void framebuffer_texture(int dims, GLenum target, GLenum attachment, GLenum textarget, GLuint name,
                                GLint level, GLint layer)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_fbo *f = target_object(ctx, target);
    if (!f)
        return;
    struct il_attachment *a, *also;
    GLenum err = 0;
    if (!(a = attachment_point(f, attachment, &also, &err))) {
        il_error(ctx, err);
        return;
    }
    int t = -1, face = 0;
    if (dims == 1 && textarget == GL_TEXTURE_1D) t = IL_TEX_1D;
    if (dims == 2 && textarget == GL_TEXTURE_2D) t = IL_TEX_2D;
    if (dims == 2 && textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
        t = IL_TEX_CUBE;
        face = (int)(textarget - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
    }
    if (dims == 3 && textarget == GL_TEXTURE_3D) t = IL_TEX_3D;
    if (name && dims && t < 0) {
        /* a texture target, but not this command's (TEXTURE_CUBE_MAP
         * itself included: a face is attached), is INVALID_OPERATION, as
         * Mesa gives it; anything else INVALID_ENUM */
        int known = textarget == GL_TEXTURE_1D || textarget == GL_TEXTURE_2D || textarget == GL_TEXTURE_3D ||
                    textarget == GL_TEXTURE_CUBE_MAP ||
                    (textarget >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && textarget <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z);
        il_error(ctx, known ? GL_INVALID_OPERATION : GL_INVALID_ENUM);
        return;
    }
    struct il_names *ns = ctx->share->names[IL_NAMES_TEXTURES];
    names_lock(ns);
    struct il_named *o = name ? names_lookup(ns, name) : NULL;
    struct il_texobj *tex = o ? IL_CONTAINER_OF(o, struct il_texobj, named) : NULL;
    GLenum e = 0;
    if (name) {
        if (!tex || tex->target < 0)
            e = GL_INVALID_OPERATION; /* not a texture */
        else if (dims == 0 && tex->target != IL_TEX_3D)
            e = GL_INVALID_OPERATION; /* layers of 3D textures only (no arrays) */
        else if (dims && tex->target != t)
            e = GL_INVALID_OPERATION; /* 4.4.2.3: textarget and the texture agree */
        else if (dims == 0)
            t = IL_TEX_3D;
        /* the layer (4.4.2.3: negative, or past MAX_3D_TEXTURE_SIZE - 1),
         * then the level (past log2 of the target's largest size) */
        if (!e && t == IL_TEX_3D && (layer < 0 || layer >= IL_MAX_3D_TEXTURE_SIZE))
            e = GL_INVALID_VALUE;
        if (!e && (level < 0 || level >= texture_max_levels(t)))
            e = GL_INVALID_VALUE;
    }
    if (e) {
        names_unlock(ns);
        il_error(ctx, e);
        return;
    }
    for (int k = 0; k < 2; k++) {
        struct il_attachment *p = k ? also : a;
        if (!p)
            continue;
        attachment_clear(p);
        if (tex) {
            named_retain(&tex->named);
            p->type = GL_TEXTURE;
            p->tex = tex;
            p->level = level;
            p->face = face;
            p->layer = t == IL_TEX_3D ? layer : 0;
        }
    }
    names_unlock(ns);
    framebuffer_select(ctx);
}

void il_glFramebufferTexture1D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level)
{
    framebuffer_texture(1, target, attachment, textarget, texture, level, 0);
}

void il_glFramebufferTexture2D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level)
{
    framebuffer_texture(2, target, attachment, textarget, texture, level, 0);
}

void il_glFramebufferTexture3D(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level,
                               GLint zoffset)
{
    framebuffer_texture(3, target, attachment, textarget, texture, level, zoffset);
}

void il_glFramebufferTextureLayer(GLenum target, GLenum attachment, GLuint texture, GLint level, GLint layer)
{
    framebuffer_texture(0, target, attachment, 0, texture, level, layer);
}

/* What GetFramebufferAttachmentParameteriv says of an image: the bits of
 * R, G, B, A, depth and stencil, and COMPONENT_TYPE. */
struct image_info {
    int bits[6];
    GLenum component_type;
};

static void attachment_info(const struct il_attachment *a, int stencil_point, struct image_info *in)
{
    memset(in, 0, sizeof *in);
    in->component_type = GL_UNSIGNED_NORMALIZED;
    if (a->type == GL_RENDERBUFFER) {
        memcpy(in->bits, a->rb->bits, sizeof in->bits);
        if (stencil_point || (!in->bits[4] && in->bits[5]))
            in->component_type = GL_INDEX; /* a stencil image's, or the stencil of a packed one */
        return;
    }
    const struct il_teximage *ti = &a->tex->image[a->face][a->level];
    GLenum b = ti->texels ? ti->base : GL_NONE;
    /* as glGetTexLevelParameter reports the image's components */
    int rgb = b == GL_RGB || b == GL_RGBA, alpha = b == GL_ALPHA || b == GL_LUMINANCE_ALPHA || b == GL_RGBA;
    in->bits[0] = in->bits[1] = in->bits[2] = rgb ? 8 : 0;
    in->bits[3] = alpha ? 8 : 0;
    in->bits[4] = b == GL_DEPTH_COMPONENT ? 32 : 0;
}

/* Framebuffer 0's buffer an attachment names (ARB_framebuffer_object
 * 6.1.15: FRONT_LEFT, FRONT_RIGHT, BACK_LEFT, BACK_RIGHT, AUXi, DEPTH,
 * STENCIL): 1 with whether it exists and what it is, 0 if the name is
 * none of those (INVALID_ENUM). ilumina's drawables have no right buffers
 * (a missing buffer is NONE) and AUX_BUFFERS is 0, so no AUXi is one. */
static int default_buffer(const struct il_context *ctx, const struct il_framebuffer *fb, GLenum attachment,
                          int *exists, struct image_info *in)
{
    memset(in, 0, sizeof *in);
    in->component_type = GL_UNSIGNED_NORMALIZED;
    int drawable = fb->color[IL_FB_FRONT].data != NULL;
    const struct il_plane *color = NULL;
    switch (attachment) {
    case GL_FRONT_LEFT: color = &fb->color[IL_FB_FRONT]; break;
    case GL_BACK_LEFT: color = ctx->doublebuffer && fb->color[IL_FB_BACK].data ? &fb->color[IL_FB_BACK] : NULL; break;
    case GL_FRONT_RIGHT: case GL_BACK_RIGHT: break; /* none */
    case GL_DEPTH:
        *exists = drawable && fb->depth.bits > 0;
        in->bits[4] = fb->depth.bits;
        return 1;
    case GL_STENCIL:
        *exists = drawable && fb->stencil.bits > 0;
        in->bits[5] = fb->stencil.bits;
        in->component_type = GL_INDEX;
        return 1;
    default:
        return 0;
    }
    *exists = drawable && color;
    if (*exists) {
        fb_channel_bits(color->format, in->bits);
        if (fb_is_float(color->format))
            in->component_type = GL_FLOAT;
    }
    return 1;
}

/* ARB_framebuffer_object 6.1.15 (the EXT name is its alias). */
void il_glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname, GLint *v)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    int which = targets_of(target);
    if (!which) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE: case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL: case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER: /* = 3D_ZOFFSET */
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
    case GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE:
    case GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: case GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE:
        break;
    default:
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_framebuffer *fb = which == 2 ? ctx->read_fb : ctx->draw_fb;
    struct il_fbo *f = fbo_of(fb);
    GLenum type; /* NONE, FRAMEBUFFER_DEFAULT, RENDERBUFFER or TEXTURE */
    struct il_attachment *a = NULL, *also = NULL;
    struct image_info in;
    if (!f) {
        int exists = 0;
        if (!default_buffer(ctx, fb, attachment, &exists, &in)) {
            il_error(ctx, GL_INVALID_ENUM);
            return;
        }
        type = exists ? GL_FRAMEBUFFER_DEFAULT : GL_NONE;
    } else {
        GLenum err = 0;
        if (!(a = attachment_point(f, attachment, &also, &err))) {
            il_error(ctx, err);
            return;
        }
        if (also && (also->type != a->type || also->rb != a->rb || also->tex != a->tex)) {
            il_error(ctx, GL_INVALID_OPERATION); /* depth and stencil differ: no one answer */
            return;
        }
        type = a->type;
        if (type != GL_NONE)
            attachment_info(a, attachment == GL_STENCIL_ATTACHMENT, &in);
    }
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE) {
        if (v)
            *v = (GLint)type;
        return;
    }
    if (type == GL_NONE) {
        /* "querying OBJECT_NAME will return zero, and all other queries
         * will generate an INVALID_OPERATION error" */
        if (pname != GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME) {
            il_error(ctx, GL_INVALID_OPERATION);
            return;
        }
        if (v)
            *v = 0;
        return;
    }
    GLint r;
    switch (pname) {
    case GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
        if (type == GL_FRAMEBUFFER_DEFAULT) {
            il_error(ctx, GL_INVALID_ENUM); /* not described for FRAMEBUFFER_DEFAULT */
            return;
        }
        r = type == GL_RENDERBUFFER ? (GLint)a->rb->name : (GLint)a->tex->name;
        break;
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE:
    case GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER:
        if (type != GL_TEXTURE) {
            il_error(ctx, GL_INVALID_ENUM);
            return;
        }
        r = pname == GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL ? a->level
          : pname == GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER ? (a->tex->target == IL_TEX_3D ? a->layer : 0)
          : a->tex->target == IL_TEX_CUBE ? (GLint)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)a->face) : 0;
        break;
    case GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING:
        r = GL_LINEAR; /* no ARB_framebuffer_sRGB: never SRGB */
        break;
    case GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE:
        if (attachment == GL_DEPTH_STENCIL_ATTACHMENT) {
            il_error(ctx, GL_INVALID_OPERATION); /* two components of two types (GL 4.4 9.2.3) */
            return;
        }
        r = (GLint)in.component_type;
        break;
    default: /* the sizes, in their order */
        r = in.bits[pname - GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE];
        break;
    }
    if (v)
        *v = r;
}

/* ---- the EXT names ---- */

void il_glGenRenderbuffersEXT(GLsizei n, GLuint *names) { call_glGenRenderbuffers(n, names); }
void il_glBindRenderbufferEXT(GLenum target, GLuint name) { bind_renderbuffer_named(target, name, 1); }
void il_glDeleteRenderbuffersEXT(GLsizei n, const GLuint *names) { call_glDeleteRenderbuffers(n, names); }
GLboolean il_glIsRenderbufferEXT(GLuint name) { return call_glIsRenderbuffer(name); }
void il_glRenderbufferStorageEXT(GLenum target, GLenum internal, GLsizei w, GLsizei h)
{
    call_glRenderbufferStorage(target, internal, w, h);
}
void il_glRenderbufferStorageMultisampleEXT(GLenum target, GLsizei samples, GLenum internal, GLsizei w, GLsizei h)
{
    call_glRenderbufferStorageMultisample(target, samples, internal, w, h);
}
void il_glGetRenderbufferParameterivEXT(GLenum target, GLenum pname, GLint *v)
{
    call_glGetRenderbufferParameteriv(target, pname, v);
}
void il_glGenFramebuffersEXT(GLsizei n, GLuint *names) { call_glGenFramebuffers(n, names); }
void il_glBindFramebufferEXT(GLenum target, GLuint name) { bind_framebuffer_named(target, name, 1); }
void il_glDeleteFramebuffersEXT(GLsizei n, const GLuint *names) { call_glDeleteFramebuffers(n, names); }
GLboolean il_glIsFramebufferEXT(GLuint name) { return call_glIsFramebuffer(name); }
GLenum il_glCheckFramebufferStatusEXT(GLenum target) { return call_glCheckFramebufferStatus(target); }
void il_glFramebufferRenderbufferEXT(GLenum target, GLenum attachment, GLenum rbtarget, GLuint name)
{
    call_glFramebufferRenderbuffer(target, attachment, rbtarget, name);
}
void il_glFramebufferTexture1DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level)
{
    call_glFramebufferTexture1D(target, attachment, textarget, texture, level);
}
void il_glFramebufferTexture2DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture, GLint level)
{
    call_glFramebufferTexture2D(target, attachment, textarget, texture, level);
}
void il_glFramebufferTexture3DEXT(GLenum target, GLenum attachment, GLenum textarget, GLuint texture,
                                  GLint level, GLint zoffset)
{
    call_glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset);
}
void il_glGetFramebufferAttachmentParameterivEXT(GLenum target, GLenum attachment, GLenum pname, GLint *v)
{
    call_glGetFramebufferAttachmentParameteriv(target, attachment, pname, v);
}
void il_glGenerateMipmapEXT(GLenum target) { call_glGenerateMipmap(target); }
