// faces_front: the facing triangle setup gives a polygon, for front ends that decide
// by it before the pipeline runs (glPolygonMode).
#include "raster/facing.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace softlight::test {
namespace {

// A 100 x 100 target whose viewport is all of it: NDC (x, y) lands at window
// ((x + 1) 50, (y + 1) 50), y up.
WindowMapping whole_target() {
  WindowMapping w;
  w.target_width = w.target_height = 100;
  return w;
}

Vec4 at(float x, float y, float w = 1) { return {x * w, y * w, 0, w}; }

TEST(Facing, WindingDecidesAndFrontFaceSwapsIt) {
  const std::vector<Vec4> ccw = {at(-0.5f, -0.5f), at(0.5f, -0.5f), at(0, 0.5f)};
  const std::vector<Vec4> cw = {ccw[0], ccw[2], ccw[1]};
  EXPECT_TRUE(faces_front(ccw, whole_target(), true));
  EXPECT_FALSE(faces_front(cw, whole_target(), true));
  EXPECT_FALSE(faces_front(ccw, whole_target(), false));
  EXPECT_TRUE(faces_front(cw, whole_target(), false));
}

TEST(Facing, PolygonsSumTheirArea) {
  // A counter-clockwise quad, and a concave one whose first three vertices alone wind
  // clockwise (twice their area: 0.5 * 0 - 1 * 0.05 = -0.05 in NDC) while the whole
  // winds counter-clockwise (-0.05 + 1 * 0.9 - 0.5 * 0 = 0.85).
  const std::vector<Vec4> quad = {at(-0.5f, -0.5f), at(0.5f, -0.5f), at(0.5f, 0.5f), at(-0.5f, 0.5f)};
  EXPECT_TRUE(faces_front(quad, whole_target(), true));
  const std::vector<Vec4> dented = {at(0, 0), at(0.5f, 0.05f), at(1, 0), at(0.5f, 0.9f)};
  EXPECT_FALSE(faces_front({dented.data(), 3}, whole_target(), true));
  EXPECT_TRUE(faces_front(dented, whole_target(), true));
}

TEST(Facing, ZeroAreaInFixedPointIsClockwise) {
  // 1/1000 of a pixel apart: the same fixed-point position (1/256 pixel), so setup
  // sees no area, although floats do.
  const float e = 0.00002f;  // NDC: 0.001 pixels of a 100-pixel viewport
  const std::vector<Vec4> sliver = {at(0, 0), at(0.5f, 0), at(0.25f, e)};
  EXPECT_FALSE(faces_front(sliver, whole_target(), true));
  EXPECT_TRUE(faces_front(sliver, whole_target(), false));
}

TEST(Facing, ViewportAndWDoNotChangeTheWinding) {
  WindowMapping w = whole_target();
  w.viewport = {10, 20, 30, 40, 0, 1};
  const std::vector<Vec4> ccw = {at(-0.5f, -0.5f, 2), at(0.5f, -0.5f, 3), at(0, 0.5f, 0.5f)};
  EXPECT_TRUE(faces_front(ccw, w, true));
}

TEST(Facing, FarBeyondTheGuardBandKeepsItsWinding) {
  // Vertices a million viewports out: setup clips such a triangle first; its winding
  // is still the one of its window-space vertices.
  const std::vector<Vec4> ccw = {at(-1e6f, -1e6f), at(1e6f, -1e6f), at(0, 1e6f)};
  EXPECT_TRUE(faces_front(ccw, whole_target(), true));
  const std::vector<Vec4> cw = {ccw[0], ccw[2], ccw[1]};
  EXPECT_FALSE(faces_front(cw, whole_target(), true));
}

TEST(Facing, VerticesWithoutAWindowPositionCountAsFront) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<Vec4> behind = {at(0.5f, -0.5f), at(-0.5f, -0.5f), {0, 0.5f, 0, -1}};
  EXPECT_TRUE(faces_front(behind, whole_target(), true));
  const std::vector<Vec4> on_eye_plane = {at(0.5f, -0.5f), at(-0.5f, -0.5f), {0, 0.5f, 0, 0}};
  EXPECT_TRUE(faces_front(on_eye_plane, whole_target(), true));
  const std::vector<Vec4> infinite = {at(0.5f, -0.5f), at(-0.5f, -0.5f), {inf, 0.5f, 0, 1}};
  EXPECT_TRUE(faces_front(infinite, whole_target(), true));
}

}  // namespace
}  // namespace softlight::test
