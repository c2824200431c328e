#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <ostream>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "mesh_checks.hpp"
#include "softlight/mesh.hpp"

namespace softlight {
namespace {

using std::numbers::pi;
using test::expect_input_error;
using test::to_double;

// Exact volumes of the polyhedra the shape functions build (not of the smooth solids).
//
// Every shape but the cube is a polygonal "revolution": a profile polygon P in the
// half-plane (rho = distance from the y axis, y), copied into n meridian planes
// 2 pi / n apart, with corresponding points joined by straight chords (each band of
// quads is made of planar isosceles trapezoids, so the faces are exactly these chords).
// Between two meridians at -a and +a (a = pi / n) a point of P at distance rho spans a
// chord of length 2 rho sin a, perpendicular to the bisecting plane, through the point
// (rho cos a, y) of that plane. The wedge's section by the bisecting plane is P squeezed
// by cos a along rho, so
//   wedge volume = integral over the section of 2 rho' tan a dA'
//                = 2 tan a cos^2 a * integral over P of rho dA = sin 2a * I,
//   I = integral over P of rho dA,  and  volume = n sin(2 pi / n) * I.
// (As n grows n sin(2 pi / n) -> 2 pi: Pappus's theorem.)
double revolved_volume(int n, double integral_rho_dA) {
  return n * std::sin(2 * pi / n) * integral_rho_dA;
}

// I for the profile between heights y0 and y1 with rho varying linearly from rho0 to
// rho1, against the axis: integral of rho^2 / 2 dy
//   = (y1 - y0) (rho0^2 + rho0 rho1 + rho1^2) / 6.
double band_integral(double y0, double rho0, double y1, double rho1) {
  return (y1 - y0) * (rho0 * rho0 + rho0 * rho1 + rho1 * rho1) / 6.0;
}

double sphere_polyhedron_volume(double r, int segments, int rings) {
  double integral = 0;
  for (int i = 0; i < rings; ++i) {
    const double t0 = pi * i / rings, t1 = pi * (i + 1) / rings;
    integral +=
        band_integral(-r * std::cos(t0), r * std::sin(t0), -r * std::cos(t1), r * std::sin(t1));
  }
  return revolved_volume(segments, integral);
}

// A regular polygon with n sides and circumradius r has area (n / 2) r^2 sin(2 pi / n).
double polygon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2 * pi / n); }

double cylinder_polyhedron_volume(double r, double h, int n) { return polygon_area(n, r) * h; }

// Profile: the triangle (0, -h/2), (r, -h/2), (0, h/2); I = r^2 h / 6.
double cone_polyhedron_volume(double r, double h, int n) {
  return revolved_volume(n, band_integral(-h / 2, r, h / 2, 0.0));
}

// Profile: the regular m-gon of circumradius r centred at rho = R; I = area * R.
double torus_polyhedron_volume(double big, double small, int n, int m) {
  return revolved_volume(n, polygon_area(m, small) * big);
}

struct ShapeCase {
  std::string name;
  std::function<Mesh()> make;
  std::size_t vertices;
  std::size_t triangles;
  bool closed;
  double volume;  // of the polyhedron, when closed
};

