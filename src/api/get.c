/* get.c: glGet{Boolean,Integer,Float,Double}v, glGetString, glGetLight,
 * glGetMaterial (6.1).
 *
 * One function, state_values, knows every queryable value: it produces
 * doubles and says what kind they are. The four glGet*v entry points only
 * convert, by the rules of 6.1.2. */
#include "api/api.h"
#include "api/buffer.h"
#include "api/fbo.h"
#include "api/version.h"

#include "ilumina/ilumina.h"
#include "raster/framebuffer.h"

#include <string.h>

enum kind {
    K_BOOL, K_INT, K_ENUM, K_FLOAT,
    K_NORM   /* colours, normals, depth values: mapped linearly by GetIntegerv */
};

static int put4f(double *v, const float *f, int n)
{
    for (int k = 0; k < n; k++)
        v[k] = f[k];
    return n;
}

static int put_matrix(double *v, const il_mat4 *m, int transpose)
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            v[transpose ? r * 4 + c : c * 4 + r] = m->m[c * 4 + r];
    return 16;
}

static void channel_bits(const struct il_planes *fb, int bits[4])
{
    fb_channel_bits(fb->format, bits); /* 8, 5/6/5, 16, or 32 for a float component */
}

/* The values of pname (up to 16) and their kind; 0 if pname is unknown. */
/* Table 6.6 (and GL 1.5's 6.8): the state of client array `which` for a
 * *_SIZE, *_TYPE, ..., *_BUFFER_BINDING query, or 0. */
static int array_values(const struct il_context *ctx, GLenum pname, double *v, enum kind *kind)
{
    static const struct { GLenum size, type, stride, count, binding; int which; } q[] = {
        { GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_COUNT_EXT, GL_VERTEX_ARRAY_BUFFER_BINDING, IL_ARRAY_VERTEX },
        { 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_COUNT_EXT, GL_NORMAL_ARRAY_BUFFER_BINDING, IL_ARRAY_NORMAL },
        { GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_COUNT_EXT, GL_COLOR_ARRAY_BUFFER_BINDING, IL_ARRAY_COLOR },
        { GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY_STRIDE, 0, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, IL_ARRAY_SECONDARY },
        { 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_INDEX_ARRAY_COUNT_EXT, GL_INDEX_ARRAY_BUFFER_BINDING, IL_ARRAY_INDEX },
        { GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_COUNT_EXT, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, -1 },
        { 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_COUNT_EXT, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, IL_ARRAY_EDGEFLAG },
        { 0, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE, 0, GL_FOG_COORD_ARRAY_BUFFER_BINDING, IL_ARRAY_FOGCOORD },
    };
    for (unsigned i = 0; i < sizeof q / sizeof q[0]; i++) {
        int w = q[i].which < 0 ? IL_ARRAY_TEXCOORD + (int)ctx->client.active_texture : q[i].which;
        const struct il_array *a = &ctx->client.array[w];
        if (!pname)
            break;
        if (pname == q[i].size) { *kind = K_INT; v[0] = a->size; return 1; }
        if (pname == q[i].type) { *kind = K_ENUM; v[0] = a->type; return 1; }
        if (pname == q[i].stride) { *kind = K_INT; v[0] = a->stride; return 1; }
        if (pname == q[i].count) { *kind = K_INT; v[0] = a->count; return 1; }
        if (pname == q[i].binding) { *kind = K_INT; v[0] = buffer_name(a->buffer); return 1; }
    }
    /* GL 1.5 table 6.8 */
    if (pname == GL_ARRAY_BUFFER_BINDING || pname == GL_ELEMENT_ARRAY_BUFFER_BINDING) {
        *kind = K_INT;
        v[0] = buffer_name(pname == GL_ARRAY_BUFFER_BINDING ? ctx->client.array_buffer : ctx->client.element_buffer);
        return 1;
    }
    int enabled = client_array_enabled(ctx, pname);
    if (enabled >= 0) {
        *kind = K_BOOL;
        v[0] = enabled;
        return 1;
    }
    return 0;
}

