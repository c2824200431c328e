// Texture files: reading with a size cap, recognising the format by its signature,
// checking the header's size against softlight's limits before anything is decoded, and
// decoding PNG (libpng, through decode_png), JPEG (libjpeg-turbo, through
// jpeg_decode.hpp) or BMP (stb_image).
//
// Every decoder only sees data whose structure was checked here first. A JPEG's
// segments are walked to the end-of-image marker and its frame size, tables and scan
// count checked, so that the usual problems (a cut file, a frame over the limits, too
// many scans) are refused with a clear message before any pixel memory exists;
// libjpeg's own checks, made strict in jpeg_decode.cpp, back these up. stb_image is not
// hardened against hostile files (Debian's 2.27 has undefined behaviour on hostile
// JPEG data, which is why JPEG goes through libjpeg-turbo), so it reads only BMP, and
// only one whose pixel array fits in the file; its own limits (dimensions, allocation
// size) back that check up.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/memory.hpp"
#include "jpeg_decode.hpp"
#include "softlight/error.hpp"
#include "softlight/png.hpp"
#include "softlight/texture_file.hpp"
#include "stb_image_decode.hpp"
#include "effects/texture_rgba8.hpp"

namespace softlight {

namespace {

[[noreturn]] void fail(const std::string& name, const std::string& message) {
  throw InputError(name, 0, 0, message);
}

std::uint32_t be16(const std::uint8_t* p) { return (std::uint32_t{p[0]} << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
std::uint32_t le16(const std::uint8_t* p) { return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8); }
std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}

// Refuses sizes beyond the texture limits, naming the size the header claims.
void check_header_size(const std::string& name, const char* format, std::uint64_t width,
                       std::uint64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0) fail(name, std::string(format) + " image has size " + size);
  if (width > static_cast<std::uint64_t>(kMaxTextureSide) ||
      height > static_cast<std::uint64_t>(kMaxTextureSide)) {
    fail(name, std::string(format) + " image is " + size + " texels; the limit is " +
                   std::to_string(kMaxTextureSide) + " per side");
  }
  if (width * height > kMaxTextureTexels) {
    fail(name, std::string(format) + " image is " + size + " = " + std::to_string(width * height) +
                   " texels; the limit is " + std::to_string(kMaxTextureTexels) + " texels (" +
                   std::to_string(kMaxTextureDecodeBytes >> 20) + " MiB as 8-bit RGBA)");
  }
}

bool is_png(const std::uint8_t* d, std::size_t n) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return n >= 8 && std::memcmp(d, kSignature, 8) == 0;
}
bool is_jpeg(const std::uint8_t* d, std::size_t n) {
  return n >= 3 && d[0] == 0xff && d[1] == 0xd8 && d[2] == 0xff;
}
bool is_bmp(const std::uint8_t* d, std::size_t n) { return n >= 2 && d[0] == 'B' && d[1] == 'M'; }

Texture decode_png_texture(const std::uint8_t* data, std::size_t size, const std::string& name,
                           ColorSpace color_space) {
  // The first chunk must be IHDR: length (4 bytes), "IHDR" (4), width (4), height (4),
  // big-endian. decode_png checks this too, but against the larger image limit.
  if (size >= 24 && std::memcmp(data + 12, "IHDR", 4) == 0) {
    check_header_size(name, "PNG", be32(data + 16), be32(data + 20));
  }
  const Image image = decode_png(data, size, name);
  check_header_size(name, "PNG", static_cast<std::uint64_t>(image.width()),
                    static_cast<std::uint64_t>(image.height()));
  return Texture::from_image(image, color_space);
}

// Walks a JPEG's marker structure (ITU-T T.81 annex B) before libjpeg sees it:
// SOI, then segments "FF m length(2) payload" and, after each SOS segment,
// entropy-coded data in which FF is followed by 00 (a stuffed byte) or D0..D7 (restart
// markers); any other FF m starts the next marker. Standalone markers (SOI, RSTn, TEM)
// carry no length; fill bytes (extra FF) may precede any marker.
//
// It refuses, with a message saying why: a frame over the texture limits (before any
// pixel memory is allocated), frame types and sample precisions that are not read, a
// file without its end-of-image marker or too short for its frame, more than
// kMaxJpegScans scans, Huffman tables with more than 256 codes, and scans or components
// that use tables no DHT or DQT defined. libjpeg refuses most of these too, but later
// and in its own words. Two it would accept: any number of scans, and an undefined
// Huffman table (libjpeg-turbo substitutes the standard tables, which Motion-JPEG
// frames rely on; a still image naming a table it never defined is corrupt).
class JpegChecker {
 public:
  JpegChecker(const std::string& name, const std::uint8_t* data, std::size_t size)
      : name_(name), d_(data), n_(size) {}

