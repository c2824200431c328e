// Geomview OFF and its vertex-attribute variants: [ST][C][N]OFF. A vertex line is
// x y z, then nx ny nz (N), then r g b [a] (C), then s t (ST); a face line is the
// corner count, the 0-based corner indices and an optional face colour, which is
// ignored. One vertex or face per line, as every writer produces; '#' starts a comment.
// The 4D (4OFF), n-dimensional (nOFF) and binary variants are refused.
#include <algorithm>
#include <limits>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace {

struct Variant {
  bool texcoords = false, colors = false, normals = false;
};

// Parses the keyword, or returns false when `word` is not an OFF keyword at all.
bool parse_keyword(const LineScanner& sc, const Token& token, Variant& v) {
  std::string_view w = token.text;
  if (w.size() < 3 || w.substr(w.size() - 3) != "OFF") return false;
  w.remove_suffix(3);
  if (w.substr(0, 2) == "ST") {
    v.texcoords = true;
    w.remove_prefix(2);
  }
  if (!w.empty() && w[0] == 'C') {
    v.colors = true;
    w.remove_prefix(1);
  }
  if (!w.empty() && w[0] == 'N') {
    v.normals = true;
    w.remove_prefix(1);
  }
  if (!w.empty() && (w[0] == '4' || w[0] == 'n')) {
    sc.fail_at(token, "unsupported OFF variant '" + std::string(token.text) +
                          "' (only 3D [ST][C][N]OFF is read)");
  }
  if (!w.empty()) sc.fail_at(token, "unknown OFF keyword '" + std::string(token.text.substr(0, 40)) + "'");
  return true;
}

// The next line with tokens, or false at the end of the file.
bool next_tokens(LineScanner& sc, std::vector<Token>& tok) {
  while (sc.next()) {
    sc.tokens(tok, '#');
    if (!tok.empty()) return true;
  }
  return false;
}

}  // namespace

