/* test_glx.c: ilumina's GLX, under Xvfb (tests/glx/xvfb.sh).
 *
 * What reaches the X server is read back with XGetImage, so every check
 * of presentation is a check of what a user would see: nothing before
 * glXSwapBuffers in a double-buffered window, everything after it, and a
 * single-buffered window, a GLX pixmap showing on glFlush/glFinish. */
#include "../common/check.h"

#define GLX_GLXEXT_PROTOTYPES 1
#include <GL/glx.h>
#include <ilumina/ilumina.h>
#include <GL/glxext.h>
#include <X11/Xlib.h>
#include <X11/Xproto.h> /* X_Error */
#include <X11/Xutil.h>
#include <string.h>

static Display *dpy;
static int screen;

static Window make_window(XVisualInfo *vi, int w, int h)
{
    XSetWindowAttributes wa = { 0 };
    wa.colormap = XCreateColormap(dpy, RootWindow(dpy, screen), vi->visual, AllocNone);
    wa.background_pixel = 0;
    wa.border_pixel = 0;
    wa.event_mask = StructureNotifyMask | ExposureMask;
    Window win = XCreateWindow(dpy, RootWindow(dpy, screen), 0, 0, (unsigned)w, (unsigned)h, 0,
                               vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &wa);
    XMapWindow(dpy, win);
    XEvent ev;
    do
        XNextEvent(dpy, &ev);
    while (ev.type != MapNotify || ev.xmap.window != win);
    return win;
}

/* The pixel the X server holds at window (x, y) from the top, as 0xRRGGBB. */
static unsigned long server_pixel(Drawable d, int x, int y)
{
    XImage *img = XGetImage(dpy, d, x, y, 1, 1, AllPlanes, ZPixmap);
    unsigned long p = img ? XGetPixel(img, 0, 0) & 0xffffff : 0xdeadbeef;
    if (img)
        XDestroyImage(img);
    return p;
}

/* Every pixel of the window equals what glReadPixels returns (GL rows go up). */
static int server_matches_gl(Drawable d, int w, int h)
{
    unsigned char *gl = malloc((size_t)w * (size_t)h * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, gl);
    XImage *img = XGetImage(dpy, d, 0, 0, (unsigned)w, (unsigned)h, AllPlanes, ZPixmap);
    int bad = 0;
    for (int y = 0; img && y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *p = gl + ((size_t)(h - 1 - y) * (size_t)w + (size_t)x) * 4;
            unsigned long want = (unsigned long)p[0] << 16 | (unsigned long)p[1] << 8 | p[2];
            if ((XGetPixel(img, x, y) & 0xffffff) != want)
                bad++;
        }
    if (img)
        XDestroyImage(img);
    free(gl);
    return img && bad == 0;
}

static void lit_triangle(void)
{
    static const GLfloat pos[4] = { 1, 2, 3, 0 }, red[4] = { 1, 0.3f, 0.2f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1); glVertex2f(-0.9f, -0.9f);
    glNormal3f(0.7f, 0, 0.7f); glVertex2f(0.9f, -0.8f);
    glNormal3f(0, 0.7f, 0.7f); glVertex2f(0.1f, 0.9f);
    glEnd();
    glDisable(GL_LIGHTING);
}

static void test_queries(void)
{
    int eb = -1, evb = -1, major = 0, minor = 0;
    CHECK(glXQueryExtension(dpy, &eb, &evb), "GLX is there without the server's extension");
    CHECK(glXQueryVersion(dpy, &major, &minor) && major == 1 && minor == 4, "%d.%d", major, minor);
    const char *ext = glXQueryExtensionsString(dpy, screen);
    CHECK(ext && strstr(ext, "GLX_EXT_swap_control") && strstr(ext, "GLX_MESA_swap_control") &&
          strstr(ext, "GLX_ARB_create_context"), "%s", ext ? ext : "NULL");
    CHECK(glXGetClientString(dpy, GLX_VENDOR) && glXQueryServerString(dpy, screen, GLX_VERSION), "strings");
    CHECK(glXGetClientString(dpy, 0x7777) == NULL, "unknown name");
}

static void test_visuals(void)
{
    int dbl[] = { GLX_RGBA, GLX_RED_SIZE, 1, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1, None };
    XVisualInfo *vi = glXChooseVisual(dpy, screen, dbl);
    CHECK(vi != NULL, "a double-buffered RGBA visual with depth");
    int v = -1;
    CHECK(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &v) == Success && v == 1, "%d", v);
    CHECK(glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &v) == Success && v >= 1, "%d", v);
    CHECK(glXGetConfig(dpy, vi, GLX_RGBA, &v) == Success && v == 1, "%d", v);
    CHECK(glXGetConfig(dpy, vi, GLX_RED_SIZE, &v) == Success && v == 8, "%d", v);
    CHECK(glXGetConfig(dpy, vi, 0x7777, &v) == GLX_BAD_ATTRIBUTE, "unknown attribute");
    XFree(vi);
    int single[] = { GLX_RGBA, None };
    vi = glXChooseVisual(dpy, screen, single);
    CHECK(vi && glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &v) == Success && v == 0,
          "booleans default to False: %d", v);
    XFree(vi);
    int index[] = { GLX_BUFFER_SIZE, 8, None };
    CHECK(glXChooseVisual(dpy, screen, index) == NULL, "colour index is refused");
    int stereo[] = { GLX_RGBA, GLX_STEREO, None };
    CHECK(glXChooseVisual(dpy, screen, stereo) == NULL, "no stereo");
}

