// Shared checks for the geometry tests. Geometry is recomputed in double from the
// mesh's float data, so the checks measure the mesh, not their own rounding.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>

#include "softlight/error.hpp"
#include "softlight/mesh.hpp"

namespace softlight::test {

struct Vec3d {
  double x = 0, y = 0, z = 0;
};
inline Vec3d to_double(Vec3 v) { return {v.x, v.y, v.z}; }
inline Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3d cross(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3d a) { return std::sqrt(dot(a, a)); }

inline std::array<Vec3d, 3> corners(const Mesh& mesh, std::size_t t) {
  return {to_double(mesh.positions[mesh.indices[3 * t]]),
          to_double(mesh.positions[mesh.indices[3 * t + 1]]),
          to_double(mesh.positions[mesh.indices[3 * t + 2]])};
}

// (p1 - p0) x (p2 - p0): twice the area, pointing to the counter-clockwise side.
inline Vec3d face_cross(const Mesh& mesh, std::size_t t) {
  const auto p = corners(mesh, t);
  return cross(p[1] - p[0], p[2] - p[0]);
}

// Divergence theorem with F = x / 3: the volume enclosed by a closed, outward-wound
// surface is the sum over its triangles of p0 . (p1 x p2) / 6 (the signed volume of
// the tetrahedron from the origin to the triangle).
inline double signed_volume(const Mesh& mesh) {
  double sum = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto p = corners(mesh, t);
    sum += dot(p[0], cross(p[1], p[2]));
  }
  return sum / 6.0;
}

inline double total_area(const Mesh& mesh) {
  double sum = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) sum += 0.5 * length(face_cross(mesh, t));
  return sum;
}

inline void expect_unit_normals(const Mesh& mesh, double tolerance = 1e-6) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
    EXPECT_NEAR(length(to_double(mesh.normals[v])), 1.0, tolerance) << "vertex " << v;
  }
}

// Every vertex normal lies on the side the triangle's winding points to, and no
// triangle is degenerate.
inline void expect_normals_follow_winding(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3d face = face_cross(mesh, t);
    const double len = length(face);
    ASSERT_GT(len, 0.0) << "triangle " << t << " is degenerate";
    for (std::size_t c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[3 * t + c];
      EXPECT_GT(dot(face, to_double(mesh.normals[v])) / len, 0.0)
          << "triangle " << t << " corner " << c << " (vertex " << v << ")";
    }
  }
}

inline void expect_texcoords_in_unit_square(const Mesh& mesh) {
  ASSERT_EQ(mesh.texcoords.size(), mesh.positions.size());
  for (std::size_t v = 0; v < mesh.texcoords.size(); ++v) {
    const Vec2 uv = mesh.texcoords[v];
    EXPECT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f)
        << "vertex " << v << " has texcoord (" << uv.x << ", " << uv.y << ")";
  }
}

// A closed, consistently wound surface uses every edge once in each direction.
// Vertices are matched by exact position, so seams and duplicated poles must coincide
// bit for bit (otherwise the rasterizer could leave cracks along them).
inline void expect_watertight(const Mesh& mesh) {
  using Key = std::array<float, 3>;
  auto key = [&](std::uint32_t v) {
    const Vec3 p = mesh.positions[v];
    return Key{p.x, p.y, p.z};
  };
  std::map<std::pair<Key, Key>, int> directed;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    for (std::size_t c = 0; c < 3; ++c) {
      ++directed[{key(mesh.indices[i + c]), key(mesh.indices[i + (c + 1) % 3])}];
    }
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    const int reverse_count = reverse == directed.end() ? 0 : reverse->second;
    if (count != 1 || reverse_count != 1) ++bad;
  }
  EXPECT_EQ(bad, 0) << "directed edges without exactly one partner, out of " << directed.size();
}

// Runs `f` and expects an InputError whose message contains every one of `parts`.
inline void expect_input_error(const std::function<void()>& f,
                               std::initializer_list<std::string_view> parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (std::string_view part : parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "message \"" << message << "\" lacks \"" << part << "\"";
    }
  }
}

}  // namespace softlight::test
