/* defaults.c: every initial value, once, from the GL 2.1 state tables.
 * Tests check these against the tables, not against this file. */
#include "state/context.h"

#include "state/debug.h"

#include <stdlib.h>
#include <string.h>

static void set4(float *d, float a, float b, float c, float e)
{
    d[0] = a; d[1] = b; d[2] = c; d[3] = e;
}

static void material_defaults(struct il_material *m)
{
    set4(m->ambient, 0.2f, 0.2f, 0.2f, 1.0f);   /* table 6.11 */
    set4(m->diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    set4(m->specular, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(m->emission, 0.0f, 0.0f, 0.0f, 1.0f);
    m->shininess = 0.0f;
    m->color_indexes[0] = 0.0f;
    m->color_indexes[1] = 1.0f;
    m->color_indexes[2] = 1.0f;
}

static void light_defaults(struct il_light *l, int index)
{
    float on = index == 0 ? 1.0f : 0.0f;         /* table 6.12 */
    set4(l->ambient, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(l->diffuse, on, on, on, 1.0f);
    set4(l->specular, on, on, on, 1.0f);
    l->position[0] = 0.0; l->position[1] = 0.0; l->position[2] = 1.0; l->position[3] = 0.0;
    l->spot_direction[0] = 0.0; l->spot_direction[1] = 0.0; l->spot_direction[2] = -1.0;
    l->spot_exponent = 0.0f;
    l->spot_cutoff = 180.0f;
    l->attenuation[0] = 1.0f;
    l->attenuation[1] = 0.0f;
    l->attenuation[2] = 0.0f;
    l->enabled = GL_FALSE;
}

void texparams_defaults(struct il_texparams *p)
{
    p->min_filter = GL_NEAREST_MIPMAP_LINEAR;     /* table 6.23 */
    p->mag_filter = GL_LINEAR;
    p->wrap[0] = p->wrap[1] = p->wrap[2] = GL_REPEAT;
    p->border_color[0] = p->border_color[1] = p->border_color[2] = p->border_color[3] = 0.0f;
    p->min_lod = -1000.0f;
    p->max_lod = 1000.0f;
    p->base_level = 0;
    p->max_level = 1000;
    p->priority = 1.0f;
    p->lod_bias = 0.0f;
    p->generate_mipmap = GL_FALSE;
    p->depth_mode = GL_LUMINANCE;
    p->compare_mode = GL_NONE;
    p->compare_func = GL_LEQUAL;
}

static void texunit_defaults(struct il_texunit *u)
{
    u->env_mode = GL_MODULATE; /* table 6.26 */
    u->combine_rgb = u->combine_alpha = GL_MODULATE;
    static const GLenum src[3] = { GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT };
    for (int i = 0; i < 3; i++) {
        u->source_rgb[i] = u->source_alpha[i] = src[i];
        u->operand_rgb[i] = i < 2 ? GL_SRC_COLOR : GL_SRC_ALPHA;
        u->operand_alpha[i] = GL_SRC_ALPHA;
    }
    u->rgb_scale = u->alpha_scale = 1.0f;
    for (int c = 0; c < 4; c++) { /* table 6.25 */
        u->gen_mode[c] = GL_EYE_LINEAR;
        for (int k = 0; k < 4; k++)
            u->object_plane[c][k] = u->eye_plane[c][k] = (c < 2 && k == c) ? 1.0 : 0.0;
    }
}

void state_init_defaults(struct il_state *s)
{
    memset(s, 0, sizeof *s);

    struct il_current_group *c = &s->current;     /* table 6.5 */
    set4(c->color, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(c->secondary_color, 0.0f, 0.0f, 0.0f, 1.0f);
    c->normal[0] = 0.0f; c->normal[1] = 0.0f; c->normal[2] = 1.0f;
    set4(c->raster_position, 0.0f, 0.0f, 0.0f, 1.0f);
    c->raster_distance = 0.0f;
    set4(c->raster_color, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(c->raster_secondary, 0.0f, 0.0f, 0.0f, 1.0f);
    c->raster_valid = GL_TRUE;
    for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        set4(c->texcoord[u], 0.0f, 0.0f, 0.0f, 1.0f);
        set4(c->raster_texcoord[u], 0.0f, 0.0f, 0.0f, 1.0f);
        texunit_defaults(&s->texture.unit[u]);
    }
    s->multisample.multisample = GL_TRUE;         /* table 6.15 */
    s->fog.coord_src = GL_FRAGMENT_DEPTH;         /* table 6.9 */
    s->multisample.coverage_value = 1.0f;
    c->edge_flag = GL_TRUE;

    struct il_lighting_group *l = &s->lighting;   /* tables 6.10-6.13 */
    l->lighting = GL_FALSE;
    l->shade_model = GL_SMOOTH;
    l->color_material = GL_FALSE;
    l->color_material_face = GL_FRONT_AND_BACK;
    l->color_material_mode = GL_AMBIENT_AND_DIFFUSE;
    set4(l->model_ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    l->local_viewer = GL_FALSE;
    l->two_side = GL_FALSE;
    l->color_control = GL_SINGLE_COLOR;
    l->provoking_vertex = GL_LAST_VERTEX_CONVENTION;
    material_defaults(&l->material[IL_FRONT]);
    material_defaults(&l->material[IL_BACK]);
    for (int i = 0; i < IL_MAX_LIGHTS; i++)
        light_defaults(&l->light[i], i);

    s->transform.matrix_mode = GL_MODELVIEW;      /* table 6.7 */
    s->transform.normalize = GL_FALSE;
    s->transform.rescale_normal = GL_FALSE;
    s->transform.clip_origin = GL_LOWER_LEFT;     /* ARB_clip_control */
    s->transform.clip_depth_mode = GL_NEGATIVE_ONE_TO_ONE;

    s->viewport.near_val = 0.0;                   /* the viewport itself is */
    s->viewport.far_val = 1.0;                    /* set at the first bind */

    s->scissor.enabled = GL_FALSE;                /* box: at the first bind */
    /* clip planes: (0,0,0,0), disabled (memset) */

    s->polygon.cull = GL_FALSE;                   /* table 6.14 */
    s->polygon.cull_mode = GL_BACK;
    s->polygon.front_face = GL_CCW;
    s->polygon.mode[0] = s->polygon.mode[1] = GL_FILL;
    s->polygon.offset_factor = 0.0f;
    s->polygon.offset_units = 0.0f;

    s->line.width = 1.0f;                         /* table 6.13 */
    s->line.stipple = GL_FALSE;
    s->line.stipple_pattern = 0xffff;
    s->line.stipple_repeat = 1;

    s->point.size = 1.0f;                         /* table 6.12 */
    s->point.size_min = 0.0f;
    s->point.size_max = IL_MAX_POINT_SIZE;
    s->point.fade_threshold = 1.0f;
    s->point.attenuation[0] = 1.0f;

    s->depth.test = GL_FALSE;                     /* table 6.21 */
    s->depth.func = GL_LESS;
    s->depth.mask = GL_TRUE;

    for (int k = 0; k < 4; k++)                   /* table 6.22 */
        s->color.mask[k] = GL_TRUE;
    /* BACK where there are back buffers: the window system says so when it
     * makes the context (ctx->doublebuffer, platform/glx.c) */
    s->color.draw_buffer = GL_FRONT;
    memset(s->stipple.pattern, 0xff, sizeof s->stipple.pattern); /* table 6.14: all 1s */
    s->color.alpha_func = GL_ALWAYS;              /* table 6.20 */
    s->color.blend_src_rgb = s->color.blend_src_alpha = GL_ONE;
    s->color.blend_dst_rgb = s->color.blend_dst_alpha = GL_ZERO;
    s->color.blend_equation = s->color.blend_equation_alpha = GL_FUNC_ADD;
    s->color.logic_opcode = GL_COPY;
    s->color.dither = GL_TRUE;
    s->fog.mode = GL_EXP;                         /* table 6.9 */
    s->fog.density = s->fog.end = 1.0f;
    s->color.index_mask = ~0u;
    s->current.index = 1.0f;                      /* table 6.5 */
    s->stencil.func = GL_ALWAYS;                  /* table 6.21 */
    s->stencil.value_mask = s->stencil.writemask = ~0u;
    s->stencil.fail = s->stencil.zfail = s->stencil.zpass = GL_KEEP;
    s->pixel.read_buffer = GL_FRONT;

    for (int k = 0; k < 4; k++) {                 /* table 6.18 */
        s->pixel.scale[k] = 1.0f;
        s->pixel.bias[k] = 0.0f;
    }
    s->pixel.depth_scale = 1.0f;
    s->pixel.zoom_x = s->pixel.zoom_y = 1.0f;
    for (int m = 0; m < IL_PIXEL_MAP_COUNT; m++)  /* table 6.19: one entry, 0 */
        s->pixel.map_size[m] = 1;

    s->hint.perspective = s->hint.point = s->hint.line = GL_DONT_CARE; /* table 6.32 */
    s->hint.polygon = s->hint.fog = s->hint.mipmap = s->hint.compression = GL_DONT_CARE;

    s->eval.grid1_n = 1; s->eval.grid1_u2 = 1.0;  /* table 6.25 */
    s->eval.grid2_un = s->eval.grid2_vn = 1;
    s->eval.grid2_u2 = s->eval.grid2_v2 = 1.0;

    set4(s->clear.color, 0.0f, 0.0f, 0.0f, 0.0f); /* tables 6.21-6.23 */
    s->clear.depth = 1.0;
    s->clear.stencil = 0;
}

static void mat_identity(il_mat4 *m)
{
    memset(m, 0, sizeof *m);
    m->m[0] = m->m[5] = m->m[10] = m->m[15] = 1.0;
}

void context_init(struct il_context *ctx)
{
    state_init_defaults(&ctx->s);
    ctx->modelview_depth = 1;
    ctx->projection_depth = 1;
    mat_identity(&ctx->modelview[0]);
    mat_identity(&ctx->projection[0]);
    for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        ctx->texture_depth[u] = 1;
        mat_identity(&ctx->texture[u][0]);
    }
    struct il_pixel_store ps = { GL_FALSE, GL_FALSE, 0, 0, 0, 0, 0, 4 }; /* table 6.17 */
    ctx->client.pack = ps;
    ctx->client.unpack = ps;
    for (int a = 0; a < IL_ARRAY_COUNT; a++) {    /* table 6.6: FLOAT; 4 components, or 3 */
        memset(&ctx->client.array[a], 0, sizeof ctx->client.array[a]);
        ctx->client.array[a].type = a == IL_ARRAY_EDGEFLAG ? GL_UNSIGNED_BYTE : GL_FLOAT;
        ctx->client.array[a].size = a == IL_ARRAY_SECONDARY || a == IL_ARRAY_NORMAL ? 3
                                  : a == IL_ARRAY_INDEX || a == IL_ARRAY_FOGCOORD || a == IL_ARRAY_EDGEFLAG ? 1 : 4;
    }
    ctx->client.active_texture = 0;
    ctx->render_mode = GL_RENDER;                 /* table 6.31 */
    ctx->sink = NULL;                             /* the rasterizer */
    ctx->attrib_depth = 0;
    ctx->error = GL_NO_ERROR;
    debug_init(&ctx->debug);
    ctx->in_begin = GL_FALSE;
    ctx->new_state = IL_NEW_ALL;
    ctx->draw_fb = ctx->read_fb = &ctx->winsys_fb; /* framebuffer 0 bound (DRAW_ and READ_FRAMEBUFFER_BINDING 0) */
}
