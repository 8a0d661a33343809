/* test_packed_ds.c [mesa]: EXT_packed_depth_stencil in full (the
 * ARB_framebuffer_object and GL 3.0 text): the DEPTH_STENCIL format with
 * UNSIGNED_INT_24_8 in glDrawPixels, glReadPixels, glCopyPixels,
 * glTexImage, glTexSubImage, glGetTexImage and glCopyTexImage, depth-
 * stencil textures (sampled as depth textures, with the shadow compare),
 * their attachment to framebuffer objects and rendering into them, as
 * MuJoCo's shadow map does, and every error the specs name.
 *
 * The oracle is this file's own: the bytes of a client image are placed by
 * the spec's formulas (3.6.4: row length, alignment, skips, the byte swap
 * of a whole 32-bit word) in code apart from the library's, and a depth of
 * m/255 is the 24-bit word m * 65793 exactly, which every conversion this
 * tests keeps exact (UNSIGNED_BYTE m, UNSIGNED_SHORT 257 m).
 *
 * Built twice: against ilumina, and with -DPDS_MESA against Mesa's
 * libOSMesa, where every check the specs decide runs the same; the few
 * places the two differ on purpose (docs/mesa-differences.md) check each
 * library's own side. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <string.h>

#ifdef PDS_MESA
static const int mesa = 1;
#else
static const int mesa = 0;
#endif

enum { W = 32, H = 16 };
static unsigned char winbuf[W * H * 4];

/* ---- the oracle: client images placed by 3.6.4's formulas ---- */

struct store { int swap, align, row_length, skip_pixels, skip_rows; };

/* byte offset of pixel (i, j) of a w-wide image of 4-byte groups */
static size_t offset_of(const struct store *s, int w, int i, int j)
{
    size_t n = s->row_length > 0 ? (size_t)s->row_length : (size_t)w;
    size_t row = n * 4; /* a group is one 4-byte word: padded only to 8 */
    if (s->align > 4)
        row = (row + (size_t)s->align - 1) / (size_t)s->align * (size_t)s->align;
    return (size_t)s->skip_rows * row + (size_t)(s->skip_pixels + i) * 4 + (size_t)j * row;
}

static size_t image_bytes(const struct store *s, int w, int h) { return offset_of(s, w, 0, h) + 16; }

static void put_word(const struct store *s, unsigned char *img, int w, int i, int j, uint32_t v)
{
    unsigned char *q = img + offset_of(s, w, i, j);
    if (s->swap) { q[0] = (unsigned char)(v >> 24); q[1] = (unsigned char)(v >> 16); q[2] = (unsigned char)(v >> 8); q[3] = (unsigned char)v; }
    else memcpy(q, &v, 4);
}

static uint32_t get_word(const struct store *s, const unsigned char *img, int w, int i, int j)
{
    const unsigned char *q = img + offset_of(s, w, i, j);
    uint32_t v;
    if (s->swap) v = (uint32_t)q[0] << 24 | (uint32_t)q[1] << 16 | (uint32_t)q[2] << 8 | q[3];
    else memcpy(&v, q, 4);
    return v;
}

static void set_store(GLenum swap, GLenum align, GLenum row, GLenum sp, GLenum sr, const struct store *s)
{
    glPixelStorei(swap, s->swap);
    glPixelStorei(align, s->align);
    glPixelStorei(row, s->row_length);
    glPixelStorei(sp, s->skip_pixels);
    glPixelStorei(sr, s->skip_rows);
}
static void unpack_store(const struct store *s)
{
    set_store(GL_UNPACK_SWAP_BYTES, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, s);
}
static void pack_store(const struct store *s)
{
    set_store(GL_PACK_SWAP_BYTES, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, s);
}
static const struct store plain = { 0, 4, 0, 0, 0 };

/* the depth m/255 as a 24-bit word, and a pixel's word */
static uint32_t z24(int m) { return (uint32_t)m * 65793u; }
static uint32_t word(int m, int s) { return z24(m) << 8 | (uint32_t)(s & 0xff); }

