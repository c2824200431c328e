// The procedural shapes of "objects". Defaults make each fill the cube [-1, 1]^3 (the
// plane its y = 0 square). Ranges are checked here, at each value; what remains for
// make_* (its vertex budget) is reported at the shape.
#include <algorithm>
#include <functional>

#include "core/memory.hpp"
#include "io/scene_file_parts.hpp"
#include "softlight/error.hpp"

namespace softlight::scene_schema {

namespace {

using scene_json::format_number;
using scene_json::quote;

// Upper bound on any segment or division count; the shape functions then check their
// own vertex budget.
constexpr int kMaxShapeCount = 1 << 26;

constexpr std::string_view kSphereKeys[] = {"radius", "segments", "rings"};
constexpr std::string_view kPlaneKeys[] = {"size", "divisions"};
constexpr std::string_view kCubeKeys[] = {"size"};
constexpr std::string_view kCylinderKeys[] = {"radius", "height", "segments"};
constexpr std::string_view kTorusKeys[] = {"major_radius", "minor_radius", "major_segments", "minor_segments"};

// Removes a leading "make_uv_sphere: " (the shape functions name themselves).
std::string without_function_name(const std::string& message) {
  if (message.rfind("make_", 0) == 0) {
    const std::size_t colon = message.find(": ");
    if (colon != std::string::npos) return message.substr(colon + 2);
  }
  return message;
}

// A shape read from the file but not built yet.
struct ShapeRecipe {
  std::string key;  // the shape and its arguments, for the cache
  std::function<Mesh()> make;
  // Upper bounds of the shape's vertices and triangles, for the memory check.
  std::uint64_t vertices = 0, triangles = 0;

  // Appends the shape's arguments to the key, each after a space.
  template <typename... Args>
  void add_to_key(Args... arguments) {
    ((key += ' ', key += as_text(arguments)), ...);
  }
  static std::string as_text(float v) { return format_number(v); }
  static std::string as_text(int v) { return std::to_string(v); }

  void grid(std::uint64_t a, std::uint64_t b) {
    vertices = (a + 1) * (b + 1) + 2 * (a + 1);
    triangles = 2 * a * b + 2 * a;
  }
};

float size_param(const Reader& r, const Node& params, std::string_view key, float fallback) {
  return r.param(params, key, fallback, [&](const Node& n, std::string_view k) { return r.positive(n, k); });
}

int count_param(const Reader& r, const Node& params, std::string_view key, int fallback, int minimum) {
  return r.param(params, key, fallback,
                 [&](const Node& n, std::string_view k) { return r.integer(n, k, minimum, kMaxShapeCount); });
}

ShapeRecipe read_recipe(const Reader& r, const Node& v, std::string_view kind) {
  ShapeRecipe s;
  s.key = std::string(kind);
  if (kind == "sphere") {
    r.check_keys(v, kSphereKeys, "sphere");
    const float radius = size_param(r, v, "radius", 1.0f);
    const int segments = count_param(r, v, "segments", 32, 3);
    const int rings = count_param(r, v, "rings", std::max(2, segments / 2), 2);
    s.add_to_key(radius, segments, rings);
    s.make = [=] { return make_uv_sphere(radius, segments, rings); };
    s.grid(segments, rings);
  } else if (kind == "plane") {
    r.check_keys(v, kPlaneKeys, "plane");
    const auto size = r.pair_param(v, "size", 2.0f, "a number or an array [x, z] of 2 numbers",
                                   [&](const Node& n, std::string_view k) { return r.positive(n, k); });
    const auto div =
        r.pair_param(v, "divisions", 1, "an integer or an array [x, z] of 2 integers",
                     [&](const Node& n, std::string_view k) { return r.integer(n, k, 1, kMaxShapeCount); });
    s.add_to_key(size.first, size.second, div.first, div.second);
    s.make = [=] { return make_plane(size.first, size.second, div.first, div.second); };
    s.grid(div.first, div.second);
  } else if (kind == "cube") {
    r.check_keys(v, kCubeKeys, "cube");
    const float size = size_param(r, v, "size", 2.0f);
    s.add_to_key(size);
    s.make = [=] { return make_cube(size); };
  } else if (kind == "cylinder" || kind == "cone") {
    r.check_keys(v, kCylinderKeys, kind);
    const float radius = size_param(r, v, "radius", 1.0f);
    const float height = size_param(r, v, "height", 2.0f);
    const int segments = count_param(r, v, "segments", 32, 3);
    s.add_to_key(radius, height, segments);
    if (kind == "cylinder")
      s.make = [=] { return make_cylinder(radius, height, segments); };
    else
      s.make = [=] { return make_cone(radius, height, segments); };
    s.grid(segments, 4);
  } else {
    r.check_keys(v, kTorusKeys, "torus");
    const float major = size_param(r, v, "major_radius", 0.75f);
    const float minor = size_param(r, v, "minor_radius", 0.25f);
    const int major_segments = count_param(r, v, "major_segments", 32, 3);
    const int minor_segments = count_param(r, v, "minor_segments", 16, 3);
    s.add_to_key(major, minor, major_segments, minor_segments);
    s.make = [=] { return make_torus(major, minor, major_segments, minor_segments); };
    s.grid(major_segments, minor_segments);
  }
  return s;
}

}  // namespace

std::shared_ptr<const Mesh> Shapes::make(const Node& v, const std::string& normals) {
  const std::string_view kind = r_.key(v);
  r_.object(v, kind);
  ShapeRecipe recipe = read_recipe(r_, v, kind);
  const std::string key = recipe.key + "\n" + normals;
  if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
  // Each shape is within its own vertex limit, but a short file can list many large
  // ones: before building one, the shapes so far must fit in memory together with
  // what rendering them will take, or the file is refused here, at this shape,
  // instead of exhausting the machine while it is read.
  // (A shape over its own limit is left to make_*, which reports that limit.)
  if (recipe.vertices <= static_cast<std::uint64_t>(kMaxShapeCount)) {
    vertices_ += recipe.vertices;
    triangles_ += recipe.triangles;
    constexpr std::uint64_t kMeshBytesPerVertex = sizeof(Vec3) * 2 + sizeof(Vec2), kMeshBytesPerTriangle = 12;
    try {
      check_memory_available(vertices_ * kMeshBytesPerVertex + triangles_ * kMeshBytesPerTriangle +
                                 render_memory_bytes(0, 0, 0, triangles_, vertices_),
                             "building the scene's shapes");
    } catch (const LimitError& e) {
      r_.fail(v, quote(kind) + ": " + e.what());
    }
  }
  Mesh mesh;
  try {
    mesh = recipe.make();
  } catch (const InputError& e) {
    r_.fail(v, quote(kind) + ": " + without_function_name(e.what()));
  }
  apply_normals(mesh, normals);
  auto shared = std::make_shared<const Mesh>(std::move(mesh));
  cache_.emplace(key, shared);
  return shared;
}

}  // namespace softlight::scene_schema
