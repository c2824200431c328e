// Custom shading: a C++ hook that replaces the lighting equation for one object.
//
// The renderer calls SurfaceShader::shade wherever it would evaluate the equation for
// that object: per pixel in Phong shading, per vertex in Gouraud shading, per face (or
// provoking vertex) in flat shading, always in packets of points in eye space. The
// hook writes each point's linear RGBA colour; the renderer clamps it to [0, 1] and
// interpolates it as it would the equation's colour. Texture maps, ambient occlusion and
// shadows are not applied to hooked objects (the hook gets what it needs to do its
// own, including the standard terms on request). Objects without a hook take one
// pointer test per packet and nothing else.
#pragma once

#include <span>

#include "softlight/light.hpp"
#include "softlight/material.hpp"
#include "softlight/math.hpp"
#include "softlight/shading.hpp"

namespace softlight {

// A light in eye space, in the form the equation uses (GL's light parameters).
struct EyeLight {
  // w == 0: unit direction from the surface towards the light (directional light).
  // w == 1: position of the light.
  Vec4 position{0, 0, 1, 0};
  Vec3 ambient{0, 0, 0}, diffuse{1, 1, 1}, specular{1, 1, 1};
  Vec3 spot_direction{0, 0, -1};  // unit, eye space
  float spot_exponent = 0;
  float spot_cutoff_degrees = 180;  // 180: no cone; a directional light's cone weighs it as a whole
  // Positional lights only (w == 1); d is in eye-space units.
  Attenuation attenuation;
};

struct LightingModel;

// A packet of points to shade, structure of arrays, eye space (the eye at the origin
// looking down -z). Normals are unit length and face the viewer's side (flipped for
// back faces under two-sided lighting).
struct ShaderInput {
  int count = 0;
  const float* px = nullptr;
  const float* py = nullptr;
  const float* pz = nullptr;
  const float* nx = nullptr;
  const float* ny = nullptr;
  const float* nz = nullptr;
  const Material* material = nullptr;  // the object's material for this side
  std::span<const EyeLight> lights;
  Vec3 scene_ambient{0, 0, 0};
  Viewer viewer = Viewer::kLocal;
  Reflection reflection = Reflection::kBlinnPhong;

  // The standard equation's terms for these points (unclamped, per channel arrays of
  // `count` floats), as the renderer would have computed them; alpha may be null. An
  // input the renderer did not make (a test's own) has no terms: the arrays are left
  // as they are.
  void standard_terms(float* const ambient[3], float* const diffuse[3], float* const specular[3],
                      float* alpha) const;

 private:
  // The renderer's own form of the lights, which standard_terms evaluates: set by the
  // renderer, opaque to shaders.
  friend struct ShaderInputAccess;
  const LightingModel* model_ = nullptr;
};

// Where a shader writes: four arrays of `count` floats (linear RGBA, unclamped).
struct ShaderOutput {
  float* r = nullptr;
  float* g = nullptr;
  float* b = nullptr;
  float* a = nullptr;
};

class SurfaceShader {
 public:
  virtual ~SurfaceShader() = default;
  // Called from worker threads, possibly at the same time: must not change shared
  // state. Deterministic shaders keep images identical across thread counts.
  virtual void shade(const ShaderInput& in, const ShaderOutput& out) const = 0;
};

}  // namespace softlight
