// Documented maxima (docs/robustness.md) are refused before memory is committed: the
// largest single allocation during a refused call stays small (io/allocation_tracker
// replaces operator new in this binary and records the largest request).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/memory.hpp"
#include "io/allocation_tracker.hpp"
#include "softlight/error.hpp"
#include "softlight/image.hpp"
#include "softlight/png.hpp"
#include "softlight/scene.hpp"
#include "softlight/scene_file.hpp"
#if __has_include("softlight/texture_file.hpp")
#include "softlight/texture_file.hpp"
#endif

namespace {

using namespace softlight;
constexpr std::size_t kSmall = std::size_t{1} << 20;

// A PNG signature and an IHDR claiming width x height, then IEND (no pixel data).
std::vector<std::uint8_t> png_header(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> b = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (std::uint32_t v : {width, height})
    for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
  b.insert(b.end(), {8, 6, 0, 0, 0});
  b.insert(b.end(), {0, 0, 0, 0});  // CRC (wrong: the size check comes first)
  b.insert(b.end(), {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82});
  return b;
}

template <typename F>
std::string refusal(F&& f) {
  test::reset_largest_allocation();
  try {
    f();
  } catch (const Error& e) {
    EXPECT_LT(test::largest_allocation(), kSmall) << "allocated before refusing: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return "";
}

TEST(Limits, ImageSidesAreCheckedBeforeAllocating) {
  for (auto [w, h] : std::vector<std::pair<int, int>>{{16385, 1}, {1, 16385}, {0, 5}, {5, -1}, {1 << 30, 1 << 30}}) {
    const std::string m = refusal([&, w = w, h = h] { Image image(w, h, PixelFormat::kRgba32f); });
    EXPECT_NE(m.find("16384"), std::string::npos) << m;
  }
  // The largest float image, 16384 x 16384 x 16 bytes = 4 GiB: width x height x bytes
  // per pixel is computed in 64 bits (it is 2^32), and rows are addressed with size_t.
  static_assert(sizeof(std::size_t) == 8);
  Image probe(1, 1, PixelFormat::kRgba32f);
  EXPECT_EQ(probe.row_bytes(), 16u);
  EXPECT_EQ(static_cast<std::size_t>(kMaxImageSide) * kMaxImageSide * 16, std::size_t{1} << 32);
}

TEST(Limits, RenderSizeIsCheckedBeforeAllocating) {
  Scene scene;
  scene.add(make_cube(1), Material{});
  for (auto [w, h] : std::vector<std::pair<int, int>>{{16385, 16}, {16, 16385}, {0, 0}, {-5, 10}}) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    const std::string m = refusal([&] { render(scene, o); });
    EXPECT_NE(m.find("16384"), std::string::npos) << m;
  }
}

TEST(Limits, PngClaimingTwoToTheThirtyOnePixelsASideIsRefusedBeforeAllocating) {
  for (auto [w, h] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {1u << 31, 1u << 31}, {0x7fffffffu, 0x7fffffffu}, {16385, 1}, {1, 16385}, {0xffffffffu, 1}}) {
    const std::vector<std::uint8_t> bytes = png_header(w, h);
    const std::string m = refusal([&] { decode_png(bytes.data(), bytes.size(), "huge.png"); });
    EXPECT_NE(m.find("16384"), std::string::npos) << m;
  }
  // 16384 x 16384 is within the side limit, but 40 bytes cannot inflate to 1 GiB.
  const std::vector<std::uint8_t> max = png_header(16384, 16384);
  const std::string m = refusal([&] { decode_png(max.data(), max.size(), "max.png"); });
  EXPECT_FALSE(m.empty());
}

TEST(Limits, HostilePngFilesAreRefusedWithTheirNameBeforeAllocating) {
  const std::filesystem::path dir = std::filesystem::path(SOFTLIGHT_SOURCE_DIR) / "tests" / "data" / "hostile";
  std::map<std::string, std::string> expected;
  std::ifstream list(dir / "expected.txt");
  for (std::string line; std::getline(list, line);)
    if (!line.empty() && line[0] != '#') expected[line.substr(0, line.find('\t'))] = line.substr(line.find('\t') + 1);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".png") continue;
    ++files;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(expected.count(name)) << name << " has no line in expected.txt";
    test::reset_largest_allocation();
    try {
      read_png(e.path().string());
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& error) {
      EXPECT_NE(error.file().find(name), std::string::npos) << error.describe();
      EXPECT_NE(std::string(error.what()).find(expected[name]), std::string::npos) << error.describe();
      // The file itself is read into memory first; nothing else of any size.
      EXPECT_LT(test::largest_allocation(), kSmall + std::filesystem::file_size(e.path())) << name;
    }
  }
  EXPECT_GE(files, 6);
}

