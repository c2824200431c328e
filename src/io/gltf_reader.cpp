// glTF 2.0: .gltf (JSON with external or data: URI buffers) and .glb (binary container).
// Our own reader over nlohmann::json rather than Assimp: checking accessor offsets and
// counts against buffer sizes is most of a glTF reader, and Assimp's glTF2 importer
// overflows its buffers while parsing, before its output could be checked
// (docs/mesh-formats.md).
//
// Read: the default scene's node tree (matrix or TRS transforms applied to positions
// and normals), triangle primitives (modes 4, 5, 6; points and lines are skipped) with
// POSITION, NORMAL, TEXCOORD_0, COLOR_0 and optional indices, and metallic-roughness
// materials converted to Phong. Refused: sparse accessors, accessors without a
// bufferView (all zeros) and any extension listed in extensionsRequired (Draco, mesh
// quantization, ...). Errors name the JSON path
// ("accessors[2].count"); JSON syntax errors in a .gltf give the line and column.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace {

using json = nlohmann::json;

// Deeper JSON is refused before parsing: no glTF needs more than ~8 levels, and
// nlohmann's recursive copy and comparison could otherwise exhaust the stack.
constexpr int kMaxJsonDepth = 64;
// JSON integers above 2^53 cannot all be told apart in a double, and glTF forbids them.
constexpr std::uint64_t kMaxJsonInteger = std::uint64_t{1} << 53;

constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
              kUnsignedInt = 5125, kFloat = 5126;

// The metallic-roughness to Phong conversion (docs/mesh-formats.md).
constexpr float kDielectricSpecular = 0.04f;  // F0 of common dielectrics
constexpr float kMetalDiffuseFloor = 0.1f;    // keeps metals from rendering black without IBL

[[noreturn]] void fail_at(const std::string& path, const std::string& where, const std::string& message) {
  fail(path, 0, 0, "glTF " + where + ": " + message);
}

std::uint32_t load_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

// Line and column (1-based) of byte `offset` in `text`.
std::pair<int, int> line_column(std::string_view text, std::size_t offset) {
  int line = 1;
  std::size_t line_start = 0;
  offset = std::min(offset, text.size());
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, static_cast<int>(offset - line_start) + 1};
}

