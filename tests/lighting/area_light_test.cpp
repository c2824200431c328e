// Area lights as stratified sets of cosine spot lights (lighting/area_light.hpp).
#include "lighting/area_light.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lighting/lighting.hpp"
#include "softlight/error.hpp"

namespace softlight {
namespace {

constexpr double kPi = std::numbers::pi;

// Form factor from a point to a 2a x 2b rectangle parallel to its surface, at height h
// above it, centred over it (the point sees the rectangle's emitting side):
//   F = (2 / pi) [ a / sqrt(a^2 + h^2) atan(b / sqrt(a^2 + h^2))
//                + b / sqrt(b^2 + h^2) atan(a / sqrt(b^2 + h^2)) ]
double form_factor_closed(double a, double b, double h) {
  const double ra = std::sqrt(a * a + h * h), rb = std::sqrt(b * b + h * h);
  return 2 / kPi * (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb));
}

// The same by the definition F = (1 / pi) integral cos(theta_e) cos(theta_r) / d^2 dA,
// with cos(theta_e) = cos(theta_r) = h / d here: a midpoint rule on n x n cells.
double form_factor_numerical(double a, double b, double h, int n) {
  double sum = 0;
  const double dx = 2 * a / n, dy = 2 * b / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -a + (i + 0.5) * dx, y = -b + (j + 0.5) * dy;
      const double d2 = x * x + y * y + h * h;
      sum += h * h / (d2 * d2) * dx * dy;
    }
  return sum / kPi;
}

TEST(AreaLight, FormFactorFormulaMatchesNumericalIntegral) {
  for (const auto [a, b, h] : {std::array{1.0, 0.5, 1.0}, {0.3, 0.3, 2.0}, {2.0, 1.0, 0.25}}) {
    const double closed = form_factor_closed(a, b, h);
    const double numerical = form_factor_numerical(a, b, h, 2000);
    EXPECT_NEAR(closed, numerical, 1e-6 * closed) << a << " " << b << " " << h;
  }
  // Limits: a tiny rectangle is a point, F -> A / (pi h^2); a huge one covers the sky, F -> 1.
  EXPECT_NEAR(form_factor_closed(1e-3, 1e-3, 1), 4e-6 / kPi, 1e-5 * 4e-6 / kPi);
  EXPECT_NEAR(form_factor_closed(1e4, 1e4, 1), 1.0, 1e-3);
}

// A 2a x 2b rectangle at height h over the origin, shining down, of radiance L, with
// pure inverse-square attenuation. A sample of colour c / (N M) adds
// c / (N M) cos(theta_e) cos(theta_r) / d^2 to the diffuse term of a white receiver, so
// with c = L A (A = 4 a b) the sum is the Riemann sum of L integral cos cos / d^2 dA,
// the irradiance E = pi L F.
AreaLight rectangle_over_origin(double a, double b, double h, float radiance, int n, std::uint32_t seed) {
  AreaLight l = AreaLight::rectangle({0, static_cast<float>(h), 0}, {static_cast<float>(a), 0, 0},
                                     {0, 0, static_cast<float>(b)});
  l.color.ambient = {0, 0, 0};
  l.color.specular = {0, 0, 0};
  const float c = radiance * static_cast<float>(4 * a * b);
  l.color.diffuse = {c, c, c};
  l.attenuation = {0, 0, 1};
  l.samples_u = l.samples_v = n;
  l.seed = seed;
  return l;
}

double irradiance_at_origin(const AreaLight& light) {
  LightingModel model;
  model.scene_ambient = {0, 0, 0};
  for (const SpotLight& s : sample_area_light(light))
    model.lights.push_back(to_eye_light(s, Mat4::identity()));
  Material white;
  white.ambient = {0, 0, 0};
  white.diffuse = {1, 1, 1, 1};
  return shade_point(model, white, {0, 0, 0}, {0, 1, 0}).diffuse.x;
}

TEST(AreaLight, IrradianceUnderRectangleCentreMatchesClosedForm) {
  const double a = 1, b = 0.5, h = 1;
  const float radiance = 1;
  const double expected = kPi * radiance * form_factor_closed(a, b, h);  // 1.32226...
  // Relative error over 16 seeds. Measured: 16x16 rms 0.0033 (worst 0.0069), 32x32 rms
  // 0.00088 (worst 0.0019): a factor 3.7 for twice the samples per side.
  double rms[2] = {0, 0};
  const int sides[2] = {16, 32};
  for (int k = 0; k < 2; ++k) {
    double worst = 0;
    for (std::uint32_t seed = 1; seed <= 16; ++seed) {
      const double e = irradiance_at_origin(rectangle_over_origin(a, b, h, radiance, sides[k], seed));
      const double rel = (e - expected) / expected;
      rms[k] += rel * rel;
      worst = std::max(worst, std::abs(rel));
    }
    rms[k] = std::sqrt(rms[k] / 16);
    EXPECT_LT(worst, sides[k] == 16 ? 1e-2 : 3e-3) << sides[k];
  }
  EXPECT_LT(rms[0], 5e-3);
  EXPECT_LT(rms[1], 1.5e-3);
  EXPECT_LT(rms[1], rms[0] / 2.5) << "16x16 rms " << rms[0] << ", 32x32 rms " << rms[1];
}

