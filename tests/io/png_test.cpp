// Tests for src/io/png.cpp: encoding, decoding of every PNG colour type the decoder
// promises, hostile input, and the atomic file writer.

#include "softlight/png.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <png.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csetjmp>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "allocation_tracker.hpp"
#include "softlight/error.hpp"

namespace softlight {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

// ---- helpers ------------------------------------------------------------------------

// 16x16 image in which every pixel, and every channel within it, takes a different
// value pattern, alpha included, so any swap, shift or premultiplication shows.
Image distinct_image() {
  Image image(16, 16, PixelFormat::kRgba8);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const int i = x + 16 * y;  // 0..255, unique per pixel
      std::uint8_t* p = image.row(y) + 4 * x;
      p[0] = static_cast<std::uint8_t>(i);
      p[1] = static_cast<std::uint8_t>(255 - i);
      p[2] = static_cast<std::uint8_t>((i * 37) & 255);
      p[3] = static_cast<std::uint8_t>((i * 101 + 7) & 255);
    }
  return image;
}

bool same_pixels(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height() || a.format() != b.format()) return false;
  for (int y = 0; y < a.height(); ++y)
    if (std::memcmp(a.row(y), b.row(y), a.row_bytes()) != 0) return false;
  return true;
}

std::array<int, 4> rgba_at(const Image& image, int x, int y) {
  const std::uint8_t* p = image.row(y) + 4 * x;
  return {p[0], p[1], p[2], p[3]};
}

// CRC-32 as PNG chunks use it (ISO 3309 / ITU-T V.42, reflected polynomial 0xEDB88320),
// over the chunk type and data.
std::uint32_t png_crc(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

void put_u32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void put_chunk(Bytes& out, const char type[4], const Bytes& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  Bytes typed(type, type + 4);
  typed.insert(typed.end(), data.begin(), data.end());
  out.insert(out.end(), typed.begin(), typed.end());
  put_u32(out, png_crc(typed.data(), typed.size()));
}

// A PNG signature, an IHDR claiming width x height 8-bit RGBA, a short IDAT that is not
// valid for that size, and IEND. All CRCs are correct, so only the size can be blamed.
Bytes crafted_png(std::uint32_t width, std::uint32_t height) {
  Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  Bytes ihdr;
  put_u32(ihdr, width);
  put_u32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // depth 8, RGBA, deflate, adaptive, no interlace
  put_chunk(out, "IHDR", ihdr);
  // zlib header (deflate, 32 KiB window) and one stored empty final block.
  put_chunk(out, "IDAT", {0x78, 0x01, 0x01, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00, 0x00, 0x01});
  put_chunk(out, "IEND", {});
  return out;
}

struct LibpngSource {
  int width = 0, height = 0, bit_depth = 8, color_type = PNG_COLOR_TYPE_RGBA;
  bool interlaced = false;
  std::vector<Bytes> rows;  // packed rows in PNG order (16-bit samples big-endian)
  std::vector<png_color> palette;
  Bytes palette_alpha;        // tRNS for palette images
  bool has_trns_color = false;  // tRNS for grey / RGB images
  png_color_16 trns_color{};
};

struct LibpngSink {
  Bytes* out;
};

void sink_write(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<LibpngSink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + length);
}
void sink_flush(png_structp) {}

// Plain function holding the setjmp: nothing with a destructor lives in this frame.
bool write_with_libpng(png_structp png, png_infop info, const LibpngSource* source,
                       png_bytepp rows, LibpngSink* sink) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, sink, sink_write, sink_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(source->width),
               static_cast<png_uint_32>(source->height), source->bit_depth, source->color_type,
               source->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!source->palette.empty()) {
    png_set_PLTE(png, info, source->palette.data(), static_cast<int>(source->palette.size()));
  }
  if (!source->palette_alpha.empty()) {
    png_set_tRNS(png, info, source->palette_alpha.data(),
                 static_cast<int>(source->palette_alpha.size()), nullptr);
  }
  if (source->has_trns_color) png_set_tRNS(png, info, nullptr, 0, &source->trns_color);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

