/* osmesa.c: the OSMesa off-screen API over an ilumina context.
 *
 * An OSMesaContext owns a GL context plus its depth and stencil buffers;
 * the colour buffer is the client's memory, written in the client's
 * format and type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, or
 * 5/6/5), and read back from it at that precision (blending, glReadPixels).
 * The current context is per thread. OSMesaPostprocess and
 * OSMesaCreateLDContext are not provided. */
#include "state/context.h"

#include "entry/procs.h"
#include "api/api.h"
#include "api/version.h"
#include "platform/glcontext.h"
#include "ilumina/ilumina.h"
#include "core/simd.h"
#include "raster/raster.h"

#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

struct osmesa_context {
    struct il_context gl;     /* first: an OSMesaContext is an il_context */
    GLenum format;            /* OSMESA_* */
    GLenum type;              /* the type of the bound buffer */
    GLint user_row_length;    /* OSMESA_ROW_LENGTH, 0 = the width */
    GLboolean clamp;          /* OSMesaColorClamp */
};

IL_EXPORT const char *ilumina_version(void) { return ILUMINA_VERSION_STRING; }
IL_EXPORT const char *ilumina_simd(void) { return simd_name(simd_level()); }

/* The OSMESA_* formats a context is made with (OSMESA_COLOR_INDEX: ilumina
 * is RGBA only). */
static int format_known(GLenum format)
{
    switch (format) {
    case OSMESA_RGBA: case OSMESA_BGRA: case OSMESA_ARGB: case OSMESA_RGB: case OSMESA_BGR:
    case OSMESA_RGB_565:
        return 1;
    default:
        return 0;
    }
}

/* The buffer layout of a context's format with the type OSMesaMakeCurrent
 * is given: GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT components in
 * the format's order for the four- and three-channel formats (Mesa takes
 * the same types; docs/mesa-differences.md for the orders it writes),
 * GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565. 0: the pair is refused. */
static int format_of(GLenum format, GLenum type, enum il_pixel_format *out)
{
    static const GLenum formats[5] = { OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR };
    static const enum il_pixel_format by_type[3][5] = {
        { IL_FMT_RGBA8, IL_FMT_BGRA8, IL_FMT_ARGB8, IL_FMT_RGB8, IL_FMT_BGR8 },
        { IL_FMT_RGBA16, IL_FMT_BGRA16, IL_FMT_ARGB16, IL_FMT_RGB16, IL_FMT_BGR16 },
        { IL_FMT_RGBA32F, IL_FMT_BGRA32F, IL_FMT_ARGB32F, IL_FMT_RGB32F, IL_FMT_BGR32F },
    };
    if (format == OSMESA_RGB_565) {
        *out = IL_FMT_RGB565;
        return type == GL_UNSIGNED_SHORT_5_6_5;
    }
    int t = type == GL_UNSIGNED_BYTE ? 0 : type == GL_UNSIGNED_SHORT ? 1 : type == GL_FLOAT ? 2 : -1;
    for (int i = 0; i < 5 && t >= 0; i++)
        if (formats[i] == format) {
            *out = by_type[t][i];
            return 1;
        }
    return 0;
}

static OSMesaContext create(GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext share)
{
    if (!format_known(format))
        return NULL;
    /* depth: 0, 16, 24 or 32; other requests get the next size up */
    if (depth < 0 || depth > 32 || stencil < 0 || stencil > 8 || accum < 0 || accum > 16)
        return NULL;
    int depth_bits = depth == 0 ? 0 : depth <= 16 ? 16 : depth <= 24 ? 24 : 32;
    OSMesaContext c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    if (!gl_context_setup(&c->gl, share ? &share->gl : NULL)) {
        free(c);
        return NULL;
    }
    c->format = format;
    c->clamp = GL_TRUE;
    struct il_framebuffer *fb = &c->gl.winsys_fb; /* its planes, made at make-current */
    fb->color[IL_FB_FRONT].format = IL_FMT_RGBA8; /* the type's, at make-current */
    fb->color[IL_FB_FRONT].y_up = 1;
    fb->depth.bits = depth_bits;
    fb->stencil.bits = stencil > 0 ? 8 : 0;
    fb->accum.bits = accum;
    return c;
}

IL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                          GLint stencilBits, GLint accumBits,
                                                          OSMesaContext sharelist)
{
    return create(format, depthBits, stencilBits, accumBits, sharelist);
}

IL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist)
{
    return OSMesaCreateContextExt(format, 16, 8, 16, sharelist);
}

