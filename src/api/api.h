/* api.h: what the api/ files share. api/ validates; nothing below it
 * checks user input again. */
#ifndef IL_API_API_H
#define IL_API_API_H

#include "state/context.h"

#include "api/lists.h"
#include "entry/commands.h"

/* How many values a vector command reads for its pname (commands.txt's
 * vecN(count) rows; 0 for an unknown pname where the command says so) */
int light_pname_count(GLenum pname);         /* light.c */
int light_model_pname_count(GLenum pname);   /* light.c */
int material_pname_count(GLenum pname);      /* light.c */
int fog_pname_count(GLenum pname);           /* fog.c */
int texenv_pname_count(GLenum pname);        /* texenv.c */
int texgen_pname_count(GLenum pname);        /* texenv.c */
int texparameter_pname_count(GLenum pname);  /* texture_param.c */
int point_pname_count(GLenum pname);         /* rasterstate.c */

/* enable.c: the flag behind a capability, NULL if the cap is unknown.
 * il_enable_caps lists every cap once (GL_LIGHTi expanded), for
 * glPushAttrib(GL_ENABLE_BIT) and the tests. */
GLboolean *enable_flag(struct il_state *s, GLenum cap);
extern const GLenum il_enable_caps[];
extern const int il_enable_cap_count;

/* light.c: glColor with COLOR_MATERIAL on updates the tracked material. */
void material_track_color(struct il_context *ctx);

/* drawbuffer.c: copy into draw_planes and read_planes the planes of the
 * bound framebuffers that DRAW_BUFFER and READ_BUFFER name; after either
 * changes, a binding changes, or the window system binds, resizes or
 * relays out its buffers (state/framebuffer.h) */
void framebuffer_select(struct il_context *ctx);

/* accum.c: glClear's part (the scissored rectangle r) */
struct il_rect;
void accum_clear(struct il_context *ctx, const struct il_rect *r);

/* attrib.c: copy the groups in mask from o into the context (glPopAttrib,
 * glXCopyContext) */
void attrib_restore(struct il_context *ctx, const struct il_state *o, GLbitfield mask);

/* feedback.c: glRasterPos in SELECT mode records a hit at window z */
void select_raster_hit(struct il_context *ctx, double z);

/* begin.c: a primitive from glBegin, vertex arrays or a display list */
int begin_primitive(struct il_context *ctx, GLenum mode);
void end_primitive(struct il_context *ctx);

/* current.c */
void current_attr_set(struct il_context *ctx, enum il_attr a, const float *v);

/* pixels.c: the parts of glBitmap/glDrawPixels a display list replays */
void bitmap_draw(struct il_context *ctx, GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig,
                 GLfloat xmove, GLfloat ymove, const GLubyte *bits);
void pixels_draw_unpacked(struct il_context *ctx, GLsizei w, GLsizei h, GLenum format, const void *image);

/* pixels.c: bitmaps through the unpack and pack modes (glBitmap,
 * glPolygonStipple, glGetPolygonStipple); rows of (w + 7) / 8 bytes */
GLubyte *unpack_bitmap(const struct il_pixel_store *u, GLsizei w, GLsizei h, const GLubyte *src);
void pack_bitmap(const struct il_pixel_store *p, GLsizei w, GLsizei h, const GLubyte *bits, GLubyte *dst);

/* pixels.c: MAP_STENCIL's lookup */
long long pixel_map_stencil(const struct il_context *ctx, long long s);

/* pixels.c: the pixel transfer operations (3.6.5) */
void pixel_transfer_rgba(const struct il_context *ctx, float c[4]);
double pixel_transfer_depth(const struct il_context *ctx, double z);
/* a stencil index: INDEX_SHIFT, INDEX_OFFSET, then MAP_STENCIL when on */
long long pixel_transfer_stencil(const struct il_context *ctx, long long s);

/* feedback.c: a BITMAP_TOKEN or DRAW_PIXEL_TOKEN at the raster position */
void feedback_raster_token(struct il_context *ctx, GLenum token);

/* arrays.c: -1 if cap is not a client array */
int client_array_enabled(const struct il_context *ctx, GLenum cap);

/* query.c: the kind of the query objects, the context's namespace of
 * them (query_context_init: 0 if memory is lacking) and its end; whether
 * an object of that namespace is a query object yet (glBeginQuery has
 * used its name) */
extern const struct il_names_kind query_kind;
/* glGen* of a kind whose names hold placeholder objects (names_generate):
 * GL_INVALID_VALUE for n < 0, GL_OUT_OF_MEMORY if they could not all be
 * made (texture_object.c; textures, buffers, renderbuffers, framebuffers) */
void generate_names(struct il_context *ctx, struct il_names *ns, GLsizei n, GLuint *names);
int query_context_init(struct il_context *ctx);
void query_context_end(struct il_context *ctx);
int query_is_object(const struct il_named *o);

/* eval.c: the flags of MAPn_* and AUTO_NORMAL (for enable.c) */
GLboolean *eval_enable_flag(struct il_state *s, GLenum cap);
void eval_free_maps(struct il_context *ctx);
/* eval.c: maps from control points already copied */
void eval_map1(struct il_context *ctx, GLenum target, double u1, double u2, int order, const double *points);
void eval_map2(struct il_context *ctx, GLenum target, double u1, double u2, int uorder, double v1,
               double v2, int vorder, const double *points);

/* get.c */
int get_light_values(const struct il_context *ctx, GLenum light, GLenum pname, double v[4], int *is_color);
int get_material_values(const struct il_context *ctx, GLenum face, GLenum pname, double v[4], int *is_color);

/* 6.1.2: a float in [-1,1] maps linearly onto the whole integer range. */
static inline GLint il_norm_to_int(double v)
{
    double x = v * 2147483647.0;
    if (!(x > -2147483648.0)) return x != x ? 0 : -2147483647 - 1;
    if (x >= 2147483647.0) return 2147483647;
    return (GLint)x;
}

/* 6.1.2: other floats are rounded to the nearest integer. */
static inline GLint il_round_to_int(double v)
{
    if (v != v) return 0;
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return -2147483647 - 1;
    return (GLint)(v >= 0.0 ? v + 0.5 : v - 0.5);
}

/* NEVER .. ALWAYS: the functions of the alpha, stencil and depth tests */
static inline int is_compare_func(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

/* Integer-to-float conversions of table 2.9 (GL 2.1). */
static inline float il_ubyte_to_float(GLubyte c) { return (float)((double)c / 255.0); }
static inline float il_byte_to_float(GLbyte c) { return (float)((2.0 * c + 1.0) / 255.0); }
static inline float il_ushort_to_float(GLushort c) { return (float)((double)c / 65535.0); }
static inline float il_short_to_float(GLshort c) { return (float)((2.0 * c + 1.0) / 65535.0); }
static inline float il_uint_to_float(GLuint c) { return (float)((double)c / 4294967295.0); }
static inline float il_int_to_float(GLint c) { return (float)((2.0 * c + 1.0) / 4294967295.0); }

#endif
