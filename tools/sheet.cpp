// compose_sheet: the layout arithmetic documented in include/softlight/sheet.hpp.
#include "tools/sheet.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "softlight/error.hpp"
#include "tools/text.hpp"

namespace softlight {
namespace {

void check_range(const char* name, int value, int low, int high) {
  if (value < low || value > high) {
    throw InputError(std::string("sheet option ") + name + " = " + std::to_string(value) +
                     " is outside " + std::to_string(low) + ".." + std::to_string(high));
  }
}

std::string size_text(std::int64_t w, std::int64_t h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

}  // namespace

Image compose_sheet(const std::vector<Image>& panels, const std::vector<std::string>& labels,
                    const SheetOptions& options) {
  constexpr int kIntMax = std::numeric_limits<int>::max();
  check_range("columns", options.columns, 0, kIntMax);
  check_range("gap", options.gap, 0, kIntMax);
  check_range("label_height", options.label_height, 0, kIntMax);
  check_range("font_scale", options.font_scale, 1, kFontMaxScale);
  if (panels.empty()) throw InputError("a sheet needs at least one panel");
  if (labels.size() > panels.size()) {
    throw InputError(std::to_string(labels.size()) + " labels for " +
                     std::to_string(panels.size()) + " panels");
  }
  const Image& first = panels.front();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Image& p = panels[i];
    if (p.empty()) throw InputError("sheet panel " + std::to_string(i) + " is empty");
    if (p.width() != first.width() || p.height() != first.height()) {
      throw InputError("sheet panel " + std::to_string(i) + " is " +
                       size_text(p.width(), p.height()) + ", panel 0 is " +
                       size_text(first.width(), first.height()));
    }
    if (p.format() != first.format()) {
      throw InputError("sheet panel " + std::to_string(i) +
                       " has a different pixel format from panel 0");
    }
  }

  // 64-bit throughout: gap and label_height may be anything up to INT_MAX, and the
  // products must be compared with kMaxImageSide, not wrapped.
  const std::int64_t n = static_cast<std::int64_t>(panels.size());
  const std::int64_t columns =
      options.columns == 0 ? n : std::min<std::int64_t>(options.columns, n);
  const std::int64_t rows = (n + columns - 1) / columns;
  const std::int64_t w = first.width(), h = first.height(), gap = options.gap;
  const std::int64_t glyph_height = std::int64_t{kFontCellHeight} * options.font_scale;
  const std::int64_t label_h = options.label_height > 0 ? options.label_height : glyph_height + 6;
  const std::int64_t title_h = options.title.empty() ? 0 : glyph_height + gap;
  const std::int64_t sheet_w = gap + columns * (w + gap);
  const std::int64_t sheet_h = gap + title_h + rows * (h + label_h + gap);
  if (sheet_w > kMaxImageSide || sheet_h > kMaxImageSide) {
    throw LimitError("a sheet of " + std::to_string(n) + " panels of " + size_text(w, h) +
                     " would be " + size_text(sheet_w, sheet_h) + ", more than " +
                     std::to_string(kMaxImageSide) + " per side");
  }
  // Every coordinate below is within the sheet, so it fits an int from here on.
  Image sheet(static_cast<int>(sheet_w), static_cast<int>(sheet_h), first.format());
  const int scale = options.font_scale;
  const text::StoredColor background = text::stored_color(sheet.format(), options.background);
  const text::StoredColor ink = text::stored_color(sheet.format(), options.text_color);
  text::fill_rect(sheet, {0, 0, sheet.width(), sheet.height()}, background);

  if (!options.title.empty()) {
    const int g = static_cast<int>(gap);
    const int inner_w = sheet.width() - 2 * g;
    const text::ClipRect title_area{g, g, g + inner_w, g + static_cast<int>(glyph_height)};
    text::draw_text_clipped(sheet, g, g, text::fit_text(options.title, inner_w, scale), ink, scale,
                            title_area);
  }

  for (std::int64_t i = 0; i < n; ++i) {
    const Image& panel = panels[static_cast<std::size_t>(i)];
    const int x = static_cast<int>(gap + (i % columns) * (w + gap));
    const int y = static_cast<int>(gap + title_h + (i / columns) * (h + label_h + gap));
    for (int row = 0; row < panel.height(); ++row) {
      std::memcpy(sheet.row(y + row) + static_cast<std::size_t>(x) * sheet.bytes_per_pixel(),
                  panel.row(row), panel.row_bytes());
    }
    if (static_cast<std::size_t>(i) >= labels.size()) continue;
    const std::string label = text::fit_text(labels[static_cast<std::size_t>(i)], panel.width(), scale);
    if (label.empty()) continue;
    // Centre the ink, not the advance: the last glyph's trailing blank column (scale
    // pixels) is not part of what the eye sees.
    const int ink_w = text_width(label, scale) - scale;
    const int strip_y = y + panel.height();
    const int tx = x + (panel.width() - ink_w) / 2;
    // A strip lower than the text keeps the text's top and clips its bottom.
    const int ty = strip_y + std::max(0, static_cast<int>(label_h - glyph_height) / 2);
    const text::ClipRect strip{x, strip_y, x + panel.width(), strip_y + static_cast<int>(label_h)};
    text::draw_text_clipped(sheet, tx, ty, label, ink, scale, strip);
  }
  return sheet;
}

}  // namespace softlight
