/* test_buffers.c: buffer objects (GL 1.5 section 2.9, ARB_vertex_buffer_object).
 *
 * - The same geometry drawn from client arrays and from buffers (at an
 *   offset, through every draw: glDrawArrays, glDrawElements with indices
 *   of each type from the client and from an element buffer,
 *   glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements,
 *   glArrayElement, glInterleavedArrays, and a display list compiled from
 *   buffers whose contents then change) gives byte-identical images, and
 *   known pixels have their exact colours.
 * - The state: table 2.7's buffer state, table 6.8's bindings (each
 *   array's captured when its pointer command is made), glGetPointerv's
 *   offset, glPushClientAttrib, share lists, deletion while bound.
 * - Every error 2.9 names, and ilumina's choice for ranges past a buffer's
 *   end and mapped buffers (GL_INVALID_OPERATION, nothing drawn: README,
 *   docs/mesa-differences.md). */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define W 32
#define H 32
static unsigned char fb[W * H * 4];

/* a vertex as the arrays hold it: 36 bytes */
struct vtx { GLfloat pos[3], normal[3], tex[2]; GLubyte color[4]; };
#define NV 6
static const struct vtx verts[NV] = {
    /* a red triangle at the lower left, a shaded one at the upper right */
    { { -0.9f, -0.9f, 0 }, { 0, 0, 1 }, { 0, 0 }, { 255, 0, 0, 255 } },
    { { 0.1f, -0.9f, 0 }, { 0, 0, 1 }, { 1, 0 }, { 255, 0, 0, 255 } },
    { { -0.9f, 0.1f, 0 }, { 0, 0, 1 }, { 0, 1 }, { 255, 0, 0, 255 } },
    { { 0.9f, 0.9f, 0 }, { 0, 0.6f, 0.8f }, { 1, 1 }, { 0, 255, 0, 255 } },
    { { -0.1f, 0.9f, 0 }, { 0.6f, 0, 0.8f }, { 0, 1 }, { 0, 0, 255, 255 } },
    { { 0.9f, -0.1f, 0 }, { 0, 0, 1 }, { 1, 0 }, { 255, 255, 255, 255 } },
};
#define VOFF 16 /* where the vertices start in the array buffer */
static const GLubyte idx8[NV] = { 2, 0, 1, 5, 3, 4 };
static const GLushort idx16[NV] = { 2, 0, 1, 5, 3, 4 };
static const GLuint idx32[NV] = { 2, 0, 1, 5, 3, 4 };
#define IOFF 8 /* where each index list starts in the element buffer */

static GLuint vbuf, ebuf8, ebuf16, ebuf32;

/* the arrays' pointers: into verts (base NULL) or at VOFF in vbuf */
static void pointers(int from_buffer)
{
    glBindBuffer(GL_ARRAY_BUFFER, from_buffer ? vbuf : 0);
    const char *base = from_buffer ? (const char *)(uintptr_t)VOFF : (const char *)verts;
    glVertexPointer(3, GL_FLOAT, sizeof(struct vtx), base + offsetof(struct vtx, pos));
    glNormalPointer(GL_FLOAT, sizeof(struct vtx), base + offsetof(struct vtx, normal));
    glTexCoordPointer(2, GL_FLOAT, sizeof(struct vtx), base + offsetof(struct vtx, tex));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), base + offsetof(struct vtx, color));
    glBindBuffer(GL_ARRAY_BUFFER, 0); /* the arrays keep their own bindings */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

/* state 0: unlit colours; 1: lit, textured */
static void state(int lit)
{
    static const GLubyte tex[4 * 4] = { 255, 255, 255, 255, 128, 128, 128, 255, 64, 192, 32, 255, 200, 100, 50, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    if (lit) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_TEXTURE_2D);
    } else {
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_2D);
    }
}

enum draw { D_ARRAYS, D_ELEMENTS8, D_ELEMENTS16, D_ELEMENTS32, D_RANGE, D_MULTI_ARRAYS, D_MULTI_ELEMENTS,
            D_ARRAY_ELEMENT, D_LIST, D_DRAWS };
static const char *const draw_names[D_DRAWS] = { "DrawArrays", "DrawElements(ubyte)", "DrawElements(ushort)",
    "DrawElements(uint)", "DrawRangeElements", "MultiDrawArrays", "MultiDrawElements", "ArrayElement", "a list" };