static int state_values(struct il_context *ctx, GLenum pname, double *v, enum kind *kind)
{
    const struct il_state *s = &ctx->s;
    GLboolean *flag = enable_flag(&ctx->s, pname);
    if (flag) {
        *kind = K_BOOL;
        v[0] = *flag;
        return 1;
    }
    int n = array_values(ctx, pname, v, kind);
    if (n)
        return n;
    int bits[4];
    *kind = K_NORM;
    switch (pname) {
    /* table 6.5, current values */
    case GL_CURRENT_COLOR: return put4f(v, s->current.color, 4);
    case GL_CURRENT_SECONDARY_COLOR: return put4f(v, s->current.secondary_color, 4);
    case GL_CURRENT_NORMAL: return put4f(v, s->current.normal, 3);
    case GL_CURRENT_RASTER_COLOR: return put4f(v, s->current.raster_color, 4);
    case GL_CURRENT_RASTER_SECONDARY_COLOR: return put4f(v, s->current.raster_secondary, 4);
    /* tables 6.10, 6.11 */
    case GL_LIGHT_MODEL_AMBIENT: return put4f(v, s->lighting.model_ambient, 4);
    /* table 6.7 */
    case GL_DEPTH_RANGE: v[0] = s->viewport.near_val; v[1] = s->viewport.far_val; return 2;
    /* tables 6.21-6.23 */
    case GL_COLOR_CLEAR_VALUE: return put4f(v, s->clear.color, 4);
    case GL_DEPTH_CLEAR_VALUE: v[0] = s->clear.depth; return 1;
    case GL_ACCUM_CLEAR_VALUE: return put4f(v, s->clear.accum, 4);
    case GL_FOG_COLOR: return put4f(v, s->fog.color, 4);
    /* table 6.20 */
    case GL_ALPHA_TEST_REF: v[0] = s->color.alpha_ref; return 1;
    case GL_BLEND_COLOR: return put4f(v, s->color.blend_color, 4);
    }
    *kind = K_BOOL;
    switch (pname) {
    case GL_COLOR_WRITEMASK: for (int k = 0; k < 4; k++) v[k] = s->color.mask[k]; return 4;
    case GL_DEPTH_WRITEMASK: v[0] = s->depth.mask; return 1;
    case GL_EDGE_FLAG: v[0] = s->current.edge_flag; return 1;
    case GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION: v[0] = 1; return 1;
    case GL_SAMPLE_COVERAGE_INVERT: v[0] = s->multisample.coverage_invert; return 1;
    case GL_MAP_COLOR: v[0] = s->pixel.map_color; return 1;
    case GL_MAP_STENCIL: v[0] = s->pixel.map_stencil; return 1;
    case GL_PACK_SWAP_BYTES: v[0] = ctx->client.pack.swap_bytes; return 1;
    case GL_PACK_LSB_FIRST: v[0] = ctx->client.pack.lsb_first; return 1;
    case GL_UNPACK_SWAP_BYTES: v[0] = ctx->client.unpack.swap_bytes; return 1;
    case GL_UNPACK_LSB_FIRST: v[0] = ctx->client.unpack.lsb_first; return 1;
    }
    *kind = K_FLOAT;
    switch (pname) {
    case GL_CURRENT_RASTER_POSITION: return put4f(v, s->current.raster_position, 4);
    case GL_CURRENT_RASTER_DISTANCE: v[0] = s->current.raster_distance; return 1;
    case GL_CURRENT_INDEX: v[0] = s->current.index; return 1;
    case GL_CURRENT_RASTER_INDEX: v[0] = 1.0; return 1; /* its initial value: 2.13 sets it in colour-index mode only */
    case GL_FOG_DENSITY: v[0] = s->fog.density; return 1;
    case GL_FOG_START: v[0] = s->fog.start; return 1;
    case GL_FOG_END: v[0] = s->fog.end; return 1;
    case GL_FOG_INDEX: v[0] = s->fog.index; return 1;
    case GL_INDEX_CLEAR_VALUE: v[0] = s->color.clear_index; return 1;
    case GL_MODELVIEW_MATRIX: return put_matrix(v, il_top_modelview(ctx), 0);
    case GL_PROJECTION_MATRIX: return put_matrix(v, il_top_projection(ctx), 0);
    case GL_TRANSPOSE_MODELVIEW_MATRIX: return put_matrix(v, il_top_modelview(ctx), 1);
    case GL_TRANSPOSE_PROJECTION_MATRIX: return put_matrix(v, il_top_projection(ctx), 1);
    case GL_TEXTURE_MATRIX: return put_matrix(v, il_top_texture(ctx), 0);
    case GL_TRANSPOSE_TEXTURE_MATRIX: return put_matrix(v, il_top_texture(ctx), 1);
    case GL_CURRENT_TEXTURE_COORDS: return put4f(v, s->current.texcoord[s->texture.active], 4);
    case GL_CURRENT_RASTER_TEXTURE_COORDS: return put4f(v, s->current.raster_texcoord[s->texture.active], 4);
    case GL_SAMPLE_COVERAGE_VALUE: v[0] = s->multisample.coverage_value; return 1;
    case GL_POLYGON_OFFSET_FACTOR: v[0] = s->polygon.offset_factor; return 1;
    case GL_POLYGON_OFFSET_UNITS: v[0] = s->polygon.offset_units; return 1;
    case GL_LINE_WIDTH: v[0] = s->line.width; return 1;
    case GL_POINT_SIZE: v[0] = s->point.size; return 1;
    case GL_POINT_SIZE_MIN: v[0] = s->point.size_min; return 1;
    case GL_POINT_SIZE_MAX: v[0] = s->point.size_max; return 1;
    case GL_POINT_FADE_THRESHOLD_SIZE: v[0] = s->point.fade_threshold; return 1;
    case GL_POINT_DISTANCE_ATTENUATION: for (int k = 0; k < 3; k++) v[k] = s->point.attenuation[k]; return 3;
    case GL_CURRENT_FOG_COORD: v[0] = s->current.fog_coord; return 1;
    /* non-antialiased widths and sizes: whole numbers from 1 to the maximum */
    case GL_LINE_WIDTH_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: v[0] = 1; v[1] = IL_MAX_LINE_WIDTH; return 2;
    case GL_POINT_SIZE_RANGE: case GL_ALIASED_POINT_SIZE_RANGE: v[0] = 1; v[1] = IL_MAX_POINT_SIZE; return 2;
    case GL_LINE_WIDTH_GRANULARITY: case GL_POINT_SIZE_GRANULARITY: v[0] = 1; return 1;
    case GL_RED_SCALE: case GL_GREEN_SCALE: case GL_BLUE_SCALE: case GL_ALPHA_SCALE:
        v[0] = s->pixel.scale[pname == GL_RED_SCALE ? 0 : pname == GL_GREEN_SCALE ? 1 : pname == GL_BLUE_SCALE ? 2 : 3];
        return 1;
    case GL_RED_BIAS: case GL_GREEN_BIAS: case GL_BLUE_BIAS: case GL_ALPHA_BIAS:
        v[0] = s->pixel.bias[pname == GL_RED_BIAS ? 0 : pname == GL_GREEN_BIAS ? 1 : pname == GL_BLUE_BIAS ? 2 : 3];
        return 1;
    case GL_DEPTH_SCALE: v[0] = s->pixel.depth_scale; return 1;
    case GL_DEPTH_BIAS: v[0] = s->pixel.depth_bias; return 1;
    case GL_ZOOM_X: v[0] = s->pixel.zoom_x; return 1;
    case GL_ZOOM_Y: v[0] = s->pixel.zoom_y; return 1;
    case GL_MAP1_GRID_DOMAIN: v[0] = s->eval.grid1_u1; v[1] = s->eval.grid1_u2; return 2;
    case GL_MAP2_GRID_DOMAIN:
        v[0] = s->eval.grid2_u1; v[1] = s->eval.grid2_u2; v[2] = s->eval.grid2_v1; v[3] = s->eval.grid2_v2;
        return 4;
    }
    *kind = K_BOOL;
    switch (pname) {
    case GL_CURRENT_RASTER_POSITION_VALID: v[0] = s->current.raster_valid; return 1;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: v[0] = s->lighting.local_viewer; return 1;
    case GL_LIGHT_MODEL_TWO_SIDE: v[0] = s->lighting.two_side; return 1;
    case GL_RGBA_MODE: v[0] = 1; return 1;
    case GL_INDEX_MODE: case GL_STEREO: v[0] = 0; return 1;
    case GL_DOUBLEBUFFER: v[0] = ctx->doublebuffer; return 1;
    /* GL_KHR_debug's enables, which glGet answers as for every other cap */
    case GL_DEBUG_OUTPUT: v[0] = ctx->debug.output; return 1;
    case GL_DEBUG_OUTPUT_SYNCHRONOUS: v[0] = ctx->debug.synchronous; return 1;
    }
    *kind = K_ENUM;
    switch (pname) {
    case GL_SHADE_MODEL: v[0] = s->lighting.shade_model; return 1;
    case GL_DRAW_BUFFER: v[0] = s->color.draw_buffer; return 1;
    case GL_ALPHA_TEST_FUNC: v[0] = s->color.alpha_func; return 1;
    case GL_FOG_MODE: v[0] = s->fog.mode; return 1;
    case GL_FOG_COORD_SRC: v[0] = s->fog.coord_src; return 1;
    case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: v[0] = s->color.blend_src_rgb; return 1;
    case GL_BLEND_DST: case GL_BLEND_DST_RGB: v[0] = s->color.blend_dst_rgb; return 1;
    case GL_BLEND_SRC_ALPHA: v[0] = s->color.blend_src_alpha; return 1;
    case GL_BLEND_DST_ALPHA: v[0] = s->color.blend_dst_alpha; return 1;
    case GL_BLEND_EQUATION: v[0] = s->color.blend_equation; return 1; /* = BLEND_EQUATION_RGB */
    case GL_BLEND_EQUATION_ALPHA: v[0] = s->color.blend_equation_alpha; return 1;
    case GL_LOGIC_OP_MODE: v[0] = s->color.logic_opcode; return 1;
    case GL_STENCIL_FUNC: v[0] = s->stencil.func; return 1;
    case GL_STENCIL_FAIL: v[0] = s->stencil.fail; return 1;
    case GL_STENCIL_PASS_DEPTH_FAIL: v[0] = s->stencil.zfail; return 1;
    case GL_STENCIL_PASS_DEPTH_PASS: v[0] = s->stencil.zpass; return 1;
    case GL_READ_BUFFER: v[0] = s->pixel.read_buffer; return 1;
    case GL_COLOR_MATERIAL_FACE: v[0] = s->lighting.color_material_face; return 1;
    case GL_COLOR_MATERIAL_PARAMETER: v[0] = s->lighting.color_material_mode; return 1;
    case GL_LIGHT_MODEL_COLOR_CONTROL: v[0] = s->lighting.color_control; return 1;
    case GL_MATRIX_MODE: v[0] = s->transform.matrix_mode; return 1;
    case GL_CULL_FACE_MODE: v[0] = s->polygon.cull_mode; return 1;
    case GL_FRONT_FACE: v[0] = s->polygon.front_face; return 1;
    /* ARB_clip_control */
    case GL_CLIP_ORIGIN: v[0] = s->transform.clip_origin; return 1;
    case GL_CLIP_DEPTH_MODE: v[0] = s->transform.clip_depth_mode; return 1;
    case GL_POLYGON_MODE: v[0] = s->polygon.mode[0]; v[1] = s->polygon.mode[1]; return 2;
    case GL_DEPTH_FUNC: v[0] = s->depth.func; return 1;
    case GL_PROVOKING_VERTEX: v[0] = s->lighting.provoking_vertex; return 1;
    case GL_RENDER_MODE: v[0] = ctx->render_mode; return 1;
    case GL_FEEDBACK_BUFFER_TYPE: v[0] = ctx->feedback.type ? ctx->feedback.type : GL_2D; return 1;
    case GL_LIST_MODE: v[0] = ctx->list_compiling ? ctx->list_mode : 0; return 1;
    case GL_PERSPECTIVE_CORRECTION_HINT: v[0] = s->hint.perspective; return 1;
    case GL_POINT_SMOOTH_HINT: v[0] = s->hint.point; return 1;
    case GL_LINE_SMOOTH_HINT: v[0] = s->hint.line; return 1;
    case GL_POLYGON_SMOOTH_HINT: v[0] = s->hint.polygon; return 1;
    case GL_FOG_HINT: v[0] = s->hint.fog; return 1;
    case GL_GENERATE_MIPMAP_HINT: v[0] = s->hint.mipmap; return 1;
    case GL_TEXTURE_COMPRESSION_HINT: v[0] = s->hint.compression; return 1;
    case GL_ACTIVE_TEXTURE: v[0] = GL_TEXTURE0 + s->texture.active; return 1;
    case GL_CLIENT_ACTIVE_TEXTURE: v[0] = GL_TEXTURE0 + ctx->client.active_texture; return 1;
    }
    *kind = K_INT;
    switch (pname) {
    case GL_STENCIL_REF: v[0] = s->stencil.ref; return 1;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
        v[0] = s->pixel.map_size[pname - GL_PIXEL_MAP_I_TO_I_SIZE]; return 1;
    case GL_INDEX_WRITEMASK: v[0] = s->color.index_mask; return 1;
    case GL_STENCIL_VALUE_MASK: v[0] = s->stencil.value_mask; return 1; /* unsigned */
    case GL_STENCIL_WRITEMASK: v[0] = s->stencil.writemask; return 1;
    case GL_MAX_LIGHTS: v[0] = IL_MAX_LIGHTS; return 1;
    case GL_MODELVIEW_STACK_DEPTH: v[0] = ctx->modelview_depth; return 1;
    case GL_PROJECTION_STACK_DEPTH: v[0] = ctx->projection_depth; return 1;
    case GL_MAX_MODELVIEW_STACK_DEPTH: v[0] = IL_MAX_MODELVIEW_DEPTH; return 1;
    case GL_MAX_PROJECTION_STACK_DEPTH: v[0] = IL_MAX_PROJECTION_DEPTH; return 1;
    case GL_MAX_ATTRIB_STACK_DEPTH: v[0] = IL_MAX_ATTRIB_DEPTH; return 1;
    case GL_ATTRIB_STACK_DEPTH: v[0] = ctx->attrib_depth; return 1;
    case GL_VIEWPORT:
        v[0] = s->viewport.x; v[1] = s->viewport.y;
        v[2] = s->viewport.width; v[3] = s->viewport.height;
        return 4;
    case GL_MAX_VIEWPORT_DIMS: v[0] = v[1] = IL_MAX_VIEWPORT_DIM; return 2;
    case GL_SCISSOR_BOX:
        v[0] = s->scissor.x; v[1] = s->scissor.y;
        v[2] = s->scissor.width; v[3] = s->scissor.height;
        return 4;
    case GL_STENCIL_CLEAR_VALUE: v[0] = s->clear.stencil; return 1;
    case GL_LINE_STIPPLE_PATTERN: v[0] = s->line.stipple_pattern; return 1;
    case GL_LINE_STIPPLE_REPEAT: v[0] = s->line.stipple_repeat; return 1;
    case GL_MAX_CLIP_PLANES: v[0] = IL_MAX_CLIP_PLANES; return 1;
    case GL_TEXTURE_STACK_DEPTH: v[0] = ctx->texture_depth[s->texture.active]; return 1;
    case GL_TEXTURE_BINDING_1D: v[0] = s->texture.unit[s->texture.active].binding[IL_TEX_1D]; return 1;
    case GL_TEXTURE_BINDING_2D: v[0] = s->texture.unit[s->texture.active].binding[IL_TEX_2D]; return 1;
    case GL_TEXTURE_BINDING_3D: v[0] = s->texture.unit[s->texture.active].binding[IL_TEX_3D]; return 1;
    case GL_TEXTURE_BINDING_CUBE_MAP: v[0] = s->texture.unit[s->texture.active].binding[IL_TEX_CUBE]; return 1;
    case GL_MAX_TEXTURE_UNITS: v[0] = IL_MAX_TEXTURE_UNITS; return 1;
    case GL_MAX_TEXTURE_LOD_BIAS: v[0] = IL_MAX_TEXTURE_LOD_BIAS; return 1;
    case GL_MAX_TEXTURE_SIZE: v[0] = IL_MAX_TEXTURE_SIZE; return 1;
    case GL_MAX_3D_TEXTURE_SIZE: v[0] = IL_MAX_3D_TEXTURE_SIZE; return 1;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: v[0] = IL_MAX_CUBE_MAP_SIZE; return 1;
    /* EXT_framebuffer_object, EXT_framebuffer_blit's two bindings (api/fbo.c) */
    case GL_FRAMEBUFFER_BINDING: v[0] = ctx->draw_fb->name; return 1; /* = DRAW_FRAMEBUFFER_BINDING */
    case GL_READ_FRAMEBUFFER_BINDING: v[0] = ctx->read_fb->name; return 1;
    case GL_RENDERBUFFER_BINDING: v[0] = ctx->renderbuffer ? ctx->renderbuffer->name : 0; return 1;
    case GL_MAX_RENDERBUFFER_SIZE: v[0] = IL_MAX_RENDERBUFFER_SIZE; return 1;
    case GL_MAX_COLOR_ATTACHMENTS: v[0] = IL_MAX_COLOR_ATTACHMENTS; return 1;
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS: v[0] = 0; return 1;
    /* the draw framebuffer's (EXT_framebuffer_multisample): an object's
     * when it is complete (fbo_refresh: 0 otherwise), framebuffer 0's 0 */
    case GL_SAMPLE_BUFFERS: case GL_SAMPLES:
        if (ctx->draw_fb->name) /* another context may have given an image new storage */
            framebuffer_select(ctx);
        v[0] = pname == GL_SAMPLES ? ctx->draw_fb->samples : ctx->draw_fb->samples > 0;
        return 1;
    case GL_MAX_SAMPLES: v[0] = IL_MAX_SAMPLES; return 1;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: v[0] = 1 << 20; return 1; /* a hint (2.8) */
    case GL_MAX_TEXTURE_STACK_DEPTH: v[0] = IL_MAX_TEXTURE_DEPTH; return 1;
    case GL_SUBPIXEL_BITS: v[0] = 8; return 1;
    case GL_FEEDBACK_BUFFER_SIZE: v[0] = ctx->feedback.size; return 1;
    case GL_SELECTION_BUFFER_SIZE: v[0] = ctx->select.size; return 1;
    case GL_NAME_STACK_DEPTH: v[0] = ctx->select.depth; return 1;
    case GL_MAX_NAME_STACK_DEPTH: v[0] = IL_MAX_NAME_DEPTH; return 1;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: v[0] = ctx->client_attrib_depth; return 1;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: v[0] = IL_MAX_CLIENT_ATTRIB_DEPTH; return 1;
    case GL_LIST_BASE: v[0] = s->list.base; return 1;
    case GL_LIST_INDEX: v[0] = ctx->list_compiling ? ctx->list_new_name : 0; return 1;
    case GL_MAX_LIST_NESTING: v[0] = 64; return 1;
    /* GL_KHR_debug, its table 6.55 and the limits of 6.56 */
    case GL_DEBUG_LOGGED_MESSAGES: v[0] = ctx->debug.log_count; return 1;
    case GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH:
        v[0] = ctx->debug.log_count ? ctx->debug.log[ctx->debug.log_first].length : 0;
        return 1;
    case GL_DEBUG_GROUP_STACK_DEPTH: v[0] = ctx->debug.depth; return 1;
    case GL_MAX_DEBUG_MESSAGE_LENGTH: v[0] = IL_MAX_DEBUG_MESSAGE_LENGTH; return 1;
    case GL_MAX_DEBUG_LOGGED_MESSAGES: v[0] = IL_MAX_DEBUG_LOGGED_MESSAGES; return 1;
    case GL_MAX_DEBUG_GROUP_STACK_DEPTH: v[0] = IL_MAX_DEBUG_GROUP_STACK_DEPTH; return 1;
    case GL_MAX_LABEL_LENGTH: v[0] = IL_MAX_LABEL_LENGTH; return 1;
    case GL_MAX_PIXEL_MAP_TABLE: v[0] = IL_MAX_PIXEL_MAP; return 1;
    case GL_INDEX_SHIFT: v[0] = s->pixel.index_shift; return 1;
    case GL_INDEX_OFFSET: v[0] = s->pixel.index_offset; return 1;
    case GL_MAP1_GRID_SEGMENTS: v[0] = s->eval.grid1_n; return 1;
    case GL_MAP2_GRID_SEGMENTS: v[0] = s->eval.grid2_un; v[1] = s->eval.grid2_vn; return 2;
    case GL_MAX_EVAL_ORDER: v[0] = IL_MAX_EVAL_ORDER; return 1;
    case GL_PACK_ROW_LENGTH: v[0] = ctx->client.pack.row_length; return 1;
    case GL_PACK_IMAGE_HEIGHT: v[0] = ctx->client.pack.image_height; return 1;
    case GL_PACK_SKIP_ROWS: v[0] = ctx->client.pack.skip_rows; return 1;
    case GL_PACK_SKIP_PIXELS: v[0] = ctx->client.pack.skip_pixels; return 1;
    case GL_PACK_SKIP_IMAGES: v[0] = ctx->client.pack.skip_images; return 1;
    case GL_PACK_ALIGNMENT: v[0] = ctx->client.pack.alignment; return 1;
    case GL_UNPACK_ROW_LENGTH: v[0] = ctx->client.unpack.row_length; return 1;
    case GL_UNPACK_IMAGE_HEIGHT: v[0] = ctx->client.unpack.image_height; return 1;
    case GL_UNPACK_SKIP_ROWS: v[0] = ctx->client.unpack.skip_rows; return 1;
    case GL_UNPACK_SKIP_PIXELS: v[0] = ctx->client.unpack.skip_pixels; return 1;
    case GL_UNPACK_SKIP_IMAGES: v[0] = ctx->client.unpack.skip_images; return 1;
    case GL_UNPACK_ALIGNMENT: v[0] = ctx->client.unpack.alignment; return 1;
    case GL_RED_BITS: channel_bits(&ctx->draw_planes, bits); v[0] = bits[0]; return 1;
    case GL_GREEN_BITS: channel_bits(&ctx->draw_planes, bits); v[0] = bits[1]; return 1;
    case GL_BLUE_BITS: channel_bits(&ctx->draw_planes, bits); v[0] = bits[2]; return 1;
    case GL_ALPHA_BITS: channel_bits(&ctx->draw_planes, bits); v[0] = bits[3]; return 1;
    case GL_DEPTH_BITS: v[0] = ctx->draw_fb->depth.bits; return 1;
    case GL_STENCIL_BITS: v[0] = ctx->draw_fb->stencil.bits; return 1;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
        v[0] = ctx->draw_fb->accum.bits ? 16 : 0; return 1;
    case GL_INDEX_BITS: case GL_AUX_BUFFERS:
        v[0] = 0; return 1; /* no index mode, no aux buffers */
    }
    return 0;
}

