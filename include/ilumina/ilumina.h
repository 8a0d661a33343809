/* ilumina.h: what standard GL lacks.
 *
 * ilumina implements the OpenGL 1.x fixed-function pipeline in software,
 * behind the standard <GL/gl.h> and <GL/osmesa.h> APIs. This header adds
 * only what those APIs have no words for: the library's own version and
 * the SIMD level it runs. The lighting inspector will be declared here
 * when it exists. */
#ifndef ILUMINA_ILUMINA_H
#define ILUMINA_ILUMINA_H

#ifdef __cplusplus
extern "C" {
#endif

#define ILUMINA_VERSION_MAJOR 0
#define ILUMINA_VERSION_MINOR 1
#define ILUMINA_VERSION_PATCH 0
#define ILUMINA_VERSION_STRING "0.1.0"

/* The version of the library actually loaded, e.g. "0.1.0". */
const char *ilumina_version(void);

/* The SIMD level of the kernels in use: "scalar", "sse2", "avx2" or
 * "neon". The best the processor has, unless the environment variable
 * ILUMINA_SIMD names another it has. Every level draws the same bits. */
const char *ilumina_simd(void);

#ifdef __cplusplus
}
#endif

#endif
