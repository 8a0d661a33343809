/* test_paths.c: the same geometry through immediate mode, client arrays of
 * every type and stride, the interleaved formats, and display lists gives
 * byte-identical images. Each array type is compared with immediate mode
 * given the same data through the same-typed command (glNormal3sv for a
 * GL_SHORT normal array, ...), so the conversions are the same by
 * definition (2.8) and any difference is the path's.
 *
 * Large draws take other paths (filled from the arrays, lit, prepared and
 * walked on every thread of the pool; see docs/design.md): a mesh of 22500
 * vertices drawn at once, by each draw call and from a display list, must
 * give the bytes the same mesh gives drawn a row at a time, whose draws
 * are small enough to stay on the serial paths.
 *
 * The buffers are read after glFinish: triangles may still be queued, or
 * being drawn by the pool, until a command that is not a vertex's runs
 * (Mesa's OSMesa needs glFinish too). */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 48
#define N 60 /* vertices: 20 triangles */
static unsigned char fb[W * W * 4], ref[W * W * 4];

/* integer-valued source data, exact in every type */
static int vx[N][3], nrm[N][3], col[N][4];

static void make_data(void)
{
    unsigned s = 12345;
    for (int i = 0; i < N; i++) {
        for (int k = 0; k < 3; k++) {
            s = s * 1103515245u + 12345u;
            vx[i][k] = k < 2 ? (int)(s >> 16) % 46 + 1 : (int)(s >> 16) % 40 - 20;
            s = s * 1103515245u + 12345u;
            nrm[i][k] = (int)(s >> 16) % 200 - 100;
        }
        nrm[i][2] = 60 + (nrm[i][2] & 63); /* roughly towards the viewer */
        for (int k = 0; k < 4; k++) {
            s = s * 1103515245u + 12345u;
            col[i][k] = (int)(s >> 16) % 256;
        }
    }
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, W, -50, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    float spec[4] = { 0.5f, 0.5f, 0.5f, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
}

static void clear(void) { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }

/* typed copies of the data, with an optional padded stride */
enum { PAD = 3 };
static unsigned char storage[3][N * (4 + PAD) * 8];

static int tsize(GLenum t)
{
    return t == GL_BYTE || t == GL_UNSIGNED_BYTE ? 1 : t == GL_SHORT || t == GL_UNSIGNED_SHORT ? 2 : t == GL_DOUBLE ? 8 : 4;
}

static void put(void *p, GLenum t, long long v)
{
    switch (t) {
    case GL_BYTE: { GLbyte x = (GLbyte)v; memcpy(p, &x, 1); break; }
    case GL_UNSIGNED_BYTE: { GLubyte x = (GLubyte)v; memcpy(p, &x, 1); break; }
    case GL_SHORT: { GLshort x = (GLshort)v; memcpy(p, &x, 2); break; }
    case GL_UNSIGNED_SHORT: { GLushort x = (GLushort)v; memcpy(p, &x, 2); break; }
    case GL_INT: { GLint x = v; memcpy(p, &x, 4); break; }
    case GL_UNSIGNED_INT: { GLuint x = (GLuint)v; memcpy(p, &x, 4); break; }
    case GL_FLOAT: { GLfloat x = (GLfloat)v; memcpy(p, &x, 4); break; }
    default: { GLdouble x = v; memcpy(p, &x, 8); break; }
    }
}

/* Scale integer data into each type's useful range: normals and colours of
 * integer types are normalized, so they get values spread over the type. */
static long long scaled(GLenum t, long long v, int is_color)
{
    if (!is_color) return v;
    switch (t) {
    case GL_BYTE: return v / 2;
    case GL_SHORT: return v * 128;
    case GL_UNSIGNED_SHORT: return v * 257;
    case GL_INT: return v * 8388608;
    case GL_UNSIGNED_INT: return v * 16777216;
    default: return v;
    }
}

static const void *fill(int slot, GLenum t, int comps, int (*data)[4], int stride_pad, int is_color, GLsizei *stride)
{
    int ts = tsize(t);
    int st = (comps + (stride_pad ? PAD : 0)) * ts;
    for (int i = 0; i < N; i++)
        for (int k = 0; k < comps; k++)
            put(storage[slot] + i * st + k * ts, t, scaled(t, data[i][k], is_color));
    *stride = stride_pad ? st : 0;
    return storage[slot];
}

static int (*as4(int (*a)[3]))[4] /* view a [N][3] array as rows of 4 (the 4th unused) */
{
    static int tmp[N][4];
    for (int i = 0; i < N; i++) { memcpy(tmp[i], a[i], sizeof a[i]); tmp[i][3] = 0; }
    return tmp;
}

/* immediate mode with the same typed values */
static void immediate(GLenum vt, GLenum nt, GLenum ct, int ccomps)
{
    unsigned char v[32], n[32], c[32];
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < N; i++) {
        for (int k = 0; k < 4; k++) put(c + k * tsize(ct), ct, scaled(ct, col[i][k], 1));
        for (int k = 0; k < 3; k++) put(n + k * tsize(nt), nt, scaled(nt, nrm[i][k], 1));
        for (int k = 0; k < 3; k++) put(v + k * tsize(vt), vt, vx[i][k]);
#define COLOR_CALL(T, S) (ccomps == 3 ? glColor3##S##v((const T *)c) : glColor4##S##v((const T *)c))
        switch (ct) {
        case GL_BYTE: COLOR_CALL(GLbyte, b); break;
        case GL_UNSIGNED_BYTE: COLOR_CALL(GLubyte, ub); break;
        case GL_SHORT: COLOR_CALL(GLshort, s); break;
        case GL_UNSIGNED_SHORT: COLOR_CALL(GLushort, us); break;
        case GL_INT: COLOR_CALL(GLint, i); break;
        case GL_UNSIGNED_INT: COLOR_CALL(GLuint, ui); break;
        case GL_FLOAT: COLOR_CALL(GLfloat, f); break;
        default: COLOR_CALL(GLdouble, d); break;
        }
        switch (nt) {
        case GL_BYTE: glNormal3bv((const GLbyte *)n); break;
        case GL_SHORT: glNormal3sv((const GLshort *)n); break;
        case GL_INT: glNormal3iv((const GLint *)n); break;
        case GL_FLOAT: glNormal3fv((const GLfloat *)n); break;
        default: glNormal3dv((const GLdouble *)n); break;
        }
        switch (vt) {
        case GL_SHORT: glVertex3sv((const GLshort *)v); break;
        case GL_INT: glVertex3iv((const GLint *)v); break;
        case GL_FLOAT: glVertex3fv((const GLfloat *)v); break;
        default: glVertex3dv((const GLdouble *)v); break;
        }
    }
    glEnd();
}

