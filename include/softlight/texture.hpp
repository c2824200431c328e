// Textures: RGBA float storage with a mip chain, loading from PNG, JPEG and BMP files,
// sampling with OpenGL's wrap, filter and level-of-detail rules, and GL's texture
// environment functions (glTexEnv).
//
// Conventions (the OpenGL ones, GL 2.1 specification section 3.8):
// - Texture coordinates (u, v) = (s, t) are normalized: [0, 1] spans the image once.
// - v = 0 is the BOTTOM row of the image (the last row of a PNG or JPEG file), as in
//   OpenGL and OBJ files. Texel (x, y) has y = 0 at the bottom.
// - Texel centres are at ((x + 0.5) / width, (y + 0.5) / height).
// - Texels are linear RGBA floats. Colour maps are decoded from sRGB when loaded;
//   data maps (normals, heights, exponents) are kept as stored.
// - Level 0 is the full-size image; level i + 1 is floor(width_i / 2) x
//   floor(height_i / 2), never below 1, down to 1x1.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "softlight/image.hpp"
#include "softlight/math.hpp"

namespace softlight {

// Largest width or height of a texture, in texels. Larger images are refused (an
// InputError when loading a file, LimitError through the constructors) before any pixel
// memory is allocated.
constexpr int kMaxTextureSide = 8192;
// Largest texel count of level 0: 16 Mi texels, for example 4096x4096 or 8192x2048.
// Such a texture holds 256 MiB of float texels in level 0 and about 341 MiB with its
// mip chain; the limit keeps one hostile or careless file from exhausting memory.
constexpr std::size_t kMaxTextureTexels = std::size_t{1} << 24;
// Largest 8-bit RGBA image a decoder may produce (width * height * 4 bytes), checked
// against the file's header before decoding.
constexpr std::size_t kMaxTextureDecodeBytes = kMaxTextureTexels * 4;
// Largest texture file load_texture reads: 256 MiB.
constexpr std::size_t kMaxTextureFileBytes = std::size_t{256} << 20;
// Most scans (SOS segments) a JPEG texture may have. Decoding passes over every block
// of a scan's components once per scan, so a small progressive file with thousands of
// nearly empty scans would keep the decoder busy for a long time; encoders write about
// 10 (libjpeg's progressive script for a colour image has 10).
constexpr int kMaxJpegScans = 256;
// Levels in the longest possible chain: 8192, 4096, ..., 1.
constexpr int kMaxTextureLevels = 14;

// How a file's 8-bit values map to the linear texels the renderer works with.
enum class ColorSpace {
  kSrgb,    // colour maps (diffuse, specular colour, emission): R, G, B decoded with the
            // sRGB curve (IEC 61966-2-1); alpha stays linear
  kLinear,  // data maps (normal, bump/height, specular exponent, alpha masks): value / 255
};

// GL's base internal formats (GL 2.1 table 3.15), as far as the texture environment
// needs them. Texels are always stored as RGBA, expanded the way GL expands them:
// alpha A -> (0, 0, 0, A), luminance L -> (L, L, L, 1), luminance-alpha -> (L, L, L, A),
// intensity I -> (I, I, I, I), RGB -> (R, G, B, 1). tex_env reads L and I from the red
// channel and A from alpha.
enum class TextureBaseFormat { kAlpha, kLuminance, kLuminanceAlpha, kIntensity, kRgb, kRgba };

// One image of texels: the input from which a Texture is built.
struct TextureImage {
  int width = 0, height = 0;
  // width * height linear RGBA texels; texel (x, y) at y * width + x, y = 0 the bottom row.
  std::vector<Vec4> texels;
};

// A read-only view of one level of a Texture; valid while the Texture lives.
struct TextureLevel {
  int width = 0, height = 0;
  const Vec4* texels = nullptr;  // width * height, rows bottom to top
  Vec4 texel(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
};

// An immutable texture: level 0 and its full mip chain (or a prefix of it, given
// through from_levels), in one allocation. An empty Texture (default-constructed) has
// no levels; sampling it gives opaque black (0, 0, 0, 1), and callers should skip
// texturing instead, as GL does for an incomplete texture.
class Texture {
 public:
  Texture() = default;
  // Builds the mip chain of `base` by box filtering (see build notes in
  // docs/textures.md: each texel of level i + 1 is the area-weighted mean of the part
  // of level i it covers, which is the 2x2 mean for even sizes and a 2x3, 3x2 or 3x3
  // footprint with fractional weights for odd ones). Throws LimitError when a side is
  // outside 1..kMaxTextureSide or the texel count exceeds kMaxTextureTexels, and
  // InputError when texels.size() != width * height.
  explicit Texture(const TextureImage& base, TextureBaseFormat format = TextureBaseFormat::kRgba);

  // A texture from given levels (glTexImage2D with level > 0): levels[0] is the base;
  // each next one must be floor(previous / 2) per side (at least 1). A prefix of the
  // chain is allowed; level selection then stops at the last level given. Same errors
  // as the constructor, plus InputError for a level of the wrong size.
  static Texture from_levels(const std::vector<TextureImage>& levels,
                             TextureBaseFormat format = TextureBaseFormat::kRgba);

  // From a decoded image (rows top to bottom, as in image.hpp): flips the rows so
  // v = 0 is the image's last row, and for ColorSpace::kSrgb decodes R, G, B to linear.
  // kRgba8 values are divided by 255; kRgba32f values are taken as they are (then
  // sRGB-decoded if asked). Builds the mip chain.
  static Texture from_image(const Image& image, ColorSpace color_space);

