/* calls.c: bytes to GL and OSMesa calls (see fuzz.h).
 *
 * The reader (fz_*) draws each argument from the input; the table of
 * entry points is generated from the library's entry list and the GL
 * headers (gen_calls.py, calls_gen.inc), and the entry points whose
 * memory depends on their other arguments are written here, below. */
#define GL_GLEXT_PROTOTYPES 1
#include "fuzz.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#ifndef FZ_MESA
#include <ilumina/ilumina.h>
#endif
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the session's state ---- */

#define FZ_CONTEXTS 4
#define FZ_MAXV 256          /* client arrays hold this many elements */
#define FZ_STRIDE 64         /* the largest positive stride passed */
#define FZ_STORE 64          /* the largest pixel-store length or skip passed */
#define FZ_PIXELS 65536      /* the most pixels an image the harness supplies has */

enum fz_type { FZ_FLOAT, FZ_DOUBLE, FZ_INT, FZ_UINT, FZ_SHORT, FZ_USHORT, FZ_BYTE, FZ_UBYTE };
enum fz_family { FZ_LIGHT, FZ_MATERIAL, FZ_LIGHTMODEL, FZ_FOG, FZ_TEXENV, FZ_TEXGEN, FZ_TEXPARAM, FZ_POINTPARAM };
enum fz_array { FZ_A_VERTEX, FZ_A_NORMAL, FZ_A_COLOR, FZ_A_SECONDARY, FZ_A_INDEX, FZ_A_FOG, FZ_A_EDGE,
                FZ_A_TEXCOORD, FZ_A_INTERLEAVED, FZ_ARRAYS };
/* the client arrays' blocks: FZ_MAXV elements of up to 4 doubles at the largest stride */
#define FZ_ARRAY_BYTES ((size_t)FZ_MAXV * FZ_STRIDE + 64)

/* the largest pixel-store values passed, for sizing the images */
struct fz_store { long row_length, skip_pixels, skip_rows, image_height, skip_images; };

struct fz {
    const uint8_t *p;
    size_t n;
    const struct fz_options *opt;
    void **call_blocks;            /* freed after each call */
    size_t ncall, capcall;
    void **run_blocks;             /* freed at the end of the session */
    size_t nrun, caprun;
    uint8_t *array[FZ_ARRAYS];
    struct fz_store pack, unpack;
    int list_calls;                /* list calls made since the last glNewList */
    OSMesaContext ctx[FZ_CONTEXTS];
    long long result;
    GLint max_texture, max_texture_3d, max_pixel_map, max_eval_order, max_size;
};

struct fz_entry {
    const char *name;
    void (*call)(struct fz *f);
};

/* ---- reading the input ---- */

static unsigned fz_byte(struct fz *f)
{
    if (!f->n)
        return 0;
    f->n--;
    return *f->p++;
}

static uint32_t fz_u32(struct fz *f)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; i++) v = v << 8 | fz_byte(f);
    return v;
}

#include "enums_gen.inc" /* fz_enums: every GL_ constant of the headers; fz_enums14: GL 1.4's */

static GLenum fz_enum(struct fz *f)
{
    unsigned b = fz_byte(f);
    if (b < 224 && f->opt->safe) /* the careful run: GL 1.4's enums, which both implementations have */
        return fz_enums14[(b << 8 | fz_byte(f)) % (sizeof fz_enums14 / sizeof fz_enums14[0])];
    if (b < 224)
        return fz_enums[(b << 8 | fz_byte(f)) % (sizeof fz_enums / sizeof fz_enums[0])];
    if (b < 240)
        return b - 224; /* 0 .. 15: GL_POINTS .. GL_POLYGON, GL_FALSE, GL_NONE */
    return fz_u32(f);
}

/* A texture unit: one of the first two, which every implementation has,
 * one past them up to the enum's range, or any enum. */
static GLenum fz_unit(struct fz *f)
{
    unsigned b = fz_byte(f);
    if (b < 192)
        return GL_TEXTURE0 + b % 2;
    if (b < 224 && !f->opt->safe) /* the careful run: not past the units ilumina has (Mesa has more) */
        return GL_TEXTURE0 + b % 32;
    return fz_enum(f);
}

static GLint fz_int(struct fz *f)
{
    static const int64_t interesting[] = {
        0, 1, 2, 3, 4, 7, 8, 15, 16, 17, 31, 32, 33, 63, 64, 65, 127, 128, 129, 255, 256, 257, 1023, 1024,
        1025, 2047, 2048, 2049, 4095, 4096, 16383, 16384, 16385, 32767, 32768, 65535, 65536, 1 << 24,
        100000000, 300000000, 0x3fffffff, 0x7ffffffe, 0x7fffffff, -1, -2, -3, -8, -64, -100, -65536,
        -(1 << 24), -0x7fffffff, -0x7fffffff - 1,
    };
    unsigned b = fz_byte(f);
    if (b < 128)
        return (GLint)(b % 40) - 4;
    if (b < 192)
        return (GLint)interesting[(b - 128) % (sizeof interesting / sizeof interesting[0])];
    return (GLint)fz_u32(f);
}

static double fz_special(unsigned i)
{
    static const double v[] = {
        0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, 0.25, 0.75, 10.0, 90.0, 180.0, 128.0, 129.0, 1e-7, 1e-30,
        1e7, 1e30, -1e30, 3.4028234663852886e38, 1.1754943508222875e-38, 1.401298464324817e-45, 1e300,
        -1e300, 4.9e-324, 65535.0, 16777216.0, 2147483648.0, -2147483649.0, 0.999999, 1.000001,
    };
    unsigned n = sizeof v / sizeof v[0];
    if (i < n)
        return v[i];
    switch (i % 3) {
    case 0: return NAN;
    case 1: return INFINITY;
    default: return -INFINITY;
    }
}

static GLfloat fz_float(struct fz *f)
{
    unsigned b = fz_byte(f);
    if (b < 96)
        return (GLfloat)((int)(b % 33) - 8) * 0.5f;
    if (b < 224)
        return (GLfloat)fz_special((b - 96) % 40);
    uint32_t u = fz_u32(f);
    GLfloat v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static GLdouble fz_double(struct fz *f)
{
    unsigned b = fz_byte(f);
    if (b < 96)
        return ((int)(b % 33) - 8) * 0.5;
    if (b < 224)
        return fz_special((b - 96) % 40);
    uint64_t u = (uint64_t)fz_u32(f) << 32 | fz_u32(f);
    GLdouble v;
    memcpy(&v, &u, sizeof v);
    return v;
}

static GLboolean fz_bool(struct fz *f)
{
    static const GLboolean v[] = { GL_FALSE, GL_TRUE, 2, 255 };
    return v[fz_byte(f) % 4];
}

static GLbitfield fz_bits(struct fz *f)
{
    static const GLbitfield v[] = {
        GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT,
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_ALL_ATTRIB_BITS, GL_CLIENT_ALL_ATTRIB_BITS,
        GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_CURRENT_BIT, GL_TEXTURE_BIT, GL_TRANSFORM_BIT, GL_PIXEL_MODE_BIT,
        GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT, GL_POLYGON_BIT, GL_EVAL_BIT, GL_LIST_BIT, 0,
    };
    unsigned b = fz_byte(f);
    if (b < 200)
        return v[b % (sizeof v / sizeof v[0])];
    return fz_u32(f);
}

/* ---- memory handed to the library ---- */

static void *fz_block(struct fz *f, size_t bytes, int for_run)
{
    void ***list = for_run ? &f->run_blocks : &f->call_blocks;
    size_t *n = for_run ? &f->nrun : &f->ncall, *cap = for_run ? &f->caprun : &f->capcall;
    if (*n == *cap) {
        size_t c = *cap ? 2 * *cap : 16;
        void **grown = realloc(*list, c * sizeof *grown);
        if (!grown)
            abort();
        *list = grown;
        *cap = c;
    }
    void *p = malloc(bytes ? bytes : 1);
    if (!p)
        abort();
    (*list)[(*n)++] = p;
    return p;
}

static size_t fz_size(enum fz_type t)
{
    switch (t) {
    case FZ_DOUBLE: return 8;
    case FZ_FLOAT: case FZ_INT: case FZ_UINT: return 4;
    case FZ_SHORT: case FZ_USHORT: return 2;
    default: return 1;
    }
}

static void fz_fill(struct fz *f, void *p, long count, enum fz_type t)
{
    for (long i = 0; i < count; i++) {
        switch (t) {
        case FZ_FLOAT: ((GLfloat *)p)[i] = fz_float(f); break;
        case FZ_DOUBLE: ((GLdouble *)p)[i] = fz_double(f); break;
        case FZ_INT: case FZ_UINT: ((GLint *)p)[i] = fz_int(f); break;
        case FZ_SHORT: case FZ_USHORT: ((GLshort *)p)[i] = (GLshort)fz_int(f); break;
        default: ((GLubyte *)p)[i] = (GLubyte)fz_byte(f); break;
        }
    }
}

/* NULL now and then, unless the run is careful */
static int fz_null(struct fz *f)
{
    return !f->opt->safe && fz_byte(f) == 0x4e;
}

/* count elements the library reads, from the input */
static void *fz_in(struct fz *f, long count, enum fz_type t)
{
    if (fz_null(f))
        return NULL;
    void *p = fz_block(f, (size_t)count * fz_size(t), 0);
    fz_fill(f, p, count, t);
    return p;
}

/* count elements the library writes */
static void *fz_out(struct fz *f, long count, enum fz_type t)
{
    if (fz_null(f))
        return NULL;
    void *p = fz_block(f, (size_t)count * fz_size(t), 0);
    memset(p, 0xa5, (size_t)count * fz_size(t));
    return p;
}

static void fz_result(struct fz *f, long long v) { f->result = v; }

/* How many values a vector parameter of this family and pname holds: the
 * harness's own reading of the reference pages (a pname the family does
 * not have gets one, which a correct implementation does not read). */
static long fz_pcount(enum fz_family family, GLenum pname)
{
    switch (family) {
    case FZ_LIGHT:
        switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
        case GL_SPOT_DIRECTION: return 3;
        default: return 1;
        }
    case FZ_MATERIAL:
        switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
        case GL_COLOR_INDEXES: return 3;
        default: return 1;
        }
    case FZ_LIGHTMODEL: return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1;
    case FZ_FOG: return pname == GL_FOG_COLOR ? 4 : 1;
    case FZ_TEXENV: return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
    case FZ_TEXGEN: return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1;
    case FZ_TEXPARAM: return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
    case FZ_POINTPARAM: return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
    }
    return 1;
}

