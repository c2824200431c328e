/* Evaluators: a lit bicubic Bezier patch drawn with glEvalMesh2(GL_FILL) and
 * GL_AUTO_NORMAL, and beside it a cubic curve drawn with glEvalMesh1(GL_LINE)
 * whose colour comes from a GL_MAP1_COLOR_4 map. */
#include "harness.h"

int main(int argc, char **argv) {
  /* 4 x 4 control points of a hill: patch[i][j] is point (i, j), u along x and v
   * along y, so the automatic normal dP/du x dP/dv points towards +z. */
  GLfloat patch[4][4][3];
  static const GLfloat curve[4][3] = {
      {-2.0f, -1.8f, 0.5f}, {-1.0f, 1.8f, 0.5f}, {1.0f, -1.8f, 0.5f}, {2.0f, 1.8f, 0.5f}};
  static const GLfloat curve_colors[3][4] = {
      {1.0f, 0.2f, 0.1f, 1.0f}, {0.1f, 1.0f, 0.3f, 1.0f}, {0.2f, 0.3f, 1.0f, 1.0f}};
  static const GLfloat light_position[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
  static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat orange[4] = {0.9f, 0.5f, 0.2f, 1.0f};
  int status = harness_begin(argc, argv), i, j;
  if (status) return status;
  for (i = 0; i < 4; ++i)
    for (j = 0; j < 4; ++j) {
      patch[i][j][0] = -1.5f + i;
      patch[i][j][1] = -1.5f + j;
      patch[i][j][2] = (i == 1 || i == 2) && (j == 1 || j == 2) ? 2.0f : -0.5f;
    }

  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  harness_camera(8.0);
  harness_check("camera");

  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_material(GL_FRONT_AND_BACK, ambient, orange, black, 0.0f);
  glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 4, 0.0f, 1.0f, 3, 4, &patch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(48, 0.0f, 1.0f, 48, 0.0f, 1.0f);
  glPushMatrix();
  glTranslatef(-0.6f, 0.4f, 0.0f);
  glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
  glEvalMesh2(GL_FILL, 0, 48, 0, 48);
  glPopMatrix();
  harness_check("patch");

  glDisable(GL_LIGHTING);
  glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &curve_colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(40, 0.0f, 1.0f);
  glLineWidth(3.0f);
  glPushMatrix();
  glTranslatef(0.3f, -1.6f, 0.5f);
  glScalef(0.7f, 0.4f, 1.0f);
  glEvalMesh1(GL_LINE, 0, 40);
  glPopMatrix();
  harness_check("curve");
  return harness_end();
}