// Reports JSON positions: as the error's line and column for a .gltf, in the message
// for a .glb (whose lines are those of the embedded JSON chunk).
[[noreturn]] void fail_json(const std::string& path, bool binary, std::string_view text, std::size_t offset,
                            const std::string& message) {
  const auto [line, column] = line_column(text, offset);
  if (binary) {
    fail(path, 0, 0,
         "GLB JSON chunk, line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + message);
  }
  fail(path, line, column, message);
}

void check_nesting(const std::string& path, bool binary, std::string_view text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        fail_json(path, binary, text, i,
                  "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

json parse_json(const std::string& path, bool binary, std::string_view text) {
  check_nesting(path, binary, text);
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // what() is "[json.exception.parse_error.101] parse error at line L, column C: ...";
    // the position is reported through the error, so keep only the description.
    std::string message = e.what();
    const std::size_t column = message.find("column ");
    const std::size_t colon = column == std::string::npos ? column : message.find(": ", column);
    if (colon != std::string::npos) message = message.substr(colon + 2);
    fail_json(path, binary, text, e.byte == 0 ? 0 : e.byte - 1, "invalid JSON: " + message);
  } catch (const json::exception& e) {
    fail(path, 0, 0, std::string("invalid JSON: ") + e.what());
  }
}

// ---- JSON access with paths for messages --------------------------------------------

class Reader {
 public:
  Reader(const std::string& path, const MeshLimits& limits, const json& root, std::optional<std::string_view> bin)
      : path_(path), limits_(limits), root_(root), bin_(bin) {}

  std::vector<MeshPart> read();

 private:
  struct View {
    std::string_view bytes;
    std::uint64_t stride = 0;  // 0: tightly packed
  };
  struct Accessor {
    std::string where;
    int component_type = 0;
    std::size_t components = 0;
    std::size_t count = 0;
    bool normalized = false;
    std::string_view bytes;  // the accessor's bufferView
    std::size_t offset = 0, stride = 0, component_size = 0;
  };

  [[noreturn]] void error(const std::string& where, const std::string& message) const {
    fail_at(path_, where, message);
  }

  const json* member(const json& object, const char* key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const json& object_at(const json& v, const std::string& where) const {
    if (!v.is_object()) error(where, "expected an object");
    return v;
  }

  // The top-level array `key`, or an empty array when the file has none.
  const json& top_array(const char* key) const {
    static const json kEmpty = json::array();
    const json* v = member(root_, key);
    if (v == nullptr) return kEmpty;
    if (!v->is_array()) error(key, "expected an array");
    return *v;
  }

  std::uint64_t to_uint(const json& v, const std::string& where) const {
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u <= kMaxJsonInteger) return u;
    } else if (v.is_number_integer()) {
      const auto i = v.get<std::int64_t>();
      if (i < 0) error(where, "must not be negative");
      if (static_cast<std::uint64_t>(i) <= kMaxJsonInteger) return static_cast<std::uint64_t>(i);
    } else if (v.is_number_float()) {
      const double d = v.get<double>();
      if (d >= 0 && d <= static_cast<double>(kMaxJsonInteger) && std::floor(d) == d) {
        return static_cast<std::uint64_t>(d);
      }
    }
    error(where, "expected a non-negative integer up to 2^53");
  }

  std::uint64_t uint_member(const json& object, const char* key, const std::string& where,
                            std::optional<std::uint64_t> fallback) const {
    const json* v = member(object, key);
    if (v == nullptr) {
      if (!fallback) error(where + "." + key, "is required");
      return *fallback;
    }
    return to_uint(*v, where + "." + key);
  }

  std::size_t to_index(const json& v, const std::string& where, const char* array) const {
    const std::uint64_t i = to_uint(v, where);
    const std::size_t size = top_array(array).size();
    if (i >= size) {
      error(where, "index " + std::to_string(i) + " is out of range (" + std::to_string(size) + " " + array + ")");
    }
    return static_cast<std::size_t>(i);
  }

  double to_number(const json& v, const std::string& where) const {
    if (!v.is_number()) error(where, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) error(where, "is not finite");
    return d;
  }

  double number_in(const json& v, const std::string& where, double lo, double hi) const {
    const double d = to_number(v, where);
    if (d < lo || d > hi) {
      error(where, std::to_string(d) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return d;
  }

  // The primitives of meshes[m], checked to be an array when reading starts.
  const json& primitives(std::size_t m) const { return top_array("meshes")[m].at("primitives"); }

  // A fixed-size array of numbers, each in [lo, hi].
  std::vector<double> numbers(const json& v, std::size_t n, const std::string& where, double lo, double hi) const {
    if (!v.is_array() || v.size() != n) error(where, "expected an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(number_in(v[i], where + "[" + std::to_string(i) + "]", lo, hi));
    return out;
  }

  std::string_view buffer(std::size_t index);
  View buffer_view(std::size_t index);
  Accessor accessor(std::size_t index, const std::string& use);
  std::vector<float> read_floats(const Accessor& a, const std::string& use);
  std::vector<std::uint32_t> read_indices(const Accessor& a);
  Material material(std::size_t index, std::string& name, std::string& diffuse_map);
  Mat4 node_transform(const json& node, const std::string& where) const;
  void add_primitive(std::size_t mesh_index, std::size_t primitive_index, const Mat4& world);

  const std::string& path_;
  const MeshLimits& limits_;
  const json& root_;
  std::optional<std::string_view> bin_;
  std::map<std::size_t, std::string> buffers_;  // loaded on first use
  std::size_t buffer_bytes_ = 0;

  std::vector<MeshPart> parts_;
  std::map<std::int64_t, std::size_t> part_of_material_;  // -1: no material
  std::size_t vertices_ = 0, triangles_ = 0;
};

bool decode_base64(std::string_view in, std::string& out) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  std::size_t n = in.size();
  if (n > 0 && in[n - 1] == '=') --n;
  if (n > 0 && in[n - 1] == '=') --n;
  if (n % 4 == 1) return false;
  out.clear();
  out.reserve(n / 4 * 3 + 2);
  std::uint32_t acc = 0;
  int bits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int v = value(in[i]);
    if (v < 0) return false;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return true;
}

// RFC 3986 percent-decoding of a relative URI reference.
bool percent_decode(std::string_view in, std::string& out) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = hex(in[i + 1]), lo = hex(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    const char c = static_cast<char>(hi * 16 + lo);
    if (static_cast<unsigned char>(c) < 0x20) return false;  // no NUL or control bytes in paths
    out.push_back(c);
    i += 2;
  }
  return true;
}

std::string_view Reader::buffer(std::size_t index) {
  const std::string where = "buffers[" + std::to_string(index) + "]";
  const json& b = object_at(top_array("buffers")[index], where);
  const std::uint64_t length = uint_member(b, "byteLength", where, std::nullopt);
  if (length == 0) error(where + ".byteLength", "must be at least 1");
  const auto it = buffers_.find(index);
  if (it != buffers_.end()) return std::string_view(it->second).substr(0, length);

  std::string data;
  const json* uri = member(b, "uri");
  if (uri == nullptr) {
    // The GLB BIN chunk stands for the first buffer when it has no URI.
    if (!bin_ || index != 0) error(where, "has no uri (and is not the GLB BIN chunk)");
    if (bin_->size() < length) {
      error(where, "byteLength " + std::to_string(length) + " exceeds the GLB BIN chunk's " +
                       std::to_string(bin_->size()) + " bytes");
    }
    return bin_->substr(0, length);
  }
  if (!uri->is_string()) error(where + ".uri", "expected a string");
  const std::string& text = uri->get_ref<const std::string&>();
  if (text.rfind("data:", 0) == 0) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos || comma < 12 || text.compare(comma - 7, 7, ";base64") != 0) {
      error(where + ".uri", "only base64 data: URIs are supported");
    }
    if (!decode_base64(std::string_view(text).substr(comma + 1), data)) {
      error(where + ".uri", "invalid base64 in the data: URI");
    }
  } else {
    std::string decoded;
    if (!percent_decode(text, decoded)) error(where + ".uri", "invalid percent-encoding");
    const std::string file = resolve_inside(path_, decoded, "glTF " + where + ".uri", 0, 0);
    if (buffer_bytes_ >= limits_.max_file_bytes) error(where, "buffers exceed MeshLimits::max_file_bytes");
    try {
      data = read_file_checked(file, limits_.max_file_bytes - buffer_bytes_, "buffer");
    } catch (const InputError& e) {
      error(where + ".uri '" + text.substr(0, 200) + "'", e.describe());
    }
  }
  if (data.size() < length) {
    error(where, "byteLength is " + std::to_string(length) + " but the data has only " +
                     std::to_string(data.size()) + " bytes");
  }
  buffer_bytes_ += data.size();
  return std::string_view(buffers_.emplace(index, std::move(data)).first->second).substr(0, length);
}