/* A word as read back: exactly the one written; Mesa's glDrawPixels
 * takes the depth through a float and may be 1 off in the 24th bit
 * (docs/mesa-differences.md), so its depth is allowed that. */
static int same_word(uint32_t got, uint32_t want)
{
    if (!mesa || got == want)
        return got == want;
    long long dz = (long long)(got >> 8) - (long long)(want >> 8);
    return (got & 0xff) == (want & 0xff) && dz >= -1 && dz <= 1;
}

/* a test pattern: depth step and stencil of pixel (i, j) */
static int pat_m(int i, int j) { return (i * 37 + j * 11) % 256; }
static int pat_s(int i, int j) { return (i * 13 + j * 29 + 1) % 256; }

static void raster_pos(int x, int y)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRasterPos2i(x, y);
}

/* read the window's (or bound framebuffer's) rectangle as DS words */
static void read_words(int x, int y, int w, int h, uint32_t *out)
{
    pack_store(&plain);
    glReadPixels(x, y, w, h, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, out);
}

/* ---- errors of format and type (3.6.4, 4.3.2, 3.8.1, 6.1.4) ---- */

static void test_format_errors(void)
{
    uint32_t buf[64] = { 0 };
    raster_pos(0, 0);
    CHECK_ERROR(GL_NO_ERROR);
    /* DEPTH_STENCIL takes UNSIGNED_INT_24_8 only: INVALID_ENUM */
    static const GLenum bad_types[] = { GL_UNSIGNED_INT, GL_FLOAT, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_BITMAP,
                                        GL_UNSIGNED_INT_8_8_8_8 };
    for (unsigned k = 0; k < sizeof bad_types / sizeof bad_types[0]; k++) {
        glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, bad_types[k], buf);
        CHECK_ERROR(GL_INVALID_ENUM);
        glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, bad_types[k], buf);
        CHECK_ERROR(GL_INVALID_ENUM);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, GL_DEPTH_STENCIL_EXT, bad_types[k], buf);
        CHECK_ERROR(GL_INVALID_ENUM);
    }
    /* UNSIGNED_INT_24_8 with any other format: INVALID_OPERATION */
    static const GLenum bad_formats[] = { GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_RGBA, GL_LUMINANCE_ALPHA,
                                          GL_RED, GL_BGRA };
    for (unsigned k = 0; k < sizeof bad_formats / sizeof bad_formats[0]; k++) {
        glReadPixels(0, 0, 1, 1, bad_formats[k], GL_UNSIGNED_INT_24_8_EXT, buf);
        CHECK_ERROR(GL_INVALID_OPERATION);
        glDrawPixels(1, 1, bad_formats[k], GL_UNSIGNED_INT_24_8_EXT, buf);
        CHECK_ERROR(GL_INVALID_OPERATION);
    }
    /* 3.8.1: depth(-stencil) formats with depth(-stencil) bases only */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 1, 1, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, 1, 1, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    /* TexSubImage: a colour image into it, or it into a colour image */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    /* 6.1.4: DEPTH_COMPONENT of a depth-stencil image is allowed, colour not */
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* ... and of a depth-only image, DEPTH_STENCIL is not */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 1, 1, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, buf);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* 3.8.1: depth-stencil textures are 1D or 2D */
    glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH24_STENCIL8_EXT, 1, 1, 1, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT,
                 buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH24_STENCIL8_EXT, 4, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 8, 8, 0, GL_DEPTH_STENCIL_EXT,
                 GL_UNSIGNED_INT_24_8_EXT, NULL);
    CHECK_ERROR(GL_NO_ERROR);
    GLint v = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    CHECK_EQ_INT(v, 8);
    /* a cube face: ilumina keeps ARB_framebuffer_object's 1D/2D rule
     * (GL 2.1 based); Mesa follows GL 3.0's later text and accepts it */
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH24_STENCIL8_EXT, 4, 4, 0, GL_DEPTH_STENCIL_EXT,
                 GL_UNSIGNED_INT_24_8_EXT, NULL);
    CHECK_ERROR(mesa ? GL_NO_ERROR : GL_INVALID_OPERATION);
    /* CopyPixels takes DEPTH_STENCIL as its type; not as an unknown one */
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT);
    CHECK_ERROR(GL_NO_ERROR);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT);
    CHECK_ERROR(GL_INVALID_ENUM);
}