static void test_fbconfigs(void)
{
    int n = 0;
    GLXFBConfig *all = glXGetFBConfigs(dpy, screen, &n);
    CHECK(all && n >= 4, "%d configs", n);
    for (int i = 0; i < n; i++) {
        int id, vid, rt, dt;
        CHECK(glXGetFBConfigAttrib(dpy, all[i], GLX_FBCONFIG_ID, &id) == Success, "id");
        CHECK(glXGetFBConfigAttrib(dpy, all[i], GLX_VISUAL_ID, &vid) == Success && vid != 0, "visual");
        CHECK(glXGetFBConfigAttrib(dpy, all[i], GLX_RENDER_TYPE, &rt) == Success && rt == GLX_RGBA_BIT, "rgba");
        CHECK(glXGetFBConfigAttrib(dpy, all[i], GLX_DRAWABLE_TYPE, &dt) == Success &&
              (dt & GLX_WINDOW_BIT) && (dt & GLX_PIXMAP_BIT) && (dt & GLX_PBUFFER_BIT), "drawables");
        XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, all[i]);
        CHECK(vi && (int)vi->visualid == vid && (vi->depth == 24 || vi->depth == 32), "visual of config");
        XFree(vi);
        int sel[] = { GLX_FBCONFIG_ID, id, GLX_DOUBLEBUFFER, 12345, None };
        int m = 0;
        GLXFBConfig *one = glXChooseFBConfig(dpy, screen, sel, &m);
        CHECK(one && m == 1 && one[0] == all[i], "FBCONFIG_ID selects one, ignoring the rest");
        XFree(one);
    }
    XFree(all);

    int want[] = { GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, 1,
                   GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, None };
    GLXFBConfig *c = glXChooseFBConfig(dpy, screen, want, &n);
    CHECK(c && n > 0, "%d", n);
    for (int i = 0; c && i < n; i++) {
        int db, depth, stencil;
        glXGetFBConfigAttrib(dpy, c[i], GLX_DOUBLEBUFFER, &db);
        glXGetFBConfigAttrib(dpy, c[i], GLX_DEPTH_SIZE, &depth);
        glXGetFBConfigAttrib(dpy, c[i], GLX_STENCIL_SIZE, &stencil);
        CHECK(db == 1 && depth >= 16 && stencil >= 1, "%d %d %d", db, depth, stencil);
    }
    XFree(c);
    int ci[] = { GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT, None };
    CHECK(glXChooseFBConfig(dpy, screen, ci, &n) == NULL && n == 0, "colour index");
    int bad[] = { 0x7777, 1, None };
    CHECK(glXChooseFBConfig(dpy, screen, bad, &n) == NULL, "unknown attribute");
    CHECK(glXGetFBConfigs(dpy, 99, &n) == NULL && n == 0, "no such screen");
}

/* A visual is one config, as on a server's own GLX: what glXGetConfig says
 * of a visual is what every config glXGetVisualFromFBConfig names it for
 * says. SFML picks a visual by glXGetConfig and then takes the first
 * config of glXChooseFBConfig(NULL) with that visual; when a visual was
 * four configs and single-buffered ones sort first, that was a
 * single-buffered one, and extremetuxracer's window never showed what it
 * drew after its last glFlush (tests/programs). Xvfb with its GLX has
 * plenty of visuals, so every kind of config is still there. */
