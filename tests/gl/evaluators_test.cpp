// Evaluators (GL 1.1 section 5.1). Expected values come from the Bernstein form
// computed here directly, p(u) = sum_i C(n, i) t^i (1 - t)^(n - i) P_i with
// t = (u - u1) / (u2 - u1) and the binomial C(n, i) from its product formula, not
// from any recurrence the implementation uses; automatic normals from central
// differences of that form. Evaluated points are observed by drawing them as
// one-pixel points in a window-coordinate projection, colours and normals through the
// pixel they give (unlit: the colour; lit with GL_NORMALIZE under a light along +z:
// 255 n_z). Meshes are compared with the spec's equivalent glBegin/glEvalCoord loops
// drawn into a second image.
#include <cmath>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

double binomial(int n, int i) {
  double r = 1;
  for (int k = 1; k <= i; ++k) r = r * (n - i + k) / k;
  return r;
}

// The Bernstein form of `order` points of k values at t in [0, 1]; component x.
double bezier1(const float* points, int k, int order, double t, int x) {
  const int n = order - 1;
  double s = 0;
  for (int i = 0; i <= n; ++i)
    s += binomial(n, i) * std::pow(t, i) * std::pow(1 - t, n - i) * points[i * k + x];
  return s;
}

// The same for a uorder x vorder patch, point (i, j) at (i * vorder + j) * k.
double bezier2(const float* points, int k, int uorder, int vorder, double s, double t, int x) {
  double r = 0;
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      r += binomial(uorder - 1, i) * std::pow(s, i) * std::pow(1 - s, uorder - 1 - i) *
           binomial(vorder - 1, j) * std::pow(t, j) * std::pow(1 - t, vorder - 1 - j) *
           points[(i * vorder + j) * k + x];
  return r;
}

struct Lit {
  int x, y;
  std::array<int, 4> rgba;
};