/* draw d with the arrays from client memory or from buffers (indices
 * too: from the element buffers at IOFF) */
static void draw(enum draw d, int from_buffer)
{
    const void *i8 = from_buffer ? (const void *)(uintptr_t)IOFF : idx8;
    const void *i16 = from_buffer ? (const void *)(uintptr_t)IOFF : idx16;
    const void *i32 = from_buffer ? (const void *)(uintptr_t)IOFF : idx32;
    pointers(from_buffer);
    switch (d) {
    case D_ARRAYS: glDrawArrays(GL_TRIANGLES, 0, NV); break;
    case D_ELEMENTS8: glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf8 : 0); glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_BYTE, i8); break;
    case D_ELEMENTS16: glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf16 : 0); glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_SHORT, i16); break;
    case D_ELEMENTS32: glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf32 : 0); glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_INT, i32); break;
    case D_RANGE: glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf16 : 0); glDrawRangeElements(GL_TRIANGLES, 0, 5, NV, GL_UNSIGNED_SHORT, i16); break;
    case D_MULTI_ARRAYS: {
        GLint first[2] = { 0, 3 };
        GLsizei count[2] = { 3, 3 };
        glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
        break;
    }
    case D_MULTI_ELEMENTS: {
        GLsizei count[2] = { 3, 3 };
        const void *ind[2] = { i8, (const char *)i8 + 3 };
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf8 : 0);
        glMultiDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_BYTE, ind, 2);
        break;
    }
    case D_ARRAY_ELEMENT:
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < NV; i++) glArrayElement(idx8[i]);
        glEnd();
        break;
    case D_LIST: {
        /* compiled from the buffers (5.4: dereferenced at compile time),
         * which then change: the list draws what they held */
        GLuint list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, from_buffer ? ebuf32 : 0);
        glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_INT, i32);
        glEndList();
        if (from_buffer) {
            static const unsigned char junk[sizeof verts] = { 0 };
            glBindBuffer(GL_ARRAY_BUFFER, vbuf);
            glBufferSubData(GL_ARRAY_BUFFER, VOFF, sizeof verts, junk);
            glBindBuffer(GL_ARRAY_BUFFER, 0);
        }
        glCallList(list);
        glDeleteLists(list, 1);
        if (from_buffer) { /* back as they were */
            glBindBuffer(GL_ARRAY_BUFFER, vbuf);
            glBufferSubData(GL_ARRAY_BUFFER, VOFF, sizeof verts, verts);
            glBindBuffer(GL_ARRAY_BUFFER, 0);
        }
        break;
    }
    case D_DRAWS: break;
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static void render(enum draw d, int from_buffer, int lit, unsigned char *out)
{
    state(lit);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw(d, from_buffer);
    glFinish();
    memcpy(out, fb, sizeof fb);
}

static const unsigned char *pixel(const unsigned char *img, int x, int y) { return img + ((size_t)y * W + (size_t)x) * 4; }

static int lit_pixels(const unsigned char *img)
{
    int n = 0;
    for (int i = 0; i < W * H; i++) n += img[i * 4] || img[i * 4 + 1] || img[i * 4 + 2];
    return n;
}

