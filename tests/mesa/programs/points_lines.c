/* Points and lines, unlit and lit: points of sizes 1, 3 and 6, lines of
 * widths 1 and 3 as GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP, with colours
 * interpolated along the lines; then lit points and lines (lighting applies to
 * every primitive, with the current normal). Coordinates sit off pixel
 * centres and edges so no pixel is decided by a tie. */
#include "harness.h"

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.2f, 0.5f, 1.0f, 0.0f};
  static const GLfloat diffuse[4] = {0.8f, 0.7f, 0.3f, 1.0f};
  static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const GLfloat sizes[3] = {1.0f, 3.0f, 6.0f};
  int status = harness_begin(argc, argv), i, j;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  harness_check("state");

  for (j = 0; j < 3; ++j) {
    glPointSize(sizes[j]);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; ++i) {
      glColor3f(0.1f * (float)i, 1.0f - 0.3f * (float)j, 0.5f);
      glVertex2f(12.3f + 12.0f * (float)i, 240.2f - 14.0f * (float)j);
    }
    glEnd();
  }
  harness_check("points");

  for (j = 0; j < 2; ++j) {
    float y = 185.3f - 60.0f * (float)j;
    glLineWidth(j == 0 ? 1.0f : 3.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 4; ++i) {
      glColor3f(1.0f, 0.2f * (float)i, 0.0f);
      glVertex2f(8.2f + 30.0f * (float)i, y);
      glColor3f(0.0f, 0.4f, 1.0f);
      glVertex2f(28.7f + 30.0f * (float)i, y + 10.0f + 12.0f * (float)i);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 6; ++i) {
      glColor3f(0.2f * (float)i, 1.0f, 0.2f);
      glVertex2f(135.3f + 22.0f * (float)i, y + ((i & 1) ? 28.1f : 3.4f));
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(20.2f, y - 45.3f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(70.6f, y - 40.1f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex2f(45.4f, y - 15.8f);
    glEnd();
  }
  harness_check("lines");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  for (i = 0; i < 12; ++i) {
    float a = 0.5f * (float)i;
    glNormal3f(0.8f * cosf(a), 0.8f * sinf(a), 0.6f);
    glVertex2f(100.3f + 12.0f * (float)i, 40.6f);
  }
  glEnd();
  glLineWidth(2.0f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i < 12; ++i) {
    float a = 0.5f * (float)i;
    glNormal3f(0.8f * sinf(a), 0.6f, 0.8f * cosf(a));
    glVertex2f(100.3f + 12.0f * (float)i, 15.2f + ((i & 1) ? 12.0f : 0.0f));
  }
  glEnd();
  harness_check("lit points and lines");
  return harness_end();
}
