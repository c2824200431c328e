// Points, lines, the scissor test, partial clears and the debug outputs.
#include <gtest/gtest.h>

#include "raster/raster_helpers.hpp"

namespace softlight::test {
namespace {

constexpr int kW = 32, kH = 32;

int covered(const Target& t) {
  int n = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) n += t.at(x, y)[0] > 0.5f;
  return n;
}

ClipDraw points(std::vector<Vec4> where, float size) {
  ClipDraw d;
  d.positions = std::move(where);
  d.colors.assign(d.positions.size(), {1, 1, 1, 1});
  for (std::uint32_t i = 0; i < d.positions.size(); ++i) d.indices.push_back(i);
  d.state.point_size = size;
  return d;
}

void render_primitive(Target& t, ClipDraw d, Primitive p) {
  Frame frame;
  frame.clear_color_value = {0, 0, 0, 0};
  Draw draw;
  draw.geometry.primitive = p;
  draw.geometry.positions = d.positions;
  draw.geometry.colors = d.colors;
  draw.geometry.indices = d.indices;
  frame.states.push_back(d.state);
  frame.draws.push_back(draw);
  Pipeline pipeline(2);
  pipeline.render(frame, t.view(), t.depth.data());
}

TEST(Primitives, PointIsASquareOfTheRoundedSize) {
  // A point at the centre of pixel (10, 12) with size 3 covers the 3 x 3 block around
  // it; size 2.6 rounds to 3 as well, and size 1 covers exactly that pixel.
  for (float size : {3.0f, 2.6f}) {
    Target t(kW, kH);
    render_primitive(t, points({ndc_at_pixel(10.5f, 12.5f, kW, kH)}, size), Primitive::kPoints);
    EXPECT_EQ(covered(t), 9) << size;
    for (int y = 11; y <= 13; ++y)
      for (int x = 9; x <= 11; ++x) EXPECT_GT(t.at(x, y)[0], 0.5f) << x << "," << y;
  }
  Target one(kW, kH);
  render_primitive(one, points({ndc_at_pixel(10.5f, 12.5f, kW, kH)}, 1.0f), Primitive::kPoints);
  EXPECT_EQ(covered(one), 1);
  EXPECT_GT(one.at(10, 12)[0], 0.5f);
}

TEST(Primitives, PointOutsideTheViewVolumeIsDiscarded) {
  Target t(kW, kH);
  // Centre just left of the viewport: none of the 5 x 5 square is drawn (GL discards
  // points whose centre is clipped), and a point behind the far plane neither.
  Vec4 left = ndc_at_pixel(-0.5f, 10.5f, kW, kH);
  Vec4 far = ndc_at_pixel(10.5f, 10.5f, kW, kH, 1.5f);
  render_primitive(t, points({left, far}, 5.0f), Primitive::kPoints);
  EXPECT_EQ(covered(t), 0);
}

TEST(Primitives, HorizontalLineCoversOnePixelPerColumn) {
  // An x-major line of width 1 along row 7, from x = 2.5 to 20.5: one pixel per column
  // (2 .. 19, the far end's sample lies on the closing edge and is not covered).
  ClipDraw d = points({ndc_at_pixel(2.5f, 7.5f, kW, kH), ndc_at_pixel(20.5f, 7.5f, kW, kH)}, 1);
  d.state.line_width = 1;
  Target t(kW, kH);
  render_primitive(t, d, Primitive::kLines);
  for (int x = 0; x < kW; ++x) {
    int in_column = 0;
    for (int y = 0; y < kH; ++y) in_column += t.at(x, y)[0] > 0.5f;
    EXPECT_EQ(in_column, (x >= 2 && x < 20) ? 1 : 0) << "column " << x;
  }
}

TEST(Primitives, WideDiagonalLineHasTheRoundedWidthPerColumn) {
  // x-major (slope 1/2), width 3: each column inside the line has 3 pixels.
  ClipDraw d = points({ndc_at_pixel(4.0f, 8.0f, kW, kH), ndc_at_pixel(28.0f, 20.0f, kW, kH)}, 1);
  d.state.line_width = 3.2f;
  Target t(kW, kH);
  render_primitive(t, d, Primitive::kLines);
  for (int x = 6; x < 26; ++x) {
    int in_column = 0;
    for (int y = 0; y < kH; ++y) in_column += t.at(x, y)[0] > 0.5f;
    EXPECT_EQ(in_column, 3) << "column " << x;
  }
}

TEST(Primitives, LineColoursInterpolateAlongTheLine) {
  ClipDraw d = points({ndc_at_pixel(0.0f, 4.5f, kW, kH), ndc_at_pixel(32.0f, 4.5f, kW, kH)}, 1);
  d.colors = {{0, 0, 0, 1}, {1, 1, 1, 1}};
  Target t(kW, kH);
  render_primitive(t, d, Primitive::kLines);
  // Pixel x has its sample at x + 0.5 of 32: colour (x + 0.5) / 32.
  for (int x = 0; x < kW; ++x) EXPECT_NEAR(t.at(x, 4)[1], (x + 0.5f) / 32.0f, 1e-4f) << x;
}

TEST(Primitives, ScissorLimitsDrawing) {
  ClipDraw quad;
  quad.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  quad.colors.assign(4, {1, 1, 1, 1});
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.state.scissor_test = true;
  quad.state.scissor = {4, 2, 10, 6};  // GL window coordinates: x 4..13, y 2..7 from the bottom
  Target t(kW, kH);
  render_clip_draws(t, {quad});
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      int gl_y = kH - 1 - y;
      bool inside = x >= 4 && x < 14 && gl_y >= 2 && gl_y < 8;
      EXPECT_EQ(t.at(x, y)[0] > 0.5f, inside) << x << "," << y;
    }
}

TEST(Primitives, ClearRectangleClearsOnlyItsPixels) {
  Target t(kW, kH);
  for (float& v : t.color) v = 0.25f;
  Frame frame;
  frame.clear_color_value = {1, 0, 0, 1};
  frame.clear_rect = {0, 0, 8, 4};  // bottom-left 8 x 4
  Pipeline pipeline(1);
  pipeline.render(frame, t.view(), t.depth.data());
  EXPECT_EQ(t.at(0, kH - 1)[0], 1.0f);
  EXPECT_EQ(t.at(7, kH - 4)[0], 1.0f);
  EXPECT_EQ(t.at(8, kH - 1)[0], 0.25f);
  EXPECT_EQ(t.at(0, kH - 5)[0], 0.25f);
}

TEST(Primitives, DepthOutputIsWindowDepth) {
  ClipDraw quad;
  quad.positions = {{-1, -1, 0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, 0.5f, 1}};
  quad.colors.assign(4, {1, 1, 1, 1});
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.state.depth_test = true;
  Target t(kW, kH);
  Frame frame;
  frame.output = RenderOutput::kDepth;
  Draw draw;
  draw.geometry.positions = quad.positions;
  draw.geometry.colors = quad.colors;
  draw.geometry.indices = quad.indices;
  frame.states.push_back(quad.state);
  frame.draws.push_back(draw);
  Pipeline pipeline(1);
  pipeline.render(frame, t.view(), t.depth.data());
  // z_ndc = 0.5 -> window depth (0.5 + 1) / 2 = 0.75.
  EXPECT_NEAR(t.at(5, 5)[0], 0.75f, 1e-6f);
}

}  // namespace
}  // namespace softlight::test
