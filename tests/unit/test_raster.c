/* test_raster.c: the exact rules of rasterization and the fragment stage.
 *
 * - shared edges: a fan of 1000 triangles draws every pixel of its disc
 *   exactly once (each triangle is drawn alone and the coverage summed);
 * - triangles far smaller than a pixel, a watertight grid of them: every
 *   pixel centre inside drawn exactly once (counted by the stencil);
 * - pixel centres and the top-left rule;
 * - provoking colours of clipped primitives, both conventions;
 * - polygon modes with edge flags; culling and facing; two-sided colours;
 * - the depth-function truth table, the depth and colour masks, scissor;
 * - every OSMesa format and orientation;
 * - glReadPixels formats, types and packing;
 * - line stipple, wide lines, point sizes, user clip planes;
 * - glMaterial between vertices lights the later vertices only. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 64
#define H 64
static unsigned char buf[W * H * 4];
static OSMesaContext ctx;

static void fresh(void)
{
    if (ctx) OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    memset(buf, 0, sizeof buf);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) exit(2);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1); /* object coordinates are window coordinates */
    glMatrixMode(GL_MODELVIEW);
}

/* glFinish first: the client's buffer holds what was drawn once a command
 * that is not a vertex's has run (as with Mesa, which needs glFinish) */
static const unsigned char *px(int x, int y) { glFinish(); return buf + (y * W + x) * 4; }
static int lit(int x, int y) { return px(x, y)[0] | px(x, y)[1] | px(x, y)[2]; }
static void clear(void) { glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }

static void tri(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glBegin(GL_TRIANGLES); glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x2, y2); glEnd();
}

static int count_lit(void)
{
    int n = 0;
    for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) n += lit(x, y) != 0;
    return n;
}

static void test_fan(void)
{
    fresh();
    enum { N = 1000 };
    static unsigned short hits[W * H];
    memset(hits, 0, sizeof hits);
    double cx = 31.37, cy = 32.61, r = 29.3;
    glColor3f(1, 1, 1);
    for (int i = 0; i < N; i++) {
        double a0 = 2 * M_PI * i / N, a1 = 2 * M_PI * (i + 1) / N;
        clear();
        tri((float)cx, (float)cy, (float)(cx + r * cos(a0)), (float)(cy + r * sin(a0)),
            (float)(cx + r * cos(a1)), (float)(cy + r * sin(a1)));
        for (int p = 0; p < W * H; p++) hits[p] += lit(p % W, p / W) != 0;
    }
    /* the same boundary as one polygon: the union must be exactly it */
    clear();
    glBegin(GL_POLYGON);
    for (int i = 0; i < N; i++)
        glVertex2f((float)(cx + r * cos(2 * M_PI * i / N)), (float)(cy + r * sin(2 * M_PI * i / N)));
    glEnd();
    int twice = 0, gaps = 0, extra = 0, area = 0;
    for (int p = 0; p < W * H; p++) {
        int in_poly = lit(p % W, p / W) != 0;
        area += in_poly;
        twice += hits[p] > 1;
        gaps += in_poly && hits[p] == 0;
        extra += !in_poly && hits[p] > 0;
    }
    CHECK_EQ_INT(twice, 0);
    CHECK_EQ_INT(gaps, 0);
    CHECK_EQ_INT(extra, 0);
    CHECK(area > 2600 && area < 2800, "disc area %d (pi r^2 = 2697)", area);
}

static void test_pixel_centres(void)
{
    fresh();
    clear();
    glColor3f(1, 1, 1);
    /* a square from (0.5, 0.5) to (2.5, 2.5): centres on the left edge (x =
     * 0.5) and the top edge (y = 2.5) are in, on the right and bottom out */
    glBegin(GL_QUADS); glVertex2f(0.5f, 0.5f); glVertex2f(2.5f, 0.5f); glVertex2f(2.5f, 2.5f); glVertex2f(0.5f, 2.5f); glEnd();
    int want[4][4] = { { 0 } };
    want[1][0] = want[1][1] = want[2][0] = want[2][1] = 1; /* [y][x] */
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++)
            CHECK((lit(x, y) != 0) == want[y][x], "pixel (%d,%d) %s", x, y, want[y][x] ? "missing" : "drawn");
    /* a unit square on the pixel grid covers exactly that pixel */
    clear();
    glBegin(GL_QUADS); glVertex2f(5, 5); glVertex2f(6, 5); glVertex2f(6, 6); glVertex2f(5, 6); glEnd();
    CHECK(lit(5, 5) && count_lit() == 1, "unit square covers %d pixels", count_lit());
    /* a sliver that contains no pixel centre draws nothing */
    clear();
    tri(10.1f, 10.1f, 20.9f, 10.4f, 10.1f, 10.4f);
    CHECK_EQ_INT(count_lit(), 0);
}