#if __has_include("softlight/texture.hpp")
TEST(Limits, TextureSidesAndTexelCountAreCheckedBeforeAllocating) {
  TextureImage big;
  big.width = kMaxTextureSide + 1;
  big.height = 1;
  refusal([&] { Texture t(big); });
  big.width = big.height = 8192;  // 64 Mi texels: sides fine, count over kMaxTextureTexels
  refusal([&] { Texture t(big); });
  const std::vector<std::uint8_t> bytes = png_header(8192, 8192);
  refusal([&] { decode_texture(bytes.data(), bytes.size(), "big.png", ColorSpace::kSrgb); });
}
#endif

TEST(Limits, SceneFileNestingAndCountsAreRefusedBeforeBuilding) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_NE(refusal([&] { parse_scene(deep, "deep.json", "."); }).find("nest"), std::string::npos);
  std::string lights = R"({"lights": [)";
  for (std::size_t i = 0; i <= kMaxSceneLights; ++i)
    lights += std::string(i ? "," : "") + R"({"type": "point", "position": [0, 0, 0]})";
  lights += "]}";
  test::reset_largest_allocation();
  EXPECT_THROW(parse_scene(lights, "lights.json", "."), InputError);
}

class MemoryLimit : public ::testing::Test {
 protected:
  void TearDown() override { unsetenv("SOFTLIGHT_MEMORY_LIMIT"); }
};

TEST_F(MemoryLimit, EstimateCountsImageDepthTrianglesAndVertices) {
  EXPECT_EQ(render_memory_bytes(100, 10, 4, 0, 0), 100u * 10 * 8);
  EXPECT_EQ(render_memory_bytes(100, 10, 16, 0, 0), 100u * 10 * 20);
  EXPECT_EQ(render_memory_bytes(1, 1, 4, 1000, 10), 8u + 200 * 1000 + 120 * 10);
  // The largest float render: 16384^2 x 20 bytes, no overflow.
  EXPECT_EQ(render_memory_bytes(16384, 16384, 16, 0, 0), std::uint64_t{20} << 28);
}

TEST_F(MemoryLimit, RenderBeyondTheAvailableMemoryIsRefusedBeforeAllocating) {
  setenv("SOFTLIGHT_MEMORY_LIMIT", "1M", 1);
  EXPECT_EQ(available_memory_bytes(), std::uint64_t{1} << 20);
  Scene scene;
  scene.add(make_uv_sphere(1, 64, 32), Material{});
  RenderOptions o;
  o.width = 1024;
  o.height = 1024;
  const std::string m = refusal([&] { render(scene, o); });
  // 1024 x 1024 x 8 bytes of buffers (8 MiB) and the sphere (about 4k triangles, 2k vertices: 1 MiB).
  EXPECT_NE(m.find("render of 1024x1024 pixels needs about 9.0 MiB but only 1.0 MiB is available"), std::string::npos)
      << m;
  o.width = o.height = 64;  // 64 KiB for the buffers, plus the sphere's ~4k triangles
  const std::string triangles = refusal([&] { render(scene, o); });
  EXPECT_NE(triangles.find("needs about"), std::string::npos);
  setenv("SOFTLIGHT_MEMORY_LIMIT", "64M", 1);
  EXPECT_NO_THROW(render(scene, o));
}

TEST_F(MemoryLimit, MalformedLimitIsAnError) {
  for (const char* bad : {"lots", "12T", "-5", "1.5G", "99999999999999G"}) {
    setenv("SOFTLIGHT_MEMORY_LIMIT", bad, 1);
    EXPECT_THROW(available_memory_bytes(), LimitError) << bad;
  }
  setenv("SOFTLIGHT_MEMORY_LIMIT", "2G", 1);
  EXPECT_EQ(available_memory_bytes() <= (std::uint64_t{2} << 30), true);
}

TEST_F(MemoryLimit, WithoutALimitTheMachinesMemoryIsReported) {
  const std::uint64_t available = available_memory_bytes();
  EXPECT_GT(available, std::uint64_t{16} << 20);
}

}  // namespace
