// Supersampling: sample patterns, the jittered projection, coverage of an edge against
// the analytic area, the resolve, determinism, limits and validation.
#include "effects/supersample.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>

#include "tools/demo.hpp"
#include "softlight/error.hpp"
#include "softlight/scene.hpp"
#include "softlight/scene_file.hpp"

namespace softlight {
namespace {

constexpr int kSize = 48;

// The area of pixel (i, j) (a unit square, y down) where n . (p - p0) <= 0: the
// square clipped by the half-plane, measured with the shoelace formula.
double covered_area(int i, int j, double nx, double ny, double x0, double y0) {
  const double sq[4][2] = {
      {double(i), double(j)}, {i + 1.0, double(j)}, {i + 1.0, j + 1.0}, {double(i), j + 1.0}};
  std::vector<std::array<double, 2>> poly;
  for (int k = 0; k < 4; ++k) {
    const double* a = sq[k];
    const double* b = sq[(k + 1) % 4];
    const double da = nx * (a[0] - x0) + ny * (a[1] - y0), db = nx * (b[0] - x0) + ny * (b[1] - y0);
    if (da <= 0) poly.push_back({a[0], a[1]});
    if ((da < 0) != (db < 0) && da != db) {
      const double t = da / (da - db);
      poly.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
    }
  }
  double area = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const auto& a = poly[k];
    const auto& b = poly[(k + 1) % poly.size()];
    area += a[0] * b[1] - a[1] * b[0];
  }
  return std::fabs(area) / 2;
}

// A white half-plane (emission only) over black, seen by an orthographic camera with one
// world unit per pixel: world (x, y) is pixel (x + size/2, size/2 - y). The edge passes
// through pixel point (x0, y0) with normal (cos a, sin a) pointing out of the plane.
Scene half_plane(double angle_degrees, double x0, double y0) {
  const double a = angle_degrees * 3.14159265358979323846 / 180.0;
  const double nx = std::cos(a), ny = std::sin(a);  // pixel space, y down
  auto world = [](double px, double py) {
    return Vec3{float(px - kSize / 2.0), float(kSize / 2.0 - py), 0.0f};
  };
  const double tx = -ny, ty = nx, far = 1000;  // along the edge
  Mesh m;
  m.positions = {world(x0 + tx * far, y0 + ty * far), world(x0 - tx * far, y0 - ty * far),
                 world(x0 - tx * far - nx * far, y0 - ty * far - ny * far),
                 world(x0 + tx * far - nx * far, y0 + ty * far - ny * far)};
  m.normals.assign(4, Vec3{0, 0, 1});
  m.indices = {0, 1, 2, 0, 2, 3};
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 0, 10};
  s.camera.target = {0, 0, 0};
  s.camera.height = kSize;
  s.ambient = {0, 0, 0};
  Material white;
  white.ambient = {0, 0, 0};
  white.diffuse = {0, 0, 0, 1};
  white.specular = {0, 0, 0};
  white.emission = {1, 1, 1};
  s.add(std::move(m), white);
  return s;
}

RenderOptions coverage_options(int samples, SamplePattern pattern) {
  RenderOptions o;
  o.width = o.height = kSize;
  o.format = PixelFormat::kRgba32f;
  o.samples = samples;
  o.sample_pattern = pattern;
  o.background = {0, 0, 0, 1};
  o.threads = 2;
  return o;
}

// Largest difference between a pixel's value and the area of it inside the half-plane.
double coverage_error(int samples, SamplePattern pattern, double angle, double x0, double y0) {
  const Image img = render(half_plane(angle, x0, y0), coverage_options(samples, pattern));
  const double a = angle * 3.14159265358979323846 / 180.0;
  double worst = 0;
  for (int j = 0; j < kSize; ++j)
    for (int i = 0; i < kSize; ++i)
      worst = std::max(worst,
                       std::fabs(img.pixel(i, j).x - covered_area(i, j, std::cos(a), std::sin(a), x0, y0)));
  return worst;
}