/* ---- bounded arguments ---- */

/* a positive value above max becomes one at most max; others stay */
static long fz_bound(long v, long max) { return v > max ? v % (max + 1) : v; }

/* Image dimensions w x h x d: a set within the limit `limit` (inclusive)
 * is halved until it holds at most FZ_PIXELS pixels; a dimension past
 * it, or not positive, is left for the library to reject. Returns 1 if
 * every dimension is positive and within the limit. */
static int fz_dims(long *w, long *h, long *d, long limit)
{
    if (*w <= 0 || *h <= 0 || *d <= 0 || *w > limit || *h > limit || *d > limit)
        return 0;
    while (*w * *h * *d > FZ_PIXELS) {
        if (*w >= *h && *w >= *d) *w = (*w + 1) / 2;
        else if (*h >= *d) *h = (*h + 1) / 2;
        else *d = (*d + 1) / 2;
    }
    return 1;
}

/* An upper bound of the bytes an image of w x h x d pixels spans in client
 * memory under the pixel-store values passed so far: at most 4 components
 * of 4 bytes a pixel (bitmaps: a bit), rows padded to 8 bytes. */
static size_t fz_image_bytes(const struct fz_store *s, long w, long h, long d, int bitmap)
{
    long rowpix = (s->row_length > w ? s->row_length : w) + s->skip_pixels;
    long rowbytes = (bitmap ? (rowpix + 7) / 8 : rowpix * 16) + 8;
    long rows = (s->image_height > h ? s->image_height : h) + s->skip_rows;
    return (size_t)(rowbytes * rows * (d + s->skip_images));
}

/* Pixel data the library reads (unpack) or writes (pack), for dimensions
 * fz_dims accepted (ok), else a small block a correct library leaves
 * alone. */
static void *fz_image(struct fz *f, int ok, int pack, long w, long h, long d, int bitmap, int may_be_null)
{
    if (may_be_null && fz_null(f))
        return NULL;
    size_t bytes = ok ? fz_image_bytes(pack ? &f->pack : &f->unpack, w, h, d, bitmap) : 16;
    uint8_t *p = fz_block(f, bytes, 0);
    for (size_t i = 0; i < bytes; i++) /* a pattern, not the input: images are large */
        p[i] = (uint8_t)(i * 2654435761u >> 24);
    return p;
}

/* ---- the entry points written by hand ---- */

/* An image's format and type; outside the careful run, now and then
 * EXT_packed_depth_stencil's DEPTH_STENCIL with UNSIGNED_INT_24_8 (or
 * with any type, or the type with any format), which the enum table
 * rarely pairs by chance. */
static void fz_pixel_format(struct fz *f, GLenum *format, GLenum *type)
{
    *format = fz_enum(f);
    *type = fz_enum(f);
    if (f->opt->safe)
        return;
    unsigned b = fz_byte(f);
    if (b < 24) {
        *format = GL_DEPTH_STENCIL;
        *type = GL_UNSIGNED_INT_24_8;
    } else if (b < 28) {
        *format = GL_DEPTH_STENCIL;
    } else if (b < 32) {
        *type = GL_UNSIGNED_INT_24_8;
    }
}

static void call_glPixelStore(struct fz *f, GLenum pname, double v, int is_float)
{
    long *field = NULL;
    switch (pname) {
    case GL_PACK_ROW_LENGTH: field = &f->pack.row_length; break;
    case GL_PACK_SKIP_PIXELS: field = &f->pack.skip_pixels; break;
    case GL_PACK_SKIP_ROWS: field = &f->pack.skip_rows; break;
    case GL_PACK_IMAGE_HEIGHT: field = &f->pack.image_height; break;
    case GL_PACK_SKIP_IMAGES: field = &f->pack.skip_images; break;
    case GL_UNPACK_ROW_LENGTH: field = &f->unpack.row_length; break;
    case GL_UNPACK_SKIP_PIXELS: field = &f->unpack.skip_pixels; break;
    case GL_UNPACK_SKIP_ROWS: field = &f->unpack.skip_rows; break;
    case GL_UNPACK_IMAGE_HEIGHT: field = &f->unpack.image_height; break;
    case GL_UNPACK_SKIP_IMAGES: field = &f->unpack.skip_images; break;
    default: break;
    }
    if (field) {
        if (v > FZ_STORE)
            v = is_float ? FZ_STORE : (double)fz_bound((long)v, FZ_STORE);
        *field = FZ_STORE + 1; /* whatever the library made of it (NaN, a rounding), at most this */
    }
    if (is_float)
        glPixelStoref(pname, (GLfloat)v);
    else
        glPixelStorei(pname, (GLint)v);
}
static void call_glPixelStorei(struct fz *f)
{
    GLenum p = fz_enum(f);
    call_glPixelStore(f, p, fz_int(f), 0);
}
static void call_glPixelStoref(struct fz *f)
{
    GLenum p = fz_enum(f);
    call_glPixelStore(f, p, fz_float(f), 1);
}

static void call_teximage(struct fz *f, int dims, int sub, int ext)
{
    GLenum target = fz_enum(f);
    GLint level = fz_int(f), internal = (GLint)fz_enum(f), x = 0, y = 0, z = 0, border = 0;
    if (sub) {
        x = fz_int(f);
        if (dims > 1) y = fz_int(f);
        if (dims > 2) z = fz_int(f);
    }
    long w = fz_int(f), h = dims > 1 ? fz_int(f) : 1, d = dims > 2 ? fz_int(f) : 1;
    if (f->opt->safe) { /* within both implementations' limits (ilumina's are the smaller) */
        long most = dims > 2 ? 256 : 2048;
        w = fz_bound(w, most);
        h = fz_bound(h, most);
        d = fz_bound(d, most);
    }
    if (!sub)
        border = fz_int(f);
    GLenum format, type;
    fz_pixel_format(f, &format, &type);
    if (!f->opt->safe && !sub && format == GL_DEPTH_STENCIL && fz_byte(f) < 128)
        internal = GL_DEPTH24_STENCIL8;
    int ok = fz_dims(&w, &h, &d, (dims > 2 ? f->max_texture_3d : f->max_texture) + 2);
    const void *pixels = fz_image(f, ok, 0, w, h, d, type == GL_BITMAP, 1);
    GLsizei W = (GLsizei)w, H = (GLsizei)h, D = (GLsizei)d;
    if (dims == 1 && !sub) glTexImage1D(target, level, internal, W, border, format, type, pixels);
    if (dims == 2 && !sub) glTexImage2D(target, level, internal, W, H, border, format, type, pixels);
    if (dims == 3 && !sub && !ext) glTexImage3D(target, level, internal, W, H, D, border, format, type, pixels);
    if (dims == 3 && !sub && ext) glTexImage3DEXT(target, level, (GLenum)internal, W, H, D, border, format, type, pixels);
    if (dims == 1 && sub) glTexSubImage1D(target, level, x, W, format, type, pixels);
    if (dims == 2 && sub) glTexSubImage2D(target, level, x, y, W, H, format, type, pixels);
    if (dims == 3 && sub && !ext) glTexSubImage3D(target, level, x, y, z, W, H, D, format, type, pixels);
    if (dims == 3 && sub && ext) glTexSubImage3DEXT(target, level, x, y, z, W, H, D, format, type, pixels);
}
static void call_glTexImage1D(struct fz *f) { call_teximage(f, 1, 0, 0); }
static void call_glTexImage2D(struct fz *f) { call_teximage(f, 2, 0, 0); }
static void call_glTexImage3D(struct fz *f) { call_teximage(f, 3, 0, 0); }
static void call_glTexImage3DEXT(struct fz *f) { call_teximage(f, 3, 0, 1); }
static void call_glTexSubImage1D(struct fz *f) { call_teximage(f, 1, 1, 0); }
static void call_glTexSubImage2D(struct fz *f) { call_teximage(f, 2, 1, 0); }
static void call_glTexSubImage3D(struct fz *f) { call_teximage(f, 3, 1, 0); }
static void call_glTexSubImage3DEXT(struct fz *f) { call_teximage(f, 3, 1, 1); }

static void call_compressed(struct fz *f, int dims, int sub)
{
    GLenum target = fz_enum(f);
    GLint level = fz_int(f), x = sub ? fz_int(f) : 0, y = sub && dims > 1 ? fz_int(f) : 0;
    GLint z = sub && dims > 2 ? fz_int(f) : 0;
    GLenum format = fz_enum(f);
    GLsizei w = fz_int(f), h = dims > 1 ? fz_int(f) : 1, d = dims > 2 ? fz_int(f) : 1;
    GLint border = sub ? 0 : fz_int(f);
    GLsizei size = (GLsizei)fz_bound(fz_int(f), FZ_PIXELS);
    const void *data = fz_null(f) ? NULL : fz_in(f, size > 0 ? size : 1, FZ_UBYTE);
    switch (dims * 2 + sub) {
    case 2: glCompressedTexImage1D(target, level, format, w, border, size, data); break;
    case 3: glCompressedTexSubImage1D(target, level, x, w, format, size, data); break;
    case 4: glCompressedTexImage2D(target, level, format, w, h, border, size, data); break;
    case 5: glCompressedTexSubImage2D(target, level, x, y, w, h, format, size, data); break;
    case 6: glCompressedTexImage3D(target, level, format, w, h, d, border, size, data); break;
    default: glCompressedTexSubImage3D(target, level, x, y, z, w, h, d, format, size, data); break;
    }
}
static void call_glCompressedTexImage1D(struct fz *f) { call_compressed(f, 1, 0); }
static void call_glCompressedTexImage2D(struct fz *f) { call_compressed(f, 2, 0); }
static void call_glCompressedTexImage3D(struct fz *f) { call_compressed(f, 3, 0); }
static void call_glCompressedTexSubImage1D(struct fz *f) { call_compressed(f, 1, 1); }
static void call_glCompressedTexSubImage2D(struct fz *f) { call_compressed(f, 2, 1); }
static void call_glCompressedTexSubImage3D(struct fz *f) { call_compressed(f, 3, 1); }

