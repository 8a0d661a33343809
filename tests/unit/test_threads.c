/* test_threads.c: contexts on several threads at once (issue 8).
 *
 * - Four threads, each with its own context, draw a lit scene at the same
 *   time, frame after frame; every frame must equal, byte for byte, the
 *   one the main thread drew alone.
 * - A context is current on one thread at a time: OSMesaMakeCurrent of a
 *   context current on another thread fails and changes nothing of it;
 *   released there, it can be made current here.
 * - Destroying a context that is current on another thread leaves it to
 *   that thread until it lets it go (then it is freed: no use after free,
 *   no leak, which the ASan tree checks).
 * - Display lists shared by four contexts: two threads compile and
 *   replace lists while two others call them, all at once. Every call
 *   draws one whole version of the list.
 * - Texture objects shared by four contexts: two threads bind shared
 *   textures and draw with them while two others make, fill and delete
 *   their own in the same name table; a texture deleted while bound in
 *   another context stays there, whole.
 *
 * The tree built with ThreadSanitizer runs this too; any report fails it.
 * Checks are counted on the main thread only (check.h is not atomic). */
#include "../common/check.h"
#include "../common/lit_sphere.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>

enum { W = 64, H = 64, FRAMES = 12, THREADS = 4 };

static void scene(int frame)
{
    lit_sphere(frame, 16);
    glFinish();
}

static uint8_t reference[FRAMES][W * H * 4];

struct worker { int index, mismatches, failed; };

static void *draw_frames(void *arg)
{
    struct worker *w = arg;
    static _Thread_local uint8_t buf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) {
        w->failed = 1;
        return NULL;
    }
    for (int round = 0; round < 3; round++)
        for (int f = 0; f < FRAMES; f++) {
            scene(f);
            w->mismatches += memcmp(buf, reference[f], sizeof buf) != 0;
        }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return NULL;
}

static void test_parallel_contexts(void)
{
    static uint8_t buf[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    CHECK(c && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H), "the reference context");
    for (int f = 0; f < FRAMES; f++) {
        scene(f);
        memcpy(reference[f], buf, sizeof buf);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    pthread_t t[THREADS];
    struct worker w[THREADS];
    for (int i = 0; i < THREADS; i++) {
        w[i] = (struct worker){ i, 0, 0 };
        pthread_create(&t[i], NULL, draw_frames, &w[i]);
    }
    for (int i = 0; i < THREADS; i++) {
        pthread_join(t[i], NULL);
        CHECK(!w[i].failed && w[i].mismatches == 0, "thread %d: %d of %d frames differ from the reference%s", i,
              w[i].mismatches, 3 * FRAMES, w[i].failed ? " (no context)" : "");
    }
}

/* ---- one context, two threads ---- */

static atomic_int step;
static void wait_step(int s) { while (atomic_load(&step) < s) sched_yield(); }

struct holder { OSMesaContext c; uint8_t *buf; GLboolean again; int pixel_after; };

/* Thread B: makes the context current while A holds it (must fail), then
 * after A lets it go (must succeed). */
static void *other_thread(void *arg)
{
    struct holder *h = arg;
    static uint8_t mine[16 * 16 * 4];
    wait_step(1);
    GLboolean stolen = OSMesaMakeCurrent(h->c, mine, GL_UNSIGNED_BYTE, 16, 16);
    h->pixel_after = stolen; /* read by the main thread after the join */
    atomic_store(&step, 2);
    wait_step(3);
    h->again = OSMesaMakeCurrent(h->c, mine, GL_UNSIGNED_BYTE, 16, 16);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    return NULL;
}

static void test_one_thread_at_a_time(void)
{
    static uint8_t buf[W * H * 4];
    struct holder h = { OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL), buf, 0, 0 };
    CHECK(h.c && OSMesaMakeCurrent(h.c, buf, GL_UNSIGNED_BYTE, W, H), "current here");
    pthread_t t;
    pthread_create(&t, NULL, other_thread, &h);
    atomic_store(&step, 1);
    wait_step(2);
    /* the other thread's attempt failed: the context is still this one's,
     * on this buffer, at this size */
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    GLint w = 0, hh = 0, vp[4];
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &hh);
    glGetIntegerv(GL_VIEWPORT, vp);
    int red = buf[0] == 255 && buf[1] == 0 && buf[(W * H - 1) * 4] == 255;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    atomic_store(&step, 3);
    pthread_join(t, NULL);
    CHECK(h.pixel_after == 0, "OSMesaMakeCurrent of a context current on another thread failed");
    CHECK(w == W && hh == H && vp[2] == W && red, "it left the context alone: %dx%d, viewport %d, red %d", w, hh,
          vp[2], red);
    CHECK(h.again, "released here, it can be made current there");
    OSMesaDestroyContext(h.c);
}

