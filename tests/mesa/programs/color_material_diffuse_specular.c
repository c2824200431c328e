/* glColorMaterial with GL_DIFFUSE (top row) and GL_SPECULAR (bottom row). The
 * untracked terms come from glMaterial. The last sphere is drawn with colour
 * material disabled: it keeps the last tracked specular and ignores glColor.
 * Every sphere's glColor differs from the colour current before it, because
 * Mesa applies the current colour to the material only when glColor changes
 * it, not when GL_COLOR_MATERIAL is enabled or its mode switched
 * (docs/mesa-comparison.md), and these programs compare only what the
 * specification and Mesa agree on. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-1.0f, 1.5f, 2.0f, 0.0f};
  static const GLfloat ambient[4] = {0.15f, 0.05f, 0.15f, 1.0f};
  static const GLfloat grey[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat colours[3][4] = {
      {1.0f, 0.3f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.4f, 1.0f}, {0.3f, 0.5f, 1.0f, 1.0f}};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_camera(9.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_material(GL_FRONT, ambient, grey, white, 40.0f);
  harness_check("state");

  quadric = harness_quadric();
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  for (i = 0; i < 3; ++i) {
    glColor4fv(colours[i]);
    glPushMatrix();
    glTranslatef(-2.2f + 2.2f * (float)i, 1.1f, 0.0f);
    gluSphere(quadric, 0.9, 32, 24);
    glPopMatrix();
  }
  harness_check("diffuse row");

  glColorMaterial(GL_FRONT, GL_SPECULAR);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  for (i = 0; i < 2; ++i) {
    glColor4fv(colours[i + 1]);
    glPushMatrix();
    glTranslatef(-2.2f + 2.2f * (float)i, -1.1f, 0.0f);
    gluSphere(quadric, 0.9, 32, 24);
    glPopMatrix();
  }
  glDisable(GL_COLOR_MATERIAL);
  glColor4fv(white);
  glPushMatrix();
  glTranslatef(2.2f, -1.1f, 0.0f);
  gluSphere(quadric, 0.9, 32, 24);
  glPopMatrix();
  harness_check("specular row");
  gluDeleteQuadric(quadric);
  return harness_end();
}
