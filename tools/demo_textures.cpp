// The "textures" demo: the same sphere and floor plain, with a diffuse map, with a
// normal map added and with a bump map added. The maps are made here, so the demo
// needs no files.
#include <cmath>
#include <memory>

#include "tools/demo_internal.hpp"
#include "tools/demo_builder.hpp"

namespace softlight {

namespace {

// A checkerboard of n x n squares between two colours.
std::shared_ptr<const Texture> checker_texture(int size, int n, Vec4 a, Vec4 b) {
  TextureImage im;
  im.width = im.height = size;
  im.texels.resize(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      im.texels[static_cast<std::size_t>(y) * size + x] = ((x * n / size + y * n / size) % 2) ? a : b;
  return std::make_shared<const Texture>(im);
}

// Heights of an n x n grid of round domes (1 at a dome's top, 0 between domes).
float dome_height(float u, float v, int n) {
  const float fx = u * static_cast<float>(n) - std::floor(u * static_cast<float>(n)) - 0.5f;
  const float fy = v * static_cast<float>(n) - std::floor(v * static_cast<float>(n)) - 0.5f;
  const float r2 = (fx * fx + fy * fy) / 0.16f;
  return r2 < 1.0f ? std::sqrt(1.0f - r2) : 0.0f;
}

// The tangent-space normal map of those domes, encoded as 8-bit values would be:
// (n + 1) / 2 with (128, 128, 255) / 255 the flat normal.
std::shared_ptr<const Texture> dome_normal_map(int size, int n) {
  TextureImage im;
  im.width = im.height = size;
  im.texels.resize(static_cast<std::size_t>(size) * size);
  const float d = 1.0f / static_cast<float>(size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) * d, v = (static_cast<float>(y) + 0.5f) * d;
      // Slope per texel of the dome surface, scaled to a visible depth.
      const float k = 0.35f * static_cast<float>(size) / static_cast<float>(n);
      const float gx = (dome_height(u + d, v, n) - dome_height(u - d, v, n)) * 0.5f * k;
      const float gy = (dome_height(u, v + d, n) - dome_height(u, v - d, n)) * 0.5f * k;
      const float len = std::sqrt(gx * gx + gy * gy + 1.0f);
      auto enc = [](float c) { return std::round(c * 127.0f + 128.0f) / 255.0f; };
      im.texels[static_cast<std::size_t>(y) * size + x] = {enc(-gx / len), enc(-gy / len), enc(1.0f / len), 1.0f};
    }
  return std::make_shared<const Texture>(im);
}

// A height map of rings for the bump map.
std::shared_ptr<const Texture> ring_height_map(int size, int n) {
  TextureImage im;
  im.width = im.height = size;
  im.texels.resize(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const float fx = u * static_cast<float>(n) - std::floor(u * static_cast<float>(n)) - 0.5f;
      const float fy = v * static_cast<float>(n) - std::floor(v * static_cast<float>(n)) - 0.5f;
      const float r = std::sqrt(fx * fx + fy * fy);
      const float h = 0.5f + 0.5f * std::cos(r * 6.2831853f * 3.0f);
      im.texels[static_cast<std::size_t>(y) * size + x] = {h, h, h, 1.0f};
    }
  return std::make_shared<const Texture>(im);
}

}  // namespace

DemoScene textures_demo() {
  Scene base = stage({0.0f, 2.4f, 5.2f}, {0.0f, 0.7f, 0.0f}, gray(0.12f), 40.0f);
  // The same white surface; the floor's highlight duller and wider.
  const Material sphere_m = material(gray(0.3f), {0.9f, 0.9f, 0.9f, 1.0f}, gray(0.6f), 40.0f);
  const Material floor_m = material(gray(0.3f), {0.9f, 0.9f, 0.9f, 1.0f}, gray(0.25f), 20.0f);
  base.add(make_uv_sphere(1.0f, 96, 48), sphere_m, translate({0.0f, 1.0f, 0.0f}));
  Mesh floor = make_plane(8.0f, 8.0f, 1, 1);
  for (Vec2& t : floor.texcoords) t = t * 4.0f;  // four repeats across the floor
  base.add(std::move(floor), floor_m);
  base.lights = {
      point_light({-2.5f, 4.0f, 3.0f}, {0.9f, 0.88f, 0.85f}),                // key
      directional({0.6f, -0.5f, -0.6f}, {0.25f, 0.27f, 0.32f}, gray(0.0f)),  // fill
  };

  const auto checker = checker_texture(256, 8, {0.85f, 0.3f, 0.12f, 1.0f}, {0.95f, 0.9f, 0.75f, 1.0f});
  const auto floor_checker = checker_texture(256, 4, {0.25f, 0.28f, 0.35f, 1.0f}, {0.8f, 0.8f, 0.78f, 1.0f});
  const auto normals = dome_normal_map(256, 8);
  const auto heights = ring_height_map(256, 4);

  Scene diffuse = base;
  diffuse.objects[0].maps.diffuse.texture = checker;
  diffuse.objects[1].maps.diffuse.texture = floor_checker;
  Scene normal = diffuse;
  normal.objects[0].maps.normal.texture = normals;
  normal.objects[1].maps.normal.texture = normals;
  Scene bump = diffuse;
  bump.objects[0].maps.bump.texture = heights;
  bump.objects[0].maps.bump_scale = 6.0f;
  bump.objects[1].maps.bump.texture = heights;
  bump.objects[1].maps.bump_scale = 6.0f;

  DemoScene d{"textures", "a sphere and floor plain, with a diffuse map, with a normal map, with a bump map", {}};
  add_panels(d, panel_options(400, 300),
             {{"no maps", base}, {"diffuse map", diffuse}, {"+ normal map", normal}, {"+ bump map", bump}});
  return d;
}

}  // namespace softlight
