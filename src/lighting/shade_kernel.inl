// The lighting kernel. This file is compiled once per instruction set (see
// shade_isa.cpp and src/lighting/CMakeLists.txt) inside namespace SOFTLIGHT_ISA, so the
// same source becomes SSE2, AVX2 and AVX-512 code; lighting.cpp picks one at run time.
//
// The loops are written for the compiler's vectorizer: structure of arrays, a fixed
// block of kBlock points, no branches per point (selects instead), and per-light
// decisions hoisted out of the per-point loop.

#include <algorithm>
#include <cmath>
#include <limits>

#include "lighting/fast_pow.hpp"
#include "lighting/lighting.hpp"

namespace softlight::SOFTLIGHT_ISA {

namespace {

constexpr int kBlock = 64;

struct MaterialLanes {
  // Per-point material colours: either the material's constant (broadcast) or the
  // colour-material colour for that point.
  const float* ambient[3];
  const float* diffuse[3];
  const float* specular[3];
  const float* emission[3];
  const float* alpha;
};

template <bool kLocalViewer, bool kBlinn, bool kPositional, bool kSpot>
void accumulate_light(const EyeLight& light, float shininess, float diffuse_floor, int n, const float* __restrict px,
                      const float* __restrict py, const float* __restrict pz,
                      const float* __restrict nx, const float* __restrict ny,
                      const float* __restrict nz, const float* __restrict vis, const MaterialLanes& m,
                      float* __restrict acc_a, float* __restrict acc_d, float* __restrict acc_s) {
  const float lx = light.position.x, ly = light.position.y, lz = light.position.z;
  const float sdx = light.spot_direction.x, sdy = light.spot_direction.y,
              sdz = light.spot_direction.z;
  const float cos_cutoff = std::cos(light.spot_cutoff_degrees * 0.017453292519943295f);
  const float spot_exp = light.spot_exponent;
  const float k0 = light.attenuation.constant, k1 = light.attenuation.linear, k2 = light.attenuation.quadratic;
  const float lar = light.ambient.x, lag = light.ambient.y, lab = light.ambient.z;
  const float ldr = light.diffuse.x, ldg = light.diffuse.y, ldb = light.diffuse.z;
  const float lsr = light.specular.x, lsg = light.specular.y, lsb = light.specular.z;
  // GL 2.1 section 2.14.1 applies a spot cone to directional lights too, with the
  // light-to-surface direction -L the same everywhere: one weight for the whole light.
  float directional_spot = 1.0f;
  if (!kPositional && light.spot_cutoff_degrees != 180.0f) {
    const float c = -(lx * sdx + ly * sdy + lz * sdz);
    directional_spot = c >= cos_cutoff ? detail::fast_pow(std::max(c, 0.0f), spot_exp) : 0.0f;
  }
  // Infinite viewer with a directional light: H is the same for every point.
  float hx_const = lx, hy_const = ly, hz_const = lz + 1.0f;
  {
    float inv = 1.0f / std::sqrt(hx_const * hx_const + hy_const * hy_const + hz_const * hz_const);
    if (!std::isfinite(inv)) inv = 0.0f;
    hx_const *= inv;
    hy_const *= inv;
    hz_const *= inv;
  }
  const float* __restrict amr = m.ambient[0];
  const float* __restrict amg = m.ambient[1];
  const float* __restrict amb = m.ambient[2];
  const float* __restrict dmr = m.diffuse[0];
  const float* __restrict dmg = m.diffuse[1];
  const float* __restrict dmb = m.diffuse[2];
  const float* __restrict smr = m.specular[0];
  const float* __restrict smg = m.specular[1];
  const float* __restrict smb = m.specular[2];

  for (int i = 0; i < n; ++i) {
    float tlx, tly, tlz, scale;
    if constexpr (kPositional) {
      float dx = lx - px[i], dy = ly - py[i], dz = lz - pz[i];
      float d2 = dx * dx + dy * dy + dz * dz;
      float d = std::sqrt(d2);
      float inv_d = d > 0.0f ? 1.0f / d : 0.0f;
      tlx = dx * inv_d;
      tly = dy * inv_d;
      tlz = dz * inv_d;
      scale = 1.0f / (k0 + k1 * d + k2 * d2);
      if constexpr (kSpot) {
        float c = -(tlx * sdx + tly * sdy + tlz * sdz);
        float spot = detail::fast_pow(std::max(c, 0.0f), spot_exp);
        scale = c >= cos_cutoff ? scale * spot : 0.0f;
      }
    } else {
      tlx = lx;
      tly = ly;
      tlz = lz;
      scale = directional_spot;
    }
    float n_dot_l = nx[i] * tlx + ny[i] * tly + nz[i] * tlz;
    const float lit_scale = scale * vis[i];  // shadows dim diffuse and specular only
    float diff = std::max(n_dot_l, diffuse_floor) * lit_scale;

    float vx, vy, vz;
    if constexpr (kLocalViewer) {
      float inv_v = 1.0f / std::sqrt(px[i] * px[i] + py[i] * py[i] + pz[i] * pz[i]);
      inv_v = inv_v < 3.0e38f ? inv_v : 0.0f;  // 0 at the eye (and for NaN)
      vx = -px[i] * inv_v;
      vy = -py[i] * inv_v;
      vz = -pz[i] * inv_v;
    } else {
      vx = 0.0f;
      vy = 0.0f;
      vz = 1.0f;
    }
    float x;
    if constexpr (kBlinn) {
      float hx, hy, hz;
      if constexpr (kLocalViewer || kPositional) {
        hx = tlx + vx;
        hy = tly + vy;
        hz = tlz + vz;
        float inv_h = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
        inv_h = inv_h < 3.0e38f ? inv_h : 0.0f;  // L = -V: no half vector
        hx *= inv_h;
        hy *= inv_h;
        hz *= inv_h;
      } else {
        hx = hx_const;
        hy = hy_const;
        hz = hz_const;
      }
      x = nx[i] * hx + ny[i] * hy + nz[i] * hz;
    } else {
      // R = 2 (N.L) N - L, the reflection of L about N.
      float rx = 2.0f * n_dot_l * nx[i] - tlx;
      float ry = 2.0f * n_dot_l * ny[i] - tly;
      float rz = 2.0f * n_dot_l * nz[i] - tlz;
      x = rx * vx + ry * vy + rz * vz;
    }
    float spec = detail::fast_pow(std::max(x, 0.0f), shininess);
    spec = n_dot_l > 0.0f ? spec * lit_scale : 0.0f;  // f_i: no highlight on the unlit side

    acc_a[i] += scale * lar * amr[i];
    acc_a[kBlock + i] += scale * lag * amg[i];
    acc_a[2 * kBlock + i] += scale * lab * amb[i];
    acc_d[i] += diff * ldr * dmr[i];
    acc_d[kBlock + i] += diff * ldg * dmg[i];
    acc_d[2 * kBlock + i] += diff * ldb * dmb[i];
    acc_s[i] += spec * lsr * smr[i];
    acc_s[kBlock + i] += spec * lsg * smg[i];
    acc_s[2 * kBlock + i] += spec * lsb * smb[i];
  }
}

template <bool kLocalViewer, bool kBlinn>
void accumulate(const EyeLight& light, float shininess, float diffuse_floor, int n, const float* px, const float* py,
                const float* pz, const float* nx, const float* ny, const float* nz, const float* vis,
                const MaterialLanes& m, float* acc_a, float* acc_d, float* acc_s) {
  bool positional = light.position.w != 0.0f;
  bool spot = positional && light.spot_cutoff_degrees != 180.0f;
  if (!positional)
    accumulate_light<kLocalViewer, kBlinn, false, false>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny,
                                                          nz, vis, m, acc_a, acc_d, acc_s);
  else if (!spot)
    accumulate_light<kLocalViewer, kBlinn, true, false>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny,
                                                         nz, vis, m, acc_a, acc_d, acc_s);
  else
    accumulate_light<kLocalViewer, kBlinn, true, true>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny, nz,
                                                        vis, m, acc_a, acc_d, acc_s);
}

}  // namespace