// With every sample in its own row and column (the rotated grid), an edge within a few
// degrees of an axis sweeps the samples one at a time: the value is within 1/samples of
// the analytic coverage (plus the rasterizer's 1/256-pixel vertex snapping). At other
// angles no pattern of n points does that; the measured worst over every 3 degrees is
// 1.2/n (4 samples) to 2.2/n (16 samples), for both patterns (the docs' table).
TEST(Supersample, HalfPlaneEdgeMatchesTheAnalyticCoverage) {
  for (int n : {4, 8, 16})
    for (double angle : {0.5, 2.0, 3.5, 92.0, 183.0, 270.5, 357.0})
      EXPECT_LE(coverage_error(n, SamplePattern::kRotatedGrid, angle, 24.3, 23.7), 1.0 / n + 0.01)
          << n << " samples at " << angle << " degrees";
  for (int n : {4, 8, 16})
    for (SamplePattern pattern : {SamplePattern::kRotatedGrid, SamplePattern::kOrderedGrid})
      for (double angle = 0.5; angle < 91; angle += 3)
        EXPECT_LE(coverage_error(n, pattern, angle, 24.3, 23.7), 2.25 / n + 0.01)
            << n << " samples at " << angle << " degrees";
  // One sample is the point-sampled image: every pixel is 0 or 1.
  EXPECT_GT(coverage_error(1, SamplePattern::kRotatedGrid, 7.0, 24.3, 23.7), 0.3);
}

// An ordered n x n grid resolves near-vertical edges into only sqrt(n) + 1 levels.
TEST(Supersample, OrderedGridHasFewerLevelsOnNearAxisEdges) {
  EXPECT_LE(coverage_error(16, SamplePattern::kOrderedGrid, 2.0, 24.3, 23.7), 0.25 + 0.01);
  EXPECT_GT(coverage_error(16, SamplePattern::kOrderedGrid, 2.0, 24.3, 23.7),
            coverage_error(16, SamplePattern::kRotatedGrid, 2.0, 24.3, 23.7));
}

TEST(Supersample, PatternPositions) {
  const auto contains = [](const std::vector<Vec2>& v, Vec2 p) {
    return std::any_of(v.begin(), v.end(), [&](Vec2 q) { return q.x == p.x && q.y == p.y; });
  };
  EXPECT_EQ(sample_offsets(1, SamplePattern::kOrderedGrid).size(), 1u);
  EXPECT_EQ(sample_offsets(1, SamplePattern::kRotatedGrid)[0].x, 0.0f);
  const auto o4 = sample_offsets(4, SamplePattern::kOrderedGrid);
  for (Vec2 p : {Vec2{-0.25f, -0.25f}, Vec2{0.25f, -0.25f}, Vec2{-0.25f, 0.25f}, Vec2{0.25f, 0.25f}})
    EXPECT_TRUE(contains(o4, p));
  // The rotated 4-sample grid: (1/8, 3/8, 5/8, 7/8) in each axis, one each.
  const auto r4 = sample_offsets(4, SamplePattern::kRotatedGrid);
  for (Vec2 p : {Vec2{-0.375f, -0.375f}, Vec2{0.125f, -0.125f}, Vec2{0.375f, 0.125f}, Vec2{-0.125f, 0.375f}})
    EXPECT_TRUE(contains(r4, p)) << p.x << "," << p.y;
  const auto o8 = sample_offsets(8, SamplePattern::kOrderedGrid);
  EXPECT_TRUE(contains(o8, {-0.375f, -0.25f}));
  EXPECT_TRUE(contains(o8, {0.375f, 0.25f}));
  const auto o16 = sample_offsets(16, SamplePattern::kOrderedGrid);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(contains(o16, {(c + 0.5f) / 4 - 0.5f, (r + 0.5f) / 4 - 0.5f}));
  for (int n : {4, 8, 16})
    for (SamplePattern pattern : {SamplePattern::kOrderedGrid, SamplePattern::kRotatedGrid}) {
      const auto v = sample_offsets(n, pattern);
      ASSERT_EQ(v.size(), std::size_t(n));
      std::set<float> xs, ys;
      double mx = 0, my = 0;
      for (Vec2 p : v) {
        EXPECT_GT(p.x, -0.5f);
        EXPECT_LT(p.x, 0.5f);
        EXPECT_GT(p.y, -0.5f);
        EXPECT_LT(p.y, 0.5f);
        xs.insert(p.x);
        ys.insert(p.y);
        mx += p.x;
        my += p.y;
      }
      // No sample of an even grid is the centre itself; only samples == 1 is.
      EXPECT_FALSE(contains(v, {0.0f, 0.0f})) << n;
      EXPECT_NEAR(mx, 0, 1e-6) << n;  // centred on the pixel
      EXPECT_NEAR(my, 0, 1e-6) << n;
      if (pattern == SamplePattern::kRotatedGrid) {  // n-rooks: one sample per row and column
        EXPECT_EQ(xs.size(), std::size_t(n));
        EXPECT_EQ(ys.size(), std::size_t(n));
      }
    }
}

