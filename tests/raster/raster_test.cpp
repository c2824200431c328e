// Rasterization rules: coverage, the fill rule, clipping, interpolation and depth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "raster/raster_helpers.hpp"

namespace softlight::test {
namespace {

constexpr int kW = 64, kH = 48;

// A grid of (n+1) x (n+1) vertices over the pixel rectangle [x0,x1] x [y0,y1], inner
// vertices jittered (deterministically), split into triangles with alternating
// diagonals. Returns one ClipDraw per triangle, so each triangle's coverage can be
// counted on its own.
std::vector<ClipDraw> jittered_grid(int n, float x0, float y0, float x1, float y1, float jitter,
                                    bool snap_to_centres) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(-jitter, jitter);
  std::vector<Vec4> grid;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = x0 + (x1 - x0) * static_cast<float>(i) / static_cast<float>(n);
      float y = y0 + (y1 - y0) * static_cast<float>(j) / static_cast<float>(n);
      if (i > 0 && i < n) x += u(rng);
      if (j > 0 && j < n) y += u(rng);
      if (snap_to_centres) {
        // Put vertices exactly on pixel centres, so edges pass through sample points
        // and only the fill rule decides.
        x = std::floor(x) + 0.5f;
        y = std::floor(y) + 0.5f;
      }
      grid.push_back(ndc_at_pixel(x, y, kW, kH));
    }
  std::vector<ClipDraw> tris;
  auto v = [&](int i, int j) { return grid[j * (n + 1) + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Vec4 a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
      bool flip = (i + j) % 2 == 1;
      Vec4 t0[3] = {a, b, flip ? d : c}, t1[3] = {flip ? b : a, c, d};
      for (auto* t : {t0, t1}) {
        ClipDraw cd;
        cd.positions = {t[0], t[1], t[2]};
        cd.colors = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
        cd.indices = {0, 1, 2};
        tris.push_back(cd);
      }
    }
  return tris;
}

std::vector<int> coverage_counts(const std::vector<ClipDraw>& tris) {
  std::vector<int> count(kW * kH, 0);
  for (const ClipDraw& t : tris) {
    Target target(kW, kH);
    render_clip_draws(target, {t});
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        if (target.at(x, y)[0] > 0.5f) ++count[y * kW + x];
  }
  return count;
}

void expect_exact_cover(const std::vector<int>& count, float x0, float y0, float x1, float y1) {
  int inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      float cx = x + 0.5f, cy = y + 0.5f;
      bool in = cx > x0 && cx < x1 && cy > y0 && cy < y1;
      int c = count[y * kW + x];
      EXPECT_LE(c, 1) << "pixel (" << x << "," << y << ") covered twice";
      if (in) {
        EXPECT_EQ(c, 1) << "pixel (" << x << "," << y << ") inside the union is not covered";
        ++inside;
      }
    }
  EXPECT_GT(inside, 500);
}

TEST(Rasterizer, SharedEdgesCoverEveryPixelExactlyOnce) {
  // Boundary on non-centre positions; interior vertices jittered by up to 1.7 px, so
  // edges run at all slopes through the pixel grid.
  auto tris = jittered_grid(6, 3.3f, 2.7f, 60.2f, 45.1f, 1.7f, false);
  expect_exact_cover(coverage_counts(tris), 3.3f, 2.7f, 60.2f, 45.1f);
}

TEST(Rasterizer, SubPixelTrianglesCoverEveryPixelExactlyOnce) {
  // Cells of about 0.45 x 0.4 pixels: most triangles hold no pixel centre and are
  // dropped at setup, the rest hold one or two; the union must still cover every
  // centre inside exactly once.
  const float x0 = 20.3f, y0 = 15.2f, x1 = 31.1f, y1 = 24.9f;
  const std::vector<ClipDraw> tris = jittered_grid(24, x0, y0, x1, y1, 0.15f, false);
  const std::vector<int> count = coverage_counts(tris);
  int inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float cx = x + 0.5f, cy = y + 0.5f;
      const bool in = cx > x0 && cx < x1 && cy > y0 && cy < y1;
      ASSERT_EQ(count[y * kW + x], in ? 1 : 0) << "pixel (" << x << "," << y << ")";
      inside += in;
    }
  EXPECT_EQ(inside, 11 * 10);
  int empty = 0;
  for (const ClipDraw& t : tris) empty += coverage_counts({t}) == std::vector<int>(kW * kH, 0);
  EXPECT_GT(empty, static_cast<int>(tris.size()) / 2) << "the cells are meant to be mostly smaller than a pixel";
}

TEST(Rasterizer, EdgesThroughPixelCentresCoverEachPixelOnce) {
  // Vertices on pixel centres: many samples lie exactly on shared edges.
  auto tris = jittered_grid(5, 4.0f, 4.0f, 58.0f, 42.0f, 2.0f, true);
  std::vector<int> count = coverage_counts(tris);
  for (int c : count) EXPECT_LE(c, 1);
  // Pixel centres strictly inside the outer rectangle (4.5 .. 58.5 after snapping).
  for (int y = 5; y < 42; ++y)
    for (int x = 5; x < 58; ++x) EXPECT_EQ(count[y * kW + x], 1) << x << "," << y;
}

