// Texturing through render(): filtering, level selection, the texture stage's order
// (emission, texture environment, alpha, specular), normal and bump maps, tangents.
// Expected values are computed by hand from the lighting equation and GL's rules.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "softlight/scene.hpp"

namespace {

using namespace softlight;

constexpr int kSize = 64;

// A 2 x 2 square in z = 0 facing +z, uv (0, 0) at (-1, -1) and (1, 1) at (1, 1), seen
// by an orthographic camera that maps it onto the whole kSize x kSize image.
Mesh square() {
  Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

Scene square_scene(const Material& material) {
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 0, 5};
  s.camera.height = 2.0f;
  s.ambient = {0, 0, 0};
  s.add(square(), material);
  return s;
}

// Emits nothing, reflects the scene ambient fully: the lit colour is exactly a_scene.
Material ambient_only() {
  Material m;
  m.ambient = {1, 1, 1};
  m.diffuse = {0, 0, 0, 1};
  m.specular = {0, 0, 0};
  return m;
}

RenderOptions float_options(int size = kSize) {
  RenderOptions o;
  o.width = o.height = size;
  o.format = PixelFormat::kRgba32f;
  o.threads = 2;
  return o;
}

std::shared_ptr<const Texture> texture_of(int w, int h, Vec4 (*f)(int, int)) {
  TextureImage im;
  im.width = w;
  im.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) im.texels.push_back(f(x, y));
  return std::make_shared<const Texture>(im);
}

std::shared_ptr<const Texture> constant_texture(Vec4 c) {
  TextureImage im;
  im.width = im.height = 4;
  im.texels.assign(16, c);
  return std::make_shared<const Texture>(im);
}

TEST(Texturing, NearestFilterShowsEachTexelUnderAmbientOnlyLight) {
  Scene s = square_scene(ambient_only());
  s.ambient = {1, 1, 1};
  s.objects[0].maps.diffuse.texture =
      texture_of(4, 4, [](int x, int y) { return Vec4{x / 3.0f, y / 3.0f, 0.5f, 1.0f}; });
  s.objects[0].maps.diffuse.sampler.min_filter = TextureFilter::kNearest;
  s.objects[0].maps.diffuse.sampler.mag_filter = TextureFilter::kNearest;
  for (ShadingMode shading : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    RenderOptions o = float_options();
    o.shading = shading;
    const Image image = render(s, o);
    for (int py = 0; py < kSize; ++py)
      for (int px = 0; px < kSize; ++px) {
        // Row 0 of the image is the top, v = 1; 16 pixels per texel.
        const int tx = px / 16, ty = (kSize - 1 - py) / 16;
        const Vec4 p = image.pixel(px, py);
        ASSERT_EQ(p.x, tx / 3.0f) << px << "," << py << " shading " << static_cast<int>(shading);
        ASSERT_EQ(p.y, ty / 3.0f) << px << "," << py;
        ASSERT_EQ(p.z, 0.5f);
      }
  }
}

TEST(Texturing, BilinearFilteringOfALinearGradientIsLinear) {
  Scene s = square_scene(ambient_only());
  s.ambient = {1, 1, 1};
  // Texel x of 8 holds (x + 0.5) / 8, its centre's u: bilinear filtering between texel
  // centres reproduces u itself.
  s.objects[0].maps.diffuse.texture = texture_of(8, 8, [](int x, int) { return Vec4{(x + 0.5f) / 8, 0, 0, 1}; });
  s.objects[0].maps.diffuse.sampler.min_filter = TextureFilter::kLinear;
  s.objects[0].maps.diffuse.sampler.wrap_s = TextureWrap::kClampToEdge;
  const Image image = render(s, float_options());
  for (int px = 4; px < kSize - 4; ++px) {  // between the first and last texel centres
    const float u = (px + 0.5f) / kSize;
    EXPECT_NEAR(image.pixel(px, 20).x, u, 2e-6f) << px;
  }
}