static void expect_all(unsigned char r, unsigned char g, unsigned char b, const char *what)
{
    int bad = 0, n = 0;
    unsigned char first[3] = { 0, 0, 0 };
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if (lit(x, y)) {
                if (!n++) memcpy(first, px(x, y), 3);
                bad += px(x, y)[0] != r || px(x, y)[1] != g || px(x, y)[2] != b;
            }
    CHECK(n > 0 && bad == 0, "%s: %d of %d pixels off (first lit: %d %d %d)", what, bad, n, first[0], first[1], first[2]);
}

static void colored(int i, float x, float y)
{
    static const float c[4][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 } };
    glColor3fv(c[i]);
    glVertex2f(x, y);
}

static void test_provoking(void)
{
    fresh();
    glShadeModel(GL_FLAT);
    for (int conv = 0; conv < 2; conv++) {
        glProvokingVertex(conv ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
        /* a triangle reaching far outside the window is clipped to a polygon
         * of new vertices: they all take the provoking colour */
        clear();
        glBegin(GL_TRIANGLES); colored(0, -100, -50); colored(1, 200, 10); colored(2, 20, 300); glEnd();
        expect_all(conv ? 255 : 0, 0, conv ? 0 : 255, "clipped triangle");
        clear(); /* a polygon: its first vertex in either convention */
        glBegin(GL_POLYGON); colored(0, -10, -10); colored(1, 80, 5); colored(2, 70, 80); colored(3, 5, 70); glEnd();
        expect_all(255, 0, 0, "clipped polygon");
        clear(); /* a quad: the last vertex, or the first (QUADS_FOLLOW... is TRUE) */
        glBegin(GL_QUADS); colored(0, -10, -10); colored(1, 80, 5); colored(2, 70, 80); colored(3, 5, 70); glEnd();
        expect_all(255, conv ? 0 : 255, 0, "clipped quad");
        clear(); /* a line: its second vertex, or its first */
        glBegin(GL_LINES); colored(2, -20, 30); colored(1, 90, 33); glEnd();
        expect_all(0, conv ? 0 : 255, conv ? 255 : 0, "clipped line");
        clear(); /* a fan's second triangle: vertex 3, or vertex 2 (not the hub) */
        glBegin(GL_TRIANGLE_FAN); colored(0, 32, 0); colored(1, 100, 0); colored(2, 100, 100); colored(3, -40, 100); glEnd();
        glBegin(GL_TRIANGLES); glColor3f(0, 0, 0); glVertex2f(32, 0); glVertex2f(100, 0); glVertex2f(100, 100); glEnd();
        expect_all(conv ? 0 : 255, conv ? 0 : 255, conv ? 255 : 0, "fan triangle");
    }
    GLboolean follow = GL_FALSE;
    glGetBooleanv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &follow);
    CHECK(follow, "QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION");
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glShadeModel(GL_SMOOTH);
}

