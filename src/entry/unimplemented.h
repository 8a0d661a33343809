/* unimplemented.h: what a registry function ilumina does not implement
 * does (the generated stubs, entry/stubs_gl.c and entry/stubs_glx.c). */
#ifndef IL_ENTRY_UNIMPLEMENTED_H
#define IL_ENTRY_UNIMPLEMENTED_H

#include <stdatomic.h>

/* Records GL_INVALID_OPERATION in the current context, if there is one,
 * and does nothing else. With ILUMINA_WARN_UNIMPLEMENTED set, the first
 * call of each function (warned is its own flag) says so on stderr. */
void entry_unimplemented(const char *name, atomic_flag *warned);

#endif
