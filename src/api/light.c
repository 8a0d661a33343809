/* light.c: glLight, glLightModel, glMaterial, glColorMaterial, glShadeModel
 * and their queries (2.14.2, 2.14.3, 6.1.8).
 *
 * Each setter converts its arguments to doubles, validates, then hands them
 * to a small store function that cannot fail. Light positions and spot
 * directions are taken to eye space by the modelview in force now. */
#include "api/api.h"

#include "api/lists.h"

#include "vertex/batch.h"
#include "vertex/transform.h"

#include <string.h>

/* How many values a pname of glLight/glMaterial carries; 0 if unknown. */
int light_pname_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        return 1;
    default: return 0;
    }
}

static int is_color_pname(GLenum pname)
{
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
           pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE;
}

/* Gather n parameters as doubles; integer colours map by table 2.9. */
static void gather_floats(double v[4], const GLfloat *p, int n)
{
    v[0] = v[1] = v[2] = v[3] = 0.0;
    for (int k = 0; k < n; k++)
        v[k] = p[k];
}

static void gather_ints(double v[4], const GLint *p, int n, GLenum pname)
{
    int color = is_color_pname(pname);
    v[0] = v[1] = v[2] = v[3] = 0.0;
    for (int k = 0; k < n; k++)
        v[k] = color ? (double)il_int_to_float(p[k]) : (double)p[k];
}

static void light_store(struct il_context *ctx, struct il_light *l, GLenum pname, const double *v)
{
    switch (pname) {
    case GL_AMBIENT: for (int k = 0; k < 4; k++) l->ambient[k] = (float)v[k]; break;
    case GL_DIFFUSE: for (int k = 0; k < 4; k++) l->diffuse[k] = (float)v[k]; break;
    case GL_SPECULAR: for (int k = 0; k < 4; k++) l->specular[k] = (float)v[k]; break;
    case GL_POSITION: { /* 2.14.2: transformed by the modelview now */
        double p[4] = { (float)v[0], (float)v[1], (float)v[2], (float)v[3] };
        mat4_transform(il_top_modelview(ctx), p, l->position);
        break;
    }
    case GL_SPOT_DIRECTION: { /* by the upper-left 3x3 of the modelview */
        const double *m = il_top_modelview(ctx)->m;
        double d[3] = { (float)v[0], (float)v[1], (float)v[2] };
        for (int r = 0; r < 3; r++)
            l->spot_direction[r] = m[0 * 4 + r] * d[0] + m[1 * 4 + r] * d[1] + m[2 * 4 + r] * d[2];
        break;
    }
    case GL_SPOT_EXPONENT: l->spot_exponent = (float)v[0]; break;
    case GL_SPOT_CUTOFF: l->spot_cutoff = (float)v[0]; break;
    case GL_CONSTANT_ATTENUATION: l->attenuation[0] = (float)v[0]; break;
    case GL_LINEAR_ATTENUATION: l->attenuation[1] = (float)v[0]; break;
    case GL_QUADRATIC_ATTENUATION: l->attenuation[2] = (float)v[0]; break;
    }
    ctx->new_state |= IL_NEW_LIGHTING;
}

/* scalar: called through glLightf/glLighti, which take single values only. */
static void light_set(GLenum light, GLenum pname, const double *v, int scalar)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    int count = light_pname_count(pname);
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + IL_MAX_LIGHTS || count == 0 ||
        (scalar && count != 1)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    float f = (float)v[0];
    switch (pname) { /* the ranges of 2.14.2 (NaN fails every test) */
    case GL_SPOT_EXPONENT:
        if (!(f >= 0.0f && f <= 128.0f)) { il_error(ctx, GL_INVALID_VALUE); return; }
        break;
    case GL_SPOT_CUTOFF:
        if (!((f >= 0.0f && f <= 90.0f) || f == 180.0f)) { il_error(ctx, GL_INVALID_VALUE); return; }
        break;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
        if (!(f >= 0.0f)) { il_error(ctx, GL_INVALID_VALUE); return; }
        break;
    }
    light_store(ctx, &ctx->s.lighting.light[light - GL_LIGHT0], pname, v);
}

void il_glLightf(GLenum light, GLenum pname, GLfloat param)
{
    IL_GET_CONTEXT();
    double v[4] = { param, 0, 0, 0 };
    light_set(light, pname, v, 1);
}

void il_glLighti(GLenum light, GLenum pname, GLint param)
{
    IL_GET_CONTEXT();
    double v[4] = { (double)param, 0, 0, 0 };
    light_set(light, pname, v, 1);
}

void il_glLightfv(GLenum light, GLenum pname, const GLfloat *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    gather_floats(v, params, light_pname_count(pname));
    light_set(light, pname, v, 0);
}

void il_glLightiv(GLenum light, GLenum pname, const GLint *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    gather_ints(v, params, light_pname_count(pname), pname);
    light_set(light, pname, v, 0);
}