static void call_glGetCompressedTexImage(struct fz *f)
{
    GLenum target = fz_enum(f);
    GLint level = fz_int(f), size = 0;
    if ((target == GL_TEXTURE_1D || target == GL_TEXTURE_2D || target == GL_TEXTURE_3D) && level >= 0 && level < 16)
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &size);
    glGetCompressedTexImage(target, level, fz_out(f, size > 0 && size <= (1 << 24) ? size : 16, FZ_UBYTE));
}

static void call_glGetTexImage(struct fz *f)
{
    GLenum target = fz_enum(f);
    GLint level = fz_int(f);
    GLenum format, type;
    fz_pixel_format(f, &format, &type);
    GLint w = 0, h = 0, d = 0;
    if ((target == GL_TEXTURE_1D || target == GL_TEXTURE_2D || target == GL_TEXTURE_3D) && level >= 0 && level < 16) {
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
    }
    int ok = w > 0 && h > 0 && d > 0 && (long)w * h * d <= (1L << 24);
    glGetTexImage(target, level, format, type, fz_image(f, ok, 1, w, h, d, type == GL_BITMAP, 1));
}

static void call_glDrawPixels(struct fz *f)
{
    long w = fz_int(f), h = fz_int(f), d = 1;
    GLenum format, type;
    fz_pixel_format(f, &format, &type);
    int ok = fz_dims(&w, &h, &d, 0x7fffffff);
    glDrawPixels((GLsizei)w, (GLsizei)h, format, type, fz_image(f, ok, 0, w, h, 1, type == GL_BITMAP, 1));
}

static void call_glReadPixels(struct fz *f)
{
    GLint x = fz_int(f), y = fz_int(f);
    long w = fz_int(f), h = fz_int(f), d = 1;
    GLenum format, type;
    fz_pixel_format(f, &format, &type);
    int ok = fz_dims(&w, &h, &d, 0x7fffffff);
    glReadPixels(x, y, (GLsizei)w, (GLsizei)h, format, type, fz_image(f, ok, 1, w, h, 1, type == GL_BITMAP, 1));
}

static void call_glBitmap(struct fz *f)
{
    long w = fz_int(f), h = fz_int(f), d = 1;
    GLfloat xo = fz_float(f), yo = fz_float(f), xm = fz_float(f), ym = fz_float(f);
    int ok = fz_dims(&w, &h, &d, 0x7fffffff);
    glBitmap((GLsizei)w, (GLsizei)h, xo, yo, xm, ym, fz_image(f, ok, 0, w, h, 1, 1, 1));
}

static void call_glPolygonStipple(struct fz *f) { glPolygonStipple(fz_image(f, 1, 0, 32, 32, 1, 1, 1)); }
static void call_glGetPolygonStipple(struct fz *f) { glGetPolygonStipple(fz_image(f, 1, 1, 32, 32, 1, 1, 1)); }

static void call_pixelmap(struct fz *f, enum fz_type t)
{
    GLenum map = fz_enum(f);
    GLsizei size = fz_int(f);
    long n = size > 0 && size <= 2 * f->max_pixel_map ? size : 1;
    /* the careful run passes no size past its values, nor a negative one:
     * Mesa's display lists copy that many values before checking the
     * size (a crash) */
    if (f->opt->safe && (size < 0 || size > n))
        size = (GLsizei)n;
    const void *v = fz_in(f, n, t);
    if (t == FZ_FLOAT) glPixelMapfv(map, size, v);
    else if (t == FZ_UINT) glPixelMapuiv(map, size, v);
    else glPixelMapusv(map, size, v);
}
static void call_glPixelMapfv(struct fz *f) { call_pixelmap(f, FZ_FLOAT); }
static void call_glPixelMapuiv(struct fz *f) { call_pixelmap(f, FZ_UINT); }
static void call_glPixelMapusv(struct fz *f) { call_pixelmap(f, FZ_USHORT); }
static void call_glGetPixelMapfv(struct fz *f) { GLenum m = fz_enum(f); glGetPixelMapfv(m, fz_out(f, f->max_pixel_map, FZ_FLOAT)); }
static void call_glGetPixelMapuiv(struct fz *f) { GLenum m = fz_enum(f); glGetPixelMapuiv(m, fz_out(f, f->max_pixel_map, FZ_UINT)); }
static void call_glGetPixelMapusv(struct fz *f) { GLenum m = fz_enum(f); glGetPixelMapusv(m, fz_out(f, f->max_pixel_map, FZ_USHORT)); }

/* Evaluators: the control points a map of this order and stride reads. */
static long fz_points(long order, long stride, long max)
{
    return order >= 1 && order <= max && stride >= 1 ? (order - 1) * stride : 0;
}
static void call_map1(struct fz *f, int dbl)
{
    GLenum target = fz_enum(f);
    double u1 = fz_double(f), u2 = fz_double(f);
    GLint stride = (GLint)fz_bound(fz_int(f), 32), order = fz_int(f);
    long n = fz_points(order, stride, f->max_eval_order) + 4;
    if (dbl) glMap1d(target, u1, u2, stride, order, fz_in(f, n, FZ_DOUBLE));
    else glMap1f(target, (GLfloat)u1, (GLfloat)u2, stride, order, fz_in(f, n, FZ_FLOAT));
}
static void call_map2(struct fz *f, int dbl)
{
    GLenum target = fz_enum(f);
    double u1 = fz_double(f), u2 = fz_double(f);
    GLint us = (GLint)fz_bound(fz_int(f), 128), uo = fz_int(f);
    double v1 = fz_double(f), v2 = fz_double(f);
    GLint vs = (GLint)fz_bound(fz_int(f), 128), vo = fz_int(f);
    long n = fz_points(uo, us, f->max_eval_order) + fz_points(vo, vs, f->max_eval_order) + 4;
    if (dbl) glMap2d(target, u1, u2, us, uo, v1, v2, vs, vo, fz_in(f, n, FZ_DOUBLE));
    else glMap2f(target, (GLfloat)u1, (GLfloat)u2, us, uo, (GLfloat)v1, (GLfloat)v2, vs, vo, fz_in(f, n, FZ_FLOAT));
}
static void call_glMap1d(struct fz *f) { call_map1(f, 1); }
static void call_glMap1f(struct fz *f) { call_map1(f, 0); }
static void call_glMap2d(struct fz *f) { call_map2(f, 1); }
static void call_glMap2f(struct fz *f) { call_map2(f, 0); }
static long fz_map_values(const struct fz *f) { return (long)f->max_eval_order * f->max_eval_order * 4; }
static void call_glGetMapdv(struct fz *f) { GLenum t = fz_enum(f), q = fz_enum(f); glGetMapdv(t, q, fz_out(f, fz_map_values(f), FZ_DOUBLE)); }
static void call_glGetMapfv(struct fz *f) { GLenum t = fz_enum(f), q = fz_enum(f); glGetMapfv(t, q, fz_out(f, fz_map_values(f), FZ_FLOAT)); }
static void call_glGetMapiv(struct fz *f) { GLenum t = fz_enum(f), q = fz_enum(f); glGetMapiv(t, q, fz_out(f, fz_map_values(f), FZ_INT)); }

/* Grids and meshes: at most 64 steps each way (any more is time, not a case). */
static void call_glMapGrid1d(struct fz *f) { GLint n = (GLint)fz_bound(fz_int(f), 64); double a = fz_double(f); glMapGrid1d(n, a, fz_double(f)); }
static void call_glMapGrid1f(struct fz *f) { GLint n = (GLint)fz_bound(fz_int(f), 64); GLfloat a = fz_float(f); glMapGrid1f(n, a, fz_float(f)); }
static void call_glMapGrid2d(struct fz *f)
{
    GLint un = (GLint)fz_bound(fz_int(f), 64);
    double u1 = fz_double(f), u2 = fz_double(f);
    GLint vn = (GLint)fz_bound(fz_int(f), 64);
    double v1 = fz_double(f), v2 = fz_double(f);
    glMapGrid2d(un, u1, u2, vn, v1, v2);
}
static void call_glMapGrid2f(struct fz *f)
{
    GLint un = (GLint)fz_bound(fz_int(f), 64);
    GLfloat u1 = fz_float(f), u2 = fz_float(f);
    GLint vn = (GLint)fz_bound(fz_int(f), 64);
    GLfloat v1 = fz_float(f), v2 = fz_float(f);
    glMapGrid2f(un, u1, u2, vn, v1, v2);
}
static GLint fz_step(struct fz *f) { GLint v = fz_int(f); return v < -64 || v > 64 ? v % 65 : v; }
static void call_glEvalMesh1(struct fz *f) { GLenum m = fz_enum(f); GLint a = fz_step(f); glEvalMesh1(m, a, fz_step(f)); }
static void call_glEvalMesh2(struct fz *f)
{
    GLenum m = fz_enum(f);
    GLint i1 = fz_step(f), i2 = fz_step(f), j1 = fz_step(f), j2 = fz_step(f);
    glEvalMesh2(m, i1, i2, j1, j2);
}

/* Display lists. A list may call lists, which may call lists, down to
 * GL_MAX_LIST_NESTING; two calls in each would make one call take 2^64
 * executions, which is the program's time, not a case. So while a list
 * is being compiled (or the harness cannot ask: inside glBegin) it takes
 * one list call, and lists stay chains. */
static int fz_compiling(void)
{
    GLint index = -1;
    glGetIntegerv(GL_LIST_INDEX, &index);
    return index != 0;
}
/* how many lists a list call may call: n, or while compiling at most one,
 * once per list */
