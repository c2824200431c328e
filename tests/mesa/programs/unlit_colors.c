/* Lighting disabled: vertex colours as they are, smoothly interpolated,
 * through each glColor form (3/4 components; unsigned byte, float, double),
 * with alpha varying too (blending is off, so alpha is stored as computed);
 * glVertex2f, glVertex2i and homogeneous glVertex4f (w other than 1). */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLubyte ub[3][4] = {{255, 0, 0, 255}, {0, 255, 0, 128}, {0, 0, 255, 0}};
  static const GLdouble dv[3] = {0.25, 0.75, 0.5};
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  harness_check("state");

  glBegin(GL_TRIANGLES);
  glColor4ubv(ub[0]);
  glVertex2f(10.3f, 140.7f);
  glColor4ubv(ub[1]);
  glVertex2f(120.6f, 150.2f);
  glColor4ubv(ub[2]);
  glVertex2f(50.1f, 248.9f);

  glColor3ub(200, 200, 40);
  glVertex2i(135, 135);
  glColor3f(0.1f, 0.9f, 0.9f);
  glVertex2i(250, 140);
  glColor3d(0.9, 0.1, 0.6);
  glVertex2i(200, 250);

  glColor4f(1.0f, 1.0f, 1.0f, 0.2f);
  glVertex2f(8.5f, 8.5f);
  glColor4d(0.2, 0.4, 0.6, 0.9);
  glVertex2f(125.25f, 20.75f);
  glColor3dv(dv);
  glVertex2f(60.0f, 125.0f);
  glEnd();

  /* A quad strip in homogeneous coordinates: each vertex scaled by its w. */
  glBegin(GL_TRIANGLE_STRIP);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex4f(2.0f * 140.0f, 2.0f * 10.0f, 0.0f, 2.0f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex4f(0.5f * 250.0f, 0.5f * 20.0f, 0.0f, 0.5f);
  glColor3f(0.5f, 1.0f, 0.0f);
  glVertex4f(1.5f * 150.0f, 1.5f * 120.0f, 0.0f, 1.5f);
  glColor3f(1.0f, 0.0f, 0.5f);
  glVertex4f(240.0f, 110.0f, 0.0f, 1.0f);
  glEnd();
  harness_check("triangles");
  return harness_end();
}
