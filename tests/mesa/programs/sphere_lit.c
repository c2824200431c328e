/* Lit spheres (gluSphere) under one coloured directional light: a diffuse-only
 * material, three specular materials of rising shininess, one with emission,
 * and the scene ambient term, so each term of the lighting equation shows. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
  static const GLfloat light_ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  static const GLfloat light_diffuse[4] = {1.0f, 0.95f, 0.85f, 1.0f};
  static const GLfloat light_specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat scene_ambient[4] = {0.15f, 0.1f, 0.2f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const GLfloat red[4] = {0.8f, 0.1f, 0.1f, 1.0f};
  static const GLfloat green[4] = {0.1f, 0.6f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.3f, 0.9f, 1.0f};
  static const GLfloat grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat glow[4] = {0.3f, 0.15f, 0.0f, 1.0f};
  static const GLfloat shininess[3] = {5.0f, 30.0f, 120.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_SMOOTH);
  harness_camera(7.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
  harness_check("lights");

  quadric = harness_quadric();
  /* Top left: diffuse only. */
  harness_material(GL_FRONT, ambient, red, black, 0.0f);
  glPushMatrix();
  glTranslatef(-1.1f, 1.1f, 0.0f);
  gluSphere(quadric, 0.9, 32, 24);
  glPopMatrix();
  /* Top right and bottom: the same white highlight at three shininess values. */
  for (i = 0; i < 3; ++i) {
    static const float x[3] = {1.1f, -1.1f, 1.1f}, y[3] = {1.1f, -1.1f, -1.1f};
    const GLfloat *diffuse = i == 0 ? green : i == 1 ? blue : grey;
    harness_material(GL_FRONT, ambient, diffuse, white, shininess[i]);
    if (i == 2) glMaterialfv(GL_FRONT, GL_EMISSION, glow);
    glPushMatrix();
    glTranslatef(x[i], y[i], 0.0f);
    gluSphere(quadric, 0.9, 40, 30);
    glPopMatrix();
  }
  glMaterialfv(GL_FRONT, GL_EMISSION, black);
  harness_check("spheres");
  gluDeleteQuadric(quadric);
  return harness_end();
}
