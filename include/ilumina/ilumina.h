/* ilumina.h: what standard GL lacks.
 *
 * ilumina implements the OpenGL 1.x fixed-function pipeline in software,
 * behind the standard <GL/gl.h> and <GL/osmesa.h> APIs. This header adds
 * only what those APIs have no words for: the library's own version, the
 * SIMD level it runs, and the lighting inspector, which tells why one
 * pixel has its colour. */
#ifndef ILUMINA_ILUMINA_H
#define ILUMINA_ILUMINA_H

#ifdef __cplusplus
extern "C" {
#endif

#define ILUMINA_VERSION_MAJOR 0
#define ILUMINA_VERSION_MINOR 1
#define ILUMINA_VERSION_PATCH 0
#define ILUMINA_VERSION_STRING "0.1.0"

/* The version of the library actually loaded, e.g. "0.1.0". */
const char *ilumina_version(void);

/* The SIMD level of the kernels in use: "scalar", "sse2", "avx2" or
 * "neon". The best the processor has, unless the environment variable
 * ILUMINA_SIMD names another it has. Every level draws the same bits. */
const char *ilumina_simd(void);

/* ---- The lighting inspector (docs/explain.md) ----
 *
 * ilumina_explain_pixel(x, y) makes the current context remember what
 * writes window pixel (x, y) (GL window coordinates: origin at the lower
 * left) from then on; ilumina_explain_get fills in why the pixel has its
 * colour: the primitive that wrote it last, the weights of its vertices,
 * each vertex's colour term by term (2.14.1), and the fragment's steps
 * (texture, colour sum, fog, the tests, blending). The terms are computed
 * by ilumina's reference lighting kernel and rasterizer arithmetic, the
 * ones every SIMD level reproduces bit for bit, so they add up exactly to
 * what was drawn.
 *
 *   ilumina_explain_pixel(100, 80);
 *   draw_frame();
 *   struct ilumina_explanation e;
 *   if (ilumina_explain_get(&e) && e.written) printf("%u\n", e.color[0]);
 *
 * The environment variable ILUMINA_EXPLAIN=X,Y turns it on for every
 * context at its creation. The explanation is then written to the file
 * ILUMINA_EXPLAIN_OUTPUT names (replaced whole each time) at every
 * glXSwapBuffers, glFlush and glFinish, when the context is destroyed and
 * at exit; without that file, as text to stderr when the context is
 * destroyed or at exit. ILUMINA_EXPLAIN_FORMAT=json or text chooses the
 * form (JSON for a file, text for stderr, by default). The command
 * ilumina-explain does all this for any program.
 *
 * Off, it costs nothing; on, one comparison per fragment of the points,
 * lines and pixel rectangles, one per triangle, and the breakdown of the
 * few primitives whose bounding box holds the pixel. It changes no output
 * bit. */

#define ILUMINA_EXPLAIN_MAX_LIGHTS 8

/* One enabled light's part in one face's colour at one vertex (2.14.1). */
struct ilumina_light_term {
    int index;                   /* GL_LIGHT0 + index */
    int positional;              /* w != 0 */
    double vp[3];                /* unit vector from the vertex to the light */
    double h[3];                 /* the unit half vector (VP + the eye direction) */
    double n_dot_vp;             /* n . VP, before clamping */
    int f;                       /* 1 when n . VP > 0: the specular term applies */
    double n_dot_h;              /* n . h (0 when f is 0) */
    double distance;             /* |VP| before normalising (positional lights) */
    double attenuation;          /* 1 / (k0 + k1 d + k2 d^2), or 1 */
    double spot;                 /* (max(PV . s_dl, 0))^s_rl, 1 without a cone, 0 outside it */
    int outside_cone;            /* 1: the light adds nothing (spot 0) */
    double ambient[3];           /* a_cm a_cli */
    double diffuse[3];           /* max(n . VP, 0) d_cm d_cli */
    double specular[3];          /* f (max(n . h, 0))^s_rm s_cm s_cli */
    /* what the light added to the primary and the secondary sums:
     * attenuation * spot * ((ambient + diffuse) + specular) to the primary,
     * or with GL_SEPARATE_SPECULAR_COLOR attenuation * spot * (ambient +
     * diffuse) there and attenuation * spot * specular to the secondary */
    double primary[3], secondary[3];
};

/* One face's colour at one vertex, term by term. */
struct ilumina_color_terms {
    int separate_specular;       /* GL_SEPARATE_SPECULAR_COLOR: specular terms go to the secondary sum */
    double emission[3];          /* e_cm */
    double scene_ambient[3];     /* a_cm a_cs (the global ambient) */
    double scene[3];             /* emission + scene_ambient, the sum's start */
    int nlights;
    struct ilumina_light_term light[ILUMINA_EXPLAIN_MAX_LIGHTS];
    /* the sums, added in the order above (scene, then each light in index
     * order), before clamping; alpha is the material's diffuse alpha */
    double sum[4], secondary_sum[3];
    float clamped[4], secondary[4]; /* clamped to [0, 1]: the colours the vertex carries */
    float material_ambient[4], material_diffuse[4], material_specular[4], material_emission[4];
    float shininess;
};

struct ilumina_vertex {
    int index;                   /* the vertex's number in its draw; -1 if made by clipping */
    double weight;               /* its perspective-correct interpolation weight */
    double linear_weight;        /* its barycentric weight in window space */
    double window[4];            /* window x, y, z and clip w */
    float color[2][4];           /* primary and secondary as rasterized (face chosen, flat shading applied) */
    int lit;                     /* lighting was on: eye, normals and the terms below are set */
    double eye[4];               /* eye-space position */
    double normal[3];            /* eye-space normal, n M^-1 */
    double normal_used[3];       /* after GL_RESCALE_NORMAL and GL_NORMALIZE: what lighting used */
    float input_color[4];        /* glColor at the vertex (the colour when unlit); for a lit vertex
                                  * given before explaining began inside its glBegin/glEnd, the
                                  * current colour when it ended */
    int two_sided;               /* the back terms are set */
    struct ilumina_color_terms front, back;
};

/* The primitive that wrote the pixel (a triangle, line or point). */
struct ilumina_primitive {
    char mode[24];           /* the draw's mode: "GL_TRIANGLES", ... */
    long draw;               /* draws since explaining began, counting from 1 */
    long index;              /* the primitive's number in its draw, from 0 */
    int front;               /* facing (polygons) */
    int clipped;             /* clipping changed it */
    int fan;                 /* the triangle of the polygon's fan (v0, v[fan+1], v[fan+2]) */
    int flat;                /* GL_FLAT */
    int provoking;           /* under GL_FLAT, the vertex whose colour every vertex took; else -1 */
    int polygon_vertices;    /* vertices of the polygon as rasterized */
};

/* The fragment, step by step (3.8 - 4.1). */
struct ilumina_fragment {
    double z;                /* window z, after polygon offset and clamping */
    float interpolated[2][4]; /* primary and secondary */
    int textured;
    double texcoord[2][3];   /* each texture unit's (s, t, r) at the fragment, divided by q */
    float textured_color[4]; /* the primary after texturing */
    int color_sum;           /* 3.9 applied */
    double after_sum[4];
    int fogged;
    double fog_coord, fog_factor, after_fog[4];
    int alpha_test, stencil_test, depth_test; /* -1 not applied, 1 passed */
    unsigned depth_value, depth_stored;       /* in depth-buffer units */
    int blended, logic_op;
    double blend_src[4], blend_dst[4], blend_result[4];
    unsigned char color_mask[4]; /* glColorMask: the channels written */
    unsigned char written[4]; /* R G B A the buffer holds after the write */
};

struct ilumina_explanation {
    int x, y;                    /* the pixel */
    int written;                 /* 0: nothing has written it since explaining began */
    unsigned char color[4];      /* R G B A now in the colour buffer drawn to (8 bits) */
    /* what wrote it last: "triangle", "line", "point", "clear", "bitmap",
     * "draw_pixels", "copy_pixels", "accum" or "blit" */
    char writer[16];
    long fragments;              /* fragments that reached the pixel since explaining began */
    long writes;                 /* and were written */
    struct ilumina_primitive primitive;
    int nvertices;               /* 3 for a triangle, 2 for a line, 1 for a point */
    struct ilumina_vertex vertex[3];
    /* under GL_FLAT, the vertex whose colour every vertex took (it may be
     * none of the three of a polygon's fan triangle); its weight is 1 */
    int has_provoking;
    struct ilumina_vertex provoking;
    struct ilumina_fragment fragment;
};

/* Start explaining pixel (x, y) of the current context, forgetting what
 * was recorded before. 0 if no context is current, the pixel is negative,
 * or ILUMINA_EXPLAIN is set (the environment's pixel then stays, and
 * ilumina_explain_off does nothing either). */
int ilumina_explain_pixel(int x, int y);
/* Stop explaining (the current context). */
void ilumina_explain_off(void);
/* The explanation of the pixel so far: draws what is queued first. 0 if no
 * context is current or it explains nothing. */
int ilumina_explain_get(struct ilumina_explanation *out);
/* The same as JSON (the shape of docs/explain.md) or as text that reads
 * like the lesson's formulas: a string that stays valid until the next
 * call on this thread; NULL as ilumina_explain_get gives 0. */
const char *ilumina_explain_json(void);
const char *ilumina_explain_text(void);

#ifdef __cplusplus
}
#endif

#endif
