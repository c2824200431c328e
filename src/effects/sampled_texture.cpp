#include "effects/sampled_texture.hpp"

#include <utility>

namespace softlight {
namespace {

// Level of detail and sampling are texture_lod_batch and sample_batch themselves, so a
// texture gives the same texels through the interface as through them.
class SampledTexture final : public TextureSource {
 public:
  explicit SampledTexture(std::shared_ptr<const Texture> texture) : texture_(std::move(texture)) {}
  int width() const override { return texture_->width(); }
  int height() const override { return texture_->height(); }
  TextureBaseFormat base_format() const override { return texture_->base_format(); }
  void lod(int count, const float* dudx, const float* dvdx, const float* dudy, const float* dvdy, float bias,
           float* lod) const override {
    texture_lod_batch(*texture_, count, dudx, dvdx, dudy, dvdy, bias, lod);
  }
  void sample(const SamplerState& sampler, int count, const float* u, const float* v, const float* lod,
              const TexelBatch& out) const override {
    sample_batch(*texture_, sampler, count, u, v, lod, out);
  }

 private:
  std::shared_ptr<const Texture> texture_;
};

}  // namespace

std::shared_ptr<const TextureSource> texture_source(std::shared_ptr<const Texture> texture) {
  if (!texture || texture->empty()) return nullptr;
  return std::make_shared<const SampledTexture>(std::move(texture));
}

}  // namespace softlight
