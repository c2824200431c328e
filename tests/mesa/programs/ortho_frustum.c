/* Projections: the same lit cube (GL_QUADS, a normal per face, scaled, so
 * GL_NORMALIZE is on) and sphere through glOrtho in the left half of the image
 * and an off-centre glFrustum in the right half, each in its own viewport. */
#include "harness.h"

static void cube(void) {
  static const GLfloat normals[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},
                                        {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  /* The corners of each face, counter-clockwise seen from outside. */
  static const GLfloat corners[6][4][3] = {
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
      {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
      {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
      {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
      {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
  int face, corner;
  glBegin(GL_QUADS);
  for (face = 0; face < 6; ++face) {
    glNormal3fv(normals[face]);
    for (corner = 0; corner < 4; ++corner) glVertex3fv(corners[face][corner]);
  }
  glEnd();
}

static void scene(GLUquadric *quadric) {
  static const GLfloat red[4] = {0.8f, 0.25f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.25f, 0.4f, 0.85f, 1.0f};
  glPushMatrix();
  glTranslatef(0.0f, 0.9f, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  cube();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.0f, -1.0f, -0.5f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  gluSphere(quadric, 0.7, 32, 24);
  glPopMatrix();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.6f, 0.8f, 1.0f, 0.0f};
  static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  GLUquadric *quadric;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  quadric = harness_quadric();

  glViewport(0, 0, HARNESS_WIDTH / 2, HARNESS_HEIGHT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.1, 1.1, -2.2, 2.2, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glTranslatef(0.0f, 0.0f, -6.0f);
  scene(quadric);
  harness_check("glOrtho");

  glViewport(HARNESS_WIDTH / 2, 0, HARNESS_WIDTH / 2, HARNESS_HEIGHT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.25, 0.15, -0.45, 0.35, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  scene(quadric);
  harness_check("glFrustum");
  gluDeleteQuadric(quadric);
  return harness_end();
}
