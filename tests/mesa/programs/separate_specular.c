/* GL_LIGHT_MODEL_COLOR_CONTROL: spheres with strong coloured highlights drawn
 * with GL_SINGLE_COLOR (top half) and GL_SEPARATE_SPECULAR_COLOR (bottom
 * half). Without texturing both must give the same picture: the specular sum
 * is added after the primary colour is clamped, and each part is nonnegative,
 * so clamp(clamp(p) + clamp(s)) equals clamp(p + s). */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  static const GLfloat light_colour[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.1f, 0.1f, 1.0f};
  static const GLfloat diffuse[3][4] = {
      {1.0f, 0.4f, 0.2f, 1.0f}, {0.2f, 0.5f, 1.0f, 1.0f}, {0.3f, 0.3f, 0.3f, 1.0f}};
  static const GLfloat specular[3][4] = {
      {0.3f, 0.6f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.2f, 1.0f}, {0.9f, 0.9f, 0.9f, 1.0f}};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), half, i;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light_colour);
  glLightfv(GL_LIGHT0, GL_SPECULAR, light_colour);
  harness_camera(9.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("state");

  quadric = harness_quadric();
  for (half = 0; half < 2; ++half) {
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  half == 0 ? GL_SINGLE_COLOR : GL_SEPARATE_SPECULAR_COLOR);
    for (i = 0; i < 3; ++i) {
      harness_material(GL_FRONT, ambient, diffuse[i], specular[i], 15.0f + 30.0f * (float)i);
      glPushMatrix();
      glTranslatef(-2.2f + 2.2f * (float)i, half == 0 ? 1.1f : -1.1f, 0.0f);
      gluSphere(quadric, 0.9, 32, 24);
      glPopMatrix();
    }
    harness_check(half == 0 ? "single colour" : "separate specular");
  }
  gluDeleteQuadric(quadric);
  return harness_end();
}
