/* rasterstate.c: the state that controls rasterization and the depth and
 * colour writes: glCullFace, glFrontFace, glPolygonMode, glPolygonOffset
 * (3.5), glLineWidth, glLineStipple (3.4), glPointSize (3.3), glDepthFunc,
 * glDepthMask, glColorMask (4.1, 4.2), glClipPlane (2.12) and
 * glProvokingVertex (ARB/EXT_provoking_vertex). */
#include "api/api.h"

#include "api/lists.h"

#include "vertex/transform.h"

#include <stdlib.h>
#include <string.h>

void il_glCullFace(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.polygon.cull_mode = mode;
}

void il_glFrontFace(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_CW && mode != GL_CCW) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.polygon.front_face = mode;
}

void il_glPolygonMode(GLenum face, GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (face != GL_BACK) ctx->s.polygon.mode[0] = mode;
    if (face != GL_FRONT) ctx->s.polygon.mode[1] = mode;
    ctx->new_state |= IL_NEW_POLYGON;
}

void il_glPolygonOffset(GLfloat factor, GLfloat units)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    ctx->s.polygon.offset_factor = factor;
    ctx->s.polygon.offset_units = units;
}

void il_glLineWidth(GLfloat width)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!(width > 0.0f)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->s.line.width = width;
}

void il_glLineStipple(GLint factor, GLushort pattern)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.line.stipple_repeat = factor < 1 ? 1 : factor > 256 ? 256 : factor; /* clamped (3.4.2) */
    ctx->s.line.stipple_pattern = pattern;
}

/* How many values a glPointParameter pname carries (commands.txt) */
int point_pname_count(GLenum pname) { return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1; }

/* 3.3, GL 1.4: the point parameters. v: 1 value, or 3 for the attenuation */
static void point_parameter(GLenum pname, const GLfloat *v, int vector)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    struct il_point_group *p = &ctx->s.point;
    switch (pname) {
    case GL_POINT_SIZE_MIN: case GL_POINT_SIZE_MAX: case GL_POINT_FADE_THRESHOLD_SIZE:
        if (!(v[0] >= 0.0f)) {
            il_error(ctx, GL_INVALID_VALUE);
            return;
        }
        *(pname == GL_POINT_SIZE_MIN ? &p->size_min : pname == GL_POINT_SIZE_MAX ? &p->size_max : &p->fade_threshold) = v[0];
        return;
    case GL_POINT_DISTANCE_ATTENUATION:
        if (!vector)
            break;
        for (int k = 0; k < 3; k++) p->attenuation[k] = v[k];
        return;
    default:
        break;
    }
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glPointParameterf(GLenum pname, GLfloat param) { point_parameter(pname, &param, 0); }
void il_glPointParameteri(GLenum pname, GLint param)
{
    const GLfloat f = (GLfloat)param;
    point_parameter(pname, &f, 0);
}
void il_glPointParameterfv(GLenum pname, const GLfloat *params)
{
    if (params) {
        GLfloat v[3] = { params[0], 0, 0 };
        if (pname == GL_POINT_DISTANCE_ATTENUATION) { v[1] = params[1]; v[2] = params[2]; }
        point_parameter(pname, v, 1);
    }
}
void il_glPointParameteriv(GLenum pname, const GLint *params)
{
    if (params) {
        GLfloat v[3] = { (GLfloat)params[0], 0, 0 };
        if (pname == GL_POINT_DISTANCE_ATTENUATION) { v[1] = (GLfloat)params[1]; v[2] = (GLfloat)params[2]; }
        point_parameter(pname, v, 1);
    }
}
void il_glPointParameterfARB(GLenum pname, GLfloat param) { call_glPointParameterf(pname, param); }
void il_glPointParameterfvARB(GLenum pname, const GLfloat *params) { call_glPointParameterfv(pname, params); }
void il_glPointParameterfEXT(GLenum pname, GLfloat param) { call_glPointParameterf(pname, param); }
void il_glPointParameterfvEXT(GLenum pname, const GLfloat *params) { call_glPointParameterfv(pname, params); }

void il_glPointSize(GLfloat size)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!(size > 0.0f)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->s.point.size = size;
}

void il_glDepthFunc(GLenum func)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (!is_compare_func(func)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.depth.func = func;
}

void il_glDepthMask(GLboolean flag)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    ctx->s.depth.mask = flag ? GL_TRUE : GL_FALSE;
}

void il_glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    GLboolean *m = ctx->s.color.mask;
    m[0] = r ? GL_TRUE : GL_FALSE; m[1] = g ? GL_TRUE : GL_FALSE;
    m[2] = b ? GL_TRUE : GL_FALSE; m[3] = a ? GL_TRUE : GL_FALSE;
}

/* 2.12: the plane is taken to eye space by the inverse of the modelview in
 * force now: p_eye = p M^-1. */
void il_glClipPlane(GLenum plane, const GLdouble *equation)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + IL_MAX_CLIP_PLANES) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (!equation)
        return;
    il_mat4 inv;
    double *out = ctx->s.transform.clip_plane[plane - GL_CLIP_PLANE0];
    if (!mat4_inverse(il_top_modelview(ctx), &inv)) {
        memset(out, 0, 4 * sizeof *out); /* singular: no point is clipped by 0 >= 0 */
        return;
    }
    for (int c = 0; c < 4; c++) /* row vector times the inverse */
        out[c] = equation[0] * inv.m[c * 4 + 0] + equation[1] * inv.m[c * 4 + 1] +
                 equation[2] * inv.m[c * 4 + 2] + equation[3] * inv.m[c * 4 + 3];
}

void il_glGetClipPlane(GLenum plane, GLdouble *equation)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + IL_MAX_CLIP_PLANES) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (equation)
        memcpy(equation, ctx->s.transform.clip_plane[plane - GL_CLIP_PLANE0], 4 * sizeof *equation);
}

void il_glProvokingVertex(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.lighting.provoking_vertex = mode;
}

void il_glProvokingVertexEXT(GLenum mode) { call_glProvokingVertex(mode); }

/* 3.5.2: the 32 x 32 polygon stipple, unpacked like a glBitmap image */
void il_glPolygonStipple(const GLubyte *mask)
{
    IL_GET_CONTEXT();
    if (!il_recording(ctx))
        IL_OUTSIDE_BEGIN_END();
    if (!mask)
        return; /* nothing to read: the spec names no error */
    GLubyte *bits = unpack_bitmap(&ctx->client.unpack, 32, 32, mask);
    if (!bits) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    union il_arg arg = { .p = NULL };
    if (!il_recording(ctx) || !list_record_blob(ctx, OP_POLYGONSTIPPLE, 1, &arg, 0, bits, sizeof ctx->s.stipple.pattern))
        memcpy(ctx->s.stipple.pattern, bits, sizeof ctx->s.stipple.pattern);
    free(bits);
}

void il_glGetPolygonStipple(GLubyte *mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mask)
        pack_bitmap(&ctx->client.pack, 32, 32, ctx->s.stipple.pattern, mask);
}