  // Returns when the structure is sound; width() and height() are then the frame's.
  void check() {
    std::size_t pos = 2;
    while (pos < n_) {
      if (d_[pos] != 0xff) {
        // Stray bytes where a marker should be: skipped up to the next FF, as libjpeg
        // does (with a warning).
        ++pos;
        continue;
      }
      while (pos < n_ && d_[pos] == 0xff) ++pos;
      if (pos >= n_) break;
      const std::uint8_t marker = d_[pos++];
      if (marker == 0xd9) {
        if (!have_frame_) corrupt("no frame header before the end of image");
        if (!have_scan_) corrupt("no scan before the end of image");
        check_scan_data_size();
        return;
      }
      if (marker == 0x00 || marker == 0x01 || marker == 0xd8 || (marker >= 0xd0 && marker <= 0xd7)) {
        continue;
      }
      if (pos + 2 > n_) break;
      const std::size_t length = be16(d_ + pos);
      if (length < 2) corrupt("segment length " + std::to_string(length));
      if (pos + length > n_) break;
      const std::uint8_t* payload = d_ + pos + 2;
      const std::size_t payload_size = length - 2;
      const bool start_of_frame =
          marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
      if (start_of_frame) {
        frame(marker, payload, payload_size);
      } else if (marker == 0xc4) {
        huffman_tables(payload, payload_size);
      } else if (marker == 0xdb) {
        quantization_tables(payload, payload_size);
      } else if (marker == 0xda) {
        scan_header(payload, payload_size);
      }
      pos += length;
      if (marker == 0xda) {
        const std::size_t end = skip_entropy_coded_data(pos);
        if (dc_scan_) dc_scan_bytes_ += end - pos;
        pos = end;
      }
    }
    fail(name_, have_frame_ ? "truncated JPEG data: the file ends before the end-of-image marker"
                            : "truncated JPEG data: the file ends before the frame header");
  }

  int width() const { return static_cast<int>(width_); }
  int height() const { return static_cast<int>(height_); }

 private:
  [[noreturn]] void corrupt(const std::string& what) const { fail(name_, "corrupt JPEG data: " + what); }

  // SOFn: precision (1), height (2), width (2), components (1), then per component
  // id (1), sampling factors (1), quantization table (1).
  void frame(std::uint8_t marker, const std::uint8_t* p, std::size_t size) {
    if (size < 6) corrupt("frame header too short");
    check_header_size(name_, "JPEG", be16(p + 3), be16(p + 1));
    if (marker != 0xc0 && marker != 0xc1 && marker != 0xc2) {
      fail(name_,
           "unsupported JPEG: only baseline, extended and progressive Huffman-coded "
           "files are read (not lossless, hierarchical or arithmetic-coded)");
    }
    if (p[0] != 8) {
      fail(name_, "unsupported JPEG: " + std::to_string(p[0]) + "-bit samples (only 8-bit files are read)");
    }
    if (have_frame_) corrupt("a second frame header");
    have_frame_ = true;
    width_ = be16(p + 3);
    height_ = be16(p + 1);
    progressive_ = marker == 0xc2;
    component_count_ = p[5];
    if (component_count_ != 1 && component_count_ != 3 && component_count_ != 4) {
      corrupt(std::to_string(component_count_) + " colour components");
    }
    if (size != 6 + 3 * static_cast<std::size_t>(component_count_)) corrupt("frame header length");
    for (int i = 0; i < component_count_; ++i) {
      component_id_[i] = p[6 + 3 * i];
      quant_table_[i] = p[8 + 3 * i];
    }
  }

