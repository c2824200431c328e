// softlight::Texture as the tile stage samples it (raster/texture_source.hpp).
#pragma once

#include <memory>

#include "raster/texture_source.hpp"
#include "softlight/texture.hpp"

namespace softlight {

// The texture behind the raster layer's interface, sharing its ownership; null for a
// null or empty texture (a map that is off).
std::shared_ptr<const TextureSource> texture_source(std::shared_ptr<const Texture> texture);

}  // namespace softlight
