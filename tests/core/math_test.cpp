// include/softlight/math.hpp: multiplication order, inversion, the camera and
// projection matrices, and the normal matrix. Expected values are worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "softlight/math.hpp"

namespace softlight {

inline void PrintTo(const Vec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}

namespace {

::testing::AssertionResult near3(Vec3 actual, Vec3 expected, float tol = 1e-5f) {
  for (int c = 0; c < 3; ++c) {
    if (!(std::fabs(actual[c] - expected[c]) <= tol)) {
      return ::testing::AssertionFailure()
             << "component " << c << ": actual " << actual[c] << ", expected " << expected[c];
    }
  }
  return ::testing::AssertionSuccess();
}

// Element at (row, column) as a matrix is written on paper.
float at(const Mat4& m, int row, int col) { return m.m[col][row]; }

::testing::AssertionResult near_matrix(const Mat4& a, const Mat4& b, float tol = 1e-5f) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!(std::fabs(at(a, r, c) - at(b, r, c)) <= tol)) {
        return ::testing::AssertionFailure() << "element (" << r << ", " << c << "): "
                                             << at(a, r, c) << " vs " << at(b, r, c);
      }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult near_matrix3(const Mat3& a, const Mat3& b, float tol = 1e-6f) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!(std::fabs(a.m[c][r] - b.m[c][r]) <= tol)) {
        return ::testing::AssertionFailure() << "element (" << r << ", " << c << "): "
                                             << a.m[c][r] << " vs " << b.m[c][r];
      }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------
// Layout and multiplication

TEST(Math, TranslationLivesInTheLastColumn) {
  // Column-major m[column][row] (glLoadMatrixf layout): the translation is column 3.
  Mat4 t = translate({1, 2, 3});
  EXPECT_EQ(t.m[3][0], 1);
  EXPECT_EQ(t.m[3][1], 2);
  EXPECT_EQ(t.m[3][2], 3);
  EXPECT_EQ(t.m[3][3], 1);
  EXPECT_TRUE(near3(t.transform_point({10, 20, 30}), {11, 22, 33}));
  EXPECT_TRUE(near3(t.transform_vector({10, 20, 30}), {10, 20, 30}));  // w = 0: unmoved
}

