#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "softlight/error.hpp"
#include "softlight/mesh.hpp"

namespace softlight {

namespace {

// Accumulation is done in double: a vertex may be shared by thousands of faces of very
// different sizes, and float sums would lose the small ones and leave rounding residue
// where opposite faces cancel.
struct Vec3d {
  double x = 0, y = 0, z = 0;
};

Vec3d to_double(Vec3 v) { return {v.x, v.y, v.z}; }
Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d operator*(Vec3d a, double s) { return {a.x * s, a.y * s, a.z * s}; }
Vec3d& operator+=(Vec3d& a, Vec3d b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d cross(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(Vec3d a) { return std::sqrt(dot(a, a)); }

// Divides by the length rather than multiplying by its reciprocal, so an axis-aligned
// vector comes out as exactly 1 on its axis (y / |y| == 1, y * (1 / |y|) need not be).
Vec3 to_unit_float(Vec3d a, double len) {
  return {static_cast<float>(a.x / len), static_cast<float>(a.y / len),
          static_cast<float>(a.z / len)};
}

// A face counts as degenerate when its cross product is zero or not finite (collinear
// or coincident corners, or non-finite positions): it has no direction to contribute.
bool usable_length(double len) { return len > 0.0 && std::isfinite(len); }

// Interior angle between edges a and b, in radians. atan2(|a x b|, a.b) stays accurate
// for angles near 0 and pi, where acos(a.b / (|a||b|)) loses all precision (and can
// be fed a cosine slightly above 1).
double corner_angle(Vec3d a, Vec3d b) { return std::atan2(length(cross(a, b)), dot(a, b)); }

constexpr Vec3 kFallbackNormal{0, 0, 1};

}  // namespace

// Per vertex the weighted face normals are summed and the sum normalized. Where the sum
// vanishes although faces touch the vertex (faces that cancel, e.g. the two sides of a
// double-sided sheet), the vertex takes the unit normal of the first non-degenerate
// face (in index order) that uses it; a vertex touched by no non-degenerate face gets
// (0, 0, 1). Both keep every normal unit length, so lighting never sees a zero normal.
//
// "Vanishes" is relative: a sum shorter than kCancelTolerance times the sum of the
// lengths of its contributions is rounding residue with a meaningless direction.
void generate_smooth_normals(Mesh& mesh, NormalWeighting weighting) {
  mesh.validate();
  constexpr double kCancelTolerance = 1e-9;
  const std::size_t n = mesh.positions.size();
  std::vector<Vec3d> sum(n);
  std::vector<double> magnitude(n, 0.0);
  std::vector<Vec3> first_face_normal(n, Vec3{0, 0, 0});
  std::vector<bool> has_face(n, false);

  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vec3d p[3] = {to_double(mesh.positions[idx[0]]), to_double(mesh.positions[idx[1]]),
                        to_double(mesh.positions[idx[2]])};
    const Vec3d face = cross(p[1] - p[0], p[2] - p[0]);
    const double face_len = length(face);
    if (!usable_length(face_len)) continue;
    const Vec3d unit = face * (1.0 / face_len);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = idx[c];
      Vec3d contribution;
      double weight_len;
      if (weighting == NormalWeighting::kArea) {
        contribution = face;
        weight_len = face_len;
      } else {
        const double angle = corner_angle(p[(c + 1) % 3] - p[c], p[(c + 2) % 3] - p[c]);
        contribution = unit * angle;
        weight_len = angle;
      }
      sum[v] += contribution;
      magnitude[v] += weight_len;
      if (!has_face[v]) {
        has_face[v] = true;
        first_face_normal[v] = to_unit_float(face, face_len);
      }
    }
  }

  mesh.normals.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const double len = length(sum[v]);
    if (usable_length(len) && len > kCancelTolerance * magnitude[v]) {
      mesh.normals[v] = to_unit_float(sum[v], len);
    } else if (has_face[v]) {
      mesh.normals[v] = first_face_normal[v];
    } else {
      mesh.normals[v] = kFallbackNormal;
    }
  }
}

