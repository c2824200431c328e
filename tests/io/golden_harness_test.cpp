// Tests for the golden-image harness (tests/golden/golden.hpp). Goldens are written to a
// temporary folder by the tests themselves, through the golden_dir parameter; the
// .actual/.diff outputs go to SOFTLIGHT_TEST_OUTPUT_DIR as in real golden tests.

#include "golden/golden.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "softlight/png.hpp"

namespace softlight::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUpdateVariable = "SOFTLIGHT_UPDATE_GOLDEN";

// 8x8 image with a smooth gradient, so every pixel differs from its neighbours.
Image gradient() {
  Image image(8, 8, PixelFormat::kRgba8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      std::uint8_t* p = image.row(y) + 4 * x;
      p[0] = static_cast<std::uint8_t>(x * 30);
      p[1] = static_cast<std::uint8_t>(y * 30);
      p[2] = static_cast<std::uint8_t>(100 + x + y);
      p[3] = 255;
    }
  return image;
}

std::string message_of(const ::testing::AssertionResult& result) { return result.message(); }

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// Each test gets a fresh golden folder and runs with SOFTLIGHT_UPDATE_GOLDEN unset, so
// running this suite in update mode cannot change what it checks.
class GoldenHarness : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* value = std::getenv(kUpdateVariable)) saved_update_ = value;
    ::unsetenv(kUpdateVariable);
    std::string pattern = (fs::temp_directory_path() / "softlight-golden-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    golden_dir_ = pattern;
  }
  void TearDown() override {
    if (saved_update_) {
      ::setenv(kUpdateVariable, saved_update_->c_str(), 1);
    } else {
      ::unsetenv(kUpdateVariable);
    }
    std::error_code ignored;
    fs::remove_all(golden_dir_, ignored);
    // These failures are deliberate; their outputs would only mislead whoever looks in
    // the output folder for real ones.
    fs::remove(output_path(name(""), "actual"), ignored);
    fs::remove(output_path(name(""), "diff"), ignored);
  }

  // Names are per test so that tests running in parallel never share output files.
  std::string name(const std::string& suffix) const {
    return std::string("golden_harness/") +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix;
  }
  fs::path golden_path(const std::string& n) const { return golden_dir_ / (n + ".png"); }
  static fs::path output_path(const std::string& n, const std::string& kind) {
    return fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / (n + "." + kind + ".png");
  }
  void write_golden(const Image& image, const std::string& n) const {
    fs::create_directories(golden_path(n).parent_path());
    write_png(image, golden_path(n).string());
  }
  void remove_outputs(const std::string& n) const {
    fs::remove(output_path(n, "actual"));
    fs::remove(output_path(n, "diff"));
  }

  fs::path golden_dir_;
  std::optional<std::string> saved_update_;
};

TEST_F(GoldenHarness, IdenticalImagePasses) {
  const std::string n = name("");
  write_golden(gradient(), n);
  EXPECT_TRUE(matches_golden(gradient(), n, {}, golden_dir_.string()));
  EXPECT_FALSE(fs::exists(output_path(n, "actual")));
  EXPECT_FALSE(fs::exists(output_path(n, "diff")));
}

TEST_F(GoldenHarness, FloatImageIsComparedAfterLinearConversion) {
  const std::string n = name("");
  write_golden(gradient(), n);
  const Image as_float = convert(gradient(), PixelFormat::kRgba32f);
  EXPECT_TRUE(matches_golden(as_float, n, {}, golden_dir_.string()));
}

TEST_F(GoldenHarness, DifferenceWithinTolerancePasses) {
  const std::string n = name("");
  write_golden(gradient(), n);
  Image actual = gradient();
  actual.row(5)[4 * 2 + 1] += 2;  // one channel off by exactly the tolerance
  EXPECT_TRUE(matches_golden(actual, n, {.tolerance = 2}, golden_dir_.string()));
}

TEST_F(GoldenHarness, OnePixelOverToleranceFailsAndWritesActualAndDiff) {
  const std::string n = name("");
  remove_outputs(n);
  write_golden(gradient(), n);
  Image actual = gradient();
  actual.row(5)[4 * 2 + 1] += 3;  // pixel (2, 5), green: 150 -> 153
  actual.row(1)[4 * 6 + 0] += 1;  // pixel (6, 1), red: within tolerance

  const ::testing::AssertionResult result =
      matches_golden(actual, n, {.tolerance = 2}, golden_dir_.string());
  EXPECT_FALSE(result);
  const std::string message = message_of(result);
  EXPECT_TRUE(contains(message, "1 of 64 pixels (1.5625%)")) << message;
  EXPECT_TRUE(contains(message, "more than 2/255")) << message;
  EXPECT_TRUE(contains(message, "3/255 at (2, 5) channel G (actual 153, golden 150)")) << message;
  EXPECT_TRUE(contains(message, output_path(n, "actual").string())) << message;
  EXPECT_TRUE(contains(message, output_path(n, "diff").string())) << message;

  ASSERT_TRUE(fs::exists(output_path(n, "actual")));
  ASSERT_TRUE(fs::exists(output_path(n, "diff")));
  const Image written = read_png(output_path(n, "actual").string());
  EXPECT_EQ(written.pixel(2, 5), actual.pixel(2, 5));
  const Image diff = read_png(output_path(n, "diff").string());
  // Over tolerance: pure red. Within tolerance: |difference| * 8 in each channel.
  EXPECT_EQ(diff.pixel(2, 5), (Vec4{1, 0, 0, 1}));
  EXPECT_EQ(diff.row(1)[4 * 6 + 0], 8);
  EXPECT_EQ(diff.row(1)[4 * 6 + 1], 0);
  EXPECT_EQ(diff.pixel(0, 0), (Vec4{0, 0, 0, 1}));

  // Once the image matches again, the stale outputs are removed.
  EXPECT_TRUE(matches_golden(gradient(), n, {}, golden_dir_.string()));
  EXPECT_FALSE(fs::exists(output_path(n, "actual")));
  EXPECT_FALSE(fs::exists(output_path(n, "diff")));
}

