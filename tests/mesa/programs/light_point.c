/* Point lights with each attenuation term: a constant-only light, a linear one
 * and a quadratic one, over a finely tessellated floor (the falloff is sampled
 * per vertex) and spheres at different distances from them. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat positions[3][4] = {
      {-2.0f, 0.6f, 0.0f, 1.0f}, {0.0f, 0.6f, -0.5f, 1.0f}, {2.0f, 0.6f, 0.5f, 1.0f}};
  static const GLfloat colours[3][4] = {
      {1.0f, 0.3f, 0.3f, 1.0f}, {0.3f, 1.0f, 0.3f, 1.0f}, {0.4f, 0.4f, 1.0f, 1.0f}};
  /* (constant, linear, quadratic) per light */
  static const GLfloat attenuation[3][3] = {
      {2.0f, 0.0f, 0.0f}, {0.2f, 1.2f, 0.0f}, {0.3f, 0.0f, 1.5f}};
  static const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat specular[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  harness_camera(8.0);
  glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
  for (i = 0; i < 3; ++i) {
    GLenum light = GL_LIGHT0 + (GLenum)i;
    glEnable(light);
    glLightfv(light, GL_POSITION, positions[i]);
    glLightfv(light, GL_AMBIENT, none);
    glLightfv(light, GL_DIFFUSE, colours[i]);
    glLightfv(light, GL_SPECULAR, colours[i]);
    glLightf(light, GL_CONSTANT_ATTENUATION, attenuation[i][0]);
    glLightf(light, GL_LINEAR_ATTENUATION, attenuation[i][1]);
    glLightf(light, GL_QUADRATIC_ATTENUATION, attenuation[i][2]);
  }
  harness_check("lights");

  harness_material(GL_FRONT, ambient, white, none, 0.0f);
  glPushMatrix();
  glTranslatef(0.0f, -0.5f, 0.0f);
  harness_floor(3.5f, 48);
  glPopMatrix();
  harness_check("floor");

  quadric = harness_quadric();
  harness_material(GL_FRONT, ambient, white, specular, 25.0f);
  for (i = 0; i < 4; ++i) {
    glPushMatrix();
    glTranslatef(-1.8f + 1.2f * (float)i, 0.0f, -1.6f);
    gluSphere(quadric, 0.45, 28, 20);
    glPopMatrix();
  }
  harness_check("spheres");
  gluDeleteQuadric(quadric);
  return harness_end();
}