Reader::View Reader::buffer_view(std::size_t index) {
  const std::string where = "bufferViews[" + std::to_string(index) + "]";
  const json& v = object_at(top_array("bufferViews")[index], where);
  const json* b = member(v, "buffer");
  if (b == nullptr) error(where + ".buffer", "is required");
  const std::string_view data = buffer(to_index(*b, where + ".buffer", "buffers"));
  const std::uint64_t offset = uint_member(v, "byteOffset", where, 0);
  const std::uint64_t length = uint_member(v, "byteLength", where, std::nullopt);
  if (length == 0) error(where + ".byteLength", "must be at least 1");
  if (offset > data.size() || length > data.size() - offset) {
    error(where, "bytes " + std::to_string(offset) + " to " + std::to_string(offset + length) +
                     " lie beyond the end of its " + std::to_string(data.size()) + "-byte buffer");
  }
  View view;
  view.bytes = data.substr(offset, length);
  if (member(v, "byteStride") != nullptr) {
    view.stride = uint_member(v, "byteStride", where, std::nullopt);
    if (view.stride < 4 || view.stride > 252 || view.stride % 4 != 0) {
      error(where + ".byteStride", "must be a multiple of 4 from 4 to 252");
    }
  }
  return view;
}

Reader::Accessor Reader::accessor(std::size_t index, const std::string& use) {
  Accessor a;
  a.where = "accessors[" + std::to_string(index) + "] (" + use + ")";
  const json& j = object_at(top_array("accessors")[index], a.where);
  if (member(j, "sparse") != nullptr) error(a.where, "sparse accessors are not supported");
  a.component_type = static_cast<int>(uint_member(j, "componentType", a.where, std::nullopt));
  switch (a.component_type) {
    case kByte:
    case kUnsignedByte: a.component_size = 1; break;
    case kShort:
    case kUnsignedShort: a.component_size = 2; break;
    case kUnsignedInt:
    case kFloat: a.component_size = 4; break;
    default: error(a.where + ".componentType", "unknown component type " + std::to_string(a.component_type));
  }
  const json* type = member(j, "type");
  if (type == nullptr || !type->is_string()) error(a.where + ".type", "is required (a string)");
  const std::string& t = type->get_ref<const std::string&>();
  a.components = t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 0;
  if (a.components == 0) error(a.where + ".type", "'" + t.substr(0, 20) + "' is not SCALAR or VEC2..VEC4");
  const std::uint64_t count = uint_member(j, "count", a.where, std::nullopt);
  if (count == 0) error(a.where + ".count", "must be at least 1");
  // Both limits bound what a reader may later allocate for this accessor (an index
  // accessor holds up to 3 per triangle).
  std::uint64_t max_indices = 0;
  if (!checked_mul(3, limits_.max_triangles, max_indices)) max_indices = std::numeric_limits<std::uint64_t>::max() - 2;
  if (count > std::max<std::uint64_t>(limits_.max_vertices, max_indices + 2)) {
    error(a.where + ".count", std::to_string(count) + " exceeds MeshLimits");
  }
  a.count = static_cast<std::size_t>(count);
  if (const json* n = member(j, "normalized")) {
    if (!n->is_boolean()) error(a.where + ".normalized", "expected true or false");
    a.normalized = n->get<bool>();
  }
  a.offset = static_cast<std::size_t>(uint_member(j, "byteOffset", a.where, 0));
  // Without a bufferView an accessor is all zeros (the base of a sparse accessor, which
  // is refused above): useless geometry, and a tiny file could make it arbitrarily large.
  const json* bv = member(j, "bufferView");
  if (bv == nullptr) error(a.where, "has no bufferView (all-zero data is not read)");
  const View view = buffer_view(to_index(*bv, a.where + ".bufferView", "bufferViews"));
  const std::uint64_t element = a.component_size * a.components;
  const std::uint64_t stride = view.stride != 0 ? view.stride : element;
  if (stride < element) {
    error(a.where, "the bufferView's byteStride " + std::to_string(stride) + " is smaller than one " +
                       std::to_string(element) + "-byte element");
  }
  // count <= 2^53 and stride <= 252, so none of this overflows 64 bits.
  const std::uint64_t end = static_cast<std::uint64_t>(a.offset) + stride * (count - 1) + element;
  if (end > view.bytes.size()) {
    error(a.where, std::to_string(count) + " elements from byteOffset " + std::to_string(a.offset) +
                       " need " + std::to_string(end) + " bytes, but the bufferView has " +
                       std::to_string(view.bytes.size()));
  }
  a.bytes = view.bytes;
  a.stride = static_cast<std::size_t>(stride);
  return a;
}

