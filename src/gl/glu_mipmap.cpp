// GLU 1.3 section 3: gluScaleImage, gluBuild1DMipmaps and gluBuild2DMipmaps. Images are
// read with the GL unpack state and (gluScaleImage) written with the pack state, in any
// format and type glTexImage accepts; the mipmap builders hand each level to
// glTexImage1D/2D as tightly packed data of the caller's format and type.
//
// Filtering works on normalized values (GL 2.1 table 2.9: the value an integer
// component stands for), so an image scaled from one type to another keeps its
// meaning, and values are rounded to the nearest one the output type holds. Each
// output pixel is the
// area-weighted average of the source pixels under a box centred where the output
// pixel's centre maps to, as wide as one output pixel measured in source pixels but
// never narrower than one source pixel: shrinking is a box filter, magnifying is
// linear interpolation between source pixel centres, the two rules GLU gives. The box
// is cut at the image's edges (the weights are renormalized). Halving a level is the
// same filter at a ratio of 2: the average of each 2x2 block (2x1 in a one-pixel-wide
// dimension).
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

#include "gl/api.hpp"
#include "gl/pixel_formats.hpp"

namespace softlight::gl::api {

namespace {

// An image as doubles: width * height pixels of `components` stored values each, rows
// bottom to top.
struct Image {
  int width = 0, height = 0, components = 0;
  std::vector<double> values;
};

// The pixel store parameters in the order ClientImageLayout takes them.
constexpr GLenum kPack[6] = {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST,   GL_PACK_ROW_LENGTH,
                             GL_PACK_SKIP_ROWS,  GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT};
constexpr GLenum kUnpack[6] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST,   GL_UNPACK_ROW_LENGTH,
                               GL_UNPACK_SKIP_ROWS,  GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT};

// The pack or unpack state of the current context; GL's initial values without one.
void pixel_store(bool pack, int store[6]) {
  const int initial[6] = {0, 0, 0, 0, 0, 4};
  for (int i = 0; i < 6; ++i) {
    GLint v = initial[i];
    ::glGetIntegerv(pack ? kPack[i] : kUnpack[i], &v);
    store[i] = v;
  }
}

// The largest value of an integer type (2^b - 1 of table 2.9), 0 for GL_FLOAT.
double type_max(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 255.0;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 65535.0;
    case GL_UNSIGNED_INT: case GL_INT: return 4294967295.0;
    default: return 0.0;
  }
}
bool is_signed(GLenum type) { return type == GL_BYTE || type == GL_SHORT || type == GL_INT; }

double to_normalized(GLenum type, double raw) {
  const double m = type_max(type);
  if (m == 0) return raw;
  return is_signed(type) ? (2 * raw + 1) / m : raw / m;
}
double from_normalized(GLenum type, double v) {
  const double m = type_max(type);
  if (m == 0) return v;
  return is_signed(type) ? (m * v - 1) / 2 : m * v;
}

Image read_image(const int store[6], int width, int height, GLenum format, GLenum type, const void* data) {
  Image im{width, height, format_components(format), {}};
  const ClientImageLayout l = client_image_layout(store, width, format, type);
  im.values.resize(std::size_t(width) * std::size_t(height) * std::size_t(im.components));
  const unsigned char* base = static_cast<const unsigned char*>(data) + l.first_byte;
  double* out = im.values.data();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < im.components; ++k)
        *out++ = to_normalized(type, read_raw_component(base + std::size_t(y) * l.row_bytes +
                                                            std::size_t(x) * l.group_bytes +
                                                            std::size_t(k) * l.component_bytes,
                                                        type, l.swap));
  return im;
}

void write_image(const int store[6], const Image& im, GLenum format, GLenum type, void* data) {
  const ClientImageLayout l = client_image_layout(store, im.width, format, type);
  unsigned char* base = static_cast<unsigned char*>(data) + l.first_byte;
  const double* in = im.values.data();
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int k = 0; k < im.components; ++k)
        write_raw_component(base + std::size_t(y) * l.row_bytes + std::size_t(x) * l.group_bytes +
                                std::size_t(k) * l.component_bytes,
                            type, l.swap, from_normalized(type, *in++));
}

// The source pixels and weights (summing to 1) of each of `out` pixels along one axis
// of `in` pixels, as the header describes.
struct Taps {
  std::vector<std::size_t> first;  // per output pixel, index into source/weight
  std::vector<int> source;
  std::vector<double> weight;
};

Taps taps(int in, int out) {
  Taps t;
  const double ratio = double(in) / out;
  const double half = std::max(ratio, 1.0) / 2;
  for (int i = 0; i < out; ++i) {
    t.first.push_back(t.source.size());
    const double centre = (i + 0.5) * ratio;
    const double low = std::max(centre - half, 0.0), high = std::min(centre + half, double(in));
    const std::size_t start = t.source.size();
    double total = 0;
    for (int k = static_cast<int>(std::floor(low)); k < in && k < high; ++k) {
      const double w = std::min(high, k + 1.0) - std::max(low, double(k));
      if (w <= 0) continue;
      t.source.push_back(k);
      t.weight.push_back(w);
      total += w;
    }
    for (std::size_t j = start; j < t.weight.size(); ++j) t.weight[j] /= total;
  }
  t.first.push_back(t.source.size());
  return t;
}

