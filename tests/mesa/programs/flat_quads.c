/* Flat shading of GL_QUADS and GL_QUAD_STRIP with a distinct colour (and, lit,
 * a distinct normal) per vertex. The provoking vertex of quad i is vertex
 * 4i + 4 of GL_QUADS and 2i + 4 of GL_QUAD_STRIP (1-based, GL 2.1 table 2.2):
 * the last vertex of each quad. Unlit on top, lit below. */
#include "harness.h"

static void vertex(int k, float x, float y) {
  /* colour and normal from the vertex number, so neighbours always differ */
  float a = 0.9f * (float)k;
  glColor3f(0.5f + 0.45f * sinf(a), 0.5f + 0.45f * sinf(a + 2.1f), 0.5f + 0.45f * sinf(a + 4.2f));
  glNormal3f(0.5f * sinf(1.7f * a), 0.5f * cosf(1.3f * a), 0.8f);
  glVertex2f(x, y);
}

static void draw(float y0) {
  int i, k = 0;
  /* Separate quads of varying shapes. */
  glBegin(GL_QUADS);
  for (i = 0; i < 5; ++i) {
    float x = 0.2f + 0.75f * (float)i, skew = 0.1f * (float)(i - 2);
    vertex(k++, x, y0);
    vertex(k++, x + 0.6f, y0 + skew);
    vertex(k++, x + 0.65f + skew, y0 + 0.8f);
    vertex(k++, x + 0.05f, y0 + 0.7f);
  }
  glEnd();
  /* A strip of six quads that zigzags in height. */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 6; ++i) {
    float x = 0.2f + 0.6f * (float)i, wobble = (i & 1) ? 0.12f : -0.08f;
    vertex(k++, x, y0 + 1.0f + wobble);
    vertex(k++, x + 0.05f, y0 + 1.75f - wobble);
  }
  glEnd();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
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
  draw(2.1f);
  harness_check("unlit quads");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  draw(0.1f);
  harness_check("lit quads");
  return harness_end();
}
