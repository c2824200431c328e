/* Flat shading of GL_POLYGON: every vertex has its own colour (and, in the lit
 * half, its own normal); a flat polygon takes the colour computed at its
 * provoking vertex, which for GL_POLYGON is the first vertex (GL 2.1, table
 * 2.2). Unlit polygons on top, lit ones below. */
#include "harness.h"

/* A convex polygon with `sides` vertices around (cx, cy), each vertex coloured
 * from a hue wheel starting at `phase`; lit polygons get normals tilted
 * towards each vertex, so the provoking vertex's lighting is distinctive. */
static void polygon(float cx, float cy, float radius, int sides, float phase) {
  int i;
  glBegin(GL_POLYGON);
  for (i = 0; i < sides; ++i) {
    float angle = 2.0f * (float)M_PI * (float)i / (float)sides + 0.3f;
    float hue = phase + (float)i / (float)sides;
    float r = 0.5f + 0.5f * cosf(2.0f * (float)M_PI * hue);
    float g = 0.5f + 0.5f * cosf(2.0f * (float)M_PI * (hue - 1.0f / 3.0f));
    float b = 0.5f + 0.5f * cosf(2.0f * (float)M_PI * (hue - 2.0f / 3.0f));
    float nx = 0.7f * cosf(angle), ny = 0.7f * sinf(angle);
    glColor3f(r, g, b);
    glNormal3f(nx, ny, sqrtf(1.0f - nx * nx - ny * ny));
    glVertex2f(cx + radius * cosf(angle), cy + radius * sinf(angle));
  }
  glEnd();
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.4f, 0.6f, 1.0f, 0.0f};
  static const GLfloat specular[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  int status = harness_begin(argc, argv), i;
  if (status) return status;

  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  harness_check("state");

  for (i = 0; i < 4; ++i) polygon(0.55f + 0.97f * (float)i, 3.3f, 0.45f, 3 + i, 0.1f * (float)i);
  for (i = 0; i < 3; ++i) polygon(0.7f + 1.3f * (float)i, 2.3f, 0.55f, 5 + 2 * i, 0.5f);
  harness_check("unlit polygons");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
  for (i = 0; i < 4; ++i) polygon(0.55f + 0.97f * (float)i, 1.35f, 0.45f, 3 + i, 0.25f * (float)i);
  for (i = 0; i < 3; ++i) polygon(0.7f + 1.3f * (float)i, 0.45f, 0.4f, 6 + i, 0.8f);
  harness_check("lit polygons");
  return harness_end();
}
