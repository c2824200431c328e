// Shadow maps for render(): one depth render of the scene per map, from each light
// that casts shadows (docs/shadows.md).
#pragma once

#include <memory>
#include <vector>

#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "softlight/light.hpp"

namespace softlight {

// Limits: a map's side, and the depth memory of all maps of one render.
constexpr int kMinShadowResolution = 16;
constexpr int kMaxShadowResolution = 8192;

// Throws InputError for settings outside their ranges (resolution 16..8192, pcf 1, 3,
// 5 or 7, finite non-negative biases).
void validate_shadow(const Shadow& shadow);

// The shadows of `lights` (world space; area lights already expanded), one entry per
// light, null for lights without shadows. `frame` holds the camera's draws (their
// eye_from_model is camera eye space), `world_from_eye` undoes the camera, and
// (centre, radius) bounds the scene in world space. Renders with `pipeline`.
LightShadows render_shadow_maps(const std::vector<Light>& lights, const Frame& frame,
                                const Mat4& eye_from_world, Vec3 centre, float radius, Pipeline& pipeline);

}  // namespace softlight