/* ---- DrawPixels and ReadPixels through every pixel-store mode ---- */

static void test_draw_read(void)
{
    static const struct store stores[] = {
        { 0, 4, 0, 0, 0 }, { 1, 4, 0, 0, 0 }, { 0, 8, 0, 0, 0 }, { 1, 8, 7, 2, 1 },
        { 0, 1, 9, 3, 2 }, { 1, 2, 0, 1, 3 },
    };
    const int w = 5, h = 3; /* odd: ALIGNMENT 8 pads each row */
    static unsigned char img[4096], out[4096];
    for (unsigned k = 0; k < sizeof stores / sizeof stores[0]; k++) {
        const struct store *s = &stores[k];
        /* Mesa's glDrawPixels swaps the stencil of a swapped word but not
         * its depth (docs/mesa-differences.md): it draws unswapped */
        struct store ds = *s;
        if (mesa)
            ds.swap = 0;
        glClearDepth(1.0);
        glClearStencil(0);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        memset(img, 0xa5, sizeof img);
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
                put_word(&ds, img, w, i, j, word(pat_m(i + k, j), pat_s(i, j + k)));
        unpack_store(&ds);
        raster_pos(3, 2);
        glDrawPixels(w, h, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, img);
        CHECK_ERROR(GL_NO_ERROR);
        unpack_store(&plain);
        /* read back with the same modes: the client's bytes outside the
         * groups stay as they were */
        memset(out, 0xa5, sizeof out);
        pack_store(s);
        glReadPixels(3, 2, w, h, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, out);
        CHECK_ERROR(GL_NO_ERROR);
        pack_store(&plain);
        int bad = 0;
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++) {
                bad += !same_word(get_word(s, out, w, i, j), word(pat_m(i + k, j), pat_s(i, j + k)));
                if (getenv("PDS_DEBUG") && get_word(s, out, w, i, j) != word(pat_m(i + k, j), pat_s(i, j + k)))
                    fprintf(stderr, "  store %u (%d,%d): 0x%08x want 0x%08x\n", k, i, j, get_word(s, out, w, i, j),
                            word(pat_m(i + k, j), pat_s(i, j + k)));
            }
        CHECK(bad == 0, "store %u: %d pixels differ", k, bad);
        if (!mesa)
            CHECK(memcmp(out, img, image_bytes(s, w, h)) == 0, "store %u: the image's bytes, padding kept", k);
        /* each half as its own format: depth m/255 as UNSIGNED_BYTE m, the index */
        unsigned char d8[15], s8[15];
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(3, 2, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, d8);
        glReadPixels(3, 2, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s8);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        bad = 0;
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
                bad += d8[j * w + i] != pat_m(i + k, j) || s8[j * w + i] != pat_s(i, j + k);
        if (getenv("PDS_DEBUG") && bad)
            fprintf(stderr, "  apart: d8 %d want %d, s8 %d want %d\n", d8[0], pat_m(k, 0), s8[0], pat_s(0, k));
        CHECK(bad == 0, "store %u: depth and stencil apart, %d differ", k, bad);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* 4.3.1: only the scissor and the masks apply: the depth test, the
     * stencil test and the colour are bypassed */
    glClearDepth(0.0);
    glClearStencil(0);
    glClearColor(0, 0, 0, 0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 2, H);
    uint32_t four[4] = { word(51, 0x3c), word(102, 0x3c), word(153, 0x3c), word(204, 0x3c) };
    raster_pos(0, 0);
    glStencilMask(0x0f);
    glDrawPixels(4, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, four);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glStencilMask(0xff);
    uint32_t got[4];
    read_words(0, 0, 4, 1, got);
    CHECK_EQ_INT(got[0], word(51, 0x0c));
    CHECK_EQ_INT(got[1], word(102, 0x0c));
    CHECK_EQ_INT(got[2], word(0, 0)); /* scissored */
    CHECK_EQ_INT(got[3], word(0, 0));
    unsigned char rgba[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    CHECK(rgba[0] == 0 && rgba[3] == 0, "no colour written");
    /* a zoomed image: each group fills zoom_x x zoom_y pixels (3.6.4) */
    uint32_t pair[2] = { word(17, 0x51), word(34, 0x52) }, zoomed[8];
    glPixelZoom(2.0f, 2.0f);
    raster_pos(8, 10);
    glDrawPixels(2, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, pair);
    glPixelZoom(1.0f, 1.0f);
    read_words(8, 10, 4, 2, zoomed);
    for (int k = 0; k < 8; k++)
        CHECK(same_word(zoomed[k], pair[(k % 4) / 2]), "zoomed %d: 0x%x", k, zoomed[k]);
    read_words(12, 10, 1, 1, got);
    CHECK_EQ_INT(got[0], word(0, 0));
    /* DEPTH_WRITEMASK off: the stencil alone */
    glDepthMask(GL_FALSE);
    raster_pos(0, 0);
    glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, &four[3]);
    glDepthMask(GL_TRUE);
    read_words(0, 0, 1, 1, got);
    CHECK_EQ_INT(got[0], word(51, 0x3c));

    /* the transfer operations: INDEX_SHIFT, INDEX_OFFSET and MAP_STENCIL on
     * the index (drawing and reading), DEPTH_SCALE and BIAS on the depth */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    uint32_t in[2] = { word(255, 10), word(0, 200) };
    raster_pos(5, 5);
    glDrawPixels(2, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, in);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    read_words(5, 5, 2, 1, got);
    /* Mesa's glDrawPixels leaves a depth-stencil group's index as it is
     * (docs/mesa-differences.md); its glReadPixels applies them */
    int s0 = mesa ? 10 : 23, s1 = mesa ? 200 : (200 * 2 + 3) & 0xff;
    CHECK_EQ_INT(got[0], word(255, s0));
    CHECK_EQ_INT(got[1], word(0, s1));
    GLushort map[4] = { 7, 9, 11, 13 };
    glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 4, map);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glPixelTransferi(GL_INDEX_OFFSET, -1);
    read_words(5, 5, 2, 1, got);
    CHECK_EQ_INT(got[0], word(255, map[(s0 - 1) & 3]));
    CHECK_EQ_INT(got[1], word(0, map[(s1 - 1) & 3]));
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    /* depth 1 scaled by 0.5 and biased by 0.25 (exactly 3/4 of 2^24 - 1,
     * rounded) on the way in, and 0 biased to 0.5 on the way out */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    raster_pos(5, 5);
    glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, in);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    read_words(5, 5, 1, 1, got);
    uint32_t three_quarters = (uint32_t)floor(0.75 * 16777215.0 + 0.5);
    CHECK(got[0] >> 8 >= three_quarters - (mesa ? 1u : 0u) && got[0] >> 8 <= three_quarters && (got[0] & 0xff) == 10,
          "scaled depth 0x%x", got[0]);
    glPixelTransferf(GL_DEPTH_BIAS, 0.5f);
    read_words(6, 5, 1, 1, got);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    CHECK(got[0] >> 8 == 8388608 || got[0] >> 8 == 8388607, "biased depth 0x%x", got[0]);
    CHECK_EQ_INT(got[0] & 0xff, s1);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- display lists keep the unpacked image (5.4) ---- */

