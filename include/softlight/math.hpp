// Small fixed-size vector and matrix types used throughout softlight.
//
// Conventions:
// - Right-handed coordinates; the eye looks down -z in eye space (as in OpenGL).
// - Mat4 is stored column-major, m[column][row], the same memory layout that
//   glLoadMatrixf takes, and multiplies column vectors: v' = M * v.
// - Transforms are named by the spaces they map between, e.g. eye_from_model.
#pragma once

#include <cmath>
#include <cstdint>

namespace softlight {

struct Vec2 {
  float x = 0, y = 0;
};

struct Vec3 {
  float x = 0, y = 0, z = 0;
  constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

struct Vec4 {
  float x = 0, y = 0, z = 0, w = 0;
  constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
  constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w)); }
  constexpr Vec3 xyz() const { return {x, y, z}; }
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator*(Vec2 a, float s) { return {a.x * s, a.y * s}; }

constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(float s, Vec3 a) { return {a.x * s, a.y * s, a.z * s}; }
constexpr Vec3 operator*(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
constexpr Vec3 operator/(Vec3 a, float s) { return {a.x / s, a.y / s, a.z / s}; }
constexpr Vec3& operator+=(Vec3& a, Vec3 b) { a = a + b; return a; }
constexpr Vec3& operator-=(Vec3& a, Vec3 b) { a = a - b; return a; }
constexpr Vec3& operator*=(Vec3& a, float s) { a = a * s; return a; }
constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

constexpr Vec4 operator+(Vec4 a, Vec4 b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
constexpr Vec4 operator-(Vec4 a, Vec4 b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
constexpr Vec4 operator*(Vec4 a, float s) { return {a.x * s, a.y * s, a.z * s, a.w * s}; }
constexpr bool operator==(Vec4 a, Vec4 b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

constexpr float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr float dot(Vec4 a, Vec4 b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 a) { return std::sqrt(dot(a, a)); }
// Returns a unit vector, or the zero vector when `a` has zero (or non-finite) length.
inline Vec3 normalize(Vec3 a) {
  float len2 = dot(a, a);
  if (!(len2 > 0.0f) || !std::isfinite(len2)) return {0, 0, 0};
  return a * (1.0f / std::sqrt(len2));
}
constexpr Vec3 lerp(Vec3 a, Vec3 b, float t) { return a + (b - a) * t; }
constexpr Vec4 to_vec4(Vec3 v, float w) { return {v.x, v.y, v.z, w}; }

// 3x3 matrix, column-major m[column][row].
struct Mat3 {
  float m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  constexpr Vec3 operator*(Vec3 v) const {
    return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z};
  }
};

// 4x4 matrix, column-major m[column][row] (OpenGL memory layout).
struct Mat4 {
  float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

  static constexpr Mat4 identity() { return Mat4{}; }
  // From 16 numbers in column-major order (glLoadMatrixf layout).
  static Mat4 from_column_major(const float* v);
  // From 16 numbers in row-major order (as a matrix is written on paper).
  static Mat4 from_row_major(const float* v);

  constexpr Vec4 operator*(Vec4 v) const {
    return {m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z + m[3][0] * v.w,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z + m[3][1] * v.w,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z + m[3][2] * v.w,
            m[0][3] * v.x + m[1][3] * v.y + m[2][3] * v.z + m[3][3] * v.w};
  }
  // Transforms a point (w = 1) and drops w (no division): for affine matrices.
  constexpr Vec3 transform_point(Vec3 p) const { return ((*this) * to_vec4(p, 1.0f)).xyz(); }
  // Transforms a direction (w = 0).
  constexpr Vec3 transform_vector(Vec3 d) const { return ((*this) * to_vec4(d, 0.0f)).xyz(); }
  constexpr Mat3 upper3x3() const {
    Mat3 r;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) r.m[c][k] = m[c][k];
    return r;
  }
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Mat4 transpose(const Mat4& a);
// General inverse by cofactors; returns false (and leaves `out` unchanged) when singular.
bool invert(const Mat4& a, Mat4& out);
Mat3 transpose(const Mat3& a);
bool invert(const Mat3& a, Mat3& out);
// The normal matrix: inverse-transpose of the upper 3x3 of `model`. Normals transform by
// it so they stay perpendicular to surfaces under non-uniform scale. A singular upper
// 3x3 yields the cofactor matrix (the inverse-transpose up to a scale), which still
// gives the right direction after normalization, or zero normals when rank < 2.
Mat3 normal_matrix(const Mat4& model);

Mat4 translate(Vec3 t);
Mat4 scale(Vec3 s);
// Rotation by `degrees` about `axis` (need not be unit length), right-handed (glRotate).
Mat4 rotate(float degrees, Vec3 axis);
// Eye-from-world matrix for a camera at `eye` looking at `target` (gluLookAt).
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
// Clip-from-eye matrices, as glFrustum / gluPerspective / glOrtho define them.
Mat4 perspective(float fov_y_degrees, float aspect, float near_plane, float far_plane);
Mat4 frustum(float left, float right, float bottom, float top, float near_plane, float far_plane);
Mat4 orthographic(float left, float right, float bottom, float top, float near_plane,
                  float far_plane);

constexpr float kPi = 3.14159265358979323846f;
constexpr float radians(float deg) { return deg * (kPi / 180.0f); }

}  // namespace softlight
