// Golden-image comparison for tests: EXPECT_TRUE(matches_golden(image, "name")).
//
// Goldens are committed PNGs in tests/golden/<name>.png. A failure writes
// <SOFTLIGHT_TEST_OUTPUT_DIR>/<name>.actual.png and <name>.diff.png so the difference can
// be inspected. A missing golden is a failure, never a pass. To create or refresh
// goldens, run the test with SOFTLIGHT_UPDATE_GOLDEN=1: the goldens are written from the
// actual images and the comparisons still fail ("golden updated; re-run"), so an update
// never makes a test pass silently; review the new PNGs, then re-run without it.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "softlight/image.hpp"

namespace softlight::test {

struct GoldenOptions {
  // Largest per-channel difference (R, G, B or A) still counted as equal, in 1/255 units.
  int tolerance = 2;
  // Fraction of pixels (0..1) allowed to differ by more than `tolerance`; 0 allows none.
  double max_fraction_over = 0.0;
};

// Compares `actual` (kRgba32f images are first converted to kRgba8 with linear encoding,
// i.e. clamped and rounded) with <golden_dir>/<name>.png, where an empty `golden_dir`
// means SOFTLIGHT_SOURCE_DIR/tests/golden. `name` may contain '/' to group goldens in
// sub-folders. Succeeds when the sizes match and at most max_fraction_over of the pixels
// differ by more than `tolerance`. On failure the message gives the number and fraction
// of pixels over tolerance, the largest channel difference and where it is, and the
// paths of the files written:
//   <name>.actual.png  the actual image as compared (8-bit);
//   <name>.diff.png    per pixel, the absolute difference of R, G and B (each raised to
//                      the alpha difference when that is larger) amplified x8 and
//                      clamped, opaque; pixels over tolerance are pure red (255, 0, 0).
// Stale .actual/.diff files of the same name are removed when the comparison passes.
::testing::AssertionResult matches_golden(const Image& actual, const std::string& name,
                                          GoldenOptions options = {},
                                          const std::string& golden_dir = "");

}  // namespace softlight::test
