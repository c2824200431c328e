// What the tile stage needs of a texture: its size and base format, the level of
// detail of a run of pixels and their filtered texels. The raster layer owns this
// interface so that it depends on no texture storage; effects/sampled_texture.hpp
// implements it over softlight::Texture. A draw holds its textures through it and
// keeps them alive until the frame is rendered.
#pragma once

#include "softlight/sampler.hpp"

namespace softlight {

class TextureSource {
 public:
  virtual ~TextureSource() = default;
  // Level 0's size in texels (both at least 1).
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual TextureBaseFormat base_format() const = 0;
  // Level of detail of `count` pixels from the screen-space derivatives of their
  // normalized texture coordinates, with `bias` levels added; writes lod[0..count).
  virtual void lod(int count, const float* dudx, const float* dvdx, const float* dudy, const float* dvdy,
                   float bias, float* lod) const = 0;
  // Filtered texels of `count` pixels at (u[i], v[i]) and level of detail lod[i] (lod
  // may be null: all 0). Allocates nothing.
  virtual void sample(const SamplerState& sampler, int count, const float* u, const float* v, const float* lod,
                      const TexelBatch& out) const = 0;
};

}  // namespace softlight
