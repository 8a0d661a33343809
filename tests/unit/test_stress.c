/* test_stress.c: random call sequences over the texturing, pixel, array
 * and primitive entry points (and lighting, feedback, selection,
 * evaluators, display lists, the matrix and attribute stacks, clipping,
 * the per-fragment state and the queries), with arguments drawn from
 * interesting values
 * (bad enums, zero, negative and huge sizes, NaN and infinities, NULL,
 * mismatched formats, odd pixel-store modes, display lists compiling and
 * replaying them, non-convex polygons across the clip planes). Nothing may
 * crash or trip the sanitizers (the ASan+UBSan tree runs it too). The
 * client buffers are large enough for every size drawn here, so every read
 * the library makes is of the caller's memory. Seeded: the same calls every
 * run. A first step toward issue 8's fuzzer.
 *
 * After every call the shadow model (tests/common/shadow.h, linked with
 * the setters it models wrapped) checks that the error flag holds a GL
 * error and that the modelled state is what the last valid setter set,
 * and aborts if not: so the test fails on a wrong answer, not only on a
 * crash. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include "../common/shadow.h"
static uint64_t s = 88172645463325252ull;
static uint32_t rnd(void) { s ^= s << 13; s ^= s >> 7; s ^= s << 17; return (uint32_t)s; }
static const GLenum enums[] = { GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_PROXY_TEXTURE_2D, GL_PROXY_TEXTURE_1D, GL_PROXY_TEXTURE_3D,
 GL_PROXY_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
 GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT24, GL_COLOR_INDEX, GL_BGRA, GL_BGR, GL_RED, GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
 GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8_REV, GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_BYTE_3_3_2, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,
 GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R, GL_CLAMP, GL_REPEAT, GL_CLAMP_TO_BORDER,
 GL_MIRRORED_REPEAT, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_GENERATE_MIPMAP, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE,
 GL_TEXTURE_LOD_BIAS, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD,
 GL_COMBINE_RGB, GL_DOT3_RGBA, GL_SRC0_RGB, GL_TEXTURE1, GL_TEXTURE0, GL_TEXTURE5, GL_S, GL_T, GL_R, GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_OBJECT_PLANE,
 GL_EYE_PLANE, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_R, GL_TEXTURE_FILTER_CONTROL, 0, 12345, GL_TEXTURE_WIDTH, GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_DEPTH_SIZE,
 GL_POINTS, GL_TRIANGLES, GL_QUADS, GL_POLYGON, GL_LINES, GL_FOG_COORD_SRC, GL_FOG_COORD, GL_POINT_DISTANCE_ATTENUATION, GL_POINT_SIZE_MIN,
 GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_SPOT_CUTOFF, GL_SPOT_EXPONENT, GL_LINEAR_ATTENUATION,
 GL_POSITION, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_CW, GL_CCW, GL_FLAT, GL_SMOOTH, GL_LESS, GL_EQUAL, GL_ALWAYS, GL_GEQUAL, GL_MODELVIEW,
 GL_PROJECTION, GL_TEXTURE, GL_LIGHTING, GL_LIGHT1, GL_CULL_FACE, GL_DEPTH_TEST, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_ALPHA_TEST, GL_DITHER,
 GL_STENCIL_TEST, GL_CLIP_PLANE2 };
static GLenum E(void) { return enums[rnd() % (sizeof enums / sizeof enums[0])]; }
static int I(void) { static const int v[] = { 0, 1, 2, 3, 4, 5, 8, 16, 33, 64, -1, -5, 100000, 0x7fffffff, 6, 7 }; return v[rnd() % 16]; }
static int S(void) { static const int v[] = { 0, 1, 2, 4, 8, 16, 32, 3, 5, -1, 6, 10, 18, 34, 64, 66 }; return v[rnd() % 16]; }
static float F(void) { static const float v[] = { 0, 1, -1, 0.5f, 2, 1000, -1000, 1e30f, -1e30f, 0.25f, 128, 3 }; float x = v[rnd() % 12]; if (rnd() % 17 == 0) x = 0.0f / 0.0f; return x; }
static unsigned char *big;
static void *P(void) { return rnd() % 8 == 0 ? NULL : big; }
int main(int argc, char **argv) {
  long iters = argc > 1 ? atol(argv[1]) : 40000; s += argc > 2 ? (uint64_t)atol(argv[2]) : 0;
  big = malloc(1 << 24); for (int i = 0; i < (1 << 24); i++) big[i] = (unsigned char)rnd();
  static unsigned char fb[64*64*4];
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
  OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 64, 64);
  GLuint names[4]; glGenTextures(4, names);
  for (long it = 0; it < iters; it++) {
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rnd() % 4 ? 0 : (int)(rnd() % 70));
    glPixelStorei(GL_UNPACK_SKIP_ROWS, (int)(rnd() % 3)); glPixelStorei(GL_UNPACK_SKIP_PIXELS, (int)(rnd() % 3));
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, rnd() % 4 ? 0 : (int)(rnd() % 70)); glPixelStorei(GL_UNPACK_SKIP_IMAGES, (int)(rnd() % 2));
    glPixelStorei(GL_PACK_ROW_LENGTH, rnd() % 4 ? 0 : (int)(rnd() % 70));
    float fv[4] = { F(), F(), F(), F() }; int iv[4] = { I(), I(), I(), I() };
    switch (rnd() % 43) {
    case 0: glTexImage2D(E(), S() % 8, (GLint)E(), S(), S(), rnd() % 3, E(), E(), P()); break;
    case 1: glTexImage1D(E(), S() % 8, (GLint)E(), S(), rnd() % 3, E(), E(), P()); break;
    case 2: glTexImage3D(E(), S() % 8, (GLint)E(), S() % 18, S() % 18, S() % 18, rnd() % 3, E(), E(), P()); break;
    case 3: glTexSubImage2D(E(), S() % 8, I() % 70 - 2, I() % 70 - 2, S(), S(), E(), E(), P()); break;
    case 4: glTexSubImage3D(E(), S() % 8, I() % 20, I() % 20, I() % 20, S() % 18, S() % 18, S() % 18, E(), E(), P()); break;
    case 5: glCopyTexImage2D(E(), S() % 8, E(), I() % 80 - 8, I() % 80 - 8, S(), S(), rnd() % 2); break;
    case 6: glCopyTexSubImage2D(E(), S() % 8, I() % 40, I() % 40, I() % 80 - 8, I() % 80 - 8, S(), S()); break;
    case 7: glTexParameteri(E(), E(), rnd() % 2 ? (GLint)E() : I()); break;
    case 8: glTexParameterfv(E(), E(), fv); break;
    case 9: glBindTexture(E(), rnd() % 2 ? names[rnd() % 4] : rnd() % 10); break;
    case 10: glEnable(E()); break;
    case 11: glDisable(E()); break;
    case 12: glTexEnvi(E(), E(), rnd() % 2 ? (GLint)E() : I()); break;
    case 13: glTexGenfv(E(), E(), fv); break;
    case 14: glActiveTexture(E()); break;
    case 15: { glBegin(E()); for (int k = 0; k < (int)(rnd() % 12); k++) { glMultiTexCoord4fv(E(), fv); glTexCoord4f(F(), F(), F(), F()); glFogCoordf(F()); glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, F()); glVertex3f(F() * 0.01f, F() * 0.01f, F() * 0.01f); } glEnd(); break; }
    case 16: glGetTexImage(E(), S() % 8, E(), E(), P()); break;
    case 17: { GLint v[4]; glGetTexLevelParameteriv(E(), S() % 14, E(), v); glGetTexParameteriv(E(), E(), v); break; }
    case 18: glDeleteTextures(1, &names[rnd() % 4]); glGenTextures(1, &names[rnd() % 4]); break;
    case 19: glDrawPixels(S(), S(), E(), E(), P()); break;
    case 20: glReadPixels(I() % 70 - 4, I() % 70 - 4, S(), S(), E(), E(), P()); break;
    case 21: glPointParameterfv(E(), fv); glPointSize(F()); break;
    case 22: { GLuint l = glGenLists(1); glNewList(l, rnd() % 2 ? GL_COMPILE : GL_COMPILE_AND_EXECUTE); glTexImage2D(E(), S() % 8, (GLint)E(), S(), S(), 0, E(), E(), P()); glBindTexture(E(), names[rnd() % 4]); glTexSubImage2D(E(), 0, 0, 0, S(), S(), E(), E(), P()); glEndList(); glCallList(l); glDeleteLists(l, 1); break; }
    case 23: { static const GLbitfield bits[] = { GL_ALL_ATTRIB_BITS, GL_LIGHTING_BIT, GL_ENABLE_BIT, GL_POLYGON_BIT, GL_LINE_BIT, GL_COLOR_BUFFER_BIT };
               for (int k = (int)(rnd() % 20); k > 0; k--) { glPushAttrib(bits[rnd() % 6]); glLineWidth(F()); glCullFace(E()); glEnable(E()); }
               for (int k = (int)(rnd() % 20); k > 0; k--) glPopAttrib();
               break; }
    case 24: { static float v[300]; for (int k = 0; k < 300; k++) v[k] = F() * 0.01f; static GLuint ix[64]; for (int k = 0; k < 64; k++) ix[k] = rnd() % 100;
               glVertexPointer(3, GL_FLOAT, 0, v); glTexCoordPointer(2, GL_FLOAT, 0, v); glEnableClientState(GL_VERTEX_ARRAY); glEnableClientState(GL_TEXTURE_COORD_ARRAY);
               glDrawElements(E(), (int)(rnd() % 64), GL_UNSIGNED_INT, ix); glDrawArrays(E(), 0, (int)(rnd() % 100)); break; }
    case 25: glRasterPos3f(F() * 0.01f, F() * 0.01f, 0); glBitmap(S(), S(), 0, 0, 1, 1, P()); break;
    case 26: glTexEnvfv(E(), E(), fv); glTexGeniv(E(), E(), iv); break;
    case 27: glClientActiveTexture(E()); glMatrixMode(GL_TEXTURE); glRotatef(F(), 1, 0, 0); glMatrixMode(GL_MODELVIEW); break;
    case 28: glFogi(GL_FOG_COORD_SRC, (GLint)E()); glFogCoordPointer(E(), 0, P()); break;
    case 29: glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); break;
    case 30: glLightfv(GL_LIGHT0 + rnd() % 9, E(), fv); glEnable(GL_LIGHTING); glEnable(GL_LIGHT0 + rnd() % 8); break;
    case 31: glMaterialfv(E(), E(), fv); glColorMaterial(E(), E()); glLightModelfv(E(), fv); break;
    case 32: { static GLfloat fbuf[64]; glFeedbackBuffer((GLsizei)(rnd() % 64), E(), fbuf); glRenderMode(rnd() % 2 ? GL_FEEDBACK : GL_RENDER); break; }
    case 33: { static GLuint sbuf[32]; glSelectBuffer((GLsizei)(rnd() % 32), sbuf); glRenderMode(rnd() % 2 ? GL_SELECT : GL_RENDER); glPushName(rnd() % 5); glLoadName(rnd() % 5); break; }
    case 34: { static GLfloat pts[64 * 4]; for (int k = 0; k < 256; k++) pts[k] = F() * 0.01f;
               glMap1f(E(), F(), F(), (GLint)(rnd() % 6), (GLint)(rnd() % 40), pts); glMapGrid1f((GLint)(rnd() % 20), F(), F());
               glEnable(GL_MAP1_VERTEX_3); glEvalMesh1(E(), I() % 10, I() % 10); break; }
    case 35: { static GLfloat pts[16 * 16 * 4]; for (int k = 0; k < 1024; k++) pts[k] = F() * 0.01f;
               glMap2f(E(), F(), F(), 4, (GLint)(rnd() % 5), F(), F(), 16, (GLint)(rnd() % 5), pts); glMapGrid2f((GLint)(rnd() % 9), 0, 1, (GLint)(rnd() % 9), 0, 1);
               glEnable(GL_MAP2_VERTEX_3); glEnable(GL_AUTO_NORMAL); glEvalMesh2(E(), 0, I() % 9, 0, I() % 9); break; }
    case 36: { static const GLuint ln[16] = { 1, 2, 3, 200, 4, 5, 6, 7, 0, 9, 1, 2, 3, 4, 5, 6 }; /* 64 bytes: 16 names of any type */
               GLuint l = glGenLists(3); glNewList(l + rnd() % 3, GL_COMPILE); glCallList(l); glColor3f(F(), F(), F()); glLineWidth(F()); glEnable(E()); glEndList();
               glListBase((GLuint)(rnd() % 4)); glCallLists((GLsizei)(rnd() % 16), E(), ln); glDeleteLists(l, 3); break; }
    case 37: for (int k = 0; k < (int)(rnd() % 40); k++) glPushMatrix(); for (int k = 0; k < (int)(rnd() % 40); k++) glPopMatrix();
             glPushAttrib(GL_ALL_ATTRIB_BITS); glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); glPopClientAttrib(); glPopAttrib(); break;
    case 38: { GLdouble pl[4] = { F(), F(), F(), F() }; glClipPlane(E(), pl); glEnable(GL_CLIP_PLANE0 + rnd() % 8);
               glPolygonMode(E(), E()); glPolygonStipple(P()); glLineStipple(I(), (GLushort)rnd()); glLineWidth(F()); break; }
    case 39: glAccum(E(), F()); glStencilFunc(E(), I(), (GLuint)rnd()); glStencilOp(E(), E(), E()); glBlendFunc(E(), E()); glAlphaFunc(E(), F()); break;
    case 40: glLoadIdentity(); glFrustum(F(), F(), F(), F(), F(), F()); glOrtho(F(), F(), F(), F(), F(), F()); glScalef(F(), F(), F());
             glViewport(I() % 100, I() % 100, I(), I()); glDepthRange(F(), F()); glScissor(I(), I(), I(), I()); break;
    case 41: { GLfloat out[16]; glGetFloatv(E(), out); glGetLightfv(E(), E(), out); glGetMaterialfv(E(), E(), out);
               glGetTexEnvfv(E(), E(), out); glGetTexGenfv(E(), E(), out); glIsEnabled(E()); glGetString(E()); break; }
    case 42: glDepthFunc(E()); glCullFace(E()); glFrontFace(E()); glShadeModel(E()); glMatrixMode(E()); glDepthMask((GLboolean)(rnd() % 3));
             glClearColor(F(), F(), F(), F()); glLightf(GL_LIGHT0 + rnd() % 9, rnd() % 2 ? E() : GL_SPOT_CUTOFF + rnd() % 5, F()); glMaterialf(E(), E(), F()); glLineWidth(F());
             glPointSize(F()); glAlphaFunc(E(), F()); glStencilFunc(E(), I(), (GLuint)rnd()); glEnable(E()); break;
    }
    shadow_after_call("the iteration's last call");
  }
  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(c); free(big);
  printf("test_stress: %ld random iterations, no crash, %ld calls checked against the shadow model\n", iters, shadow_checked()); return 0;
}
