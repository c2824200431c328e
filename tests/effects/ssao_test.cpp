// Screen-space ambient occlusion: the factors of simple layouts, the pipeline's use of
// them, determinism and validation.
#include "effects/ssao.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/thread_pool.hpp"
#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "tools/demo.hpp"
#include "softlight/error.hpp"
#include "softlight/scene.hpp"

namespace softlight {
namespace {

Material grey() {
  Material m;
  m.ambient = {0.5f, 0.5f, 0.5f};
  m.diffuse = {0.6f, 0.6f, 0.6f, 1};
  m.specular = {0.2f, 0.2f, 0.2f};
  return m;
}

RenderOptions ao_output(int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.format = PixelFormat::kRgba32f;
  o.output = RenderOutput::kAmbientOcclusion;
  o.threads = 2;
  return o;
}

// Pixel of a world point under the scene's camera (row 0 at the top).
Vec2 pixel_of(const Scene& s, const RenderOptions& o, Vec3 world) {
  const Mat4 clip_from_world =
      s.camera.clip_from_eye(float(o.width) / float(o.height)) * s.camera.eye_from_world();
  const Vec4 c = clip_from_world * Vec4{world.x, world.y, world.z, 1};
  return {(c.x / c.w + 1) * 0.5f * float(o.width), (1 - c.y / c.w) * 0.5f * float(o.height)};
}

float factor_at(const Image& ao, Vec2 p) { return ao.pixel(int(p.x), int(p.y)).x; }

// A plane facing the camera has nothing above it: every sample lies in front of the
// surface seen through its pixel, so the factor is exactly 1, blurred or not.
TEST(Ssao, PlaneFacingTheCameraIsOneEverywhere) {
  for (bool blur : {false, true}) {
    Scene s;
    s.camera.position = {0, 0, 4};
    s.camera.target = {0, 0, 0};
    s.add(make_plane(40, 40, 4, 4), grey(), rotate(90, {1, 0, 0}));
    RenderOptions o = ao_output(160, 120);
    o.ssao.blur = blur;
    const Image ao = render(s, o);
    for (int y = 0; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x)
        ASSERT_EQ(ao.pixel(x, y).x, 1.0f) << x << "," << y << " blur " << blur;
  }
}

// The same holds for a plane seen at a slant (the floor of a scene up to the horizon)
// and for the background above it.
TEST(Ssao, SlantedPlaneAndBackgroundAreOne) {
  Scene s;
  s.camera.position = {0, 1.5f, 5};
  s.camera.target = {0, 0, 0};
  s.add(make_plane(60, 60, 8, 8), grey());
  RenderOptions o = ao_output(200, 150);
  const Image ao = render(s, o);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) ASSERT_EQ(ao.pixel(x, y).x, 1.0f) << x << "," << y;
}

Scene box_on_floor() {
  Scene s;
  s.camera.position = {0, 2.5f, 5};
  s.camera.target = {0, 0.3f, 0};
  s.add(make_plane(20, 20, 4, 4), grey());
  s.add(make_cube(1.0f), grey(), translate({0, 0.5f, 0}));
  return s;
}

// The floor in front of the box, where it meets the box's front face, is occluded by
// the face; the floor two metres away (four radii) and the box's top are not.
TEST(Ssao, BoxOnAPlaneDarkensTheCreaseOnly) {
  Scene s = box_on_floor();
  RenderOptions o = ao_output(320, 240);
  const Image ao = render(s, o);
  const float crease = factor_at(ao, pixel_of(s, o, {0, 0, 0.56f}));
  const float face_foot = factor_at(ao, pixel_of(s, o, {0, 0.04f, 0.5f}));
  EXPECT_LT(crease, 0.85f);
  EXPECT_LT(face_foot, 0.85f);
  EXPECT_EQ(factor_at(ao, pixel_of(s, o, {2.2f, 0, 1.5f})), 1.0f);
  EXPECT_EQ(factor_at(ao, pixel_of(s, o, {-2.5f, 0, 0})), 1.0f);
  EXPECT_EQ(factor_at(ao, pixel_of(s, o, {0, 1.0f, 0})), 1.0f);  // the middle of the top
  // Further from the box, less occlusion.
  EXPECT_GT(factor_at(ao, pixel_of(s, o, {0, 0, 0.8f})), crease);
}

// The range check: a wall far behind the box (beyond twice the radius in depth) does
// not darken the box's silhouette, nor does the box darken the wall.
TEST(Ssao, DistantOccludersDoNotDarken) {
  Scene s;
  s.camera.position = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.add(make_plane(40, 40, 4, 4), grey(), translate({0, 0, -3}) * rotate(90, {1, 0, 0}));
  s.add(make_cube(1.0f), grey());
  RenderOptions o = ao_output(200, 150);
  const Image ao = render(s, o);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) ASSERT_EQ(ao.pixel(x, y).x, 1.0f) << x << "," << y;
}