static GLsizei fz_list_calls(struct fz *f, GLsizei n)
{
    if (!fz_compiling())
        return n;
    return f->list_calls++ < 1 ? (n > 1 ? 1 : n) : 0;
}
static void call_glNewList(struct fz *f)
{
    GLuint list = (GLuint)fz_int(f);
    GLenum mode = fz_enum(f);
    if (!fz_compiling()) /* a glNewList inside a list fails, and the list goes on */
        f->list_calls = 0;
    glNewList(list, mode);
}
static void call_glEndList(struct fz *f) { (void)f; glEndList(); }
/* Ranges of names as they come; the careful run keeps them small, since
 * Mesa allocates a list per name and a range of hundreds of millions
 * takes it down (ilumina keeps ranges: docs/robustness.md). */
static GLsizei fz_range(struct fz *f)
{
    GLint v = fz_int(f);
    return f->opt->safe ? (GLsizei)fz_bound(v, 64) : v;
}
static void call_glGenLists(struct fz *f) { fz_result(f, glGenLists(fz_range(f))); }
static void call_glDeleteLists(struct fz *f)
{
    GLuint list = (GLuint)fz_int(f);
    glDeleteLists(list, fz_range(f));
}
static void call_glCallList(struct fz *f)
{
    GLuint list = (GLuint)fz_int(f);
    if (fz_list_calls(f, 1))
        glCallList(list);
}
static void call_glCallLists(struct fz *f)
{
    GLsizei n = (GLsizei)fz_bound(fz_int(f), 16);
    GLenum type = fz_enum(f);
    long size;
    switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: size = 1; break;
    case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_2_BYTES: size = 2; break;
    case GL_3_BYTES: size = 3; break;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: size = 4; break;
    default: size = 0; break;
    }
    if (n > 0 && !(n = fz_list_calls(f, n)))
        return;
    long bytes = n > 0 && size ? n * size : 1;
    uint8_t *lists = fz_null(f) ? NULL : fz_block(f, (size_t)bytes, 0);
    if (lists) {
        if (type == GL_FLOAT)
            for (long i = 0; i < bytes / 4; i++) {
                GLfloat v = (GLfloat)(fz_byte(f) % 24);
                memcpy(lists + 4 * i, &v, 4);
            }
        else
            for (long i = 0; i < bytes; i++) lists[i] = (uint8_t)(fz_byte(f) % 24);
    }
    glCallLists(n, type, lists);
}

/* Texture objects */
static GLsizei fz_count(struct fz *f) { return (GLsizei)fz_bound(fz_int(f), 64); }
static long fz_n(GLsizei n) { return n > 0 ? n : 1; }
static GLuint *fz_names(struct fz *f, GLsizei n)
{
    if (fz_null(f))
        return NULL;
    GLuint *v = fz_block(f, (size_t)fz_n(n) * sizeof *v, 0);
    for (long i = 0; i < fz_n(n); i++) v[i] = fz_byte(f) % 24;
    return v;
}
static void call_glGenTextures(struct fz *f) { GLsizei n = fz_count(f); glGenTextures(n, fz_out(f, fz_n(n), FZ_UINT)); }
static void call_glDeleteTextures(struct fz *f) { GLsizei n = fz_count(f); glDeleteTextures(n, fz_names(f, n)); }
/* framebuffer objects and renderbuffers: names as for textures, so that
 * the fuzzer binds, attaches and deletes (also while bound) the same ones */
#define FZ_GEN_DELETE(Kind) \
    static void call_glGen##Kind(struct fz *f) { GLsizei n = fz_count(f); glGen##Kind(n, fz_out(f, fz_n(n), FZ_UINT)); } \
    static void call_glDelete##Kind(struct fz *f) { GLsizei n = fz_count(f); glDelete##Kind(n, fz_names(f, n)); }
FZ_GEN_DELETE(Renderbuffers)
FZ_GEN_DELETE(RenderbuffersEXT)
FZ_GEN_DELETE(Framebuffers)
FZ_GEN_DELETE(FramebuffersEXT)
/* The other framebuffer calls draw their enums mostly from the values
 * these commands take, so that objects are really made, attached, drawn
 * to, read and deleted while bound; the careful run (the comparison with
 * Mesa) keeps to GL 1.4's enums, as everywhere. Sizes past 300 but within
 * MAX_RENDERBUFFER_SIZE are cut down, to keep sessions fast. */
static GLenum fz_pick(struct fz *f, const GLenum *t, unsigned n)
{
    if (f->opt->safe)
        return fz_enum(f);
    unsigned b = fz_byte(f);
    return b < 200 ? t[b % n] : fz_enum(f);
}
#define FZ_PICK(f, t) fz_pick(f, t, sizeof t / sizeof t[0])
static const GLenum fz_fb_targets[] = { GL_FRAMEBUFFER, GL_READ_FRAMEBUFFER, GL_DRAW_FRAMEBUFFER, GL_RENDERBUFFER };
static const GLenum fz_attachments[] = {
    GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT4,
    GL_COLOR_ATTACHMENT15, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT, GL_DEPTH_STENCIL_ATTACHMENT, GL_FRONT,
};
static const GLenum fz_rb_formats[] = {
    GL_RGBA8, GL_RGB8, GL_RGBA, GL_RGB5_A1, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32,
    GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL, GL_STENCIL_INDEX8, GL_STENCIL_INDEX1, GL_ALPHA8, GL_LUMINANCE,
};
static const GLenum fz_textargets[] = {
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
    GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
};
static const GLenum fz_attachment_pnames[] = {
    GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
    GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
    GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_3D_ZOFFSET_EXT,
};
static const GLenum fz_rb_pnames[] = {
    GL_RENDERBUFFER_WIDTH, GL_RENDERBUFFER_HEIGHT, GL_RENDERBUFFER_INTERNAL_FORMAT, GL_RENDERBUFFER_RED_SIZE,
    GL_RENDERBUFFER_ALPHA_SIZE, GL_RENDERBUFFER_DEPTH_SIZE, GL_RENDERBUFFER_STENCIL_SIZE,
};
static GLsizei fz_rb_size(struct fz *f)
{
    GLint v = fz_int(f);
    return v > 300 && v <= 4096 ? v % 300 : v;
}
#define FZ_FB_ALIASES(Name, Args, Call) \
    static void call_gl##Name(struct fz *f) { Args; gl##Name Call; } \
    static void call_gl##Name##EXT(struct fz *f) { Args; gl##Name##EXT Call; }
FZ_FB_ALIASES(BindRenderbuffer, GLenum t = FZ_PICK(f, fz_fb_targets); GLuint n = (GLuint)fz_int(f), (t, n))
FZ_FB_ALIASES(RenderbufferStorage,
              GLenum t = FZ_PICK(f, fz_fb_targets); GLenum i = FZ_PICK(f, fz_rb_formats); GLsizei w = fz_rb_size(f);
              GLsizei h = fz_rb_size(f), (t, i, w, h))
FZ_FB_ALIASES(GetRenderbufferParameteriv,
              GLenum t = FZ_PICK(f, fz_fb_targets); GLenum q = FZ_PICK(f, fz_rb_pnames), (t, q, fz_out(f, 1, FZ_INT)))
/* A whole attachment now and then (the fuzzer's random calls seldom line
 * up into one): bind a framebuffer and a renderbuffer of small names, give
 * the renderbuffer storage and attach it, so that later calls draw into,
 * read from, resize and delete complete framebuffer objects. The same
 * with a texture image. Never in the careful run. */
static int fz_fb_scenario(struct fz *f)
{
    if (f->opt->safe || fz_byte(f) >= 96)
        return 0;
    GLuint fb = 1 + fz_byte(f) % 4;
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    return 1;
}
static void fz_attach_renderbuffer(struct fz *f)
{
    GLuint rb = 1 + fz_byte(f) % 6;
    GLenum a = FZ_PICK(f, fz_attachments), i = FZ_PICK(f, fz_rb_formats);
    GLsizei w = 1 + (GLsizei)(fz_byte(f) % 64), h = 1 + (GLsizei)(fz_byte(f) % 64);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, i, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, a, GL_RENDERBUFFER, rb);
}
static void fz_attach_texture(struct fz *f)
{
    GLuint t = 1 + fz_byte(f) % 6;
    GLenum a = FZ_PICK(f, fz_attachments);
    GLsizei w = 1 << (fz_byte(f) % 7), h = 1 << (fz_byte(f) % 7);
    GLint level = (GLint)(fz_byte(f) % 3);
    int depth = a == GL_DEPTH_ATTACHMENT || a == GL_DEPTH_STENCIL_ATTACHMENT;
    /* a depth-stencil texture (EXT_packed_depth_stencil) at any of the
     * three, or now and then at a colour attachment */
    int ds = !f->opt->safe && (depth || a == GL_STENCIL_ATTACHMENT || fz_byte(f) < 16) && fz_byte(f) < 160;
    glBindTexture(GL_TEXTURE_2D, t);
    if (ds)
        glTexImage2D(GL_TEXTURE_2D, level, GL_DEPTH24_STENCIL8, w, h, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, NULL);
    else
        glTexImage2D(GL_TEXTURE_2D, level, depth ? GL_DEPTH_COMPONENT24 : GL_RGBA8, w, h, 0,
                     depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, a, GL_TEXTURE_2D, t, level);
}
static void call_glBindFramebuffer(struct fz *f)
{
    if (fz_fb_scenario(f)) { /* a colour and a depth-stencil renderbuffer of one size */
        GLuint c = 7 + fz_byte(f) % 2, d = 9;
        GLsizei w = 1 + (GLsizei)(fz_byte(f) % 96), h = 1 + (GLsizei)(fz_byte(f) % 96);
        glBindRenderbuffer(GL_RENDERBUFFER, c);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c);
        glBindRenderbuffer(GL_RENDERBUFFER, d);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, d);
        return;
    }
    GLenum t = FZ_PICK(f, fz_fb_targets);
    glBindFramebuffer(t, (GLuint)fz_int(f));
}
static void call_glBindFramebufferEXT(struct fz *f)
{
    GLenum t = FZ_PICK(f, fz_fb_targets);
    glBindFramebufferEXT(t, (GLuint)fz_int(f));
}
static void call_glFramebufferRenderbuffer(struct fz *f)
{
    if (fz_fb_scenario(f)) {
        fz_attach_renderbuffer(f);
        return;
    }
    GLenum t = FZ_PICK(f, fz_fb_targets), a = FZ_PICK(f, fz_attachments), r = FZ_PICK(f, fz_fb_targets);
    glFramebufferRenderbuffer(t, a, r, (GLuint)fz_int(f));
}
static void call_glFramebufferRenderbufferEXT(struct fz *f)
{
    GLenum t = FZ_PICK(f, fz_fb_targets), a = FZ_PICK(f, fz_attachments), r = FZ_PICK(f, fz_fb_targets);
    glFramebufferRenderbufferEXT(t, a, r, (GLuint)fz_int(f));
}
FZ_FB_ALIASES(FramebufferTexture1D,
              GLenum t = FZ_PICK(f, fz_fb_targets); GLenum a = FZ_PICK(f, fz_attachments);
              GLenum tt = FZ_PICK(f, fz_textargets); GLuint n = (GLuint)fz_int(f); GLint l = fz_int(f), (t, a, tt, n, l))
