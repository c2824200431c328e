// Frames drawn in batches (Frame::batch_bytes): the same bytes in every target format
// whatever the batching, and big frames really are split.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "softlight/error.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace softlight {
namespace {

constexpr int kW = 150, kH = 110;

// Overlapping depth-tested triangles in clip space with colours over the whole range
// (so every byte value is stored and loaded again between batches): several small draws,
// one draw of many triangles whose indices run through a long vertex array in order
// (split by vertex ranges), and one whose indices jump around it.
struct Geometry {
  std::vector<std::vector<Vec4>> positions, colors;
  std::vector<std::vector<std::uint32_t>> indices;
};

Geometry make_geometry() {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> pos(-1.2f, 1.2f), depth(-0.9f, 0.9f), unit(0.0f, 1.0f);
  Geometry g;
  auto add = [&](int triangles, bool shuffled) {
    std::vector<Vec4> p, c;
    std::vector<std::uint32_t> idx;
    const int vertices = triangles + 2;
    for (int i = 0; i < vertices; ++i) {
      // Consecutive vertices near each other, so a strip's triangles are small.
      const float cx = pos(rng), cy = pos(rng);
      p.push_back({cx, cy, depth(rng), 1.0f});
      c.push_back({unit(rng), unit(rng), unit(rng), unit(rng)});
    }
    for (int t = 0; t < triangles; ++t) {
      std::uint32_t a = t, b = t + 1, d = t + 2;
      if (shuffled) a = rng() % vertices, b = rng() % vertices, d = rng() % vertices;
      idx.insert(idx.end(), {a, b, d});
    }
    g.positions.push_back(std::move(p));
    g.colors.push_back(std::move(c));
    g.indices.push_back(std::move(idx));
  };
  for (int i = 0; i < 5; ++i) add(300 + 50 * i, false);
  add(9000, false);
  add(2500, true);
  for (int i = 0; i < 3; ++i) add(100, false);
  return g;
}

Frame make_frame(const Geometry& g, std::size_t batch_bytes, bool clear) {
  Frame f;
  f.clear_color = clear;
  f.clear_depth = clear;
  f.clear_color_value = {0.2f, 0.4f, 0.6f, 0.8f};
  f.batch_bytes = batch_bytes;
  for (std::size_t i = 0; i < g.positions.size(); ++i) {
    DrawState s;
    s.lit = false;
    s.shading = i % 3 == 0 ? ShadingMode::kFlat : ShadingMode::kGouraud;
    s.depth_test = true;
    s.depth_func = i % 2 ? DepthTest::kLess : DepthTest::kLessEqual;
    Draw d;
    d.geometry.positions = g.positions[i];
    d.geometry.colors = g.colors[i];
    d.geometry.indices = g.indices[i];
    d.state = static_cast<std::uint32_t>(f.states.size());
    f.states.push_back(s);
    f.draws.push_back(d);
  }
  return f;
}

int bytes_per_pixel(TargetFormat f) {
  switch (f) {
    case TargetFormat::kRgb8:
    case TargetFormat::kBgr8: return 3;
    case TargetFormat::kRgba32f: return 16;
    default: return 4;
  }
}

struct Result {
  std::vector<std::uint8_t> color;
  std::vector<float> depth;
  int progress_total = 0, progress_last = 0;
};

// Renders twice into the same buffers: the first frame clears, the second draws over it
// without clearing (so loading a target that was stored by a previous frame is covered).
Result render(const Geometry& g, TargetFormat format, Gamma gamma, bool clamp, std::size_t batch_bytes,
              int threads) {
  Result r;
  const int bpp = bytes_per_pixel(format);
  r.color.assign(static_cast<std::size_t>(kW) * kH * bpp, 0);
  r.depth.assign(static_cast<std::size_t>(kW) * kH, 1.0f);
  ColorTarget t;
  t.data = r.color.data();
  t.width = kW;
  t.height = kH;
  t.row_stride = static_cast<std::ptrdiff_t>(kW) * bpp;
  t.format = format;
  t.gamma = gamma;
  t.clamp = clamp;
  Pipeline pipeline(threads);
  pipeline.render(make_frame(g, batch_bytes, true), t, r.depth.data());
  Frame again = make_frame(g, batch_bytes, false);
  for (DrawState& s : again.states) s.depth_func = DepthTest::kAlways;
  again.draws.resize(2);
  again.progress = [&r](int done, int total) {
    r.progress_total = total;
    r.progress_last = std::max(r.progress_last, done);
  };
  pipeline.render(again, t, r.depth.data());
  return r;
}

TEST(Batches, EveryTargetFormatGetsTheSameBytesWhateverTheBatching) {
  const Geometry g = make_geometry();
  for (TargetFormat format : {TargetFormat::kRgba8, TargetFormat::kBgra8, TargetFormat::kArgb8, TargetFormat::kRgb8,
                              TargetFormat::kBgr8, TargetFormat::kRgba32f})
    for (Gamma gamma : {Gamma::kLinear, Gamma::kSrgb})
      for (bool clamp : {true, false}) {
        if (clamp == false && format != TargetFormat::kRgba32f) continue;
        const Result whole = render(g, format, gamma, clamp, 0, 2);
        for (std::size_t budget : {std::size_t{1}, std::size_t{150000}, std::size_t{600000}})
          for (int threads : {1, 3}) {
            const Result split = render(g, format, gamma, clamp, budget, threads);
            const std::string what = "format " + std::to_string(static_cast<int>(format)) + ", gamma " +
                                     std::to_string(static_cast<int>(gamma)) + ", clamp " + std::to_string(clamp) +
                                     ", budget " + std::to_string(budget) + ", threads " + std::to_string(threads);
            EXPECT_TRUE(split.color == whole.color) << what;
            EXPECT_TRUE(split.depth == whole.depth) << what;
          }
      }
}

TEST(Batches, SmallBudgetsSplitTheFrameAndProgressStillEndsAtTheTotal) {
  const Geometry g = make_geometry();
  const int tiles = ((kW + kDefaultTileSize - 1) / kDefaultTileSize) * ((kH + kDefaultTileSize - 1) / kDefaultTileSize);
  const Result whole = render(g, TargetFormat::kRgba8, Gamma::kLinear, true, 0, 2);
  EXPECT_EQ(whole.progress_total, tiles);  // one batch
  EXPECT_EQ(whole.progress_last, tiles);
  // The second frame has two draws of 300 and 350 triangles: one chunk each, so a
  // budget below one chunk's records makes two batches.
  const Result split = render(g, TargetFormat::kRgba8, Gamma::kLinear, true, 1, 2);
  EXPECT_EQ(split.progress_total, 2 * tiles);
  EXPECT_EQ(split.progress_last, 2 * tiles);
}

// Through the public API: lit scenes in every shading mode, with shadows, in 8-bit and
// float, linear and sRGB, many objects and one big mesh, are the same bytes with the
// front half's memory cut to 64 KiB.
TEST(Batches, LitScenesAreTheSameWithATinyBatchBudget) {
  Scene scene;
  scene.camera.position = {0, 1.5f, 5};
  PointLight p;
  p.position = {2, 3, 2};
  p.shadow.enabled = true;
  scene.lights.push_back(p);
  scene.lights.push_back(DirectionalLight{});
  for (int i = 0; i < 12; ++i) {
    Material m;
    m.diffuse = {0.2f + 0.06f * i, 0.5f, 0.9f - 0.05f * i, 1.0f};
    m.shininess = 8.0f + 4.0f * i;
    scene.add(make_uv_sphere(0.3f, 24, 12), m, translate({-1.6f + 0.3f * i, 0.3f * (i % 3), -0.2f * (i % 4)}));
  }
  scene.add(make_plane(6.0f, 6.0f, 120, 120), Material{}, translate({0, -0.4f, 0}));
  for (ShadingMode shading : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
    for (PixelFormat format : {PixelFormat::kRgba8, PixelFormat::kRgba32f})
      for (Gamma gamma : {Gamma::kLinear, Gamma::kSrgb}) {
        RenderOptions o;
        o.width = 160;
        o.height = 120;
        o.shading = shading;
        o.format = format;
        o.gamma = gamma;
        o.threads = 2;
        const Image whole = render(scene, o);
        o.batch_bytes = 64 << 10;
        const Image split = render(scene, o);
        ASSERT_EQ(whole.row_bytes(), split.row_bytes());
        EXPECT_EQ(std::memcmp(whole.data(), split.data(), whole.row_bytes() * whole.height()), 0)
            << "shading " << static_cast<int>(shading) << ", format " << static_cast<int>(format) << ", gamma "
            << static_cast<int>(gamma);
      }
}

}  // namespace
}  // namespace softlight
