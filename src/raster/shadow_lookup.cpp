#include "raster/shadow_lookup.hpp"

#include <algorithm>
#include <cmath>

namespace softlight::raster {

namespace {

// Light-space distance of window depth d for the map's projection.
float linear_depth(const ShadowMap& m, float d) {
  const float n = m.near_plane, f = m.far_plane;
  if (!m.perspective) return n + d * (f - n);
  // d = (f (z - n)) / (z (f - n))  =>  z = n f / (f - d (f - n)).
  return n * f / (f - d * (f - n));
}

// Fraction of the taps around texel position (u, v) (in texels, centres at +0.5) whose
// stored surface is not nearer than `z` (a light-space distance), each tap a bilinear
// blend of the four texels around it.
float filtered_compare(const ShadowMap& m, float u, float v, float z, int pcf) {
  const int size = m.size;
  const float* depth = m.depth.data();
  auto lit = [&](int x, int y) {
    x = std::clamp(x, 0, size - 1);
    y = std::clamp(y, 0, size - 1);
    const float d = depth[static_cast<std::size_t>(y) * size + x];
    return d >= 1.0f || linear_depth(m, d) >= z ? 1.0f : 0.0f;
  };
  const int r = pcf / 2;
  const float x = u - 0.5f, y = v - 0.5f;
  const float fx = std::floor(x), fy = std::floor(y);
  const float ax = x - fx, ay = y - fy;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  float sum = 0.0f;
  for (int j = -r; j <= r; ++j)
    for (int i = -r; i <= r; ++i) {
      const int x0 = ix + i, y0 = iy + j;
      const float top = lit(x0, y0) * (1.0f - ax) + lit(x0 + 1, y0) * ax;
      const float bottom = lit(x0, y0 + 1) * (1.0f - ax) + lit(x0 + 1, y0 + 1) * ax;
      sum += top * (1.0f - ay) + bottom * ay;
    }
  return sum / static_cast<float>((2 * r + 1) * (2 * r + 1));
}

float visibility_in(const ShadowMap& m, const LightShadow& s, Vec3 p, Vec3 n) {
  // Texel footprint at the point, for the normal offset.
  const Vec4 c0 = m.clip_from_eye * Vec4{p.x, p.y, p.z, 1.0f};
  if (!(c0.w > 0.0f)) return 1.0f;
  const float z_light = m.perspective ? c0.w : 0.0f;
  const float texel = m.perspective ? 2.0f * z_light * m.tan_half_fov / static_cast<float>(m.size) : m.texel_world;
  const Vec3 q = p + n * (s.normal_offset * texel);
  const Vec4 c = m.clip_from_eye * Vec4{q.x, q.y, q.z, 1.0f};
  if (!(c.w > 0.0f)) return 1.0f;
  const float inv_w = 1.0f / c.w;
  const float nx = c.x * inv_w, ny = c.y * inv_w, nz = c.z * inv_w;
  if (!(nz >= -1.0f && nz <= 1.0f) || !(nx >= -1.0f && nx <= 1.0f) || !(ny >= -1.0f && ny <= 1.0f)) return 1.0f;
  const float u = (nx + 1.0f) * 0.5f * static_cast<float>(m.size);
  const float v = (1.0f - (ny + 1.0f) * 0.5f) * static_cast<float>(m.size);
  const float z = linear_depth(m, (nz + 1.0f) * 0.5f) - (s.bias + s.bias_texels * texel);
  return filtered_compare(m, u, v, z, s.pcf);
}

}  // namespace

void shadow_visibility(const LightShadow& shadow, int n, const float* px, const float* py, const float* pz,
                       const float* nx, const float* ny, const float* nz, float* visibility) {
  for (int i = 0; i < n; ++i) {
    const Vec3 p{px[i], py[i], pz[i]}, normal{nx[i], ny[i], nz[i]};
    if (!std::isfinite(p.x + p.y + p.z)) {
      visibility[i] = 1.0f;
      continue;
    }
    if (shadow.maps.size() == 6) {
      // The cube face whose axis is nearest the direction from the light.
      const Vec3 d = p - shadow.position_eye;
      int face = 0;
      float best = -INFINITY;
      for (int f = 0; f < 6; ++f) {
        const float t = dot(d, shadow.axes[f]);
        if (t > best) best = t, face = f;
      }
      visibility[i] = visibility_in(shadow.maps[face], shadow, p, normal);
    } else if (!shadow.maps.empty()) {
      visibility[i] = visibility_in(shadow.maps[0], shadow, p, normal);
    } else {
      visibility[i] = 1.0f;
    }
  }
}

const float* const* shadow_factors(const LightShadows& shadows, ShadeScratch& k, int n) {
  bool any = false;
  for (const auto& s : shadows) any = any || s != nullptr;
  if (!any) return nullptr;
  k.visibility.resize(shadows.size() * ShadeScratch::kCapacity);
  k.visibility_of.assign(shadows.size(), nullptr);
  for (std::size_t l = 0; l < shadows.size(); ++l) {
    if (!shadows[l]) continue;
    float* vis = k.visibility.data() + l * ShadeScratch::kCapacity;
    shadow_visibility(*shadows[l], n, k.px, k.py, k.pz, k.nx, k.ny, k.nz, vis);
    k.visibility_of[l] = vis;
  }
  return k.visibility_of.data();
}

}  // namespace softlight::raster
