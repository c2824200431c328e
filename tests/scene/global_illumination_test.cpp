// Virtual point lights (scene/global_illumination.hpp) and the energy-conserving
// specular through render().
#include "scene/global_illumination.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lighting/lighting.hpp"
#include "softlight/error.hpp"

namespace softlight {
namespace {

constexpr double kPi = std::numbers::pi;

Material matte(float grey) {
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {grey, grey, grey, 1};
  return m;
}

// A square emissive panel `size` wide at height h over a large grey floor, facing down
// (make_plane faces +y; turned half a turn about x it faces -y).
Scene panel_over_floor(float size, float h, Vec3 emission, float floor_grey = 0.5f) {
  Scene s;
  s.ambient = {0, 0, 0};
  s.camera.position = {0, 0.3f, 1.5f};
  s.camera.target = {0, 0, 0};
  s.add(make_plane(20, 20, 1, 1), matte(floor_grey));
  Material panel = matte(0);
  panel.diffuse = {0, 0, 0, 1};
  panel.emission = emission;
  s.add(make_plane(size, size, 2, 2), panel, translate({0, h, 0}) * rotate(180, {1, 0, 0}));
  s.global_illumination.enabled = true;
  return s;
}

TEST(GlobalIllumination, VplCounts) {
  Scene s = panel_over_floor(1, 0.5f, {1, 1, 1});
  s.global_illumination.vpl_count = 100;
  EXPECT_EQ(virtual_point_lights(s, {}).size(), 100u);
  s.global_illumination.bounce = true;
  EXPECT_EQ(virtual_point_lights(s, {}).size(), 200u);
  s.global_illumination.enabled = false;
  EXPECT_EQ(virtual_point_lights(s, {}).size(), 0u);
  EXPECT_EQ(lights_to_render(s).size(), 0u);
  // No emitter: only the bounce VPLs.
  s = panel_over_floor(1, 0.5f, {0, 0, 0});
  s.global_illumination.vpl_count = 10;
  s.global_illumination.bounce = true;
  EXPECT_EQ(virtual_point_lights(s, {}).size(), 10u);
}

TEST(GlobalIllumination, EmittedPowerIsEmissionTimesArea) {
  // Panel 1.5 x 1.5 scaled by 2: area 9. A cosine VPL of colour c radiates pi c, so
  // the VPLs together radiate e A = (0.8, 0.4, 0.2) * 9 = (7.2, 3.6, 1.8).
  Scene s;
  Material panel = matte(0);
  panel.emission = {0.8f, 0.4f, 0.2f};
  s.add(make_plane(1.5f, 1.5f, 3, 2), panel, translate({0, 2, 0}) * scale({2, 2, 2}));
  s.global_illumination.enabled = true;
  s.global_illumination.vpl_count = 37;
  const std::vector<SpotLight> vpls = virtual_point_lights(s, {});
  ASSERT_EQ(vpls.size(), 37u);
  Vec3 power;
  for (const SpotLight& v : vpls) {
    power += v.color.diffuse * static_cast<float>(kPi);
    EXPECT_EQ(v.color.specular, (Vec3{0, 0, 0}));
    EXPECT_EQ(v.color.ambient, (Vec3{0, 0, 0}));
    EXPECT_EQ(v.cutoff_degrees, 90.0f);
    EXPECT_EQ(v.exponent, 1.0f);
    EXPECT_NEAR(v.direction.y, 1.0f, 1e-6f);  // the panel faces +y
    // On the panel, just off its surface.
    EXPECT_NEAR(v.position.y, 2.0f, 1e-2f);
    EXPECT_GT(v.position.y, 2.0f);
    EXPECT_LE(std::abs(v.position.x), 1.5f);
    EXPECT_LE(std::abs(v.position.z), 1.5f);
  }
  EXPECT_NEAR(power.x, 7.2f, 1e-4f);
  EXPECT_NEAR(power.y, 3.6f, 1e-4f);
  EXPECT_NEAR(power.z, 1.8f, 1e-4f);
}

TEST(GlobalIllumination, SameSeedSameVpls) {
  Scene s = panel_over_floor(1, 0.5f, {1, 1, 1});
  s.global_illumination.vpl_count = 64;
  s.global_illumination.bounce = true;
  DirectionalLight sun;
  sun.direction = {0, -1, 0};
  const std::vector<Light> direct{sun};
  const std::vector<SpotLight> a = virtual_point_lights(s, direct), b = virtual_point_lights(s, direct);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].color.diffuse, b[i].color.diffuse);
  }
  s.global_illumination.seed = 2;
  const std::vector<SpotLight> c = virtual_point_lights(s, direct);
  int moved = 0;
  for (std::size_t i = 0; i < a.size(); ++i) moved += a[i].position == c[i].position ? 0 : 1;
  EXPECT_GT(moved, 120);
}

