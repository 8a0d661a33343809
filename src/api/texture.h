/* texture.h: what the texture files offer the rest of the library and one
 * another: texture_object.c (the objects' kind in the share group's
 * namespaces, bindings, the context's texture setup), texture_image.c
 * (images), texture_param.c (parameters) and texenv.c (environments,
 * enables), and the parts display lists replay. */
#ifndef IL_API_TEXTURE_H
#define IL_API_TEXTURE_H

#include "raster/texture.h" /* texture_max_levels */
#include "state/context.h"

/* The kind of the texture objects' namespace (IL_NAMES_TEXTURES,
 * state/names.h). */
extern const struct il_names_kind texture_kind;

void texture_context_init(struct il_context *ctx); /* default textures bound */
void texture_context_end(struct il_context *ctx);  /* bindings released */

int texture_target_index(GLenum target);           /* IL_TEX_*, or -1 */
/* Whether a texture namespace's object is a texture object: a generated
 * name becomes one when first bound (3.8.12) */
int texture_is_object(const struct il_named *o);
GLenum texture_base_format(GLenum internal);       /* table 3.16; 0 if not a format */

/* display-list replay */
void texture_image_unpacked(struct il_context *ctx, int dims, GLenum target, GLint level, GLint internal,
                            GLsizei w, GLsizei h, GLsizei d, GLint border, const float *rgba);
void texture_subimage_unpacked(struct il_context *ctx, int dims, GLenum target, GLint level, GLint x, GLint y,
                               GLint z, GLsizei w, GLsizei h, GLsizei d, const float *rgba);
void texture_prioritize(struct il_context *ctx, GLsizei n, const GLuint *names, const GLclampf *priorities);

/* glPushAttrib / glPopAttrib of TEXTURE_BIT */
void texture_attrib_save(struct il_context *ctx, struct il_state *saved);
void texture_attrib_restore(struct il_context *ctx, const struct il_state *o);

/* ---- between the texture files ---- */

/* texture_image.c: the IL_TEX_* of an image target of glTexImage*D (dims
 * 1, 2, 3) or of glGetTexLevelParameter (dims 0: any), with its cube face
 * and whether it is a proxy; -1 if not accepted */
int texture_image_target(GLenum target, int dims, int *face, int *proxy);
/* the image (face, level) of the active unit's bound object, or of the proxy */
struct il_teximage *texture_image_of(struct il_context *ctx, int t, int face, int proxy, int level);
void texture_image_clear(struct il_teximage *im); /* texels freed: no image, the default format */

/* texenv.c: the enable flags of TEXTURE_xD and TEXTURE_GEN_x for the
 * active unit, or NULL */
GLboolean *texture_enable_flag(struct il_state *s, GLenum cap);

#endif
