/* matrix.c: the matrix stacks (2.11.2). */
#include "api/api.h"

#include "api/lists.h"

#include "core/math.h"
#include "vertex/transform.h"

static il_mat4 *current_matrix(struct il_context *ctx)
{
    switch (ctx->s.transform.matrix_mode) {
    case GL_MODELVIEW: return il_top_modelview(ctx);
    case GL_PROJECTION: return il_top_projection(ctx);
    default: return il_top_texture(ctx);
    }
}

/* The current stack: its matrices, depth and capacity. */
static il_mat4 *current_stack(struct il_context *ctx, int **depth, int *max)
{
    switch (ctx->s.transform.matrix_mode) {
    case GL_MODELVIEW: *depth = &ctx->modelview_depth; *max = IL_MAX_MODELVIEW_DEPTH; return ctx->modelview;
    case GL_PROJECTION: *depth = &ctx->projection_depth; *max = IL_MAX_PROJECTION_DEPTH; return ctx->projection;
    default:
        *depth = &ctx->texture_depth[ctx->s.texture.active];
        *max = IL_MAX_TEXTURE_DEPTH;
        return ctx->texture[ctx->s.texture.active];
    }
}

static void matrix_changed(struct il_context *ctx)
{
    if (ctx->s.transform.matrix_mode == GL_MODELVIEW)
        ctx->new_state |= IL_NEW_MODELVIEW;
}

/* C = C M */
static void matrix_multiply(const il_mat4 *m)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    il_mat4 *c = current_matrix(ctx);
    mat4_mul(c, c, m);
    matrix_changed(ctx);
}

void il_glMatrixMode(GLenum mode)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE) {
        il_error(ctx, GL_INVALID_ENUM);
        return;
    }
    ctx->s.transform.matrix_mode = mode;
}

void il_glLoadIdentity(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    mat4_identity(current_matrix(ctx));
    matrix_changed(ctx);
}

void il_glLoadMatrixd(const GLdouble *m)
{
    IL_GET_CONTEXT();
    if (!m)
        return;
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    il_mat4 *c = current_matrix(ctx);
    for (int i = 0; i < 16; i++)
        c->m[i] = m[i];
    matrix_changed(ctx);
}

void il_glLoadMatrixf(const GLfloat *m)
{
    if (!m)
        return;
    GLdouble d[16];
    for (int i = 0; i < 16; i++)
        d[i] = m[i];
    call_glLoadMatrixd(d);
}

void il_glMultMatrixd(const GLdouble *m)
{
    if (!m)
        return;
    IL_GET_CONTEXT();
    il_mat4 t;
    for (int i = 0; i < 16; i++)
        t.m[i] = m[i];
    matrix_multiply(&t);
}

void il_glMultMatrixf(const GLfloat *m)
{
    if (!m)
        return;
    GLdouble d[16];
    for (int i = 0; i < 16; i++)
        d[i] = m[i];
    call_glMultMatrixd(d);
}

/* GL 1.3: the same, given row by row */
static void transposed(const GLdouble *m, GLdouble t[16])
{
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            t[c * 4 + r] = m[r * 4 + c];
}

void il_glLoadTransposeMatrixd(const GLdouble *m)
{
    GLdouble t[16];
    if (!m) return;
    transposed(m, t);
    call_glLoadMatrixd(t);
}

void il_glMultTransposeMatrixd(const GLdouble *m)
{
    GLdouble t[16];
    if (!m) return;
    transposed(m, t);
    call_glMultMatrixd(t);
}

void il_glLoadTransposeMatrixf(const GLfloat *m)
{
    GLdouble d[16], t[16];
    if (!m) return;
    for (int i = 0; i < 16; i++) d[i] = m[i];
    transposed(d, t);
    call_glLoadMatrixd(t);
}

void il_glMultTransposeMatrixf(const GLfloat *m)
{
    GLdouble d[16], t[16];
    if (!m) return;
    for (int i = 0; i < 16; i++) d[i] = m[i];
    transposed(d, t);
    call_glMultMatrixd(t);
}

