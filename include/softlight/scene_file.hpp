// The scene file format (JSON), documented in docs/scene-format.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace softlight {

// Limits of the reader (docs/scene-format.md); input beyond one is an InputError.
constexpr std::size_t kMaxSceneFileBytes = std::size_t{64} << 20;  // 64 MiB of text
constexpr int kMaxSceneNesting = 64;              // arrays and objects inside each other
constexpr std::size_t kMaxSceneObjects = 100000;  // entries of "objects"
constexpr std::size_t kMaxSceneLights = 4096;     // entries of "lights"

struct SceneFile {
  Scene scene;
  RenderOptions options;  // from "image" and "shading"; defaults where the file is silent
};

// Reads and validates a scene file. Relative paths inside it (meshes, textures) resolve
// against the file's folder. Throws InputError with the file, line and column of the
// offending value for malformed JSON, unknown keys (with a did-you-mean suggestion),
// wrong types, out-of-range values and meshes that fail to load.
// `gamma`, when given, is the output encoding the caller will use instead of the
// file's (a command-line override): colour maps are decoded from sRGB for an sRGB
// output and used as stored for a linear one.
SceneFile load_scene_file(const std::string& path, std::optional<Gamma> gamma = {});

// The same from text: `name` is used in messages, `base_dir` resolves relative paths.
SceneFile parse_scene(const std::string& text, const std::string& name, const std::string& base_dir,
                      std::optional<Gamma> gamma = {});

}  // namespace softlight
