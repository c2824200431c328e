#include "scenes.hpp"

#include <cmath>
#include <stdexcept>

namespace compare {

using softlight::Attenuation;
using softlight::DirectionalLight;
using softlight::Light;
using softlight::LightColors;
using softlight::Mat4;
using softlight::Material;
using softlight::Mesh;
using softlight::PointLight;
using softlight::SpotLight;
using softlight::Vec3;
using softlight::Vec4;

std::size_t BenchScene::triangles() const {
  std::size_t n = 0;
  for (const Instance& i : instances) n += meshes[i.mesh]->triangle_count();
  return n;
}

std::size_t BenchScene::drawn_vertices() const {
  std::size_t n = 0;
  for (const Instance& i : instances) n += meshes[i.mesh]->vertex_count();
  return n;
}

std::size_t BenchScene::geometry_bytes() const { return drawn_vertices() * 24 + triangles() * 12; }

namespace {

// The UV sphere of every sphere scene: 2 * 96 * 48 = 9216 triangles, so 400 of them
// are 3.69 M triangles (S3) and four are 36.9 k (S1).
constexpr int kSphereSegments = 96;
constexpr int kSphereRings = 49;

// Grid dimensions of the S6 sheet: 1000 x 500 quads = 1 M triangles. The sheet overfills
// the view by 3 %, so about 970 x 485 quads are visible: 2.2 pixels per triangle at
// 1920 x 1080.
constexpr int kSheetColumns = 1000;
constexpr int kSheetRows = 500;
constexpr float kSheetOverfill = 1.03f;

LightColors colors(Vec3 diffuse, Vec3 specular, float ambient = 0.02f) {
  LightColors c;
  c.ambient = {ambient, ambient, ambient};
  c.diffuse = diffuse;
  c.specular = specular;
  return c;
}

SpotLight spot_at(Vec3 position, Vec3 target, float cutoff, float exponent, LightColors c,
                  Attenuation att) {
  SpotLight s;
  s.position = position;
  s.direction = softlight::normalize(target - position);
  s.cutoff_degrees = cutoff;
  s.exponent = exponent;
  s.color = c;
  s.attenuation = att;
  return s;
}

// The light rig: positions are `center + scale * offset`, and attenuation coefficients
// are divided by scale (linear) and scale^2 (quadratic), so every scene size sees the
// same falloff relative to its extent. The first eight mix three directional, three
// point and two spot lights; those past eight (C++ API only: GL has 8 lights) are
// dimmer point and spot lights spread around the scene.
std::vector<Light> light_rig(int count, Vec3 center, float scale) {
  if (count < 0 || count > 32) throw std::invalid_argument("light count must be 0..32");
  auto at = [&](Vec3 offset) { return center + offset * scale; };
  auto att = [&](float k1, float k2) { return Attenuation{1.0f, k1 / scale, k2 / (scale * scale)}; };
  std::vector<Light> rig;
  rig.push_back(DirectionalLight{softlight::normalize({-0.4f, -0.5f, -0.75f}),
                                 colors({0.45f, 0.42f, 0.38f}, {0.5f, 0.5f, 0.45f}, 0.03f)});
  rig.push_back(PointLight{at({2.2f, 1.8f, 2.5f}), colors({0.55f, 0.35f, 0.25f}, {0.7f, 0.55f, 0.4f}),
                           att(0.08f, 0.03f)});
  rig.push_back(spot_at(at({-2.0f, 2.6f, 3.0f}), center, 28.0f, 10.0f,
                        colors({0.25f, 0.45f, 0.75f}, {0.4f, 0.5f, 0.7f}), att(0.04f, 0.0f)));
  rig.push_back(DirectionalLight{softlight::normalize({-0.8f, 0.15f, -0.55f}),
                                 colors({0.18f, 0.22f, 0.3f}, {0.2f, 0.2f, 0.25f})});
  rig.push_back(PointLight{at({-2.8f, -1.6f, 2.2f}), colors({0.3f, 0.45f, 0.25f}, {0.3f, 0.4f, 0.3f}),
                           att(0.05f, 0.04f)});
  rig.push_back(spot_at(at({1.6f, -2.4f, 3.4f}), at({0.4f, 0.2f, 0.0f}), 22.0f, 24.0f,
                        colors({0.6f, 0.5f, 0.2f}, {0.6f, 0.6f, 0.3f}), att(0.0f, 0.02f)));
  rig.push_back(DirectionalLight{softlight::normalize({0.1f, 0.9f, -0.4f}),
                                 colors({0.12f, 0.1f, 0.16f}, {0.1f, 0.1f, 0.1f})});
  rig.push_back(PointLight{at({0.3f, 0.2f, 3.2f}), colors({0.2f, 0.2f, 0.28f}, {0.5f, 0.5f, 0.6f}),
                           att(0.1f, 0.05f)});
  for (int k = 8; k < 32; ++k) {
    const float a = 2.39996f * static_cast<float>(k);  // golden angle: an even spread
    const Vec3 offset{2.6f * std::cos(a), 1.6f * std::sin(1.7f * a), 1.5f + 1.2f * std::sin(a)};
    const Vec3 tint{0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::cos(a + 2.1f),
                    0.5f + 0.5f * std::cos(a + 4.2f)};
    const LightColors c = colors(tint * 0.09f, tint * 0.12f, 0.0f);
    if (k % 2 == 0)
      rig.push_back(PointLight{at(offset), c, att(0.05f, 0.02f)});
    else
      rig.push_back(spot_at(at(offset), center, 35.0f, 4.0f, c, att(0.05f, 0.0f)));
  }
  rig.resize(static_cast<std::size_t>(count));
  return rig;
}

Material material(Vec3 diffuse, float shininess) {
  Material m;
  m.ambient = diffuse * 0.35f;
  m.diffuse = {diffuse.x, diffuse.y, diffuse.z, 1.0f};
  m.specular = {0.55f, 0.55f, 0.55f};
  m.shininess = shininess;
  return m;
}

const Vec3 kPalette[] = {
    {0.85f, 0.25f, 0.2f}, {0.25f, 0.65f, 0.3f}, {0.25f, 0.4f, 0.85f}, {0.85f, 0.75f, 0.25f},
    {0.7f, 0.3f, 0.75f},  {0.25f, 0.75f, 0.8f}, {0.9f, 0.55f, 0.3f},  {0.6f, 0.6f, 0.6f},
};
const float kShininess[] = {16.0f, 32.0f, 64.0f, 96.0f, 24.0f};

void add_fill(BenchScene& s) {
  s.camera.position = {0, 0, 3.6f};
  s.camera.target = {0, 0, 0};
  s.camera.near_plane = 0.5f;
  s.camera.far_plane = 20.0f;
  s.meshes.push_back(std::make_shared<const Mesh>(softlight::make_uv_sphere(1.45f, kSphereSegments, kSphereRings)));
  const Vec3 centers[] = {{-1.25f, 0.7f, 0.0f}, {1.25f, 0.7f, -0.3f}, {-1.25f, -0.7f, -0.45f}, {1.25f, -0.7f, 0.15f}};
  for (int i = 0; i < 4; ++i)
    s.instances.push_back({0, material(kPalette[i], kShininess[i]), softlight::translate(centers[i])});
}

void add_grid(BenchScene& s) {
  s.camera.position = {0, 7.0f, 14.0f};
  s.camera.target = {0, 0, 0.5f};
  s.camera.near_plane = 1.0f;
  s.camera.far_plane = 60.0f;
  s.meshes.push_back(std::make_shared<const Mesh>(softlight::make_uv_sphere(0.42f, kSphereSegments, kSphereRings)));
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      const int k = i + 3 * j;
      const Vec3 center{(static_cast<float>(i) - 9.5f) * 1.0f, 0.42f, (static_cast<float>(j) - 9.5f) * 1.0f};
      s.instances.push_back({0, material(kPalette[k % 8], kShininess[k % 5]), softlight::translate(center)});
    }
}

void add_layers(BenchScene& s) {
  s.camera.position = {0, 0, 4.0f};
  s.camera.target = {0, 0, 0};
  s.camera.near_plane = 0.5f;
  s.camera.far_plane = 20.0f;
  // A 2 x 2 plane in y = 0 facing +y, turned to face the camera (+z), 16 x 9 quads.
  s.meshes.push_back(std::make_shared<const Mesh>(softlight::make_plane(2.0f, 2.0f, 16, 9)));
  const float tan_half = std::tan(softlight::radians(s.camera.fov_y_degrees) * 0.5f);
  const float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  const float depths[] = {-1.5f, -1.0f, -0.5f, 0.0f};  // back to front: the draw order
  for (int i = 0; i < 4; ++i) {
    const float half_h = (s.camera.position.z - depths[i]) * tan_half * 1.02f;
    const Mat4 world_from_model = softlight::translate({0, 0, depths[i]}) *
                                  softlight::scale({half_h * aspect, half_h, 1.0f}) *
                                  softlight::rotate(90.0f, {1, 0, 0});
    // Darker than the spheres: a flat layer facing the lights is lit evenly and would
    // otherwise clip to white over much of the screen.
    s.instances.push_back({0, material(kPalette[i + 4] * 0.6f, kShininess[i]), world_from_model});
  }
}

// A wavy sheet z = f(x, y) facing +z, with analytic normals.
Mesh make_sheet(float half_w, float half_h, int columns, int rows) {
  constexpr float kAmp = 0.04f, kWx = 2.0f * softlight::kPi / 0.37f, kWy = 2.0f * softlight::kPi / 0.29f;
  Mesh m;
  const std::size_t verts = static_cast<std::size_t>(columns + 1) * (rows + 1);
  m.positions.reserve(verts);
  m.normals.reserve(verts);
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= columns; ++c) {
      const float x = -half_w + 2.0f * half_w * static_cast<float>(c) / static_cast<float>(columns);
      const float y = -half_h + 2.0f * half_h * static_cast<float>(r) / static_cast<float>(rows);
      const float sx = std::sin(kWx * x), cx = std::cos(kWx * x);
      const float sy = std::sin(kWy * y), cy = std::cos(kWy * y);
      m.positions.push_back({x, y, kAmp * sx * sy});
      m.normals.push_back(softlight::normalize({-kAmp * kWx * cx * sy, -kAmp * kWy * sx * cy, 1.0f}));
    }
  m.indices.reserve(static_cast<std::size_t>(columns) * rows * 6);
  const auto stride = static_cast<std::uint32_t>(columns + 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const std::uint32_t i0 = static_cast<std::uint32_t>(r) * stride + static_cast<std::uint32_t>(c);
      const std::uint32_t i1 = i0 + 1, i2 = i0 + stride, i3 = i2 + 1;
      m.indices.insert(m.indices.end(), {i0, i1, i3, i0, i3, i2});  // counter-clockwise from +z
    }
  return m;
}