void il_glLoadTransposeMatrixdARB(const GLdouble *m) { call_glLoadTransposeMatrixd(m); }
void il_glLoadTransposeMatrixfARB(const GLfloat *m) { call_glLoadTransposeMatrixf(m); }
void il_glMultTransposeMatrixdARB(const GLdouble *m) { call_glMultTransposeMatrixd(m); }
void il_glMultTransposeMatrixfARB(const GLfloat *m) { call_glMultTransposeMatrixf(m); }

void il_glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    IL_GET_CONTEXT();
    il_mat4 t;
    mat4_identity(&t);
    t.m[12] = x; t.m[13] = y; t.m[14] = z;
    matrix_multiply(&t);
}

void il_glTranslatef(GLfloat x, GLfloat y, GLfloat z) { call_glTranslated(x, y, z); }

void il_glScaled(GLdouble x, GLdouble y, GLdouble z)
{
    IL_GET_CONTEXT();
    il_mat4 t;
    mat4_identity(&t);
    t.m[0] = x; t.m[5] = y; t.m[10] = z;
    matrix_multiply(&t);
}

void il_glScalef(GLfloat x, GLfloat y, GLfloat z) { call_glScaled(x, y, z); }

/* 2.11.2: rotation by angle degrees about the unit vector of (x, y, z). A
 * zero axis leaves the matrix unchanged. */
void il_glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z)
{
    IL_GET_CONTEXT();
    double len = il_sqrt(x * x + y * y + z * z);
    il_mat4 r;
    mat4_identity(&r);
    if (len > 0.0 && len - len == 0.0) {
        x /= len; y /= len; z /= len;
        double s, c;
        il_sincos_deg(angle, &s, &c);
        double t = 1.0 - c;
        r.m[0] = x * x * t + c;     r.m[4] = x * y * t - z * s; r.m[8] = x * z * t + y * s;
        r.m[1] = y * x * t + z * s; r.m[5] = y * y * t + c;     r.m[9] = y * z * t - x * s;
        r.m[2] = x * z * t - y * s; r.m[6] = y * z * t + x * s; r.m[10] = z * z * t + c;
    }
    matrix_multiply(&r);
}

void il_glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z)
{
    call_glRotated(angle, x, y, z);
}

void il_glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (!(n > 0.0) || !(f > 0.0) || l == r || b == t || n == f) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    il_mat4 m = { { 0 } };
    m.m[0] = 2.0 * n / (r - l);
    m.m[5] = 2.0 * n / (t - b);
    m.m[8] = (r + l) / (r - l);
    m.m[9] = (t + b) / (t - b);
    m.m[10] = -(f + n) / (f - n);
    m.m[11] = -1.0;
    m.m[14] = -2.0 * f * n / (f - n);
    matrix_multiply(&m);
}

void il_glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    if (l == r || b == t || n == f) {
        il_error(ctx, GL_INVALID_VALUE);
        return;
    }
    il_mat4 m;
    mat4_identity(&m);
    m.m[0] = 2.0 / (r - l);
    m.m[5] = 2.0 / (t - b);
    m.m[10] = -2.0 / (f - n);
    m.m[12] = -(r + l) / (r - l);
    m.m[13] = -(t + b) / (t - b);
    m.m[14] = -(f + n) / (f - n);
    matrix_multiply(&m);
}

void il_glPushMatrix(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    int *depth, max;
    il_mat4 *stack = current_stack(ctx, &depth, &max);
    if (*depth >= max) {
        il_error(ctx, GL_STACK_OVERFLOW);
        return;
    }
    stack[*depth] = stack[*depth - 1];
    (*depth)++;
}

void il_glPopMatrix(void)
{
    IL_GET_CONTEXT();
    IL_OUTSIDE_BEGIN_END_VERTEX_STAGE();
    int *depth, max;
    current_stack(ctx, &depth, &max);
    if (*depth <= 1) {
        il_error(ctx, GL_STACK_UNDERFLOW);
        return;
    }
    (*depth)--;
    matrix_changed(ctx);
}
