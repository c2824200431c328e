// Clamping to [0, 1] (GL colours, depth ranges, texture parameters, the pixel rule)
// and the 8-bit encoding of a value in that range: the one definition of each.
//
// Both are static (internal linkage): the per-ISA kernels (cmake/isa.cmake) inline
// them, and an ordinary inline function compiled for AVX-512 in one translation unit
// and without it in another would be one symbol to the linker, which may keep the
// AVX-512 copy for everyone (src/raster/pipeline_internal.hpp).
#pragma once

#include <cstdint>

namespace softlight {

// v clamped to [0, 1]; NaN gives 0 (every comparison with NaN is false), so a NaN a
// program passes never reaches state that must be a number in the range.
template <class T>
[[gnu::always_inline]] static constexpr T clamp01(T v) {
  return v > T(0) ? (v < T(1) ? v : T(1)) : T(0);
}

// round(clamp01(v) * 255), branch-free for the vectorizer (NaN maps to 0).
[[gnu::always_inline]] static inline std::uint8_t unorm8(float v) {
  return static_cast<std::uint8_t>(static_cast<int>(clamp01(v) * 255.0f + 0.5f));
}

}  // namespace softlight
