// PNG encoding and decoding through libpng.
//
// libpng reports errors by calling an error function that must not return; we make it
// longjmp back to a setjmp in the function that called into libpng. A longjmp skips
// destructors, so every function that calls setjmp here is a plain function whose frame
// holds no object with a destructor, and it only touches state reached through raw
// pointers. The C++ side (vectors, Image, exceptions) lives in the callers, which turn
// a `false` result into a typed exception once libpng is no longer on the stack.
// Callbacks invoked by libpng never let a C++ exception escape into libpng's C frames.

#include "softlight/png.hpp"

#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "softlight/error.hpp"

namespace softlight {
namespace {

// libpng's messages are short; longer ones are cut rather than overflowing.
constexpr std::size_t kMessageCapacity = 256;

// Largest PNG file read_png accepts. A kMaxImageSide^2 RGBA image is 1 GiB raw, but real
// files of that size compress far below this; the cap keeps a stray huge file from being
// slurped into memory.
constexpr std::uint64_t kMaxPngFileBytes = 256ull << 20;

// Largest single ancillary chunk (text, ICC profile, ...) libpng may allocate while
// decoding. IDAT is streamed and not subject to it.
constexpr png_alloc_size_t kMaxChunkBytes = 8u << 20;

// Deflate cannot expand data by more than 1032:1 (a 258-byte match costs at least two
// bits: a 1-bit length code and a 1-bit distance code). A header promising more raw
// pixel data than the remaining file could possibly inflate to is rejected before the
// image is allocated. The slack covers zlib framing on tiny images.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
constexpr std::uint64_t kDeflateSlackBytes = 1024;

void store_message(char* buffer, const char* message) {
  std::snprintf(buffer, kMessageCapacity, "%s", message != nullptr ? message : "unknown error");
}

// ---- decoding ---------------------------------------------------------------------

struct DecodeState {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;  // bytes consumed by libpng so far
  char message[kMessageCapacity] = {};

  // Filled by read_header, from the file's IHDR.
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, channels = 0;

  // Filled by read_pixels after the transforms: bytes per output row.
  std::size_t row_bytes = 0;
};

void on_decode_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<DecodeState*>(png_get_error_ptr(png));
  store_message(state->message, message);
  png_longjmp(png, 1);
}

// Warnings concern recoverable oddities (a wrong sRGB profile, a bad ancillary CRC);
// the decoded pixels are still right, so they are not reported.
void on_warning(png_structp, png_const_charp) {}

// Bounded reader: asking for bytes past the end of the buffer is a libpng error, which
// the caller reports as truncated data.
void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* state = static_cast<DecodeState*>(png_get_io_ptr(png));
  if (length > state->size - state->position) {
    png_error(png, "truncated PNG data");
  }
  std::memcpy(out, state->data + state->position, length);
  state->position += length;
}

// Reads the signature and every chunk before the first IDAT, then records the IHDR
// fields. Returns false with state->message set on failure.
bool read_header(png_structp png, png_infop info, DecodeState* state) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_read_fn(png, state, read_from_memory);
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_set_chunk_malloc_max(png, kMaxChunkBytes);
  png_read_info(png, info);
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
  png_get_IHDR(png, info, &width, &height, &bit_depth, &color_type, nullptr, nullptr, nullptr);
  state->width = width;
  state->height = height;
  state->bit_depth = bit_depth;
  state->channels = png_get_channels(png, info);
  return true;
}

// Sets up the conversion of any colour type and depth to 8-bit RGBA, then decodes all
// rows into `rows` (state->height pointers to rows of state->width * 4 bytes) and reads
// the chunks after the image through IEND. Returns false with state->message set on
// failure.
bool read_pixels(png_structp png, png_infop info, png_bytepp rows, DecodeState* state) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_expand(png);    // palette -> RGB, grey below 8 bits -> 8 bits, tRNS -> alpha
  png_set_scale_16(png);  // 16 -> 8 bits as round(v * 255 / 65535), not truncation
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);  // only acts where there is no alpha yet
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  state->row_bytes = png_get_rowbytes(png, info);
  if (state->row_bytes != static_cast<std::size_t>(state->width) * 4 ||
      png_get_bit_depth(png, info) != 8 || png_get_channels(png, info) != 4) {
    store_message(state->message, "unsupported PNG pixel layout after conversion to RGBA");
    return false;
  }
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

