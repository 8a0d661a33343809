/* explain.c: the lighting inspector's record, its public API, and the
 * hooks the pipeline and the rasterizer reach it through (the table
 * explain_start sets, state/inspector.h). See explain.h for how the
 * pieces fit. */
#include "explain/explain.h"

#include "core/glheaders.h"
#include "core/math.h"
#include "raster/framebuffer.h"
#include "raster/raster.h"
#include "vertex/batch.h"
#include "vertex/light.h"
#include "vertex/pipeline.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Candidates kept between prunings; past this many, the queue is drawn
 * and the passed ones dropped. */
#define MAX_CANDIDATES 4096

static const char *const writer_names[] = {
    "triangle", "line", "point", "clear", "bitmap", "draw_pixels", "copy_pixels", "accum", "blit"
};

/* Polygons with more vertices keep only some (explain_candidate). */
#define SMALL_POLYGON 16

/* Vertex j of a candidate, or NULL if it was not kept. */
static const struct ilumina_vertex *candidate_vertex(const struct il_explain_candidate *c, int j)
{
    if (j < 0 || j >= c->n)
        return NULL;
    if (!c->map)
        return &c->v[j];
    return c->map[j] >= 0 ? &c->v[c->map[j]] : NULL;
}

/* Free the candidates, but the hit's when keep_hit. */
static void candidates_drop(struct il_explain *e, int keep_hit)
{
    size_t k = 0;
    for (size_t i = 0; i < e->ncand; i++) {
        if (keep_hit && e->have_hit && e->cand[i].tag == e->hit.tag)
            e->cand[k++] = e->cand[i];
        else {
            free(e->cand[i].v);
            free(e->cand[i].map);
        }
    }
    e->ncand = k;
}

static const struct il_explain_hooks hooks;

int explain_start(struct il_context *ctx, int x, int y)
{
    if (ctx->tris_pending)
        raster_flush(ctx);
    explain_free(ctx);
    if (x < 0 || y < 0)
        return 1;
    struct il_explain *e = calloc(1, sizeof *e);
    if (!e)
        return 0;
    e->x = x;
    e->y = y;
    e->next_tag = 1;
    e->hooks = &hooks;
    ctx->explain = e;
    ctx->new_state |= IL_NEW_RENDER_MODE; /* the draws read every attribute */
    if (ctx->in_begin) { /* begun inside glBegin/glEnd: the vertices so far may lack their colours */
        if (!(ctx->batch->reads & BATCH_READS_COLORS))
            ctx->batch->stored_from = ctx->batch->n;
        ctx->batch->reads = BATCH_READS_ALL;
    }
    return 1;
}

void explain_free(struct il_context *ctx)
{
    struct il_explain *e = ctx->explain;
    if (!e)
        return;
    explain_context_gone(ctx);
    candidates_drop(e, 0);
    free(e->cand);
    free(e->vertex_material);
    free(e->material);
    free(e->out);
    free(e);
    ctx->explain = NULL;
    ctx->explain_tag = 0;
    ctx->new_state |= IL_NEW_RENDER_MODE;
}

/* ---- the vertex stage ---- */

static void hook_note_lighting(struct il_context *ctx, size_t s, size_t e_)
{
    struct il_explain *e = ctx->explain;
    if (s == 0)
        e->nmaterial = 0; /* a new batch */
    if (e_ > e->vertex_cap) {
        size_t cap = e_ + e_ / 2 + 16;
        uint32_t *p = realloc(e->vertex_material, cap * sizeof *p);
        if (!p)
            return; /* left unknown: explain_candidate uses the current ones */
        e->vertex_material = p;
        e->vertex_cap = cap;
    }
    const struct il_material *now = ctx->s.lighting.material;
    if (e->nmaterial == 0 || memcmp(e->material[e->nmaterial - 1], now, sizeof e->material[0]) != 0) {
        if (e->nmaterial == e->material_cap) {
            size_t cap = e->material_cap * 2 + 4;
            void *p = realloc(e->material, cap * sizeof e->material[0]);
            if (!p)
                return;
            e->material = p;
            e->material_cap = cap;
        }
        memcpy(e->material[e->nmaterial++], now, sizeof e->material[0]);
    }
    for (size_t i = s; i < e_; i++)
        e->vertex_material[i] = (uint32_t)(e->nmaterial - 1);
}

