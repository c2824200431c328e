// Bitmap text internals shared by draw_text and compose_sheet (include/softlight/sheet.hpp
// has the public side: font metrics, draw_text, text_width).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "softlight/image.hpp"
#include "softlight/math.hpp"

namespace softlight::text {

// Eight rows, top first; in each row bit 7 (0x80) is the leftmost pixel. Only bits 7..3
// (the five glyph columns) are ever set.
using GlyphRows = std::array<std::uint8_t, 8>;

// The glyph drawn for byte `c`: its own for 32..126, '?' for every other byte.
const GlyphRows& glyph(unsigned char c);

// A half-open pixel rectangle [x0, x1) x [y0, y1); drawing never touches pixels outside it.
struct ClipRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// `color` as it is stored in an image of `format`: the bytes one pixel holds (4 for
// kRgba8 with sRGB-encoded R, G, B; 16 for kRgba32f as given).
struct StoredColor {
  std::array<std::uint8_t, 16> bytes{};
  int size = 0;
};
StoredColor stored_color(PixelFormat format, Vec4 color);

// Sets every pixel of `rect` (clipped to the image) to `color`.
void fill_rect(Image& image, ClipRect rect, const StoredColor& color);

// draw_text restricted to `clip` (which is first clipped to the image). x and y are
// 64-bit so that the pen position of long strings at large scales cannot overflow.
void draw_text_clipped(Image& image, std::int64_t x, std::int64_t y, const std::string& text,
                       const StoredColor& color, int scale, ClipRect clip);

// `text` unchanged when text_width(text, scale) <= max_width; otherwise its longest
// prefix that still fits with "..." appended, or as many dots as fit on their own.
std::string fit_text(const std::string& text, int max_width, int scale);

}  // namespace softlight::text