class Evaluators : public ::testing::Test {
 public:
  GlContext gl{32, 32};
  void SetUp() override {
    gl.pixel_projection();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  // The pixels that are not black, after rendering.
  std::vector<Lit> lit() {
    std::vector<Lit> out;
    for (int y = 0; y < gl.height; ++y)
      for (int x = 0; x < gl.width; ++x) {
        auto p = gl.rgba(x, y);
        if (p[0] || p[1] || p[2]) out.push_back({x, y, p});
      }
    return out;
  }
  std::vector<std::uint8_t> image() {
    glFinish();
    return gl.buffer;
  }
  // The single pixel a point at window (x, y) covers.
  void expect_point_at(double x, double y) {
    auto pixels = lit();
    ASSERT_EQ(pixels.size(), 1u) << "at " << x << ", " << y;
    EXPECT_LE(std::abs(pixels[0].x + 0.5 - x), 0.5 + 1e-4);
    EXPECT_LE(std::abs(pixels[0].y + 0.5 - y), 0.5 + 1e-4);
  }
};

// A cubic through the window, on the domain [2, 6].
constexpr float kCurve[4][3] = {{4, 4, 0}, {10, 28, 0}, {22, 28, 0}, {28, 5, 0}};

TEST_F(Evaluators, Vertex3CurveMatchesBernstein) {
  glMap1f(GL_MAP1_VERTEX_3, 2, 6, 3, 4, &kCurve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  for (float u : {2.0f, 2.7f, 3.9f, 5.1f, 6.0f}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord1f(u);
    glEnd();
    const double t = (u - 2.0) / 4.0;
    expect_point_at(bezier1(&kCurve[0][0], 3, 4, t, 0), bezier1(&kCurve[0][0], 3, 4, t, 1));
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Evaluators, Vertex4DividesByTheEvaluatedW) {
  // Homogeneous points: the vertex is (x, y, z, w) of the Bernstein form, drawn at x/w, y/w.
  const float points[3][4] = {{8, 8, 0, 2}, {40, 60, 0, 2}, {30, 4, 0, 1}};
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &points[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glEnable(GL_MAP1_VERTEX_3);  // VERTEX_4 takes precedence
  for (float u : {0.0f, 0.3f, 0.6f, 1.0f}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord1f(u);
    glEnd();
    const double w = bezier1(&points[0][0], 4, 3, u, 3);
    expect_point_at(bezier1(&points[0][0], 4, 3, u, 0) / w, bezier1(&points[0][0], 4, 3, u, 1) / w);
  }
}

TEST_F(Evaluators, ColorMapColoursTheVertexOnly) {
  const float colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0.5f, 1}, {0.2f, 0.2f, 1, 1}};
  const float at[1][3] = {{16.5f, 16.5f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, &at[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, &colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  for (double u : {0.0, 0.4, 1.0}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord1d(u);
    glEnd();
    auto p = gl.rgba(16, 16);
    for (int x = 0; x < 3; ++x)
      EXPECT_NEAR(p[x], bezier1(&colors[0][0], 4, 3, u, x) * 255, 1.0) << u << " " << x;
  }
  // The current colour is not changed by the evaluation (section 5.1).
  GLfloat current[4];
  glGetFloatv(GL_CURRENT_COLOR, current);
  EXPECT_FLOAT_EQ(current[0], 0.25f);
  EXPECT_FLOAT_EQ(current[1], 0.5f);
  EXPECT_FLOAT_EQ(current[2], 0.75f);
}

TEST_F(Evaluators, WithoutAVertexMapNothingIsIssued) {
  const float colors[2][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}};
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &colors[0][0]);
  glEnable(GL_MAP1_COLOR_4);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glVertex2f(16.5f, 16.5f);  // takes the current colour, white
  glEnd();
  EXPECT_EQ(gl.rgba(16, 16), rgb255(1, 1, 1));
  EXPECT_EQ(lit().size(), 1u);
}

// Lit with GL_NORMALIZE, a white directional light along +z and a white diffuse
// material without ambient: the pixel is 255 max(n_z / |n|, 0).
void light_along_z() {
  const float dir[4] = {0, 0, 1, 0}, black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
}

TEST_F(Evaluators, NormalMapLightsTheVertexOnly) {
  const float normals[2][3] = {{0, 0, 1}, {1, 0, 0.5f}};
  const float at[1][3] = {{16.5f, 16.5f, 0}};
  light_along_z();
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, &at[0][0]);
  glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &normals[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_NORMAL);
  glNormal3f(0, 1, 0);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  // n = (0.5, 0, 0.75): n_z / |n| = 0.75 / sqrt(0.8125).
  EXPECT_NEAR(gl.rgba(16, 16)[0], 255 * 0.75 / std::sqrt(0.8125), 1.0);
  GLfloat current[3];
  glGetFloatv(GL_CURRENT_NORMAL, current);
  EXPECT_FLOAT_EQ(current[1], 1.0f);
}

// A 2x2 checker texture of red, green, blue and white, sampled at the nearest texel.
void checker_texture(GLenum target) {
  const GLubyte texels[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  if (target == GL_TEXTURE_1D)
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  else
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(target);
}

TEST_F(Evaluators, TextureCoordinateMapsOfEachSize) {
  const float at[1][3] = {{16.5f, 16.5f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, &at[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  checker_texture(GL_TEXTURE_2D);
  // Each map is linear from its first point to its second: at u = 0.75 a quarter of
  // the first plus three quarters of the second.
  struct Case {
    GLenum target;
    int k;
    float points[8];
    std::array<int, 4> expected;
  };
  const Case cases[] = {
      // s = 0.75, t = 0 (a one-coordinate map leaves t = 0): texel (1, 0), green.
      {GL_MAP1_TEXTURE_COORD_1, 1, {0, 1}, rgb255(0, 1, 0)},
      // (s, t) = (0.25, 0.75): texel (0, 1), blue.
      {GL_MAP1_TEXTURE_COORD_2, 2, {1, 0, 0, 1}, rgb255(0, 0, 1)},
      // (0.75, 0.75, 0.5): texel (1, 1), white.
      {GL_MAP1_TEXTURE_COORD_3, 3, {0, 0, 0.5f, 1, 1, 0.5f}, rgb255(1, 1, 1)},
      // (1.5, 0.25, 0, 2) projects to (0.75, 0.125): texel (1, 0), green.
      {GL_MAP1_TEXTURE_COORD_4, 4, {0, 1, 0, 2, 2, 0, 0, 2}, rgb255(0, 1, 0)},
  };
  for (const Case& k : cases) {
    glMap1f(k.target, 0, 1, k.k, 2, k.points);
    glEnable(k.target);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.75f);
    glEnd();
    // The largest enabled map is the one used (the ones before stay enabled).
    EXPECT_EQ(gl.rgba(16, 16), k.expected) << k.k;
  }
  GLfloat current[4];
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, current);
  EXPECT_FLOAT_EQ(current[0], 0.0f);
  EXPECT_FLOAT_EQ(current[3], 1.0f);
}

TEST_F(Evaluators, IndexMapLeavesTheCurrentIndex) {
  const float at[1][3] = {{16.5f, 16.5f, 0}};
  const float index[2] = {3, 9};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, &at[0][0]);
  glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, index);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_INDEX);
  glIndexf(5);
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEnd();
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 5.0f);
  EXPECT_EQ(lit().size(), 1u);
}

