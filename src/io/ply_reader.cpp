// PLY (ascii, binary_little_endian, binary_big_endian). Our own reader: the heap
// overflows fuzzers found in Assimp's PLY parser happen inside the parse, before any
// result could be checked (docs/mesh-formats.md).
//
// The header is line-based and its errors give the line; so do the ascii body's.
// Binary body errors give the byte offset in the message. Every element count is
// compared with the bytes left in the file before anything is allocated for it.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace {

enum class Type { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

struct TypeInfo {
  const char* name;
  const char* alias;
  std::size_t size;
  double min, max;  // integer range; floats are range-checked when read
};

constexpr std::array<TypeInfo, 8> kTypes = {{
    {"char", "int8", 1, -128.0, 127.0},
    {"uchar", "uint8", 1, 0.0, 255.0},
    {"short", "int16", 2, -32768.0, 32767.0},
    {"ushort", "uint16", 2, 0.0, 65535.0},
    {"int", "int32", 4, -2147483648.0, 2147483647.0},
    {"uint", "uint32", 4, 0.0, 4294967295.0},
    {"float", "float32", 4, 0.0, 0.0},
    {"double", "float64", 8, 0.0, 0.0},
}};

const TypeInfo& info(Type t) { return kTypes[static_cast<std::size_t>(t)]; }
bool is_integer(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

// What a vertex property means to us.
enum class Role { kIgnored, kX, kY, kZ, kNx, kNy, kNz, kRed, kGreen, kBlue, kAlpha, kU, kV, kCount };

Role role_of(std::string_view name) {
  if (name == "x") return Role::kX;
  if (name == "y") return Role::kY;
  if (name == "z") return Role::kZ;
  if (name == "nx") return Role::kNx;
  if (name == "ny") return Role::kNy;
  if (name == "nz") return Role::kNz;
  if (name == "red" || name == "diffuse_red") return Role::kRed;
  if (name == "green" || name == "diffuse_green") return Role::kGreen;
  if (name == "blue" || name == "diffuse_blue") return Role::kBlue;
  if (name == "alpha") return Role::kAlpha;
  if (name == "u" || name == "s" || name == "texture_u" || name == "texture_s") return Role::kU;
  if (name == "v" || name == "t" || name == "texture_v" || name == "texture_t") return Role::kV;
  return Role::kIgnored;
}

struct Property {
  std::string name;
  Type type = Type::kFloat32;  // the item type, for lists
  bool is_list = false;
  Type count_type = Type::kUInt8;
  Role role = Role::kIgnored;
  bool is_face_indices = false;
};

enum class Kind { kOther, kVertex, kFace };

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  Kind kind = Kind::kOther;
  int line = 0;
};

enum class Format { kAscii, kBinaryLittle, kBinaryBig };

// Where a value sits, for messages; formatted only when something fails.
struct Where {
  const Element* element;
  std::uint64_t entry;
  const Property* property;
  const char* part;  // "count", "item" or nullptr for scalars
};

std::string describe(const Where& w) {
  std::string s = "property '" + w.property->name + "'";
  if (w.part != nullptr) s += std::string(" (list ") + w.part + ")";
  return s + " of " + w.element->name + " " + std::to_string(w.entry);
}

class AsciiSource {
 public:
  explicit AsciiSource(LineScanner scanner) : sc_(std::move(scanner)) {}

  double read(Type t, const Where& w) {
    const Token token = next_token(w);
    if (is_integer(t)) {
      std::int64_t v = 0;
      const NumberStatus status = parse_int(token.text, v);
      if (status != NumberStatus::kOk) {
        fail_last(describe(w) + ": expected an integer, got '" + std::string(token.text.substr(0, 40)) + "'");
      }
      if (static_cast<double>(v) < info(t).min || static_cast<double>(v) > info(t).max) {
        fail_last(describe(w) + ": " + std::to_string(v) + " does not fit its type " + info(t).name);
      }
      return static_cast<double>(v);
    }
    double v = 0;
    NumberStatus status = parse_double(token.text, v);
    if (status == NumberStatus::kOk && t == Type::kFloat32 &&
        std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
      status = NumberStatus::kOutOfRange;
    }
    if (status == NumberStatus::kNonFinite) {
      fail_last(describe(w) + ": '" + std::string(token.text.substr(0, 40)) + "' is not a finite number");
    }
    if (status == NumberStatus::kOutOfRange) {
      fail_last(describe(w) + ": '" + std::string(token.text.substr(0, 40)) + "' is out of range");
    }
    if (status != NumberStatus::kOk) {
      fail_last(describe(w) + ": expected a number, got '" + std::string(token.text.substr(0, 40)) + "'");
    }
    return v;
  }

