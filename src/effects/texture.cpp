// Texture storage, mip chain construction, level of detail and sampling (GL 2.1
// sections 3.8.8 and 3.8.9). File decoding lives in texture_load.cpp.
#include "softlight/texture.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "softlight/error.hpp"
#include "texture_rgba8.hpp"

namespace softlight {

namespace {

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
    throw LimitError("texture size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 1.." + std::to_string(kMaxTextureSide) + " per side");
  }
  if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxTextureTexels) {
    throw LimitError("texture size " + std::to_string(width) + "x" + std::to_string(height) +
                     " exceeds the limit of " + std::to_string(kMaxTextureTexels) + " texels");
  }
}

// One destination texel's footprint along one axis: source texels first..first+count-1
// with weights summing to 1.
struct AxisTap {
  int first = 0;
  int count = 0;
  float weight[4] = {0, 0, 0, 0};
};

// Destination texel i of a level `dst` texels long covers the source interval
// [i r, (i + 1) r), r = src / dst, in source texel units (both levels span the same
// [0, 1] coordinate range). Its weights are the overlap of each source texel with that
// interval, divided by r: an exact box filter. For src = 2 dst that is (1/2, 1/2); for
// odd src (dst = floor(src / 2), so 2 < r <= 3) the footprint touches 3 or 4 texels.
// Every source texel's weights over all destinations sum to 1 / r, so each level's
// mean equals the previous level's.
std::vector<AxisTap> axis_taps(int src, int dst) {
  std::vector<AxisTap> taps(static_cast<std::size_t>(dst));
  const double ratio = static_cast<double>(src) / dst;
  for (int i = 0; i < dst; ++i) {
    const double lo = i * ratio, hi = (i + 1) * ratio;
    AxisTap& tap = taps[static_cast<std::size_t>(i)];
    tap.first = static_cast<int>(std::floor(lo));
    const int last = std::min(src - 1, static_cast<int>(std::ceil(hi)) - 1);
    // r <= 3, so the footprint touches at most 4 texels; the bound is for rounding.
    tap.count = std::min(last - tap.first + 1, 4);
    for (int k = 0; k < tap.count; ++k) {
      const double a = std::max(lo, static_cast<double>(tap.first + k));
      const double b = std::min(hi, static_cast<double>(tap.first + k + 1));
      tap.weight[k] = static_cast<float>((b - a) / ratio);
    }
  }
  return taps;
}

void downsample(const Vec4* src, int src_w, int src_h, Vec4* dst, int dst_w, int dst_h) {
  if (src_w == 2 * dst_w && src_h == 2 * dst_h) {
    // Even sizes (every level of a power-of-two texture): the 2x2 mean, the same
    // weights as below without the tables.
    for (int y = 0; y < dst_h; ++y) {
      const Vec4* row0 = src + static_cast<std::size_t>(2 * y) * src_w;
      const Vec4* row1 = row0 + src_w;
      Vec4* out = dst + static_cast<std::size_t>(y) * dst_w;
      for (int x = 0; x < dst_w; ++x) {
        out[x] = ((row0[2 * x] + row0[2 * x + 1]) * 0.5f + (row1[2 * x] + row1[2 * x + 1]) * 0.5f) * 0.5f;
      }
    }
    return;
  }
  const std::vector<AxisTap> x_taps = axis_taps(src_w, dst_w);
  const std::vector<AxisTap> y_taps = axis_taps(src_h, dst_h);
  for (int y = 0; y < dst_h; ++y) {
    const AxisTap& ty = y_taps[static_cast<std::size_t>(y)];
    for (int x = 0; x < dst_w; ++x) {
      const AxisTap& tx = x_taps[static_cast<std::size_t>(x)];
      Vec4 sum{0, 0, 0, 0};
      for (int j = 0; j < ty.count; ++j) {
        const Vec4* row = src + static_cast<std::size_t>(ty.first + j) * src_w + tx.first;
        Vec4 row_sum{0, 0, 0, 0};
        for (int k = 0; k < tx.count; ++k) row_sum = row_sum + row[k] * tx.weight[k];
        sum = sum + row_sum * ty.weight[j];
      }
      dst[static_cast<std::size_t>(y) * dst_w + x] = sum;
    }
  }
}