static void test_polygon_modes(void)
{
    fresh();
    glColor3f(1, 1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    clear();
    glBegin(GL_QUADS); /* counter-clockwise: edges 0-1 (bottom) and 2-3 (top) hidden */
    glEdgeFlag(GL_FALSE); glVertex2f(10.5f, 10.5f);
    glEdgeFlag(GL_TRUE); glVertex2f(40.5f, 10.5f);
    glEdgeFlag(GL_FALSE); glVertex2f(40.5f, 40.5f);
    glEdgeFlag(GL_TRUE); glVertex2f(10.5f, 40.5f);
    glEnd();
    glEdgeFlag(GL_TRUE);
    CHECK(!lit(25, 10) && !lit(25, 40), "hidden edges drawn");
    CHECK(lit(40, 25) && lit(10, 25), "boundary edges missing");
    CHECK(!lit(25, 25), "LINE mode filled the interior");
    /* strips ignore edge flags: all three edges of each triangle */
    clear();
    glEdgeFlag(GL_FALSE);
    glBegin(GL_TRIANGLE_STRIP); glVertex2f(5.5f, 5.5f); glVertex2f(50.5f, 5.5f); glVertex2f(5.5f, 50.5f); glEnd();
    glEdgeFlag(GL_TRUE);
    CHECK(lit(20, 5) && lit(5, 20), "strip edges drawn regardless of edge flags");
    /* POINT mode: vertices that begin a boundary edge */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    clear();
    glBegin(GL_TRIANGLES);
    glVertex2f(10.5f, 10.5f);
    glEdgeFlag(GL_FALSE); glVertex2f(40.5f, 10.5f); glEdgeFlag(GL_TRUE);
    glVertex2f(20.5f, 40.5f);
    glEnd();
    CHECK(lit(10, 10) && !lit(40, 10) && lit(20, 40) && count_lit() == 2, "POINT mode: %d points", count_lit());
    /* the back face's mode applies to clockwise polygons */
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    clear();
    tri(10, 10, 10, 50, 50, 10); /* clockwise */
    CHECK(!lit(20, 20) && lit(9, 30), "back face in LINE mode"); /* x = 10 exactly: column 9 */
    GLint modes[2];
    glGetIntegerv(GL_POLYGON_MODE, modes);
    CHECK(modes[0] == GL_FILL && modes[1] == GL_LINE, "GL_POLYGON_MODE %x %x", modes[0], modes[1]);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* culling and facing */
    clear();
    glEnable(GL_CULL_FACE);
    tri(10, 10, 10, 50, 50, 10);       /* clockwise: back, culled */
    CHECK_EQ_INT(count_lit(), 0);
    tri(10, 10, 50, 10, 10, 50);       /* counter-clockwise: front */
    CHECK(lit(20, 20), "front face culled");
    clear();
    glFrontFace(GL_CW);
    tri(10, 10, 50, 10, 10, 50);
    CHECK_EQ_INT(count_lit(), 0);
    glCullFace(GL_FRONT_AND_BACK);
    tri(10, 10, 10, 50, 50, 10);
    CHECK_EQ_INT(count_lit(), 0);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);

    /* two-sided lighting: a back face shows the back material */
    clear();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float black[4] = { 0, 0, 0, 1 }, red[4] = { 1, 0, 0, 1 }, blue[4] = { 0, 0, 1, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glNormal3f(0, 0, -1); /* faces away from the light; -n faces it */
    tri(10, 10, 10, 50, 50, 10);
    expect_all(0, 0, 255, "back material, lit with -n");
    clear();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glNormal3f(0, 0, 1);
    tri(10, 10, 10, 50, 50, 10);
    expect_all(255, 0, 0, "one-sided: the front colour on a back face");
    glDisable(GL_LIGHTING);
}

static void test_depth(void)
{
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    /* passes[f][k]: incoming z below, equal to, above the stored z */
    static const int passes[8][3] = {
        { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 },
    };
    static const int bits[3] = { 16, 24, 32 };
    for (int b = 0; b < 3; b++) {
        OSMesaDestroyContext(ctx);
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits[b], 0, 0, NULL);
        OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H);
        glMatrixMode(GL_PROJECTION); glOrtho(0, W, 0, H, -1, 1); glMatrixMode(GL_MODELVIEW);
        glEnable(GL_DEPTH_TEST);
        for (int f = 0; f < 8; f++)
            for (int k = 0; k < 3; k++) {
                clear();
                glDepthFunc(GL_ALWAYS);
                glColor3f(0, 0, 1);
                glBegin(GL_QUADS); glVertex3f(0, 0, 0); glVertex3f(8, 0, 0); glVertex3f(8, 8, 0); glVertex3f(0, 8, 0); glEnd();
                glDepthFunc(funcs[f]);
                float z = k == 0 ? 0.25f : k == 1 ? 0.0f : -0.25f; /* glOrtho(-1, 1) flips z: window 0.375, 0.5, 0.625 */
                glColor3f(1, 0, 0);
                glBegin(GL_QUADS); glVertex3f(0, 0, z); glVertex3f(8, 0, z); glVertex3f(8, 8, z); glVertex3f(0, 8, z); glEnd();
                CHECK((px(4, 4)[0] == 255) == passes[f][k], "%d-bit depth, func 0x%x, case %d", bits[b], funcs[f], k);
            }
        /* glDepthMask(FALSE): the test still runs, the buffer keeps its value */
        clear();
        glDepthFunc(GL_LESS);
        glDepthMask(GL_FALSE);
        glColor3f(1, 1, 1);
        glBegin(GL_QUADS); glVertex3f(0, 0, 0); glVertex3f(8, 0, 0); glVertex3f(8, 8, 0); glVertex3f(0, 8, 0); glEnd();
        glDepthMask(GL_TRUE);
        GLfloat depth = 0;
        glReadPixels(4, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
        CHECK(depth == 1.0f && px(4, 4)[0] == 255, "depth mask: %g", depth);
        glBegin(GL_QUADS); glVertex3f(0, 0, 0); glVertex3f(8, 0, 0); glVertex3f(8, 8, 0); glVertex3f(0, 8, 0); glEnd();
        glReadPixels(4, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
        CHECK(fabsf(depth - 0.5f) < 1e-4f, "depth written: %g", depth);
        /* depth test disabled: no depth writes */
        glDisable(GL_DEPTH_TEST);
        glBegin(GL_QUADS); glVertex3f(0, 0, 0.5f); glVertex3f(8, 0, 0.5f); glVertex3f(8, 8, 0.5f); glVertex3f(0, 8, 0.5f); glEnd();
        glReadPixels(4, 4, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
        CHECK(fabsf(depth - 0.5f) < 1e-4f, "disabled depth test wrote depth: %g", depth);
    }
    fresh();
}

static void test_scissor_and_masks(void)
{
    fresh();
    clear();
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 20, 5, 7);
    glColor3f(1, 1, 1);
    tri(-10, -10, 100, -10, -10, 100);
    CHECK(count_lit() == 35 && lit(10, 20) && lit(14, 26) && !lit(15, 26) && !lit(14, 27), "scissor: %d", count_lit());
    glDisable(GL_SCISSOR_TEST);
    clear();
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(1, 1, 1, 1);
    tri(0, 0, 20, 0, 0, 20);
    CHECK(px(2, 2)[0] == 255 && px(2, 2)[1] == 0 && px(2, 2)[2] == 255 && px(2, 2)[3] == 0, "colour mask");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0, 1, 0, 1);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    glClear(GL_COLOR_BUFFER_BIT); /* 4.2.3: the mask applies to glClear */
    CHECK(px(2, 2)[0] == 255 && px(2, 2)[1] == 255, "masked clear");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void test_formats(void)
{
    static const struct { GLenum f; int bpp; int r, g, b; } fmts[] = {
        { OSMESA_RGBA, 4, 0, 1, 2 }, { OSMESA_BGRA, 4, 2, 1, 0 }, { OSMESA_ARGB, 4, 1, 2, 3 },
        { OSMESA_RGB, 3, 0, 1, 2 }, { OSMESA_BGR, 3, 2, 1, 0 }, { OSMESA_RGB_565, 2, -1, -1, -1 },
    };
    for (unsigned i = 0; i < sizeof fmts / sizeof fmts[0]; i++)
        for (int yup = 0; yup < 2; yup++) {
            static unsigned char mem[8 * 4 * 4 + 8];
            memset(mem, 0, sizeof mem);
            OSMesaContext c = OSMesaCreateContext(fmts[i].f, NULL);
            GLenum type = fmts[i].f == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
            CHECK(OSMesaMakeCurrent(c, mem, type, 8, 4), "bind");
            OSMesaPixelStore(OSMESA_Y_UP, yup);
            glMatrixMode(GL_PROJECTION); glOrtho(0, 8, 0, 4, -1, 1); glMatrixMode(GL_MODELVIEW);
            glColor3f(1, 0.5f, 0.25f);
            glBegin(GL_QUADS); glVertex2f(0, 0); glVertex2f(8, 0); glVertex2f(8, 1); glVertex2f(0, 1); glEnd(); /* row 0 */
            glFinish();
            const unsigned char *row0 = mem + (yup ? 0 : 3) * 8 * fmts[i].bpp;
            const unsigned char *row1 = mem + (yup ? 1 : 2) * 8 * fmts[i].bpp;
            if (fmts[i].bpp == 2) {
                unsigned v = row0[0] | row0[1] << 8;
                CHECK(v == (31u << 11 | 32u << 5 | 8u), "565 y_up %d: %04x", yup, v); /* round(0.25 * 31) = 8 */
            } else {
                CHECK(row0[fmts[i].r] == 255 && row0[fmts[i].g] == 128 && row0[fmts[i].b] == 64,
                      "format 0x%x y_up %d: %d %d %d", fmts[i].f, yup, row0[0], row0[1], row0[2]);
            }
            CHECK(row1[0] == 0, "format 0x%x: row 1 untouched", fmts[i].f);
            CHECK(mem[8 * 4 * fmts[i].bpp] == 0, "nothing past the buffer");
            OSMesaDestroyContext(c);
        }
    fresh();
}

static void test_read_pixels(void)
{
    fresh();
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0.5f, 1);
    glBegin(GL_QUADS); glVertex2f(1, 1); glVertex2f(2, 1); glVertex2f(2, 2); glVertex2f(1, 2); glEnd();
    unsigned char rgba[4], rgb[3], bgra[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glReadPixels(1, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glReadPixels(1, 1, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    CHECK(rgba[0] == 255 && rgba[1] == 0 && rgba[2] == 128 && rgba[3] == 255, "RGBA %d %d %d %d", rgba[0], rgba[1], rgba[2], rgba[3]);
    CHECK(rgb[0] == 255 && rgb[2] == 128, "RGB");
    CHECK(bgra[0] == 128 && bgra[2] == 255 && bgra[3] == 255, "BGRA");
    float f[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
    CHECK(f[0] == 51 / 255.0f && f[1] == 102 / 255.0f && f[3] == 204 / 255.0f, "float %g %g %g", f[0], f[1], f[3]);
    /* packing: a 3x2 RGB block with alignment 4 pads each 9-byte row to 12;
     * skip pixels and rows move the start; row length sets the stride */
    unsigned char block[64];
    memset(block, 0xee, sizeof block);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, block);
    CHECK(block[9] == 0xee && block[12] == 51 && block[15] == 255 && block[18] == 51, "alignment 4: row 1 at byte 12");
    memset(block, 0xee, sizeof block);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 5);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 2);
    glReadPixels(1, 1, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, block);
    int at = (2 * 5 + 1) * 3;
    CHECK(block[at] == 255 && block[at + 2] == 128 && block[at - 1] == 0xee && block[at + 3] == 0xee, "skips and row length");
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    /* outside the window: the client's memory is left alone */
    memset(block, 0xee, sizeof block);
    glReadPixels(W - 1, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, block);
    CHECK(block[0] == 51 && block[4] == 0xee, "outside the framebuffer");
    /* depth, in every type */
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    GLuint ui; GLushort us; GLfloat fz;
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &ui);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &us);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &fz);
    CHECK(fabsf(fz - 0.25f) < 1e-6f && us == 16384 && ui > 1073741000u && ui < 1073742000u, "depth %g %u %u", fz, us, ui);
    /* luminance is R + G + B, clamped */
    unsigned char lum;
    glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &lum);
    CHECK(lum == 255, "luminance %d", lum);
    CHECK_ERROR(GL_NO_ERROR);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL); /* NULL: nothing happens */
    CHECK_ERROR(GL_NO_ERROR);
}

