// Whole images compared with committed goldens (tests/golden/*.png), and the
// determinism of whole frames across thread counts.
//
// Tolerance: 2/255 per channel, with at most 0.1% of pixels over it. The goldens were
// rendered with the AVX-512 kernel; the AVX2 and SSE2 kernels round differently in the
// last bits (fused multiply-add, reciprocal forms), which moves a few values by 1/255.
#include <gtest/gtest.h>

#include <cstring>

#include "golden/golden.hpp"
#include "tools/demo.hpp"
#include "softlight/scene.hpp"

namespace softlight::test {
namespace {

const GoldenOptions kTolerance{2, 0.001};

TEST(Golden, DemoScenes) {
  for (const std::string& name : demo_names()) {
    DemoScene demo = make_demo(name);
    EXPECT_TRUE(matches_golden(render_demo(demo), "demo_" + name, kTolerance)) << name;
  }
}

Scene lit_spheres() {
  Scene s;
  s.camera.position = {0, 1.5f, 6};
  s.camera.target = {0, 0, 0};
  s.ambient = {0.05f, 0.05f, 0.05f};
  Material m;
  m.ambient = {0.2f, 0.2f, 0.3f};
  m.diffuse = {0.3f, 0.5f, 0.8f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 40;
  s.add(make_uv_sphere(0.8f, 12, 8), m, translate({-1.8f, 0, 0}));
  m.diffuse = {0.8f, 0.5f, 0.2f, 1};
  s.add(make_torus(0.6f, 0.25f, 24, 12), m, rotate(60, {1, 0, 0}));
  m.diffuse = {0.4f, 0.8f, 0.3f, 1};
  s.add(make_cube(1.1f), m, translate({1.8f, 0, 0}) * rotate(30, {1, 1, 0}));
  m.diffuse = {0.6f, 0.6f, 0.6f, 1};
  m.specular = {0.2f, 0.2f, 0.2f};
  s.add(make_plane(8, 8, 4, 4), m, translate({0, -1, 0}));
  DirectionalLight sun;
  sun.direction = {-0.4f, -1, -0.6f};
  sun.color.diffuse = {0.8f, 0.8f, 0.8f};
  s.lights.push_back(sun);
  PointLight p;
  p.position = {2, 2, 2};
  p.color.diffuse = {0.6f, 0.3f, 0.3f};
  p.attenuation = Attenuation::inverse_square(4);
  s.lights.push_back(p);
  SpotLight spot;
  spot.position = {-1.8f, 3, 1};
  spot.direction = {0, -1, -0.3f};
  spot.cutoff_degrees = 25;
  spot.exponent = 4;
  s.lights.push_back(spot);
  return s;
}

RenderOptions small(ShadingMode mode, Reflection reflection = Reflection::kBlinnPhong) {
  RenderOptions o;
  o.width = 240;
  o.height = 160;
  o.shading = mode;
  o.reflection = reflection;
  return o;
}

TEST(Golden, ShadingModes) {
  Scene s = lit_spheres();
  EXPECT_TRUE(matches_golden(render(s, small(ShadingMode::kFlat)), "shapes_flat", kTolerance));
  EXPECT_TRUE(matches_golden(render(s, small(ShadingMode::kGouraud)), "shapes_gouraud", kTolerance));
  EXPECT_TRUE(matches_golden(render(s, small(ShadingMode::kPhong)), "shapes_phong", kTolerance));
}

TEST(Golden, PhongReflectionInfiniteViewerSrgb) {
  Scene s = lit_spheres();
  RenderOptions o = small(ShadingMode::kPhong, Reflection::kPhong);
  o.viewer = Viewer::kInfinite;
  o.gamma = Gamma::kSrgb;
  EXPECT_TRUE(matches_golden(render(s, o), "shapes_phong_reflection_infinite_srgb", kTolerance));
}

TEST(Golden, OrthographicTwoSidedSeparateSpecular) {
  Scene s = lit_spheres();
  s.camera.projection = Projection::kOrthographic;
  s.camera.height = 4;
  Material back;
  back.diffuse = {0.9f, 0.1f, 0.6f, 1};
  for (Object& o : s.objects) o.back_material = back;
  RenderOptions o = small(ShadingMode::kPhong);
  o.two_sided = true;
  o.separate_specular = true;
  o.cull = CullMode::kNone;
  EXPECT_TRUE(matches_golden(render(s, o), "shapes_ortho_two_sided", kTolerance));
}

TEST(Determinism, DemoIsBitIdenticalForOneTwoAndEightThreads) {
  DemoScene demo = make_demo("default");
  RenderOptions options = demo.panels.front().options;
  options.threads = 1;
  Image one = render(demo.panels.front().scene, options);
  for (int threads : {2, 8}) {
    options.threads = threads;
    Image other = render(demo.panels.front().scene, options);
    ASSERT_EQ(other.row_bytes() * other.height(), one.row_bytes() * one.height());
    EXPECT_EQ(std::memcmp(one.data(), other.data(), one.row_bytes() * one.height()), 0)
        << threads << " threads";
  }
}

TEST(Determinism, FloatOutputIsBitIdenticalAcrossThreadCounts) {
  Scene s = lit_spheres();
  RenderOptions o = small(ShadingMode::kGouraud);
  o.format = PixelFormat::kRgba32f;
  o.threads = 1;
  Image one = render(s, o);
  o.threads = 8;
  Image eight = render(s, o);
  EXPECT_EQ(std::memcmp(one.data(), eight.data(), one.row_bytes() * one.height()), 0);
}

}  // namespace
}  // namespace softlight::test
