#include "io/scene_json.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numeric>

#include "softlight/error.hpp"

namespace softlight::scene_json {

TextPosition position_in(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  TextPosition p;
  p.line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n');
  p.column = static_cast<int>(offset - (line_start == std::string_view::npos ? 0 : line_start + 1)) + 1;
  return p;
}

const Node* Document::find(const Node& object, std::string_view key) const {
  if (object.kind != Kind::kObject) return nullptr;
  for (std::uint32_t i = 0; i < object.count; ++i) {
    const Node& member = nodes_[object.first + i];
    if (this->key(member) == key) return &member;
  }
  return nullptr;
}

TextPosition Document::position(std::size_t offset) const { return position_in(text_, offset); }

// Receives nlohmann's SAX events in text order. Every event stands for exactly one
// token (separators ',' and ':' produce none), so the token's start is the first byte
// after the previous token that is not whitespace or a separator. The parser has
// already checked the token's syntax when the event arrives, so the scan below only
// needs to find where it ends, not to validate it.
class Builder final : public nlohmann::json_sax<nlohmann::json> {
 public:
  Builder(std::string_view text, const std::string& name, const ParseLimits& limits, Document& doc)
      : text_(text), name_(name), limits_(limits), doc_(doc) {
    doc_.text_ = text;
    // nlohmann skips a UTF-8 byte order mark at the start; so must the scan.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") cursor_ = 3;
  }

  bool null() override {
    push(scalar(Kind::kNull));
    return true;
  }
  bool boolean(bool value) override {
    Node n = scalar(Kind::kBoolean);
    n.boolean = value;
    push(n);
    return true;
  }
  bool number_integer(number_integer_t value) override { return number(static_cast<double>(value)); }
  bool number_unsigned(number_unsigned_t value) override { return number(static_cast<double>(value)); }
  bool number_float(number_float_t value, const string_t&) override { return number(value); }
  bool string(string_t& value) override {
    Node n = scalar(Kind::kString);
    n.first = static_cast<std::uint32_t>(doc_.pool_.size());
    n.count = static_cast<std::uint32_t>(value.size());
    doc_.pool_ += value;
    push(n);
    return true;
  }
  // Only the binary formats (CBOR, MessagePack, ...) produce these, never JSON text.
  bool binary(binary_t&) override { return false; }

  bool start_object(std::size_t) override {
    open(Kind::kObject);
    return true;
  }
  bool key(string_t& value) override {
    key_offset_ = static_cast<std::uint32_t>(next_token());
    key_begin_ = static_cast<std::uint32_t>(doc_.pool_.size());
    key_size_ = static_cast<std::uint32_t>(value.size());
    doc_.pool_ += value;
    return true;
  }
  bool end_object() override {
    next_token();
    close();
    return true;
  }
  bool start_array(std::size_t) override {
    open(Kind::kArray);
    return true;
  }
  bool end_array() override {
    next_token();
    close();
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    // 406: a number too large for a double ("1e400"). The parser reports the offset
    // after it; the number's own start is more useful, and the token is complete.
    if (ex.id == 406) fail(next_token(), "number " + last_token + " is out of range");
    // `position` counts the bytes read, the offending one included.
    fail(position > 0 ? position - 1 : 0, strip_prefix(ex.what()));
  }

  void finish() {
    // A strict parse that returned true has exactly one root value.
    doc_.nodes_.push_back(stack_.back());
    stack_.clear();
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
    const TextPosition p = position_in(text_, offset);
    throw InputError(name_, p.line, p.column, message);
  }