// ---- Sampling -------------------------------------------------------------------
//
// Coordinates are first reduced to a small canonical range that the wrap mode maps the
// same way (repeat: [0, 1], mirrored repeat: [0, 2], clamp: [-1, 2]), which keeps every
// later integer small and turns NaN into 0; then each level scales them by its size.

struct LevelRef {
  const Vec4* texels;
  int width, height;
  float fwidth, fheight;
};

struct Setup {
  std::array<LevelRef, kMaxTextureLevels> levels;
  int last_level;  // q in GL's notation
  float c;         // lambda <= c: magnification
  TextureWrap wrap_s, wrap_t;
  TextureFilter min_filter;
  bool mag_linear;
};

Setup make_setup(const Texture& texture, const SamplerState& sampler) {
  Setup setup{};
  for (int i = 0; i < texture.level_count(); ++i) {
    const TextureLevel level = texture.level(i);
    setup.levels[static_cast<std::size_t>(i)] = {level.texels, level.width, level.height,
                                                 static_cast<float>(level.width),
                                                 static_cast<float>(level.height)};
  }
  setup.last_level = texture.level_count() - 1;
  setup.wrap_s = sampler.wrap_s;
  setup.wrap_t = sampler.wrap_t;
  setup.min_filter = sampler.min_filter;
  setup.mag_linear = sampler.mag_filter == TextureFilter::kLinear ||
                     sampler.mag_filter == TextureFilter::kLinearMipmapNearest ||
                     sampler.mag_filter == TextureFilter::kLinearMipmapLinear;
  setup.c = setup.mag_linear && (sampler.min_filter == TextureFilter::kNearestMipmapNearest ||
                                 sampler.min_filter == TextureFilter::kNearestMipmapLinear)
                ? 0.5f
                : 0.0f;
  return setup;
}

// Keeps x in [lo, hi]; NaN becomes lo.
inline float clamp_finite(float x, float lo, float hi) {
  x = x >= lo ? x : lo;
  return x <= hi ? x : hi;
}

inline float reduce(float s, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::kRepeat:
      return clamp_finite(s - std::floor(s), 0.0f, 1.0f);
    case TextureWrap::kMirroredRepeat:
      return clamp_finite(s - 2.0f * std::floor(s * 0.5f), 0.0f, 2.0f);
    case TextureWrap::kClampToEdge:
      break;
  }
  return clamp_finite(s, -1.0f, 2.0f);
}

// Maps an index of the reduced range (repeat: -1..n, mirrored: -1..2n, clamp: -n-1..2n)
// to 0..n-1.
inline int wrap_index(int i, int n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::kRepeat:
      if (i < 0) return i + n;
      return i >= n ? i - n : i;
    case TextureWrap::kMirroredRepeat: {
      const int period = 2 * n;
      const int m = i < 0 ? i + period : (i >= period ? i - period : i);
      return m < n ? m : period - 1 - m;
    }
    case TextureWrap::kClampToEdge:
      break;
  }
  return i < 0 ? 0 : (i >= n ? n - 1 : i);
}