// A 3 x 4 patch (u order 3, v order 4) over the window, on the domain [0, 2] x [1, 3].
std::vector<float> patch(int k) {
  std::vector<float> p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      const float w = k == 4 ? 1.0f + 0.25f * float(i + j) : 1.0f;
      p.insert(p.end(), {w * (4 + 11.0f * float(i)), w * (5 + 7.0f * float(j)),
                         w * 0.3f * float((i * 2 + j) % 3 - 1)});
      if (k == 4) p.push_back(w);
    }
  return p;
}

TEST_F(Evaluators, Vertex3PatchMatchesBernstein) {
  const std::vector<float> p = patch(3);
  glMap2f(GL_MAP2_VERTEX_3, 0, 2, 12, 3, 1, 3, 3, 4, p.data());
  glEnable(GL_MAP2_VERTEX_3);
  for (auto [u, v] : {std::pair{0.0f, 1.0f}, {0.7f, 1.4f}, {1.3f, 2.9f}, {2.0f, 3.0f}}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    const float uv[2] = {u, v};
    glEvalCoord2fv(uv);
    glEnd();
    const double s = u / 2.0, t = (v - 1.0) / 2.0;
    expect_point_at(bezier2(p.data(), 3, 3, 4, s, t, 0), bezier2(p.data(), 3, 3, 4, s, t, 1));
  }
}

// The automatic normal against central differences of the Bernstein form: for
// VERTEX_4 the differences are those of (x, y, z) / w.
void expect_auto_normal(Evaluators& test, int k) {
  const std::vector<float> p = patch(k);
  light_along_z();
  glEnable(GL_AUTO_NORMAL);
  const GLenum target = k == 4 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
  glMap2f(target, 0, 1, 4 * k, 3, 0, 1, k, 4, p.data());
  glEnable(target);
  auto point = [&](double s, double t, int x) {
    return bezier2(p.data(), k, 3, 4, s, t, x) / (k == 4 ? bezier2(p.data(), k, 3, 4, s, t, 3) : 1.0);
  };
  for (auto [s, t] : {std::pair{0.3, 0.4}, {0.6, 0.8}, {0.5, 0.2}}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord2d(s, t);
    glEnd();
    const double h = 1e-5;
    double du[3], dv[3];
    for (int x = 0; x < 3; ++x) {
      du[x] = (point(s + h, t, x) - point(s - h, t, x)) / (2 * h);
      dv[x] = (point(s, t + h, x) - point(s, t - h, x)) / (2 * h);
    }
    const double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2],
                         du[0] * dv[1] - du[1] * dv[0]};
    const double nz = n[2] / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    ASSERT_GT(nz, 0.1);  // the cases face the light, so the point is lit
    const auto pixels = test.lit();
    ASSERT_EQ(pixels.size(), 1u);
    EXPECT_LE(std::abs(pixels[0].x + 0.5 - point(s, t, 0)), 0.5 + 1e-4);
    EXPECT_NEAR(pixels[0].rgba[0], 255 * nz, 1.0) << k << " " << s << " " << t;
  }
}

