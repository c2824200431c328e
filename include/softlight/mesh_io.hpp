// Reading mesh files: OBJ (with MTL materials), PLY, STL, glTF 2.0 (.gltf/.glb), OFF.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "softlight/material.hpp"
#include "softlight/mesh.hpp"
#include "softlight/scene.hpp"
#include "softlight/texture_file.hpp"

namespace softlight {

// One part of a model: the triangles that share a material.
struct MeshPart {
  Mesh mesh;
  Material material;          // from the file (MTL, glTF, ...), or the OpenGL default
  std::string material_name;  // empty when the file names none
  // Texture files (absolute paths) when the file names them (MTL map_Kd, map_Ks, map_Ke,
  // map_d, norm or map_Kn, bump or map_Bump; glTF's base colour texture); loaded with
  // load_part_maps.
  std::string diffuse_map;
  std::string specular_map;
  std::string emission_map;
  std::string alpha_map;
  std::string normal_map;
  std::string bump_map;
  float bump_multiplier = 1.0f;  // MTL "-bm": scale of the bump map's heights
};

struct Model {
  std::vector<MeshPart> parts;
  Vec3 bounds_min{0, 0, 0}, bounds_max{0, 0, 0};  // over every position of every part
  std::size_t triangle_count() const;
};

// Limits checked before memory is committed; exceeding one throws InputError.
struct MeshLimits {
  std::size_t max_file_bytes = std::size_t{2} << 30;  // 2 GiB
  std::size_t max_triangles = 64u << 20;               // 67,108,864
  std::size_t max_vertices = 64u << 20;
};

// Loads the model in `path`, choosing the reader by the file's extension (case
// insensitive): .obj, .ply, .stl, .gltf, .glb, .off. Polygons are triangulated; meshes
// without normals get smooth normals; every index, count and number the reader returns
// is checked (see docs/mesh-formats.md) before it is used. Throws InputError naming the
// file (and the line, where the format has lines) for unreadable, malformed, truncated,
// empty (no triangles) or oversized input, and for unsupported extensions.
Model load_model(const std::string& path, const MeshLimits& limits = {});

// Loads the texture files a part names into maps (docs/textures.md): colour maps
// (diffuse, specular, emission) in `color_space` (kSrgb for an sRGB output), data maps
// (alpha, normal, bump) as stored. Files are loaded through `textures`: pass one cache
// for all the parts of a model (or scene) so a file named by several materials is
// loaded once and their texture memory is budgeted together; null uses a cache of this
// part's maps alone. Throws InputError naming the file (unreadable, or over the
// cache's memory budget).
MaterialMaps load_part_maps(const MeshPart& part, ColorSpace color_space, TextureCache* textures = nullptr);

// The extensions load_model accepts, lower case, with the dot.
std::vector<std::string> model_extensions();

}  // namespace softlight