static void call_glFramebufferTexture2D(struct fz *f)
{
    if (fz_fb_scenario(f)) {
        fz_attach_texture(f);
        return;
    }
    GLenum t = FZ_PICK(f, fz_fb_targets), a = FZ_PICK(f, fz_attachments), tt = FZ_PICK(f, fz_textargets);
    GLuint n = (GLuint)fz_int(f);
    glFramebufferTexture2D(t, a, tt, n, fz_int(f));
}
static void call_glFramebufferTexture2DEXT(struct fz *f)
{
    GLenum t = FZ_PICK(f, fz_fb_targets), a = FZ_PICK(f, fz_attachments), tt = FZ_PICK(f, fz_textargets);
    GLuint n = (GLuint)fz_int(f);
    glFramebufferTexture2DEXT(t, a, tt, n, fz_int(f));
}
FZ_FB_ALIASES(FramebufferTexture3D,
              GLenum t = FZ_PICK(f, fz_fb_targets); GLenum a = FZ_PICK(f, fz_attachments);
              GLenum tt = FZ_PICK(f, fz_textargets); GLuint n = (GLuint)fz_int(f); GLint l = fz_int(f);
              GLint z = fz_int(f), (t, a, tt, n, l, z))
FZ_FB_ALIASES(GetFramebufferAttachmentParameteriv,
              GLenum t = FZ_PICK(f, fz_fb_targets); GLenum a = FZ_PICK(f, fz_attachments);
              GLenum q = FZ_PICK(f, fz_attachment_pnames), (t, a, q, fz_out(f, 1, FZ_INT)))
FZ_FB_ALIASES(GenerateMipmap, GLenum t = FZ_PICK(f, fz_textargets), (t))
static void call_glCheckFramebufferStatus(struct fz *f) { fz_result(f, glCheckFramebufferStatus(FZ_PICK(f, fz_fb_targets))); }
static void call_glCheckFramebufferStatusEXT(struct fz *f) { fz_result(f, glCheckFramebufferStatusEXT(FZ_PICK(f, fz_fb_targets))); }
static void call_glFramebufferTextureLayer(struct fz *f)
{
    GLenum t = FZ_PICK(f, fz_fb_targets), a = FZ_PICK(f, fz_attachments);
    GLuint n = (GLuint)fz_int(f);
    GLint l = fz_int(f), z = fz_int(f);
    glFramebufferTextureLayer(t, a, n, l, z);
}
/* glBlitFramebuffer: mostly bounds near the buffers (mirrored, scaled,
 * partly outside), the three buffer bits and NEAREST or LINEAR, now and
 * then any value; the careful run keeps the bounds within +-1024, where
 * Mesa's own clipping arithmetic (in int and float) is defined. */
static GLint fz_blit_coord(struct fz *f)
{
    GLint v = fz_int(f);
    if (f->opt->safe)
        return v % 1024;
    return fz_byte(f) < 32 ? v : v % 160;
}
static GLbitfield fz_blit_mask(struct fz *f)
{
    unsigned b = fz_byte(f);
    if (b >= 224)
        return fz_bits(f);
    return (b & 1 ? GL_COLOR_BUFFER_BIT : 0) | (b & 2 ? GL_DEPTH_BUFFER_BIT : 0) | (b & 4 ? GL_STENCIL_BUFFER_BIT : 0);
}
static GLenum fz_blit_filter(struct fz *f) /* GL 1.4's enums, so the careful run too */
{
    unsigned b = fz_byte(f);
    return b < 200 ? (b & 1 ? GL_LINEAR : GL_NEAREST) : fz_enum(f);
}
#define FZ_BLIT(Name) \
    static void call_##Name(struct fz *f) \
    { \
        GLint c[8]; \
        for (int i = 0; i < 8; i++) c[i] = fz_blit_coord(f); \
        GLbitfield m = fz_blit_mask(f); \
        GLenum t = fz_blit_filter(f); \
        Name(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], m, t); \
    }
#ifdef FZ_MESA /* Mesa's libOSMesa exports only the GL 3.0 name */
#define glBlitFramebufferEXT glBlitFramebuffer
#endif
FZ_BLIT(glBlitFramebuffer)
FZ_BLIT(glBlitFramebufferEXT)
static void call_glAreTexturesResident(struct fz *f)
{
    GLsizei n = fz_count(f);
    const GLuint *names = fz_names(f, n);
    fz_result(f, glAreTexturesResident(n, names, fz_out(f, fz_n(n), FZ_UBYTE)));
}
static void call_glPrioritizeTextures(struct fz *f)
{
    GLsizei n = fz_count(f);
    const GLuint *names = fz_names(f, n);
    glPrioritizeTextures(n, names, fz_in(f, fz_n(n), FZ_FLOAT));
}

/* Occlusion queries: mostly the one target, small names (so that a
 * session begins, ends, reads and deletes the same queries) and the
 * names' own pnames. Not in the careful run, whose enums are GL 1.4's. */
static GLenum fz_query_target(struct fz *f)
{
    unsigned b = fz_byte(f);
    return b < 192 && !f->opt->safe ? GL_SAMPLES_PASSED : fz_enum(f);
}
static GLuint fz_query_name(struct fz *f)
{
    unsigned b = fz_byte(f);
    return b < 224 ? b % 8 : (GLuint)fz_int(f);
}
static GLenum fz_query_pname(struct fz *f, GLenum a, GLenum b)
{
    unsigned c = fz_byte(f);
    return c < 96 && !f->opt->safe ? a : c < 192 && !f->opt->safe ? b : fz_enum(f);
}
static GLuint *fz_query_names(struct fz *f, GLsizei n)
{
    if (fz_null(f))
        return NULL;
    GLuint *v = fz_block(f, (size_t)fz_n(n) * sizeof *v, 0);
    for (long i = 0; i < fz_n(n); i++) v[i] = fz_query_name(f);
    return v;
}
#define FZ_QUERY_CALLS(S)                                                                                           \
    static void call_glGenQueries##S(struct fz *f)                                                                  \
    {                                                                                                               \
        GLsizei n = fz_count(f);                                                                                    \
        glGenQueries##S(n, fz_out(f, fz_n(n), FZ_UINT));                                                            \
    }                                                                                                               \
    static void call_glDeleteQueries##S(struct fz *f)                                                               \
    {                                                                                                               \
        GLsizei n = fz_count(f);                                                                                    \
        glDeleteQueries##S(n, fz_query_names(f, n));                                                                \
    }                                                                                                               \
    static void call_glIsQuery##S(struct fz *f) { fz_result(f, glIsQuery##S(fz_query_name(f))); }                   \
    static void call_glBeginQuery##S(struct fz *f)                                                                  \
    {                                                                                                               \
        GLenum target = fz_query_target(f);                                                                         \
        glBeginQuery##S(target, fz_query_name(f));                                                                  \
    }                                                                                                               \
    static void call_glEndQuery##S(struct fz *f) { glEndQuery##S(fz_query_target(f)); }                             \
    static void call_glGetQueryiv##S(struct fz *f)                                                                  \
    {                                                                                                               \
        GLenum target = fz_query_target(f), pname = fz_query_pname(f, GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS);     \
        glGetQueryiv##S(target, pname, fz_out(f, 1, FZ_INT));                                                       \
    }                                                                                                               \
    static void call_glGetQueryObjectiv##S(struct fz *f)                                                            \
    {                                                                                                               \
        GLuint id = fz_query_name(f);                                                                               \
        GLenum pname = fz_query_pname(f, GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE);                               \
        glGetQueryObjectiv##S(id, pname, fz_out(f, 1, FZ_INT));                                                     \
    }                                                                                                               \
    static void call_glGetQueryObjectuiv##S(struct fz *f)                                                           \
    {                                                                                                               \
        GLuint id = fz_query_name(f);                                                                               \
        GLenum pname = fz_query_pname(f, GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE);                               \
        glGetQueryObjectuiv##S(id, pname, fz_out(f, 1, FZ_UINT));                                                   \
    }
FZ_QUERY_CALLS()
FZ_QUERY_CALLS(ARB)

/* Feedback and selection: the buffer stays the library's until the mode
 * ends, so it lives as long as the session. */
static void call_glFeedbackBuffer(struct fz *f)
{
    GLsizei size = (GLsizei)fz_bound(fz_int(f), 4096);
    GLenum type = fz_enum(f);
    GLfloat *buffer = fz_null(f) ? NULL : fz_block(f, (size_t)fz_n(size) * sizeof(GLfloat), 1);
    glFeedbackBuffer(size, type, buffer);
}
static void call_glSelectBuffer(struct fz *f)
{
    GLsizei size = (GLsizei)fz_bound(fz_int(f), 4096);
    GLuint *buffer = fz_null(f) ? NULL : fz_block(f, (size_t)fz_n(size) * sizeof(GLuint), 1);
    glSelectBuffer(size, buffer);
}

static void call_glGetPointerv(struct fz *f) { GLenum p = fz_enum(f); glGetPointerv(p, fz_null(f) ? NULL : fz_block(f, sizeof(void *), 0)); }
static void call_glGetPointervEXT(struct fz *f) { GLenum p = fz_enum(f); glGetPointervEXT(p, fz_null(f) ? NULL : fz_block(f, sizeof(void *), 0)); }
static void call_glGetString(struct fz *f)
{
    const GLubyte *s = glGetString(fz_enum(f));
    fz_result(f, s ? (long long)strlen((const char *)s) : -1);
}

