/* Normals that are not unit length in eye space, with GL_NORMALIZE and
 * GL_RESCALE_NORMAL both off: GL uses the transformed normal as it is (GL 2.1,
 * section 2.11.3), so a sphere scaled by 0.8 has normals of length 1.25 and
 * is lit brighter with a larger highlight, one scaled by 1.6 dimmer; and a plane
 * whose glNormal has length 0.6 is lit at 0.6 of the diffuse term. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-0.5f, 0.8f, 2.0f, 0.0f};
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat diffuse[4] = {0.4f, 0.35f, 0.3f, 1.0f};
  static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_material(GL_FRONT, ambient, diffuse, specular, 20.0f);
  harness_camera(8.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("state");
  quadric = harness_quadric();

  glPushMatrix();
  glTranslatef(-1.3f, 1.1f, 0.0f);
  glScalef(0.8f, 0.8f, 0.8f);
  gluSphere(quadric, 1.25, 36, 24);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.3f, 1.1f, 0.0f);
  glScalef(1.6f, 1.6f, 1.6f);
  gluSphere(quadric, 0.6, 36, 24);
  glPopMatrix();
  harness_check("scaled spheres");

  glNormal3f(0.0f, 0.0f, 0.6f);
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(-2.0f, -2.2f, 0.0f);
  glVertex3f(2.0f, -2.2f, 0.0f);
  glVertex3f(-2.0f, -0.6f, 0.0f);
  glVertex3f(2.0f, -0.6f, 0.0f);
  glEnd();
  harness_check("short normal");
  gluDeleteQuadric(quadric);
  return harness_end();
}
