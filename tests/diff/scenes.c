/* scenes.c: the image scenes of the differential test, one GL program built
 * twice (against ilumina and against Mesa's libOSMesa). Each scene is drawn
 * into a fresh 160x120 RGBA buffer, cleared to a colour no scene draws, and
 * written as OUTDIR/NAME.rgba (raw, bottom row first). scenecmp.c compares.
 *
 * Together the scenes cover issue 3: every primitive mode, clipping (the
 * frustum and user planes), flat and smooth shading, both provoking-vertex
 * conventions, faces, culling, two-sided lighting, polygon modes with edge
 * flags, polygon offset, lines (widths, stipple), points (sizes), the depth
 * test, scissor, colour mask, perspective, and lit meshes (one of
 * triangles far smaller than a pixel). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define W 160
#define H 120

static unsigned char pixels[W * H * 4];
static const char *outdir;

/* A program that includes this file may watch each scene: SCENE_HOOKS
 * names its functions, called as a scene begins (its context current) and
 * when its pixels are read (in pixels, RGBA, bottom row first). */
#ifdef SCENE_HOOKS
static void scene_hook_begin(void);
static void scene_hook_end(const char *name);
#else
static void scene_hook_begin(void) {}
static void scene_hook_end(const char *name) { (void)name; }
#endif

static void begin_scene(void)
{
    scene_hook_begin();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, W, H);
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f); /* background: (0, 0, 51, 255) */
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void write_scene(const char *name)
{
    scene_hook_end(name);
    if (!outdir)
        return;
    char path[512];
    snprintf(path, sizeof path, "%s/%s.rgba", outdir, name);
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(pixels, 1, sizeof pixels, f);
        fclose(f);
    }
}

static void end_scene(const char *name)
{
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPopAttrib();
    /* Mesa 22.3's glPopAttrib does not restore PROVOKING_VERTEX (see
     * known-differences.txt): reset it, so no scene inherits another's */
    glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
    write_scene(name);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

/* One directional light, normals renormalized (the spheres are scaled). */
static void one_light(void)
{
    static const GLfloat pos[4] = { 1, 1, 2, 0 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

/* A sphere of radius r; with tex, s runs around it and t from pole to pole. */
static void sphere_tex(double r, int slices, int stacks, int tex)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            double x0 = cos(t0) * cos(p), y0 = sin(t0), z0 = cos(t0) * sin(p);
            double x1 = cos(t1) * cos(p), y1 = sin(t1), z1 = cos(t1) * sin(p);
            glNormal3d(x1, y1, z1);
            if (tex) glTexCoord2d((double)j / slices, (double)(i + 1) / stacks);
            glVertex3d(r * x1, r * y1, r * z1);
            glNormal3d(x0, y0, z0);
            if (tex) glTexCoord2d((double)j / slices, (double)i / stacks);
            glVertex3d(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static void sphere(double r, int slices, int stacks) { sphere_tex(r, slices, stacks, 0); }

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.333, 1.333, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
}

static void rainbow_vertex(int i, float x, float y)
{
    static const float c[6][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 }, { 0, 1, 1 }, { 1, 0, 1 } };
    glColor3fv(c[i % 6]);
    glVertex2f(x, y);
}

/* ---- the scenes ----
 * sphere() winds its quads clockwise as seen from outside, so with
 * two-sided lighting the visible faces are back faces, lit with -n and the
 * back material: a test of the back colours. */

static void triangles(GLenum shade)
{
    ortho();
    glShadeModel(shade);
    glBegin(GL_TRIANGLES);
    rainbow_vertex(0, 10, 10); rainbow_vertex(1, 70, 20); rainbow_vertex(2, 30, 100);
    rainbow_vertex(3, 80, 10); rainbow_vertex(4, 150, 60); rainbow_vertex(5, 90, 110);
    glEnd();
}

static void strips_and_fans(GLenum shade, GLenum convention)
{
    ortho();
    glShadeModel(shade);
    glProvokingVertexEXT(convention);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) rainbow_vertex(i, 8 + i * 9.3f, (i & 1) ? 55 : 12);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    rainbow_vertex(0, 120, 30);
    for (int i = 0; i < 7; i++) rainbow_vertex(i + 1, 120 + 30 * (float)cos(i * 0.5), 30 + 25 * (float)sin(i * 0.5));
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; i++) rainbow_vertex(i, 140 + 15 * (float)cos(i * M_PI / 3), 90 + 15 * (float)sin(i * M_PI / 3));
    glEnd();
}

/* Quads apart: which vertex provokes a quad under the first-vertex convention
 * is implementation-dependent (QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION). */
static void quads(GLenum shade, GLenum convention)
{
    ortho();
    glShadeModel(shade);
    glProvokingVertexEXT(convention);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; i++) rainbow_vertex(i, 10 + (i / 2) * 18.7f, (i & 1) ? 110 : 70);
    glEnd();
    glBegin(GL_QUADS);
    rainbow_vertex(0, 90, 70); rainbow_vertex(1, 120, 72); rainbow_vertex(2, 118, 105); rainbow_vertex(3, 92, 100);
    rainbow_vertex(4, 10, 10); rainbow_vertex(5, 60, 12); rainbow_vertex(0, 58, 50); rainbow_vertex(1, 12, 48);
    glEnd();
}

static void lines(void)
{
    ortho();
    glBegin(GL_LINES);
    for (int i = 0; i < 12; i++) {
        double a = i * M_PI / 12;
        rainbow_vertex(i, 40, 60);
        rainbow_vertex(i + 1, 40 + 35 * (float)cos(a), 60 + 35 * (float)sin(a));
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 10; i++) rainbow_vertex(i, 85 + i * 7.3f, 20 + (i & 1) * 30.5f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; i++) rainbow_vertex(i, 120 + 25 * (float)cos(i * 1.2566), 85 + 25 * (float)sin(i * 1.2566));
    glEnd();
}

static void wide_lines_and_points(void)
{
    ortho();
    glLineWidth(3);
    glBegin(GL_LINES);
    rainbow_vertex(0, 10, 10); rainbow_vertex(1, 150, 30);
    rainbow_vertex(2, 20, 40); rainbow_vertex(3, 40, 110);
    glEnd();
    glLineWidth(1);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0xf0f0);
    glBegin(GL_LINE_STRIP);
    rainbow_vertex(4, 50, 60); rainbow_vertex(5, 150, 70); rainbow_vertex(0, 150, 110);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    static const float sizes[5] = { 1, 2, 3, 4, 7 };
    for (int i = 0; i < 5; i++) {
        glPointSize(sizes[i]);
        glBegin(GL_POINTS);
        rainbow_vertex(i, 70.3f + 15 * i, 90.6f);
        rainbow_vertex(i + 1, 70.5f + 15 * i, 100.5f);
        glEnd();
    }
}

static void polygon_modes(void)
{
    ortho();
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(3);
    glBegin(GL_QUADS); /* front: counter-clockwise; the edge flag hides one edge */
    rainbow_vertex(0, 10, 10);
    rainbow_vertex(1, 70, 12);
    glEdgeFlag(GL_FALSE);
    rainbow_vertex(2, 68, 70);
    glEdgeFlag(GL_TRUE);
    rainbow_vertex(3, 12, 68);
    glEnd();
    glBegin(GL_TRIANGLES); /* back: clockwise */
    rainbow_vertex(0, 90, 10); rainbow_vertex(1, 110, 70); rainbow_vertex(2, 150, 12);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; i++) rainbow_vertex(i, 80 + 30 * (float)cos(i * 0.8976), 95 + 20 * (float)sin(i * 0.8976));
    glEnd();
}

