// Rendering through the GL front end: flat shading's provoking vertex for every
// primitive mode (GL 2.1 table 2.12), polygon modes and culling, vertex arrays of
// every type, normal rescaling, clears under the scissor test, hostile input, and a
// lit gluSphere against a hand-computed colour.
#include <cmath>
#include <limits>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

using Rgba = std::array<int, 4>;

// Distinct colours for vertices 0..7.
const float kPalette[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                              {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}};
Rgba palette(int i) { return rgb255(kPalette[i][0], kPalette[i][1], kPalette[i][2]); }

void draw(GLenum mode, std::initializer_list<std::array<float, 2>> points) {
  glBegin(mode);
  int i = 0;
  for (const auto& p : points) {
    glColor3fv(kPalette[i++]);
    glVertex2f(p[0], p[1]);
  }
  glEnd();
}

struct FlatFixture : ::testing::Test {
  GlContext gl{64, 32};
  void SetUp() override {
    gl.pixel_projection();
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
};

TEST(GlArrays, NegativeArrayElementIssuesNothing) {
  // A triangle of elements 0, 1, 2 with element -1 among them (and compiled into a
  // list the same way): the negative index adds no vertex, so the triangle is drawn as
  // if it were not there.
  GlContext gl(16, 16);
  gl.pixel_projection();
  const float positions[] = {2, 2, 14, 2, 8, 14};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColor3f(1, 0, 0);
  for (bool list : {false, true}) {
    glClear(GL_COLOR_BUFFER_BIT);
    if (list) glNewList(1, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(-1);
    glArrayElement(std::numeric_limits<GLint>::min());
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    if (list) {
      glEndList();
      glCallList(1);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(gl.rgba(8, 6), (std::array<int, 4>{255, 0, 0, 255})) << (list ? "list" : "immediate");
  }
  glDisableClientState(GL_VERTEX_ARRAY);
}

TEST_F(FlatFixture, IndependentTrianglesUseTheirLastVertex) {
  draw(GL_TRIANGLES, {{2, 2}, {30, 2}, {2, 30}, {34, 2}, {62, 2}, {62, 30}});
  EXPECT_EQ(gl.rgba(8, 8), palette(2));
  EXPECT_EQ(gl.rgba(56, 8), palette(5));
}

TEST_F(FlatFixture, StripTrianglesUseVertexIPlus2) {
  // Triangles (0,1,2), (1,2,3) (drawn as (2,1,3)), (2,3,4).
  draw(GL_TRIANGLE_STRIP, {{2, 2}, {2, 30}, {22, 2}, {22, 30}, {42, 2}});
  EXPECT_EQ(gl.rgba(6, 10), palette(2));
  EXPECT_EQ(gl.rgba(18, 24), palette(3));
  EXPECT_EQ(gl.rgba(28, 8), palette(4));
}

TEST_F(FlatFixture, FanTrianglesUseVertexIPlus2) {
  draw(GL_TRIANGLE_FAN, {{2, 2}, {60, 2}, {60, 30}, {2, 30}});
  EXPECT_EQ(gl.rgba(50, 6), palette(2));
  EXPECT_EQ(gl.rgba(10, 26), palette(3));
}

TEST_F(FlatFixture, QuadsUseTheirLastVertex) {
  draw(GL_QUADS, {{2, 2}, {30, 2}, {30, 30}, {2, 30}, {34, 2}, {62, 2}, {62, 30}, {34, 30}});
  for (int y : {5, 16, 27}) {
    EXPECT_EQ(gl.rgba(5, y), palette(3));
    EXPECT_EQ(gl.rgba(27, y), palette(3));
    EXPECT_EQ(gl.rgba(40, y), palette(7));
  }
}

TEST_F(FlatFixture, QuadStripQuadsUseVertex2IPlus2) {
  // Quads (0,1,3,2) and (2,3,5,4): provoked by vertices 3 and 5.
  draw(GL_QUAD_STRIP, {{2, 2}, {2, 30}, {30, 2}, {30, 30}, {62, 2}, {62, 30}});
  for (int y : {5, 16, 27}) {
    EXPECT_EQ(gl.rgba(5, y), palette(3));
    EXPECT_EQ(gl.rgba(26, y), palette(3));
    EXPECT_EQ(gl.rgba(35, y), palette(5));
    EXPECT_EQ(gl.rgba(60, y), palette(5));
  }
}

TEST_F(FlatFixture, PolygonUsesItsFirstVertex) {
  draw(GL_POLYGON, {{2, 2}, {40, 2}, {62, 16}, {40, 30}, {2, 30}});
  for (int x : {5, 30, 55}) EXPECT_EQ(gl.rgba(x, 16), palette(0));
}

TEST_F(FlatFixture, LinesUseTheirSecondVertexAndLoopsCloseWithTheFirst) {
  // Horizontal segments along pixel rows (y = row + 0.5).
  draw(GL_LINES, {{2, 4.5f}, {30, 4.5f}, {34, 4.5f}, {62, 4.5f}});
  EXPECT_EQ(gl.rgba(10, 4), palette(1));
  EXPECT_EQ(gl.rgba(50, 4), palette(3));
  glClear(GL_COLOR_BUFFER_BIT);
  draw(GL_LINE_STRIP, {{2, 10.5f}, {30.5f, 10.5f}, {30.5f, 20.5f}});
  EXPECT_EQ(gl.rgba(10, 10), palette(1));
  EXPECT_EQ(gl.rgba(30, 16), palette(2));
  glClear(GL_COLOR_BUFFER_BIT);
  draw(GL_LINE_LOOP, {{2.5f, 20.5f}, {40.5f, 20.5f}, {40.5f, 28.5f}});
  EXPECT_EQ(gl.rgba(20, 20), palette(1));
  EXPECT_EQ(gl.rgba(40, 24), palette(2));
  // The closing segment (2 -> 0) is provoked by vertex 0.
  // It passes through the centre of pixel (21, 24).
  EXPECT_EQ(gl.rgba(21, 24), palette(0));
}

TEST_F(FlatFixture, PointsUseTheirOwnColour) {
  glPointSize(3);
  draw(GL_POINTS, {{10.5f, 10.5f}, {20.5f, 10.5f}});
  EXPECT_EQ(gl.rgba(10, 10), palette(0));
  EXPECT_EQ(gl.rgba(20, 10), palette(1));
  EXPECT_EQ(gl.rgba(11, 11), palette(0));  // 3 pixels wide
  EXPECT_EQ(gl.rgba(15, 10), (Rgba{0, 0, 0, 255}));
}

TEST_F(FlatFixture, SmoothShadingInterpolates) {
  glShadeModel(GL_SMOOTH);
  glBegin(GL_LINES);
  glColor3f(0, 0, 0);
  glVertex2f(0, 4.5f);
  glColor3f(1, 1, 1);
  glVertex2f(64, 4.5f);
  glEnd();
  const Rgba mid = gl.rgba(32, 4);
  EXPECT_NEAR(mid[0], 128, 3);
}

TEST_F(FlatFixture, PolygonModeLineDrawsEdgesOfTheOriginalPolygons) {
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glVertex2f(4.5f, 4.5f);
  glVertex2f(40.5f, 4.5f);
  glVertex2f(40.5f, 28.5f);
  glVertex2f(4.5f, 28.5f);
  glEnd();
  EXPECT_EQ(gl.rgba(20, 4), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(gl.rgba(40, 16), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(gl.rgba(20, 16), (Rgba{0, 0, 0, 255}));   // inside
  EXPECT_EQ(gl.rgba(22, 16), (Rgba{0, 0, 0, 255}));   // no diagonal
  GLint modes[2];
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_LINE);
}

TEST_F(FlatFixture, CullingDecidesByWindingAndFrontFace) {
  glEnable(GL_CULL_FACE);
  // Counter-clockwise (front by default) on the left, clockwise on the right.
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(2, 2);
  glVertex2f(30, 2);
  glVertex2f(2, 30);
  glVertex2f(34, 2);
  glVertex2f(34, 30);
  glVertex2f(62, 2);
  glEnd();
  EXPECT_EQ(gl.rgba(8, 8), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(40, 8), (Rgba{0, 0, 0, 255}));
  glClear(GL_COLOR_BUFFER_BIT);
  glFrontFace(GL_CW);
  glBegin(GL_TRIANGLES);
  glVertex2f(2, 2);
  glVertex2f(30, 2);
  glVertex2f(2, 30);
  glVertex2f(34, 2);
  glVertex2f(34, 30);
  glVertex2f(62, 2);
  glEnd();
  EXPECT_EQ(gl.rgba(8, 8), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(40, 8), (Rgba{255, 0, 0, 255}));
  // Front and back: no polygon survives, in fill or line mode.
  glClear(GL_COLOR_BUFFER_BIT);
  glCullFace(GL_FRONT_AND_BACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  draw(GL_TRIANGLES, {{2, 2}, {30, 2}, {2, 30}});
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  draw(GL_TRIANGLES, {{2, 2}, {30, 2}, {2, 30}});
  EXPECT_EQ(gl.rgba(4, 4), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(8, 8), (Rgba{0, 0, 0, 255}));
}

TEST_F(FlatFixture, VertexArraysOfEveryTypeDrawTheSame) {
  // The same two quads from arrays of each type, with strides, drawn by glDrawArrays,
  // glDrawElements (three index types) and glArrayElement.
  const GLshort vs[] = {2, 2, 0, 30, 2, 0, 30, 30, 0, 2, 30, 0};
  const GLint vi[] = {34, 2, 34 + 28, 2, 34 + 28, 30, 34, 30};
  const GLdouble vd[] = {2, 2, 9, 30, 2, 9, 30, 30, 9, 2, 30, 9};  // stride 3 doubles, z ignored by size 2
  const GLubyte cub[] = {255, 0, 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255, 0};
  const GLfloat cf[] = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_SHORT, 0, vs);
  glColorPointer(4, GL_UNSIGNED_BYTE, 4, cub);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_EQ(gl.rgba(16, 16), (Rgba{0, 0, 255, 0}));  // last vertex: blue, alpha 0
  glVertexPointer(2, GL_INT, 0, vi);
  glColorPointer(3, GL_FLOAT, 0, cf);
  const GLubyte idx8[] = {0, 1, 2, 3};
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, idx8);
  EXPECT_EQ(gl.rgba(48, 16), (Rgba{0, 255, 0, 255}));
  glClear(GL_COLOR_BUFFER_BIT);
  glVertexPointer(2, GL_DOUBLE, 3 * sizeof(GLdouble), vd);
  const GLushort idx16[] = {3, 2, 1, 0};
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, idx16);
  EXPECT_EQ(gl.rgba(16, 16), (Rgba{0, 255, 0, 255}));
  glClear(GL_COLOR_BUFFER_BIT);
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(1, 1, 0);
  const GLuint idx32[] = {0, 1, 2, 0, 2, 3};
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, idx32);
  EXPECT_EQ(gl.rgba(16, 16), (Rgba{255, 255, 0, 255}));  // the current colour
  glClear(GL_COLOR_BUFFER_BIT);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_FLOAT, 0, cf);
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) glArrayElement(i);
  glEnd();
  EXPECT_EQ(gl.rgba(16, 16), (Rgba{0, 255, 0, 255}));
  GLvoid* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, vd);
  GLint v = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
  EXPECT_EQ(v, 24);
  glGetIntegerv(GL_VERTEX_ARRAY_TYPE, &v);
  EXPECT_EQ(v, GL_DOUBLE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(FlatFixture, ScissoredClearTouchesOnlyTheBox) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(8, 4, 10, 6);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(gl.rgba(8, 4), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(17, 9), (Rgba{255, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(18, 9), (Rgba{0, 0, 255, 255}));
  EXPECT_EQ(gl.rgba(8, 10), (Rgba{0, 0, 255, 255}));
  EXPECT_EQ(gl.rgba(7, 4), (Rgba{0, 0, 255, 255}));
  // Drawing is scissored too.
  glColor3f(0, 1, 0);
  draw(GL_QUADS, {{0, 0}, {64, 0}, {64, 32}, {0, 32}});
  EXPECT_EQ(gl.rgba(10, 5), palette(3));
  EXPECT_EQ(gl.rgba(30, 20), (Rgba{0, 0, 255, 255}));
}

TEST_F(FlatFixture, NonFiniteInputNeverCrashesOrDrawsElsewhere) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  glBegin(GL_TRIANGLES);
  glVertex3f(nan, 0, 0);
  glVertex3f(10, 0, 0);
  glVertex3f(0, 10, 0);
  glVertex3f(inf, inf, 0);
  glVertex3f(-inf, 10, 0);
  glVertex3f(0, 10, nan);
  glEnd();
  glNormal3f(nan, inf, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  draw(GL_TRIANGLES, {{40, 2}, {60, 2}, {60, 30}});
  glDisable(GL_LIGHTING);
  glPushMatrix();
  const GLfloat bad[16] = {nan, 0, 0, 0, 0, inf, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glLoadMatrixf(bad);
  draw(GL_TRIANGLES, {{2, 2}, {30, 2}, {2, 30}});
  glPopMatrix();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glVertex3f(nan, nan, nan);
  draw(GL_QUADS, {{nan, 2}, {30, inf}, {30, 30}, {2, 30}});
  glFinish();
  EXPECT_EQ(gl.rgba(8, 8), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// ---------------------------------------------------------------------------------------
// Lighting, through the engine.

// A lit gluSphere seen down -z with the light behind the viewer. At the pixel facing
// the light the normal is (0, 0, 1) = L, so (DESIGN.md's equation, GL's defaults):
//   c = a_m a_scene + a_m a_0 + d_m d_0 (N.L) = 0.2 * 0.2 + 0.2 * 0 + 0.8 * 1 * 1 = 0.84
// which is 214.2 / 255.
TEST(GlLighting, LitSphereCentreMatchesTheEquation) {
  for (GLenum shading : {GL_SMOOTH, GL_PHONG_WIN, GL_FLAT}) {
    GlContext gl(65, 65);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1.25, 1.25, -1.25, 1.25, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    const GLfloat toward_viewer[4] = {0, 0, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, toward_viewer);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(shading);
    glTranslatef(0, 0, -5);
    GLUquadric* q = gluNewQuadric();
    gluSphere(q, 1.0, 64, 64);
    gluDeleteQuadric(q);
    const Rgba centre = gl.rgba(32, 32);
    SCOPED_TRACE(::testing::Message() << "shade model 0x" << std::hex << shading);
    if (shading != GL_FLAT) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 214.2, 2.0);
    } else {
      // Flat faces next to the pole are lit at a ring vertex, a few degrees off.
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 214.2, 6.0);
    }
    EXPECT_EQ(centre[3], 255);
    // The corners are background; the rim is darker than the centre.
    EXPECT_EQ(gl.rgba(0, 0), (Rgba{0, 0, 0, 255}));
    EXPECT_EQ(gl.rgba(64, 64), (Rgba{0, 0, 0, 255}));
    const Rgba rim = gl.rgba(32, 57);
    EXPECT_GT(rim[0], 40);
    EXPECT_LT(rim[0], centre[0]);
  }
}

// A quad facing the viewer, lit head on: 0.2 * 0.2 + 0.8 * d * |n| before clamping,
// where |n| is the length of the transformed normal.
double lit_quad(bool normalize, bool rescale) {
  GlContext gl(8, 8);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  const GLfloat dir[4] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  const GLfloat quarter[4] = {0.25f, 0.25f, 0.25f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, quarter);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (normalize) glEnable(GL_NORMALIZE);
  if (rescale) glEnable(GL_RESCALE_NORMAL);
  // Scaling z by 0.5 doubles the z of transformed normals (the inverse transpose).
  glScalef(2, 2, 0.5f);
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glVertex2f(-1, 1);
  glEnd();
  return gl.rgba(4, 4)[0];
}

TEST(GlLighting, NormalizeAndRescaleNormal) {
  // Unnormalized: |n| = 2, 0.04 + 0.8 * 0.25 * 2 = 0.44 -> 112.2.
  EXPECT_NEAR(lit_quad(false, false), 112.2, 1.0);
  // GL_NORMALIZE: |n| = 1, 0.24 -> 61.2.
  EXPECT_NEAR(lit_quad(true, false), 61.2, 1.0);
  // GL_RESCALE_NORMAL: f = 1 / |(0, 0, 2)| = 0.5 restores unit length for this uniform
  // case of the third row (section 2.11.3).
  EXPECT_NEAR(lit_quad(false, true), 61.2, 1.0);
}

TEST(GlLighting, TwoSidedLightingUsesTheBackMaterial) {
  GlContext gl(8, 8);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1}, black[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_BACK, GL_DIFFUSE, green);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  // Clockwise: a back face, whose normal (0, 0, -1) is flipped towards the light.
  glNormal3f(0, 0, -1);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(-1, 1);
  glVertex2f(1, -1);
  glEnd();
  EXPECT_EQ(gl.rgba(2, 2), (Rgba{0, 255, 0, 255}));
}

TEST(GlLighting, ColorMaterialPerVertexReplacesTheProperty) {
  GlContext gl(8, 8);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);  // ambient and diffuse follow glColor
  glShadeModel(GL_FLAT);
  glBegin(GL_QUADS);
  glColor3f(0, 0, 1);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glColor3f(1, 0.5f, 0);  // the provoking vertex
  glVertex2f(-1, 1);
  glEnd();
  // (0.2 a_scene + 1 d_0) * colour: red 1.2 -> 1, green 0.6.
  EXPECT_EQ(gl.rgba(4, 4), (Rgba{255, 153, 0, 255}));
}

}  // namespace
}  // namespace softlight::test
