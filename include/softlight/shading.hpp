// How and where the lighting equation is evaluated: the shading mode, the reflection
// model of the specular term, the viewer and flat shading's evaluation point.
#pragma once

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

}  // namespace softlight