static void culling(void)
{
    ortho();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glBegin(GL_TRIANGLES);
    rainbow_vertex(0, 10, 10); rainbow_vertex(1, 60, 10); rainbow_vertex(2, 35, 60);  /* front */
    rainbow_vertex(0, 70, 10); rainbow_vertex(1, 95, 60); rainbow_vertex(2, 120, 10); /* back: culled */
    glEnd();
    glFrontFace(GL_CW);
    glBegin(GL_TRIANGLES);
    rainbow_vertex(3, 10, 70); rainbow_vertex(4, 35, 115); rainbow_vertex(5, 60, 70); /* front now */
    glEnd();
    glCullFace(GL_FRONT);
    glBegin(GL_TRIANGLES);
    rainbow_vertex(3, 90, 70); rainbow_vertex(4, 140, 70); rainbow_vertex(5, 115, 115); /* back: kept */
    glEnd();
}

static void clipping(void)
{
    perspective();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES); /* crosses the near plane and the sides */
    glColor3f(1, 0, 0); glVertex3f(-4, -1, 3);
    glColor3f(0, 1, 0); glVertex3f(3, -1.5f, -2);
    glColor3f(0, 0, 1); glVertex3f(0, 3, -1);
    glEnd();
    GLdouble plane[4] = { 1, 0.3, 0, 0.2 };
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0); glVertex3f(-3, -2, -1);
    glColor3f(0, 1, 1); glVertex3f(-1, -2, -1);
    glColor3f(1, 0, 1); glVertex3f(-1, 0, -1);
    glColor3f(1, 1, 1); glVertex3f(-3, 0, -1);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex3f(-2, 1.5f, 0); glVertex3f(2, 1.8f, 0);
    glEnd();
}

static void depth_test(GLenum func)
{
    ortho();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glBegin(GL_QUADS); /* a ramp in depth */
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex3f(10, 10, -0.9f); glVertex3f(150, 10, 0.9f); glVertex3f(150, 110, 0.9f); glVertex3f(10, 110, -0.9f);
    glEnd();
    glDepthFunc(func);
    glBegin(GL_TRIANGLES); /* crosses the ramp */
    glColor3f(1, 0, 0); glVertex3f(20, 20, 0.8f);
    glColor3f(0, 1, 0); glVertex3f(140, 30, -0.8f);
    glColor3f(0, 0, 1); glVertex3f(80, 100, 0.0f);
    glEnd();
}

static void offset_and_masks(void)
{
    ortho();
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.6f, 0.2f);
    glBegin(GL_QUADS); glVertex2f(10, 10); glVertex2f(150, 10); glVertex2f(150, 110); glVertex2f(10, 110); glEnd();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, -2);
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLES); glVertex2f(20, 20); glVertex2f(140, 30); glVertex2f(60, 100); glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.2f, 0.2f, 0.9f); /* coplanar without offset: GL_LESS fails */
    glBegin(GL_TRIANGLES); glVertex2f(100, 20); glVertex2f(150, 100); glVertex2f(70, 90); glEnd();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(30, 40, 60, 30);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES); glVertex2f(0, 0); glVertex2f(160, 0); glVertex2f(80, 120); glEnd();
}

/* Blending: translucent lit spheres over a smooth quad, in several
 * factor/equation pairs side by side. */
static void blend_scene(void)
{
    ortho();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(1, 0, 0, 1); glVertex2f(0, 0);
    glColor4f(0, 1, 0, 0.5f); glVertex2f(160, 0);
    glColor4f(0, 0, 1, 0); glVertex2f(160, 120);
    glColor4f(1, 1, 1, 0.25f); glVertex2f(0, 120);
    glEnd();
    glEnable(GL_BLEND);
    glBlendColor(0.2f, 0.5f, 0.8f, 0.6f);
    static const GLenum modes[6][3] = {
        { GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD }, { GL_ONE, GL_ONE, GL_FUNC_ADD },
        { GL_DST_COLOR, GL_ZERO, GL_FUNC_ADD }, { GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_FUNC_SUBTRACT },
        { GL_SRC_ALPHA_SATURATE, GL_ONE, GL_FUNC_REVERSE_SUBTRACT }, { GL_ONE, GL_ONE, GL_MAX },
    };
    one_light();
    for (int i = 0; i < 6; i++) {
        const GLfloat diffuse[4] = { 0.3f + 0.1f * (float)i, 0.8f, 0.5f, 0.55f };
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
        glBlendFunc(modes[i][0], modes[i][1]);
        glBlendEquation(modes[i][2]);
        glPushMatrix();
        glTranslatef(28.0f + 52.0f * (float)(i % 3), 32.0f + 56.0f * (float)(i / 3), 0);
        glScalef(24, 24, 0.9f); /* inside the ortho depth range */
        sphere(1, 20, 12);
        glPopMatrix();
    }
}

/* The stencil test marks a ring, the alpha test cuts a gradient, the logic
 * op inverts a band. */
static void stencil_alpha_logic_scene(void)
{
    ortho();
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glPushMatrix(); glTranslatef(80, 60, 0); glScalef(50, 50, 0.9f); sphere(1, 24, 12); glPopMatrix();
    glStencilFunc(GL_ALWAYS, 2, 0xff);
    glPushMatrix(); glTranslatef(80, 60, 0); glScalef(25, 25, 0.9f); sphere(1, 24, 12); glPopMatrix();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff); /* inside the big disc, outside the small */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.9f, 0.7f, 0.1f);
    glRectf(0, 0, 160, 120);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.9f, 0.3f, 0); glVertex2f(5, 5);
    glColor4f(0.2f, 0.9f, 0.3f, 1); glVertex2f(155, 5);
    glColor4f(0.2f, 0.9f, 0.3f, 1); glVertex2f(155, 25);
    glColor4f(0.2f, 0.9f, 0.3f, 0); glVertex2f(5, 25);
    glEnd();
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3f(1, 1, 1);
    glRectf(60, 0, 100, 120);
    glDisable(GL_COLOR_LOGIC_OP);
}

/* A stippled lit sphere over a stippled quad (3.5.2). */
static void stipple_scene(void)
{
    GLubyte pattern[128];
    for (int i = 0; i < 128; i++)
        pattern[i] = (GLubyte)((i / 4) % 4 < 2 ? 0xcc : 0x33) ^ (GLubyte)(i % 4 == 1 ? 0xf0 : 0);
    ortho();
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(0.8f, 0.3f, 0.2f);
    glRectf(10, 10, 150, 110);
    static const GLfloat mat[4] = { 0.3f, 0.6f, 0.9f, 1 };
    one_light();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern + 0); /* the same bytes, read LSB first */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glTranslatef(80, 60, 0);
    glScalef(45, 45, 0.9f);
    sphere(1, 24, 14);
}

/* Fog (3.10) over lit spheres receding from the eye and a floor. */
static void fog_scene(GLenum mode)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    static const GLfloat fogc[4] = { 0.6f, 0.65f, 0.7f, 1 };
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogf(GL_FOG_START, 4);
    glFogf(GL_FOG_END, 16);
    glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.15f : 0.09f);
    glFogfv(GL_FOG_COLOR, fogc);
    glColor3f(0.3f, 0.5f, 0.2f);
    glBegin(GL_QUADS); /* the floor, unlit */
    glVertex3f(-6, -1.2f, 3); glVertex3f(6, -1.2f, 3); glVertex3f(6, -1.2f, -14); glVertex3f(-6, -1.2f, -14);
    glEnd();
    one_light();
    for (int i = 0; i < 4; i++) {
        const GLfloat mat[4] = { 0.9f, 0.3f + 0.15f * (float)i, 0.2f, 1 };
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
        glPushMatrix();
        glTranslatef(-1.8f + 1.4f * (float)i, 0, 1.5f - 3.5f * (float)i);
        sphere(0.8, 24, 14);
        glPopMatrix();
    }
}

