// fast_pow(x, a) against the exact x^a (std::pow in double on the same float inputs)
// over the domain lighting.hpp declares: x in [0, 1], a in [0, 128].
//
// Two requirements, checked separately:
// - the product's: a specular or spot weight (at most 1) must differ from x^a by less
//   than one 8-bit level, 1/255;
// - the header's claim: relative error below 3e-6 wherever x^a > 1e-6 (smaller values
//   are below any output precision and their relative error is meaningless).
// The measured figures are printed and recorded as test properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "lighting/lighting.hpp"

namespace softlight {
namespace {

constexpr float kExponents[] = {0, 0.5f, 1, 2, 3.7f, 5, 10, 16, 32, 50, 64, 100, 127, 128};

struct ErrorStats {
  double max_abs = 0, max_rel = 0;
  float abs_x = 0, abs_a = 0, rel_x = 0, rel_a = 0;
  long samples = 0;

  void add(float x, float a) {
    const double want = std::pow(static_cast<double>(x), static_cast<double>(a));
    const double got = fast_pow(x, a);
    const double abs_error = std::fabs(got - want);
    ++samples;
    if (!(abs_error <= max_abs)) {  // also records a NaN result
      max_abs = abs_error;
      abs_x = x;
      abs_a = a;
    }
    if (want > 1e-6) {
      const double rel_error = abs_error / want;
      if (!(rel_error <= max_rel)) {
        max_rel = rel_error;
        rel_x = x;
        rel_a = a;
      }
    }
  }
};

// x = i / 20000 for i = 0..20000, plus normal values near 0 and values just below 1.
std::vector<float> dense_bases() {
  std::vector<float> xs;
  for (int i = 0; i <= 20000; ++i) xs.push_back(static_cast<float>(i) / 20000.0f);
  for (float x : {FLT_MIN, 2 * FLT_MIN, 1e-37f, 1e-30f, 1e-20f, 1e-10f, 1e-6f, 1e-5f, 1e-4f,
                  1e-3f, 0.70710677f, 0.70710683f, 0.5f, 0.25f})
    xs.push_back(x);
  float x = 1.0f;
  for (int k = 0; k < 2000; ++k) {  // the 2000 floats just below 1
    x = std::nextafter(x, 0.0f);
    xs.push_back(x);
  }
  for (float d : {1e-6f, 1e-5f, 1e-4f, 1e-3f, 1e-2f}) xs.push_back(1.0f - d);
  return xs;
}

ErrorStats measure_domain() {
  ErrorStats stats;
  for (float x : dense_bases())
    for (float a : kExponents) stats.add(x, a);
  // Dense in a for a few bases: a = 128 j / 20000.
  for (float x : {0.01f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 0.99f, 0.999f, 0.9999f, 0.99999994f})
    for (int j = 0; j <= 20000; ++j) stats.add(x, 128.0f * static_cast<float>(j) / 20000.0f);
  return stats;
}

const ErrorStats& domain_stats() {
  static const ErrorStats stats = measure_domain();
  return stats;
}

TEST(FastPow, AbsoluteErrorIsBelowOne8BitLevel) {
  const ErrorStats& s = domain_stats();
  std::printf("[ measured ] %ld samples; max |fast_pow - pow| = %.3g at x = %.9g, a = %g\n",
              s.samples, s.max_abs, s.abs_x, s.abs_a);
  RecordProperty("max_abs_error", std::to_string(s.max_abs));
  EXPECT_LT(s.max_abs, 1.0 / 255) << "at x = " << s.abs_x << ", a = " << s.abs_a;
}

TEST(FastPow, RelativeErrorIsBelowTheHeaderClaim) {
  const ErrorStats& s = domain_stats();
  std::printf("[ measured ] max relative error (pow > 1e-6) = %.3g at x = %.9g, a = %g\n",
              s.max_rel, s.rel_x, s.rel_a);
  RecordProperty("max_rel_error", std::to_string(s.max_rel));
  // lighting.hpp: "Its relative error is below 3e-6 wherever x^a > 1e-6".
  EXPECT_LT(s.max_rel, 3e-6) << "at x = " << s.rel_x << ", a = " << s.rel_a
                             << ": fast_pow = " << fast_pow(s.rel_x, s.rel_a)
                             << ", pow = " << std::pow(double(s.rel_x), double(s.rel_a));
}

TEST(FastPow, ZeroToTheZeroIsOne) {
  // std::pow(0, 0) = 1, and shininess 0 relies on it (max(X, 0)^0 = 1 on the lit side).
  const float r = fast_pow(0.0f, 0.0f);
  std::printf("[ measured ] fast_pow(0, 0) = %.9g\n", r);
  EXPECT_NEAR(r, 1.0f, 1e-6f);
}

TEST(FastPow, ZeroToAPositivePowerIsExactlyZero) {
  for (float a : kExponents) {
    if (a == 0) continue;
    EXPECT_EQ(fast_pow(0.0f, a), 0.0f) << "a = " << a;
  }
  // The smallest exponents of a dense sweep as well: 0^a = 0 for every a > 0.
  for (float a : {1e-3f, 6.4e-3f, 1e-2f, 0.1f}) EXPECT_EQ(fast_pow(0.0f, a), 0.0f) << "a = " << a;
}

TEST(FastPow, OneToAnyPowerIsOne) {
  float worst = 0;
  for (float a : kExponents) {
    EXPECT_NEAR(fast_pow(1.0f, a), 1.0f, 1e-6f) << "a = " << a;
    worst = std::max(worst, std::fabs(fast_pow(1.0f, a) - 1.0f));
  }
  std::printf("[ measured ] max |fast_pow(1, a) - 1| = %.3g\n", worst);
}

TEST(FastPow, ResultsAreFiniteAndInRange) {
  // x^a for x, a in the domain lies in [0, 1]; no NaN or overshoot past 1 by more than
  // rounding.
  for (float x : dense_bases())
    for (float a : kExponents) {
      const float r = fast_pow(x, a);
      ASSERT_TRUE(std::isfinite(r)) << "x = " << x << ", a = " << a;
      ASSERT_GE(r, 0.0f) << "x = " << x << ", a = " << a;
      ASSERT_LE(r, 1.0f + 1e-6f) << "x = " << x << ", a = " << a;
    }
}

TEST(FastPow, SubnormalBaseWithSmallExponent) {
  // Subnormal x lies in the declared domain [0, 1]. x^a there is tiny unless a is small:
  // for x = 1e-40 and a = 0.01, x^a = 10^(-0.4) = 0.398; for a = 0.05, 10^(-2) = 0.01;
  // both exceed 1/255 = 0.0039, so returning 0 for them breaks the 8-bit requirement.
  ErrorStats s;
  for (float x : {std::numeric_limits<float>::denorm_min(), 1e-45f, 1e-42f, 1e-40f, 1e-39f,
                  std::nextafter(FLT_MIN, 0.0f)})
    for (float a : {0.0f, 0.001f, 0.01f, 0.05f, 0.1f, 0.5f, 1.0f, 16.0f}) s.add(x, a);
  std::printf("[ measured ] subnormal x: max |fast_pow - pow| = %.3g at x = %.9g, a = %g"
              " (fast_pow = %g, pow = %g)\n",
              s.max_abs, s.abs_x, s.abs_a, fast_pow(s.abs_x, s.abs_a),
              std::pow(double(s.abs_x), double(s.abs_a)));
  EXPECT_LT(s.max_abs, 1.0 / 255) << "at x = " << s.abs_x << ", a = " << s.abs_a;
}

}  // namespace
}  // namespace softlight