/* ---- large draws ---- */

#define BW 256
#define G 150 /* a G x G grid of vertices */
static unsigned char big[BW * BW * 4], bigref[BW * BW * 4];
static float gv[G * G][3], gn[G * G][3], gc[G * G][4];
static GLuint gi[(G - 1) * (G - 1) * 6];
static float ev[(G - 1) * (G - 1) * 6][3], en[(G - 1) * (G - 1) * 6][3], ec[(G - 1) * (G - 1) * 6][4];

static void big_data(void)
{
    for (int j = 0; j < G; j++)
        for (int i = 0; i < G; i++) {
            int v = j * G + i;
            double x = i * (BW + 40.0) / (G - 1) - 20, y = j * (BW + 40.0) / (G - 1) - 20; /* some beyond the edges */
            double a = 0.11 * i, b = 0.07 * j;
            gv[v][0] = (float)x; gv[v][1] = (float)y;
            gv[v][2] = (float)(30 * sin(a) * cos(b)); /* waves: back faces, and a clip plane's cut */
            gn[v][0] = (float)(-cos(a) * cos(b)); gn[v][1] = (float)(sin(a) * sin(b)); gn[v][2] = 0.8f;
            gc[v][0] = (float)i / G; gc[v][1] = (float)j / G; gc[v][2] = 0.5f; gc[v][3] = 1;
        }
    int k = 0;
    for (int j = 0; j + 1 < G; j++)
        for (int i = 0; i + 1 < G; i++) {
            GLuint a = (GLuint)(j * G + i), b = a + 1, c = a + G, d = c + 1;
            GLuint t[6] = { a, b, d, a, d, c };
            for (int q = 0; q < 6; q++, k++) {
                gi[k] = t[q];
                memcpy(ev[k], gv[t[q]], sizeof ev[k]);
                memcpy(en[k], gn[t[q]], sizeof en[k]);
                memcpy(ec[k], gc[t[q]], sizeof ec[k]);
            }
        }
}

