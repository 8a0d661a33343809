/* context.h: the GL context, one struct.
 *
 * The state a program can set lives in `struct il_state`, grouped as the
 * spec's attribute groups (GL 2.1, tables 6.5-6.32) so that glPushAttrib
 * copies whole groups. Each field names its table. Enable flags live in the
 * group whose state they switch; enable.c has the table that maps caps to
 * flags. Defaults are in defaults.c, and nowhere else.
 *
 * Below the state: matrix stacks, the attribute stack, the error flag,
 * Begin/End bookkeeping, derived state (the IL_NEW_* bits, derive.c,
 * vertex/validate.h) and the bound
 * framebuffers (framebuffer.h). */
#ifndef IL_STATE_CONTEXT_H
#define IL_STATE_CONTEXT_H

#include "core/glheaders.h"
#include "core/threads.h"
#include "state/framebuffer.h"
#include "state/names.h"
#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#define IL_MAX_LIGHTS 8
#define IL_MAX_MODELVIEW_DEPTH 32
#define IL_MAX_PROJECTION_DEPTH 32
#define IL_MAX_ATTRIB_DEPTH 16
#define IL_MAX_VIEWPORT_DIM 16384
#define IL_MAX_PIXEL_MAP 256        /* MAX_PIXEL_MAP_TABLE */
#define IL_PIXEL_MAP_COUNT 10       /* PIXEL_MAP_I_TO_I .. PIXEL_MAP_A_TO_A */
#define IL_MAX_TEXTURE_DEPTH 10
#define IL_MAX_CLIP_PLANES 8
#define IL_MAX_NAME_DEPTH 64
#define IL_MAX_LINE_WIDTH 64
#define IL_MAX_POINT_SIZE 64
#define IL_MAX_TEXTURE_UNITS 2
#define IL_MAX_TEXTURE_LEVELS 13    /* MAX_TEXTURE_SIZE 4096 */
#define IL_MAX_3D_TEXTURE_LEVELS 9  /* MAX_3D_TEXTURE_SIZE 256 */
#define IL_MAX_CUBE_LEVELS 12       /* MAX_CUBE_MAP_TEXTURE_SIZE 2048 */
#define IL_MAX_TEXTURE_SIZE 4096
#define IL_MAX_3D_TEXTURE_SIZE 256
#define IL_MAX_CUBE_MAP_SIZE 2048
#define IL_MAX_TEXTURE_LOD_BIAS 16.0f

/* A 4x4 matrix in GL's column-major order: m[col * 4 + row]. Kept in double
 * so that products of glRotate/glTranslate/... round once per product. */
typedef struct { double m[16]; } il_mat4;

enum { IL_FRONT = 0, IL_BACK = 1 };

struct il_light {                /* table 6.12 (lighting, per light) */
    float ambient[4];            /* LIGHT AMBIENT */
    float diffuse[4];            /* LIGHT DIFFUSE */
    float specular[4];           /* LIGHT SPECULAR */
    double position[4];          /* POSITION, eye coordinates */
    double spot_direction[3];    /* SPOT_DIRECTION, eye coordinates */
    float spot_exponent;         /* SPOT_EXPONENT */
    float spot_cutoff;           /* SPOT_CUTOFF */
    float attenuation[3];        /* CONSTANT_, LINEAR_, QUADRATIC_ATTENUATION */
    GLboolean enabled;           /* LIGHTi (table 6.13) */
};

struct il_material {             /* table 6.11 */
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float emission[4];
    float shininess;
    float color_indexes[3];      /* COLOR_INDEXES (a, d, s) */
};

struct il_lighting_group {       /* LIGHTING_BIT, tables 6.10-6.13 */
    GLboolean lighting;          /* LIGHTING */
    GLenum shade_model;          /* SHADE_MODEL */
    GLboolean color_material;    /* COLOR_MATERIAL */
    GLenum color_material_face;  /* COLOR_MATERIAL_FACE */
    GLenum color_material_mode;  /* COLOR_MATERIAL_PARAMETER */
    float model_ambient[4];      /* LIGHT_MODEL_AMBIENT */
    GLboolean local_viewer;      /* LIGHT_MODEL_LOCAL_VIEWER */
    GLboolean two_side;          /* LIGHT_MODEL_TWO_SIDE */
    GLenum color_control;        /* LIGHT_MODEL_COLOR_CONTROL */
    GLenum provoking_vertex;     /* PROVOKING_VERTEX (EXT/ARB_provoking_vertex) */
    struct il_material material[2]; /* front, back */
    struct il_light light[IL_MAX_LIGHTS];
};

struct il_current_group {        /* CURRENT_BIT, table 6.5 */
    float color[4];              /* CURRENT_COLOR */
    float secondary_color[4];    /* CURRENT_SECONDARY_COLOR */
    float normal[3];             /* CURRENT_NORMAL */
    float raster_position[4];    /* CURRENT_RASTER_POSITION (window x, y, z, clip w) */
    float raster_distance;       /* CURRENT_RASTER_DISTANCE */
    float raster_color[4];       /* CURRENT_RASTER_COLOR */
    float raster_secondary[4];   /* CURRENT_RASTER_SECONDARY_COLOR */
    GLboolean raster_valid;      /* CURRENT_RASTER_POSITION_VALID */
    float texcoord[IL_MAX_TEXTURE_UNITS][4];        /* CURRENT_TEXTURE_COORDS, per unit */
    float raster_texcoord[IL_MAX_TEXTURE_UNITS][4]; /* CURRENT_RASTER_TEXTURE_COORDS */
    GLboolean edge_flag;         /* EDGE_FLAG */
    float index;                 /* CURRENT_INDEX: state only, in RGBA mode */
    float fog_coord;             /* CURRENT_FOG_COORD (GL 1.4) */
};