// Floats from FLOAT components or normalized UNSIGNED_BYTE / UNSIGNED_SHORT ones (the
// glTF core rules for the attributes read here); every value must be finite.
std::vector<float> Reader::read_floats(const Accessor& a, const std::string& use) {
  const bool ok = a.component_type == kFloat ||
                  ((a.component_type == kUnsignedByte || a.component_type == kUnsignedShort) && a.normalized);
  if (!ok) error(a.where, "component type " + std::to_string(a.component_type) + " is not allowed for " + use);
  std::vector<float> out(a.count * a.components, 0.0f);
  for (std::size_t e = 0; e < a.count; ++e) {
    const char* base = a.bytes.data() + a.offset + e * a.stride;
    for (std::size_t c = 0; c < a.components; ++c) {
      const char* p = base + c * a.component_size;
      float v = 0;
      if (a.component_type == kFloat) {
        const std::uint32_t bits = load_u32_le(p);
        std::memcpy(&v, &bits, 4);
        if (!std::isfinite(v)) error(a.where, "element " + std::to_string(e) + " is not finite");
      } else if (a.component_type == kUnsignedByte) {
        v = static_cast<unsigned char>(p[0]) / 255.0f;
      } else {
        const unsigned lo = static_cast<unsigned char>(p[0]), hi = static_cast<unsigned char>(p[1]);
        v = static_cast<float>(lo | hi << 8) / 65535.0f;
      }
      out[e * a.components + c] = v;
    }
  }
  return out;
}

