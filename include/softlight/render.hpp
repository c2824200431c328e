// Render options shared by every front end, and the shading state of a draw.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>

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

// What render() writes: the shaded colour, or one lighting term or buffer, for
// debugging lighting. Term images are clamped to [0, 1]; alpha is 1.
enum class RenderOutput {
  kColor,
  kAmbient,   // emission + scene ambient + per-light ambient
  kDiffuse,   // the diffuse term
  kSpecular,  // the specular term
  kNormal,    // the shading normal in eye space, mapped from [-1, 1] to [0, 1]
  kDepth,     // window depth as grey: 0 (black) at the near plane, 1 at the far plane
  // The screen-space ambient-occlusion factor as grey (1 white: unoccluded), computed
  // with RenderOptions::ssao's settings whether or not SSAO is enabled; background 1.
  kAmbientOcclusion,
};

// Screen-space ambient occlusion (src/effects/ssao.hpp, docs/ssao-and-antialiasing.md):
// a pass renders normals and depth, hemisphere samples around each visible point give
// a factor in [0, 1], and the colour pass scales the ambient term by it (emission kept).
struct SsaoOptions {
  bool enabled = false;
  float radius = 0.5f;    // hemisphere radius in eye-space units, kMinSsaoRadius.. and finite
  int samples = 16;       // hemisphere samples per pixel, 1..kMaxSsaoSamples
  float strength = 1.0f;  // factor = 1 - strength * occluded fraction, clamped; 0..kMaxSsaoStrength
  bool blur = true;       // edge-preserving 5x5 blur that removes the per-pixel rotation pattern
};
constexpr int kMaxSsaoSamples = 256;
// Smallest SSAO radius, in eye-space units. The pass divides by 0.1 radius (the blur's
// plane tolerance) and compares against 0.02 radius (the occluder bias); a radius near
// the bottom of float's range rounds both to 0 and turns the factors into NaN. From
// 1e-6 on, both stay normal floats and distance / radius stays finite for any distance
// below 1e32, and a smaller radius would span only a few float steps of positions
// near 1 eye-space unit (about 6e-8 apart) anyway.
constexpr float kMinSsaoRadius = 1e-6f;
constexpr float kMaxSsaoStrength = 16.0f;

// Supersampling (anti-aliasing): where in each pixel the samples lie.
enum class SamplePattern {
  kOrderedGrid,  // a regular grid: 2x2, 4x2, 4x4
  kRotatedGrid,  // a grid rotated so no two samples share a row or column (n-rooks)
};

// How samples are weighed into output pixels.
enum class ResolveFilter {
  kBox,   // each pixel averages its own samples
  kTent,  // samples within one pixel of the pixel centre, weighed (1 - |dx|)(1 - |dy|)
};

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
  // Side of the screen tiles threads work on, in pixels: 0 for the default (64), or 8,
  // 16, 32 or 64. The image does not depend on this either.
  int tile_size = 0;
  // Memory the renderer may hold at once for transformed vertices and set-up triangles,
  // in bytes; 0 for the default (96 MiB). Bigger scenes are drawn in batches of
  // consecutive triangles within it. The image does not depend on this either.
  std::size_t batch_bytes = 0;
  Vec4 background{0, 0, 0, 1};  // linear RGBA
  Gamma gamma = Gamma::kLinear;
  PixelFormat format = PixelFormat::kRgba8;  // kRgba32f keeps full precision (values in [0, 1])
  RenderOutput output = RenderOutput::kColor;
  // Samples per pixel: 1, 4, 8 or 16. Each sample is a render with the projection moved
  // by its sub-pixel offset, resolved in linear light before `gamma` is applied. Applies
  // to kColor and the term outputs; kNormal, kDepth and kAmbientOcclusion are buffers
  // and take one sample at the pixel centre.
  int samples = 1;
  SamplePattern sample_pattern = SamplePattern::kRotatedGrid;
  ResolveFilter filter = ResolveFilter::kBox;
  SsaoOptions ssao;
  // Clip the diffuse term at zero, max(N.L, 0), as the equation requires. false shows
  // the "negative light" error: a light behind the surface subtracts (for teaching).
  bool clip_negative = true;
  // Scale each material's specular colour by the normalisation of its lobe, (a + 8) /
  // (8 pi) for Blinn-Phong and (a + 2) / (2 pi) for Phong (a = shininess), so a
  // highlight keeps its energy as the shininess changes: sharper and brighter, or wider
  // and dimmer. Off: the OpenGL equation as it is.
  bool energy_conserving = false;
  // Called from worker threads with the fraction of the image done (0..1], at most once
  // per tile; the callee synchronizes. May be empty.
  std::function<void(double)> progress;
};

// Settings given on the command line (or by any caller) that replace those of a scene
// file or a demo; unset fields leave the scene's value.
struct RenderOverrides {
  std::optional<int> width, height;
  std::optional<ShadingMode> shading;
  std::optional<Reflection> reflection;
  std::optional<Viewer> viewer;
  std::optional<int> threads;
  std::optional<int> tile_size;
  std::optional<std::size_t> batch_bytes;
  std::optional<Vec4> background;
  std::optional<Gamma> gamma;
  std::optional<bool> two_sided;
  std::optional<bool> energy_conserving;
  std::optional<int> samples;
  std::optional<SamplePattern> sample_pattern;
  std::optional<ResolveFilter> filter;
  std::optional<bool> ssao;
  std::optional<float> ssao_radius, ssao_strength;
  std::optional<int> ssao_samples;
  std::optional<bool> ssao_blur;

  void apply_to(RenderOptions& options) const;
};

}  // namespace softlight