// Encodes `source` with libpng directly, to produce inputs encode_png never writes.
Bytes encode_with_libpng(const LibpngSource& source) {
  Bytes out;
  LibpngSink sink{&out};
  std::vector<Bytes> row_copies = source.rows;
  std::vector<png_bytep> rows;
  for (Bytes& row : row_copies) rows.push_back(row.data());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = write_with_libpng(png, info, &source, rows.data(), &sink);
  png_destroy_write_struct(&png, &info);
  if (!ok) ADD_FAILURE() << "libpng could not encode the test input";
  return out;
}

Image decode(const Bytes& bytes) { return decode_png(bytes.data(), bytes.size(), "test.png"); }

// Expects decode_png to throw InputError naming "test.png" with `fragment` in the message.
void expect_rejected(const Bytes& bytes, const std::string& fragment) {
  try {
    decode(bytes);
    ADD_FAILURE() << "decode_png accepted invalid data (expected: " << fragment << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.png");
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << fragment;
  }
}

// A fresh directory under the system temp folder, removed with its contents afterwards.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "softlight-png-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    for (const auto& entry : fs::recursive_directory_iterator(path_, ignored)) {
      fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ignored);
    }
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

Bytes read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_file(const fs::path& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// ---- encoding -----------------------------------------------------------------------

TEST(Png, Rgba8RoundTripsExactly) {
  const Image image = distinct_image();
  const Image decoded = decode(encode_png(image));
  EXPECT_EQ(decoded.format(), PixelFormat::kRgba8);
  EXPECT_TRUE(same_pixels(image, decoded));
}

TEST(Png, Rgba8IgnoresGamma) {
  // 8-bit values are already encoded; asking for sRGB must not re-encode them.
  const Image image = distinct_image();
  EXPECT_EQ(encode_png(image, Gamma::kSrgb), encode_png(image, Gamma::kLinear));
}

TEST(Png, FloatIsClampedAndRounded) {
  Image image(4, 1, PixelFormat::kRgba32f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image.set_pixel(0, 0, {0.5f, 1.7f, -1.0f, nan});
  image.set_pixel(1, 0, {0.0f, 1.0f, 0.25f, 0.5f});
  image.set_pixel(2, 0, {nan, -0.0f, 2.0f / 255.0f, 1.0f});
  image.set_pixel(3, 0, {0.5f, 0.5f, 0.5f, 0.5f});
  const Image linear = decode(encode_png(image, Gamma::kLinear));
  // round(v * 255) after clamping to [0, 1]; NaN -> 0. 0.5 * 255 = 127.5 -> 128,
  // 0.25 * 255 = 63.75 -> 64.
  EXPECT_EQ(rgba_at(linear, 0, 0), (std::array<int, 4>{128, 255, 0, 0}));
  EXPECT_EQ(rgba_at(linear, 1, 0), (std::array<int, 4>{0, 255, 64, 128}));
  EXPECT_EQ(rgba_at(linear, 2, 0), (std::array<int, 4>{0, 0, 2, 255}));
  EXPECT_EQ(rgba_at(linear, 3, 0), (std::array<int, 4>{128, 128, 128, 128}));
}

TEST(Png, FloatSrgbEncodesColourNotAlpha) {
  Image image(1, 1, PixelFormat::kRgba32f);
  image.set_pixel(0, 0, {0.5f, 1.7f, -1.0f, 0.5f});
  const Image srgb = decode(encode_png(image, Gamma::kSrgb));
  // sRGB(0.5) = 1.055 * 0.5^(1/2.4) - 0.055 = 0.7354; * 255 = 187.5 -> 188. Alpha stays
  // linear: 0.5 -> 128.
  EXPECT_EQ(rgba_at(srgb, 0, 0), (std::array<int, 4>{188, 255, 0, 128}));
}

TEST(Png, EmptyImageIsRefused) { EXPECT_THROW(encode_png(Image()), InputError); }

// ---- decoding of every colour type ---------------------------------------------------

TEST(Png, DecodesPaletteWithTransparency) {
  LibpngSource source;
  source.width = 4;
  source.height = 1;
  source.color_type = PNG_COLOR_TYPE_PALETTE;
  source.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
  source.palette_alpha = {255, 128, 0};  // entry 3 has no tRNS entry: opaque
  source.rows = {{3, 2, 1, 0}};
  const Image image = decode(encode_with_libpng(source));
  ASSERT_EQ(image.width(), 4);
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{10, 20, 30, 255}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{0, 0, 255, 0}));
  EXPECT_EQ(rgba_at(image, 2, 0), (std::array<int, 4>{0, 255, 0, 128}));
  EXPECT_EQ(rgba_at(image, 3, 0), (std::array<int, 4>{255, 0, 0, 255}));
}