static void test_lines_points(void)
{
    fresh();
    clear();
    glColor3f(1, 1, 1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x00ff); /* 8 bits on, 8 off, each bit two pixels wide */
    glBegin(GL_LINES); glVertex2f(0.5f, 10.5f); glVertex2f(40.5f, 10.5f); glEnd();
    for (int x = 0; x < 40; x++)
        CHECK((lit(x, 10) != 0) == ((x / 16) % 2 == 0), "stipple at x = %d", x);
    glDisable(GL_LINE_STIPPLE);
    clear();
    glLineWidth(3);
    glBegin(GL_LINES); glVertex2f(0.5f, 20.5f); glVertex2f(10.5f, 20.5f); glEnd();
    CHECK(count_lit() == 30 && lit(3, 19) && lit(3, 21) && !lit(3, 22), "wide line: %d", count_lit());
    glLineWidth(1);
    for (int s = 1; s <= 6; s++) {
        clear();
        glPointSize((float)s);
        glBegin(GL_POINTS); glVertex2f(30.3f, 30.6f); glEnd();
        CHECK(count_lit() == s * s, "point size %d: %d pixels", s, count_lit());
    }
    glPointSize(1);
    clear(); /* the diamond-exit rule: a segment ending inside a diamond does not draw it */
    glBegin(GL_LINES); glVertex2f(2.5f, 2.5f); glVertex2f(6.5f, 2.5f); glEnd();
    CHECK(lit(2, 2) && lit(5, 2) && !lit(6, 2) && count_lit() == 4, "line end pixels: %d", count_lit());
}

