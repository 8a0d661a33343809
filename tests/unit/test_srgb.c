/* test_srgb.c [TOLERANCE]: sRGB textures (EXT_texture_sRGB, GL 2.1
 * 3.8.15). Each of the twelve sRGB internal formats, sampled texel by
 * texel: red, green and blue (luminance's L) decoded as the extension's
 * formula says, worked out here with the C library's pow; alpha as
 * stored. LINEAR filtering decodes before it filters (the spec's preferred
 * order, which the test tells from the other by a pair of texels); the
 * border colour is used as given; glGetTexImage returns the stored,
 * encoded values; the size queries say 8 bits. MuJoCo makes its textures
 * sRGB without asking (issue 20). Built twice: against ilumina (exact,
 * TOLERANCE 0) and against Mesa's libOSMesa (tests/CMakeLists.txt) with
 * the tolerance of Mesa's float table. */
#define GL_GLEXT_PROTOTYPES 1
#include "../common/check.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <string.h>

#define W 256
#define H 2
static unsigned char fb[W * H * 4];
static int tolerance;

static double decode(int v)
{
    double cs = v / 255.0;
    return cs <= 0.04045 ? cs / 12.92 : pow((cs + 0.055) / 1.055, 2.4);
}

static int to8(double c) { return (int)floor(c * 255.0 + 0.5); }

#define CHECK_NEAR8(got, want, what, i) \
    CHECK(abs((int)(got) - (int)(want)) <= tolerance, "%s at %d: %d, expected %d", what, i, (int)(got), (int)(want))

/* Clear, then draw the quad x in [0, w), y in [0, 1) with texture
 * coordinates s from s0 to s1 across it and t = t0 (pixel-exact: the
 * projection maps a unit to a pixel). */
static void draw_quad(int w, float s0, float s1, float t0)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(0, 0);
    glTexCoord2f(s1, t0); glVertex2f((float)w, 0);
    glTexCoord2f(s1, t0); glVertex2f((float)w, 1);
    glTexCoord2f(s0, t0); glVertex2f(0, 1);
    glEnd();
    glFinish();
}

/* a w-texel-wide, 1-high texture across a w x 1 quad on row 0 (NEAREST,
 * REPLACE): pixel i shows texel i */
static void draw_row(int w) { draw_quad(w, 0.0f, 1.0f, 0.5f); }

struct format { GLenum internal; GLenum base; const char *name; };

