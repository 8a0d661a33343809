/* bench.c: ilumina's benchmark. One GL program, built twice (against
 * ilumina and against Mesa's libOSMesa); bench/run.sh runs the two builds
 * alternately and reports medians and ratios.
 *
 *   bench WORKLOAD FRAMES    prints "WORKLOAD ms-per-frame"
 *
 * Workloads:
 *   immediate   a lit sphere (8 lights: positional, spot, attenuated; local
 *               viewer) drawn with glBegin/glEnd, 512x512 with depth test
 *   list        the same sphere compiled once into a display list, called
 *               each frame
 *   immediate_unlit, list_unlit
 *               the same two without lighting: what is left is vertex
 *               submission, transformation and rasterization, where a list's
 *               prebuilt batches save the most */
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

#define W 512
#define H 512

static void sphere(int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * M_PI * j / slices;
            double x0 = cos(t0) * cos(p), y0 = sin(t0), z0 = -cos(t0) * sin(p);
            double x1 = cos(t1) * cos(p), y1 = sin(t1), z1 = -cos(t1) * sin(p);
            glNormal3d(x1, y1, z1); glVertex3d(x1, y1, z1);
            glNormal3d(x0, y0, z0); glVertex3d(x0, y0, z0);
        }
        glEnd();
    }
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

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: bench immediate|list|immediate_unlit|list_unlit FRAMES\n");
        return 2;
    }
    const char *workload = argv[1];
    int frames = atoi(argv[2]);
    void *buffer = malloc(W * H * 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buffer || !c || !OSMesaMakeCurrent(c, buffer, GL_UNSIGNED_BYTE, W, H))
        return 1;
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    lights();
    int list = strcmp(workload, "list") == 0 || strcmp(workload, "list_unlit") == 0;
    int unlit = strcmp(workload, "immediate_unlit") == 0 || strcmp(workload, "list_unlit") == 0;
    if (!list && !unlit && strcmp(workload, "immediate") != 0) {
        fprintf(stderr, "bench: unknown workload %s\n", workload);
        return 2;
    }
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
