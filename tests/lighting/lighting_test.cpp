// Analytic tests of the lighting equation (DESIGN.md, "The lighting model"):
//
//   c = e + a_m a_scene + sum_i att_i spot_i ( a_m a_i + max(N.L_i, 0) d_m d_i
//                                              + f_i s_m s_i max(X_i, 0)^shininess )
//
// Every expected value is worked out by hand from that formula in the comment next to
// it; nothing here calls the code under test to produce an expectation. Unless a test
// says otherwise the point is on the view axis at p = (0, 0, -5), so with the local
// viewer V = normalize(-p) = (0, 0, 1), the same V as the infinite viewer.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "lighting/lighting.hpp"
#include "lighting_checks.hpp"

namespace softlight {
namespace {

using test::black_material;
using test::dark_model;
using test::directional;
using test::gray;
using test::in_xz_plane;
using test::kDeg;
using test::near_abs;
using test::near_rel;
using test::point_light;
using test::spot_light;

constexpr Vec3 kOnAxis{0, 0, -5};
constexpr Vec3 kFacingViewer{0, 0, 1};

// ---------------------------------------------------------------------------------------
// Ambient

TEST(LightingAmbient, SceneAmbientTimesMaterialAmbientWithNoLights) {
  LightingModel model = dark_model();
  model.scene_ambient = {0.2f, 0.4f, 0.6f};
  Material m = black_material();
  m.ambient = {0.5f, 0.25f, 1.0f};
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // a_m * a_scene per channel: (0.5 * 0.2, 0.25 * 0.4, 1.0 * 0.6) = (0.1, 0.1, 0.6).
  EXPECT_TRUE(near_abs(r.ambient, {0.1f, 0.1f, 0.6f}));
  EXPECT_EQ(r.diffuse, gray(0));
  EXPECT_EQ(r.specular, gray(0));
}

TEST(LightingAmbient, PerLightAmbientIsAttenuatedAndSpotWeighted) {
  LightingModel model = dark_model();
  model.scene_ambient = {0.2f, 0.2f, 0.2f};
  // Spot at the eye pointing down -z, cutoff 45, exponent 2, att 1 / (1 + 0.5 d + 0.25 d^2).
  EyeLight light = spot_light({0, 0, 0}, {0, 0, -1}, 45, 2);
  light.attenuation.constant = 1;
  light.attenuation.linear = 0.5f;
  light.attenuation.quadratic = 0.25f;
  light.ambient = {0.4f, 0.8f, 1.0f};
  model.lights = {light};
  Material m = black_material();
  m.ambient = {0.5f, 0.5f, 0.5f};
  // p = 2 * (sin 30, 0, -cos 30) = (1, 0, -1.73205): d = 2, L = -p / 2 = (-0.5, 0, 0.86603).
  const Vec3 p{1.0f, 0.0f, -static_cast<float>(std::sqrt(3.0))};
  PointTerms r = shade_point(model, m, p, kFacingViewer);
  // att = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3.
  // -L.S = 0.86603 = cos 30 >= cos 45: inside; spot = cos^2 30 = 0.75.
  // a_m a_scene = 0.1; a_m a_i = (0.2, 0.4, 0.5); times att * spot = 0.25 gives
  // (0.05, 0.1, 0.125). Total ambient = (0.15, 0.2, 0.225).
  EXPECT_TRUE(near_rel(r.ambient, {0.15f, 0.2f, 0.225f}));
}

TEST(LightingAmbient, PerLightAmbientIsAddedOnTheUnlitSide) {
  LightingModel model = dark_model();
  EyeLight light = directional({0, 0, -1});  // behind the surface: N.L = -1
  light.ambient = {0.5f, 0.5f, 0.5f};
  model.lights = {light};
  Material m = black_material();
  m.ambient = {0.2f, 0.4f, 0.6f};
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // The ambient term has no N.L factor: a_m a_i = (0.1, 0.2, 0.3); diffuse max(-1, 0) = 0.
  EXPECT_TRUE(near_abs(r.ambient, {0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(r.diffuse, gray(0));
}

// ---------------------------------------------------------------------------------------
// Diffuse

class LightingDiffuse : public ::testing::Test {
 protected:
  PointTerms shade_with_light_at(Vec3 to_light) {
    LightingModel model = dark_model();
    model.lights = {directional(to_light)};
    Material m = black_material();
    m.diffuse = {0.8f, 0.8f, 0.8f, 1};
    return shade_point(model, m, kOnAxis, kFacingViewer);
  }
};

TEST_F(LightingDiffuse, HeadOn) {
  // N = L = (0, 0, 1): N.L = 1; diffuse = 1 * 0.8 * 1 = 0.8.
  EXPECT_TRUE(near_abs(shade_with_light_at({0, 0, 1}).diffuse, gray(0.8f)));
}

TEST_F(LightingDiffuse, At45Degrees) {
  // L = normalize(1, 0, 1) = (0.70711, 0, 0.70711): N.L = cos 45 = 0.70711;
  // diffuse = 0.70711 * 0.8 * 1 = 0.56569.
  EXPECT_TRUE(near_abs(shade_with_light_at(in_xz_plane(45)).diffuse, gray(0.56568542f)));
}

TEST_F(LightingDiffuse, At60Degrees) {
  // N.L = cos 60 = 0.5; diffuse = 0.5 * 0.8 = 0.4 (Lambert's cosine, not linear in angle).
  EXPECT_TRUE(near_abs(shade_with_light_at(in_xz_plane(60)).diffuse, gray(0.4f)));
}

TEST_F(LightingDiffuse, At90DegreesIsExactlyZero) {
  // L = (1, 0, 0) is in the tangent plane: N.L = 0 exactly, so diffuse is exactly 0.
  EXPECT_EQ(shade_with_light_at({1, 0, 0}).diffuse, gray(0));
}

TEST_F(LightingDiffuse, FromBehindIsClippedToZero) {
  // L = normalize(1, 0, -1): N.L = -0.70711; max(-0.70711, 0) = 0.
  EXPECT_EQ(shade_with_light_at(in_xz_plane(135)).diffuse, gray(0));
  // L = (0, 0, -1): N.L = -1 (without the clip this would be -0.8).
  EXPECT_EQ(shade_with_light_at({0, 0, -1}).diffuse, gray(0));
}

TEST_F(LightingDiffuse, LightBehindDoesNotSubtractFromLightInFront) {
  LightingModel model = dark_model();
  // A: L = (0, 0, 1), N.L = 1. B: L = (-0.6, 0, -0.8), N.L = -0.8 (the other side).
  model.lights = {directional({0, 0, 1}), directional({-0.6f, 0, -0.8f})};
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // A alone: 1 * 0.8 = 0.8. B adds max(-0.8, 0) * 0.8 = 0. Without the clip B would
  // subtract 0.8 * 0.8 = 0.64 and give 0.16 ("negative light").
  EXPECT_TRUE(near_abs(r.diffuse, gray(0.8f)));
  EXPECT_TRUE(near_abs(r.sum(), gray(0.8f)));
}

// ---------------------------------------------------------------------------------------
// Specular: Phong vs Blinn-Phong, local vs infinite viewer, f_i, shininess 0

// N = (0, 0, 1); L at +30 degrees and V at -10 degrees from N in the xz plane.
//   Phong: R = 2 (N.L) N - L = (-0.5, 0, 0.86603), at -30 degrees, so
//          R.V = cos(-30 - (-10)) = cos 20 = 0.93969; (R.V)^16 = 0.36963.
//   Blinn: H = normalize(L + V) bisects +30 and -10, so it is at +10 degrees and
//          N.H = cos 10 = 0.98481; (N.H)^16 = 0.78275.
//   The half-angle relation: angle(N, H) = angle(R, V) / 2 (10 = 20 / 2) in the
//   plane of incidence, so the two models differ at any shininess > 0.
// The viewer direction is set by placing the point at p = -4 V (local viewer).
PointTerms shade_phong_vs_blinn(Reflection reflection) {
  LightingModel model = dark_model(reflection, Viewer::kLocal);
  model.lights = {directional(in_xz_plane(30))};
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 16;
  const Vec3 v = in_xz_plane(-10);
  return shade_point(model, m, v * -4.0f, kFacingViewer);
}

TEST(LightingSpecular, PhongUsesReflectionDotView) {
  PointTerms r = shade_phong_vs_blinn(Reflection::kPhong);
  // cos^16 20 = 0.36963 (see above).
  EXPECT_TRUE(near_rel(r.specular, gray(0.36963498f)));
  // Diffuse does not depend on the model: cos 30 * 0.8 = 0.69282.
  EXPECT_TRUE(near_abs(r.diffuse, gray(0.69282032f)));
}

TEST(LightingSpecular, BlinnPhongUsesNormalDotHalfway) {
  PointTerms r = shade_phong_vs_blinn(Reflection::kBlinnPhong);
  // cos^16 10 = 0.78275 (see above).
  EXPECT_TRUE(near_rel(r.specular, gray(0.78275048f)));
  EXPECT_TRUE(near_abs(r.diffuse, gray(0.69282032f)));
}

TEST(LightingSpecular, NoHighlightOnTheUnlitSideEvenWhenXIsPositive) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kLocal);
  // L = normalize(1, 0, -0.2) = (0.98058, 0, -0.19612): N.L = -0.19612 < 0.
  // V = (0, 0, 1): H = normalize(0.98058, 0, 0.80388), N.H = 0.63399 > 0, so without
  // f_i the highlight would be 0.63399^4 = 0.16157.
  model.lights = {directional(normalize(Vec3{1, 0, -0.2f}))};
  Material m = black_material();
  m.specular = {1, 1, 1};
  m.shininess = 4;
  EXPECT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).specular, gray(0));
  // Phong: R = 2 (N.L) N - L = (-0.98058, 0, -0.19612); R.V = -0.19612: also 0.
  model.reflection = Reflection::kPhong;
  EXPECT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).specular, gray(0));
}

