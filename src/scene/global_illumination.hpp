// The lights render() hands the lighting equation: the scene's own, with area lights
// expanded into their samples, and the virtual point lights of global illumination.
#pragma once

#include <span>
#include <vector>

#include "softlight/scene.hpp"

namespace softlight {

// The VPLs of scene.global_illumination (none when it is disabled), in world space:
// first those on emissive surfaces, then, with bounce, those on diffuse surfaces lit by
// `direct_lights` (the scene's lights with area lights already expanded). Throws
// InputError for settings outside their ranges.
std::vector<SpotLight> virtual_point_lights(const Scene& scene, std::span<const Light> direct_lights);

// expand_area_lights(scene.lights) followed by virtual_point_lights(). Throws LimitError,
// before expanding anything, when that would give more than kMaxRenderLights lights.
std::vector<Light> lights_to_render(const Scene& scene);

}  // namespace softlight
