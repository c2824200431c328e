// The "shadows" demo: objects on a floor lit without shadows, then by a directional
// light, a spot light, a point light (a cube of maps) and an area light, each casting
// shadows from maps.
#include "tools/demo_internal.hpp"
#include "tools/demo_builder.hpp"

namespace softlight {

namespace {

Scene shadow_stage() {
  Scene s = stage({0.0f, 3.6f, 6.8f}, {0.0f, 0.5f, 0.0f}, {0.12f, 0.12f, 0.14f}, 42.0f);
  const Material red = material({0.6f, 0.15f, 0.1f}, {0.75f, 0.18f, 0.12f, 1.0f}, gray(0.5f), 40.0f);
  const Material blue = recolored(red, {0.15f, 0.25f, 0.6f}, {0.2f, 0.35f, 0.8f, 1.0f});
  const Material floor = material(gray(0.7f), {0.75f, 0.75f, 0.72f, 1.0f}, gray(0.1f), 10.0f);
  s.add(make_uv_sphere(0.7f, 64, 32), red, translate({-1.2f, 0.7f, 0.0f}));
  s.add(make_cube(1.1f), blue, translate({1.1f, 0.55f, -0.3f}) * rotate(30.0f, {0, 1, 0}));
  s.add(make_torus(0.45f, 0.14f, 48, 24), red, translate({0.1f, 0.75f, 1.3f}) * rotate(70.0f, {1, 0, 0}));
  s.add(make_plane(12.0f, 12.0f, 1, 1), floor);
  return s;
}

}  // namespace

DemoScene shadows_demo() {
  const Scene base = shadow_stage();
  const Vec3 warm{0.95f, 0.9f, 0.8f};
  const SpotLight spot = spot_light_at({2.5f, 5.0f, 2.5f}, {0, 0, 0}, 35.0f, 4.0f, warm);
  const DirectionalLight sun = directional({-0.5f, -1.0f, -0.35f}, {0.9f, 0.88f, 0.8f});
  const PointLight bulb = point_light({0.2f, 2.6f, 0.4f}, warm, kWhite, {1.0f, 0.05f, 0.02f});
  const AreaLight panel =
      rectangle_light({2.5f, 5.0f, 2.5f}, {0.7f, 0, -0.7f}, {0.35f, -0.4f, 0.35f}, 6, 6, warm);
  DemoScene d{"shadows", "shadow maps: none, directional, spot, point (cube) and area light (soft)", {}};
  add_panels(d, panel_options(400, 300),
             {
                 {"no shadows", lit_by(base, {spot})},
                 {"directional", lit_by(base, {shadowed(sun, 2048)})},
                 {"spot", lit_by(base, {shadowed(spot)})},
                 {"point (cube map)", lit_by(base, {shadowed(bulb, 512)})},
                 {"area light, 6 x 6", lit_by(base, {shadowed(panel, 512)})},
             });
  return d;
}

}  // namespace softlight
