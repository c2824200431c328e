// The Renderer the caller owns: it renders what render() renders, byte for byte, and
// keeps doing so when reused across scenes, thread counts, outputs, failed renders and
// threads of the caller's own.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

#include "softlight/error.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace softlight {
namespace {

// A shiny sphere over a floor, lit by a spot light that casts shadows: every stage of
// a render (shadow maps, the colour pass) takes part.
Scene sphere_on_floor(float sphere_x) {
  Scene s;
  s.camera.position = {0, 2.5f, 5};
  s.camera.target = {0, 0.5f, 0};
  Material red;
  red.diffuse = {0.8f, 0.15f, 0.1f, 1};
  red.specular = {0.9f, 0.9f, 0.9f};
  red.shininess = 50;
  s.add(make_uv_sphere(0.8f, 48, 24), red, translate({sphere_x, 0.8f, 0}));
  s.add(make_plane(8, 8, 8, 8), Material{});
  SpotLight spot;
  spot.position = {1, 4, 2};
  spot.direction = Vec3{0, 0, 0} - spot.position;
  spot.cutoff_degrees = 35;
  spot.shadow.enabled = true;
  spot.shadow.resolution = 256;
  s.lights.push_back(spot);
  return s;
}

RenderOptions small(int threads) {
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.threads = threads;
  return o;
}

bool same_bytes(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.format() != b.format()) return false;
  for (int y = 0; y < a.height(); ++y)
    if (std::memcmp(a.row(y), b.row(y), a.row_bytes()) != 0) return false;
  return true;
}

TEST(Renderer, RendersWhatRenderRenders) {
  const Scene scene = sphere_on_floor(0);
  const Image expected = render(scene, small(2));
  Renderer renderer;
  EXPECT_TRUE(same_bytes(renderer.render(scene, small(2)), expected));
}

TEST(Renderer, ReusedAcrossScenesThreadCountsAndOutputs) {
  // Each render of a reused Renderer equals a render by a fresh one.
  Renderer reused;
  int case_index = 0;
  for (int threads : {1, 3, 1, 2}) {
    const Scene scene = sphere_on_floor(-0.5f + 0.25f * static_cast<float>(case_index));
    RenderOptions o = small(threads);
    o.samples = case_index % 2 == 0 ? 1 : 4;  // the sample passes and their buffers too
    o.ssao.enabled = case_index == 2;
    Renderer fresh;
    EXPECT_TRUE(same_bytes(reused.render(scene, o), fresh.render(scene, o))) << "case " << case_index;
    ++case_index;
  }
}

TEST(Renderer, UsableAfterAFailedRender) {
  Renderer renderer;
  const Scene good = sphere_on_floor(0);
  const Image before = renderer.render(good, small(2));
  Scene bad = good;
  bad.camera.up = bad.camera.target - bad.camera.position;  // parallel to the view direction
  EXPECT_THROW(renderer.render(bad, small(2)), InputError);
  RenderOptions huge = small(2);
  huge.width = kMaxImageSide + 1;
  EXPECT_THROW(renderer.render(good, huge), LimitError);
  EXPECT_TRUE(same_bytes(renderer.render(good, small(2)), before));
}

TEST(Renderer, OnePerCallerThreadRendersInParallel) {
  // Two threads of the caller, each with its own Renderer, and a third using render()
  // while the library's own Renderer may be busy: all give the serial result.
  const Scene a = sphere_on_floor(-0.4f), b = sphere_on_floor(0.4f);
  const Image expected_a = render(a, small(2)), expected_b = render(b, small(2));
  std::vector<Image> got(6);
  std::vector<std::thread> threads;
  threads.emplace_back([&] {
    Renderer r;
    got[0] = r.render(a, small(2));
    got[1] = r.render(b, small(1));
  });
  threads.emplace_back([&] {
    Renderer r;
    got[2] = r.render(b, small(2));
    got[3] = r.render(a, small(1));
  });
  threads.emplace_back([&] {
    got[4] = render(a, small(2));
    got[5] = render(b, small(2));
  });
  for (std::thread& t : threads) t.join();
  EXPECT_TRUE(same_bytes(got[0], expected_a));
  EXPECT_TRUE(same_bytes(got[1], expected_b));
  EXPECT_TRUE(same_bytes(got[2], expected_b));
  EXPECT_TRUE(same_bytes(got[3], expected_a));
  EXPECT_TRUE(same_bytes(got[4], expected_a));
  EXPECT_TRUE(same_bytes(got[5], expected_b));
}

TEST(Renderer, MovedRendererKeepsRendering) {
  const Scene scene = sphere_on_floor(0);
  Renderer first;
  const Image expected = first.render(scene, small(2));
  Renderer second = std::move(first);
  EXPECT_TRUE(same_bytes(second.render(scene, small(2)), expected));
}

}  // namespace
}  // namespace softlight
