// Surface material of the Phong lighting model (the OpenGL 1.x material).
#pragma once

#include "softlight/math.hpp"

namespace softlight {

// Colours are linear RGB, each channel normally in [0, 1]; the defaults are the
// OpenGL defaults (GL 2.1 specification, table 2.11).
struct Material {
  Vec3 ambient{0.2f, 0.2f, 0.2f};   // a_m: reflects the scene and per-light ambient
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};  // d_m; its alpha is the fragment's alpha
  Vec3 specular{0.0f, 0.0f, 0.0f};  // s_m
  Vec3 emission{0.0f, 0.0f, 0.0f};  // e: added unlit
  float shininess = 0.0f;           // specular exponent, 0..128
};

// Which material property a per-vertex colour replaces (glColorMaterial).
enum class ColorMaterial {
  kNone,
  kAmbient,
  kDiffuse,
  kAmbientAndDiffuse,
  kSpecular,
  kEmission,
};

}  // namespace softlight