static void test_formats(void)
{
    static const struct format formats[] = {
        { GL_SRGB, GL_RGB, "SRGB" }, { GL_SRGB8, GL_RGB, "SRGB8" }, { GL_COMPRESSED_SRGB, GL_RGB, "COMPRESSED_SRGB" },
        { GL_SRGB_ALPHA, GL_RGBA, "SRGB_ALPHA" }, { GL_SRGB8_ALPHA8, GL_RGBA, "SRGB8_ALPHA8" },
        { GL_COMPRESSED_SRGB_ALPHA, GL_RGBA, "COMPRESSED_SRGB_ALPHA" },
        { GL_SLUMINANCE, GL_LUMINANCE, "SLUMINANCE" }, { GL_SLUMINANCE8, GL_LUMINANCE, "SLUMINANCE8" },
        { GL_COMPRESSED_SLUMINANCE, GL_LUMINANCE, "COMPRESSED_SLUMINANCE" },
        { GL_SLUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, "SLUMINANCE_ALPHA" },
        { GL_SLUMINANCE8_ALPHA8, GL_LUMINANCE_ALPHA, "SLUMINANCE8_ALPHA8" },
        { GL_COMPRESSED_SLUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, "COMPRESSED_SLUMINANCE_ALPHA" },
    };
    /* texel i: R = i, G = 255 - i, B = (i * 7) % 256, A = (i * 3) % 256 */
    static unsigned char img[W * 4];
    for (int i = 0; i < W; i++) {
        img[4 * i] = (unsigned char)i;
        img[4 * i + 1] = (unsigned char)(255 - i);
        img[4 * i + 2] = (unsigned char)((i * 7) % 256);
        img[4 * i + 3] = (unsigned char)((i * 3) % 256);
    }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    for (size_t f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        const struct format *fm = &formats[f];
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fm->internal, W, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        CHECK(glGetError() == GL_NO_ERROR, "%s accepted", fm->name);
        GLint v = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &v);
        if (v && tolerance) {
            /* Mesa compresses the generic COMPRESSED_* formats (with S3TC),
             * as the spec allows; ilumina does not, and is checked below */
            printf("test_srgb: %s is compressed here: not compared\n", fm->name);
            continue;
        }
        CHECK(v == GL_FALSE, "%s: stored uncompressed", fm->name);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        /* ilumina answers the format the program gave; Mesa names
         * COMPRESSED_SLUMINANCE[_ALPHA] by a base format here
         * (docs/mesa-differences.md) */
        CHECK(v == (GLint)fm->internal || (tolerance && strncmp(fm->name, "COMPRESSED_SLUMINANCE", 21) == 0),
              "%s: TEXTURE_INTERNAL_FORMAT 0x%x", fm->name, v);
        int rgb = fm->base == GL_RGB || fm->base == GL_RGBA, lum = !rgb;
        int alpha = fm->base == GL_RGBA || fm->base == GL_LUMINANCE_ALPHA;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, rgb ? GL_TEXTURE_RED_SIZE : GL_TEXTURE_LUMINANCE_SIZE, &v);
        CHECK(v == 8, "%s: 8 bits of colour, not %d", fm->name, v);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v);
        CHECK(v == (alpha ? 8 : 0), "%s: %d bits of alpha", fm->name, v);
        draw_row(W);
        for (int i = 0; i < W; i++) {
            const unsigned char *p = fb + 4 * i, *t = img + 4 * i;
            for (int c = 0; c < 3; c++) {
                /* luminance is the red component, in every channel (table 3.15) */
                int want = to8(decode(lum ? t[0] : t[c]));
                CHECK_NEAR8(p[c], want, fm->name, i);
            }
            CHECK_NEAR8(p[3], alpha ? t[3] : 255, fm->name, i);
        }
        /* glGetTexImage gives the texels as stored: encoded (luminance as
         * red, green and blue 0: 6.1.4, table 6.1) */
        static unsigned char back[W * 4];
        memset(back, 0xcd, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        for (int i = 0; i < W; i += 17) {
            const unsigned char *t = img + 4 * i;
            for (int c = 0; c < 3; c++)
                CHECK(back[4 * i + c] == (lum ? (c == 0 ? t[0] : 0) : t[c]), "%s: glGetTexImage texel %d channel %d: %d",
                      fm->name, i, c, back[4 * i + c]);
        }
    }
    /* the S3TC sRGB formats need S3TC, which ilumina does not have (Mesa does) */
    if (!strstr((const char *)glGetString(GL_EXTENSIONS), "GL_EXT_texture_compression_s3tc")) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        CHECK_ERROR(GL_INVALID_VALUE);
    }
    glDeleteTextures(1, &tex);
    glDisable(GL_TEXTURE_2D);
}

/* LINEAR between two texels: decoded, then weighted (0.5 each at the
 * middle), not weighted and then decoded */
static void test_linear_and_border(void)
{
    static const unsigned char two[2 * 4] = { 0, 10, 40, 255, 200, 250, 120, 0 };
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, two);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    /* pixel (0, 0) at s = 0.5: u = 1, halfway between the two texels */
    draw_quad(1, 0.5f, 0.5f, 0.5f);
    for (int c = 0; c < 3; c++) {
        int want = to8(0.5 * decode(two[c]) + 0.5 * decode(two[4 + c]));
        int after = to8(decode((int)floor(0.5 * two[c] + 0.5 * two[4 + c] + 0.5)));
        CHECK(want != after, "channel %d tells the two orders apart (%d, %d)", c, want, after);
        CHECK_NEAR8(fb[c], want, "LINEAR decodes before filtering", c);
    }
    CHECK_NEAR8(fb[3], to8(0.5 * 255 / 255.0 + 0.5 * 0), "LINEAR alpha", 3);

    /* the border colour is linear already: CLAMP_TO_BORDER outside the image */
    static const float border[4] = { 0.4f, 0.1f, 0.8f, 0.6f };
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    draw_quad(1, 3.0f, 3.0f, 3.0f);
    for (int c = 0; c < 4; c++)
        CHECK_NEAR8(fb[c], to8((double)border[c]), "the border colour, not decoded", c);
    glDeleteTextures(1, &tex);
    glDisable(GL_TEXTURE_2D);
}

int main(int argc, char **argv)
{
    tolerance = argc > 1 ? atoi(argv[1]) : 0;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 2;
    }
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext && strstr(ext, "GL_EXT_texture_sRGB ") != NULL, "GL_EXT_texture_sRGB is advertised");
    test_formats();
    test_linear_and_border();
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return check_finish(argc > 1 && tolerance ? "test_srgb (Mesa)" : "test_srgb");
}