TEST_F(Evaluators, AutoNormalOfVertex3) { expect_auto_normal(*this, 3); }
TEST_F(Evaluators, AutoNormalOfVertex4) { expect_auto_normal(*this, 4); }

TEST_F(Evaluators, AutoNormalTakesPrecedenceOverTheNormalMap) {
  const std::vector<float> p = patch(3);
  const float sideways[1][3] = {{1, 0, 0}};
  glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 0, 1, 3, 1, &sideways[0][0]);
  glEnable(GL_MAP2_NORMAL);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 3, 0, 1, 3, 4, p.data());
  glEnable(GL_MAP2_VERTEX_3);
  light_along_z();
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  EXPECT_EQ(lit().size(), 0u);  // the sideways normal: n_z = 0
  glEnable(GL_AUTO_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.5f, 0.5f);
  glEnd();
  EXPECT_EQ(lit().size(), 1u);
}

class Meshes : public Evaluators {
 protected:
  void SetUp() override {
    Evaluators::SetUp();
    const float colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 0, 1}}};
    p = patch(3);
    glMap2f(GL_MAP2_VERTEX_3, 0, 2, 12, 3, 1, 3, 3, 4, p.data());
    glMap2f(GL_MAP2_COLOR_4, 0, 2, 8, 2, 1, 3, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMap1f(GL_MAP1_VERTEX_3, 2, 6, 3, 4, &kCurve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 2, 6, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(9, 2.5f, 5.5f);
    glMapGrid2f(7, 0.1f, 1.9f, 5, 1.2f, 2.8f);
  }
  std::vector<std::uint8_t> drawn(void (*draw)()) {
    glClear(GL_COLOR_BUFFER_BIT);
    draw();
    return image();
  }
  std::vector<float> p;
};

float grid(int i, float a, float b, int n) { return float(i) * ((b - a) / float(n)) + a; }
void coord1(int i) { glEvalCoord1f(grid(i, 2.5f, 5.5f, 9)); }
void coord2(int i, int j) { glEvalCoord2f(grid(i, 0.1f, 1.9f, 7), grid(j, 1.2f, 2.8f, 5)); }

TEST_F(Meshes, EvalMesh1IsItsEquivalentCode) {
  for (GLenum mode : {GL_LINE, GL_POINT}) {
    const auto mesh =
        drawn(mode == GL_LINE ? +[] { glEvalMesh1(GL_LINE, 1, 8); } : +[] { glEvalMesh1(GL_POINT, 1, 8); });
    const auto loop = drawn(mode == GL_LINE ? +[] {
      glBegin(GL_LINE_STRIP);
      for (int i = 1; i <= 8; ++i) coord1(i);
      glEnd();
    } : +[] {
      glBegin(GL_POINTS);
      for (int i = 1; i <= 8; ++i) coord1(i);
      glEnd();
    });
    EXPECT_EQ(mesh, loop) << mode;
    EXPECT_NE(mesh, drawn(+[] {})) << mode;
  }
  // glEvalPoint1 is glEvalCoord1 at the grid point.
  EXPECT_EQ(drawn(+[] {
              glBegin(GL_LINE_STRIP);
              for (int i = 0; i <= 9; ++i) glEvalPoint1(i);
              glEnd();
            }),
            drawn(+[] { glEvalMesh1(GL_LINE, 0, 9); }));
}

void point2(int i, int j) { glEvalPoint2(i, j); }

// The spec's code for glEvalMesh2(GL_FILL, 1, 6, 0, 4), each grid point issued by `at`.
template <void (*at)(int, int)>
void fill_rows() {
  for (int j = 0; j < 4; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 1; i <= 6; ++i) {
      at(i, j);
      at(i, j + 1);
    }
    glEnd();
  }
}

TEST_F(Meshes, EvalMesh2FillIsQuadStripsAlongU) {
  const auto mesh = drawn(+[] { glEvalMesh2(GL_FILL, 1, 6, 0, 4); });
  EXPECT_EQ(mesh, drawn(fill_rows<coord2>));
  EXPECT_EQ(mesh, drawn(fill_rows<point2>));
  EXPECT_NE(mesh, drawn(+[] {}));
}

