/* procs.c: name -> function for every exported GL entry point, from
 * entries.h (generated from the command table, src/entry/commands.txt,
 * into the build tree), and for the platform's own functions. */
#include "entry/procs.h"

#include <string.h>

typedef void (*il_proc)(void);

static const struct il_proc_entry gl_procs[] = {
#define IL_ENTRY(name) { #name, (il_proc)name },
#include "entry/entries.h"
#undef IL_ENTRY
};

il_proc proc_lookup(const struct il_proc_entry *table, size_t n, const char *name)
{
    if (!name)
        return NULL;
    size_t lo = 0, hi = n;
    while (lo < hi) { /* the table is sorted */
        size_t mid = lo + (hi - lo) / 2;
        int c = strcmp(name, table[mid].name);
        if (c == 0)
            return table[mid].fn;
        if (c < 0) hi = mid; else lo = mid + 1;
    }
    return NULL;
}

il_proc proc_lookup_gl(const char *name)
{
    return proc_lookup(gl_procs, sizeof gl_procs / sizeof gl_procs[0], name);
}

size_t proc_count_gl(void) { return sizeof gl_procs / sizeof gl_procs[0]; }
const char *proc_name_gl(size_t i) { return i < proc_count_gl() ? gl_procs[i].name : NULL; }