static void hook_note_draw(struct il_context *ctx)
{
    ctx->explain->draws++;
}

/* One face's terms at batch vertex i (2.14.1), by the reference kernel. */
static void vertex_terms(struct il_context *ctx, size_t i, int face, const double v[3], const double n[3],
                         struct ilumina_color_terms *t)
{
    const struct il_explain *e = ctx->explain;
    const struct il_lighting_group *lg = &ctx->s.lighting;
    const struct il_material *m = &lg->material[face];
    if (i < e->vertex_cap && e->nmaterial > 0 && e->vertex_material[i] < e->nmaterial)
        m = &e->material[e->vertex_material[i]][face];
    struct il_face_terms f;
    derive_face_terms(lg, &ctx->derived, m, &f);
    memset(t, 0, sizeof *t);
    for (int k = 0; k < 3; k++) {
        t->emission[k] = (double)m->emission[k];
        t->scene_ambient[k] = (double)m->ambient[k] * (double)lg->model_ambient[k];
    }
    memcpy(t->material_ambient, m->ambient, sizeof t->material_ambient);
    memcpy(t->material_diffuse, m->diffuse, sizeof t->material_diffuse);
    memcpy(t->material_specular, m->specular, sizeof t->material_specular);
    memcpy(t->material_emission, m->emission, sizeof t->material_emission);
    t->shininess = m->shininess;
    double sn[3] = { n[0], n[1], n[2] };
    if (face == IL_BACK) /* the back face is lit with the normal reversed */
        for (int k = 0; k < 3; k++) sn[k] = -1.0 * n[k];
    light_explain_vertex(&ctx->derived, &f, v, sn, t);
}

uint32_t explain_candidate(struct il_context *ctx, enum il_explain_writer writer, const struct il_wvert *w,
                           int n, const long *orig, const struct ilumina_primitive *prim)
{
    struct il_explain *e = ctx->explain;
    /* the box of the window vertices, a pixel wider each way than the
     * pixel centres the rasterizer may find in it */
    double x0 = w[0].x, x1 = w[0].x, y0 = w[0].y, y1 = w[0].y, grow = 1.0;
    for (int i = 1; i < n; i++) {
        x0 = w[i].x < x0 ? w[i].x : x0; x1 = w[i].x > x1 ? w[i].x : x1;
        y0 = w[i].y < y0 ? w[i].y : y0; y1 = w[i].y > y1 ? w[i].y : y1;
    }
    if (writer != IL_WRITER_TRIANGLE) /* wide lines and large points reach further */
        for (int i = 0; i < n; i++) {
            double g = (writer == IL_WRITER_POINT ? w[i].size : (double)ctx->s.line.width) + 1.0;
            grow = g > grow ? g : grow;
        }
    double cx = e->x + 0.5, cy = e->y + 0.5;
    if (!(cx >= x0 - grow && cx <= x1 + grow && cy >= y0 - grow && cy <= y1 + grow))
        return 0;
    if (e->ncand >= MAX_CANDIDATES) {
        raster_flush(ctx);
        explain_prune(ctx);
        if (e->ncand >= MAX_CANDIDATES)
            return 0;
    }
    if (e->ncand == e->cand_cap) {
        size_t cap = e->cand_cap * 2 + 16;
        void *p = realloc(e->cand, cap * sizeof *e->cand);
        if (!p)
            return 0;
        e->cand = p;
        e->cand_cap = cap;
    }
    struct il_explain_candidate *c = &e->cand[e->ncand];
    /* a polygon of many vertices keeps only those of the fan triangles
     * whose box holds the pixel (and the provoking vertex): a vertex's
     * breakdown is some kilobytes */
    int m = n;
    c->map = NULL;
    if (n > SMALL_POLYGON) {
        c->map = malloc((size_t)n * sizeof *c->map);
        if (!c->map)
            return 0;
        for (int i = 0; i < n; i++) c->map[i] = i == 0 || (prim->flat && orig[i] == prim->provoking);
        for (int i = 1; i + 1 < n; i++) {
            double fx0 = w[0].x, fx1 = w[0].x, fy0 = w[0].y, fy1 = w[0].y;
            for (int k = i; k <= i + 1; k++) {
                fx0 = w[k].x < fx0 ? w[k].x : fx0; fx1 = w[k].x > fx1 ? w[k].x : fx1;
                fy0 = w[k].y < fy0 ? w[k].y : fy0; fy1 = w[k].y > fy1 ? w[k].y : fy1;
            }
            if (cx >= fx0 - grow && cx <= fx1 + grow && cy >= fy0 - grow && cy <= fy1 + grow)
                c->map[i] = c->map[i + 1] = 1;
        }
        m = 0;
        for (int i = 0; i < n; i++) c->map[i] = c->map[i] ? m++ : -1;
    }
    c->v = calloc((size_t)m, sizeof *c->v);
    if (!c->v) {
        free(c->map);
        return 0;
    }
    c->tag = e->next_tag++;
    if (e->next_tag == 0)
        e->next_tag = 1;
    c->writer = writer;
    c->prim = *prim;
    c->n = n;
    const struct il_batch *b = ctx->batch;
    int lit = ctx->s.lighting.lighting != GL_FALSE;
    for (int i = 0; i < n; i++) {
        if (c->map && c->map[i] < 0)
            continue;
        struct ilumina_vertex *v = &c->v[c->map ? c->map[i] : i];
        v->index = (int)orig[i];
        v->window[0] = w[i].x; v->window[1] = w[i].y; v->window[2] = w[i].z; v->window[3] = w[i].w;
        memcpy(v->color, w[i].color, sizeof v->color);
        if (orig[i] < 0)
            continue;
        size_t j = (size_t)orig[i];
        for (int k = 0; k < 4; k++) { /* a vertex made before explaining began in its glBegin/glEnd,
                                          * while lit, was not given its colour: the current one */
            v->eye[k] = b->eye[k][j];
            v->input_color[k] = j >= b->stored_from ? b->color[k][j] : ctx->s.current.color[k];
        }
        if (!lit)
            continue;
        v->lit = 1;
        double p[3];
        batch_lighting_inputs(ctx, j, p, v->normal, v->normal_used);
        vertex_terms(ctx, j, IL_FRONT, p, v->normal_used, &v->front);
        v->two_sided = ctx->derived.two_side;
        if (v->two_sided)
            vertex_terms(ctx, j, IL_BACK, p, v->normal_used, &v->back);
    }
    e->ncand++;
    return c->tag;
}

