/* test_occlusion.c: occlusion queries (GL 1.5, 4.1.7 and 6.1.12;
 * ARB_occlusion_query).
 *
 * SAMPLES_PASSED counts the fragments that pass the depth test: every
 * expected count here is worked out from the geometry (rectangles on the
 * pixel grid in window coordinates, lines and points by the rules of 3.4
 * and 3.3, images pixel by pixel), and where the fragments also change
 * the colour buffer the count is held to the pixels that changed, read
 * back: the count and the pixels are two observations of one rule.
 *
 * - every raster path: triangles (the plain spans, constant and smooth,
 *   the narrow spans, the general path with texturing, fog, blending, the
 *   stencil test, polygon stipple; queues drawn at once, handed to the
 *   pool, and large draws walked by every thread), lines (stipple, width),
 *   points, bitmaps, glDrawPixels (colour, depth; stencil indices are no
 *   fragments that meet the depth test), glCopyPixels; glClear counts
 *   nothing;
 * - the tests before the count: depth (occluded, half occluded, equal
 *   depths), stencil, alpha, scissor; colour writes, depth writes and the
 *   draw buffer change nothing of it;
 * - the object model: glGenQueries, glIsQuery, the errors of 4.1.7 and
 *   6.1.12, results kept per object, the count starting at glBeginQuery,
 *   display lists (glBeginQuery and glEndQuery are compiled), queries
 *   not shared between contexts that share lists;
 * - a 16-bit depth buffer.
 *
 * tests/unit/test_occlusion.sh runs this at 1, 2, 3, 5 and 8 threads,
 * with the parallel paths forced on (ILUMINA_PARALLEL_PIXELS=0) and at
 * every SIMD level: the same counts everywhere. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

/* expr evaluated once (CHECK_EQ_INT evaluates its arguments twice) */
#define CHECK_COUNT(expr, want)                                                                                     \
    do {                                                                                                           \
        long long got_ = (long long)(expr), want_ = (long long)(want);                                             \
        CHECK(got_ == want_, "%lld, expected %lld", got_, want_);                                                  \
    } while (0)

#define W 256
#define H 200
static unsigned char buf[W * H * 4], before[W * H * 4];
static OSMesaContext ctx;

static void fresh(int depth_bits)
{
    if (ctx) OSMesaDestroyContext(ctx);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 8, 0, NULL);
    memset(buf, 0, sizeof buf);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) exit(2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1); /* object x, y are window x, y; window depth (1 - z) / 2 */
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

/* the colour buffer as it is now, and the pixels that differ from it later */
static void snapshot(void) { glFinish(); memcpy(before, buf, sizeof buf); }
static long changed(void)
{
    glFinish();
    long n = 0;
    for (long i = 0; i < W * H; i++) n += memcmp(buf + 4 * i, before + 4 * i, 4) != 0;
    return n;
}

static GLuint result(GLuint q)
{
    GLuint v = 0xdeadbeef;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &v);
    return v;
}

/* the rectangle [x0, x1] x [y0, y1] at object depth z, as a quad */
static void rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

/* One query around draw(); its result. */
static GLuint query;
static GLuint counted(void (*draw)(void))
{
    glBeginQuery(GL_SAMPLES_PASSED, query);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    return result(query);
}

static void draw_nothing(void) {}
static void draw_rect(void) { glColor3f(1, 0, 0); rect(10, 20, 110, 80, 0); }          /* 100 x 60 */
static void draw_far_rect(void) { glColor3f(0, 1, 0); rect(40, 0, 240, 100, -0.5f); }  /* 200 x 100, behind */
static void draw_near_rect(void) { glColor3f(0, 0, 1); rect(40, 0, 240, 100, 0.5f); }  /* in front */

/* ---- the object model and its errors ---- */

