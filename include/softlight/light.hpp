// Light sources of the Phong lighting model.
//
// Positions and directions are in world space when lights are part of a Scene;
// the renderer moves them to eye space. Colours are linear RGB. The per-light
// ambient term is added (attenuated and spot-weighted) as in OpenGL.
#pragma once

#include <variant>

#include "softlight/math.hpp"

namespace softlight {

// Distance attenuation att = 1 / (constant + linear * d + quadratic * d^2), with d the
// distance from the surface to the light in scene units. Applies to point and spot
// lights; directional lights are never attenuated.
struct Attenuation {
  float constant = 1.0f;   // k0 >= 0
  float linear = 0.0f;     // k1 >= 0
  float quadratic = 0.0f;  // k2 >= 0

  static constexpr Attenuation none() { return {1, 0, 0}; }
  // 1 / (1 + d / range): falls to one half at `range`.
  static constexpr Attenuation linear_falloff(float range) { return {1, 1 / range, 0}; }
  // 1 / (1 + (d / range)^2): inverse-square far away, finite at d = 0.
  static constexpr Attenuation inverse_square(float range) { return {1, 0, 1 / (range * range)}; }
};

struct LightColors {
  Vec3 ambient{0, 0, 0};   // a_i
  Vec3 diffuse{1, 1, 1};   // d_i
  Vec3 specular{1, 1, 1};  // s_i
};

// Light from infinitely far away, travelling along `direction` (the sun overhead
// is {0, -1, 0}). The lighting code's L is -direction.
struct DirectionalLight {
  Vec3 direction{0, 0, -1};
  LightColors color;
};

struct PointLight {
  Vec3 position{0, 0, 0};
  LightColors color;
  Attenuation attenuation;
};

// A point light restricted to a cone around `direction`. Inside the cone the light is
// weighted by max(-L . S, 0)^exponent (S the unit spot direction); outside it is 0.
struct SpotLight {
  Vec3 position{0, 0, 0};
  Vec3 direction{0, 0, -1};
  float cutoff_degrees = 45.0f;  // half-angle of the cone, 0..90, or 180 for no cone
  float exponent = 0.0f;         // 0..128
  LightColors color;
  Attenuation attenuation;
};

using Light = std::variant<DirectionalLight, PointLight, SpotLight>;

}  // namespace softlight
