#include "tools/demo.hpp"

#include "tools/demo_internal.hpp"

#include "softlight/error.hpp"
#include "tools/demo_builder.hpp"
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
  return material({0.25f, 0.05f, 0.05f}, {0.75f, 0.12f, 0.1f, 1.0f}, gray(0.9f), 60.0f);
}

void add_floor_tiles(Scene& s, float size, int n) {
  const Material white = material(gray(0.3f), {0.85f, 0.85f, 0.8f, 1.0f}, gray(0.4f), 30.0f);
  add_tiled_floor(s, size, n, white, recolored(white, {0.08f, 0.08f, 0.1f}, {0.2f, 0.22f, 0.28f, 1.0f}));
}

// The lecture's debugging sphere: one sphere on a tiled floor under a spot light and a
// point light, a highlight and a pool of light to check every term against.
Scene debugging_sphere_scene() {
  Scene s = stage({0.0f, 3.2f, 7.5f}, {0.0f, 0.8f, 0.0f}, gray(0.08f), 40.0f);
  s.add(make_uv_sphere(1.0f, 96, 48), red_plastic(), translate({0.0f, 1.0f, 0.0f}));
  add_floor_tiles(s, 12.0f, 8);
  s.lights = {
      spot_light_at({1.5f, 5.0f, 2.5f}, {1.2f, 0.0f, 2.0f}, 22.0f, 6.0f, {1.0f, 0.95f, 0.85f}),
      point_light({-3.5f, 3.5f, 3.0f}, {0.55f, 0.6f, 0.75f}, {0.7f, 0.7f, 0.8f}, {1.0f, 0.02f, 0.01f}),
  };
  return s;
}

DemoScene debugging_sphere() {
  DemoScene d{"default", "the debugging sphere on a tiled floor, lit by a spot light and a point light", {}};
  add_panels(d, panel_options(960, 540), {{"", debugging_sphere_scene()}});
  return d;
}

DemoScene phong_vs_blinn() {
  // A shiny sphere and floor under a low light: the Phong lobe (R.V)^a is round and
  // tight, the Blinn-Phong lobe (N.H)^a at the same exponent is wider, and on the floor
  // at a grazing angle it stretches towards the viewer.
  Scene s = stage({0, 1.6f, 6}, {0, 0.6f, 0}, gray(0.05f));
  Material sphere = red_plastic();
  sphere.shininess = 40;
  s.add(make_uv_sphere(1, 96, 48), sphere, translate({0, 1, 0}));
  s.add(make_plane(14, 14, 32, 32), material({0.1f, 0.1f, 0.12f}, {0.25f, 0.27f, 0.32f, 1}, gray(0.8f), 40));
  s.lights = {point_light({-1.5f, 2.2f, -4.5f}, gray(0.9f)), directional({-0.5f, -0.7f, -0.6f}, gray(0.35f))};
  DemoScene d{"phong-vs-blinn", "Phong (R.V)^a and Blinn-Phong (N.H)^a highlights side by side", {}};
  add_panels(d, s, panel_options(480, 360),
             {
                 {"Phong (R.V)^40", [](RenderOptions& o) { o.reflection = Reflection::kPhong; }},
                 {"Blinn-Phong (N.H)^40", [](RenderOptions& o) { o.reflection = Reflection::kBlinnPhong; }},
             });
  return d;
}

DemoScene shading_modes() {
  // A spot light aimed into the middle of a floor of large tiles: flat shading lights
  // whole faces, Gouraud misses the pool (no vertex is inside the cone), Phong shows it.
  Scene s = stage({0, 6.5f, 6.5f}, {0, 0, 0.3f}, gray(0.06f));
  add_floor_tiles(s, 10.0f, 4);
  s.lights = {
      spot_light({1.25f, 4, 1.25f}, {0, -1, 0}, 18, 4),
      directional({0.3f, -1, -0.4f}, {0.2f, 0.2f, 0.22f}, gray(0)),
  };
  DemoScene d{"shading-modes", "flat, Gouraud and Phong shading of a spot light on a tiled floor", {}};
  add_panels(d, s, panel_options(400, 300),
             {
                 {"flat", [](RenderOptions& o) { o.shading = ShadingMode::kFlat; }},
                 {"Gouraud", [](RenderOptions& o) { o.shading = ShadingMode::kGouraud; }},
                 {"Phong", [](RenderOptions& o) { o.shading = ShadingMode::kPhong; }},
             });
  return d;
}

