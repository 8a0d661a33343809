/* report.c: an explanation as JSON (docs/explain.md has the shape) or as
 * text that reads like the lesson's formulas. Doubles are written with 17
 * significant digits and floats with 9, so that each reads back as the
 * same bits; a value that is not finite is written as null. */
#include "explain/explain.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct out { char *s; size_t n, cap; int failed; };

static void put(struct out *o, const char *fmt, ...)
{
    if (o->failed)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int m = vsnprintf(o->s ? o->s + o->n : NULL, o->s ? o->cap - o->n : 0, fmt, ap);
        va_end(ap);
        if (m < 0) {
            o->failed = 1;
            return;
        }
        if (o->s && o->n + (size_t)m < o->cap) {
            o->n += (size_t)m;
            return;
        }
        size_t cap = (o->cap + (size_t)m + 1) * 2;
        char *p = realloc(o->s, cap);
        if (!p) {
            o->failed = 1;
            return;
        }
        o->s = p;
        o->cap = cap;
    }
}

static char *finish(struct out *o)
{
    if (o->failed) {
        free(o->s);
        return NULL;
    }
    return o->s;
}

/* ---- JSON ---- */

static void jd(struct out *o, double v)
{
    if (isfinite(v)) put(o, "%.17g", v);
    else put(o, "null");
}

static void jf(struct out *o, float v)
{
    if (isfinite(v)) put(o, "%.9g", (double)v);
    else put(o, "null");
}

static void jdarray(struct out *o, const double *v, int n)
{
    put(o, "[");
    for (int i = 0; i < n; i++) {
        if (i) put(o, ", ");
        jd(o, v[i]);
    }
    put(o, "]");
}

static void jdv(struct out *o, const char *name, const double *v, int n)
{
    put(o, "\"%s\": ", name);
    jdarray(o, v, n);
}

static void jfv(struct out *o, const char *name, const float *v, int n)
{
    put(o, "\"%s\": [", name);
    for (int i = 0; i < n; i++) {
        if (i) put(o, ", ");
        jf(o, v[i]);
    }
    put(o, "]");
}

static void jtest(struct out *o, const char *name, int t)
{
    put(o, "\"%s\": %s", name, t < 0 ? "null" : t ? "true" : "false");
}

static void json_terms(struct out *o, const struct ilumina_color_terms *t, const char *in)
{
    put(o, "{\n%s  \"separate_specular\": %s,\n%s  ", in, t->separate_specular ? "true" : "false", in);
    jdv(o, "emission", t->emission, 3); put(o, ",\n%s  ", in);
    jdv(o, "scene_ambient", t->scene_ambient, 3); put(o, ",\n%s  ", in);
    jdv(o, "scene", t->scene, 3); put(o, ",\n%s  \"lights\": [", in);
    for (int j = 0; j < t->nlights; j++) {
        const struct ilumina_light_term *L = &t->light[j];
        put(o, "%s\n%s    {\"index\": %d, \"positional\": %s, ", j ? "," : "", in, L->index, L->positional ? "true" : "false");
        jdv(o, "ambient", L->ambient, 3); put(o, ", ");
        jdv(o, "diffuse", L->diffuse, 3); put(o, ", ");
        jdv(o, "specular", L->specular, 3); put(o, ",\n%s     \"attenuation\": ", in);
        jd(o, L->attenuation); put(o, ", \"spot\": ");
        jd(o, L->spot); put(o, ", \"outside_cone\": %s, \"n_dot_vp\": ", L->outside_cone ? "true" : "false");
        jd(o, L->n_dot_vp); put(o, ", \"f\": %d, \"n_dot_h\": ", L->f);
        jd(o, L->n_dot_h); put(o, ", \"distance\": ");
        jd(o, L->distance); put(o, ",\n%s     ", in);
        jdv(o, "vp", L->vp, 3); put(o, ", ");
        jdv(o, "h", L->h, 3); put(o, ", ");
        jdv(o, "primary", L->primary, 3); put(o, ", ");
        jdv(o, "secondary", L->secondary, 3); put(o, "}");
    }
    put(o, "],\n%s  ", in);
    jdv(o, "sum", t->sum, 4); put(o, ",\n%s  ", in);
    jfv(o, "clamped", t->clamped, 4); put(o, ",\n%s  ", in);
    jdv(o, "secondary_sum", t->secondary_sum, 3); put(o, ",\n%s  ", in);
    jfv(o, "secondary", t->secondary, 4); put(o, ",\n%s  \"material\": {", in);
    jfv(o, "ambient", t->material_ambient, 4); put(o, ", ");
    jfv(o, "diffuse", t->material_diffuse, 4); put(o, ", ");
    jfv(o, "specular", t->material_specular, 4); put(o, ", ");
    jfv(o, "emission", t->material_emission, 4); put(o, ", \"shininess\": ");
    jf(o, t->shininess);
    put(o, "}\n%s}", in);
}

