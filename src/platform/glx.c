/* glx.c: GLX 1.4 on the client side, over Xlib, for libGL.so.1.
 *
 * The X server needs no GLX extension: ilumina renders into memory of its
 * own and shows it with XPutImage (or XShmPutImage where the server offers
 * MIT-SHM and shares our memory). Everything GLX knows lives here:
 *
 *   config    one framebuffer configuration: an X visual (TrueColor, 24 or
 *             32 bits deep, 8 bits a channel, 32 bits a pixel) with single
 *             or double buffering and with or without depth, stencil and
 *             accumulation buffers.
 *             A GLXFBConfig points at one; a visual used through the GLX
 *             1.0 calls means the config glXChooseVisual last chose for it.
 *   surface   the ancillary buffers of one drawable: a window, a GLX
 *             pixmap or a pbuffer. Its colour buffer is the one GL draws
 *             into (the back buffer of a double-buffered window, the front
 *             of a single-buffered one); its XImage wraps that memory.
 *   context   an ilumina GL context plus the surface it draws to.
 *
 * Presentation: glXSwapBuffers shows a double-buffered window's back
 * buffer; glFlush, glFinish and glXWaitGL show a single-buffered window,
 * pixmap's front. GLX errors are protocol errors, and ilumina sends the
 * server no GLX request, so failures are reported the GLX 1.0 way, by
 * return value (NULL, False or a GLX_BAD_* code). The one exception is
 * glXCreateContextAttribsARB, whose callers probe versions and read the
 * X error it raises: see glx_error below. */
#include "state/context.h"

#include "api/api.h"
#include "api/texture.h"
#include "api/version.h"
#include "entry/procs.h"
#include "explain/explain.h"
#include "platform/glcontext.h"

#include <X11/Xlib.h>
#include <X11/Xlibint.h> /* XESetCloseDisplay: forget a display as it closes */
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#define GLX_GLXEXT_PROTOTYPES 1
#include <GL/glx.h>
#include <GL/glxext.h>
#include <GL/glxproto.h> /* the GLX error numbers and minor opcodes */

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ipc.h>
#include <sys/shm.h>

static const char glx_vendor[] = "ilumina";
static const char glx_version[] = "1.4";
static const char glx_extensions[] =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address "
    "GLX_EXT_swap_control GLX_MESA_swap_control ";

/* ------------------------------------------------------------------ */
/* Configs                                                              */

struct __GLXFBConfigRec {
    int id;                 /* GLX_FBCONFIG_ID, 1-based within the display */
    int screen;
    VisualID visualid;
    int visual_depth;       /* 24 or 32 */
    int doublebuffer;
    int depth_bits, stencil_bits, accum_bits;
};

enum surface_kind { SURF_WINDOW, SURF_PIXMAP, SURF_PBUFFER };

struct glx_surface {
    struct glx_surface *next;
    struct glx_display *display;
    XID id;                 /* what the program names it by: the X window or
                               pixmap itself, or for a pbuffer a 1 x 1
                               pixmap made to reserve the XID */
    Drawable target;        /* the X window or pixmap shown; None for a pbuffer */
    enum surface_kind kind;
    int implicit;           /* made by glXMakeCurrent for a plain window */
    int destroyed;          /* glXDestroy* while bound: freed when unbound */
    int bound;              /* contexts whose drawable this is */
    const struct __GLXFBConfigRec *config;
    int width, height;
    uint8_t *front;         /* BGRA, rows top-down: the XImage's data */
    uint8_t *back;          /* the same, double-buffered configs only */
    void *depth;
    uint8_t *stencil;
    XImage *image;
    XShmSegmentInfo shm;    /* shm.shmaddr != NULL: image is a shared one */
    GC gc;
    int swap_interval;
    unsigned long event_mask;   /* glXSelectEvent: stored, no events come */
    int preserved, largest;     /* pbuffer attributes */
};

struct glx_display {
    struct glx_display *next;
    Display *dpy;
    int nscreens;
    struct __GLXFBConfigRec **configs;  /* per screen */
    int *nconfigs;
    /* glXChooseVisual's choice for each visual: the GLX 1.0 calls that take
     * an XVisualInfo mean this config */
    struct chosen { VisualID visualid; const struct __GLXFBConfigRec *config; } *chosen;
    int nchosen;
    struct glx_surface *surfaces;
    int shm;                /* MIT-SHM works on this connection */
    /* what glXQueryExtension reports and the X errors of glx_error carry:
     * the server's GLX extension's codes where it has one */
    int glx_opcode, glx_event_base, glx_error_base;
};

struct __GLXcontextRec {
    struct il_context gl;   /* first */
    struct glx_display *display;
    const struct __GLXFBConfigRec *config;
    struct glx_surface *draw;
    GLXDrawable draw_id, read_id;
    int current;            /* current in some thread */
    int destroyed;          /* glXDestroyContext while current */
};

static pthread_mutex_t glx_lock = PTHREAD_MUTEX_INITIALIZER;
static struct glx_display *displays;
static _Thread_local struct __GLXcontextRec *current;

static void surface_free(struct glx_surface *s);
static void release_current(void);

/* ------------------------------------------------------------------ */
/* Displays                                                            */

static int close_display(Display *dpy, XExtCodes *codes)
{
    (void)codes;
    /* a context still current here would draw into freed buffers: this
     * thread's lets go (contexts themselves are the program's to destroy) */
    if (current && current->display->dpy == dpy)
        release_current();
    pthread_mutex_lock(&glx_lock);
    for (struct glx_display **p = &displays; *p; p = &(*p)->next) {
        struct glx_display *d = *p;
        if (d->dpy != dpy)
            continue;
        *p = d->next;
        while (d->surfaces) {
            struct glx_surface *s = d->surfaces;
            d->surfaces = s->next;
            surface_free(s);
        }
        for (int i = 0; i < d->nscreens; i++)
            free(d->configs[i]);
        free(d->configs);
        free(d->nconfigs);
        free(d->chosen);
        free(d);
        break;
    }
    pthread_mutex_unlock(&glx_lock);
    return 0;
}

static int bpp_of_depth(Display *dpy, int depth)
{
    int n = 0, bpp = 0;
    XPixmapFormatValues *f = XListPixmapFormats(dpy, &n);
    for (int i = 0; i < n; i++)
        if (f[i].depth == depth)
            bpp = f[i].bits_per_pixel;
    XFree(f);
    return bpp;
}

/* The configs of one screen: every TrueColor visual ilumina can write
 * directly (8 bits a channel in a 32-bit pixel, red high).
 *
 * A config is one of four kinds: double- or single-buffered, with depth 24,
 * stencil 8 and accumulation 16, or with none. As on a server's own GLX,
 * each visual is one config: the visual's GLX 1.0 attributes
 * (glXGetConfig) and the config glXGetVisualFromFBConfig names it for are
 * the same, so a program that picks a visual by its attributes and then
 * looks for "the" config of that visual (SFML does: the first config of
 * glXChooseFBConfig's list with that visual, and single-buffered configs
 * sort first) gets the one it asked for. A server with the GLX extension
 * made a visual for each of its own configs, so there are plenty: the
 * visuals of each depth take the four kinds in turn, the default visual
 * first, double-buffered with depth. A server
 * without GLX may have fewer than four visuals of a depth; each of those
 * is then all four configs, and the GLX 1.0 calls mean the double-buffered
 * one with depth unless glXChooseVisual or glXCreateWindow chose another
 * (config_of_visual). */
static int usable_visual(const XVisualInfo *v, int depth, int bpp24, int bpp32)
{
    return v->depth == depth && (depth == 24 ? bpp24 : bpp32) == 32 && v->red_mask == 0xff0000 &&
           v->green_mask == 0xff00 && v->blue_mask == 0xff && v->bits_per_rgb >= 8;
}

