/* glheaders.h: the one place the library includes the system GL headers.
 *
 * The library compiles against the system's <GL/gl.h> and <GL/glext.h>, so
 * every entry point it defines is checked against the prototype that
 * third-party programs compile with. GLAPI gives those prototypes default
 * visibility; everything else in the library is hidden. */
#ifndef IL_CORE_GLHEADERS_H
#define IL_CORE_GLHEADERS_H

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#define IL_EXPORT __attribute__((visibility("default")))

#endif
