/* glPolygonOffset on coplanar geometry, in four tilted panels:
 *
 *   top left:     a lit grey quad and a smaller red decal on its plane, drawn after
 *                 it with glPolygonOffset(-1, -1) (compiled into a display list):
 *                 the decal shows in full;
 *   top right:    the same grey quad drawn again in green with the same vertices and
 *                 no offset: under GL_LESS equal depths fail, so grey stays;
 *   bottom left:  the grey quad pushed back with glPolygonOffset(1, 1), then the blue
 *                 quad with the same vertices and no offset: blue replaces it;
 *   bottom right: hidden-line drawing of a sphere: the filled pass pushed back with
 *                 glPolygonOffset(1, 1), then the edges with glPolygonMode(GL_LINE),
 *                 unlit, which show on the near side only.
 *
 * Every panel is tilted, so the slope term (factor x max depth slope) dominates the
 * offset and which surface wins does not depend on how either implementation rounds
 * or stores depth (Mesa: 24-bit integers; softlight: floats). Where no offset
 * separates two surfaces they have the same vertices, so GL's invariance rule
 * (appendix A) makes their depths equal in both. */
#include "harness.h"

/* A quad of half side `half` in the z = 0 plane of the current modelview, as one
 * triangle strip with +z normals, rotated by `spin` degrees about z. */
static void panel_quad(float half, float spin) {
  glPushMatrix();
  glRotatef(spin, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLE_STRIP);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-half, -half, 0.0f);
  glVertex3f(half, -half, 0.0f);
  glVertex3f(-half, half, 0.0f);
  glVertex3f(half, half, 0.0f);
  glEnd();
  glPopMatrix();
}

/* Moves to a panel centred at (x, y) and tilts its plane away from the viewer. */
static void panel_transform(float x, float y, float tilt_x, float tilt_y) {
  glTranslatef(x, y, 0.0f);
  glRotatef(tilt_x, 1.0f, 0.0f, 0.0f);
  glRotatef(tilt_y, 0.0f, 1.0f, 0.0f);
}

int main(int argc, char **argv) {
  static const GLfloat light_position[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  static const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const GLfloat red[4] = {0.9f, 0.15f, 0.1f, 1.0f};
  static const GLfloat green[4] = {0.2f, 0.85f, 0.3f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.3f, 0.95f, 1.0f};
  static const GLfloat gold[4] = {0.85f, 0.65f, 0.2f, 1.0f};
  static const GLfloat specular[4] = {0.3f, 0.3f, 0.3f, 1.0f};
  GLUquadric *quadric;
  GLuint decal_list;
  int status = harness_begin(argc, argv);
  if (status) return status;

  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
  harness_camera(6.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  harness_check("setup");

  /* The decal: the offset, its enable and the quad, replayed from a list. */
  decal_list = glGenLists(1);
  glNewList(decal_list, GL_COMPILE);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  panel_quad(0.45f, 30.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glEndList();
  harness_check("decal list");

  glPushMatrix();
  panel_transform(-1.05f, 1.05f, -55.0f, 20.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  panel_quad(0.8f, 0.0f);
  glCallList(decal_list);
  glPopMatrix();
  harness_check("decal with offset");

  glPushMatrix();
  panel_transform(1.05f, 1.05f, -55.0f, -20.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  panel_quad(0.8f, 0.0f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  panel_quad(0.8f, 0.0f);
  glPopMatrix();
  harness_check("coplanar without offset");

  glPushMatrix();
  panel_transform(-1.05f, -1.0f, -40.0f, 35.0f);
  glPolygonOffset(1.0f, 1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  panel_quad(0.8f, 0.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  panel_quad(0.8f, 0.0f);
  glPopMatrix();
  harness_check("base pushed back");

  /* Hidden lines: fill pushed back, then the wireframe over it. */
  quadric = harness_quadric();
  glPushMatrix();
  glTranslatef(1.05f, -1.0f, 0.0f);
  glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
  glPolygonOffset(1.0f, 1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, gold);
  gluSphere(quadric, 0.8, 12, 8);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_LIGHTING);
  glColor3f(0.05f, 0.05f, 0.05f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  gluSphere(quadric, 0.8, 12, 8);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_LIGHTING);
  glPopMatrix();
  harness_check("hidden lines");

  gluDeleteQuadric(quadric);
  glDeleteLists(decal_list, 1);
  return harness_end();
}
