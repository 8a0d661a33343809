/* procs.h: look up GL entry points by name (entries.h is the list). */
#ifndef IL_ENTRY_PROCS_H
#define IL_ENTRY_PROCS_H

#include "core/glheaders.h"
#include <stddef.h>

void (*proc_lookup_gl(const char *name))(void);
size_t proc_count_gl(void);
const char *proc_name_gl(size_t i);

#endif
