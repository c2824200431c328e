/* Directional lights: one fixed in eye space (its position is set under the
 * identity modelview) and one set under a rotated modelview, so the position
 * must be transformed by the matrix current when glLightfv is called, not when
 * drawing. Spheres on a floor, both lights specular. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat eye_light[4] = {0.3f, 0.4f, 1.0f, 0.0f};
  static const GLfloat world_light[4] = {1.0f, 1.0f, 0.0f, 0.0f};
  static const GLfloat warm[4] = {0.9f, 0.6f, 0.4f, 1.0f};
  static const GLfloat cool[4] = {0.3f, 0.5f, 0.9f, 1.0f};
  static const GLfloat dim[4] = {0.05f, 0.05f, 0.05f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat ivory[4] = {0.55f, 0.5f, 0.45f, 1.0f};
  static const GLfloat teal[4] = {0.1f, 0.6f, 0.6f, 1.0f};
  static const GLfloat specular[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  static const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);

  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, eye_light);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
  glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
  glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
  harness_camera(8.0);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glRotatef(-70.0f, 0.0f, 1.0f, 0.0f);
  glLightfv(GL_LIGHT1, GL_POSITION, world_light);
  glPopMatrix();
  glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
  glLightfv(GL_LIGHT1, GL_SPECULAR, cool);
  harness_check("lights");

  harness_material(GL_FRONT, ambient, ivory, none, 0.0f);
  glPushMatrix();
  glTranslatef(0.0f, -1.0f, 0.0f);
  harness_floor(3.0f, 12);
  glPopMatrix();
  harness_check("floor");

  quadric = harness_quadric();
  harness_material(GL_FRONT, ambient, teal, specular, 40.0f);
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-1.8f + 1.8f * (float)i, -0.3f, -0.6f * (float)i);
    gluSphere(quadric, 0.7, 36, 24);
    glPopMatrix();
  }
  harness_check("spheres");
  gluDeleteQuadric(quadric);
  return harness_end();
}
