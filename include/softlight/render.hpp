// Render options shared by every front end, and the shading state of a draw.
#pragma once

#include "softlight/image.hpp"
#include "softlight/math.hpp"

namespace softlight {

// Where the lighting equation is evaluated.
enum class ShadingMode {
  kFlat,     // once per face
  kGouraud,  // per vertex, colours interpolated perspective-correct across the face
  kPhong,    // per pixel, with the interpolated and renormalized normal
};

// The specular term's X in max(X, 0)^shininess.
enum class Reflection {
  kPhong,       // X = R . V, R the reflection of L about N
  kBlinnPhong,  // X = N . H, H = normalize(L + V)  (OpenGL's model)
};

enum class Viewer {
  kLocal,     // V points from the surface to the eye at the origin of eye space
  kInfinite,  // V = (0, 0, 1) in eye space everywhere (OpenGL's default)
};

// Where flat shading evaluates the equation.
enum class FlatPoint {
  kCentroid,         // at the face centroid with the geometric face normal (textbook)
  kProvokingVertex,  // at the triangle's last vertex with its own normal (OpenGL)
};

enum class CullMode { kNone, kBack, kFront };

enum class DepthTest { kNever, kLess, kEqual, kLessEqual, kGreater, kNotEqual, kGreaterEqual, kAlways };

struct RenderOptions {
  int width = 640;   // image width in pixels, 1..kMaxImageSide
  int height = 480;  // image height in pixels, 1..kMaxImageSide
  ShadingMode shading = ShadingMode::kPhong;
  Reflection reflection = Reflection::kBlinnPhong;
  Viewer viewer = Viewer::kLocal;
  FlatPoint flat_point = FlatPoint::kCentroid;
  // Back faces (clockwise in the image) are lit with the flipped normal and the
  // object's back material.
  bool two_sided = false;
  // Specular added after the ambient + diffuse colour is clamped (and textured), as
  // GL_SEPARATE_SPECULAR_COLOR; otherwise all terms are summed and clamped together.
  bool separate_specular = false;
  CullMode cull = CullMode::kNone;
  // Renormalize normals after transformation (glEnable(GL_NORMALIZE)). With false,
  // normals are used as the normal matrix leaves them.
  bool normalize_normals = true;
  // Worker threads; 0 means one per core. The image does not depend on this.
  int threads = 0;
  Vec4 background{0, 0, 0, 1};  // linear RGBA
  Gamma gamma = Gamma::kLinear;
  PixelFormat format = PixelFormat::kRgba8;
};

}  // namespace softlight