  // DHT: tables of class/number (1), 16 code counts, and as many symbols as they add to.
  void huffman_tables(const std::uint8_t* p, std::size_t size) {
    std::size_t pos = 0;
    while (pos < size) {
      if (size - pos < 17) corrupt("Huffman table header cut short");
      const int table_class = p[pos] >> 4, number = p[pos] & 15;
      if (table_class > 1 || number > 3) corrupt("bad Huffman table class or number");
      std::size_t symbols = 0;
      for (int i = 1; i <= 16; ++i) symbols += p[pos + i];
      if (symbols > 256) {
        corrupt("a Huffman table with " + std::to_string(symbols) + " codes (at most 256)");
      }
      pos += 17;
      if (size - pos < symbols) corrupt("Huffman table cut short");
      pos += symbols;
      huffman_defined_[table_class][number] = true;
    }
  }

  // DQT: tables of precision/number (1) and 64 entries of 1 or 2 bytes.
  void quantization_tables(const std::uint8_t* p, std::size_t size) {
    std::size_t pos = 0;
    while (pos < size) {
      const int precision = p[pos] >> 4, number = p[pos] & 15;
      if (precision > 1 || number > 3) corrupt("bad quantization table precision or number");
      const std::size_t table_size = 1 + 64 * static_cast<std::size_t>(precision + 1);
      if (size - pos < table_size) corrupt("quantization table cut short");
      pos += table_size;
      quant_defined_[number] = true;
    }
  }

  // SOS: components (1), per component id (1) and DC/AC table numbers (1), then
  // spectral start, spectral end, successive approximation (1 each).
  void scan_header(const std::uint8_t* p, std::size_t size) {
    if (!have_frame_) corrupt("a scan before the frame header");
    if (++scan_count_ > kMaxJpegScans) {
      fail(name_, "JPEG data has more than " + std::to_string(kMaxJpegScans) + " scans; the limit is " +
                      std::to_string(kMaxJpegScans));
    }
    if (size < 1 || size != 4 + 2 * static_cast<std::size_t>(p[0])) corrupt("scan header length");
    const int count = p[0];
    const int spectral_start = p[1 + 2 * count];
    const int approximation_high = p[3 + 2 * count] >> 4;
    // Which tables a scan's decoding reads (T.81 G.1.2 for progressive scans):
    // sequential scans read both; progressive DC scans read a DC table on their first
    // pass only; progressive AC scans read an AC table.
    const bool uses_dc = !progressive_ || (spectral_start == 0 && approximation_high == 0);
    const bool uses_ac = !progressive_ || spectral_start != 0;
    for (int i = 0; i < count; ++i) {
      const int id = p[1 + 2 * i];
      const int dc = p[2 + 2 * i] >> 4, ac = p[2 + 2 * i] & 15;
      int component = 0;
      while (component < component_count_ && component_id_[component] != id) ++component;
      if (component == component_count_) corrupt("a scan names an unknown component");
      if (dc > 3 || ac > 3) corrupt("bad Huffman table number in a scan");
      if ((uses_dc && !huffman_defined_[0][dc]) || (uses_ac && !huffman_defined_[1][ac])) {
        corrupt("a scan uses an undefined Huffman table");
      }
      const int quant = quant_table_[component];
      if (quant > 3 || !quant_defined_[quant]) corrupt("a component uses an undefined quantization table");
    }
    have_scan_ = true;
    dc_scan_ = spectral_start == 0 && approximation_high == 0;
  }

  // Every 8x8 block of every component is coded with at least one bit in the scans
  // that carry DC coefficients (a Huffman code is at least one bit long), so these
  // scans hold at least ceil(w / 8) * ceil(h / 8) bits for the full-resolution
  // component alone. A shorter file has been cut and patched, or is a small file
  // claiming a large frame; libjpeg would find the scan short too (and refuse it,
  // jpeg_decode.cpp), but only after allocating for the frame and decoding up to there.
  void check_scan_data_size() const {
    const std::uint64_t blocks = (std::uint64_t{width_} + 7) / 8 * ((std::uint64_t{height_} + 7) / 8);
    if (dc_scan_bytes_ * 8 < blocks) {
      fail(name_, "truncated JPEG data: " + std::to_string(dc_scan_bytes_) +
                      " bytes of DC scan data cannot code a " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " image (" + std::to_string(blocks) +
                      " blocks need a bit each)");
    }
  }

