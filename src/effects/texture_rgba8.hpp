// The one conversion of 8-bit RGBA pixels to texels, shared by Texture::from_image and
// the JPEG and BMP decoders of texture_load.cpp.
#pragma once

#include <cstdint>

#include "softlight/texture.hpp"

namespace softlight {

// A kRgba texture from width x height 8-bit RGBA pixels, 4 bytes each, stored row
// after row from the top (as image files and Image store them; texture rows run from
// the bottom). R, G and B are decoded as color_space says, with a 256-entry table;
// alpha is value / 255. Throws LimitError when the size is outside the texture limits.
Texture texture_from_rgba8(const std::uint8_t* pixels, int width, int height, ColorSpace color_space);

}  // namespace softlight