static void images(void)
{
    static unsigned char a[sizeof fb], b[sizeof fb];
    for (int lit = 0; lit < 2; lit++)
        for (int d = 0; d < D_DRAWS; d++) {
            render((enum draw)d, 0, lit, a);
            CHECK_ERROR(GL_NO_ERROR);
            render((enum draw)d, 1, lit, b);
            CHECK_ERROR(GL_NO_ERROR);
            CHECK(memcmp(a, b, sizeof a) == 0, "%s (lit %d): the images from client arrays and from buffers differ",
                  draw_names[d], lit);
            CHECK(lit_pixels(b) > 100, "%s (lit %d): %d pixels drawn", draw_names[d], lit, lit_pixels(b));
            /* (4, 4) is inside the red triangle, (4, 28) outside both */
            const unsigned char *p = pixel(b, 4, 4), *q = pixel(b, 4, 28);
            if (!lit)
                CHECK(p[0] == 255 && p[1] == 0 && p[2] == 0 && p[3] == 255, "%s: (4, 4) is %d %d %d %d", draw_names[d],
                      p[0], p[1], p[2], p[3]);
            CHECK(q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0, "%s: (4, 28) is %d %d %d %d", draw_names[d], q[0],
                  q[1], q[2], q[3]);
        }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    state(0);

    /* glInterleavedArrays with a buffer bound: its pointer is an offset,
     * and every array it sets takes the binding (2.9.1) */
    struct { GLubyte c[4]; GLfloat v[3]; } il[NV];
    for (int i = 0; i < NV; i++) {
        memcpy(il[i].c, verts[i].color, 4);
        memcpy(il[i].v, verts[i].pos, sizeof il[i].v);
    }
    GLuint ib;
    glGenBuffers(1, &ib);
    glBindBuffer(GL_ARRAY_BUFFER, ib);
    glBufferData(GL_ARRAY_BUFFER, 4 + sizeof il, NULL, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 4, sizeof il, il);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glInterleavedArrays(GL_C4UB_V3F, 0, il);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    glFinish();
    memcpy(a, fb, sizeof fb);
    glBindBuffer(GL_ARRAY_BUFFER, ib);
    glInterleavedArrays(GL_C4UB_V3F, 0, (const void *)(uintptr_t)4);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLint bind = -1;
    glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &bind);
    CHECK(bind == (GLint)ib, "glInterleavedArrays: COLOR_ARRAY_BUFFER_BINDING %d", bind);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &bind);
    CHECK(bind == (GLint)ib, "glInterleavedArrays: VERTEX_ARRAY_BUFFER_BINDING %d", bind);
    void *p = NULL;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (void *)(uintptr_t)8, "glInterleavedArrays: VERTEX_ARRAY_POINTER %p (offset 4 + 4)", p);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    glFinish();
    memcpy(b, fb, sizeof fb);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(memcmp(a, b, sizeof a) == 0, "glInterleavedArrays: the images from client memory and from a buffer differ");
    CHECK(pixel(b, 4, 4)[0] == 255 && pixel(b, 4, 4)[1] == 0, "glInterleavedArrays: (4, 4)");
    glDeleteBuffers(1, &ib);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* table 2.7 and table 6.8 */
