/* batch.c: see batch.h. */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include "vertex/batch.h"


#include "core/math.h"
#include "core/threads.h"
#include "state/inspector.h"
#include "vertex/light.h"
#include "vertex/transform.h"
#include "vertex/validate.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct il_batch *batch_create(void)
{
    struct il_batch *b = calloc(1, sizeof(struct il_batch));
    if (b)
        b->reads = BATCH_READS_ALL;
    return b;
}

unsigned batch_reads(const struct il_context *ctx)
{
    if (ctx->explain || ctx->render_mode != GL_RENDER)
        return BATCH_READS_ALL;
    unsigned r = ctx->s.lighting.lighting ? 0 : BATCH_READS_COLORS;
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        for (int t = 0; t < IL_TEX_TARGETS; t++)
            if (ctx->s.texture.unit[u].enabled[t])
                r |= (unsigned)BATCH_READS_TEX0 << u;
    return r;
}

static void free_arrays(struct il_batch *b)
{
    for (int k = 0; k < 4; k++) {
        free(b->obj[k]); free(b->color[k]); free(b->eye[k]);
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) free(b->tex[u][k]);
        for (int f = 0; f < 2; f++)
            for (int c = 0; c < 2; c++) free(b->out[f][c][k]);
    }
    for (int k = 0; k < 3; k++) { free(b->normal[k]); free(b->secondary[k]); }
    free(b->edge);
    free(b->fogc);
    for (int k = 0; k < 4; k++)
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) free(b->ttex[u][k]);
    for (int k = 0; k < 5; k++) free(b->win[k]);
    free(b->inside);
    free(b->outcode);
    free(b->psize);
    for (int k = 0; k < 2; k++) free(b->snap[k]);
    free(b->run_end);
}

void batch_destroy(struct il_batch *b)
{
    if (!b)
        return;
    free_arrays(b);
    free(b);
}

void batch_reset(struct il_batch *b)
{
    b->n = b->lit = 0;
    b->failed = 0;
    b->nruns = 0;
    b->reads = BATCH_READS_ALL;
    b->stored_from = 0;
}

int batch_end_run(struct il_batch *b)
{
    if (b->nruns == b->runs_cap) {
        size_t cap = b->runs_cap ? 2 * b->runs_cap : 64;
        size_t *r = cap <= SIZE_MAX / sizeof *r ? realloc(b->run_end, cap * sizeof *r) : NULL;
        if (!r)
            return 0;
        b->run_end = r;
        b->runs_cap = cap;
    }
    b->run_end[b->nruns++] = b->n;
    return 1;
}

static int grow1(void **p, size_t elem, size_t cap)
{
    void *q = realloc(*p, elem * cap);
    if (!q)
        return 0;
    *p = q;
    return 1;
}

/* The bytes a vertex takes in the batch's arrays (grow). */
#define VERTEX_BYTES (4 * (2 * sizeof(float) + IL_MAX_TEXTURE_UNITS * sizeof(float) + sizeof(double) + \
                           4 * sizeof(float)) + 3 * 2 * sizeof(float) + 1 + sizeof(float))

/* A batch is held to a quarter of the machine's memory: a draw past that
 * is GL_OUT_OF_MEMORY, rather than pages the system promised and cannot
 * give, which would kill the program. (ilumina does not stream a draw in
 * pieces: a primitive may span the whole draw.) */
static size_t batch_budget(void) { return memory_budget(); }

static int grow(struct il_batch *b)
{
    size_t cap = b->cap ? b->cap * 2 : 256;
    if (cap > ((size_t)1 << 40) || cap > batch_budget() / VERTEX_BYTES)
        return 0;
    int ok = 1;
    for (int k = 0; k < 4; k++) {
        ok &= grow1((void **)&b->obj[k], sizeof(float), cap);
        ok &= grow1((void **)&b->color[k], sizeof(float), cap);
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) ok &= grow1((void **)&b->tex[u][k], sizeof(float), cap);
        ok &= grow1((void **)&b->eye[k], sizeof(double), cap);
        for (int f = 0; f < 2; f++)
            for (int c = 0; c < 2; c++) ok &= grow1((void **)&b->out[f][c][k], sizeof(float), cap);
    }
    for (int k = 0; k < 3; k++) {
        ok &= grow1((void **)&b->normal[k], sizeof(float), cap);
        ok &= grow1((void **)&b->secondary[k], sizeof(float), cap);
    }
    ok &= grow1((void **)&b->edge, 1, cap);
    ok &= grow1((void **)&b->fogc, sizeof(float), cap);
    if (ok)
        b->cap = cap; /* arrays that did grow keep their larger size */
    return ok;
}

void batch_add(struct il_context *ctx, float x, float y, float z, float w)
{
    struct il_batch *b = ctx->batch;
    if (b->failed)
        return;
    if (b->n == b->cap && !grow(b)) {
        b->failed = 1; /* reported as GL_OUT_OF_MEMORY at glEnd */
        return;
    }
    const struct il_current_group *cur = &ctx->s.current;
    size_t i = b->n++;
    b->obj[0][i] = x; b->obj[1][i] = y; b->obj[2][i] = z; b->obj[3][i] = w;
    for (int k = 0; k < 3; k++) b->normal[k][i] = cur->normal[k];
    if (b->reads & BATCH_READS_COLORS) {
        for (int k = 0; k < 4; k++) b->color[k][i] = cur->color[k];
        for (int k = 0; k < 3; k++) b->secondary[k][i] = cur->secondary_color[k];
    }
    for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        if (batch_reads_tex(b, u))
            for (int k = 0; k < 4; k++) b->tex[u][k][i] = cur->texcoord[u][k];
    b->edge[i] = cur->edge_flag;
    b->fogc[i] = cur->fog_coord;
}