TEST_F(Meshes, EvalMesh2LineAndPoint) {
  const auto lines = drawn(+[] { glEvalMesh2(GL_LINE, 0, 7, 1, 5); });
  EXPECT_EQ(lines, drawn(+[] {
              for (int j = 1; j <= 5; ++j) {
                glBegin(GL_LINE_STRIP);
                for (int i = 0; i <= 7; ++i) coord2(i, j);
                glEnd();
              }
              for (int i = 0; i <= 7; ++i) {
                glBegin(GL_LINE_STRIP);
                for (int j = 1; j <= 5; ++j) coord2(i, j);
                glEnd();
              }
            }));
  const auto points = drawn(+[] { glEvalMesh2(GL_POINT, 0, 7, 1, 5); });
  EXPECT_EQ(points, drawn(+[] {
              glBegin(GL_POINTS);
              for (int j = 1; j <= 5; ++j)
                for (int i = 0; i <= 7; ++i) coord2(i, j);
              glEnd();
            }));
  EXPECT_NE(points, lines);
}

TEST_F(Meshes, CompiledIntoAList) {
  const auto immediate = drawn(+[] {
    glEvalMesh2(GL_FILL, 0, 7, 0, 5);
    glEvalMesh1(GL_LINE, 0, 9);
  });
  const GLuint list = glGenLists(1);
  ASSERT_EQ(list, 1u);  // the list the drawing below calls
  glNewList(list, GL_COMPILE);
  glMapGrid2f(7, 0.1f, 1.9f, 5, 1.2f, 2.8f);
  glEvalMesh2(GL_FILL, 0, 7, 0, 5);
  glEvalMesh1(GL_LINE, 0, 9);
  glBegin(GL_POINTS);
  glEvalCoord2f(1, 2);
  glEvalPoint1(3);
  glEvalPoint2(1, 1);
  glEnd();
  glEndList();
  glMapGrid2f(3, 0, 1, 3, 0, 1);  // the list sets the grid again
  const auto listed = drawn(+[] { glCallList(1); });
  EXPECT_EQ(get_int(GL_MAP2_GRID_SEGMENTS), 7);
  EXPECT_NE(listed, drawn(+[] {}));
  // The list adds three points to the immediate drawing; every pixel lit there is lit here.
  int differing = 0;
  for (std::size_t i = 0; i < listed.size(); ++i) differing += listed[i] != immediate[i];
  EXPECT_LE(differing, 3 * 4);
  glDeleteLists(list, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Evaluators, MapsAreCopiedAtCallTimeAndIntoLists) {
  float points[2][3] = {{1, 2, 3}, {4, 5, 6}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &points[0][0]);
  points[0][0] = 100;
  GLfloat coeff[6];
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
  EXPECT_EQ(coeff[0], 1.0f);

  // A stride of 5 values: the points are gathered from every fifth double.
  const double spaced[10] = {7, 8, 9, -1, -1, 10, 11, 12, -1, -1};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap1d(GL_MAP1_VERTEX_3, -1, 1, 5, 2, spaced);
  glEndList();
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
  EXPECT_EQ(coeff[0], 1.0f);  // GL_COMPILE did not execute it
  glCallList(list);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
  EXPECT_EQ(std::vector<float>(coeff, coeff + 6), (std::vector<float>{7, 8, 9, 10, 11, 12}));
  GLdouble domain[2];
  glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN, domain);
  EXPECT_EQ(domain[0], -1.0);
  EXPECT_EQ(domain[1], 1.0);
  glDeleteLists(list, 1);

  // A 2D map with both strides larger than k.
  const float grid2[2][3][4] = {{{1, 2, 3, 0}, {4, 5, 6, 0}, {7, 8, 9, 0}},
                                {{10, 11, 12, 0}, {13, 14, 15, 0}, {16, 17, 18, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 2, 0, 1, 4, 3, &grid2[0][0][0]);
  GLint order[2];
  glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
  EXPECT_EQ(order[0], 2);
  EXPECT_EQ(order[1], 3);
  GLfloat c2[18];
  glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, c2);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(c2[i], float(i + 1));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(EvaluatorState, InitialValuesAndQueries) {
  GlContext gl;
  EXPECT_EQ(get_int(GL_MAX_EVAL_ORDER), 30);
  for (GLenum first : {GL_MAP1_COLOR_4, GL_MAP2_COLOR_4})
    for (GLenum t = first; t <= first + 8; ++t) EXPECT_FALSE(glIsEnabled(t)) << t;
  EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
  GLfloat v[4];
  glGetFloatv(GL_MAP1_GRID_DOMAIN, v);
  EXPECT_EQ(v[0], 0.0f);
  EXPECT_EQ(v[1], 1.0f);
  EXPECT_EQ(get_int(GL_MAP1_GRID_SEGMENTS), 1);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, v);
  EXPECT_EQ(std::vector<float>(v, v + 4), (std::vector<float>{0, 1, 0, 1}));
  GLint segments[2];
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
  EXPECT_EQ(segments[0], 1);
  EXPECT_EQ(segments[1], 1);
  // Table 6.23's initial control points: order 1, domain [0, 1].
  glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, v);
  EXPECT_EQ(std::vector<float>(v, v + 4), (std::vector<float>{1, 1, 1, 1}));
  glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, v);
  EXPECT_EQ(std::vector<float>(v, v + 4), (std::vector<float>{0, 0, 0, 1}));
  glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, v);
  EXPECT_EQ(std::vector<float>(v, v + 3), (std::vector<float>{0, 0, 1}));
  GLint order[2] = {-1, -1};
  glGetMapiv(GL_MAP2_INDEX, GL_ORDER, order);
  EXPECT_EQ(order[0], 1);
  EXPECT_EQ(order[1], 1);
  glGetMapfv(GL_MAP2_TEXTURE_COORD_3, GL_DOMAIN, v);
  EXPECT_EQ(std::vector<float>(v, v + 4), (std::vector<float>{0, 1, 0, 1}));

  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glEnable(GL_AUTO_NORMAL);
  EXPECT_TRUE(glIsEnabled(GL_MAP2_TEXTURE_COORD_2));
  EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_MAP2_TEXTURE_COORD_2, &b);
  EXPECT_TRUE(b);
  glMapGrid2d(4, -1, 1, 6, 2, 3);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
  EXPECT_EQ(segments[1], 6);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

