// Textures: storage and mip chains, sampling (filters, wraps, level of detail), file
// loading and its limits, and GL's texture environment. Expected values are derived by
// hand in the comments beside them.
#include "softlight/texture_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

// <jpeglib.h> needs size_t and FILE declared first.
#include <jpeglib.h>

#include "io/jpeg_decode.hpp"
#include "io/allocation_tracker.hpp"
#include "softlight/error.hpp"
#include "softlight/png.hpp"

namespace softlight {
namespace {

namespace fs = std::filesystem;

std::string output_dir() {
  const std::string dir = std::string(SOFTLIGHT_TEST_OUTPUT_DIR) + "/effects";
  fs::create_directories(dir);
  return dir;
}

std::string data_path(const std::string& name) {
  return std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/textures/" + name;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

TextureImage make_image(int width, int height, const std::function<Vec4(int, int)>& texel) {
  TextureImage image;
  image.width = width;
  image.height = height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.texels.push_back(texel(x, y));
  return image;
}

TextureImage random_image(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  return make_image(width, height, [&](int, int) {
    return Vec4{unit(rng), unit(rng), unit(rng), unit(rng)};
  });
}

// Texel (x, y) holds (x, y, 0, 1): bilinear filtering reproduces the continuous
// coordinate in texel units, x = u w - 1/2, exactly where it interpolates.
Texture gradient(int width, int height) {
  return Texture(make_image(width, height, [](int x, int y) {
    return Vec4{static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f};
  }));
}

SamplerState sampler(TextureFilter min_filter, TextureFilter mag_filter,
                     TextureWrap wrap = TextureWrap::kClampToEdge) {
  SamplerState state;
  state.min_filter = min_filter;
  state.mag_filter = mag_filter;
  state.wrap_s = wrap;
  state.wrap_t = wrap;
  return state;
}

const SamplerState kLinear = sampler(TextureFilter::kLinear, TextureFilter::kLinear);
const SamplerState kNearest = sampler(TextureFilter::kNearest, TextureFilter::kNearest);

Vec4 level_mean(const TextureLevel& level) {
  double sum[4] = {0, 0, 0, 0};
  for (int y = 0; y < level.height; ++y)
    for (int x = 0; x < level.width; ++x)
      for (int c = 0; c < 4; ++c) sum[c] += level.texel(x, y)[c];
  const double n = static_cast<double>(level.width) * level.height;
  return {static_cast<float>(sum[0] / n), static_cast<float>(sum[1] / n), static_cast<float>(sum[2] / n),
          static_cast<float>(sum[3] / n)};
}

void expect_vec4_near(Vec4 actual, Vec4 expected, float tolerance, const std::string& what) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(actual[c], expected[c], tolerance) << what << " channel " << c;
}

// Runs `body`, which must throw InputError; returns its message and checks file().
std::string input_error(const std::function<void()>& body, const std::string& file) {
  try {
    body();
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file);
    return error.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

// ---- Filtering -------------------------------------------------------------------

TEST(TextureFilter, BilinearGradientIsExactAtCentresAndHalfway) {
  const Texture texture = gradient(8, 4);
  for (int x = 0; x < 8; ++x) {
    // Texel centre (x + 1/2) / 8: the texel itself, exactly.
    const Vec4 centre = sample(texture, {(x + 0.5f) / 8.0f, 0.5f / 4.0f}, kLinear);
    EXPECT_EQ(centre.x, static_cast<float>(x));
    EXPECT_EQ(centre.y, 0.0f);
    if (x < 7) {
      // Halfway between centres x and x + 1 (u = (x + 1) / 8): their mean.
      const Vec4 half = sample(texture, {(x + 1.0f) / 8.0f, 1.0f / 4.0f}, kLinear);
      EXPECT_EQ(half.x, x + 0.5f);
      EXPECT_EQ(half.y, 0.5f);
    }
  }
  // Anywhere between the outer centres: x = 8 u - 1/2, y = 4 v - 1/2.
  for (float u = 0.5f / 8; u <= 7.5f / 8; u += 0.013f) {
    for (float v = 0.5f / 4; v <= 3.5f / 4; v += 0.037f) {
      const Vec4 value = sample(texture, {u, v}, kLinear);
      EXPECT_NEAR(value.x, 8 * u - 0.5f, 1e-5f) << u;
      EXPECT_NEAR(value.y, 4 * v - 0.5f, 1e-5f) << v;
    }
  }
}

TEST(TextureFilter, BilinearAtCentresReturnsArbitraryTexelsUnchanged) {
  const TextureImage image = random_image(16, 8, 3);
  const Texture texture(image);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 16; ++x) {
      const Vec4 value = sample(texture, {(x + 0.5f) / 16, (y + 0.5f) / 8}, kLinear);
      EXPECT_EQ(value, image.texels[static_cast<std::size_t>(y) * 16 + x]) << x << "," << y;
    }
  }
}

TEST(TextureFilter, NearestPicksTheTexelRightOfAnExactBoundary) {
  // u = k / 8 is the edge between texels k - 1 and k; floor(8 u) = k picks texel k.
  const Texture texture = gradient(8, 1);
  for (int k = 0; k < 8; ++k) {
    const float edge = k / 8.0f;
    EXPECT_EQ(sample(texture, {edge, 0.5f}, kNearest).x, static_cast<float>(k));
    if (k > 0) {
      EXPECT_EQ(sample(texture, {std::nextafter(edge, 0.0f), 0.5f}, kNearest).x, static_cast<float>(k - 1));
    }
  }
  // u = 1: repeat wraps to texel 0; clamp and mirror stay on the last texel.
  SamplerState state = kNearest;
  state.wrap_s = TextureWrap::kRepeat;
  EXPECT_EQ(sample(texture, {1.0f, 0.5f}, state).x, 0.0f);
  state.wrap_s = TextureWrap::kClampToEdge;
  EXPECT_EQ(sample(texture, {1.0f, 0.5f}, state).x, 7.0f);
  state.wrap_s = TextureWrap::kMirroredRepeat;
  EXPECT_EQ(sample(texture, {1.0f, 0.5f}, state).x, 7.0f);
}

TEST(TextureFilter, MipmapFilterInMagFilterActsAsItsWithinLevelFilter) {
  const Texture texture = gradient(4, 1);
  const SamplerState state = sampler(TextureFilter::kLinear, TextureFilter::kLinearMipmapNearest);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, state).x, 1.5f);
}

// ---- Wrapping ----------------------------------------------------------------------

struct WrapCase {
  float u;
  float repeat, clamp, mirror;
};

TEST(TextureWrap, LinearFilteringOutsideTheUnitSquare) {
  // 4x1 gradient, x = 4 u' - 1/2 where u' is the wrapped coordinate:
  // repeat: u' = u - floor(u); mirrored: u' = that, or 1 - that when floor(u) is odd;
  // clamp: texels 0 and 3 extend outwards.
  const Texture texture = gradient(4, 1);
  const WrapCase cases[] = {
      {-0.25f, 2.5f, 0.0f, 0.5f},  // u' = 0.75 | left of texel 0 | mirrored u' = 0.25
      {1.25f, 0.5f, 3.0f, 2.5f},   // u' = 0.25 | right of 3      | mirrored u' = 0.75
      {-1.25f, 2.5f, 0.0f, 2.5f},  // u' = 0.75 | 0               | floor -2 even: 0.75
      {2.25f, 0.5f, 3.0f, 0.5f},   // u' = 0.25 | 3               | floor 2 even: 0.25
      {1.75f, 2.5f, 3.0f, 0.5f},   // u' = 0.75 | 3               | floor 1 odd: 0.25
      {0.0f, 1.5f, 0.0f, 0.0f},    // repeat blends texels 3 and 0; mirror texel 0 with itself
      {1.0f, 1.5f, 3.0f, 3.0f},
  };
  for (const WrapCase& c : cases) {
    SamplerState state = kLinear;
    state.wrap_s = TextureWrap::kRepeat;
    EXPECT_EQ(sample(texture, {c.u, 0.5f}, state).x, c.repeat) << "repeat u=" << c.u;
    state.wrap_s = TextureWrap::kClampToEdge;
    EXPECT_EQ(sample(texture, {c.u, 0.5f}, state).x, c.clamp) << "clamp u=" << c.u;
    state.wrap_s = TextureWrap::kMirroredRepeat;
    EXPECT_EQ(sample(texture, {c.u, 0.5f}, state).x, c.mirror) << "mirror u=" << c.u;
  }
}

