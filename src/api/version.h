/* version.h: the OpenGL version ilumina implements, one fact behind three
 * users: GL_VERSION (api/get.c, 6.1.5) and the version a context may be
 * asked for by OSMesaCreateContextAttribs (platform/osmesa.c) and
 * glXCreateContextAttribsARB (platform/glx.c, GLX_ARB_create_context).
 *
 * 1.5: every 1.1 - 1.5 feature is here (1.5's buffer objects, api/buffer.c,
 * and occlusion queries, api/query.c, with 1.4's shadow functions); 2.0
 * would need GLSL. Raising the version is the one line IL_GL_MINOR below. */
#ifndef IL_API_VERSION_H
#define IL_API_VERSION_H

#define IL_GL_MAJOR 1
#define IL_GL_MINOR 5

#define IL_GL_STR_(x) #x
#define IL_GL_STR(x) IL_GL_STR_(x)
/* "1.5": the start of GL_VERSION (6.1.5: "major.minor", then anything) */
#define IL_GL_VERSION_STRING IL_GL_STR(IL_GL_MAJOR) "." IL_GL_STR(IL_GL_MINOR)

/* 1 if OpenGL major.minor exists at all: 1.0 - 1.5, 2.0 - 2.1, 3.0 - 3.3,
 * 4.0 - 4.6 (GLX_ARB_create_context lists those up to 3.2, its writing;
 * a request for any other is BadMatch there) */
static inline int il_gl_version_defined(int major, int minor)
{
    static const int last_minor[] = { -1, 5, 1, 3, 6 }; /* by major */
    return major >= 1 && major <= 4 && minor >= 0 && minor <= last_minor[major];
}

/* 1 if a compatibility context asked for major.minor can be made: every
 * version up to ilumina's, which is backward compatible with them all
 * (GLX_ARB_create_context: "any version no less than that requested") */
static inline int il_gl_version_supported(int major, int minor)
{
    return il_gl_version_defined(major, minor) &&
           (major < IL_GL_MAJOR || (major == IL_GL_MAJOR && minor <= IL_GL_MINOR));
}

#endif