/* GL_KHR_debug. Strings are the session's blocks, never NULL where a
 * driver would read one (Mesa reads the message of glDebugMessageInsert
 * before it checks anything), NUL-terminated, and the length passed is
 * -1 or no more than the block holds; up to 4200 characters, past
 * MAX_DEBUG_MESSAGE_LENGTH. The callback is the harness's own, which
 * reads the message as a program would. */
static char *fz_string(struct fz *f, GLsizei *length, long max)
{
    long n = fz_bound(labs((long)fz_int(f)), max);
    char *b = fz_block(f, (size_t)n + 1, 0);
    fz_fill(f, b, n, FZ_UBYTE);
    b[n] = '\0';
    *length = fz_bool(f) ? -1 : (GLsizei)fz_bound(labs((long)fz_int(f)), n);
    return b;
}
static volatile size_t fz_debug_seen;
static void GLAPIENTRY fz_debug_callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                         const GLchar *message, const void *user)
{
    (void)source; (void)type; (void)id; (void)severity; (void)user;
    fz_debug_seen += strlen(message) + (size_t)length;
}
static void call_glDebugMessageCallback(struct fz *f)
{
    glDebugMessageCallback(fz_bool(f) ? fz_debug_callback : NULL, fz_bool(f) ? (const void *)f : NULL);
}
static void call_glDebugMessageControl(struct fz *f)
{
    GLenum s = fz_enum(f), t = fz_enum(f), v = fz_enum(f);
    GLsizei n = (GLsizei)fz_bound(fz_int(f), 32);
    const GLuint *ids = fz_in(f, n > 0 ? n : 1, FZ_UINT);
    glDebugMessageControl(s, t, v, n, ids, fz_bool(f));
}
static void call_glDebugMessageInsert(struct fz *f)
{
    GLenum s = fz_enum(f), t = fz_enum(f), v = fz_enum(f);
    GLuint id = (GLuint)fz_int(f);
    GLsizei len;
    const char *b = fz_string(f, &len, 4200);
    glDebugMessageInsert(s, t, id, v, len, b);
}
static void call_glPushDebugGroup(struct fz *f)
{
    GLenum s = fz_enum(f);
    GLuint id = (GLuint)fz_int(f);
    GLsizei len;
    const char *b = fz_string(f, &len, 4200);
    glPushDebugGroup(s, id, len, b);
}
static void call_glGetDebugMessageLog(struct fz *f)
{
    GLuint n = (GLuint)fz_bound(labs((long)fz_int(f)), 20);
    GLsizei size = (GLsizei)fz_bound(fz_int(f), 8192);
    GLenum *sources = fz_out(f, n + 1, FZ_UINT), *types = fz_out(f, n + 1, FZ_UINT);
    GLuint *ids = fz_out(f, n + 1, FZ_UINT);
    GLenum *severities = fz_out(f, n + 1, FZ_UINT);
    GLsizei *lengths = fz_out(f, n + 1, FZ_INT);
    GLchar *log = fz_out(f, size > 0 ? size : 1, FZ_UBYTE);
    fz_result(f, glGetDebugMessageLog(n, size, sources, types, ids, severities, lengths, log));
}
static void call_glObjectLabel(struct fz *f)
{
    GLenum id = fz_bool(f) ? (fz_bool(f) ? GL_TEXTURE : GL_DISPLAY_LIST) : fz_enum(f);
    GLuint name = (GLuint)fz_int(f);
    GLsizei len;
    const char *b = fz_string(f, &len, 300);
    glObjectLabel(id, name, len, fz_bool(f) ? NULL : b);
}
static void call_glGetObjectLabel(struct fz *f)
{
    GLenum id = fz_bool(f) ? (fz_bool(f) ? GL_TEXTURE : GL_DISPLAY_LIST) : fz_enum(f);
    GLuint name = (GLuint)fz_int(f);
    GLsizei size = (GLsizei)fz_bound(fz_int(f), 400);
    glGetObjectLabel(id, name, size, fz_out(f, 1, FZ_INT), fz_out(f, size > 0 ? size : 1, FZ_UBYTE));
}
static void call_glObjectPtrLabel(struct fz *f)
{
    GLsizei len;
    const char *b = fz_string(f, &len, 300);
    glObjectPtrLabel(fz_bool(f) ? (void *)f : NULL, len, b);
}
static void call_glGetObjectPtrLabel(struct fz *f)
{
    GLsizei size = (GLsizei)fz_bound(fz_int(f), 400);
    glGetObjectPtrLabel(fz_bool(f) ? (void *)f : NULL, size, fz_out(f, 1, FZ_INT), fz_out(f, size > 0 ? size : 1, FZ_UBYTE));
}

/* Client arrays: every pointer is into one of the session's blocks, which
 * hold FZ_MAXV elements at any stride passed; draws use no index past it. */
/* The careful run passes no negative stride: Mesa keeps a rejected one
 * and reads before the array (docs/mesa-differences.md). */
static GLsizei fz_stride(struct fz *f)
{
    GLint v = fz_int(f);
    if (f->opt->safe && v < 0)
        v = v == -2147483647 - 1 ? 0 : -v;
    return (GLsizei)fz_bound(v, FZ_STRIDE);
}
/* A pointer into the array's block; in the free run now and then a small
 * offset instead, which is what a pointer command passes with a buffer
 * bound to ARRAY_BUFFER (and, with none, a pointer no draw may read). */
static const void *fz_array(struct fz *f, enum fz_array a)
{
    if (fz_null(f))
        return NULL;
    unsigned b = fz_byte(f);
    if (!f->opt->safe && b >= 224)
        return (const void *)(uintptr_t)((b - 224) * 12);
    return f->array[a] + b % 16;
}
/* The array calls: their arguments drawn in order (size, type, stride,
 * the EXT forms' count, the pointer), so that an input means one thing. */
#define FZ_SIZED_POINTER(fn, array)                                            \
    static void call_##fn(struct fz *f)                                        \
    {                                                                          \
        GLint size = fz_int(f);                                                \
        GLenum type = fz_enum(f);                                              \
        GLsizei stride = fz_stride(f);                                         \
        fn(size, type, stride, fz_array(f, array));                            \
    }
#define FZ_SIZED_POINTER_EXT(fn, array)                                        \
    static void call_##fn(struct fz *f)                                        \
    {                                                                          \
        GLint size = fz_int(f);                                                \
        GLenum type = fz_enum(f);                                              \
        GLsizei stride = fz_stride(f), count = fz_int(f);                      \
        fn(size, type, stride, count, fz_array(f, array));                     \
    }
#define FZ_TYPED_POINTER(fn, array)                                            \
    static void call_##fn(struct fz *f)                                        \
    {                                                                          \
        GLenum type = fz_enum(f);                                              \
        GLsizei stride = fz_stride(f);                                         \
        fn(type, stride, fz_array(f, array));                                  \
    }
#define FZ_TYPED_POINTER_EXT(fn, array)                                        \
    static void call_##fn(struct fz *f)                                        \
    {                                                                          \
        GLenum type = fz_enum(f);                                              \
        GLsizei stride = fz_stride(f), count = fz_int(f);                      \
        fn(type, stride, count, fz_array(f, array));                           \
    }
FZ_SIZED_POINTER(glVertexPointer, FZ_A_VERTEX)
FZ_SIZED_POINTER_EXT(glVertexPointerEXT, FZ_A_VERTEX)
FZ_SIZED_POINTER(glColorPointer, FZ_A_COLOR)
FZ_SIZED_POINTER_EXT(glColorPointerEXT, FZ_A_COLOR)
FZ_SIZED_POINTER(glSecondaryColorPointer, FZ_A_SECONDARY)
FZ_SIZED_POINTER(glTexCoordPointer, FZ_A_TEXCOORD)
FZ_SIZED_POINTER_EXT(glTexCoordPointerEXT, FZ_A_TEXCOORD)
FZ_TYPED_POINTER(glNormalPointer, FZ_A_NORMAL)
FZ_TYPED_POINTER_EXT(glNormalPointerEXT, FZ_A_NORMAL)
FZ_TYPED_POINTER(glIndexPointer, FZ_A_INDEX)
FZ_TYPED_POINTER_EXT(glIndexPointerEXT, FZ_A_INDEX)
FZ_TYPED_POINTER(glFogCoordPointer, FZ_A_FOG)
FZ_TYPED_POINTER(glFogCoordPointerEXT, FZ_A_FOG)
static void call_glEdgeFlagPointer(struct fz *f) { GLsizei s = fz_stride(f); glEdgeFlagPointer(s, fz_array(f, FZ_A_EDGE)); }
static void call_glEdgeFlagPointerEXT(struct fz *f)
{
    GLsizei s = fz_stride(f), count = fz_int(f);
    glEdgeFlagPointerEXT(s, count, fz_array(f, FZ_A_EDGE));
}
static void call_glInterleavedArrays(struct fz *f)
{
    GLenum format = fz_enum(f);
    GLsizei stride = fz_stride(f);
    glInterleavedArrays(format, stride, fz_array(f, FZ_A_INTERLEAVED));
}