TEST(Math, RowAndColumnMajorConstructorsAreTransposes) {
  const float v[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  Mat4 r = Mat4::from_row_major(v);
  Mat4 c = Mat4::from_column_major(v);
  EXPECT_EQ(at(r, 0, 3), 4);   // first row, last column
  EXPECT_EQ(at(c, 3, 0), 4);   // fourth element of the first column
  EXPECT_TRUE(near_matrix(transpose(r), c, 0));
}

TEST(Math, ProductByHand) {
  // A = [1 2; 3 4] (+ identity), B = [5 6; 7 8] (+ 2 on z):
  //   A B = [1*5 + 2*7, 1*6 + 2*8; 3*5 + 4*7, 3*6 + 4*8] = [19 22; 43 50]
  //   B A = [5*1 + 6*3, 5*2 + 6*4; 7*1 + 8*3, 7*2 + 8*4] = [23 34; 31 46]
  const float a[16] = {1, 2, 0, 0, 3, 4, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float b[16] = {5, 6, 0, 0, 7, 8, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  const float ab[16] = {19, 22, 0, 0, 43, 50, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  const float ba[16] = {23, 34, 0, 0, 31, 46, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
  Mat4 A = Mat4::from_row_major(a), B = Mat4::from_row_major(b);
  EXPECT_TRUE(near_matrix(A * B, Mat4::from_row_major(ab), 0));
  EXPECT_TRUE(near_matrix(B * A, Mat4::from_row_major(ba), 0));
}

TEST(Math, TranslateTimesRotateRotatesFirst) {
  // M = T(1, 2, 3) R_z(90); M p = T (R p). R_z(90) maps (x, y) to (-y, x), so
  // p = (1, 0, 0) -> (0, 1, 0) -> (1, 3, 3).
  const Mat4 t = translate({1, 2, 3});
  const Mat4 r = rotate(90, {0, 0, 1});
  EXPECT_TRUE(near3((t * r).transform_point({1, 0, 0}), {1, 3, 3}));
  // The other order translates first: (2, 2, 3), then rotates: (-2, 2, 3).
  EXPECT_TRUE(near3((r * t).transform_point({1, 0, 0}), {-2, 2, 3}));
}

TEST(Math, RotateIsRightHanded) {
  // glRotate: a positive angle turns counter-clockwise looking down the axis at the origin.
  // R_x(90): y -> z; R_y(90): z -> x; R_z(90): x -> y.
  EXPECT_TRUE(near3(rotate(90, {1, 0, 0}).transform_vector({0, 1, 0}), {0, 0, 1}));
  EXPECT_TRUE(near3(rotate(90, {0, 1, 0}).transform_vector({0, 0, 1}), {1, 0, 0}));
  EXPECT_TRUE(near3(rotate(90, {0, 0, 1}).transform_vector({1, 0, 0}), {0, 1, 0}));
  // 120 degrees about (1, 1, 1) (any length) cycles the axes: x -> y -> z -> x.
  EXPECT_TRUE(near3(rotate(120, {2, 2, 2}).transform_vector({1, 0, 0}), {0, 1, 0}));
}

// ---------------------------------------------------------------------------------------
// Inversion

TEST(Math, InverseTimesMatrixIsIdentity) {
  // det = -22 (cofactor expansion along the first row), so invertible.
  const float general[16] = {2, 1, 0, 3,   //
                             0, 1, 4, 1,   //
                             1, 0, 1, 0,   //
                             0, 2, 0, 1};
  const Mat4 cases[] = {
      translate({1, -2, 3}),
      scale({2, 4, 0.5f}),
      rotate(30, {1, 2, 3}),
      translate({4, 5, 6}) * rotate(-70, {0, 1, 1}) * scale({3, 0.25f, 1}),
      Mat4::from_row_major(general),
      Mat4::from_column_major(general),
  };
  for (const Mat4& m : cases) {
    Mat4 inv;
    ASSERT_TRUE(invert(m, inv));
    EXPECT_TRUE(near_matrix(m * inv, Mat4::identity()));
    EXPECT_TRUE(near_matrix(inv * m, Mat4::identity()));
  }
}

TEST(Math, InverseOfSimpleTransformsByHand) {
  Mat4 inv;
  // T(t)^-1 = T(-t); S(s)^-1 = S(1/s).
  ASSERT_TRUE(invert(translate({1, -2, 3}), inv));
  EXPECT_TRUE(near_matrix(inv, translate({-1, 2, -3})));
  ASSERT_TRUE(invert(scale({2, 4, 0.5f}), inv));
  EXPECT_TRUE(near_matrix(inv, scale({0.5f, 0.25f, 2})));
  // A rotation's inverse is its transpose.
  const Mat4 r = rotate(30, {1, 2, 3});
  ASSERT_TRUE(invert(r, inv));
  EXPECT_TRUE(near_matrix(inv, transpose(r), 1e-6f));
}

TEST(Math, SingularMatrixIsNotInvertedAndOutputIsUntouched) {
  const float equal_rows[16] = {1, 2, 3, 4, 1, 2, 3, 4, 0, 0, 1, 0, 0, 0, 0, 1};
  Mat4 zero;
  for (auto& column : zero.m)
    for (float& v : column) v = 0;
  for (const Mat4& m : {scale({1, 0, 1}), Mat4::from_row_major(equal_rows), zero}) {
    Mat4 out = translate({7, 8, 9});
    EXPECT_FALSE(invert(m, out));
    EXPECT_TRUE(near_matrix(out, translate({7, 8, 9}), 0));
  }
  Mat3 out3;
  out3.m[0][0] = 42;
  EXPECT_FALSE(invert(scale({1, 1, 0}).upper3x3(), out3));
  EXPECT_EQ(out3.m[0][0], 42);
}

TEST(Math, Mat3InverseByHand) {
  // upper3x3 of S(2, 4, 8) inverts to diag(1/2, 1/4, 1/8).
  Mat3 inv;
  ASSERT_TRUE(invert(scale({2, 4, 8}).upper3x3(), inv));
  EXPECT_TRUE(near3(inv * Vec3{1, 1, 1}, {0.5f, 0.25f, 0.125f}, 1e-7f));
}

// ---------------------------------------------------------------------------------------
// Camera and projection

TEST(Math, LookAtMapsEyeToOriginAndTargetDownMinusZ) {
  // Eye (1, 2, 3) looking at (1, 2, -7): distance d = 10, the view axis is already -z.
  Mat4 v = look_at({1, 2, 3}, {1, 2, -7}, {0, 1, 0});
  EXPECT_TRUE(near3(v.transform_point({1, 2, 3}), {0, 0, 0}));
  EXPECT_TRUE(near3(v.transform_point({1, 2, -7}), {0, 0, -10}));
  EXPECT_TRUE(near3(v.transform_point({1, 3, 3}), {0, 1, 0}));  // up stays up

  // Eye (3, 4, 5) at the origin: d = sqrt(9 + 16 + 25) = sqrt 50 = 7.0710678.
  v = look_at({3, 4, 5}, {0, 0, 0}, {0, 1, 0});
  EXPECT_TRUE(near3(v.transform_point({3, 4, 5}), {0, 0, 0}));
  EXPECT_TRUE(near3(v.transform_point({0, 0, 0}), {0, 0, -7.0710678f}));
  // The world up vector projects onto eye +y (never -y) and has no eye x component.
  Vec3 up = v.transform_vector({0, 1, 0});
  EXPECT_NEAR(up.x, 0, 1e-6f);
  EXPECT_GT(up.y, 0);
}

TEST(Math, PerspectiveMapsNearToMinusOneAndFarToPlusOne) {
  // gluPerspective(60, 1.5, 1, 10): top = n tan 30 = 0.57735, right = 1.5 top = 0.86603.
  // z_clip = -(f + n) / (f - n) z - 2 f n / (f - n) = -11/9 z - 20/9, w_clip = -z.
  const Mat4 p = perspective(60, 1.5f, 1, 10);
  auto ndc = [&](Vec3 e) {
    Vec4 c = p * to_vec4(e, 1);
    return Vec3{c.x / c.w, c.y / c.w, c.z / c.w};
  };
  // Near, z = -1: (11/9 - 20/9) / 1 = -1.
  EXPECT_TRUE(near3(ndc({0, 0, -1}), {0, 0, -1}));
  // Far, z = -10: (110/9 - 20/9) / 10 = 1.
  EXPECT_TRUE(near3(ndc({0, 0, -10}), {0, 0, 1}));
  // z = -2: (22/9 - 20/9) / 2 = 1/9 (depth is not linear in z).
  EXPECT_TRUE(near3(ndc({0, 0, -2}), {0, 0, 1.0f / 9}));
  // The corners of the near plane map to x, y = +-1.
  EXPECT_TRUE(near3(ndc({0.8660254f, 0.57735027f, -1}), {1, 1, -1}));
  EXPECT_TRUE(near3(ndc({-0.8660254f, -0.57735027f, -1}), {-1, -1, -1}));
  // The same direction on the far plane: (8.66, 5.77, -10) -> x, y = 1.
  EXPECT_TRUE(near3(ndc({8.660254f, 5.7735027f, -10}), {1, 1, 1}));
}

// ---------------------------------------------------------------------------------------
// The normal matrix

TEST(Math, NormalMatrixKeepsNormalsPerpendicularUnderNonUniformScale) {
  // A plane tilted 45 degrees: normal n = (1, 1, 0) / sqrt 2, tangents t = (1, -1, 0)
  // and (0, 0, 1). The model stretches y by 4: M = S(1, 4, 1).
  const Mat4 model = scale({1, 4, 1});
  const Vec3 n = normalize(Vec3{1, 1, 0});
  const Vec3 t = model.transform_vector({1, -1, 0});  // tangents map by M: (1, -4, 0)

  // Normals map by (M^-1)^T = S(1, 1/4, 1): (0.70711, 0.17678, 0), i.e. the direction
  // normalize(1, 1/4, 0) = (1, 0.25, 0) / sqrt(1.0625) = (0.97014, 0.24254, 0).
  const Vec3 good = normalize(normal_matrix(model) * n);
  EXPECT_TRUE(near3(good, {0.97014250f, 0.24253563f, 0}, 1e-6f));
  // Perpendicular to the transformed tangent: 0.97014 - 4 * 0.24254 = 0.
  EXPECT_NEAR(dot(good, normalize(t)), 0, 1e-6f);
  EXPECT_NEAR(dot(good, model.transform_vector({0, 0, 1})), 0, 1e-6f);

  // The classic mistake, transforming the normal by M itself: M n ~ (1, 4, 0), i.e.
  // normalize(1, 4, 0) = (0.24254, 0.97014, 0). Against t' = normalize(1, -4, 0) =
  // (0.24254, -0.97014, 0) the dot is (1 - 16) / 17 = -0.88235: nowhere near
  // perpendicular, so a normal matrix equal to the upper 3x3 would fail the check above.
  const Vec3 wrong = normalize(model.upper3x3() * n);
  EXPECT_TRUE(near3(wrong, {0.24253563f, 0.97014250f, 0}, 1e-6f));
  EXPECT_NEAR(dot(wrong, normalize(t)), -15.0f / 17.0f, 1e-6f);
  EXPECT_GT(std::fabs(dot(wrong, normalize(t))), 0.5f);
}

TEST(Math, NormalMatrixOfARotationIsTheRotation) {
  // For orthonormal R, (R^-1)^T = (R^T)^T = R.
  const Mat4 r = rotate(37, {1, 2, 3});
  EXPECT_TRUE(near_matrix3(normal_matrix(r), r.upper3x3()));
  // Translation does not affect normals: same result with a translation in front.
  EXPECT_TRUE(near_matrix3(normal_matrix(translate({5, -6, 7}) * r), r.upper3x3()));
}

TEST(Math, NormalMatrixOfUniformScaleKeepsDirection) {
  // S(2, 2, 2): (M^-1)^T = S(1/2): normals shrink but keep their direction.
  const Vec3 n = normalize(Vec3{1, 2, 3});
  EXPECT_TRUE(near3(normal_matrix(scale({2, 2, 2})) * n, n * 0.5f, 1e-6f));
}

TEST(Math, NormalMatrixOfSingularScaleGivesAFiniteDirection) {
  // S(1, 0, 1) flattens everything onto the plane y = 0, whose normal is (0, 1, 0).
  // M has no inverse; its cofactor matrix is diag(0 * 1, 1 * 1, 1 * 0) = diag(0, 1, 0),
  // which is (M^-1)^T up to the (zero) determinant, so n = (0.6, 0.8, 0) maps to
  // (0, 0.8, 0) and normalizes to (0, 1, 0).
  const Mat3 nm = normal_matrix(scale({1, 0, 1}));
  const Vec3 mapped = nm * Vec3{0.6f, 0.8f, 0};
  for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(mapped[c]));
  EXPECT_TRUE(near3(mapped, {0, 0.8f, 0}, 1e-6f));
  EXPECT_TRUE(near3(normalize(mapped), {0, 1, 0}, 1e-6f));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_TRUE(std::isfinite(nm.m[c][r]));
}

TEST(Math, NormalizeOfZeroIsZero) {
  EXPECT_TRUE(near3(normalize(Vec3{0, 0, 0}), {0, 0, 0}, 0));
  EXPECT_TRUE(near3(normalize(Vec3{3, 0, 4}), {0.6f, 0, 0.8f}, 1e-7f));
}

}  // namespace
}  // namespace softlight
