/* test_explain.c: the lighting inspector adds up to what was drawn.
 *
 * Every scene of the image tests (tests/diff/scenes.c) is drawn once with
 * the inspector off, then ROUNDS times more, each time explaining another
 * random pixel of each scene. For each explained pixel:
 *  - the image is the same, bit for bit, as with the inspector off;
 *  - the explanation's colour is the pixel's;
 *  - the last writer's fragment wrote that colour;
 *  - a triangle's colour is rebuilt here from its vertices' colours and
 *    weights by the rasterizer's formula (docs/explain.md), and must equal
 *    the interpolated colour bit for bit; with nothing after
 *    interpolation (no texture, colour sum, fog or blending), its 8-bit
 *    value is the pixel;
 *  - each lit vertex's sum is rebuilt from its terms in the documented
 *    order and must equal the kernel's, its clamped colour must be the
 *    clamped sum, and (smooth shading, a vertex not made by clipping) it
 *    must be the colour the vertex was rasterized with.
 * The arithmetic here is written from docs/explain.md and section 2.14.1,
 * not from ilumina's sources. */
#define SCENE_HOOKS 1
#define main scenes_main
#include "../diff/scenes.c"
#undef main

#include "ilumina/ilumina.h"

#include <stdlib.h>

#define ROUNDS 8
#define MAX_SCENES 128

static int failures, checked, triangles_checked, lines_checked, vertices_checked, round_no;
static int writers[8];
static const char *const kinds[8] = { "triangle", "line", "point", "clear", "bitmap", "draw_pixels", "copy_pixels",
                                      "accum" };
static int scene_index;
static unsigned char *reference[MAX_SCENES];
static int target_x, target_y;

#define CHECK(cond, ...)                                                                  \
    do {                                                                                  \
        if (!(cond)) {                                                                    \
            failures++;                                                                   \
            if (failures < 40) {                                                          \
                fprintf(stderr, "FAIL %s pixel (%d, %d): ", name, target_x, target_y);   \
                fprintf(stderr, __VA_ARGS__);                                             \
                fprintf(stderr, "\n");                                                    \
            }                                                                             \
        }                                                                                 \
    } while (0)

static unsigned rng_state;
static unsigned rng(void)
{
    rng_state = rng_state * 1103515245u + 12345u;
    return (rng_state >> 16) & 0x7fff;
}

static void scene_hook_begin(void)
{
    if (round_no == 0)
        return;
    rng_state = (unsigned)(round_no * 7919 + scene_index * 104729);
    target_x = (int)(rng() % W);
    target_y = (int)(rng() % H);
    /* odd rounds: a pixel something other than the clear wrote, when the
     * scene has one within a few tries */
    const unsigned char *ref = scene_index < MAX_SCENES ? reference[scene_index] : NULL;
    for (int tries = 0; (round_no & 1) && ref && tries < 64; tries++) {
        const unsigned char *p = ref + ((size_t)target_y * W + (size_t)target_x) * 4;
        if (!(p[0] == 0 && p[1] == 0 && p[2] == 51))
            break;
        target_x = (int)(rng() % W);
        target_y = (int)(rng() % H);
    }
    if (!ilumina_explain_pixel(target_x, target_y)) {
        fprintf(stderr, "ilumina_explain_pixel failed\n");
        exit(1);
    }
}

static float clampf(double v) { return (float)(v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v); }
static unsigned char to8(double v) { return (unsigned char)(clampf(v) * 255.0 + 0.5); }