TEST(Rasterizer, TopLeftRuleOnAnAxisAlignedSquare) {
  // Square with corners on pixel centres (2.5, 2.5) .. (6.5, 6.5). Samples on the top
  // and left edges belong to it, samples on the bottom and right edges do not: the
  // covered pixels are x, y in 2..5, a 4 x 4 block.
  ClipDraw d;
  d.positions = {ndc_at_pixel(2.5f, 2.5f, kW, kH), ndc_at_pixel(2.5f, 6.5f, kW, kH),
                 ndc_at_pixel(6.5f, 6.5f, kW, kH), ndc_at_pixel(6.5f, 2.5f, kW, kH)};
  d.colors.assign(4, {1, 1, 1, 1});
  d.indices = {0, 1, 2, 0, 2, 3};
  for (bool reversed : {false, true}) {
    if (reversed) d.indices = {0, 2, 1, 0, 3, 2};  // the other winding
    Target t(kW, kH);
    render_clip_draws(t, {d});
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x) {
        bool expected = x >= 2 && x <= 5 && y >= 2 && y <= 5;
        EXPECT_EQ(t.at(x, y)[0] > 0.5f, expected) << "pixel " << x << "," << y << " reversed=" << reversed;
      }
  }
}

// A ground plane y = -1 under a camera at the origin looking down -z (fov 90, so the
// horizon is the middle row). The plane spans z from z_near_edge to -60.
std::vector<ClipDraw> ground(float z_near_edge, int width, int height) {
  Mat4 clip_from_eye = perspective(90.0f, static_cast<float>(width) / height, 0.1f, 100.0f);
  Vec3 p[4] = {{-80, -1, z_near_edge}, {80, -1, z_near_edge}, {80, -1, -60}, {-80, -1, -60}};
  ClipDraw d;
  for (Vec3 q : p) d.positions.push_back(clip_from_eye * to_vec4(q, 1.0f));
  d.colors.assign(4, {1, 1, 1, 1});
  d.indices = {0, 1, 2, 0, 2, 3};
  d.state.depth_test = true;
  return {d};
}