TEST(GlobalIllumination, ClampBoundsTheContribution) {
  // Attenuation 1 / (clamp^2 + d^2): a receiver touching the panel gets at most
  // sum c_i / clamp^2 (with N.L and the spot weight at most 1), however close it is.
  Scene s = panel_over_floor(1, 0.5f, {1, 1, 1});
  s.global_illumination.vpl_count = 256;
  for (const float clamp : {0.25f, 0.05f}) {
    s.global_illumination.clamp = clamp;
    const std::vector<SpotLight> vpls = virtual_point_lights(s, {});
    LightingModel model;
    model.scene_ambient = {0, 0, 0};
    double bound = 0;
    for (const SpotLight& v : vpls) {
      model.lights.push_back(to_eye_light(v, Mat4::identity()));
      EXPECT_EQ(v.attenuation.constant, clamp * clamp);
      EXPECT_EQ(v.attenuation.linear, 0.0f);
      EXPECT_EQ(v.attenuation.quadratic, 1.0f);
      bound += v.color.diffuse.x / (clamp * clamp);
    }
    // The brightest point: just under the panel at one of its VPLs, facing up at it.
    const Vec3 below = vpls[17].position - Vec3{0, 1e-4f, 0};
    const float near_value = shade_point(model, matte(1), below, {0, 1, 0}).diffuse.x;
    EXPECT_LE(near_value, bound);
    // A single VPL there contributes exactly c / (clamp^2 + d^2) at d = 1e-4 (N.L = 1, spot 1).
    LightingModel one;
    one.scene_ambient = {0, 0, 0};
    one.lights.push_back(to_eye_light(vpls[17], Mat4::identity()));
    const float single = shade_point(one, matte(1), below, {0, 1, 0}).diffuse.x;
    const double d = vpls[17].position.y - below.y;
    EXPECT_NEAR(single, vpls[17].color.diffuse.x / (clamp * clamp + d * d), 1e-3 * single);
  }
}

TEST(GlobalIllumination, EmissivePanelLightsTheFloorBelowIt) {
  // A 1 x 1 panel of emission e = 1 at h = 0.5 over a floor of diffuse 0.5. The panel's
  // radiance is e / pi (see the units note in global_illumination.cpp), so the
  // irradiance under its centre is pi (e / pi) F = F with
  //   F = (2 / pi) 2 [0.5 / sqrt(0.5) atan(0.5 / sqrt(0.5))] = 0.554126
  // (the form factor of a 2a x 2b rectangle, a = b = h = 0.5), and the floor there
  // shows 0.5 F = 0.277063. The clamp 0.02 changes 1 / d^2 by less than 0.2% at d >= 0.5.
  Scene s = panel_over_floor(1, 0.5f, {1, 1, 1});
  s.global_illumination.vpl_count = 1024;
  s.global_illumination.clamp = 0.02f;
  RenderOptions o;
  // Odd sizes: the middle pixel's centre is the image centre, which sees the target.
  o.width = 65;
  o.height = 65;
  o.format = PixelFormat::kRgba32f;
  o.threads = 2;
  const float ra = std::sqrt(0.5f);
  const double form_factor = 2 / kPi * 2 * (0.5 / ra * std::atan(0.5 / ra));
  const double expected = 0.5 * form_factor;
  EXPECT_NEAR(expected, 0.277063, 1e-6);
  // The camera looks at the floor point under the panel's centre, under the panel.
  const Image with = render(s, o);
  s.global_illumination.enabled = false;
  const Image without = render(s, o);
  const float lit = with.pixel(32, 32).x, dark = without.pixel(32, 32).x;
  EXPECT_EQ(dark, 0.0f);  // no lights, no ambient
  EXPECT_NEAR(lit, expected, 0.01 * expected) << lit;
}