TEST(TextureWrap, NearestOutsideTheUnitSquare) {
  // 2x2 gradient: u = -0.25 is 2 u = -0.5, the centre of the texel left of 0.
  const Texture texture = gradient(2, 2);
  SamplerState state = kNearest;
  state.wrap_s = TextureWrap::kRepeat;
  EXPECT_EQ(sample(texture, {-0.25f, 0.25f}, state).x, 1.0f);
  EXPECT_EQ(sample(texture, {1.25f, 0.25f}, state).x, 0.0f);
  state.wrap_s = TextureWrap::kClampToEdge;
  EXPECT_EQ(sample(texture, {-0.25f, 0.25f}, state).x, 0.0f);
  EXPECT_EQ(sample(texture, {1.25f, 0.25f}, state).x, 1.0f);
  state.wrap_s = TextureWrap::kMirroredRepeat;
  EXPECT_EQ(sample(texture, {-0.25f, 0.25f}, state).x, 0.0f);
  EXPECT_EQ(sample(texture, {1.25f, 0.25f}, state).x, 1.0f);
}

TEST(TextureWrap, SAndTWrapIndependently) {
  const Texture texture = gradient(4, 4);
  SamplerState state = kLinear;
  state.wrap_s = TextureWrap::kRepeat;
  state.wrap_t = TextureWrap::kClampToEdge;
  const Vec4 value = sample(texture, {-0.25f, -0.25f}, state);
  EXPECT_EQ(value.x, 2.5f);
  EXPECT_EQ(value.y, 0.0f);
}

TEST(TextureWrap, MirroredRepeatIsSymmetricAboutZeroAndOne) {
  const Texture texture(random_image(5, 3, 11));
  SamplerState state = kLinear;
  state.wrap_s = state.wrap_t = TextureWrap::kMirroredRepeat;
  for (float x : {0.01f, 0.13f, 0.37f, 0.5f, 0.71f}) {
    const Vec4 inside = sample(texture, {x, 0.5f}, state);
    expect_vec4_near(sample(texture, {-x, 0.5f}, state), inside, 1e-5f, "mirror at 0");
    const Vec4 near_one = sample(texture, {1.0f - x, 0.5f}, state);
    expect_vec4_near(sample(texture, {1.0f + x, 0.5f}, state), near_one, 1e-5f, "mirror at 1");
  }
}

TEST(TextureWrap, NonFiniteCoordinatesReadAsZero) {
  const Texture texture(random_image(4, 4, 5));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (TextureWrap wrap : {TextureWrap::kRepeat, TextureWrap::kClampToEdge, TextureWrap::kMirroredRepeat}) {
    SamplerState state = kLinear;
    state.wrap_s = state.wrap_t = wrap;
    const Vec4 at_zero = sample(texture, {0.0f, 0.0f}, state);
    EXPECT_EQ(sample(texture, {nan, nan}, state), at_zero);
    const Vec4 far = sample(texture, {inf, -inf}, state, nan);
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(far[c]));
  }
}

// ---- Mip chains --------------------------------------------------------------------

TEST(TextureMipmaps, ChainSizesFloorEachLevel) {
  struct Case {
    int width, height;
    std::vector<std::pair<int, int>> sizes;
  };
  const Case cases[] = {
      {256, 256, {{256, 256}, {128, 128}, {64, 64}, {32, 32}, {16, 16}, {8, 8}, {4, 4}, {2, 2}, {1, 1}}},
      {300, 100, {{300, 100}, {150, 50}, {75, 25}, {37, 12}, {18, 6}, {9, 3}, {4, 1}, {2, 1}, {1, 1}}},
      {1, 1, {{1, 1}}},
      {7, 3, {{7, 3}, {3, 1}, {1, 1}}},
  };
  for (const Case& c : cases) {
    const Texture texture(random_image(c.width, c.height, 1));
    ASSERT_EQ(texture.level_count(), static_cast<int>(c.sizes.size())) << c.width << "x" << c.height;
    EXPECT_EQ(texture_level_count(c.width, c.height), texture.level_count());
    for (int i = 0; i < texture.level_count(); ++i) {
      EXPECT_EQ(texture.level(i).width, c.sizes[static_cast<std::size_t>(i)].first);
      EXPECT_EQ(texture.level(i).height, c.sizes[static_cast<std::size_t>(i)].second);
    }
  }
}

TEST(TextureMipmaps, EveryLevelKeepsTheMeanColour) {
  // An exact box filter tiles each level with equal-area footprints, so each level's
  // mean is the previous one's: for power-of-two sizes (2x2 means) and, with the
  // fractional weights, for odd sizes too.
  for (auto [width, height] : {std::pair{64, 32}, std::pair{300, 100}, std::pair{7, 3}, std::pair{1, 9}}) {
    const Texture texture(random_image(width, height, 7));
    const Vec4 base = level_mean(texture.level(0));
    for (int i = 1; i < texture.level_count(); ++i) {
      expect_vec4_near(level_mean(texture.level(i)), base, 2e-6f,
                       std::to_string(width) + "x" + std::to_string(height) + " level " + std::to_string(i));
    }
  }
}

TEST(TextureMipmaps, CheckerboardShrinksToMeanGrey) {
  // 64x64, squares of 4 texels: levels 1 and 2 are still checkerboards; from level 3
  // (8x8) every texel's footprint holds equal amounts of 0 and 1, i.e. 1/2.
  const Texture texture(make_image(64, 64, [](int x, int y) {
    const float v = ((x / 4 + y / 4) % 2) ? 1.0f : 0.0f;
    return Vec4{v, v, v, 1.0f};
  }));
  ASSERT_EQ(texture.level_count(), 7);
  const TextureLevel smallest = texture.level(6);
  EXPECT_EQ(smallest.width, 1);
  EXPECT_EQ(smallest.texel(0, 0), (Vec4{0.5f, 0.5f, 0.5f, 1.0f}));
  const TextureLevel level3 = texture.level(3);
  for (int y = 0; y < level3.height; ++y)
    for (int x = 0; x < level3.width; ++x) EXPECT_EQ(level3.texel(x, y).x, 0.5f);
  EXPECT_EQ(texture.level(2).texel(0, 0).x, 0.0f);
  EXPECT_EQ(texture.level(2).texel(1, 0).x, 1.0f);
}

TEST(TextureMipmaps, OddSizesUseAreaWeights) {
  // A 7-texel row of values 0..6 shrinks to 3 texels, each covering 7/3 source texels:
  //   [0, 7/3):   (0 * 1 + 1 * 1 + 2 * 1/3) / (7/3) = 5/7
  //   [7/3, 14/3): (2 * 2/3 + 3 * 1 + 4 * 2/3) / (7/3) = 3
  //   [14/3, 7):  (4 * 1/3 + 5 * 1 + 6 * 1) / (7/3) = 37/7
  // and then to 1 texel, their mean 3.
  const Texture texture = gradient(7, 1);
  ASSERT_EQ(texture.level_count(), 3);
  const TextureLevel level1 = texture.level(1);
  EXPECT_NEAR(level1.texel(0, 0).x, 5.0f / 7.0f, 1e-6f);
  EXPECT_NEAR(level1.texel(1, 0).x, 3.0f, 1e-6f);
  EXPECT_NEAR(level1.texel(2, 0).x, 37.0f / 7.0f, 1e-6f);
  EXPECT_NEAR(texture.level(2).texel(0, 0).x, 3.0f, 1e-6f);
  EXPECT_EQ(texture.level(1).texel(0, 0).w, 1.0f);
}

