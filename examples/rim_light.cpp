// Example: a Schlick-Fresnel rim term as a custom shader (examples/shaders/rim.hpp).
// Renders the same objects with the standard equation and with the rim shader, side by
// side, to the PNG named on the command line (default rim_light.png).
#include <cstdio>
#include <exception>
#include <memory>

#include "shaders/rim.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"
#include "tools/sheet.hpp"

int main(int argc, char** argv) {
  using namespace softlight;
  const char* out = argc > 1 ? argv[1] : "rim_light.png";
  try {
    Scene scene;
    scene.camera.position = {0, 0.4f, 4};
    scene.ambient = {0.1f, 0.1f, 0.12f};
    Material m;
    m.diffuse = {0.2f, 0.35f, 0.8f, 1};
    m.specular = {0.5f, 0.5f, 0.5f};
    m.shininess = 40;
    scene.add(make_uv_sphere(1, 96, 48), m);
    DirectionalLight key;
    key.direction = {-0.5f, -0.6f, -1};
    scene.lights.push_back(key);
    RenderOptions o;
    o.width = 400;
    o.height = 300;
    const Image plain = render(scene, o);
    scene.objects[0].shader = std::make_shared<examples::RimShader>(Vec3{1.0f, 0.8f, 0.5f}, 0.02f);
    const Image rim = render(scene, o);
    write_png(compose_sheet({plain, rim}, {"standard", "Schlick-Fresnel rim"}), out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rim_light: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", out);
  return 0;
}
