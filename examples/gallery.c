/* gallery.c: one image for each concept of the lesson (shared/seed), and a
 * labelled contact sheet of all of them.
 *
 *   gallery [OUTDIR]      writes OUTDIR/NN-name.png, OUTDIR/contact-sheet.png
 *                         and OUTDIR/captions.md
 *
 * Each tile is a small scene drawn with the GL calls the lesson teaches,
 * usually two or three variations side by side so the concept shows as a
 * difference. Each gets a caption from ilumina's lighting inspector: one
 * pixel (marked with a cross on the contact sheet) with its formula and
 * numbers. The images in docs/ come from here. */
#include "font5x7.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <ilumina/ilumina.h>
#include <math.h>
#include <png.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define TILE 224
static GLubyte tile[TILE * TILE * 4];

/* ---- geometry ---- */

/* A unit sphere, quads wound counter-clockwise seen from outside; with
 * rainbow, each vertex also gets a colour from its longitude. */
static void sphere_colored(int slices, int stacks, int rainbow)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            if (rainbow)
                glColor3d(0.5 + 0.5 * cos(p), 0.5 + 0.5 * cos(p - 2.1), 0.5 + 0.5 * cos(p + 2.1));
            double x0 = cos(t0) * cos(p), y0 = sin(t0), z0 = -cos(t0) * sin(p);
            double x1 = cos(t1) * cos(p), y1 = sin(t1), z1 = -cos(t1) * sin(p);
            glNormal3d(x1, y1, z1); glVertex3d(x1, y1, z1);
            glNormal3d(x0, y0, z0); glVertex3d(x0, y0, z0);
        }
        glEnd();
    }
}

static void sphere(int slices, int stacks) { sphere_colored(slices, stacks, 0); }

/* A floor in the y = 0 plane, [-s, s]^2, finely divided so that per-vertex
 * lighting can show a spot or an attenuated pool of light. */
static void floor_grid(double s, int n)
{
    glNormal3f(0, 1, 0);
    for (int i = 0; i < n; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= n; j++) {
            double x = -s + 2 * s * j / n, z0 = -s + 2 * s * i / n, z1 = -s + 2 * s * (i + 1) / n;
            glVertex3d(x, 0, z1);
            glVertex3d(x, 0, z0);
        }
        glEnd();
    }
}

static void at(float x, float y, float z, float scale, void (*draw)(void))
{
    glPushMatrix();
    glTranslatef(x, y, z);
    glScalef(scale, scale, scale);
    draw();
    glPopMatrix();
}

static void smooth_sphere(void) { sphere(48, 24); }
static void coarse_sphere(void) { sphere(14, 7); }

static void light(GLenum l, float x, float y, float z, float w)
{
    GLfloat p[4] = { x, y, z, w };
    glLightfv(l, GL_POSITION, p);
    glEnable(l);
}

static void material(GLenum pname, float r, float g, float b)
{
    GLfloat c[4] = { r, g, b, 1 };
    glMaterialfv(GL_FRONT_AND_BACK, pname, c);
}

static void camera_spheres(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 3, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -7.5f);
}

static void camera_floor(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -1.5f, -6);
    glRotatef(30, 1, 0, 0);
}

/* ---- the concepts ---- */

static void emission(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_DIFFUSE, 0.2f, 0.3f, 0.8f);
    at(-1.25f, 0, 0, 1.1f, smooth_sphere);
    material(GL_EMISSION, 0.6f, 0.35f, 0.0f); /* its own light, added to all else */
    at(1.25f, 0, 0, 1.1f, smooth_sphere);
}

static void global_ambient(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_DIFFUSE, 0.9f, 0.4f, 0.2f);
    material(GL_AMBIENT, 0.9f, 0.4f, 0.2f);
    GLfloat none[4] = { 0, 0, 0, 1 }, some[4] = { 0.35f, 0.35f, 0.35f, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    at(-1.25f, 0, 0, 1.1f, smooth_sphere);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, some); /* the dark side is lifted */
    at(1.25f, 0, 0, 1.1f, smooth_sphere);
}

