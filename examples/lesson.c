/* lesson.c: "Iluminación y sombreado en OpenGL", step by step.
 *
 * Walks through the lesson this project starts from (shared/seed): each
 * concept is set up with the GL calls a student would write, printed as
 * they are made, and the vertex is lit through glRasterPos, which OpenGL
 * lights exactly like any vertex. Under the colour GL returns, the
 * program prints the lesson's formula with the numbers filled in, computed
 * here by hand for all four channels (red, green, blue and alpha), and
 * compares the two channel by channel: the lesson fails if any differs.
 *
 * Build and run: see README.md ("quick start"). Runs on any OSMesa:
 * ilumina, or Mesa's libOSMesa. */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Print a GL call, then make it. */
#define GL(call) (printf("      %s;\n", #call), call)

static const GLfloat BLACK[4] = { 0, 0, 0, 1 };

static void heading(int n, const char *es, const char *en)
{
    printf("\n%2d. %s (%s)\n", n, es, en);
}

static void explain(const char *text) { printf("    %s\n", text); }

static int mismatches, compared;

/* Light the current vertex state at (x, y, z), print the colour GL gives
 * and the colour worked out by hand (each channel clamped to [0, 1] as GL
 * does), and compare all four channels. */
static void show(const char *label, float x, float y, float z, double r, double g, double b, double a)
{
    static const char *names[4] = { "red", "green", "blue", "alpha" };
    const double by_hand[4] = { r, g, b, a };
    double want[4];
    int clamped = 0;
    for (int i = 0; i < 4; i++) {
        want[i] = by_hand[i] < 0 ? 0 : by_hand[i] > 1 ? 1 : by_hand[i];
        clamped |= want[i] != by_hand[i];
    }
    GLfloat c[4];
    glRasterPos3f(x, y, z);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    printf("    %-36s -> GL:      (%.4f, %.4f, %.4f, %.4f)\n", label, c[0], c[1], c[2], c[3]);
    printf("    %-36s    by hand: (%.4f, %.4f, %.4f, %.4f)%s\n", "", r, g, b, a, clamped ? ", clamped to [0, 1]" : "");
    int differ = 0;
    for (int i = 0; i < 4; i++)
        if (fabs(c[i] - want[i]) > 1e-5) {
            printf("    MISMATCH in %s: GL gives %.6f, the formula %.6f\n", names[i], c[i], want[i]);
            differ = 1;
        }
    mismatches += differ;
    compared++;
}

/* the same value in red, green and blue, with the material's alpha */
static void show_grey(const char *label, float x, float y, float z, double v, double alpha)
{
    show(label, x, y, z, v, v, v, alpha);
}

/* Start each step from the same baseline: lighting on, no light enabled,
 * black global ambient, the default material, identity modelview. */
static void baseline(void)
{
    glPopAttrib();
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, BLACK);
    glNormal3f(0, 0, 1);
}

