// Area lights as sets of spot lights (see AreaLight in softlight/light.hpp), and the
// counter-based random numbers that make the samples (and the renderer's virtual point
// lights) deterministic.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "softlight/light.hpp"

namespace softlight {

// Checks an area light's shape, samples and colours; throws InputError naming the
// problem (sample counts outside 1..kMaxAreaLightSamplesPerSide, a degenerate shape,
// non-finite values).
void validate_area_light(const AreaLight& light);

// The emitting side's unit normal.
Vec3 area_light_normal(const AreaLight& light);

// The light's area in scene units squared.
float area_light_area(const AreaLight& light);

// samples_u x samples_v spot lights, row by row (v outer, u inner): one at a jittered
// position in each cell of the grid over the rectangle's (s, t) in [-1, 1]^2, or, for a
// disc, over the unit square mapped to the disc by the concentric (Shirley-Chiu) map,
// which keeps equal areas equal so the cells stay equal strata of the disc. Each is a
// cosine spot (cutoff 90, exponent 1) along the normal with 1 / (samples_u samples_v)
// of the colours and the light's attenuation. Validates the light first.
std::vector<SpotLight> sample_area_light(const AreaLight& light);

// The scene's lights with every AreaLight replaced by its samples, in order.
std::vector<Light> expand_area_lights(std::span<const Light> lights);

// A uniform number in [0, 1) that depends only on (seed, stream, index): a splitmix64
// hash of the three, its top 24 bits scaled. The same arguments give the same number
// on every machine and in any order of calls.
float hash_uniform(std::uint32_t seed, std::uint32_t stream, std::uint32_t index);

}  // namespace softlight