static void test_lists(void)
{
    uint32_t img[2] = { word(85, 0x11), word(170, 0x22) };
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawPixels(2, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, img);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 2, 1, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT,
                 img);
    glEndList();
    img[0] = img[1] = 0; /* the list holds its own copy */
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    raster_pos(4, 4);
    glCallList(list);
    CHECK_ERROR(GL_NO_ERROR);
    uint32_t got[2];
    read_words(4, 4, 2, 1, got);
    CHECK(same_word(got[0], word(85, 0x11)) && same_word(got[1], word(170, 0x22)), "replayed 0x%x 0x%x", got[0],
          got[1]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, got);
    CHECK(got[0] == word(85, 0x11) && got[1] == word(170, 0x22), "texture from the list 0x%x 0x%x", got[0], got[1]);
    glDeleteTextures(1, &t);
    glDeleteLists(list, 1);
}

/* ---- CopyPixels DEPTH_STENCIL ---- */

static void test_copy_pixels(void)
{
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    uint32_t src[12];
    for (int k = 0; k < 12; k++)
        src[k] = word(pat_m(k, 1), pat_s(k, 2));
    raster_pos(1, 1);
    glDrawPixels(4, 3, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, src);
    raster_pos(20, 8);
    glCopyPixels(1, 1, 4, 3, GL_DEPTH_STENCIL_EXT);
    CHECK_ERROR(GL_NO_ERROR);
    uint32_t got[12], drawn[12];
    read_words(20, 8, 4, 3, got);
    read_words(1, 1, 4, 3, drawn);
    int bad = 0;
    for (int k = 0; k < 12; k++) /* (Mesa's copy may move the depth another step) */
        bad += !same_word(drawn[k], src[k]) || !same_word(got[k], drawn[k]);
    CHECK(bad == 0, "copied: %d differ", bad);
    /* the stencil writemask applies to the copy too: a new source pixel,
     * copied with the low four bits writable only */
    uint32_t c4 = word(153, 0xc4);
    raster_pos(1, 1);
    glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, &c4);
    glStencilMask(0x0f);
    raster_pos(20, 8);
    glCopyPixels(1, 1, 1, 1, GL_DEPTH_STENCIL_EXT);
    glStencilMask(0xff);
    read_words(20, 8, 1, 1, got);
    CHECK(same_word(got[0], word(153, (pat_s(0, 2) & 0xf0) | 0x04)), "masked copy 0x%x", got[0]);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- depth-stencil textures: images, queries, copies ---- */

