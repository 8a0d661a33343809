/* attrib.c: glPushAttrib/glPopAttrib (6.1.14).
 *
 * A push saves the whole state; a pop copies back the groups in the mask.
 * Groups whose state the library does not have yet hold nothing, so there
 * is nothing for them to save. */
#include "api/api.h"

#include "api/lists.h"
#include "api/texture.h"

#include <string.h>

void il_glPushAttrib(GLbitfield mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->attrib_depth >= IL_MAX_ATTRIB_DEPTH) {
        il_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    struct il_attrib_entry *e = &ctx->attrib[ctx->attrib_depth++];
    e->mask = mask;
    e->saved = ctx->s;
    texture_attrib_save(ctx, &e->saved);
}

void il_glPopAttrib(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->attrib_depth <= 0) {
        il_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    const struct il_attrib_entry *e = &ctx->attrib[--ctx->attrib_depth];
    attrib_restore(ctx, &e->saved, e->mask);
}

void attrib_restore(struct il_context *ctx, const struct il_state *o, GLbitfield m)
{
    struct il_state *s = &ctx->s;

    if (m & GL_CURRENT_BIT) s->current = o->current;
    if (m & GL_LIGHTING_BIT) s->lighting = o->lighting;
    if (m & GL_TRANSFORM_BIT) s->transform = o->transform;
    if (m & GL_VIEWPORT_BIT) s->viewport = o->viewport;
    if (m & GL_SCISSOR_BIT) s->scissor = o->scissor;
    if (m & GL_POLYGON_BIT) s->polygon = o->polygon;
    if (m & GL_POLYGON_STIPPLE_BIT) s->stipple = o->stipple;
    if (m & GL_LINE_BIT) s->line = o->line;
    if (m & GL_POINT_BIT) s->point = o->point;
    if (m & GL_FOG_BIT) s->fog = o->fog;
    if (m & GL_LIST_BIT) s->list = o->list;
    if (m & GL_PIXEL_MODE_BIT) s->pixel = o->pixel;
    if (m & GL_HINT_BIT) s->hint = o->hint;
    if (m & GL_EVAL_BIT) s->eval = o->eval;
    if (m & GL_COLOR_BUFFER_BIT) {
        for (int k = 0; k < 4; k++) s->clear.color[k] = o->clear.color[k];
        s->color = o->color;
    }
    if (m & GL_DEPTH_BUFFER_BIT) {
        s->clear.depth = o->clear.depth;
        s->depth = o->depth;
    }
    if (m & GL_ACCUM_BUFFER_BIT)
        for (int k = 0; k < 4; k++) s->clear.accum[k] = o->clear.accum[k];
    if (m & GL_STENCIL_BUFFER_BIT) {
        s->clear.stencil = o->clear.stencil;
        s->stencil = o->stencil;
    }
    if (m & GL_MULTISAMPLE_BIT)
        s->multisample = o->multisample;
    if (m & GL_TEXTURE_BIT)
        texture_attrib_restore(ctx, o);
    if (m & GL_ENABLE_BIT) {
        for (int i = 0; i < il_enable_cap_count; i++)
            *enable_flag(s, il_enable_caps[i]) = *enable_flag((struct il_state *)o, il_enable_caps[i]);
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) { /* every unit's */
            memcpy(s->texture.unit[u].enabled, o->texture.unit[u].enabled, sizeof o->texture.unit[u].enabled);
            memcpy(s->texture.unit[u].gen_enabled, o->texture.unit[u].gen_enabled,
                   sizeof o->texture.unit[u].gen_enabled);
        }
    }
    /* 2.14.3: while COLOR_MATERIAL is on, the tracked parameters are the
     * current colour, whatever the pop brought back */
    if (s->lighting.color_material)
        material_track_color(ctx);
    framebuffer_select(ctx); /* DRAW_BUFFER, READ_BUFFER */
    ctx->new_state = IL_NEW_ALL;
}
