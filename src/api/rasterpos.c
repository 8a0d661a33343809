/* rasterpos.c: glRasterPos (2.13).
 *
 * The raster position goes through the same vertex stage as any vertex: a
 * batch of one, transformed, lit with the front colour, clip-tested and
 * mapped to the window. */
#include "api/api.h"

#include "api/lists.h"

#include "core/math.h"
#include "vertex/light.h"
#include "vertex/pipeline.h"
#include "vertex/texgen.h"
#include "vertex/transform.h"
#include "vertex/validate.h"

static void raster_pos(float x, float y, float z, float w)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (ctx->new_state) /* the lighting and the normal matrix */
        validate_draw(ctx);
    struct il_current_group *cur = &ctx->s.current;

    double ex, ey, ez, ew;
    transform_points(il_top_modelview(ctx), 1, &x, &y, &z, &w, &ex, &ey, &ez, &ew);
    double eye[4] = { ex, ey, ez, ew }, clip[4];
    mat4_transform(il_top_projection(ctx), eye, clip);

    /* 2.13: outside the clip volume, the raster position becomes invalid */
    double cw = clip[3];
    if (!pipeline_in_volume(ctx, clip)) {
        cur->raster_valid = GL_FALSE;
        return;
    }

    /* a point: V = (x/w, y/w, z/w) in eye space */
    double vx = ex, vy = ey, vz = ez;
    if (ew != 0.0 && ew != 1.0) { vx /= ew; vy /= ew; vz /= ew; }

    if (ctx->s.lighting.lighting) {
        double nx, ny, nz;
        transform_normals(&ctx->derived, ctx->s.transform.rescale_normal,
                          ctx->s.transform.normalize, 1, &cur->normal[0], &cur->normal[1],
                          &cur->normal[2], &nx, &ny, &nz);
        struct il_lit_out out = { .want_back = 0 };
        for (int k = 0; k < 4; k++) {
            out.color[IL_FRONT][0][k] = &cur->raster_color[k];
            out.color[IL_FRONT][1][k] = &cur->raster_secondary[k];
        }
        light_eval_batch(&ctx->derived, 1, &vx, &vy, &vz, &nx, &ny, &nz, &out);
    } else {
        for (int k = 0; k < 4; k++) {
            cur->raster_color[k] = (float)il_clamp01(cur->color[k]);
            cur->raster_secondary[k] = (float)il_clamp01(cur->secondary_color[k]);
        }
    }

    double win[3];
    pipeline_window(ctx, clip, win);
    cur->raster_position[0] = (float)win[0];
    cur->raster_position[1] = (float)win[1];
    cur->raster_position[2] = (float)win[2];
    cur->raster_position[3] = (float)cw;
    cur->raster_distance = ctx->s.fog.coord_src == GL_FOG_COORD ? cur->fog_coord /* 2.13 */
                         : (float)il_sqrt(vx * vx + vy * vy + vz * vz);
    cur->raster_valid = GL_TRUE;
    /* 2.13: each unit's texture coordinates, generated and through its
     * texture matrix as a vertex's are */
    double obj[4] = { x, y, z, w };
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        texcoord_compute(ctx, u, obj, eye, cur->normal, cur->texcoord[u], cur->raster_texcoord[u]);
    if (ctx->render_mode == GL_SELECT) /* 5.2: a valid raster position is a hit */
        select_raster_hit(ctx, cur->raster_position[2]);
}

/* Every variant is glRasterPos4f, which a list compiles (commands.txt). */
void il_glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { raster_pos(x, y, z, w); }

#define RASTERPOS_FUNCS(S, T)                                                                 \
    void il_glRasterPos2##S(T x, T y) { call_glRasterPos4f((float)x, (float)y, 0.0f, 1.0f); } \
    void il_glRasterPos3##S(T x, T y, T z)                                                    \
    { call_glRasterPos4f((float)x, (float)y, (float)z, 1.0f); }                               \
    void il_glRasterPos2##S##v(const T *v)                                                    \
    { if (v) call_glRasterPos4f((float)v[0], (float)v[1], 0.0f, 1.0f); }                      \
    void il_glRasterPos3##S##v(const T *v)                                                    \
    { if (v) call_glRasterPos4f((float)v[0], (float)v[1], (float)v[2], 1.0f); }               \
    void il_glRasterPos4##S##v(const T *v)                                                    \
    { if (v) call_glRasterPos4f((float)v[0], (float)v[1], (float)v[2], (float)v[3]); }
#define RASTERPOS_4(S, T)                       \
    void il_glRasterPos4##S(T x, T y, T z, T w) \
    { call_glRasterPos4f((float)x, (float)y, (float)z, (float)w); }

RASTERPOS_FUNCS(s, GLshort)
RASTERPOS_FUNCS(i, GLint)
RASTERPOS_FUNCS(f, GLfloat)
RASTERPOS_FUNCS(d, GLdouble)
RASTERPOS_4(s, GLshort)
RASTERPOS_4(i, GLint)
RASTERPOS_4(d, GLdouble)
