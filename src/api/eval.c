/* eval.c: evaluators (5.1): glMap1, glMap2, glEvalCoord, glEvalPoint,
 * glMapGrid, glEvalMesh, glGetMap, and GL_AUTO_NORMAL.
 *
 * A map is a Bezier curve or tensor-product patch over [u1, u2] (x [v1, v2])
 * of its control points, evaluated by de Casteljau in double. Evaluation
 * acts as glColor/glNormal/glTexCoord/glVertex would, with the evaluated
 * values; the current colour, normal and texture coordinates are restored
 * afterwards, so they are not changed (5.1). */
#include "api/api.h"

#include "core/math.h"

#include <stdlib.h>
#include <string.h>

static const struct { GLenum t1, t2; int k; } maps[IL_MAP_COUNT] = {
    { GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_3, 3 }, { GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_4, 4 },
    { GL_MAP1_INDEX, GL_MAP2_INDEX, 1 }, { GL_MAP1_COLOR_4, GL_MAP2_COLOR_4, 4 },
    { GL_MAP1_NORMAL, GL_MAP2_NORMAL, 3 }, { GL_MAP1_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_1, 1 },
    { GL_MAP1_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_2, 2 }, { GL_MAP1_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_3, 3 },
    { GL_MAP1_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_4, 4 },
};

/* Table 6.25: each map starts as one control point of these values. */
static const double initial[IL_MAP_COUNT][4] = { { 0, 0, 0 }, { 0, 0, 0, 1 }, { 1 }, { 1, 1, 1, 1 },
                                                 { 0, 0, 1 }, { 0 }, { 0, 0 }, { 0, 0, 0 }, { 0, 0, 0, 1 } };

/* The map a target names, and whether it is 2-dimensional; -1 if none. */
static int map_of(GLenum target, int *two)
{
    for (int i = 0; i < IL_MAP_COUNT; i++) {
        if (maps[i].t1 == target) { *two = 0; return i; }
        if (maps[i].t2 == target) { *two = 1; return i; }
    }
    return -1;
}

GLboolean *eval_enable_flag(struct il_state *s, GLenum cap)
{
    int two, m = map_of(cap, &two);
    if (m < 0)
        return cap == GL_AUTO_NORMAL ? &s->eval.auto_normal : NULL;
    return two ? &s->eval.map2[m] : &s->eval.map1[m];
}

/* ---- defining maps ---- */

/* Give map a copy of uorder x vorder control points and its domain. */
static void store_map(struct il_context *ctx, struct il_map *map, int k, int uorder, int vorder,
                      const double *points, const double domain[4])
{
    size_t n = (size_t)uorder * (size_t)vorder * (size_t)k;
    double *copy = malloc(n * sizeof *copy);
    if (!copy) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return;
    }
    memcpy(copy, points, n * sizeof *copy);
    free(map->points);
    map->points = copy;
    map->uorder = uorder;
    map->vorder = vorder;
    map->u1 = domain[0]; map->u2 = domain[1]; map->v1 = domain[2]; map->v2 = domain[3];
}

void eval_map1(struct il_context *ctx, GLenum target, double u1, double u2, int order, const double *points)
{
    int two, m = map_of(target, &two);
    const double domain[4] = { u1, u2, ctx->map1[m].v1, ctx->map1[m].v2 };
    store_map(ctx, &ctx->map1[m], maps[m].k, order, 1, points, domain);
}

void eval_map2(struct il_context *ctx, GLenum target, double u1, double u2, int uorder, double v1, double v2,
               int vorder, const double *points)
{
    int two, m = map_of(target, &two);
    const double domain[4] = { u1, u2, v1, v2 };
    store_map(ctx, &ctx->map2[m], maps[m].k, uorder, vorder, points, domain);
}

/* Validate and pack a glMap1/glMap2 call's points; NULL on error. */
static double *pack_points(struct il_context *ctx, int m, int uorder, int ustride, int vorder, int vstride,
                           const float *pf, const double *pd)
{
    int k = maps[m].k;
    size_t n = (size_t)uorder * (size_t)vorder * (size_t)k;
    double *out = malloc(n * sizeof *out + 1);
    if (!out) {
        il_error(ctx, GL_OUT_OF_MEMORY);
        return NULL;
    }
    for (int i = 0; i < uorder; i++)
        for (int j = 0; j < vorder; j++)
            for (int c = 0; c < k; c++) {
                size_t src = (size_t)i * (size_t)ustride + (size_t)j * (size_t)vstride + (size_t)c;
                out[((size_t)i * (size_t)vorder + (size_t)j) * (size_t)k + (size_t)c] = pf ? pf[src] : pd[src];
            }
    return out;
}