struct il_transform_group {      /* TRANSFORM_BIT, table 6.7 */
    GLenum matrix_mode;          /* MATRIX_MODE */
    GLboolean normalize;         /* NORMALIZE */
    GLboolean rescale_normal;    /* RESCALE_NORMAL */
    double clip_plane[IL_MAX_CLIP_PLANES][4]; /* CLIP_PLANEi, eye coordinates */
    GLboolean clip_enabled[IL_MAX_CLIP_PLANES];
    GLenum clip_origin;          /* CLIP_ORIGIN (ARB_clip_control): LOWER_LEFT, UPPER_LEFT */
    GLenum clip_depth_mode;      /* CLIP_DEPTH_MODE: NEGATIVE_ONE_TO_ONE, ZERO_TO_ONE */
};

struct il_polygon_group {        /* POLYGON_BIT, table 6.14 */
    GLboolean cull;              /* CULL_FACE */
    GLenum cull_mode;            /* CULL_FACE_MODE */
    GLenum front_face;           /* FRONT_FACE */
    GLenum mode[2];              /* POLYGON_MODE, front and back */
    float offset_factor;         /* POLYGON_OFFSET_FACTOR */
    float offset_units;          /* POLYGON_OFFSET_UNITS */
    GLboolean offset_point, offset_line, offset_fill; /* POLYGON_OFFSET_{POINT,LINE,FILL} */
    GLboolean stipple;           /* POLYGON_STIPPLE */
    GLboolean smooth;            /* POLYGON_SMOOTH: no coverage is computed (README) */
};

struct il_stipple_group {        /* POLYGON_STIPPLE_BIT, table 6.14 */
    GLubyte pattern[128];        /* 32 rows of 4 bytes, bottom row first, MSB = x 0 */
};

struct il_line_group {           /* LINE_BIT, table 6.13 */
    float width;                 /* LINE_WIDTH */
    GLboolean stipple;           /* LINE_STIPPLE */
    GLushort stipple_pattern;    /* LINE_STIPPLE_PATTERN */
    GLint stipple_repeat;        /* LINE_STIPPLE_REPEAT */
    GLboolean smooth;            /* LINE_SMOOTH: no coverage is computed (README) */
};

struct il_point_group {          /* POINT_BIT, table 6.12 */
    float size;                  /* POINT_SIZE */
    GLboolean smooth;            /* POINT_SMOOTH: no coverage is computed (README) */
    float size_min, size_max;    /* POINT_SIZE_MIN, POINT_SIZE_MAX (GL 1.4) */
    float fade_threshold;        /* POINT_FADE_THRESHOLD_SIZE */
    float attenuation[3];        /* POINT_DISTANCE_ATTENUATION */
};

struct il_depth_group {          /* DEPTH_BUFFER_BIT, table 6.21 */
    GLboolean test;              /* DEPTH_TEST */
    GLenum func;                 /* DEPTH_FUNC */
    GLboolean mask;              /* DEPTH_WRITEMASK */
};

struct il_color_buffer_group {   /* COLOR_BUFFER_BIT, tables 6.20-6.22 */
    GLboolean mask[4];           /* COLOR_WRITEMASK */
    GLenum draw_buffer;          /* DRAW_BUFFER */
    GLboolean alpha_test;        /* ALPHA_TEST */
    GLenum alpha_func;           /* ALPHA_TEST_FUNC */
    float alpha_ref;             /* ALPHA_TEST_REF, in [0, 1] */
    GLboolean blend;             /* BLEND */
    GLenum blend_src_rgb, blend_dst_rgb, blend_src_alpha, blend_dst_alpha;
    GLenum blend_equation;       /* BLEND_EQUATION_RGB (BLEND_EQUATION) */
    GLenum blend_equation_alpha; /* BLEND_EQUATION_ALPHA (EXT_blend_equation_separate) */
    float blend_color[4];        /* BLEND_COLOR, in [0, 1] */
    GLboolean logic_op;          /* COLOR_LOGIC_OP */
    GLboolean index_logic_op;    /* INDEX_LOGIC_OP: no effect in RGBA mode */
    GLenum logic_opcode;         /* LOGIC_OP_MODE */
    GLboolean dither;            /* DITHER */
    GLuint index_mask;           /* INDEX_WRITEMASK: state only, in RGBA mode */
    float clear_index;           /* INDEX_CLEAR_VALUE: state only */
};

