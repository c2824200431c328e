#include "lighting/area_light.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "softlight/error.hpp"

namespace softlight {

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool valid_colour(Vec3 c) { return finite(c) && c.x >= 0 && c.y >= 0 && c.z >= 0; }

// The unit square's (a, b) in [0, 1)^2 onto the unit disc, area-preserving: concentric
// squares go to concentric circles (Shirley and Chiu, "A low distortion map between
// disk and square", 1997).
Vec2 square_to_disc(float a, float b) {
  const float x = 2 * a - 1, y = 2 * b - 1;
  if (x == 0 && y == 0) return {0, 0};
  constexpr float kQuarterPi = std::numbers::pi_v<float> / 4;
  float r, phi;
  if (std::abs(x) > std::abs(y)) {
    r = x;
    phi = kQuarterPi * (y / x);
  } else {
    r = y;
    phi = 2 * kQuarterPi - kQuarterPi * (x / y);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

// Two unit vectors perpendicular to unit `n` and to each other.
void basis(Vec3 n, Vec3& a, Vec3& b) {
  const Vec3 helper = std::abs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  a = normalize(cross(helper, n));
  b = cross(n, a);
}

}  // namespace

float hash_uniform(std::uint32_t seed, std::uint32_t stream, std::uint32_t index) {
  std::uint64_t z = (std::uint64_t{seed} << 32 | stream) * 0x9E3779B97F4A7C15ull ^ index;
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<float>(z >> 40) * 0x1p-24f;
}

void validate_area_light(const AreaLight& l) {
  const std::string limit = std::to_string(kMaxAreaLightSamplesPerSide);
  if (l.samples_u < 1 || l.samples_u > kMaxAreaLightSamplesPerSide || l.samples_v < 1 ||
      l.samples_v > kMaxAreaLightSamplesPerSide)
    throw InputError("area light samples " + std::to_string(l.samples_u) + "x" + std::to_string(l.samples_v) +
                     " are outside 1.." + limit + " per side");
  if (!finite(l.center)) throw InputError("area light centre must be finite");
  if (!valid_colour(l.color.ambient) || !valid_colour(l.color.diffuse) || !valid_colour(l.color.specular))
    throw InputError("area light colours must be finite and >= 0");
  const Attenuation& a = l.attenuation;
  if (!(a.constant >= 0 && a.linear >= 0 && a.quadratic >= 0) || !(a.constant + a.linear + a.quadratic > 0) ||
      !std::isfinite(a.constant + a.linear + a.quadratic))
    throw InputError("area light attenuation must be finite, >= 0 and not all zero");
  if (l.shape == AreaShape::kRectangle) {
    if (!finite(l.half_u) || !finite(l.half_v)) throw InputError("area light edges must be finite");
    const Vec3 n = cross(l.half_u, l.half_v);
    // Relative to the edge lengths, so only (nearly) parallel or zero edges fail.
    const float scale = length(l.half_u) * length(l.half_v);
    if (!(scale > 0) || !(length(n) > 1e-6f * scale) || !std::isfinite(length(n)))
      throw InputError("area light edges half_u and half_v must be non-zero and not parallel");
  } else {
    if (!finite(l.normal) || normalize(l.normal) == Vec3{0, 0, 0})
      throw InputError("area light normal must be finite and non-zero");
    if (!(l.radius > 0) || !std::isfinite(l.radius)) throw InputError("area light radius must be positive");
  }
}

Vec3 area_light_normal(const AreaLight& l) {
  return normalize(l.shape == AreaShape::kRectangle ? cross(l.half_u, l.half_v) : l.normal);
}

float area_light_area(const AreaLight& l) {
  if (l.shape == AreaShape::kRectangle) return 4 * length(cross(l.half_u, l.half_v));
  return std::numbers::pi_v<float> * l.radius * l.radius;
}

std::vector<SpotLight> sample_area_light(const AreaLight& l) {
  validate_area_light(l);
  const Vec3 normal = area_light_normal(l);
  Vec3 axis_u = l.half_u, axis_v = l.half_v;
  if (l.shape == AreaShape::kDisc) {
    basis(normal, axis_u, axis_v);
    axis_u *= l.radius;
    axis_v *= l.radius;
  }
  const int nu = l.samples_u, nv = l.samples_v;
  const float share = 1.0f / static_cast<float>(nu * nv);
  SpotLight spot;
  spot.direction = normal;
  spot.cutoff_degrees = 90;
  spot.exponent = 1;
  spot.color.ambient = l.color.ambient * share;
  spot.color.diffuse = l.color.diffuse * share;
  spot.color.specular = l.color.specular * share;
  spot.attenuation = l.attenuation;
  spot.shadow = l.shadow;  // each sample casts its own shadow: together, soft shadows
  std::vector<SpotLight> samples;
  samples.reserve(static_cast<std::size_t>(nu * nv));
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const auto index = static_cast<std::uint32_t>(j * nu + i);
      // (a, b) in [0, 1)^2: the cell (i, j) with a jittered position inside it.
      const float a = (static_cast<float>(i) + hash_uniform(l.seed, 0, index)) / static_cast<float>(nu);
      const float b = (static_cast<float>(j) + hash_uniform(l.seed, 1, index)) / static_cast<float>(nv);
      Vec2 st{2 * a - 1, 2 * b - 1};
      if (l.shape == AreaShape::kDisc) st = square_to_disc(a, b);
      spot.position = l.center + axis_u * st.x + axis_v * st.y;
      samples.push_back(spot);
    }
  return samples;
}

std::vector<Light> expand_area_lights(std::span<const Light> lights) {
  std::vector<Light> out;
  out.reserve(lights.size());
  for (const Light& light : lights) {
    if (const auto* area = std::get_if<AreaLight>(&light)) {
      for (const SpotLight& s : sample_area_light(*area)) out.push_back(s);
    } else {
      out.push_back(light);
    }
  }
  return out;
}

}  // namespace softlight
