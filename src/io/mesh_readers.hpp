// Internal interface between load_model (mesh_import.cpp) and the per-format readers.
//
// Every reader receives the whole file in memory (its size already checked against
// MeshLimits::max_file_bytes) and returns parts whose meshes may still lack normals;
// load_model then generates normals, validates, drops empty parts and computes bounds.
// Readers throw InputError naming `path` and, for line-based text, the 1-based line and
// column of the offending token.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"

namespace softlight::mesh_io {

// ---- reading files ---------------------------------------------------------------

// Reads a regular file whole after checking that it exists, is not a directory or a
// device, and is at most `max_bytes` long. `what` names the file in messages ("mesh",
// "material library", "buffer").
std::string read_file_checked(const std::string& path, std::size_t max_bytes,
                              const char* what);

// ---- text scanning ---------------------------------------------------------------

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message);

// One whitespace-separated token and the 1-based column of its first byte.
struct Token {
  std::string_view text;
  int column = 0;
};

// Splits text into lines (LF, CRLF or lone CR), numbering them from 1. Every line is
// checked for control characters: a NUL, vertical tab, form feed or other C0 byte
// other than tab is an error with its line and column, since such bytes mean a binary
// or corrupt file and would otherwise be silently treated as part of a token. A UTF-8
// byte order mark at the start of the data is skipped.
class LineScanner {
 public:
  LineScanner(std::string_view data, std::string file, std::size_t start = 0, int first_line = 1);
  // Advances to the next line; false at the end of the data.
  bool next();
  std::string_view line() const { return line_; }
  int line_number() const { return line_number_; }
  const std::string& file() const { return file_; }
  // Offset of the byte after the current line's terminator, and the bytes from there on.
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  // Replaces `out` with the tokens of the current line, split on spaces and tabs. With
  // `comment` non-zero, the text from that character on is dropped first.
  void tokens(std::vector<Token>& out, char comment = 0) const;
  // The text of the line after the first token, trimmed (names that may hold spaces).
  std::string_view rest_after(const Token& token) const;
  [[noreturn]] void fail_at(const Token& token, const std::string& message) const;
  [[noreturn]] void fail_line(const std::string& message) const;

 private:
  std::string_view data_;
  std::string file_;
  std::size_t pos_ = 0;
  std::string_view line_;
  int line_number_ = 0;
};

// Strict number parsing: the whole token must be the number (an optional leading '+'
// is allowed). Floats must be finite and within float range, so "1e999", "nan" and
// "inf" are errors; so is "1e-999", which is outside even double range (values that
// merely underflow float, like 1e-50, become 0 or a subnormal). Integers must fit in
// int64.
enum class NumberStatus { kOk, kMalformed, kNonFinite, kOutOfRange };
NumberStatus parse_float(std::string_view text, float& out);
NumberStatus parse_double(std::string_view text, double& out);
NumberStatus parse_int(std::string_view text, std::int64_t& out);
// The same, throwing InputError at the token for anything but kOk; `what` names the
// value ("x coordinate", "vertex index") in the message.
float token_float(const LineScanner& scanner, const Token& token, const char* what);
std::int64_t token_int(const LineScanner& scanner, const Token& token, const char* what);

// ---- building meshes -------------------------------------------------------------

// Appends the triangles of a convex polygon as a fan around its first corner:
// (c0, c1, c2), (c0, c2, c3), ... Counter-clockwise polygons give counter-clockwise
// triangles. Non-convex polygons may come out with overlapping or missing area.
void append_fan(std::vector<std::uint32_t>& indices, const std::uint32_t* corners, std::size_t n);

// Throws InputError when `count` more triangles or vertices would exceed the limits.
void check_triangle_limit(const std::string& file, std::size_t have, std::size_t more,
                          const MeshLimits& limits);
void check_vertex_limit(const std::string& file, std::size_t have, std::size_t more,
                        const MeshLimits& limits);

// a * b, or false when it overflows 64 bits.
bool checked_mul(std::uint64_t a, std::uint64_t b, std::uint64_t& out);

// Converts `path` to an absolute, lexically normalized path string, resolving a
// relative one against `base_dir`. Backslashes are taken as separators (MTL files from
// Windows tools write them).
std::string absolute_path_in(const std::string& base_dir, std::string_view path);

// Resolves a file reference made by a model file (an OBJ mtllib, a glTF buffer URI)
// relative to the folder of `referrer`, refusing references that leave that folder
// (absolute paths, "..", URI schemes, symbolic links pointing outside) or that name
// `referrer` itself. `describe` is put in front of the message ("mtllib", "buffers[0].uri").
std::string resolve_inside(const std::string& referrer, const std::string& reference,
                           const std::string& describe, int line, int column);

// ---- the readers -------------------------------------------------------------------

std::vector<MeshPart> read_obj(const std::string& path, std::string_view data,
                               const MeshLimits& limits);
std::vector<MeshPart> read_ply(const std::string& path, std::string_view data,
                               const MeshLimits& limits);
std::vector<MeshPart> read_stl(const std::string& path, std::string_view data,
                               const MeshLimits& limits);
std::vector<MeshPart> read_off(const std::string& path, std::string_view data,
                               const MeshLimits& limits);
// `binary` selects the .glb container; otherwise `data` is the JSON of a .gltf file.
std::vector<MeshPart> read_gltf(const std::string& path, std::string_view data,
                                const MeshLimits& limits, bool binary);

}  // namespace softlight::mesh_io
