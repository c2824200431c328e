/* Display lists: a lit sphere with its material compiled once (GL_COMPILE) and
 * called under several matrices; a list that calls it after its own
 * glTranslatef (nesting, and matrix calls recorded in a list act when it is
 * called); a ring drawn with GL_COMPILE_AND_EXECUTE and called again; and
 * glCallLists with GL_UNSIGNED_BYTE offsets from glListBase. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  static const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  static const GLfloat specular[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  static const GLfloat diffuse[4][4] = {{0.9f, 0.3f, 0.2f, 1.0f},
                                        {0.2f, 0.8f, 0.3f, 1.0f},
                                        {0.3f, 0.4f, 0.9f, 1.0f},
                                        {0.8f, 0.8f, 0.2f, 1.0f}};
  static const GLubyte offsets[3] = {2, 0, 1};
  GLUquadric *quadric;
  GLuint sphere, nested, ring, colours;
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  harness_camera(10.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("state");

  quadric = harness_quadric();
  sphere = glGenLists(1);
  glNewList(sphere, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  gluSphere(quadric, 0.7, 24, 16);
  glEndList();

  nested = glGenLists(1);
  glNewList(nested, GL_COMPILE);
  glTranslatef(0.0f, -2.4f, 0.0f);
  glCallList(sphere);
  glEndList();

  /* Three colour-setting lists at consecutive names for glCallLists. */
  colours = glGenLists(3);
  for (i = 0; i < 3; ++i) {
    glNewList(colours + (GLuint)i, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[i]);
    glEndList();
  }
  harness_check("compiling lists");

  /* The top row: the same list under three translations and scales. */
  for (i = 0; i < 3; ++i) {
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[i]);
    glPushMatrix();
    glTranslatef(-2.4f + 2.4f * (float)i, 2.2f, 0.0f);
    glRotatef(30.0f * (float)i, 0.0f, 0.0f, 1.0f);
    glScalef(1.0f, 1.0f - 0.2f * (float)i, 1.0f);
    glEnable(GL_NORMALIZE);
    glCallList(sphere);
    glDisable(GL_NORMALIZE);
    glPopMatrix();
  }
  /* The middle row: glCallLists picks the diffuse colour, then the sphere. */
  glListBase(colours);
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-2.4f + 2.4f * (float)i, 0.0f, 0.0f);
    glCallLists(1, GL_UNSIGNED_BYTE, &offsets[i]);
    glCallList(sphere);
    glPopMatrix();
  }
  glListBase(0);
  /* The bottom row: the nested list moves down by itself. */
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[3]);
  glPushMatrix();
  glTranslatef(-2.4f, 0.0f, 0.0f);
  glCallList(nested);
  glPopMatrix();
  harness_check("calling lists");

  /* A ring drawn while it is compiled, then called again elsewhere. */
  ring = glGenLists(1);
  glPushMatrix();
  glTranslatef(0.0f, -2.4f, 0.0f);
  glNewList(ring, GL_COMPILE_AND_EXECUTE);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[1]);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 24; ++i) {
    float angle = 2.0f * (float)M_PI * (float)i / 24.0f;
    float c = cosf(angle), s = sinf(angle);
    glNormal3f(c * 0.6f, s * 0.6f, 0.8f);
    glVertex3f(0.9f * c, 0.9f * s, 0.0f);
    glNormal3f(c * 0.2f, s * 0.2f, 0.98f);
    glVertex3f(0.4f * c, 0.4f * s, 0.2f);
  }
  glEnd();
  glEndList();
  glTranslatef(2.4f, 0.0f, 0.0f);
  glCallList(ring);
  glPopMatrix();
  harness_check("compile and execute");

  glDeleteLists(sphere, 1);
  glDeleteLists(colours, 3);
  gluDeleteQuadric(quadric);
  return harness_end();
}
