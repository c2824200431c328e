// Shared set-up and comparisons for the lighting tests. Expected values are always
// written out by hand in the tests; these helpers only build inputs and compare.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "lighting/lighting.hpp"

namespace softlight {

// gtest prints these on failure instead of raw bytes (found by ADL).
inline void PrintTo(const Vec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
inline void PrintTo(const Vec4& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
}

namespace test {

// Absolute tolerance for terms that do not go through fast_pow.
constexpr float kAbsTol = 1e-5f;
// Relative tolerance for terms that go through fast_pow (specular, spot exponent).
constexpr float kRelTol = 1e-4f;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Every channel within `tol` of the expected value.
inline ::testing::AssertionResult near_abs(Vec3 actual, Vec3 expected, float tol = kAbsTol) {
  for (int c = 0; c < 3; ++c) {
    if (!(std::fabs(actual[c] - expected[c]) <= tol)) {
      return ::testing::AssertionFailure()
             << "channel " << c << ": actual " << actual[c] << ", expected " << expected[c]
             << " (|diff| = " << std::fabs(actual[c] - expected[c]) << " > " << tol << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// Every channel within `rel` times the expected value (an expected 0 must be exact).
inline ::testing::AssertionResult near_rel(Vec3 actual, Vec3 expected, float rel = kRelTol) {
  for (int c = 0; c < 3; ++c) {
    float tol = rel * std::fabs(expected[c]);
    if (!(std::fabs(actual[c] - expected[c]) <= tol)) {
      return ::testing::AssertionFailure()
             << "channel " << c << ": actual " << actual[c] << ", expected " << expected[c]
             << " (|diff| = " << std::fabs(actual[c] - expected[c]) << " > " << tol << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

inline Vec3 gray(float v) { return {v, v, v}; }

// A material that reflects nothing: tests switch on only the properties they measure.
inline Material black_material() {
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {0, 0, 0, 1};
  m.specular = {0, 0, 0};
  m.emission = {0, 0, 0};
  m.shininess = 0;
  return m;
}

// A model with no lights and no scene ambient.
inline LightingModel dark_model(Reflection reflection = Reflection::kBlinnPhong,
                                Viewer viewer = Viewer::kLocal) {
  LightingModel m;
  m.scene_ambient = {0, 0, 0};
  m.reflection = reflection;
  m.viewer = viewer;
  return m;
}

// A directional light towards `to_light` (must already be unit length), white diffuse
// and specular, no ambient.
inline EyeLight directional(Vec3 to_light) {
  EyeLight l;
  l.position = {to_light.x, to_light.y, to_light.z, 0.0f};
  l.ambient = {0, 0, 0};
  l.diffuse = {1, 1, 1};
  l.specular = {1, 1, 1};
  return l;
}

// A point light at `position` (eye space) with att = 1 / (k0 + k1 d + k2 d^2).
inline EyeLight point_light(Vec3 position, float k0 = 1, float k1 = 0, float k2 = 0) {
  EyeLight l = directional({0, 0, 1});
  l.position = {position.x, position.y, position.z, 1.0f};
  l.attenuation.constant = k0;
  l.attenuation.linear = k1;
  l.attenuation.quadratic = k2;
  return l;
}

// A spot light at `position` shining along the unit `direction`.
inline EyeLight spot_light(Vec3 position, Vec3 direction, float cutoff_degrees, float exponent) {
  EyeLight l = point_light(position);
  l.spot_direction = direction;
  l.spot_cutoff_degrees = cutoff_degrees;
  l.spot_exponent = exponent;
  return l;
}

// The unit vector at `degrees` from +z towards +x, in the xz plane.
inline Vec3 in_xz_plane(double degrees) {
  return {static_cast<float>(std::sin(degrees * kDeg)), 0.0f,
          static_cast<float>(std::cos(degrees * kDeg))};
}

}  // namespace test
}  // namespace softlight