std::vector<std::uint32_t> Reader::read_indices(const Accessor& a) {
  if (a.components != 1 || a.normalized ||
      (a.component_type != kUnsignedByte && a.component_type != kUnsignedShort && a.component_type != kUnsignedInt)) {
    error(a.where, "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  std::vector<std::uint32_t> out(a.count, 0);
  for (std::size_t e = 0; e < a.count; ++e) {
    const char* p = a.bytes.data() + a.offset + e * a.stride;
    if (a.component_type == kUnsignedByte) {
      out[e] = static_cast<unsigned char>(p[0]);
    } else if (a.component_type == kUnsignedShort) {
      out[e] = static_cast<unsigned char>(p[0]) | static_cast<unsigned>(static_cast<unsigned char>(p[1])) << 8;
    } else {
      out[e] = load_u32_le(p);
    }
  }
  return out;
}

Material Reader::material(std::size_t index, std::string& name, std::string& diffuse_map) {
  const std::string where = "materials[" + std::to_string(index) + "]";
  const json& m = object_at(top_array("materials")[index], where);
  if (const json* n = member(m, "name"); n != nullptr && n->is_string()) name = n->get<std::string>();
  std::vector<double> base{1, 1, 1, 1};
  double metallic = 1, roughness = 1;
  if (const json* pbr = member(m, "pbrMetallicRoughness")) {
    const std::string pw = where + ".pbrMetallicRoughness";
    object_at(*pbr, pw);
    if (const json* v = member(*pbr, "baseColorFactor")) base = numbers(*v, 4, pw + ".baseColorFactor", 0, 1);
    if (const json* v = member(*pbr, "metallicFactor")) metallic = number_in(*v, pw + ".metallicFactor", 0, 1);
    if (const json* v = member(*pbr, "roughnessFactor")) roughness = number_in(*v, pw + ".roughnessFactor", 0, 1);
    if (const json* tex = member(*pbr, "baseColorTexture")) {
      const std::string tw = pw + ".baseColorTexture";
      object_at(*tex, tw);
      const json* ti = member(*tex, "index");
      if (ti == nullptr) error(tw + ".index", "is required");
      const std::size_t t = to_index(*ti, tw + ".index", "textures");
      const std::string texw = "textures[" + std::to_string(t) + "]";
      const json& texture = object_at(top_array("textures")[t], texw);
      // An image in a bufferView or a data: URI has no path to record.
      if (const json* source = member(texture, "source")) {
        const std::size_t im = to_index(*source, texw + ".source", "images");
        const std::string iw = "images[" + std::to_string(im) + "]";
        const json& image = object_at(top_array("images")[im], iw);
        if (const json* uri = member(image, "uri")) {
          if (!uri->is_string()) error(iw + ".uri", "expected a string");
          const std::string& u = uri->get_ref<const std::string&>();
          std::string decoded;
          if (u.rfind("data:", 0) != 0) {
            if (!percent_decode(u, decoded)) error(iw + ".uri", "invalid percent-encoding");
            diffuse_map = absolute_path_in(".", resolve_inside(path_, decoded, "glTF " + iw + ".uri", 0, 0));
          }
        }
      }
    }
  }
  std::vector<double> emissive{0, 0, 0};
  if (const json* v = member(m, "emissiveFactor")) emissive = numbers(*v, 3, where + ".emissiveFactor", 0, 1);
  double strength = 1;
  if (const json* ext = member(m, "extensions"); ext != nullptr && ext->is_object()) {
    if (const json* es = member(*ext, "KHR_materials_emissive_strength"); es != nullptr && es->is_object()) {
      if (const json* s = member(*es, "emissiveStrength")) {
        strength = to_number(*s, where + ".extensions.KHR_materials_emissive_strength.emissiveStrength");
        if (strength < 0) error(where + ".extensions.KHR_materials_emissive_strength", "emissiveStrength must be >= 0");
      }
    }
  }
  bool opaque = true;
  if (const json* mode = member(m, "alphaMode")) {
    if (!mode->is_string() || (*mode != "OPAQUE" && *mode != "MASK" && *mode != "BLEND")) {
      error(where + ".alphaMode", "must be OPAQUE, MASK or BLEND");
    }
    opaque = *mode == "OPAQUE";
  }

  const Vec3 base_rgb{static_cast<float>(base[0]), static_cast<float>(base[1]), static_cast<float>(base[2])};
  const float metal = static_cast<float>(metallic);
  Material out;
  const Vec3 diffuse = base_rgb * std::max(1.0f - metal, kMetalDiffuseFloor);
  // glTF: the alpha of an OPAQUE material is ignored.
  out.diffuse = to_vec4(diffuse, opaque ? 1.0f : static_cast<float>(base[3]));
  out.ambient = diffuse;
  out.specular = lerp(Vec3{kDielectricSpecular, kDielectricSpecular, kDielectricSpecular}, base_rgb, metal);
  // GGX with alpha = roughness^2 matches a Blinn-Phong lobe of exponent 2 / alpha^2 - 2.
  const double r4 = roughness * roughness * roughness * roughness;
  const double exponent = r4 > 0 ? 2.0 / r4 - 2.0 : 128.0;
  out.shininess = static_cast<float>(std::clamp(exponent, 1.0, 128.0));
  out.emission = Vec3{static_cast<float>(emissive[0]), static_cast<float>(emissive[1]),
                      static_cast<float>(emissive[2])} * static_cast<float>(strength);
  return out;
}

Mat4 Reader::node_transform(const json& node, const std::string& where) const {
  const bool trs = member(node, "translation") || member(node, "rotation") || member(node, "scale");
  if (const json* m = member(node, "matrix")) {
    if (trs) error(where, "has both a matrix and translation/rotation/scale");
    const std::vector<double> v = numbers(*m, 16, where + ".matrix", -1e30, 1e30);
    float f[16];
    for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
    return Mat4::from_column_major(f);
  }
  std::vector<double> t{0, 0, 0}, r{0, 0, 0, 1}, s{1, 1, 1};
  if (const json* v = member(node, "translation")) t = numbers(*v, 3, where + ".translation", -1e30, 1e30);
  if (const json* v = member(node, "rotation")) r = numbers(*v, 4, where + ".rotation", -1, 1);
  if (const json* v = member(node, "scale")) s = numbers(*v, 3, where + ".scale", -1e30, 1e30);
  const double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  if (!(len > 0)) error(where + ".rotation", "is not a unit quaternion");
  const double x = r[0] / len, y = r[1] / len, z = r[2] / len, w = r[3] / len;
  // Rows of the rotation matrix of unit quaternion (x, y, z, w).
  const double rot[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  // T * R * S, column-major m[column][row].
  Mat4 out;
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) out.m[c][row] = static_cast<float>(rot[row][c] * s[static_cast<std::size_t>(c)]);
    out.m[c][3] = 0;
  }
  for (int row = 0; row < 3; ++row) out.m[3][row] = static_cast<float>(t[static_cast<std::size_t>(row)]);
  out.m[3][3] = 1;
  return out;
}

// Appends `src` to `dst`, filling attributes that only one side has with defaults
// (texcoord (0, 0), colour white) so every attribute keeps one entry per position.
void append_mesh(Mesh& dst, Mesh&& src) {
  if (dst.positions.empty()) {
    dst = std::move(src);
    return;
  }
  const std::size_t base = dst.positions.size();
  if (dst.texcoords.empty() != src.texcoords.empty()) {
    if (dst.texcoords.empty()) dst.texcoords.assign(base, Vec2{0, 0});
    if (src.texcoords.empty()) src.texcoords.assign(src.positions.size(), Vec2{0, 0});
  }
  if (dst.colors.empty() != src.colors.empty()) {
    if (dst.colors.empty()) dst.colors.assign(base, Vec4{1, 1, 1, 1});
    if (src.colors.empty()) src.colors.assign(src.positions.size(), Vec4{1, 1, 1, 1});
  }
  dst.positions.insert(dst.positions.end(), src.positions.begin(), src.positions.end());
  dst.normals.insert(dst.normals.end(), src.normals.begin(), src.normals.end());
  dst.texcoords.insert(dst.texcoords.end(), src.texcoords.begin(), src.texcoords.end());
  dst.colors.insert(dst.colors.end(), src.colors.begin(), src.colors.end());
  for (std::uint32_t i : src.indices) dst.indices.push_back(static_cast<std::uint32_t>(base + i));
}

void Reader::add_primitive(std::size_t mesh_index, std::size_t primitive_index, const Mat4& world) {
  const std::string where =
      "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(primitive_index) + "]";
  const json& prim = object_at(primitives(mesh_index)[primitive_index], where);
  const std::uint64_t mode = uint_member(prim, "mode", where, 4);
  if (mode > 6) error(where + ".mode", "unknown mode " + std::to_string(mode));
  if (mode < 4) return;  // points, lines, line loops and strips: not triangles
  const json* attributes = member(prim, "attributes");
  if (attributes == nullptr) error(where + ".attributes", "is required");
  object_at(*attributes, where + ".attributes");
  const json* position = member(*attributes, "POSITION");
  if (position == nullptr) error(where + ".attributes", "has no POSITION");

  const Accessor pos = accessor(to_index(*position, where + ".attributes.POSITION", "accessors"), where + " POSITION");
  if (pos.components != 3) error(pos.where, "POSITION must be VEC3");
  check_vertex_limit(path_, vertices_, pos.count, limits_);
  if (vertices_ + pos.count > std::numeric_limits<std::uint32_t>::max()) error(where, "too many vertices");

  std::vector<std::uint32_t> indices;
  if (const json* idx = member(prim, "indices")) {
    const Accessor ia = accessor(to_index(*idx, where + ".indices", "accessors"), where + " indices");
    const std::size_t tris = mode == 4 ? ia.count / 3 : (ia.count >= 3 ? ia.count - 2 : 0);
    check_triangle_limit(path_, triangles_, tris, limits_);
    indices = read_indices(ia);
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= pos.count) {
        error(ia.where, "element " + std::to_string(i) + " is vertex " + std::to_string(indices[i]) +
                            ", out of range for " + std::to_string(pos.count) + " vertices");
      }
    }
  } else {
    const std::size_t tris = mode == 4 ? pos.count / 3 : (pos.count >= 3 ? pos.count - 2 : 0);
    check_triangle_limit(path_, triangles_, tris, limits_);
    indices.resize(pos.count);
    for (std::size_t i = 0; i < pos.count; ++i) indices[i] = static_cast<std::uint32_t>(i);
  }
  if (mode == 4 && indices.size() % 3 != 0) {
    error(where, std::to_string(indices.size()) + " vertices do not make whole triangles");
  }

  Mesh mesh;
  const std::vector<float> p = read_floats(pos, "POSITION");
  mesh.positions.resize(pos.count);
  for (std::size_t i = 0; i < pos.count; ++i) {
    const Vec3 v = world.transform_point({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      error(pos.where, "element " + std::to_string(i) + " is not finite after the node transform");
    }
    mesh.positions[i] = v;
  }
  auto attribute = [&](const char* name, const char* use) -> std::optional<Accessor> {
    const json* a = member(*attributes, name);
    if (a == nullptr) return std::nullopt;
    Accessor acc = accessor(to_index(*a, where + ".attributes." + name, "accessors"), where + " " + use);
    if (acc.count != pos.count) {
      error(acc.where, "has " + std::to_string(acc.count) + " elements for " + std::to_string(pos.count) + " positions");
    }
    return acc;
  };
  if (const auto a = attribute("NORMAL", "NORMAL")) {
    if (a->components != 3) error(a->where, "NORMAL must be VEC3");
    const std::vector<float> n = read_floats(*a, "NORMAL");
    const Mat3 to_world = normal_matrix(world);
    mesh.normals.resize(pos.count);
    bool usable = true;
    for (std::size_t i = 0; i < pos.count; ++i) {
      mesh.normals[i] = normalize(to_world * Vec3{n[3 * i], n[3 * i + 1], n[3 * i + 2]});
      if (mesh.normals[i] == Vec3{0, 0, 0}) usable = false;
    }
    if (!usable) mesh.normals.clear();  // regenerated below
  }
  if (const auto a = attribute("TEXCOORD_0", "TEXCOORD_0")) {
    if (a->components != 2) error(a->where, "TEXCOORD_0 must be VEC2");
    const std::vector<float> t = read_floats(*a, "TEXCOORD_0");
    mesh.texcoords.resize(pos.count);
    // glTF puts v = 0 at the top of the image; softlight (OpenGL) at the bottom.
    for (std::size_t i = 0; i < pos.count; ++i) mesh.texcoords[i] = {t[2 * i], 1.0f - t[2 * i + 1]};
  }
  if (const auto a = attribute("COLOR_0", "COLOR_0")) {
    if (a->components != 3 && a->components != 4) error(a->where, "COLOR_0 must be VEC3 or VEC4");
    const std::vector<float> c = read_floats(*a, "COLOR_0");
    const std::size_t k = a->components;
    mesh.colors.resize(pos.count);
    for (std::size_t i = 0; i < pos.count; ++i) {
      mesh.colors[i] = {c[k * i], c[k * i + 1], c[k * i + 2], k == 4 ? c[k * i + 3] : 1.0f};
    }
  }

  // Triangles; a mirroring transform (negative determinant) reverses the winding.
  const Mat3 m3 = world.upper3x3();
  const float det = m3.m[0][0] * (m3.m[1][1] * m3.m[2][2] - m3.m[2][1] * m3.m[1][2]) -
                    m3.m[1][0] * (m3.m[0][1] * m3.m[2][2] - m3.m[2][1] * m3.m[0][2]) +
                    m3.m[2][0] * (m3.m[0][1] * m3.m[1][2] - m3.m[1][1] * m3.m[0][2]);
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.push_back(a);
    mesh.indices.push_back(det < 0 ? c : b);
    mesh.indices.push_back(det < 0 ? b : c);
  };
  if (mode == 4) {
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) emit(indices[i], indices[i + 1], indices[i + 2]);
  } else if (mode == 5) {
    // Strip: triangle i is (v_i, v_i+1, v_i+2), with the last two swapped for odd i.
    for (std::size_t i = 0; i + 2 < indices.size(); ++i) {
      if (i % 2 == 0) {
        emit(indices[i], indices[i + 1], indices[i + 2]);
      } else {
        emit(indices[i], indices[i + 2], indices[i + 1]);
      }
    }
  } else {
    // Fan: triangle i is (v_i+1, v_i+2, v_0).
    for (std::size_t i = 0; i + 2 < indices.size(); ++i) emit(indices[i + 1], indices[i + 2], indices[0]);
  }
  if (mesh.indices.empty()) return;
  if (mesh.normals.empty()) generate_smooth_normals(mesh);
  vertices_ += mesh.positions.size();
  triangles_ += mesh.triangle_count();

  std::int64_t material_index = -1;
  if (const json* mat = member(prim, "material")) {
    material_index = static_cast<std::int64_t>(to_index(*mat, where + ".material", "materials"));
  }
  auto [it, inserted] = part_of_material_.try_emplace(material_index, parts_.size());
  if (inserted) {
    MeshPart part;
    // Without a material, the OpenGL default (glTF's own default is a rough metal,
    // which the Phong conversion would render nearly black).
    if (material_index >= 0) {
      part.material = material(static_cast<std::size_t>(material_index), part.material_name, part.diffuse_map);
    }
    parts_.push_back(std::move(part));
  }
  append_mesh(parts_[it->second].mesh, std::move(mesh));
}