TEST(TextureMipmaps, NonPowerOfTwoTexturesSample) {
  const TextureImage image = random_image(7, 3, 9);
  const Texture texture(image);
  SamplerState state = kLinear;
  state.wrap_s = state.wrap_t = TextureWrap::kRepeat;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 7; ++x) {
      const Vec4 expected = image.texels[static_cast<std::size_t>(y) * 7 + x];
      // Texel centres, and the same one period to the right: (x + 1/2) / 7 is not
      // exact in binary, so the weight of the neighbour is a rounding error.
      expect_vec4_near(sample(texture, {(x + 0.5f) / 7, (y + 0.5f) / 3}, state), expected, 1e-5f, "centre");
      expect_vec4_near(sample(texture, {1.0f + (x + 0.5f) / 7, (y + 0.5f) / 3}, state), expected, 1e-5f,
                       "next period");
    }
  }
  // Trilinear at lambda 1.5 is the mean of levels 1 (3x1) and 2 (1x1) there.
  const SamplerState trilinear =
      sampler(TextureFilter::kLinearMipmapLinear, TextureFilter::kLinear, TextureWrap::kRepeat);
  const Vec2 uv{0.5f, 0.5f};
  const Vec4 level1 = texture.level(1).texel(1, 0);
  const Vec4 level2 = texture.level(2).texel(0, 0);
  expect_vec4_near(sample(texture, uv, trilinear, 1.5f), (level1 + level2) * 0.5f, 1e-5f, "trilinear");
}

TEST(TextureMipmaps, FromLevelsChecksTheChain) {
  std::vector<TextureImage> levels = {random_image(4, 2, 1), random_image(2, 1, 2)};
  const Texture texture = Texture::from_levels(levels);
  EXPECT_EQ(texture.level_count(), 2);
  EXPECT_EQ(texture.level(1).texel(1, 0), levels[1].texels[1]);
  levels[1] = random_image(2, 2, 2);
  EXPECT_THROW(Texture::from_levels(levels), InputError);
  EXPECT_THROW(Texture::from_levels({}), InputError);
  std::vector<TextureImage> too_many = {random_image(1, 1, 1), random_image(1, 1, 1)};
  EXPECT_THROW(Texture::from_levels(too_many), InputError);
}

TEST(TextureMipmaps, ConstructorRefusesBadSizes) {
  TextureImage image = random_image(4, 4, 1);
  image.texels.pop_back();
  EXPECT_THROW(Texture{image}, InputError);
  EXPECT_THROW(Texture{TextureImage{}}, LimitError);
  TextureImage wide;
  wide.width = kMaxTextureSide + 1;
  wide.height = 1;
  EXPECT_THROW(Texture{wide}, LimitError);  // refused before the texel count is looked at
  TextureImage big;
  big.width = 8192;
  big.height = 4096;  // 32 Mi texels > kMaxTextureTexels
  EXPECT_THROW(Texture{big}, LimitError);
}

TEST(TextureMipmaps, EmptyTextureSamplesOpaqueBlack) {
  const Texture texture;
  EXPECT_TRUE(texture.empty());
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, kLinear), (Vec4{0, 0, 0, 1}));
  EXPECT_EQ(texture_lod(texture, 1, 1, 1, 1), 0.0f);
}

// ---- Level of detail ---------------------------------------------------------------

// A ground plane y = 0 seen by a pinhole camera at height kEyeHeight looking along -z,
// kFocal pixels focal length. Pixel (px, py) is px right of and py below the image
// centre; its ray (px, -py, -f) meets the plane at distance f h / py along -z, and
// x = px h / py. Texture coordinates: u = x / kTile, v = distance / kTile.
constexpr double kEyeHeight = 1.0, kFocal = 100.0, kTile = 10.0;

Vec2 ground_uv(double px, double py) {
  const double distance = kFocal * kEyeHeight / py;
  const double x = px * kEyeHeight / py;
  return {static_cast<float>(x / kTile), static_cast<float>(distance / kTile)};
}

// Derivatives by central differences of the projection itself (in double).
struct Derivatives {
  double dudx, dvdx, dudy, dvdy;
};
Derivatives ground_derivatives(double px, double py) {
  const double h = 1e-4;
  auto u = [](double x, double y) { return kEyeHeight * x / y / kTile; };
  auto v = [](double, double y) { return kFocal * kEyeHeight / y / kTile; };
  return {(u(px + h, py) - u(px - h, py)) / (2 * h), (v(px + h, py) - v(px - h, py)) / (2 * h),
          (u(px, py + h) - u(px, py - h)) / (2 * h), (v(px, py + h) - v(px, py - h)) / (2 * h)};
}

TEST(TextureLod, RecedingPlaneAtAGrazingAngle) {
  // At px = 0, py = 5 (2.9 degrees below the horizon, 20 units away):
  //   du/dx = h / (py S)        = 1 / 50     = 0.02
  //   dv/dy = -f h / (py^2 S)   = -100 / 250 = -0.4
  //   du/dy = dv/dx = 0
  // On a 256x256 texture rho = max(0.02, 0.4) * 256 = 102.4 and
  // lambda = log2(102.4) = 6.67807: the v direction, foreshortened, decides.
  const Derivatives d = ground_derivatives(0.0, 5.0);
  EXPECT_NEAR(d.dudx, 0.02, 1e-9);
  EXPECT_NEAR(d.dvdy, -0.4, 1e-6);
  EXPECT_NEAR(d.dudy, 0.0, 1e-12);
  EXPECT_NEAR(d.dvdx, 0.0, 1e-12);
  EXPECT_NEAR(ground_uv(0.0, 5.0).y, 2.0f, 1e-6f);

  // Level k of the test texture is the constant k, so a sample shows which levels were
  // read and with what weights.
  std::vector<TextureImage> levels;
  for (int k = 0, side = 256; side >= 1; ++k, side /= 2) {
    levels.push_back(make_image(side, side, [k](int, int) {
      return Vec4{static_cast<float>(k), 0.0f, 0.0f, 1.0f};
    }));
  }
  const Texture texture = Texture::from_levels(levels);
  ASSERT_EQ(texture.level_count(), 9);
  const float lambda = texture_lod(texture, static_cast<float>(d.dudx), static_cast<float>(d.dvdx),
                                   static_cast<float>(d.dudy), static_cast<float>(d.dvdy));
  const float expected = 6.678072f;  // log2(102.4)
  EXPECT_NEAR(lambda, expected, 1e-5f);

  const Vec2 uv = ground_uv(0.0, 5.0);
  // Trilinear: levels 6 and 7 with weights 1 - 0.678 and 0.678: 6 * 0.322 + 7 * 0.678.
  const Vec4 trilinear = sample(
      texture, uv, sampler(TextureFilter::kLinearMipmapLinear, TextureFilter::kLinear, TextureWrap::kRepeat),
      lambda);
  EXPECT_NEAR(trilinear.x, expected, 1e-5f);
  EXPECT_NEAR(
      sample(texture, uv,
             sampler(TextureFilter::kNearestMipmapLinear, TextureFilter::kLinear, TextureWrap::kRepeat),
             lambda)
          .x,
      expected, 1e-5f);
  // Nearest level: ceil(lambda + 1/2) - 1 = ceil(7.178) - 1 = 7.
  EXPECT_EQ(
      sample(texture, uv,
             sampler(TextureFilter::kNearestMipmapNearest, TextureFilter::kLinear, TextureWrap::kRepeat),
             lambda)
          .x,
      7.0f);
  EXPECT_EQ(sample(texture, uv,
                   sampler(TextureFilter::kLinearMipmapNearest, TextureFilter::kLinear, TextureWrap::kRepeat),
                   lambda)
                .x,
            7.0f);
  // Without mipmaps the base level is read however far away the plane is.
  EXPECT_EQ(sample(texture, uv, kLinear, lambda).x, 0.0f);

  // Nearer the camera, py = 50: dv/dy = -100 / 25000 = -0.004, du/dx = 0.002:
  // rho = 0.004 * 256 = 1.024, lambda = log2(1.024) = 0.034216.
  const Derivatives n = ground_derivatives(0.0, 50.0);
  EXPECT_NEAR(texture_lod(texture, static_cast<float>(n.dudx), static_cast<float>(n.dvdx),
                          static_cast<float>(n.dudy), static_cast<float>(n.dvdy)),
              0.034216f, 1e-4f);
}

