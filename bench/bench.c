/* bench.c: ilumina's benchmark. One GL program, built twice (against
 * ilumina and against Mesa's libOSMesa); bench/run.sh runs the two builds
 * alternately and reports medians and ratios.
 *
 *   bench WORKLOAD FRAMES    prints "WORKLOAD ms-per-frame"
 *
 * Workloads (512x512 with the depth test, unless they say otherwise):
 *   immediate   a lit sphere (8 lights: positional, spot, attenuated; local
 *               viewer) drawn with glBegin/glEnd, 16k triangles
 *   list        the same sphere compiled once into a display list, called
 *               each frame
 *   immediate_unlit, list_unlit
 *               the same two without lighting: what is left is vertex
 *               submission, transformation and rasterization
 *   mesh8       a 708 x 708 grid (501k vertices, 1M triangles) drawn with
 *               glDrawElements from vertex and normal arrays, the 8 lights
 *   mesh1       the same mesh under one directional light, infinite viewer
 *   fill        8 full-screen lit layers at 1024x1024, back to front, so
 *               every fragment passes the depth test: fill-bound
 *   lists_flat  400 display-listed objects (low-poly spheres), flat
 *               shaded, lit by 2 lights, one glCallList each
 *   textured_fog a mipmapped, LINEAR_MIPMAP_LINEAR floor and lit textured
 *               spheres (MODULATE) under linear fog */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int W = 512, H = 512;

/* The unit sphere; with tex, texture coordinates repeating 4 x 2 times. */
static void sphere_tex(int slices, int stacks, int tex)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            double x0 = cos(t0) * cos(p), y0 = sin(t0), z0 = -cos(t0) * sin(p);
            double x1 = cos(t1) * cos(p), y1 = sin(t1), z1 = -cos(t1) * sin(p);
            glNormal3d(x1, y1, z1);
            if (tex) glTexCoord2d((double)j / slices * 4, (double)(i + 1) / stacks * 2);
            glVertex3d(x1, y1, z1);
            glNormal3d(x0, y0, z0);
            if (tex) glTexCoord2d((double)j / slices * 4, (double)i / stacks * 2);
            glVertex3d(x0, y0, z0);
        }
        glEnd();
    }
}

static void sphere(int slices, int stacks) { sphere_tex(slices, stacks, 0); }
static void tex_sphere(int slices, int stacks) { sphere_tex(slices, stacks, 1); }

/* The mesh: an N x N grid of a gently waving surface, as arrays. */
enum { MESH_N = 708 };
static float *mesh_v, *mesh_n;
static GLuint *mesh_i;
static GLsizei mesh_count;

static int build_mesh(void)
{
    size_t nv = (size_t)MESH_N * MESH_N;
    mesh_v = malloc(nv * 3 * sizeof *mesh_v);
    mesh_n = malloc(nv * 3 * sizeof *mesh_n);
    mesh_i = malloc((size_t)(MESH_N - 1) * (MESH_N - 1) * 6 * sizeof *mesh_i);
    if (!mesh_v || !mesh_n || !mesh_i)
        return 0;
    for (int j = 0; j < MESH_N; j++)
        for (int i = 0; i < MESH_N; i++) {
            double x = -1.6 + 3.2 * i / (MESH_N - 1), y = -1.6 + 3.2 * j / (MESH_N - 1);
            double z = 0.15 * sin(4 * x) * cos(3 * y);
            double dzdx = 0.6 * cos(4 * x) * cos(3 * y), dzdy = -0.45 * sin(4 * x) * sin(3 * y);
            double l = sqrt(dzdx * dzdx + dzdy * dzdy + 1);
            float *v = mesh_v + 3 * ((size_t)j * MESH_N + i), *n = mesh_n + 3 * ((size_t)j * MESH_N + i);
            v[0] = (float)x; v[1] = (float)y; v[2] = (float)z;
            n[0] = (float)(-dzdx / l); n[1] = (float)(-dzdy / l); n[2] = (float)(1 / l);
        }
    GLsizei k = 0;
    for (int j = 0; j + 1 < MESH_N; j++)
        for (int i = 0; i + 1 < MESH_N; i++) {
            GLuint a = (GLuint)(j * MESH_N + i), b = a + 1, c = a + MESH_N, d = c + 1;
            mesh_i[k++] = a; mesh_i[k++] = b; mesh_i[k++] = d;
            mesh_i[k++] = a; mesh_i[k++] = d; mesh_i[k++] = c;
        }
    mesh_count = k;
    return 1;
}