struct ReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructs() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

std::uint32_t big_endian_u32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::string size_limit_message(std::uint64_t width, std::uint64_t height) {
  return "PNG is " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels; the limit is " + std::to_string(kMaxImageSide) + " per side";
}

// ---- encoding ---------------------------------------------------------------------

struct EncodeState {
  std::vector<std::uint8_t>* out = nullptr;
  char message[kMessageCapacity] = {};
};

void on_encode_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<EncodeState*>(png_get_error_ptr(png));
  store_message(state->message, message);
  png_longjmp(png, 1);
}

void write_to_vector(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<EncodeState*>(png_get_io_ptr(png));
  bool appended = true;
  try {
    state->out->insert(state->out->end(), data, data + length);
  } catch (...) {
    appended = false;
  }
  if (!appended) png_error(png, "out of memory while encoding PNG");
}

void flush_nothing(png_structp) {}

// Writes `rows` (height pointers to width * 4 bytes of RGBA) as an 8-bit RGBA PNG.
// Returns false with state->message set on failure.
bool write_image(png_structp png, png_infop info, png_uint_32 width, png_uint_32 height,
                 png_bytepp rows, EncodeState* state) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, state, write_to_vector, flush_nothing);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

struct WriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, info != nullptr ? &info : nullptr); }
};

// ---- files --------------------------------------------------------------------------

std::string os_error(int error_number) { return std::strerror(error_number); }

[[noreturn]] void throw_write_error(const std::string& path, const std::string& what,
                                    int error_number) {
  throw IoError("cannot write PNG '" + path + "': " + what + ": " + os_error(error_number));
}

// Writes all of `bytes` to `fd`, retrying short writes and interruptions. Returns 0 or
// the errno of the failure.
int write_all(int fd, const std::uint8_t* bytes, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, Gamma gamma) {
  if (image.empty()) throw InputError("cannot encode an empty image as PNG");
  Image converted;
  const Image* source = &image;
  if (image.format() != PixelFormat::kRgba8) {
    converted = convert(image, PixelFormat::kRgba8, gamma);
    source = &converted;
  }

  std::vector<std::uint8_t> out;
  // Rendered images typically compress to a fraction of their raw size; reserving a
  // quarter of it (capped, since reserved capacity is not returned) avoids most regrowth.
  const std::size_t raw_bytes = source->row_bytes() * static_cast<std::size_t>(source->height());
  out.reserve(std::min<std::size_t>(raw_bytes / 4 + 1024, std::size_t{16} << 20));
  EncodeState state;
  state.out = &out;

  // libpng only reads the rows when writing; the pointer type is not const-qualified.
  std::vector<png_bytep> rows(static_cast<std::size_t>(source->height()));
  for (int y = 0; y < source->height(); ++y) {
    rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(source->row(y));
  }

  WriteStructs structs;
  structs.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, on_encode_error, on_warning);
  if (structs.png == nullptr) throw LimitError("cannot create a PNG encoder (out of memory)");
  structs.info = png_create_info_struct(structs.png);
  if (structs.info == nullptr) throw LimitError("cannot create a PNG encoder (out of memory)");

  if (!write_image(structs.png, structs.info, static_cast<png_uint_32>(source->width()),
                   static_cast<png_uint_32>(source->height()), rows.data(), &state)) {
    throw LimitError(std::string("PNG encoding failed: ") + state.message);
  }
  return out;
}