TEST(TextureLod, ClampsAndBias) {
  const Texture texture(random_image(256, 64, 1));  // 9 levels; w = 256, h = 64
  // rho uses each axis' own size: dv/dy = 1/16 of 64 texels is 4 -> lambda 2.
  EXPECT_FLOAT_EQ(texture_lod(texture, 0.0f, 0.0f, 0.0f, 1.0f / 16), 2.0f);
  EXPECT_FLOAT_EQ(texture_lod(texture, -1.0f / 32, 0.0f, 0.0f, 0.0f), 3.0f);
  EXPECT_FLOAT_EQ(texture_lod(texture, 0.0f, 0.0f, 0.0f, 1.0f / 16, 1.5f), 3.5f);
  EXPECT_EQ(texture_lod(texture, 1e-6f, 0.0f, 0.0f, 0.0f), 0.0f);  // magnified
  EXPECT_EQ(texture_lod(texture, 0.0f, 0.0f, 0.0f, 0.0f), 0.0f);
  EXPECT_EQ(texture_lod(texture, 1e9f, 0.0f, 0.0f, 0.0f), 9.0f);  // level_count()
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(texture_lod(texture, nan, nan, nan, nan), 0.0f);
  EXPECT_FLOAT_EQ(texture_lod(texture, nan, 0.0f, 1.0f / 32, 0.0f), 3.0f);
}

TEST(TextureLod, MagnificationSwitchPointFollowsGl) {
  // With mag LINEAR and min NEAREST_MIPMAP_NEAREST, c = 1/2: lambda 0.4 still magnifies
  // (bilinear on level 0, 1.5 halfway between texels 1 and 2), lambda 0.6 minifies to
  // level ceil(1.1) - 1 = 1 with nearest filtering.
  std::vector<TextureImage> levels = {make_image(4, 1,
                                                 [](int x, int) {
                                                   return Vec4{static_cast<float>(x), 0, 0, 1};
                                                 }),
                                      make_image(2, 1,
                                                 [](int, int) {
                                                   return Vec4{10.0f, 0, 0, 1};
                                                 }),
                                      make_image(1, 1, [](int, int) {
                                        return Vec4{20.0f, 0, 0, 1};
                                      })};
  const Texture texture = Texture::from_levels(levels);
  const SamplerState state = sampler(TextureFilter::kNearestMipmapNearest, TextureFilter::kLinear);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, state, 0.4f).x, 1.5f);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, state, 0.6f).x, 10.0f);
  // With a minification filter that is not NEAREST_MIPMAP_*, c = 0: lambda 0.4 minifies
  // (LINEAR_MIPMAP_NEAREST at level 0).
  const SamplerState linear_nearest = sampler(TextureFilter::kLinearMipmapNearest, TextureFilter::kNearest);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, linear_nearest, 0.4f).x, 1.5f);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, linear_nearest, 0.0f).x, 2.0f);  // nearest mag
  // A single-level texture still minifies with its min filter at any lambda > 0.
  const Texture single = Texture::from_levels({levels[0]});
  const SamplerState min_linear = sampler(TextureFilter::kLinear, TextureFilter::kNearest);
  const float lambda = texture_lod(single, 1.0f, 0.0f, 0.0f, 0.0f);
  EXPECT_GT(lambda, 0.0f);
  EXPECT_EQ(sample(single, {0.5f, 0.5f}, min_linear, lambda).x, 1.5f);
  // Beyond the last level, trilinear reads the last level only.
  const SamplerState trilinear = sampler(TextureFilter::kLinearMipmapLinear, TextureFilter::kLinear);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, trilinear, 2.7f).x, 20.0f);
  EXPECT_EQ(sample(texture, {0.5f, 0.5f}, trilinear, 1.25f).x, 12.5f);
}

// ---- Batch sampling ----------------------------------------------------------------

TEST(TextureBatch, EqualsScalarSamplingBitForBit) {
  const Texture texture(random_image(37, 20, 4));  // non-power-of-two, 6 levels
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coord(-3.0f, 3.0f), lod_value(-1.0f, 8.0f);
  constexpr int kCount = 256;
  std::vector<float> u(kCount), v(kCount), lod(kCount);
  for (int i = 0; i < kCount; ++i) {
    u[i] = coord(rng);
    v[i] = coord(rng);
    lod[i] = lod_value(rng);
  }
  // Exact edges, centres and non-finite values too.
  u[0] = 0.0f;
  v[0] = 1.0f;
  u[1] = 0.5f / 37;
  v[1] = 19.5f / 20;
  u[2] = std::numeric_limits<float>::quiet_NaN();
  lod[2] = std::numeric_limits<float>::infinity();
  lod[3] = std::numeric_limits<float>::quiet_NaN();
  lod[4] = 0.0f;
  lod[5] = 0.5f;
  lod[6] = 5.0f;
  std::vector<float> r(kCount), g(kCount), b(kCount), a(kCount);
  const TexelBatch out{r.data(), g.data(), b.data(), a.data()};

  const TextureFilter filters[] = {TextureFilter::kNearest,
                                   TextureFilter::kLinear,
                                   TextureFilter::kNearestMipmapNearest,
                                   TextureFilter::kLinearMipmapNearest,
                                   TextureFilter::kNearestMipmapLinear,
                                   TextureFilter::kLinearMipmapLinear};
  const TextureWrap wraps[] = {TextureWrap::kRepeat, TextureWrap::kClampToEdge, TextureWrap::kMirroredRepeat};
  int compared = 0;
  for (TextureFilter min_filter : filters) {
    for (TextureFilter mag_filter : {TextureFilter::kNearest, TextureFilter::kLinear}) {
      for (TextureWrap wrap_s : wraps) {
        for (TextureWrap wrap_t : wraps) {
          SamplerState state{wrap_s, wrap_t, min_filter, mag_filter};
          for (bool with_lod : {true, false}) {
            sample_batch(texture, state, kCount, u.data(), v.data(), with_lod ? lod.data() : nullptr, out);
            for (int i = 0; i < kCount; ++i) {
              const Vec4 expected = sample(texture, {u[i], v[i]}, state, with_lod ? lod[i] : 0.0f);
              const Vec4 got{r[i], g[i], b[i], a[i]};
              ASSERT_EQ(std::memcmp(&got, &expected, sizeof(Vec4)), 0)
                  << "pixel " << i << " min " << static_cast<int>(min_filter) << " mag "
                  << static_cast<int>(mag_filter);
              ++compared;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 6 * 2 * 9 * 2 * kCount);
}

TEST(TextureBatch, LodBatchEqualsScalar) {
  const Texture texture(random_image(64, 16, 2));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> derivative(-0.2f, 0.2f);
  constexpr int kCount = 100;
  std::vector<float> dudx(kCount), dvdx(kCount), dudy(kCount), dvdy(kCount), lod(kCount);
  for (int i = 0; i < kCount; ++i) {
    dudx[i] = derivative(rng);
    dvdx[i] = derivative(rng);
    dudy[i] = derivative(rng);
    dvdy[i] = derivative(rng);
  }
  texture_lod_batch(texture, kCount, dudx.data(), dvdx.data(), dudy.data(), dvdy.data(), 0.25f, lod.data());
  for (int i = 0; i < kCount; ++i) {
    EXPECT_EQ(lod[i], texture_lod(texture, dudx[i], dvdx[i], dudy[i], dvdy[i], 0.25f)) << i;
  }
}

// ---- Colour spaces and images ------------------------------------------------------

TEST(TextureImageConversion, SrgbDecodeAndRowOrder) {
  Image image(2, 2, PixelFormat::kRgba8);
  // Top row (image row 0) 188, bottom row 64; alpha 188 everywhere.
  for (int x = 0; x < 2; ++x) {
    std::uint8_t* top = image.row(0) + 4 * x;
    std::uint8_t* bottom = image.row(1) + 4 * x;
    top[0] = top[1] = top[2] = top[3] = 188;
    bottom[0] = bottom[1] = bottom[2] = 64;
    bottom[3] = 188;
  }
  // sRGB 188/255 = 0.7373 decodes to ((0.7373 + 0.055) / 1.055)^2.4 = 0.5029.
  const Texture srgb = Texture::from_image(image, ColorSpace::kSrgb);
  const Vec4 top = srgb.level(0).texel(0, 1);  // y = 1 is the top row
  EXPECT_NEAR(top.x, 0.5f, 0.005f);
  EXPECT_NEAR(top.x, 0.502886f, 1e-5f);
  EXPECT_FLOAT_EQ(top.w, 188.0f / 255.0f);  // alpha stays linear
  EXPECT_NEAR(srgb.level(0).texel(0, 0).x, srgb_decode(64.0f / 255.0f), 1e-7f);
  const Texture linear = Texture::from_image(image, ColorSpace::kLinear);
  EXPECT_FLOAT_EQ(linear.level(0).texel(1, 1).x, 188.0f / 255.0f);
  EXPECT_FLOAT_EQ(linear.level(0).texel(1, 0).x, 64.0f / 255.0f);
  // v = 0 is the image's last row.
  EXPECT_FLOAT_EQ(sample(linear, {0.5f, 0.01f}, kNearest).x, 64.0f / 255.0f);
}

// ---- Files ------------------------------------------------------------------------

TEST(TextureFiles, LoadsPngWrittenByWritePng) {
  Image image(4, 2, PixelFormat::kRgba8);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      std::uint8_t* p = image.row(y) + 4 * x;
      p[0] = static_cast<std::uint8_t>(60 * x);
      p[1] = static_cast<std::uint8_t>(200 * y);
      p[2] = 10;
      p[3] = static_cast<std::uint8_t>(255 - 50 * x);
    }
  }
  const std::string path = output_dir() + "/texture_4x2.png";
  write_png(image, path);
  const Texture texture = load_texture(path, ColorSpace::kLinear);
  ASSERT_EQ(texture.width(), 4);
  ASSERT_EQ(texture.height(), 2);
  EXPECT_EQ(texture.level_count(), 3);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      // Texture row y is PNG row 1 - y.
      const Vec4 expected{60.0f * x / 255.0f, 200.0f * (1 - y) / 255.0f, 10.0f / 255.0f,
                          (255.0f - 50.0f * x) / 255.0f};
      EXPECT_EQ(texture.level(0).texel(x, y), expected) << x << "," << y;
    }
  }
  const Texture srgb = load_texture(path, ColorSpace::kSrgb);
  EXPECT_FLOAT_EQ(srgb.level(0).texel(1, 0).x, srgb_decode(60.0f / 255.0f));
}

TEST(TextureFiles, LoadsBaselineProgressiveAndCmykJpeg) {
  for (const char* name : {"quadrants.jpg", "quadrants_progressive.jpg", "quadrants_cmyk.jpg"}) {
    const Texture texture = load_texture(data_path(name), ColorSpace::kLinear);
    ASSERT_EQ(texture.width(), 16) << name;
    ASSERT_EQ(texture.height(), 16) << name;
    EXPECT_EQ(texture.level_count(), 5);
    // Quadrant colours of make_textures.sh; y = 0 is the bottom. JPEG's colour
    // conversion rounds, so within 3 levels.
    const float tolerance = 3.0f / 255.0f;
    const TextureLevel level = texture.level(0);
    auto rgb = [](int r, int g, int b) { return Vec4{r / 255.0f, g / 255.0f, b / 255.0f, 1.0f}; };
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 8; ++x) {
        expect_vec4_near(level.texel(x, y), rgb(40, 40, 220), tolerance, "bottom-left");
        expect_vec4_near(level.texel(x + 8, y), rgb(230, 230, 230), tolerance, "bottom-right");
        expect_vec4_near(level.texel(x, y + 8), rgb(220, 40, 40), tolerance, "top-left");
        expect_vec4_near(level.texel(x + 8, y + 8), rgb(40, 220, 40), tolerance, "top-right");
      }
    }
  }
}