Scene no_ambient_scene() {
  Scene s = box_on_floor();
  s.ambient = {0, 0, 0};
  Material m = grey();
  m.emission = {0.05f, 0.02f, 0.0f};
  for (Object& o : s.objects) o.material = m;
  DirectionalLight sun;
  sun.direction = {-0.3f, -1, -0.4f};
  s.lights = {sun};
  PointLight bulb;
  bulb.position = {1, 2, 1};
  s.lights.push_back(bulb);
  return s;
}

// With no ambient light anywhere SSAO has nothing to scale: the images are identical.
TEST(Ssao, NoAmbientLightMeansTheSameImageBitForBit) {
  const Scene s = no_ambient_scene();
  for (ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    RenderOptions o;
    o.width = 160;
    o.height = 120;
    o.shading = mode;
    const Image off = render(s, o);
    o.ssao.enabled = true;
    const Image on = render(s, o);
    ASSERT_EQ(std::memcmp(off.data(), on.data(), off.row_bytes() * off.height()), 0) << int(mode);
  }
}

// And where there is ambient light, SSAO darkens some pixels and brightens none.
TEST(Ssao, AmbientLightIsOnlyDarkened) {
  Scene s = box_on_floor();
  s.ambient = {0.6f, 0.6f, 0.6f};
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.format = PixelFormat::kRgba32f;
  const Image off = render(s, o);
  o.ssao.enabled = true;
  const Image on = render(s, o);
  int darker = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      ASSERT_LE(on.pixel(x, y).x, off.pixel(x, y).x);
      darker += on.pixel(x, y).x < off.pixel(x, y).x;
    }
  EXPECT_GT(darker, 50);
}

// The pipeline's use of forced factors: a triangle covering the target, lit by a light
// without ambient; the ambient output is then e + a_m a_scene ao per pixel (shaded per
// pixel), and the Gouraud colour is the unoccluded one less (1 - ao) a_m a_scene.
TEST(Ssao, ForcedFactorsScaleTheAmbientTerm) {
  constexpr int kW = 32, kH = 16;
  std::vector<float> ao(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) ao[y * kW + x] = float(x) / (kW - 1) * (y % 2 ? 0.5f : 1.0f);
  const std::vector<Vec3> positions = {{-10, -10, -2}, {10, -10, -2}, {0, 10, -2}};
  const std::vector<Vec3> normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const std::vector<std::uint32_t> indices = {0, 1, 2};
  Material m;
  m.ambient = {0.4f, 0.6f, 0.8f};
  m.diffuse = {0.3f, 0.3f, 0.3f, 1};
  m.specular = {0, 0, 0};
  m.emission = {0.1f, 0.05f, 0.0f};
  const Vec3 scene_ambient{0.5f, 0.25f, 1.0f};
  for (ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud}) {
    for (bool occluded : {false, true}) {
      Frame frame;
      frame.clip_from_eye = perspective(90, float(kW) / kH, 0.5f, 10);
      frame.output = mode == ShadingMode::kPhong ? RenderOutput::kAmbient : RenderOutput::kColor;
      frame.ambient_occlusion = occluded ? ao.data() : nullptr;
      DrawState st;
      auto model = std::make_shared<LightingModel>();
      model->scene_ambient = scene_ambient;
      EyeLight light;
      light.position = {0, 0, 1, 0};
      light.diffuse = {1, 1, 1};
      model->lights.push_back(light);
      st.lighting = model;
      st.front = st.back = m;
      st.shading = mode;
      frame.states.push_back(st);
      Draw d;
      d.geometry.positions3 = positions;
      d.geometry.normals = normals;
      d.geometry.indices = indices;
      frame.draws.push_back(d);
      std::vector<float> color(kW * kH * 4), depth(kW * kH);
      ColorTarget t;
      t.data = reinterpret_cast<std::uint8_t*>(color.data());
      t.width = kW;
      t.height = kH;
      t.row_stride = kW * 16;
      t.format = TargetFormat::kRgba32f;
      Pipeline(1).render(frame, t, depth.data());
      const float a[3] = {m.ambient.x * scene_ambient.x, m.ambient.y * scene_ambient.y,
                          m.ambient.z * scene_ambient.z};
      const float e[3] = {m.emission.x, m.emission.y, m.emission.z};
      // Unlit by the light's diffuse term: N.L = 1 here with d_m = 0.3, so the Gouraud
      // colour is e + a + 0.3 before occlusion.
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const float f = occluded ? ao[y * kW + x] : 1.0f;
          for (int c = 0; c < 3; ++c) {
            const float got = color[(y * kW + x) * 4 + c];
            const float want = mode == ShadingMode::kPhong
                                   ? e[c] + a[c] * f
                                   : std::min(1.0f, e[c] + a[c] + 0.3f) - (1 - f) * a[c];
            ASSERT_NEAR(got, std::max(0.0f, want), 2e-6f)
                << x << "," << y << " c" << c << " mode " << int(mode);
          }
        }
    }
  }
}