static void json_vertex(struct out *o, const struct ilumina_vertex *v)
{
    put(o, "{\"index\": ");
    if (v->index >= 0) put(o, "%d", v->index);
    else put(o, "null");
    put(o, ", \"weight\": ");
    jd(o, v->weight); put(o, ", \"linear_weight\": ");
    jd(o, v->linear_weight); put(o, ",\n     ");
    jdv(o, "window", v->window, 4); put(o, ",\n     ");
    jfv(o, "color", v->color[0], 4); put(o, ", ");
    jfv(o, "secondary_color", v->color[1], 4); put(o, ",\n     \"lit\": %s", v->lit ? "true" : "false");
    if (v->index >= 0) {
        put(o, ", ");
        jdv(o, "eye", v->eye, 4); put(o, ", ");
        jfv(o, "input_color", v->input_color, 4);
    }
    if (v->lit) {
        put(o, ",\n     ");
        jdv(o, "normal", v->normal, 3); put(o, ", ");
        jdv(o, "normal_used", v->normal_used, 3); put(o, ",\n     \"front\": ");
        json_terms(o, &v->front, "     ");
        put(o, ",\n     \"back\": ");
        if (v->two_sided) json_terms(o, &v->back, "     ");
        else put(o, "null");
    }
    put(o, "}");
}

char *explain_json(const struct ilumina_explanation *e)
{
    struct out o = { 0 };
    put(&o, "{\n  \"version\": 1,\n  \"pixel\": [%d, %d],\n  \"color\": [%u, %u, %u, %u],\n", e->x, e->y,
        e->color[0], e->color[1], e->color[2], e->color[3]);
    put(&o, "  \"written\": %s,\n  \"writer\": ", e->written ? "true" : "false");
    if (e->written) put(&o, "\"%s\"", e->writer);
    else put(&o, "null");
    put(&o, ",\n  \"fragments\": %ld,\n  \"writes\": %ld,\n  \"primitive\": ", e->fragments, e->writes);
    if (e->nvertices) {
        const struct ilumina_primitive *p = &e->primitive;
        put(&o, "{\"type\": \"%s\", \"mode\": \"%s\", \"draw\": %ld, \"index\": %ld, \"face\": \"%s\", "
                "\"clipped\": %s, \"fan\": %d, \"shading\": \"%s\", \"provoking\": ",
            e->writer, p->mode, p->draw, p->index, p->front ? "front" : "back", p->clipped ? "true" : "false",
            p->fan, p->flat ? "flat" : "smooth");
        if (p->provoking >= 0) put(&o, "%d", p->provoking);
        else put(&o, "null");
        put(&o, ", \"polygon_vertices\": %d}", p->polygon_vertices);
    } else {
        put(&o, "null");
    }
    put(&o, ",\n  \"vertices\": [");
    for (int i = 0; i < e->nvertices; i++) {
        put(&o, "%s\n    ", i ? "," : "");
        json_vertex(&o, &e->vertex[i]);
    }
    put(&o, "],\n  \"provoking_vertex\": ");
    if (e->has_provoking) json_vertex(&o, &e->provoking);
    else put(&o, "null");
    put(&o, ",\n  \"fragment\": ");
    if (e->written) {
        const struct ilumina_fragment *f = &e->fragment;
        put(&o, "{\"z\": ");
        jd(&o, f->z); put(&o, ",\n    ");
        jfv(&o, "interpolated", f->interpolated[0], 4); put(&o, ", ");
        jfv(&o, "interpolated_secondary", f->interpolated[1], 4); put(&o, ",\n    \"textured\": %s, ", f->textured ? "true" : "false");
        put(&o, "\"texcoords\": [");
        for (int u = 0; u < 2; u++) {
            put(&o, "%s", u ? ", " : "");
            jdarray(&o, f->texcoord[u], 3);
        }
        put(&o, "], ");
        jfv(&o, "textured_color", f->textured_color, 4); put(&o, ",\n    \"color_sum\": %s, ", f->color_sum ? "true" : "false");
        jdv(&o, "after_sum", f->after_sum, 4); put(&o, ",\n    \"fogged\": %s, \"fog_coord\": ", f->fogged ? "true" : "false");
        jd(&o, f->fog_coord); put(&o, ", \"fog_factor\": ");
        jd(&o, f->fog_factor); put(&o, ", ");
        jdv(&o, "after_fog", f->after_fog, 4); put(&o, ",\n    ");
        jtest(&o, "alpha_test", f->alpha_test); put(&o, ", ");
        jtest(&o, "stencil_test", f->stencil_test); put(&o, ", ");
        jtest(&o, "depth_test", f->depth_test);
        put(&o, ", \"depth_value\": %u, \"depth_stored\": %u,\n    \"blended\": %s, ", f->depth_value, f->depth_stored,
            f->blended ? "true" : "false");
        jdv(&o, "blend_src", f->blend_src, 4); put(&o, ", ");
        jdv(&o, "blend_dst", f->blend_dst, 4); put(&o, ", ");
        jdv(&o, "blend_result", f->blend_result, 4);
        put(&o, ",\n    \"logic_op\": %s, \"color_mask\": [%s, %s, %s, %s], \"written\": [%u, %u, %u, %u]}",
            f->logic_op ? "true" : "false", f->color_mask[0] ? "true" : "false", f->color_mask[1] ? "true" : "false",
            f->color_mask[2] ? "true" : "false", f->color_mask[3] ? "true" : "false", f->written[0], f->written[1],
            f->written[2], f->written[3]);
    } else {
        put(&o, "null");
    }
    put(&o, "\n}\n");
    return finish(&o);
}