static void lit_spheres(int two_side, GLenum shade)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glShadeModel(shade);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = (float)(i * M_PI / 4);
        float pos[4] = { 3 * cosf(a), 3 * sinf(a), 2, i & 1 };
        float col[4] = { 0.3f + 0.1f * (i % 3), 0.2f + 0.1f * (i % 4), 0.4f - 0.05f * i, 1 };
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_DIFFUSE, col);
        glLightfv(l, GL_SPECULAR, col);
        if (i == 2) {
            float dir[3] = { -pos[0], -pos[1], -2 };
            glLightfv(l, GL_SPOT_DIRECTION, dir);
            glLightf(l, GL_SPOT_CUTOFF, 25);
            glLightf(l, GL_SPOT_EXPONENT, 10);
        }
        if (i == 3) glLightf(l, GL_QUADRATIC_ATTENUATION, 0.05f);
        glEnable(l);
    }
    float spec[4] = { 0.8f, 0.8f, 0.8f, 1 }, back[4] = { 0.1f, 0.6f, 0.9f, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glPushMatrix();
    glTranslatef(-1.4f, 0, 0);
    sphere(1.1, 24, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.4f, 0, 0);
    GLdouble cut[4] = { 0, -1, 0, 0.3 }; /* opens the sphere: its inside shows */
    glClipPlane(GL_CLIP_PLANE1, cut);
    glEnable(GL_CLIP_PLANE1);
    glEnable(GL_NORMALIZE);
    glScalef(1.1f, 1.1f, 1.1f);
    sphere(1.0, 24, 12);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE1);
}

static void color_material_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    float spec[4] = { 1, 1, 1, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    glBegin(GL_QUADS);
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 6; j++) {
            float x = -2.6f + i * 0.65f, y = -1.9f + j * 0.65f;
            glColor3f(i / 8.0f, j / 6.0f, 0.5f);
            glNormal3f(0.1f * (i - 4), 0.1f * (j - 3), 1);
            glVertex3f(x, y, 0); glVertex3f(x + 0.6f, y, 0); glVertex3f(x + 0.6f, y + 0.6f, 0); glVertex3f(x, y + 0.6f, 0);
        }
    glEnd();
}

/* ---- issue 4: arrays, lists, pixel rectangles, evaluators ---- */

static float mesh_v[25 * 13][3], mesh_n[25 * 13][3];
static unsigned char mesh_c[25 * 13][4];
static GLushort mesh_i[24 * 12 * 6];

static void build_mesh(void)
{
    for (int i = 0; i <= 12; i++)
        for (int j = 0; j <= 24; j++) {
            double t = M_PI * i / 12 - M_PI / 2, p = 2 * M_PI * j / 24;
            float *v = mesh_v[i * 25 + j], *n = mesh_n[i * 25 + j];
            n[0] = (float)(cos(t) * cos(p)); n[1] = (float)sin(t); n[2] = (float)(-cos(t) * sin(p));
            for (int k = 0; k < 3; k++) v[k] = 1.1f * n[k];
            unsigned char *c = mesh_c[i * 25 + j];
            c[0] = (unsigned char)(128 + 127 * cos(p)); c[1] = (unsigned char)(20 * i); c[2] = 200; c[3] = 255;
        }
    int k = 0;
    for (int i = 0; i < 12; i++)
        for (int j = 0; j < 24; j++) {
            GLushort a0 = (GLushort)(i * 25 + j), a1 = (GLushort)(a0 + 1), b0 = (GLushort)(a0 + 25), b1 = (GLushort)(b0 + 1);
            mesh_i[k++] = a0; mesh_i[k++] = a1; mesh_i[k++] = b1;
            mesh_i[k++] = a0; mesh_i[k++] = b1; mesh_i[k++] = b0;
        }
}

static void lit_setup(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float pos[4] = { 1, 1, 2, 0 }, spec[4] = { 0.7f, 0.7f, 0.7f, 1 };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
}

static void arrays_scene(void)
{
    lit_setup();
    glEnable(GL_COLOR_MATERIAL); /* the colour array drives the material per vertex */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh_v);
    glNormalPointer(GL_FLOAT, 0, mesh_n);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, mesh_c);
    glPushMatrix();
    glTranslatef(-1.3f, 0, 0);
    glDrawElements(GL_TRIANGLES, 24 * 12 * 6, GL_UNSIGNED_SHORT, mesh_i);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glDisableClientState(GL_COLOR_ARRAY);
    /* 2.8: after a draw the values the colour array set are indeterminate */
    float grey[4] = { 0.7f, 0.7f, 0.6f, 1 };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glPushMatrix();
    glTranslatef(1.3f, 0, 0);
    glDrawArrays(GL_POINTS, 0, 25 * 13);
    glDrawRangeElements(GL_LINE_STRIP, 0, 50, 50, GL_UNSIGNED_SHORT, mesh_i);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

/* A lit mesh of triangles far smaller than a pixel (a 256 x 256 grid
 * over some 110 x 90 pixels): most cover no pixel centre, and the
 * pipeline drops them before setup; the draw is large enough for every
 * thread to walk it. */
enum { DENSE = 256 };
static float dense_v[(DENSE + 1) * (DENSE + 1)][3], dense_n[(DENSE + 1) * (DENSE + 1)][3];
static GLuint dense_i[DENSE * DENSE * 6];

