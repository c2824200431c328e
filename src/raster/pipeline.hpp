// The rendering pipeline: vertex stage, clipping, triangle setup, binning into screen
// tiles, then per tile visibility (depth and which triangle covers each pixel) and
// shading of each visible pixel once.
#pragma once

#include <memory>
#include <vector>

#include "raster/frame.hpp"

namespace softlight {

class ThreadPool;

// Side of the square screen tiles that are the unit of parallel work: the default, and
// the sizes a Frame may ask for (powers of two from kMinTileSize to kMaxTileSize, so
// every tile lies inside one kMaxTileSize block). The image does not depend on it.
// Smaller tiles balance threads better on small images but cost bin memory: 4 bytes
// per tile per chunk of 2048 triangles.
constexpr int kDefaultTileSize = 64;
constexpr int kMinTileSize = 8;
constexpr int kMaxTileSize = 64;
// Sub-pixel precision of the fixed-point rasterizer: 1/256 pixel.
constexpr int kSubpixelBits = 8;
// Vertices may lie this many pixels outside the viewport before triangles are clipped
// at the guard band (the rest of the clipping is done by the edge functions).
constexpr float kGuardBandPixels = 16384.0f;
// Front-half memory per batch of triangles (Frame::batch_bytes): vertex outputs at
// about 150 bytes a vertex and triangle records at about 100 bytes a triangle. Frames
// of up to about 500 k triangles are one batch; each further batch costs a visit of
// the tiles it touches (docs/performance.md has the trade measured).
constexpr std::size_t kDefaultBatchBytes = std::size_t{96} << 20;

class Pipeline {
 public:
  // threads <= 0: one per core.
  explicit Pipeline(int threads = 0);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  int threads() const;

  // Renders `frame` into `color` and `depth` (width * height floats, row 0 at the top,
  // window depth in [0, 1]). Both targets are read where the frame does not clear them.
  void render(const Frame& frame, const ColorTarget& color, float* depth);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace softlight