static void test_objects(void)
{
    fresh(24);
    GLint v = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    CHECK(v >= 29, "QUERY_COUNTER_BITS %d: at least log2(16384^2 x 2) (6.1.12)", v); /* MAX_VIEWPORT_DIMS 16384 */
    CHECK_COUNT(v, 64);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, 0);
    CHECK_ERROR(GL_NO_ERROR);

    GLuint q[3] = { 0, 0, 0 };
    glGenQueries(3, q);
    CHECK(q[0] && q[1] && q[2] && q[0] != q[1] && q[1] != q[2] && q[0] != q[2], "three names %u %u %u", q[0], q[1], q[2]);
    /* generated names are used, but no query objects until begun */
    CHECK(!glIsQuery(q[0]) && !glIsQuery(0), "IsQuery before BeginQuery");
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLuint more;
    glGenQueries(1, &more);
    CHECK(more != q[0] && more != q[1] && more != q[2], "a fourth name %u is new", more);

    /* errors of glGenQueries, glDeleteQueries */
    glGenQueries(-1, &more);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDeleteQueries(-1, q);
    CHECK_ERROR(GL_INVALID_VALUE);

    /* glBeginQuery: the target, id 0, a query active */
    glBeginQuery(GL_SAMPLES_PASSED + 1, q[0]);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBeginQuery(GL_TEXTURE_2D, q[0]);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, 0);
    glEndQuery(GL_SAMPLES_PASSED); /* none active */
    CHECK_ERROR(GL_INVALID_OPERATION);

    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glIsQuery(q[0]), "a query object from its BeginQuery on");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, (GLint)q[0]);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]); /* another while one is active */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]); /* the active one itself */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, (GLint)q[0]);
    CHECK(!glIsQuery(q[1]), "the refused BeginQuery made no object");
    /* the active query's object cannot be read */
    v = 77;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_COUNT(v, 77);
    /* ARB_occlusion_query, 4.1.6A (GL 1.5's 4.1.7): glGenQueries and
     * glDeleteQueries while any query is active are errors, and do nothing */
    GLuint during = 0;
    glGenQueries(1, &during);
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_COUNT(during, 0);
    glDeleteQueries(1, &q[0]);
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(glIsQuery(q[0]), "not deleted");
    /* wrong targets for glEndQuery and glGetQueryiv; pnames */
    glEndQuery(GL_SAMPLES_PASSED + 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetQueryiv(GL_SAMPLES_PASSED + 1, GL_CURRENT_QUERY, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* inside glBegin/glEnd: every command is an error */
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, (GLint)q[0]);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_ERROR(GL_NO_ERROR);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_COUNT(v, 0);

    /* the result: nothing drawn, 0; available at once */
    v = -1;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT_AVAILABLE, &v);
    CHECK_COUNT(v, GL_TRUE);
    v = -1;
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    CHECK_COUNT(v, 0);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT + 2, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetQueryObjectuiv(0, GL_QUERY_RESULT, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetQueryObjectuiv(12345, GL_QUERY_RESULT, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, (GLuint *)&v);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    GLboolean in_begin = glIsQuery(q[0]);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_COUNT(in_begin, GL_FALSE);
    /* NULL results are ignored */
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, NULL);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, NULL);
    glGenQueries(2, NULL);
    glDeleteQueries(2, NULL);
    CHECK_ERROR(GL_NO_ERROR);

    /* a name never generated: BeginQuery makes it a query object (4.1.7) */
    CHECK(!glIsQuery(500), "500 unused");
    glBeginQuery(GL_SAMPLES_PASSED, 500);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glIsQuery(500), "500 is a query object");

    /* deletion: the names are unused again; unused names and 0 ignored */
    GLuint del[4] = { q[0], 0, 9999, 500 };
    glDeleteQueries(4, del);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(!glIsQuery(q[0]) && !glIsQuery(500), "deleted");
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, (GLuint *)&v);
    CHECK_ERROR(GL_INVALID_OPERATION);

    /* the ARB names are the same commands */
    GLuint a = 0;
    glGenQueriesARB(1, &a);
    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, a);
    glGetQueryivARB(GL_SAMPLES_PASSED_ARB, GL_CURRENT_QUERY_ARB, &v);
    CHECK_COUNT(v, (GLint)a);
    draw_rect();
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    CHECK(glIsQueryARB(a), "ARB object");
    GLuint u = 0;
    glGetQueryObjectuivARB(a, GL_QUERY_RESULT_ARB, &u);
    CHECK_COUNT(u, 6000);
    v = 0;
    glGetQueryObjectivARB(a, GL_QUERY_RESULT_AVAILABLE_ARB, &v);
    CHECK_COUNT(v, GL_TRUE);
    glDeleteQueriesARB(1, &a);
    CHECK(!glIsQuery(a), "ARB delete");
    CHECK_ERROR(GL_NO_ERROR);
    glDeleteQueries(3, q);
    glDeleteQueries(1, &more);
}