// floor() as an int for |x| < 2^31, which the reduced coordinates scaled by a level's
// size (at most 3 * kMaxTextureSide) and lambda always are: truncation rounds towards
// zero, so a negative non-integer needs one less. Cheaper than std::floor plus a
// conversion on SSE2, which has no rounding instruction.
inline int floor_int(float x) {
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

inline Vec4 fetch(const LevelRef& level, int x, int y) { return level.texels[y * level.width + x]; }

// The wrap modes as template arguments: sample_batch picks one of the nine pairs once
// per call, so the per-texel index arithmetic has no mode switch in it.
template <TextureWrap kS, TextureWrap kT>
struct WrapPair {
  static constexpr TextureWrap s = kS;
  static constexpr TextureWrap t = kT;
};

template <class Wrap>
inline Vec4 sample_nearest(const LevelRef& level, float s, float t) {
  const int x = wrap_index(floor_int(s * level.fwidth), level.width, Wrap::s);
  const int y = wrap_index(floor_int(t * level.fheight), level.height, Wrap::t);
  return fetch(level, x, y);
}

template <class Wrap>
inline Vec4 sample_linear(const LevelRef& level, float s, float t) {
  const float x = s * level.fwidth - 0.5f;
  const float y = t * level.fheight - 0.5f;
  const int i = floor_int(x), j = floor_int(y);
  const float alpha = x - static_cast<float>(i), beta = y - static_cast<float>(j);
  const int i0 = wrap_index(i, level.width, Wrap::s);
  const int i1 = wrap_index(i + 1, level.width, Wrap::s);
  const int j0 = wrap_index(j, level.height, Wrap::t);
  const int j1 = wrap_index(j + 1, level.height, Wrap::t);
  const Vec4 bottom = fetch(level, i0, j0) * (1.0f - alpha) + fetch(level, i1, j0) * alpha;
  const Vec4 top = fetch(level, i0, j1) * (1.0f - alpha) + fetch(level, i1, j1) * alpha;
  return bottom * (1.0f - beta) + top * beta;
}

template <class Wrap>
inline Vec4 sample_level(const LevelRef& level, bool linear, float s, float t) {
  return linear ? sample_linear<Wrap>(level, s, t) : sample_nearest<Wrap>(level, s, t);
}

// One texel lookup with GL 2.1 section 3.8.8's level selection. `s` and `t` are
// already reduced.
template <class Wrap>
inline Vec4 sample_one(const Setup& setup, float s, float t, float lambda) {
  const float q = static_cast<float>(setup.last_level);
  lambda = clamp_finite(lambda, 0.0f, q + 1.0f);
  if (lambda <= setup.c) return sample_level<Wrap>(setup.levels[0], setup.mag_linear, s, t);
  switch (setup.min_filter) {
    case TextureFilter::kNearest:
      return sample_nearest<Wrap>(setup.levels[0], s, t);
    case TextureFilter::kLinear:
      return sample_linear<Wrap>(setup.levels[0], s, t);
    case TextureFilter::kNearestMipmapNearest:
    case TextureFilter::kLinearMipmapNearest: {
      // d = ceil(lambda + 1/2) - 1 for lambda > 1/2, else 0; at most q.
      int d = lambda <= 0.5f ? 0 : -floor_int(-(lambda + 0.5f)) - 1;
      d = std::min(d, setup.last_level);
      return sample_level<Wrap>(setup.levels[static_cast<std::size_t>(d)],
                                setup.min_filter == TextureFilter::kLinearMipmapNearest, s, t);
    }
    case TextureFilter::kNearestMipmapLinear:
    case TextureFilter::kLinearMipmapLinear: {
      const bool linear = setup.min_filter == TextureFilter::kLinearMipmapLinear;
      if (lambda >= q) {
        return sample_level<Wrap>(setup.levels[static_cast<std::size_t>(setup.last_level)], linear, s, t);
      }
      const int d = floor_int(lambda);
      const float weight = lambda - static_cast<float>(d);
      const Vec4 lower = sample_level<Wrap>(setup.levels[static_cast<std::size_t>(d)], linear, s, t);
      const Vec4 upper = sample_level<Wrap>(setup.levels[static_cast<std::size_t>(d + 1)], linear, s, t);
      return lower * (1.0f - weight) + upper * weight;
    }
  }
  return sample_linear<Wrap>(setup.levels[0], s, t);
}

// The batch loop for one wrap pair. Coordinates are reduced once per pixel (not per
// level), then sampled.
template <class Wrap>
void sample_span(const Setup& setup, int count, const float* u, const float* v, const float* lod,
                 const TexelBatch& out) {
  for (int i = 0; i < count; ++i) {
    const float s = reduce(u[i], Wrap::s);
    const float t = reduce(v[i], Wrap::t);
    const Vec4 texel = sample_one<Wrap>(setup, s, t, lod != nullptr ? lod[i] : 0.0f);
    out.r[i] = texel.x;
    out.g[i] = texel.y;
    out.b[i] = texel.z;
    out.a[i] = texel.w;
  }
}

template <TextureWrap kS>
void sample_span_t(const Setup& setup, int count, const float* u, const float* v, const float* lod,
                   const TexelBatch& out) {
  switch (setup.wrap_t) {
    case TextureWrap::kRepeat:
      return sample_span<WrapPair<kS, TextureWrap::kRepeat>>(setup, count, u, v, lod, out);
    case TextureWrap::kClampToEdge:
      return sample_span<WrapPair<kS, TextureWrap::kClampToEdge>>(setup, count, u, v, lod, out);
    case TextureWrap::kMirroredRepeat:
      return sample_span<WrapPair<kS, TextureWrap::kMirroredRepeat>>(setup, count, u, v, lod, out);
  }
}

void sample_span_any(const Setup& setup, int count, const float* u, const float* v, const float* lod,
                     const TexelBatch& out) {
  switch (setup.wrap_s) {
    case TextureWrap::kRepeat:
      return sample_span_t<TextureWrap::kRepeat>(setup, count, u, v, lod, out);
    case TextureWrap::kClampToEdge:
      return sample_span_t<TextureWrap::kClampToEdge>(setup, count, u, v, lod, out);
    case TextureWrap::kMirroredRepeat:
      return sample_span_t<TextureWrap::kMirroredRepeat>(setup, count, u, v, lod, out);
  }
}

inline float lod_from_derivatives(float w, float h, float q_plus_one, float dudx, float dvdx, float dudy,
                                  float dvdy, float bias) {
  // Written with comparisons so that NaN derivatives drop out.
  float rho = 0.0f;
  const float scaled[4] = {std::fabs(dudx) * w, std::fabs(dvdx) * h, std::fabs(dudy) * w,
                           std::fabs(dvdy) * h};
  for (float value : scaled) rho = value > rho ? value : rho;
  if (!(rho > 0.0f)) return 0.0f;
  return clamp_finite(std::log2(rho) + bias, 0.0f, q_plus_one);
}

constexpr Vec4 kEmptyTexel{0.0f, 0.0f, 0.0f, 1.0f};

}  // namespace