static void dense_mesh_scene(void)
{
    for (int j = 0; j <= DENSE; j++)
        for (int i = 0; i <= DENSE; i++) {
            double x = -2.2 + 4.4 * i / DENSE, y = -1.8 + 3.6 * j / DENSE;
            double dzdx = 0.5 * cos(3 * x) * cos(2 * y), dzdy = -0.33 * sin(3 * x) * sin(2 * y);
            double l = sqrt(dzdx * dzdx + dzdy * dzdy + 1);
            float *v = dense_v[j * (DENSE + 1) + i], *n = dense_n[j * (DENSE + 1) + i];
            v[0] = (float)x; v[1] = (float)y; v[2] = (float)(0.167 * sin(3 * x) * cos(2 * y));
            n[0] = (float)(-dzdx / l); n[1] = (float)(-dzdy / l); n[2] = (float)(1 / l);
        }
    int k = 0;
    for (int j = 0; j < DENSE; j++)
        for (int i = 0; i < DENSE; i++) {
            GLuint a = (GLuint)(j * (DENSE + 1) + i), b = a + 1, c = a + DENSE + 1, d = c + 1;
            dense_i[k++] = a; dense_i[k++] = b; dense_i[k++] = d;
            dense_i[k++] = a; dense_i[k++] = d; dense_i[k++] = c;
        }
    lit_setup();
    float diffuse[4] = { 0.8f, 0.5f, 0.3f, 1 };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glRotatef(-25, 1, 0, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, dense_v);
    glNormalPointer(GL_FLOAT, 0, dense_n);
    glDrawElements(GL_TRIANGLES, k, GL_UNSIGNED_INT, dense_i);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void interleaved_scene(void)
{
    ortho();
    static const GLenum formats[6] = { GL_V2F, GL_C4UB_V2F, GL_C3F_V3F, GL_C4F_N3F_V3F, GL_T2F_C3F_V3F, GL_T2F_C4UB_V3F };
    static float data[6][4 * 16];
    for (int f = 0; f < 6; f++) {
        float x0 = 8 + (f % 3) * 50.0f, y0 = 10 + (f / 3) * 55.0f;
        const float quad[4][2] = { { x0, y0 }, { x0 + 44, y0 }, { x0 + 44, y0 + 45 }, { x0, y0 + 45 } };
        for (int v = 0; v < 4; v++) {
            float *d = data[f] + v * 16;
            unsigned char ub[4] = { (unsigned char)(60 * v), (unsigned char)(200 - 40 * f), 150, 255 };
            float col[4] = { v / 3.0f, 1 - f / 6.0f, 0.5f, 1 };
            int k = 0;
            if (formats[f] == GL_T2F_C3F_V3F || formats[f] == GL_T2F_C4UB_V3F) { d[k++] = 0; d[k++] = 0; }
            if (formats[f] == GL_C4UB_V2F || formats[f] == GL_T2F_C4UB_V3F) { memcpy(&d[k], ub, 4); k++; }
            if (formats[f] == GL_C3F_V3F || formats[f] == GL_T2F_C3F_V3F) { memcpy(&d[k], col, 12); k += 3; }
            if (formats[f] == GL_C4F_N3F_V3F) { memcpy(&d[k], col, 16); k += 4; d[k++] = 0; d[k++] = 0; d[k++] = 1; }
            d[k++] = quad[v][0]; d[k++] = quad[v][1];
            if (formats[f] != GL_V2F && formats[f] != GL_C4UB_V2F) d[k++] = 0;
        }
        glColor3f(1, 1, 0);
        glInterleavedArrays(formats[f], 16 * sizeof(float), data[f]);
        glDrawArrays(GL_QUADS, 0, 4);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

static void lists_scene(void)
{
    lit_setup();
    GLuint base = glGenLists(2);
    glNewList(base, GL_COMPILE);
    float red[4] = { 0.9f, 0.2f, 0.1f, 1 }, green[4] = { 0.2f, 0.8f, 0.3f, 1 };
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 24 * 12 * 2; t++) {
        if (t == 24 * 12)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, green); /* between vertices, inside the list */
        for (int k = 0; k < 3; k++) {
            int v = mesh_i[t * 3 + k];
            glNormal3fv(mesh_n[v]);
            glVertex3fv(mesh_v[v]);
        }
    }
    glEnd();
    glEndList();
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE); /* a list that changes state and calls another */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glPushMatrix();
    glTranslatef(-1.3f, 0, 0);
    glCallList(base);
    glPopMatrix();
    glEndList();
    glPushMatrix();
    glTranslatef(2.6f, 0, 0);
    glRotatef(90, 0, 1, 0);
    glCallList(base + 1);
    glPopMatrix();
    glDeleteLists(base, 2);
}

static const GLubyte glyph_F[13] = { 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xff, 0xff, 0xc0, 0xc0, 0xc0, 0xff, 0xff };

static void pixels_scene(void)
{
    ortho();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1, 1, 0.5f);
    glRasterPos2i(5, 100);
    for (int i = 0; i < 10; i++)
        glBitmap(8, 13, 0, 0, 10, 0, glyph_F);
    glWindowPos2i(5, 80);
    glColor3f(0.5f, 1, 1);
    glBitmap(8, 13, 0, 0, 10, 0, glyph_F);
    static unsigned char img[16 * 12 * 4];
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *p = img + (y * 16 + x) * 4;
            p[0] = (unsigned char)(x * 16); p[1] = (unsigned char)(y * 20); p[2] = (unsigned char)((x ^ y) * 16); p[3] = 255;
        }
    glRasterPos2i(5, 5);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(2, 3);
    glRasterPos2i(30, 5);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelZoom(-1.5f, 1);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_BLUE_BIAS, 0.3f);
    glRasterPos2i(100, 5);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelZoom(1, 1);
    glRasterPos2i(110, 50);
    glCopyPixels(30, 5, 32, 36, GL_COLOR);
    glRasterPos2i(70, 60);
    glDrawPixels(12, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
    glRectf(140, 100, 155, 115);
}

static void eval_scene(void)
{
    lit_setup();
    GLfloat pts[4][4][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            pts[i][j][0] = -2 + 1.33f * j;
            pts[i][j][1] = -1.5f + 1.0f * i;
            pts[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 1.5f : -0.5f;
        }
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &pts[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(16, 0, 1, 16, 0, 1);
    glEvalMesh2(GL_FILL, 0, 16, 0, 16);
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 1);
    GLfloat curve[4][3] = { { -2.5f, -1.8f, 0 }, { -1, 1.8f, 0 }, { 1, -1.8f, 0 }, { 2.5f, 1.8f, 0 } };
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 30; i++) glEvalCoord1f(i / 30.0f);
    glEnd();
}

/* A scene drawn straight into a client buffer of another OSMesa format and
 * orientation; the test program turns the client's bytes into RGBA rows,
 * bottom first, the same way for both libraries. */
/* The accumulation buffer: four positions of a lit sphere averaged (a
 * motion blur), then a scaled add and return. Its own context, with an
 * accumulation buffer. */
static void accum_scene(void)
{
    static unsigned char client[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    if (!c || !OSMesaMakeCurrent(c, client, GL_UNSIGNED_BYTE, W, H))
        return;
    begin_scene();
    ortho();
    static const GLfloat mat[4] = { 0.9f, 0.5f, 0.2f, 1 };
    one_light();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glClearAccum(0, 0, 0.1f, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glClearColor(0, 0, 0.2f, 0.5f);
    for (int i = 0; i < 4; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glPushMatrix();
        glTranslatef(50.0f + 20.0f * (float)i, 60, 0);
        glScalef(30, 30, 0.9f);
        sphere(1, 20, 12);
        glPopMatrix();
        glAccum(GL_ACCUM, 0.25f);
    }
    /* kept below 1.0: llvmpipe wraps accumulated values that reach it
     * (docs/mesa-differences.md; tests/unit/test_fragops.c checks ilumina) */
    glAccum(GL_MULT, 0.9f);
    glAccum(GL_ADD, 0.05f);
    glAccum(GL_RETURN, 1.0f);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPopAttrib();
    write_scene("accumulation");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* ---- texturing (issue 6) ---- */

/* ortho() moved by a fraction of a pixel: texel boundaries and polygon
 * edges then fall between pixel centres, where the rounding of two
 * implementations cannot pick different sides of an exact tie. */
static void tex_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.371, W - 0.371, -0.293, H - 0.293, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

/* A sphere with texture coordinates: s around, t from pole to pole. */
static void tex_sphere(double r, int slices, int stacks) { sphere_tex(r, slices, stacks, 1); }

/* An n x n RGBA image: a checkerboard of `cells` squares, tinted per level. */
static void checker(unsigned char *img, int n, int cells, int level)
{
    static const unsigned char tint[8][3] = { { 255, 255, 255 }, { 255, 80, 80 }, { 80, 255, 80 }, { 80, 80, 255 },
                                              { 255, 255, 80 }, { 80, 255, 255 }, { 255, 80, 255 }, { 160, 160, 160 } };
    int cell = n / cells > 0 ? n / cells : 1;
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++) {
            unsigned char *p = img + 4 * (y * n + x);
            int on = ((x / cell) + (y / cell)) & 1;
            for (int k = 0; k < 3; k++) p[k] = on ? tint[level & 7][k] : (unsigned char)(tint[level & 7][k] / 5);
            p[3] = (unsigned char)(on ? 255 : 96 + 4 * (x % 32));
        }
}

/* A 2D texture: the checkerboard; or (mipmapped) a smooth ramp with a faint
 * checker, every level down to 1x1 the 2x2 box filter of the one above, as
 * gluBuild2DMipmaps makes them. Adjacent levels then look alike, as in
 * real programs: where two implementations' lambdas differ a little (as
 * llvmpipe's and softpipe's do), their colours differ a little. The exact
 * choice of levels by lambda is tested apart (tests/unit/test_texture.c). */
static GLuint make_texture(int n, int cells, int mipmaps, GLenum min, GLenum mag)
{
    static unsigned char img[256 * 256 * 4];
    static double lev[256 * 256 * 4], half[128 * 128 * 4];
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!mipmaps) {
        checker(img, n, cells, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    } else {
        (void)cells;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                double *p = lev + 4 * (y * n + x), a = 2 * M_PI * (x + 0.5) / n, b = 2 * M_PI * (y + 0.5) / n;
                p[0] = 128 + 36 * sin(a); p[1] = 128 + 36 * cos(b); p[2] = 128 + 24 * sin(a + b); p[3] = 255;
            }
        for (int level = 0, m = n; m >= 1; level++, m /= 2) {
            for (int i = 0; i < m * m * 4; i++) img[i] = (unsigned char)(lev[i] + 0.5);
            glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, m, m, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            int h = m / 2;
            for (int y = 0; y < h; y++)
                for (int x = 0; x < h; x++)
                    for (int k = 0; k < 4; k++)
                        half[4 * (y * h + x) + k] = 0.25 * (lev[4 * (2 * y * m + 2 * x) + k] + lev[4 * (2 * y * m + 2 * x + 1) + k] +
                                                            lev[4 * ((2 * y + 1) * m + 2 * x) + k] + lev[4 * ((2 * y + 1) * m + 2 * x + 1) + k]);
            for (int i = 0; i < h * h * 4; i++) lev[i] = half[i];
        }
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag);
    return t;
}

static void tex_quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0); glVertex2f(x0, y0);
    glTexCoord2f(s1, t0); glVertex2f(x1, y0);
    glTexCoord2f(s1, t1); glVertex2f(x1, y1);
    glTexCoord2f(s0, t1); glVertex2f(x0, y1);
    glEnd();
}