std::vector<ShapeCase> shape_cases() {
  return {
      // 2 * 32 pole copies + 15 rings of 33; 2 * 32 * 15 triangles.
      {"Sphere", [] { return make_uv_sphere(2.0f, 32, 16); }, 559, 960, true,
       sphere_polyhedron_volume(2.0, 32, 16)},
      // An odd ring count has no equator ring.
      {"SphereOddRings", [] { return make_uv_sphere(0.75f, 7, 5); }, 46, 56, true,
       sphere_polyhedron_volume(0.75, 7, 5)},
      // The smallest sphere is a triangular bipyramid: two pyramids of height r over an
      // equilateral triangle of circumradius r (area 3 sqrt(3) / 4 r^2), so
      // volume = 2 * (1/3) * (3 sqrt(3) / 4) r^2 * r = (sqrt(3) / 2) r^3.
      {"SphereMinimal", [] { return make_uv_sphere(1.0f, 3, 2); }, 10, 6, true,
       std::sqrt(3.0) / 2.0},
      {"Plane", [] { return make_plane(3.0f, 2.0f, 5, 4); }, 30, 40, false, 0},
      {"PlaneMinimal", [] { return make_plane(1.0f, 1.0f, 1, 1); }, 4, 2, false, 0},
      {"Cube", [] { return make_cube(2.0f); }, 24, 12, true, 8.0},
      {"CubeSmall", [] { return make_cube(0.3f); }, 24, 12, true, 0.3 * 0.3 * 0.3},
      // 2 side rows of 17, 2 caps of 1 + 16; 32 side and 32 cap triangles.
      {"Cylinder", [] { return make_cylinder(0.5f, 2.0f, 16); }, 68, 64, true,
       cylinder_polyhedron_volume(0.5, 2.0, 16)},
      {"CylinderMinimal", [] { return make_cylinder(1.0f, 1.0f, 3); }, 16, 12, true,
       cylinder_polyhedron_volume(1.0, 1.0, 3)},
      // 21 base-row vertices, 20 apex copies, 1 + 20 cap vertices; 20 + 20 triangles.
      {"Cone", [] { return make_cone(1.0f, 1.5f, 20); }, 62, 40, true,
       cone_polyhedron_volume(1.0, 1.5, 20)},
      {"ConeMinimal", [] { return make_cone(1.0f, 1.0f, 3); }, 11, 6, true,
       cone_polyhedron_volume(1.0, 1.0, 3)},
      // 65 * 33 vertices, 2 * 64 * 32 triangles.
      {"Torus", [] { return make_torus(2.0f, 0.5f, 64, 32); }, 2145, 4096, true,
       torus_polyhedron_volume(2.0, 0.5, 64, 32)},
      {"TorusMinimal", [] { return make_torus(2.0f, 1.0f, 3, 3); }, 16, 18, true,
       torus_polyhedron_volume(2.0, 1.0, 3, 3)},
  };
}

// Lets gtest name a failing case instead of dumping its bytes.
void PrintTo(const ShapeCase& shape, std::ostream* out) { *out << shape.name; }

class ShapeTest : public testing::TestWithParam<ShapeCase> {};

TEST_P(ShapeTest, HasExpectedCounts) {
  const Mesh m = GetParam().make();
  EXPECT_EQ(m.vertex_count(), GetParam().vertices);
  EXPECT_EQ(m.triangle_count(), GetParam().triangles);
  EXPECT_EQ(m.normals.size(), m.vertex_count());
  EXPECT_EQ(m.texcoords.size(), m.vertex_count());
  EXPECT_TRUE(m.colors.empty());
}

TEST_P(ShapeTest, IsValid) { EXPECT_NO_THROW(GetParam().make().validate()); }

TEST_P(ShapeTest, NormalsAreUnitLength) { test::expect_unit_normals(GetParam().make()); }

TEST_P(ShapeTest, NormalsAgreeWithWinding) {
  test::expect_normals_follow_winding(GetParam().make());
}

TEST_P(ShapeTest, TexcoordsInUnitSquare) {
  test::expect_texcoords_in_unit_square(GetParam().make());
}

TEST_P(ShapeTest, EveryVertexIsUsed) {
  const Mesh m = GetParam().make();
  std::vector<bool> used(m.vertex_count(), false);
  for (std::uint32_t i : m.indices) used[i] = true;
  for (std::size_t v = 0; v < used.size(); ++v) EXPECT_TRUE(used[v]) << "vertex " << v;
}

// The same properties for closed shapes only.
class ClosedShapeTest : public ShapeTest {};

TEST_P(ClosedShapeTest, IsWatertight) { test::expect_watertight(GetParam().make()); }

TEST_P(ClosedShapeTest, HasExpectedVolume) {
  const double expected = GetParam().volume;
  EXPECT_NEAR(test::signed_volume(GetParam().make()), expected, 2e-6 * expected);
}

std::string case_name(const testing::TestParamInfo<ShapeCase>& info) { return info.param.name; }

std::vector<ShapeCase> closed_shape_cases() {
  std::vector<ShapeCase> closed;
  for (ShapeCase& c : shape_cases())
    if (c.closed) closed.push_back(std::move(c));
  return closed;
}

INSTANTIATE_TEST_SUITE_P(Shapes, ShapeTest, testing::ValuesIn(shape_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Shapes, ClosedShapeTest, testing::ValuesIn(closed_shape_cases()),
                         case_name);

TEST(UvSphere, NormalsArePositionOverRadius) {
  const float r = 2.5f;
  const Mesh m = make_uv_sphere(r, 24, 12);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v], n = m.normals[v];
    EXPECT_NEAR(n.x, p.x / r, 1e-6) << v;
    EXPECT_NEAR(n.y, p.y / r, 1e-6) << v;
    EXPECT_NEAR(n.z, p.z / r, 1e-6) << v;
    EXPECT_NEAR(test::length(to_double(p)), r, 1e-6 * r) << v;
  }
}

