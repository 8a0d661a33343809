/* test_procs.c LIB < NAMES: glXGetProcAddressARB in LIB returns, for every
 * name on standard input (the library's exported gl* and glX* functions),
 * exactly the function dlsym finds; and NULL for names it does not export. */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef void (*proc)(void);

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 2;
    }
    proc (*gpa)(const unsigned char *);
    *(void **)&gpa = dlsym(lib, "glXGetProcAddressARB");
    if (!gpa)
        return 2;
    char name[256];
    int n = 0, bad = 0;
    while (scanf("%255s", name) == 1) {
        void *want = dlsym(lib, name);
        proc got = gpa((const unsigned char *)name);
        if (!want || (void *)got != want) {
            fprintf(stderr, "FAIL: glXGetProcAddressARB(\"%s\") = %p, dlsym %p\n", name, (void *)got, want);
            bad++;
        }
        n++;
    }
    static const char *absent[] = { "glUseProgram", "glXNoSuchFunction", "glBegun", "", "OSMesaCreateContext" };
    for (unsigned i = 0; i < sizeof absent / sizeof absent[0]; i++)
        if (gpa((const unsigned char *)absent[i])) {
            fprintf(stderr, "FAIL: \"%s\" is not a GL or GLX function\n", absent[i]);
            bad++;
        }
    printf("test_procs: %d passed, %d failed\n", n + 5 - bad, bad);
    return bad != 0;
}
