// A cel (toon) shader: the diffuse intensity N.L of the strongest light quantized into
// a few flat bands, a hard-edged highlight, and a dark outline where the surface turns
// edge-on to the viewer. Used by examples/toon.cpp and the custom-shading demo.
#pragma once

#include <algorithm>
#include <cmath>

#include "softlight/shader.hpp"

namespace softlight::examples {

class ToonShader : public SurfaceShader {
 public:
  explicit ToonShader(int bands = 3, float outline = 0.25f) : bands_(std::max(bands, 1)), outline_(outline) {}

  void shade(const ShaderInput& in, const ShaderOutput& out) const override {
    const Material& m = *in.material;
    for (int i = 0; i < in.count; ++i) {
      const Vec3 p{in.px[i], in.py[i], in.pz[i]}, n{in.nx[i], in.ny[i], in.nz[i]};
      const Vec3 v = in.viewer == Viewer::kLocal && length(p) > 0 ? normalize(p * -1.0f) : Vec3{0, 0, 1};
      float best = 0, highlight = 0;
      for (const EyeLight& l : in.lights) {
        const Vec3 to_light = l.position.w == 0 ? Vec3{l.position.x, l.position.y, l.position.z}
                                                : normalize(Vec3{l.position.x, l.position.y, l.position.z} - p);
        const float n_dot_l = dot(n, to_light);
        best = std::max(best, n_dot_l);
        const Vec3 h = normalize(to_light + v);
        if (n_dot_l > 0 && std::pow(std::max(dot(n, h), 0.0f), std::max(m.shininess, 1.0f)) > 0.5f) highlight = 1;
      }
      // Bands: 0, 1/bands, ..., 1 of the diffuse colour, over the ambient one.
      const float band = std::ceil(best * static_cast<float>(bands_)) / static_cast<float>(bands_);
      const bool edge = dot(n, v) < outline_;
      const float rgb[3] = {
          m.ambient.x * in.scene_ambient.x + m.diffuse.x * band + m.specular.x * highlight,
          m.ambient.y * in.scene_ambient.y + m.diffuse.y * band + m.specular.y * highlight,
          m.ambient.z * in.scene_ambient.z + m.diffuse.z * band + m.specular.z * highlight};
      out.r[i] = edge ? 0.02f : rgb[0];
      out.g[i] = edge ? 0.02f : rgb[1];
      out.b[i] = edge ? 0.03f : rgb[2];
      out.a[i] = m.diffuse.w;
    }
  }

 private:
  int bands_;
  float outline_;
};

}  // namespace softlight::examples
