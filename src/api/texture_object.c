/* texture_object.c: texture objects (3.8.12).
 *
 * Objects are named in the share group's namespace (state/names.h), which
 * contexts created with a share list share, as they share display lists.
 * A binding holds a reference, so an object deleted while another context
 * still uses it lives until that context lets go. The objects named 0 (the
 * default textures) and the proxy objects (3.8.11) are each context's own.
 * Here too: glPushAttrib(TEXTURE_BIT)'s bindings. Completeness (3.8.10) is
 * the rasterizer's, which asks it before each draw (raster/texture.c). */
#include "api/api.h"

#include "api/fbo.h"
#include "api/lists.h"
#include "api/texture.h"
#include "core/math.h"

#include <stdlib.h>
#include <string.h>

/* ---- objects and the name table ---- */

/* The objects are named in the share group's namespace (state/names.h);
 * a binding holds a reference, on any thread. */
static struct il_names *texture_names(const struct il_context *ctx) { return ctx->share->names[IL_NAMES_TEXTURES]; }

static void texobj_init(struct il_texobj *t, GLuint name, int target)
{
    memset(t, 0, sizeof *t);
    t->name = name;
    t->target = target;
    named_init(&t->named);
    texparams_defaults(&t->p);
    for (int f = 0; f < 6; f++)
        for (int l = 0; l < IL_MAX_TEXTURE_LEVELS; l++)
            t->image[f][l].internal_format = 1; /* table 6.20 */
}

static void texobj_free_images(struct il_texobj *t)
{
    for (int f = 0; f < 6; f++)
        for (int l = 0; l < IL_MAX_TEXTURE_LEVELS; l++)
            texture_image_clear(&t->image[f][l]);
}

static void texobj_free(struct il_named *o)
{
    struct il_texobj *t = IL_CONTAINER_OF(o, struct il_texobj, named);
    texobj_free_images(t);
    free(t);
}

/* A generated name's object: no target until first bound. */
static struct il_named *texobj_create(GLuint name)
{
    struct il_texobj *o = malloc(sizeof *o);
    if (!o)
        return NULL;
    texobj_init(o, name, -1);
    return &o->named;
}

const struct il_names_kind texture_kind = { .free = texobj_free, .create = texobj_create };

static void texobj_release(struct il_texobj *t)
{
    if (t && t->name != 0)
        named_release(&texture_kind, &t->named);
}

static struct il_texobj *lookup(const struct il_names *ns, GLuint name)
{
    struct il_named *o = names_lookup(ns, name);
    return o ? IL_CONTAINER_OF(o, struct il_texobj, named) : NULL;
}

/* A new object under name (not in the table), or NULL. */
static struct il_texobj *insert(struct il_names *ns, GLuint name, int target)
{
    struct il_named *n = texobj_create(name);
    if (!n)
        return NULL;
    if (!names_insert(ns, name, n)) {
        texobj_free(n);
        return NULL;
    }
    struct il_texobj *o = IL_CONTAINER_OF(n, struct il_texobj, named);
    o->target = target;
    return o;
}

void texture_context_init(struct il_context *ctx)
{
    for (int t = 0; t < IL_TEX_TARGETS; t++) {
        texobj_init(&ctx->default_texture[t], 0, t);
        texobj_init(&ctx->proxy[t], 0, t);
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
            ctx->bound[u][t] = &ctx->default_texture[t];
    }
}

void texture_context_end(struct il_context *ctx)
{
    for (int t = 0; t < IL_TEX_TARGETS; t++) {
        for (int u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
            texobj_release(ctx->bound[u][t]);
            ctx->bound[u][t] = &ctx->default_texture[t];
        }
        texobj_free_images(&ctx->default_texture[t]);
    }
}

/* Bind o (a reference is taken) to unit u's target. */
static void bind(struct il_context *ctx, unsigned u, int target, struct il_texobj *o)
{
    struct il_texobj *old = ctx->bound[u][target];
    if (o->name)
        named_retain(&o->named);
    ctx->bound[u][target] = o;
    ctx->s.texture.unit[u].binding[target] = o->name;
    texobj_release(old);
}

/* ---- targets ---- */

/* The IL_TEX_* a glBindTexture/glTexParameter target names, or -1. */
int texture_target_index(GLenum target)
{
    switch (target) {
    case GL_TEXTURE_1D: return IL_TEX_1D;
    case GL_TEXTURE_2D: return IL_TEX_2D;
    case GL_TEXTURE_3D: return IL_TEX_3D;
    case GL_TEXTURE_CUBE_MAP: return IL_TEX_CUBE;
    default: return -1;
    }
}

/* ---- objects (3.8.12) ---- */

void generate_names(struct il_context *ctx, struct il_names *ns, GLsizei n, GLuint *names)
{
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    names_lock(ns);
    if (names && names_generate(ns, n, names) < n)
        il_error(ctx, GL_OUT_OF_MEMORY);
    names_unlock(ns);
}

void il_glGenTextures(GLsizei n, GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    /* a generated name is in use from now on (3.8.12), as an object with
     * no target yet */
    generate_names(ctx, texture_names(ctx), n, names);
}