static void test_visual_is_one_config(void)
{
    int opcode, first_event, first_error;
    if (!XQueryExtension(dpy, "GLX", &opcode, &first_event, &first_error)) {
        /* a server without GLX has a visual or two of each depth: each is
         * then every kind of config (src/platform/glx.c, make_configs) */
        printf("test_glx: the server has no GLX extension: its visuals are several configs each\n");
        return;
    }
    int n = 0, nv = 0;
    GLXFBConfig *all = glXChooseFBConfig(dpy, screen, NULL, &n);
    XVisualInfo tmpl = { .screen = screen };
    XVisualInfo *vis = XGetVisualInfo(dpy, VisualScreenMask, &tmpl, &nv);
    CHECK(all && n > 0 && vis && nv > 0, "%d configs, %d visuals", n, nv);
    int kinds[2][2] = { { 0, 0 }, { 0, 0 } }, with_config = 0;
    for (int v = 0; v < nv; v++) {
        int use_gl = 0;
        if (glXGetConfig(dpy, &vis[v], GLX_USE_GL, &use_gl) != Success || !use_gl)
            continue;
        int vdb, vdepth, vstencil, vaccum;
        glXGetConfig(dpy, &vis[v], GLX_DOUBLEBUFFER, &vdb);
        glXGetConfig(dpy, &vis[v], GLX_DEPTH_SIZE, &vdepth);
        glXGetConfig(dpy, &vis[v], GLX_STENCIL_SIZE, &vstencil);
        glXGetConfig(dpy, &vis[v], GLX_ACCUM_RED_SIZE, &vaccum);
        int configs = 0;
        for (int i = 0; i < n; i++) {
            int vid, db, depth, stencil, accum;
            glXGetFBConfigAttrib(dpy, all[i], GLX_VISUAL_ID, &vid);
            if ((VisualID)vid != vis[v].visualid)
                continue;
            glXGetFBConfigAttrib(dpy, all[i], GLX_DOUBLEBUFFER, &db);
            glXGetFBConfigAttrib(dpy, all[i], GLX_DEPTH_SIZE, &depth);
            glXGetFBConfigAttrib(dpy, all[i], GLX_STENCIL_SIZE, &stencil);
            glXGetFBConfigAttrib(dpy, all[i], GLX_ACCUM_RED_SIZE, &accum);
            CHECK(db == vdb && depth == vdepth && stencil == vstencil && accum == vaccum,
                  "visual 0x%lx: glXGetConfig says double-buffered %d, depth %d, stencil %d, accum %d; "
                  "its config %d of glXChooseFBConfig(NULL) says %d, %d, %d, %d",
                  vis[v].visualid, vdb, vdepth, vstencil, vaccum, i, db, depth, stencil, accum);
            configs++;
        }
        CHECK(configs == 1, "visual 0x%lx is %d configs", vis[v].visualid, configs);
        kinds[vdb != 0][vdepth != 0]++;
        with_config++;
    }
    CHECK(with_config >= 4 && kinds[0][0] && kinds[0][1] && kinds[1][0] && kinds[1][1],
          "%d visuals with a config; single-buffered %d + %d with depth, double-buffered %d + %d with depth",
          with_config, kinds[0][0], kinds[0][1], kinds[1][0], kinds[1][1]);
    /* the default visual is double-buffered with depth */
    XVisualInfo *def = NULL;
    for (int v = 0; v < nv; v++)
        if (vis[v].visual == DefaultVisual(dpy, screen))
            def = &vis[v];
    int db = 0, depth = 0;
    CHECK(def && glXGetConfig(dpy, def, GLX_DOUBLEBUFFER, &db) == Success &&
          glXGetConfig(dpy, def, GLX_DEPTH_SIZE, &depth) == Success && db && depth == 24,
          "the default visual: double-buffered %d, depth %d", db, depth);
    XFree(vis);
    XFree(all);
}

static GLXFBConfig config_with(int doublebuffer, int buffer_size)
{
    int want[] = { GLX_DOUBLEBUFFER, doublebuffer, GLX_DEPTH_SIZE, 24, GLX_BUFFER_SIZE, buffer_size, None };
    int n = 0;
    GLXFBConfig *c = glXChooseFBConfig(dpy, screen, want, &n);
    GLXFBConfig r = n > 0 ? c[0] : NULL;
    XFree(c);
    return r;
}

