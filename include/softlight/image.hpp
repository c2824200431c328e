// Images: what render() returns and what the PNG writer takes.
#pragma once

#include <cstdint>
#include <vector>

#include "softlight/math.hpp"

namespace softlight {

enum class PixelFormat {
  kRgba8,    // 8 bits per channel, 4 bytes per pixel, values 0..255
  kRgba32f,  // linear float per channel, 16 bytes per pixel, not clamped
};

// Largest width or height an Image may have; larger requests throw LimitError
// before anything is allocated.
constexpr int kMaxImageSide = 16384;

// A width x height RGBA image, rows stored top to bottom (row 0 is the top of the
// picture, as in PNG), pixels left to right, channels R, G, B, A.
class Image {
 public:
  Image() = default;
  // Throws LimitError when a side is not in 1..kMaxImageSide.
  Image(int width, int height, PixelFormat format);

  int width() const { return width_; }
  int height() const { return height_; }
  PixelFormat format() const { return format_; }
  bool empty() const { return width_ == 0; }
  int bytes_per_pixel() const { return format_ == PixelFormat::kRgba8 ? 4 : 16; }
  std::size_t row_bytes() const { return static_cast<std::size_t>(width_) * bytes_per_pixel(); }

  std::uint8_t* data() { return data_.data(); }
  const std::uint8_t* data() const { return data_.data(); }
  std::uint8_t* row(int y) { return data_.data() + row_bytes() * y; }
  const std::uint8_t* row(int y) const { return data_.data() + row_bytes() * y; }

  // Pixel value as floats: 8-bit values are divided by 255.
  Vec4 pixel(int x, int y) const;
  void set_pixel(int x, int y, Vec4 value);

 private:
  int width_ = 0, height_ = 0;
  PixelFormat format_ = PixelFormat::kRgba8;
  std::vector<std::uint8_t> data_;
};

// Output encoding of colour values.
enum class Gamma {
  kLinear,  // values written as computed
  kSrgb,    // linear values encoded with the sRGB transfer function (IEC 61966-2-1)
};

float srgb_encode(float linear);
float srgb_decode(float encoded);
// Rounds a [0,1] value to 8 bits (clamping first): round(clamp(v) * 255).
std::uint8_t to_unorm8(float v);

// Converts between formats; kRgba8 targets are clamped and rounded, and `gamma`
// applies the transfer function to R, G and B (never to alpha).
Image convert(const Image& source, PixelFormat format, Gamma gamma = Gamma::kLinear);

}  // namespace softlight
