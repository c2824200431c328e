#include "io/scene_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "softlight/error.hpp"

namespace softlight::scene_json {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

std::string lowered(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = lower(c);
  return out;
}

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

bool fits_float(double v) { return std::abs(v) <= static_cast<double>(std::numeric_limits<float>::max()); }

}  // namespace

std::string format_number(double v) {
  char buffer[64];
  const bool integral = std::floor(v) == v && std::abs(v) < 1e15;
  const auto result = integral ? std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 0)
                               : std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string short_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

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

std::string list_quoted(Keys keys, std::string_view last_word) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && i + 1 == keys.size()) {
      out += ' ';
      out += last_word;
      out += ' ';
    } else if (i > 0) {
      out += ", ";
    }
    out += quote(keys[i]);
  }
  return out;
}

std::string join(Keys items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " or " : ", ";
    out += items[i];
  }
  return out;
}

// Close means a small edit distance (typos: "positon"), one containing the other
// ("diffuse_colour" for "diffuse", "fov" for "fov_y") or a shared stem of four or more
// letters ("rotation" for "rotate").
std::string closest(std::string_view word, Keys candidates) {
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

bool contains(Keys keys, std::string_view key) { return std::find(keys.begin(), keys.end(), key) != keys.end(); }

Reader::Reader(std::string_view text, const std::string& name, const ParseLimits& limits)
    : name_(name), doc_(parse(text, name, limits)) {}

// ---- errors ----

void Reader::fail_at(std::size_t offset, const std::string& message) const {
  const TextPosition p = doc_.position(offset);
  throw InputError(name_, p.line, p.column, message);
}

void Reader::fail(const Node& value, const std::string& message) const { fail_at(value.offset, message); }

void Reader::fail_key(const Node& member, const std::string& message) const { fail_at(member.key_offset, message); }

std::string Reader::describe(const Node& n) const {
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

void Reader::type_error(const Node& v, std::string_view what, std::string_view expected) const {
  fail(v, quote(what) + " must be " + std::string(expected) + " (got " + describe(v) + ")");
}

void Reader::check_keys(const Node& object, Keys allowed, std::string_view where) const {
  for (std::uint32_t i = 0; i < object.count; ++i) {
    const Node& member = doc_.child(object, i);
    const std::string_view key = doc_.key(member);
    if (contains(allowed, key)) continue;
    fail_key(member, unknown_key_message(key, allowed, where));
  }
}

std::string Reader::unknown_key_message(std::string_view key, Keys allowed, std::string_view where) {
  std::string message = "unknown key " + quote(key) + " in " + std::string(where);
  const std::string suggestion = closest(key, allowed);
  if (!suggestion.empty()) return message + "; did you mean " + quote(suggestion) + "?";
  return message + "; expected " + list_quoted(allowed);
}

// ---- lint warnings ----

void Reader::warn(const Node& member, const std::string& message) const {
  const TextPosition p = doc_.position(member.key_offset);
  warnings_.push_back({p.line, p.column, message});
}

std::vector<SceneWarning> Reader::take_warnings() {
  std::stable_sort(warnings_.begin(), warnings_.end(), [](const SceneWarning& a, const SceneWarning& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  return std::move(warnings_);
}

// ---- scalars ----

const Node& Reader::object(const Node& v, std::string_view what) const {
  if (v.kind != Kind::kObject) type_error(v, what, "an object");
  return v;
}

bool Reader::boolean(const Node& v, std::string_view what) const {
  if (v.kind != Kind::kBoolean) type_error(v, what, "true or false");
  return v.boolean;
}

double Reader::number(const Node& v, std::string_view what) const {
  if (v.kind != Kind::kNumber) type_error(v, what, "a number");
  return v.number;
}

float Reader::real(const Node& v, std::string_view what) const {
  const double d = number(v, what);
  if (!fits_float(d)) fail(v, quote(what) + " is out of the float range (got " + format_number(d) + ")");
  return static_cast<float>(d);
}

float Reader::positive(const Node& v, std::string_view what) const {
  const float f = real(v, what);
  if (!(f > 0.0f)) fail(v, quote(what) + " must be positive (got " + describe(v) + ")");
  return f;
}

float Reader::between(const Node& v, std::string_view what, double lo, double hi) const {
  const float f = real(v, what);
  if (!(f >= lo && f <= hi))
    fail(v, quote(what) + " must be between " + format_number(lo) + " and " + format_number(hi) + " (got " +
                describe(v) + ")");
  return f;
}

int Reader::integer(const Node& v, std::string_view what, int lo, int hi) const {
  const double d = number(v, what);
  if (std::floor(d) != d) type_error(v, what, "an integer");
  if (!(d >= lo && d <= hi))
    fail(v, quote(what) + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + " (got " +
                describe(v) + ")");
  return static_cast<int>(d);
}

std::string_view Reader::string(const Node& v, std::string_view what) const {
  if (v.kind != Kind::kString) type_error(v, what, "a string");
  return doc_.string(v);
}

std::uint32_t Reader::seed(const Node& v) const {
  return static_cast<std::uint32_t>(integer(v, "seed", 0, std::numeric_limits<int>::max()));
}

std::size_t Reader::choice(const Node& v, std::string_view what, Keys options) const {
  if (v.kind == Kind::kString) {
    const auto it = std::find(options.begin(), options.end(), doc_.string(v));
    if (it != options.end()) return static_cast<std::size_t>(it - options.begin());
  }
  fail(v, quote(what) + " must be " + list_quoted(options) + " (got " + describe(v) + ")");
}

// ---- arrays of numbers ----

void Reader::check_element(const Node& e, std::string_view what, std::size_t i, std::string_view expected) const {
  if (e.kind != Kind::kNumber)
    fail(e, quote(what) + " must be " + std::string(expected) + " (got " + describe(e) + " at index " +
                std::to_string(i) + ")");
}

std::vector<const Node*> Reader::numbers(const Node& v, std::string_view what, std::size_t min_size,
                                         std::size_t max_size, std::string_view expected) const {
  if (v.kind != Kind::kArray) type_error(v, what, expected);
  if (v.count < min_size || v.count > max_size)
    fail(v, quote(what) + " must be " + std::string(expected) + " (got an array of " + std::to_string(v.count) +
                ")");
  std::vector<const Node*> out;
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const Node& e = doc_.child(v, i);
    check_element(e, what, i, expected);
    real(e, what);
    out.push_back(&e);
  }
  return out;
}

Vec3 Reader::vec3(const Node& v, std::string_view what) const {
  const auto e = numbers(v, what, 3, 3, "an array of 3 numbers");
  return {static_cast<float>(e[0]->number), static_cast<float>(e[1]->number), static_cast<float>(e[2]->number)};
}

Vec3 Reader::direction(const Node& v, std::string_view what) const {
  const Vec3 d = vec3(v, what);
  if (d.x == 0 && d.y == 0 && d.z == 0) fail(v, quote(what) + " must not be zero-length");
  const float len2 = dot(d, d);
  if (!(len2 >= std::numeric_limits<float>::min()) || !std::isfinite(len2))
    fail(v, quote(what) + " is too short or too long to normalize");
  return d;
}

void Reader::check_component(const Node& e, std::string_view what) const {
  if (!(e.number >= 0)) fail(e, quote(what) + " components must be >= 0 (got " + describe(e) + ")");
}

Vec3 Reader::color3(const Node& v, std::string_view what) const {
  const auto e = numbers(v, what, 3, 3, "an RGB array of 3 numbers");
  for (const Node* c : e) check_component(*c, what);
  return vec3(v, what);
}

Vec4 Reader::color34(const Node& v, std::string_view what) const {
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

}  // namespace softlight::scene_json
