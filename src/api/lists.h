/* lists.h: display lists (5.4).
 *
 * A list is a stream of ops, each a code and its arguments, replayed by
 * calling the same entry points with recording suppressed (so errors arise
 * at execution, as 5.4 says). Geometry is different: everything between
 * glBegin and glEnd in a list becomes one prebuilt vertex batch
 * (structure of arrays), appended to the context's batch in one go when the
 * list runs. Commands inside glBegin/glEnd other than vertex attributes
 * (glMaterial, glCallList, glEvalCoord, ...) are kept as events at their
 * vertex. An attribute a list never set before a vertex takes the current
 * value when the list runs. */
#ifndef IL_API_LISTS_H
#define IL_API_LISTS_H

#include "state/context.h"

union il_arg {
    GLfloat f;
    GLint i;
    GLuint u;
    GLenum e;
    GLdouble d;
    void *p;
};

#define IL_A_F(x) ((union il_arg){ .f = (GLfloat)(x) })
#define IL_A_I(x) ((union il_arg){ .i = (GLint)(x) })
#define IL_A_U(x) ((union il_arg){ .u = (GLuint)(x) })
#define IL_A_E(x) ((union il_arg){ .e = (GLenum)(x) })
#define IL_A_D(x) ((union il_arg){ .d = (GLdouble)(x) })

/* Every command a list can hold that is replayed through its entry point. */
#define IL_LIST_OPS(X)                                                                           \
    X(ENABLE) X(DISABLE) X(LIGHTFV) X(LIGHTIV) X(LIGHTMODELFV) X(LIGHTMODELIV) X(MATERIALFV)     \
    X(MATERIALIV) X(COLORMATERIAL) X(SHADEMODEL) X(MATRIXMODE) X(LOADIDENTITY) X(LOADMATRIX)     \
    X(MULTMATRIX) X(TRANSLATE) X(ROTATE) X(SCALE) X(FRUSTUM) X(ORTHO) X(PUSHMATRIX) X(POPMATRIX) \
    X(VIEWPORT) X(DEPTHRANGE) X(SCISSOR) X(DRAWBUFFER) X(READBUFFER) X(CLEAR) X(CLEARCOLOR) X(CLEARDEPTH) X(CLEARSTENCIL)    \
    X(CULLFACE) X(FRONTFACE) X(POLYGONMODE) X(POLYGONOFFSET) X(LINEWIDTH) X(LINESTIPPLE)        \
    X(POINTSIZE) X(DEPTHFUNC) X(DEPTHMASK) X(COLORMASK) X(CLIPPLANE) X(PROVOKINGVERTEX)         \
    X(PUSHATTRIB) X(POPATTRIB) X(PASSTHROUGH) X(INITNAMES) X(LOADNAME) X(PUSHNAME) X(POPNAME)    \
    X(CALLLIST) X(CALLLISTS) X(LISTBASE) X(RASTERPOS) X(WINDOWPOS) X(COLOR) X(SECONDARYCOLOR)    \
    X(NORMAL) X(TEXCOORD) X(EDGEFLAG) X(BITMAP) X(DRAWPIXELS) X(COPYPIXELS) X(PIXELZOOM)         \
    X(PIXELTRANSFER) X(HINT) X(MAP1) X(MAP2) X(MAPGRID1) X(MAPGRID2) X(EVALCOORD1) X(EVALCOORD2) \
    X(EVALPOINT1) X(EVALPOINT2) X(EVALMESH1) X(EVALMESH2) X(BEGIN) X(END) X(LIGHTF) X(LIGHTMODELF)     \
    X(MATERIALF) X(ALPHAFUNC) X(STENCILFUNC) X(STENCILOP) X(STENCILMASK) X(BLENDFUNCSEPARATE)     \
    X(BLENDEQUATION) X(BLENDCOLOR) X(LOGICOP) X(POLYGONSTIPPLE) X(INDEX)   \
    X(INDEXMASK) X(CLEARINDEX) X(ACCUM) X(CLEARACCUM) X(FOGFV) X(PIXELMAP) X(MULTITEXCOORD) X(ACTIVETEXTURE)     \
    X(BINDTEXTURE) X(TEXPARAMETER) X(TEXENV) X(TEXGEN) X(TEXIMAGE) X(TEXSUBIMAGE) X(COPYTEXIMAGE)    \
    X(COPYTEXSUBIMAGE) X(PRIORITIZETEXTURES) X(SAMPLECOVERAGE) X(FOGCOORD) X(POINTPARAMETER)

enum il_op_code {
#define IL_OP_ENUM(name) OP_##name,
    IL_LIST_OPS(IL_OP_ENUM)
#undef IL_OP_ENUM
    OP_GEOMETRY
};

/* The kind of the lists' namespace (IL_NAMES_LISTS, state/names.h). */
extern const struct il_names_kind list_kind;
void lists_context_end(struct il_context *ctx); /* a context goes away mid-compile */

/* Record an op (with n arguments; data, if any, is owned by the list from
 * now on: the recorder copies it first). */
void list_record(struct il_context *ctx, enum il_op_code code, int n, const union il_arg *args);
void *list_alloc(struct il_context *ctx, size_t bytes); /* memory the list being compiled owns */

/* Record an op one of whose arguments (args[slot]) is a copy of bytes of
 * data (NULL data: NULL), which the list owns. 1 if the command is then
 * done: compiled only, or compiled and executed inside glBegin/glEnd, which
 * is INVALID_OPERATION (5.4); 0 if the caller should execute it now. */
int list_record_blob(struct il_context *ctx, enum il_op_code code, int n, union il_arg *args, int slot,
                     const void *data, size_t bytes);

/* Geometry hooks, for glBegin/glEnd, glVertex and the current attributes. */
enum il_attr { IL_ATTR_COLOR, IL_ATTR_SECONDARY, IL_ATTR_NORMAL,
               IL_ATTR_TEXCOORD, /* one per texture unit, from here */
               IL_ATTR_FOG = IL_ATTR_TEXCOORD + IL_MAX_TEXTURE_UNITS, IL_ATTR_EDGE, IL_ATTR_COUNT };
void list_attr(struct il_context *ctx, enum il_attr a, const float *v);
void list_vertex(struct il_context *ctx, float x, float y, float z, float w);

void list_call(struct il_context *ctx, GLuint name);

/* Recording state: true while compiling and not replaying. */
static inline int il_recording(const struct il_context *ctx)
{
    return ctx->list_compiling && ctx->list_replaying == 0;
}

/* Record, then return unless the list is also being executed. */
#define IL_LIST_RECORD(ctx, op, ...)                                                             \
    do {                                                                                         \
        if (il_recording(ctx)) {                                                                 \
            const union il_arg il_args_[] = { IL_A_U(0), __VA_ARGS__ };                          \
            list_record((ctx), (op), (int)(sizeof il_args_ / sizeof il_args_[0]) - 1, il_args_ + 1); \
            if ((ctx)->list_mode == GL_COMPILE)                                                  \
                return;                                                                          \
        }                                                                                        \
    } while (0)

#endif