TEST(UvSphere, IsMirrorSymmetricWithExactPolesAndEquator) {
  const float r = 1.25f;
  const Mesh m = make_uv_sphere(r, 10, 6);
  std::set<std::tuple<float, float, float>> points;
  for (const Vec3& p : m.positions) points.insert({p.x, p.y, p.z});
  int equator = 0;
  for (const Vec3& p : m.positions) {
    EXPECT_TRUE(points.count({p.x, -p.y, p.z})) << p.x << " " << p.y << " " << p.z;
    if (p.y == 0.0f) ++equator;
  }
  EXPECT_EQ(equator, 11);  // ring 3 of 6, with its seam copy
  EXPECT_TRUE(points.count({0.0f, r, 0.0f}));
  EXPECT_TRUE(points.count({0.0f, -r, 0.0f}));
}

// u runs counter-clockwise seen from +y (phi = 2 pi u, direction (cos phi, 0, -sin phi))
// and v from the south pole (0) to the north pole (1) by polar angle.
TEST(UvSphere, TexcoordsFollowAngles) {
  const Mesh m = make_uv_sphere(1.0f, 16, 8);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v];
    const Vec2 uv = m.texcoords[v];
    EXPECT_NEAR(uv.y, std::acos(std::clamp(-p.y, -1.0f, 1.0f)) / pi, 1e-5) << v;
    if (uv.y == 0.0f || uv.y == 1.0f) continue;  // the poles have no longitude
    double u = std::atan2(-p.z, p.x) / (2 * pi);
    if (u < 0) u += 1;
    if (uv.x == 1.0f && u < 0.5) u = 1;  // the seam's second copy
    EXPECT_NEAR(uv.x, u, 1e-6) << v;
  }
}

TEST(UvSphere, VolumeApproachesBall) {
  // Inscribed polyhedra fall short of 4/3 pi r^3, by O(1/segments^2 + 1/rings^2): the
  // wedges alone give n sin(2 pi / n) / (2 pi) = 1 - (2 pi / n)^2 / 6 + ..., which is
  // 1.0e-4 at n = 256, and the polygonal profile adds a term of the same order.
  const double ball = 4.0 / 3.0 * pi;
  auto shortfall = [&](int segments, int rings) {
    return (ball - test::signed_volume(make_uv_sphere(1.0f, segments, rings))) / ball;
  };
  const double coarse = shortfall(16, 8), fine = shortfall(64, 32), finer = shortfall(256, 128);
  EXPECT_GT(coarse, 0.0);
  EXPECT_GT(fine, 0.0);
  EXPECT_GT(finer, 0.0);
  // Four times the resolution: about sixteen times closer.
  EXPECT_LT(fine, coarse / 12);
  EXPECT_LT(finer, fine / 12);
  EXPECT_LT(finer, 5e-4);
}

TEST(Plane, LiesInYZeroFacingUp) {
  const float sx = 3.0f, sz = 2.0f;
  const Mesh m = make_plane(sx, sz, 6, 4);
  float min_x = 1e9f, max_x = -1e9f, min_z = 1e9f, max_z = -1e9f;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v];
    EXPECT_EQ(p.y, 0.0f);
    EXPECT_EQ(m.normals[v], (Vec3{0, 1, 0}));
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_z = std::min(min_z, p.z), max_z = std::max(max_z, p.z);
    // Seen from above with -z up the screen, u runs right and v runs up.
    EXPECT_NEAR(m.texcoords[v].x, p.x / sx + 0.5f, 1e-6) << v;
    EXPECT_NEAR(m.texcoords[v].y, 0.5f - p.z / sz, 1e-6) << v;
  }
  EXPECT_EQ(min_x, -sx / 2);
  EXPECT_EQ(max_x, sx / 2);
  EXPECT_EQ(min_z, -sz / 2);
  EXPECT_EQ(max_z, sz / 2);
  EXPECT_NEAR(test::total_area(m), sx * sz, 1e-5);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const test::Vec3d face = test::face_cross(m, t);
    EXPECT_EQ(face.x, 0.0);
    EXPECT_EQ(face.z, 0.0);
    EXPECT_GT(face.y, 0.0);
  }
}

