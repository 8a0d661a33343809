/* test_procs.c LIB IMPLEMENTED UNIMPLEMENTED: what GetProcAddress says, and
 * what an unimplemented function does.
 *
 * IMPLEMENTED lists, one per line, the GL and GLX functions the library
 * exports and implements: glXGetProcAddressARB and OSMesaGetProcAddress
 * (GL names) return exactly the function dlsym finds. UNIMPLEMENTED is the
 * generator's list of the other exports (name, result type, value): each
 * is exported (dlsym finds it), both GetProcAddress functions return NULL
 * for it, and calling it, with no context and with a current one, returns
 * the value and records GL_INVALID_OPERATION in the context, once. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*proc)(void);

static void *lib;
static proc (*glx_gpa)(const unsigned char *);
static proc (*osmesa_gpa)(const char *);
static GLenum (*get_error)(void);

static int bad;

static void fail(const char *what, const char *name)
{
    fprintf(stderr, "FAIL: %s: %s\n", name, what);
    bad++;
}

/* Call an unimplemented function as its result type says; 1 if it
 * returned the value. Its real parameters are never passed: it reads none. */
static int call_stub(void *fn, const char *kind, const char *value)
{
    if (strcmp(kind, "void") == 0) {
        ((void (*)(void))(proc)fn)();
        return 1;
    }
    if (strcmp(kind, "float") == 0)
        return ((float (*)(void))(proc)fn)() == (float)atof(value);
    return ((intptr_t (*)(void))(proc)fn)() == (intptr_t)strtoll(value, NULL, 10);
}

int main(int argc, char **argv)
{
    if (argc != 4)
        return 2;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 2;
    }
    *(void **)&glx_gpa = dlsym(lib, "glXGetProcAddressARB");
    *(void **)&osmesa_gpa = dlsym(lib, "OSMesaGetProcAddress");
    *(void **)&get_error = dlsym(lib, "glGetError");
    void *(*create)(GLenum, GLint, GLint, GLint, void *);
    GLboolean (*make_current)(void *, void *, GLenum, GLsizei, GLsizei);
    *(void **)&create = dlsym(lib, "OSMesaCreateContextExt");
    *(void **)&make_current = dlsym(lib, "OSMesaMakeCurrent");
    if (!glx_gpa || !osmesa_gpa || !get_error || !create || !make_current)
        return 2;

    FILE *f = fopen(argv[2], "r");
    if (!f)
        return 2;
    char name[256], kind[16], value[32];
    int implemented = 0;
    while (fscanf(f, "%255s", name) == 1) {
        void *want = dlsym(lib, name);
        proc got = glx_gpa((const unsigned char *)name);
        if (!want || (void *)got != want)
            fail("glXGetProcAddressARB is not the exported function", name);
        if (strncmp(name, "glX", 3) != 0 && (void *)osmesa_gpa(name) != want)
            fail("OSMesaGetProcAddress is not the exported function", name);
        implemented++;
    }
    fclose(f);

    /* every stub, first with no context: nothing to record, nothing to crash */
    f = fopen(argv[3], "r");
    if (!f)
        return 2;
    int stubs = 0;
    while (fscanf(f, "%255s %15s %31s", name, kind, value) == 3) {
        void *fn = dlsym(lib, name);
        if (!fn) {
            fail("not exported", name);
            continue;
        }
        if (glx_gpa((const unsigned char *)name) || osmesa_gpa(name))
            fail("GetProcAddress finds an unimplemented function", name);
        if (!call_stub(fn, kind, value))
            fail("wrong result without a context", name);
        stubs++;
    }

    /* then with a context current: each records GL_INVALID_OPERATION */
    static unsigned char pixels[4 * 4 * 4];
    void *ctx = create(0x1908 /* OSMESA_RGBA */, 16, 0, 0, NULL);
    if (!ctx || !make_current(ctx, pixels, GL_UNSIGNED_BYTE, 4, 4))
        return 2;
    rewind(f);
    int recorded = 0;
    while (fscanf(f, "%255s %15s %31s", name, kind, value) == 3) {
        void *fn = dlsym(lib, name);
        if (!fn)
            continue;
        if (!call_stub(fn, kind, value))
            fail("wrong result with a context", name);
        GLenum e = get_error(), e2 = get_error();
        if (e != GL_INVALID_OPERATION || e2 != GL_NO_ERROR)
            fail("did not record GL_INVALID_OPERATION once", name);
        else
            recorded++;
    }
    fclose(f);

    static const char *absent[] = { "glXNoSuchFunction", "glBegun", "", "OSMesaNoSuchFunction" };
    for (unsigned i = 0; i < sizeof absent / sizeof absent[0]; i++)
        if (glx_gpa((const unsigned char *)absent[i]) || osmesa_gpa(absent[i]))
            fail("is not a function", absent[i]);
    if (implemented < 500 || stubs < 2000) /* the lists themselves went missing */
        fail("too few names in the lists", argv[2]);
    printf("test_procs: %d implemented functions found by GetProcAddress, %d unimplemented "
           "ones exported, unknown to GetProcAddress, %d of them recorded GL_INVALID_OPERATION; "
           "%d failed\n", implemented, stubs, recorded, bad);
    return bad != 0;
}
