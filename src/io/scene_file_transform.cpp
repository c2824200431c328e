// An object's "transform": {"translate", "rotate", "scale"} as T * R * S, or
// {"matrix": 16 numbers, row-major}; either way one that normals survive.
#include <cmath>
#include <limits>

#include "io/scene_file_parts.hpp"

namespace softlight::scene_schema {

namespace {

using scene_json::Kind;

constexpr std::string_view kTransformKeys[] = {"translate", "rotate", "scale", "matrix"};

// Finite, invertible as a whole, and with an upper 3x3 (which transforms normals)
// that is not nearly flat: |det| relative to the product of its column lengths (1 for
// a rotation, 0 for a projection onto a plane; Hadamard's inequality bounds it by 1)
// must exceed float precision.
bool invertible(const Mat4& m) {
  for (const auto& column : m.m)
    for (float x : column)
      if (!std::isfinite(x)) return false;
  Mat4 inverse;
  if (!invert(m, inverse)) return false;
  for (const auto& column : inverse.m)
    for (float x : column)
      if (!std::isfinite(x)) return false;
  double c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) c[i][k] = m.m[i][k];
  const double det = c[0][0] * (c[1][1] * c[2][2] - c[2][1] * c[1][2]) -
                     c[1][0] * (c[0][1] * c[2][2] - c[2][1] * c[0][2]) +
                     c[2][0] * (c[0][1] * c[1][2] - c[1][1] * c[0][2]);
  double lengths = 1;
  for (const auto& column : c)
    lengths *= std::sqrt(column[0] * column[0] + column[1] * column[1] + column[2] * column[2]);
  return lengths > 0 && std::abs(det) > 1e-7 * lengths;
}

Mat4 read_matrix(const Reader& r, const Node& matrix) {
  const auto e = r.numbers(matrix, "matrix", 16, 16, "an array of 16 numbers (row-major)");
  float values[16];
  for (int i = 0; i < 16; ++i) values[i] = static_cast<float>(e[i]->number);
  const Mat4 m = Mat4::from_row_major(values);
  if (!invertible(m)) r.fail(matrix, "\"matrix\" is singular");
  return m;
}

// "rotate": [x, y, z, degrees] about a non-zero axis.
Mat4 read_rotate(const Reader& r, const Node& n) {
  const auto e = r.numbers(n, "rotate", 4, 4, "an array [x, y, z, degrees] of 4 numbers");
  const Vec3 axis{static_cast<float>(e[0]->number), static_cast<float>(e[1]->number),
                  static_cast<float>(e[2]->number)};
  const float len2 = dot(axis, axis);
  if (!(len2 >= std::numeric_limits<float>::min()) || !std::isfinite(len2))
    r.fail(n, "\"rotate\" axis must not be zero-length");
  return rotate(static_cast<float>(e[3]->number), axis);
}

// "scale": one factor or three, none zero.
Vec3 read_scale(const Reader& r, const Node& n) {
  if (n.kind == Kind::kNumber) {
    const float k = r.real(n, "scale");
    if (k == 0.0f) r.fail(n, "\"scale\" must not be zero");
    return {k, k, k};
  }
  const auto e = r.numbers(n, "scale", 3, 3, "a number or an array of 3 numbers");
  Vec3 s{};
  for (int i = 0; i < 3; ++i) {
    if (e[i]->number == 0.0) r.fail(*e[i], "\"scale\" components must not be zero");
    s[i] = static_cast<float>(e[i]->number);
  }
  return s;
}

}  // namespace

Mat4 read_transform(const Reader& r, const Node& v) {
  r.object(v, "transform");
  r.check_keys(v, kTransformKeys, "transform");
  const Node* matrix = r.find(v, "matrix");
  if (matrix && v.count > 1) {
    // Report whichever of the conflicting keys comes second in the text.
    const Node& other = r.child(v, &r.child(v, 0) == matrix ? 1 : 0);
    const Node& later = other.key_offset > matrix->key_offset ? other : *matrix;
    r.fail_key(later, "\"matrix\" cannot be combined with \"translate\", \"rotate\" or \"scale\"");
  }
  if (matrix) return read_matrix(r, *matrix);
  Vec3 t{0, 0, 0}, s{1, 1, 1};
  Mat4 rotation = Mat4::identity();
  if (const Node* n = r.find(v, "translate")) t = r.vec3(*n, "translate");
  if (const Node* n = r.find(v, "rotate")) rotation = read_rotate(r, *n);
  if (const Node* n = r.find(v, "scale")) s = read_scale(r, *n);
  const Mat4 m = translate(t) * rotation * scale(s);
  if (!invertible(m)) r.fail(v, "\"transform\" is singular or too large");
  return m;
}

}  // namespace softlight::scene_schema
