// Variants of a scene file for contact sheets (softlight compare --vary KEY=V1,V2,...).
#pragma once

#include <string>
#include <vector>

namespace softlight {

// Splits "KEY=V1,V2,..." into the key and its values. Commas inside [ ] or { } belong to
// the value, so "lights.0.diffuse=[1,0,0],[0,1,0]" gives two array values. Throws
// InputError for a missing '=', an empty key or no values.
struct Variation {
  std::string key;
  std::vector<std::string> values;
};
Variation parse_variation(const std::string& spec);

// Returns the scene file text with the value at `path` replaced. The path is a dotted
// list of object keys and array indices ("materials.red.shininess", "lights.0.cutoff");
// the shorthands "shading", "reflection" and "viewer" mean "shading.mode",
// "shading.reflection" and "shading.viewer". `value` is JSON ("64", "[1, 0, 0]",
// "true"); anything that is not valid JSON is taken as a string ("flat"). Missing
// object keys on the path are created; a missing array index is an InputError naming
// `name`.
std::string vary_scene_text(const std::string& text, const std::string& name, const std::string& path,
                            const std::string& value);

}  // namespace softlight