static void ambient_diffuse_specular(void)
{
    camera_spheres();
    GLfloat none[4] = { 0, 0, 0, 1 }, amb[4] = { 0.4f, 0.4f, 0.4f, 1 }, spec[4] = { 1, 1, 1, 1 };
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    material(GL_AMBIENT, 0.3f, 0.8f, 0.4f);
    material(GL_DIFFUSE, 0.3f, 0.8f, 0.4f);
    material(GL_SPECULAR, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    light(GL_LIGHT0, 1, 1, 1, 0);
    /* left: the light's ambient term alone; middle: diffuse; right: + specular */
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, none);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    at(-1.6f, 0, 0, 0.72f, smooth_sphere);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, spec);
    at(0, 0, 0, 0.72f, smooth_sphere);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    at(1.6f, 0, 0, 0.72f, smooth_sphere);
}

static void shininess(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_DIFFUSE, 0.6f, 0.1f, 0.1f);
    material(GL_SPECULAR, 1, 1, 1);
    static const float s[3] = { 4, 25, 120 };
    for (int i = 0; i < 3; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, s[i]);
        at(-1.6f + 1.6f * i, 0, 0, 0.72f, smooth_sphere);
    }
}

static void attenuation(void)
{
    camera_floor();
    GLfloat warm[4] = { 1, 0.9f, 0.7f, 1 };
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    light(GL_LIGHT0, 0, 0.6f, 0, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.4f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.6f);
    material(GL_DIFFUSE, 0.8f, 0.8f, 0.8f);
    floor_grid(4, 64);
}

static void spot_cutoff(void)
{
    camera_floor();
    GLfloat down[3] = { 0, -1, 0 };
    material(GL_DIFFUSE, 0.9f, 0.9f, 0.9f);
    light(GL_LIGHT0, -1.6f, 2.5f, 0, 1);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 15);
    light(GL_LIGHT1, 1.6f, 2.5f, 0, 1);
    GLfloat white[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
    floor_grid(4, 96);
}

static void spot_exponent(void)
{
    camera_floor();
    GLfloat down[3] = { 0, -1, 0 }, white[4] = { 1, 1, 1, 1 };
    material(GL_DIFFUSE, 0.9f, 0.9f, 0.9f);
    light(GL_LIGHT0, -1.6f, 2.5f, 0, 1);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0);
    light(GL_LIGHT1, 1.6f, 2.5f, 0, 1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 40);
    floor_grid(4, 96);
}

static void directional_positional(void)
{
    camera_floor();
    material(GL_DIFFUSE, 0.9f, 0.9f, 0.6f);
    /* left half: a directional light (w = 0), the same everywhere */
    light(GL_LIGHT0, 0.3f, 1, 0.2f, 0);
    glPushMatrix();
    glTranslatef(-2.05f, 0, 0);
    glScalef(0.5f, 1, 1);
    floor_grid(4, 64);
    glPopMatrix();
    glDisable(GL_LIGHT0);
    /* right half: a positional light (w = 1) just above the floor */
    light(GL_LIGHT1, 2.05f, 0.8f, 0, 1);
    GLfloat white[4] = { 1, 1, 1, 1 };
    glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
    glPushMatrix();
    glTranslatef(2.05f, 0, 0);
    glScalef(0.5f, 1, 1);
    glEnable(GL_NORMALIZE);
    floor_grid(4, 64);
    glPopMatrix();
}

static void flat_gouraud(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_DIFFUSE, 0.9f, 0.7f, 0.2f);
    material(GL_SPECULAR, 0.6f, 0.6f, 0.6f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glShadeModel(GL_FLAT);
    at(-1.25f, 0, 0, 1.1f, coarse_sphere);
    glShadeModel(GL_SMOOTH);
    at(1.25f, 0, 0, 1.1f, coarse_sphere);
}

