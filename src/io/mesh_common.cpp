// Helpers shared by the mesh readers: checked file reading, line scanning with
// positions, strict number parsing, limits and path containment.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>

#include "io/mesh_readers.hpp"

namespace softlight::mesh_io {

namespace fs = std::filesystem;

void fail(const std::string& file, int line, int column, const std::string& message) {
  throw InputError(file, line, column, message);
}

std::string read_file_checked(const std::string& path, std::size_t max_bytes, const char* what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    fail(path, 0, 0, std::string("cannot open ") + what + " file: no such file");
  }
  if (ec) fail(path, 0, 0, std::string("cannot open ") + what + " file: " + ec.message());
  if (fs::is_directory(status)) {
    fail(path, 0, 0, std::string("is a directory, not a ") + what + " file");
  }
  // Devices and pipes have no size to check and may never end (/dev/zero).
  if (!fs::is_regular_file(status)) {
    fail(path, 0, 0, std::string("is not a regular file (a device, pipe or socket)"));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) fail(path, 0, 0, std::string("cannot read ") + what + " file size: " + ec.message());
  if (size > max_bytes) {
    fail(path, 0, 0,
         std::string(what) + " file is " + std::to_string(size) + " bytes, more than the limit of " +
             std::to_string(max_bytes) + " bytes");
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) fail(path, 0, 0, std::string("cannot open ") + what + " file: " + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), file.get());
  if (got != bytes.size()) {
    fail(path, 0, 0,
         std::string("cannot read ") + what + " file: got " + std::to_string(got) + " of " +
             std::to_string(size) + " bytes");
  }
  return bytes;
}

// ---- LineScanner ----------------------------------------------------------------------

LineScanner::LineScanner(std::string_view data, std::string file, std::size_t start, int first_line)
    : data_(data), file_(std::move(file)), pos_(start), line_number_(first_line - 1) {
  // A UTF-8 byte order mark (written by some Windows tools) is not part of the text.
  if (pos_ == 0 && data_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
}

bool LineScanner::next() {
  if (pos_ >= data_.size()) return false;
  std::size_t end = pos_;
  while (end < data_.size() && data_[end] != '\n' && data_[end] != '\r') ++end;
  line_ = data_.substr(pos_, end - pos_);
  ++line_number_;
  if (end < data_.size()) {
    end += (data_[end] == '\r' && end + 1 < data_.size() && data_[end + 1] == '\n') ? 2 : 1;
  }
  pos_ = end;
  for (std::size_t i = 0; i < line_.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(line_[i]);
    if ((c < 0x20 && c != '\t') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      fail(file_, line_number_, static_cast<int>(i) + 1,
           std::string(c == 0 ? "NUL byte" : "control character ") + (c == 0 ? "" : hex) +
               " in text (a binary or corrupt file?)");
    }
  }
  return true;
}

void LineScanner::tokens(std::vector<Token>& out, char comment) const {
  out.clear();
  std::string_view text = line_;
  if (comment != 0) {
    const std::size_t hash = text.find(comment);
    if (hash != std::string_view::npos) text = text.substr(0, hash);
  }
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    if (i >= text.size()) break;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    out.push_back({text.substr(start, i - start), static_cast<int>(start) + 1});
  }
}

std::string_view LineScanner::rest_after(const Token& token) const {
  std::size_t start = static_cast<std::size_t>(token.column - 1) + token.text.size();
  std::size_t end = line_.size();
  while (start < end && (line_[start] == ' ' || line_[start] == '\t')) ++start;
  while (end > start && (line_[end - 1] == ' ' || line_[end - 1] == '\t')) --end;
  return line_.substr(start, end - start);
}

void LineScanner::fail_at(const Token& token, const std::string& message) const {
  fail(file_, line_number_, token.column, message);
}

void LineScanner::fail_line(const std::string& message) const {
  fail(file_, line_number_, 0, message);
}

// ---- numbers --------------------------------------------------------------------------

namespace {

std::string_view strip_plus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

std::string describe_status(NumberStatus status, std::string_view text, const char* what) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string quoted(1, '\'');
  quoted.append(text.substr(0, 40));
  quoted += '\'';
  switch (status) {
    case NumberStatus::kMalformed:
      return std::string("expected a number for the ") + what + ", got " + quoted;
    case NumberStatus::kNonFinite:
      return std::string("the ") + what + " " + quoted + " is not a finite number";
    case NumberStatus::kOutOfRange:
      return std::string("the ") + what + " " + quoted + " is out of range";
    case NumberStatus::kOk:
      break;
  }
  return {};
}

}  // namespace

NumberStatus parse_double(std::string_view text, double& out) {
  text = strip_plus(text);
  if (text.empty()) return NumberStatus::kMalformed;
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc{} || ptr != text.data() + text.size()) return NumberStatus::kMalformed;
  if (!std::isfinite(value)) return NumberStatus::kNonFinite;
  out = value;
  return NumberStatus::kOk;
}

