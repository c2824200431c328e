// Concurrency: several render() calls from different threads through the C++ API, and
// several GL contexts rendering at once on different threads, give exactly the images
// they give one at a time. scripts/sanitize.sh runs these under ThreadSanitizer
// (label threads), where any data race between the calls is a failure.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

// Scene `k`: a sphere and a torus lit differently for each k, so images differ.
Scene scene(int k) {
  Scene s;
  s.camera.position = {0.5f * k, 1, 4};
  Material m;
  m.diffuse = {0.2f + 0.1f * k, 0.5f, 0.8f - 0.1f * k, 1};
  m.specular = {1, 1, 1};
  m.shininess = 16.0f + 8 * k;
  s.add(make_uv_sphere(1, 24 + 4 * k, 12 + 2 * k), m);
  s.add(make_torus(1.2f, 0.2f, 24, 8), m, rotate(30.0f * k, {1, 0, 0}));
  PointLight lamp;
  lamp.position = {2.0f - k, 3, 2};
  s.lights.push_back(lamp);
  SpotLight spot;
  spot.position = {0, 0, 3};
  spot.direction = {0, 0, -1};
  spot.cutoff_degrees = 20.0f + 5 * k;
  s.lights.push_back(spot);
  return s;
}

RenderOptions options(int k) {
  RenderOptions o;
  o.width = 96 + 16 * k;
  o.height = 72;
  o.threads = 1 + k % 3;  // each call with its own pipeline threads
  o.shading = static_cast<ShadingMode>(k % 3);
  o.format = k % 2 ? PixelFormat::kRgba32f : PixelFormat::kRgba8;
  return o;
}

std::vector<std::uint8_t> bytes(const Image& image) {
  return {image.data(), image.data() + image.row_bytes() * image.height()};
}

TEST(ConcurrentRender, ThreadsCallingRenderGetTheSequentialImages) {
  constexpr int kCalls = 4;
  std::vector<Scene> scenes;
  std::vector<std::vector<std::uint8_t>> alone;
  for (int k = 0; k < kCalls; ++k) {
    scenes.push_back(scene(k));
    alone.push_back(bytes(render(scenes[k], options(k))));
  }
  for (int round = 0; round < 2; ++round) {
    std::vector<std::vector<std::uint8_t>> together(kCalls);
    std::vector<std::thread> threads;
    for (int k = 0; k < kCalls; ++k)
      threads.emplace_back([&, k] { together[k] = bytes(render(scenes[k], options(k))); });
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < kCalls; ++k) EXPECT_EQ(together[k], alone[k]) << "call " << k << ", round " << round;
  }
}

TEST(ConcurrentRender, ThreadsSharingOneSceneGetTheSameImage) {
  // The Scene (and its meshes) is read by every call at once; nothing in it is written.
  const Scene shared = scene(1);
  const RenderOptions o = options(2);
  const std::vector<std::uint8_t> alone = bytes(render(shared, o));
  std::vector<std::vector<std::uint8_t>> together(3);
  std::vector<std::thread> threads;
  for (int k = 0; k < 3; ++k) threads.emplace_back([&, k] { together[k] = bytes(render(shared, o)); });
  for (std::thread& t : threads) t.join();
  for (const auto& image : together) EXPECT_EQ(image, alone);
}

// GL program `k` in its own context and buffer: lit quadrics, a display list and a
// vertex array, so the contexts exercise state, lists and arrays at once.
std::vector<std::uint8_t> gl_program(int k) {
  const int w = 80 + 8 * k, h = 60;
  std::vector<std::uint8_t> buffer(static_cast<std::size_t>(w) * h * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (ctx == nullptr || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h)) return {};
  glClearColor(0.1f * k, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[] = {1.0f - k, 2, 3, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glShadeModel(k % 2 ? GL_SMOOTH : GL_PHONG_WIN);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45, static_cast<double>(w) / h, 0.5, 20);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  GLUquadric* q = gluNewQuadric();
  gluSphere(q, 1, 20 + k, 10 + k);
  gluDeleteQuadric(q);
  glEndList();
  glCallList(list);
  const GLfloat verts[] = {-2, -1, 0, 2, -1, 0, 0, -2, -1};
  const GLfloat normals[] = {0, 0, 1, 0, 0, 1, 0, 1, 0};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, verts);
  glNormalPointer(GL_FLOAT, 0, normals);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glFinish();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return buffer;
}

TEST(ConcurrentGl, ContextsOnFourThreadsGetTheSequentialImages) {
  constexpr int kContexts = 4;
  std::vector<std::vector<std::uint8_t>> alone;
  for (int k = 0; k < kContexts; ++k) {
    alone.push_back(gl_program(k));
    ASSERT_FALSE(alone.back().empty());
  }
  for (int round = 0; round < 2; ++round) {
    std::vector<std::vector<std::uint8_t>> together(kContexts);
    std::vector<std::thread> threads;
    for (int k = 0; k < kContexts; ++k) threads.emplace_back([&, k] { together[k] = gl_program(k); });
    for (std::thread& t : threads) t.join();
    for (int k = 0; k < kContexts; ++k) EXPECT_EQ(together[k], alone[k]) << "context " << k << ", round " << round;
  }
}

TEST(ConcurrentGl, SharedDisplayListsCalledFromTwoThreads) {
  // Two contexts sharing lists: one compiles, then both call the list at once.
  OSMesaContext first = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, first);
  ASSERT_NE(second, nullptr);
  std::vector<std::uint8_t> a(32 * 32 * 4), b(32 * 32 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(first, a.data(), GL_UNSIGNED_BYTE, 32, 32));
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.5f, 0);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glEndList();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  auto draw = [list](OSMesaContext ctx, std::vector<std::uint8_t>* buffer) {
    OSMesaMakeCurrent(ctx, buffer->data(), GL_UNSIGNED_BYTE, 32, 32);
    for (int i = 0; i < 20; ++i) glCallList(list);
    glFinish();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  };
  std::thread t1(draw, first, &a), t2(draw, second, &b);
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[(16 * 32 + 16) * 4], 255);
  OSMesaDestroyContext(second);
  OSMesaDestroyContext(first);
}

}  // namespace
