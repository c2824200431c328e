// The parts of the scene file's schema (docs/scene-format.md), one file each, read
// with the typed values of io/scene_reader. scene_file.cpp reads the top level and
// calls these in the order that lets later parts use earlier ones.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/scene_reader.hpp"
#include "softlight/camera.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"
#include "softlight/texture_file.hpp"

namespace softlight::scene_schema {

using scene_json::Node;
using scene_json::Reader;

// scene_file_options.cpp: "image" (with its "ssao"), "shading", "global_illumination".
void read_image(const Reader& r, const Node& v, RenderOptions& options);
void read_shading(const Reader& r, const Node& v, RenderOptions& options);
GlobalIllumination read_global_illumination(const Reader& r, const Node& v);

// scene_file_camera.cpp
Camera read_camera(const Reader& r, const Node& v);

// scene_file_lights.cpp: "lights", appended to scene.lights.
void read_lights(const Reader& r, const Node& v, Scene& scene);

// scene_file_transform.cpp: an object's "transform", world from model.
Mat4 read_transform(const Reader& r, const Node& v);

// What the materials and objects of one file share: the folder that relative paths
// resolve against, how colour maps are decoded, and one texture cache, so each file
// is loaded once per colour space (MTL maps of the scene's meshes included) and the
// sum of their sizes is budgeted.
struct SceneFiles {
  std::string base_dir;
  ColorSpace color_maps = ColorSpace::kLinear;
  TextureCache textures;

  // `path` as written in the file, resolved against base_dir when relative.
  std::string resolve(std::string_view path) const;
};

struct MaterialEntry {
  Material material;
  MaterialMaps maps;
};

// scene_file_materials.cpp: the "materials" table, and the references objects make to
// it or materials they write in place.
class Materials {
 public:
  Materials(const Reader& r, SceneFiles& files) : r_(r), files_(files) {}

  void read_table(const Node& v);
  // A name from "materials" or an inline material object.
  MaterialEntry ref(const Node& v, std::string_view what);
  // An object's "back_material": a Material only, since an object's texture maps
  // (MaterialMaps) apply to both sides.
  MaterialEntry back_ref(const Node& v);

 private:
  MaterialEntry read(const Node& v, bool named);
  std::shared_ptr<const Texture> texture(const Node& v, std::string_view key, ColorSpace space);
  void lint(const Node& v, const Material& m, bool named) const;

  const Reader& r_;
  SceneFiles& files_;
  std::unordered_map<std::string, MaterialEntry> table_;
  std::vector<std::string_view> names_;  // in file order, for suggestions
};

// "normals": "flat" or "smooth" regenerates them; "" keeps the shape's or file's own.
void apply_normals(Mesh& mesh, const std::string& normals);

// scene_file_shapes.cpp: the procedural shapes of "objects" ("sphere", "plane", ...).
// Identical shapes share one mesh, so a scene of many equal spheres builds one.
class Shapes {
 public:
  explicit Shapes(const Reader& r) : r_(r) {}
  // The shape member `v` of an object, its normals as `normals` says.
  std::shared_ptr<const Mesh> make(const Node& v, const std::string& normals);

 private:
  const Reader& r_;
  std::map<std::string, std::shared_ptr<const Mesh>> cache_;  // by shape, arguments and normals
  std::uint64_t vertices_ = 0, triangles_ = 0;  // of the distinct shapes built so far
};

// scene_file_objects.cpp: "objects", appended to scene.objects, with their mesh files.
class Objects {
 public:
  Objects(const Reader& r, SceneFiles& files, Materials& materials)
      : r_(r), files_(files), materials_(materials), shapes_(r) {}

  void read_all(const Node& v, Scene& scene);

 private:
  // One draw of a mesh file (a file has a part per material) or of a shape.
  struct Part {
    std::shared_ptr<const Mesh> mesh;
    Material material;
    MaterialMaps maps;
  };

  void read(const Node& v, Scene& scene);
  std::vector<Part> load_mesh(const Node& v, const std::string& normals);

  const Reader& r_;
  SceneFiles& files_;
  Materials& materials_;
  Shapes shapes_;
  std::map<std::string, std::vector<Part>> meshes_;  // by resolved path and normals
};

}  // namespace softlight::scene_schema