TEST(Cube, FacesAreFlatAndOnTheSurface) {
  const float size = 3.0f, h = 1.5f;
  const Mesh m = make_cube(size);
  std::set<std::tuple<float, float, float>> normals;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v], n = m.normals[v];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::abs(p[k]), h) << v;
    // The normal is an axis and the vertex lies in the face plane it names.
    EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f) << v;
    EXPECT_EQ(dot(p, n), h) << v;
    normals.insert({n.x, n.y, n.z});
  }
  EXPECT_EQ(normals.size(), 6u);
  EXPECT_NEAR(test::total_area(m), 6 * size * size, 1e-4);
}

TEST(Cylinder, SideNormalsRadialCapNormalsFlat) {
  const float r = 0.8f, h = 2.0f;
  const Mesh m = make_cylinder(r, h, 12);
  int side = 0, cap = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v], n = m.normals[v];
    EXPECT_EQ(std::abs(p.y), h / 2) << v;
    if (n.y == 0.0f) {
      ++side;
      EXPECT_NEAR(n.x, p.x / r, 1e-6) << v;
      EXPECT_NEAR(n.z, p.z / r, 1e-6) << v;
    } else {
      ++cap;
      EXPECT_EQ(n, (Vec3{0, p.y > 0 ? 1.0f : -1.0f, 0})) << v;
    }
  }
  EXPECT_EQ(side, 26);
  EXPECT_EQ(cap, 26);
}

TEST(Cone, SideNormalsAreSlanted) {
  // Outward normal at angle phi: (h cos phi, r, -h sin phi) / sqrt(h^2 + r^2), i.e.
  // perpendicular to the slant line from the rim to the apex.
  const float r = 1.0f, h = 2.0f;
  const int segments = 8;
  const Mesh m = make_cone(r, h, segments);
  const double slant = std::sqrt(double{h} * h + double{r} * r);
  const Vec3 apex{0, h / 2, 0};
  int base_row = 0, apex_copies = 0, cap = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v], n = m.normals[v];
    if (n.y < 0) {
      ++cap;
      EXPECT_EQ(n, (Vec3{0, -1, 0}));
      EXPECT_EQ(p.y, -h / 2);
      continue;
    }
    EXPECT_NEAR(n.y, r / slant, 1e-6) << v;
    if (p == apex) {
      // One copy per segment, at the middle angle (2 j + 1) pi / segments.
      const double phi = (2 * apex_copies + 1) * pi / segments;
      EXPECT_NEAR(n.x, h / slant * std::cos(phi), 1e-6) << v;
      EXPECT_NEAR(n.z, -h / slant * std::sin(phi), 1e-6) << v;
      EXPECT_NEAR(m.texcoords[v].x, (apex_copies + 0.5) / segments, 1e-6) << v;
      ++apex_copies;
    } else {
      ++base_row;
      EXPECT_EQ(p.y, -h / 2);
      EXPECT_NEAR(dot(to_double(apex) - to_double(p), to_double(n)), 0.0, 1e-6) << v;
      EXPECT_NEAR(n.x, h / slant * p.x / r, 1e-6) << v;
      EXPECT_NEAR(n.z, h / slant * p.z / r, 1e-6) << v;
    }
  }
  EXPECT_EQ(base_row, segments + 1);
  EXPECT_EQ(apex_copies, segments);
  EXPECT_EQ(cap, segments + 1);
}

TEST(Torus, NormalsPointAwayFromTubeCentre) {
  const float big = 3.0f, small = 1.0f;
  const Mesh m = make_torus(big, small, 24, 12);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.positions[v], n = m.normals[v];
    const double rho = std::hypot(p.x, p.z);
    const test::Vec3d centre{big * p.x / rho, 0.0, big * p.z / rho};
    const test::Vec3d d = to_double(p) - centre;
    EXPECT_NEAR(test::length(d), small, 1e-5) << v;
    EXPECT_NEAR(n.x, d.x / small, 1e-5) << v;
    EXPECT_NEAR(n.y, d.y / small, 1e-5) << v;
    EXPECT_NEAR(n.z, d.z / small, 1e-5) << v;
  }
}

TEST(Torus, VolumeApproachesPappus) {
  // Solid torus: tube area pi r^2 swept along a circle of length 2 pi R. The polyhedron
  // replaces 2 pi by n sin(2 pi / n) and pi by (m / 2) sin(2 pi / m), each
  // 1 - x^2 / 6 + O(x^4) times the exact factor (x = 2 pi / n or 2 pi / m), so it falls
  // short by ((2 pi / n)^2 + (2 pi / m)^2) / 6 to within about 1e-6.
  const int n = 128, m = 64;
  const double big = 2.0, small = 0.5, pappus = 2 * pi * pi * big * small * small;
  const double shortfall = (pappus - test::signed_volume(make_torus(2.0f, 0.5f, n, m))) / pappus;
  const double x = 2 * pi / n, y = 2 * pi / m;
  EXPECT_NEAR(shortfall, (x * x + y * y) / 6, 1e-5);
}