static void normalize_scaled(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_DIFFUSE, 0.25f, 0.5f, 0.8f);
    /* glScalef(0.5) halves the sphere and doubles its transformed normals */
    glDisable(GL_NORMALIZE);
    at(-1.25f, 0, 0, 1.1f * 0.5f, smooth_sphere);
    glEnable(GL_NORMALIZE);
    at(1.25f, 0, 0, 1.1f * 0.5f, smooth_sphere);
}

static void opened_sphere(void)
{
    GLdouble cut[4] = { 0, -1, 0, 0.35 }; /* y <= 0.35: the top comes off */
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    smooth_sphere();
    glDisable(GL_CLIP_PLANE0);
}

static void two_sided(void)
{
    camera_spheres();
    glRotatef(35, 1, 0, 0);
    light(GL_LIGHT0, 0.5f, 1, 1, 0);
    material(GL_DIFFUSE, 0.9f, 0.5f, 0.2f);
    GLfloat inside[4] = { 0.2f, 0.5f, 0.95f, 1 };
    glMaterialfv(GL_BACK, GL_DIFFUSE, inside);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE); /* left: the inside lit as if it faced out */
    at(-1.25f, 0, 0, 1.1f, opened_sphere);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  /* right: back faces, -n, the back material */
    at(1.25f, 0, 0, 1.1f, opened_sphere);
}

static void rainbow_sphere(void) { sphere_colored(48, 24, 1); }

static void color_material(void)
{
    camera_spheres();
    light(GL_LIGHT0, 1, 1, 1, 0);
    material(GL_SPECULAR, 0.8f, 0.8f, 0.8f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL); /* glColor now sets ambient and diffuse */
    glRotatef(-20, 0, 1, 0);
    at(0, 0, 0, 1.6f, rainbow_sphere);
}

/* x, y: the pixel the caption explains (image coordinates, top row 0) */
struct concept { const char *file, *label; void (*draw)(void); int x, y; };
static int explained; /* the inspector took the pixel (ILUMINA_EXPLAIN may hold it) */

static const struct concept concepts[] = {
    { "01-emission", "EMISION", emission, 170, 112 },
    { "02-global-ambient", "AMBIENTE GLOBAL: 0 / 0.35", global_ambient, 150, 140 },
    { "03-ambient-diffuse-specular", "AMBIENTE / DIFUSA / ESPECULAR", ambient_diffuse_specular, 200, 108 },
    { "04-shininess", "BRILLO: 4 / 25 / 120", shininess, 122, 96 },
    { "05-attenuation", "ATENUACION", attenuation, 112, 170 },
    { "06-spot-cutoff", "FOCO, CORTE: 15 / 30", spot_cutoff, 50, 172 },
    { "07-spot-exponent", "FOCO, EXPONENTE: 0 / 40", spot_exponent, 168, 172 },
    { "08-directional-positional", "DIRECCIONAL / POSICIONAL", directional_positional, 186, 167 },
    { "09-flat-gouraud", "GL_FLAT / GL_SMOOTH", flat_gouraud, 52, 92 },
    { "10-normalize", "ESCALA 0.5: SIN / CON NORMALIZE", normalize_scaled, 56, 112 },
    { "11-two-sided", "UNA CARA / DOS CARAS", two_sided, 168, 97 },
    { "12-color-material", "GL_COLOR_MATERIAL", color_material, 112, 112 },
};
#define NCONCEPTS ((int)(sizeof concepts / sizeof concepts[0]))

/* ---- images ---- */

static int write_png(const char *path, int w, int h, const unsigned char *rgb_top_first)
{
    FILE *f = fopen(path, "wb");
    if (!f) { perror(path); return 0; }
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        fclose(f);
        return 0;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < h; y++)
        png_write_row(png, rgb_top_first + (size_t)y * (size_t)w * 3);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
    return 1;
}

static void render(const struct concept *c)
{
    explained = ilumina_explain_pixel(c->x, TILE - 1 - c->y); /* GL's window y goes up */
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glClearColor(0.07f, 0.07f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE); /* the scenes scale their spheres (tile 10 shows why) */
    c->draw();
    glFinish();
    glPopAttrib();
}

/* ---- captions, from the inspector (docs/explain.md) ---- */

