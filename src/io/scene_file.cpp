// The scene file reader: JSON (with positions, from io/scene_json) to Scene and
// RenderOptions. docs/scene-format.md is the contract; every key, default and range
// there is checked here, and every error names the offending value's line and column.
#include "softlight/scene_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/memory.hpp"
#include "io/scene_json.hpp"
#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"
#include "softlight/names.hpp"
#include "scene/shadows.hpp"

namespace softlight {

namespace {

using scene_json::Document;
using scene_json::Kind;
using scene_json::Node;

using Keys = std::span<const std::string_view>;

// More draws than this (a mesh object contributes one per part) is refused: each
// costs a few hundred bytes of per-frame state.
constexpr std::size_t kMaxSceneDraws = 1'000'000;
// Upper bound on any segment or division count; the shape functions then check their
// own vertex budget.
constexpr int kMaxShapeCount = 1 << 26;

constexpr std::string_view kTopKeys[] = {"image",  "camera",    "shading", "ambient",
                                         "lights", "materials", "objects", "global_illumination"};
constexpr std::string_view kImageKeys[] = {"width",   "height",         "background", "gamma",
                                           "samples", "sample_pattern", "filter",     "ssao"};
constexpr std::string_view kSsaoKeys[] = {"enabled", "radius", "samples", "strength", "blur"};
constexpr std::string_view kCameraKeys[] = {"type", "position", "target", "up", "fov_y", "height", "near", "far"};
constexpr std::string_view kShadingKeys[] = {"mode",       "reflection",        "viewer",
                                             "two_sided",  "separate_specular", "cull",
                                             "flat_point", "energy_conserving"};
constexpr std::string_view kMaterialKeys[] = {
    "ambient",      "diffuse",   "specular",  "shininess",  "emission",       "diffuse_map",  "specular_map",
    "emission_map", "alpha_map", "normal_map", "bump_map", "bump_scale", "texture_filter", "texture_wrap"};
// The keys of kMaterialKeys that describe texture maps.
constexpr std::string_view kTextureKeys[] = {"diffuse_map", "specular_map",   "emission_map",
                                             "alpha_map",   "normal_map",     "bump_map",
                                             "bump_scale",  "texture_filter", "texture_wrap"};
constexpr std::string_view kDirectionalKeys[] = {"type", "direction", "ambient", "diffuse", "specular", "shadow"};
constexpr std::string_view kPointKeys[] = {"type",     "position",    "ambient", "diffuse",
                                           "specular", "attenuation", "shadow"};
constexpr std::string_view kSpotKeys[] = {"type",    "position", "direction", "cutoff",      "exponent",
                                          "ambient", "diffuse",  "specular",  "attenuation", "shadow"};
constexpr std::string_view kAreaKeys[] = {"type",        "shape",   "position", "half_u",  "half_v",
                                          "normal",      "radius",  "ambient",  "diffuse", "specular",
                                          "attenuation", "samples", "seed",     "shadow"};
// Every key any light takes, for "does not apply" messages.
constexpr std::string_view kAllLightKeys[] = {
    "type",        "position", "direction", "cutoff", "exponent", "ambient", "diffuse",
    "specular",    "attenuation", "shape",  "half_u", "half_v",   "normal",  "radius",
    "samples",     "seed",     "shadow"};
constexpr std::string_view kShadowKeys[] = {"enabled", "resolution", "bias", "slope_bias", "normal_offset", "pcf"};
constexpr std::string_view kGlobalIlluminationKeys[] = {"enabled", "vpl_count", "clamp", "bounce", "seed"};
constexpr std::string_view kAttenuationKeys[] = {"linear", "inverse_square"};
constexpr std::string_view kObjectKeys[] = {"mesh", "sphere",   "plane",         "cube",      "cylinder", "cone",
                                            "torus", "material", "back_material", "transform", "normals"};
constexpr std::string_view kShapeKeys[] = {"mesh", "sphere", "plane", "cube", "cylinder", "cone", "torus"};
constexpr std::string_view kTransformKeys[] = {"translate", "rotate", "scale", "matrix"};
constexpr std::string_view kSphereKeys[] = {"radius", "segments", "rings"};
constexpr std::string_view kPlaneKeys[] = {"size", "divisions"};
constexpr std::string_view kCubeKeys[] = {"size"};
constexpr std::string_view kCylinderKeys[] = {"radius", "height", "segments"};
constexpr std::string_view kTorusKeys[] = {"major_radius", "minor_radius", "major_segments", "minor_segments"};

// Integers as integers (1000000000), anything else as the shortest text that reads
// back as the same double (0.5, 1e+39).
std::string format_number(double v) {
  char buffer[64];
  const bool integral = std::floor(v) == v && std::abs(v) < 1e15;
  const auto result = integral ? std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 0)
                               : std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

// A string from the file, quoted for a message: control characters escaped (JSON
// strings may hold them as \u escapes), long strings cut. Bytes >= 0x80 stay: the
// parser has checked that they form valid UTF-8.
std::string quote(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;
  const bool cut = s.size() > kMaxShown;
  if (cut) s = s.substr(0, kMaxShown);
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + (cut ? "...\"" : "\"");
}

// "\"a\", \"b\" or \"c\""
std::string list_quoted(Keys keys, std::string_view last_word = "or") {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0) out += i + 1 == keys.size() ? " " + std::string(last_word) + " " : ", ";
    out += quote(keys[i]);
  }
  return out;
}

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// Levenshtein distance, ignoring case.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({up + 1, row[j - 1] + 1, substitute});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = lower(c);
  return out;
}

// The candidate `word` was most likely meant to be, or empty when none is close. Close
// means a small edit distance (typos: "positon"), one containing the other
// ("diffuse_colour" for "diffuse", "fov" for "fov_y") or a shared stem of four or more
// letters ("rotation" for "rotate").
std::string closest(std::string_view word, const std::vector<std::string_view>& candidates) {
  const std::string w = lowered(word);
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  std::size_t best_common = 0;
  for (std::string_view candidate : candidates) {
    const std::string c = lowered(candidate);
    const std::size_t d = edit_distance(w, c);
    const std::size_t longer = std::max(w.size(), c.size());
    const std::string& shorter = w.size() < c.size() ? w : c;
    const std::string& other = w.size() < c.size() ? c : w;
    std::size_t common = 0;
    while (common < shorter.size() && shorter[common] == other[common]) ++common;
    const bool close = d <= std::max<std::size_t>(2, longer / 3) ||
                       (shorter.size() >= 3 && other.find(shorter) != std::string::npos) || common >= 4;
    // Ties go to the longer shared prefix: "fov" is as far from "far" as from "fov_y".
    if (close && (d < best_distance || (d == best_distance && common > best_common))) {
      best = candidate;
      best_distance = d;
      best_common = common;
    }
  }
  return std::string(best);
}

std::string closest(std::string_view word, Keys candidates) {
  return closest(word, std::vector<std::string_view>(candidates.begin(), candidates.end()));
}

bool contains(Keys keys, std::string_view key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); }

bool fits_float(double v) { return std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max()); }

