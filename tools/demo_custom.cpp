// The "custom-shading" demo: the standard equation, a Schlick-Fresnel rim shader and a
// cel shader (the two shaders of examples/shaders) on the same objects.
#include <memory>

#include "tools/demo_internal.hpp"
#include "shaders/rim.hpp"
#include "shaders/toon.hpp"

namespace softlight {

DemoScene custom_shading_demo() {
  Scene s;
  s.camera.position = {0, 1.2f, 5.5f};
  s.camera.target = {0, 0.3f, 0};
  s.ambient = {0.15f, 0.15f, 0.18f};
  Material blue;
  blue.ambient = {0.2f, 0.3f, 0.7f};
  blue.diffuse = {0.2f, 0.35f, 0.85f, 1};
  blue.specular = {0.6f, 0.6f, 0.6f};
  blue.shininess = 40;
  Material orange = blue;
  orange.ambient = {0.7f, 0.3f, 0.1f};
  orange.diffuse = {0.85f, 0.4f, 0.12f, 1};
  s.add(make_uv_sphere(0.9f, 96, 48), blue, translate({-1.1f, 0.3f, 0}));
  s.add(make_torus(0.7f, 0.28f, 96, 48), orange, translate({1.2f, 0.3f, 0}) * rotate(65, {1, 0, 0}));
  DirectionalLight key;
  key.direction = {-0.5f, -0.7f, -0.8f};
  s.lights.push_back(key);
  RenderOptions o;
  o.width = 400;
  o.height = 300;
  o.background = {0.02f, 0.02f, 0.03f, 1};
  DemoScene d{"custom-shading", "the standard equation, a Schlick-Fresnel rim shader and a cel shader", {}};
  d.panels.push_back({"standard equation", s, o});
  Scene rim = s;
  const auto rim_shader = std::make_shared<examples::RimShader>(Vec3{1.0f, 0.85f, 0.6f}, 0.02f);
  for (Object& obj : rim.objects) obj.shader = rim_shader;
  d.panels.push_back({"Schlick-Fresnel rim", rim, o});
  Scene toon = s;
  const auto toon_shader = std::make_shared<examples::ToonShader>(3, 0.3f);
  for (Object& obj : toon.objects) obj.shader = toon_shader;
  d.panels.push_back({"cel shading", toon, o});
  return d;
}

}  // namespace softlight
