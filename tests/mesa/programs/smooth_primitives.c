/* Gouraud shading of all six polygon primitives with a distinct colour per
 * vertex, lighting off. Inside a quad or polygon the colours depend on how it
 * is split into triangles, so this compares the decomposition too. */
#include "harness.h"

static void vertex(int k, float x, float y) {
  float a = 1.1f * (float)k;
  glColor3f(0.5f + 0.5f * sinf(a), 0.5f + 0.5f * sinf(a + 2.1f), 0.5f + 0.5f * sinf(a + 4.2f));
  glVertex2f(x, y);
}

int main(int argc, char **argv) {
  int status = harness_begin(argc, argv), i, k = 0;
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 3.0, 0.0, 3.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  harness_check("state");

  glBegin(GL_TRIANGLES);
  vertex(k++, 0.1f, 2.1f);
  vertex(k++, 0.9f, 2.2f);
  vertex(k++, 0.4f, 2.9f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 6; ++i) vertex(k++, 1.05f + 0.17f * (float)i, (i & 1) ? 2.15f : 2.85f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex(k++, 2.5f, 2.5f);
  for (i = 0; i <= 6; ++i) {
    float angle = 2.0f * (float)M_PI * (float)i / 6.0f;
    vertex(k++, 2.5f + 0.4f * cosf(angle), 2.5f + 0.4f * sinf(angle));
  }
  glEnd();

  /* Quads with no two vertices alike, so either diagonal changes the picture. */
  glBegin(GL_QUADS);
  vertex(k++, 0.1f, 1.1f);
  vertex(k++, 0.9f, 1.15f);
  vertex(k++, 0.85f, 1.9f);
  vertex(k++, 0.15f, 1.8f);
  vertex(k++, 1.1f, 1.1f);
  vertex(k++, 1.9f, 1.2f);
  vertex(k++, 1.7f, 1.9f);
  vertex(k++, 1.2f, 1.7f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < 4; ++i) {
    vertex(k++, 2.05f + 0.3f * (float)i, 1.1f);
    vertex(k++, 2.1f + 0.3f * (float)i, 1.9f);
  }
  glEnd();
  glBegin(GL_POLYGON);
  for (i = 0; i < 7; ++i) {
    float angle = 2.0f * (float)M_PI * (float)i / 7.0f;
    vertex(k++, 0.75f + 0.65f * cosf(angle), 0.5f + 0.42f * sinf(angle));
  }
  glEnd();
  glBegin(GL_POLYGON);
  vertex(k++, 1.6f, 0.1f);
  vertex(k++, 2.9f, 0.15f);
  vertex(k++, 2.8f, 0.9f);
  vertex(k++, 1.7f, 0.8f);
  glEnd();
  harness_check("primitives");
  return harness_end();
}
