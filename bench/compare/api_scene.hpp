// A BenchScene through softlight's C++ API (softlight::render with a Scene): the same
// meshes, materials, lights and camera as the GL paths, without the GL layer.
#pragma once

#include <cstdint>
#include <vector>

#include "scenes.hpp"
#include "softlight/image.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace compare {

class ApiScene {
 public:
  ApiScene(const BenchScene& scene, int threads);
  // One timed frame: render() returns a new 8-bit RGBA image (its own framebuffer
  // allocation and read-out included, as the GL frame includes glReadPixels).
  void frame();
  // The last image as RGBA8 rows bottom to top, like the GL read-back, for comparison.
  std::vector<std::uint8_t> pixels_bottom_up() const;

 private:
  softlight::Scene scene_;
  softlight::RenderOptions options_;
  softlight::Image last_;
};

}  // namespace compare