/* ---- the pipeline's hooks (inspector.h) ---- */

static int contains_long(const long *a, int n, long value)
{
    for (int i = 0; i < n; i++)
        if (a[i] == value)
            return 1;
    return 0;
}

/* Which batch vertex each of n clipped vertices is (-1: made by
 * clipping): an inside vertex comes out of clipping unchanged. */
static void explain_origins(struct il_context *ctx, const struct il_cvert *v, int n, const size_t *idx, int idx_n,
                            long *orig)
{
    for (int i = 0; i < n; i++) {
        orig[i] = -1;
        for (int j = 0; j < idx_n && orig[i] < 0; j++) {
            double clip[4];
            pipeline_vertex_clip(ctx, idx[j], clip);
            int same = 1;
            for (int k = 0; k < 4; k++)
                same &= v[i].clip[k] == clip[k];
            if (same)
                orig[i] = (long)idx[j];
        }
    }
}

/* The primitive is a candidate if its box may hold the pixel: its tag
 * goes with it to the rasterizer (ctx->explain_tag). */
static void explain_primitive(struct il_context *ctx, const struct il_explain_source *src,
                              enum il_explain_writer writer, const struct il_wvert *w, int n, const long *orig,
                              int front, int clipped, size_t provoking)
{
    ctx->explain_tag = 0;
    struct ilumina_primitive prim = {
        .draw = ctx->explain->draws, .index = src->index, .front = front, .clipped = clipped,
        .flat = src->flat, .provoking = src->flat ? (int)provoking : -1, .polygon_vertices = n,
    };
    snprintf(prim.mode, sizeof prim.mode, "%s", explain_mode_name(src->mode));
    ctx->explain_tag = explain_candidate(ctx, writer, w, n, orig, &prim);
}

static void hook_point(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w, size_t i)
{
    long orig = (long)i;
    explain_primitive(ctx, src, IL_WRITER_POINT, w, 1, &orig, 1, 0, i);
}

static void hook_line(struct il_context *ctx, const struct il_explain_source *src, const struct il_cvert *a,
                      const struct il_cvert *b, const struct il_wvert *wa, const struct il_wvert *wb,
                      const size_t idx[2], size_t provoking)
{
    struct il_wvert w[2] = { *wa, *wb };
    struct il_cvert cv[2] = { *a, *b };
    long orig[2];
    explain_origins(ctx, cv, 2, idx, 2, orig);
    explain_primitive(ctx, src, IL_WRITER_LINE, w, 2, orig, 1, orig[0] < 0 || orig[1] < 0, provoking);
}

