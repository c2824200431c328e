// include/softlight/sheet.hpp: contact-sheet layout, labels, and the bitmap font.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "tools/text.hpp"
#include "softlight/error.hpp"
#include "softlight/png.hpp"
#include "tools/sheet.hpp"

namespace softlight {
namespace {

bool same(Vec4 a, Vec4 b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

// A panel whose every pixel is different (and none is the text colour), so a copy at
// the wrong offset, flipped or scaled cannot match.
Image pattern(int w, int h, PixelFormat format, int seed) {
  Image image(w, h, format);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.set_pixel(x, y, {(x * 5 + seed * 40) % 256 / 255.0f, (y * 7 + seed * 13) % 256 / 255.0f,
                             (seed * 60 % 200) / 255.0f, 1});
  return image;
}

std::vector<Image> panels_of(int n, int w, int h, PixelFormat format = PixelFormat::kRgba32f) {
  std::vector<Image> panels;
  for (int i = 0; i < n; ++i) panels.push_back(pattern(w, h, format, i));
  return panels;
}

// The ink's bounding box in a rectangle: pixels equal to `ink`.
struct Box {
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;  // inclusive
  int count = 0;
};
Box ink_box(const Image& image, int x0, int y0, int x1, int y1, Vec4 ink) {
  Box box;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (same(image.pixel(x, y), ink)) {
        box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
        box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
        ++box.count;
      }
  return box;
}

// The formula in sheet.hpp with the default options (gap 8, font scale 2, so label
// height 8 * 2 + 6 = 22) and 40 x 30 panels: width = 8 + c * 48, height = 8 + r * 60.
TEST(Sheet, OneRowOfThree) {
  const Image sheet = compose_sheet(panels_of(3, 40, 30), {"a", "b", "c"});
  EXPECT_EQ(sheet.width(), 8 + 3 * 48);   // 152
  EXPECT_EQ(sheet.height(), 8 + 1 * 60);  // 68
}

TEST(Sheet, TwoByTwo) {
  SheetOptions options;
  options.columns = 2;
  const Image sheet = compose_sheet(panels_of(4, 40, 30), {}, options);
  EXPECT_EQ(sheet.width(), 8 + 2 * 48);   // 104
  EXPECT_EQ(sheet.height(), 8 + 2 * 60);  // 128
}

TEST(Sheet, TwoColumnsThreePanelsLeavesTheLastCellEmpty) {
  SheetOptions options;
  options.columns = 2;
  const Image sheet = compose_sheet(panels_of(3, 40, 30), {"a", "b", "c"}, options);
  EXPECT_EQ(sheet.width(), 104);
  EXPECT_EQ(sheet.height(), 128);
  // The fourth cell (x from 56, y from 68) is background.
  const Vec4 background = SheetOptions{}.background;
  for (int y = 68; y < 68 + 52; ++y)
    for (int x = 56; x < 96; ++x) ASSERT_TRUE(same(sheet.pixel(x, y), background)) << x << "," << y;
}

TEST(Sheet, ExplicitOptionsEnterTheFormula) {
  SheetOptions options;
  options.columns = 3;
  options.gap = 0;
  options.label_height = 5;
  options.font_scale = 1;
  // 7 panels of 10 x 4 on 3 columns: 3 rows; width 0 + 3 * 10, height 0 + 3 * (4 + 5).
  Image sheet = compose_sheet(panels_of(7, 10, 4), {}, options);
  EXPECT_EQ(sheet.width(), 30);
  EXPECT_EQ(sheet.height(), 27);
  // A title adds 8 * font_scale + gap: scale 3, gap 4 -> 28; label height 8 * 3 + 6 = 30.
  options = {};
  options.gap = 4;
  options.font_scale = 3;
  options.title = "title";
  sheet = compose_sheet(panels_of(2, 10, 4), {}, options);
  EXPECT_EQ(sheet.width(), 4 + 2 * 14);
  EXPECT_EQ(sheet.height(), 4 + 28 + (4 + 30 + 4));
  // More columns than panels act as the panel count.
  options = {};
  options.columns = 10;
  sheet = compose_sheet(panels_of(2, 40, 30), {}, options);
  EXPECT_EQ(sheet.width(), 8 + 2 * 48);
}

void expect_panels_copied(PixelFormat format) {
  SheetOptions options;
  options.columns = 2;
  options.title = "copied";  // shifts the grid down by 8 * 2 + 8 = 24
  const std::vector<Image> panels = panels_of(3, 40, 30, format);
  const Image sheet = compose_sheet(panels, {"one", "two", "three"}, options);
  ASSERT_EQ(sheet.format(), format);
  const int bpp = sheet.bytes_per_pixel();
  for (int i = 0; i < 3; ++i) {
    const int x0 = 8 + (i % 2) * 48, y0 = 8 + 24 + (i / 2) * 60;
    for (int y = 0; y < 30; ++y)
      ASSERT_EQ(0, std::memcmp(sheet.row(y0 + y) + x0 * bpp, panels[i].row(y), panels[i].row_bytes()))
          << "panel " << i << " row " << y;
  }
}

TEST(Sheet, PanelsCopiedExactlyFloat) { expect_panels_copied(PixelFormat::kRgba32f); }
TEST(Sheet, PanelsCopiedExactly8Bit) { expect_panels_copied(PixelFormat::kRgba8); }

TEST(Sheet, LabelsOnlyInsideTheirStrips) {
  SheetOptions options;
  options.columns = 2;
  options.text_color = {1, 0, 1, 1};  // appears in no panel
  const Image sheet = compose_sheet(panels_of(4, 60, 20), {"Phong", "Blinn", "flat", "Wy"}, options);
  // Strips: 60 x 22 at x = 8 + c * 68, y = 8 + r * 50 + 20.
  const Box all = ink_box(sheet, 0, 0, sheet.width(), sheet.height(), options.text_color);
  int inside = 0;
  for (int i = 0; i < 4; ++i) {
    const int x = 8 + (i % 2) * 68, y = 8 + (i / 2) * 50 + 20;
    const Box box = ink_box(sheet, x, y, x + 60, y + 22, options.text_color);
    EXPECT_GT(box.count, 0) << "label " << i;
    // The text starts 3 pixels into the strip (22 - 16) / 2 and is 16 high at most.
    EXPECT_GE(box.y0, y + 3);
    EXPECT_LE(box.y1, y + 3 + 15);
    inside += box.count;
  }
  EXPECT_EQ(all.count, inside) << "text colour outside the caption strips";
}

TEST(Sheet, LabelsAreCentred) {
  SheetOptions options;
  options.text_color = {0, 1, 0, 1};
  options.font_scale = 1;
  // "H" has ink in glyph columns 0..4 of its 6-pixel cell: the 5-pixel ink box in a
  // 41-pixel strip leaves 18 on each side.
  const Image sheet = compose_sheet(panels_of(1, 41, 10), {"H"}, options);
  const Box box = ink_box(sheet, 0, 0, sheet.width(), sheet.height(), options.text_color);
  EXPECT_EQ(box.x0, 8 + 18);
  EXPECT_EQ(box.x1, 8 + 18 + 4);
}

TEST(Sheet, LongLabelsAreCutWithDots) {
  const std::string long_label = "Blinn-Phong, shininess 128, two-sided";
  // Scale 2: 12 pixels per character, so 100 pixels hold 8: five letters and "...".
  EXPECT_EQ(text::fit_text(long_label, 100, 2), "Blinn...");
  EXPECT_LE(text_width(text::fit_text(long_label, 100, 2), 2), 100);
  EXPECT_EQ(text::fit_text("short", 100, 2), "short");
  EXPECT_EQ(text::fit_text("exactly8", 96, 2), "exactly8");  // 8 * 12 = 96 fits exactly
  EXPECT_EQ(text::fit_text(long_label, 30, 2), "..");         // room for two characters
  EXPECT_EQ(text::fit_text(long_label, 11, 2), "");
  for (int width = 0; width < 300; ++width)
    ASSERT_LE(text_width(text::fit_text(long_label, width, 2), 2), std::max(width, 0));

  SheetOptions options;
  options.text_color = {1, 1, 0, 1};
  const Image sheet = compose_sheet(panels_of(1, 100, 20), {long_label}, options);
  const Box box = ink_box(sheet, 0, 0, sheet.width(), sheet.height(), options.text_color);
  EXPECT_GE(box.x0, 8);
  EXPECT_LE(box.x1, 8 + 100 - 1);
  // The ink is that of "Blinn..." drawn on its own.
  Image reference(200, 20, PixelFormat::kRgba32f);
  draw_text(reference, 0, 0, "Blinn...", options.text_color, 2);
  const Box expected = ink_box(reference, 0, 0, 200, 20, options.text_color);
  EXPECT_EQ(box.x1 - box.x0, expected.x1 - expected.x0);
  EXPECT_EQ(box.count, expected.count);
}

TEST(Sheet, BadInputThrows) {
  EXPECT_THROW(compose_sheet({}, {}), InputError);
  std::vector<Image> mixed = panels_of(2, 40, 30);
  mixed.push_back(pattern(40, 31, PixelFormat::kRgba32f, 2));
  EXPECT_THROW(compose_sheet(mixed, {}), InputError);
  mixed = panels_of(2, 40, 30);
  mixed.push_back(pattern(41, 30, PixelFormat::kRgba32f, 2));
  EXPECT_THROW(compose_sheet(mixed, {}), InputError);
  mixed = panels_of(2, 40, 30);
  mixed.push_back(pattern(40, 30, PixelFormat::kRgba8, 2));
  EXPECT_THROW(compose_sheet(mixed, {}), InputError);
  std::vector<Image> with_empty = panels_of(1, 40, 30);
  with_empty.emplace_back();
  EXPECT_THROW(compose_sheet(with_empty, {}), InputError);
  EXPECT_THROW(compose_sheet(panels_of(2, 40, 30), {"a", "b", "c"}), InputError);

  const std::vector<Image> ok = panels_of(2, 40, 30);
  for (int scale : {0, -1, kFontMaxScale + 1}) {
    SheetOptions options;
    options.font_scale = scale;
    EXPECT_THROW(compose_sheet(ok, {}, options), InputError) << scale;
  }
  SheetOptions options;
  options.gap = -1;
  EXPECT_THROW(compose_sheet(ok, {}, options), InputError);
  options = {};
  options.columns = -2;
  EXPECT_THROW(compose_sheet(ok, {}, options), InputError);
  options = {};
  options.label_height = -1;
  EXPECT_THROW(compose_sheet(ok, {}, options), InputError);
  EXPECT_THROW(text_width("x", 0), InputError);
  Image image(4, 4, PixelFormat::kRgba8);
  EXPECT_THROW(draw_text(image, 0, 0, "x", {1, 1, 1, 1}, 0), InputError);
}

TEST(Sheet, TooLargeThrowsLimitError) {
  // 3 x (6000 + 8) + 8 = 18032 > kMaxImageSide.
  EXPECT_THROW(compose_sheet(panels_of(3, 6000, 1), {}), LimitError);
  SheetOptions options;
  options.gap = INT_MAX;  // must not wrap around to a small size
  EXPECT_THROW(compose_sheet(panels_of(2, 4, 4), {}, options), LimitError);
  options = {};
  options.label_height = INT_MAX;
  EXPECT_THROW(compose_sheet(panels_of(2, 4, 4), {}, options), LimitError);
}

TEST(Sheet, BackgroundAndTextColourPerFormat) {
  SheetOptions options;
  options.background = {0.2f, 0.5f, 0.0f, 1};
  options.text_color = {1.0f, 0.25f, 0.75f, 0.5f};
  const Image f = compose_sheet(panels_of(1, 40, 30), {"M"}, options);
  EXPECT_TRUE(same(f.pixel(0, 0), options.background));
  EXPECT_GT(ink_box(f, 0, 0, f.width(), f.height(), options.text_color).count, 0);

  // 8-bit sheets hold sRGB-encoded R, G, B; alpha as it is.
  const Image b = compose_sheet(panels_of(1, 40, 30, PixelFormat::kRgba8), {"M"}, options);
  const std::uint8_t* p = b.row(0);
  EXPECT_EQ(p[0], to_unorm8(srgb_encode(0.2f)));
  EXPECT_EQ(p[1], to_unorm8(srgb_encode(0.5f)));
  EXPECT_EQ(p[2], 0);
  EXPECT_EQ(p[3], 255);
  const Vec4 ink8{to_unorm8(srgb_encode(1.0f)) / 255.0f, to_unorm8(srgb_encode(0.25f)) / 255.0f,
                  to_unorm8(srgb_encode(0.75f)) / 255.0f, to_unorm8(0.5f) / 255.0f};
  const Box box8 = ink_box(b, 0, 0, b.width(), b.height(), ink8);
  const Box boxf = ink_box(f, 0, 0, f.width(), f.height(), options.text_color);
  EXPECT_EQ(box8.count, boxf.count);
  EXPECT_EQ(box8.x0, boxf.x0);
  EXPECT_EQ(box8.y0, boxf.y0);
}

// Drawing into a small image must give exactly the crop of the same drawing made well
// inside a larger one: nothing wraps to another row, nothing is lost or added at the
// edges. (Writes outside the buffer would also show up under the sanitizers.)
TEST(DrawText, ClipsAtEveryEdge) {
  const std::string text = "Clip gjpqy|{}";
  const Vec4 ink{1, 0.5f, 0.25f, 1};
  const int pad = 200;
  for (int scale : {1, 2, 3}) {
    for (int x : {-7, -40, -13 * 6 * 3 + 2, 0, 15, 19, 20, 500}) {
      for (int y : {-5, -16, 0, 7, 11, 12, 300}) {
        Image small(20, 12, PixelFormat::kRgba32f);
        Image big(20 + 2 * pad, 12 + 2 * pad, PixelFormat::kRgba32f);
        EXPECT_EQ(draw_text(small, x, y, text, ink, scale), text_width(text, scale));
        draw_text(big, x + pad, y + pad, text, ink, scale);
        for (int py = 0; py < 12; ++py)
          for (int px = 0; px < 20; ++px)
            ASSERT_TRUE(same(small.pixel(px, py), big.pixel(px + pad, py + pad)))
                << "scale " << scale << " at " << x << "," << y << " pixel " << px << "," << py;
      }
    }
  }
  // Extreme pens and scales must not overflow or take long.
  Image small(20, 12, PixelFormat::kRgba32f);
  draw_text(small, INT_MIN, INT_MIN, text, ink, 3);
  draw_text(small, INT_MAX, INT_MAX, text, ink, 3);
  draw_text(small, INT_MIN, 0, std::string(100000, 'W'), ink, INT_MAX / 8);
  draw_text(small, -5, -5, "W", ink, INT_MAX);
  EXPECT_TRUE(same(small.pixel(19, 11), ink));  // the huge 'W' covers the whole image
  EXPECT_EQ(text_width(std::string(100000, 'W'), INT_MAX / 8), INT_MAX);
}

TEST(DrawText, WidthAndNonPrintableBytes) {
  EXPECT_EQ(text_width("", 1), 0);
  EXPECT_EQ(text_width("abc", 1), 3 * kFontAdvance);
  EXPECT_EQ(text_width("abc", 4), 3 * kFontAdvance * 4);
  const std::string odd = {'\x01', '\t', '\x7f', '\x80', '\xff'};
  Image a(40, 8, PixelFormat::kRgba8), b(40, 8, PixelFormat::kRgba8);
  draw_text(a, 0, 0, odd, {1, 1, 1, 1});
  draw_text(b, 0, 0, "?????", {1, 1, 1, 1});
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.row_bytes() * a.height()));
}

TEST(Font, EveryGlyphHasInkAndFitsItsColumns) {
  for (int c = 32; c <= 126; ++c) {
    const text::GlyphRows& rows = text::glyph(static_cast<unsigned char>(c));
    int ink = 0;
    for (std::uint8_t row : rows) {
      // Five glyph columns (bits 7..3); the sixth is the spacing to the next glyph.
      EXPECT_EQ(row & 0x07, 0) << "glyph " << c << " spills into the spacing column";
      ink += row != 0;
    }
    if (c == ' ') {
      EXPECT_EQ(ink, 0);
    } else {
      EXPECT_GT(ink, 0) << "glyph " << c << " '" << static_cast<char>(c) << "' is blank";
    }
  }
}

TEST(Font, GlyphsArePairwiseDistinct) {
  std::set<text::GlyphRows> seen;
  for (int c = 32; c <= 126; ++c)
    EXPECT_TRUE(seen.insert(text::glyph(static_cast<unsigned char>(c))).second)
        << "glyph " << c << " '" << static_cast<char>(c) << "' repeats another";
}

// Writes sample images to look at: a contact sheet of the kind `softlight compare`
// makes, and the whole font at scale 1 (how small labels look) and scale 3.
TEST(Sheet, WritesSamplePng) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "sheet";
  fs::create_directories(dir);