TEST(Png, DecodesTwoBitPalette) {
  LibpngSource source;
  source.width = 5;  // not a multiple of 4 pixels per byte
  source.height = 1;
  source.bit_depth = 2;
  source.color_type = PNG_COLOR_TYPE_PALETTE;
  source.palette = {{1, 2, 3}, {40, 50, 60}, {70, 80, 90}, {200, 210, 220}};
  // indices 3, 2, 1, 0 | 2 (packed most significant bits first)
  source.rows = {{0b11100100, 0b10000000}};
  const Image image = decode(encode_with_libpng(source));
  ASSERT_EQ(image.width(), 5);
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{200, 210, 220, 255}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{70, 80, 90, 255}));
  EXPECT_EQ(rgba_at(image, 2, 0), (std::array<int, 4>{40, 50, 60, 255}));
  EXPECT_EQ(rgba_at(image, 3, 0), (std::array<int, 4>{1, 2, 3, 255}));
  EXPECT_EQ(rgba_at(image, 4, 0), (std::array<int, 4>{70, 80, 90, 255}));
}

TEST(Png, DecodesGrey8) {
  LibpngSource source;
  source.width = 3;
  source.height = 2;
  source.color_type = PNG_COLOR_TYPE_GRAY;
  source.rows = {{0, 77, 255}, {1, 128, 254}};
  const Image image = decode(encode_with_libpng(source));
  ASSERT_EQ(image.height(), 2);
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{77, 77, 77, 255}));
  EXPECT_EQ(rgba_at(image, 2, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(rgba_at(image, 0, 1), (std::array<int, 4>{1, 1, 1, 255}));
  EXPECT_EQ(rgba_at(image, 1, 1), (std::array<int, 4>{128, 128, 128, 255}));
}

TEST(Png, DecodesGrey1WithTransparentColour) {
  LibpngSource source;
  source.width = 3;
  source.height = 1;
  source.bit_depth = 1;
  source.color_type = PNG_COLOR_TYPE_GRAY;
  source.has_trns_color = true;
  source.trns_color.gray = 0;  // black is transparent
  source.rows = {{0b10100000}};  // white, black, white
  const Image image = decode(encode_with_libpng(source));
  // 1-bit grey expands by bit replication: 1 -> 255.
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{0, 0, 0, 0}));
  EXPECT_EQ(rgba_at(image, 2, 0), (std::array<int, 4>{255, 255, 255, 255}));
}

TEST(Png, DecodesGreyAlpha) {
  LibpngSource source;
  source.width = 2;
  source.height = 1;
  source.color_type = PNG_COLOR_TYPE_GRAY_ALPHA;
  source.rows = {{10, 20, 200, 0}};
  const Image image = decode(encode_with_libpng(source));
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{10, 10, 10, 20}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{200, 200, 200, 0}));
}

TEST(Png, DecodesGrey16WithRounding) {
  LibpngSource source;
  source.width = 4;
  source.height = 1;
  source.bit_depth = 16;
  source.color_type = PNG_COLOR_TYPE_GRAY;
  // Big-endian samples 0xFFFF, 0x0000, 0x8080 (= 128 * 257), 0x00FF.
  source.rows = {{0xFF, 0xFF, 0x00, 0x00, 0x80, 0x80, 0x00, 0xFF}};
  const Image image = decode(encode_with_libpng(source));
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{255, 255, 255, 255}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{0, 0, 0, 255}));
  EXPECT_EQ(rgba_at(image, 2, 0), (std::array<int, 4>{128, 128, 128, 255}));
  // 16 -> 8 bits rounds, round(255 * 255 / 65535) = round(0.992) = 1, rather than
  // keeping the high byte (0).
  EXPECT_EQ(rgba_at(image, 3, 0), (std::array<int, 4>{1, 1, 1, 255}));
}

