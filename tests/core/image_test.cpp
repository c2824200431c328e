// include/softlight/image.hpp: 8-bit quantization and the sRGB transfer function.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "softlight/error.hpp"
#include "softlight/image.hpp"

namespace softlight {
namespace {

TEST(Image, ToUnorm8RoundsToNearest) {
  // round(v * 255): 0.5 * 255 = 127.5 rounds up to 128; (1/255) * 255 = 1.
  EXPECT_EQ(to_unorm8(0.5f), 128);
  EXPECT_EQ(to_unorm8(1.0f / 255), 1);
  EXPECT_EQ(to_unorm8(0.0f), 0);
  EXPECT_EQ(to_unorm8(1.0f), 255);
  // Half a level is the rounding boundary: 0.5 / 255 -> 1, 0.49 / 255 -> 0.
  EXPECT_EQ(to_unorm8(0.5f / 255), 1);
  EXPECT_EQ(to_unorm8(0.49f / 255), 0);
  // 254.4 / 255 -> 254, 254.6 / 255 -> 255.
  EXPECT_EQ(to_unorm8(254.4f / 255), 254);
  EXPECT_EQ(to_unorm8(254.6f / 255), 255);
}

TEST(Image, ToUnorm8ClampsAndMapsNaNToZero) {
  EXPECT_EQ(to_unorm8(-0.5f), 0);
  EXPECT_EQ(to_unorm8(2.0f), 255);
  EXPECT_EQ(to_unorm8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(to_unorm8(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(to_unorm8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(to_unorm8(-std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(Image, SrgbEncodeAtHalf) {
  // 1.055 * 0.5^(1/2.4) - 0.055 = 1.055 * 0.749154 - 0.055 = 0.735357.
  EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-6f);
  EXPECT_NEAR(srgb_decode(0.735357f), 0.5f, 1e-6f);
}

TEST(Image, SrgbLinearSegment) {
  // Below 0.0031308 the curve is linear: 12.92 * 0.002 = 0.02584.
  EXPECT_NEAR(srgb_encode(0.002f), 0.02584f, 1e-7f);
  EXPECT_NEAR(srgb_decode(0.02584f), 0.002f, 1e-7f);
  // The two pieces meet at 0.0031308 -> 12.92 * 0.0031308 = 0.04045 (to 1e-5).
  EXPECT_NEAR(srgb_encode(0.0031308f), 0.04045f, 1e-5f);
  EXPECT_NEAR(srgb_encode(std::nextafter(0.0031308f, 1.0f)), 0.04045f, 1e-5f);
}

TEST(Image, SrgbEndpointsAndOutOfRange) {
  EXPECT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_EQ(srgb_encode(1.0f), 1.0f);
  EXPECT_EQ(srgb_decode(0.0f), 0.0f);
  EXPECT_EQ(srgb_decode(1.0f), 1.0f);
  EXPECT_EQ(srgb_encode(-1.0f), 0.0f);
  EXPECT_EQ(srgb_encode(2.0f), 1.0f);
  EXPECT_EQ(srgb_encode(std::numeric_limits<float>::quiet_NaN()), 0.0f);
}

TEST(Image, SrgbRoundTrip) {
  float worst = 0;
  for (int i = 0; i <= 10000; ++i) {
    const float linear = static_cast<float>(i) / 10000.0f;
    const float back = srgb_decode(srgb_encode(linear));
    worst = std::max(worst, std::fabs(back - linear));
    ASSERT_NEAR(back, linear, 2e-6f) << "linear " << linear;
    const float encoded = linear;
    ASSERT_NEAR(srgb_encode(srgb_decode(encoded)), encoded, 2e-6f) << "encoded " << encoded;
  }
  std::printf("[ measured ] max |decode(encode(x)) - x| = %.3g\n", worst);
}

TEST(Image, SrgbIsIncreasing) {
  float previous = -1;
  for (int i = 0; i <= 1000; ++i) {
    const float e = srgb_encode(static_cast<float>(i) / 1000.0f);
    ASSERT_GT(e, previous) << "at " << i / 1000.0;
    previous = e;
  }
}

TEST(Image, PixelsRoundTripThroughEightBits) {
  Image img(2, 1, PixelFormat::kRgba8);
  img.set_pixel(1, 0, {0.5f, 1.0f / 255, 2.0f, -1.0f});
  // Stored as (128, 1, 255, 0), read back divided by 255.
  const std::uint8_t* p = img.row(0) + 4;
  EXPECT_EQ(p[0], 128);
  EXPECT_EQ(p[1], 1);
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3], 0);
  const Vec4 v = img.pixel(1, 0);
  EXPECT_FLOAT_EQ(v.x, 128.0f / 255);
  EXPECT_FLOAT_EQ(v.y, 1.0f / 255);
  EXPECT_FLOAT_EQ(v.z, 1.0f);
  EXPECT_FLOAT_EQ(v.w, 0.0f);
}

TEST(Image, SizesOutsideTheLimitThrow) {
  EXPECT_THROW(Image(0, 1, PixelFormat::kRgba8), LimitError);
  EXPECT_THROW(Image(1, kMaxImageSide + 1, PixelFormat::kRgba32f), LimitError);
}

}  // namespace
}  // namespace softlight