static GLuint ds_texture(int w, int h, const void *data)
{
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, w, h, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT,
                 data);
    return t;
}

static void test_textures(void)
{
    static const struct store stores[] = { { 0, 4, 0, 0, 0 }, { 1, 8, 6, 1, 2 }, { 0, 1, 0, 2, 0 } };
    const int w = 4, h = 3; /* non-power-of-two sizes are not allowed: w 4, h 3 for sub-images */
    static unsigned char img[4096], out[4096];
    for (unsigned k = 0; k < sizeof stores / sizeof stores[0]; k++) {
        const struct store *s = &stores[k];
        struct store us = *s; /* Mesa does not swap the depth it unpacks (above) */
        if (mesa)
            us.swap = 0;
        memset(img, 0x5a, sizeof img);
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < w; i++)
                put_word(&us, img, w, i, j, word(pat_m(i, j + k), pat_s(i + k, j)));
        unpack_store(&us);
        GLuint t = ds_texture(w, 4, img);
        unpack_store(&plain);
        if (mesa) /* what glGetTexImage writes, with the swap */
            for (int j = 0; j < 4; j++)
                for (int i = 0; i < w; i++)
                    put_word(s, img, w, i, j, word(pat_m(i, j + k), pat_s(i + k, j)));
        CHECK_ERROR(GL_NO_ERROR);
        memset(out, 0x5a, sizeof out);
        pack_store(s);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, out);
        pack_store(&plain);
        CHECK_ERROR(GL_NO_ERROR);
        CHECK(memcmp(out, img, image_bytes(s, w, 4)) == 0, "store %u: glGetTexImage gives the bytes back", k);
        /* the depth alone, m/255 as UNSIGNED_SHORT 257 m */
        GLushort d16[16];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, d16);
        int bad = 0;
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < w; i++)
                bad += d16[j * w + i] != 257 * pat_m(i, j + k);
        CHECK(bad == 0, "store %u: depth as UNSIGNED_SHORT, %d differ", k, bad);
        /* a sub-image of 2 x 3 at (1, 1), with the same modes */
        for (int j = 0; j < h; j++)
            for (int i = 0; i < 2; i++)
                put_word(&us, img, 2, i, j, word(255 - i - j, 0x80 + i + 4 * j));
        unpack_store(&us);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 3, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, img);
        unpack_store(&plain);
        uint32_t all[16];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, all);
        bad = 0;
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < w; i++) {
                int in = i >= 1 && i < 3 && j >= 1;
                uint32_t want = in ? word(255 - (i - 1) - (j - 1), 0x80 + (i - 1) + 4 * (j - 1))
                                   : word(pat_m(i, j + k), pat_s(i + k, j));
                bad += all[j * w + i] != want;
            }
        CHECK(bad == 0, "store %u: sub-image, %d differ", k, bad);
        glDeleteTextures(1, &t);
    }
    /* the level queries */
    GLuint t = ds_texture(8, 8, NULL);
    GLint v;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    CHECK_EQ_INT(v, 24);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE_EXT, &v);
    CHECK_EQ_INT(v, 8);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    CHECK_EQ_INT(v, GL_DEPTH24_STENCIL8_EXT);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v);
    CHECK_EQ_INT(v, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE_EXT, &v);
    CHECK_EQ_INT(v, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 8, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE_EXT, &v);
    CHECK_EQ_INT(v, 0);
    CHECK_ERROR(GL_NO_ERROR);

    /* a depth image into a depth-stencil texture: its depth (the stencil is
     * undefined); a depth-stencil image into a depth texture: the depth */
    uint32_t dw[4] = { 0xffffffffu, 0, 0x80000000u, 0x40000000u };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, dw);
    uint32_t back[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, back);
    CHECK_EQ_INT(back[0] >> 8, 0xffffff);
    CHECK_EQ_INT(back[1] >> 8, 0);
    CHECK(back[2] >> 8 == 0x800000 || back[2] >> 8 == 0x7fffff, "half: 0x%x", back[2]);
    uint32_t dsw[4] = { word(255, 1), word(0, 2), word(51, 3), word(204, 4) };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, dsw);
    unsigned char d8[4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, d8);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    CHECK(d8[0] == 255 && d8[1] == 0 && d8[2] == 51 && d8[3] == 204, "depth of DS groups %d %d %d %d", d8[0], d8[1],
          d8[2], d8[3]);
    CHECK_ERROR(GL_NO_ERROR);

    /* CopyTexImage and CopyTexSubImage from the window's depth and stencil */
    glClearDepth(102.0 / 255.0);
    glClearStencil(0x77);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 0, 0, 4, 4, 0);
    CHECK_ERROR(GL_NO_ERROR);
    uint32_t c16[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, c16);
    int bad = 0;
    for (int k = 0; k < 16; k++)
        bad += c16[k] != word(102, 0x77);
    CHECK(bad == 0, "CopyTexImage2D: %d differ (0x%x)", bad, c16[0]);
    uint32_t two[2] = { word(17, 0x21), word(34, 0x42) };
    raster_pos(10, 10);
    glDrawPixels(2, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, two);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 3, 10, 10, 2, 1);
    CHECK_ERROR(GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, c16);
    CHECK_EQ_INT(c16[3 * 4 + 2], two[0]);
    CHECK_EQ_INT(c16[3 * 4 + 3], two[1]);
    CHECK_EQ_INT(c16[3 * 4 + 1], word(102, 0x77));
    /* 1D */
    glDeleteTextures(1, &t);
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_1D, t);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH24_STENCIL8_EXT, 10, 10, 2, 0);
    glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, c16);
    CHECK(c16[0] == two[0] && c16[1] == two[1], "CopyTexImage1D 0x%x 0x%x", c16[0], c16[1]);
    glDeleteTextures(1, &t);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- framebuffer objects: attachment, completeness, the errors where a
 * framebuffer lacks depth or stencil ---- */

