#include "softlight/math.hpp"

namespace softlight {

Mat4 Mat4::from_column_major(const float* v) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r.m[c][k] = v[c * 4 + k];
  return r;
}

Mat4 Mat4::from_row_major(const float* v) {
  Mat4 r;
  for (int row = 0; row < 4; ++row)
    for (int c = 0; c < 4; ++c) r.m[c][row] = v[row * 4 + c];
  return r;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[k][row] * b.m[c][k];
      r.m[c][row] = s;
    }
  return r;
}

Mat4 transpose(const Mat4& a) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r.m[c][k] = a.m[k][c];
  return r;
}

Mat3 transpose(const Mat3& a) {
  Mat3 r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) r.m[c][k] = a.m[k][c];
  return r;
}

bool invert(const Mat4& a, Mat4& out) {
  // Cofactor expansion in double precision; flat index i = column * 4 + row.
  double m[16], inv[16];
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) m[c * 4 + k] = a.m[c][k];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] +
           m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
           m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] +
           m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
            m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
           m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] +
           m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] -
           m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] +
            m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] +
           m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] -
           m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] +
            m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] -
            m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] -
           m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] +
           m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] -
            m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] +
            m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0.0 || !std::isfinite(det)) return false;
  double inv_det = 1.0 / det;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) out.m[c][k] = static_cast<float>(inv[c * 4 + k] * inv_det);
  return true;
}

namespace {
// Cofactor matrix C of a 3x3 matrix A (C[i][j] = signed minor), so that
// inverse(A)^T = C / det(A).
Mat3 cofactor(const Mat3& a) {
  auto e = [&](int row, int col) { return static_cast<double>(a.m[col][row]); };
  Mat3 c;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      int r0 = (row + 1) % 3, r1 = (row + 2) % 3;
      int c0 = (col + 1) % 3, c1 = (col + 2) % 3;
      // Cyclic index order makes the sign come out right without (-1)^(i+j).
      c.m[col][row] = static_cast<float>(e(r0, c0) * e(r1, c1) - e(r0, c1) * e(r1, c0));
    }
  return c;
}
double determinant(const Mat3& a) {
  auto e = [&](int row, int col) { return static_cast<double>(a.m[col][row]); };
  return e(0, 0) * (e(1, 1) * e(2, 2) - e(1, 2) * e(2, 1)) -
         e(0, 1) * (e(1, 0) * e(2, 2) - e(1, 2) * e(2, 0)) +
         e(0, 2) * (e(1, 0) * e(2, 1) - e(1, 1) * e(2, 0));
}
}  // namespace

bool invert(const Mat3& a, Mat3& out) {
  double det = determinant(a);
  if (det == 0.0 || !std::isfinite(det)) return false;
  Mat3 c = transpose(cofactor(a));
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      out.m[col][row] = static_cast<float>(c.m[col][row] / det);
  return true;
}

Mat3 normal_matrix(const Mat4& model) {
  Mat3 a = model.upper3x3();
  double det = determinant(a);
  Mat3 c = cofactor(a);  // = det * inverse(A)^T
  if (det != 0.0 && std::isfinite(det)) {
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row)
        c.m[col][row] = static_cast<float>(c.m[col][row] / det);
  }
  return c;
}

Mat4 translate(Vec3 t) {
  Mat4 r;
  r.m[3][0] = t.x;
  r.m[3][1] = t.y;
  r.m[3][2] = t.z;
  return r;
}

Mat4 scale(Vec3 s) {
  Mat4 r;
  r.m[0][0] = s.x;
  r.m[1][1] = s.y;
  r.m[2][2] = s.z;
  return r;
}

Mat4 rotate(float degrees, Vec3 axis) {
  Vec3 a = normalize(axis);
  Mat4 r;
  if (a == Vec3{0, 0, 0}) return r;
  float c = std::cos(radians(degrees)), s = std::sin(radians(degrees)), t = 1 - c;
  // glRotate's matrix, written row by row and stored column-major.
  r.m[0][0] = a.x * a.x * t + c;
  r.m[1][0] = a.x * a.y * t - a.z * s;
  r.m[2][0] = a.x * a.z * t + a.y * s;
  r.m[0][1] = a.y * a.x * t + a.z * s;
  r.m[1][1] = a.y * a.y * t + c;
  r.m[2][1] = a.y * a.z * t - a.x * s;
  r.m[0][2] = a.x * a.z * t - a.y * s;
  r.m[1][2] = a.y * a.z * t + a.x * s;
  r.m[2][2] = a.z * a.z * t + c;
  return r;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 f = normalize(target - eye);
  Vec3 s = normalize(cross(f, up));
  Vec3 u = cross(s, f);
  Mat4 r;
  r.m[0][0] = s.x;
  r.m[1][0] = s.y;
  r.m[2][0] = s.z;
  r.m[0][1] = u.x;
  r.m[1][1] = u.y;
  r.m[2][1] = u.z;
  r.m[0][2] = -f.x;
  r.m[1][2] = -f.y;
  r.m[2][2] = -f.z;
  r.m[3][0] = -dot(s, eye);
  r.m[3][1] = -dot(u, eye);
  r.m[3][2] = dot(f, eye);
  return r;
}

Mat4 frustum(float l, float r, float b, float t, float n, float f) {
  Mat4 m;
  m.m[0][0] = 2 * n / (r - l);
  m.m[1][1] = 2 * n / (t - b);
  m.m[2][0] = (r + l) / (r - l);
  m.m[2][1] = (t + b) / (t - b);
  m.m[2][2] = -(f + n) / (f - n);
  m.m[2][3] = -1;
  m.m[3][2] = -2 * f * n / (f - n);
  m.m[3][3] = 0;
  return m;
}

Mat4 perspective(float fov_y_degrees, float aspect, float n, float f) {
  float t = n * std::tan(radians(fov_y_degrees) * 0.5f);
  float r = t * aspect;
  return frustum(-r, r, -t, t, n, f);
}

Mat4 orthographic(float l, float r, float b, float t, float n, float f) {
  Mat4 m;
  m.m[0][0] = 2 / (r - l);
  m.m[1][1] = 2 / (t - b);
  m.m[2][2] = -2 / (f - n);
  m.m[3][0] = -(r + l) / (r - l);
  m.m[3][1] = -(t + b) / (t - b);
  m.m[3][2] = -(f + n) / (f - n);
  return m;
}

}  // namespace softlight