/* ---- counting ---- */

static void stipple_rect(void) { glEnable(GL_POLYGON_STIPPLE); draw_rect(); glDisable(GL_POLYGON_STIPPLE); }

static void test_triangles(void)
{
    fresh(24);
    glGenQueries(1, &query);
    /* no depth test: every fragment */
    snapshot();
    CHECK_COUNT(counted(draw_rect), 6000);
    CHECK_COUNT(changed(), 6000);
    CHECK_COUNT(counted(draw_nothing), 0);
    /* a clear is no fragment */
    CHECK_COUNT(counted(draw_nothing), 0);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 0);

    /* depth: a near rectangle over the right part, then a far one partly
     * behind it: 200 x 100 less the 100 x 60 overlap... */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(1, 1, 1);
    rect(100, 50, 240, 130, 0.9f); /* 140 x 80, nearest of all */
    snapshot();
    /* far rectangle [40, 240] x [0, 100], the occluder [100, 240] x [50, 130]: overlap 140 x 50 */
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    CHECK_COUNT(changed(), 20000 - 140 * 50);
    /* the same again: every fragment fails LESS now */
    snapshot();
    CHECK_COUNT(counted(draw_far_rect), 0);
    CHECK_COUNT(changed(), 0);
    glDepthFunc(GL_LEQUAL); /* equal depths pass */
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    glDepthFunc(GL_EQUAL);
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    glDepthFunc(GL_GREATER); /* only behind the occluder */
    CHECK_COUNT(counted(draw_far_rect), 140 * 50);
    glDepthFunc(GL_ALWAYS);
    CHECK_COUNT(counted(draw_far_rect), 20000);
    glDepthFunc(GL_NEVER);
    CHECK_COUNT(counted(draw_far_rect), 0);
    glDepthFunc(GL_LESS);
    /* ALWAYS wrote the far rectangle's depth over the occluder's: a
     * nearer one passes everywhere */
    CHECK_COUNT(counted(draw_near_rect), 20000);

    /* the usual occlusion test: colour and depth writes off change
     * nothing of the count (and nothing of the buffers) */
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    rect(100, 50, 240, 130, 0.9f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    snapshot();
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50); /* no depth written: the same again */
    CHECK_COUNT(changed(), 0);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE); /* some channels: the general path */
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDrawBuffer(GL_NONE); /* no colour buffer at all */
    snapshot();
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    CHECK_COUNT(changed(), 0);
    glDrawBuffer(GL_FRONT);
    glDepthMask(GL_TRUE);

    /* smooth colours (the interpolated plain span), behind the occluder */
    glClear(GL_DEPTH_BUFFER_BIT);
    rect(100, 50, 240, 130, 0.9f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES); /* the far rectangle as two triangles of other colours at each vertex */
    glColor3f(1, 0, 0); glVertex3f(40, 0, -0.5f);
    glColor3f(0, 1, 0); glVertex3f(240, 0, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(240, 100, -0.5f);
    glColor3f(1, 0, 0); glVertex3f(40, 0, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(240, 100, -0.5f);
    glColor3f(1, 1, 0); glVertex3f(40, 100, -0.5f);
    glEnd();
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 1); glVertex3f(40, 0, -0.25f);
    glColor3f(1, 0, 1); glVertex3f(240, 0, -0.25f);
    glColor3f(1, 1, 1); glVertex3f(240, 100, -0.25f);
    glColor3f(0, 1, 1); glVertex3f(40, 0, -0.25f);
    glColor3f(1, 1, 1); glVertex3f(240, 100, -0.25f);
    glColor3f(0, 0, 0); glVertex3f(40, 100, -0.25f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 20000 - 140 * 50);
    /* the same with the depth test off: every fragment */
    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_TRIANGLES);
    glColor3f(0, 1, 1); glVertex3f(40, 0, 0);
    glColor3f(1, 0, 1); glVertex3f(240, 0, 0);
    glColor3f(1, 1, 1); glVertex3f(240, 100, 0);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 10000); /* half of 200 x 100: the diagonal's centres go to one side */
    glEnable(GL_DEPTH_TEST);

    /* narrow triangles: a column 5 wide and 40 tall, and one 3 x 2 */
    glClear(GL_DEPTH_BUFFER_BIT);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    rect(7, 100, 12, 140, 0);
    rect(50, 150, 53, 152, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 5 * 40 + 3 * 2);

    /* the scissor test comes first */
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(50, 30, 40, 20); /* [50, 90) x [30, 50) inside [10, 110) x [20, 80) */
    CHECK_COUNT(counted(draw_rect), 40 * 20);
    glDisable(GL_SCISSOR_TEST);
    /* the polygon stipple: a pattern of one pixel in four (x and y even) */
    GLubyte pattern[128];
    for (int r = 0; r < 32; r++)
        for (int b = 0; b < 4; b++) pattern[r * 4 + b] = r % 2 ? 0x00 : 0xaa;
    glPolygonStipple(pattern);
    glClear(GL_DEPTH_BUFFER_BIT);
    /* x in [10, 110): bit (x mod 32) set for even x mod 32 with 0xaa's MSB first: x even: 50 columns; y in [20, 80) even: 30 rows */
    CHECK_COUNT(counted(stipple_rect), 50 * 30);
    /* culled faces make no fragments */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    CHECK_COUNT(counted(draw_rect), 0);
    glDisable(GL_CULL_FACE);
    /* feedback mode rasterizes nothing */
    GLfloat fb[64];
    glFeedbackBuffer(64, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    CHECK_COUNT(counted(draw_rect), 0);
    glRenderMode(GL_RENDER);
    glDeleteQueries(1, &query);
}

