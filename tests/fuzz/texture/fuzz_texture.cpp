// decode_texture: PNG (libpng), JPEG (libjpeg-turbo) and BMP (stb_image), then the mip
// chain and a few samples of it. Whatever loads must be within the texture limits.
#include <cmath>

#include "fuzz_common.hpp"
#include "softlight/texture_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight;
  using namespace softlight::fuzz;
  if (size == 0) return 0;
  // The last byte picks the colour space, so both decode paths are reached.
  const ColorSpace space = data[size - 1] & 1 ? ColorSpace::kSrgb : ColorSpace::kLinear;
  Texture texture;
  if (!accepts([&] { texture = decode_texture(data, size, "fuzz.tex", space); })) return 0;
  require(texture.width() >= 1 && texture.width() <= kMaxTextureSide, "width out of range");
  require(texture.height() >= 1 && texture.height() <= kMaxTextureSide, "height out of range");
  require(static_cast<std::size_t>(texture.width()) * texture.height() <= kMaxTextureTexels,
          "too many texels");
  require(texture.level_count() == texture_level_count(texture.width(), texture.height()),
          "incomplete mip chain");
  SamplerState sampler;
  sampler.min_filter = TextureFilter::kLinearMipmapLinear;
  for (float lod : {0.0f, 1.5f, 100.0f}) {
    const Vec4 t = sample(texture, {0.3f, 0.7f}, sampler, lod);
    for (float c : {t.x, t.y, t.z, t.w}) require(std::isfinite(c), "non-finite texel");
  }
  return 0;
}
