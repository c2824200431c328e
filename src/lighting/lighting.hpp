// The lighting equation of DESIGN.md (the OpenGL 1.x equation, GL 2.1 section 2.14.1),
// evaluated for packets of points in eye space (the points of one shade() call, which
// the kernel works through in fixed blocks). This is the only implementation of the
// equation: flat, Gouraud and Phong shading all call shade().
#pragma once

#include <span>
#include <vector>

#include "softlight/light.hpp"
#include "softlight/material.hpp"
#include "softlight/shading.hpp"
#include "softlight/shader.hpp"

namespace softlight {

// Everything the equation needs besides the material and the points.
struct LightingModel {
  std::vector<EyeLight> lights;
  Vec3 scene_ambient{0.2f, 0.2f, 0.2f};
  Reflection reflection = Reflection::kBlinnPhong;
  Viewer viewer = Viewer::kLocal;
  bool clip_negative = true;  // false: diffuse uses N.L unclipped (the teaching error)
};

// Moves a scene light (world space) into eye space.
EyeLight to_eye_light(const Light& light, const Mat4& eye_from_world);

// Points to light, structure of arrays. Normals must be unit length and already
// oriented (flipped for back faces under two-sided lighting). `color` is read only
// when `color_material` is not kNone (one RGBA per point: r, g, b, a arrays).
struct ShadePoints {
  const float* px = nullptr;
  const float* py = nullptr;
  const float* pz = nullptr;
  const float* nx = nullptr;
  const float* ny = nullptr;
  const float* nz = nullptr;
  const float* color[4] = {nullptr, nullptr, nullptr, nullptr};
  int count = 0;
  // Shadows: null, or one pointer per light of the model, each null (the light reaches
  // every point) or `count` factors in [0, 1] that scale that light's diffuse and
  // specular terms (its ambient term stays).
  const float* const* visibility = nullptr;
};

// The terms of the equation per point, unclamped, RGB structure of arrays:
//   ambient  = e + a_m a_scene + sum att spot a_m a_i
//   diffuse  = sum att spot vis max(N.L, 0) d_m d_i
//   specular = sum att spot vis f s_m s_i max(X, 0)^shininess
// (vis: the light's visibility from ShadePoints::visibility, 1 without shadows)
//   alpha    = the diffuse alpha of the material (or of the colour, under colour material)
struct ShadeTerms {
  float* ambient[3] = {nullptr, nullptr, nullptr};
  float* diffuse[3] = {nullptr, nullptr, nullptr};
  float* specular[3] = {nullptr, nullptr, nullptr};
  float* alpha = nullptr;
};

void shade(const LightingModel& model, const Material& material, ColorMaterial color_material,
           const ShadePoints& points, const ShadeTerms& terms);

// ShadePoints and ShadeTerms over a structure of arrays that names its columns px, py,
// pz, nx, ny, nz, col[4] (colours, optional) and amb[3], dif[3], spe[3], alpha (and
// copy_positions_and_normals between any two such, ShaderInput among them). Static
// (a copy per translation unit) because the per-instruction-set kernels use them too:
// see src/raster/pipeline_internal.hpp.
template <class To, class From>
[[gnu::always_inline]] static inline void copy_positions_and_normals(To& to, const From& from) {
  to.px = from.px, to.py = from.py, to.pz = from.pz;
  to.nx = from.nx, to.ny = from.ny, to.nz = from.nz;
}

template <class Soa>
[[gnu::always_inline]] static inline ShadePoints points_of(const Soa& s, int count) {
  ShadePoints p;
  copy_positions_and_normals(p, s);
  if constexpr (requires { s.col[0]; })
    for (int c = 0; c < 4; ++c) p.color[c] = s.col[c];
  p.count = count;
  return p;
}

template <class Soa>
[[gnu::always_inline]] static inline ShadeTerms terms_of(Soa& s) {
  ShadeTerms t;
  for (int c = 0; c < 3; ++c) {
    t.ambient[c] = s.amb[c];
    t.diffuse[c] = s.dif[c];
    t.specular[c] = s.spe[c];
  }
  t.alpha = s.alpha;
  return t;
}

// shade(), or the custom shader when there is one: its colour becomes the ambient term
// (diffuse and specular 0), so clamping and interpolation treat it as the equation's.
void shade_or_hook(const SurfaceShader* shader, const LightingModel& model, const Material& material,
                   ColorMaterial color_material, const ShadePoints& points, const ShadeTerms& terms);

// Convenience for one point (tests, flat shading of a single face): returns the
// terms as {ambient, diffuse, specular} and alpha.
struct PointTerms {
  Vec3 ambient, diffuse, specular;
  float alpha = 1;
  Vec3 sum() const { return ambient + diffuse + specular; }
};
PointTerms shade_point(const LightingModel& model, const Material& material, Vec3 eye_position,
                       Vec3 unit_normal, ColorMaterial color_material = ColorMaterial::kNone,
                       Vec4 color = {1, 1, 1, 1});

// x^a for x in [0, 1] and a in [0, 128], through exp2(a * log2(x)) with polynomial
// log2 and exp2. Measured against std::pow on a dense sweep of 508,290 (x, a) pairs
// (tests/lighting/fast_pow_test.cpp): the absolute error is below 2e-7 and the relative
// error below 3e-6 wherever x^a > 1e-6. A specular or spot term of at most 1 therefore
// differs from std::pow's by less than 1/255 by a factor of more than 10,000.
// fast_pow(x, 0) and fast_pow(1, a) are exactly 1; fast_pow(0, a > 0) is 0.
float fast_pow(float x, float a);

}  // namespace softlight
