// Example: a cel (toon) shader as a custom shader (examples/shaders/toon.hpp).
// Renders the same objects with the standard equation and with the toon shader, side by
// side, to the PNG named on the command line (default toon.png).
#include <cstdio>
#include <exception>
#include <memory>

#include "shaders/toon.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"
#include "tools/sheet.hpp"

int main(int argc, char** argv) {
  using namespace softlight;
  const char* out = argc > 1 ? argv[1] : "toon.png";
  try {
    Scene scene;
    scene.camera.position = {0, 1, 4.5f};
    scene.camera.target = {0, 0.2f, 0};
    scene.ambient = {0.25f, 0.25f, 0.25f};
    Material m;
    m.ambient = {0.6f, 0.2f, 0.1f};
    m.diffuse = {0.8f, 0.3f, 0.15f, 1};
    m.specular = {0.4f, 0.4f, 0.4f};
    m.shininess = 30;
    scene.add(make_torus(1, 0.35f, 96, 48), m, rotate(60, {1, 0, 0}));
    DirectionalLight key;
    key.direction = {-0.4f, -0.8f, -0.6f};
    scene.lights.push_back(key);
    RenderOptions o;
    o.width = 400;
    o.height = 300;
    const Image plain = render(scene, o);
    scene.objects[0].shader = std::make_shared<examples::ToonShader>(3, 0.25f);
    const Image toon = render(scene, o);
    write_png(compose_sheet({plain, toon}, {"standard", "cel shading, 3 bands"}), out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "toon: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s\n", out);
  return 0;
}
