#include "api_scene.hpp"

#include <cstring>
#include <variant>

namespace compare {

ApiScene::ApiScene(const BenchScene& scene, int threads) {
  scene_.camera = scene.camera;
  scene_.lights = scene.lights;
  for (int i = 0; i < scene.shadow_lights && i < static_cast<int>(scene_.lights.size()); ++i)
    std::visit(
        [&](auto& l) {
          l.shadow.enabled = true;
          l.shadow.resolution = scene.shadow_resolution;
        },
        scene_.lights[static_cast<std::size_t>(i)]);
  scene_.ambient = scene.ambient;
  for (const Instance& instance : scene.instances) {
    softlight::Object o;
    o.mesh = scene.meshes[instance.mesh];
    o.material = instance.material;
    o.world_from_model = instance.world_from_model;
    scene_.objects.push_back(std::move(o));
  }
  // The GL paths' state: Blinn-Phong, infinite viewer (GL_LIGHT_MODEL_LOCAL_VIEWER
  // false), GL_NORMALIZE, one-sided, single colour, no culling, linear 8-bit output.
  options_.width = scene.width;
  options_.height = scene.height;
  options_.shading = scene.per_pixel ? softlight::ShadingMode::kPhong : softlight::ShadingMode::kGouraud;
  options_.reflection = softlight::Reflection::kBlinnPhong;
  options_.viewer = softlight::Viewer::kInfinite;
  options_.two_sided = false;
  options_.separate_specular = false;
  options_.cull = softlight::CullMode::kNone;
  options_.normalize_normals = true;
  options_.threads = threads;
  options_.background = scene.background;
  options_.gamma = softlight::Gamma::kLinear;
  options_.format = softlight::PixelFormat::kRgba8;
  options_.ssao.enabled = scene.ssao;
}

void ApiScene::frame() { last_ = softlight::render(scene_, options_); }

std::vector<std::uint8_t> ApiScene::pixels_bottom_up() const {
  std::vector<std::uint8_t> out(last_.row_bytes() * static_cast<std::size_t>(last_.height()));
  for (int y = 0; y < last_.height(); ++y)
    std::memcpy(out.data() + last_.row_bytes() * static_cast<std::size_t>(last_.height() - 1 - y),
                last_.row(y), last_.row_bytes());
  return out;
}

}  // namespace compare
