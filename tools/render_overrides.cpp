#include "tools/render_overrides.hpp"

namespace softlight {

void RenderOverrides::apply_to(RenderOptions& o) const {
  if (width) o.width = *width;
  if (height) o.height = *height;
  if (shading) o.shading = *shading;
  if (reflection) o.reflection = *reflection;
  if (viewer) o.viewer = *viewer;
  if (threads) o.threads = *threads;
  if (tile_size) o.tile_size = *tile_size;
  if (batch_bytes) o.batch_bytes = *batch_bytes;
  if (background) o.background = *background;
  if (gamma) o.gamma = *gamma;
  if (two_sided) o.two_sided = *two_sided;
  if (energy_conserving) o.energy_conserving = *energy_conserving;
  if (samples) o.samples = *samples;
  if (sample_pattern) o.sample_pattern = *sample_pattern;
  if (filter) o.filter = *filter;
  if (ssao) o.ssao.enabled = *ssao;
  if (ssao_radius) o.ssao.radius = *ssao_radius;
  if (ssao_samples) o.ssao.samples = *ssao_samples;
  if (ssao_strength) o.ssao.strength = *ssao_strength;
  if (ssao_blur) o.ssao.blur = *ssao_blur;
}

}  // namespace softlight