TEST(Png, DecodesRgba16) {
  LibpngSource source;
  source.width = 1;
  source.height = 1;
  source.bit_depth = 16;
  source.color_type = PNG_COLOR_TYPE_RGBA;
  // 10 * 257, 200 * 257, 0, 0x8080: every value is an exact multiple of 257.
  source.rows = {{0x0A, 0x0A, 0xC8, 0xC8, 0x00, 0x00, 0x80, 0x80}};
  const Image image = decode(encode_with_libpng(source));
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{10, 200, 0, 128}));
}

TEST(Png, DecodesRgbWithTransparentColour) {
  LibpngSource source;
  source.width = 2;
  source.height = 1;
  source.color_type = PNG_COLOR_TYPE_RGB;
  source.has_trns_color = true;
  source.trns_color.red = 1;
  source.trns_color.green = 2;
  source.trns_color.blue = 3;
  source.rows = {{1, 2, 3, 4, 5, 6}};
  const Image image = decode(encode_with_libpng(source));
  EXPECT_EQ(rgba_at(image, 0, 0), (std::array<int, 4>{1, 2, 3, 0}));
  EXPECT_EQ(rgba_at(image, 1, 0), (std::array<int, 4>{4, 5, 6, 255}));
}

TEST(Png, DecodesInterlaced) {
  const Image expected = distinct_image();
  LibpngSource source;
  source.width = expected.width();
  source.height = expected.height();
  source.color_type = PNG_COLOR_TYPE_RGBA;
  source.interlaced = true;
  for (int y = 0; y < expected.height(); ++y) {
    source.rows.emplace_back(expected.row(y), expected.row(y) + expected.row_bytes());
  }
  EXPECT_TRUE(same_pixels(decode(encode_with_libpng(source)), expected));
}

// ---- hostile input ------------------------------------------------------------------

TEST(Png, RejectsEmptyData) {
  expect_rejected({}, "not a PNG file");
  EXPECT_THROW(decode_png(nullptr, 0, "test.png"), InputError);
}

TEST(Png, RejectsRandomBytes) {
  std::mt19937 random(12345);
  for (std::size_t size : {1u, 7u, 8u, 33u, 1000u}) {
    Bytes bytes(size);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
    bytes[0] = 0;  // a random first byte could be 0x89 by chance
    expect_rejected(bytes, "not a PNG file");
  }
  // Random bytes behind a valid signature reach libpng, which must fail cleanly.
  const Bytes signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (int trial = 0; trial < 200; ++trial) {
    Bytes bytes = signature;
    const std::size_t extra = random() % 300;
    for (std::size_t i = 0; i < extra; ++i) bytes.push_back(static_cast<std::uint8_t>(random()));
    EXPECT_THROW(decode(bytes), InputError) << "trial " << trial;
  }
}

TEST(Png, RejectsEveryTruncation) {
  Bytes png = encode_png(distinct_image());
  // An interlaced palette image with tRNS exercises more chunk types.
  LibpngSource source;
  source.width = 9;
  source.height = 7;
  source.color_type = PNG_COLOR_TYPE_PALETTE;
  source.interlaced = true;
  source.palette = {{1, 2, 3}, {4, 5, 6}};
  source.palette_alpha = {9};
  for (int y = 0; y < source.height; ++y) source.rows.push_back(Bytes(9, static_cast<std::uint8_t>(y & 1)));
  for (const Bytes& full : {png, encode_with_libpng(source)}) {
    ASSERT_NO_THROW(decode(full));
    for (std::size_t length = 0; length < full.size(); ++length) {
      const Bytes prefix(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(length));
      EXPECT_THROW(decode(prefix), InputError) << "prefix of " << length << " bytes";
    }
  }
}