static void test_stencil_alpha(void)
{
    fresh(24);
    glGenQueries(1, &query);
    /* stencil 1 in [0, 128) x [0, 200), drawn with colour writes off */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    rect(0, 0, 128, 200, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 128 * 200); /* the stencil test passes: counted */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* only where the stencil is 1: [10, 110) x [20, 80) lies inside */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    CHECK_COUNT(counted(draw_rect), 6000);
    /* the far rectangle [40, 240) x [0, 100): the part in x < 128 */
    snapshot();
    CHECK_COUNT(counted(draw_far_rect), 88 * 100);
    CHECK_COUNT(changed(), 88 * 100);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff); /* the other part; failing fragments are not counted */
    CHECK_COUNT(counted(draw_far_rect), 112 * 100);
    glStencilFunc(GL_NEVER, 1, 0xff);
    CHECK_COUNT(counted(draw_far_rect), 0);
    /* the stencil and the depth test: depth failures are not counted either */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_KEEP); /* depth failures count themselves in the stencil */
    glColor3f(1, 1, 1);
    rect(100, 50, 240, 130, 0.9f);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    CHECK_COUNT(counted(draw_far_rect), 88 * 100 - 28 * 50); /* x < 128: all but the occluded [100, 128) x [50, 100) */
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 2, 0xff); /* the depth failures just incremented 1 to 2 */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    CHECK_COUNT(counted(draw_far_rect), 28 * 50);
    glDisable(GL_STENCIL_TEST);

    /* the alpha test */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glColor4f(1, 0, 0, 0.25f);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    rect(10, 20, 110, 80, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 0);
    glColor4f(1, 0, 0, 0.75f);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    rect(10, 20, 110, 80, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 6000);
    glDisable(GL_ALPHA_TEST);

    /* blending, fog and texturing: the general path counts the same */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_FOG);
    static const GLubyte tex[4 * 4 * 4] = { 255, 255, 255, 255, 0, 0, 0, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    rect(100, 50, 240, 130, 0.9f);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(40, 0, -0.5f);
    glTexCoord2f(1, 0); glVertex3f(240, 0, -0.5f);
    glTexCoord2f(1, 1); glVertex3f(240, 100, -0.5f);
    glTexCoord2f(0, 1); glVertex3f(40, 100, -0.5f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 20000 - 140 * 50);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_FOG);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDeleteQueries(1, &query);
}

/* ---- many triangles: queues handed to the pool, and large draws ---- */

/* 300 squares of 4 x 4, 8 apart, as 600 triangles in one glBegin/glEnd:
 * more than the queue keeps for the next draw (512), so it is handed to
 * the pool's other threads while this one goes on */
static void draw_squares(void)
{
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < 15; j++)
        for (int i = 0; i < 20; i++) {
            float x = 8.0f * (float)i + 2, y = 8.0f * (float)j + 2;
            glVertex2f(x, y); glVertex2f(x + 4, y); glVertex2f(x + 4, y + 4);
            glVertex2f(x, y); glVertex2f(x + 4, y + 4); glVertex2f(x, y + 4);
        }
    glEnd();
}