static void test_double_buffered(void)
{
    int attrs[] = { GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 24, None };
    XVisualInfo *vi = glXChooseVisual(dpy, screen, attrs);
    Window win = make_window(vi, 120, 90);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx && glXIsDirect(dpy, ctx), "context");
    CHECK(glXMakeCurrent(dpy, win, ctx), "make current");
    CHECK(glXGetCurrentContext() == ctx && glXGetCurrentDrawable() == win &&
          glXGetCurrentReadDrawable() == win && glXGetCurrentDisplay() == dpy, "current");
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == 120 && vp[3] == 90, "the viewport starts as the window: %d x %d", vp[2], vp[3]);
    GLboolean db = 0;
    glGetBooleanv(GL_DOUBLEBUFFER, &db);
    CHECK(db == GL_TRUE, "GL_DOUBLEBUFFER");
    GLint depth = 0, alpha_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth);
    CHECK_EQ_INT(depth, 24);
    int glx_alpha = -1;
    glXGetConfig(dpy, vi, GLX_ALPHA_SIZE, &glx_alpha);
    glGetIntegerv(GL_ALPHA_BITS, &alpha_bits);
    CHECK(glx_alpha == alpha_bits && alpha_bits == 8, "GLX and GL agree on alpha: %d %d", glx_alpha, alpha_bits);

    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    CHECK(server_pixel(win, 5, 5) == 0, "the back buffer is not shown before the swap: %06lx",
          server_pixel(win, 5, 5));
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    CHECK(server_pixel(win, 5, 5) == 0xff0000, "shown after the swap: %06lx", server_pixel(win, 5, 5));

    lit_triangle();
    glXSwapBuffers(dpy, win);
    CHECK(server_matches_gl(win, 120, 90), "the window holds exactly what GL drew");

    /* resizing: the program answers with glViewport, as GLUT's default does */
    XResizeWindow(dpy, win, 200, 150);
    XSync(dpy, False);
    glViewport(0, 0, 200, 150);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    CHECK(server_pixel(win, 195, 145) == 0x0000ff, "the buffers follow the window: %06lx",
          server_pixel(win, 195, 145));
    unsigned w = 0, h = 0;
    glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, win, GLX_HEIGHT, &h);
    CHECK(w == 200 && h == 150, "%u x %u", w, h);
    lit_triangle();
    glXSwapBuffers(dpy, win);
    CHECK(server_matches_gl(win, 200, 150), "after the resize");

    /* the front and back buffers (4.2.1, 4.3.2) */
    GLint mode = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &mode);
    CHECK_EQ_INT(mode, GL_BACK);
    glGetIntegerv(GL_READ_BUFFER, &mode);
    CHECK_EQ_INT(mode, GL_BACK);
    GLubyte px[4];
    glReadBuffer(GL_FRONT);
    glReadPixels(195, 145, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[2] == 255, "the front holds what the swap showed: %u %u", px[0], px[2]);
    glDrawBuffer(GL_FRONT);
    glClearColor(0, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    CHECK(server_pixel(win, 10, 10) == 0x00ffff, "drawing to the front shows on glFlush: %06lx",
          server_pixel(win, 10, 10));
    glReadBuffer(GL_BACK);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(!(px[0] == 0 && px[1] == 255 && px[2] == 255), "and leaves the back alone");
    glDrawBuffer(GL_FRONT_AND_BACK);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 0 && px[2] == 255, "FRONT_AND_BACK: back");
    glReadBuffer(GL_FRONT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 0 && px[2] == 255, "FRONT_AND_BACK: front");
    /* the inspector with two buffers and blending: explaining a pixel
     * writes it once in each, like drawing without explaining */
    CHECK(ilumina_explain_pixel(20, 20), "explaining a pixel");
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_CULL_FACE);
    GLint view[4];
    glGetIntegerv(GL_VIEWPORT, view);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.0f, 0.25f, 0.0f);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(view[0], view[0] + view[2], view[1], view[1] + view[3], -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glRecti(0, 0, 40, 40);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopAttrib();
    struct ilumina_explanation ex;
    CHECK(ilumina_explain_get(&ex) && ex.written && strcmp(ex.writer, "triangle") == 0 && ex.fragment.blended,
          "the blended rectangle explained");
    ilumina_explain_off();
    GLubyte at[4], beside[4];
    for (int b = 0; b < 2; b++) {
        glReadBuffer(b ? GL_BACK : GL_FRONT);
        glReadPixels(20, 20, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, at);
        glReadPixels(30, 30, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, beside);
        CHECK(at[1] == 64 && memcmp(at, beside, 4) == 0,
              "FRONT_AND_BACK, blended once at the explained pixel (%s): %u, beside it %u", b ? "back" : "front",
              at[1], beside[1]);
    }
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    CHECK_ERROR(GL_NO_ERROR);

    /* swap control */
    glXSwapIntervalEXT(dpy, win, 2);
    unsigned si = 0;
    glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &si);
    CHECK_EQ_INT(si, 2);
    CHECK(glXSwapIntervalMESA(3) == 0 && glXGetSwapIntervalMESA() == 3, "MESA_swap_control");
    glXSwapIntervalEXT(dpy, win, 5000);
    unsigned max = 0;
    glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &si);
    glXQueryDrawable(dpy, win, GLX_MAX_SWAP_INTERVAL_EXT, &max);
    CHECK(si == max, "clamped to the maximum: %u %u", si, max);
    glXSwapIntervalMESA(0);

    /* destroyed while current: usable until released */
    glXDestroyContext(dpy, ctx);
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glXMakeCurrent(dpy, None, NULL), "release");
    CHECK(glXGetCurrentContext() == NULL && glXGetCurrentDrawable() == None, "nothing current");
    XDestroyWindow(dpy, win);
    XFree(vi);
}

static void test_single_buffered(void)
{
    GLXFBConfig cfg = config_with(False, 0);
    CHECK(cfg != NULL, "a single-buffered config");
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cfg);
    Window xwin = make_window(vi, 64, 48);
    GLXWindow win = glXCreateWindow(dpy, cfg, xwin, NULL);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    CHECK(win && ctx && glXMakeContextCurrent(dpy, win, win, ctx), "GLX 1.3 path");
    GLboolean db = 1;
    glGetBooleanv(GL_DOUBLEBUFFER, &db);
    CHECK(db == GL_FALSE, "GL_DOUBLEBUFFER");
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    XSync(dpy, False);
    CHECK(server_pixel(xwin, 3, 3) == 0x00ff00, "glFlush shows a single-buffered window: %06lx",
          server_pixel(xwin, 3, 3));
    lit_triangle();
    glFinish();
    CHECK(server_matches_gl(xwin, 64, 48), "glFinish");
    int v = 0;
    CHECK(glXQueryContext(dpy, ctx, GLX_RENDER_TYPE, &v) == Success && v == GLX_RGBA_TYPE, "query context");
    GLXContext other = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    int pa[] = { GLX_PBUFFER_WIDTH, 4, GLX_PBUFFER_HEIGHT, 4, None };
    GLXPbuffer rb = glXCreatePbuffer(dpy, cfg, pa);
    CHECK(!glXMakeContextCurrent(dpy, win, rb, other), "a separate read drawable is refused");
    CHECK(glXGetCurrentContext() == ctx, "and changes nothing");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyPbuffer(dpy, rb);
    glXDestroyContext(dpy, other);
    glXDestroyContext(dpy, ctx);
    glXDestroyWindow(dpy, win);
    XDestroyWindow(dpy, xwin);
    XFree(vi);
}

