// How textures are sampled and combined with a fragment's colour: GL's wrap modes,
// filters and texture environment functions (GL 2.1 specification, section 3.8), as the
// tile stage applies them. The textures themselves are softlight/texture.hpp.
#pragma once

#include "softlight/math.hpp"

namespace softlight {

// GL's base internal formats (GL 2.1 table 3.15), as far as the texture environment
// needs them. Texels are always stored as RGBA, expanded the way GL expands them:
// alpha A -> (0, 0, 0, A), luminance L -> (L, L, L, 1), luminance-alpha -> (L, L, L, A),
// intensity I -> (I, I, I, I), RGB -> (R, G, B, 1). tex_env reads L and I from the red
// channel and A from alpha.
enum class TextureBaseFormat { kAlpha, kLuminance, kLuminanceAlpha, kIntensity, kRgb, kRgba };

// Wrap modes (GL_TEXTURE_WRAP_S / _T), applied to texel indices as GL 4.6 section
// 8.14.2 states them (the same results as GL 2.1 away from exact texel edges):
enum class TextureWrap {
  kRepeat,          // the image tiles the plane: index mod size
  kClampToEdge,     // indices clamped to [0, size - 1]: the edge texels stretch outwards
  kMirroredRepeat,  // tiles alternately mirrored: u = -0.25 reads what u = 0.25 reads
};

// Filters (GL_TEXTURE_MIN_FILTER / _MAG_FILTER), GL's names. *_MIPMAP_NEAREST uses the
// one level nearest to lambda; *_MIPMAP_LINEAR blends the two levels around it
// (trilinear for kLinearMipmapLinear). The first word is the filter within a level.
enum class TextureFilter {
  kNearest,
  kLinear,
  kNearestMipmapNearest,
  kLinearMipmapNearest,
  kNearestMipmapLinear,
  kLinearMipmapLinear,
};

// How a texture is sampled. The defaults are GL's (GL 2.1 table 6.20).
struct SamplerState {
  TextureWrap wrap_s = TextureWrap::kRepeat;  // along u
  TextureWrap wrap_t = TextureWrap::kRepeat;  // along v
  // Used when lambda > c (minification); c = 0.5 when mag_filter is kLinear and
  // min_filter is kNearestMipmapNearest or kNearestMipmapLinear, else 0 (GL 2.1
  // section 3.8.9), so the switch between the two filters is continuous.
  TextureFilter min_filter = TextureFilter::kNearestMipmapLinear;
  // Used when lambda <= c (magnification), always on level 0. Only kNearest and
  // kLinear are meaningful; a mipmap value acts as its within-level filter.
  TextureFilter mag_filter = TextureFilter::kLinear;
};

// True for the four *_MIPMAP_* filters.
constexpr bool filter_uses_mipmaps(TextureFilter filter) {
  return filter != TextureFilter::kNearest && filter != TextureFilter::kLinear;
}

// Output of sample_batch: four arrays of at least `count` floats.
struct TexelBatch {
  float* r = nullptr;
  float* g = nullptr;
  float* b = nullptr;
  float* a = nullptr;
};

// Texture environment modes (glTexEnv GL_TEXTURE_ENV_MODE).
enum class TexEnvMode { kModulate, kReplace, kDecal };

// GL 2.1 table 3.22: combines the fragment's colour (Cf, Af; the lit or vertex colour)
// with a sampled texel of a texture of base format `format`. C = RGB, A = alpha;
// Lt and It are read from texel.x, At from texel.w.
//   format          | kReplace          | kModulate               | kDecal
//   kAlpha          | Cf,  At           | Cf,      Af At          | (undefined)
//   kLuminance      | Lt,  Af           | Cf Lt,   Af             | (undefined)
//   kLuminanceAlpha | Lt,  At           | Cf Lt,   Af At          | (undefined)
//   kIntensity      | It,  It           | Cf It,   Af It          | (undefined)
//   kRgb            | Ct,  Af           | Cf Ct,   Af             | Ct, Af
//   kRgba           | Ct,  At           | Cf Ct,   Af At          | Cf (1 - At) + Ct At, Af
// Where GL leaves DECAL undefined, the fragment passes unchanged.
constexpr Vec4 tex_env(TexEnvMode mode, Vec4 fragment, Vec4 texel, TextureBaseFormat format) {
  const Vec4 f = fragment;
  const Vec4 t = texel;
  switch (mode) {
    case TexEnvMode::kReplace:
      switch (format) {
        case TextureBaseFormat::kAlpha:
          return {f.x, f.y, f.z, t.w};
        case TextureBaseFormat::kLuminance:
          return {t.x, t.x, t.x, f.w};
        case TextureBaseFormat::kLuminanceAlpha:
          return {t.x, t.x, t.x, t.w};
        case TextureBaseFormat::kIntensity:
          return {t.x, t.x, t.x, t.x};
        case TextureBaseFormat::kRgb:
          return {t.x, t.y, t.z, f.w};
        case TextureBaseFormat::kRgba:
          return t;
      }
      break;
    case TexEnvMode::kModulate:
      switch (format) {
        case TextureBaseFormat::kAlpha:
          return {f.x, f.y, f.z, f.w * t.w};
        case TextureBaseFormat::kLuminance:
          return {f.x * t.x, f.y * t.x, f.z * t.x, f.w};
        case TextureBaseFormat::kLuminanceAlpha:
          return {f.x * t.x, f.y * t.x, f.z * t.x, f.w * t.w};
        case TextureBaseFormat::kIntensity:
          return {f.x * t.x, f.y * t.x, f.z * t.x, f.w * t.x};
        case TextureBaseFormat::kRgb:
          return {f.x * t.x, f.y * t.y, f.z * t.z, f.w};
        case TextureBaseFormat::kRgba:
          return {f.x * t.x, f.y * t.y, f.z * t.z, f.w * t.w};
      }
      break;
    case TexEnvMode::kDecal:
      switch (format) {
        case TextureBaseFormat::kRgb:
          return {t.x, t.y, t.z, f.w};
        case TextureBaseFormat::kRgba:
          return {f.x * (1.0f - t.w) + t.x * t.w, f.y * (1.0f - t.w) + t.y * t.w,
                  f.z * (1.0f - t.w) + t.z * t.w, f.w};
        default:
          return f;
      }
  }
  return f;
}

}  // namespace softlight
