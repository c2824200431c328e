// Every demo scene rendered by the softlight command under each instruction set this CPU
// runs (SOFTLIGHT_ISA=generic, avx2, avx512) and compared; and SOFTLIGHT_ISA naming no
// set, or one the CPU lacks, refused. docs/performance.md says what agreement to expect
// and why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/cpu.hpp"
#include "robustness/child.hpp"
#include "tools/demo.hpp"
#include "softlight/png.hpp"

namespace {

namespace fs = std::filesystem;
using softlight::Isa;
using softlight::test::ChildLimits;
using softlight::test::ChildResult;
using softlight::test::kTimeScale;
using softlight::test::run_child;

fs::path scratch(const std::string& name) {
  fs::path d = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "robustness" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

class IsaAgreement : public ::testing::TestWithParam<std::string> {};

// How far apart two renders of the same demo are: bytes that differ, and by how much at
// the most (in 8-bit levels).
struct Difference {
  std::size_t bytes = 0;
  int largest = 0;
};

Difference difference(const softlight::Image& a, const softlight::Image& b) {
  Difference d;
  const std::size_t bytes = a.row_bytes() * static_cast<std::size_t>(a.height());
  for (std::size_t i = 0; i < bytes; ++i) {
    const int delta = std::abs(int(a.data()[i]) - int(b.data()[i]));
    d.bytes += delta != 0;
    d.largest = std::max(d.largest, delta);
  }
  return d;
}

// The demo's own shading, then flat, Gouraud and Phong for every object. The AVX2 and
// AVX-512 kernels compute the same operations (with fused multiply-adds) and must give
// the same bytes; the portable kernels round each product separately, so a pixel may
// differ from theirs by one 8-bit level (measured: at most a few hundred bytes of a demo).
TEST_P(IsaAgreement, FusedSetsGiveTheSameBytesAndThePortableSetIsOneLevelAway) {
  const std::string demo = GetParam();
  const fs::path dir = scratch("isa/" + demo);
  ChildLimits limits;
  limits.timeout_seconds = 120 * kTimeScale;
  auto render = [&](Isa isa, const std::string& shading) {
    const fs::path out = dir / (std::string(softlight::isa_name(isa)) + shading + ".png");
    std::vector<std::string> args{SOFTLIGHT_CLI, "demo", demo, "-o", out.string(), "--quiet"};
    if (!shading.empty()) args.insert(args.end(), {"--shading", shading});
    const ChildResult r =
        run_child(args, {"SOFTLIGHT_ISA=" + std::string(softlight::isa_name(isa))}, limits);
    EXPECT_EQ(r.status, 0) << r.output;
    softlight::Image image = softlight::read_png(out.string());
    fs::remove(out);
    return image;
  };
  for (const std::string shading : {"", "flat", "gouraud", "phong"}) {
    const std::string what = demo + " --shading '" + shading + "'";
    const softlight::Image portable = render(Isa::kGeneric, shading);
    softlight::Image fused;
    for (Isa isa : {Isa::kAvx2, Isa::kAvx512}) {
      if (!softlight::cpu_supports(isa)) continue;
      const softlight::Image image = render(isa, shading);
      ASSERT_EQ(image.width(), portable.width());
      ASSERT_EQ(image.height(), portable.height());
      ASSERT_EQ(image.format(), portable.format());
      const Difference d = difference(image, portable);
      EXPECT_LE(d.largest, 1) << what << " under " << softlight::isa_name(isa) << ": " << d.bytes
                              << " bytes differ from the portable set's, by up to " << d.largest;
      if (fused.empty()) {
        fused = image;
        continue;
      }
      const Difference f = difference(image, fused);
      EXPECT_EQ(f.bytes, 0u) << what << ": " << f.bytes << " bytes differ between avx2 and avx512, by up to "
                             << f.largest;
    }
  }
}

// Test names are the demos' with '_' for what GoogleTest does not take.
INSTANTIATE_TEST_SUITE_P(Demos, IsaAgreement, ::testing::ValuesIn(softlight::demo_names()), [](const auto& info) {
  std::string name = info.param;
  std::replace_if(name.begin(), name.end(), [](unsigned char c) { return !std::isalnum(c); }, '_');
  return name;
});

TEST(IsaSwitch, ANameThatIsNoSetIsRefused) {
  const fs::path out = scratch("isa-refused") / "out.png";
  const ChildResult r =
      run_child({SOFTLIGHT_CLI, "demo", "-o", out.string(), "--quiet"}, {"SOFTLIGHT_ISA=sse9"});
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("SOFTLIGHT_ISA"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(IsaSwitch, ASetTheCpuLacksIsRefused) {
  for (Isa isa : {Isa::kAvx2, Isa::kAvx512}) {
    if (softlight::cpu_supports(isa)) continue;
    const fs::path out = scratch("isa-lacking") / "out.png";
    const ChildResult r = run_child({SOFTLIGHT_CLI, "demo", "-o", out.string(), "--quiet"},
                                    {"SOFTLIGHT_ISA=" + std::string(softlight::isa_name(isa))});
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("does not support"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