TEST(LightingSpecular, NoHighlightOnTheUnlitSideWithShininessZero) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kLocal);
  // L = normalize(0, 1, -1): N.L = -0.70711. With shininess 0, max(X, 0)^0 = 1 for any
  // X, so only f_i = 0 keeps the specular term at 0 (it would otherwise be s_m s_i = 1).
  model.lights = {directional(normalize(Vec3{0, 1, -1}))};
  Material m = black_material();
  m.specular = {1, 1, 1};
  m.shininess = 0;
  EXPECT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).specular, gray(0));
  model.reflection = Reflection::kPhong;
  EXPECT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).specular, gray(0));
}

TEST(LightingSpecular, NoHighlightAtGrazingIncidence) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kLocal);
  // L = (1, 0, 0): N.L = 0 exactly, and f_i = 1 only where N.L > 0 (DESIGN.md). H at 45
  // degrees gives N.H = 0.70711 > 0 and shininess 0 makes X^0 = 1, yet the term is 0.
  model.lights = {directional({1, 0, 0})};
  Material m = black_material();
  m.specular = {1, 1, 1};
  m.shininess = 0;
  EXPECT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).specular, gray(0));
}

TEST(LightingSpecular, ShininessZeroGivesMaterialTimesLightOnTheLitSide) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kLocal);
  EyeLight light = directional(in_xz_plane(45));  // N.L = 0.70711 > 0: f_i = 1
  light.specular = {1.0f, 0.5f, 0.2f};
  model.lights = {light};
  Material m = black_material();
  m.specular = {0.5f, 0.6f, 0.7f};
  m.shininess = 0;
  // N.H = cos 22.5 = 0.92388; 0.92388^0 = 1; specular = s_m s_i = (0.5, 0.3, 0.14).
  EXPECT_TRUE(near_rel(shade_point(model, m, kOnAxis, kFacingViewer).specular,
                       {0.5f, 0.3f, 0.14f}));

  // Phong with R.V < 0 on the lit side: L = (0.6, 0, 0.8) gives R = (-0.6, 0, 0.8);
  // V = normalize(1, 0, 0.1) (p = -5 V) gives R.V = (-0.6 + 0.08) / 1.00499 = -0.51742.
  // max(-0.51742, 0)^0 = 0^0 = 1 (the convention fast_pow and std::pow share), f_i = 1.
  model.reflection = Reflection::kPhong;
  model.lights[0].position = {0.6f, 0.0f, 0.8f, 0.0f};
  const Vec3 v = normalize(Vec3{1, 0, 0.1f});
  EXPECT_TRUE(near_rel(shade_point(model, m, v * -5.0f, kFacingViewer).specular,
                       {0.5f, 0.3f, 0.14f}));
}

