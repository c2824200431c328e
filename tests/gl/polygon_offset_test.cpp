// glPolygonOffset (GL 2.1 section 3.5.5): the state of table 6.14 and its queries,
// the error between glBegin and glEnd, display-list compilation, and on rendered
// pixels that an offset decides between coplanar polygons: without one the depth
// test does (GL_LESS: equal depths fail, so the first polygon drawn stays).
#include <cmath>
#include <limits>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

using Rgba = std::array<int, 4>;
const Rgba kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlack{0, 0, 0, 255}, kWhite{255, 255, 255, 255};

GLboolean get_bool(GLenum pname) {
  GLboolean v = 77;
  glGetBooleanv(pname, &v);
  return v;
}
double get_double(GLenum pname) {
  GLdouble v = -999;
  glGetDoublev(pname, &v);
  return v;
}

constexpr GLenum kEnables[] = {GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT};

TEST(PolygonOffsetState, InitialValuesFollowTable614) {
  GlContext gl;
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 0.0f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 0.0f);
  EXPECT_EQ(get_int(GL_POLYGON_OFFSET_FACTOR), 0);
  EXPECT_EQ(get_bool(GL_POLYGON_OFFSET_UNITS), GL_FALSE);
  for (GLenum cap : kEnables) {
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
    EXPECT_EQ(get_bool(cap), GL_FALSE);
    EXPECT_EQ(get_int(cap), 0);
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PolygonOffsetState, ValuesRoundTripWithEveryGet) {
  GlContext gl;
  glPolygonOffset(2.25f, -3.75f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 2.25f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), -3.75f);
  EXPECT_EQ(get_double(GL_POLYGON_OFFSET_FACTOR), 2.25);
  EXPECT_EQ(get_double(GL_POLYGON_OFFSET_UNITS), -3.75);
  // Section 6.1.2: floats become the nearest integer, and true when nonzero.
  EXPECT_EQ(get_int(GL_POLYGON_OFFSET_FACTOR), 2);
  EXPECT_EQ(get_int(GL_POLYGON_OFFSET_UNITS), -4);
  EXPECT_EQ(get_bool(GL_POLYGON_OFFSET_FACTOR), GL_TRUE);
  glPolygonOffset(0.0f, 0.25f);
  EXPECT_EQ(get_bool(GL_POLYGON_OFFSET_FACTOR), GL_FALSE);
  EXPECT_EQ(get_bool(GL_POLYGON_OFFSET_UNITS), GL_TRUE);
  // No value is an error: any factor and units, however large, are stored.
  glPolygonOffset(-1e30f, 1e30f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), -1e30f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 1e30f);
  EXPECT_EQ(get_int(GL_POLYGON_OFFSET_FACTOR), std::numeric_limits<GLint>::min());
}

TEST(PolygonOffsetState, EnablesAreIndependent) {
  GlContext gl;
  for (GLenum cap : kEnables) {
    glEnable(cap);
    for (GLenum other : kEnables) EXPECT_EQ(glIsEnabled(other), other == cap ? GL_TRUE : GL_FALSE);
    EXPECT_EQ(get_bool(cap), GL_TRUE);
    EXPECT_EQ(get_int(cap), 1);
    EXPECT_EQ(get_float(cap), 1.0f);
    glDisable(cap);
    EXPECT_EQ(glIsEnabled(cap), GL_FALSE);
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PolygonOffsetState, BetweenBeginAndEndIsAnInvalidOperationThatChangesNothing) {
  GlContext gl;
  glPolygonOffset(1.0f, 2.0f);
  glBegin(GL_TRIANGLES);
  glPolygonOffset(5.0f, 6.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 1.0f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 2.0f);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_FILL), GL_FALSE);
}

TEST(PolygonOffsetState, DisplayListsCompileTheCommandAndItsEnables) {
  GlContext gl;
  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glPolygonOffset(-1.5f, 4.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glEndList();
  // Compiled, not executed.
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 0.0f);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_FILL), GL_FALSE);
  glCallList(list);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), -1.5f);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 4.0f);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_FILL), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_POINT), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_POLYGON_OFFSET_LINE), GL_FALSE);
  // Compile and execute: at once, and again when called.
  glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
  glPolygonOffset(3.0f, 0.5f);
  glEndList();
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_FACTOR), 3.0f);
  glPolygonOffset(0.0f, 0.0f);
  glCallList(list + 1);
  EXPECT_EQ(get_float(GL_POLYGON_OFFSET_UNITS), 0.5f);
  // A compiled glPolygonOffset replayed inside glBegin/glEnd raises the error then.
  glBegin(GL_POINTS);
  glCallList(list + 1);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDeleteLists(list, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Coplanar quads over a 32x32 window under an orthographic projection, depth test
// GL_LESS. The plane is tilted (window depth runs from 0.25 to 0.75 across x), so the
// offset's slope term is at work as well as its units.
struct OffsetFixture : ::testing::Test {
  GlContext gl{32, 32};
  void SetUp() override {
    gl.pixel_projection();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  }
  // The quad from (x0, y0) to (x1, y1) on the plane z_eye = (x - 16) / 32, i.e.
  // window depth 0.5 - (x - 16) / 64: nearer to the right.
  static void quad(float x0, float y0, float x1, float y1, float r, float g, float b) {
    auto z = [](float x) { return (x - 16.0f) / 32.0f; };
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(x0, y0, z(x0));
    glVertex3f(x1, y0, z(x1));
    glVertex3f(x0, y1, z(x0));
    glVertex3f(x1, y1, z(x1));
    glEnd();
  }
  static void red_then_green() {
    quad(0, 0, 32, 32, 1, 0, 0);
    quad(0, 0, 32, 32, 0, 1, 0);
  }
  // The number of pixels of the window that are `colour`.
  int count(const Rgba& colour) {
    int n = 0;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) n += gl.rgba(x, y) == colour;
    return n;
  }
};

