// Light sources of the Phong lighting model.
//
// Positions and directions are in world space when lights are part of a Scene;
// the renderer moves them to eye space. Colours are linear RGB. The per-light
// ambient term is added (attenuated and spot-weighted) as in OpenGL.
#pragma once

#include <cstdint>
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

// Shadow mapping for one light (docs/shadows.md). Directional lights use one
// orthographic map fitted to the scene's bounding sphere, spot lights one perspective
// map over their cone, point lights a cube of six maps. Shadowed points keep the
// light's ambient term; its diffuse and specular terms are scaled by the fraction of
// the filter's taps that see the light.
struct Shadow {
  bool enabled = false;
  int resolution = 1024;  // map side in texels (each cube face for point lights), 16..8192
  // Depth bias: a constant in scene units along the light's view, plus a slope-scaled
  // part (glPolygonOffset's factor, applied when the map is rendered), plus an offset of
  // the receiving point along its normal, in map texels. 0 for `bias` picks one texel.
  float bias = 0.0f;
  float slope_bias = 2.0f;
  float normal_offset = 1.0f;
  int pcf = 3;  // percentage-closer filter side: 1, 3, 5 or 7 bilinear taps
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
  Shadow shadow;
};

struct PointLight {
  Vec3 position{0, 0, 0};
  LightColors color;
  Attenuation attenuation;
  Shadow shadow;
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
  Shadow shadow;
};

enum class AreaShape {
  kRectangle,  // centre + s * half_u + t * half_v for s, t in [-1, 1]
  kDisc,       // the disc of `radius` around the centre, perpendicular to `normal`
};

// Most samples along one side of an area light; more is an InputError.
constexpr int kMaxAreaLightSamplesPerSide = 64;

// A flat, one-sided Lambertian emitter: a rectangle or a disc. It is rendered as
// samples_u x samples_v spot lights spread over its surface by stratified jitter (one
// jittered position in each cell of a samples_u x samples_v grid), each a cosine spot
// (cutoff 90 degrees, exponent 1) along the emitting normal carrying 1 / (samples_u
// samples_v) of `color`. So `color` means what a point light's colours mean: the
// light's intensity, here along the normal, and its sum over samples is that of one
// point light of `color` facing the same way. (The emitted power is pi times it; a
// point light of the same colours radiates 4 pi times them.) Positions depend only on
// the shape and `seed`, never on threads or the rest of the scene.
struct AreaLight {
  AreaShape shape = AreaShape::kRectangle;
  Vec3 center{0, 0, 0};
  // Rectangle: half of each edge, from the centre to the middle of an edge; they need
  // not be perpendicular (a parallelogram) but must not be parallel. The light leaves
  // the side normalize(cross(half_u, half_v)): the defaults make a 1 x 1 square in a
  // y = const plane that shines down (-y).
  Vec3 half_u{0.5f, 0, 0};
  Vec3 half_v{0, 0, 0.5f};
  // Disc: the emitting side's normal (any non-zero length) and the radius (> 0).
  Vec3 normal{0, -1, 0};
  float radius = 0.5f;
  LightColors color;
  Attenuation attenuation;
  Shadow shadow;
  int samples_u = 8;  // 1..kMaxAreaLightSamplesPerSide
  int samples_v = 8;  // 1..kMaxAreaLightSamplesPerSide
  std::uint32_t seed = 1;

  static AreaLight rectangle(Vec3 center, Vec3 half_u, Vec3 half_v) {
    AreaLight l;
    l.center = center;
    l.half_u = half_u;
    l.half_v = half_v;
    return l;
  }
  static AreaLight disc(Vec3 center, Vec3 normal, float radius) {
    AreaLight l;
    l.shape = AreaShape::kDisc;
    l.center = center;
    l.normal = normal;
    l.radius = radius;
    return l;
  }
};

using Light = std::variant<DirectionalLight, PointLight, SpotLight, AreaLight>;

}  // namespace softlight