  // Returns the position of the FF that starts the marker after the scan's data, or
  // the end of the data.
  std::size_t skip_entropy_coded_data(std::size_t pos) const {
    while (pos < n_) {
      if (d_[pos] != 0xff) {
        ++pos;
        continue;
      }
      std::size_t next = pos + 1;
      while (next < n_ && d_[next] == 0xff) ++next;
      if (next >= n_) return n_;
      if (d_[next] != 0x00 && (d_[next] < 0xd0 || d_[next] > 0xd7)) return pos;
      pos = next + 1;
    }
    return n_;
  }

  const std::string& name_;
  const std::uint8_t* d_;
  std::size_t n_;
  bool have_frame_ = false, have_scan_ = false, progressive_ = false, dc_scan_ = false;
  int scan_count_ = 0;
  std::uint32_t width_ = 0, height_ = 0;
  std::uint64_t dc_scan_bytes_ = 0;  // entropy-coded bytes of the scans with DC terms
  int component_count_ = 0;
  int component_id_[4] = {0, 0, 0, 0};
  int quant_table_[4] = {0, 0, 0, 0};
  bool huffman_defined_[2][4] = {};
  bool quant_defined_[4] = {};
};

// BMP: a 14-byte file header ("BM", file size, reserved, pixel offset) and an info
// header whose first 4 bytes give its size: 12 (OS/2, 16-bit sizes) or 40 and more
// (Windows, 32-bit signed sizes; a negative height stores rows top down). Only
// uncompressed data (compression 0, or 3 = bit fields) is read, so the pixel array's
// size follows from the header: rows of width * bpp bits padded to 4 bytes.
void check_bmp_structure(const std::string& name, const std::uint8_t* d, std::size_t n) {
  if (n < 26) fail(name, "truncated BMP data: the file ends inside its header");
  const std::uint64_t offset = le32(d + 10);
  const std::uint32_t header_size = le32(d + 14);
  std::uint64_t width = 0, height = 0;
  std::uint32_t bpp = 0, compression = 0;
  if (header_size == 12) {
    width = le16(d + 18);
    height = le16(d + 20);
    bpp = le16(d + 24);
  } else if (header_size >= 40 && header_size <= 124) {
    if (n < 14 + 40) fail(name, "truncated BMP data: the file ends inside its header");
    const std::int32_t signed_width = static_cast<std::int32_t>(le32(d + 18));
    const std::int32_t signed_height = static_cast<std::int32_t>(le32(d + 22));
    if (signed_width <= 0 || signed_height == 0 || signed_height == INT32_MIN) {
      fail(name,
           "corrupt BMP data: size " + std::to_string(signed_width) + "x" + std::to_string(signed_height));
    }
    width = static_cast<std::uint64_t>(signed_width);
    height = static_cast<std::uint64_t>(signed_height < 0 ? -std::int64_t{signed_height}
                                                          : std::int64_t{signed_height});
    bpp = le16(d + 28);
    compression = le32(d + 30);
  } else {
    fail(name, "unsupported BMP header (" + std::to_string(header_size) + " bytes)");
  }
  check_header_size(name, "BMP", width, height);
  if (compression == 1 || compression == 2) {
    fail(name, "unsupported BMP: run-length compressed data is not read");
  }
  if (compression != 0 && compression != 3) {
    fail(name, "unsupported BMP compression " + std::to_string(compression));
  }
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32) {
    fail(name, "unsupported BMP: " + std::to_string(bpp) + " bits per pixel");
  }
  if (offset < 14 + std::uint64_t{header_size}) {
    fail(name, "corrupt BMP data: pixel data offset " + std::to_string(offset) + " lies inside the header");
  }
  const std::uint64_t row_bytes = (width * bpp + 31) / 32 * 4;
  const std::uint64_t needed = offset + row_bytes * height;
  if (needed > n) {
    fail(name,
         "truncated BMP data: " + std::to_string(n) + " bytes, the pixels need " + std::to_string(needed));
  }
}

Texture decode_jpeg_texture(const std::uint8_t* data, std::size_t size, const std::string& name,
                            ColorSpace color_space) {
  JpegChecker checker(name, data, size);
  checker.check();
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(checker.width()) * checker.height() * 4);
  char message[jpeg::kMessageSize];
  if (!jpeg::decode_rgba8(data, size, checker.width(), checker.height(), rgba.data(), message)) {
    fail(name, message);
  }
  return texture_from_rgba8(rgba.data(), checker.width(), checker.height(), color_space);
}