// A 256-texel texture over 64 pixels is minified 4 times: lambda = 2, so nearest-mipmap
// sampling reads level 2 everywhere; 128 texels give level 1. The levels are marked.
TEST(Texturing, MipmapLevelSelectionFollowsTheTexelToPixelRatio) {
  for (int side : {64, 128, 256, 512}) {
    std::vector<TextureImage> levels;
    for (int w = side, i = 0; w >= 1; w /= 2, ++i) {
      TextureImage im;
      im.width = im.height = w;
      im.texels.assign(static_cast<std::size_t>(w) * w, Vec4{i / 16.0f, 0, 0, 1});
      levels.push_back(im);
    }
    Scene s = square_scene(ambient_only());
    s.ambient = {1, 1, 1};
    s.objects[0].maps.diffuse.texture = std::make_shared<const Texture>(Texture::from_levels(levels));
    s.objects[0].maps.diffuse.sampler.min_filter = TextureFilter::kNearestMipmapNearest;
    s.objects[0].maps.diffuse.sampler.mag_filter = TextureFilter::kNearest;
    const Image image = render(s, float_options());
    const int expected = static_cast<int>(std::log2(side / kSize));
    EXPECT_EQ(image.pixel(10, 50).x * 16.0f, static_cast<float>(expected)) << side;
    EXPECT_EQ(image.pixel(40, 7).x * 16.0f, static_cast<float>(expected)) << side;
  }
}

// Receding floor: levels grow with distance, from level 0 in front.
TEST(Texturing, MipmapLevelsGrowAlongARecedingPlane) {
  std::vector<TextureImage> levels;
  for (int w = 512, i = 0; w >= 1; w /= 2, ++i) {
    TextureImage im;
    im.width = im.height = w;
    im.texels.assign(static_cast<std::size_t>(w) * w, Vec4{i / 16.0f, 0, 0, 1});
    levels.push_back(im);
  }
  Scene s;
  s.camera.position = {0, 1, 2};
  s.camera.target = {0, 0, -6};
  s.ambient = {1, 1, 1};
  Mesh floor = make_plane(40, 40, 1, 1);
  s.add(std::move(floor), ambient_only(), translate({0, 0, -18}));
  s.objects[0].maps.diffuse.texture = std::make_shared<const Texture>(Texture::from_levels(levels));
  s.objects[0].maps.diffuse.sampler.min_filter = TextureFilter::kNearestMipmapNearest;
  RenderOptions o = float_options(128);
  o.background = {0, 0, 1, 1};  // marks the sky above the horizon
  const Image image = render(s, o);
  float previous = -1;
  int lowest = 99, highest = -1;
  for (int py = 127; py >= 0; --py) {
    const Vec4 p = image.pixel(64, py);
    if (p.z == 1.0f) break;  // the horizon
    const float level = p.x * 16.0f;
    EXPECT_GE(level, previous) << "row " << py;
    previous = level;
    lowest = std::min(lowest, static_cast<int>(level));
    highest = std::max(highest, static_cast<int>(level));
  }
  EXPECT_EQ(lowest, 0);
  EXPECT_GE(highest, 4);
}

// One directional light along the view axis, N.L = N.H = 1: diffuse = d_m, specular =
// s_m (shininess 1). With a diffuse map T the colour is clamp(a + d) T + s (separate
// specular), per channel.
Material lit_material() {
  Material m;
  m.ambient = {0.1f, 0.2f, 0.0f};
  m.diffuse = {0.5f, 0.4f, 0.9f, 0.8f};
  m.specular = {0.2f, 0.1f, 0.3f};
  m.shininess = 1;
  return m;
}

Scene lit_square() {
  Scene s = square_scene(lit_material());
  s.ambient = {1, 1, 1};
  DirectionalLight l;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  return s;
}

TEST(Texturing, DiffuseMapModulatesTheLitColourBeforeTheSpecularIsAdded) {
  Scene s = lit_square();
  s.objects[0].maps.diffuse.texture = constant_texture({0.5f, 0.25f, 1.0f, 0.5f});
  for (ShadingMode shading : {ShadingMode::kPhong, ShadingMode::kGouraud, ShadingMode::kFlat}) {
    RenderOptions o = float_options();
    o.shading = shading;
    o.viewer = Viewer::kInfinite;
    const Vec4 p = render(s, o).pixel(30, 30);
    EXPECT_NEAR(p.x, (0.1f + 0.5f) * 0.5f + 0.2f, 1e-6f) << static_cast<int>(shading);
    EXPECT_NEAR(p.y, (0.2f + 0.4f) * 0.25f + 0.1f, 1e-6f);
    EXPECT_NEAR(p.z, 1.0f * 1.0f + 0.3f > 1 ? 1.0f : 0.0f, 1e-6f);  // clamp(0.9) * 1 + 0.3 -> 1
    EXPECT_NEAR(p.w, 0.8f * 0.5f, 1e-6f);
  }
}