static void make_configs(struct glx_display *d, int screen)
{
    XVisualInfo tmpl = { .screen = screen, .class = TrueColor };
    int n = 0;
    XVisualInfo *v = XGetVisualInfo(d->dpy, VisualScreenMask | VisualClassMask, &tmpl, &n);
    d->configs[screen] = calloc((size_t)(n > 0 ? n : 1) * 4, sizeof **d->configs);
    d->nconfigs[screen] = 0;
    if (!d->configs[screen]) {
        XFree(v);
        return;
    }
    int bpp24 = bpp_of_depth(d->dpy, 24), bpp32 = bpp_of_depth(d->dpy, 32);
    Visual *def = DefaultVisual(d->dpy, screen);
    for (int pass = 0; pass < 2; pass++) { /* depth-24 visuals first */
        int depth = pass ? 32 : 24, usable = 0, j = 0;
        for (int i = 0; i < n; i++)
            if (usable_visual(&v[i], depth, bpp24, bpp32)) {
                usable++;
                j += v[i].visual == def; /* the default visual takes kind 0, the others 1, 2, 3, 0, ... */
            }
        for (int i = 0; i < n; i++) {
            if (!usable_visual(&v[i], depth, bpp24, bpp32))
                continue;
            /* kind k: bit 0 single-buffered, bit 1 no depth, stencil or accumulation */
            int first = usable < 4 ? 0 : v[i].visual == def ? 0 : j++ % 4, last = usable < 4 ? 3 : first;
            for (int k = first; k <= last; k++) {
                struct __GLXFBConfigRec *c = &d->configs[screen][d->nconfigs[screen]++];
                c->screen = screen;
                c->visualid = v[i].visualid;
                c->visual_depth = depth;
                c->doublebuffer = !(k & 1);
                c->depth_bits = k & 2 ? 0 : 24;
                c->stencil_bits = k & 2 ? 0 : 8;
                c->accum_bits = k & 2 ? 0 : 16; /* per channel */
            }
        }
    }
    XFree(v);
}

/* XShmAttach fails on a remote server with an X error, which a handler
 * traps. Xlib's handler is the process's, so attaching is one thread at a
 * time (an unrelated error another thread meets then is trapped too). */
static pthread_mutex_t shm_lock = PTHREAD_MUTEX_INITIALIZER;
static int shm_error;
static int trap_error(Display *dpy, XErrorEvent *e) { (void)dpy; (void)e; shm_error = 1; return 0; }

static struct glx_display *display_of(Display *dpy)
{
    if (!dpy)
        return NULL;
    pthread_mutex_lock(&glx_lock);
    struct glx_display *d;
    for (d = displays; d; d = d->next)
        if (d->dpy == dpy)
            break;
    if (!d && (d = calloc(1, sizeof *d))) {
        d->dpy = dpy;
        d->nscreens = ScreenCount(dpy);
        d->configs = calloc((size_t)d->nscreens, sizeof *d->configs);
        d->nconfigs = calloc((size_t)d->nscreens, sizeof *d->nconfigs);
        XExtCodes *codes = XAddExtension(dpy);
        if (!d->configs || !d->nconfigs || !codes) {
            free(d->configs);
            free(d->nconfigs);
            free(d);
            d = NULL;
        } else {
            XESetCloseDisplay(dpy, codes->extension, close_display);
            int id = 1;
            for (int s = 0; s < d->nscreens; s++) {
                make_configs(d, s);
                for (int i = 0; i < d->nconfigs[s]; i++)
                    d->configs[s][i].id = id++;
            }
            d->shm = XShmQueryExtension(dpy) && ImageByteOrder(dpy) == LSBFirst &&
                     !getenv("ILUMINA_NO_SHM");
            /* A server without GLX assigned GLX no codes: its errors then
             * take the top 14 of the 8-bit error codes, which servers
             * (numbering extensions' errors upwards from 128) reach last,
             * and no request (major opcode 0, which names none). */
            if (!XQueryExtension(dpy, GLX_EXTENSION_NAME, &d->glx_opcode, &d->glx_event_base,
                                 &d->glx_error_base)) {
                d->glx_opcode = d->glx_event_base = 0;
                d->glx_error_base = 256 - __GLX_NUMBER_ERRORS;
            }
            d->next = displays;
            displays = d;
        }
    }
    pthread_mutex_unlock(&glx_lock);
    return d;
}

static const struct __GLXFBConfigRec *config_by_id(struct glx_display *d, int id)
{
    for (int s = 0; s < d->nscreens; s++)
        for (int i = 0; i < d->nconfigs[s]; i++)
            if (d->configs[s][i].id == id)
                return &d->configs[s][i];
    return NULL;
}

static int is_config(struct glx_display *d, GLXFBConfig c)
{
    for (int s = 0; s < d->nscreens; s++)
        if (d->nconfigs[s] && c >= d->configs[s] && c < d->configs[s] + d->nconfigs[s])
            return 1;
    return 0;
}

/* The config the GLX 1.0 calls mean for a visual: glXChooseVisual's last
 * choice, else the visual's double-buffered config with depth and stencil. */
static const struct __GLXFBConfigRec *config_of_visual(struct glx_display *d, VisualID id)
{
    const struct __GLXFBConfigRec *c = NULL;
    pthread_mutex_lock(&glx_lock);
    for (int i = 0; i < d->nchosen; i++)
        if (d->chosen[i].visualid == id)
            c = d->chosen[i].config;
    pthread_mutex_unlock(&glx_lock);
    for (int s = 0; !c && s < d->nscreens; s++)
        for (int i = 0; i < d->nconfigs[s]; i++)
            if (d->configs[s][i].visualid == id) {
                c = &d->configs[s][i];
                break;
            }
    return c;
}

static void remember_choice(struct glx_display *d, const struct __GLXFBConfigRec *c)
{
    pthread_mutex_lock(&glx_lock);
    int i;
    for (i = 0; i < d->nchosen; i++)
        if (d->chosen[i].visualid == c->visualid)
            break;
    if (i == d->nchosen) {
        struct chosen *n = realloc(d->chosen, (size_t)(d->nchosen + 1) * sizeof *n);
        if (n) {
            d->chosen = n;
            d->nchosen++;
        } else {
            i = -1;
        }
    }
    if (i >= 0) {
        d->chosen[i].visualid = c->visualid;
        d->chosen[i].config = c;
    }
    pthread_mutex_unlock(&glx_lock);
}

/* A config's value for a GLX attribute; 0 if the attribute is unknown. */
static int config_attrib(const struct __GLXFBConfigRec *c, int attrib, int *value)
{
    int v;
    switch (attrib) {
    case GLX_USE_GL: v = True; break;
    case GLX_BUFFER_SIZE: v = c->visual_depth; break;
    case GLX_LEVEL: v = 0; break;
    case GLX_RGBA: v = True; break;
    case GLX_DOUBLEBUFFER: v = c->doublebuffer; break;
    case GLX_STEREO: v = False; break;
    case GLX_AUX_BUFFERS: v = 0; break;
    case GLX_RED_SIZE: case GLX_GREEN_SIZE: case GLX_BLUE_SIZE: v = 8; break;
    case GLX_ALPHA_SIZE: v = 8; break; /* ilumina's buffers keep alpha in every config */
    case GLX_DEPTH_SIZE: v = c->depth_bits; break;
    case GLX_STENCIL_SIZE: v = c->stencil_bits; break;
    case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE: case GLX_ACCUM_ALPHA_SIZE: v = c->accum_bits; break;
    case GLX_CONFIG_CAVEAT: v = GLX_NONE; break;
    case GLX_X_VISUAL_TYPE: v = GLX_TRUE_COLOR; break;
    case GLX_TRANSPARENT_TYPE: v = GLX_NONE; break;
    case GLX_TRANSPARENT_INDEX_VALUE: case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE: case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: v = 0; break;
    case GLX_SAMPLE_BUFFERS: case GLX_SAMPLES: v = 0; break;
    case GLX_VISUAL_ID: v = (int)c->visualid; break;
    case GLX_DRAWABLE_TYPE: v = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT; break;
    case GLX_RENDER_TYPE: v = GLX_RGBA_BIT; break;
    case GLX_X_RENDERABLE: v = True; break;
    case GLX_FBCONFIG_ID: v = c->id; break;
    case GLX_MAX_PBUFFER_WIDTH: case GLX_MAX_PBUFFER_HEIGHT: v = IL_MAX_VIEWPORT_DIM; break;
    case GLX_MAX_PBUFFER_PIXELS: v = IL_MAX_VIEWPORT_DIM * IL_MAX_VIEWPORT_DIM; break;
    case GLX_SCREEN: v = c->screen; break;
    default: return 0;
    }
    *value = v;
    return 1;
}

/* glXChooseVisual's and glXChooseFBConfig's matching (GLX 1.4, 3.3.3):
 * requests are minimums, exact values, or masks that must all be set. */
enum rule { MINIMUM, EXACT, MASK, IGNORE };

static enum rule rule_of(int attrib)
{
    switch (attrib) {
    case GLX_BUFFER_SIZE: case GLX_AUX_BUFFERS: case GLX_RED_SIZE: case GLX_GREEN_SIZE:
    case GLX_BLUE_SIZE: case GLX_ALPHA_SIZE: case GLX_DEPTH_SIZE: case GLX_STENCIL_SIZE:
    case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE: case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE: case GLX_SAMPLE_BUFFERS: case GLX_SAMPLES:
        return MINIMUM;
    case GLX_DRAWABLE_TYPE: case GLX_RENDER_TYPE:
        return MASK;
    case GLX_TRANSPARENT_INDEX_VALUE: case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE: case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: case GLX_MAX_PBUFFER_WIDTH:
    case GLX_MAX_PBUFFER_HEIGHT: case GLX_MAX_PBUFFER_PIXELS:
        return IGNORE;
    default:
        return EXACT;
    }
}