static void test_clip_planes(void)
{
    fresh();
    clear();
    glTranslatef(10, 0, 0);
    GLdouble eq[4] = { 1, 0, 0, -20 }; /* object x >= 20: eye x >= 30 */
    glClipPlane(GL_CLIP_PLANE2, eq);
    GLdouble back[4];
    glGetClipPlane(GL_CLIP_PLANE2, back);
    CHECK(back[0] == 1 && back[3] == -30, "eye-space plane %g %g %g %g", back[0], back[1], back[2], back[3]);
    glLoadIdentity();
    glEnable(GL_CLIP_PLANE2);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS); glVertex2f(0, 0); glVertex2f(64, 0); glVertex2f(64, 10); glVertex2f(0, 10); glEnd();
    CHECK(!lit(29, 5) && lit(30, 5) && lit(63, 5), "clipped at eye x = 30");
    glDisable(GL_CLIP_PLANE2);
}

static void test_material_between_vertices(void)
{
    fresh();
    clear();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float black[4] = { 0, 0, 0, 1 }, red[4] = { 1, 0, 0, 1 }, green[4] = { 0, 1, 0, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glShadeModel(GL_FLAT);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(0, 0); glVertex2f(20, 0); glVertex2f(0, 20);       /* lit red */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    glVertex2f(30, 30); glVertex2f(60, 30); glVertex2f(30, 60);   /* lit green */
    glEnd();
    CHECK(px(3, 3)[0] == 255 && px(3, 3)[1] == 0, "first triangle red");
    CHECK(px(33, 33)[1] == 255 && px(33, 33)[0] == 0, "second triangle green");
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
}

/* 3.5.2: a fragment of a filled polygon survives where bit (x mod 32,
 * y mod 32) of the stipple is set; lines and points are not stippled. */
static void test_polygon_stipple(void)
{
    fresh();
    GLubyte pattern[128], back[132];
    for (int y = 0; y < 32; y++)
        for (int b = 0; b < 4; b++) /* a checkerboard of 3 x 2 cells, row y = bytes 4y.. */
            pattern[y * 4 + b] = 0;
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++)
            if (((x / 3) + (y / 2)) % 2 == 0)
                pattern[y * 4 + x / 8] |= (GLubyte)(0x80 >> (x % 8));
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    clear();
    glColor3f(1, 1, 1);
    glRectf(0, 0, W, H);
    int bad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            bad += (lit(x, y) != 0) != ((((x % 32) / 3) + ((y % 32) / 2)) % 2 == 0);
    CHECK(bad == 0, "%d pixels disagree with the pattern", bad);
    clear();
    glBegin(GL_LINES); glVertex2f(0.5f, 10.5f); glVertex2f(64, 10.5f); glEnd();
    glPointSize(1);
    glBegin(GL_POINTS); glVertex2f(3.5f, 20.5f); glEnd();
    CHECK(count_lit() == 65, "lines and points ignore the stipple: %d", count_lit());
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); /* 3.6.4: polygons drawn as lines are not stippled */
    clear();
    glRectf(10.5f, 10.5f, 20.5f, 20.5f);
    CHECK(count_lit() == 40, "polygon mode LINE: %d", count_lit());
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* unpacking (LSB first, alignment) and glGetPolygonStipple's packing */
    GLubyte lsb[128];
    for (int i = 0; i < 128; i++) {
        GLubyte v = pattern[i], r = 0;
        for (int k = 0; k < 8; k++) r |= (GLubyte)(((v >> k) & 1) << (7 - k));
        lsb[i] = r;
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(lsb);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    memset(back, 0xee, sizeof back);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glGetPolygonStipple(back);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    CHECK(back[0] == 0xee && back[1] == 0xee && back[2] == 0xee && back[3] == 0xee, "skipped row untouched");
    CHECK(memcmp(back + 4, pattern, 128) == 0, "read back as stored");

    /* a list keeps the pattern of its compile time; the attribute group restores it */
    GLuint list = glGenLists(1);
    GLubyte ones[128];
    memset(ones, 0xff, sizeof ones);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(ones);
    glEndList();
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glCallList(list);
    glGetPolygonStipple(back);
    CHECK(memcmp(back, ones, 128) == 0, "from the list");
    glPopAttrib();
    glGetPolygonStipple(back);
    CHECK(memcmp(back, pattern, 128) == 0, "restored by glPopAttrib");
    glDisable(GL_POLYGON_STIPPLE);
    CHECK_ERROR(GL_NO_ERROR);
}

