// The scene file reader: JSON (with positions, from io/scene_json) to Scene and
// RenderOptions. docs/scene-format.md is the contract; every key, default and range
// there is checked by the parts of io/scene_file_parts.hpp, each in its own file, and
// every error names the offending value's line and column. This file reads the top
// level and decides the order of the parts.
#include "softlight/scene_file.hpp"

#include <filesystem>
#include <fstream>

#include "io/scene_file_parts.hpp"
#include "softlight/error.hpp"

namespace softlight {

namespace scene_schema {

std::string SceneFiles::resolve(std::string_view path) const {
  std::filesystem::path resolved(path);
  if (resolved.is_relative() && !base_dir.empty()) resolved = std::filesystem::path(base_dir) / resolved;
  return resolved.string();
}

}  // namespace scene_schema

namespace {

using scene_json::Kind;
using scene_json::Node;
using scene_json::Reader;
using scene_json::short_number;

constexpr std::string_view kTopKeys[] = {"image",  "camera",    "shading", "ambient",
                                         "lights", "materials", "objects", "global_illumination"};

scene_json::ParseLimits limits() {
  scene_json::ParseLimits l;
  l.max_bytes = kMaxSceneFileBytes;
  l.max_depth = static_cast<std::size_t>(kMaxSceneNesting);
  return l;
}

// "global_illumination" into `out`, with the lint finding that its "bounce" counts
// what "ambient" already stands for.
void read_global_illumination(const Reader& r, const Node& root, const Node& v, Scene& out) {
  out.global_illumination = scene_schema::read_global_illumination(r, v);
  const Vec3 a = out.ambient;
  const Node* bounce = r.find(v, "bounce");
  if (out.global_illumination.enabled && out.global_illumination.bounce && (a.x > 0 || a.y > 0 || a.z > 0))
    r.warn(*bounce, "\"bounce\" computes the indirect light that the scene \"ambient\" (" + short_number(a.x) +
                        ", " + short_number(a.y) + ", " + short_number(a.z) +
                        (r.find(root, "ambient") ? "" : ", the default") +
                        ") already stands for: with both, indirect light is counted twice");
}

SceneFile read_scene(Reader& r, const std::string& base_dir, std::optional<Gamma> gamma_override) {
  const Node& root = r.root();
  if (root.kind != Kind::kObject) r.fail(root, "a scene file must be a JSON object (got " + r.describe(root) + ")");
  r.check_keys(root, kTopKeys, "scene");

  SceneFile out;
  out.options.width = 960;
  out.options.height = 540;
  scene_schema::SceneFiles files;
  files.base_dir = base_dir;
  scene_schema::Materials materials(r, files);
  scene_schema::Objects objects(r, files, materials);
  // The image first (its gamma decides how colour maps are decoded), then materials,
  // so objects may name them wherever the table appears.
  if (const Node* v = r.find(root, "image")) scene_schema::read_image(r, *v, out.options);
  files.color_maps = gamma_override.value_or(out.options.gamma) == Gamma::kSrgb ? ColorSpace::kSrgb
                                                                                  : ColorSpace::kLinear;
  if (const Node* v = r.find(root, "materials")) materials.read_table(*v);
  if (const Node* v = r.find(root, "camera")) out.scene.camera = scene_schema::read_camera(r, *v);
  if (const Node* v = r.find(root, "shading")) scene_schema::read_shading(r, *v, out.options);
  if (const Node* v = r.find(root, "ambient")) out.scene.ambient = r.color3(*v, "ambient");
  if (const Node* v = r.find(root, "lights")) scene_schema::read_lights(r, *v, out.scene);
  if (const Node* v = r.find(root, "objects")) objects.read_all(*v, out.scene);
  if (const Node* v = r.find(root, "global_illumination")) read_global_illumination(r, root, *v, out.scene);
  out.warnings = r.take_warnings();
  return out;
}

}  // namespace

SceneFile parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                      std::optional<Gamma> gamma) {
  if (text.size() > kMaxSceneFileBytes)
    throw InputError(name, 0, 0, "scene file is larger than 64 MiB (" + std::to_string(text.size()) + " bytes)");
  Reader reader(text, name, limits());
  return read_scene(reader, base_dir, gamma);
}

SceneFile load_scene_file(const std::string& path, std::optional<Gamma> gamma) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, 0, 0, "cannot read scene file: " + ec.message());
  // Checked before reading, so an oversized file costs nothing.
  if (size > kMaxSceneFileBytes)
    throw InputError(path, 0, 0,
                     "scene file is larger than 64 MiB (" + std::to_string(size) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open scene file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) throw InputError(path, 0, 0, "cannot read scene file");
  return parse_scene(text, path, std::filesystem::path(path).parent_path().string(), gamma);
}

}  // namespace softlight