struct request { int attrib, value; };

/* Set attrib in a request list of at most max entries: a later mention
 * replaces an earlier one (and the defaults). 0 if the list is full. */
static int put(struct request *r, int *n, int max, int attrib, int value)
{
    for (int i = 0; i < *n; i++)
        if (r[i].attrib == attrib) {
            r[i].value = value;
            return 1;
        }
    if (*n == max)
        return 0;
    r[(*n)++] = (struct request){ attrib, value };
    return 1;
}

static int matches(const struct __GLXFBConfigRec *c, const struct request *r, int n)
{
    for (int i = 0; i < n; i++) {
        int have;
        if (r[i].value == (int)GLX_DONT_CARE && r[i].attrib != GLX_LEVEL)
            continue;
        if (!config_attrib(c, r[i].attrib, &have))
            return 0;
        switch (rule_of(r[i].attrib)) {
        case MINIMUM: if (have < r[i].value) return 0; break;
        case EXACT: if (have != r[i].value) return 0; break;
        case MASK: if ((have & r[i].value) != r[i].value) return 0; break;
        case IGNORE: break;
        }
    }
    return 1;
}

/* The sort of 3.3.3, over what differs between ilumina's configs (their
 * colour bits do not: 8 for each of R, G, B and A): a shallower visual first
 * (GLX_BUFFER_SIZE, smaller), single buffering first when it was not asked
 * for, then more depth, fewer stencil bits, and the config id. */
static int compare_configs(const void *pa, const void *pb)
{
    const struct __GLXFBConfigRec *a = *(const struct __GLXFBConfigRec *const *)pa;
    const struct __GLXFBConfigRec *b = *(const struct __GLXFBConfigRec *const *)pb;
    if (a->visual_depth != b->visual_depth)
        return a->visual_depth - b->visual_depth;
    if (a->doublebuffer != b->doublebuffer)
        return a->doublebuffer - b->doublebuffer;
    if (a->depth_bits != b->depth_bits)
        return b->depth_bits - a->depth_bits;
    if (a->stencil_bits != b->stencil_bits)
        return a->stencil_bits - b->stencil_bits;
    return a->id - b->id;
}

/* The configs of screen that satisfy the requests, best first. */
static GLXFBConfig *choose(struct glx_display *d, int screen, const struct request *r, int nr, int *count)
{
    *count = 0;
    if (screen < 0 || screen >= d->nscreens || d->nconfigs[screen] == 0)
        return NULL;
    for (int i = 0; i < nr; i++)
        if (r[i].attrib == GLX_FBCONFIG_ID && r[i].value != (int)GLX_DONT_CARE) {
            /* "all other attributes are ignored" */
            const struct __GLXFBConfigRec *c = config_by_id(d, r[i].value);
            if (!c || c->screen != screen)
                return NULL;
            GLXFBConfig *one = malloc(sizeof *one);
            if (one) {
                one[0] = (GLXFBConfig)c;
                *count = 1;
            }
            return one;
        }
    GLXFBConfig *list = malloc((size_t)d->nconfigs[screen] * sizeof *list);
    if (!list)
        return NULL;
    int n = 0;
    for (int i = 0; i < d->nconfigs[screen]; i++)
        if (matches(&d->configs[screen][i], r, nr))
            list[n++] = &d->configs[screen][i];
    if (n == 0) {
        free(list);
        return NULL;
    }
    qsort(list, (size_t)n, sizeof *list, compare_configs);
    *count = n;
    return list;
}

/* ------------------------------------------------------------------ */
/* Surfaces                                                            */

static void surface_release_buffers(struct glx_surface *s)
{
    Display *dpy = s->display->dpy;
    if (s->image) {
        if (s->shm.shmaddr) {
            XShmDetach(dpy, &s->shm);
            XSync(dpy, False);
            shmdt(s->shm.shmaddr);
            s->shm.shmaddr = NULL;
        } else {
            free(s->image->data);
        }
        s->image->data = NULL;
        XDestroyImage(s->image);
        s->image = NULL;
    } else {
        free(s->front);
    }
    s->front = NULL;
    free(s->back);
    s->back = NULL;
    free(s->depth);
    free(s->stencil);
    s->depth = NULL;
    s->stencil = NULL;
}

static void surface_free(struct glx_surface *s)
{
    surface_release_buffers(s);
    if (s->gc)
        XFreeGC(s->display->dpy, s->gc);
    if (s->kind == SURF_PBUFFER)
        XFreePixmap(s->display->dpy, s->id);
    free(s);
}

static Visual *visual_of(Display *dpy, const struct __GLXFBConfigRec *c)
{
    XVisualInfo tmpl = { .visualid = c->visualid, .screen = c->screen };
    int n = 0;
    XVisualInfo *v = XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &tmpl, &n);
    Visual *vis = n > 0 ? v[0].visual : NULL;
    XFree(v);
    return vis;
}

/* A shared-memory image of w x h, or NULL (the server refuses, or is remote). */
static XImage *shm_image(struct glx_surface *s, Visual *vis, int w, int h)
{
    Display *dpy = s->display->dpy;
    XImage *img = XShmCreateImage(dpy, vis, (unsigned)s->config->visual_depth, ZPixmap, NULL,
                                  &s->shm, (unsigned)w, (unsigned)h);
    if (!img)
        return NULL;
    if (img->bits_per_pixel != 32 || img->bytes_per_line != w * 4) {
        XDestroyImage(img);
        return NULL;
    }
    s->shm.shmid = shmget(IPC_PRIVATE, (size_t)w * (size_t)h * 4, IPC_CREAT | 0600);
    if (s->shm.shmid < 0) {
        XDestroyImage(img);
        return NULL;
    }
    s->shm.shmaddr = img->data = shmat(s->shm.shmid, NULL, 0);
    s->shm.readOnly = False;
    if (s->shm.shmaddr == (void *)-1) {
        shmctl(s->shm.shmid, IPC_RMID, NULL);
        s->shm.shmaddr = img->data = NULL;
        XDestroyImage(img);
        return NULL;
    }
    XSync(dpy, False);
    pthread_mutex_lock(&shm_lock);
    shm_error = 0;
    int (*old)(Display *, XErrorEvent *) = XSetErrorHandler(trap_error);
    Status ok = XShmAttach(dpy, &s->shm);
    XSync(dpy, False);
    XSetErrorHandler(old);
    int failed = !ok || shm_error;
    pthread_mutex_unlock(&shm_lock);
    shmctl(s->shm.shmid, IPC_RMID, NULL); /* goes when both sides detach */
    if (failed) {
        shmdt(s->shm.shmaddr);
        s->shm.shmaddr = img->data = NULL;
        XDestroyImage(img);
        s->display->shm = 0; /* a remote server: do not try again */
        return NULL;
    }
    memset(img->data, 0, (size_t)w * (size_t)h * 4);
    return img;
}

/* (Re)allocate the buffers for w x h; 0 on failure (the old ones stay). */
static int surface_resize(struct glx_surface *s, int w, int h)
{
    if (w < 1) w = 1;
    if (h < 1) h = 1;
    if (w > IL_MAX_VIEWPORT_DIM) w = IL_MAX_VIEWPORT_DIM;
    if (h > IL_MAX_VIEWPORT_DIM) h = IL_MAX_VIEWPORT_DIM;
    if (s->front && s->width == w && s->height == h)
        return 1;
    Display *dpy = s->display->dpy;
    surface_release_buffers(s);
    size_t n = (size_t)w * (size_t)h;
    Visual *vis = s->target ? visual_of(dpy, s->config) : NULL;
    if (vis && s->display->shm && (s->image = shm_image(s, vis, w, h)) != NULL) {
        s->front = (uint8_t *)s->image->data;
    } else {
        s->front = calloc(n, 4);
        if (s->front && vis) {
            s->image = XCreateImage(dpy, vis, (unsigned)s->config->visual_depth, ZPixmap, 0,
                                    (char *)s->front, (unsigned)w, (unsigned)h, 32, w * 4);
            if (!s->image || s->image->bits_per_pixel != 32) {
                if (s->image) {
                    s->image->data = NULL;
                    XDestroyImage(s->image);
                    s->image = NULL;
                }
                free(s->front);
                s->front = NULL;
            }
        }
    }
    if (s->image)
        s->image->byte_order = LSBFirst; /* our bytes are B, G, R, A; Xlib swaps if needed */
    if (s->config->doublebuffer)
        s->back = calloc(n, 4);
    if (s->config->depth_bits)
        s->depth = calloc(n, 4);
    if (s->config->stencil_bits)
        s->stencil = calloc(n, 1);
    if (!s->front || (s->config->doublebuffer && !s->back) || (s->config->depth_bits && !s->depth) ||
        (s->config->stencil_bits && !s->stencil)) {
        surface_release_buffers(s);
        s->width = s->height = 0;
        return 0;
    }
    s->width = w;
    s->height = h;
    return 1;
}