DemoScene ambient_vs_full() {
  Scene s = debugging_sphere_scene();
  s.ambient = gray(0.2f);
  DemoScene d{"ambient", "ambient light only next to the full lighting equation", {}};
  add_panels(d, s, panel_options(480, 270),
             {
                 {"ambient only", [](RenderOptions& o) { o.output = RenderOutput::kAmbient; }},
                 {"ambient + diffuse + specular", [](RenderOptions& o) { o.output = RenderOutput::kColor; }},
             });
  return d;
}

DemoScene clipping_error() {
  // Two lights on opposite sides of a sphere. With max(N.L, 0) each lights its own half;
  // without it, the light behind a point subtracts from the one in front ("negative
  // light") and the whole sphere goes dark where they overlap.
  Scene s = stage({0, 0.5f, 5}, {0, 0, 0}, gray(0.15f));
  s.add(make_uv_sphere(1.2f, 96, 48), material(gray(0.3f), {0.8f, 0.8f, 0.8f, 1}));
  s.lights = {
      directional({1, -0.2f, -0.5f}, {1.0f, 0.55f, 0.3f}),  // warm
      directional({-1, 0.2f, 0.3f}, {0.3f, 0.5f, 1.0f}),    // cool
  };
  DemoScene d{"clipping", "two lights on opposite sides, with and without max(N.L, 0)", {}};
  add_panels(d, s, panel_options(400, 300),
             {
                 {"max(N.L, 0)", {}},
                 {"N.L unclipped", [](RenderOptions& o) { o.clip_negative = false; }},
             });
  return d;
}

DemoScene light_types() {
  Scene base = stage({0, 3.5f, 6.5f}, {0, 0.5f, 0}, gray(0.05f));
  base.add(make_uv_sphere(0.8f, 64, 32), red_plastic(), translate({-1.2f, 0.8f, 0}));
  const Material blue = recolored(red_plastic(), {0.05f, 0.1f, 0.25f}, {0.15f, 0.3f, 0.8f, 1});
  base.add(make_cube(1.2f), blue, translate({1.3f, 0.6f, 0.2f}) * rotate(25, {0, 1, 0}));
  base.add(make_plane(12, 12, 48, 48), material(gray(0.2f), {0.7f, 0.7f, 0.7f, 1}));
  DemoScene d{"light-types", "the same scene under a directional, a point and a spot light", {}};
  add_panels(
      d, panel_options(400, 300),
      {
          {"directional", lit_by(base, {directional({-0.4f, -1, -0.5f})})},
          {"point (inverse square)",
           lit_by(base, {point_light({0, 2.2f, 1.2f}, kWhite, kWhite, Attenuation::inverse_square(3))})},
          {"spot (28 deg, exponent 8)", lit_by(base, {spot_light_at({0, 4, 1.5f}, {0, 0, 0}, 28, 8)})},
      });
  return d;
}

DemoScene smooth_vs_flat_normals() {
  // The same coarse torus and sphere, Phong-shaded: with smooth (averaged) normals the
  // facets disappear, with flat (per-face) normals every face shows.
  Scene smooth = stage({0, 2.2f, 5}, {0, 0.2f, 0}, gray(0.08f));
  const Material gold = material({0.25f, 0.2f, 0.07f}, {0.75f, 0.6f, 0.23f, 1}, {0.63f, 0.56f, 0.37f}, 51);
  Mesh torus = make_torus(0.9f, 0.35f, 20, 10);
  Mesh sphere = make_uv_sphere(0.5f, 12, 8);
  const Mat4 torus_at = translate({-0.75f, 0.3f, 0}) * rotate(65, {1, 0, 0});
  const Mat4 sphere_at = translate({1.05f, 0.2f, 0.3f}) * scale({1.3f, 1.3f, 1.3f});
  smooth.add(torus, gold, torus_at);
  smooth.add(sphere, red_plastic(), sphere_at);
  smooth.lights = {directional({-0.5f, -0.8f, -0.6f})};
  Scene flat = smooth;
  generate_flat_normals(torus);
  generate_flat_normals(sphere);
  flat.objects.clear();
  flat.add(torus, gold, torus_at);
  flat.add(sphere, red_plastic(), sphere_at);
  DemoScene d{"normals", "smooth (averaged) normals next to flat (per-face) normals", {}};
  add_panels(d, panel_options(400, 300), {{"smooth normals", smooth}, {"flat normals", flat}});
  return d;
}