// ---------------------------------------------------------------------------------------
// Local vs infinite viewer

// p = (3, 0, -3) is off the view axis; N = L = (0, 0, 1) (directional), shininess 8.
//   kLocal:    V = normalize(-p) = (-0.70711, 0, 0.70711), 45 degrees from N.
//   kInfinite: V = (0, 0, 1).
PointTerms shade_off_axis(Reflection reflection, Viewer viewer) {
  LightingModel model = dark_model(reflection, viewer);
  model.lights = {directional({0, 0, 1})};
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 8;
  return shade_point(model, m, {3, 0, -3}, kFacingViewer);
}

TEST(LightingViewer, LocalViewerPhong) {
  // R = 2 (N.L) N - L = (0, 0, 1); R.V = cos 45 = 0.70711; 0.70711^8 = (1/2)^4 = 0.0625.
  EXPECT_TRUE(near_rel(shade_off_axis(Reflection::kPhong, Viewer::kLocal).specular,
                       gray(0.0625f)));
}

TEST(LightingViewer, InfiniteViewerPhong) {
  // R = (0, 0, 1) = V: R.V = 1; 1^8 = 1.
  EXPECT_TRUE(near_rel(shade_off_axis(Reflection::kPhong, Viewer::kInfinite).specular,
                       gray(1.0f)));
}

TEST(LightingViewer, LocalViewerBlinnPhong) {
  // H = normalize(L + V) bisects 0 and -45 degrees: N.H = cos 22.5 = 0.92388;
  // 0.92388^8 = 0.53079.
  EXPECT_TRUE(near_rel(shade_off_axis(Reflection::kBlinnPhong, Viewer::kLocal).specular,
                       gray(0.53079004f)));
}