/* Vertices [s, e) of batch_light_pending, in chunks on the stack. */
static void light_range(struct il_context *ctx, size_t s, size_t e)
{
    struct il_batch *b = ctx->batch;
    size_t n = e - s;
    transform_points(il_top_modelview(ctx), n, b->obj[0] + s, b->obj[1] + s, b->obj[2] + s, b->obj[3] + s,
                     b->eye[0] + s, b->eye[1] + s, b->eye[2] + s, b->eye[3] + s);
    if (ctx->s.lighting.lighting) {
        /* lighting needs V as a point and n in eye space; reuse scratch
         * space on the stack in chunks */
        enum { CHUNK = 256 };
        double vx[CHUNK], vy[CHUNK], vz[CHUNK], nx[CHUNK], ny[CHUNK], nz[CHUNK];
        for (size_t c = 0; c < n; c += CHUNK) {
            size_t m = n - c < CHUNK ? n - c : CHUNK, o = s + c;
            for (size_t i = 0; i < m; i++) {
                double inv = batch_eye_divisor(b->eye[3][o + i]);
                vx[i] = b->eye[0][o + i] / inv;
                vy[i] = b->eye[1][o + i] / inv;
                vz[i] = b->eye[2][o + i] / inv;
            }
            transform_normals(&ctx->derived, ctx->s.transform.rescale_normal, ctx->s.transform.normalize,
                              m, b->normal[0] + o, b->normal[1] + o, b->normal[2] + o, nx, ny, nz);
            struct il_lit_out out = { .want_back = ctx->derived.two_side };
            for (int f = 0; f < 2; f++)
                for (int k2 = 0; k2 < 2; k2++)
                    for (int k = 0; k < 4; k++) out.color[f][k2][k] = b->out[f][k2][k] + o;
            /* one-sided, the back colours are not computed: a back face
             * shows the front colour (pipeline.c reads the back ones only
             * under two-sided lighting) */
            light_eval_batch(&ctx->derived, m, vx, vy, vz, nx, ny, nz, &out);
        }
    } else {
        for (size_t i = s; i < e; i++) {
            for (int k = 0; k < 4; k++)
                b->out[0][0][k][i] = b->out[1][0][k][i] = (float)il_clamp01(b->color[k][i]);
            for (int k = 0; k < 3; k++)
                b->out[0][1][k][i] = b->out[1][1][k][i] = (float)il_clamp01(b->secondary[k][i]);
            b->out[0][1][3][i] = b->out[1][1][3][i] = 0.0f;
        }
    }
}

/* Many vertices are lit on every thread of the pool, in chunks dealt out
 * by a fixed rule: a vertex's colours are its own, whoever computes them
 * (the kernels' reuse of the previous vertex's colours gives the bits
 * lighting it again would). */
enum { LIGHT_CHUNK = 1024, PARALLEL_VERTICES = 8192 };
struct light_job { struct il_context *ctx; size_t s, e; };

static void light_job_run(void *arg, int index, int count)
{
    const struct light_job *j = arg;
    for (size_t c = j->s + (size_t)index * LIGHT_CHUNK; c < j->e; c += (size_t)count * LIGHT_CHUNK)
        light_range(j->ctx, c, c + LIGHT_CHUNK < j->e ? c + LIGHT_CHUNK : j->e);
}

void batch_lighting_inputs(struct il_context *ctx, size_t i, double v[3], double n_eye[3], double n_used[3])
{
    const struct il_batch *b = ctx->batch;
    double inv = batch_eye_divisor(b->eye[3][i]);
    for (int k = 0; k < 3; k++) v[k] = b->eye[k][i] / inv;
    const float *nx = b->normal[0] + i, *ny = b->normal[1] + i, *nz = b->normal[2] + i;
    transform_normals(&ctx->derived, 0, 0, 1, nx, ny, nz, &n_eye[0], &n_eye[1], &n_eye[2]);
    transform_normals(&ctx->derived, ctx->s.transform.rescale_normal, ctx->s.transform.normalize, 1, nx, ny, nz,
                      &n_used[0], &n_used[1], &n_used[2]);
}

void batch_light_pending(struct il_context *ctx)
{
    struct il_batch *b = ctx->batch;
    if (b->failed || b->lit >= b->n)
        return;
    if (ctx->new_state & IL_NEW_LIGHTING) /* glMaterial, or glColor under COLOR_MATERIAL, inside glBegin/glEnd */
        validate_draw(ctx);
    size_t s = b->lit, n = b->n - s;
    if (ctx->explain)
        explain_note_lighting(ctx, s, b->n);
    struct light_job job = { ctx, s, b->n };
    if (!((n >= PARALLEL_VERTICES || (n > LIGHT_CHUNK && threads_parallel_pixels() == 0.0)) &&
          threads_run(light_job_run, &job)))
        light_range(ctx, s, b->n);
    b->lit = b->n;
}

size_t batch_reserve(struct il_context *ctx, size_t n)
{
    struct il_batch *b = ctx->batch;
    if (b->failed || n > batch_budget() / VERTEX_BYTES - b->n) { /* known too large: no growing first */
        b->failed = 1;
        return (size_t)-1;
    }
    while (b->cap - b->n < n)
        if (!grow(b)) {
            b->failed = 1;
            return (size_t)-1;
        }
    size_t s = b->n;
    b->n += n;
    return s;
}
