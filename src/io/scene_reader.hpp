// Typed values of a scene file: numbers, ranges, vectors, colours and names read from
// a positioned JSON document (io/scene_json), each failure an InputError at the
// offending value's line and column. The schema (io/scene_file_parts.hpp) is built
// from these; `what` is always the key the value belongs to, as messages quote it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/scene_json.hpp"
#include "softlight/math.hpp"
#include "softlight/names.hpp"
#include "softlight/scene_file.hpp"

namespace softlight::scene_json {

using Keys = std::span<const std::string_view>;

// Integers as integers (1000000000), anything else as the shortest text that reads
// back as the same double (0.5, 1e+39).
std::string format_number(double v);
// Four significant digits: enough to see why a sum exceeds 1.
std::string short_number(double v);
// A string from the file, quoted for a message: control characters escaped (JSON
// strings may hold them as \u escapes), long strings cut. Bytes >= 0x80 stay: the
// parser has checked that they form valid UTF-8.
std::string quote(std::string_view s);
// "\"a\", \"b\" or \"c\""
std::string list_quoted(Keys keys, std::string_view last_word = "or");
// "a, b or c", the items as they are.
std::string join(Keys items);
// The candidate `word` was most likely meant to be, or empty when none is close.
std::string closest(std::string_view word, Keys candidates);
bool contains(Keys keys, std::string_view key);

class Reader {
 public:
  // Parses `text` (which must outlive the reader) within `limits`.
  Reader(std::string_view text, const std::string& name, const ParseLimits& limits);

  const Node& root() const { return doc_.root(); }
  const Node& child(const Node& parent, std::size_t i) const { return doc_.child(parent, i); }
  const Node* find(const Node& object, std::string_view key) const { return doc_.find(object, key); }
  std::string_view key(const Node& member) const { return doc_.key(member); }
  // The text of a string value, unchecked.
  std::string_view text(const Node& v) const { return doc_.string(v); }

  // ---- errors ----
  [[noreturn]] void fail(const Node& value, const std::string& message) const;
  // At a member's key rather than its value.
  [[noreturn]] void fail_key(const Node& member, const std::string& message) const;
  [[noreturn]] void type_error(const Node& v, std::string_view what, std::string_view expected) const;
  // The value as a message shows it: null, true, 0.5, "text", an array, an object.
  std::string describe(const Node& n) const;
  // Every key of `object` must be in `allowed`; the message offers the closest one.
  void check_keys(const Node& object, Keys allowed, std::string_view where) const;
  static std::string unknown_key_message(std::string_view key, Keys allowed, std::string_view where);

  // ---- lint warnings, at a member's key ----
  void warn(const Node& member, const std::string& message) const;
  // The warnings so far, in the order of the file.
  std::vector<SceneWarning> take_warnings();

  // ---- scalars ----
  const Node& object(const Node& v, std::string_view what) const;
  bool boolean(const Node& v, std::string_view what) const;
  double number(const Node& v, std::string_view what) const;
  // A number that must also be finite as a float (JSON numbers are finite doubles;
  // 1e39 is not a float).
  float real(const Node& v, std::string_view what) const;
  float positive(const Node& v, std::string_view what) const;
  float between(const Node& v, std::string_view what, double lo, double hi) const;
  int integer(const Node& v, std::string_view what, int lo, int hi) const;
  std::string_view string(const Node& v, std::string_view what) const;
  // A random seed: an integer 0..INT_MAX.
  std::uint32_t seed(const Node& v) const;

  // Index of the string among `options`.
  std::size_t choice(const Node& v, std::string_view what, Keys options) const;
  // The value the string names among `options`.
  template <typename Enum, std::size_t N>
  Enum choice(const Node& v, std::string_view what, std::span<const NamedValue<Enum>, N> options) const {
    std::vector<std::string_view> names;
    for (const NamedValue<Enum>& o : options) names.push_back(o.name);
    return options[choice(v, what, names)].value;
  }

  // ---- arrays of numbers ----
  // The elements of an array of `min_size`..`max_size` numbers, each finite as a
  // float; `expected` describes the shape for messages ("an array of 3 numbers").
  std::vector<const Node*> numbers(const Node& v, std::string_view what, std::size_t min_size,
                                   std::size_t max_size, std::string_view expected) const;
  Vec3 vec3(const Node& v, std::string_view what) const;
  // A direction: any non-zero length (it is normalized where it is used), but one whose
  // float squared length neither underflows nor overflows, so normalizing works.
  Vec3 direction(const Node& v, std::string_view what) const;
  // RGB, components >= 0.
  Vec3 color3(const Node& v, std::string_view what) const;
  // RGB, or RGBA with alpha in 0..1 (1 when absent).
  Vec4 color34(const Node& v, std::string_view what) const;

  // ---- members of an object ----
  // The value of `key` in `params` read by `read`, or `fallback` when absent.
  template <typename T, typename F>
  T param(const Node& params, std::string_view key, T fallback, F read) const {
    const Node* n = find(params, key);
    return n ? read(*n, key) : fallback;
  }
  // A number, or an [x, z] pair of numbers, each read by `read`.
  template <typename T, typename F>
  std::pair<T, T> pair_param(const Node& params, std::string_view key, T fallback, std::string_view expected,
                             F read) const {
    const Node* n = find(params, key);
    if (!n) return {fallback, fallback};
    if (n->kind == Kind::kNumber) {
      const T a = read(*n, key);
      return {a, a};
    }
    if (n->kind != Kind::kArray || n->count != 2) type_error(*n, key, expected);
    for (std::uint32_t i = 0; i < 2; ++i) check_element(child(*n, i), key, i, expected);
    return {read(child(*n, 0), key), read(child(*n, 1), key)};
  }

 private:
  [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const;
  // Element `i` of an array that must be `expected` must be a number.
  void check_element(const Node& e, std::string_view what, std::size_t i, std::string_view expected) const;
  void check_component(const Node& e, std::string_view what) const;

  std::string name_;
  Document doc_;
  mutable std::vector<SceneWarning> warnings_;
};

}  // namespace softlight::scene_json