TEST(TextureFiles, LoadsGreyJpegAsLuminanceWithOpaqueAlpha) {
  const Texture texture = load_texture(data_path("grey.jpg"), ColorSpace::kSrgb);
  ASSERT_EQ(texture.width(), 8);
  const Vec4 texel = texture.level(0).texel(3, 3);
  EXPECT_NEAR(texel.x, srgb_decode(128.0f / 255.0f), 0.01f);
  EXPECT_EQ(texel.x, texel.y);
  EXPECT_EQ(texel.x, texel.z);
  EXPECT_EQ(texel.w, 1.0f);
}

// A 24-bit uncompressed BMP with a 40-byte info header; a negative height stores the
// rows top down.
std::vector<std::uint8_t> make_bmp(int width, int height, bool top_down,
                                   const std::function<Vec3(int, int)>& rgb_of) {
  const int row_bytes = (width * 3 + 3) / 4 * 4;
  const std::uint32_t offset = 14 + 40;
  std::vector<std::uint8_t> d(offset + static_cast<std::size_t>(row_bytes) * height, 0);
  auto put16 = [&](std::size_t at, std::uint32_t value) {
    d[at] = value & 0xff;
    d[at + 1] = (value >> 8) & 0xff;
  };
  auto put32 = [&](std::size_t at, std::uint32_t value) {
    put16(at, value & 0xffff);
    put16(at + 2, value >> 16);
  };
  d[0] = 'B';
  d[1] = 'M';
  put32(2, static_cast<std::uint32_t>(d.size()));
  put32(10, offset);
  put32(14, 40);
  put32(18, static_cast<std::uint32_t>(width));
  put32(22, static_cast<std::uint32_t>(top_down ? -height : height));
  put16(26, 1);
  put16(28, 24);
  for (int file_row = 0; file_row < height; ++file_row) {
    const int y_from_top = top_down ? file_row : height - 1 - file_row;
    for (int x = 0; x < width; ++x) {
      const Vec3 c = rgb_of(x, y_from_top);
      std::uint8_t* p = d.data() + offset + static_cast<std::size_t>(file_row) * row_bytes + 3 * x;
      p[0] = static_cast<std::uint8_t>(c.z);  // stored B, G, R
      p[1] = static_cast<std::uint8_t>(c.y);
      p[2] = static_cast<std::uint8_t>(c.x);
    }
  }
  return d;
}

TEST(TextureFiles, LoadsBmpBothRowOrders) {
  auto colour = [](int x, int y_from_top) {
    return Vec3{static_cast<float>(10 + 50 * x), static_cast<float>(20 + 100 * y_from_top), 7};
  };
  for (bool top_down : {false, true}) {
    const std::vector<std::uint8_t> bmp = make_bmp(3, 2, top_down, colour);
    const Texture texture = decode_texture(bmp.data(), bmp.size(), "test.bmp", ColorSpace::kLinear);
    ASSERT_EQ(texture.width(), 3);
    ASSERT_EQ(texture.height(), 2);
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        const Vec3 c = colour(x, 1 - y);  // texture row 0 is the bottom
        EXPECT_EQ(texture.level(0).texel(x, y), (Vec4{c.x / 255.0f, c.y / 255.0f, c.z / 255.0f, 1.0f}))
            << x << "," << y << " top_down " << top_down;
      }
    }
  }
  std::vector<std::uint8_t> truncated = make_bmp(3, 2, false, colour);
  truncated.resize(truncated.size() - 1);
  EXPECT_NE(
      input_error([&] { decode_texture(truncated.data(), truncated.size(), "t.bmp", ColorSpace::kLinear); },
                  "t.bmp")
          .find("truncated BMP"),
      std::string::npos);
}

// A JPEG that stops after its frame header, claiming width x height.
std::vector<std::uint8_t> jpeg_header(int width, int height) {
  return {0xff,
          0xd8,  // SOI
          0xff,
          0xc0,
          0x00,
          0x11,
          0x08,  // SOF0, length 17, 8 bits
          static_cast<std::uint8_t>(height >> 8),
          static_cast<std::uint8_t>(height),
          static_cast<std::uint8_t>(width >> 8),
          static_cast<std::uint8_t>(width),
          0x03,
          0x01,
          0x11,
          0x00,
          0x02,
          0x11,
          0x01,
          0x03,
          0x11,
          0x01};  // 3 components
}