  // Fails unless `n` more values of type `t` can still follow: each takes at least a
  // character and a separator.
  void require(std::uint64_t n, Type, const Where& w) {
    const std::uint64_t on_line = tokens_.size() - index_;
    if (n <= on_line) return;
    std::uint64_t need = 0;
    if (!checked_mul(n - on_line, 2, need) || need > sc_.remaining() + 1) {
      fail_last(describe(w) + ": the list has " + std::to_string(n) +
                " items but the file ends before that");
    }
  }

  [[noreturn]] void fail_last(const std::string& message) const {
    fail(sc_.file(), sc_.line_number(), last_column_, message);
  }

 private:
  Token next_token(const Where& w) {
    while (index_ >= tokens_.size()) {
      if (!sc_.next()) {
        fail(sc_.file(), sc_.line_number(), 0, "unexpected end of file reading " + describe(w));
      }
      sc_.tokens(tokens_, 0);
      index_ = 0;
    }
    last_column_ = tokens_[index_].column;
    return tokens_[index_++];
  }

  LineScanner sc_;
  std::vector<Token> tokens_;
  std::size_t index_ = 0;
  int last_column_ = 0;
};

class BinarySource {
 public:
  BinarySource(std::string_view data, std::size_t pos, bool big_endian, const std::string& file)
      : data_(data), pos_(pos), swap_(big_endian != (std::endian::native == std::endian::big)),
        file_(file) {}

  double read(Type t, const Where& w) {
    const std::size_t n = info(t).size;
    if (data_.size() - pos_ < n) {
      fail(file_, 0, 0, "unexpected end of file reading " + describe(w) + " (at byte " +
                            std::to_string(pos_) + ")");
    }
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    if (swap_) std::reverse(b, b + n);
    last_ = pos_;
    pos_ += n;
    switch (t) {
      case Type::kInt8: return static_cast<double>(static_cast<std::int8_t>(b[0]));
      case Type::kUInt8: return b[0];
      case Type::kInt16: return load<std::int16_t>(b);
      case Type::kUInt16: return load<std::uint16_t>(b);
      case Type::kInt32: return load<std::int32_t>(b);
      case Type::kUInt32: return load<std::uint32_t>(b);
      case Type::kFloat32: {
        const float v = load<float>(b);
        if (!std::isfinite(v)) fail_last(describe(w) + " is not a finite number");
        return v;
      }
      case Type::kFloat64: {
        const double v = load<double>(b);
        if (!std::isfinite(v)) fail_last(describe(w) + " is not a finite number");
        return v;
      }
    }
    return 0;
  }

  void require(std::uint64_t n, Type t, const Where& w) {
    std::uint64_t need = 0;
    if (!checked_mul(n, info(t).size, need) || need > data_.size() - pos_) {
      fail_last(describe(w) + ": the list has " + std::to_string(n) + " items but only " +
                std::to_string(data_.size() - pos_) + " bytes are left");
    }
  }

  [[noreturn]] void fail_last(const std::string& message) const {
    fail(file_, 0, 0, message + " (at byte " + std::to_string(last_) + ")");
  }

 private:
  template <class T>
  static double load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }

  std::string_view data_;
  std::size_t pos_ = 0, last_ = 0;
  bool swap_ = false;
  const std::string& file_;
};

struct Header {
  Format format;
  std::vector<Element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header's line
  int body_line = 0;     // line number of the body's first line (ascii)
};

bool parse_type(std::string_view name, Type& out) {
  for (std::size_t i = 0; i < kTypes.size(); ++i) {
    if (name == kTypes[i].name || name == kTypes[i].alias) {
      out = static_cast<Type>(i);
      return true;
    }
  }
  return false;
}

Type header_type(const LineScanner& sc, const Token& token) {
  Type t;
  if (!parse_type(token.text, t)) sc.fail_at(token, "unknown PLY type '" + std::string(token.text) + "'");
  return t;
}