TEST(LightingViewer, InfiniteViewerBlinnPhong) {
  // H = normalize((0,0,1) + (0,0,1)) = (0, 0, 1): N.H = 1; 1^8 = 1.
  EXPECT_TRUE(near_rel(shade_off_axis(Reflection::kBlinnPhong, Viewer::kInfinite).specular,
                       gray(1.0f)));
}

TEST(LightingViewer, DiffuseDoesNotDependOnTheViewer) {
  // N.L = 1: diffuse = 0.8 for either viewer.
  EXPECT_TRUE(near_abs(shade_off_axis(Reflection::kPhong, Viewer::kLocal).diffuse, gray(0.8f)));
  EXPECT_TRUE(
      near_abs(shade_off_axis(Reflection::kPhong, Viewer::kInfinite).diffuse, gray(0.8f)));
}

TEST(LightingViewer, InfiniteViewerWithPointLight) {
  // Point light at (0, 3, 1), point p = (0, 0, -3), N = (0, 0, 1): the light is at
  // (0, 3, 4) from p, d = 5, L = (0, 0.6, 0.8), N.L = 0.8, diffuse = 0.8 * 0.8 = 0.64.
  // Infinite viewer: V = (0, 0, 1), H = normalize(0, 0.6, 1.8) = (0, 0.31623, 0.94868);
  // (N.H)^2 = 1.8^2 / 3.6 = 0.9, so (N.H)^4 = 0.81. H varies per point here (L does),
  // unlike the directional case, even though V is constant.
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kInfinite);
  model.lights = {point_light({0, 3, 1})};
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 4;
  PointTerms r = shade_point(model, m, {0, 0, -3}, kFacingViewer);
  EXPECT_TRUE(near_abs(r.diffuse, gray(0.64f)));
  EXPECT_TRUE(near_rel(r.specular, gray(0.81f)));
}

// ---------------------------------------------------------------------------------------
// Emission

TEST(LightingEmission, AddedUnlitWithNoLights) {
  LightingModel model = dark_model();
  model.scene_ambient = {0.2f, 0.2f, 0.2f};
  Material m = black_material();
  m.emission = {0.1f, 0.2f, 0.3f};
  m.ambient = {0.5f, 0.5f, 0.5f};
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // e + a_m a_scene = (0.1, 0.2, 0.3) + 0.1 = (0.2, 0.3, 0.4).
  EXPECT_TRUE(near_abs(r.ambient, {0.2f, 0.3f, 0.4f}));
  EXPECT_TRUE(near_abs(r.sum(), {0.2f, 0.3f, 0.4f}));
}

TEST(LightingEmission, NotAttenuatedAndPresentOnTheUnlitSide) {
  LightingModel model = dark_model();
  // A weak point light behind the surface: N.L < 0 and att = 1/100.
  model.lights = {point_light({0, 0, -10}, 100)};
  Material m = black_material();
  m.emission = {0.1f, 0.2f, 0.3f};
  m.diffuse = {1, 1, 1, 1};
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // Only e remains: (0.1, 0.2, 0.3), with no factor of att.
  EXPECT_TRUE(near_abs(r.ambient, {0.1f, 0.2f, 0.3f}));
  EXPECT_TRUE(near_abs(r.sum(), {0.1f, 0.2f, 0.3f}));
}

// ---------------------------------------------------------------------------------------
// Attenuation

// A point light at the eye and the surface at distance d = 2 facing it: L = (0, 0, 1),
// N.L = 1, V = (0, 0, 1) so N.H = 1. Material and light colours make the unattenuated
// terms ambient = 0.5 * 0.4 = 0.2, diffuse = 0.8, specular = 1 * 1^5 = 1.
PointTerms shade_at_distance_two(const EyeLight& light) {
  LightingModel model = dark_model();
  model.lights = {light};
  model.lights[0].ambient = {0.4f, 0.4f, 0.4f};
  Material m = black_material();
  m.ambient = {0.5f, 0.5f, 0.5f};
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 5;
  return shade_point(model, m, {0, 0, -2}, kFacingViewer);
}

void expect_attenuated(const PointTerms& r, float att) {
  EXPECT_TRUE(near_abs(r.ambient, gray(0.2f * att)));
  EXPECT_TRUE(near_abs(r.diffuse, gray(0.8f * att)));
  EXPECT_TRUE(near_rel(r.specular, gray(1.0f * att)));
}

TEST(LightingAttenuation, Constant) {
  // att = 1 / k0 = 1 / 2 = 0.5, independent of d.
  expect_attenuated(shade_at_distance_two(point_light({0, 0, 0}, 2, 0, 0)), 0.5f);
}

TEST(LightingAttenuation, Linear) {
  // att = 1 / (k1 d) = 1 / (2 * 2) = 0.25.
  expect_attenuated(shade_at_distance_two(point_light({0, 0, 0}, 0, 2, 0)), 0.25f);
}