static void big_arrays(const void *v, const void *n, const void *c)
{
    glVertexPointer(3, GL_FLOAT, 0, v);
    glNormalPointer(GL_FLOAT, 0, n);
    glColorPointer(4, GL_FLOAT, 0, c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void big_clear(void) { glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }

static void large_draws(OSMesaContext c, int lit)
{
    if (!OSMesaMakeCurrent(c, big, GL_UNSIGNED_BYTE, BW, BW)) {
        CHECK(0, "OSMesaMakeCurrent %d x %d", BW, BW);
        return;
    }
    glViewport(0, 0, BW, BW);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, BW, 0, BW, -50, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_COLOR_MATERIAL); /* colour arrays then fill the batch directly */
    static const GLenum others[] = { GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY,
                                     GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY };
    for (int i = 0; i < 5; i++) glDisableClientState(others[i]); /* left by glInterleavedArrays above */
    if (lit) {
        glEnable(GL_LIGHTING);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        float pos[4] = { 100, 120, 80, 1 };
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
    } else {
        glDisable(GL_LIGHTING);
    }
    const double plane[4] = { 0.2, 1, 0.5, -60 }; /* cuts the mesh: clipped triangles */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    big_arrays(gv, gn, gc);
    /* the reference: a row at a time, each draw small */
    big_clear();
    for (int j = 0; j + 1 < G; j++)
        glDrawElements(GL_TRIANGLES, (G - 1) * 6, GL_UNSIGNED_INT, gi + (size_t)j * (G - 1) * 6);
    glFinish();
    memcpy(bigref, big, sizeof big);
    int covered = 0;
    for (int i = 0; i < BW * BW; i++) covered += big[4 * i + 3] != 0;
    CHECK(covered > BW * BW / 2, "the mesh covers %d pixels", covered);

    const GLsizei count = (G - 1) * (G - 1) * 6;
    big_clear();
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, gi);
    glFinish();
    CHECK(memcmp(bigref, big, sizeof big) == 0, "lit %d: one glDrawElements", lit);
    big_clear();
    glBegin(GL_TRIANGLES);
    for (GLsizei k = 0; k < count; k++) glArrayElement((GLint)gi[k]);
    glEnd();
    glFinish();
    CHECK(memcmp(bigref, big, sizeof big) == 0, "lit %d: glArrayElement in one glBegin/glEnd", lit);
    glNewList(3, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, gi);
    glEndList();
    big_clear();
    glCallList(3);
    glFinish();
    CHECK(memcmp(bigref, big, sizeof big) == 0, "lit %d: a display list", lit);
    big_arrays(ev, en, ec);
    big_clear();
    glDrawArrays(GL_TRIANGLES, 0, count);
    glFinish();
    CHECK(memcmp(bigref, big, sizeof big) == 0, "lit %d: one glDrawArrays", lit);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_CLIP_PLANE0);
    glDeleteLists(3, 1);
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, W, W)) return 2;
    /* empty draws before any vertex (the batch has no storage yet) */
    static const float one[3] = { 0, 0, 0 };
    glVertexPointer(3, GL_FLOAT, 0, one);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 0);
    glDrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_INT, NULL);
    CHECK_ERROR(GL_NO_ERROR);
    glDisableClientState(GL_VERTEX_ARRAY);
    make_data();
    setup();
    static const GLenum vts[4] = { GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE };
    static const GLenum nts[5] = { GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE };
    static const GLenum cts[8] = { GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE };
    int combos = 0;
    for (int ci = 0; ci < 8; ci++) {
        GLenum vt = vts[ci % 4], nt = nts[ci % 5], ct = cts[ci];
        for (int pad = 0; pad < 2; pad++)
            for (int ccomps = 3; ccomps <= 4; ccomps++) {
                combos++;
                clear();
                immediate(vt, nt, ct, ccomps);
                glFinish();
                memcpy(ref, fb, sizeof fb);
                GLsizei sv, sn, sc;
                const void *pv = fill(0, vt, 3, as4(vx), pad, 0, &sv);
                const void *pn = fill(1, nt, 3, as4(nrm), pad, 1, &sn);
                const void *pc = fill(2, ct, ccomps, col, pad, 1, &sc);
                glVertexPointer(3, vt, sv, pv);
                glNormalPointer(nt, sn, pn);
                glColorPointer(ccomps, ct, sc, pc);
                glEnableClientState(GL_VERTEX_ARRAY);
                glEnableClientState(GL_NORMAL_ARRAY);
                glEnableClientState(GL_COLOR_ARRAY);
                clear();
                glDrawArrays(GL_TRIANGLES, 0, N);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "glDrawArrays: types 0x%x 0x%x 0x%x, pad %d, %d colours", vt, nt, ct, pad, ccomps);
                clear();
                glBegin(GL_TRIANGLES);
                for (int i = 0; i < N; i++) glArrayElement(i);
                glEnd();
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "glArrayElement: 0x%x 0x%x 0x%x", vt, nt, ct);
                GLushort us[N]; GLubyte ubi[N];
                for (int i = 0; i < N; i++) { us[i] = (GLushort)i; ubi[i] = (GLubyte)i; }
                clear();
                glDrawElements(GL_TRIANGLES, N, GL_UNSIGNED_SHORT, us);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "glDrawElements ushort");
                clear();
                glDrawRangeElements(GL_TRIANGLES, 0, N - 1, N, GL_UNSIGNED_BYTE, ubi);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "glDrawRangeElements ubyte");
                clear();
                const GLint first[2] = { 0, 30 };
                const GLsizei count[2] = { 30, 30 };
                glMultiDrawArrays(GL_TRIANGLES, first, count, 2);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "glMultiDrawArrays");
                /* display lists: compiled from the arrays, and from immediate mode */
                glNewList(1, GL_COMPILE);
                glDrawArrays(GL_TRIANGLES, 0, N);
                glEndList();
                glDisableClientState(GL_VERTEX_ARRAY);
                glDisableClientState(GL_NORMAL_ARRAY);
                glDisableClientState(GL_COLOR_ARRAY);
                clear();
                glCallList(1);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "list of arrays: 0x%x 0x%x 0x%x", vt, nt, ct);
                glNewList(2, GL_COMPILE);
                immediate(vt, nt, ct, ccomps);
                glEndList();
                clear();
                glCallList(2);
                glFinish();
                CHECK(memcmp(ref, fb, sizeof fb) == 0, "list of immediate mode");
            }
    }
    CHECK(combos == 32, "combinations %d", combos);

    /* the interleaved formats against immediate mode with float data */
    static const GLenum formats[14] = { GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F,
                                        GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F,
                                        GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F };
    for (int f = 0; f < 14; f++) {
        GLenum fmt = formats[f];
        int tex = fmt == GL_T2F_V3F || fmt == GL_T4F_V4F || fmt >= GL_T2F_C4UB_V3F ? (fmt == GL_T4F_V4F || fmt == GL_T4F_C4F_N3F_V4F ? 4 : 2) : 0;
        int cub = fmt == GL_C4UB_V2F || fmt == GL_C4UB_V3F || fmt == GL_T2F_C4UB_V3F;
        int cf = fmt == GL_C3F_V3F || fmt == GL_T2F_C3F_V3F ? 3 : (fmt == GL_C4F_N3F_V3F || fmt == GL_T2F_C4F_N3F_V3F || fmt == GL_T4F_C4F_N3F_V4F) ? 4 : 0;
        int nf = fmt == GL_N3F_V3F || fmt == GL_C4F_N3F_V3F || fmt == GL_T2F_N3F_V3F || fmt == GL_T2F_C4F_N3F_V3F || fmt == GL_T4F_C4F_N3F_V4F;
        int vn = fmt == GL_V2F || fmt == GL_C4UB_V2F ? 2 : fmt == GL_T4F_V4F || fmt == GL_T4F_C4F_N3F_V4F ? 4 : 3;
        static float data[N * 20];
        int stride = 20; /* floats per vertex, padded */
        glColor4f(0.5f, 0.5f, 0.5f, 1);
        glNormal3f(0, 0, 1);
        glTexCoord4f(0, 0, 0, 1);
        clear();
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N; i++) {
            float *d = data + i * stride;
            int k = 0;
            float tc[4] = { 0.25f * i, 0.5f, 0.125f, 1 };
            if (tex) { glTexCoord4f(tc[0], tc[1], tex == 4 ? tc[2] : 0, tex == 4 ? tc[3] : 1); memcpy(&d[k], tc, (size_t)tex * 4); k += tex; }
            if (cub) { GLubyte u[4] = { (GLubyte)col[i][0], (GLubyte)col[i][1], (GLubyte)col[i][2], (GLubyte)col[i][3] }; glColor4ubv(u); memcpy(&d[k], u, 4); k++; }
            if (cf) { float cc[4]; for (int q = 0; q < 4; q++) cc[q] = col[i][q] / 255.0f; if (cf == 3) glColor3fv(cc); else glColor4fv(cc); memcpy(&d[k], cc, (size_t)cf * 4); k += cf; }
            if (nf) { float nn[3] = { (float)nrm[i][0], (float)nrm[i][1], (float)nrm[i][2] }; glNormal3fv(nn); memcpy(&d[k], nn, 12); k += 3; }
            float vv[4] = { (float)vx[i][0], (float)vx[i][1], (float)vx[i][2], 1 };
            memcpy(&d[k], vv, (size_t)vn * 4);
            if (vn == 2) glVertex2fv(vv); else if (vn == 3) glVertex3fv(vv); else glVertex4fv(vv);
        }
        glEnd();
        glFinish();
        memcpy(ref, fb, sizeof fb);
        glColor4f(0.5f, 0.5f, 0.5f, 1); /* the state immediate mode started from */
        glNormal3f(0, 0, 1);
        glTexCoord4f(0, 0, 0, 1);
        clear();
        glInterleavedArrays(fmt, stride * (GLsizei)sizeof(float), data);
        glDrawArrays(GL_TRIANGLES, 0, N);
        glFinish();
        CHECK(memcmp(ref, fb, sizeof fb) == 0, "interleaved format 0x%x", fmt);
        GLboolean ve = GL_FALSE;
        glGetBooleanv(GL_VERTEX_ARRAY, &ve);
        CHECK(ve, "glInterleavedArrays enables the vertex array");
    }
    CHECK_ERROR(GL_NO_ERROR);

    /* glEnable of a client array is glEnableClientState (a compatibility
     * choice, docs/mesa-differences.md "Not differences") */
    glDisableClientState(GL_COLOR_ARRAY);
    glEnable(GL_COLOR_ARRAY);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glIsEnabled(GL_COLOR_ARRAY), "glEnable(GL_COLOR_ARRAY)");
    glDisable(GL_COLOR_ARRAY);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY), "glDisable(GL_COLOR_ARRAY)");
    /* an array draw compiled into a list is one command: replayed inside
     * glBegin/glEnd it is INVALID_OPERATION and adds no vertex (2.8, 5.4) */
    {
        static const GLfloat quad[8] = { -1, -1, 1, -1, 1, 1, -1, 1 };
        glVertexPointer(2, GL_FLOAT, 0, quad);
        glEnableClientState(GL_VERTEX_ARRAY);
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glDrawArrays(GL_QUADS, 0, 4);
        glRectf(-1, -1, 1, 1);
        glEndList();
        glDisableClientState(GL_VERTEX_ARRAY);
        clear();
        glColor3f(1, 0, 0);
        glBegin(GL_TRIANGLES);
        glCallList(l);
        glEnd();
        CHECK_ERROR(GL_INVALID_OPERATION);
        int any = 0;
        for (size_t i = 0; i < sizeof fb; i++) any |= fb[i] != 0 && (i % 4) != 3;
        CHECK(!any, "nothing drawn by the array draw or glRect inside glBegin/glEnd");
        glDeleteLists(l, 1);
    }

    /* array errors; a rejected pointer call changes nothing (Mesa keeps a
     * negative stride: see docs/mesa-differences.md) */
    float dummy[8];
    glVertexPointer(3, GL_FLOAT, 12, dummy);
    glVertexPointer(3, GL_FLOAT, -4, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    GLint stv = 0; glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &stv);
    CHECK_EQ_INT(stv, 12);
    glVertexPointer(1, GL_FLOAT, 0, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, dummy); CHECK_ERROR(GL_INVALID_ENUM);
    glNormalPointer(GL_UNSIGNED_SHORT, 0, dummy); CHECK_ERROR(GL_INVALID_ENUM);
    glColorPointer(2, GL_FLOAT, 0, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glTexCoordPointer(5, GL_FLOAT, 0, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glVertexPointerEXT(3, GL_FLOAT, 0, -1, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glEnableClientState(GL_LIGHTING); CHECK_ERROR(GL_INVALID_ENUM);
    glDrawArrays(GL_TRIANGLES, 0, -1); CHECK_ERROR(GL_INVALID_VALUE);
    glDrawArrays(GL_POLYGON + 1, 0, 3); CHECK_ERROR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, 3, GL_INT, dummy); CHECK_ERROR(GL_INVALID_ENUM);
    glDrawRangeElements(GL_TRIANGLES, 5, 4, 3, GL_UNSIGNED_BYTE, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glMultiDrawArrays(GL_TRIANGLES, NULL, NULL, -1); CHECK_ERROR(GL_INVALID_VALUE);
    /* the mode is checked when no draw is made, too (the reference pages;
     * found by the differential run against Mesa) */
    glMultiDrawArrays(GL_POLYGON + 1, NULL, NULL, 0); CHECK_ERROR(GL_INVALID_ENUM);
    glMultiDrawElements(GL_POLYGON + 1, NULL, GL_UNSIGNED_BYTE, NULL, 0); CHECK_ERROR(GL_INVALID_ENUM);
    glBegin(GL_POINTS); glMultiDrawArrays(GL_POINTS, NULL, NULL, 0); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glInterleavedArrays(GL_RGBA, 0, dummy); CHECK_ERROR(GL_INVALID_ENUM);
    glInterleavedArrays(GL_V3F, -1, dummy); CHECK_ERROR(GL_INVALID_VALUE);
    glBegin(GL_POINTS); glDrawArrays(GL_POINTS, 0, 0); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    void *ptr = NULL;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &ptr); CHECK(ptr == dummy, "glGetPointerv");
    glGetPointerv(GL_LIGHTING, &ptr); CHECK_ERROR(GL_INVALID_ENUM);
    /* the client attribute stack */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_SHORT, 0, NULL);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glPopClientAttrib();
    GLint sz = 0; glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &sz);
    CHECK(sz == 3 && !glIsEnabled(GL_EDGE_FLAG_ARRAY), "glPopClientAttrib arrays");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glPopClientAttrib();
    GLint rl = 1; glGetIntegerv(GL_UNPACK_ROW_LENGTH, &rl);
    CHECK_EQ_INT(rl, 0);
    glPopClientAttrib(); CHECK_ERROR(GL_STACK_UNDERFLOW);
    for (int i = 0; i < 16; i++) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    CHECK_ERROR(GL_NO_ERROR);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); CHECK_ERROR(GL_STACK_OVERFLOW);
    for (int i = 0; i < 16; i++) glPopClientAttrib();
    CHECK_ERROR(GL_NO_ERROR);

    big_data();
    large_draws(c, 0);
    large_draws(c, 1);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_paths");
}