/* A grid of 64 x 50 cells of 4 x 4 pixels, two triangles each, over the
 * whole window: 19200 vertices from arrays (8192 and more are walked by
 * every thread at once). Every pixel is covered exactly once (the top-left
 * rule). */
enum { GX = 64, GY = 50 };
static GLfloat grid[GX * GY * 6 * 3];
static void make_grid(float z)
{
    long k = 0;
    for (int j = 0; j < GY; j++)
        for (int i = 0; i < GX; i++) {
            float x0 = 4.0f * (float)i, y0 = 4.0f * (float)j, x1 = x0 + 4, y1 = y0 + 4;
            const float v[6][2] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y0 }, { x1, y1 }, { x0, y1 } };
            for (int n = 0; n < 6; n++) {
                grid[k++] = v[n][0];
                grid[k++] = v[n][1];
                grid[k++] = z;
            }
        }
}
static void draw_grid(void) { glDrawArrays(GL_TRIANGLES, 0, GX * GY * 6); }

static void test_many(void)
{
    fresh(24);
    glGenQueries(1, &query);
    snapshot();
    glColor3f(1, 0, 0);
    CHECK_COUNT(counted(draw_squares), 300 * 16);
    CHECK_COUNT(changed(), 300 * 16);
    /* the queue drawn on the pool, then read: its count is in */
    glBeginQuery(GL_SAMPLES_PASSED, query);
    draw_squares();
    draw_squares();
    glColor3f(0, 1, 0);
    draw_squares(); /* another colour: the queue is drawn first (its state changed) */
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 3 * 300 * 16);

    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, grid);
    make_grid(0);
    snapshot();
    glColor3f(0, 0, 1);
    CHECK_COUNT(counted(draw_grid), W * H);
    CHECK_COUNT(changed(), W * H);
    /* behind an occluder: the left 100 columns, rows [50, 150) */
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    rect(0, 50, 100, 150, 0.5f);
    make_grid(-0.5f);
    glColor3f(1, 0, 1);
    CHECK_COUNT(counted(draw_grid), W * H - 100 * 100);
    CHECK_COUNT(counted(draw_grid), 0); /* the grid is there now */
    make_grid(0.75f); /* in front of everything */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    CHECK_COUNT(counted(draw_grid), W * H);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    /* a draw outside the query, then one inside: only the second counts */
    glDisable(GL_DEPTH_TEST);
    draw_grid();
    CHECK_COUNT(counted(draw_rect), 6000);
    /* a display list of the grid (its runs drawn as one draw) */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_grid();
    glEndList();
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glCallList(list);
    glCallList(list);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 2 * W * H);
    glDeleteLists(list, 1);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDeleteQueries(1, &query);
}

/* ---- lines, points, bitmaps, pixel rectangles ---- */

static void draw_line(void)
{
    glBegin(GL_LINES); /* x-major along y = 20.5: the pixels of columns 10 .. 109 (3.4.1) */
    glVertex2f(10, 20.5f); glVertex2f(110, 20.5f);
    glEnd();
}

static void draw_points(void)
{
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) glVertex2f(20.5f + 10 * (float)i, 150.5f);
    glVertex2f(0.5f, 0.5f); /* a point at the corner: part of it outside the window */
    glEnd();
}

static void test_lines_points(void)
{
    fresh(24);
    glGenQueries(1, &query);
    glColor3f(1, 1, 0);
    snapshot();
    CHECK_COUNT(counted(draw_line), 100);
    CHECK_COUNT(changed(), 100);
    glLineWidth(3);
    CHECK_COUNT(counted(draw_line), 300);
    glLineWidth(1);
    /* the stipple: 0x00ff, repeat 1: bits 0-7 of each 16 steps draw;
     * 100 steps = 6 x 16 + 4: 6 x 8 + 4 */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x00ff);
    CHECK_COUNT(counted(draw_line), 52);
    glDisable(GL_LINE_STIPPLE);
    /* a line behind a near rectangle over columns [60, 80) */
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    rect(60, 0, 80, 40, 0.9f);
    glColor3f(0, 1, 1);
    snapshot();
    CHECK_COUNT(counted(draw_line), 80);
    CHECK_COUNT(changed(), 80);

    /* points: size 1 at centres, then size 3 (9 pixels; the corner's 4 in the window) */
    snapshot();
    CHECK_COUNT(counted(draw_points), 11);
    CHECK_COUNT(changed(), 11);
    glDisable(GL_DEPTH_TEST);
    glPointSize(3);
    CHECK_COUNT(counted(draw_points), 10 * 9 + 4);
    glPointSize(4); /* even: 4 x 4 centred on the nearest pixel corner; the corner point's [-1, 3) has 3 x 3 inside */
    CHECK_COUNT(counted(draw_points), 10 * 16 + 9);
    glPointSize(1);
    /* polygons drawn as lines and points */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    CHECK_COUNT(counted(draw_rect), 4); /* its four vertices: centres at integer corners, one pixel each */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDeleteQueries(1, &query);
}

