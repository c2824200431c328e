/* Flat shading of GL_TRIANGLES, GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN with a
 * distinct colour (and, lit, a distinct normal) per vertex. The provoking
 * vertex is the last of each triangle: 3i + 3 for triangles, i + 2 for strips
 * and fans (1-based, GL 2.1 table 2.2). Unlit on top, lit below. */
#include "harness.h"

static void vertex(int k, float x, float y) {
  float a = 1.3f * (float)k;
  glColor3f(0.5f + 0.45f * sinf(a), 0.5f + 0.45f * sinf(a + 2.1f), 0.5f + 0.45f * sinf(a + 4.2f));
  glNormal3f(0.6f * sinf(1.9f * a), 0.6f * cosf(1.1f * a), 0.7f);
  glVertex2f(x, y);
}

static void draw(float y0) {
  int i, k = 0;
  glBegin(GL_TRIANGLES);
  for (i = 0; i < 4; ++i) {
    float x = 0.1f + 0.65f * (float)i;
    vertex(k++, x, y0);
    vertex(k++, x + 0.55f, y0 + 0.1f * (float)i);
    vertex(k++, x + 0.2f, y0 + 0.8f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 10; ++i) {
    vertex(k++, 0.1f + 0.28f * (float)i, y0 + ((i & 1) ? 0.95f : 1.65f));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex(k++, 3.35f, y0 + 0.9f);
  for (i = 0; i <= 7; ++i) {
    float angle = 2.0f * (float)M_PI * (float)i / 7.0f + 0.2f;
    vertex(k++, 3.35f + 0.55f * cosf(angle), y0 + 0.9f + 0.8f * sinf(angle));
  }
  glEnd();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {-0.3f, 0.4f, 1.0f, 0.0f};
  static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  draw(2.15f);
  harness_check("unlit triangles");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
  draw(0.15f);
  harness_check("lit triangles");
  return harness_end();
}
