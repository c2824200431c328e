/* Depth testing with overlapping geometry: two interpenetrating spheres cut
 * by a tilted plane (GL_LESS); the plane drawn again in another colour with
 * the same vertices and GL_LEQUAL (equal depths pass), limited by the scissor
 * test to a vertical band; a quad drawn with
 * glDepthMask(GL_FALSE) that a farther quad then overwrites; and a sphere
 * drawn with glDepthRange(0, 0.5), in front of geometry nearer to the eye. */
#include "harness.h"

static void plane_strip(float x0, float x1) {
  glBegin(GL_TRIANGLE_STRIP);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glVertex3f(x0, -0.4f, 0.5f);
  glVertex3f(x1, -0.4f, 0.5f);
  glVertex3f(x0, 0.8f, -0.4f);
  glVertex3f(x1, 0.8f, -0.4f);
  glEnd();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.3f, 1.0f, 1.0f, 0.0f};
  static const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  static const GLfloat red[4] = {0.9f, 0.2f, 0.2f, 1.0f};
  static const GLfloat green[4] = {0.2f, 0.8f, 0.3f, 1.0f};
  static const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const GLfloat yellow[4] = {0.9f, 0.8f, 0.1f, 1.0f};
  static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  harness_camera(6.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  quadric = harness_quadric();

  glPushMatrix();
  glTranslatef(0.0f, 0.6f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glPushMatrix();
  glTranslatef(-0.45f, 0.0f, 0.0f);
  gluSphere(quadric, 0.75, 32, 24);
  glPopMatrix();
  glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  glPushMatrix();
  glTranslatef(0.45f, 0.1f, 0.2f);
  gluSphere(quadric, 0.6, 32, 24);
  glPopMatrix();
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  plane_strip(-1.6f, 1.6f);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_SCISSOR_TEST);
  glScissor(40, 0, 50, HARNESS_HEIGHT);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, yellow);
  plane_strip(-1.6f, 1.6f);
  glDisable(GL_SCISSOR_TEST);
  glDepthFunc(GL_LESS);
  glPopMatrix();
  harness_check("spheres and plane");

  /* Bottom left: the near quad does not write depth, so the far one drawn
   * after it replaces it where they overlap. */
  glDisable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  glColor3f(0.9f, 0.5f, 0.1f);
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(-1.7f, -1.7f, 0.5f);
  glVertex3f(-0.5f, -1.7f, 0.5f);
  glVertex3f(-1.7f, -0.8f, 0.5f);
  glVertex3f(-0.5f, -0.8f, 0.5f);
  glEnd();
  glDepthMask(GL_TRUE);
  glColor3f(0.3f, 0.3f, 0.9f);
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(-1.3f, -1.5f, -0.5f);
  glVertex3f(-0.2f, -1.5f, -0.5f);
  glVertex3f(-1.3f, -0.6f, -0.5f);
  glVertex3f(-0.2f, -0.6f, -0.5f);
  glEnd();
  harness_check("depth mask");

  /* Bottom right: a sphere behind a quad, pulled in front by its depth range. */
  glColor3f(0.8f, 0.8f, 0.8f);
  glBegin(GL_TRIANGLE_STRIP);
  glVertex3f(0.4f, -1.7f, 0.6f);
  glVertex3f(1.7f, -1.7f, 0.6f);
  glVertex3f(0.4f, -0.6f, 0.6f);
  glVertex3f(1.7f, -0.6f, 0.6f);
  glEnd();
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  glDepthRange(0.0, 0.5);
  glPushMatrix();
  glTranslatef(1.05f, -1.15f, -0.3f);
  gluSphere(quadric, 0.5, 32, 24);
  glPopMatrix();
  glDepthRange(0.0, 1.0);
  harness_check("depth range");
  gluDeleteQuadric(quadric);
  return harness_end();
}