struct il_stencil_group {        /* STENCIL_BUFFER_BIT, table 6.21 */
    GLboolean test;              /* STENCIL_TEST */
    GLenum func;                 /* STENCIL_FUNC */
    GLint ref;                   /* STENCIL_REF, clamped when used */
    GLuint value_mask;           /* STENCIL_VALUE_MASK */
    GLenum fail, zfail, zpass;   /* STENCIL_FAIL, _PASS_DEPTH_FAIL, _PASS_DEPTH_PASS */
    GLuint writemask;            /* STENCIL_WRITEMASK */
};

struct il_fog_group {            /* FOG_BIT, table 6.9 */
    GLboolean color_sum;         /* COLOR_SUM */
    GLboolean enabled;           /* FOG */
    GLenum mode;                 /* FOG_MODE */
    float density, start, end;   /* FOG_DENSITY, FOG_START, FOG_END */
    float index;                 /* FOG_INDEX: state only, in RGBA mode */
    float color[4];              /* FOG_COLOR, in [0, 1] */
    GLenum coord_src;            /* FOG_COORD_SRC (GL 1.4) */
};

/* Texture targets, in the order 3.8.15 gives them precedence (the last
 * enabled one wins). */
enum { IL_TEX_1D, IL_TEX_2D, IL_TEX_3D, IL_TEX_CUBE, IL_TEX_TARGETS };

/* A texture object's parameters (table 6.23). */
struct il_texparams {
    GLenum min_filter, mag_filter;   /* TEXTURE_MIN_FILTER, TEXTURE_MAG_FILTER */
    GLenum wrap[3];                  /* TEXTURE_WRAP_S, _T, _R */
    float border_color[4];           /* TEXTURE_BORDER_COLOR, in [0, 1] */
    float min_lod, max_lod;          /* TEXTURE_MIN_LOD, TEXTURE_MAX_LOD */
    GLint base_level, max_level;     /* TEXTURE_BASE_LEVEL, TEXTURE_MAX_LEVEL */
    float priority;                  /* TEXTURE_PRIORITY, in [0, 1] */
    float lod_bias;                  /* TEXTURE_LOD_BIAS (GL 1.4) */
    GLboolean generate_mipmap;       /* GENERATE_MIPMAP (GL 1.4) */
    GLenum depth_mode;               /* DEPTH_TEXTURE_MODE (GL 1.4) */
    GLenum compare_mode, compare_func; /* TEXTURE_COMPARE_MODE, _FUNC (GL 1.4) */
};

struct il_texunit {              /* one texture unit: tables 6.22-6.26 */
    GLboolean enabled[IL_TEX_TARGETS];   /* TEXTURE_1D .. TEXTURE_CUBE_MAP (ENABLE_BIT) */
    GLuint binding[IL_TEX_TARGETS];      /* TEXTURE_BINDING_1D .. _CUBE_MAP */
    /* the bound objects' parameters: glPushAttrib(TEXTURE_BIT) fills them
     * in, glPopAttrib gives them back to the objects then bound */
    struct il_texparams saved[IL_TEX_TARGETS];
    /* table 6.26, the texture environment */
    GLenum env_mode;                     /* TEXTURE_ENV_MODE */
    float env_color[4];                  /* TEXTURE_ENV_COLOR, in [0, 1] */
    GLenum combine_rgb, combine_alpha;   /* COMBINE_RGB, COMBINE_ALPHA */
    GLenum source_rgb[3], source_alpha[3];   /* SRCn_RGB, SRCn_ALPHA */
    GLenum operand_rgb[3], operand_alpha[3]; /* OPERANDn_RGB, OPERANDn_ALPHA */
    float rgb_scale, alpha_scale;        /* RGB_SCALE, ALPHA_SCALE */
    float lod_bias;                      /* TEXTURE_LOD_BIAS of TEXTURE_FILTER_CONTROL (GL 1.4) */
    /* table 6.25, texture coordinate generation (s, t, r, q) */
    GLboolean gen_enabled[4];            /* TEXTURE_GEN_x (ENABLE_BIT) */
    GLenum gen_mode[4];                  /* TEXTURE_GEN_MODE */
    double object_plane[4][4];           /* OBJECT_PLANE */
    double eye_plane[4][4];              /* EYE_PLANE, eye coordinates */
};

struct il_texture_group {        /* TEXTURE_BIT */
    GLuint active;               /* ACTIVE_TEXTURE - TEXTURE0 */
    struct il_texunit unit[IL_MAX_TEXTURE_UNITS];
};

struct il_multisample_group {   /* MULTISAMPLE_BIT, table 6.15: state only, there
                                  * are no multisample buffers */
    GLboolean multisample;       /* MULTISAMPLE */
    GLboolean alpha_to_coverage, alpha_to_one, coverage; /* SAMPLE_ALPHA_TO_COVERAGE, ... */
    float coverage_value;        /* SAMPLE_COVERAGE_VALUE */
    GLboolean coverage_invert;   /* SAMPLE_COVERAGE_INVERT */
};

struct il_list_group {           /* LIST_BIT, table 6.31 */
    GLuint base;                 /* LIST_BASE */
};

