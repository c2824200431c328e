/* glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib around
 * state changes: each panel changes a group's state inside a push, draws, pops
 * and draws again with the state restored; a display list holds a push and pop of
 * its own. A wrong restore shows as a second shape drawn with the changed state. */
#include "harness.h"

static void square(float x, float y, float size) {
  glBegin(GL_QUADS);
  glNormal3f(0, 0, 1);
  glVertex2f(x, y);
  glVertex2f(x + size, y);
  glVertex2f(x + size, y + size);
  glVertex2f(x, y + size);
  glEnd();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.2f, 0.4f, 1.0f, 0.0f};
  static const GLfloat red_light[4] = {1.0f, 0.2f, 0.1f, 1.0f};
  static const GLfloat blue_material[4] = {0.2f, 0.3f, 1.0f, 1.0f};
  static const GLfloat tri[3][2] = {{200, 150}, {250, 150}, {225, 200}};
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  harness_pixel_ortho();

  /* Current colour. */
  glColor3f(0.8f, 0.8f, 0.2f);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(0.9f, 0.1f, 0.1f);
  square(10, 200, 40);
  glPopAttrib();
  square(60, 200, 40);
  harness_check("current");

  /* Lighting: a red light and a blue material inside, the defaults after. */
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glPushAttrib(GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, red_light);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue_material);
  glShadeModel(GL_FLAT);
  square(110, 200, 40);
  glPopAttrib();
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_LIGHTING);
  square(160, 200, 40);
  glPopAttrib();
  square(210, 200, 40);
  harness_check("lighting and enables");

  /* Polygon mode and line width. */
  glPushAttrib(GL_POLYGON_BIT | GL_LINE_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glLineWidth(4);
  square(10.5f, 140.5f, 40);
  glPopAttrib();
  square(60, 140, 40);
  harness_check("polygon and line");

  /* Viewport and scissor. */
  glPushAttrib(GL_VIEWPORT_BIT | GL_SCISSOR_BIT);
  glViewport(64, 64, 128, 128);
  glEnable(GL_SCISSOR_TEST);
  glScissor(110, 140, 20, 40);
  glColor3f(0.2f, 0.9f, 0.4f);
  square(92, 152, 80); /* window (110, 140) to (150, 180) in the half-size viewport */
  glPopAttrib();
  square(140, 140, 40);
  harness_check("viewport and scissor");

  /* Depth buffer: a depth test inside, none after. */
  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(0.9f, 0.5f, 0.1f);
  glTranslatef(0, 0, 0.5f);
  square(10, 80, 40);
  glTranslatef(0, 0, -0.8f);
  glColor3f(0.1f, 0.5f, 0.9f);
  square(30, 90, 40);
  glPopAttrib();
  glLoadIdentity();
  glColor3f(0.6f, 0.6f, 0.6f);
  square(80, 80, 40);
  glTranslatef(0, 0, 0.9f);
  glColor3f(0.9f, 0.2f, 0.6f);
  square(100, 90, 40); /* no depth test: drawn over */
  glLoadIdentity();
  harness_check("depth buffer");

  /* A list that pushes and pops around its own changes. */
  glNewList(1, GL_COMPILE);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glColor3f(0.3f, 0.9f, 0.9f);
  glPointSize(6);
  glBegin(GL_POINTS);
  glVertex2f(160, 100);
  glVertex2f(180, 100);
  glEnd();
  glPopAttrib();
  glEndList();
  glColor3f(0.9f, 0.3f, 0.9f);
  glCallList(1);
  glBegin(GL_POINTS);
  glVertex2f(170, 90);
  glEnd();
  harness_check("display list");

  /* Client state: arrays set inside a client push are gone after it. */
  glVertexPointer(2, GL_FLOAT, 0, tri);
  glEnableClientState(GL_VERTEX_ARRAY);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glInterleavedArrays(GL_V2F, 0, tri);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  glColor3f(0.9f, 0.9f, 0.9f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  harness_check("client attributes");
  return harness_end();
}
