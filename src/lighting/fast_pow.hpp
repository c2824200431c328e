// Branch-free x^a for the specular exponent, written so that loops over it vectorize.
// The functions are static and always inlined: each instruction-set variant of the
// kernel must get its own vectorized copy, never a shared out-of-line one.
#pragma once

#include <bit>
#include <cstdint>

namespace softlight::detail {

// log2(x) for x > 0 (subnormals included, by scaling them up by 2^64 first);
// returns -1e30 for x <= 0, so that a * log2(x) is -0 for a = 0 (x^0 = 1) and hugely
// negative for a > 0 (0^a = 0).
[[gnu::always_inline]] static inline float fast_log2(float x) {
  const bool subnormal = x < 1.17549435e-38f;
  const float xs = subnormal ? x * 18446744073709551616.0f : x;
  std::int32_t bits = std::bit_cast<std::int32_t>(xs);
  std::int32_t e = ((bits >> 23) & 0xFF) - 127;
  float m = std::bit_cast<float>((bits & 0x007FFFFF) | 0x3F800000);  // [1, 2)
  // Centre the mantissa on 1: m in [sqrt(1/2), sqrt(2)), so |t| <= 0.1716 below.
  bool high = m > 1.41421356f;
  m = high ? m * 0.5f : m;
  float ef = static_cast<float>((high ? e + 1 : e) - (subnormal ? 64 : 0));
  // log(m) = 2 atanh(t), t = (m - 1) / (m + 1) = 2 (t + t^3/3 + t^5/5 + ...); the first
  // omitted term, 2 t^11 / 11, is below 1e-9.
  float t = (m - 1.0f) / (m + 1.0f);
  float t2 = t * t;
  float series = t * (1.0f + t2 * (1.0f / 3 + t2 * (1.0f / 5 + t2 * (1.0f / 7 + t2 * (1.0f / 9)))));
  float result = ef + series * 2.88539008f;  // 2 / ln 2
  return x > 0.0f ? result : -1e30f;
}

// 2^y; 0 for y < -126, and y is expected <= 1 (the specular base never exceeds 1
// by more than rounding).
[[gnu::always_inline]] static inline float fast_exp2(float y) {
  float yc = y < -126.0f ? -126.0f : (y > 1.0f ? 1.0f : y);
  // n = round(yc), taken from a positive number so that truncation is floor.
  std::int32_t n = static_cast<std::int32_t>(yc + 128.5f) - 128;  // [-126, 1]
  float g = yc - static_cast<float>(n);                          // [-0.5, 0.5], exact
  // 2^g = e^(g ln 2), Taylor to degree 6: the first omitted term is below 1.2e-7,
  // and g = 0 gives exactly 1 (so x^0 and 1^a are exactly 1).
  float u = g * 0.69314718f;
  float p = 1.0f + u * (1.0f + u * (0.5f + u * (1.0f / 6 + u * (1.0f / 24 + u * (1.0f / 120 + u * (1.0f / 720))))));
  float scale = std::bit_cast<float>((n + 127) << 23);  // 2^n, n >= -126
  return y < -126.0f ? 0.0f : p * scale;
}

[[gnu::always_inline]] static inline float fast_pow(float x, float a) { return fast_exp2(a * fast_log2(x)); }

}  // namespace softlight::detail