/* ---- light model ---- */

int light_model_pname_count(GLenum pname) { return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1; }

static void light_model_set(GLenum pname, const double *v, int scalar)
{
    IL_GET_CONTEXT();
    if (pname == GL_LIGHT_MODEL_COLOR_CONTROL)
        IL_OUTSIDE_BEGIN_END(); /* the colour sum is the rasterizer's */
    else
        IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    struct il_lighting_group *lg = &ctx->s.lighting;
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        if (scalar) break;
        for (int k = 0; k < 4; k++) lg->model_ambient[k] = (float)v[k];
        ctx->new_state |= IL_NEW_LIGHTING;
        return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
        lg->local_viewer = (float)v[0] != 0.0f;
        ctx->new_state |= IL_NEW_LIGHTING;
        return;
    case GL_LIGHT_MODEL_TWO_SIDE:
        lg->two_side = (float)v[0] != 0.0f;
        ctx->new_state |= IL_NEW_LIGHTING;
        return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
        if (v[0] != (double)GL_SINGLE_COLOR && v[0] != (double)GL_SEPARATE_SPECULAR_COLOR) break;
        GLenum e = (GLenum)v[0];
        lg->color_control = e;
        ctx->new_state |= IL_NEW_LIGHTING | IL_NEW_LIGHTING_MODE;
        return;
    }
    }
    il_error(ctx, GL_INVALID_ENUM);
}

void il_glLightModelf(GLenum pname, GLfloat param)
{
    IL_GET_CONTEXT();
    double v[4] = { param, 0, 0, 0 };
    light_model_set(pname, v, 1);
}

void il_glLightModeli(GLenum pname, GLint param)
{
    IL_GET_CONTEXT();
    double v[4] = { (double)param, 0, 0, 0 };
    light_model_set(pname, v, 1);
}

void il_glLightModelfv(GLenum pname, const GLfloat *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    gather_floats(v, params, light_model_pname_count(pname));
    light_model_set(pname, v, 0);
}

void il_glLightModeliv(GLenum pname, const GLint *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    /* the ambient colour maps by table 2.9; the other values are taken as is */
    gather_ints(v, params, pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1,
                pname == GL_LIGHT_MODEL_AMBIENT ? GL_AMBIENT : pname);
    light_model_set(pname, v, 0);
}

/* ---- materials ---- */

int material_pname_count(GLenum pname)
{
    switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_COLOR_INDEXES: return 3;
    case GL_SHININESS: return 1;
    default: return 0;
    }
}

/* Which material colours a COLOR_MATERIAL mode (or a glMaterial pname) names. */
enum { M_AMBIENT = 1, M_DIFFUSE = 2, M_SPECULAR = 4, M_EMISSION = 8 };
static unsigned material_bits(GLenum mode)
{
    switch (mode) {
    case GL_AMBIENT: return M_AMBIENT;
    case GL_DIFFUSE: return M_DIFFUSE;
    case GL_SPECULAR: return M_SPECULAR;
    case GL_EMISSION: return M_EMISSION;
    case GL_AMBIENT_AND_DIFFUSE: return M_AMBIENT | M_DIFFUSE;
    default: return 0;
    }
}

static unsigned face_mask(GLenum face)
{
    return face == GL_FRONT ? 1u : face == GL_BACK ? 2u : face == GL_FRONT_AND_BACK ? 3u : 0u;
}

static void material_store(struct il_material *m, unsigned bits, const float *c)
{
    if (bits & M_AMBIENT) memcpy(m->ambient, c, 4 * sizeof *c);
    if (bits & M_DIFFUSE) memcpy(m->diffuse, c, 4 * sizeof *c);
    if (bits & M_SPECULAR) memcpy(m->specular, c, 4 * sizeof *c);
    if (bits & M_EMISSION) memcpy(m->emission, c, 4 * sizeof *c);
}

void material_track_color(struct il_context *ctx)
{
    struct il_lighting_group *lg = &ctx->s.lighting;
    unsigned faces = face_mask(lg->color_material_face);
    unsigned bits = material_bits(lg->color_material_mode);
    for (int f = 0; f < 2; f++)
        if (faces & (1u << f))
            material_store(&lg->material[f], bits, ctx->s.current.color);
    ctx->new_state |= IL_NEW_LIGHTING;
}

