// "objects": one shape each (a mesh file or a procedural shape), its materials and its
// transform, turned into the scene's draws.
#include <optional>

#include "io/scene_file_parts.hpp"
#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"

namespace softlight::scene_schema {

namespace {

using scene_json::Kind;
using scene_json::quote;

// More draws than this (a mesh object contributes one per part) is refused: each
// costs a few hundred bytes of per-frame state.
constexpr std::size_t kMaxSceneDraws = 1'000'000;

constexpr std::string_view kObjectKeys[] = {"mesh", "sphere",   "plane",         "cube",      "cylinder", "cone",
                                            "torus", "material", "back_material", "transform", "normals"};
constexpr std::string_view kShapeKeys[] = {"mesh", "sphere", "plane", "cube", "cylinder", "cone", "torus"};

// The one member of object `v` that gives its shape.
const Node& shape_of(const Reader& r, const Node& v) {
  const Node* shape = nullptr;
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const Node& member = r.child(v, i);
    if (!scene_json::contains(kShapeKeys, r.key(member))) continue;
    if (shape)
      r.fail_key(member, "an object has exactly one shape (got " + quote(r.key(*shape)) + " and " +
                             quote(r.key(member)) + ")");
    shape = &member;
  }
  if (!shape) r.fail(v, "object has no shape; give one of " + scene_json::list_quoted(kShapeKeys));
  return *shape;
}

// Where a mesh file's own error happened: its file, line and column as known.
std::string where_in_mesh(const InputError& e, const std::string& resolved) {
  std::string where = e.file().empty() ? resolved : e.file();
  if (e.line() > 0) where += ":" + std::to_string(e.line());
  if (e.line() > 0 && e.column() > 0) where += ":" + std::to_string(e.column());
  return where;
}

}  // namespace

void apply_normals(Mesh& mesh, const std::string& normals) {
  if (normals == "flat") generate_flat_normals(mesh);
  if (normals == "smooth") generate_smooth_normals(mesh);
}

void Objects::read_all(const Node& v, Scene& scene) {
  if (v.kind != Kind::kArray) r_.type_error(v, "objects", "an array");
  if (v.count > kMaxSceneObjects)
    r_.fail(r_.child(v, kMaxSceneObjects), "more than " + std::to_string(kMaxSceneObjects) + " objects");
  scene.objects.reserve(v.count);
  for (std::uint32_t i = 0; i < v.count; ++i) read(r_.child(v, i), scene);
}

void Objects::read(const Node& v, Scene& scene) {
  if (v.kind != Kind::kObject) r_.fail(v, "each of \"objects\" must be an object (got " + r_.describe(v) + ")");
  r_.check_keys(v, kObjectKeys, "object");
  const Node& shape = shape_of(r_, v);

  std::string normals;  // "" keeps the normals the shape or file comes with
  if (const Node* n = r_.find(v, "normals")) {
    constexpr std::string_view k[] = {"flat", "smooth"};
    normals = k[r_.choice(*n, "normals", k)];
  }
  std::optional<MaterialEntry> material, back_material;
  if (const Node* n = r_.find(v, "material")) material = materials_.ref(*n, "material");
  if (const Node* n = r_.find(v, "back_material")) back_material = materials_.back_ref(*n);
  Mat4 world_from_model = Mat4::identity();
  if (const Node* n = r_.find(v, "transform")) world_from_model = read_transform(r_, *n);

  std::vector<Part> parts;
  if (r_.key(shape) == "mesh") {
    parts = load_mesh(shape, normals);
  } else {
    parts.push_back({shapes_.make(shape, normals), Material{}, MaterialMaps{}});
  }
  if (scene.objects.size() + parts.size() > kMaxSceneDraws)
    r_.fail(v, "the scene would have more than " + std::to_string(kMaxSceneDraws) +
                   " draws (objects, counting each part of a mesh)");
  for (const Part& part : parts) {
    Object o;
    o.mesh = part.mesh;
    o.material = material ? material->material : part.material;
    o.maps = material ? material->maps : part.maps;
    if (back_material) o.back_material = back_material->material;
    o.world_from_model = world_from_model;
    scene.objects.push_back(std::move(o));
  }
}

std::vector<Objects::Part> Objects::load_mesh(const Node& v, const std::string& normals) {
  const std::string_view path = r_.string(v, "mesh");
  if (path.empty()) r_.fail(v, "\"mesh\" must not be empty");
  const std::string resolved = files_.resolve(path);
  const std::string key = resolved + "\n" + normals;
  if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;

  Model model;
  try {
    model = load_model(resolved);
  } catch (const InputError& e) {
    r_.fail(v, "cannot load mesh " + quote(path) + ": " + where_in_mesh(e, resolved) + ": " + e.what());
  } catch (const Error& e) {
    r_.fail(v, "cannot load mesh " + quote(path) + ": " + e.what());
  }
  if (model.parts.empty()) r_.fail(v, "mesh " + quote(path) + " has no triangles");
  std::vector<Part> parts;
  for (MeshPart& p : model.parts) {
    apply_normals(p.mesh, normals);
    MaterialMaps maps;
    try {
      maps = load_part_maps(p, files_.color_maps, &files_.textures);
    } catch (const InputError& e) {
      r_.fail(v, "cannot load a texture of mesh " + quote(path) + ": " + (e.file().empty() ? "" : e.file() + ": ") +
                     e.what());
    }
    parts.push_back({std::make_shared<const Mesh>(std::move(p.mesh)), p.material, std::move(maps)});
  }
  meshes_.emplace(key, parts);
  return parts;
}

}  // namespace softlight::scene_schema
