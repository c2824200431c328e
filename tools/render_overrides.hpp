// Settings given on the command line that replace those of a scene file or a demo.
#pragma once

#include <cstddef>
#include <optional>

#include "softlight/render.hpp"

namespace softlight {

// Settings given on the command line (or by any caller) that replace those of a scene
// file or a demo; unset fields leave the scene's value.
struct RenderOverrides {
  std::optional<int> width, height;
  std::optional<ShadingMode> shading;
  std::optional<Reflection> reflection;
  std::optional<Viewer> viewer;
  std::optional<int> threads;
  std::optional<int> tile_size;
  std::optional<std::size_t> batch_bytes;
  std::optional<Vec4> background;
  std::optional<Gamma> gamma;
  std::optional<bool> two_sided;
  std::optional<bool> energy_conserving;
  std::optional<int> samples;
  std::optional<SamplePattern> sample_pattern;
  std::optional<ResolveFilter> filter;
  std::optional<bool> ssao;
  std::optional<float> ssao_radius, ssao_strength;
  std::optional<int> ssao_samples;
  std::optional<bool> ssao_blur;

  void apply_to(RenderOptions& options) const;
};

}  // namespace softlight