static void map1(GLenum target, double u1, double u2, GLint stride, GLint order, const float *pf, const double *pd)
{
    IL_GET_CONTEXT();
    if (!il_recording(ctx))
        IL_OUTSIDE_BEGIN_END();
    int two, m = map_of(target, &two);
    if (m < 0 || two) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (u1 == u2 || stride < maps[m].k || order < 1 || order > IL_MAX_EVAL_ORDER) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!pf && !pd)
        return;
    double *pts = pack_points(ctx, m, order, stride, 1, 0, pf, pd);
    if (!pts)
        return;
    if (il_recording(ctx)) {
        size_t bytes = (size_t)order * (size_t)maps[m].k * sizeof(double);
        void *copy = list_alloc(ctx, bytes);
        if (copy) {
            memcpy(copy, pts, bytes);
            union il_arg a[5] = { { .e = target }, { .d = u1 }, { .d = u2 }, { .i = order }, { .p = copy } };
            list_record(ctx, OP_MAP1, 5, a);
        }
        if (ctx->list_mode == GL_COMPILE) {
            free(pts);
            return;
        }
    }
    eval_map1(ctx, target, u1, u2, order, pts);
    free(pts);
}

void il_glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat *points)
{ map1(target, u1, u2, stride, order, points, NULL); }
void il_glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble *points)
{ map1(target, u1, u2, stride, order, NULL, points); }

static void map2(GLenum target, double u1, double u2, GLint ustride, GLint uorder, double v1, double v2,
                 GLint vstride, GLint vorder, const float *pf, const double *pd)
{
    IL_GET_CONTEXT();
    if (!il_recording(ctx))
        IL_OUTSIDE_BEGIN_END();
    int two, m = map_of(target, &two);
    if (m < 0 || !two) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    if (u1 == u2 || v1 == v2 || ustride < maps[m].k || vstride < maps[m].k || uorder < 1 ||
        uorder > IL_MAX_EVAL_ORDER || vorder < 1 || vorder > IL_MAX_EVAL_ORDER) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (!pf && !pd)
        return;
    double *pts = pack_points(ctx, m, uorder, ustride, vorder, vstride, pf, pd);
    if (!pts)
        return;
    if (il_recording(ctx)) {
        size_t bytes = (size_t)uorder * (size_t)vorder * (size_t)maps[m].k * sizeof(double);
        void *copy = list_alloc(ctx, bytes);
        if (copy) {
            memcpy(copy, pts, bytes);
            union il_arg a[8] = { { .e = target }, { .d = u1 }, { .d = u2 }, { .i = uorder },
                                  { .d = v1 }, { .d = v2 }, { .i = vorder }, { .p = copy } };
            list_record(ctx, OP_MAP2, 8, a);
        }
        if (ctx->list_mode == GL_COMPILE) {
            free(pts);
            return;
        }
    }
    eval_map2(ctx, target, u1, u2, uorder, v1, v2, vorder, pts);
    free(pts);
}

void il_glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
                                  GLfloat v2, GLint vstride, GLint vorder, const GLfloat *points)
{ map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points, NULL); }
void il_glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                                  GLdouble v2, GLint vstride, GLint vorder, const GLdouble *points)
{ map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, NULL, points); }

/* ---- evaluation ---- */

/* de Casteljau on n points of k components spaced by stride; with d, also
 * the derivative with respect to t. */
static void bezier(const double *p, int n, size_t stride, int k, double t, double *out, double *d)
{
    double tmp[IL_MAX_EVAL_ORDER][4];
    for (int i = 0; i < n; i++)
        for (int c = 0; c < k; c++) tmp[i][c] = p[(size_t)i * stride + (size_t)c];
    for (int level = n - 1; level > 0; level--) {
        if (level == 1 && d)
            for (int c = 0; c < k; c++) d[c] = (double)(n - 1) * (tmp[1][c] - tmp[0][c]);
        for (int i = 0; i < level; i++)
            for (int c = 0; c < k; c++) tmp[i][c] = tmp[i][c] + t * (tmp[i + 1][c] - tmp[i][c]);
    }
    if (n == 1 && d)
        for (int c = 0; c < k; c++) d[c] = 0.0;
    for (int c = 0; c < k; c++) out[c] = tmp[0][c];
}