TEST_F(GoldenHarness, FractionOverToleranceIsAllowedWhenAsked) {
  const std::string n = name("");
  write_golden(gradient(), n);
  Image actual = gradient();
  actual.row(0)[0] += 50;
  actual.row(7)[4 * 7 + 2] += 50;  // 2 of 64 pixels over tolerance
  EXPECT_TRUE(matches_golden(actual, n, {.max_fraction_over = 2.0 / 64.0}, golden_dir_.string()));
  EXPECT_FALSE(matches_golden(actual, n, {.max_fraction_over = 1.0 / 64.0}, golden_dir_.string()));
  EXPECT_FALSE(matches_golden(actual, n, {}, golden_dir_.string()));
}

TEST_F(GoldenHarness, MissingGoldenFails) {
  const std::string n = name("");
  remove_outputs(n);
  const ::testing::AssertionResult result = matches_golden(gradient(), n, {}, golden_dir_.string());
  EXPECT_FALSE(result);
  const std::string message = message_of(result);
  EXPECT_TRUE(contains(message, "does not exist")) << message;
  EXPECT_TRUE(contains(message, "SOFTLIGHT_UPDATE_GOLDEN=1")) << message;
  EXPECT_TRUE(contains(message, golden_path(n).string())) << message;
  EXPECT_FALSE(fs::exists(golden_path(n)));
  EXPECT_TRUE(fs::exists(output_path(n, "actual")));
}

TEST_F(GoldenHarness, SizeMismatchFails) {
  const std::string n = name("");
  write_golden(gradient(), n);
  const Image smaller(8, 7, PixelFormat::kRgba8);
  const ::testing::AssertionResult result = matches_golden(smaller, n, {}, golden_dir_.string());
  EXPECT_FALSE(result);
  EXPECT_TRUE(contains(message_of(result), "size mismatch: actual is 8x7, golden is 8x8"))
      << message_of(result);
}

TEST_F(GoldenHarness, CorruptGoldenFails) {
  const std::string n = name("");
  fs::create_directories(golden_path(n).parent_path());
  { std::ofstream(golden_path(n)) << "not a png"; }
  const ::testing::AssertionResult result = matches_golden(gradient(), n, {}, golden_dir_.string());
  EXPECT_FALSE(result);
  EXPECT_TRUE(contains(message_of(result), "not a PNG file")) << message_of(result);
}

TEST_F(GoldenHarness, UpdateWritesGoldenAndStillFails) {
  const std::string n = name("");
  ::setenv(kUpdateVariable, "1", 1);
  const ::testing::AssertionResult created = matches_golden(gradient(), n, {}, golden_dir_.string());
  EXPECT_FALSE(created);
  EXPECT_TRUE(contains(message_of(created), "golden updated; re-run")) << message_of(created);
  ASSERT_TRUE(fs::exists(golden_path(n)));

  // An existing, different golden is overwritten, and the result is still a failure.
  Image changed = gradient();
  changed.row(3)[0] = 7;
  EXPECT_FALSE(matches_golden(changed, n, {}, golden_dir_.string()));

  ::unsetenv(kUpdateVariable);
  EXPECT_TRUE(matches_golden(changed, n, {}, golden_dir_.string()));
  EXPECT_FALSE(matches_golden(gradient(), n, {}, golden_dir_.string()));
}

TEST_F(GoldenHarness, UpdateOnlyWhenVariableIsOne) {
  const std::string n = name("");
  ::setenv(kUpdateVariable, "0", 1);
  EXPECT_FALSE(matches_golden(gradient(), n, {}, golden_dir_.string()));
  EXPECT_FALSE(fs::exists(golden_path(n)));
}

TEST_F(GoldenHarness, DefaultGoldenDirIsTheSourceTree) {
  // A name no committed golden has: fails as missing, and the message names the source
  // tree's tests/golden folder.
  const std::string n = name("_never_committed");
  remove_outputs(n);
  const ::testing::AssertionResult result = matches_golden(gradient(), n);
  EXPECT_FALSE(result);
  const fs::path expected = fs::path(SOFTLIGHT_SOURCE_DIR) / "tests" / "golden" / (n + ".png");
  EXPECT_TRUE(contains(message_of(result), expected.string())) << message_of(result);
  remove_outputs(n);
}

}  // namespace
}  // namespace softlight::test