/* ---- text ---- */

static void t3(struct out *o, const double v[3]) { put(o, "(%.4f, %.4f, %.4f)", v[0], v[1], v[2]); }
static void t4f(struct out *o, const float v[4])
{
    put(o, "(%.4f, %.4f, %.4f, %.4f)", (double)v[0], (double)v[1], (double)v[2], (double)v[3]);
}

static void text_terms(struct out *o, const char *face, const struct ilumina_color_terms *t, int separate)
{
    put(o, "    %s colour = emission + global ambient x a_cm + sum over lights of att x spot x (ambient + diffuse + specular)\n",
        face);
    put(o, "      emission  e_cm                     = "); t3(o, t->emission); put(o, "\n");
    put(o, "      global    a_cs x a_cm              = "); t3(o, t->scene_ambient); put(o, "\n");
    for (int j = 0; j < t->nlights; j++) {
        const struct ilumina_light_term *L = &t->light[j];
        put(o, "      GL_LIGHT%d (%s): n.VP = %.4f", L->index, L->positional ? "positional" : "directional", L->n_dot_vp);
        if (L->outside_cone) {
            put(o, ", outside the spot cone: adds nothing\n");
            continue;
        }
        put(o, ", f = %d, n.h = %.4f, attenuation = %.4f, spot = %.4f\n", L->f, L->n_dot_h, L->attenuation, L->spot);
        put(o, "        ambient   a_cm x a_cl            = "); t3(o, L->ambient); put(o, "\n");
        put(o, "        diffuse   max(n.VP,0) d_cm d_cl  = "); t3(o, L->diffuse); put(o, "\n");
        put(o, "        specular  f (n.h)^%-6g s_cm s_cl = ", (double)t->shininess); t3(o, L->specular); put(o, "\n");
        put(o, "        adds      att x spot x (...)     = "); t3(o, L->primary);
        if (separate) { put(o, ", to the secondary colour "); t3(o, L->secondary); }
        put(o, "\n");
    }
    put(o, "      sum                                = "); t3(o, t->sum); put(o, ", alpha %.4f (d_cm alpha)\n", t->sum[3]);
    put(o, "      clamped to [0, 1]                  = "); t4f(o, t->clamped); put(o, "\n");
    if (separate) { put(o, "      secondary colour                   = "); t4f(o, t->secondary); put(o, "\n"); }
}