/* Triangles far smaller than a pixel: a jittered grid of 0.2-pixel cells
 * over a rectangle whose sides lie between pixel centres, counted with
 * the stencil buffer (GL_INCR per fragment). The grid is watertight, so
 * by the top-left rule every centre inside is drawn exactly once and none
 * outside: a triangle dropped wrongly leaves a centre at 0 (most of these
 * triangles cover no centre, and the pipeline drops those before setup).
 * As indexed triangles of both windings (a draw large enough to be
 * walked by every thread), as quads, and as immediate-mode strips. */
enum { CELLS = 200 };
static float tiny_v[(CELLS + 1) * (CELLS + 1)][2];
static GLuint tiny_i[CELLS * CELLS * 6];

static void tiny_counts(const char *what, int x0, int y0, int x1, int y1)
{
    static GLubyte st[W * H];
    glFinish();
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    int wrong = 0, first = -1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int inside = x >= x0 && x < x1 && y >= y0 && y < y1;
            if (st[y * W + x] != inside) {
                wrong++;
                if (first < 0) first = y * W + x;
            }
        }
    CHECK(wrong == 0, "%s: %d pixels not drawn exactly once (the first at %d, %d: %d times)", what, wrong,
          first % W, first / W, first >= 0 ? st[first] : 0);
}