TEST(Png, RejectsCorruptedBytes) {
  // Flipping any single byte must throw or decode; it must never crash.
  const Bytes png = encode_png(distinct_image());
  for (std::size_t i = 0; i < png.size(); ++i) {
    Bytes bytes = png;
    bytes[i] ^= 0x5A;
    try {
      decode(bytes);
    } catch (const InputError&) {
    }
  }
}

TEST(Png, RejectsHugeHeaderBeforeAllocating) {
  const Bytes png = crafted_png(0x7FFFFFFF, 0x7FFFFFFF);
  test::reset_largest_allocation();
  expect_rejected(png, "PNG is 2147483647x2147483647 pixels; the limit is 16384 per side");
  EXPECT_LT(test::largest_allocation(), std::size_t{1} << 20);
}

TEST(Png, RejectsOneSideOverLimit) {
  expect_rejected(crafted_png(70000, 10), "PNG is 70000x10 pixels; the limit is 16384 per side");
  expect_rejected(crafted_png(10, 16385), "PNG is 10x16385 pixels; the limit is 16384 per side");
}

TEST(Png, RejectsSizeTheDataCannotHoldBeforeAllocating) {
  // 16384 x 16384 is within the limit but would be 1 GiB of RGBA; 11 bytes of deflate
  // data can inflate to at most about 11 KiB.
  test::reset_largest_allocation();
  expect_rejected(crafted_png(16384, 16384), "truncated PNG data");
  EXPECT_LT(test::largest_allocation(), std::size_t{1} << 20);
}

TEST(Png, RejectsBadCrc) {
  Bytes png = crafted_png(4, 4);
  png[8 + 8 + 13] ^= 1;  // the IHDR CRC's first byte
  EXPECT_THROW(decode(png), InputError);
}

TEST(Png, RejectsMissingImageData) {
  // Header and IDAT valid, but the IDAT holds no rows for a 4 x 4 image.
  expect_rejected(crafted_png(4, 4), "");
}

// ---- files --------------------------------------------------------------------------

TEST(PngFile, WriteThenReadRoundTrips) {
  TempDir dir;
  const fs::path path = dir.path() / "image.png";
  write_png(distinct_image(), path.string());
  EXPECT_TRUE(same_pixels(read_png(path.string()), distinct_image()));
  // Overwriting an existing file replaces it.
  Image other(3, 2, PixelFormat::kRgba8);
  write_png(other, path.string());
  EXPECT_TRUE(same_pixels(read_png(path.string()), other));
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"image.png"});
}

TEST(PngFile, WritesFileWhoseNameIsNearTheLengthLimit) {
  // The temporary's name adds a prefix and suffix; it must still fit in 255 bytes.
  TempDir dir;
  const std::string name = std::string(251, 'n') + ".png";
  write_png(distinct_image(), (dir.path() / name).string());
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{name});
}

TEST(PngFile, WriteOntoDirectoryFailsCleanly) {
  TempDir dir;
  const fs::path path = dir.path() / "out.png";
  fs::create_directory(path);
  try {
    write_png(distinct_image(), path.string());
    ADD_FAILURE() << "write_png onto a directory succeeded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(EISDIR)), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"out.png"});
}

TEST(PngFile, WriteIntoMissingDirectoryNamesPathAndError) {
  TempDir dir;
  const fs::path path = dir.path() / "no-such-dir" / "out.png";
  try {
    write_png(distinct_image(), path.string());
    ADD_FAILURE() << "write_png into a missing directory succeeded";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOENT)), std::string::npos) << e.what();
  }
  EXPECT_TRUE(listing(dir.path()).empty());
}

