#include "effects/supersample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/thread_pool.hpp"
#include "softlight/error.hpp"

namespace softlight {

namespace {

// Cell index (column, row) of each sample on an n x n grid of the pixel (n the sample
// count), for the n-rooks patterns, or on a cols x rows grid for the ordered ones.
Vec2 cell_centre(int column, int row, int columns, int rows) {
  return {(static_cast<float>(column) + 0.5f) / static_cast<float>(columns) - 0.5f,
          (static_cast<float>(row) + 0.5f) / static_cast<float>(rows) - 0.5f};
}

float tent(float d) { return std::max(0.0f, 1.0f - std::fabs(d)); }

}  // namespace

void validate_samples(int samples) {
  if (samples != 1 && samples != 4 && samples != 8 && samples != 16)
    throw InputError("samples must be 1, 4, 8 or 16 (got " + std::to_string(samples) + ")");
}

std::vector<Vec2> sample_offsets(int samples, SamplePattern pattern) {
  validate_samples(samples);
  std::vector<Vec2> out;
  if (samples == 1) return {Vec2{0.0f, 0.0f}};
  if (pattern == SamplePattern::kOrderedGrid) {
    const int columns = samples == 4 ? 2 : 4, rows = samples / columns;  // 2x2, 4x2, 4x4
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) out.push_back(cell_centre(c, r, columns, rows));
    return out;
  }
  // Rotated grids: every sample in its own column and row of an n x n grid, so an edge
  // near horizontal or vertical sweeps the samples one at a time (n coverage levels
  // instead of sqrt(n)). For n = k * k the points are the square lattice spanned by
  // (k, 1) and (-1, k) in grid cells (a k x k grid turned by atan(1/k); for n = 4 the
  // classic rotated-grid pattern); for n = 8 the lattice spanned by (1, 3) and (0, 8).
  if (samples == 8) {
    for (int i = 0; i < 8; ++i) out.push_back(cell_centre(i, (3 * i) % 8, 8, 8));
    return out;
  }
  const int k = samples == 4 ? 2 : 4;
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < k; ++i)
      out.push_back(cell_centre(((k * i - j) % samples + samples) % samples, i + k * j, samples, samples));
  return out;
}

Mat4 jitter_projection(const Mat4& clip_from_eye, Vec2 offset, int width, int height) {
  // The point seen at image position centre + offset must land on the centre: shift
  // NDC x by -2 dx / width and NDC y (up, while image rows go down) by +2 dy / height.
  return translate({-2.0f * offset.x / static_cast<float>(width),
                    2.0f * offset.y / static_cast<float>(height), 0.0f}) *
         clip_from_eye;
}

Resolver::Resolver(int width, int height, const std::vector<Vec2>& offsets, ResolveFilter filter,
                   std::vector<double>& sums)
    : width_(width), height_(height), offsets_(offsets), filter_(filter), sum_(sums) {
  sum_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
}

void Resolver::add(int index, const float* rgba, ThreadPool* pool) {
  const Vec2 o = offsets_[static_cast<std::size_t>(index)];
  if (filter_ == ResolveFilter::kBox) {
    weight_ += 1.0;
    for_rows(height_, pool, [&](int y0, int y1) {
      const std::size_t begin = static_cast<std::size_t>(y0) * width_ * 4,
                        end = static_cast<std::size_t>(y1) * width_ * 4;
      if (first_)
        for (std::size_t i = begin; i < end; ++i) sum_[i] = rgba[i];
      else
        for (std::size_t i = begin; i < end; ++i) sum_[i] += rgba[i];
    });
    first_ = false;
    return;
  }
  // Tent: the sample of neighbour (nx, ny) lies at (nx + o.x, ny + o.y) from this
  // pixel's centre. Neighbours beyond the image are the edge pixel (clamp), so every
  // pixel's weights sum to the same total.
  float w[3][3];
  for (int ny = -1; ny <= 1; ++ny)
    for (int nx = -1; nx <= 1; ++nx) {
      w[ny + 1][nx + 1] = tent(static_cast<float>(nx) + o.x) * tent(static_cast<float>(ny) + o.y);
      weight_ += w[ny + 1][nx + 1];
    }
  for_rows(height_, pool, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width_; ++x) {
        double* s = &sum_[(static_cast<std::size_t>(y) * width_ + x) * 4];
        double local[4] = {0, 0, 0, 0};
        for (int ny = -1; ny <= 1; ++ny) {
          const int qy = std::clamp(y + ny, 0, height_ - 1);
          for (int nx = -1; nx <= 1; ++nx) {
            const float weight = w[ny + 1][nx + 1];
            if (weight == 0.0f) continue;
            const int qx = std::clamp(x + nx, 0, width_ - 1);
            const float* v = rgba + (static_cast<std::size_t>(qy) * width_ + qx) * 4;
            for (int c = 0; c < 4; ++c) local[c] += double(weight) * v[c];
          }
        }
        for (int c = 0; c < 4; ++c) s[c] = first_ ? local[c] : s[c] + local[c];
      }
  });
  first_ = false;
}

void Resolver::finish(Image& image, Gamma gamma, ThreadPool* pool) const {
  for_rows(height_, pool, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < width_; ++x) {
        const double* s = &sum_[(static_cast<std::size_t>(y) * width_ + x) * 4];
        float v[4];
        // A division, not a multiplication by the reciprocal: the sum of a constant
        // image is exact, and so is the quotient.
        for (int c = 0; c < 4; ++c) v[c] = static_cast<float>(s[c] / weight_);
        if (gamma == Gamma::kSrgb)
          for (int c = 0; c < 3; ++c) v[c] = srgb_encode(v[c]);
        if (image.format() == PixelFormat::kRgba8) {
          std::uint8_t* p = image.row(y) + 4 * static_cast<std::size_t>(x);
          for (int c = 0; c < 4; ++c) p[c] = to_unorm8(v[c]);
        } else {
          float* p = reinterpret_cast<float*>(image.row(y)) + 4 * static_cast<std::size_t>(x);
          for (int c = 0; c < 4; ++c) p[c] = v[c];
        }
      }
  });
}

}  // namespace softlight