TEST(Ssao, ImagesDoNotDependOnTheThreadCount) {
  const DemoScene demo = make_demo("ssao");
  const DemoPanel& panel = demo.panels[1];
  for (RenderOutput out : {RenderOutput::kColor, RenderOutput::kAmbientOcclusion}) {
    RenderOptions o = panel.options;
    o.output = out;
    o.threads = 1;
    const Image one = render(panel.scene, o);
    for (int threads : {2, 3, 8}) {
      o.threads = threads;
      const Image many = render(panel.scene, o);
      ASSERT_EQ(std::memcmp(one.data(), many.data(), one.row_bytes() * one.height()), 0) << threads;
    }
  }
}

TEST(Ssao, ComputeIsTheSameWithAndWithoutAPool) {
  // The module on its own, from hand-made buffers: one thread vs a pool.
  SsaoBuffers b;
  b.width = 64;
  b.height = 48;
  b.clip_from_eye = perspective(60, 64.0f / 48, 0.1f, 100);
  const std::size_t n = 64 * 48;
  std::vector<float> depth(n), rgba(n * 4, 0.0f);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = y * 64 + x;
      depth[i] = x < 32 ? 0.98f : 0.99f;  // a step: the near half occludes the far half
      rgba[i * 4 + 2] = 1.0f;             // normal (0, 0, 1) encoded
      rgba[i * 4 + 0] = rgba[i * 4 + 1] = 0.5f;
      rgba[i * 4 + 3] = 1.0f;
    }
  ssao_buffers_from_normal_pass(depth.data(), rgba.data(), 64, 48, b.clip_from_eye, b);
  SsaoOptions so;
  so.radius = 4.0f;  // the step is about 5 units deep: within twice the radius
  std::vector<float> single(n), pooled(n);
  compute_ssao(b, so, single.data(), nullptr);
  ThreadPool pool(3);
  compute_ssao(b, so, pooled.data(), &pool);
  EXPECT_EQ(single, pooled);
  EXPECT_LT(single[24 * 64 + 33], 1.0f);  // next to the step, on the far side
  EXPECT_EQ(single[24 * 64 + 30], 1.0f);  // on the near side
}

// A radius so small that 0.1 radius (the blur's plane tolerance) and 0.02 radius (the
// bias) round to 0 in float made the blur divide 0 by 0, and NaN factors reached the
// image. Such radii are refused; the smallest accepted one keeps every factor finite.
TEST(Ssao, TinyRadiiAreRefusedAndTheSmallestAcceptedOneStaysFinite) {
  for (float r : {1e-45f, 1e-30f, 1e-7f, std::nextafter(kMinSsaoRadius, 0.0f)}) {
    SsaoOptions bad;
    bad.radius = r;
    EXPECT_THROW(validate_ssao(bad), InputError) << r;
  }
  SsaoBuffers b;
  b.width = 16;
  b.height = 12;
  b.clip_from_eye = perspective(60, 16.0f / 12, 0.1f, 100);
  const std::size_t n = 16 * 12;
  std::vector<float> depth(n), rgba(n * 4, 0.0f);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const std::size_t i = y * 16 + x;
      depth[i] = x < 8 ? 0.98f : 0.99f;
      rgba[i * 4 + 0] = rgba[i * 4 + 1] = 0.5f;  // normal (0, 0, 1) encoded
      rgba[i * 4 + 2] = rgba[i * 4 + 3] = 1.0f;
    }
  ssao_buffers_from_normal_pass(depth.data(), rgba.data(), 16, 12, b.clip_from_eye, b);
  for (bool blur : {false, true}) {
    SsaoOptions so;
    so.radius = kMinSsaoRadius;
    so.blur = blur;
    std::vector<float> factors(n, -1.0f);
    compute_ssao(b, so, factors.data(), nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_TRUE(factors[i] >= 0.0f && factors[i] <= 1.0f) << i << ": " << factors[i] << " blur " << blur;
    }
  }
}

TEST(Ssao, SettingsAreValidated) {
  SsaoOptions ok;
  EXPECT_NO_THROW(validate_ssao(ok));
  ok.samples = 1;
  EXPECT_NO_THROW(validate_ssao(ok));
  ok.samples = kMaxSsaoSamples;
  EXPECT_NO_THROW(validate_ssao(ok));
  for (float r : {0.0f, -1.0f, NAN, INFINITY}) {
    SsaoOptions bad;
    bad.radius = r;
    EXPECT_THROW(validate_ssao(bad), InputError) << r;
  }
  for (int n : {0, -3, kMaxSsaoSamples + 1}) {
    SsaoOptions bad;
    bad.samples = n;
    EXPECT_THROW(validate_ssao(bad), InputError) << n;
  }
  for (float k : {-0.5f, NAN, 100.0f}) {
    SsaoOptions bad;
    bad.strength = k;
    EXPECT_THROW(validate_ssao(bad), InputError) << k;
  }
  // render() checks them when SSAO is on (or the ao output is asked for).
  Scene s = box_on_floor();
  RenderOptions o;
  o.width = 32;
  o.height = 24;
  o.ssao.enabled = true;
  o.ssao.samples = 0;
  try {
    render(s, o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("between 1 and 256"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace softlight
