// Settings of screen-space ambient occlusion (docs/ssao-and-antialiasing.md).
#pragma once

namespace softlight {

// Screen-space ambient occlusion (src/effects/ssao.hpp, docs/ssao-and-antialiasing.md):
// a pass renders normals and depth, hemisphere samples around each visible point give
// a factor in [0, 1], and the colour pass scales the ambient term by it (emission kept).
struct SsaoOptions {
  bool enabled = false;
  float radius = 0.5f;    // hemisphere radius in eye-space units, kMinSsaoRadius.. and finite
  int samples = 16;       // hemisphere samples per pixel, 1..kMaxSsaoSamples
  float strength = 1.0f;  // factor = 1 - strength * occluded fraction, clamped; 0..kMaxSsaoStrength
  bool blur = true;       // edge-preserving 5x5 blur that removes the per-pixel rotation pattern
};
constexpr int kMaxSsaoSamples = 256;
// Smallest SSAO radius, in eye-space units. The pass divides by 0.1 radius (the blur's
// plane tolerance) and compares against 0.02 radius (the occluder bias); a radius near
// the bottom of float's range rounds both to 0 and turns the factors into NaN. From
// 1e-6 on, both stay normal floats and distance / radius stays finite for any distance
// below 1e32, and a smaller radius would span only a few float steps of positions
// near 1 eye-space unit (about 6e-8 apart) anyway.
constexpr float kMinSsaoRadius = 1e-6f;
constexpr float kMaxSsaoStrength = 16.0f;

}  // namespace softlight
