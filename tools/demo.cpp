#include "tools/demo.hpp"

#include "tools/demo_internal.hpp"

#include "softlight/error.hpp"
#include "tools/sheet.hpp"

namespace softlight {

namespace {

// A floor of n x n square tiles in y = 0, alternating between two meshes so each
// colour is its own material. Each tile is one quad (two triangles): large triangles
// are the point of the scene, since Gouraud shading misses a spot light's pool that
// falls inside one of them.
void add_tiled_floor(Scene& scene, float size, int n, const Material& light, const Material& dark) {
  Mesh meshes[2];
  const float tile = size / static_cast<float>(n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Mesh& m = meshes[(i + j) % 2];
      auto base = static_cast<std::uint32_t>(m.positions.size());
      float x0 = -size / 2 + tile * static_cast<float>(i), z0 = -size / 2 + tile * static_cast<float>(j);
      m.positions.push_back({x0, 0, z0});
      m.positions.push_back({x0, 0, z0 + tile});
      m.positions.push_back({x0 + tile, 0, z0 + tile});
      m.positions.push_back({x0 + tile, 0, z0});
      for (int k = 0; k < 4; ++k) m.normals.push_back({0, 1, 0});
      // Counter-clockwise seen from above (+y).
      m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  scene.add(std::move(meshes[0]), light);
  scene.add(std::move(meshes[1]), dark);
}

Material red_plastic() {
  Material m;
  m.ambient = {0.25f, 0.05f, 0.05f};
  m.diffuse = {0.75f, 0.12f, 0.1f, 1.0f};
  m.specular = {0.9f, 0.9f, 0.9f};
  m.shininess = 60.0f;
  return m;
}

void add_floor_tiles(Scene& s, float size, int n) {
  Material white, dark;
  white.ambient = {0.3f, 0.3f, 0.3f};
  white.diffuse = {0.85f, 0.85f, 0.8f, 1.0f};
  white.specular = {0.4f, 0.4f, 0.4f};
  white.shininess = 30.0f;
  dark = white;
  dark.ambient = {0.08f, 0.08f, 0.1f};
  dark.diffuse = {0.2f, 0.22f, 0.28f, 1.0f};
  add_tiled_floor(s, size, n, white, dark);
}

RenderOptions panel_options(int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.background = {0.02f, 0.02f, 0.03f, 1.0f};
  return o;
}

// The lecture's debugging sphere: one sphere on a tiled floor under a spot light and a
// point light, a highlight and a pool of light to check every term against.
Scene debugging_sphere_scene() {
  Scene s;
  s.camera.position = {0.0f, 3.2f, 7.5f};
  s.camera.target = {0.0f, 0.8f, 0.0f};
  s.camera.fov_y_degrees = 40.0f;
  s.ambient = {0.08f, 0.08f, 0.08f};
  s.add(make_uv_sphere(1.0f, 96, 48), red_plastic(), translate({0.0f, 1.0f, 0.0f}));
  add_floor_tiles(s, 12.0f, 8);

  SpotLight spot;
  spot.position = {1.5f, 5.0f, 2.5f};
  spot.direction = Vec3{1.2f, 0.0f, 2.0f} - spot.position;
  spot.cutoff_degrees = 22.0f;
  spot.exponent = 6.0f;
  spot.color.diffuse = {1.0f, 0.95f, 0.85f};
  s.lights.push_back(spot);

  PointLight point;
  point.position = {-3.5f, 3.5f, 3.0f};
  point.color.diffuse = {0.55f, 0.6f, 0.75f};
  point.color.specular = {0.7f, 0.7f, 0.8f};
  point.attenuation = {1.0f, 0.02f, 0.01f};
  s.lights.push_back(point);
  return s;
}

DemoScene debugging_sphere() {
  DemoScene d{"default", "the debugging sphere on a tiled floor, lit by a spot light and a point light", {}};
  d.panels.push_back({"", debugging_sphere_scene(), panel_options(960, 540)});
  return d;
}

DemoScene phong_vs_blinn() {
  // A shiny sphere and floor under a low light: the Phong lobe (R.V)^a is round and
  // tight, the Blinn-Phong lobe (N.H)^a at the same exponent is wider, and on the floor
  // at a grazing angle it stretches towards the viewer.
  Scene s;
  s.camera.position = {0, 1.6f, 6};
  s.camera.target = {0, 0.6f, 0};
  s.ambient = {0.05f, 0.05f, 0.05f};
  Material m = red_plastic();
  m.shininess = 40;
  s.add(make_uv_sphere(1, 96, 48), m, translate({0, 1, 0}));
  Material floor;
  floor.ambient = {0.1f, 0.1f, 0.12f};
  floor.diffuse = {0.25f, 0.27f, 0.32f, 1};
  floor.specular = {0.8f, 0.8f, 0.8f};
  floor.shininess = 40;
  s.add(make_plane(14, 14, 32, 32), floor);
  PointLight lamp;
  lamp.position = {-1.5f, 2.2f, -4.5f};
  lamp.color.diffuse = {0.9f, 0.9f, 0.9f};
  s.lights.push_back(lamp);
  DirectionalLight fill;
  fill.direction = {-0.5f, -0.7f, -0.6f};
  fill.color.diffuse = {0.35f, 0.35f, 0.35f};
  s.lights.push_back(fill);
  DemoScene d{"phong-vs-blinn", "Phong (R.V)^a and Blinn-Phong (N.H)^a highlights side by side", {}};
  RenderOptions o = panel_options(480, 360);
  o.reflection = Reflection::kPhong;
  d.panels.push_back({"Phong (R.V)^40", s, o});
  o.reflection = Reflection::kBlinnPhong;
  d.panels.push_back({"Blinn-Phong (N.H)^40", s, o});
  return d;
}

DemoScene shading_modes() {
  // A spot light aimed into the middle of a floor of large tiles: flat shading lights
  // whole faces, Gouraud misses the pool (no vertex is inside the cone), Phong shows it.
  Scene s;
  s.camera.position = {0, 6.5f, 6.5f};
  s.camera.target = {0, 0, 0.3f};
  s.ambient = {0.06f, 0.06f, 0.06f};
  add_floor_tiles(s, 10.0f, 4);
  SpotLight spot;
  spot.position = {1.25f, 4, 1.25f};
  spot.direction = {0, -1, 0};
  spot.cutoff_degrees = 18;
  spot.exponent = 4;
  s.lights.push_back(spot);
  DirectionalLight dim;
  dim.direction = {0.3f, -1, -0.4f};
  dim.color.diffuse = {0.2f, 0.2f, 0.22f};
  dim.color.specular = {0, 0, 0};
  s.lights.push_back(dim);
  DemoScene d{"shading-modes", "flat, Gouraud and Phong shading of a spot light on a tiled floor", {}};
  RenderOptions o = panel_options(400, 300);
  o.shading = ShadingMode::kFlat;
  d.panels.push_back({"flat", s, o});
  o.shading = ShadingMode::kGouraud;
  d.panels.push_back({"Gouraud", s, o});
  o.shading = ShadingMode::kPhong;
  d.panels.push_back({"Phong", s, o});
  return d;
}

DemoScene ambient_vs_full() {
  Scene s = debugging_sphere_scene();
  s.ambient = {0.2f, 0.2f, 0.2f};
  DemoScene d{"ambient", "ambient light only next to the full lighting equation", {}};
  RenderOptions o = panel_options(480, 270);
  o.output = RenderOutput::kAmbient;
  d.panels.push_back({"ambient only", s, o});
  o.output = RenderOutput::kColor;
  d.panels.push_back({"ambient + diffuse + specular", s, o});
  return d;
}

DemoScene clipping_error() {
  // Two lights on opposite sides of a sphere. With max(N.L, 0) each lights its own half;
  // without it, the light behind a point subtracts from the one in front ("negative
  // light") and the whole sphere goes dark where they overlap.
  Scene s;
  s.camera.position = {0, 0.5f, 5};
  s.ambient = {0.15f, 0.15f, 0.15f};
  Material m;
  m.ambient = {0.3f, 0.3f, 0.3f};
  m.diffuse = {0.8f, 0.8f, 0.8f, 1};
  s.add(make_uv_sphere(1.2f, 96, 48), m);
  DirectionalLight warm, cool;
  warm.direction = {1, -0.2f, -0.5f};
  warm.color.diffuse = {1.0f, 0.55f, 0.3f};
  cool.direction = {-1, 0.2f, 0.3f};
  cool.color.diffuse = {0.3f, 0.5f, 1.0f};
  s.lights = {warm, cool};
  DemoScene d{"clipping", "two lights on opposite sides, with and without max(N.L, 0)", {}};
  RenderOptions o = panel_options(400, 300);
  d.panels.push_back({"max(N.L, 0)", s, o});
  o.clip_negative = false;
  d.panels.push_back({"N.L unclipped", s, o});
  return d;
}

DemoScene light_types() {
  Scene base;
  base.camera.position = {0, 3.5f, 6.5f};
  base.camera.target = {0, 0.5f, 0};
  base.ambient = {0.05f, 0.05f, 0.05f};
  base.add(make_uv_sphere(0.8f, 64, 32), red_plastic(), translate({-1.2f, 0.8f, 0}));
  Material blue = red_plastic();
  blue.diffuse = {0.15f, 0.3f, 0.8f, 1};
  blue.ambient = {0.05f, 0.1f, 0.25f};
  base.add(make_cube(1.2f), blue, translate({1.3f, 0.6f, 0.2f}) * rotate(25, {0, 1, 0}));
  Material floor;
  floor.diffuse = {0.7f, 0.7f, 0.7f, 1};
  floor.ambient = {0.2f, 0.2f, 0.2f};
  base.add(make_plane(12, 12, 48, 48), floor);

  DemoScene d{"light-types", "the same scene under a directional, a point and a spot light", {}};
  RenderOptions o = panel_options(400, 300);
  Scene s = base;
  DirectionalLight sun;
  sun.direction = {-0.4f, -1, -0.5f};
  s.lights = {sun};
  d.panels.push_back({"directional", s, o});
  s = base;
  PointLight bulb;
  bulb.position = {0, 2.2f, 1.2f};
  bulb.attenuation = Attenuation::inverse_square(3);
  s.lights = {bulb};
  d.panels.push_back({"point (inverse square)", s, o});
  s = base;
  SpotLight spot;
  spot.position = {0, 4, 1.5f};
  spot.direction = Vec3{0, 0, 0} - spot.position;
  spot.cutoff_degrees = 28;
  spot.exponent = 8;
  s.lights = {spot};
  d.panels.push_back({"spot (28 deg, exponent 8)", s, o});
  return d;
}

DemoScene smooth_vs_flat_normals() {
  // The same coarse torus and sphere, Phong-shaded: with smooth (averaged) normals the
  // facets disappear, with flat (per-face) normals every face shows.
  Scene smooth;
  smooth.camera.position = {0, 2.2f, 5};
  smooth.camera.target = {0, 0.2f, 0};
  smooth.ambient = {0.08f, 0.08f, 0.08f};
  Material gold;
  gold.ambient = {0.25f, 0.2f, 0.07f};
  gold.diffuse = {0.75f, 0.6f, 0.23f, 1};
  gold.specular = {0.63f, 0.56f, 0.37f};
  gold.shininess = 51;
  Mesh torus = make_torus(0.9f, 0.35f, 20, 10);
  Mesh sphere = make_uv_sphere(0.5f, 12, 8);
  const Mat4 torus_at = translate({-0.75f, 0.3f, 0}) * rotate(65, {1, 0, 0});
  const Mat4 sphere_at = translate({1.05f, 0.2f, 0.3f}) * scale({1.3f, 1.3f, 1.3f});
  smooth.add(torus, gold, torus_at);
  smooth.add(sphere, red_plastic(), sphere_at);
  DirectionalLight key;
  key.direction = {-0.5f, -0.8f, -0.6f};
  smooth.lights = {key};
  Scene flat = smooth;
  generate_flat_normals(torus);
  generate_flat_normals(sphere);
  flat.objects.clear();
  flat.add(torus, gold, torus_at);
  flat.add(sphere, red_plastic(), sphere_at);
  DemoScene d{"normals", "smooth (averaged) normals next to flat (per-face) normals", {}};
  RenderOptions o = panel_options(400, 300);
  d.panels.push_back({"smooth normals", smooth, o});
  d.panels.push_back({"flat normals", flat, o});
  return d;
}

// Objects to light: a sphere and a cube on a large grey floor.
Scene objects_on_floor() {
  Scene s;
  s.camera.position = {0, 3.2f, 6.5f};
  s.camera.target = {0, 0.6f, 0};
  s.ambient = {0.03f, 0.03f, 0.03f};
  Material sphere = red_plastic();
  sphere.specular = {0.35f, 0.35f, 0.35f};
  sphere.shininess = 20;
  s.add(make_uv_sphere(0.8f, 64, 32), sphere, translate({-1.1f, 0.8f, 0}));
  Material blue = sphere;
  blue.ambient = {0.05f, 0.1f, 0.25f};
  blue.diffuse = {0.15f, 0.3f, 0.8f, 1};
  s.add(make_cube(1.2f), blue, translate({1.3f, 0.6f, 0.2f}) * rotate(25, {0, 1, 0}));
  Material floor;
  floor.ambient = {0.2f, 0.2f, 0.2f};
  floor.diffuse = {0.6f, 0.6f, 0.6f, 1};
  s.add(make_plane(14, 14, 48, 48), floor);
  return s;
}

DemoScene area_light() {
  // A point light and a 2 x 1.2 area light at the same place with the same power. A
  // point light of colour c radiates 4 pi c; a one-sided cosine emitter of colour c'
  // radiates pi c', so c' = 4 c. The area light spreads its highlight over the sphere
  // and falls off more softly across the floor.
  const Scene base = objects_on_floor();
  const Vec3 at{0, 2.6f, 0.8f};
  const Attenuation attenuation{1, 0, 0.12f};
  const float c = 0.5f;
  DemoScene d{"area-light", "a point light next to an area light of the same power", {}};
  RenderOptions o = panel_options(400, 300);
  Scene s = base;
  PointLight point;
  point.position = at;
  point.color.diffuse = {c, c, c};
  point.color.specular = {c, c, c};
  point.attenuation = attenuation;
  s.lights = {point};
  d.panels.push_back({"point light", s, o});
  s = base;
  AreaLight area = AreaLight::rectangle(at, {1, 0, 0}, {0, 0, 0.6f});
  area.color.diffuse = {4 * c, 4 * c, 4 * c};
  area.color.specular = {4 * c, 4 * c, 4 * c};
  area.attenuation = attenuation;
  area.samples_u = 16;
  area.samples_v = 10;
  s.lights = {area};
  d.panels.push_back({"area light 2 x 1.2, same power", s, o});
  return d;
}

DemoScene global_illumination() {
  // A warm emissive panel standing beside the objects, a dim sun from the side. Without
  // global illumination emission only colours the panel itself; with it, VPLs on the
  // panel light the floor and the near faces; with the bounce the sunlit floor also
  // lights the shadowed undersides.
  Scene s = objects_on_floor();
  s.ambient = {0, 0, 0};
  Material panel;
  panel.ambient = {0, 0, 0};
  panel.diffuse = {0, 0, 0, 1};
  panel.emission = {2.0f, 1.5f, 0.9f};
  // Upright, 1.6 wide and 1.2 tall, facing +x (make_plane faces +y; turn it about z).
  s.add(make_plane(1.2f, 1.6f, 2, 2), panel, translate({-2.3f, 0.8f, 0.6f}) * rotate(-90, {0, 0, 1}));
  DirectionalLight sun;
  sun.direction = {-0.6f, -0.5f, -0.6f};
  sun.color.diffuse = {0.35f, 0.35f, 0.4f};
  sun.color.specular = {0.2f, 0.2f, 0.2f};
  s.lights = {sun};
  s.global_illumination.vpl_count = 256;
  s.global_illumination.clamp = 0.25f;
  DemoScene d{
      "global-illumination", "an emissive panel beside objects, without and with global illumination", {}};
  RenderOptions o = panel_options(400, 300);
  d.panels.push_back({"global illumination off", s, o});
  s.global_illumination.enabled = true;
  d.panels.push_back({"256 VPLs on the panel", s, o});
  s.global_illumination.bounce = true;
  d.panels.push_back({"and 256 for one bounce", s, o});
  return d;
}

DemoScene energy() {
  // Spheres of shininess 4, 16, 64 and 128 with the same specular colour. As OpenGL
  // computes it, the highlight shrinks at the same peak brightness, so its energy
  // falls; normalised by (a + 8) / (8 pi) it gets brighter as it gets smaller.
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 0, 10};
  s.camera.height = 2.6f;
  s.ambient = {0.05f, 0.05f, 0.05f};
  const float shininess[] = {4, 16, 64, 128};
  for (int i = 0; i < 4; ++i) {
    Material m;
    m.ambient = {0.1f, 0.1f, 0.15f};
    m.diffuse = {0.2f, 0.25f, 0.5f, 1};
    m.specular = {0.4f, 0.4f, 0.4f};
    m.shininess = shininess[i];
    s.add(make_uv_sphere(0.75f, 64, 32), m, translate({-2.4f + 1.6f * static_cast<float>(i), 0, 0}));
  }
  DirectionalLight key;
  key.direction = {-0.4f, -0.5f, -1};
  s.lights = {key};
  DemoScene d{
      "energy", "highlights at shininess 4, 16, 64, 128: as OpenGL computes them, and energy-conserving", {}};
  RenderOptions o = panel_options(640, 220);
  d.panels.push_back({"plain: shininess 4, 16, 64, 128", s, o});
  o.energy_conserving = true;
  d.panels.push_back({"energy-conserving (a + 8) / (8 pi)", s, o});
  return d;
}

DemoScene ssao_demo() {
  // Objects on a floor under a strong ambient light and a weak key light: without SSAO
  // the ambient term is flat and objects float; with it, creases and contact points
  // darken. The third panel shows the factors.
  Scene s;
  s.camera.position = {0, 3.2f, 6.5f};
  s.camera.target = {0, 0.6f, 0};
  s.camera.fov_y_degrees = 40;
  s.ambient = {0.55f, 0.55f, 0.55f};
  Material floor;
  floor.ambient = {0.8f, 0.78f, 0.74f};
  floor.diffuse = {0.35f, 0.34f, 0.32f, 1};
  floor.specular = {0.05f, 0.05f, 0.05f};
  s.add(make_plane(14, 14, 8, 8), floor);
  Material clay = floor;
  clay.ambient = {0.85f, 0.45f, 0.3f};
  clay.diffuse = {0.4f, 0.2f, 0.13f, 1};
  s.add(make_cube(1.2f), clay, translate({-1.6f, 0.6f, -0.3f}) * rotate(20, {0, 1, 0}));
  s.add(make_cube(0.6f), clay, translate({-0.75f, 0.3f, 0.55f}) * rotate(-15, {0, 1, 0}));
  Material teal = floor;
  teal.ambient = {0.3f, 0.65f, 0.7f};
  teal.diffuse = {0.12f, 0.3f, 0.32f, 1};
  s.add(make_uv_sphere(0.7f, 64, 32), teal, translate({0.55f, 0.7f, -0.2f}));
  s.add(make_torus(0.6f, 0.22f, 48, 24), clay, translate({2.0f, 0.22f, 0.4f}));
  s.add(make_cylinder(0.3f, 2.0f, 48), teal, translate({1.3f, 1.0f, -1.6f}));
  DirectionalLight key;
  key.direction = {-0.4f, -1, -0.5f};
  key.color.diffuse = {0.45f, 0.45f, 0.45f};
  key.color.specular = {0.2f, 0.2f, 0.2f};
  s.lights = {key};
  DemoScene d{
      "ssao", "objects on a floor under strong ambient light without and with SSAO, and the factors", {}};
  RenderOptions o = panel_options(400, 300);
  o.ssao.radius = 0.5f;
  o.ssao.strength = 1.2f;
  d.panels.push_back({"SSAO off", s, o});
  o.ssao.enabled = true;
  d.panels.push_back({"SSAO on (radius 0.5)", s, o});
  o.output = RenderOutput::kAmbientOcclusion;
  d.panels.push_back({"ambient-occlusion factor", s, o});
  return d;
}

DemoScene antialiasing_demo() {
  // Thin geometry and long straight edges: a fan of thin rods, a wire-thin torus and a
  // turned cube, at 1, 4 and 16 samples per pixel (rotated grid, box filter).
  Scene s;
  s.camera.position = {0, 1.6f, 5.5f};
  s.camera.target = {0, 0.7f, 0};
  s.ambient = {0.1f, 0.1f, 0.1f};
  Material white;
  white.ambient = {0.3f, 0.3f, 0.3f};
  white.diffuse = {0.85f, 0.85f, 0.85f, 1};
  white.specular = {0.3f, 0.3f, 0.3f};
  white.shininess = 30;
  for (int i = 0; i < 9; ++i) {
    const float angle = -60.0f + 15.0f * static_cast<float>(i);
    s.add(make_cylinder(0.012f, 3.0f, 8), white,
          translate({-1.4f, 0.0f, 0}) * rotate(angle, {0, 0, 1}) * translate({0, 1.5f, 0}));
  }
  Material gold = white;
  gold.ambient = {0.25f, 0.2f, 0.07f};
  gold.diffuse = {0.75f, 0.6f, 0.23f, 1};
  s.add(make_torus(0.8f, 0.02f, 96, 8), gold, translate({1.0f, 1.3f, 0}) * rotate(70, {1, 0.3f, 0}));
  s.add(make_cube(0.9f), red_plastic(), translate({1.1f, 0.2f, 0.6f}) * rotate(33, {0.2f, 1, 0.1f}));
  Material floor = white;
  floor.diffuse = {0.25f, 0.27f, 0.32f, 1};
  floor.ambient = {0.1f, 0.1f, 0.12f};
  add_tiled_floor(s, 14.0f, 28, floor, white);
  DirectionalLight key;
  key.direction = {-0.3f, -1, -0.6f};
  key.color.diffuse = {0.8f, 0.8f, 0.8f};
  s.lights = {key};
  DemoScene d{
      "antialiasing", "thin rods, a wire torus and a tiled floor at 1, 4 and 16 samples per pixel", {}};
  RenderOptions o = panel_options(400, 300);
  for (int n : {1, 4, 16}) {
    o.samples = n;
    d.panels.push_back({n == 1 ? "1 sample" : std::to_string(n) + " samples (rotated grid)", s, o});
  }
  return d;
}

struct DemoEntry {
  const char* name;
  DemoScene (*make)();
};

constexpr DemoEntry kDemos[] = {
    {"default", debugging_sphere},
    {"phong-vs-blinn", phong_vs_blinn},
    {"shading-modes", shading_modes},
    {"ambient", ambient_vs_full},
    {"clipping", clipping_error},
    {"light-types", light_types},
    {"normals", smooth_vs_flat_normals},
    {"area-light", area_light},
    {"global-illumination", global_illumination},
    {"energy", energy},
    {"textures", textures_demo},
    {"shadows", shadows_demo},
    {"custom-shading", custom_shading_demo},
    {"ssao", ssao_demo},
    {"antialiasing", antialiasing_demo},
};

}  // namespace

std::vector<std::string> demo_names() {
  std::vector<std::string> names;
  for (const DemoEntry& e : kDemos) names.push_back(e.name);
  return names;
}

DemoScene make_demo(const std::string& name) {
  for (const DemoEntry& e : kDemos)
    if (name == e.name) return e.make();
  throw InputError("unknown demo scene '" + name + "' (softlight demo --list shows them)");
}

Image render_demo(const DemoScene& demo, const RenderOverrides& overrides) {
  std::vector<Image> panels;
  std::vector<std::string> labels;
  for (const DemoPanel& p : demo.panels) {
    RenderOptions o = p.options;
    overrides.apply_to(o);
    panels.push_back(render(p.scene, o));
    labels.push_back(p.label);
  }
  if (panels.size() == 1) return std::move(panels.front());
  return compose_sheet(panels, labels);
}

}  // namespace softlight