constexpr float kPoints[8] = {1, 2, 3, 4, 5, 6, 7, 8};

TEST(EvaluatorState, ErrorsChangeNothing) {
  GlContext gl;
  const float* pts = kPoints;
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 1, 3, 1, pts);
  glMapGrid1f(3, 0, 1);
  glMapGrid2f(3, 0, 1, 3, 0, 1);
  auto coeff1 = [] {
    GLfloat c[6];
    glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, c);
    return std::vector<float>(c, c + 6);
  };
  auto order2 = [] {
    GLint o[2];
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, o);
    return std::vector<int>(o, o + 2);
  };
  const auto c1 = coeff1();
  const auto o2 = order2();
  auto expect = [&](GLenum error, const char* what) {
    EXPECT_EQ(glGetError(), error) << what;
    EXPECT_EQ(coeff1(), c1) << what;
    EXPECT_EQ(order2(), o2) << what;
    EXPECT_EQ(get_int(GL_MAP1_GRID_SEGMENTS), 3) << what;
    EXPECT_EQ(get_int(GL_MAP2_GRID_SEGMENTS), 3) << what;
  };
  struct Case {
    GLenum error;
    const char* what;
    void (*call)();
  };
  const Case cases[] = {
      {GL_INVALID_ENUM, "1D map of a 2D target", +[] { glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, kPoints); }},
      {GL_INVALID_ENUM, "not a map", +[] { glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, kPoints); }},
      {GL_INVALID_VALUE, "u1 == u2", +[] { glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, kPoints); }},
      {GL_INVALID_VALUE, "stride < k", +[] { glMap1d(GL_MAP1_VERTEX_3, 0, 1, 2, 2, nullptr); }},
      {GL_INVALID_VALUE, "order 0", +[] { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, kPoints); }},
      {GL_INVALID_VALUE, "order above GL_MAX_EVAL_ORDER",
       +[] { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, kPoints); }},
      {GL_INVALID_ENUM, "2D map of a 1D target",
       +[] { glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 1, 0, 1, 3, 1, kPoints); }},
      {GL_INVALID_VALUE, "v1 == v2", +[] { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 2, 2, 3, 1, kPoints); }},
      {GL_INVALID_VALUE, "vstride < k", +[] { glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 1, 2, 1, nullptr); }},
      {GL_INVALID_VALUE, "ustride < k", +[] { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 1, 0, 1, 3, 1, kPoints); }},
      {GL_INVALID_VALUE, "vorder above the maximum",
       +[] { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 1, 0, 1, 3, 31, kPoints); }},
      {GL_INVALID_VALUE, "uorder 0", +[] { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 0, 0, 1, 3, 1, kPoints); }},
      {GL_INVALID_VALUE, "grid of 0 segments", +[] { glMapGrid1f(0, 0, 1); }},
      {GL_INVALID_VALUE, "negative grid", +[] { glMapGrid1d(-2, 0, 1); }},
      {GL_INVALID_VALUE, "2D grid of 0 v segments", +[] { glMapGrid2f(2, 0, 1, 0, 0, 1); }},
      {GL_INVALID_VALUE, "2D grid of 0 u segments", +[] { glMapGrid2d(0, 0, 1, 2, 0, 1); }},
      {GL_INVALID_ENUM, "glEvalMesh1(GL_FILL)", +[] { glEvalMesh1(GL_FILL, 0, 1); }},
      {GL_INVALID_ENUM, "glEvalMesh2 mode", +[] { glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1); }},
  };
  for (const Case& k : cases) {
    k.call();
    expect(k.error, k.what);
  }
  GLfloat out[4] = {-5, -5, -5, -5};
  glGetMapfv(GL_TEXTURE_2D, GL_COEFF, out);
  expect(GL_INVALID_ENUM, "glGetMap target");
  glGetMapiv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, reinterpret_cast<GLint*>(out));
  expect(GL_INVALID_ENUM, "glGetMap query");
  GLdouble outd[2];
  glGetMapdv(GL_MAP2_COLOR_4 + 9, GL_ORDER, outd);
  expect(GL_INVALID_ENUM, "past the last 2D map");
  EXPECT_EQ(out[0], -5.0f);

  // Between glBegin and glEnd only glEvalCoord and glEvalPoint are allowed.
  glBegin(GL_POINTS);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts + 2);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 3, 1, pts + 2);
  glMapGrid1f(5, 0, 1);
  glMapGrid2f(5, 0, 1, 5, 0, 1);
  glEvalMesh1(GL_POINT, 0, 1);
  glEvalMesh2(GL_POINT, 0, 1, 0, 1);
  glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, out);
  glEvalCoord1f(0.5f);
  glEvalCoord2f(0.5f, 0.5f);
  glEvalPoint1(1);
  glEvalPoint2(1, 1);
  glEnd();
  expect(GL_INVALID_OPERATION, "inside glBegin/glEnd");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(EvaluatorState, ListedErrorsRaiseWhenExecuted) {
  GlContext gl;
  const float pts[6] = {1, 2, 3, 4, 5, 6};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, pts);  // stride < k
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCallList(list);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 1);
  glDeleteLists(list, 1);
}

TEST(EvaluatorState, EvalBitSavesEnablesAndGrids) {
  GlContext gl;
  const float pts[6] = {1, 2, 3, 4, 5, 6};
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(4, 0, 2);
  glPushAttrib(GL_EVAL_BIT);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid1f(9, 1, 3);
  glMapGrid2f(5, 0, 1, 6, 0, 1);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);  // maps belong to no group
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_FALSE(glIsEnabled(GL_MAP2_NORMAL));
  EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
  EXPECT_EQ(get_int(GL_MAP1_GRID_SEGMENTS), 4);
  EXPECT_EQ(get_int(GL_MAP2_GRID_SEGMENTS), 1);
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 2);
  // The enable group holds the map enables too, not the grids.
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid1f(2, 0, 1);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_MAP2_COLOR_4));
  EXPECT_EQ(get_int(GL_MAP1_GRID_SEGMENTS), 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softlight::test