TEST(AreaLight, SamplesAreCosineSpotsAlongTheNormal) {
  AreaLight l = AreaLight::rectangle({0, 2, 0}, {0.5f, 0, 0}, {0, 0, 0.25f});
  const std::vector<SpotLight> s = sample_area_light(l);
  ASSERT_EQ(s.size(), 64u);
  for (const SpotLight& spot : s) {
    EXPECT_EQ(spot.cutoff_degrees, 90.0f);
    EXPECT_EQ(spot.exponent, 1.0f);
    EXPECT_EQ(spot.direction, (Vec3{0, -1, 0}));  // cross(+x, +z) = -y
    EXPECT_EQ(spot.position.y, 2.0f);
  }
}

TEST(AreaLight, OneSampleInEachCellOfTheGrid) {
  AreaLight l = AreaLight::rectangle({1, 2, 3}, {2, 0, 0}, {0, 0, 1});
  l.samples_u = 4;
  l.samples_v = 3;
  const std::vector<SpotLight> s = sample_area_light(l);
  ASSERT_EQ(s.size(), 12u);
  int seen[3][4] = {};
  for (const SpotLight& spot : s) {
    // (s, t) in [-1, 1]^2 back to the cell.
    const float a = ((spot.position.x - 1) / 2 + 1) / 2, b = ((spot.position.z - 3) / 1 + 1) / 2;
    ASSERT_GE(a, 0.0f);
    ASSERT_LT(a, 1.0f);
    ASSERT_GE(b, 0.0f);
    ASSERT_LT(b, 1.0f);
    ++seen[static_cast<int>(b * 3)][static_cast<int>(a * 4)];
  }
  for (const auto& row : seen)
    for (int n : row) EXPECT_EQ(n, 1);
}

TEST(AreaLight, SamplePositionsDependOnlyOnTheLightAndSeed) {
  AreaLight l = AreaLight::disc({0, 3, 0}, {0, -1, 0}, 0.75f);
  l.samples_u = 7;
  l.samples_v = 5;
  l.seed = 42;
  const std::vector<SpotLight> first = sample_area_light(l);
  const std::vector<SpotLight> second = sample_area_light(l);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i].position, second[i].position);
  l.seed = 43;
  const std::vector<SpotLight> other = sample_area_light(l);
  int moved = 0;
  for (std::size_t i = 0; i < first.size(); ++i) moved += first[i].position == other[i].position ? 0 : 1;
  EXPECT_EQ(moved, static_cast<int>(first.size()));
  // The hash itself, and one position, against fixed values: the point is that sample
  // positions (and so images with area lights or VPLs) are the same on every machine,
  // compiler and thread count, which comparing two calls in one run cannot show. The
  // values were computed with 64-bit integers straight from hash_uniform's definition
  // (splitmix64 of (seed << 32 | stream) * 0x9E3779B97F4A7C15 ^ index; the top 24 bits
  // k give k / 2^24, exact in float), in Python, not by this code.
  EXPECT_EQ(hash_uniform(1, 0, 0), 4589884 * 0x1p-24f);   // 0.27357840...
  EXPECT_EQ(hash_uniform(1, 0, 1), 1491945 * 0x1p-24f);   // 0.08892685...
  EXPECT_EQ(hash_uniform(1, 1, 0), 15204225 * 0x1p-24f);  // 0.90624243...
  // Rectangle centre (1, 2, 3), half edges (2, 0, 0) and (0, 0, 1), 4 x 3 samples, seed
  // 42: sample (i, j) = (1, 1) has index 5, a = (1 + k0 / 2^24) / 4 and
  // b = (1 + k1 / 2^24) / 3 with k0 = 6037602 (stream 0) and k1 = 9880151 (stream 1), so
  // position = centre + (2a - 1) half_u + (2b - 1) half_v = (0.3598691, 2, 3.0592686).
  AreaLight rect = AreaLight::rectangle({1, 2, 3}, {2, 0, 0}, {0, 0, 1});
  rect.samples_u = 4;
  rect.samples_v = 3;
  rect.seed = 42;
  const SpotLight fixed = sample_area_light(rect).at(5);
  EXPECT_NEAR(fixed.position.x, 0.3598691f, 1e-6f);
  EXPECT_EQ(fixed.position.y, 2.0f);
  EXPECT_NEAR(fixed.position.z, 3.0592686f, 1e-6f);
  EXPECT_NE(hash_uniform(1, 0, 0), hash_uniform(1, 0, 1));
  EXPECT_NE(hash_uniform(1, 0, 0), hash_uniform(1, 1, 0));
  EXPECT_NE(hash_uniform(1, 0, 0), hash_uniform(2, 0, 0));
}