#define norm_to_int il_norm_to_int
#define round_to_int il_round_to_int

static GLint to_int(double v, enum kind k)
{
    if (k == K_INT && v > 2147483647.0) /* an unsigned mask: its bits */
        return (GLint)(v - 4294967296.0);
    return k == K_NORM ? norm_to_int(v) : k == K_FLOAT ? round_to_int(v) : (GLint)v;
}

/* The prologue every glGet*v shares: 0 if nothing should be written. */
static int query(GLenum pname, void *params, double *v, enum kind *kind)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int n = state_values(ctx, pname, v, kind);
    if (n == 0 && pname != GL_COMPRESSED_TEXTURE_FORMATS) /* that list is empty: nothing is written */
        il_error(ctx, GL_INVALID_ENUM);
    return params ? n : 0;
}

void il_glGetBooleanv(GLenum pname, GLboolean *params)
{
    double v[16]; enum kind k;
    int n = query(pname, params, v, &k);
    for (int i = 0; i < n; i++)
        params[i] = v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

void il_glGetIntegerv(GLenum pname, GLint *params)
{
    double v[16]; enum kind k;
    int n = query(pname, params, v, &k);
    for (int i = 0; i < n; i++)
        params[i] = to_int(v[i], k);
}

void il_glGetFloatv(GLenum pname, GLfloat *params)
{
    double v[16]; enum kind k;
    int n = query(pname, params, v, &k);
    for (int i = 0; i < n; i++)
        params[i] = (GLfloat)v[i];
}

void il_glGetDoublev(GLenum pname, GLdouble *params)
{
    double v[16]; enum kind k;
    int n = query(pname, params, v, &k);
    for (int i = 0; i < n; i++)
        params[i] = v[i];
}

/* ---- glGetLight, glGetMaterial ---- */

typedef int (*param_getter)(const struct il_context *, GLenum, GLenum, double *, int *);

static int param_query(param_getter get, GLenum target, GLenum pname, double v[4], int *is_color)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int n = get(ctx, target, pname, v, is_color);
    if (n == 0)
        il_error(ctx, GL_INVALID_ENUM);
    return n;
}