/* 2.14.1 as docs/explain.md orders the additions */
static void check_terms(const char *name, const struct ilumina_color_terms *t)
{
    for (int k = 0; k < 3; k++) {
        double scene = t->emission[k] + t->scene_ambient[k];
        CHECK(scene == t->scene[k], "scene %d: %.17g + %.17g != %.17g", k, t->emission[k], t->scene_ambient[k], t->scene[k]);
        double pri = t->scene[k], sec = 0.0;
        for (int j = 0; j < t->nlights; j++) {
            const struct ilumina_light_term *L = &t->light[j];
            if (L->outside_cone)
                continue;
            double scale = L->attenuation * L->spot, a = L->ambient[k] + L->diffuse[k];
            double add = t->separate_specular ? scale * a : scale * (a + L->specular[k]);
            double add2 = t->separate_specular ? scale * L->specular[k] : 0.0;
            CHECK(add == L->primary[k], "light %d channel %d adds %.17g, terms give %.17g", L->index, k, L->primary[k], add);
            CHECK(add2 == L->secondary[k], "light %d channel %d adds %.17g to the secondary, terms give %.17g", L->index,
                  k, L->secondary[k], add2);
            pri += L->primary[k];
            sec += L->secondary[k];
        }
        CHECK(pri == t->sum[k], "sum %d: %.17g, terms add to %.17g", k, t->sum[k], pri);
        CHECK(sec == t->secondary_sum[k], "secondary sum %d", k);
        CHECK(clampf(t->sum[k]) == t->clamped[k], "clamped %d", k);
        CHECK(clampf(t->secondary_sum[k]) == t->secondary[k], "secondary clamped %d", k);
    }
    CHECK(clampf(t->sum[3]) == t->clamped[3], "alpha");
}