static long *hook_polygon(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w, int n,
                          const struct il_cvert *v, const size_t *idx, GLenum mode, int front, size_t provoking)
{
    long *orig = malloc((size_t)n * sizeof *orig);
    if (!orig)
        return NULL;
    if (v)
        explain_origins(ctx, v, n, src->poly_idx, src->poly_n, orig);
    else
        for (int i = 0; i < n; i++) orig[i] = (long)idx[i];
    if (mode == GL_FILL)
        explain_primitive(ctx, src, IL_WRITER_TRIANGLE, w, n, orig, front,
                          v && (n != src->poly_n || contains_long(orig, n, -1)), provoking);
    return orig;
}

static void hook_edge(struct il_context *ctx, const struct il_explain_source *src, const struct il_wvert *w,
                      const long *orig, int i, int j, int front, int clipped, size_t provoking)
{
    if (j < 0) {
        explain_primitive(ctx, src, IL_WRITER_POINT, &w[i], 1, &orig[i], front, clipped, provoking);
        return;
    }
    struct il_wvert e2[2] = { w[i], w[j] };
    long o2[2] = { orig[i], orig[j] };
    explain_primitive(ctx, src, IL_WRITER_LINE, e2, 2, o2, front, clipped, provoking);
}

/* ---- the rasterizer ---- */

static void hook_hit(struct il_context *ctx, uint32_t tag, enum il_explain_writer writer, int fan,
                     const double linear[3], const double weight[3], const struct ilumina_fragment *rec)
{
    struct il_explain *e = ctx->explain;
    e->have_hit = 1;
    if (writer != IL_WRITER_CLEAR && writer != IL_WRITER_ACCUM && writer != IL_WRITER_BLIT) /* fragments, not those */
        e->writes++;
    struct il_explain_hit *h = &e->hit;
    h->tag = tag;
    h->writer = writer;
    h->fan = fan;
    for (int k = 0; k < 3; k++) {
        h->linear[k] = linear ? linear[k] : 0.0;
        h->weight[k] = weight ? weight[k] : 0.0;
    }
    h->frag = *rec;
}

static void hook_note_texturing(struct il_context *ctx, const float untextured[4], const struct il_texcoord *tc)
{
    struct il_explain *e = ctx->explain;
    e->textured = untextured != NULL;
    memset(e->texcoord, 0, sizeof e->texcoord);
    if (!untextured)
        return;
    memcpy(e->untextured, untextured, sizeof e->untextured);
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS && u < 2; u++)
        if (ctx->texactive[u].tex) {
            e->texcoord[u][0] = tc[u].s; e->texcoord[u][1] = tc[u].t; e->texcoord[u][2] = tc[u].r;
        }
}

static void hook_fragment(struct il_context *ctx, int x, int y, double z, double fog, const float colors[2][4])
{
    struct il_explain *e = ctx->explain;
    struct ilumina_fragment rec;
    e->fragments++;
    if (!fragment_apply(ctx, x, y, z, fog, colors, &rec))
        return;
    if (e->textured) { /* colors is the textured colour: it was interpolated before */
        memcpy(rec.interpolated[0], e->untextured, sizeof rec.interpolated[0]);
        memcpy(rec.texcoord, e->texcoord, sizeof rec.texcoord);
        rec.textured = 1;
    }
    double lin[3] = { 1.0 - e->line_linear, e->line_linear, 0.0 };
    double wt[3] = { 1.0 - e->line_weight, e->line_weight, 0.0 };
    int line = e->writer == IL_WRITER_LINE, point = e->writer == IL_WRITER_POINT;
    hook_hit(ctx, line || point ? ctx->explain_tag : 0, e->writer, 0, line ? lin : NULL, line ? wt : NULL, &rec);
}

static const struct il_explain_hooks hooks = {
    .note_lighting = hook_note_lighting, .note_draw = hook_note_draw, .point = hook_point, .line = hook_line,
    .polygon = hook_polygon, .edge = hook_edge, .hit = hook_hit, .note_texturing = hook_note_texturing,
    .fragment = hook_fragment,
};