static void test_tiny_triangles(void)
{
    fresh();
    /* the rectangle [6.7, 46.7] x [3.9, 43.9]: the centres of columns 7 ..
     * 46 and rows 4 .. 43 */
    const double ox = 6.7, oy = 3.9, cell = 0.2;
    unsigned seed = 12345;
    for (int j = 0; j <= CELLS; j++)
        for (int i = 0; i <= CELLS; i++) {
            double dx = 0, dy = 0;
            seed = seed * 1103515245u + 12345u;
            if (i > 0 && i < CELLS) dx = ((seed >> 8) % 1000 / 1000.0 - 0.5) * 0.6 * cell;
            seed = seed * 1103515245u + 12345u;
            if (j > 0 && j < CELLS) dy = ((seed >> 8) % 1000 / 1000.0 - 0.5) * 0.6 * cell;
            tiny_v[j * (CELLS + 1) + i][0] = (float)(ox + i * cell + dx);
            tiny_v[j * (CELLS + 1) + i][1] = (float)(oy + j * cell + dy);
        }
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glVertexPointer(2, GL_FLOAT, 0, tiny_v);
    glEnableClientState(GL_VERTEX_ARRAY);
    for (int winding = 0; winding < 2; winding++) {
        int k = 0;
        for (int j = 0; j < CELLS; j++)
            for (int i = 0; i < CELLS; i++) {
                GLuint a = (GLuint)(j * (CELLS + 1) + i), b = a + 1, c = a + CELLS + 1, d = c + 1;
                GLuint t[6] = { a, b, d, a, d, c };
                for (int m = 0; m < 6; m++) tiny_i[k++] = t[winding ? 5 - m : m];
            }
        glClearStencil(0);
        glClear(GL_STENCIL_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, k, GL_UNSIGNED_INT, tiny_i);
        tiny_counts(winding ? "clockwise triangles" : "counter-clockwise triangles", 7, 4, 47, 44);
    }
    int k = 0;
    for (int j = 0; j < CELLS; j++)
        for (int i = 0; i < CELLS; i++) {
            GLuint a = (GLuint)(j * (CELLS + 1) + i);
            tiny_i[k++] = a; tiny_i[k++] = a + 1; tiny_i[k++] = a + CELLS + 2; tiny_i[k++] = a + CELLS + 1;
        }
    glClear(GL_STENCIL_BUFFER_BIT);
    glDrawElements(GL_QUADS, k, GL_UNSIGNED_INT, tiny_i);
    tiny_counts("quads", 7, 4, 47, 44);
    glDisableClientState(GL_VERTEX_ARRAY);
    glClear(GL_STENCIL_BUFFER_BIT);
    for (int j = 0; j < CELLS; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= CELLS; i++) {
            glVertex2fv(tiny_v[(j + 1) * (CELLS + 1) + i]);
            glVertex2fv(tiny_v[j * (CELLS + 1) + i]);
        }
        glEnd();
    }
    tiny_counts("immediate strips", 7, 4, 47, 44);
    glDisable(GL_STENCIL_TEST);
    CHECK_ERROR(GL_NO_ERROR);
}

