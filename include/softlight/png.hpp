// PNG encoding and decoding (through libpng).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "softlight/image.hpp"

namespace softlight {

// Encodes as 8-bit RGBA PNG. kRgba32f images are clamped to [0, 1], encoded with
// `gamma`, and rounded; kRgba8 images are written as they are (gamma is ignored:
// their values are already encoded).
std::vector<std::uint8_t> encode_png(const Image& image, Gamma gamma = Gamma::kLinear);

// Writes encode_png(image) to `path` through a temporary file in the same folder that
// is renamed over `path` only once it is complete, so a failure never leaves a partial
// file nor touches an existing one. Throws IoError naming the path on I/O failure.
void write_png(const Image& image, const std::string& path, Gamma gamma = Gamma::kLinear);

// Decodes any PNG (grey, grey+alpha, palette, RGB, RGBA; 1 to 16 bits; interlaced)
// to kRgba8. `name` is used in messages. Sizes beyond kMaxImageSide are refused before
// any pixel memory is allocated. Throws InputError naming the file on corrupt,
// truncated or oversized data.
Image decode_png(const std::uint8_t* data, std::size_t size, const std::string& name);
Image read_png(const std::string& path);

}  // namespace softlight