/* Magnification and minification without mipmaps, NEAREST and LINEAR. */
static void tex_filters_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint t = make_texture(8, 4, 0, GL_NEAREST, GL_NEAREST);
    tex_quad(4, 4, 76, 58, 0, 0, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    tex_quad(84, 4, 156, 58, 0, 0, 1, 1);
    GLuint u = make_texture(64, 16, 0, GL_NEAREST, GL_NEAREST);
    tex_quad(4, 62, 50, 116, 0, 0, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    tex_quad(56, 62, 102, 116, 0.1f, 0.1f, 0.9f, 0.9f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    tex_quad(108, 62, 156, 116, 0, 0, 2, 2); /* minified: NEAREST */
    glDeleteTextures(1, &t);
    glDeleteTextures(1, &u);
}

/* A floor in perspective: lambda grows with distance; each mipmap filter. */
static void tex_mipmap_scene(GLenum min)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(64, 8, 1, min, GL_LINEAR);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-4, -1.23f, 3);
    glTexCoord2f(3, 0); glVertex3f(4, -1.23f, 3);
    glTexCoord2f(3, 6); glVertex3f(4, -1.23f, -16);
    glTexCoord2f(0, 6); glVertex3f(-4, -1.23f, -16);
    glEnd();
    glDeleteTextures(1, &t);
}

/* Coordinates in [-1, 2] under each wrap mode, LINEAR, with a border colour. */
static void tex_wrap_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(4, 2, 0, GL_LINEAR, GL_LINEAR);
    static const GLfloat border[4] = { 1.0f, 0.5f, 0.0f, 1.0f };
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    static const GLenum modes[4] = { GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER };
    for (int i = 0; i < 4; i++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)modes[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)modes[(i + 1) & 3]);
        float x = 4.0f + 39.0f * (float)i;
        tex_quad(x, 6, x + 36, 56, -1, -1, 2, 2);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        tex_quad(x, 62, x + 36, 114, -0.6f, -0.6f, 1.7f, 1.7f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    glDeleteTextures(1, &t);
}

/* Every environment mode on every base format, over smooth colours. */
static void tex_env_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    static unsigned char img[4 * 4 * 4];
    for (int i = 0; i < 16; i++) {
        img[4 * i + 0] = (unsigned char)(i * 16);
        img[4 * i + 1] = (unsigned char)(255 - i * 12);
        img[4 * i + 2] = (unsigned char)((i * 80) & 255);
        img[4 * i + 3] = (unsigned char)(40 + i * 13);
    }
    static const GLenum formats[6] = { GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA };
    static const GLenum modes[5] = { GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD };
    static const GLfloat envc[4] = { 0.2f, 0.9f, 0.4f, 0.6f };
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
    for (int f = 0; f < 6; f++) {
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        for (int m = 0; m < 5; m++) {
            if (modes[m] == GL_DECAL && formats[f] != GL_RGB && formats[f] != GL_RGBA)
                continue; /* undefined for the others */
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            float x = 2.0f + 26.0f * (float)f, y = 2.0f + 23.0f * (float)m;
            glBegin(GL_QUADS);
            glColor4f(1, 0.2f, 0.1f, 0.3f); glTexCoord2f(0, 0); glVertex2f(x, y);
            glColor4f(0.1f, 1, 0.2f, 0.9f); glTexCoord2f(1, 0); glVertex2f(x + 24, y);
            glColor4f(0.2f, 0.1f, 1, 0.5f); glTexCoord2f(1, 1); glVertex2f(x + 24, y + 21);
            glColor4f(0.9f, 0.9f, 0.9f, 1); glTexCoord2f(0, 1); glVertex2f(x, y + 21);
            glEnd();
        }
    }
    glDeleteTextures(1, &t);
}

/* Two units: COMBINE with each function, the crossbar, and the scales. */
static void tex_combine_scene(void)
{
    tex_ortho();
    GLuint t[2];
    glGenTextures(2, t);
    static unsigned char a[8 * 8 * 4], b[8 * 8 * 4];
    for (int i = 0; i < 64; i++) {
        a[4 * i + 0] = (unsigned char)(i * 4); a[4 * i + 1] = (unsigned char)(200 - i * 3);
        a[4 * i + 2] = (unsigned char)(i & 1 ? 220 : 40); a[4 * i + 3] = (unsigned char)(255 - i * 2);
        b[4 * i + 0] = (unsigned char)(128 + (i % 8) * 12); b[4 * i + 1] = (unsigned char)(128 - (i / 8) * 12);
        b[4 * i + 2] = (unsigned char)(200); b[4 * i + 3] = (unsigned char)(i * 4);
    }
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, t[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, u ? b : a);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    }
    static const GLfloat envc[4] = { 0.3f, 0.6f, 0.9f, 0.5f };
    static const GLenum rgb[8] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT,
                                   GL_DOT3_RGB, GL_DOT3_RGBA };
    static const GLenum alpha[6] = { GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT };
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 4; j++) {
            glActiveTexture(GL_TEXTURE1);
            glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)rgb[i]);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)alpha[(i + j) % 6]);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, j == 1 ? GL_TEXTURE0 : GL_PREVIOUS);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, j == 2 ? GL_PRIMARY_COLOR : GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_RGB, j == 3 ? GL_TEXTURE : GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, j == 3 ? GL_ONE_MINUS_SRC_COLOR : GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, j == 2 ? GL_SRC_ALPHA : GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, j == 1 ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA, GL_PREVIOUS);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, j == 1 ? GL_TEXTURE0 : GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC2_ALPHA, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, j == 2 ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA);
            glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, j == 3 ? 2.0f : 1.0f);
            glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, j == 2 ? 4.0f : 1.0f);
            glActiveTexture(GL_TEXTURE0);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, j & 1 ? GL_MODULATE : GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_RGB, GL_PRIMARY_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_SRC1_ALPHA, GL_PRIMARY_COLOR);
            float x = 2.0f + 19.5f * (float)i, y = 2.0f + 29.0f * (float)j;
            glBegin(GL_QUADS);
            glColor4f(1, 0.5f, 0.2f, 0.8f);
            glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 1); glVertex2f(x, y);
            glColor4f(0.2f, 0.9f, 0.4f, 0.4f);
            glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 1); glVertex2f(x + 18, y);
            glColor4f(0.3f, 0.2f, 1, 1);
            glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 1, 0); glVertex2f(x + 18, y + 27);
            glColor4f(0.7f, 0.7f, 0.7f, 0.6f);
            glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 0); glVertex2f(x, y + 27);
            glEnd();
        }
    for (int u = 1; u >= 0; u--) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_2D);
    }
    glDeleteTextures(2, t);
}

