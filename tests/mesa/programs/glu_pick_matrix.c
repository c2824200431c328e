/* gluPickMatrix as a zoom: the projection of a lit scene (a sphere and a cylinder)
 * narrowed to a 60x40 region of the 256x256 viewport around (150, 110), so that
 * region fills the image. */
#include "harness.h"

int main(int argc, char **argv) {
  GLint viewport[4];
  const GLfloat light_position[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  const GLfloat red[4] = {0.8f, 0.2f, 0.2f, 1.0f}, grey[4] = {0.6f, 0.6f, 0.7f, 1.0f};
  const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f}, white[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glViewport(0, 0, HARNESS_WIDTH, HARNESS_HEIGHT);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(150.0, 110.0, 60.0, 40.0, viewport);
  gluPerspective(40.0, 1.0, 1.0, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  harness_check("pick matrix");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  quadric = harness_quadric();
  harness_material(GL_FRONT, ambient, red, white, 30.0f);
  glPushMatrix();
  glTranslatef(0.4f, -0.2f, 0.0f);
  gluSphere(quadric, 0.5, 32, 16);
  glPopMatrix();
  harness_material(GL_FRONT, ambient, grey, white, 10.0f);
  glPushMatrix();
  glTranslatef(-0.2f, -0.8f, -1.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(quadric, 0.3, 0.1, 1.5, 24, 4);
  glPopMatrix();
  gluDeleteQuadric(quadric);
  harness_check("scene");
  return harness_end();
}