TEST(LightingAttenuation, Quadratic) {
  // att = 1 / (k2 d^2) = 1 / (2 * 4) = 0.125.
  expect_attenuated(shade_at_distance_two(point_light({0, 0, 0}, 0, 0, 2)), 0.125f);
}

TEST(LightingAttenuation, AllThreeTerms) {
  // att = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1 / 3.
  expect_attenuated(shade_at_distance_two(point_light({0, 0, 0}, 1, 0.5f, 0.25f)), 1.0f / 3);
}

TEST(LightingAttenuation, LinearFalloffPresetHalvesAtRange) {
  PointLight light;
  light.position = {0, 0, 0};
  light.attenuation = Attenuation::linear_falloff(2);
  EyeLight e = to_eye_light(light, Mat4::identity());
  // linear_falloff(2) = 1 / (1 + d / 2): k0 = 1, k1 = 0.5, k2 = 0.
  EXPECT_FLOAT_EQ(e.attenuation.constant, 1);
  EXPECT_FLOAT_EQ(e.attenuation.linear, 0.5f);
  EXPECT_FLOAT_EQ(e.attenuation.quadratic, 0);
  // At d = 2 = range: 1 / (1 + 1) = 0.5.
  expect_attenuated(shade_at_distance_two(e), 0.5f);
}

TEST(LightingAttenuation, InverseSquarePreset) {
  PointLight light;
  light.position = {0, 0, 0};
  light.attenuation = Attenuation::inverse_square(4);
  EyeLight e = to_eye_light(light, Mat4::identity());
  // inverse_square(4) = 1 / (1 + (d / 4)^2): k0 = 1, k1 = 0, k2 = 1/16.
  EXPECT_FLOAT_EQ(e.attenuation.constant, 1);
  EXPECT_FLOAT_EQ(e.attenuation.linear, 0);
  EXPECT_FLOAT_EQ(e.attenuation.quadratic, 0.0625f);
  // At d = 2: 1 / (1 + 4/16) = 0.8.
  expect_attenuated(shade_at_distance_two(e), 0.8f);
  // At d = 4 = range: 1 / (1 + 1) = 0.5 (light at z = 2, point at z = -2).
  e.position = {0, 0, 2, 1};
  expect_attenuated(shade_at_distance_two(e), 0.5f);
}

TEST(LightingAttenuation, DirectionalLightsAreNeverAttenuated) {
  // k0..k2 set as if for a strong falloff, but w = 0: att = 1, so the terms are the
  // unattenuated 0.2, 0.8, 1 (L = (0, 0, 1) as for the point light above).
  EyeLight light = directional({0, 0, 1});
  light.attenuation.constant = 4;
  light.attenuation.linear = 3;
  light.attenuation.quadratic = 2;
  expect_attenuated(shade_at_distance_two(light), 1.0f);
}

// ---------------------------------------------------------------------------------------
// Spot lights. The spot is at the eye, S = (0, 0, -1), att = 1; the material is diffuse
// 0.8 only, and the normal faces the light (N = L) so N.L = 1 and diffuse = 0.8 spot.

PointTerms shade_under_spot(const EyeLight& spot, Vec3 p) {
  LightingModel model = dark_model();
  model.lights = {spot};
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  const Vec3 to_light = normalize(spot.position.xyz() - p);
  return shade_point(model, m, p, to_light);
}

// The point at distance 2 from the spot, `degrees` off its axis.
Vec3 off_axis(double degrees) {
  return {static_cast<float>(2 * std::sin(degrees * kDeg)), 0.0f,
          static_cast<float>(-2 * std::cos(degrees * kDeg))};
}

TEST(LightingSpot, InsideTheConeWithExponent) {
  // 30 degrees off axis: -L.S = cos 30 = 0.86603 >= cos 45; spot = 0.86603^4 = 0.5625;
  // diffuse = 0.8 * 0.5625 = 0.45.
  EXPECT_TRUE(near_rel(shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 45, 4), off_axis(30))
                           .diffuse,
                       gray(0.45f)));
}

TEST(LightingSpot, InsideTheConeWithExponentZeroIsUnweighted) {
  // spot = 0.86603^0 = 1; diffuse = 0.8.
  EXPECT_TRUE(near_rel(shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 45, 0), off_axis(30))
                           .diffuse,
                       gray(0.8f)));
}

TEST(LightingSpot, ExactlyAtTheCutoffIsInside) {
  // Cutoff 0 makes the edge of the cone its axis, where the comparison is exact:
  // p = (0, 0, -2), L = (0, 0, 1), -L.S = 1 = cos 0. GL's rule is inside when
  // -L.S >= cos(cutoff), so spot = 1^3 = 1 and diffuse = 0.8 (a strict > would give 0).
  EXPECT_TRUE(near_rel(
      shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 0, 3), {0, 0, -2}).diffuse,
      gray(0.8f)));
  // Cutoff 90, p = (2, 0, 0): L = (-1, 0, 0), -L.S = 0 = cos 90: inside, and with
  // exponent 0 the weight is max(0, 0)^0 = 1, so diffuse = 0.8.
  EXPECT_TRUE(near_rel(
      shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 90, 0), {2, 0, 0}).diffuse,
      gray(0.8f)));
}