TEST(Rasterizer, TriangleCrossingTheNearPlaneIsClipped) {
  // With its near edge behind the camera (z = +5), the plane crosses the near plane and
  // the eye plane. Clipped correctly, it covers the same rows as a copy that starts just
  // in front of the near plane, whose vertices all project normally: every row below
  // the horizon. Without clipping, vertices with w < 0 would flip across the screen.
  const int w = 64, h = 64;
  Target crossing(w, h), in_front(w, h);
  render_clip_draws(crossing, ground(5.0f, w, h));
  render_clip_draws(in_front, ground(-0.11f, w, h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float y_ndc = 1.0f - 2.0f * (y + 0.5f) / h;
      bool covered = crossing.at(x, y)[0] > 0.5f;
      if (y_ndc < -0.05f) {
        EXPECT_TRUE(covered) << x << "," << y;
      }
      if (y_ndc > 0.0f) {
        EXPECT_FALSE(covered) << x << "," << y;
      }
      EXPECT_EQ(covered, in_front.at(x, y)[0] > 0.5f) << x << "," << y;
      float z = crossing.depth[y * w + x];
      EXPECT_GE(z, 0.0f);
      EXPECT_LE(z, 1.0f);
    }
}

TEST(Rasterizer, PerspectiveCorrectInterpolation) {
  // A plane receding from z = -1 to z = -9 in front of a camera at the origin, with a
  // texture coordinate u carried in the red channel: u = 0 at the near edge, 1 at the
  // far edge. At a pixel, the ray through its centre meets the plane at a depth z_e,
  // and the correct u is (z_e - z0) / (z1 - z0). The plane is y = -1, so with
  // clip_from_eye = perspective(90, 1, ...) a pixel at y_ndc < 0 sees z_e = 1 / y_ndc.
  const int w = 96, h = 96;
  Mat4 clip_from_eye = perspective(90.0f, 1.0f, 0.1f, 100.0f);
  const float z0 = -1.0f, z1 = -9.0f;
  ClipDraw d;
  Vec3 p[4] = {{-20, -1, z0}, {20, -1, z0}, {20, -1, z1}, {-20, -1, z1}};
  for (Vec3 q : p) d.positions.push_back(clip_from_eye * to_vec4(q, 1.0f));
  d.colors = {{0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}};
  d.indices = {0, 1, 2, 0, 2, 3};
  Target t(w, h);
  render_clip_draws(t, {d});
  int checked = 0;
  float max_err = 0, max_affine_gap = 0;
  // Screen rows of the near and far edges, for the screen-linear (wrong) answer.
  const float yn_near = -1.0f / -z0, yn_far = -1.0f / -z1;
  for (int y = 0; y < h; ++y) {
    float y_ndc = 1.0f - 2.0f * (y + 0.5f) / h;
    if (!(y_ndc < yn_far - 0.02f && y_ndc > yn_near + 0.02f)) continue;
    float z_e = 1.0f / y_ndc;  // y_ndc = -y_e / z_e... with y_e = -1: y_ndc = 1 / z_e
    float u = (z_e - z0) / (z1 - z0);
    float u_affine = (y_ndc - yn_near) / (yn_far - yn_near);
    for (int x = 40; x < 56; ++x) {
      float got = t.at(x, y)[0];
      max_err = std::max(max_err, std::fabs(got - u));
      max_affine_gap = std::max(max_affine_gap, std::fabs(u_affine - u));
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_LT(max_err, 2e-3f);
  // The check discriminates: screen-space interpolation would be far off.
  EXPECT_GT(max_affine_gap, 0.2f);
}

ClipDraw quad_at_depth(float z_ndc, Vec4 color, float x0, float x1) {
  ClipDraw d;
  d.positions = {{x0, -0.5f, z_ndc, 1}, {x1, -0.5f, z_ndc, 1}, {x1, 0.5f, z_ndc, 1}, {x0, 0.5f, z_ndc, 1}};
  d.colors.assign(4, color);
  d.indices = {0, 1, 2, 0, 2, 3};
  d.state.depth_test = true;
  return d;
}

TEST(Rasterizer, DepthTestKeepsTheNearestSurfaceInEitherOrder) {
  ClipDraw near_red = quad_at_depth(-0.2f, {1, 0, 0, 1}, -0.6f, 0.2f);
  ClipDraw far_green = quad_at_depth(0.4f, {0, 1, 0, 1}, -0.2f, 0.6f);
  for (bool near_first : {true, false}) {
    Target t(kW, kH);
    if (near_first)
      render_clip_draws(t, {near_red, far_green});
    else
      render_clip_draws(t, {far_green, near_red});
    // Overlap x_ndc in (-0.2, 0.2): red wins. Left: red only. Right: green only.
    const float* mid = t.at(kW / 2 - 2, kH / 2);
    EXPECT_NEAR(mid[0], 1.0f, 1e-6f);
    EXPECT_NEAR(mid[1], 0.0f, 1e-6f);
    const float* right = t.at(kW * 3 / 4, kH / 2);
    EXPECT_NEAR(right[1], 1.0f, 1e-6f);
    // Window depth of the winner: (z_ndc + 1) / 2.
    EXPECT_NEAR(t.depth[(kH / 2) * kW + kW / 2 - 2], 0.4f, 1e-6f);
  }
  // Without the depth test the later draw wins.
  near_red.state.depth_test = far_green.state.depth_test = false;
  Target t(kW, kH);
  render_clip_draws(t, {near_red, far_green});
  EXPECT_NEAR(t.at(kW / 2 - 2, kH / 2)[1], 1.0f, 1e-6f);
}

TEST(Rasterizer, LessEqualPassesEqualDepth) {
  ClipDraw first = quad_at_depth(0.0f, {1, 0, 0, 1}, -0.5f, 0.5f);
  ClipDraw second = quad_at_depth(0.0f, {0, 0, 1, 1}, -0.5f, 0.5f);
  for (DepthTest f : {DepthTest::kLess, DepthTest::kLessEqual}) {
    second.state.depth_func = f;
    Target t(kW, kH);
    render_clip_draws(t, {first, second});
    const float* c = t.at(kW / 2, kH / 2);
    EXPECT_NEAR(c[2], f == DepthTest::kLessEqual ? 1.0f : 0.0f, 1e-6f);
  }
}

TEST(Rasterizer, SameImageForAnyThreadCount) {
  auto tris = jittered_grid(12, 0.3f, 0.2f, 63.7f, 47.9f, 1.3f, false);
  std::vector<ClipDraw> coloured = tris;
  for (std::size_t i = 0; i < coloured.size(); ++i)
    for (auto& c : coloured[i].colors) c = {static_cast<float>(i % 7) / 6.0f, 0.5f, 1.0f, 1.0f};
  Target one(kW, kH), two(kW, kH), eight(kW, kH);
  render_clip_draws(one, coloured, 1);
  render_clip_draws(two, coloured, 2);
  render_clip_draws(eight, coloured, 8);
  EXPECT_EQ(one.color, two.color);
  EXPECT_EQ(one.color, eight.color);
}

TEST(Rasterizer, NonFiniteVerticesAreDropped) {
  ClipDraw d;
  float nan = std::nanf("");
  d.positions = {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {nan, 0.5f, 0, 1},
                 {-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0.0f, 0.5f, 0, INFINITY}};
  d.colors.assign(6, {1, 1, 1, 1});
  d.indices = {0, 1, 2, 3, 4, 5};
  Target t(kW, kH);
  render_clip_draws(t, {d});
  for (float v : t.color) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace softlight::test
