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

IL_EXPORT void GLAPIENTRY glCullFace(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_CULLFACE, IL_A_E(mode));
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.polygon.cull_mode = mode;
}

IL_EXPORT void GLAPIENTRY glFrontFace(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_FRONTFACE, IL_A_E(mode));
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_CW && mode != GL_CCW) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.polygon.front_face = mode;
}

IL_EXPORT void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_POLYGONMODE, IL_A_E(face), IL_A_E(mode));
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
        (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (face != GL_BACK) ctx->s.polygon.mode[0] = mode;
    if (face != GL_FRONT) ctx->s.polygon.mode[1] = mode;
}

IL_EXPORT void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_POLYGONOFFSET, IL_A_F(factor), IL_A_F(units));
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    ctx->s.polygon.offset_factor = factor;
    ctx->s.polygon.offset_units = units;
}

IL_EXPORT void GLAPIENTRY glLineWidth(GLfloat width)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_LINEWIDTH, IL_A_F(width));
    IL_OUTSIDE_BEGIN_END();
    if (!(width > 0.0f)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->s.line.width = width;
}

IL_EXPORT void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_LINESTIPPLE, IL_A_I(factor), IL_A_U(pattern));
    IL_OUTSIDE_BEGIN_END();
    ctx->s.line.stipple_repeat = factor < 1 ? 1 : factor > 256 ? 256 : factor; /* clamped (3.4.2) */
    ctx->s.line.stipple_pattern = pattern;
}

/* 3.3, GL 1.4: the point parameters. v: 1 value, or 3 for the attenuation */
static void point_parameter(GLenum pname, const GLfloat *v, int vector)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_POINTPARAMETER, IL_A_E(pname), IL_A_I(vector), IL_A_F(v[0]),
                   IL_A_F(vector && pname == GL_POINT_DISTANCE_ATTENUATION ? v[1] : 0),
                   IL_A_F(vector && pname == GL_POINT_DISTANCE_ATTENUATION ? v[2] : 0));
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

IL_EXPORT void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) { point_parameter(pname, &param, 0); }
IL_EXPORT void GLAPIENTRY glPointParameteri(GLenum pname, GLint param)
{
    const GLfloat f = (GLfloat)param;
    point_parameter(pname, &f, 0);
}
IL_EXPORT void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat *params)
{
    if (params) {
        GLfloat v[3] = { params[0], 0, 0 };
        if (pname == GL_POINT_DISTANCE_ATTENUATION) { v[1] = params[1]; v[2] = params[2]; }
        point_parameter(pname, v, 1);
    }
}
IL_EXPORT void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint *params)
{
    if (params) {
        GLfloat v[3] = { (GLfloat)params[0], 0, 0 };
        if (pname == GL_POINT_DISTANCE_ATTENUATION) { v[1] = (GLfloat)params[1]; v[2] = (GLfloat)params[2]; }
        point_parameter(pname, v, 1);
    }
}
IL_EXPORT void GLAPIENTRY glPointParameterfARB(GLenum pname, GLfloat param) { glPointParameterf(pname, param); }
IL_EXPORT void GLAPIENTRY glPointParameterfvARB(GLenum pname, const GLfloat *params) { glPointParameterfv(pname, params); }
IL_EXPORT void GLAPIENTRY glPointParameterfEXT(GLenum pname, GLfloat param) { glPointParameterf(pname, param); }
IL_EXPORT void GLAPIENTRY glPointParameterfvEXT(GLenum pname, const GLfloat *params) { glPointParameterfv(pname, params); }

IL_EXPORT void GLAPIENTRY glPointSize(GLfloat size)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_POINTSIZE, IL_A_F(size));
    IL_OUTSIDE_BEGIN_END();
    if (!(size > 0.0f)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->s.point.size = size;
}

IL_EXPORT void GLAPIENTRY glDepthFunc(GLenum func)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_DEPTHFUNC, IL_A_E(func));
    IL_OUTSIDE_BEGIN_END();
    if (!is_compare_func(func)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.depth.func = func;
}

IL_EXPORT void GLAPIENTRY glDepthMask(GLboolean flag)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_DEPTHMASK, IL_A_U(flag));
    IL_OUTSIDE_BEGIN_END();
    ctx->s.depth.mask = flag ? GL_TRUE : GL_FALSE;
}

IL_EXPORT void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_COLORMASK, IL_A_U(r), IL_A_U(g), IL_A_U(b), IL_A_U(a));
    IL_OUTSIDE_BEGIN_END();
    GLboolean *m = ctx->s.color.mask;
    m[0] = r ? GL_TRUE : GL_FALSE; m[1] = g ? GL_TRUE : GL_FALSE;
    m[2] = b ? GL_TRUE : GL_FALSE; m[3] = a ? GL_TRUE : GL_FALSE;
}

/* 2.12: the plane is taken to eye space by the inverse of the modelview in
 * force now: p_eye = p M^-1. */
IL_EXPORT void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble *equation)
{
    IL_GET_CONTEXT();
    if (equation)
        IL_LIST_RECORD(ctx, OP_CLIPPLANE, IL_A_E(plane), IL_A_D(equation[0]), IL_A_D(equation[1]),
                       IL_A_D(equation[2]), IL_A_D(equation[3]));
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

IL_EXPORT void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble *equation)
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

IL_EXPORT void GLAPIENTRY glProvokingVertex(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_LIST_RECORD(ctx, OP_PROVOKINGVERTEX, IL_A_E(mode));
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.lighting.provoking_vertex = mode;
}

IL_EXPORT void GLAPIENTRY glProvokingVertexEXT(GLenum mode) { glProvokingVertex(mode); }

/* 3.5.2: the 32 x 32 polygon stipple, unpacked like a glBitmap image */
IL_EXPORT void GLAPIENTRY glPolygonStipple(const GLubyte *mask)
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

IL_EXPORT void GLAPIENTRY glGetPolygonStipple(GLubyte *mask)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mask)
        pack_bitmap(&ctx->client.pack, 32, 32, ctx->s.stipple.pattern, mask);
}