/* Map index mi of ctx->map1 at u; an undefined map is its initial point. */
static int eval1(const struct il_context *ctx, int mi, double u, double *out)
{
    const struct il_map *m = &ctx->map1[mi];
    int k = maps[mi].k;
    if (!m->points)
        memcpy(out, initial[mi], (size_t)k * sizeof *out);
    else
        bezier(m->points, m->uorder, (size_t)k, k, (u - m->u1) / (m->u2 - m->u1), out, NULL);
    return 1;
}

/* Map index mi of ctx->map2 at (u, v), with the partial derivatives if du
 * and dv are given. */
static int eval2(const struct il_context *ctx, int mi, double u, double v, double *out, double *du, double *dv)
{
    const struct il_map *m = &ctx->map2[mi];
    int k = maps[mi].k;
    if (!m->points) {
        memcpy(out, initial[mi], (size_t)k * sizeof *out);
        if (du) memset(du, 0, 4 * sizeof *du);
        if (dv) memset(dv, 0, 4 * sizeof *dv);
        return 1;
    }
    double s = (u - m->u1) / (m->u2 - m->u1), t = (v - m->v1) / (m->v2 - m->v1);
    double col[IL_MAX_EVAL_ORDER][4], dcol[IL_MAX_EVAL_ORDER][4];
    for (int i = 0; i < m->uorder; i++) /* along v for each u row */
        bezier(m->points + (size_t)i * (size_t)m->vorder * (size_t)k, m->vorder, (size_t)k, k, t, col[i],
               dv ? dcol[i] : NULL);
    bezier(&col[0][0], m->uorder, 4, k, s, out, du);
    if (du)
        for (int c = 0; c < k; c++) du[c] /= (m->u2 - m->u1);
    if (dv) {
        bezier(&dcol[0][0], m->uorder, 4, k, s, dv, NULL);
        for (int c = 0; c < k; c++) dv[c] /= (m->v2 - m->v1);
    }
    return 1;
}

static void emit(struct il_context *ctx, const double *color, const double *normal, const double *tex, int texk,
                 const double *vtx, int vk)
{
    struct il_current_group saved = ctx->s.current;
    if (color) call_glColor4d(color[0], color[1], color[2], color[3]);
    if (normal) call_glNormal3d(normal[0], normal[1], normal[2]);
    if (tex) call_glTexCoord4d(tex[0], texk > 1 ? tex[1] : 0, texk > 2 ? tex[2] : 0, texk > 3 ? tex[3] : 1);
    if (vtx) call_glVertex4d(vtx[0], vtx[1], vtx[2], vk == 4 ? vtx[3] : 1.0);
    /* 5.1: the current values are not changed by evaluation */
    memcpy(ctx->s.current.color, saved.color, sizeof saved.color);
    memcpy(ctx->s.current.normal, saved.normal, sizeof saved.normal);
    memcpy(ctx->s.current.texcoord, saved.texcoord, sizeof saved.texcoord);
}

static int tex_map(const GLboolean *on) /* the highest enabled texture map */
{
    for (int m = IL_MAP_TEX4; m >= IL_MAP_TEX1; m--)
        if (on[m]) return m;
    return -1;
}

static void eval_coord1(struct il_context *ctx, double u)
{
    const struct il_eval_group *e = &ctx->s.eval;
    double c[4], n[3], t[4], v[4];
    int tm = tex_map(e->map1), vm = e->map1[IL_MAP_VERTEX4] ? IL_MAP_VERTEX4 : e->map1[IL_MAP_VERTEX3] ? IL_MAP_VERTEX3 : -1;
    int hc = e->map1[IL_MAP_COLOR4] && eval1(ctx, IL_MAP_COLOR4, u, c);
    int hn = e->map1[IL_MAP_NORMAL] && eval1(ctx, IL_MAP_NORMAL, u, n);
    int ht = tm >= 0 && eval1(ctx, tm, u, t);
    int hv = vm >= 0 && eval1(ctx, vm, u, v);
    emit(ctx, hc ? c : NULL, hn ? n : NULL, ht ? t : NULL, ht ? maps[tm].k : 0, hv ? v : NULL, hv ? maps[vm].k : 0);
}