struct il_pixel_group {          /* PIXEL_MODE_BIT, table 6.18 */
    GLboolean map_color, map_stencil;        /* MAP_COLOR, MAP_STENCIL */
    GLint index_shift, index_offset;         /* INDEX_SHIFT, INDEX_OFFSET */
    float scale[4], bias[4];                 /* RED_SCALE .. ALPHA_BIAS */
    float depth_scale, depth_bias;           /* DEPTH_SCALE, DEPTH_BIAS */
    float zoom_x, zoom_y;                    /* ZOOM_X, ZOOM_Y */
    GLenum read_buffer;                      /* READ_BUFFER */
    /* table 6.19: the pixel maps, indexed from PIXEL_MAP_I_TO_I; colour
     * maps hold [0, 1], index maps indices */
    int map_size[IL_PIXEL_MAP_COUNT];
    float map[IL_PIXEL_MAP_COUNT][IL_MAX_PIXEL_MAP];
};

struct il_hint_group {           /* HINT_BIT, table 6.32 */
    GLenum perspective, point, line, polygon, fog, mipmap, compression;
};

#define IL_MAX_EVAL_ORDER 30
struct il_map {                  /* one evaluator map (5.1, table 6.25) */
    int uorder, vorder;
    double u1, u2, v1, v2;
    double *points;              /* uorder * vorder * k values, owned */
};
enum { IL_MAP_VERTEX3, IL_MAP_VERTEX4, IL_MAP_INDEX, IL_MAP_COLOR4, IL_MAP_NORMAL,
       IL_MAP_TEX1, IL_MAP_TEX2, IL_MAP_TEX3, IL_MAP_TEX4, IL_MAP_COUNT };

struct il_eval_group {           /* EVAL_BIT, table 6.25 */
    GLboolean map1[IL_MAP_COUNT], map2[IL_MAP_COUNT]; /* MAP1_x, MAP2_x enables */
    GLboolean auto_normal;       /* AUTO_NORMAL */
    int grid1_n; double grid1_u1, grid1_u2;           /* MAP1_GRID_DOMAIN, _SEGMENTS */
    int grid2_un, grid2_vn; double grid2_u1, grid2_u2, grid2_v1, grid2_v2;
};

struct il_viewport_group {       /* VIEWPORT_BIT, table 6.7 */
    GLint x, y;                  /* VIEWPORT */
    GLsizei width, height;
    double near_val, far_val;    /* DEPTH_RANGE, clamped to [0,1] */
};

struct il_scissor_group {        /* SCISSOR_BIT, table 6.20 */
    GLboolean enabled;           /* SCISSOR_TEST */
    GLint x, y;                  /* SCISSOR_BOX */
    GLsizei width, height;
};

struct il_clear_values {         /* tables 6.21 (COLOR_BUFFER_BIT), 6.22, 6.23 */
    float color[4];              /* COLOR_CLEAR_VALUE, COLOR_BUFFER_BIT */
    double depth;                /* DEPTH_CLEAR_VALUE, DEPTH_BUFFER_BIT */
    GLint stencil;               /* STENCIL_CLEAR_VALUE, STENCIL_BUFFER_BIT */
    float accum[4];              /* ACCUM_CLEAR_VALUE, ACCUM_BUFFER_BIT, in [-1, 1] */
};

struct il_state {
    struct il_current_group current;
    struct il_lighting_group lighting;
    struct il_transform_group transform;
    struct il_viewport_group viewport;
    struct il_scissor_group scissor;
    struct il_clear_values clear;
    struct il_polygon_group polygon;
    struct il_stipple_group stipple;
    struct il_line_group line;
    struct il_point_group point;
    struct il_depth_group depth;
    struct il_color_buffer_group color;
    struct il_stencil_group stencil;
    struct il_fog_group fog;
    struct il_texture_group texture;
    struct il_multisample_group multisample;
    struct il_list_group list;
    struct il_pixel_group pixel;
    struct il_hint_group hint;
    struct il_eval_group eval;
};

/* Pixel storage modes (table 6.17, client state). */
struct il_pixel_store {
    GLboolean swap_bytes, lsb_first;
    GLint row_length, image_height, skip_rows, skip_pixels, skip_images, alignment;
};

struct il_buffer; /* a buffer object (api/buffer.h) */

/* A client vertex array (2.8, table 6.6). */
struct il_array {
    GLboolean enabled;           /* *_ARRAY */
    GLint size;                  /* *_ARRAY_SIZE */
    GLenum type;                 /* *_ARRAY_TYPE */
    GLsizei stride;              /* *_ARRAY_STRIDE, as given (0: packed) */
    GLsizei count;               /* *_ARRAY_COUNT_EXT */
    const void *pointer;         /* *_ARRAY_POINTER: with a buffer, an offset into it */
    struct il_buffer *buffer;    /* *_ARRAY_BUFFER_BINDING (GL 1.5 table 6.8), a reference; NULL: 0 */
    const void *addr;            /* where a draw reads it: pointer, or in the buffer (api/arrays.c) */
};

enum { IL_ARRAY_VERTEX, IL_ARRAY_NORMAL, IL_ARRAY_COLOR, IL_ARRAY_SECONDARY, IL_ARRAY_INDEX,
       IL_ARRAY_TEXCOORD, /* one per texture unit, from here */
       IL_ARRAY_FOGCOORD = IL_ARRAY_TEXCOORD + IL_MAX_TEXTURE_UNITS, IL_ARRAY_EDGEFLAG, IL_ARRAY_COUNT };

