// The "shadows" demo: objects on a floor lit without shadows, then by a directional
// light, a spot light, a point light (a cube of maps) and an area light, each casting
// shadows from maps.
#include "tools/demo_internal.hpp"

namespace softlight {

namespace {

Scene shadow_stage() {
  Scene s;
  s.camera.position = {0.0f, 3.6f, 6.8f};
  s.camera.target = {0.0f, 0.5f, 0.0f};
  s.camera.fov_y_degrees = 42.0f;
  s.ambient = {0.12f, 0.12f, 0.14f};
  Material red;
  red.ambient = {0.6f, 0.15f, 0.1f};
  red.diffuse = {0.75f, 0.18f, 0.12f, 1.0f};
  red.specular = {0.5f, 0.5f, 0.5f};
  red.shininess = 40.0f;
  Material blue = red;
  blue.ambient = {0.15f, 0.25f, 0.6f};
  blue.diffuse = {0.2f, 0.35f, 0.8f, 1.0f};
  Material floor;
  floor.ambient = {0.7f, 0.7f, 0.7f};
  floor.diffuse = {0.75f, 0.75f, 0.72f, 1.0f};
  floor.specular = {0.1f, 0.1f, 0.1f};
  floor.shininess = 10.0f;
  s.add(make_uv_sphere(0.7f, 64, 32), red, translate({-1.2f, 0.7f, 0.0f}));
  s.add(make_cube(1.1f), blue, translate({1.1f, 0.55f, -0.3f}) * rotate(30.0f, {0, 1, 0}));
  s.add(make_torus(0.45f, 0.14f, 48, 24), red, translate({0.1f, 0.75f, 1.3f}) * rotate(70.0f, {1, 0, 0}));
  s.add(make_plane(12.0f, 12.0f, 1, 1), floor);
  return s;
}

}  // namespace

DemoScene shadows_demo() {
  RenderOptions o;
  o.width = 400;
  o.height = 300;
  o.background = {0.02f, 0.02f, 0.03f, 1.0f};
  DemoScene d{"shadows", "shadow maps: none, directional, spot, point (cube) and area light (soft)", {}};

  Scene none = shadow_stage();
  SpotLight spot;
  spot.position = {2.5f, 5.0f, 2.5f};
  spot.direction = Vec3{0, 0, 0} - spot.position;
  spot.cutoff_degrees = 35.0f;
  spot.exponent = 4.0f;
  spot.color.diffuse = {0.95f, 0.9f, 0.8f};
  none.lights = {spot};
  d.panels.push_back({"no shadows", none, o});

  Scene sun = shadow_stage();
  DirectionalLight dl;
  dl.direction = {-0.5f, -1.0f, -0.35f};
  dl.color.diffuse = {0.9f, 0.88f, 0.8f};
  dl.shadow.enabled = true;
  dl.shadow.resolution = 2048;
  sun.lights = {dl};
  d.panels.push_back({"directional", sun, o});

  Scene spotlit = none;
  std::get<SpotLight>(spotlit.lights[0]).shadow.enabled = true;
  d.panels.push_back({"spot", spotlit, o});

  Scene point = shadow_stage();
  PointLight pl;
  pl.position = {0.2f, 2.6f, 0.4f};
  pl.color.diffuse = {0.95f, 0.9f, 0.8f};
  pl.attenuation = {1.0f, 0.05f, 0.02f};
  pl.shadow.enabled = true;
  pl.shadow.resolution = 512;
  point.lights = {pl};
  d.panels.push_back({"point (cube map)", point, o});

  Scene area = shadow_stage();
  AreaLight al = AreaLight::rectangle({2.5f, 5.0f, 2.5f}, {0.7f, 0, -0.7f}, {0.35f, -0.4f, 0.35f});
  al.color.diffuse = {0.95f, 0.9f, 0.8f};
  al.samples_u = al.samples_v = 6;
  al.shadow.enabled = true;
  al.shadow.resolution = 512;
  area.lights = {al};
  d.panels.push_back({"area light, 6 x 6", area, o});
  return d;
}

}  // namespace softlight