TEST(Texturing, EmissionAlphaAndSpecularMapsScaleTheirTerms) {
  Scene s = lit_square();
  s.objects[0].material.emission = {0.2f, 0.0f, 0.0f};
  s.objects[0].maps.emission.texture = constant_texture({0.5f, 0.5f, 0.5f, 1});
  s.objects[0].maps.alpha.texture = constant_texture({0.25f, 0.9f, 0.9f, 1});
  s.objects[0].maps.specular.texture = constant_texture({0.5f, 1.0f, 0.0f, 1});
  RenderOptions o = float_options();
  o.viewer = Viewer::kInfinite;
  const Vec4 p = render(s, o).pixel(30, 30);
  EXPECT_NEAR(p.x, 0.2f * 0.5f + 0.1f + 0.5f + 0.2f * 0.5f, 1e-6f);
  EXPECT_NEAR(p.y, 0.2f + 0.4f + 0.1f, 1e-6f);
  EXPECT_NEAR(p.z, 0.9f, 1e-6f);
  EXPECT_NEAR(p.w, 0.8f * 0.25f, 1e-6f);
}

// A lit sphere with point and spot lights, as a reference for the normal-map tests.
Scene lit_sphere() {
  Scene s;
  s.camera.position = {0.3f, 0.5f, 3.5f};
  Material m = lit_material();
  m.shininess = 30;
  s.add(make_uv_sphere(1.0f, 48, 24), m);
  PointLight lamp;
  lamp.position = {2, 2, 3};
  s.lights.push_back(lamp);
  SpotLight spot;
  spot.position = {-2, 1, 2};
  spot.direction = {2, -1, -2};
  spot.cutoff_degrees = 30;
  s.lights.push_back(spot);
  return s;
}

bool same_bytes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return false;
  return std::equal(a.data(), a.data() + a.row_bytes() * a.height(), b.data());
}

TEST(Texturing, FlatNormalMapAndFlatBumpMapReproduceTheUnmappedImageExactly) {
  const Scene plain = lit_sphere();
  RenderOptions o;
  o.width = 96;
  o.height = 80;
  const Image reference = render(plain, o);
  Scene normal = plain;
  normal.objects[0].maps.normal.texture = constant_texture({128 / 255.0f, 128 / 255.0f, 1.0f, 1.0f});
  EXPECT_TRUE(same_bytes(render(normal, o), reference));
  Scene bump = plain;
  bump.objects[0].maps.bump.texture = constant_texture({0.7f, 0.7f, 0.7f, 1.0f});
  bump.objects[0].maps.bump_scale = 5;
  EXPECT_TRUE(same_bytes(render(bump, o), reference));
}

// A normal map tilting every normal by 30 degrees towards +u (the tangent) or +v (the
// bitangent): a light along +x (or +y) that grazes the unmapped square then lights it
// with N.L = sin 30 = 1/2.
TEST(Texturing, NormalMapTiltsTowardsTheTangentAndBitangent) {
  // 8-bit encoding (255 t - 128) / 127: t for 1/2 and for cos 30.
  const float half = (127.0f * 0.5f + 128.0f) / 255.0f, zero = 128 / 255.0f;
  const float cos30 = (127.0f * std::sqrt(0.75f) + 128.0f) / 255.0f;
  struct Case {
    Vec4 texel;
    Vec3 light_travels;
    float expected;
  };
  const Case cases[] = {
      {{half, zero, cos30, 1}, {-1, 0, 0}, 0.5f},  // tilted to +x, light from +x
      {{half, zero, cos30, 1}, {1, 0, 0}, 0.0f},   // light from -x
      {{zero, half, cos30, 1}, {0, -1, 0}, 0.5f},  // tilted to +y (v grows upwards)
      {{zero, half, cos30, 1}, {0, 1, 0}, 0.0f},
  };
  for (const Case& c : cases) {
    Material m;
    m.ambient = {0, 0, 0};
    m.diffuse = {1, 1, 1, 1};
    Scene s = square_scene(m);
    DirectionalLight l;
    l.direction = c.light_travels;
    s.lights.push_back(l);
    s.objects[0].maps.normal.texture = constant_texture(c.texel);
    const Vec4 p = render(s, float_options()).pixel(32, 32);
    EXPECT_NEAR(p.x, c.expected, 2e-3f) << c.light_travels.x << "," << c.light_travels.y;
  }
}