/* Client state: glPushClientAttrib's two groups. */
struct il_client_state {
    struct il_pixel_store pack, unpack;         /* CLIENT_PIXEL_STORE_BIT */
    struct il_array array[IL_ARRAY_COUNT];      /* CLIENT_VERTEX_ARRAY_BIT */
    GLuint active_texture;                      /* CLIENT_ACTIVE_TEXTURE - TEXTURE0 */
    struct il_buffer *array_buffer;             /* ARRAY_BUFFER_BINDING (GL 1.5 table 6.8), a reference */
    struct il_buffer *element_buffer;           /* ELEMENT_ARRAY_BUFFER_BINDING, a reference; NULL: 0 */
};

#define IL_MAX_CLIENT_ATTRIB_DEPTH 16

/* New-state bits (ctx->new_state). A setter's store function sets the bits
 * of what it changed; validate_draw (vertex/validate.h), at the start of
 * every draw, rebuilds the derived state they name and clears them. Each
 * bit names the state it covers and, after "->", what is derived from it. */
enum {
    /* LIGHTING_BIT: the lights, the materials, the light model, the
     * LIGHTi and COLOR_MATERIAL enables -> ctx->derived's lights and faces
     * (derive.c). The one bit set inside glBegin/glEnd (glMaterial, glColor
     * under COLOR_MATERIAL): the vertices given before are lit first */
    IL_NEW_LIGHTING = 1u << 0,
    /* the top of the modelview stack -> ctx->derived's normal matrix */
    IL_NEW_MODELVIEW = 1u << 1,
    /* the texture targets' enables (TEXTURE_BIT, ENABLE_BIT) -> which
     * units texture (texactive, texturing; raster/texture.c) and
     * draw_reads. Bindings and the objects themselves set no bit: see
     * validate_draw */
    IL_NEW_TEXTURE = 1u << 2,
    /* FOG and COLOR_SUM (FOG_BIT, ENABLE_BIT) -> sink_reads */
    IL_NEW_FOG = 1u << 3,
    /* POLYGON_MODE (POLYGON_BIT) -> sink_reads */
    IL_NEW_POLYGON = 1u << 4,
    /* glRenderMode's mode and sink, the inspector on or off -> draw_reads,
     * sink_reads */
    IL_NEW_RENDER_MODE = 1u << 5,
    /* what the rasterizer reads (raster_state_init) may have changed while
     * triangles are queued: a command that changes it draws the queue
     * first (IL_OUTSIDE_BEGIN_END), except the vertex-stage ones
     * (IL_OUTSIDE_BEGIN_END_VERTEX_STAGE), a change of the draw planes
     * (framebuffer_select, also called by the window systems) and of the
     * units that texture (validate_draw) -> the queue is compared with the
     * state now, and drawn first if it was made under another */
    IL_NEW_RASTER = 1u << 6,
    /* the LIGHTING enable and LIGHT_MODEL_COLOR_CONTROL (LIGHTING_BIT):
     * whether vertices are lit, and with a secondary colour ->
     * draw_reads, sink_reads */
    IL_NEW_LIGHTING_MODE = 1u << 7,
    IL_NEW_ALL = 0xffffffffu
};

/* Lighting state precomputed for one face (2.14.1): everything that is
 * constant across a batch. Kept in double; see vertex/light.c. */
struct il_face_terms {
    double scene[4];             /* e_cm + a_cm * a_cs, alpha = d_cm alpha */
    double ambient[IL_MAX_LIGHTS][3];   /* a_cm * a_cli */
    double diffuse[IL_MAX_LIGHTS][3];   /* d_cm * d_cli */
    double specular[IL_MAX_LIGHTS][3];  /* s_cm * s_cli */
    double shininess;
};

struct il_light_terms {          /* one enabled light */
    double position[4];          /* eye space; xyz/w for positional lights */
    double direction[3];         /* unit VP for a directional light */
    double half_infinite[3];     /* unit(VP + (0,0,1)) for directional + infinite viewer */
    double spot_direction[3];    /* unit spot direction */
    double spot_exponent;
    double spot_cos_cutoff;
    double attenuation[3];
    unsigned char positional, spot, attenuated;
};

struct il_derived {
    unsigned nlights;            /* enabled lights, in index order */
    unsigned char light_index[IL_MAX_LIGHTS];
    struct il_light_terms light[IL_MAX_LIGHTS];
    struct il_face_terms face[2];
    unsigned char two_side, local_viewer, separate_specular;
    double normal_matrix[9];     /* upper-left 3x3 of M^-1, row-major; n' = n M^-1 */
    double rescale;              /* 2.11.3 rescale factor */
};

/* One image of a texture (3.8.1): texels as RGBA8 after table 3.15's
 * expansion (luminance in R, G and B, a missing alpha 1), border
 * included, rows bottom first, images (3D) one after another. */