static int drawable_size(Display *dpy, Drawable d, int *w, int *h)
{
    Window root;
    int x, y;
    unsigned width, height, border, depth;
    if (!XGetGeometry(dpy, d, &root, &x, &y, &width, &height, &border, &depth))
        return 0;
    *w = (int)width;
    *h = (int)height;
    return 1;
}

static struct glx_surface *surface_find(struct glx_display *d, XID id)
{
    struct glx_surface *s;
    pthread_mutex_lock(&glx_lock);
    for (s = d->surfaces; s; s = s->next)
        if (s->id == id && !s->destroyed)
            break;
    pthread_mutex_unlock(&glx_lock);
    return s;
}

static struct glx_surface *surface_new(struct glx_display *d, XID id, Drawable target,
                                       enum surface_kind kind, const struct __GLXFBConfigRec *c,
                                       int w, int h)
{
    struct glx_surface *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->display = d;
    s->id = id;
    s->target = target;
    s->kind = kind;
    s->config = c;
    s->swap_interval = 1;
    if (target)
        s->gc = XCreateGC(d->dpy, target, 0, NULL);
    if ((target && !s->gc) || !surface_resize(s, w, h)) {
        if (s->gc)
            XFreeGC(d->dpy, s->gc);
        free(s);
        return NULL;
    }
    pthread_mutex_lock(&glx_lock);
    s->next = d->surfaces;
    d->surfaces = s;
    pthread_mutex_unlock(&glx_lock);
    return s;
}

static void surface_unlink_free(struct glx_surface *s)
{
    pthread_mutex_lock(&glx_lock);
    for (struct glx_surface **p = &s->display->surfaces; *p; p = &(*p)->next)
        if (*p == s) {
            *p = s->next;
            break;
        }
    pthread_mutex_unlock(&glx_lock);
    surface_free(s);
}

/* glXDestroy*: now, or when the last context lets go of it */
static void surface_destroy(struct glx_surface *s)
{
    if (s->bound)
        s->destroyed = 1;
    else
        surface_unlink_free(s);
}

static void surface_unbind(struct glx_surface *s)
{
    if (s && --s->bound == 0 && s->destroyed)
        surface_unlink_free(s);
}

/* Show the colour buffer in the X drawable. */
static void present(struct glx_surface *s, int sync)
{
    Display *dpy = s->display->dpy;
    if (!s->image || !s->target)
        return;
    if (s->shm.shmaddr) {
        XShmPutImage(dpy, s->target, s->gc, s->image, 0, 0, 0, 0,
                     (unsigned)s->width, (unsigned)s->height, False);
        XSync(dpy, False); /* the server reads our memory: wait before drawing on */
    } else {
        XPutImage(dpy, s->target, s->gc, s->image, 0, 0, 0, 0,
                  (unsigned)s->width, (unsigned)s->height);
        if (sync)
            XSync(dpy, False);
        else
            XFlush(dpy);
    }
}

/* ------------------------------------------------------------------ */
/* Binding a context to a surface                                       */

static void bind_framebuffer(struct __GLXcontextRec *c)
{
    struct il_framebuffer *fb = &c->gl.winsys_fb;
    struct glx_surface *s = c->draw;
    /* every plane but the accumulation buffer is the surface's */
    void *data[] = { s->front, s->back, s->depth, s->stencil };
    struct il_plane *plane[] = { &fb->color[IL_FB_FRONT], &fb->color[IL_FB_BACK], &fb->depth, &fb->stencil };
    int bits[] = { 0, 0, s->config->depth_bits, s->config->stencil_bits };
    for (int k = 0; k < 4; k++) {
        plane[k]->data = data[k];
        plane[k]->format = IL_FMT_BGRA8; /* read for the colour planes only */
        plane[k]->width = plane[k]->row_length = s->width;
        plane[k]->height = s->height;
        plane[k]->y_up = k >= 2; /* X rows go down; depth and stencil rows up */
        plane[k]->bits = bits[k];
    }
    fb->width = s->width;
    fb->height = s->height;
    fb->accum.bits = s->config->accum_bits; /* the buffer itself is the context's */
    framebuffer_select(&c->gl);
}

/* A window may have changed size: follow it. */
static void follow_window_size(struct __GLXcontextRec *c)
{
    struct glx_surface *s = c->draw;
    int w, h;
    if (!s || s->kind != SURF_WINDOW || !drawable_size(s->display->dpy, s->target, &w, &h))
        return;
    if ((w != s->width || h != s->height) && surface_resize(s, w, h))
        bind_framebuffer(c);
}

static void winsys_flush(struct il_context *gl, int finish)
{
    struct __GLXcontextRec *c = (struct __GLXcontextRec *)gl;
    const struct il_planes *fb = &gl->draw_planes;
    void *front = gl->winsys_fb.color[IL_FB_FRONT].data;
    if (c->draw && (fb->color == front || fb->color_also == front))
        present(c->draw, finish); /* the front buffer was drawn to */
}

static void winsys_viewport(struct il_context *gl)
{
    follow_window_size((struct __GLXcontextRec *)gl);
}

static const struct il_winsys glx_winsys = { winsys_flush, winsys_viewport };

static void context_free(struct __GLXcontextRec *c)
{
    gl_context_teardown(&c->gl);
    free(c);
}

/* The calling thread lets its context go. Destroyed on this thread while
 * current, it is freed here; destroyed on another, letting it go hands it
 * to the free_later that thread left (il_set_current), so nothing of it
 * is touched after that. */
static void release_current(void)
{
    struct __GLXcontextRec *c = current;
    if (!c)
        return;
    if (c->gl.tris_pending) /* drawn while its surface is still bound */
        raster_flush(&c->gl);
    current = NULL;
    c->current = 0;
    surface_unbind(c->draw);
    c->draw = NULL;
    c->draw_id = c->read_id = None;
    int destroyed_here = c->destroyed;
    il_set_current(NULL); /* the last use of c, unless destroyed here */
    if (destroyed_here)
        context_free(c);
}

/* The surface for a drawable: one glXCreate* made, or a plain window's,
 * made on first use with the context's config. */
static struct glx_surface *surface_for(struct glx_display *d, GLXDrawable id,
                                       const struct __GLXFBConfigRec *config)
{
    struct glx_surface *s = surface_find(d, id);
    if (s)
        return s;
    XWindowAttributes wa;
    if (!XGetWindowAttributes(d->dpy, id, &wa) || XVisualIDFromVisual(wa.visual) != config->visualid)
        return NULL;
    s = surface_new(d, id, id, SURF_WINDOW, config, wa.width, wa.height);
    if (s)
        s->implicit = 1;
    return s;
}

static Bool make_current(Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx)
{
    if (current && current->gl.tris_pending) /* before any surface is resized or let go */
        raster_flush(&current->gl);
    if (!ctx) {
        if (draw != None || read != None)
            return False; /* BadMatch */
        release_current();
        return True;
    }
    struct glx_display *d = display_of(dpy);
    if (!d || draw == None || read != draw || ctx->destroyed)
        return False; /* a separate read drawable is not provided */
    if (!il_claim(&ctx->gl))
        return False; /* current on another thread (BadAccess) */
    struct glx_surface *s = surface_for(d, draw, ctx->config);
    int w, h;
    if (!s || s->config->visualid != ctx->config->visualid ||
        (s->kind == SURF_WINDOW && drawable_size(dpy, s->target, &w, &h) && !surface_resize(s, w, h))) {
        il_unclaim(&ctx->gl);
        return False;
    }
    s->bound++;
    if (current != ctx)
        release_current();
    else
        surface_unbind(ctx->draw);
    ctx->draw = s;
    ctx->draw_id = draw;
    ctx->read_id = read;
    ctx->current = 1;
    ctx->gl.winsys = &glx_winsys;
    bind_framebuffer(ctx);
    if (!ctx->gl.ever_current) { /* 2.11.1, 4.1.2: initialised to the window */
        struct il_state *st = &ctx->gl.s;
        st->viewport.x = st->viewport.y = 0;
        st->viewport.width = s->width;
        st->viewport.height = s->height;
        st->scissor.x = st->scissor.y = 0;
        st->scissor.width = s->width;
        st->scissor.height = s->height;
        ctx->gl.ever_current = GL_TRUE;
    }
    current = ctx;
    il_set_current(&ctx->gl);
    return True;
}

