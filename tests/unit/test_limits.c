/* test_limits.c: resource limits (issue 8). Every GL_MAX_* limit is
 * reached, then passed by one, which gets the error the specification
 * names; draws of hundreds of millions of elements, viewports and buffers
 * past GL_MAX_VIEWPORT_DIMS, and a display list grown to millions of
 * commands either work or are GL_OUT_OF_MEMORY, and ilumina is usable
 * afterwards. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS, MAP_NORESERVE */
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>
#include <sys/mman.h>

enum { N = 300000000 }; /* elements in the huge draws */
static uint8_t buf[16 * 16 * 4];

static GLint get(GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
}

/* A small draw still lands: ilumina is usable. */
static int draws(void)
{
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glFinish();
    return buf[0] == 255 && buf[sizeof buf - 2] == 255 && glGetError() == GL_NO_ERROR;
}

/* Memory for n elements of `size` bytes that costs nothing until touched. */
static void *lazy(size_t n, size_t size)
{
    void *p = mmap(NULL, n * size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    return p == MAP_FAILED ? NULL : p;
}

static void test_huge_draws(void)
{
    float *colors = lazy(N, 3 * sizeof(float));
    GLuint *indices = lazy(N, sizeof(GLuint));
    CHECK(colors && indices, "address space for the huge arrays");
    if (!colors || !indices)
        return;
    /* without a vertex array no vertex is made (2.8): the last element's
     * colour becomes current, and only it is read */
    colors[3 * (size_t)(N - 1)] = 0.25f;
    colors[3 * 5 + 1] = 0.5f;
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glDrawArrays(GL_TRIANGLES, 0, N);
    CHECK_ERROR(GL_NO_ERROR);
    float c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 0.25f && c[1] == 0.0f, "glDrawArrays of %d without vertices: the last colour (%g %g)", N, c[0],
          c[1]);
    indices[N - 1] = 5;
    glDrawElements(GL_POINTS, N, GL_UNSIGNED_INT, indices);
    CHECK_ERROR(GL_NO_ERROR);
    glGetFloatv(GL_CURRENT_COLOR, c);
    CHECK(c[0] == 0.0f && c[1] == 0.5f, "glDrawElements of %d without vertices: element 5's colour", N);
    /* with one: drawn, or GL_OUT_OF_MEMORY (a batch is held to a quarter of
     * the machine's memory), and nothing else */
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, colors);
    glDrawArrays(GL_POINTS, 0, N);
    GLenum e = glGetError();
    CHECK(e == GL_OUT_OF_MEMORY || e == GL_NO_ERROR, "glDrawArrays of %d vertices: 0x%x", N, e);
    printf("glDrawArrays of %d vertices: %s\n", N, e == GL_OUT_OF_MEMORY ? "GL_OUT_OF_MEMORY" : "drawn");
    CHECK(draws(), "usable after the huge draw");
    munmap(colors, (size_t)N * 3 * sizeof(float));
    munmap(indices, (size_t)N * sizeof(GLuint));
}

static void test_viewport_and_buffers(OSMesaContext ctx)
{
    GLint max[2];
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max);
    glViewport(0, 0, 0x7fffffff, max[1] + 1);
    CHECK_ERROR(GL_NO_ERROR);
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    CHECK(vp[2] == max[0] && vp[3] == max[1], "2.11.1: a viewport is clamped to the maximum: %d x %d", vp[2], vp[3]);
    glViewport(0, 0, 16, 16);
    GLint mw = 0, mh = 0;
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
    CHECK(mw == max[0] && mh == max[1], "OSMESA_MAX_WIDTH/HEIGHT %d %d", mw, mh);
    static uint8_t row[16384 * 4 + 4];
    CHECK(!OSMesaMakeCurrent(ctx, row, GL_UNSIGNED_BYTE, mw + 1, 1), "a buffer one wider than the maximum is refused");
    CHECK(!OSMesaMakeCurrent(ctx, row, GL_UNSIGNED_BYTE, 1, mh + 1), "one taller too");
    CHECK(mw <= 16384 && OSMesaMakeCurrent(ctx, row, GL_UNSIGNED_BYTE, mw, 1), "the widest buffer is taken");
    CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16), "and the small one again");
    glViewport(0, 0, 16, 16);
}

/* Push until the limit, then once more: GL_STACK_OVERFLOW, and the depth stays. */
static void stack(const char *name, GLenum depth_pname, GLenum max_pname, void (*push)(void), void (*pop)(void))
{
    GLint max = get(max_pname), d0 = get(depth_pname);
    for (GLint i = d0; i < max; i++) push();
    CHECK(glGetError() == GL_NO_ERROR && get(depth_pname) == max, "%s: pushed to %d", name, max);
    push();
    CHECK_ERROR(GL_STACK_OVERFLOW);
    CHECK(get(depth_pname) == max, "%s: the depth stays at %d", name, max);
    for (GLint i = d0; i < max; i++) pop();
    CHECK(get(depth_pname) == d0, "%s: popped back", name);
    pop();
    if (d0 == 1 || d0 == 0)
        CHECK_ERROR(GL_STACK_UNDERFLOW);
}
static void push_matrix(void) { glPushMatrix(); }
static void pop_matrix(void) { glPopMatrix(); }
static void push_attrib(void) { glPushAttrib(GL_ALL_ATTRIB_BITS); }
static void pop_attrib(void) { glPopAttrib(); }
static void push_client(void) { glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); }
static void pop_client(void) { glPopClientAttrib(); }
static void push_name(void) { glPushName(1); }
static void pop_name(void) { glPopName(); }