static void eval_coord2(struct il_context *ctx, double u, double w)
{
    const struct il_eval_group *e = &ctx->s.eval;
    double c[4], n[3], t[4], v[4], du[4], dv[4];
    int tm = tex_map(e->map2), vm = e->map2[IL_MAP_VERTEX4] ? IL_MAP_VERTEX4 : e->map2[IL_MAP_VERTEX3] ? IL_MAP_VERTEX3 : -1;
    int hc = e->map2[IL_MAP_COLOR4] && eval2(ctx, IL_MAP_COLOR4, u, w, c, NULL, NULL);
    int ht = tm >= 0 && eval2(ctx, tm, u, w, t, NULL, NULL);
    int hv = vm >= 0 && eval2(ctx, vm, u, w, v, du, dv);
    int hn = 0;
    if (hv && e->auto_normal) { /* 5.1: n = dp/du x dp/dv, of (x, y, z)/w for a 4-component map */
        if (vm == IL_MAP_VERTEX4) {
            for (int k = 0; k < 3; k++) {
                du[k] = (du[k] * v[3] - v[k] * du[3]) / (v[3] * v[3]);
                dv[k] = (dv[k] * v[3] - v[k] * dv[3]) / (v[3] * v[3]);
            }
        }
        n[0] = du[1] * dv[2] - du[2] * dv[1];
        n[1] = du[2] * dv[0] - du[0] * dv[2];
        n[2] = du[0] * dv[1] - du[1] * dv[0];
        double len = il_sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0.0) { n[0] /= len; n[1] /= len; n[2] /= len; }
        hn = 1;
    } else {
        hn = e->map2[IL_MAP_NORMAL] && eval2(ctx, IL_MAP_NORMAL, u, w, n, NULL, NULL);
    }
    emit(ctx, hc ? c : NULL, hn ? n : NULL, ht ? t : NULL, ht ? maps[tm].k : 0, hv ? v : NULL, hv ? maps[vm].k : 0);
}

void il_glEvalCoord1d(GLdouble u)
{
    IL_GET_CONTEXT();
    eval_coord1(ctx, u);
}
void il_glEvalCoord1f(GLfloat u) { call_glEvalCoord1d(u); }
void il_glEvalCoord1dv(const GLdouble *u) { if (u) call_glEvalCoord1d(u[0]); }
void il_glEvalCoord1fv(const GLfloat *u) { if (u) call_glEvalCoord1d(u[0]); }

void il_glEvalCoord2d(GLdouble u, GLdouble v)
{
    IL_GET_CONTEXT();
    eval_coord2(ctx, u, v);
}
void il_glEvalCoord2f(GLfloat u, GLfloat v) { call_glEvalCoord2d(u, v); }
void il_glEvalCoord2dv(const GLdouble *u) { if (u) call_glEvalCoord2d(u[0], u[1]); }
void il_glEvalCoord2fv(const GLfloat *u) { if (u) call_glEvalCoord2d(u[0], u[1]); }

/* ---- grids and meshes ---- */

void il_glMapGrid1d(GLint un, GLdouble u1, GLdouble u2)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (un <= 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    ctx->s.eval.grid1_n = un;
    ctx->s.eval.grid1_u1 = u1;
    ctx->s.eval.grid1_u2 = u2;
}
void il_glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { call_glMapGrid1d(un, u1, u2); }

void il_glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (un <= 0 || vn <= 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    struct il_eval_group *e = &ctx->s.eval;
    e->grid2_un = un; e->grid2_u1 = u1; e->grid2_u2 = u2;
    e->grid2_vn = vn; e->grid2_v1 = v1; e->grid2_v2 = v2;
}
void il_glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2)
{ call_glMapGrid2d(un, u1, u2, vn, v1, v2); }

/* 5.1: grid point i; the last one lands exactly on u2 */
static double grid(double a, double b, int n, GLint i) { return i == n ? b : a + i * ((b - a) / n); }

void il_glEvalPoint1(GLint i)
{
    IL_GET_CONTEXT();
    const struct il_eval_group *e = &ctx->s.eval;
    eval_coord1(ctx, grid(e->grid1_u1, e->grid1_u2, e->grid1_n, i));
}

void il_glEvalPoint2(GLint i, GLint j)
{
    IL_GET_CONTEXT();
    const struct il_eval_group *e = &ctx->s.eval;
    eval_coord2(ctx, grid(e->grid2_u1, e->grid2_u2, e->grid2_un, i), grid(e->grid2_v1, e->grid2_v2, e->grid2_vn, j));
}

