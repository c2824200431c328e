#include "tools/scene_vary.hpp"

#include <nlohmann/json.hpp>

#include "softlight/error.hpp"

namespace softlight {

Variation parse_variation(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--vary needs KEY=V1,V2,... (got '" + spec + "')");
  Variation v;
  v.key = spec.substr(0, eq);
  std::string current;
  int depth = 0;
  for (std::size_t i = eq + 1; i < spec.size(); ++i) {
    char c = spec[i];
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      v.values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  v.values.push_back(current);
  for (const std::string& value : v.values)
    if (value.empty()) throw InputError("--vary " + v.key + " has an empty value");
  return v;
}

std::string vary_scene_text(const std::string& text, const std::string& name, const std::string& path,
                            const std::string& value) {
  nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) throw InputError(name, 0, 0, "not a JSON scene file");
  std::string full = path;
  if (path == "shading") full = "shading.mode";
  if (path == "reflection") full = "shading.reflection";
  if (path == "viewer") full = "shading.viewer";

  nlohmann::json* node = &doc;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = full.find('.', start);
    std::string part = full.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--vary key '" + path + "' has an empty part");
    if (node->is_array()) {
      std::size_t index = 0;
      try {
        std::size_t used = 0;
        index = std::stoul(part, &used);
        if (used != part.size()) throw std::invalid_argument(part);
      } catch (const std::exception&) {
        throw InputError(name, 0, 0, "--vary key '" + path + "': '" + part + "' is not an array index");
      }
      if (index >= node->size())
        throw InputError(name, 0, 0, "--vary key '" + path + "': index " + part + " is past the end of the array");
      node = &(*node)[index];
    } else if (node->is_object() || node->is_null()) {
      node = &(*node)[part];
    } else {
      throw InputError(name, 0, 0, "--vary key '" + path + "': '" + part + "' is inside a value that is not an object");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
  *node = parsed.is_discarded() ? nlohmann::json(value) : parsed;
  return doc.dump(2);
}

}  // namespace softlight