static void state_queries(void)
{
    GLuint b[3];
    glGenBuffers(3, b);
    CHECK(b[0] && b[1] && b[2] && b[0] != b[1] && b[1] != b[2] && b[0] != b[2], "glGenBuffers: %u %u %u", b[0], b[1], b[2]);
    CHECK(!glIsBuffer(b[0]), "a generated name is not a buffer until bound");
    CHECK(!glIsBuffer(0), "0 is no buffer");
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    CHECK(glIsBuffer(b[0]) && glIsBufferARB(b[0]), "a bound name is a buffer");
    GLint v = -1;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v); CHECK(v == 0, "initial BUFFER_SIZE %d", v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v); CHECK(v == GL_STATIC_DRAW, "initial BUFFER_USAGE 0x%x", v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v); CHECK(v == GL_READ_WRITE, "initial BUFFER_ACCESS 0x%x", v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v); CHECK(v == GL_FALSE, "initial BUFFER_MAPPED %d", v);
    void *p = (void *)1;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p); CHECK(p == NULL, "initial BUFFER_MAP_POINTER %p", p);
    CHECK_ERROR(GL_NO_ERROR);

    /* data, usage, sub-data and read-back */
    static const GLubyte bytes[10] = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 };
    glBufferData(GL_ARRAY_BUFFER, 10, bytes, GL_DYNAMIC_COPY);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v); CHECK(v == 10, "BUFFER_SIZE %d", v);
    glGetBufferParameterivARB(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v); CHECK(v == GL_DYNAMIC_COPY, "BUFFER_USAGE 0x%x", v);
    static const GLubyte two[2] = { 77, 88 };
    glBufferSubData(GL_ARRAY_BUFFER, 8, 2, two);
    GLubyte got[10];
    memset(got, 0, sizeof got);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 10, got);
    static const GLubyte want[10] = { 1, 2, 3, 4, 5, 6, 7, 8, 77, 88 };
    CHECK(memcmp(got, want, 10) == 0, "glGetBufferSubData: %d .. %d", got[0], got[9]);
    CHECK_ERROR(GL_NO_ERROR);
    /* a store without data: zeros, ilumina's (the contents are undefined) */
    glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STREAM_READ);
    memset(got, 9, sizeof got);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, got);
    CHECK(got[0] == 0 && got[3] == 0 && got[4] == 9, "glBufferData(NULL): %d %d %d", got[0], got[3], got[4]);

    /* every usage */
    static const GLenum usages[] = { GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ,
                                     GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY };
    for (unsigned i = 0; i < sizeof usages / sizeof usages[0]; i++) {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, 0, NULL, usages[i]);
        CHECK_ERROR(GL_INVALID_OPERATION); /* nothing bound there */
        glBufferData(GL_ARRAY_BUFFER, 3, bytes, usages[i]);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
        CHECK(v == (GLint)usages[i], "usage 0x%x: 0x%x", usages[i], v);
        CHECK_ERROR(GL_NO_ERROR);
    }

    /* mapping: the store itself, every access */
    static const GLenum access[] = { GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE };
    for (int i = 0; i < 3; i++) {
        GLubyte *m = glMapBuffer(GL_ARRAY_BUFFER, access[i]);
        CHECK(m != NULL, "glMapBuffer(0x%x)", access[i]);
        if (!m) continue;
        CHECK(m[0] == 1 && m[2] == 3, "mapped contents %d %d", m[0], m[2]);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v); CHECK(v == (GLint)access[i], "BUFFER_ACCESS 0x%x", v);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v); CHECK(v == GL_TRUE, "BUFFER_MAPPED %d", v);
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p); CHECK(p == m, "BUFFER_MAP_POINTER %p, mapped %p", p, (void *)m);
        if (access[i] != GL_READ_ONLY) m[1] = (GLubyte)(50 + i);
        CHECK(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE, "glUnmapBuffer");
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v); CHECK(v == GL_FALSE, "BUFFER_MAPPED after unmap %d", v);
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p); CHECK(p == NULL, "BUFFER_MAP_POINTER after unmap");
        CHECK_ERROR(GL_NO_ERROR);
    }
    glGetBufferSubData(GL_ARRAY_BUFFER, 1, 1, got);
    CHECK(got[0] == 52, "written through the mapping: %d", got[0]);
    /* glBufferData unmaps (table 2.8's initial state: BUFFER_MAPPED false, access READ_WRITE) */
    glMapBufferARB(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    glBufferDataARB(GL_ARRAY_BUFFER, 2, bytes, GL_STATIC_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v); CHECK(v == GL_FALSE, "mapped after glBufferData %d", v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v); CHECK(v == GL_READ_WRITE, "access after glBufferData 0x%x", v);
    CHECK_ERROR(GL_NO_ERROR);

    /* the bindings: ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, and each array's,
     * captured when its pointer command is made */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[0], "ARRAY_BUFFER_BINDING %d", v);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[1], "ELEMENT_ARRAY_BUFFER_BINDING %d", v);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)(uintptr_t)4);
    glNormalPointer(GL_FLOAT, 0, (const void *)(uintptr_t)8);
    glColorPointer(3, GL_FLOAT, 0, (const void *)(uintptr_t)12);
    glIndexPointer(GL_FLOAT, 0, (const void *)(uintptr_t)16);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_FLOAT, 0, (const void *)(uintptr_t)20);
    glClientActiveTexture(GL_TEXTURE0);
    glEdgeFlagPointer(0, (const void *)(uintptr_t)24);
    glSecondaryColorPointer(3, GL_FLOAT, 0, (const void *)(uintptr_t)28);
    glFogCoordPointer(GL_FLOAT, 0, (const void *)(uintptr_t)32);
    glBindBuffer(GL_ARRAY_BUFFER, b[2]); /* later bindings change no array's */
    static const struct { GLenum binding, pointer; unsigned offset; } q[] = {
        { GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_POINTER, 4 },
        { GL_NORMAL_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_POINTER, 8 },
        { GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_POINTER, 12 },
        { GL_INDEX_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY_POINTER, 16 },
        { GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_POINTER, 24 },
        { GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_POINTER, 28 },
        { GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_FOG_COORD_ARRAY_POINTER, 32 },
    };
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) {
        GLint n = -1;
        GLfloat f = -1;
        glGetIntegerv(q[i].binding, &n);
        glGetFloatv(q[i].binding, &f);
        CHECK(n == (GLint)b[0] && f == (GLfloat)b[0], "0x%x: %d %g, want %u", q[i].binding, n, f, b[0]);
        glGetPointerv(q[i].pointer, &p);
        CHECK(p == (void *)(uintptr_t)q[i].offset, "0x%x: pointer %p, want the offset %u", q[i].pointer, p, q[i].offset);
    }
    /* TEXTURE_COORD_ARRAY_BUFFER_BINDING: the client active unit's */
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)vbuf, "unit 0's texcoord binding %d (images' last)", v);
    glClientActiveTexture(GL_TEXTURE1);
    glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[0], "unit 1's texcoord binding %d", v);
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p); CHECK(p == (void *)(uintptr_t)20, "unit 1's texcoord pointer %p", p);
    glClientActiveTexture(GL_TEXTURE0);
    CHECK_ERROR(GL_NO_ERROR);

    /* glPushClientAttrib(CLIENT_VERTEX_ARRAY_BIT) keeps every binding */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "a client pointer's binding %d", v);
    glPopClientAttrib();
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[2], "popped ARRAY_BUFFER_BINDING %d", v);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[1], "popped ELEMENT_ARRAY_BUFFER_BINDING %d", v);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[0], "popped VERTEX_ARRAY_BUFFER_BINDING %d", v);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p); CHECK(p == (void *)(uintptr_t)4, "popped pointer %p", p);
    /* the pixel-store bit alone leaves them */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glPopClientAttrib();
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[1], "ARRAY_BUFFER_BINDING after the pixel bit %d", v);
    /* a buffer deleted while pushed: its bindings are 0 when popped */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDeleteBuffers(1, &b[0]);
    glPopClientAttrib();
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "popped binding of a deleted buffer %d", v);
    CHECK(!glIsBuffer(b[0]), "a deleted buffer stays deleted after glPopClientAttrib");
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b[1], "the other binding %d", v);
    CHECK_ERROR(GL_NO_ERROR);

    /* deletion: the current context's bindings revert to 0, the array's too */
    glBindBuffer(GL_ARRAY_BUFFER, b[2]);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glDeleteBuffersARB(2, &b[1]);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "ARRAY_BUFFER_BINDING after delete %d", v);
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "ELEMENT_ARRAY_BUFFER_BINDING after delete %d", v);
    glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "VERTEX_ARRAY_BUFFER_BINDING after delete %d", v);
    CHECK(!glIsBuffer(b[1]) && !glIsBuffer(b[2]), "deleted");
    /* 0 and unused names are ignored */
    GLuint odd[2] = { 0, 123456 };
    glDeleteBuffers(2, odd);
    CHECK_ERROR(GL_NO_ERROR);
    /* a buffer without a store (BUFFER_SIZE 0) maps: 2.9 names no error
     * (Mesa: GL_INVALID_OPERATION, docs/mesa-differences.md) */
    GLuint empty;
    glGenBuffers(1, &empty);
    glBindBuffer(GL_ARRAY_BUFFER, empty);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE) != NULL, "mapping an empty buffer");
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE, "unmapping an empty buffer");
    glDeleteBuffers(1, &empty);
    /* KHR_debug labels a buffer (a name only generated is none yet) */
    GLuint named;
    glGenBuffers(1, &named);
    glObjectLabel(GL_BUFFER, named, -1, "early");
    CHECK_ERROR(GL_INVALID_VALUE);
    glBindBuffer(GL_ARRAY_BUFFER, named);
    glObjectLabel(GL_BUFFER, named, -1, "vertices");
    CHECK_ERROR(GL_NO_ERROR);
    char label[16] = { 0 };
    GLsizei len = -1;
    glGetObjectLabel(GL_BUFFER, named, sizeof label, &len, label);
    CHECK(len == 8 && strcmp(label, "vertices") == 0, "buffer label %d '%s'", len, label);
    glDeleteBuffers(1, &named);
    glGetObjectLabel(GL_BUFFER, named, sizeof label, &len, label);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* binding a name never generated makes its buffer (2.9) */
    glBindBuffer(GL_ARRAY_BUFFER, 4242);
    CHECK(glIsBuffer(4242), "glBindBuffer of an unused name");
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, (const GLuint[]){ 4242 });
    CHECK_ERROR(GL_NO_ERROR);
}