// A PNG signature and IHDR chunk claiming width x height (CRC not even valid: the size
// check comes first).
std::vector<std::uint8_t> png_header(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> d = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                 0,    0,   0,   13,  'I',  'H',  'D',  'R'};
  for (std::uint32_t value : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) d.push_back(static_cast<std::uint8_t>(value >> shift));
  }
  for (std::uint8_t byte : {8, 6, 0, 0, 0, 0, 0, 0, 0}) d.push_back(byte);  // RGBA, CRC
  return d;
}

TEST(TextureFiles, HugeHeadersAreRefusedBeforeAllocating) {
  struct Case {
    std::vector<std::uint8_t> bytes;
    const char* name;
    const char* expected;
  };
  const Case cases[] = {
      {jpeg_header(60000, 60000), "huge.jpg", "JPEG image is 60000x60000 texels; the limit is 8192"},
      {png_header(60000, 60000), "huge.png", "PNG image is 60000x60000 texels; the limit is 8192"},
      {jpeg_header(5000, 5000), "big.jpg", "25000000 texels; the limit is 16777216 texels"},
      {png_header(8192, 8192), "big.png", "67108864 texels; the limit is 16777216 texels"},
  };
  for (const Case& c : cases) {
    test::reset_largest_allocation();
    const std::string message = input_error(
        [&] { decode_texture(c.bytes.data(), c.bytes.size(), c.name, ColorSpace::kSrgb); }, c.name);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_LT(test::largest_allocation(), std::size_t{4096}) << c.name;
  }
  // The same through a file.
  const std::string path = output_dir() + "/huge.jpg";
  write_bytes(path, jpeg_header(60000, 60000));
  test::reset_largest_allocation();
  const std::string message = input_error([&] { load_texture(path, ColorSpace::kSrgb); }, path);
  EXPECT_NE(message.find("60000x60000"), std::string::npos) << message;
  EXPECT_LT(test::largest_allocation(), std::size_t{4096});
}

// Index of the first "FF marker" in a JPEG (after SOI), or npos.
std::size_t find_marker(const std::vector<std::uint8_t>& jpeg, std::uint8_t marker) {
  for (std::size_t i = 2; i + 1 < jpeg.size(); ++i) {
    if (jpeg[i] == 0xff && jpeg[i + 1] == marker) return i;
  }
  return std::string::npos;
}

TEST(TextureFiles, TruncatedJpegIsRefused) {
  const std::vector<std::uint8_t> quadrants = read_bytes(data_path("quadrants.jpg"));
  ASSERT_GT(quadrants.size(), 100u);
  const std::string half = input_error(
      [&] { decode_texture(quadrants.data(), quadrants.size() / 2, "half.jpg", ColorSpace::kLinear); },
      "half.jpg");
  EXPECT_NE(half.find("truncated JPEG data"), std::string::npos) << half;
  // Every cut, including inside the entropy-coded data and just before the final
  // marker, is refused, by the structure walk and by libjpeg alone: left to its
  // defaults libjpeg would end a cut file with a warning and pad it with grey.
  for (const char* name : {"quadrants.jpg", "quadrants_progressive.jpg", "grey.jpg"}) {
    const std::vector<std::uint8_t> bytes = read_bytes(data_path(name));
    std::vector<std::uint8_t> rgba(16 * 16 * 4);
    char message[jpeg::kMessageSize];
    const int side = std::string(name) == "grey.jpg" ? 8 : 16;
    ASSERT_TRUE(jpeg::decode_rgba8(bytes.data(), bytes.size(), side, side, rgba.data(), message)) << message;
    for (std::size_t size = 1; size < bytes.size(); ++size) {
      EXPECT_THROW(decode_texture(bytes.data(), size, name, ColorSpace::kLinear), InputError)
          << name << " cut at " << size;
      EXPECT_FALSE(jpeg::decode_rgba8(bytes.data(), size, side, side, rgba.data(), message))
          << name << " cut at " << size;
    }
    // A cut in the scan's data: libjpeg's own words for it.
    const std::size_t cut = bytes.size() - 3;
    ASSERT_FALSE(jpeg::decode_rgba8(bytes.data(), cut, side, side, rgba.data(), message));
    EXPECT_STREQ(message, "corrupt JPEG data (Premature end of JPEG file)") << name;
  }
  // Entropy-coded data cut short but the end-of-image marker put back, with enough
  // data left for the structure walk's size check: libjpeg finds the scan short.
  {
    const std::size_t sos = find_marker(quadrants, 0xda);
    ASSERT_NE(sos, std::string::npos);
    const std::size_t data_start = sos + 2 + ((quadrants[sos + 2] << 8) | quadrants[sos + 3]);
    std::vector<std::uint8_t> patched(quadrants.begin(),
                                      quadrants.begin() + static_cast<std::ptrdiff_t>(data_start + 4));
    patched.push_back(0xff);
    patched.push_back(0xd9);
    const std::string message = input_error(
        [&] { decode_texture(patched.data(), patched.size(), "patched.jpg", ColorSpace::kLinear); },
        "patched.jpg");
    EXPECT_EQ(message, "corrupt JPEG data (premature end of data segment)");
  }
}

// Stray bytes between two segments are skipped (libjpeg warns, and that warning alone
// is not fatal): the picture is complete.
TEST(TextureFiles, StrayBytesBeforeAMarkerAreSkipped) {
  const std::vector<std::uint8_t> original = read_bytes(data_path("quadrants.jpg"));
  std::vector<std::uint8_t> bytes = original;
  const std::size_t sof = find_marker(bytes, 0xc0);
  ASSERT_NE(sof, std::string::npos);
  bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(sof), {0x00, 0x12, 0x34});
  const Texture expected = decode_texture(original.data(), original.size(), "q.jpg", ColorSpace::kLinear);
  const Texture texture = decode_texture(bytes.data(), bytes.size(), "q.jpg", ColorSpace::kLinear);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) EXPECT_EQ(texture.level(0).texel(x, y), expected.level(0).texel(x, y));
  }
}

// ---- JPEG files made with libjpeg's encoder, for what the committed files lack ----

struct JpegEncoding {
  J_COLOR_SPACE input = JCS_RGB;      // the samples given: JCS_GRAYSCALE, JCS_RGB or JCS_CMYK
  J_COLOR_SPACE file = JCS_UNKNOWN;   // what the file stores; JCS_UNKNOWN: libjpeg's choice
  bool adobe_marker = true;           // false: a CMYK file without Adobe's APP14 marker
  std::vector<jpeg_scan_info> scans;  // a progression script; empty: one sequential scan
};

// Encodes width x height pixels of `samples` (1, 3 or 4 bytes each, rows top to
// bottom) at quality 100, every component at full resolution. libjpeg's default error
// handler ends the test binary if encoding fails, which these inputs never make it do.
std::vector<std::uint8_t> encode_jpeg(int width, int height, const std::vector<std::uint8_t>& samples,
                                      const JpegEncoding& how) {
  jpeg_compress_struct cinfo;
  jpeg_error_mgr errors;
  cinfo.err = jpeg_std_error(&errors);
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = static_cast<JDIMENSION>(width);
  cinfo.image_height = static_cast<JDIMENSION>(height);
  cinfo.input_components = how.input == JCS_GRAYSCALE ? 1 : how.input == JCS_CMYK ? 4 : 3;
  cinfo.in_color_space = how.input;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 100, TRUE);
  if (how.file != JCS_UNKNOWN) jpeg_set_colorspace(&cinfo, how.file);
  if (!how.adobe_marker) cinfo.write_Adobe_marker = FALSE;
  for (int c = 0; c < cinfo.num_components; ++c) {
    cinfo.comp_info[c].h_samp_factor = 1;
    cinfo.comp_info[c].v_samp_factor = 1;
  }
  if (!how.scans.empty()) {
    cinfo.scan_info = how.scans.data();
    cinfo.num_scans = static_cast<int>(how.scans.size());
  }
  jpeg_start_compress(&cinfo, TRUE);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * cinfo.input_components;
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<JSAMPLE*>(samples.data() + cinfo.next_scanline * row_bytes);
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::vector<std::uint8_t> bytes(buffer, buffer + size);
  std::free(buffer);
  return bytes;
}