// A point seen at pixel position centre + offset lands on the centre.
TEST(Supersample, JitterMovesTheImageByTheOffset) {
  const Mat4 clip = perspective(60, 2.0f, 0.5f, 50);
  const int w = 200, h = 100;
  const Vec2 offset{0.25f, -0.375f};
  // The eye-space point that the un-jittered projection puts at pixel (10.5 + 0.25, 20.5 - 0.375).
  const float px = 10.5f + offset.x, py = 20.5f + offset.y;
  const float ndc_x = 2 * px / w - 1, ndc_y = 1 - 2 * py / h;
  Mat4 eye_from_clip;
  ASSERT_TRUE(invert(clip, eye_from_clip));
  const Vec4 e = eye_from_clip * Vec4{ndc_x, ndc_y, 0.3f, 1};
  const Vec4 c = jitter_projection(clip, offset, w, h) * e;
  EXPECT_NEAR((c.x / c.w + 1) / 2 * w, 10.5f, 1e-3f);
  EXPECT_NEAR((1 - c.y / c.w) / 2 * h, 20.5f, 1e-3f);
}

// The box resolve of a constant image gives that image exactly, and so does the tent.
TEST(Supersample, ConstantImagesResolveExactly) {
  const float value[4] = {0.3f, 0.7f, 0.123456f, 0.9f};
  for (ResolveFilter filter : {ResolveFilter::kBox, ResolveFilter::kTent})
    for (int n : {4, 8, 16}) {
      const auto offsets = sample_offsets(n, SamplePattern::kRotatedGrid);
      std::vector<double> sums;
      Resolver r(7, 5, offsets, filter, sums);
      std::vector<float> rgba(7 * 5 * 4);
      for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = value[i % 4];
      for (int i = 0; i < n; ++i) r.add(i, rgba.data(), nullptr);
      Image out(7, 5, PixelFormat::kRgba32f);
      r.finish(out, Gamma::kLinear, nullptr);
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
          const Vec4 p = out.pixel(x, y);
          ASSERT_EQ(p.x, value[0]);
          ASSERT_EQ(p.y, value[1]);
          ASSERT_EQ(p.z, value[2]);
          ASSERT_EQ(p.w, value[3]);
        }
    }
  // Through render(): an empty scene is its background at every sample count.
  Scene empty;
  RenderOptions o;
  o.width = 33;
  o.height = 17;
  o.format = PixelFormat::kRgba32f;
  o.background = {0.3f, 0.6f, 0.9f, 1};
  o.samples = 16;
  const Image img = render(empty, o);
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) ASSERT_EQ(img.pixel(x, y).y, 0.6f);
}