/* every error 2.9 names, and that a refused call changes nothing */
static void errors(void)
{
    GLuint b;
    glGenBuffers(-1, &b); CHECK_ERROR(GL_INVALID_VALUE);
    glDeleteBuffers(-1, &b); CHECK_ERROR(GL_INVALID_VALUE);
    glGenBuffers(1, &b);
    glBindBuffer(GL_TEXTURE_2D, b); CHECK_ERROR(GL_INVALID_ENUM);
    GLint v = -1;
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "a refused bind changed the binding to %d", v);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    static const GLubyte bytes[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    glBufferData(GL_ARRAY_BUFFER, 8, bytes, GL_STATIC_DRAW);

    /* glBufferData */
    glBufferData(GL_TEXTURE_2D, 4, bytes, GL_STATIC_DRAW); CHECK_ERROR(GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, 4, bytes, GL_STATIC_DRAW + 3); CHECK_ERROR(GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, 4, bytes, GL_FLOAT); CHECK_ERROR(GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, -1, bytes, GL_STATIC_DRAW); CHECK_ERROR(GL_INVALID_VALUE);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 4, bytes, GL_STATIC_DRAW); CHECK_ERROR(GL_INVALID_OPERATION);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW); CHECK_ERROR(GL_OUT_OF_MEMORY);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v); CHECK(v == 8, "refused glBufferData: size %d", v);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v); CHECK(v == GL_STATIC_DRAW, "refused glBufferData: usage 0x%x", v);

    /* glBufferSubData and glGetBufferSubData */
    GLubyte got[8] = { 0 };
    static const GLubyte z[8] = { 0 };
    for (int get = 0; get < 2; get++) {
        void (*sub)(GLenum, GLintptr, GLsizeiptr, const void *) = glBufferSubData;
        #define SUB(t, o, s) (get ? glGetBufferSubData(t, o, s, got) : sub(t, o, s, z))
        SUB(GL_TEXTURE_2D, 0, 1); CHECK_ERROR(GL_INVALID_ENUM);
        SUB(GL_ARRAY_BUFFER, -1, 1); CHECK_ERROR(GL_INVALID_VALUE);
        SUB(GL_ARRAY_BUFFER, 0, -1); CHECK_ERROR(GL_INVALID_VALUE);
        SUB(GL_ARRAY_BUFFER, 4, 5); CHECK_ERROR(GL_INVALID_VALUE);
        SUB(GL_ARRAY_BUFFER, 9, 0); CHECK_ERROR(GL_INVALID_VALUE);
        SUB(GL_ARRAY_BUFFER, INTPTR_MAX, 2); CHECK_ERROR(GL_INVALID_VALUE);
        SUB(GL_ELEMENT_ARRAY_BUFFER, 0, 1); CHECK_ERROR(GL_INVALID_OPERATION);
        SUB(GL_ARRAY_BUFFER, 8, 0); CHECK_ERROR(GL_NO_ERROR); /* the end itself */
        glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
        SUB(GL_ARRAY_BUFFER, 0, 1); CHECK_ERROR(GL_INVALID_OPERATION); /* mapped */
        glUnmapBuffer(GL_ARRAY_BUFFER);
        #undef SUB
    }
    CHECK(got[0] == 0, "a refused glGetBufferSubData wrote");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, got);
    CHECK(memcmp(got, bytes, 8) == 0, "a refused glBufferSubData wrote");
    CHECK_ERROR(GL_NO_ERROR);

    /* glMapBuffer, glUnmapBuffer */
    CHECK(glMapBuffer(GL_TEXTURE_2D, GL_READ_ONLY) == NULL, "bad target"); CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY + 3) == NULL, "bad access"); CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY) == NULL, "nothing bound"); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_FALSE, "unmap unmapped"); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER) == GL_FALSE, "unmap nothing"); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(glUnmapBuffer(GL_TEXTURE_2D) == GL_FALSE, "unmap bad target"); CHECK_ERROR(GL_INVALID_ENUM);
    void *m = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    CHECK(m != NULL, "map"); CHECK_ERROR(GL_NO_ERROR);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY) == NULL, "mapped twice"); CHECK_ERROR(GL_INVALID_OPERATION);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v); CHECK(v == GL_READ_ONLY, "a refused map changed the access");
    glUnmapBuffer(GL_ARRAY_BUFFER);

    /* the queries */
    v = 77;
    glGetBufferParameteriv(GL_TEXTURE_2D, GL_BUFFER_SIZE, &v); CHECK_ERROR(GL_INVALID_ENUM);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &v); CHECK_ERROR(GL_INVALID_ENUM);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &v); CHECK_ERROR(GL_INVALID_ENUM);
    glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &v); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(v == 77, "refused queries wrote %d", v);
    void *p = (void *)7;
    glGetBufferPointerv(GL_TEXTURE_2D, GL_BUFFER_MAP_POINTER, &p); CHECK_ERROR(GL_INVALID_ENUM);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &p); CHECK_ERROR(GL_INVALID_ENUM);
    glGetBufferPointerv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(p == (void *)7, "refused pointer queries wrote");

    /* inside glBegin/glEnd */
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBufferData(GL_ARRAY_BUFFER, 1, bytes, GL_STATIC_DRAW);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)b, "glBindBuffer inside glBegin changed the binding");
    glBegin(GL_POINTS);
    CHECK(glIsBuffer(b) == GL_FALSE, "glIsBuffer inside glBegin");
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &b);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ranges past a buffer's end, mapped buffers: GL_INVALID_OPERATION and
 * nothing drawn (the specification leaves them undefined) */