struct il_teximage {
    int width, height, depth;    /* with the border */
    int border;                  /* 0 or 1 */
    GLenum internal_format;      /* TEXTURE_INTERNAL_FORMAT, as the program gave it */
    GLenum base;                 /* its base internal format (table 3.16) */
    uint8_t *texels;             /* owned; NULL for proxies and empty images */
    /* base DEPTH_STENCIL (EXT_packed_depth_stencil): texels hold the depth
     * as a 24-bit unsigned value in a uint32_t word (the layout of a 24-bit
     * depth plane), and this the stencil indices, one byte a texel, in the
     * same order (the layout of a stencil plane); owned, NULL otherwise */
    uint8_t *stencil;
};

/* A texture object (3.8.12). */
struct il_texobj {
    GLuint name;
    int target;                  /* IL_TEX_*, or -1 until first bound */
    struct il_named named;       /* the namespace's and every binding's references */
    struct il_texparams p;
    struct il_teximage image[6][IL_MAX_TEXTURE_LEVELS]; /* [cube face or 0][level] */
};

/* What a unit samples at the next draw (derived in texture_prepare). */
struct il_texactive {
    const struct il_texobj *tex; /* NULL: the unit is off */
    int target;
    int levels;                  /* usable levels from base_level */
    float unit_bias;             /* the unit's TEXTURE_LOD_BIAS */
};

/* Debug output (GL_KHR_debug; GL 4.6 compatibility, chapter 20). None of it
 * is in an attribute group (the "-" of KHR_debug's state table 6.55), so
 * it lives beside struct il_state, not in it: glPushAttrib, glXCopyContext
 * and sharing leave it alone. state/debug.c generates the messages,
 * api/debug.c has the commands. The limits are Mesa's, except the log,
 * which is 16 long where Mesa keeps 10. */
#define IL_MAX_DEBUG_MESSAGE_LENGTH 4096    /* MAX_DEBUG_MESSAGE_LENGTH, NUL included */
#define IL_MAX_DEBUG_LOGGED_MESSAGES 16     /* MAX_DEBUG_LOGGED_MESSAGES */
#define IL_MAX_DEBUG_GROUP_STACK_DEPTH 64   /* MAX_DEBUG_GROUP_STACK_DEPTH, the default group included */
#define IL_MAX_LABEL_LENGTH 256             /* MAX_LABEL_LENGTH, NUL included */
/* The message namespaces (20.1): 6 sources x 9 types, each indexed from 0
 * in the order of tables 20.1 and 20.2; 4 severities (table 20.3), one bit
 * each in a namespace's mask. */
enum { IL_DEBUG_SOURCES = 6, IL_DEBUG_TYPES = 9, IL_DEBUG_SEVERITIES = 4,
       IL_DEBUG_ALL_SEVERITIES = (1 << IL_DEBUG_SEVERITIES) - 1 };

/* A message whose enabled state DebugMessageControl set by its id: the
 * severities it is enabled at (all or none), whatever its namespace's
 * mask says. */
struct il_debug_id {
    uint16_t ns;                 /* source * IL_DEBUG_TYPES + type */
    uint8_t mask;
    GLuint id;
};

/* One debug group's volume control (20.4). Each message's enabled state is
 * kept per message, as 20.4 says, but compactly: a message is enabled at
 * its severity when its (namespace, id) has an entry in ids and that
 * entry's mask has the severity's bit, or, with no entry, when its
 * namespace's mask has it. */
struct il_debug_control {
    uint8_t mask[IL_DEBUG_SOURCES * IL_DEBUG_TYPES];
    struct il_debug_id *ids;     /* sorted by (ns, id); owned */
    size_t n, cap;
};

struct il_debug_group {          /* a debug group (20.6) */
    GLenum source;               /* of its PushDebugGroup, for the pop's message */
    GLuint id;
    char *message;               /* owned, NUL-terminated; NULL in the default group */
    GLsizei length;              /* without the NUL */
    struct il_debug_control control;
};

struct il_debug_message {        /* a message in the log (20.3) */
    GLenum source, type, severity;
    GLuint id;
    GLsizei length;              /* with the NUL, as GetDebugMessageLog reports it */
    char *text;                  /* owned */
};

struct il_debug {                /* KHR_debug table 6.55, Debug Output */
    GLboolean output;            /* DEBUG_OUTPUT: FALSE, ilumina makes no debug contexts */
    GLboolean synchronous;       /* DEBUG_OUTPUT_SYNCHRONOUS: stored; output is always
                                  * synchronous (20.8), on the calling thread */
    GLDEBUGPROC callback;        /* DEBUG_CALLBACK_FUNCTION */
    const void *user_param;      /* DEBUG_CALLBACK_USER_PARAM */
    struct il_debug_message log[IL_MAX_DEBUG_LOGGED_MESSAGES]; /* a ring, from log_first */
    int log_first, log_count;    /* DEBUG_LOGGED_MESSAGES; DEBUG_NEXT_LOGGED_MESSAGE_LENGTH is
                                  * log[log_first].length */
    struct il_debug_group group[IL_MAX_DEBUG_GROUP_STACK_DEPTH]; /* [0]: the default group */
    int depth;                   /* DEBUG_GROUP_STACK_DEPTH, 1 .. max; group[depth - 1] is active */
    int delivering;              /* a callback is running: messages it causes are dropped */
};

struct il_attrib_entry {
    GLbitfield mask;
    struct il_state saved;
};

struct il_batch;
struct il_sink;
struct il_tri_queue;
struct il_explain;
struct il_list;
struct il_query;
struct il_renderbuffer;
struct il_context;