static void scene_hook_end(const char *name)
{
    int s = scene_index++;
    if (s >= MAX_SCENES)
        return;
    if (round_no == 0) {
        reference[s] = malloc(sizeof pixels);
        memcpy(reference[s], pixels, sizeof pixels);
        return;
    }
    CHECK(memcmp(reference[s], pixels, sizeof pixels) == 0, "the image changed with the inspector on");
    struct ilumina_explanation e;
    if (!ilumina_explain_get(&e)) {
        CHECK(0, "no explanation");
        return;
    }
    ilumina_explain_off();
    checked++;
    const unsigned char *px = pixels + ((size_t)target_y * W + (size_t)target_x) * 4;
    int eight_bit = strcmp(name, "format_rgb565") != 0;
    if (eight_bit)
        CHECK(memcmp(px, e.color, 4) == 0, "colour (%u %u %u %u), the pixel is (%u %u %u %u)", e.color[0], e.color[1],
              e.color[2], e.color[3], px[0], px[1], px[2], px[3]);
    CHECK(e.written, "nothing wrote the pixel (every scene clears)");
    if (!e.written)
        return;
    int rgb_only = !strcmp(name, "format_rgb") || !strcmp(name, "format_bgr");
    if (eight_bit)
        CHECK(memcmp(e.fragment.written, e.color, rgb_only ? 3 : 4) == 0, "the %s wrote (%u %u %u %u)", e.writer,
              e.fragment.written[0], e.fragment.written[1], e.fragment.written[2], e.fragment.written[3]);
    for (int k = 0; k < 8; k++)
        if (strcmp(e.writer, kinds[k]) == 0)
            writers[k]++;
    if (strcmp(e.writer, "triangle") == 0) {
        CHECK(e.nvertices == 3, "a triangle with %d vertices", e.nvertices);
        const struct ilumina_vertex *v = e.vertex;
        double lin_sum = v[0].linear_weight + v[1].linear_weight + v[2].linear_weight;
        CHECK(lin_sum > 0.999999 && lin_sum < 1.000001, "linear weights add to %.17g", lin_sum);
        /* the rasterizer's formula: relative to the first vertex, each
         * weight over its clip w, normalised by one reciprocal */
        double iw[3] = { 1.0 / v[0].window[3], 1.0 / v[1].window[3], 1.0 / v[2].window[3] };
        double p1 = v[1].linear_weight * iw[1], p2 = v[2].linear_weight * iw[2];
        double r = 1.0 / (v[0].linear_weight * iw[0] + p1 + p2);
        for (int c = 0; c < 2; c++)
            for (int k = 0; k < 4; k++) {
                double c0 = v[0].color[c][k];
                float got = (float)(c0 + (p1 * (v[1].color[c][k] - c0) + p2 * (v[2].color[c][k] - c0)) * r);
                if (c == 1 && !e.fragment.color_sum) /* not interpolated unless added (3.9): the first vertex's */
                    got = v[0].color[1][k];
                CHECK(got == e.fragment.interpolated[c][k], "colour %d.%d: weights give %.9g, drawn %.9g", c, k,
                      (double)got, (double)e.fragment.interpolated[c][k]);
            }
        const struct ilumina_fragment *f = &e.fragment;
        if (!f->textured && !f->color_sum && !f->fogged && !f->blended && !f->logic_op && eight_bit && !rgb_only)
            for (int k = 0; k < 4; k++)
                CHECK(!f->color_mask[k] || to8(f->interpolated[0][k]) == px[k], "channel %d: 255 x %.9g rounds to %u, the pixel is %u", k,
                      (double)f->interpolated[0][k], to8(f->interpolated[0][k]), px[k]);
        triangles_checked++;
    }
    if (e.nvertices && e.primitive.flat && e.has_provoking && e.provoking.lit) {
        /* 2.14.7: every vertex carries the provoking vertex's colour */
        const struct ilumina_vertex *pv = &e.provoking;
        const struct ilumina_color_terms *t = pv->two_sided && !e.primitive.front ? &pv->back : &pv->front;
        check_terms(name, t);
        for (int i = 0; i < e.nvertices; i++)
            CHECK(memcmp(e.vertex[i].color[0], t->clamped, sizeof t->clamped) == 0,
                  "flat: vertex %d does not carry provoking vertex %d's colour", e.vertex[i].index, pv->index);
        vertices_checked++;
    }
    if (strcmp(e.writer, "line") == 0 && e.nvertices == 2) {
        /* docs/explain.md: t is the second vertex's linear weight */
        const struct ilumina_vertex *v = e.vertex;
        double t = v[1].linear_weight, ia = (1.0 - t) / v[0].window[3], ib = t / v[1].window[3], q = ia + ib;
        for (int k = 0; k < 4; k++) {
            double ca = v[0].color[0][k];
            float got = (float)(ca + ib * (v[1].color[0][k] - ca) / q);
            CHECK(got == e.fragment.interpolated[0][k], "line colour %d: t %.17g gives %.9g, drawn %.9g", k, t,
                  (double)got, (double)e.fragment.interpolated[0][k]);
        }
        lines_checked++;
    }
    for (int i = 0; i < e.nvertices; i++) {
        const struct ilumina_vertex *v = &e.vertex[i];
        if (!v->lit)
            continue;
        check_terms(name, &v->front);
        if (v->two_sided)
            check_terms(name, &v->back);
        vertices_checked++;
        if (e.primitive.flat || v->index < 0)
            continue;
        const struct ilumina_color_terms *t = v->two_sided && !e.primitive.front ? &v->back : &v->front;
        for (int k = 0; k < 4; k++)
            CHECK(t->clamped[k] == v->color[0][k], "vertex %d channel %d: terms clamp to %.9g, rasterized %.9g",
                  v->index, k, (double)t->clamped[k], (double)v->color[0][k]);
    }
}

/* One more scene: a lit GL_POLYGON of 3000 vertices (smooth and flat), whose
 * candidates keep only the vertices of the fan triangles near the pixel. */
static void big_polygon_scene(GLenum shade)
{
    static unsigned char buffer[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H))
        exit(2);
    begin_scene();
    ortho();
    one_light();
    glShadeModel(shade);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 3000; i++) {
        double a = 2 * M_PI * i / 3000;
        glNormal3d(cos(3 * a), sin(5 * a), 1.0);
        glVertex2d(80 + 70 * cos(a), 60 + 55 * sin(a));
    }
    glEnd();
    end_scene(shade == GL_FLAT ? "big_polygon_flat" : "big_polygon");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* A textured line, point and bitmap: the fragment's interpolated colour
 * is the one before texturing (the vertex's, the raster colour's), its
 * textured colour the texel modulating it, with the texture coordinates
 * at the fragment. A texture of one texel makes the texel known. */
