// Global illumination approximated by virtual point lights (VPLs): settings of a Scene.
// docs/area-lights-gi.md describes what is computed, its limits and its cost.
#pragma once

#include <cstdint>

namespace softlight {

// Most VPLs of each kind (emission, bounce); more is an InputError.
constexpr int kMaxVplCount = 4096;

// When enabled, render() adds VPLs to the scene's lights:
// - `vpl_count` on emissive surfaces (objects whose material has non-zero emission),
//   placed by triangle area, so emission lights the rest of the scene;
// - with `bounce`, `vpl_count` more on diffuse surfaces, placed by area, each carrying
//   the direct diffuse light the scene's own lights leave there (one bounce, with no
//   visibility test).
// Each VPL is a cosine spot (cutoff 90, exponent 1) along the surface normal with
// attenuation 1 / (clamp^2 + d^2): inverse square far away, at most 1 / clamp^2 at
// distances below `clamp`, which keeps the bright spots near a VPL bounded.
struct GlobalIllumination {
  bool enabled = false;
  int vpl_count = 256;  // per kind, 1..kMaxVplCount
  float clamp = 0.25f;  // scene units, > 0
  bool bounce = false;
  std::uint32_t seed = 1;  // the same seed places the same VPLs
};

}  // namespace softlight