/* ------------------------------------------------------------------ */
/* GLX 1.0 - 1.2                                                        */

IL_EXPORT Bool glXQueryExtension(Display *dpy, int *errorBase, int *eventBase)
{
    struct glx_display *d = display_of(dpy);
    if (!d)
        return False;
    if (errorBase) *errorBase = d->glx_error_base;
    if (eventBase) *eventBase = d->glx_event_base;
    return True;
}

IL_EXPORT Bool glXQueryVersion(Display *dpy, int *major, int *minor)
{
    if (!display_of(dpy))
        return False;
    if (major) *major = 1;
    if (minor) *minor = 4;
    return True;
}

IL_EXPORT const char *glXGetClientString(Display *dpy, int name)
{
    (void)dpy;
    switch (name) {
    case GLX_VENDOR: return glx_vendor;
    case GLX_VERSION: return glx_version;
    case GLX_EXTENSIONS: return glx_extensions;
    default: return NULL;
    }
}

IL_EXPORT const char *glXQueryServerString(Display *dpy, int screen, int name)
{
    if (!display_of(dpy) || screen < 0 || screen >= ScreenCount(dpy))
        return NULL;
    return glXGetClientString(dpy, name);
}

IL_EXPORT const char *glXQueryExtensionsString(Display *dpy, int screen)
{
    return glXQueryServerString(dpy, screen, GLX_EXTENSIONS);
}

/* glXChooseVisual's list: booleans stand alone, the rest take a value. */
IL_EXPORT XVisualInfo *glXChooseVisual(Display *dpy, int screen, int *attribList)
{
    struct glx_display *d = display_of(dpy);
    if (!d)
        return NULL;
    struct request r[64];
    int n = 0, rgba = 0, ok = 1;
    put(r, &n, 64, GLX_DOUBLEBUFFER, False); /* booleans default to False */
    put(r, &n, 64, GLX_STEREO, False);
    for (int i = 0; ok && attribList && attribList[i] != None; i++) {
        int a = attribList[i];
        switch (a) {
        case GLX_USE_GL: break;
        case GLX_RGBA: rgba = 1; break;
        case GLX_DOUBLEBUFFER: case GLX_STEREO: ok = put(r, &n, 64, a, True); break;
        case GLX_LEVEL: case GLX_BUFFER_SIZE: case GLX_AUX_BUFFERS: case GLX_RED_SIZE:
        case GLX_GREEN_SIZE: case GLX_BLUE_SIZE: case GLX_ALPHA_SIZE: case GLX_DEPTH_SIZE:
        case GLX_STENCIL_SIZE: case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE:
        case GLX_ACCUM_BLUE_SIZE: case GLX_ACCUM_ALPHA_SIZE: case GLX_SAMPLE_BUFFERS:
        case GLX_SAMPLES: case GLX_X_VISUAL_TYPE: case GLX_VISUAL_ID: case GLX_CONFIG_CAVEAT:
        case GLX_TRANSPARENT_TYPE:
            ok = put(r, &n, 64, a, attribList[++i]);
            break;
        case GLX_TRANSPARENT_INDEX_VALUE: case GLX_TRANSPARENT_RED_VALUE:
        case GLX_TRANSPARENT_GREEN_VALUE: case GLX_TRANSPARENT_BLUE_VALUE:
        case GLX_TRANSPARENT_ALPHA_VALUE:
            ++i;
            break;
        default:
            return NULL; /* GLX_BAD_ATTRIBUTE */
        }
    }
    if (!ok || !rgba)
        return NULL; /* too long; or colour index, and ilumina is RGBA only */
    int count;
    GLXFBConfig *list = choose(d, screen, r, n, &count);
    if (!list)
        return NULL;
    const struct __GLXFBConfigRec *c = list[0];
    free(list);
    remember_choice(d, c);
    XVisualInfo tmpl = { .visualid = c->visualid, .screen = c->screen };
    int nv;
    return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &tmpl, &nv);
}

IL_EXPORT int glXGetConfig(Display *dpy, XVisualInfo *vis, int attrib, int *value)
{
    struct glx_display *d = display_of(dpy);
    if (!d)
        return GLX_NO_EXTENSION;
    if (!vis || vis->screen < 0 || vis->screen >= d->nscreens)
        return GLX_BAD_SCREEN;
    const struct __GLXFBConfigRec *c = config_of_visual(d, vis->visualid);
    if (!c) {
        if (attrib == GLX_USE_GL) {
            *value = False;
            return Success;
        }
        return GLX_BAD_VISUAL;
    }
    switch (attrib) { /* the GLX 1.0 attributes; the rest are FBConfig ones */
    case GLX_USE_GL: case GLX_BUFFER_SIZE: case GLX_LEVEL: case GLX_RGBA:
    case GLX_DOUBLEBUFFER: case GLX_STEREO: case GLX_AUX_BUFFERS: case GLX_RED_SIZE:
    case GLX_GREEN_SIZE: case GLX_BLUE_SIZE: case GLX_ALPHA_SIZE: case GLX_DEPTH_SIZE:
    case GLX_STENCIL_SIZE: case GLX_ACCUM_RED_SIZE: case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE: case GLX_ACCUM_ALPHA_SIZE: case GLX_SAMPLE_BUFFERS:
    case GLX_SAMPLES: case GLX_X_VISUAL_TYPE: case GLX_CONFIG_CAVEAT:
    case GLX_TRANSPARENT_TYPE: case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE: case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE: case GLX_TRANSPARENT_ALPHA_VALUE:
    case GLX_VISUAL_ID: case GLX_FBCONFIG_ID: case GLX_DRAWABLE_TYPE: case GLX_RENDER_TYPE:
    case GLX_X_RENDERABLE:
        config_attrib(c, attrib, value);
        return Success;
    default:
        return GLX_BAD_ATTRIBUTE;
    }
}

static GLXContext create_context(struct glx_display *d, const struct __GLXFBConfigRec *config,
                                 GLXContext share)
{
    if (!config || (share && (share->destroyed || share->display != d)))
        return NULL;
    struct __GLXcontextRec *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    if (!gl_context_setup(&c->gl, share ? &share->gl : NULL)) {
        free(c);
        return NULL;
    }
    c->display = d;
    c->config = config;
    c->gl.doublebuffer = (GLboolean)config->doublebuffer;
    if (config->doublebuffer) /* 4.2.1, 4.3.2: BACK where there are back buffers */
        c->gl.s.color.draw_buffer = c->gl.s.pixel.read_buffer = GL_BACK;
    return c;
}

IL_EXPORT GLXContext glXCreateContext(Display *dpy, XVisualInfo *vis, GLXContext shareList, Bool direct)
{
    (void)direct; /* every ilumina context is direct */
    struct glx_display *d = display_of(dpy);
    if (!d || !vis)
        return NULL;
    return create_context(d, config_of_visual(d, vis->visualid), shareList);
}

static void context_free_later(struct il_context *gl) { context_free((struct __GLXcontextRec *)gl); }

IL_EXPORT void glXDestroyContext(Display *dpy, GLXContext ctx)
{
    (void)dpy;
    if (!ctx || ctx->destroyed)
        return;
    if (ctx == current) {
        ctx->destroyed = 1; /* 3.3.7: goes when no longer current */
        return;
    }
    /* not current here: free now, or, current on another thread, when
     * that thread lets it go (3.3.7) */
    if (il_release_for_destroy(&ctx->gl, context_free_later))
        context_free(ctx);
}

IL_EXPORT Bool glXMakeCurrent(Display *dpy, GLXDrawable drawable, GLXContext ctx)
{
    return make_current(dpy, drawable, drawable, ctx);
}

IL_EXPORT void glXCopyContext(Display *dpy, GLXContext src, GLXContext dst, unsigned long mask)
{
    (void)dpy;
    if (!src || !dst || src == dst || dst->current || src->destroyed || dst->destroyed)
        return; /* BadMatch / BadAccess */
    static _Thread_local struct il_state copy; /* large for the stack */
    copy = src->gl.s;
    texture_attrib_save(&src->gl, &copy); /* TEXTURE_BIT carries the bound objects' parameters */
    attrib_restore(&dst->gl, &copy, (GLbitfield)mask);
}

