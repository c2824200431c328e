// Helpers for driving the pipeline directly with clip-space geometry.
#pragma once

#include <vector>

#include "raster/frame.hpp"
#include "raster/pipeline.hpp"

namespace softlight::test {

// A float RGBA render target with its depth buffer.
struct Target {
  int width, height;
  std::vector<float> color;  // RGBA per pixel, row 0 at the top
  std::vector<float> depth;
  Target(int w, int h) : width(w), height(h), color(std::size_t(w) * h * 4, 0.0f), depth(std::size_t(w) * h, 1.0f) {}
  ColorTarget view() {
    ColorTarget t;
    t.data = reinterpret_cast<std::uint8_t*>(color.data());
    t.width = width;
    t.height = height;
    t.row_stride = static_cast<std::ptrdiff_t>(width) * 16;
    t.format = TargetFormat::kRgba32f;
    return t;
  }
  const float* at(int x, int y) const { return &color[(std::size_t(y) * width + x) * 4]; }
};

// Positions given directly in clip space (identity transforms), one unlit draw.
struct ClipDraw {
  std::vector<Vec4> positions;
  std::vector<Vec4> colors;
  std::vector<std::uint32_t> indices;
  DrawState state = unlit();

  static DrawState unlit() {
    DrawState s;
    s.lit = false;
    s.shading = ShadingMode::kGouraud;
    s.depth_test = false;
    return s;
  }
};

// Pixel centre (px, py) in raster space (y down, origin top left) to NDC.
inline Vec4 ndc_at_pixel(float px, float py, int width, int height, float z = 0.0f) {
  return {2.0f * px / static_cast<float>(width) - 1.0f, 1.0f - 2.0f * py / static_cast<float>(height), z, 1.0f};
}

inline void render_clip_draws(Target& target, const std::vector<ClipDraw>& draws, int threads = 1,
                              bool clear = true) {
  Frame frame;
  frame.clear_color = clear;
  frame.clear_depth = clear;
  frame.clear_color_value = {0, 0, 0, 0};
  for (const ClipDraw& d : draws) {
    Draw draw;
    draw.geometry.positions = d.positions;
    draw.geometry.colors = d.colors;
    draw.geometry.indices = d.indices;
    draw.state = static_cast<std::uint32_t>(frame.states.size());
    frame.states.push_back(d.state);
    frame.draws.push_back(draw);
  }
  Pipeline pipeline(threads);
  pipeline.render(frame, target.view(), target.depth.data());
}

}  // namespace softlight::test
