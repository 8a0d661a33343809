/* fog.c: glFog (3.10). The fog itself is applied per fragment, from the
 * interpolated eye distance or (FOG_COORD_SRC = FOG_COORD, GL 1.4) the
 * fog coordinate of glFogCoord, in raster/fragment.c; GL_FOG_HINT is
 * recorded and changes nothing: fog is always computed per fragment. */
#include "api/api.h"

#include "api/lists.h"

/* An enum passed as a float (glFogf, glFogfv): 1 if v is a whole number an
 * enum can be, and *e that enum (any other value, NaN and huge ones
 * included, is none). */
static int float_enum(GLfloat v, GLenum *e)
{
    if (!(v >= 0.0f && v < 4294967296.0f) || (GLfloat)(uint32_t)v != v)
        return 0;
    *e = (GLenum)(uint32_t)v;
    return 1;
}

/* How many values a glFog pname carries (commands.txt) */
int fog_pname_count(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }

/* n values (1, or 4 for FOG_COLOR) already converted to float */
static void fog_set(struct il_context *ctx, GLenum pname, const GLfloat *v, int vector)
{
    struct il_fog_group *f = &ctx->s.fog;
    switch (pname) {
    case GL_FOG_MODE: {
        GLenum m = 0;
        if (!float_enum(v[0], &m) || (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2)) {
            il_error(ctx, GL_INVALID_ENUM);
            return;
        }
        f->mode = m;
        return;
    }
    case GL_FOG_DENSITY:
        if (!(v[0] >= 0.0f)) { /* negative (or NaN) */
            il_error(ctx, GL_INVALID_VALUE);
            return;
        }
        f->density = v[0];
        return;
    case GL_FOG_START: f->start = v[0]; return;
    case GL_FOG_END: f->end = v[0]; return;
    case GL_FOG_INDEX: f->index = v[0]; return;
    case GL_FOG_COORD_SRC: { /* GL 1.4 */
        GLenum c = 0;
        if (!float_enum(v[0], &c) || (c != GL_FOG_COORD && c != GL_FRAGMENT_DEPTH))
            break;
        f->coord_src = c;
        return;
    }
    case GL_FOG_COLOR:
        if (!vector)
            break; /* a vector parameter through a scalar call */
        for (int k = 0; k < 4; k++) /* clamped to [0, 1]; NaN to 0 */
            f->color[k] = v[k] != v[k] ? 0.0f : v[k] < 0.0f ? 0.0f : v[k] > 1.0f ? 1.0f : v[k];
        return;
    default:
        break;
    }
    il_error(ctx, GL_INVALID_ENUM);
}

static void fog(GLenum pname, const GLfloat *v, int vector)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    fog_set(ctx, pname, v, vector);
}

void il_glFogf(GLenum pname, GLfloat param) { fog(pname, &param, 0); }
void il_glFogi(GLenum pname, GLint param)
{
    const GLfloat v = (GLfloat)param;
    fog(pname, &v, 0);
}

void il_glFogfv(GLenum pname, const GLfloat *params)
{
    if (params)
        fog(pname, params, 1);
}

void il_glFogiv(GLenum pname, const GLint *params)
{
    if (!params)
        return;
    GLfloat v[4] = { (GLfloat)params[0], 0, 0, 0 };
    if (pname == GL_FOG_COLOR) /* table 2.9: integers map linearly onto [-1, 1] */
        for (int k = 0; k < 4; k++)
            v[k] = (GLfloat)((2.0 * params[k] + 1.0) / 4294967295.0);
    fog(pname, v, 1);
}