static void textured_writers(void)
{
    const char *name = "textured_writers"; /* for CHECK */
    target_x = 40;
    target_y = 30;
    static unsigned char buffer[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H))
        exit(2);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    static const unsigned char texel[4] = { 102, 204, 51, 255 };
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.5f, 1.0f, 0.25f, 1.0f);
    static const char *const writer[3] = { "line", "point", "bitmap" };
    static const GLubyte bits[16] = { 0xff, 0, 0, 0, 0xff, 0, 0, 0, 0xff, 0, 0, 0, 0xff, 0, 0, 0 }; /* rows of 4 bytes: GL_UNPACK_ALIGNMENT */
    for (int w = 0; w < 3; w++) {
        glClear(GL_COLOR_BUFFER_BIT);
        ilumina_explain_pixel(40, 30);
        glTexCoord2f(0.25f, 0.75f);
        if (w == 0) {
            glBegin(GL_LINES); glVertex2f(10, 30.5f); glVertex2f(90, 30.5f); glEnd();
        } else if (w == 1) {
            glPointSize(3);
            glBegin(GL_POINTS); glVertex2f(40.5f, 30.5f); glEnd();
        } else {
            glRasterPos2f(39.5f, 29.5f);
            glBitmap(8, 4, 0, 0, 0, 0, bits);
        }
        struct ilumina_explanation e;
        CHECK(ilumina_explain_get(&e) && e.written, "textured %s: not written", writer[w]);
        CHECK(strcmp(e.writer, writer[w]) == 0, "textured %s: written by %s", writer[w], e.writer);
        const float color[4] = { 0.5f, 1.0f, 0.25f, 1.0f };
        CHECK(e.fragment.textured, "textured %s: not textured", writer[w]);
        for (int k = 0; k < 4; k++) {
            CHECK(e.fragment.interpolated[0][k] == color[k], "textured %s: interpolated %d is %.9g, not the colour %.9g",
                  writer[w], k, (double)e.fragment.interpolated[0][k], (double)color[k]);
            float modulated = (float)(texel[k] / 255.0 * color[k]);
            CHECK(fabs(e.fragment.textured_color[k] - modulated) < 1e-6, "textured %s: textured %d is %.9g, not %.9g",
                  writer[w], k, (double)e.fragment.textured_color[k], (double)modulated);
        }
        CHECK(e.fragment.texcoord[0][0] == 0.25 && e.fragment.texcoord[0][1] == 0.75,
              "textured %s: texture coordinates %g %g", writer[w], e.fragment.texcoord[0][0], e.fragment.texcoord[0][1]);
        ilumina_explain_off();
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

int main(void)
{
    for (round_no = 0; round_no <= ROUNDS; round_no++) {
        scene_index = 0;
        scenes_main(2, (char *[]){ "test_explain", "", NULL }); /* "": no files written */
        big_polygon_scene(GL_SMOOTH);
        big_polygon_scene(GL_FLAT);
    }
    textured_writers();
    printf("%d pixels explained; last written by:", checked);
    for (int k = 0; k < 8; k++)
        printf(" %s %d%s", kinds[k], writers[k], k < 7 ? "," : "");
    printf("; %d triangles and %d lines rebuilt from their weights, %d lit vertices from their terms: %d failures\n",
           triangles_checked, lines_checked, vertices_checked, failures);
    /* the scenes have every kind of writer; enough of the main ones must have been met */
    if (triangles_checked < 100 || lines_checked < 1 || writers[3] < 1 || vertices_checked < 100)
        failures++;
    for (int s = 0; s < MAX_SCENES; s++)
        free(reference[s]);
    return failures ? 1 : (checked > 0 ? 0 : 1);
}