/* What the window system (platform/) does when GL asks: OSMesa has nothing
 * to do, GLX shows single-buffered pixels on glFlush and looks at the
 * window's size when the program sets a viewport (the usual reply to a
 * resize). NULL members do nothing. */
struct il_winsys {
    void (*flush)(struct il_context *ctx, int finish);
    void (*viewport)(struct il_context *ctx);
};

struct il_context {
    struct il_state s;

    il_mat4 modelview[IL_MAX_MODELVIEW_DEPTH];
    il_mat4 projection[IL_MAX_PROJECTION_DEPTH];
    int modelview_depth, projection_depth;   /* 1 .. max */

    struct il_attrib_entry attrib[IL_MAX_ATTRIB_DEPTH];
    int attrib_depth;

    il_mat4 texture[IL_MAX_TEXTURE_UNITS][IL_MAX_TEXTURE_DEPTH];
    int texture_depth[IL_MAX_TEXTURE_UNITS];

    struct il_share_group *share;            /* the namespaces of lists and objects (shared) */
    struct il_texobj *bound[IL_MAX_TEXTURE_UNITS][IL_TEX_TARGETS]; /* never NULL */
    struct il_texobj default_texture[IL_TEX_TARGETS];              /* the objects named 0 */
    struct il_texobj proxy[IL_TEX_TARGETS];                        /* PROXY_TEXTURE_* (no texels) */
    struct il_texactive texactive[IL_MAX_TEXTURE_UNITS];
    int texturing;                           /* some unit is on (texture_prepare) */
    int texture_enabled;                     /* some unit has a target enabled (texture_prepare) */

    struct il_client_state client;
    struct { GLbitfield mask; struct il_client_state saved; } client_attrib[IL_MAX_CLIENT_ATTRIB_DEPTH];
    int client_attrib_depth;

    GLenum error;                            /* the first error since glGetError */
    struct il_debug debug;                   /* debug output (above; state/debug.h) */
    GLboolean in_begin;                      /* between glBegin and glEnd */
    GLenum begin_mode;
    struct il_batch *batch;                  /* the vertices of this glBegin/glEnd */
    uint32_t *element_buf;                   /* glDrawElements' indices, rebased (api/arrays.c) */
    size_t element_cap;
    struct il_tri_queue *tris;               /* triangles waiting for raster_flush (raster/) */
    struct il_tri_queue *tris_spare;         /* the other queue, drawn by the pool when tris_async */
    int tris_async;
    int tris_pending;                        /* triangles queued or being drawn: raster_flush first */
    /* Occlusion queries (4.1.7, api/query.c): the context's own query
     * objects (ARB_occlusion_query: they are not shared), the active
     * SAMPLES_PASSED query (NULL: none), and while one is active the
     * samples-passed count: each thread that rasterizes adds to its own
     * counter (the rows' thread index; 0 for a draw on one thread), 64
     * bytes from the next, and glEndQuery sums them once the queued
     * triangles are drawn. */
    struct il_names *queries;
    struct il_query *occlusion;
    struct { uint64_t n, pad[7]; } samples[IL_MAX_THREADS];
    struct il_explain *explain;              /* the inspector's pixel, or NULL (explain/) */
    uint32_t explain_tag;                    /* the primitive going to the sink, when a candidate */
    GLboolean whole_primitive;               /* inside glRect, glDrawArrays, glDrawElements */

    unsigned line_stipple_counter;           /* 3.4.2, reset at each new line */

    struct il_map map1[IL_MAP_COUNT], map2[IL_MAP_COUNT]; /* evaluator maps (not attribute state) */

    struct il_list *list_new;                /* the list being compiled */
    GLuint list_new_name;
    GLboolean list_compiling;                /* between glNewList and glEndList */
    GLenum list_mode;                        /* GL_COMPILE or GL_COMPILE_AND_EXECUTE */
    int list_replaying;                      /* depth of glCallList being executed */

    GLenum render_mode;                      /* RENDER_MODE */
    const struct il_sink *sink;              /* its sink (api/feedback.c), NULL: the rasterizer's */
    struct il_feedback {                     /* glFeedbackBuffer, 5.3 */
        GLfloat *buffer;
        GLsizei size;
        GLenum type;
        GLsizei count;                       /* values written, or would have been */
        GLboolean overflow;
    } feedback;
    struct il_select {                       /* glSelectBuffer, 5.2 */
        GLuint *buffer;
        GLsizei size;
        GLsizei count;                       /* values written */
        GLint hits;
        GLboolean overflow, hit;
        double zmin, zmax;
        GLuint names[IL_MAX_NAME_DEPTH];
        int depth;
    } select;

    /* Derived state (validate_draw, vertex/validate.h): the bits of what
     * changed since the last draw, and what is derived from the state */
    unsigned new_state;                      /* IL_NEW_* */
    struct il_derived derived;               /* lighting (derive.c) */
    unsigned draw_reads;                     /* what a draw stores of a vertex (batch_reads, vertex/batch.h) */
    unsigned sink_reads;                     /* what the sink reads of one (il_sink.reads, vertex/pipeline.h) */