int main(void)
{
    static GLubyte pixels[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "lesson: cannot create an OSMesa context\n");
        return 1;
    }
    printf("Iluminación y sombreado en OpenGL: the lesson, lit by %s\n", (const char *)glGetString(GL_VERSION));
    printf("Each step makes the GL calls shown, then lights one vertex with glRasterPos.\n");
    printf("Colour of a vertex = emission + global ambient x material ambient + the sum over lights.\n");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-10, 10, -10, 10, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushAttrib(GL_ALL_ATTRIB_BITS);

    heading(1, "Emisión", "emission");
    explain("The material's own light; it does not light anything else.");
    baseline();
    GLfloat emission[4] = { 0.3f, 0.2f, 0.1f, 1 };
    GL(glMaterialfv(GL_FRONT, GL_EMISSION, emission));
    explain("alpha is the diffuse alpha, 1 by default (see step 10)");
    show("emission only", 0, 0, 0, 0.3, 0.2, 0.1, 1);

    heading(2, "Ambiente global", "global ambient x material ambient");
    baseline();
    GLfloat global[4] = { 0.5f, 0.5f, 0.5f, 1 };
    GL(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global));
    explain("material ambient is 0.2 by default: 0.5 x 0.2");
    show_grey("global ambient", 0, 0, 0, 0.5 * 0.2, 1);

    heading(3, "Componente ambiente de una luz", "a light's ambient term");
    baseline();
    GLfloat amb[4] = { 0.6f, 0.6f, 0.6f, 1 };
    GL(glEnable(GL_LIGHT0));
    GL(glLightfv(GL_LIGHT0, GL_AMBIENT, amb));
    GL(glNormal3f(0, 0, -1));
    explain("the normal faces away from the light: only ambient, 0.6 x 0.2");
    show_grey("light ambient", 0, 0, 0, 0.6 * 0.2, 1);

    heading(4, "Componente difusa", "diffuse: light x material x (n . L)");
    baseline();
    GL(glEnable(GL_LIGHT0));
    explain("LIGHT0 is white and directional, from +z; material diffuse 0.8");
    for (int deg = 0; deg <= 90; deg += 30) {
        double r = deg * M_PI / 180;
        glNormal3f((float)sin(r), 0, (float)cos(r));
        char label[64];
        snprintf(label, sizeof label, "glNormal3f(sin %d, 0, cos %d)", deg, deg);
        show_grey(label, 0, 0, 0, 0.8 * cos(r) < 1e-12 ? 0 : 0.8 * cos(r), 1);
    }

    heading(5, "Componente especular y brillo", "specular and shininess");
    explain("OpenGL uses the half vector h = L + (0,0,1), not the reflection of the lesson:");
    explain("specular = light x material x (n . h)^shininess, when n . L > 0");
    baseline();
    GLfloat dir45[4] = { 1, 0, 1, 0 }, white[4] = { 1, 1, 1, 1 }, dark[4] = { 0, 0, 0, 1 };
    GL(glEnable(GL_LIGHT0));
    GL(glLightfv(GL_LIGHT0, GL_POSITION, dir45));
    GL(glMaterialfv(GL_FRONT, GL_DIFFUSE, dark));
    GL(glMaterialfv(GL_FRONT, GL_SPECULAR, white));
    explain("light at 45 degrees, n = (0,0,1): n . h = cos 22.5 degrees");
    static const float shininess[] = { 0, 1, 10, 50, 128 };
    for (int i = 0; i < 5; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[i]);
        char label[64];
        snprintf(label, sizeof label, "glMaterialf(GL_SHININESS, %g)", shininess[i]);
        show_grey(label, 0, 0, 0, pow(cos(M_PI / 8), shininess[i]), 1);
    }

    heading(6, "Atenuación", "attenuation 1/(kc + kl d + kq d^2), positional lights");
    explain("It scales the light's whole contribution: ambient, diffuse and specular.");
    baseline();
    GLfloat above[4] = { 0, 0, 4, 1 };
    GL(glEnable(GL_LIGHT0));
    GL(glLightfv(GL_LIGHT0, GL_POSITION, above));
    GL(glLightfv(GL_LIGHT0, GL_AMBIENT, amb));
    GL(glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.25f));
    GL(glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f));
    for (int z = 3; z >= -6; z -= 3) {
        double d = 4.0 - z, att = 1.0 / (1 + 0.25 * d + 0.05 * d * d);
        char label[64];
        snprintf(label, sizeof label, "vertex at distance %.0f", d);
        show_grey(label, 0, 0, (float)z, att * (0.6 * 0.2 + 0.8), 1);
    }

    heading(7, "Foco", "spotlight: cutoff and exponent");
    explain("Outside the cone the light contributes nothing, ambient included.");
    baseline();
    GLfloat down[3] = { 0, 0, -1 };
    GL(glEnable(GL_LIGHT0));
    GL(glLightfv(GL_LIGHT0, GL_POSITION, above));
    GL(glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down));
    GL(glLightfv(GL_LIGHT0, GL_AMBIENT, amb));
    GL(glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30));
    GL(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8));
    for (int x = 0; x <= 3; x++) {
        double cs = 4 / sqrt(16.0 + x * x);
        double want = cs >= cos(M_PI / 6) ? pow(cs, 8) * (0.6 * 0.2 + cs * 0.8) : 0;
        char label[64];
        snprintf(label, sizeof label, "vertex at x = %d, %4.1f deg off axis", x, acos(cs) * 180 / M_PI);
        show_grey(label, (float)x, 0, 0, want, 1);
    }

    heading(8, "Luz direccional y luz posicional", "w = 0 and w = 1");
    baseline();
    GLfloat directional[4] = { 0, 0, 1, 0 }, positional[4] = { 0, 0, 1, 1 };
    GL(glEnable(GL_LIGHT0));
    GL(glLightfv(GL_LIGHT0, GL_POSITION, directional));
    show_grey("directional, vertex at x = 3", 3, 0, 0, 0.8, 1);
    GL(glLightfv(GL_LIGHT0, GL_POSITION, positional));
    show_grey("positional at (0,0,1), vertex at x = 3", 3, 0, 0, 0.8 / sqrt(10.0), 1);

    heading(9, "GL_NORMALIZE", "normals are not normalized unless asked");
    baseline();
    GLfloat dim[4] = { 0.3f, 0.3f, 0.3f, 1 };
    GL(glEnable(GL_LIGHT0));
    GL(glMaterialfv(GL_FRONT, GL_DIFFUSE, dim));
    GL(glNormal3f(0, 0, 2));
    show_grey("normal of length 2", 0, 0, 0, 0.6, 1);
    GL(glEnable(GL_NORMALIZE));
    show_grey("with GL_NORMALIZE", 0, 0, 0, 0.3, 1);

    heading(10, "Alfa", "alpha is the material's diffuse alpha");
    baseline();
    GLfloat translucent[4] = { 0.8f, 0.8f, 0.8f, 0.4f };
    GL(glEnable(GL_LIGHT0));
    GL(glMaterialfv(GL_FRONT, GL_DIFFUSE, translucent));
    show_grey("diffuse alpha 0.4", 0, 0, 0, 0.8, 0.4);

    heading(11, "Suma de todo", "everything at once, two lights");
    baseline();
    GLfloat red[4] = { 1, 0, 0, 1 }, side[4] = { 1, 0, 0, 0 };
    GL(glMaterialfv(GL_FRONT, GL_EMISSION, emission));
    GL(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global));
    GL(glEnable(GL_LIGHT0));
    GL(glEnable(GL_LIGHT1));
    GL(glLightfv(GL_LIGHT1, GL_DIFFUSE, red));
    GL(glLightfv(GL_LIGHT1, GL_POSITION, side));
    GL(glNormal3f(1, 0, 1));
    GL(glEnable(GL_NORMALIZE));
    double c45 = cos(M_PI / 4);
    explain("red: emission 0.3 + global 0.5 x 0.2 + two lights 0.8 cos 45 each;");
    explain("green and blue: 0.2 or 0.1 + 0.1 + 0.8 cos 45 (the red light adds to red only)");
    show("both lights", 0, 0, 0, 0.3 + 0.1 + 0.8 * c45 + 0.8 * c45, 0.2 + 0.1 + 0.8 * c45,
         0.1 + 0.1 + 0.8 * c45, 1);

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    if (mismatches) {
        printf("\n%d of the %d colours differ from the hand formulas in at least one channel\n", mismatches, compared);
        return 1;
    }
    printf("\nAll %d colours GL gave equal the lesson's formula, worked by hand, in all four channels\n"
           "(red, green, blue and alpha, each to within 0.00001).\n", compared);
    return 0;
}
