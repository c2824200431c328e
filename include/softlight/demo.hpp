// Built-in demo scenes: the main job runs on these with no input files.
#pragma once

#include <string>
#include <vector>

#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace softlight {

struct DemoScene {
  std::string name;
  std::string description;
  Scene scene;
  RenderOptions options;  // the scene's own settings (size, shading, ...)
};

// Names of the built-in scenes, the default first.
std::vector<std::string> demo_names();
// Throws InputError for an unknown name.
DemoScene make_demo(const std::string& name);

}  // namespace softlight