static int put(char *out, size_t n, size_t *at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int m = *at < n ? vsnprintf(out + *at, n - *at, fmt, ap) : 0;
    va_end(ap);
    if (m > 0) *at += (size_t)m;
    return m;
}

#define RGB3(v) (v)[0], (v)[1], (v)[2]

/* One explained pixel: what drew it, and the lesson's formula with the
 * numbers of the vertex that weighs most (under GL_FLAT, the provoking
 * vertex's colour is every vertex's). */
static void caption(const struct concept *c, char *out, size_t n)
{
    struct ilumina_explanation e;
    size_t at = 0;
    out[0] = 0;
    if (!explained) {
        put(out, n, &at, "(no caption: ILUMINA_EXPLAIN chose another pixel)");
        return;
    }
    if (!ilumina_explain_get(&e) || !e.written || e.nvertices == 0) {
        put(out, n, &at, "pixel (%d, %d): background", c->x, c->y);
        return;
    }
    put(out, n, &at, "pixel (%d, %d) = RGB (%u, %u, %u), written by a %s of a %s, %s face, %s shading.", c->x, c->y,
        RGB3(e.color), e.writer, e.primitive.mode, e.primitive.front ? "front" : "back",
        e.primitive.flat ? "flat" : "smooth");
    int best = 0;
    for (int i = 1; i < e.nvertices; i++)
        if (e.vertex[i].weight > e.vertex[best].weight) best = i;
    const struct ilumina_vertex *v = e.has_provoking ? &e.provoking : &e.vertex[best];
    if (e.has_provoking)
        put(out, n, &at, " Every vertex has the provoking vertex's colour.");
    if (!v->lit) {
        put(out, n, &at, " Unlit.");
        return;
    }
    const struct ilumina_color_terms *t = v->two_sided && !e.primitive.front ? &v->back : &v->front;
    put(out, n, &at, " Vertex %d (weight %.3f, %s material): emission (%.3f, %.3f, %.3f)"
        " + global ambient x a_cm (%.3f, %.3f, %.3f)", v->index, v->weight, t == &v->back ? "back" : "front",
        RGB3(t->emission), RGB3(t->scene_ambient));
    for (int j = 0; j < t->nlights; j++) {
        const struct ilumina_light_term *L = &t->light[j];
        if (L->outside_cone) {
            put(out, n, &at, " + GL_LIGHT%d: outside the cone, 0", L->index);
            continue;
        }
        put(out, n, &at, " + GL_LIGHT%d: %.3f x %.3f x [ambient (%.3f, %.3f, %.3f) + n.VP %.3f x d (%.3f, %.3f, %.3f)",
            L->index, L->attenuation, L->spot, RGB3(L->ambient), L->n_dot_vp,
            RGB3(L->diffuse));
        if (L->f)
            put(out, n, &at, " + (n.h %.3f)^%g x s = (%.3f, %.3f, %.3f)", L->n_dot_h, (double)t->shininess,
                RGB3(L->specular));
        put(out, n, &at, "]");
    }
    put(out, n, &at, " = (%.3f, %.3f, %.3f), clamped (%.3f, %.3f, %.3f).", RGB3(t->sum),
        (double)t->clamped[0], (double)t->clamped[1], (double)t->clamped[2]);
    if (e.nvertices > 1) {
        put(out, n, &at, " The weights");
        for (int i = 0; i < e.nvertices; i++)
            put(out, n, &at, "%s %.3f", i ? "," : "", e.vertex[i].weight);
        put(out, n, &at, " give (%.4f, %.4f, %.4f);", (double)e.fragment.interpolated[0][0],
            (double)e.fragment.interpolated[0][1], (double)e.fragment.interpolated[0][2]);
    }
    put(out, n, &at, " x 255, rounded: (%u, %u, %u).", RGB3(e.fragment.written));
}

/* the contact sheet: tiles in a grid, each with its label underneath */
#define COLS 4
#define PAD 8
#define LABEL 18

