// Anti-aliasing by supersampling: sample positions inside a pixel, the projection that
// moves a render by a sample's sub-pixel offset, and the resolve of the sample renders
// into one image. docs/ssao-and-antialiasing.md describes the method and its cost.
#pragma once

#include <cstdint>
#include <vector>

#include "softlight/image.hpp"
#include "softlight/math.hpp"
#include "softlight/antialiasing.hpp"

namespace softlight {

class ThreadPool;

// Throws InputError unless samples is 1, 4, 8 or 16.
void validate_samples(int samples);

// Sample offsets from the pixel centre in pixels, x right and y down, each in
// (-0.5, 0.5). With samples == 1 the one sample is the centre itself; with 4, 8 or 16
// none is (each lies at the centre of a cell of an even grid), and the offsets average
// to the centre in x and in y.
std::vector<Vec2> sample_offsets(int samples, SamplePattern pattern);

// clip_from_eye premultiplied by the NDC translation that makes pixel centres of a
// width x height target see the scene at centre + offset.
Mat4 jitter_projection(const Mat4& clip_from_eye, Vec2 offset, int width, int height);

// Accumulates sample renders (linear RGBA floats, one per offset, in order) and writes
// the filtered image. Sums are in double and in a fixed order, pixel by pixel, so the
// result does not depend on the thread count; a constant image resolves to itself
// exactly under the box filter (and under the tent, whose weights are dyadic).
class Resolver {
 public:
  // `sums` is the storage for the weighted sums (resized to width * height * 4), kept by
  // the caller so repeated renders reuse it rather than fault in fresh memory.
  Resolver(int width, int height, const std::vector<Vec2>& offsets, ResolveFilter filter,
           std::vector<double>& sums);
  // Bytes per pixel the resolver holds.
  static constexpr int kBytesPerPixel = 32;

  // Adds the render of sample `index` (width * height RGBA floats, row 0 at the top).
  void add(int index, const float* rgba, ThreadPool* pool);
  // Writes the weighted mean into `image` (its size), encoded with `gamma`.
  void finish(Image& image, Gamma gamma, ThreadPool* pool) const;

 private:
  int width_, height_;
  std::vector<Vec2> offsets_;
  ResolveFilter filter_;
  std::vector<double>& sum_;  // RGBA per pixel
  bool first_ = true;         // the first sample writes the sums instead of adding
  double weight_ = 0.0;       // total weight of one pixel (the same for all: edges clamp)
};

}  // namespace softlight
