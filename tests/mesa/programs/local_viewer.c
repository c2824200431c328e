/* GL_LIGHT_MODEL_LOCAL_VIEWER: the same row of shiny spheres under a wide
 * field of view, drawn with an infinite viewer (top half of the image) and a
 * local one (bottom half). With a local viewer the highlights follow the
 * direction to the eye, so they move towards the image centre. */
#include "harness.h"

static void draw_row(GLUquadric *quadric, GLboolean local) {
  static const GLfloat light_position[4] = {0.0f, 1.0f, 2.0f, 0.0f};
  int i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, 2.0, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local);
  gluLookAt(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  for (i = 0; i < 5; ++i) {
    glPushMatrix();
    glTranslatef(-2.6f + 1.3f * (float)i, 0.0f, 0.0f);
    gluSphere(quadric, 0.55, 40, 30);
    glPopMatrix();
  }
}

int main(int argc, char **argv) {
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat diffuse[4] = {0.5f, 0.2f, 0.1f, 1.0f};
  static const GLfloat specular[4] = {1.0f, 1.0f, 0.9f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_material(GL_FRONT, ambient, diffuse, specular, 60.0f);
  harness_check("state");

  quadric = harness_quadric();
  glViewport(0, HARNESS_HEIGHT / 2, HARNESS_WIDTH, HARNESS_HEIGHT / 2);
  draw_row(quadric, GL_FALSE);
  harness_check("infinite viewer");
  glViewport(0, 0, HARNESS_WIDTH, HARNESS_HEIGHT / 2);
  draw_row(quadric, GL_TRUE);
  harness_check("local viewer");
  gluDeleteQuadric(quadric);
  return harness_end();
}