// Objects to light: a sphere and a cube on a large grey floor.
Scene objects_on_floor() {
  Scene s = stage({0, 3.2f, 6.5f}, {0, 0.6f, 0}, gray(0.03f));
  Material sphere = red_plastic();
  sphere.specular = gray(0.35f);
  sphere.shininess = 20;
  s.add(make_uv_sphere(0.8f, 64, 32), sphere, translate({-1.1f, 0.8f, 0}));
  const Material blue = recolored(sphere, {0.05f, 0.1f, 0.25f}, {0.15f, 0.3f, 0.8f, 1});
  s.add(make_cube(1.2f), blue, translate({1.3f, 0.6f, 0.2f}) * rotate(25, {0, 1, 0}));
  s.add(make_plane(14, 14, 48, 48), material(gray(0.2f), {0.6f, 0.6f, 0.6f, 1}));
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
  add_panels(d, panel_options(400, 300),
             {
                 {"point light", lit_by(base, {point_light(at, gray(c), gray(c), attenuation)})},
                 {"area light 2 x 1.2, same power",
                  lit_by(base, {rectangle_light(at, {1, 0, 0}, {0, 0, 0.6f}, 16, 10, gray(4 * c), gray(4 * c),
                                                attenuation)})},
             });
  return d;
}

DemoScene global_illumination() {
  // A warm emissive panel standing beside the objects, a dim sun from the side. Without
  // global illumination emission only colours the panel itself; with it, VPLs on the
  // panel light the floor and the near faces; with the bounce the sunlit floor also
  // lights the shadowed undersides.
  Scene off = objects_on_floor();
  off.ambient = gray(0);
  Material panel = material(gray(0), {0, 0, 0, 1});
  panel.emission = {2.0f, 1.5f, 0.9f};
  // Upright, 1.6 wide and 1.2 tall, facing +x (make_plane faces +y; turn it about z).
  off.add(make_plane(1.2f, 1.6f, 2, 2), panel, translate({-2.3f, 0.8f, 0.6f}) * rotate(-90, {0, 0, 1}));
  off.lights = {directional({-0.6f, -0.5f, -0.6f}, {0.35f, 0.35f, 0.4f}, gray(0.2f))};
  off.global_illumination.vpl_count = 256;
  off.global_illumination.clamp = 0.25f;
  Scene vpls = off;
  vpls.global_illumination.enabled = true;
  Scene bounce = vpls;
  bounce.global_illumination.bounce = true;
  DemoScene d{
      "global-illumination", "an emissive panel beside objects, without and with global illumination", {}};
  add_panels(d, panel_options(400, 300),
             {
                 {"global illumination off", off},
                 {"256 VPLs on the panel", vpls},
                 {"and 256 for one bounce", bounce},
             });
  return d;
}

DemoScene energy() {
  // Spheres of shininess 4, 16, 64 and 128 with the same specular colour. As OpenGL
  // computes it, the highlight shrinks at the same peak brightness, so its energy
  // falls; normalised by (a + 8) / (8 pi) it gets brighter as it gets smaller.
  Scene s = stage({0, 0, 10}, {0, 0, 0}, gray(0.05f));
  s.camera.projection = Projection::kOrthographic;
  s.camera.height = 2.6f;
  const float shininess[] = {4, 16, 64, 128};
  for (int i = 0; i < 4; ++i)
    s.add(make_uv_sphere(0.75f, 64, 32),
          material({0.1f, 0.1f, 0.15f}, {0.2f, 0.25f, 0.5f, 1}, gray(0.4f), shininess[i]),
          translate({-2.4f + 1.6f * static_cast<float>(i), 0, 0}));
  s.lights = {directional({-0.4f, -0.5f, -1})};
  DemoScene d{
      "energy", "highlights at shininess 4, 16, 64, 128: as OpenGL computes them, and energy-conserving", {}};
  add_panels(d, s, panel_options(640, 220),
             {
                 {"plain: shininess 4, 16, 64, 128", {}},
                 {"energy-conserving (a + 8) / (8 pi)", [](RenderOptions& o) { o.energy_conserving = true; }},
             });
  return d;
}