void write_png(const Image& image, const std::string& path, Gamma gamma) {
  const std::vector<std::uint8_t> bytes = encode_png(image, gamma);

  const std::filesystem::path target(path);
  const std::string base = target.filename().string();
  if (base.empty() || base == "." || base == "..") {
    throw_write_error(path, "not a file name", EISDIR);
  }
  // The temporary sits in the target's folder so that rename() stays within one file
  // system and is atomic; the leading dot keeps it out of ordinary listings, and pid plus
  // a counter keep concurrent writers (threads or processes) from colliding.
  // The base name is shortened so that the temporary name stays within the 255-byte
  // limit most file systems put on a name even when `path`'s own name is near it.
  static std::atomic<unsigned> counter{0};
  constexpr std::size_t kMaxBaseInTempName = 200;
  std::string temp_base = ".";
  temp_base.append(base, 0, kMaxBaseInTempName);
  temp_base += ".tmp-";
  temp_base += std::to_string(::getpid());
  temp_base += '-';
  temp_base += std::to_string(counter.fetch_add(1));
  const std::filesystem::path temp = target.parent_path() / temp_base;
  const std::string temp_name = temp.string();

  // O_EXCL: never write through a file (or symlink) that already has this name.
  int fd = ::open(temp_name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int open_error = errno;  // read before building the message can disturb it
    throw_write_error(path, "cannot create temporary file '" + temp_name + "'", open_error);
  }

  int error_number = write_all(fd, bytes.data(), bytes.size());
  if (error_number != 0) {
    ::close(fd);
    ::unlink(temp_name.c_str());
    throw_write_error(path, "writing '" + temp_name + "' failed", error_number);
  }
  // close() can report a deferred write error (NFS, quota); the file is then unusable.
  if (::close(fd) != 0) {
    error_number = errno;
    ::unlink(temp_name.c_str());
    throw_write_error(path, "closing '" + temp_name + "' failed", error_number);
  }
  if (std::rename(temp_name.c_str(), path.c_str()) != 0) {
    error_number = errno;
    ::unlink(temp_name.c_str());
    throw_write_error(path, "renaming '" + temp_name + "' over it failed", error_number);
  }
}

Image decode_png(const std::uint8_t* data, std::size_t size, const std::string& name) {
  constexpr std::size_t kSignatureBytes = 8;
  if (size == 0 || data == nullptr) throw InputError(name, 0, 0, "empty data: not a PNG file");
  if (size < kSignatureBytes) {
    // A prefix of the signature is a cut-off PNG; anything else is not a PNG at all.
    if (png_sig_cmp(data, 0, size) == 0) throw InputError(name, 0, 0, "truncated PNG data");
    throw InputError(name, 0, 0, "not a PNG file");
  }
  if (png_sig_cmp(data, 0, kSignatureBytes) != 0) throw InputError(name, 0, 0, "not a PNG file");

  // The first chunk must be IHDR: length (4 bytes), type (4), width (4), height (4).
  // Checking its size here gives a precise message before libpng or we allocate
  // anything; libpng's user limits and the check after read_header back it up.
  constexpr std::size_t kIhdrSizesEnd = kSignatureBytes + 16;
  if (size >= kIhdrSizesEnd && std::memcmp(data + kSignatureBytes + 4, "IHDR", 4) == 0) {
    const std::uint32_t width = big_endian_u32(data + kSignatureBytes + 8);
    const std::uint32_t height = big_endian_u32(data + kSignatureBytes + 12);
    if (width > static_cast<std::uint32_t>(kMaxImageSide) ||
        height > static_cast<std::uint32_t>(kMaxImageSide)) {
      throw InputError(name, 0, 0, size_limit_message(width, height));
    }
  }

  // libpng 1.6.39 allocates a text chunk's buffer at its declared length (up to 2^31
  // bytes) before reading it, whatever png_set_chunk_malloc_max says, so a 50-byte
  // file could make it allocate 2 GiB. Every chunk must therefore fit in the bytes that
  // are really there, which bounds each allocation by the input's size, and chunks
  // other than IDAT by kMaxChunkBytes.
  for (std::size_t at = kSignatureBytes; size - at >= 8;) {
    const std::uint64_t length = big_endian_u32(data + at);
    const std::string type(reinterpret_cast<const char*>(data) + at + 4, 4);
    const std::string printable = std::all_of(type.begin(), type.end(), [](char c) { return std::isalpha(static_cast<unsigned char>(c)); })
                                      ? "'" + type + "'"
                                      : "of unknown type";
    if (length + 12 > size - at) {
      throw InputError(name, 0, 0,
                       "truncated PNG data: chunk " + printable + " at byte " + std::to_string(at) + " claims " +
                           std::to_string(length) + " bytes, but only " + std::to_string(size - at - std::min<std::size_t>(size - at, 12)) +
                           " remain");
    }
    if (type != "IDAT" && length > kMaxChunkBytes) {
      throw InputError(name, 0, 0,
                       "PNG chunk " + printable + " at byte " + std::to_string(at) + " has " + std::to_string(length) +
                           " bytes; the limit is " + std::to_string(kMaxChunkBytes) + " for chunks other than IDAT");
    }
    if (type == "IEND") break;
    at += static_cast<std::size_t>(length) + 12;
  }

  DecodeState state;
  state.data = data;
  state.size = size;

  ReadStructs structs;
  structs.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, on_decode_error, on_warning);
  if (structs.png == nullptr) throw LimitError("cannot create a PNG decoder (out of memory)");
  structs.info = png_create_info_struct(structs.png);
  if (structs.info == nullptr) throw LimitError("cannot create a PNG decoder (out of memory)");

  if (!read_header(structs.png, structs.info, &state)) throw InputError(name, 0, 0, state.message);

  if (state.width < 1 || state.height < 1 || state.width > static_cast<png_uint_32>(kMaxImageSide) ||
      state.height > static_cast<png_uint_32>(kMaxImageSide)) {
    throw InputError(name, 0, 0, size_limit_message(state.width, state.height));
  }
  const std::uint64_t raw_bytes_lower_bound = std::uint64_t{state.width} * state.height *
                                              static_cast<std::uint64_t>(state.bit_depth) *
                                              static_cast<std::uint64_t>(state.channels) / 8;
  const std::uint64_t remaining = state.size - state.position;
  if (raw_bytes_lower_bound > remaining * kMaxDeflateRatio + kDeflateSlackBytes) {
    throw InputError(name, 0, 0,
                     "truncated PNG data: " + std::to_string(remaining) +
                         " bytes cannot hold a " + std::to_string(state.width) + "x" +
                         std::to_string(state.height) + " image");
  }

  Image image(static_cast<int>(state.width), static_cast<int>(state.height), PixelFormat::kRgba8);
  std::vector<png_bytep> rows(state.height);
  for (png_uint_32 y = 0; y < state.height; ++y) rows[y] = image.row(static_cast<int>(y));

  if (!read_pixels(structs.png, structs.info, rows.data(), &state)) {
    throw InputError(name, 0, 0, state.message);
  }
  return image;
}