static const GLubyte checker[16 * 2] = {
    0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55,
    0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55, 0xaa, 0xaa, 0x55, 0x55,
};
static void draw_bitmap(void)
{
    glRasterPos2i(30, 30);
    glBitmap(16, 16, 0, 0, 0, 0, checker); /* a checkerboard: 128 of 256 bits set */
}

static GLubyte image[20 * 10 * 4];
static GLfloat depths[20 * 10];
static void draw_image(void) { glRasterPos3f(150, 150, 0); glDrawPixels(20, 10, GL_RGBA, GL_UNSIGNED_BYTE, image); }
static void draw_depths(void) { glRasterPos3f(150, 150, 0); glDrawPixels(20, 10, GL_DEPTH_COMPONENT, GL_FLOAT, depths); }
static void draw_stencils(void) { glRasterPos3f(150, 150, 0); glDrawPixels(20, 10, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, image); }
static void copy_color(void) { glRasterPos2i(200, 10); glCopyPixels(10, 20, 30, 20, GL_COLOR); }
static void copy_stencil(void) { glRasterPos2i(200, 10); glCopyPixels(10, 20, 30, 20, GL_STENCIL); }
static void copy_depth(void) { glRasterPos2i(200, 10); glCopyPixels(10, 20, 30, 20, GL_DEPTH); }

static void test_pixels(void)
{
    fresh(24);
    glGenQueries(1, &query);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* the bitmap's rows are 2 bytes */
    glColor3f(1, 0, 0);
    snapshot();
    CHECK_COUNT(counted(draw_bitmap), 128);
    CHECK_COUNT(changed(), 128);
    /* behind a near rectangle over the bitmap's left half */
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    rect(30, 30, 38, 46, 0.9f);
    glColor3f(0, 1, 0);
    CHECK_COUNT(counted(draw_bitmap), 64);
    glDisable(GL_DEPTH_TEST);

    for (int i = 0; i < 20 * 10 * 4; i++) image[i] = (GLubyte)(i * 7 + 1);
    for (int i = 0; i < 20 * 10; i++) depths[i] = i % 2 ? 0.0f : 1.0f;
    snapshot();
    CHECK_COUNT(counted(draw_image), 200);
    CHECK_COUNT(changed(), 200);
    glPixelZoom(2, 3);
    CHECK_COUNT(counted(draw_image), 1200);
    glPixelZoom(1, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    rect(150, 150, 160, 155, 0.9f); /* over 10 x 5 of the image */
    CHECK_COUNT(counted(draw_image), 150);
    /* depth images: the fragments take the image's depths; against a
     * cleared buffer (1.0), LESS passes the half at depth 0 */
    glClear(GL_DEPTH_BUFFER_BIT);
    CHECK_COUNT(counted(draw_depths), 100);
    CHECK_COUNT(counted(draw_depths), 0); /* written: nothing is less now */
    glDisable(GL_DEPTH_TEST);
    CHECK_COUNT(counted(draw_depths), 200);
    /* stencil indices are written without the depth test: no fragments counted */
    CHECK_COUNT(counted(draw_stencils), 0);

    /* glCopyPixels: 30 x 20 fragments */
    snapshot();
    CHECK_COUNT(counted(copy_color), 600);
    CHECK_COUNT(counted(copy_stencil), 0);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_ALWAYS);
    CHECK_COUNT(counted(copy_depth), 600);
    glDepthFunc(GL_LESS);
    CHECK_COUNT(counted(copy_depth), 0); /* the copied depths are 1 (cleared), as the stored ones: none is less */
    CHECK_COUNT(counted(copy_color), 600); /* colour fragments take the raster position's depth, 0.5 */
    CHECK_COUNT(counted(copy_color), 0); /* which they wrote */
    glDisable(GL_DEPTH_TEST);
    /* glClear and glAccum are no fragments */
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glClear(GL_COLOR_BUFFER_BIT);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(query), 0);
    glDeleteQueries(1, &query);
}

