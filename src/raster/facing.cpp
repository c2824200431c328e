#include "raster/facing.hpp"

#include <cmath>
#include <cstdint>

#include "raster/pipeline.hpp"

namespace softlight {

namespace {

template <class T>
struct Point {
  T x, y;
};

// Setup's viewport transform (to_screen in pipeline.cpp) in single precision with the
// same order of operations, scaled to fixed-point units but not yet rounded: raster
// space, y down.
struct RasterMapping {
  float vp_x, vp_y, vp_w, vp_h, target_height;
  explicit RasterMapping(const WindowMapping& w)
      : vp_x(static_cast<float>(w.viewport.x)),
        vp_y(static_cast<float>(w.viewport.y)),
        vp_w(static_cast<float>(w.viewport.width > 0 ? w.viewport.width : w.target_width)),
        vp_h(static_cast<float>(w.viewport.height > 0 ? w.viewport.height : w.target_height)),
        target_height(static_cast<float>(w.target_height)) {}
  Point<float> operator()(const Vec4& clip) const {
    constexpr float kOne = static_cast<float>(1 << kSubpixelBits);
    const float inv_w = 1.0f / clip.w;
    const float nx = clip.x * inv_w, ny = clip.y * inv_w;
    const float fx = vp_x + (nx + 1.0f) * 0.5f * vp_w;
    const float y_up = vp_y + (ny + 1.0f) * 0.5f * vp_h;
    const float fy = target_height - y_up;
    return {fx * kOne, fy * kOne};
  }
};

// Positions up to 2^40 fixed-point units (4 billion pixels) round to 64-bit integers
// whose products, and sums of up to 2^40 of those, are exact in 128 bits.
bool fits_fixed(Point<float> p) {
  constexpr float kLimit = 1099511627776.0f;  // 2^40
  return std::fabs(p.x) < kLimit && std::fabs(p.y) < kLimit;
}

// Rounds half away from zero as setup's round_to_fixed does (which clamps at 2^29,
// where the guard band keeps setup's vertices from going).
std::int64_t round_to_fixed(float v) { return static_cast<std::int64_t>(v >= 0.0f ? v + 0.5f : v - 0.5f); }

// Twice the signed area of the polygon at(0..n), n >= 3: the sum over its edges of
// x_i y_(i+1) - x_(i+1) y_i. In exact integers it is, for a triangle, the very value of
// setup's (x1 - x0)(y2 - y0) - (x2 - x0)(y1 - y0); in floating point, products about
// the origin keep a far vertex from cancelling the near ones away (as differences
// from a far vertex would).
template <class Area, class At>
Area signed_area(std::size_t n, At at) {
  const auto first = at(0);
  auto a = first;
  Area area = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    const auto b = i < n ? at(i) : first;
    area += Area(a.x) * Area(b.y) - Area(b.x) * Area(a.y);
    a = b;
  }
  return area;
}

}  // namespace

bool faces_front(std::span<const Vec4> clip, const WindowMapping& window, bool front_ccw) {
  for (const Vec4& p : clip)
    if (!(p.w > 0.0f) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.w)) return true;
  if (clip.size() < 3) return !front_ccw;
  const RasterMapping to_raster(window);
  bool fixed = true;
  for (const Vec4& p : clip) fixed = fixed && fits_fixed(to_raster(p));
  // Raster y points down: a counter-clockwise polygon in GL's window space has a
  // negative area here.
  bool ccw;
  if (fixed) {
    ccw = signed_area<__int128>(clip.size(), [&](std::size_t i) {
            const Point<float> r = to_raster(clip[i]);
            return Point<std::int64_t>{round_to_fixed(r.x), round_to_fixed(r.y)};
          }) < 0;
  } else {
    // Setup clips such a polygon at the guard band first, which keeps its winding:
    // the sign of the unrounded area stands for it.
    ccw = signed_area<double>(clip.size(), [&](std::size_t i) {
            const Point<float> r = to_raster(clip[i]);
            return Point<double>{r.x, r.y};
          }) < 0;
  }
  return ccw == front_ccw;
}

}  // namespace softlight