/* Lit, textured spheres: MODULATE, then the separate specular colour added
 * after texturing; and a sphere map on a third. */
static void tex_lit_scene(int separate)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    one_light();
    static const GLfloat spec[4] = { 1, 1, 1, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    if (separate)
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(32, 8, 1, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glPushMatrix();
    glTranslatef(-1.5f, 0, 0);
    glRotatef(30, 1, 0, 0);
    tex_sphere(1.1, 32, 16);
    glPopMatrix();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glPushMatrix();
    glTranslatef(1.5f, 0.5f, 0);
    glMatrixMode(GL_TEXTURE); /* the texture matrix */
    glLoadIdentity();
    glScalef(3, 2, 1);
    glRotatef(20, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    tex_sphere(0.9, 32, 16);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPopMatrix();
    glDeleteTextures(1, &t);
}

/* glTexGen: OBJECT_LINEAR and EYE_LINEAR planes, SPHERE_MAP. */
static void tex_texgen_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    one_light();
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(16, 4, 1, GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    static const GLfloat ps[4] = { 1.5f, 0.3f, 0, 0.5f }, pt[4] = { 0, 1.2f, 0.4f, 0.5f };
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    glPushMatrix();
    glTranslatef(-2.2f, 0.6f, 0);
    glRotatef(40, 0, 1, 0);
    sphere(0.8, 24, 12);
    glPopMatrix();
    glPushMatrix();
    glRotatef(15, 1, 0, 0); /* the eye planes are taken to eye space under this */
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, ps);
    glTexGenfv(GL_T, GL_EYE_PLANE, pt);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0, -0.6f, 0);
    sphere(0.8, 24, 12);
    glPopMatrix();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glPushMatrix();
    glTranslatef(2.2f, 0.4f, 0);
    sphere(0.9, 24, 12);
    glPopMatrix();
    glDeleteTextures(1, &t);
}

/* 1D, 3D and cube-map textures; NORMAL_MAP and REFLECTION_MAP. */
static void tex_targets_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    GLuint t[3];
    glGenTextures(3, t);
    static unsigned char line[16 * 4], vol[8 * 8 * 8 * 4], face[16 * 16 * 4];
    for (int i = 0; i < 16; i++) {
        line[4 * i] = (unsigned char)(i * 16); line[4 * i + 1] = (unsigned char)(255 - i * 16);
        line[4 * i + 2] = (unsigned char)(i & 1 ? 255 : 0); line[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_1D, t[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, line);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_QUADS);
    glTexCoord1f(0); glVertex3f(-3.5f, 1, 0); glTexCoord1f(1); glVertex3f(-1.5f, 1, 0);
    glTexCoord1f(1); glVertex3f(-1.5f, 2.2f, 0); glTexCoord1f(0); glVertex3f(-3.5f, 2.2f, 0);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    for (int z = 0; z < 8; z++)
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                unsigned char *p = vol + 4 * ((z * 8 + y) * 8 + x);
                p[0] = (unsigned char)(x * 32); p[1] = (unsigned char)(y * 32); p[2] = (unsigned char)(z * 32);
                p[3] = 255;
            }
    glBindTexture(GL_TEXTURE_3D, t[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_3D);
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.2f); glVertex3f(-1, 1, 0); glTexCoord3f(1, 0, 0.4f); glVertex3f(1, 1, 0);
    glTexCoord3f(1, 1, 0.9f); glVertex3f(1, 2.2f, 0); glTexCoord3f(0, 1, 0.6f); glVertex3f(-1, 2.2f, 0);
    glEnd();
    glDisable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[2]);
    for (int f = 0; f < 6; f++) {
        for (int i = 0; i < 16 * 16; i++) {
            int on = ((i % 16) / 4 + (i / 64)) & 1;
            face[4 * i] = (unsigned char)(f & 1 ? 255 : 60); face[4 * i + 1] = (unsigned char)(f & 2 ? 255 : 60);
            face[4 * i + 2] = (unsigned char)(f & 4 ? 255 : 60); face[4 * i + 3] = 255;
            if (on) for (int k = 0; k < 3; k++) face[4 * i + k] /= 2;
        }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    for (int i = 0; i < 2; i++) {
        GLint mode = i ? GL_REFLECTION_MAP : GL_NORMAL_MAP;
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
        glPushMatrix();
        glTranslatef(i ? 1.6f : -1.6f, -0.9f, 0);
        glRotatef(25, 1, 1, 0);
        sphere(1.0, 32, 16);
        glPopMatrix();
    }
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDeleteTextures(3, t);
}

/* Client formats: BGRA, packed types, luminance; glTexSubImage; glCopyTexImage. */
static void tex_formats_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    static unsigned short s565[16], s4444[16], s5551[16];
    static unsigned char bgra[16 * 4];
    static unsigned int i8888[16];
    for (int i = 0; i < 16; i++) {
        s565[i] = (unsigned short)((i * 2) << 11 | (63 - i * 4) << 5 | (i & 1 ? 31 : 3));
        s4444[i] = (unsigned short)(i << 12 | (15 - i) << 8 | (i * 5 & 15) << 4 | 15);
        s5551[i] = (unsigned short)((i * 2) << 11 | (31 - 2 * i) << 6 | 10 << 1 | 1);
        bgra[4 * i] = (unsigned char)(i * 16); bgra[4 * i + 1] = 100; bgra[4 * i + 2] = (unsigned char)(255 - i * 16);
        bgra[4 * i + 3] = 255;
        i8888[i] = (unsigned)(i * 16) << 24 | (unsigned)(i * 8) << 16 | 200u << 8 | 255u;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, s565);
    tex_quad(4, 4, 40, 40, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, s4444);
    tex_quad(44, 4, 80, 40, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, s5551);
    tex_quad(84, 4, 120, 40, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    tex_quad(124, 4, 156, 40, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, i8888);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_BGRA, GL_UNSIGNED_BYTE, bgra + 16);
    tex_quad(4, 44, 40, 80, 0, 0, 1, 1);
    /* copy what is on screen into a texture and draw it elsewhere */
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
    tex_quad(96, 48, 156, 116, 0, 0, 1, 1);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 120, 10, 16, 16);
    tex_quad(44, 84, 80, 116, 0, 0, 1, 1);
    glDeleteTextures(1, &t);
}

/* A texture with a one-texel border, CLAMP and LINEAR: the border texels
 * show where the coordinates leave [0, 1]. */