void il_glDeleteTextures(GLsizei n, const GLuint *names)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    names_lock(texture_names(ctx));
    for (GLsizei i = 0; names && i < n; i++) {
        struct il_texobj *o = lookup(texture_names(ctx), names[i]);
        if (!o)
            continue;
        /* 3.8.12: bindings to it in this context revert to the default;
         * other contexts' keep it until they bind another */
        for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
            for (int t = 0; t < IL_TEX_TARGETS; t++)
                if (ctx->bound[u][t] == o)
                    bind(ctx, u, t, &ctx->default_texture[t]);
        fbo_texture_deleted(ctx, o); /* and it is detached from the bound framebuffers */
        names_remove(texture_names(ctx), names[i]);
    }
    names_unlock(texture_names(ctx));
}

GLboolean il_glIsTexture(GLuint name)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    names_lock(texture_names(ctx));
    const struct il_texobj *o = lookup(texture_names(ctx), name);
    GLboolean is = o && o->target >= 0; /* a name only generated is not yet a texture */
    names_unlock(texture_names(ctx));
    return is;
}

void texture_bind(struct il_context *ctx, GLenum target, GLuint name)
{
    int t = texture_target_index(target);
    if (t < 0) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    names_lock(texture_names(ctx));
    struct il_texobj *o = name ? lookup(texture_names(ctx), name) : &ctx->default_texture[t];
    if (o && o->target >= 0 && o->target != t) /* 3.8.12 */
        il_error(ctx, GL_INVALID_OPERATION);
    else if (!o && !(o = insert(texture_names(ctx), name, t)))
        il_error(ctx, GL_OUT_OF_MEMORY);
    else {
        if (o->target < 0) {
            o->target = t;
            texparams_defaults(&o->p);
        }
        bind(ctx, ctx->s.texture.active, t, o);
    }
    names_unlock(texture_names(ctx));
}

void il_glBindTexture(GLenum target, GLuint name)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    texture_bind(ctx, target, name);
}

void il_glBindTextureEXT(GLenum target, GLuint name) { call_glBindTexture(target, name); }

void texture_prioritize(struct il_context *ctx, GLsizei n, const GLuint *names, const GLclampf *priorities)
{
    names_lock(texture_names(ctx));
    for (GLsizei i = 0; i < n; i++) {
        struct il_texobj *o = lookup(texture_names(ctx), names[i]);
        if (o) /* names that are not textures are ignored (3.8.12) */
            o->p.priority = (float)il_clamp01(priorities[i]);
    }
    names_unlock(texture_names(ctx));
}

void il_glPrioritizeTextures(GLsizei n, const GLuint *names, const GLclampf *priorities)
{
    IL_GET_CONTEXT();
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    if (il_recording(ctx)) {
        GLuint *nc = list_alloc(ctx, (size_t)n * sizeof *nc + 1);
        GLclampf *pc = list_alloc(ctx, (size_t)n * sizeof *pc + 1);
        if (nc && pc && names && priorities) {
            memcpy(nc, names, (size_t)n * sizeof *nc);
            memcpy(pc, priorities, (size_t)n * sizeof *pc);
            union il_arg args[3] = { { .i = names && priorities ? n : 0 }, { .p = nc }, { .p = pc } };
            list_record(ctx, OP_PRIORITIZETEXTURES, 3, args);
        }
        if (ctx->list_mode == GL_COMPILE)
            return;
    }
    IL_OUTSIDE_BEGIN_END();
    if (names && priorities)
        texture_prioritize(ctx, n, names, priorities);
}

int texture_is_object(const struct il_named *o)
{
    return IL_CONTAINER_OF(o, const struct il_texobj, named)->target >= 0;
}

GLboolean il_glAreTexturesResident(GLsizei n, const GLuint *names, GLboolean *residences)
{
    IL_GET_CONTEXT(GL_FALSE);
    IL_OUTSIDE_BEGIN_END(GL_FALSE);
    if (n < 0) {
        il_error(ctx, GL_INVALID_VALUE);
        return GL_FALSE;
    }
    int all = 1;
    names_lock(texture_names(ctx));
    for (GLsizei i = 0; all && names && i < n; i++) {
        const struct il_texobj *o = lookup(texture_names(ctx), names[i]);
        all = o && o->target >= 0; /* 3.8.12: zero or not a texture */
    }
    names_unlock(texture_names(ctx));
    if (!all) {
        il_error(ctx, GL_INVALID_VALUE);
        return GL_FALSE;
    }
    (void)residences; /* all resident: the array is left alone (3.8.12) */
    return GL_TRUE;
}

/* ---- glPushAttrib(TEXTURE_BIT) and glPopAttrib ---- */

void texture_attrib_save(struct il_context *ctx, struct il_state *saved)
{
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++)
        for (int t = 0; t < IL_TEX_TARGETS; t++)
            saved->texture.unit[u].saved[t] = ctx->bound[u][t]->p;
}

void texture_attrib_restore(struct il_context *ctx, const struct il_state *o)
{
    GLuint active = o->texture.active;
    names_lock(texture_names(ctx));
    for (unsigned u = 0; u < IL_MAX_TEXTURE_UNITS; u++) {
        ctx->s.texture.unit[u] = o->texture.unit[u];
        for (int t = 0; t < IL_TEX_TARGETS; t++) {
            /* the binding by name: an object deleted since is the default */
            GLuint name = o->texture.unit[u].binding[t];
            struct il_texobj *obj = name ? lookup(texture_names(ctx), name) : &ctx->default_texture[t];
            if (!obj || (obj->target >= 0 && obj->target != t))
                obj = &ctx->default_texture[t];
            if (obj->target < 0)
                obj->target = t;
            bind(ctx, u, t, obj);
            obj->p = o->texture.unit[u].saved[t];
        }
    }
    names_unlock(texture_names(ctx));
    ctx->s.texture.active = active;
}