std::vector<MeshPart> Reader::read() {
  if (!root_.is_object()) error("root", "expected a JSON object");
  const json* asset = member(root_, "asset");
  const json* version = asset != nullptr && asset->is_object() ? member(*asset, "version") : nullptr;
  if (version == nullptr || !version->is_string() || version->get_ref<const std::string&>().rfind("2.", 0) != 0) {
    error("asset.version", "not a glTF 2.0 file (asset.version must be \"2.x\")");
  }
  if (const json* required = member(root_, "extensionsRequired")) {
    if (!required->is_array()) error("extensionsRequired", "expected an array");
    for (const json& e : *required) {
      if (!e.is_string() || e != "KHR_materials_emissive_strength") {
        error("extensionsRequired", "requires the unsupported extension " + e.dump().substr(0, 80));
      }
    }
  }
  const json& nodes = top_array("nodes");
  const json& meshes = top_array("meshes");
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const std::string w = "meshes[" + std::to_string(m) + "]";
    const json& mesh = object_at(meshes[m], w);
    const json* prims = member(mesh, "primitives");
    if (prims == nullptr || !prims->is_array()) error(w + ".primitives", "expected an array");
  }

  // Roots: the default scene's nodes; without scenes, every node nobody lists as a
  // child; without nodes, every mesh untransformed.
  std::vector<std::size_t> roots;
  const json& scenes = top_array("scenes");
  if (!scenes.empty()) {
    std::size_t s = 0;
    if (const json* sc = member(root_, "scene")) s = to_index(*sc, "scene", "scenes");
    const std::string w = "scenes[" + std::to_string(s) + "]";
    const json& scene = object_at(scenes[s], w);
    if (const json* list = member(scene, "nodes")) {
      if (!list->is_array()) error(w + ".nodes", "expected an array");
      for (std::size_t i = 0; i < list->size(); ++i) {
        roots.push_back(to_index((*list)[i], w + ".nodes[" + std::to_string(i) + "]", "nodes"));
      }
    }
  } else if (!nodes.empty()) {
    std::vector<bool> is_child(nodes.size(), false);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const std::string w = "nodes[" + std::to_string(n) + "]";
      if (const json* children = member(object_at(nodes[n], w), "children")) {
        if (!children->is_array()) error(w + ".children", "expected an array");
        for (std::size_t i = 0; i < children->size(); ++i) {
          is_child[to_index((*children)[i], w + ".children[" + std::to_string(i) + "]", "nodes")] = true;
        }
      }
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (!is_child[n]) roots.push_back(n);
    }
  } else {
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      for (std::size_t p = 0; p < primitives(m).size(); ++p) add_primitive(m, p, Mat4::identity());
    }
    return std::move(parts_);
  }

  // Depth-first with an explicit stack: a hostile node chain cannot exhaust the call
  // stack, and a node reached twice (a cycle, or two parents) is an error.
  std::vector<bool> visited(nodes.size(), false);
  std::vector<std::pair<std::size_t, Mat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, Mat4::identity());
  while (!stack.empty()) {
    const auto [n, parent] = stack.back();
    stack.pop_back();
    const std::string w = "nodes[" + std::to_string(n) + "]";
    if (visited[n]) error(w, "is reached twice in the node hierarchy (a cycle, or a node with two parents)");
    visited[n] = true;
    const json& node = object_at(nodes[n], w);
    const Mat4 world = parent * node_transform(node, w);
    if (const json* mesh = member(node, "mesh")) {
      const std::size_t m = to_index(*mesh, w + ".mesh", "meshes");
      for (std::size_t p = 0; p < primitives(m).size(); ++p) add_primitive(m, p, world);
    }
    if (const json* children = member(node, "children")) {
      if (!children->is_array()) error(w + ".children", "expected an array");
      for (std::size_t i = children->size(); i-- > 0;) {
        stack.emplace_back(to_index((*children)[i], w + ".children[" + std::to_string(i) + "]", "nodes"), world);
      }
    }
  }
  return std::move(parts_);
}

}  // namespace