std::vector<MeshPart> read_off(const std::string& path, std::string_view data,
                               const MeshLimits& limits) {
  LineScanner sc(data, path);
  std::vector<Token> tok;
  if (!next_tokens(sc, tok)) fail(path, 0, 0, "empty OFF file");
  Variant variant;
  std::size_t first_count = 0;
  if (parse_keyword(sc, tok[0], variant)) {
    first_count = 1;
    if (tok.size() > 1 && tok[1].text == "BINARY") sc.fail_at(tok[1], "binary OFF is not supported");
    if (tok.size() == 1) {
      if (!next_tokens(sc, tok)) {
        fail(path, sc.line_number(), 0, "unexpected end of file: expected the vertex and face counts");
      }
      first_count = 0;
    }
  } else {
    // The keyword is optional: a file may start with the counts.
    std::int64_t unused = 0;
    if (parse_int(tok[0].text, unused) != NumberStatus::kOk) {
      sc.fail_at(tok[0], "not an OFF file: expected 'OFF' or the vertex count, got '" +
                             std::string(tok[0].text.substr(0, 40)) + "'");
    }
  }
  if (tok.size() - first_count < 2 || tok.size() - first_count > 3) {
    sc.fail_line("expected the counts: vertices faces [edges]");
  }
  const std::int64_t nv = token_int(sc, tok[first_count], "vertex count");
  const std::int64_t nf = token_int(sc, tok[first_count + 1], "face count");
  if (tok.size() - first_count == 3) token_int(sc, tok[first_count + 2], "edge count");
  if (nv < 0) sc.fail_at(tok[first_count], "the vertex count is negative");
  if (nf < 0) sc.fail_at(tok[first_count + 1], "the face count is negative");
  const auto vertex_count = static_cast<std::uint64_t>(nv);
  const auto face_count = static_cast<std::uint64_t>(nf);
  if (vertex_count > limits.max_vertices || vertex_count > std::numeric_limits<std::uint32_t>::max()) {
    sc.fail_at(tok[first_count], "the file declares " + std::to_string(nv) + " vertices, more than the limit of " +
                                     std::to_string(limits.max_vertices) + " (MeshLimits::max_vertices)");
  }
  if (face_count > limits.max_triangles) {
    sc.fail_at(tok[first_count + 1], "the file declares " + std::to_string(nf) + " faces, more than the limit of " +
                                         std::to_string(limits.max_triangles) + " triangles (MeshLimits::max_triangles)");
  }
  // A vertex line takes at least 6 bytes ("0 0 0\n"), a face line 8 ("3 0 1 2\n").
  std::uint64_t vertex_bytes = 0, face_bytes = 0;
  if (!checked_mul(vertex_count, 6, vertex_bytes) || !checked_mul(face_count, 8, face_bytes) ||
      face_bytes > sc.remaining() + 1 || vertex_bytes > sc.remaining() + 1 - face_bytes) {
    sc.fail_line("the counts declare " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                 " faces, more than the remaining " + std::to_string(sc.remaining()) +
                 " bytes can hold (truncated or corrupt file)");
  }

  MeshPart part;
  Mesh& mesh = part.mesh;
  mesh.positions.reserve(vertex_count);
  if (variant.normals) mesh.normals.reserve(vertex_count);
  if (variant.colors) mesh.colors.reserve(vertex_count);
  if (variant.texcoords) mesh.texcoords.reserve(vertex_count);
  const std::size_t fixed = 3 + (variant.normals ? 3 : 0) + (variant.texcoords ? 2 : 0);
  bool colours_above_one = false;
  for (std::uint64_t i = 0; i < vertex_count; ++i) {
    if (!next_tokens(sc, tok)) {
      fail(path, sc.line_number(), 0,
           "unexpected end of file: read " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    }
    const std::size_t colour_count = tok.size() - std::min(tok.size(), fixed);
    const bool ok = tok.size() >= fixed &&
                    (variant.colors ? (colour_count == 3 || colour_count == 4) : colour_count == 0);
    if (!ok) {
      sc.fail_line("vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) + " numbers; expected " +
                   std::to_string(fixed) + (variant.colors ? " plus 3 or 4 colour components" : ""));
    }
    std::size_t k = 0;
    mesh.positions.push_back({token_float(sc, tok[k], "x coordinate"), token_float(sc, tok[k + 1], "y coordinate"),
                              token_float(sc, tok[k + 2], "z coordinate")});
    k += 3;
    if (variant.normals) {
      mesh.normals.push_back(normalize({token_float(sc, tok[k], "normal x"), token_float(sc, tok[k + 1], "normal y"),
                                        token_float(sc, tok[k + 2], "normal z")}));
      k += 3;
    }
    if (variant.colors) {
      Vec4 c{0, 0, 0, 1};
      for (std::size_t j = 0; j < colour_count; ++j) {
        c[static_cast<int>(j)] = token_float(sc, tok[k + j], "colour component");
        if (c[static_cast<int>(j)] < 0) sc.fail_at(tok[k + j], "colour components must be >= 0");
        if (c[static_cast<int>(j)] > 1) colours_above_one = true;
      }
      mesh.colors.push_back(c);
      k += colour_count;
    }
    if (variant.texcoords) mesh.texcoords.push_back({token_float(sc, tok[k], "s"), token_float(sc, tok[k + 1], "t")});
  }
  // Geomview specifies colours in [0, 1]; many writers (MeshLab among them) use 0..255.
  if (colours_above_one) {
    for (Vec4& c : mesh.colors) c = c * (1.0f / 255.0f);
  }

  std::vector<std::uint32_t> polygon;
  std::size_t triangles = 0;
  for (std::uint64_t i = 0; i < face_count; ++i) {
    if (!next_tokens(sc, tok)) {
      fail(path, sc.line_number(), 0,
           "unexpected end of file: read " + std::to_string(i) + " of " + std::to_string(nf) + " faces");
    }
    const std::int64_t n = token_int(sc, tok[0], "corner count");
    if (n < 3) sc.fail_at(tok[0], "face has " + std::to_string(n) + " vertices; a face needs at least 3");
    if (static_cast<std::uint64_t>(n) > tok.size() - 1) {
      sc.fail_at(tok[0], "face declares " + std::to_string(n) + " vertices but lists " +
                             std::to_string(tok.size() - 1));
    }
    if (tok.size() - 1 - static_cast<std::size_t>(n) > 4) {
      sc.fail_at(tok[static_cast<std::size_t>(n) + 1], "too many numbers after the face's corners");
    }
    check_triangle_limit(path, triangles, static_cast<std::size_t>(n) - 2, limits);
    triangles += static_cast<std::size_t>(n) - 2;
    polygon.clear();
    for (std::int64_t j = 1; j <= n; ++j) {
      const Token& t = tok[static_cast<std::size_t>(j)];
      const std::int64_t idx = token_int(sc, t, "vertex index");
      if (idx < 0) sc.fail_at(t, "vertex index " + std::to_string(idx) + " is negative");
      if (static_cast<std::uint64_t>(idx) >= vertex_count) {
        sc.fail_at(t, "vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(nv) +
                          " vertices; OFF indices start at 0)");
      }
      polygon.push_back(static_cast<std::uint32_t>(idx));
    }
    append_fan(mesh.indices, polygon.data(), polygon.size());
  }
  for (const Vec3& n : mesh.normals) {
    if (n == Vec3{0, 0, 0}) {
      mesh.normals.clear();  // unusable: regenerate them all
      break;
    }
  }
  std::vector<MeshPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

}  // namespace softlight::mesh_io
