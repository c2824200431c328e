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
#include <vector>

#include "softlight/image.hpp"
#include "softlight/math.hpp"
#include "softlight/sampler.hpp"

namespace softlight {

// Largest width or height of a texture, in texels. Larger images are refused (an
// InputError when loading a file, LimitError through the constructors) before any pixel
// memory is allocated.
constexpr int kMaxTextureSide = 8192;
// Largest texel count of level 0: 16 Mi texels, for example 4096x4096 or 8192x2048.
// Such a texture holds 256 MiB of float texels in level 0 and about 341 MiB with its
// mip chain; the limit keeps one hostile or careless file from exhausting memory.
constexpr std::size_t kMaxTextureTexels = std::size_t{1} << 24;
// Levels in the longest possible chain: 8192, 4096, ..., 1.
constexpr int kMaxTextureLevels = 14;

// How a file's 8-bit values map to the linear texels the renderer works with.
enum class ColorSpace {
  kSrgb,    // colour maps (diffuse, specular colour, emission): R, G, B decoded with the
            // sRGB curve (IEC 61966-2-1); alpha stays linear
  kLinear,  // data maps (normal, bump/height, specular exponent, alpha masks): value / 255
};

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

// Samples `count` pixels from structure-of-arrays inputs: u[i], v[i] and lod[i]
// (lod may be null: all 0). Result i equals sample(texture, {u[i], v[i]}, sampler,
// lod[i]) bit for bit. Allocates nothing; the sampler state is read once per call, so
// call it per draw and tile, not per pixel.
void sample_batch(const Texture& texture, const SamplerState& sampler, int count, const float* u,
                  const float* v, const float* lod, const TexelBatch& out);

}  // namespace softlight
