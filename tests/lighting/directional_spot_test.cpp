// A spot cone on a directional light (GL 2.1 section 2.14.1 applies spot_i to every
// light): -L is the same at every point, so the cone weighs the whole light.
#include <gtest/gtest.h>

#include <cmath>

#include "lighting/lighting.hpp"

namespace softlight {
namespace {

LightingModel one_directional_spot(Vec3 spot_direction, float cutoff, float exponent) {
  LightingModel m;
  m.scene_ambient = {0, 0, 0};
  EyeLight l;
  l.position = {0, 0, 1, 0};  // the light lies towards +z
  l.ambient = {0.5f, 0.5f, 0.5f};
  l.spot_direction = normalize(spot_direction);
  l.spot_cutoff_degrees = cutoff;
  l.spot_exponent = exponent;
  m.lights.push_back(l);
  return m;
}

Material matte() {
  Material mat;
  mat.ambient = {1, 1, 1};
  mat.diffuse = {1, 1, 1, 1};
  return mat;
}

TEST(DirectionalSpot, WeighsTheWholeLight) {
  // Spot direction 20 degrees off -z: -L.S = cos 20 = 0.93969; exponent 2 gives
  // 0.88302. N = +z so N.L = 1: diffuse 0.88302, ambient 0.5 * 0.88302 = 0.44151.
  LightingModel m = one_directional_spot({std::sin(20 * kPi / 180), 0, -std::cos(20 * kPi / 180)}, 30, 2);
  PointTerms t = shade_point(m, matte(), {0, 0, -5}, {0, 0, 1});
  EXPECT_NEAR(t.diffuse.x, 0.88302f, 1e-4f);
  EXPECT_NEAR(t.ambient.x, 0.44151f, 1e-4f);
  // The same at any other point: the weight does not depend on position.
  PointTerms t2 = shade_point(m, matte(), {3, -2, -9}, {0, 0, 1});
  EXPECT_EQ(t.diffuse.x, t2.diffuse.x);
}

TEST(DirectionalSpot, OutsideTheConeIsDark) {
  // 40 degrees off the axis with a 30-degree cutoff: no light at all, not even ambient.
  LightingModel m = one_directional_spot({std::sin(40 * kPi / 180), 0, -std::cos(40 * kPi / 180)}, 30, 0);
  PointTerms t = shade_point(m, matte(), {0, 0, -5}, {0, 0, 1});
  EXPECT_EQ(t.diffuse.x, 0.0f);
  EXPECT_EQ(t.ambient.x, 0.0f);
}

}  // namespace
}  // namespace softlight