void il_glGetLightfv(GLenum light, GLenum pname, GLfloat *params)
{
    double v[4]; int c;
    int n = param_query(get_light_values, light, pname, v, &c);
    for (int i = 0; params && i < n; i++) params[i] = (GLfloat)v[i];
}

void il_glGetLightiv(GLenum light, GLenum pname, GLint *params)
{
    double v[4]; int c;
    int n = param_query(get_light_values, light, pname, v, &c);
    for (int i = 0; params && i < n; i++) params[i] = c ? norm_to_int(v[i]) : round_to_int(v[i]);
}

void il_glGetMaterialfv(GLenum face, GLenum pname, GLfloat *params)
{
    double v[4]; int c;
    int n = param_query(get_material_values, face, pname, v, &c);
    for (int i = 0; params && i < n; i++) params[i] = (GLfloat)v[i];
}

void il_glGetMaterialiv(GLenum face, GLenum pname, GLint *params)
{
    double v[4]; int c;
    int n = param_query(get_material_values, face, pname, v, &c);
    for (int i = 0; params && i < n; i++) params[i] = c ? norm_to_int(v[i]) : round_to_int(v[i]);
}

/* ---- glGetString ---- */

const GLubyte *il_glGetString(GLenum name)
{
    IL_GET_CONTEXT(NULL);
    IL_OUTSIDE_BEGIN_END(NULL);
    switch (name) {
    case GL_VENDOR: return (const GLubyte *)"ilumina";
    case GL_RENDERER: return (const GLubyte *)"ilumina software renderer";
    case GL_VERSION: /* api/version.h says which and why */
        return (const GLubyte *)(IL_GL_VERSION_STRING " ilumina " ILUMINA_VERSION_STRING);
    case GL_EXTENSIONS: /* exactly what is implemented, entry points included */
        return (const GLubyte *)"GL_ARB_clip_control GL_ARB_depth_texture GL_ARB_framebuffer_object GL_ARB_multisample GL_ARB_multitexture GL_ARB_occlusion_query GL_ARB_point_parameters "
                                "GL_ARB_provoking_vertex GL_ARB_shadow GL_ARB_texture_border_clamp "
                                "GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine "
                                "GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 "
                                "GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_window_pos "
                                "GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate GL_EXT_blend_minmax "
                                "GL_EXT_blend_subtract GL_EXT_fog_coord GL_EXT_framebuffer_blit GL_EXT_framebuffer_multisample GL_EXT_framebuffer_object GL_EXT_packed_depth_stencil GL_EXT_packed_pixels "
                                "GL_EXT_point_parameters GL_EXT_provoking_vertex "
                                "GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_EXT_shadow_funcs "
                                "GL_EXT_stencil_wrap GL_EXT_texture3D GL_EXT_texture_edge_clamp "
                                "GL_EXT_texture_env_add GL_EXT_texture_lod_bias GL_EXT_texture_sRGB GL_EXT_vertex_array "
                                "GL_KHR_debug GL_NV_blend_square GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp "
                                "GL_SGIS_texture_lod";
    }
    il_error(ctx, GL_INVALID_ENUM);
    return NULL;
}
