#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include "mesh_checks.hpp"
#include "softlight/error.hpp"
#include "softlight/mesh.hpp"

namespace softlight {
namespace {

using test::face_cross;
using test::length;
using test::to_double;

constexpr NormalWeighting kBothWeightings[] = {NormalWeighting::kArea, NormalWeighting::kAngle};

void expect_vec_near(Vec3 actual, Vec3 expected, float tolerance, const std::string& what) {
  EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
  EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
  EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

// Merges vertices with identical positions, dropping the other attributes.
Mesh weld_by_position(const Mesh& in) {
  Mesh out;
  std::map<std::tuple<float, float, float>, std::uint32_t> seen;
  for (std::uint32_t i : in.indices) {
    const Vec3 p = in.positions[i];
    auto [it, inserted] = seen.emplace(std::make_tuple(p.x, p.y, p.z),
                                       static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) out.positions.push_back(p);
    out.indices.push_back(it->second);
  }
  return out;
}

// A vertex O at the origin shared by three faces that meet at right angles, like a cube
// corner, but with one face much larger than the other two:
//   big   (O, (4,0,0), (0,4,0)):  cross = (4,0,0) x (0,4,0) = (0,0,16), area 8
//   small (O, (0,1,0), (0,0,1)):  cross = (0,1,0) x (0,0,1) = (1,0,0),  area 1/2
//   small (O, (0,0,1), (1,0,0)):  cross = (0,0,1) x (1,0,0) = (0,1,0),  area 1/2
// Every corner angle at O is 90 degrees.
Mesh uneven_corner() {
  Mesh m;
  m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}};
  m.indices = {0, 1, 2, 0, 3, 4, 0, 4, 5};
  return m;
}

TEST(SmoothNormals, AreaAndAngleWeightingDifferOnUnevenCorner) {
  // Area: the sum of the crosses is (1, 1, 16); |(1,1,16)| = sqrt(1 + 1 + 256) = sqrt(258).
  Mesh area = uneven_corner();
  generate_smooth_normals(area, NormalWeighting::kArea);
  const float s258 = std::sqrt(258.0f);
  expect_vec_near(area.normals[0], {1 / s258, 1 / s258, 16 / s258}, 1e-6f, "area");

  // Angle: (pi/2) * ((0,0,1) + (1,0,0) + (0,1,0)), normalized: (1, 1, 1) / sqrt(3).
  Mesh angle = uneven_corner();
  generate_smooth_normals(angle, NormalWeighting::kAngle);
  const float s3 = std::sqrt(3.0f);
  expect_vec_near(angle.normals[0], {1 / s3, 1 / s3, 1 / s3}, 1e-6f, "angle");

  // The big face's outer corners (vertices 1 and 2) touch only that face.
  for (Mesh* m : {&area, &angle}) {
    EXPECT_EQ(m->normals[1], (Vec3{0, 0, 1}));
    EXPECT_EQ(m->normals[2], (Vec3{0, 0, 1}));
  }
}

TEST(SmoothNormals, AngleWeightingIgnoresTessellation) {
  // The big face of uneven_corner() split through (4,4,0) into (O,(4,0,0),(4,4,0)) and
  // (O,(4,4,0),(0,4,0)): each has a 45 degree corner at O and cross (0,0,16).
  Mesh m = uneven_corner();
  m.positions.push_back({4, 4, 0});
  m.indices = {0, 1, 6, 0, 6, 2, 0, 3, 4, 0, 4, 5};
  Mesh angle = m;
  generate_smooth_normals(angle, NormalWeighting::kAngle);
  // (pi/4 + pi/4) (0,0,1) + (pi/2) (1,0,0) + (pi/2) (0,1,0): still (1,1,1) / sqrt(3).
  const float s3 = std::sqrt(3.0f);
  expect_vec_near(angle.normals[0], {1 / s3, 1 / s3, 1 / s3}, 1e-6f, "angle");
  // Area now doubles the big face: (1, 1, 32) / sqrt(1 + 1 + 1024).
  Mesh area = m;
  generate_smooth_normals(area, NormalWeighting::kArea);
  const float s1026 = std::sqrt(1026.0f);
  expect_vec_near(area.normals[0], {1 / s1026, 1 / s1026, 32 / s1026}, 1e-6f, "area");
}

TEST(SmoothNormals, FlatGridGivesExactlyThePlaneNormal) {
  for (NormalWeighting w : kBothWeightings) {
    Mesh plane = make_plane(3.0f, 2.0f, 5, 4);
    plane.normals.clear();
    generate_smooth_normals(plane, w);
    ASSERT_EQ(plane.normals.size(), plane.positions.size());
    for (const Vec3& n : plane.normals) EXPECT_EQ(n, (Vec3{0, 1, 0}));

    // An irregular grid in z = 0: uneven spacing does not tilt the normal.
    Mesh grid;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        grid.positions.push_back({static_cast<float>(i) + 0.37f * ((i * 7 + j * 3) % 5) / 5.0f,
                                  static_cast<float>(j) + 0.29f * ((i * 2 + j * 5) % 4) / 4.0f,
                                  0.0f});
    for (std::uint32_t j = 0; j < 3; ++j)
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t a = j * 4 + i;
        grid.indices.insert(grid.indices.end(), {a, a + 1, a + 5, a, a + 5, a + 4});
      }
    generate_smooth_normals(grid, w);
    for (const Vec3& n : grid.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
  }
}

TEST(SmoothNormals, DegenerateFacesContributeNothing) {
  for (NormalWeighting w : kBothWeightings) {
    Mesh reference = uneven_corner();
    generate_smooth_normals(reference, w);

    Mesh m = uneven_corner();
    m.positions.push_back({8, 0, 0});              // 6: collinear with O and (4,0,0)
    m.positions.push_back({NAN, 0, 0});            // 7: non-finite
    m.indices.insert(m.indices.end(), {0, 3, 3,    // repeated vertex
                                       0, 1, 6,    // collinear corners
                                       0, 7, 1});  // non-finite corner
    generate_smooth_normals(m, w);
    for (std::size_t v = 0; v < 6; ++v) EXPECT_EQ(m.normals[v], reference.normals[v]) << v;
    // Vertices touched only by degenerate faces fall back to +z.
    EXPECT_EQ(m.normals[6], (Vec3{0, 0, 1}));
    EXPECT_EQ(m.normals[7], (Vec3{0, 0, 1}));
  }
}

TEST(SmoothNormals, CancellingFacesFallBackToFirstFace) {
  for (NormalWeighting w : kBothWeightings) {
    // The same triangle wound both ways: the weighted sums cancel exactly.
    Mesh m;
    m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 3, 0}};
    m.indices = {0, 1, 2, 0, 2, 1};
    generate_smooth_normals(m, w);
    for (const Vec3& n : m.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
    // Reversing the triangle order makes the other face the first.
    m.indices = {0, 2, 1, 0, 1, 2};
    generate_smooth_normals(m, w);
    for (const Vec3& n : m.normals) EXPECT_EQ(n, (Vec3{0, 0, -1}));
  }
}

