/* feedback.c: glRenderMode, feedback (5.3) and selection (5.2).
 *
 * In FEEDBACK and SELECT mode the pipeline hands its clipped, projected
 * primitives to the sinks below instead of the rasterizer. */
#include "api/api.h"

#include "api/lists.h"

#include "core/math.h"
#include "vertex/pipeline.h"

#include <string.h>

/* ---- feedback ---- */

static void fb_put(struct il_context *ctx, GLfloat v)
{
    struct il_feedback *f = &ctx->feedback;
    if (f->count < f->size)
        f->buffer[f->count] = v;
    else
        f->overflow = GL_TRUE;
    if (f->count < 0x7fffffff)
        f->count++;
}

/* 5.3, table 5.2: the values of one vertex for the buffer's type */
static void fb_vertex(struct il_context *ctx, const struct il_wvert *v)
{
    GLenum t = ctx->feedback.type;
    fb_put(ctx, (GLfloat)v->x);
    fb_put(ctx, (GLfloat)v->y);
    if (t != GL_2D)
        fb_put(ctx, (GLfloat)v->z);
    if (t == GL_4D_COLOR_TEXTURE)
        fb_put(ctx, (GLfloat)v->w);
    if (t == GL_3D_COLOR || t == GL_3D_COLOR_TEXTURE || t == GL_4D_COLOR_TEXTURE)
        for (int k = 0; k < 4; k++) fb_put(ctx, v->color[0][k]);
    if (t == GL_3D_COLOR_TEXTURE || t == GL_4D_COLOR_TEXTURE)
        for (int k = 0; k < 4; k++) fb_put(ctx, v->tex[0][k]); /* unit 0's (5.3) */
}

static void feedback_point(struct il_context *ctx, const struct il_wvert *v, double zoffset)
{
    (void)zoffset; /* polygon offset moves fragments, not vertices (3.5.5) */
    fb_put(ctx, (GLfloat)GL_POINT_TOKEN);
    fb_vertex(ctx, v);
}

