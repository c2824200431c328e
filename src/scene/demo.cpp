#include "softlight/demo.hpp"

#include "softlight/error.hpp"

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

DemoScene debugging_sphere() {
  DemoScene d;
  d.name = "default";
  d.description = "the debugging sphere on a tiled floor, lit by a spot light and a point light";
  Scene& s = d.scene;
  s.camera.position = {0.0f, 3.2f, 7.5f};
  s.camera.target = {0.0f, 0.8f, 0.0f};
  s.camera.fov_y_degrees = 40.0f;
  s.ambient = {0.08f, 0.08f, 0.08f};

  Material red;
  red.ambient = {0.25f, 0.05f, 0.05f};
  red.diffuse = {0.75f, 0.12f, 0.1f, 1.0f};
  red.specular = {0.9f, 0.9f, 0.9f};
  red.shininess = 60.0f;
  s.add(make_uv_sphere(1.0f, 96, 48), red, translate({0.0f, 1.0f, 0.0f}));

  Material white, dark;
  white.ambient = {0.3f, 0.3f, 0.3f};
  white.diffuse = {0.85f, 0.85f, 0.8f, 1.0f};
  white.specular = {0.4f, 0.4f, 0.4f};
  white.shininess = 30.0f;
  dark = white;
  dark.ambient = {0.08f, 0.08f, 0.1f};
  dark.diffuse = {0.2f, 0.22f, 0.28f, 1.0f};
  add_tiled_floor(s, 12.0f, 8, white, dark);

  SpotLight spot;
  spot.position = {1.5f, 5.0f, 2.5f};
  spot.direction = Vec3{1.2f, 0.0f, 2.0f} - spot.position;
  spot.cutoff_degrees = 22.0f;
  spot.exponent = 6.0f;
  spot.color.diffuse = {1.0f, 0.95f, 0.85f};
  spot.color.specular = {1.0f, 1.0f, 1.0f};
  s.lights.push_back(spot);

  PointLight point;
  point.position = {-3.5f, 3.5f, 3.0f};
  point.color.diffuse = {0.55f, 0.6f, 0.75f};
  point.color.specular = {0.7f, 0.7f, 0.8f};
  point.attenuation = {1.0f, 0.02f, 0.01f};
  s.lights.push_back(point);

  d.options.width = 960;
  d.options.height = 540;
  d.options.background = {0.02f, 0.02f, 0.03f, 1.0f};
  return d;
}

}  // namespace

std::vector<std::string> demo_names() { return {"default"}; }

DemoScene make_demo(const std::string& name) {
  if (name == "default") return debugging_sphere();
  throw InputError("unknown demo scene '" + name + "' (see softlight demo --list)");
}

}  // namespace softlight
