/* test_fork.c: a process that forks after drawing (Python's
 * multiprocessing does) can draw in the child. The child has only the
 * forking thread, so the rasterizer's worker pool must not wait for the
 * parent's workers there (it once did, forever); and a fork while the
 * pool draws triangles handed over waits for them. */
#define _POSIX_C_SOURCE 200809L
#include "../common/check.h"
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

static unsigned char buf[512 * 512 * 4];

/* a full-window quad: large enough for the parallel path */
static void draw(float g)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, g, 0);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
    glEnd();
    glFinish();
}

int main(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 512, 512))
        return 2;
    draw(1.0f);
    CHECK(buf[1] == 255, "parent drew: %d", buf[1]);
    pid_t p = fork();
    if (p == 0) {
        alarm(20); /* a hang fails instead of waiting forever */
        draw(0.5f);
        _exit(buf[1] == 128 && buf[4 * (256 * 512 + 300) + 1] == 128 ? 0 : 1);
    }
    int status = 0;
    CHECK(p > 0 && waitpid(p, &status, 0) == p, "fork and wait");
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "the child drew (status 0x%x)", status);
    draw(0.25f);
    CHECK(buf[1] == 64, "the parent still draws: %d", buf[1]);

    /* a fork while the pool draws a handed-over queue: many small
     * triangles, no glFinish before fork. The child has them all once it
     * asks (glFinish), and goes on drawing; so does the parent. */
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 700; i++) {
        float x = -1.0f + 2.0f * (float)i / 700.0f;
        glVertex2f(x, -0.1f);
        glVertex2f(x, 0.1f);
    }
    glEnd();
    p = fork();
    if (p == 0) {
        alarm(20);
        glFinish();
        int red = buf[4 * (256 * 512 + 10)] == 255 && buf[4 * (256 * 512 + 500)] == 255;
        draw(0.5f);
        _exit(red && buf[1] == 128 ? 0 : 1);
    }
    status = 0;
    CHECK(p > 0 && waitpid(p, &status, 0) == p, "fork and wait");
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "the child had the queued triangles (status 0x%x)", status);
    glFinish();
    CHECK(buf[4 * (256 * 512 + 10)] == 255 && buf[4 * (256 * 512 + 500)] == 255, "the parent's band");
    draw(0.25f);
    CHECK(buf[1] == 64, "the parent draws on: %d", buf[1]);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    return check_finish("test_fork");
}