TEST(LightingSpot, JustOutsideTheConeIsDark) {
  // 46 degrees off a 45-degree cone: -L.S = cos 46 = 0.69466 < cos 45 = 0.70711: spot = 0,
  // which zeroes the light's ambient, diffuse and specular terms alike.
  EyeLight spot = spot_light({0, 0, 0}, {0, 0, -1}, 45, 0);
  spot.ambient = {1, 1, 1};
  LightingModel model = dark_model();
  model.lights = {spot};
  Material m = black_material();
  m.ambient = {0.5f, 0.5f, 0.5f};
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  m.specular = {1, 1, 1};
  const Vec3 p = off_axis(46);
  PointTerms r = shade_point(model, m, p, normalize(-p));
  EXPECT_EQ(r.ambient, gray(0));
  EXPECT_EQ(r.diffuse, gray(0));
  EXPECT_EQ(r.specular, gray(0));
  // Just inside, at 44 degrees: spot = 1 (exponent 0), diffuse = 0.8 (N = L).
  EXPECT_TRUE(near_rel(shade_under_spot(spot, off_axis(44)).diffuse, gray(0.8f)));
  // Off axis in y rather than x: the cone is round. (0, 2 sin 46, -2 cos 46) is outside.
  const Vec3 py{0, p.x, p.z};
  EXPECT_EQ(shade_under_spot(spot, py).diffuse, gray(0));
}

TEST(LightingSpot, Cutoff180IsNoCone) {
  // p = (0, 0, 2) is directly behind the spot direction: L = (0, 0, -1), -L.S = -1, which
  // any cone would reject; cutoff 180 means no cone and weight 1 whatever the exponent.
  // diffuse = 0.8 (N = L).
  EXPECT_TRUE(near_abs(
      shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 180, 10), {0, 0, 2}).diffuse,
      gray(0.8f)));
  // And 30 degrees off the axis the exponent is ignored too: 0.8, not 0.8 * cos^10 30.
  EXPECT_TRUE(near_abs(
      shade_under_spot(spot_light({0, 0, 0}, {0, 0, -1}, 180, 10), off_axis(30)).diffuse,
      gray(0.8f)));
}

TEST(LightingSpot, AttenuationAndSpotMultiply) {
  // 30 degrees off axis at d = 2 with att = 1 / (k2 d^2) = 1 / (0.5 * 4) = 0.5 and
  // spot = cos^2 30 = 0.75: diffuse = 0.8 * 0.5 * 0.75 = 0.3.
  EyeLight spot = spot_light({0, 0, 0}, {0, 0, -1}, 60, 2);
  spot.attenuation.constant = 0;
  spot.attenuation.quadratic = 0.5f;
  EXPECT_TRUE(near_rel(shade_under_spot(spot, off_axis(30)).diffuse, gray(0.3f)));
}

// ---------------------------------------------------------------------------------------
// Two-sided lighting at the equation level: the caller flips the normal and picks the
// back material; the equation itself is unchanged.

TEST(LightingTwoSided, FlippedNormalAndBackMaterialGiveTheBackColour) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kLocal);
  model.scene_ambient = {0.2f, 0.2f, 0.2f};
  // L = normalize(0, 1, 1) = (0, 0.70711, 0.70711), on the viewer's side.
  model.lights = {directional(normalize(Vec3{0, 1, 1}))};
  Material front = black_material();
  front.ambient = {0.2f, 0.2f, 0.2f};
  front.diffuse = {0.8f, 0.1f, 0.1f, 1.0f};
  front.specular = {1, 1, 1};
  front.shininess = 8;
  Material back = black_material();
  back.ambient = {0.1f, 0.3f, 0.5f};
  back.diffuse = {0.2f, 0.6f, 0.4f, 0.5f};
  back.specular = {0.5f, 0.5f, 0.5f};
  back.shininess = 8;
  // The surface at p = (0, 0, -5) faces away from the viewer: front normal (0, 0, -1).
  const Vec3 n_front{0, 0, -1};

  // Front side as is: N.L = -0.70711, so no diffuse and (f_i = 0) no specular;
  // ambient = 0.2 * 0.2 = 0.04.
  PointTerms f = shade_point(model, front, kOnAxis, n_front);
  EXPECT_TRUE(near_abs(f.ambient, gray(0.04f)));
  EXPECT_EQ(f.diffuse, gray(0));
  EXPECT_EQ(f.specular, gray(0));

  // Back side: N = -n_front = (0, 0, 1), N.L = 0.70711.
  //   ambient  = a_back * 0.2 = (0.02, 0.06, 0.1)
  //   diffuse  = 0.70711 * (0.2, 0.6, 0.4) = (0.14142, 0.42426, 0.28284)
  //   specular: V = (0, 0, 1), H bisects 0 and 45 degrees, N.H = cos 22.5 = 0.92388,
  //             0.92388^8 = 0.53079, times s_back = 0.5: 0.26540
  //   alpha    = the back material's diffuse alpha, 0.5
  PointTerms b = shade_point(model, back, kOnAxis, -n_front);
  EXPECT_TRUE(near_abs(b.ambient, {0.02f, 0.06f, 0.1f}));
  EXPECT_TRUE(near_abs(b.diffuse, {0.14142136f, 0.42426407f, 0.28284271f}));
  EXPECT_TRUE(near_rel(b.specular, gray(0.26539502f)));
  EXPECT_FLOAT_EQ(b.alpha, 0.5f);
}