    /* Framebuffers (state/framebuffer.h): framebuffer 0, whose planes the
     * platform layer provides; the bound draw and read framebuffers; and
     * the planes selected from them, which everything that touches pixels
     * reads (framebuffer_select keeps them). */
    struct il_framebuffer winsys_fb;
    struct il_framebuffer *draw_fb, *read_fb; /* an object's binding holds a reference (api/fbo.c) */
    struct il_renderbuffer *renderbuffer;    /* RENDERBUFFER_BINDING's object, or NULL (a reference) */
    struct il_planes draw_planes, read_planes;
    GLboolean ever_current;                  /* viewport/scissor set on first bind */
    GLboolean doublebuffer;                  /* GL_DOUBLEBUFFER */
    const struct il_winsys *winsys;          /* NULL: nothing to do */
    /* which thread may use it: IL_FREE, or current on one (IL_BOUND), and
     * destroyed meanwhile by another (IL_DOOMED: its thread frees it
     * with free_later when it lets it go) */
    atomic_int binding;
    void (*free_later)(struct il_context *ctx);
    /* draws the triangles queued (raster_flush): il_set_current lets a
     * context go with them drawn (set by platform/glcontext.c) */
    void (*draw_queued)(struct il_context *ctx);
};
enum { IL_FREE, IL_BOUND, IL_DOOMED };

/* The calling thread's current context, or NULL. */
struct il_context *il_current(void);
/* A context is current on one thread at a time. il_claim holds ctx for
 * the calling thread: 1 if it was free or is already the thread's, 0 if
 * another thread has it (OSMesa and GLX then fail, before they change
 * anything of it). il_unclaim gives back a claim that did not lead to
 * il_set_current. */
int il_claim(struct il_context *ctx);
void il_unclaim(struct il_context *ctx);
/* ctx (claimed, or NULL) becomes the thread's current context. The one the
 * thread had is let go: its queued triangles drawn, and, if another thread
 * destroyed it meanwhile, freed. */
void il_set_current(struct il_context *ctx);
/* Destroying a context: 1 if the caller may free it now (it was free, or
 * the caller's, which it let go); 0 if it is current on another thread,
 * which will free it (free_later) when it lets it go. */
int il_release_for_destroy(struct il_context *ctx, void (*free_later)(struct il_context *ctx));

void il_error(struct il_context *ctx, GLenum error); /* keeps the first */

/* defaults.c */
void state_init_defaults(struct il_state *s);
void texparams_defaults(struct il_texparams *p); /* a new texture object's (table 6.23) */
void context_init(struct il_context *ctx);

/* derive.c: rebuilds what IL_NEW_LIGHTING and IL_NEW_MODELVIEW name (of
 * those set) and clears them; validate_draw calls it. */
void derive_update(struct il_context *ctx);
/* One face's terms for material m under the lights of d (derive_update's own). */
void derive_face_terms(const struct il_lighting_group *lg, const struct il_derived *d,
                       const struct il_material *m, struct il_face_terms *f);

static inline il_mat4 *il_top_modelview(struct il_context *ctx)
{ return &ctx->modelview[ctx->modelview_depth - 1]; }
static inline il_mat4 *il_top_projection(struct il_context *ctx)
{ return &ctx->projection[ctx->projection_depth - 1]; }
static inline il_mat4 *il_unit_texture(struct il_context *ctx, unsigned u)
{ return &ctx->texture[u][ctx->texture_depth[u] - 1]; }
static inline il_mat4 *il_top_texture(struct il_context *ctx)
{ return il_unit_texture(ctx, ctx->s.texture.active); }

/* Entry-point prologues. GET_CONTEXT returns when no context is current;
 * OUTSIDE_BEGIN_END records INVALID_OPERATION between glBegin and glEnd. */
#define IL_GET_CONTEXT(ret) \
    struct il_context *ctx = il_current(); \
    if (!ctx) return ret

/* Triangles queued (or being drawn, raster.h) are drawn before any
 * command that is not allowed inside glBegin/glEnd runs: every such
 * command may change what they would draw or read what they draw (the
 * state, the buffers, glFinish), so they land as if drawn at once. */
void raster_flush(struct il_context *ctx);
#define IL_OUTSIDE_BEGIN_END(ret) \
    do { \
        if (ctx->in_begin) { il_error(ctx, GL_INVALID_OPERATION); return ret; } \
        if (ctx->tris_pending) raster_flush(ctx); \
    } while (0)
/* The same for a command whose effect is all in the vertex stage, before
 * triangles are queued (the matrices, the lights, the shading model,
 * facing, culling and polygon modes, clip planes): queued triangles need
 * not be drawn first. Such a command's row in src/entry/commands.txt has
 * the vertex flag, which a display list's replay follows. It sets
 * IL_NEW_RASTER, so that the next draw compares the queue's state with the
 * state now (none of these commands changes what the rasterizer reads
 * today; one that did would still leave no queue drawn with stale state). */
#define IL_OUTSIDE_BEGIN_END_VERTEX_STAGE(ret) \
    do { \
        if (ctx->in_begin) { il_error(ctx, GL_INVALID_OPERATION); return ret; } \
        ctx->new_state |= IL_NEW_RASTER; \
    } while (0)

#endif