static void tex_border_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    static unsigned char img[10 * 10 * 4];
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 10; x++) {
            unsigned char *p = img + 4 * (y * 10 + x);
            int edge = x == 0 || y == 0 || x == 9 || y == 9;
            p[0] = (unsigned char)(edge ? 255 : x * 25); p[1] = (unsigned char)(edge ? 0 : y * 25);
            p[2] = (unsigned char)(edge ? 255 : 128); p[3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(-0.2f, -0.2f); glVertex3f(-3.5f, -1.5f, 0); glTexCoord2f(1.2f, -0.2f); glVertex3f(-0.5f, -1.5f, 0);
    glTexCoord2f(1.2f, 1.2f); glVertex3f(-0.5f, 1.5f, 0); glTexCoord2f(-0.2f, 1.2f); glVertex3f(-3.5f, 1.5f, 0);
    glEnd();
    glDeleteTextures(1, &t);
}

/* Fog and blending over a textured, lit scene. */
static void tex_fog_blend_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    static const GLfloat fogc[4] = { 0.6f, 0.65f, 0.7f, 1 };
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 4);
    glFogf(GL_FOG_END, 12);
    glFogfv(GL_FOG_COLOR, fogc);
    GLuint c = make_texture(32, 4, 1, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0, -1.2f, 1); glTexCoord2f(4, 0); glVertex3f(4, -1.2f, 1);
    glTexCoord2f(4, 8); glVertex3f(4, -1.2f, -12); glTexCoord2f(0, 8); glVertex3f(0, -1.2f, -12);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    one_light();
    glPushMatrix();
    glTranslatef(1.8f, 0.6f, -1);
    tex_sphere(0.9, 24, 12);
    glPopMatrix();
    glDeleteTextures(1, &c);
}

/* Textured lines, points, bitmaps and pixel rectangles. */
static void tex_lines_points_pixels_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(16, 4, 0, GL_NEAREST, GL_NEAREST);
    glLineWidth(3);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; i++) {
        glTexCoord2f(0, (float)i / 8); glVertex2f(5, 5 + 7.0f * (float)i);
        glTexCoord2f(1, (float)i / 8 + 0.5f); glVertex2f(75, 12 + 7.0f * (float)i);
    }
    glEnd();
    glPointSize(5);
    glBegin(GL_POINTS);
    for (int i = 0; i < 16; i++) {
        glTexCoord2f((float)i / 16 + 0.03f, (float)(i % 4) / 4 + 0.1f);
        glVertex2f(90 + 4.0f * (float)i, 10 + 3.0f * (float)(i % 5));
    }
    glEnd();
    static unsigned char px[20 * 20 * 4];
    for (int i = 0; i < 400; i++) {
        px[4 * i] = 255; px[4 * i + 1] = (unsigned char)(i % 20 * 12); px[4 * i + 2] = 255; px[4 * i + 3] = 255;
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexCoord2f(0.3f, 0.3f);
    glRasterPos2i(20, 70);
    glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glDeleteTextures(1, &t);
}

/* A textured bitmap: its fragments take the raster texture coordinates
 * (3.7), one texel for the whole bitmap. */
static void tex_bitmap_scene(void)
{
    tex_ortho();
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(16, 4, 0, GL_NEAREST, GL_NEAREST);
    static const GLubyte bits[16] = { 0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff,
                                      0x3c, 0x42, 0x81, 0x81, 0x81, 0x81, 0x42, 0x3c };
    glColor3f(1, 1, 0);
    for (int i = 0; i < 4; i++) {
        glTexCoord2f(0.8f - 0.25f * (float)i, 0.3f + 0.125f * (float)i);
        glRasterPos2i(20 + 30 * i, 50);
        glBitmap(8, 16, 0, 0, 0, 0, bits);
    }
    glDeleteTextures(1, &t);
}

/* LOD controls on the mipmapped floor: BASE_LEVEL, MAX_LEVEL, MIN_LOD,
 * MAX_LOD and the LOD biases (GL 1.2, 1.4), one strip each. */
static void tex_lod_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    GLuint t = make_texture(64, 8, 1, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    for (int i = 0; i < 5; i++) {
        switch (i) {
        case 0: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2); break;
        case 1: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1); break;
        case 2: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
                glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.5f); break;
        case 3: glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000);
                glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 0.5f); break;
        default: glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000);
                 glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.25f); break;
        }
        float x0 = -4 + 1.6f * (float)i;
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0); glVertex3f(x0, -1.23f, 3);
        glTexCoord2f(0.6f, 0); glVertex3f(x0 + 1.5f, -1.23f, 3);
        glTexCoord2f(0.6f, 6); glVertex3f(x0 + 1.5f, -1.23f, -16);
        glTexCoord2f(0, 6); glVertex3f(x0, -1.23f, -16);
        glEnd();
    }
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0);
    glDeleteTextures(1, &t);
}

/* GL 1.4: a depth texture of a lit scene's depth, compared against r from
 * texgen (a shadow test), LINEAR-filtered comparisons; GENERATE_MIPMAP. */
static void tex_depth_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    one_light();
    glPushMatrix();
    glTranslatef(0, 0.2f, 0);
    sphere(1.0, 24, 12);
    glPopMatrix();
    GLuint t[2];
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 16, 12, 128, 64, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    tex_ortho();
    glLoadIdentity();
    glColor3f(1, 0.8f, 0.5f);
    glBegin(GL_QUADS); /* r sweeps through the depths, left to right */
    glTexCoord3f(0, 0, 0.80f); glVertex2f(6, 8);
    glTexCoord3f(1, 0, 0.99f); glVertex2f(154, 8);
    glTexCoord3f(1, 1, 0.99f); glVertex2f(154, 70);
    glTexCoord3f(0, 1, 0.80f); glVertex2f(6, 70);
    glEnd();
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glBegin(GL_QUADS); /* the depths themselves */
    glTexCoord2f(0, 0); glVertex2f(6, 76); glTexCoord2f(1, 0); glVertex2f(70, 76);
    glTexCoord2f(1, 1); glVertex2f(70, 114); glTexCoord2f(0, 1); glVertex2f(6, 114);
    glEnd();
    /* a colour texture whose mipmaps GENERATE_MIPMAP builds */
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    static unsigned char img[32 * 32 * 4];
    for (int i = 0; i < 32 * 32; i++) {
        int x = i % 32, y = i / 32;
        img[4 * i] = (unsigned char)(128 + 60 * sin(2 * M_PI * (x + 0.5) / 32));
        img[4 * i + 1] = (unsigned char)(128 + 60 * cos(2 * M_PI * (y + 0.5) / 32));
        img[4 * i + 2] = 150; img[4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(80, 76); glTexCoord2f(4, 0); glVertex2f(118, 76);
    glTexCoord2f(4, 4); glVertex2f(118, 114); glTexCoord2f(0, 4); glVertex2f(80, 114);
    glEnd();
    glDeleteTextures(2, t);
}

/* GL 1.4: fog from glFogCoord, per vertex, and point parameters. */
static void fog_coord_points_scene(void)
{
    perspective();
    glEnable(GL_DEPTH_TEST);
    static const GLfloat fogc[4] = { 0.6f, 0.65f, 0.7f, 1 };
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
    glFogfv(GL_FOG_COLOR, fogc);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f); glFogCoordf(0); glVertex3f(-3, -1.5f, 0);
    glColor3f(0.1f, 0.9f, 0.2f); glFogCoordf(0.9f); glVertex3f(0, -1.5f, 0);
    glColor3f(0.2f, 0.1f, 0.9f); glFogCoordf(0.4f); glVertex3f(0, 1.5f, 0);
    glColor3f(0.9f, 0.9f, 0.1f); glFogCoordf(0.1f); glVertex3f(-3, 1.5f, 0);
    glEnd();
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glDisable(GL_FOG);
    glPointSize(9);
    static const GLfloat att[3] = { 0.1f, 0.05f, 0.02f };
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointParameterf(GL_POINT_SIZE_MIN, 2);
    glPointParameterf(GL_POINT_SIZE_MAX, 12);
    glBegin(GL_POINTS);
    for (int i = 0; i < 10; i++) {
        glColor3f(1, 0.1f * (float)i, 0.5f);
        glVertex3f(0.6f + 0.35f * (float)i, -1 + 0.25f * (float)i, 1.5f - 1.6f * (float)i);
    }
    glEnd();
}