/* Draws: no index at or past FZ_MAXV. */
static GLint fz_first(struct fz *f) { return (GLint)fz_bound(fz_int(f), FZ_MAXV / 2 - 1); }
static GLint fz_index(struct fz *f) { return (GLint)(fz_u32(f) % FZ_MAXV); }
static void call_glArrayElement(struct fz *f) { glArrayElement(fz_index(f)); }
static void call_glArrayElementEXT(struct fz *f) { glArrayElementEXT(fz_index(f)); }
static void call_glDrawArrays(struct fz *f)
{
    GLenum mode = fz_enum(f);
    GLint first = fz_first(f);
    glDrawArrays(mode, first, fz_first(f));
}
static void call_glDrawArraysEXT(struct fz *f)
{
    GLenum mode = fz_enum(f);
    GLint first = fz_first(f);
    glDrawArraysEXT(mode, first, fz_first(f));
}
static long fz_index_size(GLenum type)
{
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
}
/* count indices of type (none for a bad type or count: a small block) */
static const void *fz_indices(struct fz *f, GLsizei count, GLenum type)
{
    if (fz_null(f))
        return NULL;
    if (!f->opt->safe) { /* with a buffer bound to ELEMENT_ARRAY_BUFFER: an offset in it, in range or past it */
        GLint bound = 0;
        glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &bound);
        if (bound && fz_byte(f) < 160)
            return (const void *)(uintptr_t)(fz_byte(f) * 4);
    }
    long size = fz_index_size(type), n = count > 0 && size ? count : 0;
    uint8_t *p = fz_block(f, n ? (size_t)(n * size) : 4, 0);
    for (long i = 0; i < n; i++) {
        uint32_t v = fz_byte(f) % FZ_MAXV;
        if (size == 1) p[i] = (uint8_t)v;
        else if (size == 2) { uint16_t s = (uint16_t)v; memcpy(p + 2 * i, &s, 2); }
        else memcpy(p + 4 * i, &v, 4);
    }
    return p;
}
static void call_glDrawElements(struct fz *f)
{
    GLenum mode = fz_enum(f);
    GLsizei count = (GLsizei)fz_bound(fz_int(f), 512);
    GLenum type = fz_enum(f);
    glDrawElements(mode, count, type, fz_indices(f, count, type));
}
static void call_glDrawRangeElements(struct fz *f)
{
    GLenum mode = fz_enum(f);
    GLuint start = (GLuint)fz_int(f), end = (GLuint)fz_int(f);
    GLsizei count = (GLsizei)fz_bound(fz_int(f), 512);
    GLenum type = fz_enum(f);
    glDrawRangeElements(mode, start, end, count, type, fz_indices(f, count, type));
}
static void call_glMultiDrawArrays(struct fz *f)
{
    GLenum mode = fz_enum(f);
    GLsizei n = (GLsizei)fz_bound(fz_int(f), 8);
    GLint *first = fz_block(f, (size_t)fz_n(n) * sizeof *first, 0);
    GLsizei *count = fz_block(f, (size_t)fz_n(n) * sizeof *count, 0);
    for (long i = 0; i < fz_n(n); i++) {
        first[i] = fz_first(f);
        count[i] = fz_first(f);
    }
    glMultiDrawArrays(mode, fz_null(f) ? NULL : first, fz_null(f) ? NULL : count, n);
}
static void call_glMultiDrawElements(struct fz *f)
{
    GLenum mode = fz_enum(f), type = fz_enum(f);
    GLsizei n = (GLsizei)fz_bound(fz_int(f), 8);
    GLsizei *count = fz_block(f, (size_t)fz_n(n) * sizeof *count, 0);
    const void **indices = fz_block(f, (size_t)fz_n(n) * sizeof *indices, 0);
    for (long i = 0; i < fz_n(n); i++) {
        count[i] = (GLsizei)fz_bound(fz_int(f), 64);
        indices[i] = fz_indices(f, count[i], type);
    }
    glMultiDrawElements(mode, fz_null(f) ? NULL : count, type, fz_null(f) ? NULL : (const void *const *)indices, n);
}

/* ---- buffer objects (GL 1.5, 2.9) ---- */

/* In the free run mostly the two targets, else any enum (the careful run
 * passes GL 1.4's enums only, so Mesa and ilumina both refuse them). */
static GLenum fz_buffer_target(struct fz *f)
{
    unsigned b = f->opt->safe ? 255 : fz_byte(f);
    return b < 96 ? GL_ARRAY_BUFFER : b < 160 ? GL_ELEMENT_ARRAY_BUFFER : fz_enum(f);
}
static GLenum fz_usage(struct fz *f)
{
    static const GLenum usage[] = { GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ,
                                    GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY };
    unsigned b = f->opt->safe ? 255 : fz_byte(f);
    return b < 216 ? usage[b % 9] : fz_enum(f);
}
/* sizes and offsets up to 4096 bytes, negative ones kept */
static GLsizeiptr fz_bytes(struct fz *f) { return (GLsizeiptr)fz_bound(fz_int(f), 4096); }
static void call_glGenBuffers(struct fz *f) { GLsizei n = fz_count(f); glGenBuffers(n, fz_out(f, fz_n(n), FZ_UINT)); }
static void call_glGenBuffersARB(struct fz *f) { GLsizei n = fz_count(f); glGenBuffersARB(n, fz_out(f, fz_n(n), FZ_UINT)); }
static void call_glDeleteBuffers(struct fz *f) { GLsizei n = fz_count(f); glDeleteBuffers(n, fz_names(f, n)); }
static void call_glDeleteBuffersARB(struct fz *f) { GLsizei n = fz_count(f); glDeleteBuffersARB(n, fz_names(f, n)); }
static void call_glBindBuffer(struct fz *f) { GLenum t = fz_buffer_target(f); glBindBuffer(t, fz_byte(f) % 8); }
static void call_glBindBufferARB(struct fz *f) { GLenum t = fz_buffer_target(f); glBindBufferARB(t, fz_byte(f) % 8); }
static void call_glBufferData(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLsizeiptr size = fz_bytes(f);
    const void *data = fz_in(f, size > 0 ? (long)size : 1, FZ_UBYTE);
    glBufferData(t, size, data, fz_usage(f));
}
static void call_glBufferDataARB(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLsizeiptr size = fz_bytes(f);
    const void *data = fz_in(f, size > 0 ? (long)size : 1, FZ_UBYTE);
    glBufferDataARB(t, size, data, fz_usage(f));
}
static void call_glBufferSubData(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLintptr offset = fz_bytes(f);
    GLsizeiptr size = fz_bytes(f);
    glBufferSubData(t, offset, size, fz_in(f, size > 0 ? (long)size : 1, FZ_UBYTE));
}
static void call_glBufferSubDataARB(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLintptr offset = fz_bytes(f);
    GLsizeiptr size = fz_bytes(f);
    glBufferSubDataARB(t, offset, size, fz_in(f, size > 0 ? (long)size : 1, FZ_UBYTE));
}
static void call_glGetBufferSubData(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLintptr offset = fz_bytes(f);
    GLsizeiptr size = fz_bytes(f);
    glGetBufferSubData(t, offset, size, fz_out(f, size > 0 ? (long)size : 1, FZ_UBYTE));
}
static void call_glGetBufferSubDataARB(struct fz *f)
{
    GLenum t = fz_buffer_target(f);
    GLintptr offset = fz_bytes(f);
    GLsizeiptr size = fz_bytes(f);
    glGetBufferSubDataARB(t, offset, size, fz_out(f, size > 0 ? (long)size : 1, FZ_UBYTE));
}
/* the mapped store is written end to end (and read), as a program may */
static void fz_use_mapping(struct fz *f, GLenum target, unsigned char *p)
{
    if (!p)
        return;
    GLint size = 0;
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
    unsigned sum = 0;
    for (GLint i = 0; i < size; i++) {
        sum += p[i];
        p[i] = (unsigned char)(i * 7 + 1);
    }
    fz_result(f, sum);
}
static void call_glMapBuffer(struct fz *f)
{
    GLenum t = fz_buffer_target(f), access = fz_byte(f) < 192 ? GL_READ_ONLY + fz_byte(f) % 3 : fz_enum(f);
    unsigned char *p = glMapBuffer(t, access);
    if (!f->opt->safe)
        fz_use_mapping(f, t, p);
}
static void call_glMapBufferARB(struct fz *f)
{
    GLenum t = fz_buffer_target(f), access = fz_byte(f) < 192 ? GL_READ_ONLY + fz_byte(f) % 3 : fz_enum(f);
    unsigned char *p = glMapBufferARB(t, access);
    if (!f->opt->safe)
        fz_use_mapping(f, t, p);
}
static void call_glGetBufferPointerv(struct fz *f)
{
    GLenum t = fz_buffer_target(f), p = fz_byte(f) < 128 ? GL_BUFFER_MAP_POINTER : fz_enum(f);
    glGetBufferPointerv(t, p, fz_null(f) ? NULL : fz_block(f, sizeof(void *), 0));
}
static void call_glGetBufferPointervARB(struct fz *f)
{
    GLenum t = fz_buffer_target(f), p = fz_byte(f) < 128 ? GL_BUFFER_MAP_POINTER : fz_enum(f);
    glGetBufferPointervARB(t, p, fz_null(f) ? NULL : fz_block(f, sizeof(void *), 0));
}

/* ---- OSMesa ---- */

/* A colour buffer for w x h of type, at any row length passed: the row
 * length OSMesaPixelStore takes is bounded by FZ_STRIDE * 4 pixels. */
#define FZ_ROW 256
static void *fz_color_buffer(struct fz *f, long w, long h)
{
    return fz_block(f, (size_t)(w > FZ_ROW ? w : FZ_ROW) * (size_t)h * 16, 1);
}

static OSMesaContext *fz_slot(struct fz *f) { return &f->ctx[fz_byte(f) % FZ_CONTEXTS]; }

static void os_create(struct fz *f)
{
    static const GLenum formats[] = { OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR,
                                      OSMESA_RGB_565, OSMESA_COLOR_INDEX };
    OSMesaContext *slot = fz_slot(f), share = *fz_slot(f);
    if (*slot)
        return;
    unsigned b = fz_byte(f);
    GLenum format = b < 224 ? formats[b % 7] : fz_enum(f);
    if (fz_byte(f) % 4 == 0) { /* an attribute list, terminated */
        int n = fz_byte(f) % 8;
        int *attribs = fz_block(f, (size_t)(2 * n + 1) * sizeof *attribs, 0);
        static const int names[] = { OSMESA_FORMAT, OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS,
                                     OSMESA_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION };
        for (int i = 0; i < n; i++) {
            unsigned k = fz_byte(f);
            attribs[2 * i] = k < 240 ? names[k % 7] : fz_int(f);
            attribs[2 * i + 1] = attribs[2 * i] == OSMESA_FORMAT ? (int)format : fz_int(f);
        }
        attribs[2 * n] = 0;
        *slot = OSMesaCreateContextAttribs(attribs, share);
    } else {
        GLint depth = fz_int(f), stencil = fz_int(f), accum = fz_int(f);
        *slot = OSMesaCreateContextExt(format, depth, stencil, accum, share);
    }
    fz_result(f, *slot != NULL);
}

