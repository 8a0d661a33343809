/* test_pixels.c: pixel rectangles (3.6, 3.7, 4.3): glBitmap (placement,
 * origin, move, unpacking, invalid raster positions), glDrawPixels (formats,
 * types, zoom, transfer scale/bias, depth), glCopyPixels, glWindowPos,
 * glRect, feedback tokens, glPixelMap and the colour and stencil maps,
 * and errors. */
#include "../common/check.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <string.h>

#define W 32
static unsigned char fb[W * W * 4];
/* glFinish first: the client's buffer holds what was drawn once a command
 * that is not a vertex's has run (as with Mesa, which needs glFinish) */
static const unsigned char *px(int x, int y) { glFinish(); return fb + (y * W + x) * 4; }
static int lit(int x, int y) { return px(x, y)[0] | px(x, y)[1] | px(x, y)[2]; }
static void clear(void) { glClearColor(0, 0, 0, 0); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
static int count(void) { int n = 0; for (int i = 0; i < W * W; i++) n += lit(i % W, i / W) != 0; return n; }

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, W, W)) return 2;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, W, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    /* glBitmap: an L of 3x4 bits, rows bottom first, MSB first */
    const GLubyte L[4] = { 0xe0, 0x80, 0x80, 0x80 }; /* bottom row ###, then #.. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    clear();
    glColor3f(1, 0.5f, 0);
    glRasterPos2f(10.5f, 20.5f);
    glColor3f(0, 0, 1); /* the raster colour was fixed by glRasterPos */
    glBitmap(3, 4, 1, 2, 7, -3, L); /* lower-left at floor(10.5 - 1), floor(20.5 - 2) = (9, 18) */
    CHECK(lit(9, 18) && lit(10, 18) && lit(11, 18) && lit(9, 21) && !lit(10, 21) && count() == 6, "bitmap: %d", count());
    CHECK(px(9, 18)[0] == 255 && px(9, 18)[1] == 128 && px(9, 18)[2] == 0, "raster colour");
    GLfloat rp[4];
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(rp[0] == 17.5f && rp[1] == 17.5f, "moved to %g %g", rp[0], rp[1]);
    /* LSB_FIRST, row length and skips unpack bits */
    const GLubyte packed[2] = { 0x07, 0x00 }; /* LSB first: bits 0..2 set in the first byte */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    clear();
    glRasterPos2i(2, 2);
    glBitmap(3, 1, 0, 0, 0, 0, packed);
    CHECK(lit(2, 2) && lit(3, 2) && lit(4, 2) && count() == 3, "LSB_FIRST");
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    clear();
    glRasterPos2i(2, 2);
    glBitmap(2, 1, 0, 0, 0, 0, L); /* skips the first bit: ## */
    CHECK(lit(2, 2) && lit(3, 2) && count() == 2, "SKIP_PIXELS");
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    /* an invalid raster position: nothing drawn, no move */
    glRasterPos2i(-10, -10);
    GLboolean valid;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    clear();
    glBitmap(3, 4, 0, 0, 5, 5, L);
    CHECK(!valid && count() == 0, "invalid raster position");
    /* a NULL bitmap only moves the raster position (the GLUT trick) */
    glRasterPos2i(3, 3);
    glBitmap(0, 0, 0, 0, 4, 1, NULL);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    CHECK(rp[0] == 7 && rp[1] == 4, "NULL bitmap moves");

    /* glWindowPos: window coordinates directly, unlit current colour */
    glColor3f(0, 1, 0);
    glWindowPos2i(20, 5);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    GLfloat rc[4];
    glGetFloatv(GL_CURRENT_RASTER_COLOR, rc);
    CHECK(rp[0] == 20 && rp[1] == 5 && rp[2] == 0 && rc[1] == 1, "glWindowPos");
    glWindowPos3f(-5, 5, 0.5f); /* outside the window, still valid */
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    CHECK(valid, "glWindowPos is always valid");

    /* glDrawPixels: formats and types, exact values */
    clear();
    const GLubyte rgba[2 * 2 * 4] = { 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150, 160 };
    glRasterPos2i(4, 4);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(px(4, 4)[0] == 10 && px(5, 4)[1] == 60 && px(4, 5)[2] == 110 && px(5, 5)[3] == 160, "RGBA ubyte");
    const GLfloat rgbf[3] = { 0.5f, 0.25f, 1.0f };
    glDrawPixels(1, 1, GL_RGB, GL_FLOAT, rgbf);
    CHECK(px(4, 4)[0] == 128 && px(4, 4)[1] == 64 && px(4, 4)[2] == 255 && px(4, 4)[3] == 255, "RGB float");
    const GLubyte bgra[4] = { 1, 2, 3, 4 };
    glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    CHECK(px(4, 4)[0] == 3 && px(4, 4)[2] == 1 && px(4, 4)[3] == 4, "BGRA");
    const GLushort lum = 32768;
    glDrawPixels(1, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, &lum);
    CHECK(px(4, 4)[0] == 128 && px(4, 4)[1] == 128 && px(4, 4)[2] == 128, "LUMINANCE ushort %d", px(4, 4)[0]);
    const GLubyte alpha = 7;
    glDrawPixels(1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, &alpha);
    CHECK(px(4, 4)[0] == 0 && px(4, 4)[3] == 7, "ALPHA");
    /* transfer scale and bias, then the clamp */
    glPixelTransferf(GL_RED_SCALE, 2);
    glPixelTransferf(GL_GREEN_BIAS, 0.5f);
    glDrawPixels(1, 1, GL_RGB, GL_FLOAT, rgbf);
    CHECK(px(4, 4)[0] == 255 && px(4, 4)[1] == 191, "scale and bias: %d %d", px(4, 4)[0], px(4, 4)[1]);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    /* zoom: each pixel becomes a 3x2 block; negative zoom mirrors */
    clear();
    glPixelZoom(3, 2);
    glRasterPos2i(10, 10);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(count() == 24 && px(10, 10)[0] == 10 && px(12, 11)[0] == 10 && px(13, 10)[0] == 50 && px(10, 12)[0] == 90, "zoom 3x2");
    clear();
    glPixelZoom(-1, 1);
    glRasterPos2i(10, 10);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(px(9, 10)[0] == 10 && px(8, 10)[0] == 50 && count() == 2, "zoom -1");
    glPixelZoom(1, 1);
    /* depth pixels go through the depth test with the raster colour */
    clear();
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    glRasterPos2i(1, 1);
    const GLfloat depths[2] = { 0.25f, 1.0f };
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    GLfloat z[2];
    glReadPixels(1, 1, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    CHECK(lit(1, 1) && !lit(2, 1) && fabsf(z[0] - 0.25f) < 1e-6f && fabsf(z[1] - 0.5f) < 1e-6f, "depth pixels: %g %g, colours %d %d", z[0], z[1], px(1, 1)[0], px(2, 1)[0]);
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1);

    /* glCopyPixels copies colour through the same path */
    clear();
    glRasterPos2i(4, 4);
    glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glRasterPos2i(20, 20);
    glCopyPixels(4, 4, 2, 2, GL_COLOR);
    CHECK(memcmp(px(20, 20), px(4, 4), 4) == 0 && memcmp(px(21, 21), px(5, 5), 4) == 0, "glCopyPixels");
    glRasterPos2i(5, 4); /* overlapping source and destination */
    glCopyPixels(4, 4, 2, 1, GL_COLOR);
    CHECK(px(5, 4)[0] == 10 && px(6, 4)[0] == 50, "overlapping copy");

    /* glRect: a polygon; glReadPixels sees the pixel transfer too */
    clear();
    glColor3f(1, 1, 1);
    glRecti(2, 2, 6, 5);
    CHECK(count() == 12, "glRect: %d", count());
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    GLubyte r;
    glReadPixels(3, 3, 1, 1, GL_RED, GL_UNSIGNED_BYTE, &r);
    CHECK(r == 128, "glReadPixels applies the transfer: %d", r);
    glPixelTransferf(GL_RED_SCALE, 1);

    /* feedback tokens */
    GLfloat fbuf[32];
    glFeedbackBuffer(32, GL_2D, fbuf);
    glRenderMode(GL_FEEDBACK);
    glRasterPos2i(3, 4);
    glBitmap(0, 0, 0, 0, 1, 0, NULL);
    glDrawPixels(1, 1, GL_RGB, GL_FLOAT, rgbf);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    int n = glRenderMode(GL_RENDER);
    CHECK(n == 9 && fbuf[0] == GL_BITMAP_TOKEN && fbuf[1] == 3 && fbuf[3] == GL_DRAW_PIXEL_TOKEN && fbuf[4] == 4 &&
          fbuf[6] == GL_DRAW_PIXEL_TOKEN, "pixel tokens: %d", n);

    /* state and errors */
    GLfloat zx;
    glPixelZoom(2, 3);
    glGetFloatv(GL_ZOOM_X, &zx);
    CHECK(zx == 2, "GL_ZOOM_X");
    glPixelZoom(1, 1);
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba); CHECK_ERROR(GL_INVALID_VALUE);
    glDrawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_SHORT_5_6_5, rgba); CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, rgba); CHECK_ERROR(GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, rgba); CHECK_ERROR(GL_INVALID_OPERATION);
    {
        /* 3.6.5: an index image becomes RGBA through INDEX_SHIFT, INDEX_OFFSET
         * and the I_TO_* maps (masked to their power-of-two sizes), and not
         * through the RGBA scale and bias */
        static const GLfloat r_map[4] = { 0, 0.2f, 0.4f, 0.6f }, g_map[2] = { 1, 0 }, b_map[4] = { 0, 0, 0, 1 },
                             a_map[1] = { 1 };
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r_map);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g_map);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, b_map);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a_map);
        glPixelTransferi(GL_INDEX_SHIFT, 1);
        glPixelTransferi(GL_INDEX_OFFSET, 1);
        glPixelTransferf(GL_RED_SCALE, 0.0f);
        clear();
        const GLubyte idx[2] = { 1, 4 }; /* (1 << 1) + 1 = 3; (4 << 1) + 1 = 9, masked to 1 (R, B) */
        glRasterPos2i(2, 2);
        glDrawPixels(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
        CHECK_ERROR(GL_NO_ERROR);
        glPixelTransferf(GL_RED_SCALE, 1.0f); /* glReadPixels applies it too */
        GLubyte px[8];
        glReadPixels(2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 153 && px[1] == 0 && px[2] == 255 && px[3] == 255, "index 3: %d %d %d %d", px[0], px[1], px[2], px[3]);
        CHECK(px[4] == 51 && px[5] == 0 && px[6] == 0 && px[7] == 255, "index 9: %d %d %d %d", px[4], px[5], px[6], px[7]);
        /* BITMAP images are indices 0 and 1 */
        static const GLubyte bits[1] = { 0x40 };
        glPixelTransferi(GL_INDEX_SHIFT, 0);
        glPixelTransferi(GL_INDEX_OFFSET, 0);
        glDrawPixels(2, 1, GL_COLOR_INDEX, GL_BITMAP, bits);
        glReadPixels(2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[1] == 255 && px[4] == 51 && px[5] == 0, "bitmap indices: %d %d / %d %d", px[0], px[1], px[4], px[5]);
        glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px); CHECK_ERROR(GL_INVALID_OPERATION);
        static const GLfloat one[1] = { 0 };
        glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, one);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 1, one);
        glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, one);
    }
    glBitmap(-1, 1, 0, 0, 0, 0, L); CHECK_ERROR(GL_INVALID_VALUE);
    glCopyPixels(0, 0, 1, 1, GL_RGBA); CHECK_ERROR(GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR); CHECK_ERROR(GL_INVALID_VALUE);
    glPixelTransferf(GL_ZOOM_X, 1); CHECK_ERROR(GL_INVALID_ENUM);
    glHint(GL_FOG_HINT, GL_RGBA); CHECK_ERROR(GL_INVALID_ENUM);
    glHint(GL_LIGHTING, GL_NICEST); CHECK_ERROR(GL_INVALID_ENUM);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    GLint hint;
    glGetIntegerv(GL_PERSPECTIVE_CORRECTION_HINT, &hint);
    CHECK_EQ_INT(hint, GL_NICEST);
    glBegin(GL_POINTS); glRecti(0, 0, 1, 1); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glBitmap(0, 0, 0, 0, 0, 0, NULL); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS); glWindowPos2i(0, 0); glEnd(); CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK_ERROR(GL_NO_ERROR);

    /* glPixelMap (3.6.3) and the lookups of 3.6.5 */
    GLint size = 0;
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &size);
    CHECK_EQ_INT(size, 1);
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &size);
    CHECK(size >= 32, "MAX_PIXEL_MAP_TABLE %d", size);
    static const GLfloat ramp[5] = { 1, 0.75f, 0.5f, 0.25f, 0 }; /* an inverting map */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 5, ramp);
    static const GLushort g[2] = { 0, 65535 };
    glPixelMapusv(GL_PIXEL_MAP_G_TO_G, 2, g);
    static const GLuint bmap[1] = { 0x80000000u };
    glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 1, bmap);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    clear();
    glWindowPos2i(2, 2);
    const GLubyte src[4] = { 64, 200, 10, 255 }; /* R 0.25 -> entry 1 (0.75); G 0.78 -> entry 1 (1) */
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, src);
    CHECK(px(2, 2)[0] == 191 && px(2, 2)[1] == 255 && px(2, 2)[2] == 128 && px(2, 2)[3] == 0,
          "MAP_COLOR: %u %u %u %u", px(2, 2)[0], px(2, 2)[1], px(2, 2)[2], px(2, 2)[3]);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    GLfloat back[8];
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
    CHECK(back[1] == 0.75f && back[4] == 0, "glGetPixelMapfv");
    GLushort us[5]; /* the whole map is written: room for all of it */
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
    CHECK(us[0] == 65535 && us[1] == 49151, "glGetPixelMapusv: %u %u", us[0], us[1]);
    GLuint ui[2];
    glGetPixelMapuiv(GL_PIXEL_MAP_B_TO_B, ui);
    CHECK(ui[0] == 0x80000000u, "glGetPixelMapuiv: %x", ui[0]);
    /* the stencil map: indices, masked to the table size, through the stencil writemask */
    static const GLuint smap[4] = { 7, 9, 200, 255 };
    glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, smap);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    const GLubyte sidx[2] = { 6, 3 }; /* 6 & 3 = 2 -> 200; 3 -> 255 */
    glStencilMask(0x7f);
    glWindowPos2i(4, 4);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sidx);
    glStencilMask(~0u);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    GLubyte sv[2];
    glReadPixels(4, 4, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    CHECK(sv[0] == (200 & 0x7f) && sv[1] == (255 & 0x7f), "MAP_STENCIL: %u %u", sv[0], sv[1]);
    /* 4.3.2: read back, stencil indices are shifted, offset and mapped too
     * (72 << 1 = 144, + 3 = 147; masked to the 4-entry map: 3 -> 255) */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glReadPixels(4, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    CHECK(sv[0] == (((200 & 0x7f) << 1) + 3), "INDEX_SHIFT 1, INDEX_OFFSET 3 read back: %u, expected %u", sv[0],
          ((200 & 0x7f) << 1) + 3);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(4, 4, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    CHECK(sv[0] == 255, "and MAP_STENCIL: %u, expected smap[147 & 3] = 255", sv[0]);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    /* errors, lists, PIXEL_MODE_BIT */
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, ramp); CHECK_ERROR(GL_INVALID_VALUE); /* not a power of two */
    /* the I_TO_* tables are addressed by an index too: a power of two (3.6.3) */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, ramp); CHECK_ERROR(GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 3, ramp); CHECK_ERROR(GL_INVALID_VALUE);
    /* an image past a quarter of the machine's memory: GL_OUT_OF_MEMORY, nothing asked of the system */
    glWindowPos2i(0, 0);
    glCopyPixels(0, 0, 1 << 30, 1 << 30, GL_COLOR); CHECK_ERROR(GL_OUT_OF_MEMORY);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, ramp); CHECK_ERROR(GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, size + 1, ramp); CHECK_ERROR(GL_INVALID_VALUE);
    glPixelMapfv(GL_TEXTURE_2D, 1, ramp); CHECK_ERROR(GL_INVALID_ENUM);
    glGetPixelMapfv(GL_RED_SCALE, back); CHECK_ERROR(GL_INVALID_ENUM);
    GLint rsize;
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &rsize);
    CHECK_EQ_INT(rsize, 5);
    GLuint list = glGenLists(1);
    static const GLfloat two[2] = { -3, 0.5f };
    glNewList(list, GL_COMPILE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, two);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, two); /* an error when executed */
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glCallList(list);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, back);
    CHECK(back[0] == 0 && back[1] == 0.5f, "from the list, clamped: %g %g", back[0], back[1]);
    glPopAttrib();
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &rsize);
    CHECK_EQ_INT(rsize, 5);
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_pixels");
}
