// Shadow-map lookups: how much of a light reaches each of a packet of points. Compiled
// once (not per instruction set) and called from the vertex stage and the tile stage.
#pragma once

#include "raster/frame.hpp"
#include "raster/pipeline_internal.hpp"

namespace softlight::raster {

// For n points at eye-space positions (px, py, pz) with unit normals (nx, ny, nz),
// writes the fraction of the light that reaches each, in [0, 1]: 1 where no map
// covers the point (outside the map, behind a spot light, beyond its far plane).
void shadow_visibility(const LightShadow& shadow, int n, const float* px, const float* py, const float* pz,
                       const float* nx, const float* ny, const float* nz, float* visibility);

// Fills k.visibility for the first n points of k (positions and oriented normals) and
// returns the per-light pointers for ShadePoints::visibility, or null when `shadows`
// is empty or casts nothing.
const float* const* shadow_factors(const LightShadows& shadows, ShadeScratch& k, int n);

}  // namespace softlight::raster
