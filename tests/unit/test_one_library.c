/* test_one_library.c LIBDIR NAME...: every name ilumina's library goes by
 * (libGL.so.1, libOSMesa.so.8, libOpenGL.so, ...) opens one library
 * instance, so that a process that loads several of them (PyOpenGL loads
 * libOpenGL.so and libGLX.so, GLU libOpenGL.so.0, a program libGL.so.1)
 * sees one set of contexts: a context made current through one name is the
 * current context of the GL functions found through every other. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc < 3)
        return 2;
    char path[4096];
    void *first = NULL;
    int bad = 0, n = 0;
    for (int i = 2; i < argc; i++) {
        snprintf(path, sizeof path, "%s/%s", argv[1], argv[i]);
        void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
        if (!h) {
            fprintf(stderr, "FAIL: %s\n", dlerror());
            return 1;
        }
        if (!first) {
            first = h;
            void *(*create)(GLenum, GLint, GLint, GLint, void *);
            GLboolean (*make_current)(void *, void *, GLenum, GLsizei, GLsizei);
            *(void **)&create = dlsym(h, "OSMesaCreateContextExt");
            *(void **)&make_current = dlsym(h, "OSMesaMakeCurrent");
            static unsigned char pixels[4 * 4 * 4];
            void *ctx = create ? create(0x1908 /* OSMESA_RGBA */, 16, 0, 0, NULL) : NULL;
            if (!ctx || !make_current(ctx, pixels, GL_UNSIGNED_BYTE, 4, 4)) {
                fprintf(stderr, "FAIL: no context through %s\n", argv[i]);
                return 1;
            }
        } else if (h != first) {
            fprintf(stderr, "FAIL: %s is a second instance of the library\n", argv[i]);
            bad++;
        }
        /* the context made current through the first name is current here */
        const GLubyte *(*get_string)(GLenum);
        *(void **)&get_string = dlsym(h, "glGetString");
        const char *v = get_string ? (const char *)get_string(GL_VERSION) : NULL;
        if (!v || !strstr(v, "ilumina")) {
            fprintf(stderr, "FAIL: through %s, glGetString(GL_VERSION) = %s\n", argv[i], v ? v : "NULL");
            bad++;
        }
        n++;
    }
    printf("test_one_library: %d names, one instance, one current context: %d failed\n", n, bad);
    return bad != 0;
}