// 16x16 pixels of `components` bytes, four uniform 8x8 quadrants (one JPEG block each,
// so only the DC term is coded and quality 100 keeps the values): top-left, top-right,
// bottom-left, bottom-right.
std::vector<std::uint8_t> quadrant_samples(const std::vector<std::vector<std::uint8_t>>& quadrants) {
  const std::size_t components = quadrants[0].size();
  std::vector<std::uint8_t> samples;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const std::vector<std::uint8_t>& q = quadrants[(y < 8 ? 0 : 2) + (x < 8 ? 0 : 1)];
      samples.insert(samples.end(), q.begin(), q.begin() + static_cast<std::ptrdiff_t>(components));
    }
  }
  return samples;
}

TEST(TextureFiles, LoadsCmykAndYcckJpegs) {
  // Inverted (Adobe) CMYK, 255 = no ink, and the RGB each gives: R = C * K / 255.
  const std::vector<std::vector<std::uint8_t>> adobe = {
      {255, 46, 46, 220}, {46, 255, 46, 220}, {46, 46, 255, 220}, {255, 255, 255, 230}};
  auto rgb = [](const std::vector<std::uint8_t>& c) {
    return Vec4{c[0] * c[3] / 255.0f / 255.0f, c[1] * c[3] / 255.0f / 255.0f, c[2] * c[3] / 255.0f / 255.0f,
                1.0f};
  };
  std::vector<std::vector<std::uint8_t>> ink = adobe;  // the same colours as ink amounts
  for (std::vector<std::uint8_t>& q : ink)
    for (std::uint8_t& v : q) v = static_cast<std::uint8_t>(255 - v);
  struct Case {
    const char* name;
    std::vector<std::uint8_t> bytes;
    float tolerance;
  };
  const Case cases[] = {
      // libjpeg writes CMYK with Adobe's marker (transform 0) unless told not to.
      {"adobe_cmyk", encode_jpeg(16, 16, quadrant_samples(adobe), {JCS_CMYK, JCS_CMYK, true, {}}), 1.5f},
      {"plain_cmyk", encode_jpeg(16, 16, quadrant_samples(ink), {JCS_CMYK, JCS_CMYK, false, {}}), 1.5f},
      // YCCK (transform 2): the YCbCr of inverted C, M, Y, and K; colour conversion
      // rounds, so within 3 levels.
      {"ycck", encode_jpeg(16, 16, quadrant_samples(adobe), {JCS_CMYK, JCS_YCCK, true, {}}), 3.0f},
  };
  for (const Case& c : cases) {
    const Texture texture = decode_texture(c.bytes.data(), c.bytes.size(), c.name, ColorSpace::kLinear);
    ASSERT_EQ(texture.width(), 16) << c.name;
    const TextureLevel level = texture.level(0);
    const float tolerance = c.tolerance / 255.0f;
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 8; ++x) {
        expect_vec4_near(level.texel(x, y + 8), rgb(adobe[0]), tolerance, std::string(c.name) + " top-left");
        expect_vec4_near(level.texel(x + 8, y + 8), rgb(adobe[1]), tolerance,
                         std::string(c.name) + " top-right");
        expect_vec4_near(level.texel(x, y), rgb(adobe[2]), tolerance, std::string(c.name) + " bottom-left");
        expect_vec4_near(level.texel(x + 8, y), rgb(adobe[3]), tolerance,
                         std::string(c.name) + " bottom-right");
      }
    }
  }
}

// A grey 8x8 progressive JPEG of uniform grey 100: one DC scan, then every AC
// coefficient on its own, first sent with its low `refinements` bits dropped and then
// refined a bit per scan, so 1 + 63 * (refinements + 1) scans, a valid progression.
std::vector<std::uint8_t> many_scan_jpeg(int refinements) {
  JpegEncoding how;
  how.input = JCS_GRAYSCALE;
  how.scans.push_back({1, {0}, 0, 0, 0, 0});
  for (int k = 1; k < 64; ++k) {
    how.scans.push_back({1, {0}, k, k, 0, refinements});
    for (int al = refinements - 1; al >= 0; --al) how.scans.push_back({1, {0}, k, k, al + 1, al});
  }
  return encode_jpeg(8, 8, std::vector<std::uint8_t>(64, 100), how);
}

TEST(TextureFiles, JpegScanCountIsLimited) {
  static_assert(1 + 63 * 4 <= kMaxJpegScans && 1 + 63 * 5 > kMaxJpegScans);
  // 253 scans: under the limit, and decoded.
  const std::vector<std::uint8_t> within = many_scan_jpeg(3);
  const Texture texture = decode_texture(within.data(), within.size(), "253.jpg", ColorSpace::kLinear);
  EXPECT_EQ(texture.level(0).texel(3, 5), (Vec4{100 / 255.0f, 100 / 255.0f, 100 / 255.0f, 1.0f}));
  // 316 scans: refused by the structure walk, and by jpeg_decode.cpp's own count.
  const std::vector<std::uint8_t> over = many_scan_jpeg(4);
  EXPECT_EQ(input_error([&] { decode_texture(over.data(), over.size(), "316.jpg", ColorSpace::kLinear); },
                        "316.jpg"),
            "JPEG data has more than 256 scans; the limit is 256");
  std::vector<std::uint8_t> rgba(8 * 8 * 4);
  char message[jpeg::kMessageSize];
  EXPECT_FALSE(jpeg::decode_rgba8(over.data(), over.size(), 8, 8, rgba.data(), message));
  EXPECT_STREQ(message, "JPEG data has more than 256 scans; the limit is 256");
  EXPECT_TRUE(jpeg::decode_rgba8(within.data(), within.size(), 8, 8, rgba.data(), message)) << message;
}

// The input on which fuzzing found undefined behaviour (a signed overflow in the DC
// prediction) in Debian's stb_image 2.27, which read JPEG before libjpeg did; the fuzz
// target replays it under the sanitizers. Its scan ends long before its 179x169 frame
// is coded (stb_image went on with zero bits), which libjpeg reports.
TEST(TextureFiles, StbJpegOverflowInputIsRefused) {
  const std::string path =
      std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/regress/texture/stb_jpeg_dc_prediction_overflow.jpg";
  const std::string message = input_error([&] { load_texture(path, ColorSpace::kSrgb); }, path);
  EXPECT_EQ(message, "corrupt JPEG data (premature end of data segment)");
}

TEST(TextureFiles, JpegStructureIsCheckedBeforeDecoding) {
  const std::vector<std::uint8_t> original = read_bytes(data_path("quadrants.jpg"));
  auto refusal = [](const std::vector<std::uint8_t>& bytes) {
    return input_error([&] { decode_texture(bytes.data(), bytes.size(), "q.jpg", ColorSpace::kLinear); },
                       "q.jpg");
  };
  // Huffman code counts adding up to more than 256 (no valid table has more; Debian's
  // stb_image 2.27, which read JPEG before libjpeg, wrote past its code length table):
  // the first table's 16 counts follow FF C4, length (2) and class/number (1).
  {
    std::vector<std::uint8_t> bytes = original;
    const std::size_t dht = find_marker(bytes, 0xc4);
    ASSERT_NE(dht, std::string::npos);
    bytes[dht + 5 + 14] = 200;
    bytes[dht + 5 + 15] = 200;
    EXPECT_NE(refusal(bytes).find("Huffman table with"), std::string::npos);
  }
  // A scan naming Huffman tables no DHT defined (libjpeg-turbo would substitute the
  // standard tables): the first component's selector byte follows FF DA, length (2),
  // count (1) and component id (1).
  {
    std::vector<std::uint8_t> bytes = original;
    const std::size_t sos = find_marker(bytes, 0xda);
    ASSERT_NE(sos, std::string::npos);
    bytes[sos + 6] = 0x33;
    EXPECT_NE(refusal(bytes).find("undefined Huffman table"), std::string::npos);
  }
  // The scan's data removed but the end-of-image marker kept: 16x16 is 4 blocks, which
  // need at least 4 bits of DC data.
  {
    const std::size_t sos = find_marker(original, 0xda);
    const std::size_t header_end = sos + 2 + ((original[sos + 2] << 8) | original[sos + 3]);
    std::vector<std::uint8_t> bytes(original.begin(),
                                    original.begin() + static_cast<std::ptrdiff_t>(header_end));
    bytes.push_back(0xff);
    bytes.push_back(0xd9);
    EXPECT_NE(refusal(bytes).find("cannot code a 16x16 image"), std::string::npos);
  }
  // Lossless JPEG (SOF3) is not read.
  {
    std::vector<std::uint8_t> bytes = original;
    const std::size_t sof = find_marker(bytes, 0xc0);
    ASSERT_NE(sof, std::string::npos);
    bytes[sof + 1] = 0xc3;
    EXPECT_NE(refusal(bytes).find("unsupported JPEG"), std::string::npos);
  }
  // Nor 12-bit samples (precision, the first byte after FF C0 and the length).
  {
    std::vector<std::uint8_t> bytes = original;
    const std::size_t sof = find_marker(bytes, 0xc0);
    bytes[sof + 4] = 12;
    EXPECT_EQ(refusal(bytes), "unsupported JPEG: 12-bit samples (only 8-bit files are read)");
  }
}

