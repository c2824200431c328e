// A Schlick-Fresnel rim term on top of the standard lighting equation: surfaces seen
// edge-on gain a bright rim, F = F0 + (1 - F0) (1 - N.V)^5 (Schlick 1994), scaled by a
// rim colour. Used by examples/rim_light.cpp and the custom-shading demo.
#pragma once

#include <cmath>
#include <vector>

#include "softlight/shader.hpp"

namespace softlight::examples {

class RimShader : public SurfaceShader {
 public:
  RimShader(Vec3 rim_color, float f0) : rim_(rim_color), f0_(f0) {}

  void shade(const ShaderInput& in, const ShaderOutput& out) const override {
    const int n = in.count;
    std::vector<float> t(static_cast<std::size_t>(n) * 9);
    float* amb[3] = {&t[0], &t[n], &t[2 * n]};
    float* dif[3] = {&t[3 * n], &t[4 * n], &t[5 * n]};
    float* spe[3] = {&t[6 * n], &t[7 * n], &t[8 * n]};
    in.standard_terms(amb, dif, spe, out.a);
    float* rgb[3] = {out.r, out.g, out.b};
    const float rim[3] = {rim_.x, rim_.y, rim_.z};
    for (int i = 0; i < n; ++i) {
      // V: towards the eye at the origin (local viewer) or along +z (infinite viewer).
      float vx = 0, vy = 0, vz = 1;
      if (in.viewer == Viewer::kLocal) {
        const float len = std::sqrt(in.px[i] * in.px[i] + in.py[i] * in.py[i] + in.pz[i] * in.pz[i]);
        if (len > 0) vx = -in.px[i] / len, vy = -in.py[i] / len, vz = -in.pz[i] / len;
      }
      const float n_dot_v = std::fmax(in.nx[i] * vx + in.ny[i] * vy + in.nz[i] * vz, 0.0f);
      const float fresnel = f0_ + (1.0f - f0_) * std::pow(1.0f - n_dot_v, 5.0f);
      for (int c = 0; c < 3; ++c) rgb[c][i] = amb[c][i] + dif[c][i] + spe[c][i] + fresnel * rim[c];
    }
  }

 private:
  Vec3 rim_;
  float f0_;
};

}  // namespace softlight::examples