  bool empty() const { return level_count_ == 0; }
  int width() const { return level_count_ ? levels_[0].width : 0; }
  int height() const { return level_count_ ? levels_[0].height : 0; }
  int level_count() const { return level_count_; }
  TextureBaseFormat base_format() const { return format_; }
  // Level `i`, 0 <= i < level_count().
  TextureLevel level(int i) const {
    const LevelInfo& info = levels_[static_cast<std::size_t>(i)];
    return {info.width, info.height, texels_.data() + info.offset};
  }
  // Bytes of texel storage, all levels.
  std::size_t memory_bytes() const { return texels_.size() * sizeof(Vec4); }

 private:
  struct LevelInfo {
    int width = 0, height = 0;
    std::size_t offset = 0;  // index of the level's first texel in texels_
  };
  std::vector<Vec4> texels_;
  std::array<LevelInfo, kMaxTextureLevels> levels_{};
  int level_count_ = 0;
  TextureBaseFormat format_ = TextureBaseFormat::kRgba;
};

// Number of levels in the full chain of a width x height texture:
// floor(log2(max(width, height))) + 1.
int texture_level_count(int width, int height);

// Reads a texture file: PNG (through decode_png), JPEG (baseline and progressive,
// through libjpeg-turbo) and BMP (uncompressed, through stb_image). The format is found
// from the file's first bytes, not its name. Refused with an InputError whose file() is
// `path`: a missing file, a directory or other non-regular file, a file over
// kMaxTextureFileBytes, an unknown format (TGA, GIF, ... are not read), a header
// claiming more than kMaxTextureSide per side or kMaxTextureTexels (before any pixel
// memory is allocated), a JPEG with more than kMaxJpegScans scans, and corrupt or
// truncated data. Grey files load as (L, L, L, 1); files without alpha get alpha 1.
// The result's base format is kRgba.
Texture load_texture(const std::string& path, ColorSpace color_space);

// The same from bytes in memory; `name` is the file named in errors.
Texture decode_texture(const std::uint8_t* data, std::size_t size, const std::string& name,
                       ColorSpace color_space);

// The textures of one scene or model, shared by every material and map that names the
// same file, within a running memory budget.
//
// A file is loaded once per colour space: the key is std::filesystem::weakly_canonical
// of the path (so "a.png", "./a.png" and "maps/../a.png" are one texture) and the colour
// space. Before a newly loaded texture is kept, the memory_bytes() of all the distinct
// textures this cache holds plus the new one is checked with check_memory_available
// (the smallest of free memory, the address-space limit and SOFTLIGHT_MEMORY_LIMIT, see
// src/core/memory.hpp); over budget, load() throws InputError naming the file and keeps
// nothing. As textures already loaded are no longer free, under a free-memory bound the
// textures of one scene get at most about half of what was free, leaving the rest to
// the render. Not thread-safe: one cache per reader.
class TextureCache {
 public:
  // The texture in `path` as load_texture(path, color_space) gives it, loaded the first
  // time it is asked for. Throws load_texture's InputError, or InputError over budget.
  std::shared_ptr<const Texture> load(const std::string& path, ColorSpace color_space);
  // Distinct textures loaded, and the sum of their memory_bytes().
  std::size_t size() const { return textures_.size(); }
  std::uint64_t memory_bytes() const { return bytes_; }

 private:
  std::map<std::pair<std::string, ColorSpace>, std::shared_ptr<const Texture>> textures_;
  std::uint64_t bytes_ = 0;
};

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

// Level of detail lambda from screen-space derivatives of the normalized texture
// coordinates (per pixel: du/dx is the change of u from one pixel to the next along x).
// rho = max(|du/dx| w, |dv/dx| h, |du/dy| w, |dv/dy| h) with w x h the size of level 0
// (the max form GL 2.1 section 3.8.8 allows for the scale factor), and
// lambda = log2(rho) + bias (bias: GL_TEXTURE_LOD_BIAS, in levels), clamped to
// [0, level_count()]. Clamping below at 0 keeps the magnification/minification choice
// (lambda <= c); the top bound, one past the last level, keeps a minified single-level
// texture minified. Zero, NaN or empty texture gives 0.
float texture_lod(const Texture& texture, float dudx, float dvdx, float dudy, float dvdy, float bias = 0.0f);
// The same for `count` pixels given as arrays; writes lod[0..count).
void texture_lod_batch(const Texture& texture, int count, const float* dudx, const float* dvdx,
                       const float* dudy, const float* dvdy, float bias, float* lod);

// Samples at `uv` with level of detail `lod` (from texture_lod; 0 samples level 0 with
// the magnification filter). NaN or infinite coordinates read as 0. Returns the
// filtered linear RGBA texel.
Vec4 sample(const Texture& texture, Vec2 uv, const SamplerState& sampler, float lod = 0.0f);

// Output of sample_batch: four arrays of at least `count` floats.
struct TexelBatch {
  float* r = nullptr;
  float* g = nullptr;
  float* b = nullptr;
  float* a = nullptr;
};

// Samples `count` pixels from structure-of-arrays inputs: u[i], v[i] and lod[i]
// (lod may be null: all 0). Result i equals sample(texture, {u[i], v[i]}, sampler,
// lod[i]) bit for bit. Allocates nothing; the sampler state is read once per call, so
// call it per draw and tile, not per pixel.
void sample_batch(const Texture& texture, const SamplerState& sampler, int count, const float* u,
                  const float* v, const float* lod, const TexelBatch& out);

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