  std::vector<Image> panels;
  for (int i = 0; i < 5; ++i) {
    Image panel(120, 90, PixelFormat::kRgba32f);
    for (int y = 0; y < 90; ++y)
      for (int x = 0; x < 120; ++x) {
        // A lit disc, its highlight moving from panel to panel.
        const float dx = (x - 60) / 40.0f, dy = (y - 45) / 40.0f;
        const float r2 = dx * dx + dy * dy;
        if (r2 > 1) {
          panel.set_pixel(x, y, {0.02f, 0.02f, 0.03f, 1});
          continue;
        }
        const float hx = dx - (i - 2) * 0.2f, hy = dy + 0.3f;
        const float spec = std::max(0.0f, 1 - (hx * hx + hy * hy) * 6);
        const float d = 0.2f + 0.6f * (1 - r2);
        panel.set_pixel(x, y, {d * 0.8f + spec, d * 0.3f + spec, d * 0.2f + spec, 1});
      }
    panels.push_back(std::move(panel));
  }
  SheetOptions options;
  options.columns = 3;
  options.title = "softlight compare: shininess 8 to 128 (Blinn-Phong)";
  const Image sheet = compose_sheet(
      panels, {"shininess 8", "16", "32, gjpqy", "64 {x|y} [a_b]", "a label far too long to fit"},
      options);
  write_png(sheet, (dir / "sample_sheet.png").string(), Gamma::kSrgb);

  std::string all;
  for (int c = 32; c <= 126; ++c) all += static_cast<char>(c);
  Image font(16 * kFontAdvance * 3 + 16, 210, PixelFormat::kRgba8);
  text::fill_rect(font, {0, 0, font.width(), font.height()},
                  text::stored_color(PixelFormat::kRgba8, {0.12f, 0.12f, 0.12f, 1}));
  const Vec4 white{1, 1, 1, 1};
  int y = 4;
  for (std::size_t i = 0; i < all.size(); i += 16, y += 8 * 3 + 4)
    draw_text(font, 8, y, all.substr(i, 16), white, 3);
  draw_text(font, 8, y, "The quick brown fox jumps over", white, 1);
  draw_text(font, 8, y + 10, "the lazy dog. 0123456789 Il1| O0", white, 1);
  draw_text(font, 8, y + 20, "Sphinx of black quartz, judge my vow!", white, 1);
  write_png(font, (dir / "font.png").string());
  EXPECT_TRUE(fs::exists(dir / "sample_sheet.png"));
  EXPECT_TRUE(fs::exists(dir / "font.png"));
}

}  // namespace
}  // namespace softlight