/* osmesa.h: "null is returned if the version/profile is not supported".
 * Supported: the compatibility profile of any GL version up to ilumina's
 * (api/version.h), which is backward compatible with each. The core
 * profile is GL 3.2's and later; ilumina has none, so a request for it
 * fails whatever the version (Mesa returns a core 3.2+ context there). */
IL_EXPORT OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                              OSMesaContext sharelist)
{
    GLenum format = OSMESA_RGBA;
    GLint depth = 16, stencil = 8, accum = 0, major = 1, minor = 0;
    for (int i = 0; attribList && attribList[i]; i += 2) {
        int v = attribList[i + 1];
        switch (attribList[i]) {
        case OSMESA_FORMAT: format = (GLenum)v; break;
        case OSMESA_DEPTH_BITS: depth = v; break;
        case OSMESA_STENCIL_BITS: stencil = v; break;
        case OSMESA_ACCUM_BITS: accum = v; break;
        case OSMESA_PROFILE:
            if (v != OSMESA_COMPAT_PROFILE)
                return NULL;
            break;
        case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
        case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
        default:
            return NULL;
        }
    }
    if (!il_gl_version_supported(major, minor))
        return NULL;
    return OSMesaCreateContextExt(format, depth, stencil, accum, sharelist);
}

static void context_free(struct il_context *gl)
{
    OSMesaContext c = (OSMesaContext)gl;
    raster_discard(&c->gl); /* its buffer may be gone already */
    free(c->gl.winsys_fb.depth.data);
    free(c->gl.winsys_fb.stencil.data);
    gl_context_teardown(&c->gl);
    free(c);
}

/* A context current on another thread stays that thread's until it lets
 * it go, and is freed then (using it there meanwhile is the program's
 * business; freeing it under that thread would crash it). */
IL_EXPORT void GLAPIENTRY OSMesaDestroyContext(OSMesaContext c)
{
    if (c && il_release_for_destroy(&c->gl, context_free))
        context_free(&c->gl);
}

static int bind_buffers(OSMesaContext c, void *buffer, enum il_pixel_format format, GLsizei w, GLsizei h)
{
    struct il_framebuffer *fb = &c->gl.winsys_fb;
    struct il_plane *front = &fb->color[IL_FB_FRONT];
    if (fb->depth.width != w || fb->depth.height != h) { /* depth and stencil: the context's */
        size_t n = (size_t)w * (size_t)h;
        void *depth = NULL;
        uint8_t *stencil = NULL;
        if (fb->depth.bits)
            depth = calloc(n, fb->depth.bits == 16 ? 2 : 4);
        if (fb->stencil.bits)
            stencil = calloc(n, 1);
        if ((fb->depth.bits && !depth) || (fb->stencil.bits && !stencil)) {
            free(depth);
            free(stencil);
            return 0;
        }
        free(fb->depth.data);
        free(fb->stencil.data);
        fb->depth.data = depth;
        fb->stencil.data = stencil;
        struct il_plane *aux[2] = { &fb->depth, &fb->stencil };
        for (int k = 0; k < 2; k++) {
            aux[k]->width = aux[k]->row_length = w;
            aux[k]->height = h;
            aux[k]->y_up = 1;
        }
    }
    front->data = buffer; /* the application's */
    front->format = format;
    front->width = fb->width = w;
    front->height = fb->height = h;
    front->row_length = c->user_row_length > 0 ? c->user_row_length : w;
    framebuffer_select(&c->gl);
    return 1;
}

IL_EXPORT GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type,
                                                 GLsizei width, GLsizei height)
{
    if (il_current() && il_current()->tris_pending) /* before any buffer changes */
        raster_flush(il_current());
    if (!c && !buffer) { /* release the current context */
        il_set_current(NULL);
        return GL_TRUE;
    }
    if (!c || !buffer || width < 1 || height < 1 ||
        width > IL_MAX_VIEWPORT_DIM || height > IL_MAX_VIEWPORT_DIM)
        return GL_FALSE;
    enum il_pixel_format format;
    if (!format_of(c->format, type, &format) || !il_claim(&c->gl)) /* current on another thread: left alone */
        return GL_FALSE;
    if (!bind_buffers(c, buffer, format, width, height)) {
        il_unclaim(&c->gl);
        return GL_FALSE;
    }
    c->type = type;
    if (!c->gl.ever_current) { /* 2.11.1, 4.1.2: initialised to the window */
        struct il_state *s = &c->gl.s;
        s->viewport.x = s->viewport.y = 0;
        s->viewport.width = width;
        s->viewport.height = height;
        s->scissor.x = s->scissor.y = 0;
        s->scissor.width = width;
        s->scissor.height = height;
        c->gl.ever_current = GL_TRUE;
    }
    il_set_current(&c->gl);
    return GL_TRUE;
}

