// to_eye_light: scene lights (world space, "direction the light travels") become the
// equation's eye-space lights (w = 0: unit vector towards the light; w = 1: position).
#include <gtest/gtest.h>

#include "lighting/lighting.hpp"
#include "lighting_checks.hpp"

namespace softlight {
namespace {

using test::near_abs;

::testing::AssertionResult near4(Vec4 actual, Vec4 expected, float tol = 1e-6f) {
  for (int c = 0; c < 4; ++c) {
    if (!(std::fabs(actual[c] - expected[c]) <= tol)) {
      return ::testing::AssertionFailure() << "component " << c << ": actual " << actual[c]
                                           << ", expected " << expected[c];
    }
  }
  return ::testing::AssertionSuccess();
}

// R_x(90) maps (x, y, z) to (x, y cos 90 - z sin 90, y sin 90 + z cos 90) = (x, -z, y).
const Mat4 kRotX90 = rotate(90, {1, 0, 0});

TEST(ToEyeLight, DirectionalPointsTowardsTheLight) {
  DirectionalLight sun;
  sun.direction = {0, -1, 0};  // travelling down
  sun.color.ambient = {0.1f, 0.2f, 0.3f};
  sun.color.diffuse = {0.4f, 0.5f, 0.6f};
  sun.color.specular = {0.7f, 0.8f, 0.9f};
  EyeLight e = to_eye_light(sun, Mat4::identity());
  // L = -direction = (0, 1, 0): the sun is up; w = 0 for a directional light.
  EXPECT_TRUE(near4(e.position, {0, 1, 0, 0}));
  EXPECT_EQ(e.ambient, (Vec3{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(e.diffuse, (Vec3{0.4f, 0.5f, 0.6f}));
  EXPECT_EQ(e.specular, (Vec3{0.7f, 0.8f, 0.9f}));
  // No attenuation and no cone for directional lights.
  EXPECT_EQ(e.attenuation.constant, 1);
  EXPECT_EQ(e.attenuation.linear, 0);
  EXPECT_EQ(e.attenuation.quadratic, 0);
  EXPECT_EQ(e.spot_cutoff_degrees, 180);
}

TEST(ToEyeLight, DirectionalIsNormalized) {
  DirectionalLight l;
  l.direction = {0, -2, 0};
  // -direction / |direction| = (0, 1, 0).
  EXPECT_TRUE(near4(to_eye_light(l, Mat4::identity()).position, {0, 1, 0, 0}));
  l.direction = {3, 0, -4};
  // -(3, 0, -4) / 5 = (-0.6, 0, 0.8).
  EXPECT_TRUE(near4(to_eye_light(l, Mat4::identity()).position, {-0.6f, 0, 0.8f, 0}));
}

TEST(ToEyeLight, DirectionalIsRotatedButNotTranslated) {
  DirectionalLight l;
  l.direction = {0, -1, 0};
  // L = (0, 1, 0); R_x(90) (0, 1, 0) = (0, 0, 1).
  EXPECT_TRUE(near4(to_eye_light(l, kRotX90).position, {0, 0, 1, 0}));
  // A translation moves points, not directions: still (0, 0, 1).
  EXPECT_TRUE(near4(to_eye_light(l, translate({5, 6, 7}) * kRotX90).position, {0, 0, 1, 0}));
}

TEST(ToEyeLight, PointPositionIsTransformed) {
  PointLight l;
  l.position = {1, 2, 3};
  l.attenuation = {0.5f, 0.25f, 0.125f};
  l.color.diffuse = {0.3f, 0.6f, 0.9f};
  // translate(0, 0, -5): (1, 2, 3 - 5) = (1, 2, -2), w = 1.
  EyeLight e = to_eye_light(l, translate({0, 0, -5}));
  EXPECT_TRUE(near4(e.position, {1, 2, -2, 1}));
  EXPECT_EQ(e.attenuation.constant, 0.5f);
  EXPECT_EQ(e.attenuation.linear, 0.25f);
  EXPECT_EQ(e.attenuation.quadratic, 0.125f);
  EXPECT_EQ(e.diffuse, (Vec3{0.3f, 0.6f, 0.9f}));
  EXPECT_EQ(e.spot_cutoff_degrees, 180);  // a point light has no cone
  // translate(0, 0, -5) * rotate(90, z): rotate first, (x, y) -> (-y, x): (-2, 1, 3);
  // then translate: (-2, 1, -2).
  e = to_eye_light(l, translate({0, 0, -5}) * rotate(90, {0, 0, 1}));
  EXPECT_TRUE(near4(e.position, {-2, 1, -2, 1}, 1e-5f));
}

TEST(ToEyeLight, SpotDirectionIsTransformedAndNormalized) {
  SpotLight l;
  l.position = {0, 4, 0};
  l.direction = {0, -3, 0};
  l.cutoff_degrees = 30;
  l.exponent = 7;
  l.attenuation = Attenuation::inverse_square(2);
  EyeLight e = to_eye_light(l, Mat4::identity());
  EXPECT_TRUE(near4(e.position, {0, 4, 0, 1}));
  // (0, -3, 0) / 3 = (0, -1, 0): the spot direction is where the light travels (S).
  EXPECT_TRUE(near_abs(e.spot_direction, {0, -1, 0}, 1e-6f));
  EXPECT_EQ(e.spot_cutoff_degrees, 30);
  EXPECT_EQ(e.spot_exponent, 7);
  EXPECT_EQ(e.attenuation.constant, 1);
  EXPECT_EQ(e.attenuation.linear, 0);
  EXPECT_FLOAT_EQ(e.attenuation.quadratic, 0.25f);  // 1 / 2^2

  // R_x(90): position (0, 4, 0) -> (0, 0, 4); direction (0, -1, 0) -> (0, 0, -1).
  e = to_eye_light(l, kRotX90);
  EXPECT_TRUE(near4(e.position, {0, 0, 4, 1}, 1e-5f));
  EXPECT_TRUE(near_abs(e.spot_direction, {0, 0, -1}, 1e-6f));
  // A uniform scale of the view changes positions, but the direction stays unit.
  e = to_eye_light(l, scale({2, 2, 2}));
  EXPECT_TRUE(near4(e.position, {0, 8, 0, 1}));
  EXPECT_TRUE(near_abs(e.spot_direction, {0, -1, 0}, 1e-6f));
}

TEST(ToEyeLight, SunOverheadLightsAnUpFacingSurface) {
  // End to end: the sun overhead ({0, -1, 0}) on a floor with N = (0, 1, 0) gives
  // N.L = 1, so diffuse = d_m d_i = 0.8 * 1.
  DirectionalLight sun;
  sun.direction = {0, -1, 0};
  LightingModel model = test::dark_model();
  model.lights = {to_eye_light(sun, Mat4::identity())};
  Material m = test::black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  EXPECT_TRUE(near_abs(shade_point(model, m, {0, -1, -5}, {0, 1, 0}).diffuse, test::gray(0.8f)));
  // And leaves a ceiling (N = (0, -1, 0)) dark.
  EXPECT_EQ(shade_point(model, m, {0, 1, -5}, {0, -1, 0}).diffuse, test::gray(0));
}

}  // namespace
}  // namespace softlight