int texture_level_count(int width, int height) {
  int side = std::max(width, height);
  int count = 1;
  while (side > 1) {
    side /= 2;
    ++count;
  }
  return count;
}

Texture::Texture(const TextureImage& base, TextureBaseFormat format) {
  check_size(base.width, base.height);
  const std::size_t count = static_cast<std::size_t>(base.width) * base.height;
  if (base.texels.size() != count) {
    throw InputError("texture image " + std::to_string(base.width) + "x" + std::to_string(base.height) +
                     " needs " + std::to_string(count) + " texels, got " +
                     std::to_string(base.texels.size()));
  }
  format_ = format;
  level_count_ = texture_level_count(base.width, base.height);
  std::size_t total = 0;
  int w = base.width, h = base.height;
  for (int i = 0; i < level_count_; ++i) {
    levels_[static_cast<std::size_t>(i)] = {w, h, total};
    total += static_cast<std::size_t>(w) * h;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  texels_.resize(total);
  std::copy(base.texels.begin(), base.texels.end(), texels_.begin());
  for (int i = 1; i < level_count_; ++i) {
    const LevelInfo& src = levels_[static_cast<std::size_t>(i - 1)];
    const LevelInfo& dst = levels_[static_cast<std::size_t>(i)];
    downsample(texels_.data() + src.offset, src.width, src.height, texels_.data() + dst.offset, dst.width,
               dst.height);
  }
}

Texture Texture::from_levels(const std::vector<TextureImage>& levels, TextureBaseFormat format) {
  if (levels.empty()) throw InputError("a texture needs at least one level");
  const TextureImage& base = levels[0];
  check_size(base.width, base.height);
  const int full_count = texture_level_count(base.width, base.height);
  if (static_cast<int>(levels.size()) > full_count) {
    throw InputError("a " + std::to_string(base.width) + "x" + std::to_string(base.height) +
                     " texture has at most " + std::to_string(full_count) + " levels, got " +
                     std::to_string(levels.size()));
  }
  Texture texture;
  texture.format_ = format;
  std::size_t total = 0;
  int w = base.width, h = base.height;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const TextureImage& level = levels[i];
    if (level.width != w || level.height != h) {
      throw InputError("texture level " + std::to_string(i) + " is " + std::to_string(level.width) + "x" +
                       std::to_string(level.height) + "; expected " + std::to_string(w) + "x" +
                       std::to_string(h));
    }
    const std::size_t count = static_cast<std::size_t>(w) * h;
    if (level.texels.size() != count) {
      throw InputError("texture level " + std::to_string(i) + " needs " + std::to_string(count) +
                       " texels, got " + std::to_string(level.texels.size()));
    }
    texture.levels_[i] = {w, h, total};
    total += count;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  texture.texels_.reserve(total);
  for (const TextureImage& level : levels) {
    texture.texels_.insert(texture.texels_.end(), level.texels.begin(), level.texels.end());
  }
  texture.level_count_ = static_cast<int>(levels.size());
  return texture;
}

Texture texture_from_rgba8(const std::uint8_t* pixels, int width, int height, ColorSpace color_space) {
  check_size(width, height);
  TextureImage base;
  base.width = width;
  base.height = height;
  base.texels.resize(static_cast<std::size_t>(width) * height);
  // 256-entry tables: the decode is exact per 8-bit value and costs a lookup.
  float to_float[256];
  for (int i = 0; i < 256; ++i) {
    const float value = static_cast<float>(i) / 255.0f;
    to_float[i] = color_space == ColorSpace::kSrgb ? srgb_decode(value) : value;
  }
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = pixels + static_cast<std::size_t>(height - 1 - y) * width * 4;
    Vec4* out = base.texels.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = row + 4 * x;
      out[x] = {to_float[p[0]], to_float[p[1]], to_float[p[2]], static_cast<float>(p[3]) / 255.0f};
    }
  }
  return Texture(base, TextureBaseFormat::kRgba);
}

