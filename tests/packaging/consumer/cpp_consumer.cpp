// A C++ program on the installed softlight library: a sphere with only emission and
// the default material under no lights, so its centre pixel is
//   emission + scene ambient * material ambient = (0.5, 0.25, 0) + 0.2 * 0.2
//   = (0.54, 0.29, 0.04) -> (138, 74, 10)
// and the corner is the background. The image is also encoded as PNG.
#include <cstdio>
#include <cstdlib>

#include "softlight/png.hpp"
#include "softlight/scene.hpp"

int main() {
  softlight::Scene scene;
  softlight::Material material;
  material.emission = {0.5f, 0.25f, 0.0f};
  scene.add(softlight::make_uv_sphere(1.0f, 32, 16), material);
  softlight::RenderOptions options;
  options.width = 32;
  options.height = 32;
  options.background = {0.0f, 0.0f, 0.25f, 1.0f};
  softlight::Image image = softlight::render(scene, options);
  const std::uint8_t* centre = image.row(16) + 16 * 4;
  const std::uint8_t* corner = image.row(0);
  std::printf("cpp_consumer: centre (%d, %d, %d, %d), corner (%d, %d, %d, %d)\n", centre[0],
              centre[1], centre[2], centre[3], corner[0], corner[1], corner[2], corner[3]);
  auto near = [](int value, int expected) { return std::abs(value - expected) <= 2; };
  if (!near(centre[0], 138) || !near(centre[1], 74) || !near(centre[2], 10) ||
      !near(corner[2], 64) || encode_png(image).size() < 8) {
    std::fprintf(stderr, "cpp_consumer: expected centre (138, 74, 10), corner (0, 0, 64)\n");
    return 1;
  }
  return 0;
}
