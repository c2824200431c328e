// Custom shading hooks (softlight/shader.hpp) and the example shaders of examples/.
#include <gtest/gtest.h>

#include <memory>
#include <set>

#include "shaders/rim.hpp"
#include "shaders/toon.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

class ConstantShader : public SurfaceShader {
 public:
  void shade(const ShaderInput& in, const ShaderOutput& out) const override {
    for (int i = 0; i < in.count; ++i) out.r[i] = 0.25f, out.g[i] = 0.5f, out.b[i] = 0.75f, out.a[i] = 1.0f;
  }
};

// The standard terms summed: the equation itself, through the hook.
class StandardShader : public SurfaceShader {
 public:
  void shade(const ShaderInput& in, const ShaderOutput& out) const override {
    std::vector<float> t(static_cast<std::size_t>(in.count) * 9);
    const int n = in.count;
    float* a[3] = {&t[0], &t[n], &t[2 * n]};
    float* d[3] = {&t[3 * n], &t[4 * n], &t[5 * n]};
    float* s[3] = {&t[6 * n], &t[7 * n], &t[8 * n]};
    in.standard_terms(a, d, s, out.a);
    float* rgb[3] = {out.r, out.g, out.b};
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < n; ++i) rgb[c][i] = a[c][i] + d[c][i] + s[c][i];
  }
};

Scene sphere_scene() {
  Scene s;
  s.camera.position = {0.2f, 0.3f, 3.2f};
  Material m;
  m.diffuse = {0.7f, 0.3f, 0.2f, 1};
  m.specular = {0.6f, 0.6f, 0.6f};
  m.shininess = 30;
  s.add(make_uv_sphere(1, 48, 24), m);
  PointLight lamp;
  lamp.position = {2, 2, 3};
  s.lights.push_back(lamp);
  DirectionalLight fill;
  fill.direction = {1, -0.2f, -0.5f};
  s.lights.push_back(fill);
  return s;
}

RenderOptions small(ShadingMode mode) {
  RenderOptions o;
  o.width = 80;
  o.height = 60;
  o.shading = mode;
  o.threads = 2;
  return o;
}

TEST(CustomShader, ItsColourIsWhatTheObjectShowsInEveryShadingMode) {
  Scene s = sphere_scene();
  s.objects[0].shader = std::make_shared<ConstantShader>();
  for (ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    RenderOptions o = small(mode);
    o.format = PixelFormat::kRgba32f;
    const Image image = render(s, o);
    const Vec4 p = image.pixel(40, 30);
    // Per-vertex colours are interpolated perspective-correct: equal up to rounding.
    EXPECT_NEAR(p.x, 0.25f, 2e-6f) << static_cast<int>(mode);
    EXPECT_NEAR(p.y, 0.5f, 2e-6f);
    EXPECT_NEAR(p.z, 0.75f, 2e-6f);
    EXPECT_EQ(image.pixel(1, 1).x, 0.0f) << "background untouched";
  }
}

TEST(CustomShader, StandardTermsThroughTheHookGiveTheSameImage) {
  const Scene plain = sphere_scene();
  Scene hooked = plain;
  hooked.objects[0].shader = std::make_shared<StandardShader>();
  for (ShadingMode mode : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    const Image a = render(plain, small(mode)), b = render(hooked, small(mode));
    int differ = 0;
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x) {
        const Vec4 p = a.pixel(x, y), q = b.pixel(x, y);
        differ += p.x != q.x || p.y != q.y || p.z != q.z;
      }
    EXPECT_EQ(differ, 0) << static_cast<int>(mode);
  }
}

TEST(CustomShader, ToonShaderUsesAFewFlatBands) {
  Scene s = sphere_scene();
  s.lights.resize(1);
  s.objects[0].shader = std::make_shared<examples::ToonShader>(3, 0.2f);
  const Image image = render(s, small(ShadingMode::kPhong));
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const std::uint8_t* p = image.data() + y * image.row_bytes() + 4 * x;
      colours.insert(p[0] | p[1] << 8 | p[2] << 16);
    }
  // Background, outline, ambient-only, three bands, highlight: at most 7 colours.
  EXPECT_LE(colours.size(), 7u);
  EXPECT_GE(colours.size(), 4u);
}

TEST(CustomShader, RimShaderBrightensTheSilhouetteOnly) {
  Scene s = sphere_scene();
  RenderOptions o = small(ShadingMode::kPhong);
  o.format = PixelFormat::kRgba32f;
  const Image plain = render(s, o);
  s.objects[0].shader = std::make_shared<examples::RimShader>(Vec3{1, 1, 1}, 0.0f);
  const Image rim = render(s, o);
  // The centre faces the viewer: (1 - N.V)^5 is about 0. The limb is lit by the rim.
  EXPECT_NEAR(rim.pixel(41, 29).y, plain.pixel(41, 29).y, 2e-3f);
  int brighter = 0;
  for (int x = 0; x < 80; ++x) {
    const float p = plain.pixel(x, 30).y, r = rim.pixel(x, 30).y;
    brighter += r > p + 0.2f;
  }
  EXPECT_GE(brighter, 2);
}

TEST(CustomShader, ExamplesRunAndWriteTheirSheets) {
  for (const char* example : {EXAMPLE_RIM_LIGHT, EXAMPLE_TOON}) {
    const std::string out = std::string(SOFTLIGHT_TEST_OUTPUT_DIR) + "/example.png";
    std::remove(out.c_str());
    const std::string command = std::string(example) + " " + out + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << example;
    const Image sheet = read_png(out);
    EXPECT_GT(sheet.width(), 800) << example;
  }
}

}  // namespace