Image read_png(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const std::string reason = os_error(errno);  // before any allocation can disturb errno
    throw InputError(path, 0, 0, "cannot open: " + reason);
  }

  // Closes the descriptor on every exit, including the throws below.
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};

  struct stat info {};
  if (::fstat(fd, &info) != 0) {
    const std::string reason = os_error(errno);
    throw InputError(path, 0, 0, "cannot open: " + reason);
  }
  if (S_ISDIR(info.st_mode)) throw InputError(path, 0, 0, "cannot open: " + os_error(EISDIR));
  const std::string too_large = "file is larger than the " +
                                std::to_string(kMaxPngFileBytes >> 20) + " MiB limit for PNG files";
  if (S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > kMaxPngFileBytes) {
    throw InputError(path, 0, 0, too_large);
  }

  // Read until end of file rather than trusting st_size, which is 0 for pipes and may
  // change while we read; the cap is enforced on what actually arrives.
  std::vector<std::uint8_t> bytes;
  constexpr std::size_t kChunk = 1 << 16;
  // One chunk beyond st_size leaves room for the read that reports end of file.
  if (S_ISREG(info.st_mode)) bytes.reserve(static_cast<std::size_t>(info.st_size) + kChunk);
  for (;;) {
    const std::size_t old_size = bytes.size();
    bytes.resize(old_size + kChunk);
    const ssize_t n = ::read(fd, bytes.data() + old_size, kChunk);
    if (n < 0) {
      if (errno == EINTR) {
        bytes.resize(old_size);
        continue;
      }
      const std::string reason = os_error(errno);
      throw InputError(path, 0, 0, "cannot read: " + reason);
    }
    bytes.resize(old_size + static_cast<std::size_t>(n));
    if (n == 0) break;
    if (bytes.size() > kMaxPngFileBytes) throw InputError(path, 0, 0, too_large);
  }
  return decode_png(bytes.data(), bytes.size(), path);
}

}  // namespace softlight