// Mirrored in x (scale -1, 1, 1), the square's u runs along -x and v still along +y: a
// normal tilted towards +v must still face +y.
TEST(Texturing, NormalMapHandednessFollowsAMirroringTransform) {
  const float half = (127.0f * 0.5f + 128.0f) / 255.0f, zero = 128 / 255.0f;
  const float cos30 = (127.0f * std::sqrt(0.75f) + 128.0f) / 255.0f;
  for (float light_y : {-1.0f, 1.0f}) {
    Material m;
    m.ambient = {0, 0, 0};
    m.diffuse = {1, 1, 1, 1};
    Scene s = square_scene(m);
    s.objects[0].world_from_model = scale({-1, 1, 1});
    DirectionalLight l;
    l.direction = {0, light_y, 0};
    s.lights.push_back(l);
    s.objects[0].maps.normal.texture = constant_texture({zero, half, cos30, 1});
    const Vec4 p = render(s, float_options()).pixel(32, 32);
    EXPECT_NEAR(p.x, light_y < 0 ? 0.5f : 0.0f, 2e-3f) << "light travelling " << light_y;
  }
}

TEST(Texturing, BumpMapSlopeTiltsTheNormalDownhill) {
  // Heights rising along +u: the surface faces -u, so a light from -x lights it.
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {1, 1, 1, 1};
  Scene s = square_scene(m);
  DirectionalLight l;
  l.direction = {1, 0, 0};  // from -x
  s.lights.push_back(l);
  s.objects[0].maps.bump.texture = texture_of(64, 64, [](int x, int) { return Vec4{x / 64.0f, 0, 0, 1}; });
  s.objects[0].maps.bump.sampler.min_filter = TextureFilter::kLinear;
  s.objects[0].maps.bump_scale = 64.0f;  // height step per texel 1/64, times 64: slope 1
  const Vec4 p = render(s, float_options()).pixel(32, 32);
  // Tangent-space normal (-1, 0, 1) / sqrt 2: N.L = 1 / sqrt 2.
  EXPECT_NEAR(p.x, std::sqrt(0.5f), 1e-3f);
}

TEST(Texturing, MapsNeedTextureCoordinates) {
  Scene s = lit_sphere();
  s.objects[0].maps.diffuse.texture = constant_texture({0, 0, 0, 1});
  Mesh bare = make_uv_sphere(1.0f, 48, 24);
  const Image with_uv = render(s, RenderOptions{});
  bare.texcoords.clear();
  s.objects[0].mesh = std::make_shared<const Mesh>(bare);
  Scene plain = lit_sphere();
  EXPECT_TRUE(same_bytes(render(s, RenderOptions{}), render(plain, RenderOptions{})));
  EXPECT_FALSE(same_bytes(with_uv, render(plain, RenderOptions{})));
}

TEST(Tangents, PlaneTangentsFollowUAndHandednessGivesV) {
  const Mesh plane = make_plane(2, 2, 2, 2);
  const std::vector<Vec4> t = generate_tangents(plane);
  ASSERT_EQ(t.size(), plane.positions.size());
  // Find the directions of increasing u and v on the plane from two vertices.
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Vec3 n = plane.normals[i];
    const Vec3 tan{t[i].x, t[i].y, t[i].z};
    EXPECT_NEAR(length(tan), 1.0f, 1e-6f);
    EXPECT_NEAR(dot(tan, n), 0.0f, 1e-6f);
    const Vec3 bit = cross(n, tan) * t[i].w;
    // u and v change along tan and bit: check with the first triangle's vertices.
    const std::uint32_t a = plane.indices[0], b = plane.indices[1];
    const Vec3 dp = plane.positions[b] - plane.positions[a];
    const Vec2 duv = plane.texcoords[b] - plane.texcoords[a];
    const float scale = 1.0f;  // plane of 2 units over uv 0..1
    EXPECT_NEAR(dot(dp, tan) / 2.0f * scale, duv.x, 1e-5f);
    EXPECT_NEAR(dot(dp, bit) / 2.0f * scale, duv.y, 1e-5f);
  }
}

TEST(Tangents, SphereTangentsAreUnitAndOrthogonalWithoutTexcoordsToo) {
  Mesh sphere = make_uv_sphere(1.0f, 16, 8);
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Vec4> t = generate_tangents(sphere);
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Vec3 tan{t[i].x, t[i].y, t[i].z};
      EXPECT_NEAR(length(tan), 1.0f, 1e-5f) << i;
      EXPECT_NEAR(dot(tan, normalize(sphere.normals[i])), 0.0f, 1e-5f) << i;
      EXPECT_TRUE(t[i].w == 1.0f || t[i].w == -1.0f);
    }
    sphere.texcoords.clear();
  }
}

}  // namespace