static void test_pixmap_and_pbuffer(void)
{
    int attrs[] = { GLX_RGBA, GLX_DEPTH_SIZE, 1, None };
    XVisualInfo *vi = glXChooseVisual(dpy, screen, attrs);
    Pixmap pm = XCreatePixmap(dpy, RootWindow(dpy, screen), 40, 30, (unsigned)vi->depth);
    GLXPixmap gp = glXCreateGLXPixmap(dpy, vi, pm);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    CHECK(gp && ctx && glXMakeCurrent(dpy, gp, ctx), "GLX pixmap");
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    lit_triangle();
    glFinish();
    CHECK(server_pixel(pm, 1, 1) == 0xffff00, "the pixmap holds the drawing: %06lx", server_pixel(pm, 1, 1));
    CHECK(server_matches_gl(pm, 40, 30), "all of it");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyGLXPixmap(dpy, gp);
    XFreePixmap(dpy, pm);
    glXDestroyContext(dpy, ctx);
    XFree(vi);

    GLXFBConfig cfg = config_with(False, 0);
    int pa[] = { GLX_PBUFFER_WIDTH, 64, GLX_PBUFFER_HEIGHT, 32, None };
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pa);
    ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    CHECK(pb && ctx && glXMakeContextCurrent(dpy, pb, pb, ctx), "pbuffer");
    unsigned w = 0, h = 0;
    glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
    glXQueryDrawable(dpy, pb, GLX_HEIGHT, &h);
    CHECK(w == 64 && h == 32, "%u x %u", w, h);
    glClearColor(0.5f, 0.25f, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLubyte px[4];
    glReadPixels(63, 31, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 128 && px[1] == 64 && px[2] == 255, "%u %u %u", px[0], px[1], px[2]);
    int big[] = { GLX_PBUFFER_WIDTH, 1 << 20, GLX_PBUFFER_HEIGHT, 4, None };
    CHECK(glXCreatePbuffer(dpy, cfg, big) == None, "too large");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyPbuffer(dpy, pb);
    glXDestroyContext(dpy, ctx);
}

static void test_contexts(void)
{
    GLXFBConfig cfg = config_with(True, 0);
    int pa[] = { GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, None };
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pa);
    GLXContext a = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    GLXContext b = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, a, True);
    GLXContext c = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    glXMakeContextCurrent(dpy, pb, pb, a);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glClearColor(0.25f, 0.5f, 0.75f, 1);
    glEndList();
    glCallList(list);
    glXMakeContextCurrent(dpy, pb, pb, b);
    CHECK(glIsList(list), "lists are shared");
    glXMakeContextCurrent(dpy, pb, pb, c);
    CHECK(!glIsList(list), "and only with the context shared");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXCopyContext(dpy, a, c, GL_COLOR_BUFFER_BIT);
    glXMakeContextCurrent(dpy, pb, pb, c);
    GLfloat cc[4];
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[0] == 0.25f && cc[1] == 0.5f && cc[2] == 0.75f, "glXCopyContext copies the groups asked");

    int v10[] = { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 0,
                  GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB, None };
    GLXContext d = glXCreateContextAttribsARB(dpy, cfg, NULL, True, v10);
    CHECK(d != NULL, "a 1.0 compatibility context");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, a);
    glXDestroyContext(dpy, b);
    glXDestroyContext(dpy, c);
    glXDestroyContext(dpy, d);
    glXDestroyPbuffer(dpy, pb);
}

/* What the installed X error handler was given (test_context_versions) */
static int x_errors;
static XErrorEvent x_error;

static int record_error(Display *d, XErrorEvent *e)
{
    (void)d;
    x_errors++;
    x_error = *e;
    return 0;
}

/* 1 if a context made from attribs becomes current on pb; *version gets its GL_VERSION */
static int version_context(GLXFBConfig cfg, GLXPbuffer pb, const int *attribs, char *version, size_t n)
{
    GLXContext c = glXCreateContextAttribsARB(dpy, cfg, NULL, True, attribs);
    int ok = c && glXMakeContextCurrent(dpy, pb, pb, c);
    const char *v = ok ? (const char *)glGetString(GL_VERSION) : NULL;
    snprintf(version, n, "%s", v ? v : "(none)");
    glXMakeContextCurrent(dpy, None, None, NULL);
    if (c)
        glXDestroyContext(dpy, c);
    return ok && v;
}

/* GLX_ARB_create_context: every compatibility version up to GL_VERSION's,
 * the profile ignored below 3.2; a refusal returns NULL and hands the
 * installed error handler the extension's X error (src/platform/glx.c,
 * glx_error), and with Xlib's default handler installed the program lives. */
