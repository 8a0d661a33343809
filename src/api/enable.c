/* enable.c: glEnable, glDisable, glIsEnabled (2.x, table 6.x "Enable" rows).
 *
 * One table maps each capability to the flag it switches
 * (enable_flag) and, for those that derived state reads, the new-state bit
 * it sets (cap_new_state); glPushAttrib(GL_ENABLE_BIT) walks the same
 * list. DEBUG_OUTPUT and DEBUG_OUTPUT_SYNCHRONOUS (GL_KHR_debug) are in no
 * attribute group, so they are not in that list: debug_flag has them. */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"

#include <stddef.h>

const GLenum il_enable_caps[] = {
    GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_SCISSOR_TEST,
    GL_CULL_FACE, GL_DEPTH_TEST, GL_POLYGON_OFFSET_POINT, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_FILL, GL_LINE_STIPPLE, GL_COLOR_SUM, GL_ALPHA_TEST, GL_STENCIL_TEST,
    GL_BLEND, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_DITHER, GL_POLYGON_STIPPLE, GL_FOG,
    GL_CLIP_PLANE0, GL_CLIP_PLANE0 + 1, GL_CLIP_PLANE0 + 2, GL_CLIP_PLANE0 + 3,
    GL_CLIP_PLANE0 + 4, GL_CLIP_PLANE0 + 5, GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7,
    GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_INDEX, GL_MAP1_COLOR_4, GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_INDEX, GL_MAP2_COLOR_4, GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4,
    GL_LIGHT0, GL_LIGHT0 + 1, GL_LIGHT0 + 2, GL_LIGHT0 + 3,
    GL_LIGHT0 + 4, GL_LIGHT0 + 5, GL_LIGHT0 + 6, GL_LIGHT0 + 7,
    GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH, GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
};
const int il_enable_cap_count = (int)(sizeof il_enable_caps / sizeof il_enable_caps[0]);
_Static_assert(IL_MAX_LIGHTS == 8 && IL_MAX_CLIP_PLANES == 8, "il_enable_caps lists 8 lights and 8 planes");

GLboolean *enable_flag(struct il_state *s, GLenum cap)
{
    switch (cap) {
    case GL_LIGHTING: return &s->lighting.lighting;
    case GL_COLOR_MATERIAL: return &s->lighting.color_material;
    case GL_NORMALIZE: return &s->transform.normalize;
    case GL_RESCALE_NORMAL: return &s->transform.rescale_normal;
    case GL_SCISSOR_TEST: return &s->scissor.enabled;
    case GL_CULL_FACE: return &s->polygon.cull;
    case GL_DEPTH_TEST: return &s->depth.test;
    case GL_POLYGON_OFFSET_POINT: return &s->polygon.offset_point;
    case GL_POLYGON_OFFSET_LINE: return &s->polygon.offset_line;
    case GL_POLYGON_OFFSET_FILL: return &s->polygon.offset_fill;
    case GL_LINE_STIPPLE: return &s->line.stipple;
    case GL_COLOR_SUM: return &s->fog.color_sum;
    case GL_ALPHA_TEST: return &s->color.alpha_test;
    case GL_STENCIL_TEST: return &s->stencil.test;
    case GL_BLEND: return &s->color.blend;
    case GL_COLOR_LOGIC_OP: return &s->color.logic_op;
    case GL_INDEX_LOGIC_OP: return &s->color.index_logic_op; /* also GL_LOGIC_OP */
    case GL_DITHER: return &s->color.dither;
    case GL_POLYGON_STIPPLE: return &s->polygon.stipple;
    case GL_FOG: return &s->fog.enabled;
    case GL_POINT_SMOOTH: return &s->point.smooth;
    case GL_LINE_SMOOTH: return &s->line.smooth;
    case GL_POLYGON_SMOOTH: return &s->polygon.smooth;
    case GL_MULTISAMPLE: return &s->multisample.multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &s->multisample.alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &s->multisample.alpha_to_one;
    case GL_SAMPLE_COVERAGE: return &s->multisample.coverage;
    default:
        if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + IL_MAX_LIGHTS)
            return &s->lighting.light[cap - GL_LIGHT0].enabled;
        if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + IL_MAX_CLIP_PLANES)
            return &s->transform.clip_enabled[cap - GL_CLIP_PLANE0];
        GLboolean *t = texture_enable_flag(s, cap);
        return t ? t : eval_enable_flag(s, cap);
    }
}

/* The IL_NEW_* bits (state/context.h) of what derived state reads of cap;
 * 0 for the caps only the rasterizer reads, which draw the triangles
 * queued before they change (IL_OUTSIDE_BEGIN_END). */
static unsigned cap_new_state(GLenum cap)
{
    switch (cap) {
    case GL_LIGHTING: return IL_NEW_LIGHTING_MODE;
    case GL_COLOR_MATERIAL: return IL_NEW_LIGHTING;
    case GL_FOG:
    case GL_COLOR_SUM: return IL_NEW_FOG;
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_CUBE_MAP: return IL_NEW_TEXTURE;
    default: return cap >= GL_LIGHT0 && cap < GL_LIGHT0 + IL_MAX_LIGHTS ? IL_NEW_LIGHTING : 0;
    }
}

/* The debug output enables (KHR_debug table 6.55), or NULL. */
static GLboolean *debug_flag(struct il_context *ctx, GLenum cap)
{
    switch (cap) {
    case GL_DEBUG_OUTPUT: return &ctx->debug.output;
    case GL_DEBUG_OUTPUT_SYNCHRONOUS: return &ctx->debug.synchronous;
    default: return NULL;
    }
}

static void set_cap(GLenum cap, GLboolean value)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    GLboolean *debug = debug_flag(ctx, cap);
    if (debug) {
        *debug = value;
        return;
    }
    if (client_array_enabled(ctx, cap) >= 0) {
        /* not in the spec's list of Enable caps, but every compatibility
         * implementation takes a client array here as glEnableClientState
         * does, and programs (piglit's among them) rely on it: README */
        if (value) call_glEnableClientState(cap); else call_glDisableClientState(cap);
        return;
    }
    GLboolean *flag = enable_flag(&ctx->s, cap);
    if (!flag) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (*flag == value)
        return;
    *flag = value;
    ctx->new_state |= cap_new_state(cap);
    if (cap == GL_COLOR_MATERIAL && value) /* 2.14.3: tracking starts now */
        material_track_color(ctx);
}

void il_glEnable(GLenum cap) { set_cap(cap, GL_TRUE); }
void il_glDisable(GLenum cap) { set_cap(cap, GL_FALSE); }

GLboolean il_glIsEnabled(GLenum cap)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    GLboolean *debug = debug_flag(ctx, cap);
    if (debug)
        return *debug;
    GLboolean *flag = enable_flag(&ctx->s, cap);
    int client = client_array_enabled(ctx, cap); /* client arrays answer glIsEnabled too */
    if (!flag && client < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return GL_FALSE;
    }
    return flag ? *flag : (GLboolean)client;
}
