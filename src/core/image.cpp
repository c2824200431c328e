#include "softlight/image.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "core/clamp.hpp"
#include "softlight/error.hpp"

namespace softlight {

Image::Image(int width, int height, PixelFormat format) : format_(format) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw LimitError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
  }
  width_ = width;
  height_ = height;
  data_.assign(row_bytes() * static_cast<std::size_t>(height), 0);
}

Vec4 Image::pixel(int x, int y) const {
  const std::uint8_t* p = row(y) + static_cast<std::size_t>(x) * bytes_per_pixel();
  if (format_ == PixelFormat::kRgba8) {
    return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
  }
  float f[4];
  std::memcpy(f, p, sizeof f);
  return {f[0], f[1], f[2], f[3]};
}

void Image::set_pixel(int x, int y, Vec4 v) {
  std::uint8_t* p = row(y) + static_cast<std::size_t>(x) * bytes_per_pixel();
  if (format_ == PixelFormat::kRgba8) {
    for (int c = 0; c < 4; ++c) p[c] = to_unorm8(v[c]);
  } else {
    float f[4] = {v.x, v.y, v.z, v.w};
    std::memcpy(p, f, sizeof f);
  }
}

float srgb_encode(float l) {
  if (!(l > 0.0f)) return 0.0f;
  if (l >= 1.0f) return 1.0f;
  return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float e) {
  if (!(e > 0.0f)) return 0.0f;
  if (e >= 1.0f) return 1.0f;
  return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t to_unorm8(float v) {
  return unorm8(v);
}

Image convert(const Image& src, PixelFormat format, Gamma gamma) {
  Image out(src.width(), src.height(), format);
  for (int y = 0; y < src.height(); ++y)
    for (int x = 0; x < src.width(); ++x) {
      Vec4 v = src.pixel(x, y);
      if (gamma == Gamma::kSrgb) {
        for (int c = 0; c < 3; ++c) v[c] = srgb_encode(v[c]);
      }
      out.set_pixel(x, y, v);
    }
  return out;
}

}  // namespace softlight