TEST(SmoothNormals, UnreferencedVertexGetsPlusZ) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, -1}, {5, 5, 5}};
  m.indices = {0, 1, 2};  // faces +y: (1,0,0) x (0,0,-1) = (0,1,0)
  generate_smooth_normals(m);
  EXPECT_EQ(m.normals[0], (Vec3{0, 1, 0}));
  EXPECT_EQ(m.normals[3], (Vec3{0, 0, 1}));
}

TEST(SmoothNormals, ReplacesExistingNormals) {
  Mesh m = make_plane(1.0f, 1.0f, 2, 2);
  for (Vec3& n : m.normals) n = {1, 0, 0};
  generate_smooth_normals(m);
  for (const Vec3& n : m.normals) EXPECT_EQ(n, (Vec3{0, 1, 0}));
}

TEST(SmoothNormals, AngleWeightingGivesDiagonalCubeCorners) {
  // Each cube corner meets three faces at 90 degrees in total per face however the face
  // is triangulated, so the angle-weighted normal is (+-1, +-1, +-1) / sqrt(3).
  Mesh cube = weld_by_position(make_cube(2.0f));
  ASSERT_EQ(cube.vertex_count(), 8u);
  generate_smooth_normals(cube, NormalWeighting::kAngle);
  const float k = 1.0f / std::sqrt(3.0f);
  for (std::size_t v = 0; v < 8; ++v) {
    const Vec3 p = cube.positions[v];
    expect_vec_near(cube.normals[v], Vec3{p.x, p.y, p.z} * k, 1e-6f, "corner");
  }
}

TEST(SmoothNormals, SphereApproachesAnalyticNormals) {
  // Away from the seam and the poles each vertex is surrounded by faces on all sides,
  // so the averaged normal is close to the true one. Area weighting is pulled toward
  // the larger faces on the equator side, most on the ring next to a pole (about 1.3
  // degrees at 48 x 24); angle weighting balances the faces by their corner angles and
  // stays within about 0.15 degrees everywhere.
  const int segments = 48, rings = 24;
  auto worst_cosine = [&](NormalWeighting w) {
    Mesh sphere = make_uv_sphere(1.5f, segments, rings);
    const Mesh analytic = sphere;
    generate_smooth_normals(sphere, w);
    test::expect_unit_normals(sphere);
    double worst = 1.0;
    for (std::size_t v = 0; v < sphere.vertex_count(); ++v) {
      const Vec2 uv = sphere.texcoords[v];
      if (uv.x == 0.0f || uv.x == 1.0f || uv.y == 0.0f || uv.y == 1.0f) continue;
      worst =
          std::min(worst, test::dot(to_double(sphere.normals[v]), to_double(analytic.normals[v])));
    }
    return worst;
  };
  const double degree = std::numbers::pi / 180.0;
  const double area = worst_cosine(NormalWeighting::kArea);
  const double angle = worst_cosine(NormalWeighting::kAngle);
  EXPECT_GT(area, std::cos(1.5 * degree));
  EXPECT_GT(angle, std::cos(0.2 * degree));
  EXPECT_GT(angle, area);
}