void explain_note_write(struct il_context *ctx, enum il_explain_writer writer, const double color[4])
{
    struct ilumina_fragment rec;
    memset(&rec, 0, sizeof rec);
    rec.alpha_test = rec.stencil_test = rec.depth_test = -1;
    for (int k = 0; k < 4; k++) {
        rec.after_sum[k] = rec.after_fog[k] = color[k];
        rec.interpolated[0][k] = (float)color[k];
        rec.written[k] = (uint8_t)(uint32_t)il_floor(il_clamp01(color[k]) * 255.0 + 0.5);
        rec.color_mask[k] = writer == IL_WRITER_BLIT || ctx->s.color.mask[k] != GL_FALSE; /* a blit has no mask */
    }
    hook_hit(ctx, 0, writer, 0, NULL, NULL, &rec);
}

void explain_prune(struct il_context *ctx)
{
    struct il_explain *e = ctx->explain;
    if (!e || ctx->tris_pending)
        return;
    /* every candidate so far is behind the hit, or was drawn without
     * writing: only the hit's is kept */
    candidates_drop(e, 1);
}

/* ---- what the caller reads ---- */

static const char *mode_name(GLenum m)
{
    static const char *const names[] = {
        "GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
        "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"
    };
    return m <= GL_POLYGON ? names[m] : "?";
}

const char *explain_mode_name(unsigned mode) { return mode_name(mode); }

int explain_get(struct il_context *ctx, struct ilumina_explanation *out, int live)
{
    struct il_explain *e = ctx->explain;
    if (!e)
        return 0;
    if (live && ctx->tris_pending)
        raster_flush(ctx);
    memset(out, 0, sizeof *out);
    out->x = e->x;
    out->y = e->y;
    out->fragments = e->fragments;
    out->writes = e->writes;
    out->primitive.provoking = -1;
    const struct il_planes *fb = &ctx->draw_planes;
    if (!live) {
        if (e->have_hit)
            memcpy(out->color, e->hit.frag.written, 4);
    } else if (fb->color && e->x < fb->width && e->y < fb->height) {
        double c[4];
        fb_read_buffer_double(fb, fb->color, e->x, e->y, c);
        for (int k = 0; k < 4; k++)
            out->color[k] = (uint8_t)(uint32_t)il_floor(il_clamp01(c[k]) * 255.0 + 0.5);
    }
    if (!e->have_hit)
        return 1;
    out->written = 1;
    snprintf(out->writer, sizeof out->writer, "%s", writer_names[e->hit.writer]);
    out->fragment = e->hit.frag;
    const struct il_explain_candidate *c = NULL;
    for (size_t i = 0; i < e->ncand && e->hit.tag; i++)
        if (e->cand[i].tag == e->hit.tag)
            c = &e->cand[i];
    if (!c)
        return 1;
    out->primitive = c->prim;
    int fan = e->hit.fan & ~EXPLAIN_SWAPPED, swapped = (e->hit.fan & EXPLAIN_SWAPPED) != 0;
    out->primitive.fan = fan;
    /* in the order the rasterizer took them (counter-clockwise) */
    int pick[3] = { 0, swapped ? fan + 2 : fan + 1, swapped ? fan + 1 : fan + 2 };
    out->nvertices = c->writer == IL_WRITER_TRIANGLE ? 3 : c->writer == IL_WRITER_LINE ? 2 : 1;
    for (int i = 0; i < out->nvertices && i < c->n; i++) {
        const struct ilumina_vertex *v = candidate_vertex(c, c->writer == IL_WRITER_TRIANGLE ? pick[i] : i);
        if (!v)
            break;
        out->vertex[i] = *v;
        out->vertex[i].weight = c->writer == IL_WRITER_POINT ? 1.0 : e->hit.weight[i];
        out->vertex[i].linear_weight = c->writer == IL_WRITER_POINT ? 1.0 : e->hit.linear[i];
    }
    for (int j = 0; j < c->n && c->prim.flat && !out->has_provoking; j++)
        if (candidate_vertex(c, j) && candidate_vertex(c, j)->index == c->prim.provoking) {
            out->has_provoking = 1;
            out->provoking = *candidate_vertex(c, j);
            out->provoking.weight = out->provoking.linear_weight = 1.0;
        }
    return 1;
}

/* ---- the public API ---- */

