// The procedural scenes of the comparison (issue "Performance", scenes S1-S8). One
// description feeds all three paths: softlight's GL library, Mesa's, and the C++ API.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "softlight/camera.hpp"
#include "softlight/light.hpp"
#include "softlight/material.hpp"
#include "softlight/math.hpp"
#include "softlight/mesh.hpp"

namespace compare {

enum class Content {
  kFill,    // four overlapping spheres filling the screen
  kGrid,    // 20 x 20 spheres on a floor
  kLayers,  // four full-screen layers, drawn back to front
  kSmall,   // a screen-filling wavy sheet of ~2-pixel triangles
};

// One drawn copy of a mesh.
struct Instance {
  int mesh = 0;  // index into BenchScene::meshes
  softlight::Material material;
  softlight::Mat4 world_from_model = softlight::Mat4::identity();
};

struct BenchScene {
  int width = 1920, height = 1080;
  bool per_pixel = true;  // Phong shading (per pixel); false: Gouraud (per vertex)
  softlight::Camera camera;
  softlight::Vec3 ambient{0.15f, 0.15f, 0.15f};  // GL_LIGHT_MODEL_AMBIENT
  softlight::Vec4 background{0.05f, 0.05f, 0.08f, 1.0f};
  // World space. Spot directions are unit vectors (the GLSL side relies on it).
  std::vector<softlight::Light> lights;
  std::vector<std::shared_ptr<const softlight::Mesh>> meshes;
  std::vector<Instance> instances;
  // Effects, C++ API only (no fixed-function GL equivalent): shadow maps from the first
  // `shadow_lights` lights, and screen-space ambient occlusion.
  int shadow_lights = 0;
  int shadow_resolution = 2048;
  bool ssao = false;

  std::size_t triangles() const;       // drawn per frame
  std::size_t drawn_vertices() const;  // vertices submitted per frame
  // Bytes of the drawn geometry: 12 B position + 12 B normal per vertex, 12 B of
  // 32-bit indices per triangle.
  std::size_t geometry_bytes() const;
};

// Builds a scene. `lights` is how many lights of the fixed rig to use (0..32; the first
// eight are the GL scenes' lights, in the same order, so S7's prefixes are S1's rig).
BenchScene make_scene(Content content, bool per_pixel, int lights, int width, int height);

}  // namespace compare