TEST(GlobalIllumination, BounceCarriesTheDirectDiffuseLight) {
  // A 2 x 2 floor of diffuse (0.5, 0.25, 1) under a sun straight down of diffuse 0.8:
  // E = 0.8 everywhere, and each of n bounce VPLs stands for area 4 / n, so its
  // colour is d_m E (4 / n) / pi.
  Scene s;
  Material floor = matte(0);
  floor.diffuse = {0.5f, 0.25f, 1, 1};
  s.add(make_plane(2, 2, 2, 2), floor);
  s.global_illumination.enabled = true;
  s.global_illumination.bounce = true;
  s.global_illumination.vpl_count = 16;
  DirectionalLight sun;
  sun.direction = {0, -1, 0};
  sun.color.diffuse = {0.8f, 0.8f, 0.8f};
  const std::vector<Light> direct{sun};
  const std::vector<SpotLight> vpls = virtual_point_lights(s, direct);
  ASSERT_EQ(vpls.size(), 16u);
  const float k = 0.8f * 4 / 16 / static_cast<float>(kPi);
  for (const SpotLight& v : vpls) {
    EXPECT_NEAR(v.color.diffuse.x, 0.5f * k, 1e-6f);
    EXPECT_NEAR(v.color.diffuse.y, 0.25f * k, 1e-6f);
    EXPECT_NEAR(v.color.diffuse.z, 1.0f * k, 1e-6f);
    EXPECT_NEAR(v.direction.y, 1.0f, 1e-6f);
  }
}

TEST(GlobalIllumination, RefusesSettingsOutOfRange) {
  Scene s = panel_over_floor(1, 0.5f, {1, 1, 1});
  s.global_illumination.vpl_count = kMaxVplCount + 1;
  EXPECT_THROW(virtual_point_lights(s, {}), InputError);
  s.global_illumination.vpl_count = 0;
  EXPECT_THROW(virtual_point_lights(s, {}), InputError);
  s.global_illumination.vpl_count = 8;
  s.global_illumination.clamp = 0;
  EXPECT_THROW(virtual_point_lights(s, {}), InputError);
  RenderOptions o;
  o.width = o.height = 8;
  EXPECT_THROW(render(s, o), InputError);
}

TEST(EnergyConservingRender, HighlightScaledByTheNormalization) {
  // A plane facing the camera, a light from behind the camera, an infinite viewer: at
  // every point L = V = H = N = +z, so X = 1 and the pixel is s_m s_i = 0.1 times the
  // factor: Blinn-Phong (32 + 8) / (8 pi) = 1.5915494 -> 0.15915494; Phong (32 + 2) /
  // (2 pi) = 5.4112682 -> 0.54112682; without the option 0.1.
  Scene s;
  s.ambient = {0, 0, 0};
  s.camera.position = {0, 0, 5};
  Material m = matte(0);
  m.specular = {0.1f, 0.1f, 0.1f};
  m.shininess = 32;
  s.add(make_plane(4, 4, 1, 1), m, rotate(90, {1, 0, 0}));
  DirectionalLight l;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  RenderOptions o;
  o.width = o.height = 16;
  o.viewer = Viewer::kInfinite;
  o.format = PixelFormat::kRgba32f;
  o.threads = 1;
  EXPECT_NEAR(render(s, o).pixel(8, 8).x, 0.1f, 1e-6f);
  o.energy_conserving = true;
  EXPECT_NEAR(render(s, o).pixel(8, 8).x, 0.15915494f, 1e-6f);
  o.reflection = Reflection::kPhong;
  EXPECT_NEAR(render(s, o).pixel(8, 8).x, 0.54112682f, 1e-6f);
}

}  // namespace
}  // namespace softlight