Texture decode_bmp_texture(const std::uint8_t* data, std::size_t size, const std::string& name,
                           ColorSpace color_space) {
  check_bmp_structure(name, data, size);
  stb::ImageInfo info;
  if (const char* reason = stb::read_info(data, size, &info)) {
    fail(name, std::string("corrupt BMP data (") + reason + ")");
  }
  // stb_image reports a top-down BMP's height as negative, as the file stores it.
  const int width = std::abs(info.width), height = std::abs(info.height);
  check_header_size(name, "BMP", static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height));
  stb::Pixels pixels;
  if (const char* reason = stb::decode_rgba8(data, size, &pixels)) {
    fail(name, std::string("corrupt BMP data (") + reason + ")");
  }
  if (pixels.width() != width || pixels.height() != height) {
    fail(name, "corrupt BMP data (the decoded size differs from the header)");
  }
  // stb_image's rows run top to bottom, top-down file or not.
  return texture_from_rgba8(pixels.data(), width, height, color_space);
}

}  // namespace

Texture decode_texture(const std::uint8_t* data, std::size_t size, const std::string& name,
                       ColorSpace color_space) {
  if (data == nullptr || size == 0) fail(name, "empty file: not an image");
  if (size > kMaxTextureFileBytes) {
    fail(name, "texture data is " + std::to_string(size) + " bytes; the limit is " +
                   std::to_string(kMaxTextureFileBytes >> 20) + " MiB");
  }
  if (is_png(data, size)) return decode_png_texture(data, size, name, color_space);
  if (is_jpeg(data, size)) return decode_jpeg_texture(data, size, name, color_space);
  if (is_bmp(data, size)) return decode_bmp_texture(data, size, name, color_space);
  fail(name, "unsupported image format (textures are read from PNG, JPEG and BMP files)");
}

Texture load_texture(const std::string& path, ColorSpace color_space) {
  namespace fs = std::filesystem;
  if (path.empty()) fail(path, "no texture file named");
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) {
    fail(path, "cannot read texture: no such file or directory");
  }
  if (error) fail(path, "cannot read texture: " + error.message());
  if (fs::is_directory(status)) fail(path, "cannot read texture: is a directory");
  if (!fs::is_regular_file(status)) fail(path, "cannot read texture: not a regular file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) fail(path, "cannot read texture: " + error.message());
  if (size > kMaxTextureFileBytes) {
    fail(path, "texture file is " + std::to_string(size) + " bytes; the limit is " +
                   std::to_string(kMaxTextureFileBytes >> 20) + " MiB");
  }
  if (size == 0) fail(path, "empty file: not an image");

  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) fail(path, std::string("cannot open texture: ") + std::strerror(errno));
  std::vector<std::uint8_t> data(static_cast<std::size_t>(size));
  const std::size_t got = std::fread(data.data(), 1, data.size(), file.get());
  if (got != data.size()) {
    fail(path, std::ferror(file.get()) ? std::string("read error: ") + std::strerror(errno)
                                       : "the file shrank while it was read");
  }
  return decode_texture(data.data(), data.size(), path, color_space);
}

std::shared_ptr<const Texture> TextureCache::load(const std::string& path, ColorSpace color_space) {
  namespace fs = std::filesystem;
  std::error_code error;
  // weakly_canonical fails only where the path's existing part cannot be inspected;
  // load_texture then reports the problem, and the lexical form is a good enough key.
  fs::path key = fs::weakly_canonical(path, error);
  if (error || key.empty()) key = fs::path(path).lexically_normal();
  const auto it = textures_.find({key.string(), color_space});
  if (it != textures_.end()) return it->second;
  auto texture = std::make_shared<const Texture>(load_texture(path, color_space));
  const std::uint64_t total = bytes_ + texture->memory_bytes();
  try {
    check_memory_available(total,
                           "texture memory (" + std::to_string(textures_.size() + 1) + " distinct textures)");
  } catch (const LimitError& e) {
    fail(path, std::string("texture is over the memory budget: ") + e.what());
  }
  bytes_ = total;
  textures_.emplace(std::make_pair(key.string(), color_space), texture);
  return texture;
}

}  // namespace softlight