// Separable: rows first, then columns.
Image scale(const Image& in, int width, int height) {
  if (in.width == width && in.height == height) return in;
  const int n = in.components;
  const Taps tx = taps(in.width, width), ty = taps(in.height, height);
  std::vector<double> rows(std::size_t(width) * std::size_t(in.height) * std::size_t(n), 0.0);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < width; ++x)
      for (std::size_t j = tx.first[std::size_t(x)]; j < tx.first[std::size_t(x) + 1]; ++j)
        for (int k = 0; k < n; ++k)
          rows[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(n) + std::size_t(k)] +=
              tx.weight[j] *
              in.values[(std::size_t(y) * std::size_t(in.width) + std::size_t(tx.source[j])) * std::size_t(n) +
                        std::size_t(k)];
  Image out{width, height, n, std::vector<double>(std::size_t(width) * std::size_t(height) * std::size_t(n), 0.0)};
  for (int y = 0; y < height; ++y)
    for (std::size_t j = ty.first[std::size_t(y)]; j < ty.first[std::size_t(y) + 1]; ++j)
      for (std::size_t i = 0; i < std::size_t(width) * std::size_t(n); ++i)
        out.values[std::size_t(y) * std::size_t(width) * std::size_t(n) + i] +=
            ty.weight[j] * rows[std::size_t(ty.source[j]) * std::size_t(width) * std::size_t(n) + i];
  return out;
}

bool legal(GLenum format, GLenum type) { return format_components(format) != 0 && type_bytes(type) != 0; }

// The power of two nearest to v (the larger one when v is halfway between two), at
// most `limit` (itself a power of two).
int nearest_power_of_two(int v, int limit) {
  int p = 1;
  while (p * 2 <= v) p *= 2;
  if (v - p >= 2 * p - v && p < limit) p *= 2;  // at or past halfway to the next one
  return std::min(p, limit);
}

// Specifies every level of a mipmap from `level0` (already power-of-two sized):
// level 0 as it is, each next one halved from the one before, down to 1 x 1 (1 wide
// for a 1D texture), with glTexImage1D or 2D. The unpack state is set to tightly
// packed data around the calls and restored after.
GLint specify_levels(int dims, GLenum target, GLint internal_format, Image level, GLenum format, GLenum type) {
  // Restores the caller's unpack state however this returns.
  struct SavedUnpack {
    int store[6];
    SavedUnpack() { pixel_store(false, store); }
    ~SavedUnpack() {
      for (int i = 0; i < 6; ++i) ::glPixelStorei(kUnpack[i], store[i]);
    }
  } saved;
  const int packed[6] = {0, 0, 0, 0, 0, 1};
  for (int i = 0; i < 6; ++i) ::glPixelStorei(kUnpack[i], packed[i]);
  std::vector<unsigned char> bytes;
  for (int i = 0;; ++i) {
    bytes.assign(std::size_t(level.width) * std::size_t(level.height) * std::size_t(level.components) *
                     std::size_t(type_bytes(type)),
                 0);
    write_image(packed, level, format, type, bytes.data());
    if (dims == 1)
      ::glTexImage1D(target, i, internal_format, level.width, 0, format, type, bytes.data());
    else
      ::glTexImage2D(target, i, internal_format, level.width, level.height, 0, format, type, bytes.data());
    if (level.width == 1 && level.height == 1) break;
    // The next level is made from this one as the caller's type holds it.
    level = read_image(packed, level.width, level.height, format, type, bytes.data());
    level = scale(level, std::max(1, level.width / 2), std::max(1, level.height / 2));
  }
  return 0;
}

GLint build_mipmaps(int dims, GLenum target, GLint internal_format, GLsizei width, GLsizei height, GLenum format,
                    GLenum type, const void* data) {
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  if (!legal(format, type)) return GLU_INVALID_ENUM;
  if (!data) return GLU_INVALID_VALUE;
  GLint max_size = kMaxTextureSide;
  ::glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  int w = nearest_power_of_two(width, max_size), h = dims == 1 ? 1 : nearest_power_of_two(height, max_size);
  // Halve both sides until the image is one GL accepts (what GL_PROXY_TEXTURE_2D would
  // answer for it).
  while (std::size_t(w) * std::size_t(h) > kMaxTextureTexels) {
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  int store[6];
  pixel_store(false, store);
  // The images are held as doubles; running out of memory for them is GLU's error.
  try {
    const Image source = read_image(store, width, height, format, type, data);
    return specify_levels(dims, target, internal_format, scale(source, w, h), format, type);
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
}

}  // namespace

GLint gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void* dataIn, GLsizei wOut,
                    GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (!legal(format, typeIn) || !legal(format, typeOut)) return GLU_INVALID_ENUM;
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  if (!dataIn || !dataOut) return GLU_INVALID_VALUE;
  int unpack[6], pack[6];
  pixel_store(false, unpack);
  pixel_store(true, pack);
  try {
    write_image(pack, scale(read_image(unpack, wIn, hIn, format, typeIn, dataIn), wOut, hOut), format, typeOut,
                dataOut);
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  return 0;
}

GLint gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                        const void* data) {
  return build_mipmaps(1, target, internalFormat, width, 1, format, type, data);
}

GLint gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format,
                        GLenum type, const void* data) {
  return build_mipmaps(2, target, internalFormat, width, height, format, type, data);
}

}  // namespace softlight::gl::api