  // "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error ..."
  // keeps only what follows the position, which we report in our own form.
  static std::string strip_prefix(const std::string& what) {
    const std::size_t at = what.find("parse error");
    if (at == std::string::npos) return what;
    const std::size_t colon = what.find(": ", at);
    const std::string message = colon == std::string::npos ? what : what.substr(colon + 2);
    // "last read: '...'" quotes the raw input, which may be invalid UTF-8 (the very
    // error being reported); such bytes are shown as \xNN.
    std::string out;
    for (char c : message) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x80) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\x%02X", u);
        out += buffer;
      } else {
        out += c;
      }
    }
    return out;
  }

  static bool is_skipped(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':';
  }
  static bool is_number_char(char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  }

  // Returns the offset of the next token and moves the cursor past it.
  std::size_t next_token() {
    const std::size_t n = text_.size();
    while (cursor_ < n && is_skipped(text_[cursor_])) ++cursor_;
    const std::size_t start = cursor_;
    if (cursor_ >= n) return start;
    switch (text_[cursor_]) {
      case '{': case '}': case '[': case ']':
        cursor_ += 1;
        break;
      case '"':
        ++cursor_;
        while (cursor_ < n && text_[cursor_] != '"') cursor_ += text_[cursor_] == '\\' ? 2 : 1;
        cursor_ += 1;
        break;
      case 't': case 'n':
        cursor_ += 4;
        break;
      case 'f':
        cursor_ += 5;
        break;
      default:
        while (cursor_ < n && is_number_char(text_[cursor_])) ++cursor_;
        break;
    }
    cursor_ = std::min(cursor_, n);
    return start;
  }

  Node scalar(Kind kind) {
    Node n;
    n.kind = kind;
    n.offset = static_cast<std::uint32_t>(next_token());
    return n;
  }

  bool number(double value) {
    Node n = scalar(Kind::kNumber);
    n.number = value;
    push(n);
    return true;
  }

  void push(Node n) {
    if (++values_ > limits_.max_values)
      fail(n.offset, "more than " + std::to_string(limits_.max_values) + " values in the file");
    if (!open_.empty() && stack_[open_.back() - 1].kind == Kind::kObject) {
      n.key_offset = key_offset_;
      n.key_begin = key_begin_;
      n.key_size = key_size_;
    }
    stack_.push_back(n);
  }

  void open(Kind kind) {
    Node n = scalar(kind);
    if (open_.size() + 1 > limits_.max_depth)
      fail(n.offset, "arrays and objects are nested deeper than " + std::to_string(limits_.max_depth) +
                         " levels");
    push(n);
    open_.push_back(stack_.size());
  }

  void close() {
    const std::size_t first_child = open_.back();
    open_.pop_back();
    Node& container = stack_[first_child - 1];
    const std::size_t count = stack_.size() - first_child;
    if (container.kind == Kind::kObject) check_duplicates(first_child, count);
    container.first = static_cast<std::uint32_t>(doc_.nodes_.size());
    container.count = static_cast<std::uint32_t>(count);
    doc_.nodes_.insert(doc_.nodes_.end(), std::make_move_iterator(stack_.begin() + first_child),
                       std::make_move_iterator(stack_.end()));
    stack_.resize(first_child);
  }

  // Sorting by (key, position) puts repeats of a key right after its first use; the
  // error names the repeat that comes first in the text. O(n log n), so a "materials"
  // table with many entries stays cheap.
  void check_duplicates(std::size_t first_child, std::size_t count) {
    if (count < 2) return;
    std::vector<std::uint32_t> order(count);
    std::iota(order.begin(), order.end(), static_cast<std::uint32_t>(first_child));
    auto key_of = [&](std::uint32_t i) { return doc_.key(stack_[i]); };
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      const int c = key_of(a).compare(key_of(b));
      return c != 0 ? c < 0 : stack_[a].key_offset < stack_[b].key_offset;
    });
    const Node* repeat = nullptr;
    for (std::size_t i = 1; i < count; ++i) {
      const Node& n = stack_[order[i]];
      if (key_of(order[i]) == key_of(order[i - 1]) && (!repeat || n.key_offset < repeat->key_offset))
        repeat = &n;
    }
    if (repeat) fail(repeat->key_offset, "duplicate key \"" + std::string(doc_.key(*repeat)) + "\"");
  }

  std::string_view text_;
  const std::string& name_;
  const ParseLimits& limits_;
  Document& doc_;
  std::size_t cursor_ = 0;
  std::size_t values_ = 0;
  // Values whose container is still open, in text order; open_ holds, per open
  // container, the stack index of its first child (the container sits just before).
  std::vector<Node> stack_;
  std::vector<std::size_t> open_;
  std::uint32_t key_offset_ = 0, key_begin_ = 0, key_size_ = 0;  // the last key read
};

Document parse(std::string_view text, const std::string& name, const ParseLimits& limits) {
  if (text.size() > limits.max_bytes)
    throw InputError(name, 0, 0,
                     "file is larger than " + std::to_string(limits.max_bytes) + " bytes (" +
                         std::to_string(text.size()) + " bytes)");
  Document doc;
  Builder builder(text, name, limits, doc);
  // Strict: trailing content after the value is an error. Comments are not JSON.
  if (!nlohmann::json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                                 /*strict=*/true, /*ignore_comments=*/false))
    throw InputError(name, 0, 0, "malformed JSON");  // unreachable: parse_error throws
  builder.finish();
  return doc;
}

}  // namespace softlight::scene_json