static void test_context_versions(void)
{
    GLXFBConfig cfg = config_with(True, 0);
    int pa[] = { GLX_PBUFFER_WIDTH, 4, GLX_PBUFFER_HEIGHT, 4, None };
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pa);
    char want[128], got[128];
    int major = 0, minor = 0;
    int empty[] = { None };
    CHECK(version_context(cfg, pb, NULL, want, sizeof want) && sscanf(want, "%d.%d ", &major, &minor) == 2,
          "no attributes: %s", want);
    CHECK(major == 1 && minor >= 4, "GL_VERSION %s", want); /* test_queries holds the exact value */
    CHECK(version_context(cfg, pb, empty, got, sizeof got) && strcmp(got, want) == 0, "empty list: %s", got);
    for (int m = 0; m <= minor; m++) {
        int compat[] = { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, m,
                         GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB, None };
        CHECK(version_context(cfg, pb, compat, got, sizeof got) && strcmp(got, want) == 0, "1.%d: %s", m, got);
        int plain[] = { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, m, None };
        CHECK(version_context(cfg, pb, plain, got, sizeof got) && strcmp(got, want) == 0, "1.%d, no profile: %s", m, got);
        /* "If the requested OpenGL version is less than 3.2,
         * GLX_CONTEXT_PROFILE_MASK_ARB is ignored" (Mesa 22.3 too) */
        int core[] = { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, m,
                       GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                       GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB, GLX_RENDER_TYPE, GLX_RGBA_TYPE, None };
        CHECK(version_context(cfg, pb, core, got, sizeof got) && strcmp(got, want) == 0,
              "1.%d with the core bit and the debug flag: %s", m, got);
    }

    /* the codes the errors must carry */
    int eb = -1, evb = -1, opcode = 0, first_event = 0, first_error = 0;
    glXQueryExtension(dpy, &eb, &evb);
    if (XQueryExtension(dpy, "GLX", &opcode, &first_event, &first_error)) {
        CHECK(eb == first_error && evb == first_event, "glXQueryExtension gives the server's bases: %d %d", eb, evb);
    } else {
        CHECK(eb == 256 - 14 && evb == 0, "no GLX on the server: error base %d, event base %d", eb, evb);
        opcode = 0;
    }
    printf("test_glx: the server %s GLX: error base %d, major opcode %d\n", opcode ? "has" : "has no", eb, opcode);
    enum { FBCONFIG = 9, PROFILE = 13 }; /* GLXBadFBConfig, GLXBadProfileARB (glxproto.h) */
    static const struct { const char *what; int attribs[9]; int code; int glx; } refused[] = {
        { "2.0, beyond 1.5", { GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_MINOR_VERSION_ARB, 0, None }, FBCONFIG, 1 },
        { "2.1 compatibility", { GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_MINOR_VERSION_ARB, 1,
                                 GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB, None }, FBCONFIG, 1 },
        { "3.2 compatibility", { GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2,
                                 GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB, None }, FBCONFIG, 1 },
        { "3.2 core", { GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2,
                        GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None }, PROFILE, 1 },
        { "4.6, core by default", { GLX_CONTEXT_MAJOR_VERSION_ARB, 4, GLX_CONTEXT_MINOR_VERSION_ARB, 6, None }, PROFILE, 1 },
        { "1.6: no such version", { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 6, None }, BadMatch, 0 },
        { "0.0", { GLX_CONTEXT_MAJOR_VERSION_ARB, 0, GLX_CONTEXT_MINOR_VERSION_ARB, 0, None }, BadMatch, 0 },
        { "1.4 forward-compatible", { GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 4,
                                      GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB, None }, BadMatch, 0 },
        { "profile mask 0", { GLX_CONTEXT_PROFILE_MASK_ARB, 0, None }, PROFILE, 1 },
        { "both profile bits", { GLX_CONTEXT_PROFILE_MASK_ARB, 3, None }, PROFILE, 1 },
        { "unknown attribute", { 0x7777, 0, None }, BadValue, 0 },
        { "unknown flag bit", { GLX_CONTEXT_FLAGS_ARB, 0x100, None }, BadValue, 0 },
        { "colour index", { GLX_RENDER_TYPE, GLX_COLOR_INDEX_TYPE, None }, BadValue, 0 },
    };
    int (*old)(Display *, XErrorEvent *) = XSetErrorHandler(record_error);
    for (unsigned i = 0; i < sizeof refused / sizeof refused[0]; i++) {
        x_errors = 0;
        memset(&x_error, 0, sizeof x_error);
        GLXContext c = glXCreateContextAttribsARB(dpy, cfg, NULL, True, refused[i].attribs);
        int code = refused[i].glx ? eb + refused[i].code : refused[i].code;
        CHECK(c == NULL, "%s: a context", refused[i].what);
        CHECK(x_errors == 1 && x_error.type == X_Error && x_error.display == dpy && x_error.error_code == code &&
              x_error.request_code == opcode && x_error.minor_code == 34,
              "%s: %d errors, the last code %d (want %d), request %d.%d (want %d.34)", refused[i].what, x_errors,
              x_error.error_code, code, x_error.request_code, x_error.minor_code, opcode);
        if (c)
            glXDestroyContext(dpy, c);
    }
    x_errors = 0;
    CHECK(glXCreateContextAttribsARB(dpy, cfg, NULL, True, refused[10].attribs) == NULL && x_errors == 1 &&
          x_error.resourceid == 0x7777, "BadValue names the attribute: 0x%lx", x_error.resourceid);
    x_errors = 0;
    CHECK(glXCreateContextAttribsARB(dpy, NULL, NULL, True, NULL) == NULL && x_errors == 1 &&
          x_error.error_code == eb + FBCONFIG, "no config: GLXBadFBConfig (%d errors, code %d)", x_errors, x_error.error_code);
    x_errors = 0;
    CHECK(version_context(cfg, pb, NULL, got, sizeof got) && x_errors == 0, "a success raises no error (%d)", x_errors);

    /* Xlib's default handler exits on any error: a refusal must not reach it */
    XSetErrorHandler(NULL);
    CHECK(glXCreateContextAttribsARB(dpy, cfg, NULL, True, refused[0].attribs) == NULL, "2.0 under the default handler");
    CHECK(glXCreateContextAttribsARB(dpy, cfg, NULL, True, refused[10].attribs) == NULL, "BadValue under the default handler");
    XSync(dpy, False);
    XSetErrorHandler(old);
    glXDestroyPbuffer(dpy, pb);
}

