/* test_glx_threads.c: GLX contexts on several threads at once (issue 8),
 * under a private Xvfb (xvfb.sh).
 *
 * - Four threads, each with its own X connection, window and context,
 *   draw a lit scene at the same time, frame after frame, and swap; every
 *   frame read back must equal, byte for byte, the one the main thread
 *   drew alone, and what the X server shows of the last one must too.
 * - A context is current on one thread at a time: glXMakeCurrent of a
 *   context current on another thread fails (BadAccess) and leaves it
 *   alone; released there, it can be made current here.
 * - glXDestroyContext of a context current on another thread leaves it
 *   to that thread, which keeps drawing with it, and it is freed when
 *   that thread lets it go (the ASan tree checks: no use after free, no
 *   leak).
 * - A context let go on one thread is made current and draws on another.
 * - Display lists shared between two contexts on two threads: one thread
 *   compiles a list, the other calls it.
 *
 * The ThreadSanitizer tree runs this too. Checks are counted on the main
 * thread only (check.h is not atomic). */
#include "../common/check.h"
#include "../common/lit_sphere.h"

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>

enum { W = 48, H = 40, FRAMES = 8, THREADS = 4 };

static void scene(int frame)
{
    glViewport(0, 0, W, H);
    lit_sphere(frame, 12);
}

/* A connection, a double-buffered RGBA visual with depth, a window. */
struct win { Display *dpy; Window w; XVisualInfo *vi; Colormap cmap; };

/* Windows side by side: an overlapped one would show its neighbour. */
static int win_open(struct win *o, int slot)
{
    memset(o, 0, sizeof *o);
    if (!(o->dpy = XOpenDisplay(NULL)))
        return 0;
    int attrs[] = { GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, GLX_RED_SIZE, 8, None };
    if (!(o->vi = glXChooseVisual(o->dpy, DefaultScreen(o->dpy), attrs)))
        return 0;
    Window root = RootWindow(o->dpy, o->vi->screen);
    o->cmap = XCreateColormap(o->dpy, root, o->vi->visual, AllocNone);
    XSetWindowAttributes swa = { .colormap = o->cmap, .border_pixel = 0 };
    o->w = XCreateWindow(o->dpy, root, (W + 8) * slot, 0, W, H, 0, o->vi->depth, InputOutput, o->vi->visual,
                         CWColormap | CWBorderPixel, &swa);
    XMapWindow(o->dpy, o->w);
    XSync(o->dpy, False);
    return 1;
}

static void win_close(struct win *o)
{
    if (!o->dpy)
        return;
    if (o->w)
        XDestroyWindow(o->dpy, o->w);
    if (o->cmap)
        XFreeColormap(o->dpy, o->cmap);
    if (o->vi)
        XFree(o->vi);
    XCloseDisplay(o->dpy);
}

/* What the X server shows of the window, as glReadPixels' RGBA rows
 * (bottom up), to compare with a frame read back. */
static void shown(struct win *o, uint8_t *rgba)
{
    XImage *img = XGetImage(o->dpy, o->w, 0, 0, W, H, AllPlanes, ZPixmap);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned long p = img ? XGetPixel(img, x, H - 1 - y) : 0;
            uint8_t *d = rgba + 4 * (y * W + x);
            d[0] = (uint8_t)(p >> 16);
            d[1] = (uint8_t)(p >> 8);
            d[2] = (uint8_t)p;
            d[3] = 255;
        }
    if (img)
        XDestroyImage(img);
}

static uint8_t reference[FRAMES][W * H * 4];