void generate_flat_normals(Mesh& mesh) {
  mesh.validate();
  const std::size_t count = mesh.indices.size();
  // The new indices run 0 .. count - 1 and must fit in 32 bits.
  if (count > std::size_t{std::numeric_limits<std::uint32_t>::max()} + 1) {
    throw LimitError("generate_flat_normals: " + std::to_string(count) +
                     " unwelded vertices do not fit in 32-bit indices");
  }
  const bool has_texcoords = !mesh.texcoords.empty();
  const bool has_colors = !mesh.colors.empty();

  Mesh flat;
  flat.positions.resize(count);
  flat.normals.resize(count);
  if (has_texcoords) flat.texcoords.resize(count);
  if (has_colors) flat.colors.resize(count);
  flat.indices.resize(count);

  for (std::size_t t = 0; t + 2 < count; t += 3) {
    const Vec3 p0 = mesh.positions[mesh.indices[t]];
    const Vec3 p1 = mesh.positions[mesh.indices[t + 1]];
    const Vec3 p2 = mesh.positions[mesh.indices[t + 2]];
    const Vec3d face = cross(to_double(p1) - to_double(p0), to_double(p2) - to_double(p0));
    const double face_len = length(face);
    const Vec3 normal = usable_length(face_len) ? to_unit_float(face, face_len) : kFallbackNormal;
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t src = mesh.indices[t + c];
      const std::size_t dst = t + c;
      flat.positions[dst] = mesh.positions[src];
      flat.normals[dst] = normal;
      if (has_texcoords) flat.texcoords[dst] = mesh.texcoords[src];
      if (has_colors) flat.colors[dst] = mesh.colors[src];
      flat.indices[dst] = static_cast<std::uint32_t>(dst);
    }
  }
  mesh = std::move(flat);
}

}  // namespace softlight

namespace softlight {

namespace {

// A unit vector orthogonal to the unit vector n.
Vec3 any_orthogonal(Vec3 n) {
  const Vec3 axis = std::fabs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 t = axis - n * dot(axis, n);
  const float len = length(t);
  return len > 0.0f ? t * (1.0f / len) : Vec3{1, 0, 0};
}

}  // namespace

std::vector<Vec4> generate_tangents(const Mesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  std::vector<Vec3> tan(nv, Vec3{0, 0, 0}), bit(nv, Vec3{0, 0, 0});
  const bool uv = mesh.texcoords.size() == nv;
  for (std::size_t t = 0; uv && t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vec3 e1 = mesh.positions[i[1]] - mesh.positions[i[0]];
    const Vec3 e2 = mesh.positions[i[2]] - mesh.positions[i[0]];
    const Vec2 d1 = mesh.texcoords[i[1]] - mesh.texcoords[i[0]];
    const Vec2 d2 = mesh.texcoords[i[2]] - mesh.texcoords[i[0]];
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::fabs(det) > 1e-20f) || !std::isfinite(det)) continue;
    const float r = 1.0f / det;
    // e1 = T d1.u + B d1.v, e2 = T d2.u + B d2.v.
    const Vec3 T = (e1 * d2.y - e2 * d1.y) * r;
    const Vec3 B = (e2 * d1.x - e1 * d2.x) * r;
    if (!std::isfinite(T.x + T.y + T.z + B.x + B.y + B.z)) continue;
    for (std::uint32_t k : i) {
      tan[k] = tan[k] + T;
      bit[k] = bit[k] + B;
    }
  }
  std::vector<Vec4> out(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const Vec3 n = mesh.normals.size() == nv ? normalize(mesh.normals[v]) : Vec3{0, 0, 1};
    Vec3 t = tan[v] - n * dot(n, tan[v]);
    const float len = length(t);
    if (!(len > 1e-12f) || !std::isfinite(len)) {
      const Vec3 f = any_orthogonal(n);
      out[v] = {f.x, f.y, f.z, 1.0f};
      continue;
    }
    t = t * (1.0f / len);
    const float w = dot(cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f;
    out[v] = {t.x, t.y, t.z, w};
  }
  return out;
}

}  // namespace softlight