TEST_F(OffsetFixture, WithoutAnOffsetTheFirstOfTwoCoplanarQuadsWins) {
  red_then_green();
  EXPECT_EQ(count(kRed), 32 * 32);
}

TEST_F(OffsetFixture, PullingTheSecondQuadForwardMakesItWinEverywhere) {
  quad(0, 0, 32, 32, 1, 0, 0);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  quad(0, 0, 32, 32, 0, 1, 0);
  EXPECT_EQ(count(kGreen), 32 * 32);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(OffsetFixture, PushingTheFirstQuadBackMakesTheSecondWin) {
  glPolygonOffset(1.0f, 1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  quad(0, 0, 32, 32, 1, 0, 0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  quad(0, 0, 32, 32, 0, 1, 0);
  EXPECT_EQ(count(kGreen), 32 * 32);
}

TEST_F(OffsetFixture, UnitsAloneSeparateAPlaneFacingTheViewer) {
  // Constant depth 0.5: the slope term is 0, one unit (2^-24) pulls the second quad
  // in front.
  auto flat = [](float r, float g) {
    glColor3f(r, g, 0);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(0, 0);
    glVertex2f(32, 0);
    glVertex2f(0, 32);
    glVertex2f(32, 32);
    glEnd();
  };
  flat(1, 0);
  glPolygonOffset(0.0f, -1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  flat(0, 1);
  EXPECT_EQ(count(kGreen), 32 * 32);
}

TEST_F(OffsetFixture, AnOffsetAwayFromTheViewerOrNotEnabledForFillChangesNothing) {
  quad(0, 0, 32, 32, 1, 0, 0);
  glPolygonOffset(1.0f, 1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  quad(0, 0, 32, 32, 0, 1, 0);
  glPolygonOffset(-1.0f, -1.0f);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glEnable(GL_POLYGON_OFFSET_POINT);
  quad(0, 0, 32, 32, 0, 1, 0);
  EXPECT_EQ(count(kRed), 32 * 32);
}

TEST_F(OffsetFixture, ADecalWithOtherVerticesWinsOverItsWholeArea) {
  // A smaller quad on the same plane: its depths come from other vertices, so without
  // an offset which one wins is a matter of rounding; with one the decal wins.
  quad(0, 0, 32, 32, 1, 0, 0);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  quad(5.3f, 6.1f, 26.7f, 25.9f, 0, 1, 0);
  int inside_green = 0, outside_red = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const bool inside = x >= 5 && x <= 26 && y >= 6 && y <= 25;  // pixel centres inside
      if (inside) inside_green += gl.rgba(x, y) == kGreen;
      else outside_red += gl.rgba(x, y) == kRed;
    }
  EXPECT_EQ(inside_green, 22 * 20);
  EXPECT_EQ(outside_red, 32 * 32 - 22 * 20);
}

TEST_F(OffsetFixture, RetainedListGeometryTakesTheOffsetCurrentAtTheCall) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  quad(0, 0, 32, 32, 0, 1, 0);
  glEndList();
  quad(0, 0, 32, 32, 1, 0, 0);
  glCallList(list);
  EXPECT_EQ(count(kRed), 32 * 32);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glCallList(list);
  EXPECT_EQ(count(kGreen), 32 * 32);
  glDeleteLists(list, 1);
}

TEST_F(OffsetFixture, HiddenLinesOverAFillPushedBack) {
  // The fill pass offset away from the viewer, then the same quad as lines: its edges
  // pass the depth test along their whole length.
  glPolygonOffset(1.0f, 1.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  quad(4.5f, 4.5f, 27.5f, 27.5f, 1, 0, 0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  quad(4.5f, 4.5f, 27.5f, 27.5f, 1, 1, 1);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  for (int i = 6; i <= 26; ++i) {
    EXPECT_EQ(gl.rgba(i, 4), kWhite) << "bottom edge at x = " << i;
    EXPECT_EQ(gl.rgba(i, 27), kWhite) << "top edge at x = " << i;
    EXPECT_EQ(gl.rgba(4, i), kWhite) << "left edge at y = " << i;
    EXPECT_EQ(gl.rgba(27, i), kWhite) << "right edge at y = " << i;
  }
  EXPECT_EQ(gl.rgba(16, 16), kRed);
  EXPECT_EQ(gl.rgba(1, 1), kBlack);
}

}  // namespace
}  // namespace softlight::test