IL_EXPORT void glXSwapBuffers(Display *dpy, GLXDrawable drawable)
{
    struct glx_display *d = display_of(dpy);
    struct glx_surface *s = d ? surface_find(d, drawable) : NULL;
    if (current && current->draw == s && current->gl.tris_pending)
        raster_flush(&current->gl); /* 3.3.10's implicit glFlush */
    if (current && current->draw == s && current->gl.explain)
        explain_emit(&current->gl, 0); /* ILUMINA_EXPLAIN's report of the frame */
    if (!s || !s->back)
        return; /* no back buffer: nothing to do */
    /* 3.3.10: an implicit glFlush of the current context if it draws here;
     * queued triangles are drawn above, so the pixels are all there. The back
     * buffer becomes the front; its own contents stay (they may be
     * "undefined", and a copy is what programs that draw incrementally
     * hope for). */
    memcpy(s->front, s->back, (size_t)s->width * (size_t)s->height * 4);
    present(s, 0);
    if (current && current->draw == s)
        follow_window_size(current);
}

IL_EXPORT Bool glXIsDirect(Display *dpy, GLXContext ctx)
{
    (void)dpy;
    return ctx != NULL;
}

IL_EXPORT GLXContext glXGetCurrentContext(void) { return current; }
IL_EXPORT GLXDrawable glXGetCurrentDrawable(void) { return current ? current->draw_id : None; }
IL_EXPORT GLXDrawable glXGetCurrentReadDrawable(void) { return current ? current->read_id : None; }
IL_EXPORT Display *glXGetCurrentDisplay(void) { return current ? current->display->dpy : NULL; }

IL_EXPORT void glXWaitGL(void)
{
    if (current && current->gl.tris_pending)
        raster_flush(&current->gl);
    if (current)
        winsys_flush(&current->gl, 1);
}

IL_EXPORT void glXWaitX(void)
{
    if (current)
        XSync(current->display->dpy, False);
}

/* A GLX pixmap starts with the pixmap's contents. */
static void read_pixmap(struct glx_surface *s)
{
    XImage *img = XGetImage(s->display->dpy, s->target, 0, 0, (unsigned)s->width,
                            (unsigned)s->height, AllPlanes, ZPixmap);
    if (!img)
        return;
    for (int y = 0; y < s->height; y++)
        for (int x = 0; x < s->width; x++) {
            unsigned long p = XGetPixel(img, x, y);
            uint8_t *o = s->front + ((size_t)y * (size_t)s->width + (size_t)x) * 4;
            o[0] = (uint8_t)p;
            o[1] = (uint8_t)(p >> 8);
            o[2] = (uint8_t)(p >> 16);
            o[3] = s->config->visual_depth == 32 ? (uint8_t)(p >> 24) : 255;
        }
    XDestroyImage(img);
}

static GLXPixmap create_pixmap(struct glx_display *d, const struct __GLXFBConfigRec *c, Pixmap pixmap)
{
    int w, h;
    Window root;
    int x, y;
    unsigned width, height, border, depth;
    if (!c || !XGetGeometry(d->dpy, pixmap, &root, &x, &y, &width, &height, &border, &depth) ||
        (int)depth != c->visual_depth)
        return None; /* BadMatch */
    w = (int)width;
    h = (int)height;
    /* a pixmap shows what GL drew when GL is flushed: single-buffered */
    struct glx_surface *s = surface_new(d, pixmap, pixmap, SURF_PIXMAP, c, w, h);
    if (!s)
        return None;
    read_pixmap(s);
    return s->id;
}

/* Pixmaps are single-buffered: glXCreateGLXPixmap takes the single-buffered
 * twin of the visual's config. */
static const struct __GLXFBConfigRec *single_buffered(struct glx_display *d, const struct __GLXFBConfigRec *c)
{
    if (!c || !c->doublebuffer)
        return c;
    const struct __GLXFBConfigRec *all = d->configs[c->screen];
    for (int i = 0; i < d->nconfigs[c->screen]; i++)
        if (all[i].visualid == c->visualid && !all[i].doublebuffer &&
            all[i].depth_bits == c->depth_bits && all[i].stencil_bits == c->stencil_bits &&
            all[i].accum_bits == c->accum_bits)
            return &all[i];
    return c;
}

IL_EXPORT GLXPixmap glXCreateGLXPixmap(Display *dpy, XVisualInfo *vis, Pixmap pixmap)
{
    struct glx_display *d = display_of(dpy);
    if (!d || !vis)
        return None;
    return create_pixmap(d, single_buffered(d, config_of_visual(d, vis->visualid)), pixmap);
}

static void destroy_drawable(Display *dpy, XID id, enum surface_kind kind)
{
    struct glx_display *d = display_of(dpy);
    struct glx_surface *s = d ? surface_find(d, id) : NULL;
    if (s && s->kind == kind && !s->implicit)
        surface_destroy(s);
}

IL_EXPORT void glXDestroyGLXPixmap(Display *dpy, GLXPixmap pix) { destroy_drawable(dpy, pix, SURF_PIXMAP); }

/* glXUseXFont (3.5.7): one glBitmap per glyph, drawn by the server into a
 * one-bit pixmap and read back. */
IL_EXPORT void glXUseXFont(Font font, int first, int count, int listBase)
{
    if (!current || count <= 0)
        return;
    Display *dpy = current->display->dpy;
    XFontStruct *fs = XQueryFont(dpy, font);
    if (!fs)
        return; /* BadFont */
    int wmax = fs->max_bounds.rbearing - fs->min_bounds.lbearing;
    int hmax = fs->max_bounds.ascent + fs->max_bounds.descent;
    if (wmax < 1) wmax = 1;
    if (hmax < 1) hmax = 1;
    Window root = RootWindow(dpy, current->config->screen);
    Pixmap pm = XCreatePixmap(dpy, root, (unsigned)wmax, (unsigned)hmax, 1);
    XGCValues gv = { .font = font, .foreground = 0, .background = 0 };
    GC gc = XCreateGC(dpy, pm, GCFont | GCForeground | GCBackground, &gv);
    size_t stride = ((size_t)wmax + 7) / 8;
    GLubyte *bits = malloc(stride * (size_t)hmax);

    /* the glyphs are unpacked with the default modes, and the program's come back */
    GLint swap, lsb, row, skip_rows, skip_pixels, align;
    call_glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
    call_glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
    call_glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
    call_glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skip_rows);
    call_glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skip_pixels);
    call_glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    call_glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    call_glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    call_glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    call_glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    call_glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    call_glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    for (int i = 0; i < count && bits && gc; i++) {
        unsigned c = (unsigned)(first + i);
        const XCharStruct *ch = &fs->max_bounds;
        int have = 1;
        if (fs->per_char) {
            unsigned byte1 = c >> 8, byte2 = c & 0xff;
            if (fs->min_byte1 == 0 && fs->max_byte1 == 0) { byte1 = 0; byte2 = c; }
            if (byte1 < fs->min_byte1 || byte1 > fs->max_byte1 ||
                byte2 < fs->min_char_or_byte2 || byte2 > fs->max_char_or_byte2) {
                have = 0;
            } else {
                unsigned cols = fs->max_char_or_byte2 - fs->min_char_or_byte2 + 1;
                ch = &fs->per_char[(byte1 - fs->min_byte1) * cols + (byte2 - fs->min_char_or_byte2)];
            }
        }
        int w = ch->rbearing - ch->lbearing, h = ch->ascent + ch->descent;
        call_glNewList((GLuint)(listBase + i), GL_COMPILE);
        if (!have || w <= 0 || h <= 0 || w > wmax || h > hmax) {
            call_glBitmap(0, 0, 0, 0, have ? ch->width : 0, 0, NULL);
        } else {
            XSetForeground(dpy, gc, 0);
            XFillRectangle(dpy, pm, gc, 0, 0, (unsigned)wmax, (unsigned)hmax);
            XSetForeground(dpy, gc, 1);
            XChar2b c2 = { (unsigned char)(c >> 8), (unsigned char)(c & 0xff) };
            XDrawString16(dpy, pm, gc, -ch->lbearing, ch->ascent, &c2, 1);
            XImage *img = XGetImage(dpy, pm, 0, 0, (unsigned)w, (unsigned)h, 1, XYPixmap);
            memset(bits, 0, stride * (size_t)h);
            size_t wstride = ((size_t)w + 7) / 8;
            for (int y = 0; img && y < h; y++)       /* GL rows go up */
                for (int x = 0; x < w; x++)
                    if (XGetPixel(img, x, y))
                        bits[(size_t)(h - 1 - y) * wstride + (size_t)x / 8] |= (GLubyte)(0x80 >> (x % 8));
            if (img)
                XDestroyImage(img);
            call_glBitmap(w, h, (GLfloat)-ch->lbearing, (GLfloat)ch->descent, ch->width, 0, bits);
        }
        call_glEndList();
    }

    call_glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    call_glPixelStorei(GL_UNPACK_LSB_FIRST, lsb);
    call_glPixelStorei(GL_UNPACK_ROW_LENGTH, row);
    call_glPixelStorei(GL_UNPACK_SKIP_ROWS, skip_rows);
    call_glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip_pixels);
    call_glPixelStorei(GL_UNPACK_ALIGNMENT, align);
    free(bits);
    if (gc)
        XFreeGC(dpy, gc);
    XFreePixmap(dpy, pm);
    XFreeFontInfo(NULL, fs, 1);
}

