#include "golden/golden.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "softlight/error.hpp"
#include "softlight/png.hpp"

#ifndef SOFTLIGHT_SOURCE_DIR
#error "SOFTLIGHT_SOURCE_DIR must be defined (see tests/golden/CMakeLists.txt)"
#endif
#ifndef SOFTLIGHT_TEST_OUTPUT_DIR
#error "SOFTLIGHT_TEST_OUTPUT_DIR must be defined (see tests/golden/CMakeLists.txt)"
#endif

namespace softlight::test {
namespace {

namespace fs = std::filesystem;

// Differences are small (a few 1/255 steps); x8 makes them visible in the diff image.
constexpr int kDiffAmplification = 8;

bool update_requested() {
  const char* value = std::getenv("SOFTLIGHT_UPDATE_GOLDEN");
  return value != nullptr && std::strcmp(value, "1") == 0;
}

// Writes `image` to `path`, creating folders as needed. Returns "" or an error message.
std::string try_write(const Image& image, const fs::path& path) {
  try {
    std::error_code ignored;
    fs::create_directories(path.parent_path(), ignored);
    write_png(image, path.string());
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

// Appends "<label>: <path>" or, when writing failed, the reason.
void report_written(std::ostringstream& message, const char* label, const fs::path& path,
                    const std::string& error) {
  message << "\n  " << label << ": " << path.string();
  if (!error.empty()) message << " (NOT written: " << error << ")";
}

struct Comparison {
  long long over = 0;  // pixels with some channel difference above tolerance
  int max_difference = 0;
  int max_x = 0, max_y = 0, max_channel = 0;
  int max_actual = 0, max_golden = 0;
  Image diff;
};

Comparison compare(const Image& actual, const Image& golden, int tolerance) {
  Comparison result;
  result.diff = Image(actual.width(), actual.height(), PixelFormat::kRgba8);
  for (int y = 0; y < actual.height(); ++y) {
    const std::uint8_t* a = actual.row(y);
    const std::uint8_t* g = golden.row(y);
    std::uint8_t* d = result.diff.row(y);
    for (int x = 0; x < actual.width(); ++x, a += 4, g += 4, d += 4) {
      int channel_difference[4];
      int pixel_max = 0;
      for (int c = 0; c < 4; ++c) {
        channel_difference[c] = std::abs(int{a[c]} - int{g[c]});
        pixel_max = std::max(pixel_max, channel_difference[c]);
        if (channel_difference[c] > result.max_difference) {
          result.max_difference = channel_difference[c];
          result.max_x = x;
          result.max_y = y;
          result.max_channel = c;
          result.max_actual = a[c];
          result.max_golden = g[c];
        }
      }
      if (pixel_max > tolerance) {
        ++result.over;
        d[0] = 255;
        d[1] = 0;
        d[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c) {
          const int shown = std::max(channel_difference[c], channel_difference[3]);
          d[c] = static_cast<std::uint8_t>(std::min(255, shown * kDiffAmplification));
        }
      }
      d[3] = 255;
    }
  }
  return result;
}

}  // namespace

::testing::AssertionResult matches_golden(const Image& actual_input, const std::string& name,
                                          GoldenOptions options, const std::string& golden_dir) {
  if (name.empty()) return ::testing::AssertionFailure() << "matches_golden: empty golden name";
  if (actual_input.empty()) {
    return ::testing::AssertionFailure() << "matches_golden(" << name << "): the image is empty";
  }

  const fs::path golden_path =
      (golden_dir.empty() ? fs::path(SOFTLIGHT_SOURCE_DIR) / "tests" / "golden" : fs::path(golden_dir)) /
      (name + ".png");
  const fs::path output_base = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / name;
  const fs::path actual_path = output_base.string() + ".actual.png";
  const fs::path diff_path = output_base.string() + ".diff.png";

  Image actual;
  try {
    actual = actual_input.format() == PixelFormat::kRgba8
                 ? actual_input
                 : convert(actual_input, PixelFormat::kRgba8, Gamma::kLinear);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure()
           << "matches_golden(" << name << "): cannot convert the image: " << e.what();
  }

  std::ostringstream message;
  message << "golden image '" << name << "' (" << actual.width() << "x" << actual.height()
          << "): ";

  if (update_requested()) {
    const std::string error = try_write(actual, golden_path);
    if (!error.empty()) {
      message << "SOFTLIGHT_UPDATE_GOLDEN=1 but the golden could not be written: " << error;
    } else {
      message << "golden updated; re-run without SOFTLIGHT_UPDATE_GOLDEN=1 to compare"
              << " (review the new file before committing it)";
    }
    message << "\n  golden: " << golden_path.string();
    return ::testing::AssertionFailure() << message.str();
  }

  std::error_code exists_error;
  if (!fs::exists(golden_path, exists_error)) {
    const std::string error = try_write(actual, actual_path);
    message << "the golden file does not exist. Check the actual image, then create the golden"
            << " by running this test with SOFTLIGHT_UPDATE_GOLDEN=1 and commit it.";
    report_written(message, "golden (missing)", golden_path, "");
    report_written(message, "actual", actual_path, error);
    return ::testing::AssertionFailure() << message.str();
  }

  Image golden;
  try {
    golden = read_png(golden_path.string());
  } catch (const InputError& e) {
    const std::string error = try_write(actual, actual_path);
    message << "cannot read the golden: " << e.describe();
    report_written(message, "actual", actual_path, error);
    return ::testing::AssertionFailure() << message.str();
  } catch (const std::exception& e) {
    const std::string error = try_write(actual, actual_path);
    message << "cannot read the golden: " << e.what();
    report_written(message, "actual", actual_path, error);
    return ::testing::AssertionFailure() << message.str();
  }

  if (golden.width() != actual.width() || golden.height() != actual.height()) {
    const std::string error = try_write(actual, actual_path);
    message << "size mismatch: actual is " << actual.width() << "x" << actual.height()
            << ", golden is " << golden.width() << "x" << golden.height()
            << " (no diff image for different sizes)";
    report_written(message, "golden", golden_path, "");
    report_written(message, "actual", actual_path, error);
    return ::testing::AssertionFailure() << message.str();
  }

  Comparison result;
  try {
    result = compare(actual, golden, options.tolerance);
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << message.str() << "comparison failed: " << e.what();
  }
  const long long pixels = static_cast<long long>(actual.width()) * actual.height();
  const double fraction = static_cast<double>(result.over) / static_cast<double>(pixels);
  // Compared as counts, not fractions, so that max_fraction_over = 0 allows exactly none.
  const bool pass = static_cast<double>(result.over) <= options.max_fraction_over * pixels;

  if (pass) {
    std::error_code ignored;
    fs::remove(actual_path, ignored);
    fs::remove(diff_path, ignored);
    return ::testing::AssertionSuccess();
  }

  static const char* const kChannelNames[4] = {"R", "G", "B", "A"};
  const std::string actual_error = try_write(actual, actual_path);
  const std::string diff_error = try_write(result.diff, diff_path);
  message << result.over << " of " << pixels << " pixels (" << fraction * 100.0
          << "%) differ by more than " << options.tolerance << "/255 (allowed: "
          << options.max_fraction_over * 100.0 << "%); the largest difference is "
          << result.max_difference << "/255 at (" << result.max_x << ", " << result.max_y
          << ") channel " << kChannelNames[result.max_channel] << " (actual "
          << result.max_actual << ", golden " << result.max_golden << ")";
  report_written(message, "golden", golden_path, "");
  report_written(message, "actual", actual_path, actual_error);
  report_written(message, "diff", diff_path, diff_error);
  return ::testing::AssertionFailure() << message.str();
}

}  // namespace softlight::test