void add_small(BenchScene& s) {
  s.camera.position = {0, 0, 4.0f};
  s.camera.target = {0, 0, 0};
  s.camera.near_plane = 0.5f;
  s.camera.far_plane = 20.0f;
  const float half_h = s.camera.position.z * std::tan(softlight::radians(s.camera.fov_y_degrees) * 0.5f) * kSheetOverfill;
  const float aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  s.meshes.push_back(std::make_shared<const Mesh>(make_sheet(half_h * aspect, half_h, kSheetColumns, kSheetRows)));
  s.instances.push_back({0, material(kPalette[2], 48.0f), Mat4::identity()});
}

}  // namespace

BenchScene make_scene(Content content, bool per_pixel, int lights, int width, int height) {
  BenchScene s;
  s.width = width;
  s.height = height;
  s.per_pixel = per_pixel;
  switch (content) {
    case Content::kFill:
      add_fill(s);
      s.lights = light_rig(lights, {0, 0, 0}, 1.0f);
      break;
    case Content::kGrid:
      add_grid(s);
      s.lights = light_rig(lights, {0, 0.5f, 0}, 4.0f);
      break;
    case Content::kLayers:
      add_layers(s);
      s.lights = light_rig(lights, {0, 0, -0.5f}, 1.0f);
      break;
    case Content::kSmall:
      add_small(s);
      s.lights = light_rig(lights, {0, 0, 0}, 1.0f);
      break;
  }
  return s;
}

}  // namespace compare