// The tent weighs samples of neighbouring pixels: a single white pixel column spreads
// into its neighbours, symmetrically, and the total is kept.
TEST(Supersample, TentSpreadsIntoNeighboursAndKeepsTheTotal) {
  const int w = 9, h = 3;
  const auto offsets = sample_offsets(4, SamplePattern::kOrderedGrid);
  std::vector<double> sums;
  Resolver r(w, h, offsets, ResolveFilter::kTent, sums);
  std::vector<float> rgba(w * h * 4, 0.0f);
  for (int y = 0; y < h; ++y) rgba[(y * w + 4) * 4] = 1.0f;
  for (int i = 0; i < 4; ++i) r.add(i, rgba.data(), nullptr);
  Image out(w, h, PixelFormat::kRgba32f);
  r.finish(out, Gamma::kLinear, nullptr);
  EXPECT_GT(out.pixel(3, 1).x, 0.0f);
  EXPECT_EQ(out.pixel(3, 1).x, out.pixel(5, 1).x);
  EXPECT_EQ(out.pixel(2, 1).x, 0.0f);
  EXPECT_NEAR(out.pixel(3, 1).x + out.pixel(4, 1).x + out.pixel(5, 1).x, 1.0f, 1e-6f);
}

TEST(Supersample, ImagesDoNotDependOnTheThreadCount) {
  const DemoScene demo = make_demo("antialiasing");
  const DemoPanel& panel = demo.panels[1];
  for (ResolveFilter filter : {ResolveFilter::kBox, ResolveFilter::kTent}) {
    RenderOptions o = panel.options;
    o.filter = filter;
    o.gamma = Gamma::kSrgb;
    o.samples = 8;
    o.threads = 1;
    const Image one = render(panel.scene, o);
    for (int threads : {2, 5}) {
      o.threads = threads;
      const Image many = render(panel.scene, o);
      ASSERT_EQ(std::memcmp(one.data(), many.data(), one.row_bytes() * one.height()), 0) << threads;
    }
  }
}

// Buffers are not averaged: the normal output with 16 samples is the 1-sample image.
TEST(Supersample, BufferOutputsTakeOneSample) {
  const DemoScene demo = make_demo("antialiasing");
  RenderOptions o = demo.panels[0].options;
  o.output = RenderOutput::kNormal;
  const Image one = render(demo.panels[0].scene, o);
  o.samples = 16;
  const Image sixteen = render(demo.panels[0].scene, o);
  EXPECT_EQ(std::memcmp(one.data(), sixteen.data(), one.row_bytes() * one.height()), 0);
}

TEST(Supersample, SampleCountsOtherThan1_4_8_16AreRejected) {
  for (int n : {0, 2, 3, 5, 32}) {
    EXPECT_THROW(validate_samples(n), InputError) << n;
    RenderOptions o;
    o.width = o.height = 8;
    o.samples = n;
    try {
      render(Scene{}, o);
      ADD_FAILURE() << n;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("1, 4, 8 or 16"), std::string::npos) << e.what();
    }
  }
  try {
    parse_scene("{\n  \"image\": {\"samples\": 3}\n}", "aa.json", ".");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.describe(), "aa.json:2:24: error: \"samples\" must be 1, 4, 8 or 16 (got 3)");
  }
  const SceneFile f = parse_scene(
      R"({"image": {"samples": 8, "sample_pattern": "ordered", "filter": "tent"}})", "aa.json", ".");
  EXPECT_EQ(f.options.samples, 8);
  EXPECT_EQ(f.options.sample_pattern, SamplePattern::kOrderedGrid);
  EXPECT_EQ(f.options.filter, ResolveFilter::kTent);
}

// The memory check counts the sample image and the resolve sums (48 bytes a pixel).
TEST(Supersample, MemoryIsCheckedBeforeRendering) {
  RenderOptions o;
  o.width = o.height = 1000;
  setenv("SOFTLIGHT_MEMORY_LIMIT", "20M", 1);  // one sample: about 8 MB; supersampled: about 56 MB
  EXPECT_NO_THROW(render(Scene{}, o));
  o.samples = 4;
  EXPECT_THROW(render(Scene{}, o), LimitError);
  unsetenv("SOFTLIGHT_MEMORY_LIMIT");
}

}  // namespace
}  // namespace softlight
