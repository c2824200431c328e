// load_model: picks the reader by extension, then finishes what every reader returns
// (normals, validation, empty parts, bounds). Which parser handles which format, and
// why, is in docs/mesh-formats.md.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <memory>

#include "io/mesh_readers.hpp"
#include "softlight/mesh_io.hpp"

namespace softlight {

std::size_t Model::triangle_count() const {
  std::size_t total = 0;
  for (const MeshPart& part : parts) total += part.mesh.triangle_count();
  return total;
}

std::vector<std::string> model_extensions() {
  return {".obj", ".ply", ".stl", ".gltf", ".glb", ".off"};
}

namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string supported_list() {
  std::string list;
  for (const std::string& ext : model_extensions()) {
    if (!list.empty()) list += ", ";
    list += ext;
  }
  return list;
}

void finish(const std::string& path, Model& model, const MeshLimits& limits) {
  std::vector<MeshPart> kept;
  std::size_t vertices = 0, triangles = 0;
  for (MeshPart& part : model.parts) {
    if (part.mesh.triangle_count() == 0) continue;
    try {
      part.mesh.validate();
      if (part.mesh.normals.empty()) generate_smooth_normals(part.mesh);
    } catch (const InputError& e) {
      // A reader bug rather than bad input, but still reported against the file.
      throw InputError(path, 0, 0, e.what());
    }
    vertices += part.mesh.vertex_count();
    triangles += part.mesh.triangle_count();
    kept.push_back(std::move(part));
  }
  model.parts = std::move(kept);
  if (model.parts.empty()) {
    throw InputError(path, 0, 0, "no triangles: the file has no faces with 3 or more vertices");
  }
  mesh_io::check_vertex_limit(path, 0, vertices, limits);
  mesh_io::check_triangle_limit(path, 0, triangles, limits);

  constexpr float kInf = std::numeric_limits<float>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const MeshPart& part : model.parts) {
    for (const Vec3& p : part.mesh.positions) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
  }
  model.bounds_min = lo;
  model.bounds_max = hi;
}

}  // namespace

Model load_model(const std::string& path, const MeshLimits& limits) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  const std::vector<std::string> known = model_extensions();
  if (std::find(known.begin(), known.end(), ext) == known.end()) {
    throw InputError(path, 0, 0,
                     ext.empty() ? "unsupported mesh format: the file name has no extension "
                                   "(supported: " + supported_list() + ")"
                                 : "unsupported mesh format '" + ext + "' (supported: " +
                                       supported_list() + ")");
  }
  const std::string data = mesh_io::read_file_checked(path, limits.max_file_bytes, "mesh");
  Model model;
  if (ext == ".obj") {
    model.parts = mesh_io::read_obj(path, data, limits);
  } else if (ext == ".ply") {
    model.parts = mesh_io::read_ply(path, data, limits);
  } else if (ext == ".stl") {
    model.parts = mesh_io::read_stl(path, data, limits);
  } else if (ext == ".off") {
    model.parts = mesh_io::read_off(path, data, limits);
  } else {
    model.parts = mesh_io::read_gltf(path, data, limits, ext == ".glb");
  }
  finish(path, model, limits);
  return model;
}

}  // namespace softlight

namespace softlight {

MaterialMaps load_part_maps(const MeshPart& part, ColorSpace color_space, TextureCache* textures) {
  TextureCache own;  // shares a file named by two maps of this part when no cache is given
  TextureCache& cache = textures ? *textures : own;
  MaterialMaps maps;
  auto load = [&cache](const std::string& path, ColorSpace space, TextureMap& map) {
    if (!path.empty()) map.texture = cache.load(path, space);
  };
  load(part.diffuse_map, color_space, maps.diffuse);
  load(part.specular_map, color_space, maps.specular);
  load(part.emission_map, color_space, maps.emission);
  load(part.alpha_map, ColorSpace::kLinear, maps.alpha);
  load(part.normal_map, ColorSpace::kLinear, maps.normal);
  load(part.bump_map, ColorSpace::kLinear, maps.bump);
  maps.bump_scale = part.bump_multiplier;
  return maps;
}

}  // namespace softlight