TEST(AreaLight, PowerSumsToTheLightsColours) {
  for (AreaLight l :
       {AreaLight::rectangle({0, 1, 0}, {1, 0, 0}, {0, 0, 1}), AreaLight::disc({0, 1, 0}, {1, 1, 0}, 2)}) {
    l.color = {{0.1f, 0.2f, 0.3f}, {3, 2, 1}, {0.5f, 0.25f, 0.125f}};
    l.samples_u = 9;
    l.samples_v = 11;
    Vec3 ambient, diffuse, specular;
    for (const SpotLight& s : sample_area_light(l)) {
      ambient += s.color.ambient;
      diffuse += s.color.diffuse;
      specular += s.color.specular;
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(ambient[c], l.color.ambient[c], 1e-5f * l.color.ambient[c]);
      EXPECT_NEAR(diffuse[c], l.color.diffuse[c], 1e-5f * l.color.diffuse[c]);
      EXPECT_NEAR(specular[c], l.color.specular[c], 1e-5f * l.color.specular[c]);
    }
  }
}

TEST(AreaLight, DiscSamplesLieInsideTheDiscAndCoverIt) {
  const Vec3 centre{1, 2, -1}, normal = normalize(Vec3{1, 2, 2});
  AreaLight l = AreaLight::disc(centre, {1, 2, 2}, 1.5f);
  l.samples_u = l.samples_v = 32;
  const std::vector<SpotLight> s = sample_area_light(l);
  ASSERT_EQ(s.size(), 1024u);
  double mean_r2 = 0;
  for (const SpotLight& spot : s) {
    const Vec3 d = spot.position - centre;
    EXPECT_LE(length(d), 1.5f * (1 + 1e-6f));
    EXPECT_NEAR(dot(d, normal), 0.0f, 1e-5f);  // in the disc's plane
    EXPECT_NEAR(spot.direction.x, normal.x, 1e-6f);
    mean_r2 += dot(d, d) / s.size();
  }
  // Uniform over the disc by area: the mean squared radius is R^2 / 2 = 1.125.
  EXPECT_NEAR(mean_r2, 1.125, 0.01);
  EXPECT_NEAR(area_light_area(l), kPi * 2.25, 1e-5);
}

TEST(AreaLight, RefusesSampleCountsOverTheLimit) {
  AreaLight l;
  l.samples_u = kMaxAreaLightSamplesPerSide;
  l.samples_v = kMaxAreaLightSamplesPerSide;
  EXPECT_EQ(sample_area_light(l).size(), 64u * 64u);
  l.samples_v = kMaxAreaLightSamplesPerSide + 1;
  EXPECT_THROW(sample_area_light(l), InputError);
  l.samples_v = 0;
  EXPECT_THROW(sample_area_light(l), InputError);
}

TEST(AreaLight, RefusesDegenerateShapes) {
  EXPECT_THROW(sample_area_light(AreaLight::rectangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0})), InputError);
  EXPECT_THROW(sample_area_light(AreaLight::rectangle({0, 0, 0}, {0, 0, 0}, {0, 0, 1})), InputError);
  EXPECT_THROW(sample_area_light(AreaLight::disc({0, 0, 0}, {0, 0, 0}, 1)), InputError);
  EXPECT_THROW(sample_area_light(AreaLight::disc({0, 0, 0}, {0, 1, 0}, 0)), InputError);
  EXPECT_THROW(sample_area_light(AreaLight::disc({0, 0, 0}, {0, 1, 0}, NAN)), InputError);
}

TEST(AreaLight, ExpansionReplacesOnlyAreaLights) {
  AreaLight area;
  area.samples_u = 2;
  area.samples_v = 3;
  const std::vector<Light> lights{PointLight{}, area, DirectionalLight{}};
  const std::vector<Light> out = expand_area_lights(lights);
  ASSERT_EQ(out.size(), 8u);
  EXPECT_TRUE(std::holds_alternative<PointLight>(out[0]));
  for (int i = 1; i <= 6; ++i) EXPECT_TRUE(std::holds_alternative<SpotLight>(out[i]));
  EXPECT_TRUE(std::holds_alternative<DirectionalLight>(out[7]));
  // One EyeLight cannot stand for an area light: passing one is the caller's bug.
  EXPECT_THROW(to_eye_light(Light{area}, Mat4::identity()), std::logic_error);
}

}  // namespace
}  // namespace softlight