// ---------------------------------------------------------------------------------------
// Colour material. One light with N = L = V = H = (0, 0, 1) (directional, infinite
// viewer), white a_i = d_i = s_i = 1, and scene ambient 0.5, so
//   ambient  = e + 0.5 a_m + 1 * a_m = e + 1.5 a_m
//   diffuse  = d_m
//   specular = s_m * 1^10 = s_m
// Material: a_m = (0.1, 0.2, 0.3), d_m = (0.4, 0.5, 0.6, alpha 0.9),
// s_m = (0.7, 0.8, 0.9), e = (0.01, 0.02, 0.03); colour c = (0.25, 0.5, 0.75, 0.35).
//   material ambient term:  (0.01 + 0.15, 0.02 + 0.3, 0.03 + 0.45) = (0.16, 0.32, 0.48)
//   ambient replaced by c:  (0.01 + 0.375, 0.02 + 0.75, 0.03 + 1.125) = (0.385, 0.77, 1.155)
//   emission replaced by c: (0.25 + 0.15, 0.5 + 0.3, 0.75 + 0.45) = (0.4, 0.8, 1.2)

struct ColorMaterialCase {
  ColorMaterial mode;
  Vec3 ambient, diffuse, specular;
  float alpha;
};

void PrintTo(const ColorMaterialCase& c, std::ostream* os) {
  *os << "mode " << static_cast<int>(c.mode);
}

class LightingColorMaterial : public ::testing::TestWithParam<ColorMaterialCase> {};

TEST_P(LightingColorMaterial, ReplacesExactlyTheNamedProperty) {
  const ColorMaterialCase& want = GetParam();
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kInfinite);
  model.scene_ambient = {0.5f, 0.5f, 0.5f};
  EyeLight light = directional({0, 0, 1});
  light.ambient = {1, 1, 1};
  model.lights = {light};
  Material m;
  m.ambient = {0.1f, 0.2f, 0.3f};
  m.diffuse = {0.4f, 0.5f, 0.6f, 0.9f};
  m.specular = {0.7f, 0.8f, 0.9f};
  m.emission = {0.01f, 0.02f, 0.03f};
  m.shininess = 10;
  PointTerms r = shade_point(model, m, {0, 0, -5}, {0, 0, 1}, want.mode,
                             {0.25f, 0.5f, 0.75f, 0.35f});
  EXPECT_TRUE(near_abs(r.ambient, want.ambient));
  EXPECT_TRUE(near_abs(r.diffuse, want.diffuse));
  EXPECT_TRUE(near_rel(r.specular, want.specular));
  EXPECT_FLOAT_EQ(r.alpha, want.alpha);
}

constexpr Vec3 kMaterialAmbientTerm{0.16f, 0.32f, 0.48f};
constexpr Vec3 kMaterialDiffuse{0.4f, 0.5f, 0.6f};
constexpr Vec3 kMaterialSpecular{0.7f, 0.8f, 0.9f};
constexpr Vec3 kColor{0.25f, 0.5f, 0.75f};

INSTANTIATE_TEST_SUITE_P(
    Modes, LightingColorMaterial,
    ::testing::Values(
        // Alpha comes from the colour exactly when the diffuse colour is replaced.
        ColorMaterialCase{ColorMaterial::kNone, kMaterialAmbientTerm, kMaterialDiffuse,
                          kMaterialSpecular, 0.9f},
        ColorMaterialCase{ColorMaterial::kAmbient, {0.385f, 0.77f, 1.155f}, kMaterialDiffuse,
                          kMaterialSpecular, 0.9f},
        ColorMaterialCase{ColorMaterial::kDiffuse, kMaterialAmbientTerm, kColor,
                          kMaterialSpecular, 0.35f},
        ColorMaterialCase{ColorMaterial::kAmbientAndDiffuse, {0.385f, 0.77f, 1.155f}, kColor,
                          kMaterialSpecular, 0.35f},
        ColorMaterialCase{ColorMaterial::kSpecular, kMaterialAmbientTerm, kMaterialDiffuse,
                          kColor, 0.9f},
        ColorMaterialCase{ColorMaterial::kEmission, {0.4f, 0.8f, 1.2f}, kMaterialDiffuse,
                          kMaterialSpecular, 0.9f}),
    [](const ::testing::TestParamInfo<ColorMaterialCase>& info) {
      switch (info.param.mode) {
        case ColorMaterial::kNone: return std::string("None");
        case ColorMaterial::kAmbient: return std::string("Ambient");
        case ColorMaterial::kDiffuse: return std::string("Diffuse");
        case ColorMaterial::kAmbientAndDiffuse: return std::string("AmbientAndDiffuse");
        case ColorMaterial::kSpecular: return std::string("Specular");
        case ColorMaterial::kEmission: return std::string("Emission");
      }
      return std::string("Unknown");
    });

