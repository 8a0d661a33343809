/* begin.c: the bookkeeping of glBegin/glEnd (2.6.1, 2.6.3).
 *
 * Until the rasterizer lands, a Begin/End pair records its mode and
 * enforces which commands are allowed inside it; glVertex is not yet part
 * of the library. */
#include "api/api.h"

IL_EXPORT void GLAPIENTRY glBegin(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END();
    if (mode > GL_POLYGON) { /* GL_POINTS (0) .. GL_POLYGON (9) */
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->in_begin = GL_TRUE;
    ctx->begin_mode = mode;
}

IL_EXPORT void GLAPIENTRY glEnd(void)
{
    IL_GET_CONTEXT();
    if (!ctx->in_begin) {
        il_error(ctx, GL_INVALID_OPERATION);
        return;
    }
    ctx->in_begin = GL_FALSE;
}
