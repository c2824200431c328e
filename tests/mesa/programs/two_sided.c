/* Two-sided lighting: an open cylinder tilted so its inside shows, and a
 * twisted ribbon that turns its back to the viewer half way, drawn with
 * GL_LIGHT_MODEL_TWO_SIDE off (left half) and on (right half). The back
 * material differs from the front one in every term; with two-sided lighting
 * back faces use it and the reversed normal, without it they use the front
 * material and the normal as given. */
#include "harness.h"

static void draw_scene(GLUquadric *quadric) {
  int i;
  glPushMatrix();
  glTranslatef(0.0f, 0.9f, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glTranslatef(0.0f, 0.0f, -0.6f);
  gluCylinder(quadric, 0.7, 0.7, 1.2, 32, 6);
  glPopMatrix();

  /* The ribbon: along x, its cross direction turns about the x axis from
   * (0, 1, 0) to (0, -1, 0), so it is edge-on at the middle and its right
   * half shows its back (clockwise in window space). */
  glPushMatrix();
  glTranslatef(0.0f, -1.0f, 0.0f);
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 32; ++i) {
    float t = (float)i / 32.0f;
    float angle = (float)M_PI * t;
    float x = -1.2f + 2.4f * t, c = cosf(angle), s = sinf(angle);
    glNormal3f(0.0f, -s, c);
    glVertex3f(x, 0.5f * c, 0.5f * s);
    glVertex3f(x, -0.5f * c, -0.5f * s);
  }
  glEnd();
  glPopMatrix();
}

int main(int argc, char **argv) {
  static const GLfloat light0[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  static const GLfloat light1[4] = {-1.0f, 0.5f, 2.0f, 1.0f};
  static const GLfloat light1_colour[4] = {0.6f, 0.6f, 0.8f, 1.0f};
  static const GLfloat front_ambient[4] = {0.25f, 0.2f, 0.05f, 1.0f};
  static const GLfloat front_diffuse[4] = {0.8f, 0.6f, 0.2f, 1.0f};
  static const GLfloat front_specular[4] = {0.9f, 0.8f, 0.5f, 1.0f};
  static const GLfloat back_ambient[4] = {0.05f, 0.1f, 0.3f, 1.0f};
  static const GLfloat back_diffuse[4] = {0.2f, 0.4f, 0.9f, 1.0f};
  static const GLfloat back_specular[4] = {0.3f, 1.0f, 0.3f, 1.0f};
  static const GLfloat back_emission[4] = {0.05f, 0.0f, 0.1f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv), side;
  if (status) return status;

  glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  harness_material(GL_FRONT, front_ambient, front_diffuse, front_specular, 20.0f);
  harness_material(GL_BACK, back_ambient, back_diffuse, back_specular, 80.0f);
  glMaterialfv(GL_BACK, GL_EMISSION, back_emission);
  harness_check("materials");

  quadric = harness_quadric();
  for (side = 0; side < 2; ++side) {
    glViewport(side * HARNESS_WIDTH / 2, 0, HARNESS_WIDTH / 2, HARNESS_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light0);
    gluLookAt(0.0, 0.0, 5.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT1, GL_POSITION, light1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_colour);
    glLightfv(GL_LIGHT1, GL_SPECULAR, light1_colour);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, side == 1);
    draw_scene(quadric);
    harness_check(side == 0 ? "one-sided" : "two-sided");
  }
  gluDeleteQuadric(quadric);
  return harness_end();
}