/* The invariance piglit's quad-invariance asks for (a warning there, and
 * where llvmpipe warns): a smooth quad drawn alone on the left half and
 * the same quad drawn on the right half together with a second, clipped
 * one give the same pixels, shifted by half the window. */
static void test_quad_invariance(void)
{
    fresh();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    static const float verts[12][2] = {
        { -1, -1 }, { 0, -1 }, { 0, 1 }, { -1, 1 },
        { 0, -1 }, { 1, -1 }, { 1, 1 }, { 0, 1 },
        { 2, -1 }, { 3, -1 }, { 3, 1 }, { 2, 1 },
    };
    static const float colors[12][4] = {
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 1, 1, 1, 0 },
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 1, 1, 1, 0 },
        { 1, 0, 0, 0 }, { 0, 1, 0, 0 }, { 0, 0, 1, 0 }, { 1, 1, 1, 0 },
    };
    clear();
    glColorPointer(4, GL_FLOAT, 0, colors);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    glDrawArrays(GL_QUADS, 4, 8);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    int bad = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W / 2; x++)
            bad += memcmp(px(x, y), px(x + W / 2, y), 3) != 0;
    CHECK(bad == 0 && lit(W / 4, H / 2), "%d pixels differ between the halves", bad);
}

/* 3.3, GL 1.4: the derived point size, size / sqrt(a + b d + c d^2),
 * clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX] */
static void test_point_parameters(void)
{
    fresh();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, 0, 20); /* the eye looks down -z: d is the depth */
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1, 1, 1);
    glPointSize(8);
    static const GLfloat att[3] = { 0, 0, 1 };
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    clear();
    glBegin(GL_POINTS);
    glVertex3f(16.5f, 16.5f, -2); /* d = sqrt(16.5^2 + 16.5^2 + 2^2): size 8 / d < 1 -> 1 */
    glEnd();
    CHECK_EQ_INT(count_lit(), 1);
    glMatrixMode(GL_PROJECTION); /* the eye at the window's centre */
    glLoadIdentity();
    glOrtho(-32, 32, -32, 32, 0, 20);
    glMatrixMode(GL_MODELVIEW);
    clear();
    glBegin(GL_POINTS);
    glVertex3f(0.5f, 0.5f, -2); /* d = sqrt(0.5 + 4) = 2.1213: size 8 / d = 3.77 -> 4 */
    glEnd();
    CHECK_EQ_INT(count_lit(), 16);
    glPointParameterf(GL_POINT_SIZE_MAX, 2.5f);
    clear();
    glBegin(GL_POINTS); glVertex3f(0.5f, 0.5f, -2); glEnd();
    CHECK_EQ_INT(count_lit(), 9); /* clamped to 2.5, which rounds to 3 */
    glPointParameterf(GL_POINT_SIZE_MAX, 64);
    glPointParameterf(GL_POINT_SIZE_MIN, 6);
    clear();
    glBegin(GL_POINTS); glVertex3f(0.5f, 0.5f, -2); glEnd();
    CHECK_EQ_INT(count_lit(), 36);
    glPointParameterf(GL_POINT_SIZE_MIN, -1); CHECK_ERROR(GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1); CHECK_ERROR(GL_INVALID_ENUM);
    GLfloat v[3];
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
    CHECK(v[0] == 0 && v[2] == 1, "attenuation %g %g %g", v[0], v[1], v[2]);
    glGetFloatv(GL_POINT_SIZE_MIN, v);
    CHECK(v[0] == 6, "POINT_SIZE_MIN %g", v[0]);
}

int main(void)
{
    test_quad_invariance();
    test_polygon_stipple();
    test_fan();
    test_tiny_triangles();
    test_pixel_centres();
    test_provoking();
    test_polygon_modes();
    test_depth();
    test_scissor_and_masks();
    test_formats();
    test_read_pixels();
    test_lines_points();
    test_clip_planes();
    test_material_between_vertices();
    test_point_parameters();
    /* a non-convex polygon (undefined drawing, 2.6.1) of many vertices
     * across the clip planes gains more than a vertex per plane when
     * clipped: it must be cut short safely (it once overran its buffers) */
    fresh();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 60; i++) {
        double a = 2 * M_PI * i / 60, r = i & 1 ? 20 : 90;
        glVertex2d(32 + r * cos(a * 7), 32 + r * sin(a * 7));
    }
    glEnd();
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return check_finish("test_raster");
}