/* ------------------------------------------------------------------ */
/* GLX 1.3                                                              */

/* The lists returned are freed with XFree, which is free(). */
IL_EXPORT GLXFBConfig *glXGetFBConfigs(Display *dpy, int screen, int *nelements)
{
    struct glx_display *d = display_of(dpy);
    GLXFBConfig *list = NULL;
    int n = 0;
    if (d && screen >= 0 && screen < d->nscreens && d->nconfigs[screen] > 0 &&
        (list = malloc((size_t)d->nconfigs[screen] * sizeof *list)) != NULL)
        for (n = 0; n < d->nconfigs[screen]; n++)
            list[n] = &d->configs[screen][n];
    if (nelements)
        *nelements = n;
    return list;
}

IL_EXPORT GLXFBConfig *glXChooseFBConfig(Display *dpy, int screen, const int *attribList, int *nitems)
{
    struct glx_display *d = display_of(dpy);
    if (nitems)
        *nitems = 0;
    if (!d)
        return NULL;
    struct request r[64];
    int n = 0;
    put(r, &n, 64, GLX_LEVEL, 0); /* the defaults of table 3.4 */
    put(r, &n, 64, GLX_STEREO, False);
    put(r, &n, 64, GLX_RENDER_TYPE, GLX_RGBA_BIT);
    put(r, &n, 64, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT);
    for (int i = 0; attribList && attribList[i] != None; i += 2) {
        int a = attribList[i], v = attribList[i + 1], dummy;
        if (a == GLX_RENDER_TYPE && v != (int)GLX_DONT_CARE && !(v & GLX_RGBA_BIT))
            return NULL; /* colour index only */
        struct __GLXFBConfigRec probe = { 0 };
        if (!config_attrib(&probe, a, &dummy) || a == GLX_USE_GL || a == GLX_RGBA ||
            !put(r, &n, 64, a, v))
            return NULL; /* GLX_BAD_ATTRIBUTE */
    }
    int count;
    GLXFBConfig *list = choose(d, screen, r, n, &count);
    if (nitems)
        *nitems = count;
    return list;
}

IL_EXPORT int glXGetFBConfigAttrib(Display *dpy, GLXFBConfig config, int attribute, int *value)
{
    struct glx_display *d = display_of(dpy);
    if (!d)
        return GLX_NO_EXTENSION;
    if (!config || !is_config(d, config))
        return GLX_BAD_VISUAL;
    if (attribute == GLX_USE_GL || attribute == GLX_RGBA || !value ||
        !config_attrib(config, attribute, value))
        return GLX_BAD_ATTRIBUTE;
    return Success;
}

IL_EXPORT XVisualInfo *glXGetVisualFromFBConfig(Display *dpy, GLXFBConfig config)
{
    struct glx_display *d = display_of(dpy);
    if (!d || !config || !is_config(d, config))
        return NULL;
    remember_choice(d, config);
    XVisualInfo tmpl = { .visualid = config->visualid, .screen = config->screen };
    int n;
    return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &tmpl, &n);
}

IL_EXPORT GLXWindow glXCreateWindow(Display *dpy, GLXFBConfig config, Window win, const int *attribList)
{
    (void)attribList; /* GLX 1.4 defines no attributes for windows */
    struct glx_display *d = display_of(dpy);
    XWindowAttributes wa;
    if (!d || !config || !is_config(d, config) || !XGetWindowAttributes(dpy, win, &wa) ||
        XVisualIDFromVisual(wa.visual) != config->visualid)
        return None; /* BadMatch */
    struct glx_surface *s = surface_find(d, win);
    if (s) { /* glXMakeCurrent met it first: it becomes this GLXWindow */
        if (!s->implicit)
            return None; /* BadAlloc: it has a GLXWindow already */
        s->implicit = 0;
        s->config = config;
        return win;
    }
    s = surface_new(d, win, win, SURF_WINDOW, config, wa.width, wa.height);
    return s ? s->id : None;
}

IL_EXPORT void glXDestroyWindow(Display *dpy, GLXWindow win) { destroy_drawable(dpy, win, SURF_WINDOW); }

IL_EXPORT GLXPixmap glXCreatePixmap(Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *attribList)
{
    (void)attribList;
    struct glx_display *d = display_of(dpy);
    if (!d || !config || !is_config(d, config))
        return None;
    return create_pixmap(d, single_buffered(d, config), pixmap);
}

IL_EXPORT void glXDestroyPixmap(Display *dpy, GLXPixmap pixmap) { destroy_drawable(dpy, pixmap, SURF_PIXMAP); }

IL_EXPORT GLXPbuffer glXCreatePbuffer(Display *dpy, GLXFBConfig config, const int *attribList)
{
    struct glx_display *d = display_of(dpy);
    if (!d || !config || !is_config(d, config))
        return None;
    int w = 0, h = 0, preserved = False, largest = False;
    for (int i = 0; attribList && attribList[i] != None; i += 2) {
        int v = attribList[i + 1];
        switch (attribList[i]) {
        case GLX_PBUFFER_WIDTH: w = v; break;
        case GLX_PBUFFER_HEIGHT: h = v; break;
        case GLX_PRESERVED_CONTENTS: preserved = v != False; break;
        case GLX_LARGEST_PBUFFER: largest = v != False; break;
        default: return None; /* BadValue */
        }
    }
    if (w < 0 || h < 0)
        return None;
    if (w > IL_MAX_VIEWPORT_DIM || h > IL_MAX_VIEWPORT_DIM) {
        if (!largest)
            return None; /* BadAlloc */
        if (w > IL_MAX_VIEWPORT_DIM) w = IL_MAX_VIEWPORT_DIM;
        if (h > IL_MAX_VIEWPORT_DIM) h = IL_MAX_VIEWPORT_DIM;
    }
    /* a pbuffer is drawn as configured and never shown; ilumina's smallest
     * is 1 x 1, which a request for 0 (the default) gets */
    Pixmap id = XCreatePixmap(dpy, RootWindow(dpy, config->screen), 1, 1, 1);
    struct glx_surface *s = surface_new(d, id, None, SURF_PBUFFER, config, w, h);
    if (!s) {
        XFreePixmap(dpy, id);
        return None;
    }
    s->preserved = preserved;
    s->largest = largest;
    return s->id;
}

IL_EXPORT void glXDestroyPbuffer(Display *dpy, GLXPbuffer pbuf) { destroy_drawable(dpy, pbuf, SURF_PBUFFER); }

IL_EXPORT void glXQueryDrawable(Display *dpy, GLXDrawable draw, int attribute, unsigned int *value)
{
    struct glx_display *d = display_of(dpy);
    if (!d || !value)
        return;
    struct glx_surface *s = surface_find(d, draw);
    int w = 0, h = 0;
    if (!s) { /* a plain window GLX has not drawn to yet */
        if (!drawable_size(dpy, draw, &w, &h))
            return; /* GLXBadDrawable */
    } else if (s->kind == SURF_WINDOW) {
        if (!drawable_size(dpy, s->target, &w, &h)) {
            w = s->width;
            h = s->height;
        }
    } else {
        w = s->width;
        h = s->height;
    }
    switch (attribute) {
    case GLX_WIDTH: *value = (unsigned)w; break;
    case GLX_HEIGHT: *value = (unsigned)h; break;
    case GLX_PRESERVED_CONTENTS: *value = s ? (unsigned)(s->kind != SURF_PBUFFER || s->preserved) : True; break;
    case GLX_LARGEST_PBUFFER: *value = s ? (unsigned)s->largest : False; break;
    case GLX_FBCONFIG_ID: *value = s ? (unsigned)s->config->id : 0; break;
    case GLX_EVENT_MASK: *value = s ? (unsigned)s->event_mask : 0; break;
    case GLX_SWAP_INTERVAL_EXT: *value = s ? (unsigned)s->swap_interval : 1; break;
    case GLX_MAX_SWAP_INTERVAL_EXT: *value = 1000; break;
    default: break; /* BadValue */
    }
}

IL_EXPORT GLXContext glXCreateNewContext(Display *dpy, GLXFBConfig config, int renderType,
                                          GLXContext shareList, Bool direct)
{
    (void)direct;
    struct glx_display *d = display_of(dpy);
    if (!d || !config || !is_config(d, config) || renderType != GLX_RGBA_TYPE)
        return NULL;
    return create_context(d, config, shareList);
}

IL_EXPORT Bool glXMakeContextCurrent(Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx)
{
    return make_current(dpy, draw, read, ctx);
}