TEST(TextureFiles, CorruptJpegNeverCrashes) {
  // Deterministic mutations (1 to 4 bytes) of the committed JPEGs: each either decodes
  // to a 16x16 texture or is refused with an InputError. Run under the sanitizers
  // (scripts/sanitize.sh) this also checks jpeg_decode.cpp's handling of libjpeg's
  // errors (libjpeg itself is not instrumented).
  std::mt19937 rng(2024);
  int decoded = 0, refused = 0;
  for (const char* name : {"quadrants.jpg", "quadrants_progressive.jpg"}) {
    const std::vector<std::uint8_t> original = read_bytes(data_path(name));
    for (int round = 0; round < 400; ++round) {
      std::vector<std::uint8_t> bytes = original;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int f = 0; f < flips; ++f) {
        bytes[2 + rng() % (bytes.size() - 4)] = static_cast<std::uint8_t>(rng());
      }
      try {
        const Texture texture = decode_texture(bytes.data(), bytes.size(), name, ColorSpace::kLinear);
        EXPECT_GE(texture.width(), 1);
        ++decoded;
      } catch (const InputError&) {
        ++refused;
      }
    }
  }
  EXPECT_EQ(decoded + refused, 800);
}

TEST(TextureFiles, ClearErrorsForUnusableFiles) {
  const std::string dir = output_dir();
  const std::string missing = dir + "/no_such_texture.png";
  fs::remove(missing);
  EXPECT_NE(input_error([&] { load_texture(missing, ColorSpace::kSrgb); }, missing).find("no such file"),
            std::string::npos);

  EXPECT_NE(input_error([&] { load_texture(dir, ColorSpace::kSrgb); }, dir).find("is a directory"),
            std::string::npos);
  EXPECT_NE(input_error([&] { load_texture("/dev/null", ColorSpace::kSrgb); }, "/dev/null")
                .find("not a regular file"),
            std::string::npos);

  const std::string empty = dir + "/empty.png";
  write_bytes(empty, {});
  EXPECT_NE(input_error([&] { load_texture(empty, ColorSpace::kSrgb); }, empty).find("empty file"),
            std::string::npos);

  const std::string text = dir + "/notes.txt";
  write_bytes(text, {'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_NE(
      input_error([&] { load_texture(text, ColorSpace::kSrgb); }, text).find("unsupported image format"),
      std::string::npos);

  // A TGA (no signature) is not read.
  const std::vector<std::uint8_t> tga = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 24, 0, 1, 2, 3};
  EXPECT_NE(input_error([&] { decode_texture(tga.data(), tga.size(), "a.tga", ColorSpace::kSrgb); }, "a.tga")
                .find("unsupported image format"),
            std::string::npos);

  // A corrupt PNG's message comes from decode_png, still naming the file.
  std::vector<std::uint8_t> png = png_header(4, 4);
  input_error([&] { decode_texture(png.data(), png.size(), "bad.png", ColorSpace::kSrgb); }, "bad.png");

  // Over the file size limit: a sparse file, refused before it is read.
  const std::string large = dir + "/large.jpg";
  write_bytes(large, {0xff, 0xd8, 0xff});
  fs::resize_file(large, kMaxTextureFileBytes + 1);
  test::reset_largest_allocation();
  EXPECT_NE(input_error([&] { load_texture(large, ColorSpace::kSrgb); }, large).find("limit is 256 MiB"),
            std::string::npos);
  EXPECT_LT(test::largest_allocation(), std::size_t{4096});
  fs::remove(large);

  try {
    load_texture(missing, ColorSpace::kSrgb);
  } catch (const InputError& error) {
    EXPECT_EQ(error.describe().rfind(missing + ": error: ", 0), 0u) << error.describe();
  }
}

// ---- Texture environment -----------------------------------------------------------

TEST(TexEnv, Gl21Table322) {
  // Cf = (0.2, 0.4, 0.6), Af = 0.8; texel (0.5, 0.25, 0.75, 0.5): Lt = It = 0.5,
  // Ct = (0.5, 0.25, 0.75), At = 0.5.
  const Vec4 f{0.2f, 0.4f, 0.6f, 0.8f};
  const Vec4 t{0.5f, 0.25f, 0.75f, 0.5f};
  struct Row {
    TextureBaseFormat format;
    Vec4 replace, modulate, decal;
  };
  const Row rows[] = {
      // REPLACE: Cf, At        MODULATE: Cf, Af At            DECAL: undefined -> Cf, Af
      {TextureBaseFormat::kAlpha, {0.2f, 0.4f, 0.6f, 0.5f}, {0.2f, 0.4f, 0.6f, 0.4f}, f},
      // REPLACE: Lt, Af        MODULATE: Cf Lt, Af
      {TextureBaseFormat::kLuminance, {0.5f, 0.5f, 0.5f, 0.8f}, {0.1f, 0.2f, 0.3f, 0.8f}, f},
      // REPLACE: Lt, At        MODULATE: Cf Lt, Af At
      {TextureBaseFormat::kLuminanceAlpha, {0.5f, 0.5f, 0.5f, 0.5f}, {0.1f, 0.2f, 0.3f, 0.4f}, f},
      // REPLACE: It, It        MODULATE: Cf It, Af It
      {TextureBaseFormat::kIntensity, {0.5f, 0.5f, 0.5f, 0.5f}, {0.1f, 0.2f, 0.3f, 0.4f}, f},
      // REPLACE: Ct, Af        MODULATE: Cf Ct, Af             DECAL: Ct, Af
      {TextureBaseFormat::kRgb,
       {0.5f, 0.25f, 0.75f, 0.8f},
       {0.1f, 0.1f, 0.45f, 0.8f},
       {0.5f, 0.25f, 0.75f, 0.8f}},
      // REPLACE: Ct, At        MODULATE: Cf Ct, Af At  DECAL: Cf (1 - At) + Ct At, Af
      //   = (0.1 + 0.25, 0.2 + 0.125, 0.3 + 0.375) = (0.35, 0.325, 0.675)
      {TextureBaseFormat::kRgba,
       {0.5f, 0.25f, 0.75f, 0.5f},
       {0.1f, 0.1f, 0.45f, 0.4f},
       {0.35f, 0.325f, 0.675f, 0.8f}},
  };
  for (const Row& row : rows) {
    const std::string format = std::to_string(static_cast<int>(row.format));
    expect_vec4_near(tex_env(TexEnvMode::kReplace, f, t, row.format), row.replace, 1e-6f,
                     "replace " + format);
    expect_vec4_near(tex_env(TexEnvMode::kModulate, f, t, row.format), row.modulate, 1e-6f,
                     "modulate " + format);
    expect_vec4_near(tex_env(TexEnvMode::kDecal, f, t, row.format), row.decal, 1e-6f, "decal " + format);
  }
  static_assert(tex_env(TexEnvMode::kReplace, Vec4{}, Vec4{1, 1, 1, 1}, TextureBaseFormat::kRgba).w == 1.0f);
}

}  // namespace
}  // namespace softlight