static GLenum status(void) { return glCheckFramebufferStatus(GL_FRAMEBUFFER); }

static void test_attachments(void)
{
    GLuint fb, t = ds_texture(16, 16, NULL), d = 0, c;
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    GLint v;
    glGetIntegerv(GL_STENCIL_BITS, &v);
    CHECK_EQ_INT(v, 0);
    glGetIntegerv(GL_DEPTH_BITS, &v);
    CHECK_EQ_INT(v, 24);
    /* a depth buffer and no stencil: every DEPTH_STENCIL operation refuses */
    uint32_t buf[4] = { 0 };
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    raster_pos(0, 0);
    glDrawPixels(1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 0, 0, 4, 4, 0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 4, 4, 0);
    CHECK_ERROR(GL_NO_ERROR);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 0, 0, 4, 4, 0); /* still no stencil */
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDeleteTextures(1, &t2);
    /* the same texture at the stencil attachment too: both buffers */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glGetIntegerv(GL_STENCIL_BITS, &v);
    CHECK_EQ_INT(v, 8);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_NO_ERROR);
    /* stencil alone */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, buf);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* DEPTH_STENCIL_ATTACHMENT sets both */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                          &v);
    CHECK_EQ_INT(v, t);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
    CHECK_EQ_INT(v, t);
    /* a depth-only texture at the stencil attachment: not stencil-renderable */
    glGenTextures(1, &d);
    glBindTexture(GL_TEXTURE_2D, d);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 16, 16, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, d, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
    /* a depth-stencil texture at a colour attachment: not colour-renderable */
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    /* a mip level: level 1 of an 8 x 8 texture with a colour image of its size */
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_DEPTH24_STENCIL8_EXT, 8, 8, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT,
                 NULL);
    glGenTextures(1, &c);
    glBindTexture(GL_TEXTURE_2D, c);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, c, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, t, 1);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    /* Mesa refuses a level above the base of a texture that is not mipmap
     * complete (a later GL's rule, docs/mesa-differences.md); with
     * MAX_LEVEL 1 the two levels are complete and it takes it */
    CHECK_EQ_INT(status(), mesa ? GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT : GL_FRAMEBUFFER_COMPLETE);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
    CHECK_EQ_INT(status(), GL_FRAMEBUFFER_COMPLETE);
    {
        glClearDepth(51.0 / 255.0);
        glClearStencil(0x33);
        glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glBindTexture(GL_TEXTURE_2D, t);
        uint32_t l1[64];
        glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, l1);
        CHECK_EQ_INT(l1[0], word(51, 0x33));
        CHECK_EQ_INT(l1[63], word(51, 0x33));
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fb);
    glDeleteTextures(1, &t);
    glDeleteTextures(1, &d);
    glDeleteTextures(1, &c);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- rendering into a depth-stencil texture and sampling it ---- */

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.5f); glVertex3f(x0, y0, z);
    glTexCoord3f(1, 0, 0.5f); glVertex3f(x1, y0, z);
    glTexCoord3f(1, 1, 0.5f); glVertex3f(x1, y1, z);
    glTexCoord3f(0, 1, 0.5f); glVertex3f(x0, y1, z);
    glEnd();
}