static void draw_text(unsigned char *img, int w, int x0, int y0, const char *s)
{
    for (; *s; s++, x0 += 6) {
        const struct glyph *g = NULL;
        for (unsigned k = 0; k < sizeof font5x7 / sizeof font5x7[0]; k++)
            if (font5x7[k].c == *s) g = &font5x7[k];
        if (!g) continue;
        for (int r = 0; r < 7; r++)
            for (int c = 0; c < 5; c++)
                if (g->rows[r][c] == '#') {
                    unsigned char *p = img + ((size_t)(y0 + r) * (size_t)w + (size_t)(x0 + c)) * 3;
                    p[0] = 230; p[1] = 230; p[2] = 220;
                }
    }
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "gallery";
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, tile, GL_UNSIGNED_BYTE, TILE, TILE)) {
        fprintf(stderr, "gallery: cannot create an OSMesa context\n");
        return 1;
    }
    int rows = (NCONCEPTS + COLS - 1) / COLS;
    int sw = PAD + COLS * (TILE + PAD), sh = PAD + rows * (TILE + LABEL + PAD);
    unsigned char *sheet = malloc((size_t)sw * (size_t)sh * 3);
    unsigned char *rgb = malloc((size_t)TILE * TILE * 3);
    if (!sheet || !rgb)
        return 1;
    memset(sheet, 24, (size_t)sw * (size_t)sh * 3);
    char path[1024];
    snprintf(path, sizeof path, "%s/captions.md", out);
    FILE *captions = fopen(path, "w");
    if (!captions) {
        perror(path);
        return 1;
    }
    fprintf(captions, "# The gallery, explained\n\nEach image with one pixel explained by ilumina's lighting inspector "
                      "(docs/explain.md), generated by `gallery`.\n\n");
    static char text[8192];
    for (int i = 0; i < NCONCEPTS; i++) {
        render(&concepts[i]);
        caption(&concepts[i], text, sizeof text);
        ilumina_explain_off();
        for (int y = 0; y < TILE; y++) /* GL rows are bottom first, PNG rows top first */
            for (int x = 0; x < TILE; x++)
                memcpy(rgb + ((size_t)y * TILE + (size_t)x) * 3, tile + ((size_t)(TILE - 1 - y) * TILE + (size_t)x) * 4, 3);
        snprintf(path, sizeof path, "%s/%s.png", out, concepts[i].file);
        if (!write_png(path, TILE, TILE, rgb))
            return 1;
        printf("%s  %s\n    %s\n", path, concepts[i].label, text);
        fprintf(captions, "- **%s** (`%s.png`): %s\n", concepts[i].label, concepts[i].file, text);
        int tx = PAD + (i % COLS) * (TILE + PAD), ty = PAD + (i / COLS) * (TILE + LABEL + PAD);
        for (int y = 0; y < TILE; y++)
            memcpy(sheet + ((size_t)(ty + y) * (size_t)sw + (size_t)tx) * 3, rgb + (size_t)y * TILE * 3, TILE * 3);
        static const unsigned char magenta[3] = { 255, 0, 255 };
        int cx = concepts[i].x, cy = concepts[i].y;
        for (int d = 2; d <= 4; d++) /* a small cross around the explained pixel */
            for (int q = 0; q < 4; q++) {
                int px = cx + (q == 0 ? d : q == 1 ? -d : 0), py = cy + (q == 2 ? d : q == 3 ? -d : 0);
                if (px >= 0 && px < TILE && py >= 0 && py < TILE)
                    memcpy(sheet + ((size_t)(ty + py) * (size_t)sw + (size_t)(tx + px)) * 3, magenta, 3);
            }
        int len = (int)strlen(concepts[i].label) * 6 - 1;
        draw_text(sheet, sw, tx + (TILE - len) / 2, ty + TILE + 6, concepts[i].label);
    }
    fclose(captions);
    snprintf(path, sizeof path, "%s/contact-sheet.png", out);
    if (!write_png(path, sw, sh, sheet))
        return 1;
    printf("%s  (%d images, rendered by %s)\n", path, NCONCEPTS, (const char *)glGetString(GL_VERSION));
    free(sheet);
    free(rgb);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