TEST(SmoothNormals, RejectsInvalidMeshUnchanged) {
  Mesh m = uneven_corner();
  m.indices[2] = 99;
  const Mesh before = m;
  EXPECT_THROW(generate_smooth_normals(m), InputError);
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.indices, before.indices);
}

// Two triangles over four vertices: triangle 0 faces +z, triangle 1 faces +x.
Mesh two_faced_mesh() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.texcoords = {{0.1f, 0.2f}, {0.3f, 0.4f}, {0.5f, 0.6f}, {0.7f, 0.8f}};
  m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 0.5f}};
  m.indices = {0, 1, 2,   // (1,0,0) x (0,1,0) = (0,0,1)
               3, 0, 2};  // (0,0,-1) x (0,1,-1) = (0*-1 - -1*1, -1*0 - 0*-1, 0) = (1,0,0)
  return m;
}

TEST(FlatNormals, UnweldsAndKeepsAttributes) {
  const Mesh in = two_faced_mesh();
  Mesh m = in;
  generate_flat_normals(m);
  ASSERT_EQ(m.vertex_count(), 6u);
  ASSERT_EQ(m.triangle_count(), 2u);
  ASSERT_EQ(m.texcoords.size(), 6u);
  ASSERT_EQ(m.colors.size(), 6u);
  EXPECT_NO_THROW(m.validate());
  for (std::uint32_t k = 0; k < 6; ++k) {
    EXPECT_EQ(m.indices[k], k);
    const std::uint32_t src = in.indices[k];
    EXPECT_EQ(m.positions[k], in.positions[src]);
    EXPECT_EQ(m.texcoords[k].x, in.texcoords[src].x);
    EXPECT_EQ(m.texcoords[k].y, in.texcoords[src].y);
    EXPECT_EQ(m.colors[k], in.colors[src]);
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[k], (Vec3{0, 0, 1}));
  for (int k = 3; k < 6; ++k) EXPECT_EQ(m.normals[k], (Vec3{1, 0, 0}));
}

TEST(FlatNormals, AbsentAttributesStayAbsent) {
  Mesh m = two_faced_mesh();
  m.texcoords.clear();
  m.colors.clear();
  generate_flat_normals(m);
  EXPECT_EQ(m.vertex_count(), 6u);
  EXPECT_TRUE(m.texcoords.empty());
  EXPECT_TRUE(m.colors.empty());
}

TEST(FlatNormals, NormalsEqualFaceNormalsOnSphere) {
  Mesh m = make_uv_sphere(1.0f, 12, 7);
  const std::size_t triangles = m.triangle_count();
  generate_flat_normals(m);
  ASSERT_EQ(m.vertex_count(), 3 * triangles);
  ASSERT_EQ(m.triangle_count(), triangles);
  test::expect_unit_normals(m);
  for (std::size_t t = 0; t < triangles; ++t) {
    const test::Vec3d face = face_cross(m, t);
    const double len = length(face);
    for (int c = 0; c < 3; ++c) {
      const Vec3 n = m.normals[3 * t + c];
      EXPECT_NEAR(n.x, face.x / len, 1e-6);
      EXPECT_NEAR(n.y, face.y / len, 1e-6);
      EXPECT_NEAR(n.z, face.z / len, 1e-6);
    }
  }
  // Every vertex now has one face, so smooth normals by index reproduce the flat ones.
  Mesh smooth = m;
  generate_smooth_normals(smooth);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    expect_vec_near(smooth.normals[v], m.normals[v], 1e-6f, "vertex " + std::to_string(v));
  }
}

TEST(FlatNormals, DegenerateFaceGetsPlusZ) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {NAN, 0, 0}};
  m.indices = {0, 1, 2, 0, 3, 1};
  generate_flat_normals(m);
  for (const Vec3& n : m.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
}

TEST(FlatNormals, RejectsInvalidMeshUnchanged) {
  Mesh m = two_faced_mesh();
  m.colors.pop_back();
  const Mesh before = m;
  EXPECT_THROW(generate_flat_normals(m), InputError);
  EXPECT_EQ(m.vertex_count(), before.vertex_count());
  EXPECT_EQ(m.indices, before.indices);
}

}  // namespace
}  // namespace softlight
