/* Normals under glScale: GL_NORMALIZE with a non-uniform scale (an ellipsoid),
 * GL_RESCALE_NORMAL with a uniform scale, and GL_NORMALIZE with a uniform
 * scale, each in a different state of the other switch. The expected shading
 * is that of unit eye-space normals in all three. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat diffuse[4] = {0.3f, 0.6f, 0.8f, 1.0f};
  static const GLfloat specular[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_material(GL_FRONT, ambient, diffuse, specular, 30.0f);
  harness_camera(8.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("state");
  quadric = harness_quadric();

  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glTranslatef(-1.4f, 1.2f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(1.8f, 0.8f, 1.0f);
  gluSphere(quadric, 0.8, 36, 24);
  glPopMatrix();
  harness_check("GL_NORMALIZE, non-uniform scale");

  glDisable(GL_NORMALIZE);
  glEnable(GL_RESCALE_NORMAL);
  glPushMatrix();
  glTranslatef(1.5f, 1.2f, 0.0f);
  glScalef(0.35f, 0.35f, 0.35f);
  gluSphere(quadric, 2.5, 36, 24);
  glPopMatrix();
  harness_check("GL_RESCALE_NORMAL, uniform scale");

  /* Both on: GL_NORMALIZE decides. */
  glEnable(GL_NORMALIZE);
  glPushMatrix();
  glTranslatef(0.0f, -1.2f, 0.0f);
  glScalef(2.2f, 2.2f, 2.2f);
  gluSphere(quadric, 0.45, 36, 24);
  glPopMatrix();
  glDisable(GL_RESCALE_NORMAL);
  glDisable(GL_NORMALIZE);
  harness_check("GL_NORMALIZE, uniform scale");
  gluDeleteQuadric(quadric);
  return harness_end();
}