static void test_shadow_map(void)
{
    enum { S = 64 };
    /* MuJoCo's shadow map, call for call (render_context.c) */
    GLuint tex, fb;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, S, S, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glGenFramebuffers(1, &fb);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, tex, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    CHECK_EQ_INT(glCheckFramebufferStatus(GL_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
    CHECK_ERROR(GL_NO_ERROR);
    /* the depth pass: window depth 0.25 (z = -0.5 in an identity
     * projection) over the left half, 1 elsewhere */
    glViewport(0, 0, S, S);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_TEXTURE_2D);
    quad(-1, -1, 0, 1, -0.5f);
    glDisable(GL_DEPTH_TEST);
    CHECK_ERROR(GL_NO_ERROR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    /* the texture holds what was drawn: 24-bit 0.25 and 1 */
    uint32_t *texels = malloc(S * S * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, texels);
    uint32_t quarter = (uint32_t)floor(0.25 * 16777215.0 + 0.5);
    CHECK(texels[5 * S + 3] >> 8 == quarter || texels[5 * S + 3] >> 8 == quarter - 1, "drawn depth 0x%x",
          texels[5 * S + 3]);
    CHECK_EQ_INT(texels[5 * S + S - 3] >> 8, 0xffffff);
    free(texels);

    /* sampling with the shadow compare: r = 0.5 >= 0.25 passes (white), r =
     * 0.5 >= 1 fails (black); INTENSITY puts it in alpha too */
    glViewport(0, 0, W, H);
    glClearColor(0.2f, 0.2f, 0.2f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    quad(-1, -1, 1, 1, 0);
    glFinish();
    unsigned char *left = winbuf + 4 * (4 * W + 2), *right = winbuf + 4 * (4 * W + W - 3);
    CHECK(left[0] == 255 && left[1] == 255 && left[2] == 255 && left[3] == 255, "lit %d %d %d %d", left[0], left[1],
          left[2], left[3]);
    CHECK(right[0] == 0 && right[1] == 0 && right[2] == 0 && right[3] == 0, "shadowed %d %d %d %d", right[0], right[1],
          right[2], right[3]);
    /* LEQUAL turns it over */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    quad(-1, -1, 1, 1, 0);
    glFinish();
    CHECK(left[0] == 0 && right[0] == 255, "LEQUAL %d %d", left[0], right[0]);
    /* no compare, LUMINANCE: the depth itself, 0.25 as 64 */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    quad(-1, -1, 1, 1, 0);
    glFinish();
    CHECK(left[0] == 64 && left[3] == 255 && right[0] == 255, "depth as luminance %d %d %d", left[0], left[3],
          right[0]);
    glDisable(GL_TEXTURE_2D);

    /* the stencil lands in the texture too: DEPTH_STENCIL_ATTACHMENT, a
     * stencil REPLACE pass over the bottom half */
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D, tex, 0);
    CHECK_EQ_INT(glCheckFramebufferStatus(GL_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
    glViewport(0, 0, S, S);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 5, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_DEPTH_TEST);
    quad(-1, -1, 1, 0, -1.0f); /* depth 0: passes LEQUAL everywhere */
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    GLubyte st[2];
    glReadPixels(10, 10, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st[0]);
    glReadPixels(10, 50, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st[1]);
    CHECK(st[0] == 5 && st[1] == 0, "stencil drawn %d %d", st[0], st[1]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, W, H);
    uint32_t *after = malloc(S * S * 4);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, after);
    CHECK_EQ_INT(after[10 * S + 10], word(0, 5));
    CHECK_EQ_INT(after[50 * S + 10] & 0xff, 0);
    CHECK(after[50 * S + 10] >> 8 == quarter || after[50 * S + 10] >> 8 == quarter - 1, "kept depth 0x%x",
          after[50 * S + 10]);
    free(after);
    glDeleteFramebuffers(1, &fb);
    glDeleteTextures(1, &tex);
    CHECK_ERROR(GL_NO_ERROR);
}

/* ---- mipmaps ---- */

static void test_mipmaps(void)
{
    uint32_t img[4] = { word(0, 1), word(102, 2), word(51, 3), word(255, 4) };
    GLuint t = ds_texture(2, 2, img);
    glGenerateMipmap(GL_TEXTURE_2D);
    /* the spec asks for a box-filtered depth; Mesa refuses depth-stencil
     * bases (docs/mesa-differences.md) */
    CHECK_ERROR(mesa ? GL_INVALID_OPERATION : GL_NO_ERROR);
    if (!mesa) {
        uint32_t one;
        glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, &one);
        CHECK_EQ_INT(one, word(102, 1)); /* (0 + 102 + 51 + 255) / 4 steps, the first stencil */
    }
    glDeleteTextures(1, &t);
    CHECK_ERROR(GL_NO_ERROR);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, winbuf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    GLint bits;
    glGetIntegerv(GL_DEPTH_BITS, &bits);
    CHECK_EQ_INT(bits, 24);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_EXT_packed_depth_stencil "), "advertised");
    test_format_errors();
    test_draw_read();
    test_copy_pixels();
    test_lists();
    test_textures();
    test_attachments();
    test_shadow_map();
    test_mipmaps();
    OSMesaDestroyContext(ctx);
    return check_finish(mesa ? "packed_ds_mesa" : "packed_ds");
}