/* glMaterial is allowed between glBegin and glEnd (2.6.3). */
static void material_set(GLenum face, GLenum pname, const double *v, int scalar)
{
    IL_GET_CONTEXT();
    unsigned faces = face_mask(face);
    int count = material_pname_count(pname);
    if (!faces || count == 0 || (scalar && count != 1)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    struct il_lighting_group *lg = &ctx->s.lighting;
    if (pname == GL_SHININESS && !((float)v[0] >= 0.0f && (float)v[0] <= 128.0f)) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    /* vertices given so far are lit with the material they were given with */
    if (ctx->in_begin)
        batch_light_pending(ctx);
    if (pname == GL_SHININESS) {
        float s = (float)v[0];
        for (int f = 0; f < 2; f++)
            if (faces & (1u << f)) lg->material[f].shininess = s;
    } else if (pname == GL_COLOR_INDEXES) {
        for (int f = 0; f < 2; f++)
            if (faces & (1u << f))
                for (int k = 0; k < 3; k++) lg->material[f].color_indexes[k] = (float)v[k];
    } else {
        float c[4] = { (float)v[0], (float)v[1], (float)v[2], (float)v[3] };
        unsigned bits = material_bits(pname);
        unsigned tracked_faces = lg->color_material ? face_mask(lg->color_material_face) : 0;
        unsigned tracked_bits = material_bits(lg->color_material_mode);
        for (int f = 0; f < 2; f++) {
            if (!(faces & (1u << f)))
                continue;
            /* 2.14.3: a tracked parameter follows the current colour only */
            unsigned b = (tracked_faces & (1u << f)) ? bits & ~tracked_bits : bits;
            material_store(&lg->material[f], b, c);
        }
    }
    ctx->new_state |= IL_NEW_LIGHTING;
}

void il_glMaterialf(GLenum face, GLenum pname, GLfloat param)
{
    IL_GET_CONTEXT();
    double v[4] = { param, 0, 0, 0 };
    material_set(face, pname, v, 1);
}

void il_glMateriali(GLenum face, GLenum pname, GLint param)
{
    IL_GET_CONTEXT();
    double v[4] = { (double)param, 0, 0, 0 };
    material_set(face, pname, v, 1);
}

void il_glMaterialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    gather_floats(v, params, material_pname_count(pname));
    material_set(face, pname, v, 0);
}

void il_glMaterialiv(GLenum face, GLenum pname, const GLint *params)
{
    double v[4];
    if (!params)
        return;
    IL_GET_CONTEXT();
    gather_ints(v, params, material_pname_count(pname), pname);
    material_set(face, pname, v, 0);
}

void il_glColorMaterial(GLenum face, GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (!face_mask(face) || !material_bits(mode)) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.lighting.color_material_face = face;
    ctx->s.lighting.color_material_mode = mode;
    if (ctx->s.lighting.color_material)
        material_track_color(ctx);
}

void il_glShadeModel(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_FLAT && mode != GL_SMOOTH) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.lighting.shade_model = mode;
}

/* ---- queries (6.1.8) ---- */

int get_light_values(const struct il_context *ctx, GLenum light, GLenum pname, double v[4], int *is_color)
{
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + IL_MAX_LIGHTS)
        return 0;
    const struct il_light *l = &ctx->s.lighting.light[light - GL_LIGHT0];
    *is_color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
    switch (pname) {
    case GL_AMBIENT: for (int k = 0; k < 4; k++) v[k] = l->ambient[k]; return 4;
    case GL_DIFFUSE: for (int k = 0; k < 4; k++) v[k] = l->diffuse[k]; return 4;
    case GL_SPECULAR: for (int k = 0; k < 4; k++) v[k] = l->specular[k]; return 4;
    case GL_POSITION: for (int k = 0; k < 4; k++) v[k] = l->position[k]; return 4;
    case GL_SPOT_DIRECTION: for (int k = 0; k < 3; k++) v[k] = l->spot_direction[k]; return 3;
    case GL_SPOT_EXPONENT: v[0] = l->spot_exponent; return 1;
    case GL_SPOT_CUTOFF: v[0] = l->spot_cutoff; return 1;
    case GL_CONSTANT_ATTENUATION: v[0] = l->attenuation[0]; return 1;
    case GL_LINEAR_ATTENUATION: v[0] = l->attenuation[1]; return 1;
    case GL_QUADRATIC_ATTENUATION: v[0] = l->attenuation[2]; return 1;
    default: return 0;
    }
}

int get_material_values(const struct il_context *ctx, GLenum face, GLenum pname, double v[4], int *is_color)
{
    if (face != GL_FRONT && face != GL_BACK)
        return 0;
    const struct il_material *m = &ctx->s.lighting.material[face == GL_FRONT ? IL_FRONT : IL_BACK];
    *is_color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
    switch (pname) {
    case GL_AMBIENT: for (int k = 0; k < 4; k++) v[k] = m->ambient[k]; return 4;
    case GL_DIFFUSE: for (int k = 0; k < 4; k++) v[k] = m->diffuse[k]; return 4;
    case GL_SPECULAR: for (int k = 0; k < 4; k++) v[k] = m->specular[k]; return 4;
    case GL_EMISSION: for (int k = 0; k < 4; k++) v[k] = m->emission[k]; return 4;
    case GL_SHININESS: v[0] = m->shininess; return 1;
    case GL_COLOR_INDEXES: for (int k = 0; k < 3; k++) v[k] = m->color_indexes[k]; return 3;
    default: return 0;
    }
}