std::vector<MeshPart> read_gltf(const std::string& path, std::string_view data, const MeshLimits& limits,
                                bool binary) {
  if (!binary) {
    const json root = parse_json(path, false, data);
    return Reader(path, limits, root, std::nullopt).read();
  }
  // GLB: 12-byte header (magic "glTF", version 2, total length), then chunks of
  // (uint32 length, uint32 type, data); the first is JSON, an optional BIN follows.
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A, kBinChunk = 0x004E4942;
  if (data.size() < 12) fail(path, 0, 0, "GLB file is " + std::to_string(data.size()) + " bytes, shorter than its 12-byte header");
  if (data.substr(0, 4) != "glTF") fail(path, 0, 0, "not a GLB file (no 'glTF' magic)");
  const std::uint32_t version = load_u32_le(data.data() + 4);
  if (version != 2) fail(path, 0, 0, "GLB version " + std::to_string(version) + " (only 2 is supported)");
  const std::uint32_t length = load_u32_le(data.data() + 8);
  if (length != data.size()) {
    fail(path, 0, 0,
         "GLB header says " + std::to_string(length) + " bytes but the file has " + std::to_string(data.size()) +
             " (truncated or corrupt)");
  }
  std::string_view json_text;
  std::optional<std::string_view> bin;
  std::size_t pos = 12;
  for (int chunk = 0; pos < data.size(); ++chunk) {
    if (data.size() - pos < 8) fail(path, 0, 0, "GLB chunk header at byte " + std::to_string(pos) + " is cut off");
    const std::uint32_t chunk_length = load_u32_le(data.data() + pos);
    const std::uint32_t type = load_u32_le(data.data() + pos + 4);
    if (chunk_length > data.size() - pos - 8) {
      fail(path, 0, 0,
           "GLB chunk at byte " + std::to_string(pos) + " claims " + std::to_string(chunk_length) +
               " bytes, beyond the end of the file");
    }
    const std::string_view body = data.substr(pos + 8, chunk_length);
    if (chunk == 0) {
      if (type != kJsonChunk) fail(path, 0, 0, "the first GLB chunk is not JSON");
      json_text = body;
    } else if (type == kBinChunk && !bin) {
      bin = body;
    }  // other chunk types are skipped, as the specification asks
    pos += 8 + static_cast<std::size_t>(chunk_length);
  }
  if (json_text.empty()) fail(path, 0, 0, "GLB file has no JSON chunk");
  // The JSON chunk is padded with spaces; some writers pad with NULs instead.
  while (!json_text.empty() && (json_text.back() == ' ' || json_text.back() == '\0')) json_text.remove_suffix(1);
  const json root = parse_json(path, true, json_text);
  return Reader(path, limits, root, bin).read();
}

}  // namespace softlight::mesh_io