// Smallest number of bytes one entry of `e` can take.
std::uint64_t min_entry_bytes(const Element& e, Format format) {
  std::uint64_t bytes = 0;
  for (const Property& p : e.properties) {
    const std::uint64_t scalar = format == Format::kAscii ? 2 : info(p.type).size;
    if (!p.is_list) {
      bytes += scalar;
    } else {
      bytes += format == Format::kAscii ? 2 : info(p.count_type).size;
      if (p.is_face_indices) bytes += 3 * scalar;  // a face needs 3 corners
    }
  }
  return bytes;
}

Header read_header(const std::string& path, std::string_view data, const MeshLimits& limits) {
  if (data.substr(0, 3) != "ply" || data.size() < 4 || (data[3] != '\n' && data[3] != '\r')) {
    fail(path, 1, 1, "not a PLY file: it does not start with a 'ply' line");
  }
  LineScanner sc(data, path);
  sc.next();
  Header h{Format::kAscii, {}, 0, 0};
  bool have_format = false, ended = false;
  std::vector<Token> tok;
  while (!ended && sc.next()) {
    sc.tokens(tok, 0);
    if (tok.empty()) continue;
    const std::string_view kw = tok[0].text;
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      if (tok.size() != 3) sc.fail_at(tok[0], "format needs a type and a version");
      if (tok[1].text == "ascii") {
        h.format = Format::kAscii;
      } else if (tok[1].text == "binary_little_endian") {
        h.format = Format::kBinaryLittle;
      } else if (tok[1].text == "binary_big_endian") {
        h.format = Format::kBinaryBig;
      } else {
        sc.fail_at(tok[1], "unknown PLY format '" + std::string(tok[1].text) + "'");
      }
      if (tok[2].text != "1.0") sc.fail_at(tok[2], "unsupported PLY version '" + std::string(tok[2].text) + "'");
      have_format = true;
    } else if (kw == "element") {
      if (tok.size() != 3) sc.fail_at(tok[0], "element needs a name and a count");
      const std::int64_t count = token_int(sc, tok[2], "element count");
      if (count < 0) sc.fail_at(tok[2], "element count is negative");
      Element e;
      e.name = std::string(tok[1].text);
      e.count = static_cast<std::uint64_t>(count);
      e.line = sc.line_number();
      e.kind = e.name == "vertex" ? Kind::kVertex : (e.name == "face" ? Kind::kFace : Kind::kOther);
      for (const Element& other : h.elements) {
        if (other.name == e.name && e.kind != Kind::kOther) sc.fail_at(tok[1], "second '" + e.name + "' element");
      }
      h.elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (h.elements.empty()) sc.fail_at(tok[0], "property before any element");
      Element& e = h.elements.back();
      Property p;
      if (tok.size() >= 2 && tok[1].text == "list") {
        if (tok.size() != 5) sc.fail_at(tok[0], "property list needs a count type, an item type and a name");
        p.is_list = true;
        p.count_type = header_type(sc, tok[2]);
        p.type = header_type(sc, tok[3]);
        p.name = std::string(tok[4].text);
        if (!is_integer(p.count_type)) sc.fail_at(tok[2], "a list count must have an integer type");
      } else {
        if (tok.size() != 3) sc.fail_at(tok[0], "property needs a type and a name");
        p.type = header_type(sc, tok[1]);
        p.name = std::string(tok[2].text);
      }
      for (const Property& q : e.properties) {
        if (q.name == p.name) sc.fail_at(tok.back(), "second property '" + p.name + "' in element '" + e.name + "'");
      }
      if (e.kind == Kind::kVertex) {
        p.role = role_of(p.name);
        if (p.role != Role::kIgnored && p.is_list) sc.fail_at(tok.back(), "vertex property '" + p.name + "' cannot be a list");
        const bool colour = p.role == Role::kRed || p.role == Role::kGreen || p.role == Role::kBlue ||
                            p.role == Role::kAlpha;
        if (colour && is_integer(p.type) && info(p.type).min < 0) {
          sc.fail_at(tok[1], "colour property '" + p.name + "' must be unsigned or floating point");
        }
      }
      if (e.kind == Kind::kFace && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!p.is_list) sc.fail_at(tok.back(), "face property '" + p.name + "' must be a list");
        if (!is_integer(p.type)) sc.fail_at(tok[3], "face vertex indices must have an integer type");
        p.is_face_indices = true;
      }
      e.properties.push_back(std::move(p));
    } else if (kw == "end_header") {
      ended = true;
    } else {
      sc.fail_at(tok[0], "unknown PLY header keyword '" + std::string(kw.substr(0, 40)) + "'");
    }
  }
  if (!ended) fail(path, sc.line_number(), 0, "the file ends inside the PLY header (no end_header)");
  if (!have_format) fail(path, sc.line_number(), 0, "the PLY header has no format line");
  h.body = sc.offset();
  h.body_line = sc.line_number() + 1;

  // Counts are checked against the bytes that follow before anything is allocated.
  const std::uint64_t body_bytes = data.size() - h.body;
  std::uint64_t total = 0;
  bool have_vertex = false;
  for (const Element& e : h.elements) {
    if (e.kind == Kind::kVertex) {
      have_vertex = true;
      bool roles[static_cast<int>(Role::kCount)] = {};
      for (const Property& p : e.properties) roles[static_cast<int>(p.role)] = true;
      auto has = [&](Role r) { return roles[static_cast<int>(r)]; };
      if (!has(Role::kX) || !has(Role::kY) || !has(Role::kZ)) {
        fail(path, e.line, 0, "element 'vertex' needs properties x, y and z");
      }
      if ((has(Role::kNx) || has(Role::kNy) || has(Role::kNz)) &&
          !(has(Role::kNx) && has(Role::kNy) && has(Role::kNz))) {
        fail(path, e.line, 0, "element 'vertex' has some but not all of nx, ny, nz");
      }
      if ((has(Role::kRed) || has(Role::kGreen) || has(Role::kBlue) || has(Role::kAlpha)) &&
          !(has(Role::kRed) && has(Role::kGreen) && has(Role::kBlue))) {
        fail(path, e.line, 0, "element 'vertex' has some but not all of red, green, blue");
      }
      if (has(Role::kU) != has(Role::kV)) {
        fail(path, e.line, 0, "element 'vertex' has only one texture coordinate");
      }
      if (e.count > limits.max_vertices || e.count > std::numeric_limits<std::uint32_t>::max()) {
        fail(path, e.line, 0,
             "element 'vertex' declares " + std::to_string(e.count) + " vertices, more than the limit of " +
                 std::to_string(std::min<std::uint64_t>(limits.max_vertices,
                                                        std::numeric_limits<std::uint32_t>::max())) +
                 " (MeshLimits::max_vertices)");
      }
    }
    if (e.kind == Kind::kFace) {
      const bool has_list = std::any_of(e.properties.begin(), e.properties.end(),
                                        [](const Property& p) { return p.is_face_indices; });
      if (!has_list) fail(path, e.line, 0, "element 'face' has no vertex_indices list");
      if (e.count > limits.max_triangles) {
        fail(path, e.line, 0,
             "element 'face' declares " + std::to_string(e.count) + " faces, more than the limit of " +
                 std::to_string(limits.max_triangles) + " triangles (MeshLimits::max_triangles)");
      }
    }
    if (e.count == 0) continue;
    const std::uint64_t per_entry = min_entry_bytes(e, h.format);
    if (per_entry == 0) fail(path, e.line, 0, "element '" + e.name + "' has no properties");
    std::uint64_t need = 0;
    if (!checked_mul(e.count, per_entry, need) || need > body_bytes + 1 ||
        total + need > body_bytes + 1) {
      fail(path, e.line, 0,
           "element '" + e.name + "' declares " + std::to_string(e.count) + " entries of at least " +
               std::to_string(per_entry) + " bytes, but only " + std::to_string(body_bytes) +
               " bytes follow the header (truncated or corrupt file)");
    }
    total += need;
  }
  if (!have_vertex) fail(path, sc.line_number(), 0, "the PLY header has no 'vertex' element");
  return h;
}

