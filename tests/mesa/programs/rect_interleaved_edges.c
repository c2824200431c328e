/* glRect, glInterleavedArrays in several formats, and edge flags under
 * glPolygonMode(GL_LINE / GL_POINT). Top row: rectangles in every form (one with
 * its corners swapped, culled when back faces are), then quads from C4UB_V2F,
 * C3F_V3F and T2F_C4UB_V3F arrays. Middle row: a lit sphere-ish fan from
 * N3F_V3F and a C4F_N3F_V3F quad pair. Bottom row: the same polygons outlined
 * with some edge flags false (by glEdgeFlag and by an edge-flag array), a
 * triangle strip, and the vertices in point mode. Lines are
 * 3 pixels wide so the comparison sees whole edges, not single-pixel rules. */
#include "harness.h"

struct c4ub_v2f {
  GLubyte c[4];
  GLfloat v[2];
};
struct t2f_c4ub_v3f {
  GLfloat t[2];
  GLubyte c[4];
  GLfloat v[3];
};

static void rectangles(void) {
  static const GLshort s1[2] = {10, 200}, s2[2] = {40, 240};
  static const GLdouble d1[2] = {90, 200}, d2[2] = {60, 240};
  glColor3f(0.9f, 0.3f, 0.2f);
  glRecti(10, 150, 40, 190);
  glColor3f(0.2f, 0.8f, 0.3f);
  glRectsv(s1, s2);
  glColor3f(0.3f, 0.4f, 0.9f);
  glRectf(60.5f, 150.5f, 90.5f, 190.5f);
  glColor3f(0.9f, 0.9f, 0.2f);
  glRectdv(d1, d2); /* clockwise: culled below */
}

static void interleaved(void) {
  static const struct c4ub_v2f quad_ub[4] = {{{255, 0, 0, 255}, {110, 150}},
                                             {{0, 255, 0, 255}, {150, 150}},
                                             {{0, 0, 255, 255}, {150, 190}},
                                             {{255, 255, 0, 255}, {110, 190}}};
  static const GLfloat quad_c3f[4][6] = {{1, 0, 1, 110, 200, 0},
                                         {0, 1, 1, 150, 200, 0},
                                         {1, 1, 1, 150, 240, 0},
                                         {0.5f, 0.5f, 0.5f, 110, 240, 0}};
  static const struct t2f_c4ub_v3f quad_t[4] = {{{0, 0}, {200, 100, 50, 255}, {160, 150, 0}},
                                                {{1, 0}, {50, 200, 100, 255}, {240, 150, 0}},
                                                {{1, 1}, {100, 50, 200, 255}, {240, 240, 0}},
                                                {{0, 1}, {250, 250, 250, 255}, {160, 240, 0}}};
  glInterleavedArrays(GL_C4UB_V2F, 0, quad_ub);
  glDrawArrays(GL_QUADS, 0, 4);
  glInterleavedArrays(GL_C3F_V3F, 0, quad_c3f);
  glDrawArrays(GL_QUADS, 0, 4);
  glInterleavedArrays(GL_T2F_C4UB_V3F, 0, quad_t);
  glDrawArrays(GL_QUADS, 0, 4);
}

static void lit_arrays(void) {
  static const GLfloat light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  GLfloat fan[10][6];
  static const GLfloat pair[8][10] = {
      {0.9f, 0.2f, 0.2f, 1, 0, 0, 1, 140, 80, 0},  {0.2f, 0.9f, 0.2f, 1, 0.3f, 0, 1, 180, 80, 0},
      {0.2f, 0.2f, 0.9f, 1, 0.3f, 0.3f, 1, 180, 130, 0}, {0.9f, 0.9f, 0.9f, 1, 0, 0.3f, 1, 140, 130, 0},
      {0.9f, 0.6f, 0.2f, 1, -0.3f, 0, 1, 190, 80, 0}, {0.6f, 0.2f, 0.9f, 1, 0, -0.3f, 1, 240, 80, 0},
      {0.2f, 0.9f, 0.6f, 1, 0.3f, -0.3f, 1, 240, 130, 0}, {0.5f, 0.5f, 0.5f, 1, 0, 0, 1, 190, 130, 0}};
  int i;
  fan[0][0] = 0, fan[0][1] = 0, fan[0][2] = 1, fan[0][3] = 60, fan[0][4] = 105, fan[0][5] = 0;
  for (i = 1; i < 10; ++i) {
    float a = 2.0f * (float)M_PI * (float)(i - 1) / 8.0f;
    fan[i][0] = 0.7f * cosf(a), fan[i][1] = 0.7f * sinf(a), fan[i][2] = 0.7f;
    fan[i][3] = 60 + 45 * cosf(a), fan[i][4] = 105 + 35 * sinf(a), fan[i][5] = 0;
  }
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glInterleavedArrays(GL_N3F_V3F, 0, fan);
  glDrawArrays(GL_TRIANGLE_FAN, 0, 10);
  glEnable(GL_COLOR_MATERIAL);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, pair);
  glDrawArrays(GL_QUADS, 0, 8);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

static void outlined(void) {
  static const GLfloat square[4][2] = {{140.5f, 10.5f}, {180.5f, 10.5f}, {180.5f, 50.5f}, {140.5f, 50.5f}};
  static const GLboolean flags[4] = {GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE};
  glLineWidth(3);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 1);
  /* A polygon whose second edge is off, and two triangles sharing a hidden diagonal. */
  glBegin(GL_POLYGON);
  glVertex2f(10.5f, 10.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(50.5f, 10.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(60.5f, 40.5f);
  glVertex2f(30.5f, 55.5f);
  glVertex2f(10.5f, 40.5f);
  glEnd();
  glColor3f(0.3f, 0.9f, 0.9f);
  glBegin(GL_TRIANGLES);
  glVertex2f(70.5f, 10.5f);
  glVertex2f(120.5f, 10.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(120.5f, 55.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(120.5f, 55.5f);
  glVertex2f(70.5f, 55.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(70.5f, 10.5f);
  glEnd();
  glEdgeFlag(GL_TRUE);
  /* A quad from arrays with an edge-flag array: the right and left edges are off. */
  glColor3f(0.9f, 0.5f, 0.9f);
  glVertexPointer(2, GL_FLOAT, 0, square);
  glEdgeFlagPointer(0, flags);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  /* A strip, all of whose edges are drawn. (GL ignores edge flags in strips, which
   * Mesa does not: docs/gl-support.md. The flags here are true, so both agree.) */
  glColor3f(0.9f, 0.9f, 0.3f);
  glBegin(GL_TRIANGLE_STRIP);
  glVertex2f(190.5f, 10.5f);
  glVertex2f(190.5f, 55.5f);
  glVertex2f(215.5f, 10.5f);
  glVertex2f(215.5f, 55.5f);
  glVertex2f(245.5f, 10.5f);
  glEnd();
  /* Point mode: the vertex that starts a hidden edge is not drawn. */
  glPointSize(5);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glColor3f(1, 0.4f, 0.1f);
  glBegin(GL_QUADS);
  glVertex2f(20.5f, 70.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(60.5f, 70.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(60.5f, 130.5f);
  glVertex2f(20.5f, 130.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

int main(int argc, char **argv) {
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  harness_pixel_ortho();
  glEnable(GL_CULL_FACE);
  rectangles();
  harness_check("glRect");
  glDisable(GL_CULL_FACE);
  interleaved();
  harness_check("glInterleavedArrays");
  lit_arrays();
  harness_check("lit interleaved arrays");
  outlined();
  harness_check("edge flags");
  return harness_end();
}