static void test_max_limits(void)
{
    glMatrixMode(GL_MODELVIEW);
    stack("modelview", GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, push_matrix, pop_matrix);
    glMatrixMode(GL_PROJECTION);
    stack("projection", GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, push_matrix, pop_matrix);
    glMatrixMode(GL_TEXTURE);
    stack("texture", GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, push_matrix, pop_matrix);
    glMatrixMode(GL_MODELVIEW);
    stack("attrib", GL_ATTRIB_STACK_DEPTH, GL_MAX_ATTRIB_STACK_DEPTH, push_attrib, pop_attrib);
    stack("client attrib", GL_CLIENT_ATTRIB_STACK_DEPTH, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, push_client, pop_client);
    GLuint sel[64];
    glSelectBuffer(64, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    stack("name", GL_NAME_STACK_DEPTH, GL_MAX_NAME_STACK_DEPTH, push_name, pop_name);
    glRenderMode(GL_RENDER);
    glGetError();

    float one[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT0 + (GLenum)get(GL_MAX_LIGHTS) - 1, GL_DIFFUSE, one);
    CHECK_ERROR(GL_NO_ERROR);
    glLightfv(GL_LIGHT0 + (GLenum)get(GL_MAX_LIGHTS), GL_DIFFUSE, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    double plane[4] = { 1, 0, 0, 0 };
    glClipPlane(GL_CLIP_PLANE0 + (GLenum)get(GL_MAX_CLIP_PLANES) - 1, plane);
    CHECK_ERROR(GL_NO_ERROR);
    glClipPlane(GL_CLIP_PLANE0 + (GLenum)get(GL_MAX_CLIP_PLANES), plane);
    CHECK_ERROR(GL_INVALID_ENUM);
    glActiveTexture(GL_TEXTURE0 + (GLenum)get(GL_MAX_TEXTURE_UNITS) - 1);
    CHECK_ERROR(GL_NO_ERROR);
    glActiveTexture(GL_TEXTURE0 + (GLenum)get(GL_MAX_TEXTURE_UNITS));
    CHECK_ERROR(GL_INVALID_ENUM);
    glActiveTexture(GL_TEXTURE0);

    /* textures at the limit through the proxies (no memory), past it an error */
    static const struct { GLenum proxy; GLenum max; int dims; } tex[] = {
        { GL_PROXY_TEXTURE_2D, GL_MAX_TEXTURE_SIZE, 2 },
        { GL_PROXY_TEXTURE_3D, GL_MAX_3D_TEXTURE_SIZE, 3 },
        { GL_PROXY_TEXTURE_CUBE_MAP, GL_MAX_CUBE_MAP_TEXTURE_SIZE, 2 },
    };
    for (unsigned i = 0; i < sizeof tex / sizeof tex[0]; i++) {
        GLint m = get(tex[i].max), w = 0;
        if (tex[i].dims == 2)
            glTexImage2D(tex[i].proxy, 0, GL_RGBA, m, m, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        else
            glTexImage3D(tex[i].proxy, 0, GL_RGBA, m, m, m, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGetTexLevelParameteriv(tex[i].proxy, 0, GL_TEXTURE_WIDTH, &w);
        CHECK(glGetError() == GL_NO_ERROR && w == m, "proxy 0x%x at its limit %d: width %d", tex[i].proxy, m, w);
        if (tex[i].proxy == GL_PROXY_TEXTURE_CUBE_MAP) /* faces are square */
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, m * 2, m * 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        else if (tex[i].dims == 2)
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, m * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        else
            glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, m * 2, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        CHECK_ERROR(GL_INVALID_VALUE);
    }

    GLint order = get(GL_MAX_EVAL_ORDER);
    static GLfloat points[64 * 4];
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, order, points);
    CHECK_ERROR(GL_NO_ERROR);
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, order + 1, points);
    CHECK_ERROR(GL_INVALID_VALUE);
    GLint table = get(GL_MAX_PIXEL_MAP_TABLE);
    static GLfloat map[1024];
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, table, map);
    CHECK_ERROR(GL_NO_ERROR);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, table + 1, map);
    CHECK_ERROR(GL_INVALID_VALUE);

    /* lists nested past GL_MAX_LIST_NESTING: the deeper calls are ignored (5.4), no error */
    GLint nesting = get(GL_MAX_LIST_NESTING);
    GLuint base = glGenLists(nesting + 2);
    for (GLint i = 0; i < nesting + 1; i++) {
        glNewList(base + (GLuint)i, GL_COMPILE);
        glTranslatef(1, 0, 0);
        glCallList(base + (GLuint)i + 1);
        glEndList();
    }
    glNewList(base + (GLuint)nesting + 1, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glEndList();
    glLoadIdentity();
    glCallList(base);
    CHECK_ERROR(GL_NO_ERROR);
    float m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    CHECK(m[12] == (float)nesting, "nesting %d: %g translations ran", nesting, m[12]);
    glLoadIdentity();
    glDeleteLists(base, nesting + 2);
}

static void test_long_list(void)
{
    /* a list that grows to millions of commands: compiled, or out of memory */
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    for (int i = 0; i < 3000000; i++) glVertex2f(2, 2); /* outside the window */
    glEnd();
    glEndList();
    GLenum e = glGetError();
    CHECK(e == GL_NO_ERROR || e == GL_OUT_OF_MEMORY, "a list of 3 million vertices: 0x%x", e);
    glCallList(1);
    CHECK_ERROR(GL_NO_ERROR);
    glDeleteLists(1, 1);
    CHECK(draws(), "usable after the long list");
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    CHECK(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16), "context");
    test_viewport_and_buffers(ctx);
    test_max_limits();
    test_huge_draws();
    test_long_list();
    CHECK(draws(), "usable at the end");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return check_finish("test_limits");
}
