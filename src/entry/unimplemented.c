/* unimplemented.c: the one behaviour of every exported function ilumina
 * does not implement (README, "What ilumina implements").
 *
 * The library exports every function of the Khronos registry, so that a
 * program linked against another libGL (Debian links with immediate
 * binding: a missing symbol stops it at start-up) loads and runs as far as
 * what it really uses. A function that is not implemented records
 * GL_INVALID_OPERATION, the error of a command the context cannot execute
 * (2.5), and returns its type's failure value; it reads no argument and
 * needs no context. glXGetProcAddress and OSMesaGetProcAddress return NULL
 * for it, and GL_VERSION and GL_EXTENSIONS never promise it, so a program
 * that asks sees what is there. */
#include "entry/unimplemented.h"

#include <stdio.h>
#include <stdlib.h>

#include "state/context.h"

static int warn_enabled(void)
{
    static atomic_int enabled = -1; /* read the environment once */
    int e = atomic_load(&enabled);
    if (e < 0) {
        const char *v = getenv("ILUMINA_WARN_UNIMPLEMENTED");
        e = v && *v && *v != '0';
        atomic_store(&enabled, e);
    }
    return e;
}

void entry_unimplemented(const char *name, atomic_flag *warned)
{
    struct il_context *ctx = il_current();
    if (ctx)
        il_error(ctx, GL_INVALID_OPERATION);
    if (warn_enabled() && !atomic_flag_test_and_set(warned))
        fprintf(stderr, "ilumina: %s is not implemented (GL_INVALID_OPERATION)\n", name);
}
