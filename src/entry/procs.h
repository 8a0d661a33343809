/* procs.h: look up GL entry points by name (the generated entries.h is the list). */
#ifndef IL_ENTRY_PROCS_H
#define IL_ENTRY_PROCS_H

#include "core/glheaders.h"
#include <stddef.h>

/* A name -> function table, sorted by strcmp. */
struct il_proc_entry { const char *name; void (*fn)(void); };
void (*proc_lookup(const struct il_proc_entry *table, size_t n, const char *name))(void);

void (*proc_lookup_gl(const char *name))(void);
size_t proc_count_gl(void);
const char *proc_name_gl(size_t i);

#endif