NumberStatus parse_float(std::string_view text, float& out) {
  double value = 0;
  const NumberStatus status = parse_double(text, value);
  if (status != NumberStatus::kOk) return status;
  if (std::fabs(value) > static_cast<double>(std::numeric_limits<float>::max())) {
    return NumberStatus::kOutOfRange;
  }
  out = static_cast<float>(value);
  return NumberStatus::kOk;
}

NumberStatus parse_int(std::string_view text, std::int64_t& out) {
  text = strip_plus(text);
  if (text.empty()) return NumberStatus::kMalformed;
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc{} || ptr != text.data() + text.size()) return NumberStatus::kMalformed;
  out = value;
  return NumberStatus::kOk;
}

float token_float(const LineScanner& scanner, const Token& token, const char* what) {
  float value = 0;
  const NumberStatus status = parse_float(token.text, value);
  if (status != NumberStatus::kOk) scanner.fail_at(token, describe_status(status, token.text, what));
  return value;
}

std::int64_t token_int(const LineScanner& scanner, const Token& token, const char* what) {
  std::int64_t value = 0;
  const NumberStatus status = parse_int(token.text, value);
  if (status != NumberStatus::kOk) scanner.fail_at(token, describe_status(status, token.text, what));
  return value;
}

// ---- meshes and limits ---------------------------------------------------------------

void append_fan(std::vector<std::uint32_t>& indices, const std::uint32_t* corners, std::size_t n) {
  for (std::size_t i = 1; i + 1 < n; ++i) {
    indices.push_back(corners[0]);
    indices.push_back(corners[i]);
    indices.push_back(corners[i + 1]);
  }
}

namespace {

// Refuses `more` items on top of `have` past `limit`, naming what they are and the field
// of MeshLimits that sets it.
void check_limit(const std::string& file, std::size_t have, std::size_t more, std::size_t limit,
                 const char* what, const char* field) {
  if (more > limit || have > limit - more)
    fail(file, 0, 0,
         "the model has more than " + std::to_string(limit) + " " + what + " (MeshLimits::" + field + ")");
}

}  // namespace

void check_triangle_limit(const std::string& file, std::size_t have, std::size_t more,
                          const MeshLimits& limits) {
  check_limit(file, have, more, limits.max_triangles, "triangles", "max_triangles");
}

void check_vertex_limit(const std::string& file, std::size_t have, std::size_t more,
                        const MeshLimits& limits) {
  check_limit(file, have, more, limits.max_vertices, "vertices", "max_vertices");
}

bool checked_mul(std::uint64_t a, std::uint64_t b, std::uint64_t& out) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a) return false;
  out = a * b;
  return true;
}

// ---- paths ----------------------------------------------------------------------------

namespace {

std::string forward_slashes(std::string_view path) {
  std::string out(path);
  for (char& c : out) {
    if (c == '\\') c = '/';
  }
  return out;
}

fs::path folder_of(const std::string& file) {
  fs::path dir = fs::path(file).parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

// True when `inner` equals `outer` or lies below it; both must be canonical.
bool is_within(const fs::path& outer, const fs::path& inner) {
  auto o = outer.begin();
  auto i = inner.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *o != *i) return false;
  }
  return true;
}

}  // namespace

std::string absolute_path_in(const std::string& base_dir, std::string_view path) {
  fs::path p(forward_slashes(path));
  if (p.is_relative()) p = fs::path(base_dir) / p;
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  if (ec) abs = p;
  return abs.lexically_normal().string();
}

std::string resolve_inside(const std::string& referrer, const std::string& reference,
                           const std::string& describe, int line, int column) {
  const std::string quoted = describe + " '" + reference.substr(0, 200) + "'";
  if (reference.empty()) fail(referrer, line, column, describe + " is empty");
  for (char c : reference) {
    if (static_cast<unsigned char>(c) < 0x20) fail(referrer, line, column, describe + " contains a control character");
  }
  if (reference.find(':') != std::string::npos) {
    fail(referrer, line, column,
         quoted + " is a URL or has a drive letter; only relative paths inside the model's "
                  "folder are read");
  }
  const std::string slashed = forward_slashes(reference);
  if (slashed[0] == '/') {
    fail(referrer, line, column,
         quoted + " is an absolute path; only relative paths inside the model's folder are read");
  }
  const fs::path relative = fs::path(slashed).lexically_normal();
  if (!relative.empty() && *relative.begin() == "..") {
    fail(referrer, line, column, quoted + " points outside the model's folder");
  }
  const fs::path folder = folder_of(referrer);
  const fs::path target = folder / relative;
  std::error_code ec;
  const fs::path canonical_folder = fs::weakly_canonical(folder, ec);
  const fs::path canonical_target = ec ? fs::path() : fs::weakly_canonical(target, ec);
  // A symbolic link inside the folder may still lead out of it.
  if (ec || !is_within(canonical_folder, canonical_target)) {
    fail(referrer, line, column, quoted + " points outside the model's folder");
  }
  if (fs::equivalent(target, referrer, ec) && !ec) {
    fail(referrer, line, column, quoted + " refers to the model file itself");
  }
  return target.string();
}

}  // namespace softlight::mesh_io