// ---------------------------------------------------------------------------------------
// Alpha and colour channels

TEST(LightingAlpha, IsTheMaterialDiffuseAlpha) {
  LightingModel model = dark_model();
  Material m = black_material();
  m.diffuse = {0.8f, 0.8f, 0.8f, 0.25f};
  // No lights: alpha = 0.25.
  EXPECT_FLOAT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).alpha, 0.25f);
  // Lit, attenuated, from behind or in front: alpha is not part of the sum, still 0.25.
  model.lights = {directional({0, 0, 1}), point_light({0, 0, -10}, 3)};
  EXPECT_FLOAT_EQ(shade_point(model, m, kOnAxis, kFacingViewer).alpha, 0.25f);
  EXPECT_FLOAT_EQ(shade_point(model, m, kOnAxis, -kFacingViewer).alpha, 0.25f);
  // A colour that replaces anything but the diffuse colour leaves the material's alpha.
  EXPECT_FLOAT_EQ(shade_point(model, m, kOnAxis, kFacingViewer, ColorMaterial::kEmission,
                              {1, 1, 1, 0.75f})
                      .alpha,
                  0.25f);
}

TEST(LightingChannels, LightAndMaterialColoursMultiplyChannelByChannel) {
  LightingModel model = dark_model(Reflection::kBlinnPhong, Viewer::kInfinite);
  model.scene_ambient = {0.1f, 0.2f, 0.3f};
  EyeLight light = directional({0, 0, 1});  // N.L = 1, N.H = 1
  light.ambient = {0.5f, 0.25f, 1.0f};
  light.diffuse = {0.9f, 0.6f, 0.3f};
  light.specular = {0.2f, 0.4f, 0.8f};
  model.lights = {light};
  Material m = black_material();
  m.ambient = {0.4f, 0.8f, 0.2f};
  m.diffuse = {0.5f, 0.25f, 0.75f, 1};
  m.specular = {1.0f, 0.25f, 0.5f};
  m.shininess = 20;
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  // ambient  = a_m a_scene + a_m a_i = (0.04 + 0.2, 0.16 + 0.2, 0.06 + 0.2) = (0.24, 0.36, 0.26)
  // diffuse  = d_m d_i = (0.45, 0.15, 0.225)
  // specular = s_m s_i * 1^20 = (0.2, 0.1, 0.4)
  EXPECT_TRUE(near_abs(r.ambient, {0.24f, 0.36f, 0.26f}));
  EXPECT_TRUE(near_abs(r.diffuse, {0.45f, 0.15f, 0.225f}));
  EXPECT_TRUE(near_rel(r.specular, {0.2f, 0.1f, 0.4f}));
}

TEST(LightingChannels, NoCrossTalkBetweenChannels) {
  LightingModel model = dark_model();
  EyeLight light = directional({0, 0, 1});
  light.diffuse = {1, 0, 0};  // red light
  light.specular = {0, 0, 1};
  model.lights = {light};
  Material m = black_material();
  m.diffuse = {0, 1, 0, 1};  // green surface
  m.specular = {1, 1, 0};
  // Red light on a green surface: (1 * 0, 0 * 1, 0 * 0) = 0; blue highlight on a
  // yellow-specular surface: (0 * 1, 0 * 1, 1 * 0) = 0.
  PointTerms r = shade_point(model, m, kOnAxis, kFacingViewer);
  EXPECT_EQ(r.diffuse, gray(0));
  EXPECT_EQ(r.specular, gray(0));
}

TEST(LightingChannels, TermsAreUnclamped) {
  LightingModel model = dark_model();
  EyeLight light = directional({0, 0, 1});
  light.diffuse = {3, 3, 3};
  model.lights = {light, light};
  Material m = black_material();
  m.diffuse = {0.5f, 0.5f, 0.5f, 1};
  // Two lights of diffuse 3 at N.L = 1: 2 * 3 * 0.5 = 3 (clamping is the caller's job).
  EXPECT_TRUE(near_abs(shade_point(model, m, kOnAxis, kFacingViewer).diffuse, gray(3.0f)));
}

}  // namespace
}  // namespace softlight
