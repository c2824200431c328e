// Labelled contact sheets: images laid out on a grid, each with a caption, for
// side-by-side comparisons (`softlight compare`, demo scenes that show variants), and
// the small bitmap text drawing they are built on.
#pragma once

#include <string>
#include <vector>

#include "softlight/image.hpp"
#include "softlight/math.hpp"

namespace softlight {

// The built-in font: one 8x8 cell per printable ASCII character (32..126). Glyphs are
// 5 pixels wide and 7 tall (rows 0..6, row 0 at the top), with descenders (g j p q y ,
// ; _) reaching row 7; the pen advances 6 pixels per character, so one blank column
// separates neighbours. All three figures are multiplied by the drawing scale.
constexpr int kFontCellHeight = 8;  // pixels at scale 1
constexpr int kFontAdvance = 6;     // pixels at scale 1
constexpr int kFontMaxScale = 8;    // largest font_scale a sheet accepts

// Colours below are linear RGBA. They are stored as Image::set_pixel stores them, except
// that into kRgba8 images R, G and B are sRGB-encoded first: 8-bit images hold encoded
// values (as PNG files do), so a colour looks the same on a float sheet written with
// Gamma::kSrgb and on an 8-bit sheet written as it is. Alpha is never encoded.
struct SheetOptions {
  // Panels per row; 0 puts all panels in one row. Values above the panel count act as
  // the panel count (the sheet is never wider than its panels need).
  int columns = 0;
  // Pixels between neighbouring panels and between the grid and the sheet's edges; >= 0.
  int gap = 8;
  // Height in pixels of the caption strip below each panel; 0 chooses
  // kFontCellHeight * font_scale + 6 (3 pixels above and below the text). A strip
  // lower than the text clips it.
  int label_height = 0;
  // Integer magnification of the font for labels and title, 1..kFontMaxScale.
  int font_scale = 2;
  Vec4 background{0.12f, 0.12f, 0.12f, 1};  // fills everything outside the panels
  Vec4 text_color{0.95f, 0.95f, 0.95f, 1};  // labels and title
  // Optional line above the grid, left-aligned at (gap, gap) and cut with "..." to the
  // grid's width. When set it adds kFontCellHeight * font_scale + gap pixels of height.
  std::string title;
};

// Lays out `panels` on a grid, row by row from the top left, each with labels[i]
// centred in the caption strip below it. Labels wider than the panel are cut and end
// in "..." (only the dots that fit when even "..." is too wide); labels may be fewer
// than panels (the rest are left blank), not more. Panels are copied pixel for pixel,
// never scaled or blended, and the sheet has their pixel format.
//
// Layout, in pixels, with n panels of w x h, c = min(columns or n, n) columns,
// r = ceil(n / c) rows, L the label height and T the title height (0 without a title):
//   sheet width  = gap + c * (w + gap)
//   sheet height = gap + T + r * (h + L + gap)
//   panel i at x = gap + (i % c) * (w + gap),  y = gap + T + (i / c) * (h + L + gap)
//   its caption strip: the w x L pixels directly below it.
//
// Throws InputError when `panels` is empty, when the panels differ in size or format
// (or one is empty), when there are more labels than panels, or on an option outside
// its range; throws LimitError when a side of the sheet would exceed kMaxImageSide.
Image compose_sheet(const std::vector<Image>& panels, const std::vector<std::string>& labels,
                    const SheetOptions& options = {});

// Draws `text` with the top-left corner of its first cell at pixel (x, y), each glyph
// pixel a scale x scale block overwritten with `color` (no blending; the cell
// background is left untouched). Bytes outside 32..126 are drawn as '?'. Anything
// outside the image is clipped, so any x and y are allowed. Returns text_width(text,
// scale): the distance the pen moved, whatever was clipped, so calls can be chained.
// Throws InputError when scale < 1.
int draw_text(Image& image, int x, int y, const std::string& text, Vec4 color, int scale = 1);

// Width in pixels that draw_text advances over: text.size() * kFontAdvance * scale,
// including the blank column after the last glyph; saturates at the largest int.
// Throws InputError when scale < 1.
int text_width(const std::string& text, int scale = 1);

}  // namespace softlight