static void bounds(void)
{
    state(0);
    GLuint vb, eb;
    glGenBuffers(1, &vb);
    glGenBuffers(1, &eb);
    /* a full-window quad of four vertices of 2 floats: 32 bytes, exactly */
    static const GLfloat quad[8] = { -1, -1, 1, -1, 1, 1, -1, 1 };
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glColor3f(1, 1, 1);
#define EXPECT_DRAWN(call, err, drawn) do { \
        glClear(GL_COLOR_BUFFER_BIT); call; CHECK_ERROR(err); glFinish(); \
        CHECK(lit_pixels(fb) == ((drawn) ? W * H : 0), "%s: %d pixels", #call, lit_pixels(fb)); } while (0)
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_NO_ERROR, 1); /* ends exactly at the end */
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 5), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 1, 4), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0x7ffffff0, 4), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 4, 0), GL_NO_ERROR, 0); /* reads nothing */
    glBegin(GL_POINTS);
    glArrayElement(4);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* an offset past the end, and one whose last element ends past it */
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)(uintptr_t)40);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 1), GL_INVALID_OPERATION, 0);
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glVertexPointer(2, GL_FLOAT, 0, (const void *)(uintptr_t)4);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_INVALID_OPERATION, 0);
    /* a stride that carries the last element past the end */
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glVertexPointer(2, GL_FLOAT, 12, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_DRAWN(glDrawArrays(GL_TRIANGLES, 0, 3), GL_NO_ERROR, 0); /* 2 * 12 + 8 = 32: inside (a degenerate draw) */
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_INVALID_OPERATION, 0);
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    /* indices: past the element buffer's end, and naming a vertex past the array buffer's */
    static const GLubyte ind[8] = { 0, 1, 2, 3, 0, 1, 2, 4 };
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, eb);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof ind, ind, GL_STATIC_DRAW);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, NULL), GL_NO_ERROR, 1);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, (const void *)(uintptr_t)4), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, (const void *)(uintptr_t)6), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, (const void *)(uintptr_t)0), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, (const void *)(uintptr_t)2), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 12, GL_UNSIGNED_BYTE, NULL), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, (const void *)(uintptr_t)-1), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawRangeElements(GL_QUADS, 0, 4, 4, GL_UNSIGNED_BYTE, (const void *)(uintptr_t)4), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 0, GL_UNSIGNED_BYTE, (const void *)(uintptr_t)100), GL_NO_ERROR, 0); /* reads nothing */
    {
        GLsizei count[2] = { 4, 4 };
        const void *off[2] = { NULL, (const void *)(uintptr_t)4 };
        /* the first is drawn, the second refused */
        glClear(GL_COLOR_BUFFER_BIT);
        glMultiDrawElements(GL_QUADS, count, GL_UNSIGNED_BYTE, off, 2);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glFinish();
        CHECK(lit_pixels(fb) == W * H, "glMultiDrawElements: the first primitive %d", lit_pixels(fb));
        GLint first[2] = { 0, 2 };
        glClear(GL_COLOR_BUFFER_BIT);
        glMultiDrawArrays(GL_QUADS, first, count, 2);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glFinish();
        CHECK(lit_pixels(fb) == W * H, "glMultiDrawArrays: the first primitive %d", lit_pixels(fb));
    }
    /* client indices naming a vertex past the array buffer's end */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, ind + 4), GL_INVALID_OPERATION, 0);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, ind), GL_NO_ERROR, 1);

    /* mapped buffers are not read: the array's, the element buffer */
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_INVALID_OPERATION, 0);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_NO_ERROR, 1);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, eb);
    glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
    EXPECT_DRAWN(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, NULL), GL_INVALID_OPERATION, 0);
    /* deleting a mapped buffer unmaps it; the bindings revert to 0, and
     * the array's pointer is then an offset into nothing: refused */
    glDeleteBuffers(1, &eb);
    GLint v = -1;
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &v); CHECK(v == 0, "deleted element buffer still bound: %d", v);
    glDeleteBuffers(1, &vb);
    EXPECT_DRAWN(glDrawArrays(GL_QUADS, 0, 4), GL_INVALID_OPERATION, 0);
    CHECK_ERROR(GL_NO_ERROR);