static void read_frame(uint8_t *out)
{
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

/* ---- four threads, four connections, four contexts ---- */

struct job { int slot, ok, mismatches, shown_mismatch; };

static void *draw_frames(void *arg)
{
    struct job *j = arg;
    struct win o;
    GLXContext ctx = NULL;
    static _Thread_local uint8_t frame[W * H * 4], seen[W * H * 4];
    if (!win_open(&o, j->slot) || !(ctx = glXCreateContext(o.dpy, o.vi, NULL, True)) || !glXMakeCurrent(o.dpy, o.w, ctx)) {
        if (ctx)
            glXDestroyContext(o.dpy, ctx);
        win_close(&o);
        return NULL;
    }
    for (int f = 0; f < FRAMES; f++) {
        scene(f);
        read_frame(frame);
        j->mismatches += memcmp(frame, reference[f], sizeof frame) != 0;
        glXSwapBuffers(o.dpy, o.w);
    }
    glFinish();
    XSync(o.dpy, False);
    shown(&o, seen);
    j->shown_mismatch = memcmp(seen, reference[FRAMES - 1], sizeof seen) != 0;
    glXMakeCurrent(o.dpy, None, NULL);
    glXDestroyContext(o.dpy, ctx);
    win_close(&o);
    j->ok = 1;
    return NULL;
}

/* ---- one context, two threads ---- */

static struct win shared;
static GLXContext one;
static atomic_int step; /* the main thread and the holder take turns */
static int holder_drew, holder_made_current;

static void wait_step(int s)
{
    while (atomic_load(&step) < s)
        sched_yield();
}

static void *holder(void *arg)
{
    (void)arg;
    holder_made_current = glXMakeCurrent(shared.dpy, shared.w, one);
    atomic_store(&step, 1);
    wait_step(2); /* the main thread tried, and destroyed it */
    scene(3); /* a destroyed context stays usable while current (GLX 3.3.7) */
    static uint8_t frame[W * H * 4];
    read_frame(frame);
    holder_drew = memcmp(frame, reference[3], sizeof frame) == 0;
    glXMakeCurrent(shared.dpy, None, NULL); /* freed here */
    atomic_store(&step, 3);
    return NULL;
}

/* ---- display lists shared between two threads ---- */

static GLXContext compiler_ctx;
static GLuint list_name;

static void *compiler(void *arg)
{
    (void)arg;
    if (glXMakeCurrent(shared.dpy, shared.w, compiler_ctx)) {
        list_name = glGenLists(1);
        glNewList(list_name, GL_COMPILE);
        scene(5);
        glEndList();
        glFinish();
        glXMakeCurrent(shared.dpy, None, NULL);
    }
    return NULL;
}

static int taker_drew;

static void *take(void *arg)
{
    if (glXMakeCurrent(shared.dpy, shared.w, arg)) {
        scene(2);
        static uint8_t frame[W * H * 4];
        read_frame(frame);
        taker_drew = memcmp(frame, reference[2], sizeof frame) == 0;
        glXMakeCurrent(shared.dpy, None, NULL);
    }
    return NULL;
}

int main(void)
{
    if (!XInitThreads()) {
        fprintf(stderr, "XInitThreads failed\n");
        return 1;
    }
    struct win main_win;
    CHECK(win_open(&main_win, 0), "no display or visual");
    GLXContext ref = main_win.vi ? glXCreateContext(main_win.dpy, main_win.vi, NULL, True) : NULL;
    CHECK(ref && glXMakeCurrent(main_win.dpy, main_win.w, ref), "reference context");
    if (!ref)
        return check_finish("glx_threads");
    for (int f = 0; f < FRAMES; f++) {
        scene(f);
        read_frame(reference[f]);
    }
    glXMakeCurrent(main_win.dpy, None, NULL);
    glXDestroyContext(main_win.dpy, ref);
    /* main_win's connection stays open to the end: an X server resets
     * when its last client goes, and refuses connections meanwhile */

    /* four at once, twice */
    for (int round = 0; round < 2; round++) {
        pthread_t t[THREADS];
        struct job jobs[THREADS];
        memset(jobs, 0, sizeof jobs);
        for (int i = 0; i < THREADS; i++)
            jobs[i].slot = i;
        for (int i = 0; i < THREADS; i++)
            pthread_create(&t[i], NULL, draw_frames, &jobs[i]);
        for (int i = 0; i < THREADS; i++) {
            pthread_join(t[i], NULL);
            CHECK(jobs[i].ok, "thread %d could not draw", i);
            CHECK_EQ_INT(jobs[i].mismatches, 0);
            CHECK(!jobs[i].shown_mismatch, "thread %d: the window shows another image", i);
        }
    }

    /* one context, two threads; destroyed while current on the other */
    CHECK(win_open(&shared, 5), "shared window");
    one = glXCreateContext(shared.dpy, shared.vi, NULL, True);
    pthread_t h;
    pthread_create(&h, NULL, holder, NULL);
    wait_step(1);
    CHECK(holder_made_current, "the holder's glXMakeCurrent");
    /* GLX 1.4, 3.3.7: BadAccess, which ilumina's client-side GLX reports
     * as the False returned */
    CHECK(!glXMakeCurrent(shared.dpy, shared.w, one), "made current on two threads");
    CHECK(glXGetCurrentContext() == NULL, "the failed glXMakeCurrent made something current");
    glXDestroyContext(shared.dpy, one); /* current on the holder: it goes when let go */
    atomic_store(&step, 2);
    wait_step(3);
    pthread_join(h, NULL);
    CHECK(holder_drew, "the holder drew another image with the context destroyed elsewhere");

    /* a context released on one thread is current on the next */
    GLXContext handed = glXCreateContext(shared.dpy, shared.vi, NULL, True);
    CHECK(handed && glXMakeCurrent(shared.dpy, shared.w, handed), "make current here");
    glXMakeCurrent(shared.dpy, None, NULL);
    pthread_create(&h, NULL, take, handed);
    pthread_join(h, NULL);
    CHECK(taker_drew, "the context let go here draws on another thread");
    glXDestroyContext(shared.dpy, handed);

    /* display lists shared across threads: compiled on one, called in
     * a context sharing them on another */
    compiler_ctx = glXCreateContext(shared.dpy, shared.vi, NULL, True);
    GLXContext caller = glXCreateContext(shared.dpy, shared.vi, compiler_ctx, True);
    pthread_create(&h, NULL, compiler, NULL);
    pthread_join(h, NULL);
    CHECK(caller && glXMakeCurrent(shared.dpy, shared.w, caller), "the sharing context");
    CHECK(list_name && glIsList(list_name), "the list compiled on another thread");
    glCallList(list_name);
    static uint8_t frame[W * H * 4];
    read_frame(frame);
    CHECK(memcmp(frame, reference[5], sizeof frame) == 0, "the shared list draws another image");
    glXMakeCurrent(shared.dpy, None, NULL);
    glXDestroyContext(shared.dpy, caller);
    glXDestroyContext(shared.dpy, compiler_ctx);
    win_close(&shared);
    win_close(&main_win);
    return check_finish("glx_threads");
}