/* ILUMINA_EXPLAIN=X,Y, if set and well formed */
static int environment_pixel(int *x, int *y)
{
    const char *s = getenv("ILUMINA_EXPLAIN");
    char end;
    return s && sscanf(s, "%d,%d%c", x, y, &end) == 2 && *x >= 0 && *y >= 0;
}

static _Thread_local char *last_string; /* ilumina_explain_json's, until the next call */

/* Under ILUMINA_EXPLAIN the environment chooses the pixel: the program's
 * own choices are refused, so that what is explained from outside stays
 * what was asked for. */
IL_EXPORT int ilumina_explain_pixel(int x, int y)
{
    struct il_context *ctx = il_current();
    int ex, ey;
    if (!ctx || x < 0 || y < 0 || environment_pixel(&ex, &ey))
        return 0;
    return explain_start(ctx, x, y);
}

IL_EXPORT void ilumina_explain_off(void)
{
    struct il_context *ctx = il_current();
    int ex, ey;
    if (ctx && !environment_pixel(&ex, &ey))
        explain_start(ctx, -1, -1);
}

IL_EXPORT int ilumina_explain_get(struct ilumina_explanation *out)
{
    struct il_context *ctx = il_current();
    return ctx && out && explain_get(ctx, out, 1);
}

static const char *explain_string(int json)
{
    free(last_string);
    last_string = NULL;
    struct ilumina_explanation *e = malloc(sizeof *e);
    if (!e)
        return NULL;
    if (ilumina_explain_get(e))
        last_string = json ? explain_json(e) : explain_text(e);
    free(e);
    return last_string;
}

IL_EXPORT const char *ilumina_explain_json(void) { return explain_string(1); }
IL_EXPORT const char *ilumina_explain_text(void) { return explain_string(0); }

/* ---- ILUMINA_EXPLAIN ---- */

/* The last context that explained, for the report at exit. */
static pthread_mutex_t emit_lock = PTHREAD_MUTEX_INITIALIZER;
static struct il_context *last_ctx;
static int at_exit_set;

static void emit_at_exit(void)
{
    pthread_mutex_lock(&emit_lock);
    struct il_context *ctx = last_ctx;
    pthread_mutex_unlock(&emit_lock);
    if (ctx)
        explain_emit(ctx, 1);
}

void explain_from_environment(struct il_context *ctx)
{
    int x, y;
    if (!environment_pixel(&x, &y))
        return;
    if (!explain_start(ctx, x, y))
        return;
    pthread_mutex_lock(&emit_lock);
    last_ctx = ctx;
    if (!at_exit_set)
        at_exit_set = atexit(emit_at_exit) == 0;
    pthread_mutex_unlock(&emit_lock);
}

void explain_context_gone(struct il_context *ctx)
{
    pthread_mutex_lock(&emit_lock);
    if (last_ctx == ctx)
        last_ctx = NULL;
    pthread_mutex_unlock(&emit_lock);
}

/* Written to a new file renamed over the old, so a reader never sees half.
 * final: the context is going (or the process): its buffer may be gone,
 * so the colour is the last one written, and nothing queued is drawn. */
void explain_emit(struct il_context *ctx, int final)
{
    const char *path = getenv("ILUMINA_EXPLAIN_OUTPUT");
    int to_file = path && *path;
    if (!ctx->explain || !getenv("ILUMINA_EXPLAIN") || (!to_file && !final))
        return;
    pthread_mutex_lock(&emit_lock);
    last_ctx = ctx;
    pthread_mutex_unlock(&emit_lock);
    struct ilumina_explanation *e = malloc(sizeof *e);
    if (!e)
        return;
    const char *format = getenv("ILUMINA_EXPLAIN_FORMAT");
    int json = format ? strcmp(format, "json") == 0 : to_file;
    char *s = NULL;
    if (explain_get(ctx, e, !final))
        s = json ? explain_json(e) : explain_text(e);
    free(e);
    if (!s)
        return;
    if (to_file) {
        size_t n = strlen(path) + 16;
        char *tmp = malloc(n);
        if (tmp) {
            snprintf(tmp, n, "%s.part", path);
            FILE *f = fopen(tmp, "w");
            if (f) {
                int ok = fputs(s, f) >= 0;
                ok &= fclose(f) == 0;
                if (ok)
                    rename(tmp, path);
                else
                    remove(tmp);
            }
            free(tmp);
        }
    } else {
        fputs(s, stderr);
    }
    free(s);
}