static void lights(void)
{
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = (float)(i * M_PI / 4), pos[4] = { 3 * cosf(a), 3 * sinf(a), 3, 1 };
        float col[4] = { 0.2f + 0.05f * i, 0.3f, 0.25f, 1 };
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_DIFFUSE, col);
        glLightfv(l, GL_SPECULAR, col);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.02f);
        if (i % 2) {
            float dir[3] = { -pos[0], -pos[1], -pos[2] };
            glLightfv(l, GL_SPOT_DIRECTION, dir);
            glLightf(l, GL_SPOT_CUTOFF, 40);
            glLightf(l, GL_SPOT_EXPONENT, 8);
        }
        glEnable(l);
    }
    float spec[4] = { 0.6f, 0.6f, 0.6f, 1 };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
}

static double now_ms(void);

/* The frames of the workloads beyond the sphere: kind 1 the mesh, 2 the
 * fill layers, 3 the display-listed objects, 4 the textured fogged scene. */
static int run_frames(const char *workload, int frames, int kind)
{
    double start = 0;
    for (int f = -2; f < frames; f++) {
        if (f == 0) {
            glFinish();
            start = now_ms();
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        switch (kind) {
        case 1:
            glTranslatef(0, 0, -3.2f);
            glRotatef(-20 + 0.5f * (float)f, 1, 0, 0);
            glDrawElements(GL_TRIANGLES, mesh_count, GL_UNSIGNED_INT, mesh_i);
            break;
        case 2:
            for (int layer = 0; layer < 8; layer++) { /* back to front: every fragment passes */
                float z = -19.0f + 2.0f * (float)layer, s = -z / 2 * 1.01f;
                float mat[4] = { 0.2f + 0.1f * (float)layer, 0.6f, 0.9f - 0.1f * (float)layer, 1 };
                glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
                glNormal3f(0, 0, 1);
                glBegin(GL_QUADS);
                glVertex3f(-s, -s, z); glVertex3f(s, -s, z); glVertex3f(s, s, z); glVertex3f(-s, s, z);
                glEnd();
            }
            break;
        case 3:
            glTranslatef(0, 0, -5);
            glRotatef(0.3f * (float)f, 0, 0, 1);
            for (GLuint k = 0; k < 400; k++) glCallList(10 + k);
            break;
        default:
            glTranslatef(0, 0, -4);
            glRotatef(10 + 0.2f * (float)f, 0, 1, 0);
            glBegin(GL_QUADS);
            glNormal3f(0, 1, 0);
            glTexCoord2f(0, 0); glVertex3f(-6, -1.2f, 4);
            glTexCoord2f(12, 0); glVertex3f(6, -1.2f, 4);
            glTexCoord2f(12, 24); glVertex3f(6, -1.2f, -14);
            glTexCoord2f(0, 24); glVertex3f(-6, -1.2f, -14);
            glEnd();
            for (int i = 0; i < 5; i++) {
                glPushMatrix();
                glTranslatef(-2.4f + 1.2f * (float)i, -0.4f, 1 - 2.5f * (float)i);
                glScalef(0.7f, 0.7f, 0.7f);
                tex_sphere(48, 24);
                glPopMatrix();
            }
            break;
        }
        glFinish();
    }
    printf("%s %.3f\n", workload, (now_ms() - start) / frames);
    return 1;
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/* One directional light and an infinite viewer (mesh1). */
static void one_light(void)
{
    glEnable(GL_LIGHTING);
    for (int i = 1; i < 8; i++) glDisable(GL_LIGHT0 + i);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    float pos[4] = { 0.3f, 0.5f, 1, 0 }, col[4] = { 0.9f, 0.85f, 0.8f, 1 };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, col);
    glLightfv(GL_LIGHT0, GL_SPECULAR, col);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    glEnable(GL_LIGHT0);
}

static GLuint make_texture(void)
{
    static unsigned char img[128 * 128 * 4];
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int level = 0, n = 128; n >= 1; level++, n /= 2) {
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                unsigned char *p = img + 4 * (y * n + x);
                double a = 2 * M_PI * (x + 0.5) / n, b = 2 * M_PI * (y + 0.5) / n;
                p[0] = (unsigned char)(128 + 90 * sin(3 * a)); p[1] = (unsigned char)(128 + 90 * cos(2 * b));
                p[2] = (unsigned char)(128 + 60 * sin(a + b)); p[3] = 255;
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

static const char *const workloads[] = { "immediate", "list", "immediate_unlit", "list_unlit", "mesh8", "mesh1",
                                         "fill", "lists_flat", "textured_fog" };

int main(int argc, char **argv)
{
    int known = 0;
    for (unsigned i = 0; argc == 3 && i < sizeof workloads / sizeof workloads[0]; i++)
        known |= strcmp(argv[1], workloads[i]) == 0;
    if (!known) {
        fprintf(stderr, "usage: bench WORKLOAD FRAMES, WORKLOAD one of:");
        for (unsigned i = 0; i < sizeof workloads / sizeof workloads[0]; i++) fprintf(stderr, " %s", workloads[i]);
        fprintf(stderr, "\n");
        return 2;
    }
    const char *workload = argv[1];
    int frames = atoi(argv[2]);
    if (strcmp(workload, "fill") == 0)
        W = H = 1024;
    void *buffer = malloc((size_t)W * H * 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buffer || !c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    lights();
    if (strcmp(workload, "mesh8") == 0 || strcmp(workload, "mesh1") == 0) {
        if (!build_mesh())
            return 1;
        if (workload[4] == '1')
            one_light();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, mesh_v);
        glNormalPointer(GL_FLOAT, 0, mesh_n);
        return run_frames(workload, frames, 1) ? 0 : 1;
    }
    if (strcmp(workload, "fill") == 0) {
        one_light();
        return run_frames(workload, frames, 2) ? 0 : 1;
    }
    if (strcmp(workload, "lists_flat") == 0) {
        glShadeModel(GL_FLAT);
        one_light();
        float pos[4] = { -1, 1, 1, 0 }, col[4] = { 0.3f, 0.3f, 0.5f, 1 };
        glLightfv(GL_LIGHT1, GL_POSITION, pos);
        glLightfv(GL_LIGHT1, GL_DIFFUSE, col);
        glEnable(GL_LIGHT1);
        for (GLuint k = 0; k < 400; k++) {
            glNewList(10 + k, GL_COMPILE);
            float mat[4] = { 0.3f + 0.0015f * (float)k, 0.5f, 0.8f - 0.0015f * (float)k, 1 };
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
            glPushMatrix();
            glTranslatef(-1.9f + 0.2f * (float)(k % 20), -1.9f + 0.2f * (float)(k / 20), 0);
            glScalef(0.09f, 0.09f, 0.09f);
            sphere(12, 6);
            glPopMatrix();
            glEndList();
        }
        return run_frames(workload, frames, 3) ? 0 : 1;
    }
    if (strcmp(workload, "textured_fog") == 0) {
        make_texture();
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_FOG);
        float fogc[4] = { 0.6f, 0.65f, 0.7f, 1 };
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 3);
        glFogf(GL_FOG_END, 14);
        glFogfv(GL_FOG_COLOR, fogc);
        one_light();
        return run_frames(workload, frames, 4) ? 0 : 1;
    }
    int list = strcmp(workload, "list") == 0 || strcmp(workload, "list_unlit") == 0;
    int unlit = strcmp(workload, "immediate_unlit") == 0 || strcmp(workload, "list_unlit") == 0;
    if (unlit) {
        glDisable(GL_LIGHTING);
        glColor3f(0.8f, 0.5f, 0.3f);
    }
    if (list) {
        glNewList(1, GL_COMPILE);
        sphere(128, 64);
        glEndList();
    }
    double start = 0;
    for (int f = -2; f < frames; f++) { /* two warm-up frames */
        if (f == 0) {
            glFinish();
            start = now_ms();
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        glTranslatef(0, 0, -4);
        glRotatef((float)f, 0, 1, 0);
        if (list) glCallList(1); else sphere(128, 64);
        glFinish();
    }
    printf("%s %.3f\n", workload, (now_ms() - start) / frames);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    free(buffer);
    return 0;
}