TEST(Torus, AllowsSpindleTorus) {
  // Minor radius above major radius self-intersects but is still a valid mesh.
  EXPECT_NO_THROW(make_torus(0.5f, 1.0f, 8, 8).validate());
}

constexpr float kBadSizes[] = {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(),
                               -std::numeric_limits<float>::infinity()};

TEST(ShapeArguments, RejectSizesThatAreNotPositiveAndFinite) {
  for (float bad : kBadSizes) {
    SCOPED_TRACE(bad);
    expect_input_error([&] { make_uv_sphere(bad, 8, 4); }, {"make_uv_sphere", "radius"});
    expect_input_error([&] { make_plane(bad, 1, 1, 1); }, {"make_plane", "size_x"});
    expect_input_error([&] { make_plane(1, bad, 1, 1); }, {"make_plane", "size_z"});
    expect_input_error([&] { make_cube(bad); }, {"make_cube", "size"});
    expect_input_error([&] { make_cylinder(bad, 1, 8); }, {"make_cylinder", "radius"});
    expect_input_error([&] { make_cylinder(1, bad, 8); }, {"make_cylinder", "height"});
    expect_input_error([&] { make_cone(bad, 1, 8); }, {"make_cone", "radius"});
    expect_input_error([&] { make_cone(1, bad, 8); }, {"make_cone", "height"});
    expect_input_error([&] { make_torus(bad, 1, 8, 8); }, {"make_torus", "major_radius"});
    expect_input_error([&] { make_torus(2, bad, 8, 8); }, {"make_torus", "minor_radius"});
  }
  const float huge = std::numeric_limits<float>::max();
  expect_input_error([&] { make_torus(huge, huge, 8, 8); }, {"make_torus", "overflow"});
}

TEST(ShapeArguments, RejectTooFewSegments) {
  for (int bad : {INT_MIN, -1, 0, 2}) {
    SCOPED_TRACE(bad);
    expect_input_error([&] { make_uv_sphere(1, bad, 4); }, {"make_uv_sphere", "segments", "3"});
    expect_input_error([&] { make_cylinder(1, 1, bad); }, {"make_cylinder", "segments"});
    expect_input_error([&] { make_cone(1, 1, bad); }, {"make_cone", "segments"});
    expect_input_error([&] { make_torus(2, 1, bad, 8); }, {"make_torus", "major_segments"});
    expect_input_error([&] { make_torus(2, 1, 8, bad); }, {"make_torus", "minor_segments"});
  }
  for (int bad : {INT_MIN, -1, 0, 1}) {
    expect_input_error([&] { make_uv_sphere(1, 8, bad); }, {"make_uv_sphere", "rings", "2"});
  }
  for (int bad : {INT_MIN, -1, 0}) {
    expect_input_error([&] { make_plane(1, 1, bad, 1); }, {"make_plane", "div_x", "1"});
    expect_input_error([&] { make_plane(1, 1, 1, bad); }, {"make_plane", "div_z", "1"});
  }
}

TEST(ShapeArguments, RejectMoreThan2To26Vertices) {
  // These fail before allocating anything, so they are quick.
  expect_input_error([] { make_uv_sphere(1, 10000, 10000); },
                     {"make_uv_sphere", "segments", "rings", "67108864"});
  expect_input_error([] { make_uv_sphere(1, INT_MAX, INT_MAX); }, {"make_uv_sphere", "limit"});
  // 8193 * 8193 = 67125249 vertices, just over 2^26 = 67108864.
  expect_input_error([] { make_plane(1, 1, 8192, 8192); }, {"make_plane", "div_x", "div_z"});
  expect_input_error([] { make_cylinder(1, 1, 20'000'000); }, {"make_cylinder", "segments"});
  expect_input_error([] { make_cone(1, 1, 30'000'000); }, {"make_cone", "segments"});
  expect_input_error([] { make_torus(2, 1, 10000, 10000); },
                     {"make_torus", "major_segments", "minor_segments"});
  expect_input_error([] { make_torus(2, 1, INT_MAX, INT_MAX); }, {"make_torus", "limit"});
}

}  // namespace
}  // namespace softlight
