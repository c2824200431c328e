// Clamping of colour-like values (GL colours, depth ranges, texture parameters) to
// [0, 1], the range GL 2.1 clamps them to where a call specifies them.
#pragma once

namespace softlight {

// v clamped to [0, 1]; NaN gives 0 (every comparison with NaN is false), so a NaN a
// program passes never reaches state that must be a number in the range.
template <class T>
constexpr T clamp01(T v) {
  return v > T(0) ? (v < T(1) ? v : T(1)) : T(0);
}

}  // namespace softlight
