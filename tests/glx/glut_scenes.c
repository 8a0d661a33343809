/* glut_scenes.c: an ordinary freeglut program, built against Debian's GL
 * and GLUT, that draws two windows and writes what the X server shows in
 * them as OUTDIR/NAME.rgba (160 x 120, RGBA, top row first):
 *
 *   glut_shapes  GLUT_DOUBLE: glutSolidSphere, glutSolidTorus,
 *                glutSolidTeapot and glutSolidCube under two lights,
 *                glutBitmapCharacter and glutStrokeCharacter text
 *   glut_single  GLUT_SINGLE with a subwindow, both shown by glFlush; the
 *                window has a menu
 *
 * Run once on ilumina (ilumina-run) and once on Mesa; scenecmp compares. */
#include <GL/freeglut.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>

#define W 160
#define H 120

static const char *outdir;
static int win_shapes, win_single, win_sub;
static int shown_shapes, shown_single, shown_sub;

static void save(int win, const char *name)
{
    glutSetWindow(win);
    Display *dpy = glXGetCurrentDisplay();
    GLXDrawable d = glXGetCurrentDrawable();
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, d, 0, 0, W, H, AllPlanes, ZPixmap);
    if (!img) {
        fprintf(stderr, "glut_scenes: XGetImage failed\n");
        exit(1);
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.rgba", outdir, name);
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(1);
    }
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char px[4] = { (unsigned char)(p >> 16), (unsigned char)(p >> 8), (unsigned char)p, 255 };
            fwrite(px, 1, 4, f);
        }
    fclose(f);
    XDestroyImage(img);
}

static void lights(void)
{
    static const GLfloat p0[4] = { -2, 3, 4, 0 }, p1[4] = { 3, -1, 2, 1 };
    static const GLfloat warm[4] = { 1, 0.85f, 0.7f, 1 }, cool[4] = { 0.3f, 0.4f, 0.9f, 1 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
}

static void material(float r, float g, float b)
{
    const GLfloat d[4] = { r, g, b, 1 }, s[4] = { 0.6f, 0.6f, 0.6f, 1 };
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, 24);
}

static void display_shapes(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 2, 20);
    lights();
    glTranslatef(0, 0, -6);
    glPushMatrix();
    glTranslatef(-1.3f, 0.7f, 0);
    material(0.9f, 0.2f, 0.2f);
    glutSolidSphere(0.6, 24, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.7f, 0);
    glRotatef(60, 1, 0, 0);
    material(0.2f, 0.8f, 0.3f);
    glutSolidTorus(0.2, 0.45, 16, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.2f, -0.8f, 0);
    glRotatef(25, 0, 1, 0);
    material(0.9f, 0.8f, 0.2f);
    glutSolidTeapot(0.5);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.2f, -0.8f, 0);
    glRotatef(30, 1, 1, 0);
    material(0.3f, 0.5f, 0.9f);
    glutSolidCube(0.8);
    glPopMatrix();

    /* text, unlit, in window coordinates */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glRasterPos2i(52, 56);
    for (const char *s = "GLUT"; *s; s++)
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, *s);
    glTranslatef(60, 104, 0);
    glScalef(0.1f, 0.1f, 1);
    for (const char *s = "ok"; *s; s++)
        glutStrokeCharacter(GLUT_STROKE_ROMAN, *s);
    glutSwapBuffers();
    shown_shapes = 1;
}

static void display_single(void)
{
    glClearColor(0.1f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.9f);
    glColor3f(0, 0, 1); glVertex2f(0, 0.9f);
    glEnd();
    glFlush();
    shown_single = 1;
}

static void display_sub(void)
{
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -0.9, 0.9, -5, 5);
    lights();
    glRotatef(20, 1, 0, 0);
    material(0.8f, 0.4f, 0.9f);
    glutSolidSphere(0.8, 20, 14);
    glFlush();
    shown_sub = 1;
}

static void menu(int item) { (void)item; }

static void idle(void)
{
    if (!shown_shapes || !shown_single || !shown_sub)
        return;
    save(win_shapes, "glut_shapes");
    save(win_single, "glut_single");
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc != 2) {
        fprintf(stderr, "usage: glut_scenes OUTDIR\n");
        return 2;
    }
    outdir = argv[1];
    glutInitWindowSize(W, H);
    glutInitWindowPosition(0, 0); /* on screen: XGetImage needs all of it */
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    win_shapes = glutCreateWindow("shapes");
    glutDisplayFunc(display_shapes);

    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(200, 0);
    win_single = glutCreateWindow("single");
    glutDisplayFunc(display_single);
    glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    win_sub = glutCreateSubWindow(win_single, 90, 10, 60, 45);
    glutDisplayFunc(display_sub);

    glutIdleFunc(idle);
    glutMainLoop();
    return 1;
}