/* ---- results, lists, contexts ---- */

static void test_results(void)
{
    fresh(24);
    GLuint q[2];
    glGenQueries(2, q);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    draw_rect();
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    draw_far_rect();
    draw_rect();
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(q[0]), 6000);
    CHECK_COUNT(result(q[1]), 26000);
    GLint iv = 0;
    glGetQueryObjectiv(q[1], GL_QUERY_RESULT, &iv);
    CHECK_COUNT(iv, 26000);
    /* a query begun again starts from 0, and its result is the last one */
    draw_rect(); /* between queries: counted by none */
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glBegin(GL_POINTS); glVertex2f(5.5f, 5.5f); glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(q[0]), 1);
    CHECK_COUNT(result(q[1]), 26000);

    /* display lists: glBeginQuery and glEndQuery are compiled (5.4 names
     * only the others as executed at once) */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    GLint current = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current); /* executed: no query began */
    draw_rect();
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_COUNT(current, 0);
    CHECK_COUNT(result(q[0]), 1); /* compiling changed nothing */
    glCallList(list);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK_COUNT(result(q[0]), 6000);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
    CHECK_COUNT(current, 0);
    /* errors arise when the list runs: a list ending a query that is not active */
    GLuint bad = glGenLists(1);
    glNewList(bad, GL_COMPILE);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    glCallList(bad);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* a query begun in one list and ended by a later command */
    GLuint begin = glGenLists(1);
    glNewList(begin, GL_COMPILE_AND_EXECUTE);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glEndList();
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
    CHECK_COUNT(current, (GLint)q[1]);
    draw_rect();
    glCallList(list); /* its BeginQuery fails (one is active), its draw counts, its EndQuery ends ours */
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_COUNT(result(q[1]), 12000);
    glDeleteLists(list, 1);
    glDeleteLists(bad, 1);
    glDeleteLists(begin, 1);

    /* queries are not shared: another context sharing lists has its own */
    OSMesaContext first = ctx;
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, first);
    static unsigned char other[16 * 16 * 4];
    if (!second || !OSMesaMakeCurrent(second, other, GL_UNSIGNED_BYTE, 16, 16)) exit(2);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    CHECK(!glIsQuery(q[0]) && !glIsQuery(q[1]), "the first context's queries are not the second's");
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, (GLuint *)&iv);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLuint mine;
    glGenQueries(1, &mine);
    glBeginQuery(GL_SAMPLES_PASSED, mine); /* active here while the first context has none */
    glBegin(GL_POINTS); glVertex2f(1.5f, 1.5f); glVertex2f(2.5f, 1.5f); glEnd();
    /* a context made current with a query active keeps it: counted there */
    OSMesaMakeCurrent(first, buf, GL_UNSIGNED_BYTE, W, H);
    GLint cur = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    CHECK_COUNT(cur, 0);
    draw_rect();
    OSMesaMakeCurrent(second, other, GL_UNSIGNED_BYTE, 16, 16);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK_COUNT(result(mine), 2);
    /* destroyed with a query active: nothing leaks (the ASan tree) */
    glBeginQuery(GL_SAMPLES_PASSED, mine);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(second);
    OSMesaMakeCurrent(first, buf, GL_UNSIGNED_BYTE, W, H);
    CHECK_COUNT(result(q[1]), 12000);
    glDeleteQueries(2, q);
}

static void test_depth16(void)
{
    fresh(16);
    glGenQueries(1, &query);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    rect(100, 50, 240, 130, 0.9f);
    snapshot();
    CHECK_COUNT(counted(draw_far_rect), 20000 - 140 * 50);
    CHECK_COUNT(changed(), 20000 - 140 * 50);
    CHECK_COUNT(counted(draw_far_rect), 0);
    glDeleteQueries(1, &query);
}

int main(void)
{
    test_objects();
    test_triangles();
    test_stencil_alpha();
    test_many();
    test_lines_points();
    test_pixels();
    test_results();
    test_depth16();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return check_finish("occlusion");
}
