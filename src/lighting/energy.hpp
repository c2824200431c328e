// Energy-conserving specular: the normalisation that keeps a highlight's reflected
// energy constant as the shininess changes (RenderOptions::energy_conserving).
#pragma once

#include "softlight/material.hpp"
#include "softlight/shading.hpp"

namespace softlight {

// The factor the specular term is multiplied by, a = shininess:
//   Blinn-Phong (N.H)^a: (a + 8) / (8 pi)
//   Phong       (R.V)^a: (a + 2) / (2 pi)
// (a + 2) / (2 pi) makes the lobe cos^a around the mirror direction integrate to 1
// over the hemisphere with the cosine of the angle to it; the half-vector lobe is
// about four times wider, and (a + 8) / (8 pi) is the usual approximation of its
// normalisation (Akenine-Moller et al., Real-Time Rendering, 3rd ed., 7.6).
float specular_normalization(float shininess, Reflection reflection);

// The material with its specular colour scaled by specular_normalization(): constant
// per material, so render() applies it once per draw instead of in the kernel.
Material energy_conserving(Material material, Reflection reflection);

}  // namespace softlight
