// Settings of supersampling: where the samples lie in a pixel and how they are resolved
// (docs/ssao-and-antialiasing.md).
#pragma once

namespace softlight {

// Supersampling (anti-aliasing): where in each pixel the samples lie.
enum class SamplePattern {
  kOrderedGrid,  // a regular grid: 2x2, 4x2, 4x4
  kRotatedGrid,  // a grid rotated so no two samples share a row or column (n-rooks)
};

// How samples are weighed into output pixels.
enum class ResolveFilter {
  kBox,   // each pixel averages its own samples
  kTent,  // samples within one pixel of the pixel centre, weighed (1 - |dx|)(1 - |dy|)
};

}  // namespace softlight
