/* oracle.h: an independent double-precision evaluation of OpenGL 2.1,
 * section 2.14.1 (lighting) and 2.11.3 (normal transformation).
 *
 * Written apart from the library: its own matrices, its own inverse
 * (Gauss-Jordan), libm's pow and cos. It knows nothing of ilumina's
 * structures; the test describes a scene to it in eye space. */
#ifndef IL_TEST_ORACLE_H
#define IL_TEST_ORACLE_H

typedef struct { double a[4][4]; } omat; /* a[row][col] */

void omat_identity(omat *m);
void omat_mul(omat *out, const omat *a, const omat *b);
void omat_translate(omat *m, double x, double y, double z);
void omat_scale(omat *m, double x, double y, double z);
void omat_rotate(omat *m, double deg, double x, double y, double z);
void omat_from_gl(omat *m, const float gl[16]); /* column-major */
void omat_apply(const omat *m, const double in[4], double out[4]);

struct olight {
    int enabled;
    double ambient[4], diffuse[4], specular[4];
    double position[4];       /* eye space, as stored */
    double spot_direction[3]; /* eye space */
    double spot_exponent, spot_cutoff;
    double k0, k1, k2;
};

struct omaterial {
    double ambient[4], diffuse[4], specular[4], emission[4], shininess;
};

struct oscene {
    struct olight light[8];
    struct omaterial material[2];
    double model_ambient[4];
    int local_viewer, separate_specular;
};

/* Eye-space light position and spot direction from object space and the
 * modelview in force when glLight was called. */
void oracle_light_to_eye(const omat *mv, const double pos_obj[4], const double dir_obj[3],
                         double pos_eye[4], double dir_eye[3]);

/* The eye-space normal of 2.11.3. */
void oracle_normal(const omat *mv, const double n[3], int rescale, int normalize, double out[3]);

/* Lit colour of one vertex for a face (0 front, 1 back: -n and the back
 * material), clamped to [0,1]. v is the eye-space point (w divided out). */
void oracle_light(const struct oscene *s, const double v[3], const double n[3], int face,
                  double primary[4], double secondary[4]);

/* Distances to the discontinuities of the equations (n.VP = 0, the cone
 * edge), so a test can avoid cases whose answer is not robust. */
double oracle_margin(const struct oscene *s, const double v[3], const double n[3], int face);

#endif