static void test_procs(void)
{
    CHECK(glXGetProcAddressARB((const GLubyte *)"glXSwapBuffers") == (__GLXextFuncPtr)glXSwapBuffers, "glX");
    CHECK(glXGetProcAddress((const GLubyte *)"glBegin") == (__GLXextFuncPtr)glBegin, "core GL too");
    CHECK(glXGetProcAddress((const GLubyte *)"glUseProgram") == NULL, "nothing that is absent");
    CHECK(glXGetProcAddress((const GLubyte *)"glXNoSuchThing") == NULL, "unknown");
}

static void test_xfont(void)
{
    GLXFBConfig cfg = config_with(False, 0);
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cfg);
    Window win = make_window(vi, 64, 32);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    glXMakeContextCurrent(dpy, win, win, ctx);
    XFontStruct *fs = XLoadQueryFont(dpy, "fixed");
    CHECK(fs != NULL, "the 'fixed' font");
    if (fs) {
        GLuint base = glGenLists(96);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
        glXUseXFont(fs->fid, 32, 96, (int)base);
        GLint align = 0;
        glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
        CHECK_EQ_INT(align, 8); /* the program's unpack modes come back */
        CHECK(glIsList(base + 'A' - 32), "a list per glyph");
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, 64, 0, 32, -1, 1);
        glColor3f(1, 1, 1);
        glRasterPos2i(4, 10);
        glListBase(base - 32);
        glCallLists(2, GL_UNSIGNED_BYTE, "AW");
        GLfloat rp[4];
        glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
        int advance = XTextWidth(fs, "AW", 2);
        CHECK_NEAR(rp[0], 4 + advance, 0);
        GLubyte *px = malloc(64 * 32 * 4);
        glReadPixels(0, 0, 64, 32, GL_RGBA, GL_UNSIGNED_BYTE, px);
        int lit = 0;
        for (int i = 0; i < 64 * 32; i++)
            lit += px[i * 4] == 255;
        CHECK(lit > 20 && lit < 200, "glyph pixels: %d", lit);
        free(px);
        XFreeFont(dpy, fs);
    }
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
}

static void test_depth32(void)
{
    GLXFBConfig cfg = config_with(True, 32);
    if (!cfg) {
        printf("test_glx: the server has no 32-bit TrueColor visual; skipped that part\n");
        return;
    }
    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cfg);
    CHECK(vi && vi->depth == 32, "GLX_BUFFER_SIZE 32 asks for the 32-bit visual");
    int alpha = 0;
    glXGetFBConfigAttrib(dpy, cfg, GLX_ALPHA_SIZE, &alpha);
    CHECK_EQ_INT(alpha, 8);
    Window win = make_window(vi, 50, 40);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    CHECK(glXMakeContextCurrent(dpy, win, win, ctx), "32-bit window");
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    lit_triangle();
    glXSwapBuffers(dpy, win);
    CHECK(server_matches_gl(win, 50, 40), "32-bit window");
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
}

/* glBlitFramebuffer into DRAW_BUFFER FRONT_AND_BACK writes both of a
 * double-buffered drawable's buffers; BACK and FRONT as sources. */
