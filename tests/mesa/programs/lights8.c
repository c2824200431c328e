/* All eight lights at once: three directional, three attenuated point lights
 * and two spots, each a different colour, over a floor and three spheres.
 * Exercises GL_MAX_LIGHTS and that every light keeps its own state. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat positions[8][4] = {
      {1.0f, 0.2f, 0.3f, 0.0f},  {-1.0f, 0.3f, 0.2f, 0.0f}, {0.0f, 1.0f, -0.5f, 0.0f},
      {-1.5f, 0.8f, 1.0f, 1.0f}, {1.5f, 0.8f, 1.0f, 1.0f},  {0.0f, 0.5f, -1.5f, 1.0f},
      {-1.0f, 2.5f, 0.0f, 1.0f}, {1.0f, 2.5f, 0.0f, 1.0f}};
  static const GLfloat colours[8][4] = {
      {0.35f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.3f, 0.0f, 1.0f},  {0.0f, 0.0f, 0.35f, 1.0f},
      {0.6f, 0.5f, 0.1f, 1.0f},  {0.1f, 0.5f, 0.6f, 1.0f},  {0.5f, 0.1f, 0.6f, 1.0f},
      {0.7f, 0.7f, 0.7f, 1.0f},  {0.9f, 0.4f, 0.2f, 1.0f}};
  static const GLfloat spot_directions[2][3] = {{0.3f, -1.0f, 0.0f}, {-0.3f, -1.0f, 0.2f}};
  static const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat white[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  static const GLfloat specular[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  GLUquadric *quadric;
  GLint max_lights = 0;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
  if (max_lights < 8) {
    fprintf(stderr, "GL_MAX_LIGHTS is %d, not at least 8\n", (int)max_lights);
    return 1;
  }
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  harness_camera(8.0);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  for (i = 0; i < 8; ++i) {
    GLenum light = GL_LIGHT0 + (GLenum)i;
    glEnable(light);
    glLightfv(light, GL_POSITION, positions[i]);
    glLightfv(light, GL_AMBIENT, none);
    glLightfv(light, GL_DIFFUSE, colours[i]);
    glLightfv(light, GL_SPECULAR, colours[i]);
    if (i >= 3) glLightf(light, GL_QUADRATIC_ATTENUATION, 0.15f);
    if (i >= 6) {
      glLightfv(light, GL_SPOT_DIRECTION, spot_directions[i - 6]);
      glLightf(light, GL_SPOT_CUTOFF, 35.0f);
      glLightf(light, GL_SPOT_EXPONENT, 4.0f);
    }
  }
  harness_check("lights");

  harness_material(GL_FRONT, ambient, white, none, 0.0f);
  glPushMatrix();
  glTranslatef(0.0f, -0.8f, 0.0f);
  harness_floor(3.0f, 40);
  glPopMatrix();
  quadric = harness_quadric();
  harness_material(GL_FRONT, ambient, white, specular, 35.0f);
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-1.6f + 1.6f * (float)i, -0.2f, 0.3f * (float)(i - 1));
    gluSphere(quadric, 0.6, 32, 24);
    glPopMatrix();
  }
  harness_check("geometry");
  gluDeleteQuadric(quadric);
  return harness_end();
}
