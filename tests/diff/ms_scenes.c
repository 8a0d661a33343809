/* ms_scenes.c [mesa]: lit scenes drawn into 4x multisampled renderbuffers
 * (EXT_framebuffer_multisample) and resolved with glBlitFramebuffer, for
 * comparison with Mesa's llvmpipe. Built twice, against ilumina and
 * against Mesa's libOSMesa; each writes NAME.rgba (160 x 120, RGBA8,
 * bottom row first) into the directory it is given, and scenecmp holds the
 * two to the image scenes' bounds (tests/diff/images.sh).
 *
 * The scenes: a smooth-shaded lit torus of triangle strips (its strips
 * hide one another: depth per sample), lit planes one over another,
 * blended and fogged triangles, and alpha to coverage. Planes that cross
 * are left out: at a crossing the winner is the depth's last bit, which
 * llvmpipe computes in float (single-sampled images differ there too). No lines or points: ilumina rasterizes
 * those single-sampled (docs/mesa-differences.md). */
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

static GLuint ms_fb, ss_fb;

static void setup_view(void)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.55, 0.55, -0.41, 0.41, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.03f, -0.02f, -3.2f);
}

static void light(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    const float pos[4] = { 0.6f, 0.9f, 1.5f, 0.0f }, dif[4] = { 0.85f, 0.75f, 0.55f, 1.0f }, amb[4] = { 0.15f, 0.15f, 0.2f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
}

static void torus(void)
{
    light();
    glRotatef(57.0f, 1.0f, 0.3f, 0.0f);
    for (int i = 0; i < 24; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 32; j++)
            for (int k = 0; k < 2; k++) {
                double u = (i + k) * 2 * M_PI / 24, v = j * 2 * M_PI / 32, r = 0.28;
                double x = (0.8 + r * cos(v)) * cos(u), y = (0.8 + r * cos(v)) * sin(u), z = r * sin(v);
                glNormal3d(cos(v) * cos(u), cos(v) * sin(u), sin(v));
                glVertex3d(x, y, z);
            }
        glEnd();
    }
}

static void planes(void)
{
    light();
    glRotatef(-30.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 1, 0);
    static const float c[3][4] = { { 0.9f, 0.3f, 0.2f, 1 }, { 0.2f, 0.8f, 0.3f, 1 }, { 0.3f, 0.4f, 0.9f, 1 } };
    for (int p = 0; p < 3; p++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c[p]);
        glPushMatrix();
        glRotatef(8.0f * p + 7.0f, 0.2f, 1.0f, 0.1f);
        glBegin(GL_QUADS);
        glNormal3f(0.1f, 0.2f, 1.0f);
        glVertex3f(-1.1f, -0.8f, 0.13f * p); glVertex3f(1.1f, -0.8f, -0.1f);
        glVertex3f(1.1f, 0.8f, 0.2f); glVertex3f(-1.1f, 0.8f, -0.05f * p);
        glEnd();
        glPopMatrix();
        glTranslatef(0.0f, 0.0f, 0.35f); /* overlapping, not crossing: a crossing's winner is the depth's last bit */
    }
}

static void blended(void)
{
    glDisable(GL_LIGHTING);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.5f);
    glFogf(GL_FOG_END, 5.0f);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1); glVertex3f(-1.0f, -0.8f, 0.5f);
    glColor4f(0, 1, 0, 1); glVertex3f(0.9f, -0.6f, -0.9f);
    glColor4f(0, 0, 1, 1); glVertex3f(0.0f, 0.9f, 0.3f);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 1, 0, 0.5f); glVertex3f(-0.9f, 0.7f, 0.2f);
    glColor4f(0, 1, 1, 0.7f); glVertex3f(0.8f, 0.5f, 0.6f);
    glColor4f(1, 0, 1, 0.3f); glVertex3f(-0.2f, -0.9f, -0.2f);
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
}

static void coverage(void)
{
    glDisable(GL_LIGHTING);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    for (int k = 0; k < 5; k++) {
        float a = 0.15f + 0.2f * k;
        glColor4f(0.2f + 0.15f * k, 0.9f - 0.1f * k, 0.4f, a);
        glBegin(GL_TRIANGLES);
        glVertex3f(-1.2f + 0.45f * k, -0.7f, 0.1f * k);
        glVertex3f(-0.6f + 0.45f * k, -0.65f, 0.0f);
        glVertex3f(-0.9f + 0.45f * k, 0.8f, -0.1f * k);
        glEnd();
    }
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
}

static int render(const char *dir, const char *name, void (*scene)(void))
{
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    glClearColor(0.05f, 0.07f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    setup_view();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor4f(1, 1, 1, 1);
    glPushMatrix();
    scene();
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ss_fb);
    glBlitFramebuffer(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    static unsigned char px[W * H * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    GLenum e = glGetError();
    if (e) {
        fprintf(stderr, "%s: GL error 0x%x\n", name, e);
        return 0;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/ms_%s.rgba", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(px, 1, sizeof px, f) != sizeof px) {
        fprintf(stderr, "cannot write %s\n", path);
        if (f)
            fclose(f);
        return 0;
    }
    fclose(f);
    return 1;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: ms_scenes DIR\n");
        return 2;
    }
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        return 1;
    GLuint rb[3];
    glGenRenderbuffers(3, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, W, H);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, W, H);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, W, H);
    glGenFramebuffers(1, &ms_fb);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return 1;
    glGenFramebuffers(1, &ss_fb);
    glBindFramebuffer(GL_FRAMEBUFFER, ss_fb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return 1;
    int ok = render(argv[1], "torus", torus) && render(argv[1], "planes", planes) &&
             render(argv[1], "blended", blended) && render(argv[1], "coverage", coverage);
    OSMesaDestroyContext(ctx);
    return ok ? 0 : 1;
}