#undef EXPECT_DRAWN
}

/* share lists: one namespace; a buffer deleted in one context lives on
 * where another has it bound */
static void sharing(OSMesaContext first)
{
    static unsigned char fb2[W * H * 4];
    GLuint vb;
    glGenBuffers(1, &vb);
    static const GLfloat quad[8] = { -1, -1, 1, -1, 1, 1, -1, 1 };
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, first);
    CHECK(second && OSMesaMakeCurrent(second, fb2, GL_UNSIGNED_BYTE, W, H), "a sharing context");
    CHECK(glIsBuffer(vb), "the buffer in the sharing context");
    glBindBuffer(GL_ARRAY_BUFFER, vb);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glEnableClientState(GL_VERTEX_ARRAY);
    OSMesaMakeCurrent(first, fb, GL_UNSIGNED_BYTE, W, H);
    glDeleteBuffers(1, &vb); /* bound in the second */
    CHECK(!glIsBuffer(vb), "deleted");
    OSMesaMakeCurrent(second, fb2, GL_UNSIGNED_BYTE, W, H);
    CHECK(!glIsBuffer(vb), "deleted in the share group");
    GLint v = -1;
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v); CHECK(v == (GLint)vb, "the other context keeps its binding: %d", v);
    glColor3f(1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    glFinish();
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(lit_pixels(fb2) == W * H, "drawn from a buffer deleted in the other context: %d", lit_pixels(fb2));
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v); CHECK(v == (GLint)sizeof quad, "its size %d", v);
    OSMesaMakeCurrent(first, fb, GL_UNSIGNED_BYTE, W, H);
    OSMesaDestroyContext(second); /* lets go of the last reference */
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, W, H))
        return 2;
    glGenBuffers(1, &vbuf);
    glBindBuffer(GL_ARRAY_BUFFER, vbuf);
    glBufferData(GL_ARRAY_BUFFER, VOFF + sizeof verts + 4, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, VOFF, sizeof verts, verts);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    GLuint e[3];
    glGenBuffersARB(3, e);
    ebuf8 = e[0], ebuf16 = e[1], ebuf32 = e[2];
    const void *lists[3] = { idx8, idx16, idx32 };
    const size_t sizes[3] = { sizeof idx8, sizeof idx16, sizeof idx32 };
    for (int i = 0; i < 3; i++) {
        glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER, e[i]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, IOFF + (GLsizeiptr)sizes[i], NULL, GL_STATIC_DRAW);
        glBufferSubDataARB(GL_ELEMENT_ARRAY_BUFFER, IOFF, (GLsizeiptr)sizes[i], lists[i]);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    CHECK_ERROR(GL_NO_ERROR);
    images();
    state_queries();
    errors();
    bounds();
    sharing(c);
    glDeleteBuffers(1, &vbuf);
    glDeleteBuffers(3, e);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("buffers");
}
