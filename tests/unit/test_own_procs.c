/* test_own_procs.c LIBRARY [glx]: OSMesaGetProcAddress and
 * glXGetProcAddress[ARB] return ilumina's own functions, not whatever
 * definition of the name wins the process's symbol lookup. A tracer
 * (apitrace's glxtrace.so, preloaded) defines every GL and GLX name itself
 * and asks the real library's GetProcAddress for the function to forward
 * to; if the library hands back the interposed definition, the tracer
 * calls itself (apitrace aborts on exactly that). This executable plays
 * the tracer: it exports its own glVertex3f, glGetString and
 * glXCreateContextAttribsARB, checks that the process's lookup finds them
 * (so that the test can fail), and then checks that for every name the
 * generated tables list, GetProcAddress returns an address inside the
 * library's own file. */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

/* the "tracer's" definitions, exported by ENABLE_EXPORTS */
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { (void)x, (void)y, (void)z; }
const GLubyte *glGetString(GLenum name) { (void)name; return (const GLubyte *)"interposer"; }
void *glXCreateContextAttribsARB(void *dpy, void *config, void *share, int direct, const int *attribs)
{
    (void)dpy, (void)config, (void)share, (void)direct, (void)attribs;
    return NULL;
}

static const char *const gl_names[] = {
#define IL_ENTRY(name) #name,
#include "entry/entries.h"
#include "entry/osmesa_entries.h"
#undef IL_ENTRY
};
#ifdef HAVE_GLX
static const char *const glx_names[] = {
#define IL_ENTRY(name) #name,
#include "entry/glx_entries.h"
#undef IL_ENTRY
};
#endif

typedef void (*proc)(void);

static int check(const char *via, const char *name, proc p, const void *base)
{
    Dl_info info;
    if (!p) {
        fprintf(stderr, "FAIL: %s(\"%s\") = NULL\n", via, name);
        return 1;
    }
    if (!dladdr((void *)p, &info) || info.dli_fbase != base) {
        fprintf(stderr, "FAIL: %s(\"%s\") = %p, in %s, not in the library\n", via, name, (void *)p,
                info.dli_fname ? info.dli_fname : "no object");
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return 2;
    void *h = dlopen(argv[1], RTLD_NOW | RTLD_GLOBAL);
    if (!h) {
        fprintf(stderr, "FAIL: %s\n", dlerror());
        return 1;
    }
    /* the interposition this test is about is in effect */
    const char *mine[] = { "glVertex3f", "glGetString", "glXCreateContextAttribsARB" };
    void *ours[] = { (void *)glVertex3f, (void *)glGetString, (void *)glXCreateContextAttribsARB };
    for (int i = 0; i < 3; i++)
        if (dlsym(RTLD_DEFAULT, mine[i]) != ours[i]) {
            fprintf(stderr, "FAIL: the process's lookup of %s does not find this executable's: "
                    "the test cannot see interposition\n", mine[i]);
            return 1;
        }
    Dl_info lib;
    void *own = dlsym(h, "OSMesaGetProcAddress");
    if (!own || !dladdr(own, &lib)) {
        fprintf(stderr, "FAIL: no OSMesaGetProcAddress in %s\n", argv[1]);
        return 1;
    }
    proc (*osmesa_gpa)(const char *);
    *(void **)&osmesa_gpa = own;
    int bad = 0, n = 0;
    for (size_t i = 0; i < sizeof gl_names / sizeof gl_names[0]; i++, n++)
        bad += check("OSMesaGetProcAddress", gl_names[i], osmesa_gpa(gl_names[i]), lib.dli_fbase);
#ifdef HAVE_GLX
    proc (*glx_gpa[2])(const unsigned char *);
    const char *glx_via[2] = { "glXGetProcAddressARB", "glXGetProcAddress" };
    for (int v = 0; v < 2; v++) {
        *(void **)&glx_gpa[v] = dlsym(h, glx_via[v]);
        if (!glx_gpa[v]) {
            fprintf(stderr, "FAIL: no %s in %s\n", glx_via[v], argv[1]);
            return 1;
        }
        for (size_t i = 0; i < sizeof gl_names / sizeof gl_names[0]; i++, n++)
            if (strncmp(gl_names[i], "OSMesa", 6) != 0)
                bad += check(glx_via[v], gl_names[i], glx_gpa[v]((const unsigned char *)gl_names[i]), lib.dli_fbase);
        for (size_t i = 0; i < sizeof glx_names / sizeof glx_names[0]; i++, n++)
            bad += check(glx_via[v], glx_names[i], glx_gpa[v]((const unsigned char *)glx_names[i]), lib.dli_fbase);
    }
#endif
    if (bad) {
        fprintf(stderr, "FAIL: %d of %d lookups return a function outside the library\n", bad, n);
        return 1;
    }
    printf("ok: %d lookups, with glVertex3f, glGetString and glXCreateContextAttribsARB interposed, "
           "all return the library's own functions\n", n);
    return 0;
}