static void feedback_line(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                          int first, double zoffset)
{
    (void)zoffset;
    fb_put(ctx, (GLfloat)(first ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    fb_vertex(ctx, a);
    fb_vertex(ctx, b);
}

static void feedback_polygon(struct il_context *ctx, const struct il_wvert *v, int n, double zoffset)
{
    (void)zoffset;
    fb_put(ctx, (GLfloat)GL_POLYGON_TOKEN);
    fb_put(ctx, (GLfloat)n);
    for (int i = 0; i < n; i++)
        fb_vertex(ctx, &v[i]);
}

/* 5.3: a vertex's texture coordinates are unit 0's, texturing or not */
static unsigned feedback_reads(const struct il_context *ctx)
{
    (void)ctx;
    return IL_SINK_READS_ALL | IL_SINK_READS_TEX0;
}

static const struct il_sink feedback_sink = {
    .point = feedback_point, .line = feedback_line, .polygon = feedback_polygon, .reads = feedback_reads,
};

/* 5.3: glBitmap, glDrawPixels and glCopyPixels write a token and the
 * raster position as a vertex */
void feedback_raster_token(struct il_context *ctx, GLenum token)
{
    const struct il_current_group *c = &ctx->s.current;
    struct il_wvert v;
    v.x = c->raster_position[0];
    v.y = c->raster_position[1];
    v.z = c->raster_position[2];
    v.w = c->raster_position[3];
    memcpy(v.color[0], c->raster_color, sizeof v.color[0]);
    memcpy(v.color[1], c->raster_secondary, sizeof v.color[1]);
    memcpy(v.tex, c->raster_texcoord, sizeof v.tex);
    v.edge = 1;
    fb_put(ctx, (GLfloat)token);
    fb_vertex(ctx, &v);
}

/* ---- selection ---- */

static void select_hit(struct il_context *ctx, double z)
{
    struct il_select *s = &ctx->select;
    if (!s->hit) {
        s->hit = GL_TRUE;
        s->zmin = s->zmax = z;
    }
    if (z < s->zmin) s->zmin = z;
    if (z > s->zmax) s->zmax = z;
}

static void select_point(struct il_context *ctx, const struct il_wvert *v, double zoffset)
{
    (void)zoffset;
    select_hit(ctx, v->z);
}

static void select_line(struct il_context *ctx, const struct il_wvert *a, const struct il_wvert *b,
                        int first, double zoffset)
{
    (void)first; (void)zoffset;
    select_hit(ctx, a->z);
    select_hit(ctx, b->z);
}

static void select_polygon(struct il_context *ctx, const struct il_wvert *v, int n, double zoffset)
{
    (void)zoffset;
    for (int i = 0; i < n; i++)
        select_hit(ctx, v[i].z);
}

static const struct il_sink select_sink = { .point = select_point, .line = select_line, .polygon = select_polygon };

void select_raster_hit(struct il_context *ctx, double z) { select_hit(ctx, z); }

static void sel_put(struct il_context *ctx, GLuint v)
{
    struct il_select *s = &ctx->select;
    if (s->count < s->size)
        s->buffer[s->count++] = v;
    else
        s->overflow = GL_TRUE;
}

/* 5.2: z in [0,1] as an unsigned integer scaled by 2^32 - 1 */
static GLuint depth_to_uint(double z)
{
    double v = il_floor(il_clamp01(z) * 4294967295.0 + 0.5);
    return v >= 4294967295.0 ? 0xffffffffu : (GLuint)v;
}

/* Write the pending hit record, if there was a hit since the last one. */
static void select_flush(struct il_context *ctx)
{
    struct il_select *s = &ctx->select;
    if (!s->hit)
        return;
    /* written as far as the buffer allows; beyond it, overflow (5.2) */
    sel_put(ctx, (GLuint)s->depth);
    sel_put(ctx, depth_to_uint(s->zmin));
    sel_put(ctx, depth_to_uint(s->zmax));
    for (int i = 0; i < s->depth; i++)
        sel_put(ctx, s->names[i]);
    s->hits++;
    s->hit = GL_FALSE;
}

/* ---- API ---- */

GLint il_glRenderMode(GLenum mode)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    if (mode != GL_RENDER && mode != GL_FEEDBACK && mode != GL_SELECT) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    /* 5.2, 5.3: entering a mode needs its buffer */
    if ((mode == GL_SELECT && !ctx->select.buffer) || (mode == GL_FEEDBACK && !ctx->feedback.buffer)) {
        il_error(ctx, GL_INVALID_OPERATION);
        return 0;
    }
    GLint result = 0;
    switch (ctx->render_mode) { /* leaving the current mode */
    case GL_SELECT:
        select_flush(ctx);
        result = ctx->select.overflow ? -1 : ctx->select.hits;
        break;
    case GL_FEEDBACK:
        result = ctx->feedback.overflow ? -1 : ctx->feedback.count;
        break;
    }
    ctx->render_mode = mode;
    ctx->sink = mode == GL_FEEDBACK ? &feedback_sink : mode == GL_SELECT ? &select_sink : NULL;
    ctx->new_state |= IL_NEW_RENDER_MODE;
    if (mode == GL_SELECT) {
        ctx->select.count = 0;
        ctx->select.hits = 0;
        ctx->select.overflow = GL_FALSE;
        ctx->select.hit = GL_FALSE;
        ctx->select.depth = 0;
    } else if (mode == GL_FEEDBACK) {
        ctx->feedback.count = 0;
        ctx->feedback.overflow = GL_FALSE;
    }
    return result;
}

void il_glFeedbackBuffer(GLsizei size, GLenum type, GLfloat *buffer)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
        type != GL_4D_COLOR_TEXTURE) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (size < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->render_mode == GL_FEEDBACK) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->feedback.buffer = buffer;
    ctx->feedback.size = buffer ? size : 0;
    ctx->feedback.type = type;
    ctx->feedback.count = 0;
}

void il_glPassThrough(GLfloat token)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->render_mode == GL_FEEDBACK) {
        fb_put(ctx, (GLfloat)GL_PASS_THROUGH_TOKEN);
        fb_put(ctx, token);
    }
}

void il_glSelectBuffer(GLsizei size, GLuint *buffer)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (size < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (ctx->render_mode == GL_SELECT) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->select.buffer = buffer;
    ctx->select.size = buffer ? size : 0;
}

/* The name-stack commands act only in SELECT mode (5.2). */
void il_glInitNames(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->render_mode != GL_SELECT)
        return;
    select_flush(ctx);
    ctx->select.depth = 0;
}

void il_glLoadName(GLuint name)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->render_mode != GL_SELECT)
        return;
    if (ctx->select.depth == 0) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    select_flush(ctx);
    ctx->select.names[ctx->select.depth - 1] = name;
}

void il_glPushName(GLuint name)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->render_mode != GL_SELECT)
        return;
    if (ctx->select.depth >= IL_MAX_NAME_DEPTH) {
        il_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    select_flush(ctx);
    ctx->select.names[ctx->select.depth++] = name;
}

void il_glPopName(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->render_mode != GL_SELECT)
        return;
    if (ctx->select.depth == 0) {
        il_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    select_flush(ctx);
    ctx->select.depth--;
}
