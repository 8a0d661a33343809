/* lit_sphere.h: the scene the thread tests draw on every thread at once
 * and compare with the one drawn alone: a sphere of quad strips, lit by
 * one directional light, turned a little more each frame. */
#ifndef IL_TEST_LIT_SPHERE_H
#define IL_TEST_LIT_SPHERE_H

#include <GL/gl.h>
#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void lit_sphere(int frame, int stacks)
{
    static const float pos[4] = { 1, 2, 3, 0 }, red[4] = { 0.9f, 0.3f, 0.2f, 1 };
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos); /* in eye space, whatever came before */
    glTranslatef(0, 0, -4);
    glRotatef((float)frame * 7, 0.3f, 1, 0);
    for (int i = 0; i < stacks; i++) {
        double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= 2 * stacks; j++) {
            double p = M_PI * j / stacks;
            glNormal3d(cos(t1) * cos(p), sin(t1), cos(t1) * sin(p));
            glVertex3d(cos(t1) * cos(p), sin(t1), cos(t1) * sin(p));
            glNormal3d(cos(t0) * cos(p), sin(t0), cos(t0) * sin(p));
            glVertex3d(cos(t0) * cos(p), sin(t0), cos(t0) * sin(p));
        }
        glEnd();
    }
}

#endif