// Runs `body` with permissions actually enforced: as root (who bypasses them) it runs in
// a child process that has switched to the unprivileged user 65534. `body` returns "" on
// success or a failure description.
std::string run_unprivileged(const std::function<std::string()>& body) {
  if (::geteuid() != 0) return body();
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return "pipe failed";
  const pid_t child = ::fork();
  if (child < 0) return "fork failed";
  if (child == 0) {
    ::close(pipe_fds[0]);
    std::string result;
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) {
      result = "cannot drop privileges";
    } else {
      result = body();
    }
    ssize_t ignored = ::write(pipe_fds[1], result.data(), result.size());
    (void)ignored;
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string result;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;) result.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "child process failed";
  return result;
}

TEST(PngFile, WriteIntoReadOnlyDirectoryLeavesExistingFile) {
  TempDir dir;
  const fs::path sub = dir.path() / "read-only";
  fs::create_directory(sub);
  const fs::path path = sub / "existing.png";
  const Bytes original = {'o', 'l', 'd'};
  write_file(path, original);
  // Others may traverse the parent (for the unprivileged child); nobody may write in sub.
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::others_exec | fs::perms::group_exec);
  fs::permissions(sub, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                           fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const std::string failure = run_unprivileged([&]() -> std::string {
    try {
      write_png(distinct_image(), path.string());
      return "write_png into a read-only directory succeeded";
    } catch (const IoError& e) {
      const std::string message = e.what();
      if (message.find(path.string()) == std::string::npos) return "path missing: " + message;
      if (message.find(std::strerror(EACCES)) == std::string::npos) return "errno missing: " + message;
      return "";
    } catch (const std::exception& e) {
      return std::string("wrong exception: ") + e.what();
    }
  });
  EXPECT_EQ(failure, "");
  EXPECT_EQ(read_file(path), original);
  EXPECT_EQ(listing(sub), std::vector<std::string>{"existing.png"});
}

TEST(PngFile, FailedWriteMidwayRemovesTemporaryAndKeepsExistingFile) {
  // A file size limit makes write() fail with EFBIG after the temporary was created
  // (and partly written); this works even as root.
  TempDir dir;
  const fs::path path = dir.path() / "existing.png";
  const Bytes original = {'o', 'l', 'd'};
  write_file(path, original);
  Image noisy(256, 256, PixelFormat::kRgba8);  // incompressible, so far above the limit
  std::mt19937 random(7);
  for (int y = 0; y < noisy.height(); ++y)
    for (std::size_t i = 0; i < noisy.row_bytes(); ++i) noisy.row(y)[i] = static_cast<std::uint8_t>(random());

  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  bool threw = false;
  try {
    write_png(noisy, path.string());
  } catch (const IoError& e) {
    threw = true;
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_TRUE(threw);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(EFBIG)), std::string::npos) << message;
  EXPECT_EQ(read_file(path), original);
  EXPECT_EQ(listing(dir.path()), std::vector<std::string>{"existing.png"});
}

TEST(PngFile, ReadMissingFileNamesPath) {
  TempDir dir;
  const std::string path = (dir.path() / "missing.png").string();
  try {
    read_png(path);
    ADD_FAILURE() << "read_png of a missing file succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(std::string(e.what()), std::string("cannot open: ") + std::strerror(ENOENT));
    EXPECT_NE(e.describe().find(path), std::string::npos);
  }
}

TEST(PngFile, ReadDirectoryOrNonPngFails) {
  TempDir dir;
  EXPECT_THROW(read_png(dir.path().string()), InputError);
  const fs::path text = dir.path() / "text.png";
  write_file(text, {'h', 'e', 'l', 'l', 'o'});
  try {
    read_png(text.string());
    ADD_FAILURE() << "read_png of a text file succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), text.string());
    EXPECT_EQ(std::string(e.what()), "not a PNG file");
  }
}

TEST(PngFile, ReadRefusesFilesOver256MiB) {
  TempDir dir;
  const fs::path path = dir.path() / "huge.png";
  {
    // Sparse: takes no disk space, and read_png must refuse it from its size alone.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::ftruncate(fd, (off_t{256} << 20) + 1), 0);
    ::close(fd);
  }
  try {
    read_png(path.string());
    ADD_FAILURE() << "read_png of a 256 MiB + 1 file succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_NE(std::string(e.what()).find("256 MiB"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace softlight
