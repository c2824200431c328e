// A scene built in code, and render(): the C++ API's entry point.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "softlight/camera.hpp"
#include "softlight/global_illumination.hpp"
#include "softlight/image.hpp"
#include "softlight/light.hpp"
#include "softlight/material.hpp"
#include "softlight/mesh.hpp"
#include "softlight/render.hpp"

namespace softlight {

struct Object {
  std::shared_ptr<const Mesh> mesh;
  Material material;
  // Material of back faces when RenderOptions::two_sided is set; `material` otherwise.
  std::optional<Material> back_material;
  Mat4 world_from_model = Mat4::identity();
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  Vec3 ambient{0.2f, 0.2f, 0.2f};  // a_scene (GL_LIGHT_MODEL_AMBIENT), linear RGB
  std::vector<Object> objects;
  GlobalIllumination global_illumination;  // off by default

  Object& add(Mesh mesh, const Material& material, const Mat4& world_from_model = Mat4::identity());
};

// Renders the scene to a new image of options.width x options.height in options.format.
// Throws InputError for an invalid scene and LimitError for sizes beyond the limits.
Image render(const Scene& scene, const RenderOptions& options);

}  // namespace softlight
