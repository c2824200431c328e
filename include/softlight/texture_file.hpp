// Texture files: PNG, JPEG and BMP decoded into Textures, and a cache that loads each
// file of a scene once within a memory budget.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "softlight/texture.hpp"

namespace softlight {

// Largest 8-bit RGBA image a decoder may produce (width * height * 4 bytes), checked
// against the file's header before decoding.
constexpr std::size_t kMaxTextureDecodeBytes = kMaxTextureTexels * 4;
// Largest texture file load_texture reads: 256 MiB.
constexpr std::size_t kMaxTextureFileBytes = std::size_t{256} << 20;

// Reads a texture file: PNG (through decode_png), JPEG (baseline and progressive,
// through libjpeg-turbo) and BMP (uncompressed, through stb_image). The format is found
// from the file's first bytes, not its name. Refused with an InputError whose file() is
// `path`: a missing file, a directory or other non-regular file, a file over
// kMaxTextureFileBytes, an unknown format (TGA, GIF, ... are not read), a header
// claiming more than kMaxTextureSide per side or kMaxTextureTexels (before any pixel
// memory is allocated), a JPEG with more than 256 scans, and corrupt or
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

}  // namespace softlight
