/* Spot lights over a finely tessellated floor: three cones with different
 * cutoffs and exponents (0, 10, 60), one with attenuation, one whose direction
 * is set under a rotation, plus a 180 degree "spot" that must behave as a
 * point light. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat colours[4][4] = {{1.0f, 0.9f, 0.6f, 1.0f},
                                        {0.5f, 0.9f, 1.0f, 1.0f},
                                        {1.0f, 0.5f, 0.9f, 1.0f},
                                        {0.15f, 0.15f, 0.15f, 1.0f}};
  static const GLfloat positions[4][4] = {{-2.0f, 2.0f, 0.0f, 1.0f},
                                          {0.0f, 2.0f, 0.0f, 1.0f},
                                          {2.0f, 2.0f, 0.0f, 1.0f},
                                          {0.0f, 3.0f, 2.0f, 1.0f}};
  static const GLfloat down[3] = {0.0f, -1.0f, 0.0f};
  static const GLfloat cutoffs[4] = {30.0f, 20.0f, 40.0f, 180.0f};
  static const GLfloat exponents[4] = {0.0f, 10.0f, 60.0f, 0.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  harness_camera(8.0);
  glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
  for (i = 0; i < 4; ++i) {
    GLenum light = GL_LIGHT0 + (GLenum)i;
    glEnable(light);
    glLightfv(light, GL_AMBIENT, none);
    glLightfv(light, GL_DIFFUSE, colours[i]);
    glLightfv(light, GL_SPECULAR, colours[i]);
    glLightfv(light, GL_POSITION, positions[i]);
    glLightf(light, GL_SPOT_CUTOFF, cutoffs[i]);
    glLightf(light, GL_SPOT_EXPONENT, exponents[i]);
    if (i == 2) {
      /* Tilted towards +x by 20 degrees: the direction is transformed by the
       * modelview when set, like the position. */
      glPushMatrix();
      glRotatef(-20.0f, 0.0f, 0.0f, 1.0f);
      glLightfv(light, GL_SPOT_DIRECTION, down);
      glPopMatrix();
      glLightf(light, GL_LINEAR_ATTENUATION, 0.3f);
    } else {
      glLightfv(light, GL_SPOT_DIRECTION, down);
    }
  }
  harness_check("lights");

  harness_material(GL_FRONT, ambient, white, none, 0.0f);
  glPushMatrix();
  glTranslatef(0.0f, -0.5f, 0.0f);
  harness_floor(3.5f, 64);
  glPopMatrix();
  harness_check("floor");

  quadric = harness_quadric();
  harness_material(GL_FRONT, ambient, white, specular, 30.0f);
  glPushMatrix();
  glTranslatef(0.0f, -0.1f, 0.0f);
  gluSphere(quadric, 0.4, 32, 24);
  glPopMatrix();
  harness_check("sphere");
  gluDeleteQuadric(quadric);
  return harness_end();
}