void il_glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_POINT && mode != GL_LINE) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct il_eval_group *e = &ctx->s.eval;
    begin_primitive(ctx, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    for (GLint i = i1; i <= i2; i++)
        eval_coord1(ctx, grid(e->grid1_u1, e->grid1_u2, e->grid1_n, i));
    end_primitive(ctx);
}

void il_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    const struct il_eval_group *e = &ctx->s.eval;
#define U(i) grid(e->grid2_u1, e->grid2_u2, e->grid2_un, (i))
#define V(j) grid(e->grid2_v1, e->grid2_v2, e->grid2_vn, (j))
    if (mode == GL_FILL) { /* 5.1: quad strips along u, one per row of v */
        for (GLint j = j1; j < j2; j++) {
            begin_primitive(ctx, GL_QUAD_STRIP);
            for (GLint i = i1; i <= i2; i++) {
                eval_coord2(ctx, U(i), V(j));
                eval_coord2(ctx, U(i), V(j + 1));
            }
            end_primitive(ctx);
        }
    } else if (mode == GL_LINE) {
        for (GLint j = j1; j <= j2; j++) {
            begin_primitive(ctx, GL_LINE_STRIP);
            for (GLint i = i1; i <= i2; i++) eval_coord2(ctx, U(i), V(j));
            end_primitive(ctx);
        }
        for (GLint i = i1; i <= i2; i++) {
            begin_primitive(ctx, GL_LINE_STRIP);
            for (GLint j = j1; j <= j2; j++) eval_coord2(ctx, U(i), V(j));
            end_primitive(ctx);
        }
    } else {
        begin_primitive(ctx, GL_POINTS);
        for (GLint j = j1; j <= j2; j++)
            for (GLint i = i1; i <= i2; i++) eval_coord2(ctx, U(i), V(j));
        end_primitive(ctx);
    }
#undef U
#undef V
}

/* ---- glGetMap (6.1.6) ---- */

static int get_map(GLenum target, GLenum query, double *v, int max)
{
    IL_GET_CONTEXT(0);
    IL_OUTSIDE_BEGIN_END(0);
    int two, m = map_of(target, &two);
    if (m < 0 || (query != GL_COEFF && query != GL_ORDER && query != GL_DOMAIN)) {
        il_error(ctx, GL_INVALID_ENUM);
        return 0;
    }
    const struct il_map *map = two ? &ctx->map2[m] : &ctx->map1[m];
    if (query == GL_ORDER) {
        v[0] = map->points ? map->uorder : 1; /* table 6.25: order 1 */
        v[1] = map->points ? map->vorder : 1;
        return two ? 2 : 1;
    }
    if (query == GL_DOMAIN) {
        v[0] = map->points ? map->u1 : 0; v[1] = map->points ? map->u2 : 1;
        v[2] = map->points ? map->v1 : 0; v[3] = map->points ? map->v2 : 1;
        return two ? 4 : 2;
    }
    if (!map->points) {
        memcpy(v, initial[m], (size_t)maps[m].k * sizeof *v);
        return maps[m].k;
    }
    int n = map->uorder * map->vorder * maps[m].k;
    if (n > max) n = max;
    memcpy(v, map->points, (size_t)n * sizeof *v);
    return n;
}

#define GETMAP_MAX (IL_MAX_EVAL_ORDER * IL_MAX_EVAL_ORDER * 4)

void il_glGetMapdv(GLenum target, GLenum query, GLdouble *v)
{
    static _Thread_local double tmp[GETMAP_MAX];
    int n = get_map(target, query, tmp, GETMAP_MAX);
    for (int i = 0; v && i < n; i++) v[i] = tmp[i];
}

void il_glGetMapfv(GLenum target, GLenum query, GLfloat *v)
{
    static _Thread_local double tmp[GETMAP_MAX];
    int n = get_map(target, query, tmp, GETMAP_MAX);
    for (int i = 0; v && i < n; i++) v[i] = (GLfloat)tmp[i];
}

void il_glGetMapiv(GLenum target, GLenum query, GLint *v)
{
    static _Thread_local double tmp[GETMAP_MAX];
    int n = get_map(target, query, tmp, GETMAP_MAX);
    for (int i = 0; v && i < n; i++) /* 6.1.2: rounded */
        v[i] = il_round_to_int(tmp[i]);
}

void eval_free_maps(struct il_context *ctx)
{
    for (int m = 0; m < IL_MAP_COUNT; m++) {
        free(ctx->map1[m].points);
        free(ctx->map2[m].points);
        ctx->map1[m].points = ctx->map2[m].points = NULL;
    }
}