static void text_vertex(struct out *o, const struct ilumina_vertex *v)
{
    if (v->index < 0) {
        put(o, "  a vertex made by clipping: colour "); t4f(o, v->color[0]); put(o, "\n");
        return;
    }
    put(o, "  vertex %d", v->index);
    if (!v->lit) {
        put(o, ": lighting off, its colour is glColor "); t4f(o, v->input_color); put(o, " clamped\n");
        return;
    }
    put(o, ": eye position "); t3(o, v->eye); put(o, ", normal n M^-1 "); t3(o, v->normal);
    put(o, ", lit with "); t3(o, v->normal_used); put(o, "\n");
    text_terms(o, "front", &v->front, v->front.separate_specular);
    if (v->two_sided) text_terms(o, "back", &v->back, v->back.separate_specular);
}

char *explain_text(const struct ilumina_explanation *e)
{
    struct out o = { 0 };
    put(&o, "pixel (%d, %d): RGBA (%u, %u, %u, %u)\n", e->x, e->y, e->color[0], e->color[1], e->color[2], e->color[3]);
    if (!e->written) {
        put(&o, "  nothing has written it since explaining began (%ld fragments reached it)\n", e->fragments);
        return finish(&o);
    }
    put(&o, "  written last by %s", e->writer);
    if (e->nvertices) {
        const struct ilumina_primitive *p = &e->primitive;
        put(&o, ": primitive %ld of draw %ld (%s), %s face, %s shading%s", p->index, p->draw, p->mode,
            p->front ? "front" : "back", p->flat ? "flat" : "smooth", p->clipped ? ", clipped" : "");
        if (p->polygon_vertices > 3 && e->nvertices == 3) put(&o, ", fan triangle %d", p->fan);
        if (p->flat) put(&o, "; every vertex has vertex %d's colour (the provoking vertex)", p->provoking);
    }
    put(&o, "\n  %ld fragments reached the pixel, %ld were written\n", e->fragments, e->writes);
    const struct ilumina_fragment *f = &e->fragment;
    if (e->nvertices > 1) {
        put(&o, "  colour = sum of weight x vertex colour (perspective-correct):\n");
        for (int i = 0; i < e->nvertices; i++) {
            put(&o, "    %s %.6f x ", i ? "+" : " ", e->vertex[i].weight);
            t4f(&o, e->vertex[i].color[0]);
            put(&o, "   (vertex %d)\n", e->vertex[i].index);
        }
        put(&o, "    = "); t4f(&o, f->interpolated[0]); put(&o, "\n");
    } else if (e->nvertices == 1) {
        put(&o, "  colour = the point's vertex colour "); t4f(&o, f->interpolated[0]); put(&o, "\n");
    }
    if (f->textured) {
        put(&o, "  texturing at (s, t, r) = "); t3(&o, f->texcoord[0]);
        put(&o, " (unit 0) and "); t3(&o, f->texcoord[1]); put(&o, " (unit 1) gives "); t4f(&o, f->textured_color);
        put(&o, "\n");
    }
    if (f->color_sum) { put(&o, "  plus the secondary colour (3.9): "); t3(&o, f->after_sum); put(&o, "\n"); }
    if (f->fogged) {
        put(&o, "  fog: factor %.4f at coordinate %.4f, f C + (1 - f) C_fog = ", f->fog_factor, f->fog_coord);
        t3(&o, f->after_fog); put(&o, "\n");
    }
    if (f->alpha_test >= 0) put(&o, "  alpha test: passed\n");
    if (f->stencil_test >= 0) put(&o, "  stencil test: passed\n");
    if (f->depth_test >= 0) put(&o, "  depth test: passed (%u against %u stored)\n", f->depth_value, f->depth_stored);
    if (f->blended) {
        put(&o, "  blending: source "); t3(&o, f->blend_src); put(&o, " with destination "); t3(&o, f->blend_dst);
        put(&o, " = "); t3(&o, f->blend_result); put(&o, "\n");
    }
    put(&o, "  written: (%u, %u, %u, %u) = round(255 x colour)\n", f->written[0], f->written[1], f->written[2],
        f->written[3]);
    if (e->has_provoking) {
        put(&o, "  flat shading: the colour is the provoking vertex's,");
        text_vertex(&o, &e->provoking);
    }
    for (int i = 0; i < e->nvertices; i++)
        text_vertex(&o, &e->vertex[i]);
    return finish(&o);
}