template <class Source>
void read_body(Source& src, const Header& h, const std::string& path, const MeshLimits& limits,
               Mesh& mesh) {
  std::uint64_t vertex_count = 0;
  for (const Element& e : h.elements) {
    if (e.kind == Kind::kVertex) vertex_count = e.count;
  }
  std::vector<std::uint32_t> polygon;
  std::size_t triangles = 0;
  double slot[static_cast<int>(Role::kCount)] = {};
  for (const Element& e : h.elements) {
    bool has_normals = false, has_colors = false, has_alpha = false, has_uv = false;
    float colour_scale = 1.0f, alpha_scale = 1.0f;
    if (e.kind == Kind::kVertex) {
      for (const Property& p : e.properties) {
        if (p.role == Role::kNx) has_normals = true;
        if (p.role == Role::kRed) {
          has_colors = true;
          if (is_integer(p.type)) colour_scale = static_cast<float>(1.0 / info(p.type).max);
        }
        if (p.role == Role::kAlpha) {
          has_alpha = true;
          if (is_integer(p.type)) alpha_scale = static_cast<float>(1.0 / info(p.type).max);
        }
        if (p.role == Role::kU) has_uv = true;
      }
      mesh.positions.reserve(e.count);
      if (has_normals) mesh.normals.reserve(e.count);
      if (has_colors) mesh.colors.reserve(e.count);
      if (has_uv) mesh.texcoords.reserve(e.count);
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (const Property& p : e.properties) {
        if (!p.is_list) {
          const double v = src.read(p.type, Where{&e, i, &p, nullptr});
          slot[static_cast<int>(p.role)] = v;
          continue;
        }
        const double count = src.read(p.count_type, Where{&e, i, &p, "count"});
        if (count < 0) src.fail_last(describe(Where{&e, i, &p, "count"}) + " is negative");
        const std::uint64_t n = static_cast<std::uint64_t>(count);
        const Where item{&e, i, &p, "item"};
        src.require(n, p.type, item);
        if (!p.is_face_indices) {
          for (std::uint64_t k = 0; k < n; ++k) src.read(p.type, item);
          continue;
        }
        if (n < 3) {
          src.fail_last(e.name + " " + std::to_string(i) + " has " + std::to_string(n) +
                        " vertices; a face needs at least 3");
        }
        check_triangle_limit(path, triangles, n - 2, limits);
        triangles += n - 2;
        polygon.clear();
        for (std::uint64_t k = 0; k < n; ++k) {
          const double idx = src.read(p.type, item);
          if (idx < 0) {
            src.fail_last(e.name + " " + std::to_string(i) + ": vertex index " +
                          std::to_string(static_cast<std::int64_t>(idx)) + " is negative");
          }
          if (idx >= static_cast<double>(vertex_count)) {
            src.fail_last(e.name + " " + std::to_string(i) + ": vertex index " +
                          std::to_string(static_cast<std::uint64_t>(idx)) + " is out of range (" +
                          std::to_string(vertex_count) + " vertices)");
          }
          polygon.push_back(static_cast<std::uint32_t>(idx));
        }
        append_fan(mesh.indices, polygon.data(), polygon.size());
      }
      if (e.kind != Kind::kVertex) continue;
      auto at = [&](Role r) { return slot[static_cast<int>(r)]; };
      auto as_float = [&](Role r, const char* name) {
        const double v = at(r);
        if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
          src.fail_last("vertex " + std::to_string(i) + ": " + name + " is out of float range");
        }
        return static_cast<float>(v);
      };
      mesh.positions.push_back({as_float(Role::kX, "x"), as_float(Role::kY, "y"), as_float(Role::kZ, "z")});
      if (has_normals) {
        mesh.normals.push_back(normalize({as_float(Role::kNx, "nx"), as_float(Role::kNy, "ny"),
                                          as_float(Role::kNz, "nz")}));
      }
      if (has_colors) {
        mesh.colors.push_back({as_float(Role::kRed, "red") * colour_scale,
                               as_float(Role::kGreen, "green") * colour_scale,
                               as_float(Role::kBlue, "blue") * colour_scale,
                               has_alpha ? as_float(Role::kAlpha, "alpha") * alpha_scale : 1.0f});
      }
      if (has_uv) mesh.texcoords.push_back({as_float(Role::kU, "u"), as_float(Role::kV, "v")});
    }
  }
  // A zero-length normal cannot be lit; regenerate them all rather than mix.
  for (const Vec3& n : mesh.normals) {
    if (n == Vec3{0, 0, 0}) {
      mesh.normals.clear();
      break;
    }
  }
}

}  // namespace

std::vector<MeshPart> read_ply(const std::string& path, std::string_view data,
                               const MeshLimits& limits) {
  const Header h = read_header(path, data, limits);
  MeshPart part;
  if (h.format == Format::kAscii) {
    AsciiSource src(LineScanner(data, path, h.body, h.body_line));
    read_body(src, h, path, limits, part.mesh);
  } else {
    BinarySource src(data, h.body, h.format == Format::kBinaryBig, path);
    read_body(src, h, path, limits, part.mesh);
  }
  std::vector<MeshPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

}  // namespace softlight::mesh_io