/* ---- destroyed while current elsewhere ---- */

static void *hold_and_draw(void *arg)
{
    struct holder *h = arg;
    static uint8_t mine[16 * 16 * 4];
    if (!OSMesaMakeCurrent(h->c, mine, GL_UNSIGNED_BYTE, 16, 16))
        return NULL;
    atomic_store(&step, 11);
    wait_step(12);
    /* destroyed by the main thread meanwhile: still this thread's */
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    h->again = mine[2] == 255 && OSMesaGetCurrentContext() == h->c;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0); /* now it is freed */
    return NULL;
}

static void test_destroy_elsewhere(void)
{
    struct holder h = { OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL), NULL, 0, 0 };
    pthread_t t;
    atomic_store(&step, 10);
    pthread_create(&t, NULL, hold_and_draw, &h);
    wait_step(11);
    OSMesaDestroyContext(h.c);
    atomic_store(&step, 12);
    pthread_join(t, NULL);
    CHECK(h.again, "a context destroyed while current on another thread stays usable there until released");
}

/* ---- shared display lists ---- */

enum { LISTS = 8, ROUNDS = 60 };
static OSMesaContext shared_root;
struct list_worker { int index, bad; };

static void compile_list(GLuint name, int version)
{
    glNewList(name, GL_COMPILE);
    glColor3ub((GLubyte)(name * 16), (GLubyte)version, 200);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glEndList();
}

/* A context sharing shared_root's lists and textures, current on this
 * thread with an 8x8 buffer; NULL if not. */
static OSMesaContext sharer(uint8_t *buf)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, shared_root);
    if (c && !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 8, 8)) {
        OSMesaDestroyContext(c);
        c = NULL;
    }
    return c;
}

static void *list_thread(void *arg)
{
    struct list_worker *w = arg;
    static _Thread_local uint8_t buf[8 * 8 * 4];
    OSMesaContext c = sharer(buf);
    if (!c) {
        w->bad = -1;
        return NULL;
    }
    for (int r = 0; r < ROUNDS; r++)
        for (GLuint l = 1; l <= LISTS; l++) {
            if (w->index < 2) { /* compilers: new versions */
                compile_list(l, 1 + (r * 2 + w->index) % 250);
            } else {            /* callers: a whole version each time */
                glClearColor(0, 0, 0, 0);
                glClear(GL_COLOR_BUFFER_BIT);
                glCallList(l);
                glFinish();
                for (int p = 0; p < 8 * 8; p++)
                    if (buf[4 * p] != l * 16 || buf[4 * p + 1] == 0 || buf[4 * p + 1] > 250 ||
                        buf[4 * p + 1] != buf[1] || buf[4 * p + 2] != 200)
                        w->bad++;
            }
        }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return NULL;
}

static void test_shared_lists(void)
{
    static uint8_t buf[8 * 8 * 4];
    shared_root = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(shared_root && OSMesaMakeCurrent(shared_root, buf, GL_UNSIGNED_BYTE, 8, 8), "the sharing root");
    for (GLuint l = 1; l <= LISTS; l++) compile_list(l, 1);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    pthread_t t[4];
    struct list_worker w[4];
    for (int i = 0; i < 4; i++) {
        w[i] = (struct list_worker){ i, 0 };
        pthread_create(&t[i], NULL, list_thread, &w[i]);
    }
    for (int i = 0; i < 4; i++) {
        pthread_join(t[i], NULL);
        CHECK(w[i].bad == 0, "list thread %d: %d pixels not of one whole version", i, w[i].bad);
    }
    OSMesaDestroyContext(shared_root);
}

