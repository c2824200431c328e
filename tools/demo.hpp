// Built-in demo scenes: the main job runs on these with no input files. Most show one of
// the lecture's figures as panels side by side (the same scene under different settings).
#pragma once

#include <string>
#include <vector>

#include "softlight/image.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"
#include "tools/render_overrides.hpp"

namespace softlight {

struct DemoPanel {
  std::string label;
  Scene scene;
  RenderOptions options;  // the panel's own settings (size, shading, ...)
};

struct DemoScene {
  std::string name;
  std::string description;  // one line
  std::vector<DemoPanel> panels;
};

// Names of the built-in scenes, the default ("default") first.
std::vector<std::string> demo_names();
// Throws InputError naming the scene for an unknown name.
DemoScene make_demo(const std::string& name);

// Renders a demo: one panel as it is, several as a labelled contact sheet (each panel at
// its own options' size). `overrides` apply to every panel (see RenderOverrides).
Image render_demo(const DemoScene& demo, const RenderOverrides& overrides = {});

}  // namespace softlight