IL_EXPORT OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void)
{
    return (OSMesaContext)il_current();
}

IL_EXPORT void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    if (!c)
        return;
    if (c->gl.tris_pending) /* drawn into the buffer as it was */
        raster_flush(&c->gl);
    struct il_plane *front = &c->gl.winsys_fb.color[IL_FB_FRONT];
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value < 0) {
            il_error(&c->gl, GL_INVALID_VALUE);
            return;
        }
        if (value > 0 && value < front->width) { /* rows would overlap */
            il_error(&c->gl, GL_INVALID_VALUE);
            return;
        }
        c->user_row_length = value;
        front->row_length = value > 0 ? value : front->width;
        framebuffer_select(&c->gl);
        return;
    case OSMESA_Y_UP:
        front->y_up = value != 0;
        framebuffer_select(&c->gl);
        return;
    default:
        il_error(&c->gl, GL_INVALID_ENUM);
    }
}

IL_EXPORT void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    if (!value)
        return;
    switch (pname) {
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = IL_MAX_VIEWPORT_DIM; return;
    }
    if (!c)
        return;
    switch (pname) {
    case OSMESA_WIDTH: *value = c->gl.winsys_fb.width; return;
    case OSMESA_HEIGHT: *value = c->gl.winsys_fb.height; return;
    case OSMESA_FORMAT: *value = (GLint)c->format; return;
    case OSMESA_TYPE: *value = (GLint)c->type; return;
    case OSMESA_ROW_LENGTH: *value = c->user_row_length; return;
    case OSMESA_Y_UP: *value = c->gl.winsys_fb.color[IL_FB_FRONT].y_up; return;
    default: il_error(&c->gl, GL_INVALID_ENUM);
    }
}

IL_EXPORT GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                    GLint *bytesPerValue, void **buffer)
{
    if (c && il_current() == &c->gl && c->gl.tris_pending)
        raster_flush(&c->gl); /* the caller will read what was drawn */
    if (!c || !c->gl.winsys_fb.depth.data) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (bytesPerValue) *bytesPerValue = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    const struct il_plane *depth = &c->gl.winsys_fb.depth;
    if (width) *width = c->gl.winsys_fb.width;
    if (height) *height = c->gl.winsys_fb.height;
    if (bytesPerValue) *bytesPerValue = depth->bits == 16 ? 2 : 4;
    if (buffer) *buffer = depth->data;
    return GL_TRUE;
}

IL_EXPORT GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                    GLint *format, void **buffer)
{
    if (c && il_current() == &c->gl && c->gl.tris_pending)
        raster_flush(&c->gl); /* the caller will read what was drawn */
    if (!c || !framebuffer_ready(&c->gl.winsys_fb)) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (format) *format = 0;
        if (buffer) *buffer = NULL;
        return GL_FALSE;
    }
    if (width) *width = c->gl.winsys_fb.width;
    if (height) *height = c->gl.winsys_fb.height;
    if (format) *format = (GLint)c->format;
    if (buffer) *buffer = c->gl.winsys_fb.color[IL_FB_FRONT].data;
    return GL_TRUE;
}

/* Colours written to every buffer are clamped to [0,1], the float ones
 * included: GL 1.5 has no unclamped colours (2.14.6, 4.1.8, 4.2.3), so
 * the setting changes nothing that is drawn (Mesa's float buffers take
 * unclamped clears and blends whatever it says: docs/mesa-differences.md). */
IL_EXPORT void GLAPIENTRY OSMesaColorClamp(GLboolean enable)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    if (c)
        c->clamp = enable;
}

/* Mesa's post-processing filters (its gallium postprocessor: colour
 * inversion, anti-aliasing and the like) run after a frame; a program names
 * one and switches it on. ilumina has none, so every name is unknown, and
 * Mesa ignores an unknown name: so does this. */
IL_EXPORT void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter, unsigned enable_value)
{
    (void)osmesa, (void)filter, (void)enable_value;
}

/* The OSMesa functions (src/entry/platform.txt). */
static const struct il_proc_entry osmesa_procs[] = {
#define IL_ENTRY(name) { #name, (void (*)(void))(name) },
#include "entry/osmesa_entries.h"
#undef IL_ENTRY
};

IL_EXPORT OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *name)
{
    if (!name)
        return NULL;
    OSMESAproc gl = (OSMESAproc)proc_lookup_gl(name); /* already void (*)(void) */
    if (gl)
        return gl;
    return (OSMESAproc)proc_lookup(osmesa_procs, sizeof osmesa_procs / sizeof osmesa_procs[0], name);
}