static void test_blit_front_and_back(void)
{
    PFNGLBLITFRAMEBUFFERPROC blit = (PFNGLBLITFRAMEBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBlitFramebuffer");
    PFNGLGENFRAMEBUFFERSPROC gen_fb = (PFNGLGENFRAMEBUFFERSPROC)glXGetProcAddress((const GLubyte *)"glGenFramebuffers");
    PFNGLBINDFRAMEBUFFERPROC bind_fb = (PFNGLBINDFRAMEBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBindFramebuffer");
    PFNGLGENRENDERBUFFERSPROC gen_rb = (PFNGLGENRENDERBUFFERSPROC)glXGetProcAddress((const GLubyte *)"glGenRenderbuffers");
    PFNGLBINDRENDERBUFFERPROC bind_rb = (PFNGLBINDRENDERBUFFERPROC)glXGetProcAddress((const GLubyte *)"glBindRenderbuffer");
    PFNGLRENDERBUFFERSTORAGEPROC storage =
        (PFNGLRENDERBUFFERSTORAGEPROC)glXGetProcAddress((const GLubyte *)"glRenderbufferStorage");
    PFNGLFRAMEBUFFERRENDERBUFFERPROC attach =
        (PFNGLFRAMEBUFFERRENDERBUFFERPROC)glXGetProcAddress((const GLubyte *)"glFramebufferRenderbuffer");
    CHECK(blit && gen_fb && bind_fb && gen_rb && bind_rb && storage && attach, "framebuffer entry points");
    if (!blit || !gen_fb || !bind_fb || !gen_rb || !bind_rb || !storage || !attach)
        return;
    enum { BW = 32, BH = 24 };
    GLXFBConfig cfg = config_with(True, 0);
    int pa[] = { GLX_PBUFFER_WIDTH, BW, GLX_PBUFFER_HEIGHT, BH, None };
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pa);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    CHECK(pb && ctx && glXMakeContextCurrent(dpy, pb, pb, ctx), "a double-buffered pbuffer");
    GLuint fb, rb;
    gen_fb(1, &fb);
    bind_fb(GL_FRAMEBUFFER, fb);
    gen_rb(1, &rb);
    bind_rb(GL_RENDERBUFFER, rb);
    storage(GL_RENDERBUFFER, GL_RGBA8, BW, BH);
    attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    static unsigned char img[BW * BH * 4], front[BW * BH * 4], back[BW * BH * 4], obj[BW * BH * 4];
    for (int i = 0; i < BW * BH * 4; i++) img[i] = (unsigned char)(i * 7 + i / 4);
    glWindowPos2i(0, 0);
    glDrawPixels(BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, img);
    bind_fb(GL_DRAW_FRAMEBUFFER, 0);
    glDrawBuffer(GL_FRONT_AND_BACK);
    blit(0, 0, BW, BH, BW, 0, 0, BH, GL_COLOR_BUFFER_BIT, GL_NEAREST); /* mirrored in x */
    CHECK_ERROR(GL_NO_ERROR);
    bind_fb(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_FRONT);
    glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, front);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, back);
    int fbad = 0, bbad = 0;
    for (int y = 0; y < BH; y++)
        for (int x = 0; x < BW; x++) {
            const unsigned char *want = img + 4 * (y * BW + (BW - 1 - x));
            fbad += memcmp(front + 4 * (y * BW + x), want, 4) != 0;
            bbad += memcmp(back + 4 * (y * BW + x), want, 4) != 0;
        }
    CHECK(fbad == 0 && bbad == 0, "FRONT_AND_BACK: %d front and %d back pixels differ", fbad, bbad);
    /* the back buffer as source, into the object, mirrored back */
    glDrawBuffer(GL_BACK);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT); /* the back buffer now 0; the front keeps the image */
    glReadBuffer(GL_FRONT);
    bind_fb(GL_DRAW_FRAMEBUFFER, fb);
    blit(0, 0, BW, BH, BW, 0, 0, BH, GL_COLOR_BUFFER_BIT, GL_LINEAR); /* same size: no filtering */
    CHECK_ERROR(GL_NO_ERROR);
    bind_fb(GL_READ_FRAMEBUFFER, fb);
    glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, obj);
    CHECK(!memcmp(obj, img, sizeof img), "FRONT to an object: the image back");
    bind_fb(GL_FRAMEBUFFER, 0);
    glXMakeContextCurrent(dpy, None, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyPbuffer(dpy, pb);
}

int main(void)
{
    dpy = XOpenDisplay(NULL);
    if (!dpy) {
        fprintf(stderr, "test_glx: no X display (run under tests/glx/xvfb.sh)\n");
        return 1;
    }
    screen = DefaultScreen(dpy);
    test_queries();
    test_visuals();
    test_fbconfigs();
    test_visual_is_one_config();
    test_double_buffered();
    test_single_buffered();
    test_pixmap_and_pbuffer();
    test_contexts();
    test_context_versions();
    test_procs();
    test_xfont();
    test_depth32();
    test_blit_front_and_back();
    /* closing the display with a context current: the context lets go */
    GLXFBConfig cfg = config_with(True, 0);
    int pa[] = { GLX_PBUFFER_WIDTH, 4, GLX_PBUFFER_HEIGHT, 4, None };
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pa);
    GLXContext ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    glXMakeContextCurrent(dpy, pb, pb, ctx);
    glXDestroyContext(dpy, ctx); /* current: it goes when released */
    XCloseDisplay(dpy);
    CHECK(glXGetCurrentContext() == NULL, "no context is current after XCloseDisplay");
    glClear(GL_COLOR_BUFFER_BIT); /* no context: nothing happens */
    glFlush();
    return check_finish("test_glx");
}
