// The rasterizer's per-draw tests (culling, depth) and what a render writes: the colour,
// or one lighting term or buffer.
#pragma once

namespace softlight {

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

}  // namespace softlight
