/* glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE): spheres coloured only by
 * glColor, and a floor with a colour per vertex, so both material terms follow
 * the current colour per vertex. A strong scene ambient makes the ambient term
 * visible on the unlit sides. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {1.0f, 2.0f, 2.0f, 0.0f};
  static const GLfloat scene_ambient[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat colours[4][3] = {
      {0.9f, 0.2f, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.2f, 0.3f, 0.9f}, {0.9f, 0.8f, 0.1f}};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), i, j;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene_ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  harness_camera(8.0);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("state");

  /* The floor: 16 x 16 cells, colour varying with x and z. */
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < 16; ++j) {
    float z0 = -3.0f + 0.375f * (float)j, z1 = z0 + 0.375f;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 16; ++i) {
      float x = -3.0f + 0.375f * (float)i;
      glColor3f(0.7f * (float)i / 16.0f, 0.25f, 0.7f * (float)(j + 1) / 16.0f);
      glVertex3f(x, -1.0f, z1);
      glColor3f(0.7f * (float)i / 16.0f, 0.25f, 0.7f * (float)j / 16.0f);
      glVertex3f(x, -1.0f, z0);
    }
    glEnd();
  }
  harness_check("floor");

  quadric = harness_quadric();
  for (i = 0; i < 4; ++i) {
    glColor3fv(colours[i]);
    glPushMatrix();
    glTranslatef(-2.1f + 1.4f * (float)i, -0.4f, 0.0f);
    gluSphere(quadric, 0.6, 32, 24);
    glPopMatrix();
  }
  harness_check("spheres");
  gluDeleteQuadric(quadric);
  return harness_end();
}