static void format_scene(GLenum format, int y_up, const char *name)
{
    static unsigned char client[W * H * 4];
    memset(client, 0, sizeof client);
    GLenum type = format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
    OSMesaContext c = OSMesaCreateContextExt(format, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, client, type, W, H))
        return;
    OSMesaPixelStore(OSMESA_Y_UP, y_up);
    begin_scene();
    lit_spheres(1, GL_SMOOTH);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    triangles(GL_SMOOTH);
    glFinish();
    glPopAttrib();
    int bpp = format == OSMESA_RGB_565 ? 2 : (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const unsigned char *p = client + ((size_t)(y_up ? y : H - 1 - y) * W + (size_t)x) * (size_t)bpp;
            unsigned char *q = pixels + ((size_t)y * W + (size_t)x) * 4, r, g, b, a = 255;
            switch (format) {
            case OSMESA_BGRA: b = p[0]; g = p[1]; r = p[2]; a = p[3]; break;
            case OSMESA_ARGB: a = p[0]; r = p[1]; g = p[2]; b = p[3]; break;
            case OSMESA_RGB: r = p[0]; g = p[1]; b = p[2]; break;
            case OSMESA_BGR: b = p[0]; g = p[1]; r = p[2]; break;
            case OSMESA_RGB_565: {
                unsigned v = (unsigned)(p[0] | p[1] << 8);
                r = (unsigned char)((v >> 11) * 255 / 31);
                g = (unsigned char)(((v >> 5) & 63) * 255 / 63);
                b = (unsigned char)((v & 31) * 255 / 31);
                break;
            }
            default: r = p[0]; g = p[1]; b = p[2]; a = p[3];
            }
            q[0] = r; q[1] = g; q[2] = b; q[3] = a;
        }
    write_scene(name);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: scenes OUTDIR\n");
        return 2;
    }
    outdir = argv[1][0] ? argv[1] : NULL; /* "": only the hooks see the scenes */
    static unsigned char buffer[W * H * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H))
        return 2;
    begin_scene(); triangles(GL_SMOOTH); end_scene("triangles_smooth");
    begin_scene(); triangles(GL_FLAT); end_scene("triangles_flat");
    begin_scene(); strips_and_fans(GL_SMOOTH, GL_LAST_VERTEX_CONVENTION); end_scene("strips_smooth");
    begin_scene(); strips_and_fans(GL_FLAT, GL_LAST_VERTEX_CONVENTION); end_scene("strips_flat_last");
    begin_scene(); strips_and_fans(GL_FLAT, GL_FIRST_VERTEX_CONVENTION); end_scene("strips_flat_first");
    begin_scene(); quads(GL_SMOOTH, GL_LAST_VERTEX_CONVENTION); end_scene("quads_smooth");
    begin_scene(); quads(GL_FLAT, GL_LAST_VERTEX_CONVENTION); end_scene("quads_flat_last");
    begin_scene(); quads(GL_FLAT, GL_FIRST_VERTEX_CONVENTION); end_scene("quads_flat_first");
    begin_scene(); lines(); end_scene("lines");
    begin_scene(); wide_lines_and_points(); end_scene("wide_lines_points");
    begin_scene(); polygon_modes(); end_scene("polygon_modes");
    begin_scene(); culling(); end_scene("culling");
    begin_scene(); clipping(); end_scene("clipping");
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    static const char *names[8] = { "never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always" };
    for (int i = 0; i < 8; i++) {
        char name[32];
        snprintf(name, sizeof name, "depth_%s", names[i]);
        begin_scene(); depth_test(funcs[i]); end_scene(name);
    }
    begin_scene(); offset_and_masks(); end_scene("offset_scissor_mask");
    begin_scene(); blend_scene(); end_scene("blend");
    begin_scene(); stencil_alpha_logic_scene(); end_scene("stencil_alpha_logic");
    begin_scene(); stipple_scene(); end_scene("polygon_stipple");
    begin_scene(); fog_scene(GL_LINEAR); end_scene("fog_linear");
    begin_scene(); fog_scene(GL_EXP); end_scene("fog_exp");
    begin_scene(); fog_scene(GL_EXP2); end_scene("fog_exp2");
    begin_scene(); lit_spheres(0, GL_SMOOTH); end_scene("lit_spheres");
    begin_scene(); lit_spheres(1, GL_SMOOTH); end_scene("lit_spheres_two_side");
    begin_scene(); lit_spheres(1, GL_FLAT); end_scene("lit_spheres_flat");
    begin_scene(); color_material_scene(); end_scene("color_material_separate_specular");
    build_mesh();
    begin_scene(); arrays_scene(); end_scene("arrays");
    begin_scene(); dense_mesh_scene(); end_scene("dense_mesh");
    begin_scene(); interleaved_scene(); end_scene("interleaved_arrays");
    begin_scene(); lists_scene(); end_scene("display_lists");
    begin_scene(); pixels_scene(); end_scene("pixel_rectangles");
    begin_scene(); eval_scene(); end_scene("evaluators");
    begin_scene(); tex_filters_scene(); end_scene("tex_filters");
    begin_scene(); tex_mipmap_scene(GL_NEAREST_MIPMAP_NEAREST); end_scene("tex_mipmap_nearest_nearest");
    begin_scene(); tex_mipmap_scene(GL_LINEAR_MIPMAP_NEAREST); end_scene("tex_mipmap_linear_nearest");
    begin_scene(); tex_mipmap_scene(GL_NEAREST_MIPMAP_LINEAR); end_scene("tex_mipmap_nearest_linear");
    begin_scene(); tex_mipmap_scene(GL_LINEAR_MIPMAP_LINEAR); end_scene("tex_mipmap_linear_linear");
    begin_scene(); tex_wrap_scene(); end_scene("tex_wrap");
    begin_scene(); tex_env_scene(); end_scene("tex_env");
    begin_scene(); tex_combine_scene(); end_scene("tex_combine");
    begin_scene(); tex_lit_scene(0); end_scene("tex_lit");
    begin_scene(); tex_lit_scene(1); end_scene("tex_lit_separate_specular");
    begin_scene(); tex_texgen_scene(); end_scene("tex_texgen");
    begin_scene(); tex_targets_scene(); end_scene("tex_1d_3d_cube");
    begin_scene(); tex_formats_scene(); end_scene("tex_formats_copy");
    begin_scene(); tex_border_scene(); end_scene("tex_border");
    begin_scene(); tex_fog_blend_scene(); end_scene("tex_fog_blend");
    begin_scene(); tex_bitmap_scene(); end_scene("tex_bitmap");
    begin_scene(); tex_lod_scene(); end_scene("tex_lod");
    begin_scene(); tex_depth_scene(); end_scene("tex_depth_shadow_generate_mipmap");
    begin_scene(); fog_coord_points_scene(); end_scene("tex_fog_coord_point_parameters");
    begin_scene(); tex_lines_points_pixels_scene(); end_scene("tex_lines_points_pixels");
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    accum_scene();
    format_scene(OSMESA_BGRA, 1, "format_bgra");
    format_scene(OSMESA_ARGB, 0, "format_argb_y_down");
    format_scene(OSMESA_RGB, 1, "format_rgb");
    format_scene(OSMESA_BGR, 0, "format_bgr_y_down");
    format_scene(OSMESA_RGB_565, 1, "format_rgb565");
    format_scene(OSMESA_RGBA, 0, "format_rgba_y_down");
    return 0;
}
