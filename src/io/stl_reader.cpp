// STL, binary and ASCII. A binary file is recognised by its size alone: 80 header
// bytes, a uint32 triangle count n, then exactly 50 bytes per triangle (84 + 50 n in
// all). The header's first bytes say nothing: many binary writers start it with
// "solid", the ASCII keyword.
//
// Triangles keep their own three vertices (STL has no sharing), with the face normal
// computed from the winding, which the format defines as counter-clockwise seen from
// outside. The stored facet normal is only a fallback for degenerate triangles:
// writers often leave it zero or stale.
#include <cmath>
#include <cstring>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kTriangleBytes = 50;

float load_f32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  const std::uint32_t bits = static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
                             static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

std::uint32_t load_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

void add_triangle(Mesh& mesh, const Vec3 (&p)[3], Vec3 stored_normal) {
  Vec3 n = normalize(cross(p[1] - p[0], p[2] - p[0]));
  if (n == Vec3{0, 0, 0}) n = normalize(stored_normal);
  if (n == Vec3{0, 0, 0}) n = {0, 0, 1};
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (int k = 0; k < 3; ++k) {
    mesh.positions.push_back(p[k]);
    mesh.normals.push_back(n);
    mesh.indices.push_back(base + static_cast<std::uint32_t>(k));
  }
}

Mesh read_binary(const std::string& path, std::string_view data, std::uint32_t count,
                 const MeshLimits& limits) {
  check_triangle_limit(path, 0, count, limits);
  check_vertex_limit(path, 0, std::size_t{3} * count, limits);
  Mesh mesh;
  mesh.positions.reserve(std::size_t{3} * count);
  mesh.normals.reserve(std::size_t{3} * count);
  mesh.indices.reserve(std::size_t{3} * count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t at = kHeaderBytes + kTriangleBytes * t;
    const char* rec = data.data() + at;
    const Vec3 stored{load_f32_le(rec), load_f32_le(rec + 4), load_f32_le(rec + 8)};
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        const float v = load_f32_le(rec + 12 + 12 * k + 4 * c);
        if (!std::isfinite(v)) {
          fail(path, 0, 0,
               "triangle " + std::to_string(t) + ", vertex " + std::to_string(k) +
                   " has a non-finite coordinate (at byte " + std::to_string(at + 12 + 12 * k + 4 * c) + ")");
        }
        p[k][c] = v;
      }
    }
    add_triangle(mesh, p, stored);
  }
  return mesh;
}

// Tokens across lines, for the free-form ASCII grammar.
class TokenStream {
 public:
  TokenStream(std::string_view data, const std::string& path) : sc_(data, path) {}

  // The next token, or false at the end of the file.
  bool next(Token& out) {
    while (index_ >= tokens_.size()) {
      if (!sc_.next()) return false;
      sc_.tokens(tokens_, 0);
      index_ = 0;
    }
    out = tokens_[index_++];
    return true;
  }
  Token expect(const char* what) {
    Token t;
    if (!next(t)) fail(sc_.file(), sc_.line_number(), 0, std::string("unexpected end of file: expected ") + what);
    return t;
  }
  void expect_word(const char* word) {
    const Token t = expect(word);
    if (t.text != word) {
      sc_.fail_at(t, std::string("expected '") + word + "', got '" + std::string(t.text.substr(0, 40)) + "'");
    }
  }
  float number(const char* what) { return token_float(sc_, expect(what), what); }
  void skip_line() { index_ = tokens_.size(); }
  const LineScanner& scanner() const { return sc_; }

 private:
  LineScanner sc_;
  std::vector<Token> tokens_;
  std::size_t index_ = 0;
};

Mesh read_ascii(const std::string& path, std::string_view data, const MeshLimits& limits) {
  TokenStream ts(data, path);
  Mesh mesh;
  Token t;
  bool any_solid = false;
  while (ts.next(t)) {
    if (t.text != "solid") {
      ts.scanner().fail_at(t, std::string(any_solid ? "expected 'solid' or the end of the file"
                                                   : "expected 'solid'") +
                                  ", got '" + std::string(t.text.substr(0, 40)) + "'");
    }
    any_solid = true;
    ts.skip_line();  // the solid's name
    for (;;) {
      const Token kw = ts.expect("'facet' or 'endsolid'");
      if (kw.text == "endsolid") {
        ts.skip_line();
        break;
      }
      if (kw.text != "facet") {
        ts.scanner().fail_at(kw, "expected 'facet' or 'endsolid', got '" + std::string(kw.text.substr(0, 40)) + "'");
      }
      check_triangle_limit(path, mesh.triangle_count(), 1, limits);
      check_vertex_limit(path, mesh.positions.size(), 3, limits);
      ts.expect_word("normal");
      Vec3 stored;
      stored.x = ts.number("normal x");
      stored.y = ts.number("normal y");
      stored.z = ts.number("normal z");
      ts.expect_word("outer");
      ts.expect_word("loop");
      Vec3 p[3];
      for (auto& v : p) {
        ts.expect_word("vertex");
        v.x = ts.number("x coordinate");
        v.y = ts.number("y coordinate");
        v.z = ts.number("z coordinate");
      }
      ts.expect_word("endloop");
      ts.expect_word("endfacet");
      add_triangle(mesh, p, stored);
    }
  }
  if (!any_solid) fail(path, 0, 0, "empty STL file");
  return mesh;
}

bool starts_with_solid(std::string_view data) {
  std::size_t i = 0;
  while (i < data.size() && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
  if (data.substr(i, 5) != "solid") return false;
  return i + 5 == data.size() || data[i + 5] == ' ' || data[i + 5] == '\t' || data[i + 5] == '\r' ||
         data[i + 5] == '\n';
}

}  // namespace

std::vector<MeshPart> read_stl(const std::string& path, std::string_view data,
                               const MeshLimits& limits) {
  MeshPart part;
  std::uint64_t declared = 0, expected = 0;
  if (data.size() >= kHeaderBytes) {
    declared = load_u32_le(data.data() + 80);
    expected = kHeaderBytes + kTriangleBytes * declared;
  }
  if (data.size() >= kHeaderBytes && expected == data.size()) {
    part.mesh = read_binary(path, data, static_cast<std::uint32_t>(declared), limits);
  } else if (starts_with_solid(data)) {
    try {
      part.mesh = read_ascii(path, data, limits);
    } catch (const InputError& e) {
      if (data.size() < kHeaderBytes) throw;
      throw InputError(e.file(), e.line(), e.column(),
                       std::string(e.what()) + " (the file starts with 'solid' but is not valid ASCII STL;"
                       " as binary STL it declares " + std::to_string(declared) + " triangles, which need " +
                       std::to_string(expected) + " bytes, but it has " + std::to_string(data.size()) + ")");
    }
  } else if (data.size() < kHeaderBytes) {
    fail(path, 0, 0,
         "not an STL file: " + std::to_string(data.size()) +
             " bytes is too short for a binary STL (84-byte header) and it does not start with 'solid'");
  } else {
    fail(path, 0, 0,
         "binary STL declares " + std::to_string(declared) + " triangles, which need 84 + 50 * " +
             std::to_string(declared) + " = " + std::to_string(expected) + " bytes, but the file has " +
             std::to_string(data.size()) + " bytes (truncated or corrupt)");
  }
  std::vector<MeshPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

}  // namespace softlight::mesh_io
