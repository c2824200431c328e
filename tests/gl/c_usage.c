/* The headers and library used from C (C89 style): a typical OSMesa program. The
 * result is checked by CUsage.OSMesaProgram in conformance_test.cpp. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdlib.h>

#if !defined(__gl_h_) || !defined(GLU_H) || !defined(OSMESA_H)
#error "the include guards programs test for are missing"
#endif

/* Returns 0 on success, or the line of the first failed check. */
int softlight_gl_c_usage(void) {
  enum { kSize = 32 };
  OSMesaContext ctx;
  GLubyte* buffer;
  GLUquadricObj* quadric;
  GLfloat light_position[4] = {0.0f, 0.0f, 1.0f, 0.0f};
  GLint value = 0;
  const GLubyte* centre;
  int result = 0;

  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx) return __LINE__;
  buffer = (GLubyte*)calloc(kSize * kSize, 4);
  if (!buffer) return __LINE__;
  if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, kSize, kSize)) result = __LINE__;
  OSMesaGetIntegerv(OSMESA_WIDTH, &value);
  if (!result && value != kSize) result = __LINE__;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  quadric = gluNewQuadric();
  gluQuadricNormals(quadric, GLU_SMOOTH);
  gluSphere(quadric, 1.0, 16, 16);
  gluDeleteQuadric(quadric);
  glFinish();
  if (!result && glGetError() != GL_NO_ERROR) result = __LINE__;

  /* The sphere covers the centre, lit; the corner is background. */
  centre = buffer + 4 * (kSize / 2 * kSize + kSize / 2);
  if (!result && centre[0] < 150) result = __LINE__;
  if (!result && buffer[0] != 0) result = __LINE__;
  if (!result && OSMesaGetProcAddress("glBegin") != (OSMESAproc)glBegin) result = __LINE__;

  OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  free(buffer);
  return result;
}
