// The "custom-shading" demo: the standard equation, a Schlick-Fresnel rim shader and a
// cel shader (the two shaders of examples/shaders) on the same objects.
#include <memory>

#include "tools/demo_internal.hpp"
#include "tools/demo_builder.hpp"
#include "shaders/rim.hpp"
#include "shaders/toon.hpp"

namespace softlight {

namespace {

// `scene` with every object drawn by `shader`.
Scene shaded_by(Scene scene, const std::shared_ptr<const SurfaceShader>& shader) {
  for (Object& obj : scene.objects) obj.shader = shader;
  return scene;
}

}  // namespace

DemoScene custom_shading_demo() {
  Scene s = stage({0, 1.2f, 5.5f}, {0, 0.3f, 0}, {0.15f, 0.15f, 0.18f});
  const Material blue = material({0.2f, 0.3f, 0.7f}, {0.2f, 0.35f, 0.85f, 1}, gray(0.6f), 40);
  const Material orange = recolored(blue, {0.7f, 0.3f, 0.1f}, {0.85f, 0.4f, 0.12f, 1});
  s.add(make_uv_sphere(0.9f, 96, 48), blue, translate({-1.1f, 0.3f, 0}));
  s.add(make_torus(0.7f, 0.28f, 96, 48), orange, translate({1.2f, 0.3f, 0}) * rotate(65, {1, 0, 0}));
  s.lights = {directional({-0.5f, -0.7f, -0.8f})};
  DemoScene d{"custom-shading", "the standard equation, a Schlick-Fresnel rim shader and a cel shader", {}};
  add_panels(d, panel_options(400, 300),
             {
                 {"standard equation", s},
                 {"Schlick-Fresnel rim",
                  shaded_by(s, std::make_shared<examples::RimShader>(Vec3{1.0f, 0.85f, 0.6f}, 0.02f))},
                 {"cel shading", shaded_by(s, std::make_shared<examples::ToonShader>(3, 0.3f))},
             });
  return d;
}

}  // namespace softlight
