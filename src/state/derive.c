/* derive.c: the lighting state precomputed for the vertex stage (2.11.3,
 * 2.14.1): the enabled lights' terms, each face's products of material and
 * light, the normal matrix. Setters set IL_NEW_LIGHTING or
 * IL_NEW_MODELVIEW; derive_update, called by validate_draw
 * (vertex/validate.h), rebuilds only what those name. */
#include "state/context.h"

#include "core/math.h"

static void unit3(const double in[3], double out[3])
{
    double len = il_sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
    if (len > 0.0) {
        out[0] = in[0] / len; out[1] = in[1] / len; out[2] = in[2] / len;
    } else {
        out[0] = out[1] = out[2] = 0.0;
    }
}

static void derive_light(const struct il_light *l, int local_viewer, struct il_light_terms *t)
{
    t->positional = l->position[3] != 0.0;
    for (int k = 0; k < 4; k++)
        t->position[k] = l->position[k];
    if (t->positional) {
        for (int k = 0; k < 3; k++)
            t->position[k] = l->position[k] / l->position[3];
        t->position[3] = 1.0;
        t->direction[0] = t->direction[1] = t->direction[2] = 0.0;
    } else {
        unit3(l->position, t->direction);
    }
    if (!t->positional && !local_viewer) { /* 2.14.1: h = VP + (0,0,1) */
        double h[3] = { t->direction[0], t->direction[1], t->direction[2] + 1.0 };
        unit3(h, t->half_infinite);
    } else {
        t->half_infinite[0] = t->half_infinite[1] = t->half_infinite[2] = 0.0;
    }
    t->spot = l->spot_cutoff != 180.0f;
    unit3(l->spot_direction, t->spot_direction);
    t->spot_exponent = l->spot_exponent;
    t->spot_cos_cutoff = t->spot ? il_cos_deg(l->spot_cutoff) : -1.0;
    for (int k = 0; k < 3; k++)
        t->attenuation[k] = l->attenuation[k];
    t->attenuated = t->positional &&
        (l->attenuation[0] != 1.0f || l->attenuation[1] != 0.0f || l->attenuation[2] != 0.0f);
}

void derive_face_terms(const struct il_lighting_group *lg, const struct il_derived *d,
                       const struct il_material *m, struct il_face_terms *f)
{
    for (int k = 0; k < 3; k++)
        f->scene[k] = (double)m->emission[k] + (double)m->ambient[k] * (double)lg->model_ambient[k];
    f->scene[3] = m->diffuse[3];
    for (unsigned j = 0; j < d->nlights; j++) {
        const struct il_light *l = &lg->light[d->light_index[j]];
        for (int k = 0; k < 3; k++) {
            f->ambient[j][k] = (double)m->ambient[k] * (double)l->ambient[k];
            f->diffuse[j][k] = (double)m->diffuse[k] * (double)l->diffuse[k];
            f->specular[j][k] = (double)m->specular[k] * (double)l->specular[k];
        }
    }
    f->shininess = m->shininess;
}

void derive_update(struct il_context *ctx)
{
    struct il_derived *d = &ctx->derived;
    if (ctx->new_state & IL_NEW_MODELVIEW) {
        mat3_inverse_of_upper(il_top_modelview(ctx)->m, d->normal_matrix);
        const double *q = d->normal_matrix; /* 2.11.3: third row of M^-1 */
        double len = il_sqrt(q[6] * q[6] + q[7] * q[7] + q[8] * q[8]);
        d->rescale = len > 0.0 ? 1.0 / len : 0.0;
    }
    if (ctx->new_state & IL_NEW_LIGHTING) {
        const struct il_lighting_group *lg = &ctx->s.lighting;
        d->nlights = 0;
        for (int i = 0; i < IL_MAX_LIGHTS; i++)
            if (lg->light[i].enabled)
                d->light_index[d->nlights++] = (unsigned char)i;
        d->local_viewer = lg->local_viewer != GL_FALSE;
        d->two_side = lg->two_side != GL_FALSE;
        d->separate_specular = lg->color_control == GL_SEPARATE_SPECULAR_COLOR;
        for (unsigned j = 0; j < d->nlights; j++)
            derive_light(&lg->light[d->light_index[j]], d->local_viewer, &d->light[j]);
        derive_face_terms(lg, d, &lg->material[IL_FRONT], &d->face[IL_FRONT]);
        derive_face_terms(lg, d, &lg->material[IL_BACK], &d->face[IL_BACK]);
    }
    ctx->new_state &= ~(unsigned)(IL_NEW_LIGHTING | IL_NEW_MODELVIEW);
}
