// A read-only JSON document that remembers where every value and key starts in the
// source text, so the scene reader can report file:line:col for each problem.
//
// nlohmann::json does the parsing (syntax, escapes, UTF-8, number conversion); its own
// DOM keeps no positions, so its SAX interface drives a builder of ours. The builder
// finds each token's byte offset by scanning the (already validated) text alongside the
// parser, and also refuses duplicate keys and excessive nesting or size, which a plain
// DOM would accept silently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace softlight::scene_json {

enum class Kind : std::uint8_t { kNull, kBoolean, kNumber, kString, kArray, kObject };

// One value, 40 bytes. The children of an array or object are stored contiguously in
// the document, so an element is found by index; an object's children carry their keys.
struct Node {
  Kind kind = Kind::kNull;
  bool boolean = false;
  std::uint32_t offset = 0;      // byte offset of the value's first character
  std::uint32_t key_offset = 0;  // object members: byte offset of the key's opening quote
  std::uint32_t key_begin = 0;   // object members: the key, as a range of the string pool
  std::uint32_t key_size = 0;
  std::uint32_t first = 0;  // strings: pool range; arrays and objects: children range
  std::uint32_t count = 0;
  double number = 0;  // numbers (integers are converted, exactly up to 2^53)
};

// 1-based; the column counts bytes, so a tab or a multi-byte UTF-8 character is
// counted as it is stored.
struct TextPosition {
  int line = 1;
  int column = 1;
};

struct ParseLimits {
  std::size_t max_bytes = std::size_t{64} << 20;
  std::size_t max_depth = 64;             // arrays and objects nested inside each other
  std::size_t max_values = std::size_t{1} << 23;  // every value and container counted
};

class Document {
 public:
  const Node& root() const { return nodes_.back(); }
  const Node& child(const Node& parent, std::size_t i) const { return nodes_[parent.first + i]; }
  std::string_view string(const Node& n) const {
    return std::string_view(pool_).substr(n.first, n.count);
  }
  std::string_view key(const Node& member) const {
    return std::string_view(pool_).substr(member.key_begin, member.key_size);
  }
  // The member named `key`, or nullptr. Keys are unique: the parser refuses duplicates.
  const Node* find(const Node& object, std::string_view key) const;
  // Position of a byte offset in the text (offsets past the end map to just after it).
  TextPosition position(std::size_t offset) const;

 private:
  friend class Builder;
  std::string_view text_;
  std::vector<Node> nodes_;  // children before their parents; the root last
  std::string pool_;         // every string value and key, decoded, back to back
};

// Parses `text`, which must outlive the document. Throws InputError(name, line, column,
// message) for malformed JSON (at the syntax error), duplicate keys (at the second
// one), nesting deeper or files larger than the limits.
Document parse(std::string_view text, const std::string& name, const ParseLimits& limits = {});

// Converts a byte offset in `text` to a 1-based line and byte column.
TextPosition position_in(std::string_view text, std::size_t offset);

}  // namespace softlight::scene_json