static void os_make_current(struct fz *f)
{
    static const GLenum types[] = { GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5 };
    OSMesaContext c = *fz_slot(f);
    unsigned b = fz_byte(f);
    GLenum type = b < 240 ? types[b % 4] : fz_enum(f);
    long w = fz_int(f), h = fz_int(f), d = 1;
    int ok = fz_dims(&w, &h, &d, f->max_size);
    if (ok) /* small buffers: they are written whole at each clear */
        while (w * h > 16384) { if (w > h) w = (w + 1) / 2; else h = (h + 1) / 2; }
    void *buffer = fz_null(f) ? NULL : fz_color_buffer(f, ok ? w : 1, ok ? h : 1);
    fz_result(f, OSMesaMakeCurrent(c, buffer, type, (GLsizei)w, (GLsizei)h));
}

static void os_destroy(struct fz *f)
{
    OSMesaContext *slot = fz_slot(f);
    if (*slot == f->ctx[0] && fz_byte(f) % 8) /* keep the first one mostly */
        return;
    OSMesaDestroyContext(*slot);
    *slot = NULL;
}

static void os_pixel_store(struct fz *f)
{
    GLint pname = fz_byte(f) % 4 ? (fz_byte(f) % 2 ? OSMESA_ROW_LENGTH : OSMESA_Y_UP) : fz_int(f);
    GLint v = fz_int(f);
    if (pname == OSMESA_ROW_LENGTH)
        v = (GLint)fz_bound(v, FZ_ROW);
    OSMesaPixelStore(pname, v);
}

static void os_get_integer(struct fz *f)
{
    static const GLint names[] = { OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH,
                                   OSMESA_Y_UP, OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT };
    unsigned b = fz_byte(f);
    OSMesaGetIntegerv(b < 240 ? names[b % 8] : fz_int(f), fz_out(f, 1, FZ_INT));
}

static void os_get_buffer(struct fz *f)
{
    OSMesaContext c = *fz_slot(f);
    GLint *w = fz_out(f, 1, FZ_INT), *h = fz_out(f, 1, FZ_INT), *x = fz_out(f, 1, FZ_INT);
    void **buffer = fz_null(f) ? NULL : fz_block(f, sizeof *buffer, 0);
    if (fz_byte(f) % 2)
        fz_result(f, OSMesaGetColorBuffer(c, w, h, x, buffer));
    else
        fz_result(f, OSMesaGetDepthBuffer(c, w, h, x, buffer));
}

static int fz_entry_total(void);
static void os_get_proc(struct fz *f)
{
    unsigned b = fz_byte(f);
    const char *name;
    char buf[24];
    if (b < 200) {
        name = fz_entry_name((int)((b << 8 | fz_byte(f)) % (unsigned)fz_entry_total()));
    } else { /* some bytes as a name */
        int n = fz_byte(f) % 20;
        for (int i = 0; i < n; i++) buf[i] = (char)(fz_byte(f) | 1);
        buf[n] = 0;
        name = buf;
    }
    size_t len = strlen(name) + 1;
    char *copy = fz_block(f, len, 0); /* exactly the string */
    memcpy(copy, name, len);
    fz_result(f, OSMesaGetProcAddress(fz_null(f) ? NULL : copy) != NULL);
}

static void os_current(struct fz *f)
{
    OSMesaContext c = OSMesaGetCurrentContext();
    long long slot = -1;
    for (int i = 0; i < FZ_CONTEXTS; i++)
        if (c && c == f->ctx[i]) slot = i;
    fz_result(f, slot);
}

static void os_color_clamp(struct fz *f) { OSMesaColorClamp(fz_bool(f)); }
#ifndef FZ_MESA
static void il_version(struct fz *f) { fz_result(f, (long long)strlen(ilumina_version())); }
static void il_simd(struct fz *f) { fz_result(f, (long long)strlen(ilumina_simd())); }
/* the inspector: mostly pixels inside the small buffers, some far out */
static void il_explain_pixel(struct fz *f)
{
    unsigned b = fz_byte(f);
    int x = b < 200 ? (int)(b % 80) : fz_int(f), y = b < 200 ? (int)(fz_byte(f) % 80) : fz_int(f);
    fz_result(f, ilumina_explain_pixel(x, y));
}
static void il_explain_get(struct fz *f)
{
    struct ilumina_explanation *e = fz_null(f) ? NULL : fz_block(f, sizeof *e, 0);
    fz_result(f, ilumina_explain_get(e));
}
static void il_explain_json(struct fz *f)
{
    const char *s = ilumina_explain_json();
    fz_result(f, s ? (long long)strlen(s) : -1);
}
static void il_explain_text(struct fz *f)
{
    const char *s = ilumina_explain_text();
    fz_result(f, s ? (long long)strlen(s) : -1);
}
static void il_explain_off(struct fz *f) { (void)f; ilumina_explain_off(); }
#endif

static const struct fz_entry fz_other_entries[] = {
    { "OSMesaCreateContext", os_create },   { "OSMesaMakeCurrent", os_make_current },
    { "OSMesaDestroyContext", os_destroy }, { "OSMesaPixelStore", os_pixel_store },
    { "OSMesaGetIntegerv", os_get_integer }, { "OSMesaGetBuffer", os_get_buffer },
    { "OSMesaGetProcAddress", os_get_proc }, { "OSMesaGetCurrentContext", os_current },
    { "OSMesaColorClamp", os_color_clamp },
#ifndef FZ_MESA
    { "ilumina_version", il_version },       { "ilumina_simd", il_simd },
    { "ilumina_explain_pixel", il_explain_pixel }, { "ilumina_explain_get", il_explain_get },
    { "ilumina_explain_json", il_explain_json }, { "ilumina_explain_text", il_explain_text },
    { "ilumina_explain_off", il_explain_off },
#endif
};

#include "calls_gen.inc" /* fz_gl_entries */

#define NGL (int)(sizeof fz_gl_entries / sizeof fz_gl_entries[0])
#define NOTHER (int)(sizeof fz_other_entries / sizeof fz_other_entries[0])

static int fz_entry_total(void) { return NGL + NOTHER; }
int fz_entry_count(void) { return fz_entry_total(); }
const char *fz_entry_name(int i)
{
    return i < NGL ? fz_gl_entries[i].name : fz_other_entries[i - NGL].name;
}

/* ---- a session ---- */

static void fz_free_blocks(void ***list, size_t *n)
{
    for (size_t i = 0; i < *n; i++) free((*list)[i]);
    *n = 0;
}

int fz_run(const uint8_t *input, size_t size, const struct fz_options *options)
{
    static const struct fz_options defaults = { 0 };
    struct fz f = { .p = input, .n = size, .opt = options ? options : &defaults };
    int max_calls = f.opt->max_calls > 0 ? f.opt->max_calls : 4000;
    for (int a = 0; a < FZ_ARRAYS; a++) {
        f.array[a] = fz_block(&f, FZ_ARRAY_BYTES, 1);
        for (size_t i = 0; i < FZ_ARRAY_BYTES; i++) /* small numbers of every type, and some large */
            f.array[a][i] = (uint8_t)(i % 7 == 3 ? 0x3f : i % 5);
    }
    /* the first context, current on a small buffer */
    f.ctx[0] = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!f.ctx[0] || !OSMesaMakeCurrent(f.ctx[0], fz_color_buffer(&f, 32, 32), GL_UNSIGNED_BYTE, 32, 32))
        abort();
    if (f.opt->safe) {
        /* the same calls on every implementation: no limit is asked for
         * (Mesa's are larger), every image is bounded, and the maps are
         * sized for the specification's minimums, which both have */
        f.max_texture = f.max_texture_3d = 1 << 30;
        f.max_pixel_map = 256;
        f.max_eval_order = 30;
        f.max_size = 16384;
    } else {
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &f.max_texture);
        glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &f.max_texture_3d);
        glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &f.max_pixel_map);
        glGetIntegerv(GL_MAX_EVAL_ORDER, &f.max_eval_order);
        OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &f.max_size);
    }
    if (f.opt->safe) { /* every array has a pointer before any is enabled: Mesa reads a NULL one */
        glVertexPointer(4, GL_FLOAT, 0, f.array[FZ_A_VERTEX]);
        glNormalPointer(GL_FLOAT, 0, f.array[FZ_A_NORMAL]);
        glColorPointer(4, GL_FLOAT, 0, f.array[FZ_A_COLOR]);
        glSecondaryColorPointer(3, GL_FLOAT, 0, f.array[FZ_A_SECONDARY]);
        glIndexPointer(GL_FLOAT, 0, f.array[FZ_A_INDEX]);
        glFogCoordPointer(GL_FLOAT, 0, f.array[FZ_A_FOG]);
        glEdgeFlagPointer(0, f.array[FZ_A_EDGE]);
        for (int u = 0; u < 2; u++) {
            glClientActiveTexture(GL_TEXTURE0 + (GLenum)u);
            glTexCoordPointer(4, GL_FLOAT, 0, f.array[FZ_A_TEXCOORD]);
        }
        glClientActiveTexture(GL_TEXTURE0);
    }
    int calls = 0;
    for (; f.n > 0 && calls < max_calls; calls++) {
        /* the careful run calls GL only (the OSMesa calls' formats and types differ) */
        unsigned op = (fz_byte(&f) << 8 | fz_byte(&f)) % (unsigned)(f.opt->safe ? NGL : fz_entry_total());
        f.result = 0;
        if ((int)op < NGL)
            fz_gl_entries[op].call(&f);
        else
            fz_other_entries[op - NGL].call(&f);
        fz_free_blocks(&f.call_blocks, &f.ncall);
        if (f.opt->after)
            f.opt->after(f.opt->data, fz_entry_name((int)op), f.result);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    for (int i = 0; i < FZ_CONTEXTS; i++)
        if (f.ctx[i])
            OSMesaDestroyContext(f.ctx[i]);
    fz_free_blocks(&f.run_blocks, &f.nrun);
    free(f.call_blocks);
    free(f.run_blocks);
    return calls;
}