// Removes a leading "make_uv_sphere: " (the shape functions name themselves).
std::string without_function_name(const std::string& message) {
  if (message.rfind("make_", 0) == 0) {
    const std::size_t colon = message.find(": ");
    if (colon != std::string::npos) return message.substr(colon + 2);
  }
  return message;
}

struct Part {
  std::shared_ptr<const Mesh> mesh;
  Material material;
  MaterialMaps maps;
};

struct MaterialEntry {
  Material material;
  MaterialMaps maps;
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& name, const std::string& base_dir, std::optional<Gamma> gamma)
      : name_(name), base_dir_(base_dir), gamma_override_(gamma), doc_(scene_json::parse(text, name, limits())) {}

  SceneFile read() {
    const Node& root = doc_.root();
    if (root.kind != Kind::kObject) fail(root, "a scene file must be a JSON object (got " + describe(root) + ")");
    check_keys(root, kTopKeys, "scene");

    SceneFile out;
    out.options.width = 960;
    out.options.height = 540;
    // The image first (its gamma decides how colour maps are decoded), then materials,
    // so objects may name them wherever the table appears.
    if (const Node* v = doc_.find(root, "image")) read_image(*v, out.options);
    color_maps_ = gamma_override_.value_or(out.options.gamma) == Gamma::kSrgb ? ColorSpace::kSrgb : ColorSpace::kLinear;
    if (const Node* v = doc_.find(root, "materials")) read_materials(*v);
    if (const Node* v = doc_.find(root, "camera")) out.scene.camera = read_camera(*v);
    if (const Node* v = doc_.find(root, "shading")) read_shading(*v, out.options);
    if (const Node* v = doc_.find(root, "ambient")) out.scene.ambient = color3(*v, "ambient");
    if (const Node* v = doc_.find(root, "lights")) read_lights(*v, out.scene);
    if (const Node* v = doc_.find(root, "objects")) read_objects(*v, out.scene);
    if (const Node* v = doc_.find(root, "global_illumination")) {
      out.scene.global_illumination = read_global_illumination(*v);
      const Vec3 a = out.scene.ambient;
      const Node* bounce = doc_.find(*v, "bounce");
      if (out.scene.global_illumination.enabled && out.scene.global_illumination.bounce &&
          (a.x > 0 || a.y > 0 || a.z > 0))
        warn(*bounce, "\"bounce\" computes the indirect light that the scene \"ambient\" (" +
                          short_number(a.x) + ", " + short_number(a.y) + ", " + short_number(a.z) +
                          (doc_.find(root, "ambient") ? "" : ", the default") +
                          ") already stands for: with both, indirect light is counted twice");
    }
    std::stable_sort(warnings_.begin(), warnings_.end(), [](const SceneWarning& a, const SceneWarning& b) {
      return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    out.warnings = std::move(warnings_);
    return out;
  }

 private:
  static scene_json::ParseLimits limits() {
    scene_json::ParseLimits l;
    l.max_bytes = kMaxSceneFileBytes;
    l.max_depth = static_cast<std::size_t>(kMaxSceneNesting);
    return l;
  }

  // ---- warnings (softlight lint) ----

  void warn(const Node& member, const std::string& message) const {
    const scene_json::TextPosition p = doc_.position(member.key_offset);
    warnings_.push_back({p.line, p.column, message});
  }

  // Four significant digits: enough to see why a sum exceeds 1.
  static std::string short_number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", v);
    return buffer;
  }

  // Findings about a material `v` (a member: a named entry of "materials", or an
  // object's "material" or "back_material" written in place), reported at its key.
  void lint_material(const Node& v, const Material& m, bool named) const {
    const std::string what = named ? "material " + quote(doc_.key(v)) : "inline " + std::string(doc_.key(v));
    constexpr const char* kChannels[] = {"red", "green", "blue"};
    std::string over;
    int count = 0;
    const Vec3 d{m.diffuse.x, m.diffuse.y, m.diffuse.z};
    for (int c = 0; c < 3; ++c) {
      const double sum = double(m.ambient[c]) + d[c] + m.specular[c];
      if (!(sum > 1.0 + 1e-6)) continue;  // 0.3 + 0.5 + 0.2 in float is 1 + 1e-8
      over += std::string(count++ > 0 ? ", " : "") + kChannels[c] + " " + short_number(sum);
    }
    if (count > 0)
      warn(v,
           what + " reflects more light than it receives: ambient + diffuse + specular exceeds 1 in " + over);
    if (m.shininess == 0 && (m.specular.x > 0 || m.specular.y > 0 || m.specular.z > 0)) {
      const Node* shininess = doc_.find(v, "shininess");
      warn(shininess ? *shininess : v,
           what +
               " has a specular colour with shininess 0: max(X, 0)^0 = 1 adds the "
               "whole specular colour wherever the light reaches");
    }
  }

  // ---- errors ----

  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
    const scene_json::TextPosition p = doc_.position(offset);
    throw InputError(name_, p.line, p.column, message);
  }
  [[noreturn]] void fail(const Node& value, const std::string& message) const { fail_at(value.offset, message); }
  [[noreturn]] void fail_key(const Node& member, const std::string& message) const {
    fail_at(member.key_offset, message);
  }

  std::string describe(const Node& n) const {
    switch (n.kind) {
      case Kind::kNull: return "null";
      case Kind::kBoolean: return n.boolean ? "true" : "false";
      case Kind::kNumber: return format_number(n.number);
      case Kind::kString: return quote(doc_.string(n));
      case Kind::kArray: return "an array";
      case Kind::kObject: return "an object";
    }
    return "a value";
  }

  [[noreturn]] void type_error(const Node& v, std::string_view what, std::string_view expected) const {
    fail(v, quote(what) + " must be " + std::string(expected) + " (got " + describe(v) + ")");
  }

  // Every key of `object` must be in `allowed`; the message offers the closest one.
  void check_keys(const Node& object, Keys allowed, std::string_view where) const {
    for (std::uint32_t i = 0; i < object.count; ++i) {
      const Node& member = doc_.child(object, i);
      const std::string_view key = doc_.key(member);
      if (contains(allowed, key)) continue;
      fail_key(member, unknown_key_message(key, allowed, where));
    }
  }

  static std::string unknown_key_message(std::string_view key, Keys allowed, std::string_view where) {
    std::string message = "unknown key " + quote(key) + " in " + std::string(where);
    const std::string suggestion = closest(key, allowed);
    if (!suggestion.empty()) return message + "; did you mean " + quote(suggestion) + "?";
    return message + "; expected " + list_quoted(allowed);
  }

  // ---- scalars ----

  const Node& object(const Node& v, std::string_view what) const {
    if (v.kind != Kind::kObject) type_error(v, what, "an object");
    return v;
  }

  bool boolean(const Node& v, std::string_view what) const {
    if (v.kind != Kind::kBoolean) type_error(v, what, "true or false");
    return v.boolean;
  }

  double number(const Node& v, std::string_view what) const {
    if (v.kind != Kind::kNumber) type_error(v, what, "a number");
    return v.number;
  }

  // A number that must also be finite as a float (JSON numbers are finite doubles;
  // 1e39 is not a float).
  float real(const Node& v, std::string_view what) const {
    const double d = number(v, what);
    if (!fits_float(d)) fail(v, quote(what) + " is out of the float range (got " + format_number(d) + ")");
    return static_cast<float>(d);
  }

  float positive(const Node& v, std::string_view what) const {
    const float f = real(v, what);
    if (!(f > 0.0f)) fail(v, quote(what) + " must be positive (got " + describe(v) + ")");
    return f;
  }

  float between(const Node& v, std::string_view what, double lo, double hi) const {
    const float f = real(v, what);
    if (!(f >= lo && f <= hi))
      fail(v, quote(what) + " must be between " + format_number(lo) + " and " + format_number(hi) + " (got " +
                  describe(v) + ")");
    return f;
  }

  int integer(const Node& v, std::string_view what, int lo, int hi) const {
    const double d = number(v, what);
    if (std::floor(d) != d) type_error(v, what, "an integer");
    if (!(d >= lo && d <= hi))
      fail(v, quote(what) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + " (got " +
                  describe(v) + ")");
    return static_cast<int>(d);
  }

  std::string_view string(const Node& v, std::string_view what) const {
    if (v.kind != Kind::kString) type_error(v, what, "a string");
    return doc_.string(v);
  }

  // Index of the string among `options`.
  std::size_t choice(const Node& v, std::string_view what, Keys options) const {
    if (v.kind == Kind::kString) {
      const auto it = std::find(options.begin(), options.end(), doc_.string(v));
      if (it != options.end()) return static_cast<std::size_t>(it - options.begin());
    }
    fail(v, quote(what) + " must be " + list_quoted(options) + " (got " + describe(v) + ")");
  }

  // The value the string names among `options`.
  template <typename Enum>
  Enum choice(const Node& v, std::string_view what, std::span<const NamedValue<Enum>> options) const {
    std::vector<std::string_view> names;
    for (const NamedValue<Enum>& o : options) names.push_back(o.name);
    return options[choice(v, what, names)].value;
  }

  // ---- arrays of numbers ----

  // The elements of an array of `min_size`..`max_size` numbers; `expected` describes
  // the shape for messages ("an array of 3 numbers").
  std::vector<const Node*> numbers(const Node& v, std::string_view what, std::size_t min_size,
                                   std::size_t max_size, std::string_view expected) const {
    if (v.kind != Kind::kArray) type_error(v, what, expected);
    if (v.count < min_size || v.count > max_size)
      fail(v, quote(what) + " must be " + std::string(expected) + " (got an array of " + std::to_string(v.count) +
                  ")");
    std::vector<const Node*> out;
    for (std::uint32_t i = 0; i < v.count; ++i) {
      const Node& e = doc_.child(v, i);
      if (e.kind != Kind::kNumber)
        fail(e, quote(what) + " must be " + std::string(expected) + " (got " + describe(e) + " at index " +
                    std::to_string(i) + ")");
      real(e, what);
      out.push_back(&e);
    }
    return out;
  }

  Vec3 vec3(const Node& v, std::string_view what) const {
    const auto e = numbers(v, what, 3, 3, "an array of 3 numbers");
    return {static_cast<float>(e[0]->number), static_cast<float>(e[1]->number), static_cast<float>(e[2]->number)};
  }

  // A direction: any non-zero length (it is normalized where it is used), but one whose
  // float squared length neither underflows nor overflows, so normalizing works.
  Vec3 direction(const Node& v, std::string_view what) const {
    const Vec3 d = vec3(v, what);
    if (d.x == 0 && d.y == 0 && d.z == 0) fail(v, quote(what) + " must not be zero-length");
    const float len2 = dot(d, d);
    if (!(len2 >= std::numeric_limits<float>::min()) || !std::isfinite(len2))
      fail(v, quote(what) + " is too short or too long to normalize");
    return d;
  }

  void check_component(const Node& e, std::string_view what) const {
    if (!(e.number >= 0)) fail(e, quote(what) + " components must be >= 0 (got " + describe(e) + ")");
  }

  Vec3 color3(const Node& v, std::string_view what) const {
    const auto e = numbers(v, what, 3, 3, "an RGB array of 3 numbers");
    for (const Node* c : e) check_component(*c, what);
    return vec3(v, what);
  }

  // RGB, or RGBA with alpha in 0..1 (1 when absent).
  Vec4 color34(const Node& v, std::string_view what) const {
    const auto e = numbers(v, what, 3, 4, "an RGB or RGBA array of 3 or 4 numbers");
    for (std::size_t i = 0; i < 3; ++i) check_component(*e[i], what);
    Vec4 c{static_cast<float>(e[0]->number), static_cast<float>(e[1]->number), static_cast<float>(e[2]->number),
           1.0f};
    if (e.size() == 4) {
      if (!(e[3]->number >= 0 && e[3]->number <= 1))
        fail(*e[3], quote(what) + " alpha must be between 0 and 1 (got " + describe(*e[3]) + ")");
      c.w = static_cast<float>(e[3]->number);
    }
    return c;
  }

  // ---- image, camera, shading ----

  void read_image(const Node& v, RenderOptions& options) const {
    object(v, "image");
    check_keys(v, kImageKeys, "image");
    if (const Node* n = doc_.find(v, "width")) options.width = integer(*n, "width", 1, kMaxImageSide);
    if (const Node* n = doc_.find(v, "height")) options.height = integer(*n, "height", 1, kMaxImageSide);
    if (const Node* n = doc_.find(v, "background")) options.background = color34(*n, "background");
    if (const Node* n = doc_.find(v, "gamma")) options.gamma = choice(*n, "gamma", value_names<Gamma>());
    if (const Node* n = doc_.find(v, "samples")) {
      options.samples = integer(*n, "samples", 1, 16);
      if (options.samples != 1 && options.samples != 4 && options.samples != 8 && options.samples != 16)
        fail(*n, "\"samples\" must be 1, 4, 8 or 16 (got " + describe(*n) + ")");
    }
    if (const Node* n = doc_.find(v, "sample_pattern"))
      options.sample_pattern = choice(*n, "sample_pattern", value_names<SamplePattern>());
    if (const Node* n = doc_.find(v, "filter")) options.filter = choice(*n, "filter", value_names<ResolveFilter>());
    if (const Node* n = doc_.find(v, "ssao")) read_ssao(*n, options.ssao);
  }

  void read_ssao(const Node& v, SsaoOptions& o) const {
    object(v, "ssao");
    check_keys(v, kSsaoKeys, "ssao");
    // An "ssao" object turns SSAO on unless it says "enabled": false.
    o.enabled = true;
    if (const Node* n = doc_.find(v, "enabled")) o.enabled = boolean(*n, "enabled");
    if (const Node* n = doc_.find(v, "radius")) o.radius = positive(*n, "radius");
    if (const Node* n = doc_.find(v, "samples")) o.samples = integer(*n, "samples", 1, kMaxSsaoSamples);
    if (const Node* n = doc_.find(v, "strength")) o.strength = between(*n, "strength", 0, kMaxSsaoStrength);
    if (const Node* n = doc_.find(v, "blur")) o.blur = boolean(*n, "blur");
  }

  Camera read_camera(const Node& v) const {
    object(v, "camera");
    check_keys(v, kCameraKeys, "camera");
    Camera c;
    if (const Node* n = doc_.find(v, "type")) {
      constexpr std::string_view kTypes[] = {"perspective", "orthographic"};
      c.projection = choice(*n, "type", kTypes) == 0 ? Projection::kPerspective : Projection::kOrthographic;
    }
    const Node* position = doc_.find(v, "position");
    const Node* target = doc_.find(v, "target");
    const Node* up = doc_.find(v, "up");
    if (position) c.position = vec3(*position, "position");
    if (target) c.target = vec3(*target, "target");
    if (up) c.up = vec3(*up, "up");
    if (const Node* n = doc_.find(v, "fov_y")) {
      if (c.projection != Projection::kPerspective) fail_key(*n, "\"fov_y\" applies only to a perspective camera");
      c.fov_y_degrees = real(*n, "fov_y");
      if (!(c.fov_y_degrees > 0.0f && c.fov_y_degrees < 180.0f))
        fail(*n, "\"fov_y\" must be greater than 0 and less than 180 (got " + describe(*n) + ")");
    }
    if (const Node* n = doc_.find(v, "height")) {
      if (c.projection != Projection::kOrthographic)
        fail_key(*n, "\"height\" applies only to an orthographic camera");
      c.height = positive(*n, "height");
    }
    const Node* near_node = doc_.find(v, "near");
    const Node* far_node = doc_.find(v, "far");
    if (near_node) c.near_plane = positive(*near_node, "near");
    if (far_node) c.far_plane = positive(*far_node, "far");
    if (!(c.far_plane > c.near_plane)) {
      if (far_node)
        fail(*far_node, "\"far\" must be greater than \"near\" (got " + format_number(c.far_plane) + ", near " +
                            format_number(c.near_plane) + ")");
      fail(*near_node, "\"near\" must be less than \"far\" (got " + format_number(c.near_plane) + ", far " +
                           format_number(c.far_plane) + ")");
    }

    // In double, so huge but finite coordinates do not overflow the test.
    const double dx = double(c.target.x) - c.position.x, dy = double(c.target.y) - c.position.y,
                 dz = double(c.target.z) - c.position.z;
    const double view_length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const Node& view_node = target ? *target : (position ? *position : v);
    if (!(view_length > 0))
      fail(view_node, "camera \"target\" must differ from \"position\" (both are [" +
                          format_number(c.position.x) + ", " + format_number(c.position.y) + ", " +
                          format_number(c.position.z) + "])");
    if (!std::isfinite(length(c.target - c.position)))
      fail(view_node, "camera \"target\" is too far from \"position\" for float arithmetic");
    const double ux = c.up.x, uy = c.up.y, uz = c.up.z;
    const double up_length = std::sqrt(ux * ux + uy * uy + uz * uz);
    const double cx = dy * uz - dz * uy, cy = dz * ux - dx * uz, cz = dx * uy - dy * ux;
    const double sine = std::sqrt(cx * cx + cy * cy + cz * cz) / (view_length * up_length);
    // sin(angle) below 1e-6: parallel to within float precision; look_at would fail.
    if (!(up_length > 0) || !(sine > 1e-6) || length(cross(c.target - c.position, c.up)) == 0.0f) {
      if (up) fail(*up, "\"up\" must not be zero or parallel to the view direction (from \"position\" to \"target\")");
      fail(view_node, "the view direction is parallel to the default \"up\" [0, 1, 0]; give the camera an \"up\"");
    }
    return c;
  }

  void read_shading(const Node& v, RenderOptions& o) const {
    object(v, "shading");
    check_keys(v, kShadingKeys, "shading");
    if (const Node* n = doc_.find(v, "mode")) o.shading = choice(*n, "mode", value_names<ShadingMode>());
    if (const Node* n = doc_.find(v, "reflection")) o.reflection = choice(*n, "reflection", value_names<Reflection>());
    if (const Node* n = doc_.find(v, "viewer")) o.viewer = choice(*n, "viewer", value_names<Viewer>());
    if (const Node* n = doc_.find(v, "two_sided")) o.two_sided = boolean(*n, "two_sided");
    if (const Node* n = doc_.find(v, "separate_specular")) o.separate_specular = boolean(*n, "separate_specular");
    if (const Node* n = doc_.find(v, "cull")) {
      constexpr std::string_view k[] = {"none", "back", "front"};
      constexpr CullMode m[] = {CullMode::kNone, CullMode::kBack, CullMode::kFront};
      o.cull = m[choice(*n, "cull", k)];
    }
    if (const Node* n = doc_.find(v, "flat_point")) {
      constexpr std::string_view k[] = {"centroid", "provoking"};
      o.flat_point = choice(*n, "flat_point", k) == 0 ? FlatPoint::kCentroid : FlatPoint::kProvokingVertex;
    }
    if (const Node* n = doc_.find(v, "energy_conserving"))
      o.energy_conserving = boolean(*n, "energy_conserving");
  }

  GlobalIllumination read_global_illumination(const Node& v) const {
    object(v, "global_illumination");
    check_keys(v, kGlobalIlluminationKeys, "global_illumination");
    GlobalIllumination gi;
    gi.enabled = true;
    if (const Node* n = doc_.find(v, "enabled")) gi.enabled = boolean(*n, "enabled");
    if (const Node* n = doc_.find(v, "vpl_count")) gi.vpl_count = integer(*n, "vpl_count", 1, kMaxVplCount);
    if (const Node* n = doc_.find(v, "clamp")) {
      gi.clamp = positive(*n, "clamp");
      if (!std::isfinite(gi.clamp * gi.clamp)) fail(*n, "\"clamp\" is too large (got " + describe(*n) + ")");
    }
    if (const Node* n = doc_.find(v, "bounce")) gi.bounce = boolean(*n, "bounce");
    if (const Node* n = doc_.find(v, "seed")) gi.seed = seed(*n);
    return gi;
  }

  std::uint32_t seed(const Node& v) const {
    return static_cast<std::uint32_t>(integer(v, "seed", 0, std::numeric_limits<int>::max()));
  }

  // ---- lights ----

  void read_lights(const Node& v, Scene& scene) const {
    if (v.kind != Kind::kArray) type_error(v, "lights", "an array");
    if (v.count > kMaxSceneLights)
      fail(doc_.child(v, kMaxSceneLights), "more than " + std::to_string(kMaxSceneLights) + " lights");
    for (std::uint32_t i = 0; i < v.count; ++i) scene.lights.push_back(read_light(doc_.child(v, i)));
  }

  // A light with its "shadow": true, false, or an object of settings (enabled unless
  // it says otherwise).
  Light read_light(const Node& v) const {
    Light light = read_light_itself(v);
    if (const Node* n = doc_.find(v, "shadow")) {
      Shadow shadow;
      if (n->kind == Kind::kObject) {
        check_keys(*n, kShadowKeys, "shadow");
        shadow.enabled = true;
        if (const Node* e = doc_.find(*n, "enabled")) shadow.enabled = boolean(*e, "enabled");
        if (const Node* e = doc_.find(*n, "resolution"))
          shadow.resolution = integer(*e, "resolution", kMinShadowResolution, kMaxShadowResolution);
        if (const Node* e = doc_.find(*n, "bias")) shadow.bias = between(*e, "bias", 0, 1e6);
        if (const Node* e = doc_.find(*n, "slope_bias")) shadow.slope_bias = between(*e, "slope_bias", 0, 1e6);
        if (const Node* e = doc_.find(*n, "normal_offset"))
          shadow.normal_offset = between(*e, "normal_offset", 0, 1e6);
        if (const Node* e = doc_.find(*n, "pcf")) {
          shadow.pcf = integer(*e, "pcf", 1, 7);
          if (shadow.pcf % 2 == 0) fail(*e, "\"pcf\" must be 1, 3, 5 or 7 (got " + describe(*e) + ")");
        }
      } else if (n->kind == Kind::kBoolean) {
        shadow.enabled = boolean(*n, "shadow");
      } else {
        type_error(*n, "shadow", "true, false or a shadow object");
      }
      std::visit([&](auto& l) { l.shadow = shadow; }, light);
    }
    return light;
  }

  Light read_light_itself(const Node& v) const {
    if (v.kind != Kind::kObject) fail(v, "each of \"lights\" must be an object (got " + describe(v) + ")");
    constexpr std::string_view kTypes[] = {"directional", "point", "spot", "area"};
    const Node* type = doc_.find(v, "type");
    if (!type) fail(v, "light has no \"type\" (" + list_quoted(kTypes) + ")");
    const std::size_t t = choice(*type, "type", kTypes);
    const Keys allowed = t == 0   ? Keys(kDirectionalKeys)
                         : t == 1 ? Keys(kPointKeys)
                         : t == 2 ? Keys(kSpotKeys)
                                  : Keys(kAreaKeys);
    for (std::uint32_t i = 0; i < v.count; ++i) {
      const Node& member = doc_.child(v, i);
      const std::string_view key = doc_.key(member);
      if (contains(allowed, key)) continue;
      if (contains(kAllLightKeys, key))
        fail_key(member, quote(key) + " does not apply to a " + std::string(kTypes[t]) + " light");
      fail_key(member, unknown_key_message(key, allowed, "light"));
    }

    LightColors colors;
    if (const Node* n = doc_.find(v, "ambient")) colors.ambient = color3(*n, "ambient");
    if (const Node* n = doc_.find(v, "diffuse")) colors.diffuse = color3(*n, "diffuse");
    if (const Node* n = doc_.find(v, "specular")) colors.specular = color3(*n, "specular");
    auto required = [&](std::string_view key) -> const Node& {
      const Node* n = doc_.find(v, key);
      if (!n) fail(v, "a " + std::string(kTypes[t]) + " light needs " + quote(key));
      return *n;
    };

    if (t == 0) {
      DirectionalLight l;
      l.direction = direction(required("direction"), "direction");
      l.color = colors;
      return l;
    }
    Attenuation attenuation;
    if (const Node* n = doc_.find(v, "attenuation")) attenuation = read_attenuation(*n);
    if (t == 3) return read_area_light(v, colors, attenuation);
    if (t == 1) {
      PointLight l;
      l.position = vec3(required("position"), "position");
      l.color = colors;
      l.attenuation = attenuation;
      return l;
    }
    SpotLight l;
    l.position = vec3(required("position"), "position");
    l.direction = direction(required("direction"), "direction");
    if (const Node* n = doc_.find(v, "cutoff")) {
      l.cutoff_degrees = real(*n, "cutoff");
      if (!((l.cutoff_degrees >= 0.0f && l.cutoff_degrees <= 90.0f) || l.cutoff_degrees == 180.0f))
        fail(*n, "\"cutoff\" must be between 0 and 90, or 180 (got " + describe(*n) + ")");
    }
    if (const Node* n = doc_.find(v, "exponent")) l.exponent = between(*n, "exponent", 0, 128);
    l.color = colors;
    l.attenuation = attenuation;
    return l;
  }

  AreaLight read_area_light(const Node& v, const LightColors& colors, const Attenuation& attenuation) const {
    AreaLight l;
    constexpr std::string_view kShapes[] = {"rectangle", "disc"};
    if (const Node* n = doc_.find(v, "shape"))
      l.shape = choice(*n, "shape", kShapes) == 0 ? AreaShape::kRectangle : AreaShape::kDisc;
    const bool disc = l.shape == AreaShape::kDisc;
    // The keys of the other shape would be silently unused.
    constexpr std::string_view kRectangleOnly[] = {"half_u", "half_v"}, kDiscOnly[] = {"normal", "radius"};
    for (std::string_view key : disc ? Keys(kRectangleOnly) : Keys(kDiscOnly))
      if (const Node* n = doc_.find(v, key))
        fail_key(*n, quote(key) + " does not apply to a " + std::string(disc ? "disc" : "rectangle") +
                         " area light");
    auto required = [&](std::string_view key) -> const Node& {
      const Node* n = doc_.find(v, key);
      if (!n) fail(v, "a " + std::string(disc ? "disc" : "rectangle") + " area light needs " + quote(key));
      return *n;
    };
    l.center = vec3(required("position"), "position");
    if (disc) {
      l.normal = direction(required("normal"), "normal");
      l.radius = positive(required("radius"), "radius");
    } else {
      const Node& u = required("half_u");
      const Node& w = required("half_v");
      l.half_u = vec3(u, "half_u");
      l.half_v = vec3(w, "half_v");
      const Vec3 n = cross(l.half_u, l.half_v);
      const float scale = length(l.half_u) * length(l.half_v);
      if (!(scale > 0) || !(length(n) > 1e-6f * scale) || !std::isfinite(length(n)))
        fail(w, "\"half_u\" and \"half_v\" must be non-zero and not parallel");
    }
    const auto samples = pair_param(
        v, "samples", 8, "an integer or an array [u, v] of 2 integers",
        [&](const Node& e, std::string_view k) { return integer(e, k, 1, kMaxAreaLightSamplesPerSide); });
    l.samples_u = samples.first;
    l.samples_v = samples.second;
    if (const Node* n = doc_.find(v, "seed")) l.seed = seed(*n);
    l.color = colors;
    l.attenuation = attenuation;
    return l;
  }

  // [k0, k1, k2], "none", {"linear": range} or {"inverse_square": range}.
  Attenuation read_attenuation(const Node& v) const {
    constexpr std::string_view kForms[] = {"[k0, k1, k2]", "\"none\"", "{\"linear\": range}",
                                           "{\"inverse_square\": range}"};
    if (v.kind == Kind::kString) {
      if (doc_.string(v) == "none") return Attenuation::none();
      fail(v, "\"attenuation\" must be " + join(kForms) + " (got " + describe(v) + ")");
    }
    if (v.kind == Kind::kObject) {
      check_keys(v, kAttenuationKeys, "attenuation");
      if (v.count != 1) fail(v, "\"attenuation\" needs exactly one of \"linear\" or \"inverse_square\"");
      const Node& member = doc_.child(v, 0);
      const bool linear = doc_.key(member) == "linear";
      const std::string_view what = linear ? "linear" : "inverse_square";
      const float range = positive(member, what);
      const Attenuation a = linear ? Attenuation::linear_falloff(range) : Attenuation::inverse_square(range);
      // 1 / range or 1 / range^2 must be a float too.
      if (!std::isfinite(a.linear) || !std::isfinite(a.quadratic))
        fail(member, quote(what) + " range is too small (got " + describe(member) + ")");
      return a;
    }
    if (v.kind != Kind::kArray) fail(v, "\"attenuation\" must be " + join(kForms) + " (got " + describe(v) + ")");
    const auto e = numbers(v, "attenuation", 3, 3, "an array of 3 numbers [k0, k1, k2]");
    for (const Node* k : e)
      if (!(k->number >= 0)) fail(*k, "\"attenuation\" coefficients must be >= 0 (got " + describe(*k) + ")");
    const Attenuation a{static_cast<float>(e[0]->number), static_cast<float>(e[1]->number),
                        static_cast<float>(e[2]->number)};
    if (a.constant == 0 && a.linear == 0 && a.quadratic == 0) fail(v, "\"attenuation\" must not be all zero");
    return a;
  }

  static std::string join(Keys items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
      out += items[i];
    }
    return out;
  }

  // ---- materials ----

  void read_materials(const Node& v) {
    object(v, "materials");
    for (std::uint32_t i = 0; i < v.count; ++i) {
      const Node& member = doc_.child(v, i);
      const std::string_view name = doc_.key(member);
      if (name.empty()) fail_key(member, "a material name must not be empty");
      if (member.kind != Kind::kObject) type_error(member, name, "a material object");
      materials_.emplace(std::string(name), read_material(member, true));
      material_names_.push_back(name);
    }
  }

  MaterialEntry read_material(const Node& v, bool named) {
    check_keys(v, kMaterialKeys, "material");
    MaterialEntry e;
    Material& m = e.material;
    if (const Node* n = doc_.find(v, "ambient")) m.ambient = color3(*n, "ambient");
    if (const Node* n = doc_.find(v, "diffuse")) m.diffuse = color34(*n, "diffuse");
    if (const Node* n = doc_.find(v, "specular")) m.specular = color3(*n, "specular");
    if (const Node* n = doc_.find(v, "emission")) m.emission = color3(*n, "emission");
    if (const Node* n = doc_.find(v, "shininess")) m.shininess = between(*n, "shininess", 0, 128);
    SamplerState sampler = TextureMap{}.sampler;
    if (const Node* n = doc_.find(v, "texture_filter")) {
      constexpr std::string_view k[] = {"nearest", "linear", "trilinear"};
      constexpr TextureFilter min[] = {TextureFilter::kNearest, TextureFilter::kLinear,
                                       TextureFilter::kLinearMipmapLinear};
      const std::size_t c = choice(*n, "texture_filter", k);
      sampler.min_filter = min[c];
      sampler.mag_filter = c == 0 ? TextureFilter::kNearest : TextureFilter::kLinear;
    }
    if (const Node* n = doc_.find(v, "texture_wrap")) {
      constexpr std::string_view k[] = {"repeat", "clamp", "mirror"};
      constexpr TextureWrap w[] = {TextureWrap::kRepeat, TextureWrap::kClampToEdge, TextureWrap::kMirroredRepeat};
      sampler.wrap_s = sampler.wrap_t = w[choice(*n, "texture_wrap", k)];
    }
    auto map = [&](std::string_view key, ColorSpace space, TextureMap& out) {
      const Node* n = doc_.find(v, key);
      if (!n) return;
      out.texture = texture(*n, key, space);
      out.sampler = sampler;
    };
    map("diffuse_map", color_maps_, e.maps.diffuse);
    map("specular_map", color_maps_, e.maps.specular);
    map("emission_map", color_maps_, e.maps.emission);
    map("alpha_map", ColorSpace::kLinear, e.maps.alpha);
    map("normal_map", ColorSpace::kLinear, e.maps.normal);
    map("bump_map", ColorSpace::kLinear, e.maps.bump);
    if (const Node* n = doc_.find(v, "bump_scale"))
      e.maps.bump_scale = between(*n, "bump_scale", -kMaxBumpScale, kMaxBumpScale);
    lint_material(v, m, named);
    return e;
  }

  // A texture file named by `v`, relative to the scene's folder; loaded through the
  // scene's one cache, so each file is loaded once per colour space (MTL maps of the
  // scene's meshes included) and the sum of their sizes is budgeted.
  std::shared_ptr<const Texture> texture(const Node& v, std::string_view key, ColorSpace space) {
    const std::string_view path = string(v, key);
    if (path.empty()) fail(v, quote(key) + " must not be empty");
    std::filesystem::path resolved(path);
    if (resolved.is_relative() && !base_dir_.empty()) resolved = std::filesystem::path(base_dir_) / resolved;
    try {
      return textures_.load(resolved.string(), space);
    } catch (const Error& e) {
      fail(v, "cannot load texture " + quote(path) + ": " + e.what());
    }
  }

  // A name from "materials" or an inline material object.
  MaterialEntry material_ref(const Node& v, std::string_view what) {
    if (v.kind == Kind::kObject) return read_material(v, false);
    if (v.kind != Kind::kString) type_error(v, what, "a material name or a material object");
    const std::string name(doc_.string(v));
    const auto it = materials_.find(name);
    if (it != materials_.end()) return it->second;
    std::string message = "unknown material " + quote(name);
    if (materials_.empty()) {
      message += " (the scene has no \"materials\")";
    } else {
      const std::string suggestion = closest(name, material_names_);
      if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    }
    fail(v, message);
  }

  // An object's "back_material": a Material only, since an object's texture maps
  // (MaterialMaps) apply to both sides. Map keys written in place are refused at the
  // key, before any file is loaded; a named material with maps at the name.
  MaterialEntry back_material_ref(const Node& v) {
    constexpr std::string_view kBothSides = "texture maps apply to both sides; give them in \"material\"";
    if (v.kind == Kind::kObject) {
      for (std::uint32_t i = 0; i < v.count; ++i) {
        const Node& member = doc_.child(v, i);
        const std::string_view key = doc_.key(member);
        if (contains(kTextureKeys, key))
          fail_key(member, quote(key) + " in \"back_material\": " + std::string(kBothSides));
      }
    }
    MaterialEntry e = material_ref(v, "back_material");
    if (e.maps.any())
      fail(v, "\"back_material\" " + quote(doc_.string(v)) + " has texture maps: " + std::string(kBothSides));
    return e;
  }

  // ---- objects ----

  void read_objects(const Node& v, Scene& scene) {
    if (v.kind != Kind::kArray) type_error(v, "objects", "an array");
    if (v.count > kMaxSceneObjects)
      fail(doc_.child(v, kMaxSceneObjects), "more than " + std::to_string(kMaxSceneObjects) + " objects");
    scene.objects.reserve(v.count);
    for (std::uint32_t i = 0; i < v.count; ++i) read_object(doc_.child(v, i), scene);
  }

  void read_object(const Node& v, Scene& scene) {
    if (v.kind != Kind::kObject) fail(v, "each of \"objects\" must be an object (got " + describe(v) + ")");
    check_keys(v, kObjectKeys, "object");
    const Node* shape = nullptr;
    for (std::uint32_t i = 0; i < v.count; ++i) {
      const Node& member = doc_.child(v, i);
      if (!contains(kShapeKeys, doc_.key(member))) continue;
      if (shape)
        fail_key(member, "an object has exactly one shape (got " + quote(doc_.key(*shape)) + " and " +
                             quote(doc_.key(member)) + ")");
      shape = &member;
    }
    if (!shape) fail(v, "object has no shape; give one of " + list_quoted(kShapeKeys));

    std::string normals;  // "" keeps the normals the shape or file comes with
    if (const Node* n = doc_.find(v, "normals")) {
      constexpr std::string_view k[] = {"flat", "smooth"};
      normals = k[choice(*n, "normals", k)];
    }
    std::optional<MaterialEntry> material, back_material;
    if (const Node* n = doc_.find(v, "material")) material = material_ref(*n, "material");
    if (const Node* n = doc_.find(v, "back_material")) back_material = back_material_ref(*n);
    Mat4 world_from_model = Mat4::identity();
    if (const Node* n = doc_.find(v, "transform")) world_from_model = read_transform(*n);

    std::vector<Part> parts;
    if (doc_.key(*shape) == "mesh") {
      parts = load_mesh(*shape, normals);
    } else {
      parts.push_back({make_shape(*shape, normals), Material{}, MaterialMaps{}});
    }
    if (scene.objects.size() + parts.size() > kMaxSceneDraws)
      fail(v, "the scene would have more than " + std::to_string(kMaxSceneDraws) +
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

  static void apply_normals(Mesh& mesh, const std::string& normals) {
    if (normals == "flat") generate_flat_normals(mesh);
    if (normals == "smooth") generate_smooth_normals(mesh);
  }

  std::vector<Part> load_mesh(const Node& v, const std::string& normals) {
    const std::string_view path = string(v, "mesh");
    if (path.empty()) fail(v, "\"mesh\" must not be empty");
    std::filesystem::path resolved(path);
    if (resolved.is_relative() && !base_dir_.empty()) resolved = std::filesystem::path(base_dir_) / resolved;
    const std::string key = "mesh\n" + resolved.string() + "\n" + normals;
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second;

    Model model;
    try {
      model = load_model(resolved.string());
    } catch (const InputError& e) {
      std::string where = e.file().empty() ? resolved.string() : e.file();
      if (e.line() > 0) where += ":" + std::to_string(e.line());
      if (e.line() > 0 && e.column() > 0) where += ":" + std::to_string(e.column());
      fail(v, "cannot load mesh " + quote(path) + ": " + where + ": " + e.what());
    } catch (const Error& e) {
      fail(v, "cannot load mesh " + quote(path) + ": " + e.what());
    }
    if (model.parts.empty()) fail(v, "mesh " + quote(path) + " has no triangles");
    std::vector<Part> parts;
    for (MeshPart& p : model.parts) {
      apply_normals(p.mesh, normals);
      MaterialMaps maps;
      try {
        maps = load_part_maps(p, color_maps_, &textures_);
      } catch (const InputError& e) {
        fail(v, "cannot load a texture of mesh " + quote(path) + ": " + (e.file().empty() ? "" : e.file() + ": ") +
                    e.what());
      }
      parts.push_back({std::make_shared<const Mesh>(std::move(p.mesh)), p.material, std::move(maps)});
    }
    cache_.emplace(key, parts);
    return parts;
  }

  // The value of `key` in `params` read by `read`, or `fallback` when absent.
  template <typename T, typename F>
  T param(const Node& params, std::string_view key, T fallback, F read) const {
    const Node* n = doc_.find(params, key);
    return n ? read(*n, key) : fallback;
  }

  float size_param(const Node& params, std::string_view key, float fallback) const {
    return param(params, key, fallback, [&](const Node& n, std::string_view k) { return positive(n, k); });
  }

  int count_param(const Node& params, std::string_view key, int fallback, int minimum) const {
    return param(params, key, fallback,
                 [&](const Node& n, std::string_view k) { return integer(n, k, minimum, kMaxShapeCount); });
  }

  // A number, or an [x, z] pair of numbers, each read by `read`.
  template <typename T, typename F>
  std::pair<T, T> pair_param(const Node& params, std::string_view key, T fallback, std::string_view expected,
                             F read) const {
    const Node* n = doc_.find(params, key);
    if (!n) return {fallback, fallback};
    if (n->kind == Kind::kNumber) {
      const T a = read(*n, key);
      return {a, a};
    }
    if (n->kind != Kind::kArray || n->count != 2) type_error(*n, key, expected);
    for (std::uint32_t i = 0; i < 2; ++i) {
      const Node& e = doc_.child(*n, i);
      if (e.kind != Kind::kNumber)
        fail(e, quote(key) + " must be " + std::string(expected) + " (got " + describe(e) + " at index " +
                    std::to_string(i) + ")");
    }
    return {read(doc_.child(*n, 0), key), read(doc_.child(*n, 1), key)};
  }

  // Procedural shapes. Defaults make each fill the cube [-1, 1]^3 (the plane its
  // y = 0 square). Ranges are checked here, at each value; what remains for make_*
  // (its vertex budget) is reported at the shape. Identical shapes share one mesh, so
  // a scene of many equal spheres builds one.
  std::shared_ptr<const Mesh> make_shape(const Node& v, const std::string& normals) {
    const std::string_view kind = doc_.key(v);
    object(v, kind);
    std::string key(kind);  // the shape and its arguments, for the cache
    std::function<Mesh()> make;
    // Upper bounds of the shape's vertices and triangles, for the memory check below.
    std::uint64_t vertices = 0, triangles = 0;
    auto grid = [&](std::uint64_t a, std::uint64_t b) {
      vertices = (a + 1) * (b + 1) + 2 * (a + 1);
      triangles = 2 * a * b + 2 * a;
    };
    if (kind == "sphere") {
      check_keys(v, kSphereKeys, "sphere");
      const float radius = size_param(v, "radius", 1.0f);
      const int segments = count_param(v, "segments", 32, 3);
      const int rings = count_param(v, "rings", std::max(2, segments / 2), 2);
      key += " " + format_number(radius) + " " + std::to_string(segments) + " " + std::to_string(rings);
      make = [=] { return make_uv_sphere(radius, segments, rings); };
      grid(segments, rings);
    } else if (kind == "plane") {
      check_keys(v, kPlaneKeys, "plane");
      const auto size = pair_param(v, "size", 2.0f, "a number or an array [x, z] of 2 numbers",
                                   [&](const Node& n, std::string_view k) { return positive(n, k); });
      const auto div =
          pair_param(v, "divisions", 1, "an integer or an array [x, z] of 2 integers",
                     [&](const Node& n, std::string_view k) { return integer(n, k, 1, kMaxShapeCount); });
      key += " " + format_number(size.first) + " " + format_number(size.second) + " " + std::to_string(div.first) +
             " " + std::to_string(div.second);
      make = [=] { return make_plane(size.first, size.second, div.first, div.second); };
      grid(div.first, div.second);
    } else if (kind == "cube") {
      check_keys(v, kCubeKeys, "cube");
      const float size = size_param(v, "size", 2.0f);
      key += " " + format_number(size);
      make = [=] { return make_cube(size); };
    } else if (kind == "cylinder" || kind == "cone") {
      check_keys(v, kCylinderKeys, kind);
      const float radius = size_param(v, "radius", 1.0f);
      const float height = size_param(v, "height", 2.0f);
      const int segments = count_param(v, "segments", 32, 3);
      key += " " + format_number(radius) + " " + format_number(height) + " " + std::to_string(segments);
      if (kind == "cylinder")
        make = [=] { return make_cylinder(radius, height, segments); };
      else
        make = [=] { return make_cone(radius, height, segments); };
      grid(segments, 4);
    } else {
      check_keys(v, kTorusKeys, "torus");
      const float major = size_param(v, "major_radius", 0.75f);
      const float minor = size_param(v, "minor_radius", 0.25f);
      const int major_segments = count_param(v, "major_segments", 32, 3);
      const int minor_segments = count_param(v, "minor_segments", 16, 3);
      key += " " + format_number(major) + " " + format_number(minor) + " " + std::to_string(major_segments) + " " +
             std::to_string(minor_segments);
      make = [=] { return make_torus(major, minor, major_segments, minor_segments); };
      grid(major_segments, minor_segments);
    }
    key += "\n" + normals;
    if (const auto it = cache_.find(key); it != cache_.end()) return it->second.front().mesh;
    // Each shape is within its own vertex limit, but a short file can list many large
    // ones: before building one, the shapes so far must fit in memory together with
    // what rendering them will take, or the file is refused here, at this shape,
    // instead of exhausting the machine while it is read.
    // (A shape over its own limit is left to make_*, which reports that limit.)
    if (vertices <= static_cast<std::uint64_t>(kMaxShapeCount)) {
      shape_vertices_ += vertices;
      shape_triangles_ += triangles;
      constexpr std::uint64_t kMeshBytesPerVertex = sizeof(Vec3) * 2 + sizeof(Vec2), kMeshBytesPerTriangle = 12;
      try {
        check_memory_available(shape_vertices_ * kMeshBytesPerVertex + shape_triangles_ * kMeshBytesPerTriangle +
                                   render_memory_bytes(0, 0, 0, shape_triangles_, shape_vertices_),
                               "building the scene's shapes");
      } catch (const LimitError& e) {
        fail(v, quote(kind) + ": " + e.what());
      }
    }
    Mesh mesh;
    try {
      mesh = make();
    } catch (const InputError& e) {
      fail(v, quote(kind) + ": " + without_function_name(e.what()));
    }
    apply_normals(mesh, normals);
    auto shared = std::make_shared<const Mesh>(std::move(mesh));
    cache_.emplace(key, std::vector<Part>{{shared, Material{}, MaterialMaps{}}});
    return shared;
  }

  // {"translate", "rotate", "scale"} as T * R * S, or {"matrix": 16 numbers, row-major}.
  Mat4 read_transform(const Node& v) const {
    object(v, "transform");
    check_keys(v, kTransformKeys, "transform");
    const Node* matrix = doc_.find(v, "matrix");
    if (matrix && v.count > 1) {
      // Report whichever of the conflicting keys comes second in the text.
      const Node& other = doc_.child(v, &doc_.child(v, 0) == matrix ? 1 : 0);
      const Node& later = other.key_offset > matrix->key_offset ? other : *matrix;
      fail_key(later, "\"matrix\" cannot be combined with \"translate\", \"rotate\" or \"scale\"");
    }
    if (matrix) {
      const auto e = numbers(*matrix, "matrix", 16, 16, "an array of 16 numbers (row-major)");
      float values[16];
      for (int i = 0; i < 16; ++i) values[i] = static_cast<float>(e[i]->number);
      const Mat4 m = Mat4::from_row_major(values);
      if (!invertible(m)) fail(*matrix, "\"matrix\" is singular");
      return m;
    }
    Vec3 t{0, 0, 0}, s{1, 1, 1};
    Mat4 r = Mat4::identity();
    if (const Node* n = doc_.find(v, "translate")) t = vec3(*n, "translate");
    if (const Node* n = doc_.find(v, "rotate")) {
      const auto e = numbers(*n, "rotate", 4, 4, "an array [x, y, z, degrees] of 4 numbers");
      const Vec3 axis{static_cast<float>(e[0]->number), static_cast<float>(e[1]->number),
                      static_cast<float>(e[2]->number)};
      const float len2 = dot(axis, axis);
      if (!(len2 >= std::numeric_limits<float>::min()) || !std::isfinite(len2))
        fail(*n, "\"rotate\" axis must not be zero-length");
      r = rotate(static_cast<float>(e[3]->number), axis);
    }
    if (const Node* n = doc_.find(v, "scale")) {
      if (n->kind == Kind::kNumber) {
        const float k = real(*n, "scale");
        if (k == 0.0f) fail(*n, "\"scale\" must not be zero");
        s = {k, k, k};
      } else {
        const auto e = numbers(*n, "scale", 3, 3, "a number or an array of 3 numbers");
        for (int i = 0; i < 3; ++i) {
          if (e[i]->number == 0.0) fail(*e[i], "\"scale\" components must not be zero");
          s[i] = static_cast<float>(e[i]->number);
        }
      }
    }
    const Mat4 m = translate(t) * r * scale(s);
    if (!invertible(m)) fail(v, "\"transform\" is singular or too large");
    return m;
  }

  // Finite, invertible as a whole, and with an upper 3x3 (which transforms normals)
  // that is not nearly flat: |det| relative to the product of its column lengths (1 for
  // a rotation, 0 for a projection onto a plane; Hadamard's inequality bounds it by 1)
  // must exceed float precision.
  static bool invertible(const Mat4& m) {
    for (const auto& column : m.m)
      for (float x : column)
        if (!std::isfinite(x)) return false;
    Mat4 inverse;
    if (!invert(m, inverse)) return false;
    for (const auto& column : inverse.m)
      for (float x : column)
        if (!std::isfinite(x)) return false;
    double c[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c[i][k] = m.m[i][k];
    const double det = c[0][0] * (c[1][1] * c[2][2] - c[2][1] * c[1][2]) -
                       c[1][0] * (c[0][1] * c[2][2] - c[2][1] * c[0][2]) +
                       c[2][0] * (c[0][1] * c[1][2] - c[1][1] * c[0][2]);
    double lengths = 1;
    for (const auto& column : c)
      lengths *= std::sqrt(column[0] * column[0] + column[1] * column[1] + column[2] * column[2]);
    return lengths > 0 && std::abs(det) > 1e-7 * lengths;
  }

  std::string name_;
  std::string base_dir_;
  std::optional<Gamma> gamma_override_;
  ColorSpace color_maps_ = ColorSpace::kLinear;
  TextureCache textures_;  // every texture of the scene, shared and budgeted
  Document doc_;
  std::unordered_map<std::string, MaterialEntry> materials_;
  std::vector<std::string_view> material_names_;  // in file order, for suggestions
  std::map<std::string, std::vector<Part>> cache_;
  std::uint64_t shape_vertices_ = 0, shape_triangles_ = 0;  // of the distinct shapes built so far
  mutable std::vector<SceneWarning> warnings_;
};

}  // namespace

SceneFile parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                      std::optional<Gamma> gamma) {
  if (text.size() > kMaxSceneFileBytes)
    throw InputError(name, 0, 0, "scene file is larger than 64 MiB (" + std::to_string(text.size()) + " bytes)");
  return Reader(text, name, base_dir, gamma).read();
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