/* ---- shared texture objects ---- */

enum { TEXTURES = 4, TEX_ROUNDS = 200 };
static GLuint shared_textures[TEXTURES];

/* A 2x2 texture of one colour, (40 i + 20, 100, 7) for texture i. */
static void define_texture(GLuint name, int i)
{
    GLubyte texels[2 * 2 * 4];
    for (int p = 0; p < 4; p++) {
        texels[4 * p] = (GLubyte)(40 * i + 20);
        texels[4 * p + 1] = 100;
        texels[4 * p + 2] = 7;
        texels[4 * p + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
}

static void textured_quad(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
}

/* Two threads bind the shared textures and draw with them; the two others
 * make, fill, bind and delete textures of their own in the same table. */
static void *texture_thread(void *arg)
{
    struct list_worker *w = arg;
    static _Thread_local uint8_t buf[8 * 8 * 4];
    OSMesaContext c = sharer(buf);
    if (!c) {
        w->bad = -1;
        return NULL;
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (int r = 0; r < TEX_ROUNDS; r++) {
        if (w->index < 2) {
            int i = (r + w->index) % TEXTURES;
            glBindTexture(GL_TEXTURE_2D, shared_textures[i]);
            textured_quad();
            glFinish();
            for (int p = 0; p < 8 * 8; p++)
                if (buf[4 * p] != 40 * i + 20 || buf[4 * p + 1] != 100 || buf[4 * p + 2] != 7)
                    w->bad++;
            if (!glIsTexture(shared_textures[i]))
                w->bad++;
        } else {
            GLuint mine[3];
            glGenTextures(3, mine);
            for (int k = 0; k < 3; k++)
                define_texture(mine[k], k);
            GLboolean resident[3];
            if (!glAreTexturesResident(3, mine, resident))
                w->bad++;
            glBindTexture(GL_TEXTURE_2D, shared_textures[r % TEXTURES]); /* bound here too */
            glDeleteTextures(3, mine);
        }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return NULL;
}

static void test_shared_textures(void)
{
    static uint8_t buf[8 * 8 * 4];
    shared_root = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    CHECK(shared_root && OSMesaMakeCurrent(shared_root, buf, GL_UNSIGNED_BYTE, 8, 8), "the sharing root");
    glGenTextures(TEXTURES, shared_textures);
    for (int i = 0; i < TEXTURES; i++)
        define_texture(shared_textures[i], i);
    glBindTexture(GL_TEXTURE_2D, 0);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    pthread_t t[4];
    struct list_worker w[4];
    for (int i = 0; i < 4; i++) {
        w[i] = (struct list_worker){ i, 0 };
        pthread_create(&t[i], NULL, texture_thread, &w[i]);
    }
    for (int i = 0; i < 4; i++) {
        pthread_join(t[i], NULL);
        CHECK(w[i].bad == 0, "texture thread %d: %d wrong pixels or answers", i, w[i].bad);
    }
    /* deleted while bound elsewhere: the other context keeps the object */
    OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, shared_root);
    CHECK(other && OSMesaMakeCurrent(other, buf, GL_UNSIGNED_BYTE, 8, 8), "another sharer");
    glBindTexture(GL_TEXTURE_2D, shared_textures[1]);
    CHECK(OSMesaMakeCurrent(shared_root, buf, GL_UNSIGNED_BYTE, 8, 8), "the root again");
    glDeleteTextures(TEXTURES, shared_textures);
    CHECK(!glIsTexture(shared_textures[1]), "a deleted name is a texture");
    CHECK(OSMesaMakeCurrent(other, buf, GL_UNSIGNED_BYTE, 8, 8), "back to the other");
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    textured_quad();
    glFinish();
    CHECK(buf[0] == 60 && buf[1] == 100 && buf[2] == 7, "the object bound elsewhere went with its name: %u %u %u",
          buf[0], buf[1], buf[2]);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(other);
    OSMesaDestroyContext(shared_root);
}

int main(void)
{
    test_parallel_contexts();
    test_one_thread_at_a_time();
    test_destroy_elsewhere();
    test_shared_lists();
    test_shared_textures();
    return check_finish("test_threads");
}