Texture Texture::from_image(const Image& image, ColorSpace color_space) {
  if (image.empty()) throw InputError("cannot make a texture from an empty image");
  check_size(image.width(), image.height());
  if (image.format() == PixelFormat::kRgba8) {
    return texture_from_rgba8(image.data(), image.width(), image.height(), color_space);
  }
  TextureImage base;
  base.width = image.width();
  base.height = image.height();
  base.texels.resize(static_cast<std::size_t>(base.width) * base.height);
  const bool srgb = color_space == ColorSpace::kSrgb;
  for (int y = 0; y < base.height; ++y) {
    for (int x = 0; x < base.width; ++x) {
      Vec4 p = image.pixel(x, base.height - 1 - y);
      if (srgb) p = {srgb_decode(p.x), srgb_decode(p.y), srgb_decode(p.z), p.w};
      base.texels[static_cast<std::size_t>(y) * base.width + x] = p;
    }
  }
  return Texture(base, TextureBaseFormat::kRgba);
}

float texture_lod(const Texture& texture, float dudx, float dvdx, float dudy, float dvdy, float bias) {
  if (texture.empty()) return 0.0f;
  return lod_from_derivatives(static_cast<float>(texture.width()), static_cast<float>(texture.height()),
                              static_cast<float>(texture.level_count()), dudx, dvdx, dudy, dvdy, bias);
}

void texture_lod_batch(const Texture& texture, int count, const float* dudx, const float* dvdx,
                       const float* dudy, const float* dvdy, float bias, float* lod) {
  if (texture.empty()) {
    std::fill(lod, lod + std::max(count, 0), 0.0f);
    return;
  }
  const float w = static_cast<float>(texture.width());
  const float h = static_cast<float>(texture.height());
  const float top = static_cast<float>(texture.level_count());
  for (int i = 0; i < count; ++i) {
    lod[i] = lod_from_derivatives(w, h, top, dudx[i], dvdx[i], dudy[i], dvdy[i], bias);
  }
}

Vec4 sample(const Texture& texture, Vec2 uv, const SamplerState& sampler, float lod) {
  if (texture.empty()) return kEmptyTexel;
  // A batch of one, so the scalar and batch results are the same computation.
  Vec4 texel;
  sample_span_any(make_setup(texture, sampler), 1, &uv.x, &uv.y, &lod,
                  TexelBatch{&texel.x, &texel.y, &texel.z, &texel.w});
  return texel;
}

void sample_batch(const Texture& texture, const SamplerState& sampler, int count, const float* u,
                  const float* v, const float* lod, const TexelBatch& out) {
  if (texture.empty()) {
    for (int i = 0; i < count; ++i) {
      out.r[i] = kEmptyTexel.x;
      out.g[i] = kEmptyTexel.y;
      out.b[i] = kEmptyTexel.z;
      out.a[i] = kEmptyTexel.w;
    }
    return;
  }
  sample_span_any(make_setup(texture, sampler), count, u, v, lod, out);
}

}  // namespace softlight