void shade(const LightingModel& model, const Material& material, ColorMaterial cm,
           const ShadePoints& pts, const ShadeTerms& out) {
  // Broadcast material constants once; colour material points a property at the
  // per-point colours instead.
  alignas(64) float constants[13][kBlock];
  const float values[13] = {material.ambient.x,  material.ambient.y,  material.ambient.z,
                            material.diffuse.x,  material.diffuse.y,  material.diffuse.z,
                            material.specular.x, material.specular.y, material.specular.z,
                            material.emission.x, material.emission.y, material.emission.z,
                            material.diffuse.w};
  for (int k = 0; k < 13; ++k) std::fill(constants[k], constants[k] + kBlock, values[k]);

  const bool cm_ambient = cm == ColorMaterial::kAmbient || cm == ColorMaterial::kAmbientAndDiffuse;
  const bool cm_diffuse = cm == ColorMaterial::kDiffuse || cm == ColorMaterial::kAmbientAndDiffuse;
  const bool cm_specular = cm == ColorMaterial::kSpecular;
  const bool cm_emission = cm == ColorMaterial::kEmission;
  const float shininess = material.shininess;
  const bool local = model.viewer == Viewer::kLocal;
  const bool blinn = model.reflection == Reflection::kBlinnPhong;
  // max(N.L, floor): 0 clips negative light; -inf leaves N.L as it is.
  const float diffuse_floor = model.clip_negative ? 0.0f : -std::numeric_limits<float>::infinity();

  alignas(64) float acc_a[3 * kBlock], acc_d[3 * kBlock], acc_s[3 * kBlock];
  alignas(64) float ones[kBlock];
  std::fill(ones, ones + kBlock, 1.0f);
  for (int base = 0; base < pts.count; base += kBlock) {
    const int n = std::min(kBlock, pts.count - base);
    MaterialLanes m;
    for (int c = 0; c < 3; ++c) {
      const float* col = cm != ColorMaterial::kNone ? pts.color[c] + base : nullptr;
      m.ambient[c] = cm_ambient ? col : constants[c];
      m.diffuse[c] = cm_diffuse ? col : constants[3 + c];
      m.specular[c] = cm_specular ? col : constants[6 + c];
      m.emission[c] = cm_emission ? col : constants[9 + c];
    }
    m.alpha = cm_diffuse ? pts.color[3] + base : constants[12];

    // Emission and the scene ambient term start the ambient sum.
    for (int c = 0; c < 3; ++c) {
      const float scene = c == 0 ? model.scene_ambient.x
                                 : (c == 1 ? model.scene_ambient.y : model.scene_ambient.z);
      const float* __restrict em = m.emission[c];
      const float* __restrict am = m.ambient[c];
      for (int i = 0; i < n; ++i) acc_a[c * kBlock + i] = em[i] + am[i] * scene;
      std::fill(acc_d + c * kBlock, acc_d + c * kBlock + n, 0.0f);
      std::fill(acc_s + c * kBlock, acc_s + c * kBlock + n, 0.0f);
    }

    const float* px = pts.px + base;
    const float* py = pts.py + base;
    const float* pz = pts.pz + base;
    const float* nx = pts.nx + base;
    const float* ny = pts.ny + base;
    const float* nz = pts.nz + base;
    for (std::size_t l = 0; l < model.lights.size(); ++l) {
      const EyeLight& light = model.lights[l];
      const float* vis = pts.visibility && pts.visibility[l] ? pts.visibility[l] + base : ones;
      if (local && blinn)
        accumulate<true, true>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny, nz, vis, m, acc_a, acc_d,
                               acc_s);
      else if (local)
        accumulate<true, false>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny, nz, vis, m, acc_a, acc_d,
                                acc_s);
      else if (blinn)
        accumulate<false, true>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny, nz, vis, m, acc_a, acc_d,
                                acc_s);
      else
        accumulate<false, false>(light, shininess, diffuse_floor, n, px, py, pz, nx, ny, nz, vis, m, acc_a, acc_d,
                                 acc_s);
    }

    for (int c = 0; c < 3; ++c) {
      std::copy(acc_a + c * kBlock, acc_a + c * kBlock + n, out.ambient[c] + base);
      std::copy(acc_d + c * kBlock, acc_d + c * kBlock + n, out.diffuse[c] + base);
      std::copy(acc_s + c * kBlock, acc_s + c * kBlock + n, out.specular[c] + base);
    }
    std::copy(m.alpha, m.alpha + n, out.alpha + base);
  }
}

}  // namespace softlight::SOFTLIGHT_ISA