DemoScene ssao_demo() {
  // Objects on a floor under a strong ambient light and a weak key light: without SSAO
  // the ambient term is flat and objects float; with it, creases and contact points
  // darken. The third panel shows the factors.
  Scene s = stage({0, 3.2f, 6.5f}, {0, 0.6f, 0}, gray(0.55f), 40);
  const Material floor = material({0.8f, 0.78f, 0.74f}, {0.35f, 0.34f, 0.32f, 1}, gray(0.05f));
  const Material clay = recolored(floor, {0.85f, 0.45f, 0.3f}, {0.4f, 0.2f, 0.13f, 1});
  const Material teal = recolored(floor, {0.3f, 0.65f, 0.7f}, {0.12f, 0.3f, 0.32f, 1});
  s.add(make_plane(14, 14, 8, 8), floor);
  s.add(make_cube(1.2f), clay, translate({-1.6f, 0.6f, -0.3f}) * rotate(20, {0, 1, 0}));
  s.add(make_cube(0.6f), clay, translate({-0.75f, 0.3f, 0.55f}) * rotate(-15, {0, 1, 0}));
  s.add(make_uv_sphere(0.7f, 64, 32), teal, translate({0.55f, 0.7f, -0.2f}));
  s.add(make_torus(0.6f, 0.22f, 48, 24), clay, translate({2.0f, 0.22f, 0.4f}));
  s.add(make_cylinder(0.3f, 2.0f, 48), teal, translate({1.3f, 1.0f, -1.6f}));
  s.lights = {directional({-0.4f, -1, -0.5f}, gray(0.45f), gray(0.2f))};
  DemoScene d{
      "ssao", "objects on a floor under strong ambient light without and with SSAO, and the factors", {}};
  RenderOptions options = panel_options(400, 300);
  options.ssao.radius = 0.5f;
  options.ssao.strength = 1.2f;
  add_panels(d, s, options,
             {
                 {"SSAO off", {}},
                 {"SSAO on (radius 0.5)", [](RenderOptions& o) { o.ssao.enabled = true; }},
                 {"ambient-occlusion factor",
                  [](RenderOptions& o) {
                    o.ssao.enabled = true;
                    o.output = RenderOutput::kAmbientOcclusion;
                  }},
             });
  return d;
}

DemoScene antialiasing_demo() {
  // Thin geometry and long straight edges: a fan of thin rods, a wire-thin torus and a
  // turned cube, at 1, 4 and 16 samples per pixel (rotated grid, box filter).
  Scene s = stage({0, 1.6f, 5.5f}, {0, 0.7f, 0}, gray(0.1f));
  const Material white = material(gray(0.3f), {0.85f, 0.85f, 0.85f, 1}, gray(0.3f), 30);
  for (int i = 0; i < 9; ++i) {
    const float angle = -60.0f + 15.0f * static_cast<float>(i);
    s.add(make_cylinder(0.012f, 3.0f, 8), white,
          translate({-1.4f, 0.0f, 0}) * rotate(angle, {0, 0, 1}) * translate({0, 1.5f, 0}));
  }
  const Material gold = recolored(white, {0.25f, 0.2f, 0.07f}, {0.75f, 0.6f, 0.23f, 1});
  s.add(make_torus(0.8f, 0.02f, 96, 8), gold, translate({1.0f, 1.3f, 0}) * rotate(70, {1, 0.3f, 0}));
  s.add(make_cube(0.9f), red_plastic(), translate({1.1f, 0.2f, 0.6f}) * rotate(33, {0.2f, 1, 0.1f}));
  add_tiled_floor(s, 14.0f, 28, recolored(white, {0.1f, 0.1f, 0.12f}, {0.25f, 0.27f, 0.32f, 1}), white);
  s.lights = {directional({-0.3f, -1, -0.6f}, gray(0.8f))};
  DemoScene d{
      "antialiasing", "thin rods, a wire torus and a tiled floor at 1, 4 and 16 samples per pixel", {}};
  add_panels(d, s, panel_options(400, 300),
             {
                 {"1 sample", [](RenderOptions& o) { o.samples = 1; }},
                 {"4 samples (rotated grid)", [](RenderOptions& o) { o.samples = 4; }},
                 {"16 samples (rotated grid)", [](RenderOptions& o) { o.samples = 16; }},
             });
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