IL_EXPORT int glXQueryContext(Display *dpy, GLXContext ctx, int attribute, int *value)
{
    (void)dpy;
    if (!ctx || !value)
        return GLX_BAD_CONTEXT;
    switch (attribute) {
    case GLX_FBCONFIG_ID: *value = ctx->config->id; return Success;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_TYPE; return Success;
    case GLX_SCREEN: *value = ctx->config->screen; return Success;
    default: return GLX_BAD_ATTRIBUTE;
    }
}

IL_EXPORT void glXSelectEvent(Display *dpy, GLXDrawable draw, unsigned long eventMask)
{
    struct glx_display *d = display_of(dpy);
    struct glx_surface *s = d ? surface_find(d, draw) : NULL;
    if (s)
        s->event_mask = eventMask; /* ilumina's buffers are never clobbered */
}

IL_EXPORT void glXGetSelectedEvent(Display *dpy, GLXDrawable draw, unsigned long *eventMask)
{
    struct glx_display *d = display_of(dpy);
    struct glx_surface *s = d ? surface_find(d, draw) : NULL;
    if (eventMask)
        *eventMask = s ? s->event_mask : 0;
}

/* ------------------------------------------------------------------ */
/* Extensions                                                           */

/* GLX_ARB_create_context: "On failure glXCreateContextAttribsARB returns
 * NULL and generates an X error". Programs that probe versions (GLFW and
 * SDL among them) install an error handler around the call and read
 * the error code from it; the server, which never sees the request, cannot
 * send one. So the error is made here and handed to the program's handler
 * as Xlib would hand it: an XErrorEvent with the error code (a core one,
 * or the GLX error base plus the GLX error), the GLX major opcode and
 * X_GLXCreateContextAttribsARB. With Xlib's default handler installed the
 * error is not delivered at all: that handler prints and exits, which is
 * right for an error the program does not expect, but context creation's
 * failure is reported to the caller (NULL) already, and a program that
 * asks for a version it may not get would otherwise die of asking.
 * (Mesa passes its errors to _XError, default handler included.) The
 * handler is read under Xlib's global lock, as XSetErrorHandler writes it:
 * reading it by setting another and back would leave a moment in which an
 * error of another thread met the default handler. */
static GLXContext glx_error(struct glx_display *d, int code, XID resource)
{
    int (*handler)(Display *, XErrorEvent *);
    _XLockMutex(_Xglobal_lock);
    handler = _XErrorFunction;
    _XUnlockMutex(_Xglobal_lock);
    if (handler && handler != _XDefaultError) {
        XErrorEvent ev = { 0 };
        ev.type = X_Error;
        ev.display = d->dpy;
        ev.resourceid = resource;
        ev.serial = NextRequest(d->dpy) - 1; /* the last request sent, as for an error the server sends */
        ev.error_code = (unsigned char)code;
        ev.request_code = (unsigned char)d->glx_opcode;
        ev.minor_code = X_GLXCreateContextAttribsARB;
        handler(d->dpy, &ev);
    }
    return NULL;
}

/* Every request for a compatibility context up to ilumina's version
 * (api/version.h) succeeds. The checks and errors, in the order of
 * GLX_ARB_create_context's list:
 *  - an unknown attribute, unknown flag bits or a render type other than
 *    RGBA (ilumina has no colour index rendering): BadValue;
 *  - a profile mask with no bit, another bit or both: GLXBadProfileARB,
 *    at every version (the mask is then ignored below 3.2, as the
 *    extension says, so the core bit with 1.x gets a 1.x context);
 *  - a version OpenGL does not define, or the forward-compatible flag
 *    below 3.0 (where it is not defined): BadMatch;
 *  - the core profile at 3.2 or later, which ilumina does not implement:
 *    GLXBadProfileARB;
 *  - any other version beyond ilumina's: GLXBadFBConfig ("config does not
 *    support compatible OpenGL contexts providing the requested API major
 *    and minor version").
 * Mesa 22.3 (llvmpipe, under Xvfb's GLX) accepts every version up to its
 * 4.5 and refuses the rest as above (BadMatch for 1.6, 0.0 and 1.4
 * forward-compatible, GLXBadProfileARB for masks 0 and 3 with 1.4,
 * BadValue for the rest), except that a major version past 4 is
 * GLXBadFBConfig there. */
IL_EXPORT GLXContext glXCreateContextAttribsARB(Display *dpy, GLXFBConfig config, GLXContext share,
                                                 Bool direct, const int *attribs)
{
    (void)direct; /* every ilumina context is direct */
    struct glx_display *d = display_of(dpy);
    if (!d)
        return NULL; /* no display: nobody to tell */
    if (!config || !is_config(d, config))
        return glx_error(d, d->glx_error_base + GLXBadFBConfig, 0);
    int major = 1, minor = 0, flags = 0, render = GLX_RGBA_TYPE;
    int profile = GLX_CONTEXT_CORE_PROFILE_BIT_ARB; /* the default, which matters from 3.2 */
    for (int i = 0; attribs && attribs[i] != None; i += 2) {
        int v = attribs[i + 1];
        switch (attribs[i]) {
        case GLX_CONTEXT_MAJOR_VERSION_ARB: major = v; break;
        case GLX_CONTEXT_MINOR_VERSION_ARB: minor = v; break;
        case GLX_CONTEXT_FLAGS_ARB: flags = v; break;
        case GLX_CONTEXT_PROFILE_MASK_ARB: profile = v; break;
        case GLX_RENDER_TYPE: render = v; break;
        default:
            return glx_error(d, BadValue, (XID)(unsigned)attribs[i]);
        }
    }
    if (flags & ~(GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB))
        return glx_error(d, BadValue, (XID)(unsigned)flags); /* debug is a hint, and taken */
    if (render != GLX_RGBA_TYPE)
        return glx_error(d, BadValue, (XID)(unsigned)render);
    if (profile != GLX_CONTEXT_CORE_PROFILE_BIT_ARB && profile != GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB)
        return glx_error(d, d->glx_error_base + GLXBadProfileARB, (XID)(unsigned)profile);
    if (!il_gl_version_defined(major, minor) || ((flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB) && major < 3))
        return glx_error(d, BadMatch, 0);
    if ((major > 3 || (major == 3 && minor >= 2)) && profile == GLX_CONTEXT_CORE_PROFILE_BIT_ARB)
        return glx_error(d, d->glx_error_base + GLXBadProfileARB, (XID)(unsigned)profile);
    if (!il_gl_version_supported(major, minor))
        return glx_error(d, d->glx_error_base + GLXBadFBConfig, (XID)config->id);
    if (share && share->destroyed)
        return glx_error(d, d->glx_error_base + GLXBadContext, 0);
    if (share && share->display != d)
        return glx_error(d, BadMatch, 0); /* another connection: not shareable */
    GLXContext c = create_context(d, config, share);
    return c ? c : glx_error(d, BadAlloc, 0);
}

IL_EXPORT void glXSwapIntervalEXT(Display *dpy, GLXDrawable drawable, int interval)
{
    struct glx_display *d = display_of(dpy);
    struct glx_surface *s = d ? surface_find(d, drawable) : NULL;
    if (s && interval >= 0) /* stored, up to GLX_MAX_SWAP_INTERVAL_EXT; ilumina does not wait for a refresh */
        s->swap_interval = interval < 1000 ? interval : 1000;
}

IL_EXPORT int glXSwapIntervalMESA(unsigned int interval)
{
    if (!current || !current->draw)
        return GLX_BAD_CONTEXT;
    if (interval > 1000)
        return GLX_BAD_VALUE;
    current->draw->swap_interval = (int)interval;
    return 0;
}

IL_EXPORT int glXGetSwapIntervalMESA(void)
{
    return current && current->draw ? current->draw->swap_interval : 0;
}

/* ------------------------------------------------------------------ */
/* glXGetProcAddress: every GL and GLX function                        */

typedef void (*glx_proc)(void);

/* The GLX functions ilumina implements (src/entry/platform.txt). */
static const struct il_proc_entry glx_procs[] = {
#define IL_ENTRY(name) { #name, (glx_proc)name },
#include "entry/glx_entries.h"
#undef IL_ENTRY
};

IL_EXPORT __GLXextFuncPtr glXGetProcAddressARB(const GLubyte *name)
{
    if (!name)
        return NULL;
    const char *n = (const char *)name;
    if (strncmp(n, "glX", 3) != 0)
        return proc_lookup_gl(n);
    return proc_lookup(glx_procs, sizeof glx_procs / sizeof glx_procs[0], n);
}

IL_EXPORT void (*glXGetProcAddress(const GLubyte *name))(void)
{
    return glXGetProcAddressARB(name);
}
