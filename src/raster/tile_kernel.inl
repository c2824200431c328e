// The tile stage: for one screen tile, load the target, resolve visibility (depth and
// the covering triangle of every pixel), shade each visible pixel once, and store.
// Compiled once per instruction set inside namespace SOFTLIGHT_ISA (tile_isa.cpp); the
// pipeline picks one at run time. Loops over pixels are written for the vectorizer.

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "raster/pipeline_internal.hpp"
#include "raster/shadow_lookup.hpp"

namespace softlight::raster::SOFTLIGHT_ISA {

namespace {

// Scales (x, y, z) to length `sign` (+1 or -1); a zero, infinite or NaN vector (which
// extreme projective matrices can interpolate) becomes 0. Branch-free for the vectorizer.
[[gnu::always_inline]] inline void unit_or_zero(float& x, float& y, float& z, float sign) {
  const float len2 = x * x + y * y + z * z;
  const bool ok = len2 > 0.0f && len2 <= 3.4028235e38f;
  const float inv = sign / std::sqrt(ok ? len2 : 1.0f);
  x = ok ? x * inv : 0.0f;
  y = ok ? y * inv : 0.0f;
  z = ok ? z * inv : 0.0f;
}

template <DepthTest kFunc>
[[gnu::always_inline]] inline bool depth_passes(float z, float stored) {
  if constexpr (kFunc == DepthTest::kNever) return false;
  if constexpr (kFunc == DepthTest::kLess) return z < stored;
  if constexpr (kFunc == DepthTest::kEqual) return z == stored;
  if constexpr (kFunc == DepthTest::kLessEqual) return z <= stored;
  if constexpr (kFunc == DepthTest::kGreater) return z > stored;
  if constexpr (kFunc == DepthTest::kNotEqual) return z != stored;
  if constexpr (kFunc == DepthTest::kGreaterEqual) return z >= stored;
  return true;
}

// A triangle's coverage and depth over the rows py0..py1, columns px0..px1 of the
// tile at (x0, y0) (screen pixels; the ranges already clipped to the tile), in chunks
// of 16 pixels aligned in the tile row, so every loop has a fixed trip count and
// vectorizes without remainder; lanes outside [px0, px1] keep what they hold.
// Branch-free per pixel (selects for the writes). T is the type the edge values are
// evaluated in: int32 when every value over the chunks fits (small triangles, 16
// lanes per AVX-512 register), else int64; the values, and so the picture, are the same.
template <DepthTest kFunc, bool kTest, bool kWrite, class T>
void cover_rows(const Edges& e, const Record& r, float inv_area, float dz1, float dz2, int px0, int px1, int py0,
                int py1, int x0, int y0, float* __restrict depth, std::uint32_t* __restrict ids,
                std::uint32_t id) {
  const int lx0 = px0 - x0, lx1 = px1 - x0;
  const T s0 = static_cast<T>(e.a[0] * kOne), s1 = static_cast<T>(e.a[1] * kOne), s2 = static_cast<T>(e.a[2] * kOne);
  for (int py = py0; py <= py1; ++py) {
    const std::int64_t sy = std::int64_t(py) * kOne + kHalf;
    float* __restrict drow = depth + (py - y0) * kTileStride;
    std::uint32_t* __restrict irow = ids + (py - y0) * kTileStride;
    for (int cx = lx0 & ~15; cx <= lx1; cx += 16) {
      const std::int64_t sx = std::int64_t(x0 + cx) * kOne + kHalf;
      const T e0 = static_cast<T>(e.a[0] * sx + e.b[0] * sy + e.c[0]);
      const T e1 = static_cast<T>(e.a[1] * sx + e.b[1] * sy + e.c[1]);
      const T e2 = static_cast<T>(e.a[2] * sx + e.b[2] * sy + e.c[2]);
      float* __restrict d = drow + cx;
      std::uint32_t* __restrict id_out = irow + cx;
      for (int j = 0; j < 16; ++j) {
        const T f0 = e0 + s0 * j, f1 = e1 + s1 * j, f2 = e2 + s2 * j;
        const int x = cx + j;
        const bool inside = ((f0 | f1 | f2) >= 0) & (x >= lx0) & (x <= lx1);
        // Depth is affine in screen space. Written as z0 plus weighted differences, a
        // plane of constant depth gives exactly that depth.
        const float z = r.z[0] + (static_cast<float>(f1) * dz1 + static_cast<float>(f2) * dz2) * inv_area;
        const float stored = d[j];
        const bool pass = inside & (!kTest || depth_passes<kFunc>(z, stored));
        if constexpr (kWrite) d[j] = pass ? z : stored;
        id_out[j] = pass ? id : id_out[j];
      }
    }
  }
}

// Whether every edge value over the chunks cover_rows evaluates (the 16-aligned
// columns around px0..px1, rows py0..py1) lies within +-2^29, so that int32 holds the
// values, their steps along a chunk and their sums. An affine function's extremes over
// a rectangle are at its corners.
bool fits_int32(const Edges& e, int px0, int px1, int py0, int py1, int x0) {
  constexpr std::int64_t kLimit = std::int64_t{1} << 29;
  const std::int64_t xs[2] = {std::int64_t(x0 + ((px0 - x0) & ~15)) * kOne + kHalf,
                              std::int64_t(x0 + ((px1 - x0) | 15)) * kOne + kHalf};
  const std::int64_t ys[2] = {std::int64_t(py0) * kOne + kHalf, std::int64_t(py1) * kOne + kHalf};
  for (int k = 0; k < 3; ++k)
    for (std::int64_t x : xs)
      for (std::int64_t y : ys) {
        const std::int64_t v = e.a[k] * x + e.b[k] * y + e.c[k];
        if (v < -kLimit || v > kLimit) return false;
      }
  return true;
}

template <DepthTest kFunc>
void cover(const Edges& e, const Record& r, bool test, bool write, float inv_area, float dz1, float dz2, int px0,
           int px1, int py0, int py1, int x0, int y0, float* depth, std::uint32_t* ids, std::uint32_t id) {
  const bool small = fits_int32(e, px0, px1, py0, py1, x0);
  auto run = [&]<class T>(T) {
    if (!test)
      cover_rows<DepthTest::kAlways, false, false, T>(e, r, inv_area, dz1, dz2, px0, px1, py0, py1, x0, y0, depth,
                                                      ids, id);
    else if (write)
      cover_rows<kFunc, true, true, T>(e, r, inv_area, dz1, dz2, px0, px1, py0, py1, x0, y0, depth, ids, id);
    else
      cover_rows<kFunc, true, false, T>(e, r, inv_area, dz1, dz2, px0, px1, py0, py1, x0, y0, depth, ids, id);
  };
  if (small)
    run(std::int32_t{});
  else
    run(std::int64_t{});
}

using CoverFn = void (*)(const Edges&, const Record&, bool, bool, float, float, float, int, int, int, int, int, int,
                         float*, std::uint32_t*, std::uint32_t);

CoverFn cover_for(DepthTest f) {
  switch (f) {
    case DepthTest::kNever:
      return cover<DepthTest::kNever>;
    case DepthTest::kLess:
      return cover<DepthTest::kLess>;
    case DepthTest::kEqual:
      return cover<DepthTest::kEqual>;
    case DepthTest::kLessEqual:
      return cover<DepthTest::kLessEqual>;
    case DepthTest::kGreater:
      return cover<DepthTest::kGreater>;
    case DepthTest::kNotEqual:
      return cover<DepthTest::kNotEqual>;
    case DepthTest::kGreaterEqual:
      return cover<DepthTest::kGreaterEqual>;
    case DepthTest::kAlways:
      return cover<DepthTest::kAlways>;
  }
  return cover<DepthTest::kAlways>;
}

// 8-bit channel values as floats: colours v * (1 / 255) and their sRGB decoding,
// alpha v / 255 (tabulated once, computed as loading has always computed them).
struct ByteToFloat {
  float linear[256], srgb[256], alpha[256];
  ByteToFloat() {
    for (int v = 0; v < 256; ++v) {
      linear[v] = static_cast<float>(v) * (1.0f / 255.0f);
      srgb[v] = srgb_decode(linear[v]);
      alpha[v] = static_cast<float>(v) / 255.0f;
    }
  }
};

const ByteToFloat& byte_to_float() {
  static const ByteToFloat table;
  return table;
}

// Row y of the tile from an 8-bit target: channel k of pixel x is byte
// in[bpp * x + order[k]] (order[3] < 0: alpha 1), colour channels through `dec`,
// alpha through `alpha`.
void load_row8(const std::uint8_t* __restrict in, int bpp, const int (&order)[4], const float* __restrict dec,
               const float* __restrict alpha, int w, float (*__restrict c)[4]) {
  for (int x = 0; x < w; ++x) {
    const std::uint8_t* p = in + bpp * x;
    c[x][0] = dec[p[order[0]]];
    c[x][1] = dec[p[order[1]]];
    c[x][2] = dec[p[order[2]]];
    c[x][3] = order[3] < 0 ? 1.0f : alpha[p[order[3]]];
  }
}

void load_tile(const TileJob& job, int x0, int y0, int w, int h, TileScratch& ts) {
  const ColorTarget& t = job.target;
  // The cleared rectangle in raster space (everything when clear_rect is empty).
  const WindowRect& cr = job.clear_rect;
  const bool whole = cr.width <= 0 || cr.height <= 0;
  const int cx0 = whole ? 0 : cr.x, cx1 = whole ? t.width : cr.x + cr.width;
  const int cy0 = whole ? 0 : t.height - (cr.y + cr.height), cy1 = whole ? t.height : t.height - cr.y;
  // The tile columns [lx0, lx1) inside the cleared rectangle.
  const int lx0 = std::clamp(cx0 - x0, 0, w), lx1 = std::clamp(cx1 - x0, lx0, w);
  const ByteToFloat& table = byte_to_float();
  const float* dec = t.gamma == Gamma::kSrgb ? table.srgb : table.linear;
  const PixelLayout layout = layout_of(t.format);
  const int bpp = layout.bpp;
  const int(&order)[4] = layout.order;
  const float clear[4] = {job.clear_color_value.x, job.clear_color_value.y, job.clear_color_value.z,
                          job.clear_color_value.w};
  for (int y = 0; y < h; ++y) {
    const int i = y * kTileStride;
    std::fill(ts.id + i, ts.id + i + w, kNoTriangle);
    const bool row_in = y0 + y >= cy0 && y0 + y < cy1;
    // Cleared columns of this row: [a, b).
    const int a = row_in ? lx0 : 0, b = row_in ? lx1 : 0;
    const float* depth_row = job.depth + static_cast<std::size_t>(y0 + y) * t.width + x0;
    float* __restrict depth = ts.depth + i;
    if (job.clear_depth) {
      for (int x = 0; x < w; ++x) depth[x] = x >= a && x < b ? job.clear_depth_value : depth_row[x];
    } else {
      std::memcpy(depth, depth_row, sizeof(float) * static_cast<std::size_t>(w));
    }
    float(*c)[4] = ts.color + i;
    const bool all_cleared = job.clear_color && a == 0 && b == w;
    if (!all_cleared && job.whole_tile) {
      // Loading undoes the store's encoding for 8-bit targets (exact for linear).
      const std::uint8_t* row = t.data + (y0 + y) * t.row_stride;
      if (t.format == TargetFormat::kRgba32f) {
        std::memcpy(c, row + 16 * x0, 16 * static_cast<std::size_t>(w));
        if (t.gamma == Gamma::kSrgb)
          for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k) c[x][k] = srgb_decode(c[x][k]);
      } else {
        load_row8(row + bpp * x0, bpp, order, dec, table.alpha, w, c);
      }
    }
    if (job.clear_color) {
      const int from = all_cleared ? 0 : a, to = all_cleared ? w : b;
      for (int x = from; x < to; ++x)
        for (int k = 0; k < 4; ++k) c[x][k] = clear[k];
    }
  }
}

// Depth only (Frame::depth_only): the tile's depths, cleared or loaded.
void load_depth(const TileJob& job, int x0, int y0, int w, int h, TileScratch& ts) {
  const int width = job.target.width;
  for (int y = 0; y < h; ++y) {
    const float* row = job.depth + static_cast<std::size_t>(y0 + y) * width + x0;
    for (int x = 0; x < w; ++x) {
      ts.id[y * kTileStride + x] = kNoTriangle;
      ts.depth[y * kTileStride + x] = job.clear_depth ? job.clear_depth_value : row[x];
    }
  }
}

// The pixels of a tile row the tile's triangles won (TileJob::whole_tile false), encoded
// as store_tile encodes whole rows.
void store_won_pixels(const TileJob& job, const float (*c)[4], const std::uint32_t* ids, int w,
                      std::uint8_t* row, int x0, bool raw) {
  const ColorTarget& t = job.target;
  for_format(t.format, [&](auto format) {
    constexpr int bpp = layout_of(format).bpp;
    for (int x = 0; x < w; ++x) {
      if (ids[x] == kNoTriangle) continue;
      float v[4] = {c[x][0], c[x][1], c[x][2], c[x][3]};
      if (!raw) gamma_encode(t.gamma, v);
      store_pixel<format>(v, t.clamp && !raw, row + bpp * (x0 + x));
    }
  });
}

void store_tile(const TileJob& job, int x0, int y0, int w, int h, TileScratch& ts) {
  const ColorTarget& t = job.target;
  // Raw: a float target keeps linear light, unclamped (TileJob::float_encoded_store).
  const bool raw = t.format == TargetFormat::kRgba32f && !job.float_encoded_store;
  if (!job.whole_tile) {
    for (int y = 0; y < h; ++y) {
      std::memcpy(job.depth + static_cast<std::size_t>(y0 + y) * t.width + x0, ts.depth + y * kTileStride,
                  sizeof(float) * static_cast<std::size_t>(w));
      store_won_pixels(job, ts.color + y * kTileStride, ts.id + y * kTileStride, w,
                       t.data + (y0 + y) * t.row_stride, x0, raw);
    }
    return;
  }
  if (!raw && t.gamma == Gamma::kSrgb) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) gamma_encode(t.gamma, ts.color[y * kTileStride + x]);
  }
  const bool clamp = t.clamp && !raw;
  for_format(t.format, [&](auto format) {
    constexpr int bpp = layout_of(format).bpp;
    for (int y = 0; y < h; ++y) {
      std::memcpy(job.depth + static_cast<std::size_t>(y0 + y) * t.width + x0, ts.depth + y * kTileStride,
                  sizeof(float) * static_cast<std::size_t>(w));
      const float(*c)[4] = ts.color + y * kTileStride;
      std::uint8_t* __restrict p = t.data + (y0 + y) * t.row_stride + bpp * x0;
      for (int x = 0; x < w; ++x) store_pixel<format>(c[x], clamp, p + bpp * x);
    }
  });
}

// Perspective-correct interpolation as plane equations in pixel coordinates: for a
// triangle with screen-space barycentrics l_i(x, y) (affine), an attribute is
//   f = sum(l_i f_i / w_i) / sum(l_i / w_i),
// a ratio of two affine functions. Up to kMaxAttributes attributes share the
// denominator plane.
constexpr int kMaxAttributes = 16;

struct Planes {
  float q[3];  // sum(l_i / w_i) = q[0] + q[1] x + q[2] y
  float f[kMaxAttributes][3];
  int count;
};

// Barycentric planes of a record: l_i = la[i] x + lb[i] y + lc[i] at pixel centres.
struct Barycentric {
  float la[3], lb[3], lc[3];
};

// Pixel coordinates are taken relative to (ox, oy), the tile's corner, so that the
// planes' constant terms stay small and float evaluation keeps its precision.
Barycentric barycentric_of(const Record& r, int ox, int oy) {
  Barycentric b;
  double x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = r.x[i] / double(kOne) - ox;
    y[i] = r.y[i] / double(kOne) - oy;
  }
  const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  const double inv_area = 1.0 / area;
  for (int q = 0; q < 3; ++q) {
    int a = (q + 1) % 3, c = (q + 2) % 3;
    // E(p) = (xc - xa)(py - ya) - (yc - ya)(px - xa), over the area.
    double ea = -(y[c] - y[a]), eb = (x[c] - x[a]), ec = (y[c] - y[a]) * x[a] - (x[c] - x[a]) * y[a];
    b.la[q] = static_cast<float>(ea * inv_area);
    b.lb[q] = static_cast<float>(eb * inv_area);
    b.lc[q] = static_cast<float>(ec * inv_area);
  }
  return b;
}

// Planes for the attributes at `offsets` (float offsets into VertexOut), in pixel
// coordinates relative to (ox, oy).
void make_planes(const Record& r, int ox, int oy, const int* offsets, int count, Planes& p) {
  const Barycentric b = barycentric_of(r, ox, oy);
  for (int k = 0; k < 3; ++k) p.q[k] = 0.0f;
  const float* lk[3] = {b.la, b.lb, b.lc};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) p.q[k] += lk[k][i] * r.inv_w[i];
  p.count = count;
  for (int a = 0; a < count; ++a) {
    for (int k = 0; k < 3; ++k) p.f[a][k] = 0.0f;
    for (int i = 0; i < 3; ++i) {
      const float v = reinterpret_cast<const float*>(r.v[i])[offsets[a]] * r.inv_w[i];
      for (int k = 0; k < 3; ++k) p.f[a][k] += lk[k][i] * v;
    }
  }
}

// Evaluates the planes for n pixels of row y starting at pixel x0 (centres at +0.5;
// coordinates relative to the planes' origin), writing attribute a of pixel j to
// out[a][j]. Each pixel's value is computed from its own coordinates, never carried
// along the row, so it does not depend on where a run or a tile starts: images are the
// same for every tile size.
// `count` < 0 evaluates every attribute of the planes, else only the first `count`.
void eval_planes(const Planes& p, int x0, int y, int n, float* const* out, int count = -1) {
  const float cy = static_cast<float>(y) + 0.5f;
  float cx[kMaxTileSize], rq[kMaxTileSize];
  for (int j = 0; j < n; ++j) cx[j] = static_cast<float>(x0 + j) + 0.5f;
  const float q_row = p.q[1] * cy + p.q[2];
  for (int j = 0; j < n; ++j) rq[j] = 1.0f / (p.q[0] * cx[j] + q_row);
  const int attributes = count < 0 ? p.count : count;
  for (int a = 0; a < attributes; ++a) {
    const float f_row = p.f[a][1] * cy + p.f[a][2];
    const float fx = p.f[a][0];
    float* __restrict dst = out[a];
    for (int j = 0; j < n; ++j) dst[j] = (fx * cx[j] + f_row) * rq[j];
  }
}

// Texture coordinates of n pixels from the planes' attributes a_u and a_u + 1, with
// their analytic screen-space derivatives: for u = F / Q (both affine in x and y),
// du/dx = (F_x - u Q_x) / Q, and likewise for y.
void eval_uv(const Planes& p, int a_u, int x0, int y, int n, float* __restrict u, float* __restrict v,
             float* __restrict dudx, float* __restrict dvdx, float* __restrict dudy, float* __restrict dvdy) {
  const float cy = static_cast<float>(y) + 0.5f;
  const float q_row = p.q[1] * cy + p.q[2];
  const float* fu = p.f[a_u];
  const float* fv = p.f[a_u + 1];
  const float u_row = fu[1] * cy + fu[2], v_row = fv[1] * cy + fv[2];
  for (int j = 0; j < n; ++j) {
    const float cx = static_cast<float>(x0 + j) + 0.5f;
    const float rq = 1.0f / (p.q[0] * cx + q_row);
    const float uu = (fu[0] * cx + u_row) * rq, vv = (fv[0] * cx + v_row) * rq;
    u[j] = uu;
    v[j] = vv;
    dudx[j] = (fu[0] - uu * p.q[0]) * rq;
    dvdx[j] = (fv[0] - vv * p.q[0]) * rq;
    dudy[j] = (fu[1] - uu * p.q[1]) * rq;
    dvdy[j] = (fv[1] - vv * p.q[1]) * rq;
  }
}

constexpr int kTexPacket = ShadeScratch::kCapacity;

// Samples one map for n pixels into rgba[4][n].
void sample_map(const TextureBinding& b, int n, const float* u, const float* v, const float* dudx,
                const float* dvdx, const float* dudy, const float* dvdy, float (*rgba)[kTexPacket]) {
  // Lambda picks the level, and without mipmaps still decides between the
  // magnification and minification filters.
  float lod[kTexPacket];
  b.texture->lod(n, dudx, dvdx, dudy, dvdy, b.lod_bias, lod);
  b.texture->sample(b.sampler, n, u, v, lod, TexelBatch{rgba[0], rgba[1], rgba[2], rgba[3]});
}

// The texture stage of DrawTextures for n fragments: prim (RGBA, the lit or vertex
// colour, unclamped or clamped), spec (RGB, the colour added after texturing) and the
// fragments' texture coordinates; writes the final colours to out[pixel[j]] (or
// out[j] when pixel is null). `emission` is the material emission that emission maps
// scale (zero for unlit draws).
void texture_fragments(const DrawTextures& t, Vec3 emission, int n, float* const* prim, float* const* spec,
                       const float* u, const float* v, const float* dudx, const float* dvdx, const float* dudy,
                       const float* dvdy, const std::uint16_t* pixel, float (*out)[4]) {
  float tex[4][kTexPacket];
  if (t.emission.on()) {
    sample_map(t.emission, n, u, v, dudx, dvdx, dudy, dvdy, tex);
    const float e[3] = {emission.x, emission.y, emission.z};
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < n; ++j) prim[c][j] += e[c] * (tex[c][j] - 1.0f);
  }
  for (int c = 0; c < 4; ++c)
    for (int j = 0; j < n; ++j) prim[c][j] = clamp01(prim[c][j]);
  if (t.color.on()) {
    sample_map(t.color, n, u, v, dudx, dvdx, dudy, dvdy, tex);
    const TextureBaseFormat format = t.color.texture->base_format();
    for (int j = 0; j < n; ++j) {
      const Vec4 r = tex_env(t.color_env, {prim[0][j], prim[1][j], prim[2][j], prim[3][j]},
                             {tex[0][j], tex[1][j], tex[2][j], tex[3][j]}, format);
      prim[0][j] = r.x, prim[1][j] = r.y, prim[2][j] = r.z, prim[3][j] = r.w;
    }
  }
  if (t.alpha.on()) {
    sample_map(t.alpha, n, u, v, dudx, dvdx, dudy, dvdy, tex);
    for (int j = 0; j < n; ++j) prim[3][j] *= tex[0][j];
  }
  if (t.specular.on()) {
    sample_map(t.specular, n, u, v, dudx, dvdx, dudy, dvdy, tex);
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < n; ++j) spec[c][j] *= tex[c][j];
  }
  for (int j = 0; j < n; ++j) {
    float* o = out[pixel ? pixel[j] : j];
    for (int c = 0; c < 3; ++c) o[c] = clamp01(prim[c][j] + spec[c][j]);
    o[3] = clamp01(prim[3][j]);
  }
}

// Tangent-space normal of an 8-bit normal-map texel: (255 t - 128) / 127 per channel,
// so the stored (128, 128, 255) is exactly (0, 0, 1).
[[gnu::always_inline]] inline float unpack_normal(float t) {
  const float n = (t * 255.0f - 128.0f) * (1.0f / 127.0f);
  return n < -1.0f ? -1.0f : (n > 1.0f ? 1.0f : n);
}

// Perturbs the n unit normals (nx, ny, nz) by the draw's normal and bump maps, in the
// frame of the interpolated tangent (tx, ty, tz, handedness tw). A tangent-space
// normal of exactly (0, 0, 1) leaves a normal exactly as it was.
void perturb_normals(const DrawTextures& t, int n, float* nx, float* ny, float* nz, const float* tx,
                     const float* ty, const float* tz, const float* tw, const float* u, const float* v,
                     const float* dudx, const float* dvdx, const float* dudy, const float* dvdy) {
  float ts[3][kTexPacket];
  float tex[4][kTexPacket];
  for (int j = 0; j < n; ++j) ts[0][j] = 0.0f, ts[1][j] = 0.0f, ts[2][j] = 1.0f;
  if (t.normal.on()) {
    sample_map(t.normal, n, u, v, dudx, dvdx, dudy, dvdy, tex);
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < n; ++j) ts[c][j] = unpack_normal(tex[c][j]);
  }
  if (t.bump.on()) {
    // Central differences of the height one texel of level 0 apart, in texel units.
    const float du = 1.0f / static_cast<float>(t.bump.texture->width());
    const float dv = 1.0f / static_cast<float>(t.bump.texture->height());
    float uu[kTexPacket], vv[kTexPacket], h[4][kTexPacket];
    const float offsets[4][2] = {{du, 0}, {-du, 0}, {0, dv}, {0, -dv}};
    for (int k = 0; k < 4; ++k) {
      for (int j = 0; j < n; ++j) uu[j] = u[j] + offsets[k][0], vv[j] = v[j] + offsets[k][1];
      sample_map(t.bump, n, uu, vv, dudx, dvdx, dudy, dvdy, tex);
      for (int j = 0; j < n; ++j) h[k][j] = tex[0][j];
    }
    const float s = t.bump_scale * 0.5f;
    for (int j = 0; j < n; ++j) {
      // The height field's normal (-dh/du, -dh/dv, 1), tilting the mapped normal.
      const float gx = -s * (h[0][j] - h[1][j]), gy = -s * (h[2][j] - h[3][j]);
      ts[0][j] += gx * ts[2][j];
      ts[1][j] += gy * ts[2][j];
    }
  }
  for (int j = 0; j < n; ++j) {
    const float Nx = nx[j], Ny = ny[j], Nz = nz[j];
    // Tangent made orthogonal to the normal, then the bitangent with the handedness.
    float Tx = tx[j], Ty = ty[j], Tz = tz[j];
    const float d = Tx * Nx + Ty * Ny + Tz * Nz;
    Tx -= d * Nx, Ty -= d * Ny, Tz -= d * Nz;
    unit_or_zero(Tx, Ty, Tz, 1.0f);
    const float w = tw[j] < 0.0f ? -1.0f : 1.0f;
    const float Bx = w * (Ny * Tz - Nz * Ty), By = w * (Nz * Tx - Nx * Tz), Bz = w * (Nx * Ty - Ny * Tx);
    const float a = ts[0][j], b = ts[1][j], c = ts[2][j];
    float mx = a * Tx + b * Bx + c * Nx, my = a * Ty + b * By + c * Ny, mz = a * Tz + b * Bz + c * Nz;
    unit_or_zero(mx, my, mz, 1.0f);
    const bool flat = a == 0.0f && b == 0.0f && c > 0.0f;
    nx[j] = flat ? Nx : mx;
    ny[j] = flat ? Ny : my;
    nz[j] = flat ? Nz : mz;
  }
}

int off(const float* member, const VertexOut& base) {
  return static_cast<int>(member - reinterpret_cast<const float*>(&base));
}

// Attribute layouts for each kind of shading. Textured variants append the texture
// coordinates (and, for normal and bump maps, the tangent).
struct Layouts {
  int phong[16];  // eye position, normal, colour, uv, tangent
  int normal[3];
  int unlit[6];          // colour, uv
  int gouraud_front[9];  // primary RGBA, secondary RGB, uv
  int gouraud_back[9];
  int uv[2];
  static constexpr int kPhong = 10, kPhongUv = 12, kPhongTangent = 16, kUnlit = 4, kGouraud = 7;
  Layouts() {
    VertexOut v{};
    for (int k = 0; k < 3; ++k) phong[k] = off(&v.eye[k], v);
    for (int k = 0; k < 3; ++k) phong[3 + k] = off(&v.normal[k], v);
    for (int k = 0; k < 4; ++k) phong[6 + k] = off(&v.color[k], v);
    for (int k = 0; k < 2; ++k) phong[10 + k] = off(&v.uv[k], v);
    for (int k = 0; k < 4; ++k) phong[12 + k] = off(&v.tangent[k], v);
    for (int k = 0; k < 3; ++k) normal[k] = off(&v.normal[k], v);
    for (int k = 0; k < 4; ++k) unlit[k] = off(&v.color[k], v);
    for (int k = 0; k < 4; ++k) gouraud_front[k] = off(&v.lit[k], v);
    for (int k = 0; k < 3; ++k) gouraud_front[4 + k] = off(&v.lit_spec[k], v);
    for (int k = 0; k < 4; ++k) gouraud_back[k] = off(&v.back_lit[k], v);
    for (int k = 0; k < 3; ++k) gouraud_back[4 + k] = off(&v.back_lit_spec[k], v);
    for (int k = 0; k < 2; ++k) uv[k] = unlit[4 + k] = gouraud_front[7 + k] = gouraud_back[7 + k] = off(&v.uv[k], v);
  }
};

const Layouts& layouts() {
  static const Layouts l;
  return l;
}

// The shaded colours of a packet's points into their pixels (point_colors,
// pixel_channel). combine calls it with constant settings, so that each case gets its
// own loop.
[[gnu::always_inline]] inline void combine_points(const ShadeScratch& k, int n, bool separate_specular,
                                                  RenderOutput output, const std::uint16_t* pixel,
                                                  float (*color)[4]) {
  for (int i = 0; i < n; ++i) {
    const PointColors p = point_colors(k, i, separate_specular, output);
    float* rgba = color[pixel[i]];
    for (int c = 0; c < 3; ++c) rgba[c] = pixel_channel(p.primary[c], p.secondary[c], separate_specular);
    rgba[3] = clamp01(p.primary[3]);
  }
}

void combine(const ShadeScratch& k, int n, bool separate_specular, RenderOutput output,
             const std::uint16_t* pixel, float (*color)[4]) {
  if (output == RenderOutput::kAmbient || output == RenderOutput::kDiffuse || output == RenderOutput::kSpecular)
    combine_points(k, n, false, output, pixel, color);
  else if (separate_specular)
    combine_points(k, n, true, RenderOutput::kColor, pixel, color);
  else
    combine_points(k, n, false, RenderOutput::kColor, pixel, color);
}

// Scales the ambient terms of a packet by the ambient-occlusion factors of its pixels,
// leaving emission (the material's, or the colour's under GL_EMISSION colour material)
// as it is.
void occlude_ambient(const TileJob& job, int x0, int y0, const Material& material, ColorMaterial cm, int n,
                     const std::uint16_t* pixel, ShadeScratch& k) {
  const int width = job.target.width;
  const float emission[3] = {material.emission.x, material.emission.y, material.emission.z};
  for (int i = 0; i < n; ++i) {
    const int px = x0 + pixel[i] % kTileStride, py = y0 + pixel[i] / kTileStride;
    const float ao = job.ambient_occlusion[static_cast<std::size_t>(py) * width + px];
    for (int c = 0; c < 3; ++c) {
      const float e = cm == ColorMaterial::kEmission ? k.col[c][i] : emission[c];
      k.amb[c][i] = e + (k.amb[c][i] - e) * ao;
    }
  }
}

// Pixels lit per vertex or per face: the scene-ambient part a_m a_scene of their
// primary colour (rows 0..2 of `primary`) is scaled by the occlusion factor; the rest of
// the ambient term is not known per pixel. `am` holds per-pixel a_m under colour
// material (null entries: the material's `ambient`).
void occlude_primary(const TileJob& job, int x, int y, int n, Vec3 ambient, Vec3 scene_ambient,
                     const float* const* am, float (*primary)[kMaxTileSize]) {
  const float* ao = job.ambient_occlusion + static_cast<std::size_t>(y) * job.target.width + x;
  const float a[3] = {ambient.x, ambient.y, ambient.z};
  const float sa[3] = {scene_ambient.x, scene_ambient.y, scene_ambient.z};
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < n; ++j) {
      const float a_m = am[c] ? am[c][j] : a[c];
      primary[c][j] -= (1.0f - ao[j]) * a_m * sa[c];
    }
}

// Bit x of the result is set when ids[x] == id, for x in [x0, x1] (a row of a tile,
// x1 < kTileStride = 64); every other bit is clear. Visible runs are then found with
// bit scans instead of a pixel-by-pixel walk over the triangle's bounding box.
static_assert(kTileStride == 64, "a tile row is one 64-bit mask");
[[gnu::always_inline]] inline std::uint64_t pixels_won(const std::uint32_t* ids, std::uint32_t id, int x0, int x1) {
  std::uint64_t mask = 0;
#if defined(__AVX512F__)
  const __m512i key = _mm512_set1_epi32(static_cast<int>(id));
  for (int x = x0 & ~15; x <= x1; x += 16) {
    const __m512i v = _mm512_loadu_si512(ids + x);
    mask |= std::uint64_t{_mm512_cmpeq_epi32_mask(v, key)} << x;
  }
#elif defined(__AVX2__)
  const __m256i key = _mm256_set1_epi32(static_cast<int>(id));
  for (int x = x0 & ~7; x <= x1; x += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ids + x));
    const int bits = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(v, key)));
    mask |= std::uint64_t(static_cast<unsigned>(bits)) << x;
  }
#else
  const __m128i key = _mm_set1_epi32(static_cast<int>(id));
  for (int x = x0 & ~3; x <= x1; x += 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ids + x));
    const int bits = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, key)));
    mask |= std::uint64_t(static_cast<unsigned>(bits)) << x;
  }
#endif
  const std::uint64_t below_x0 = (std::uint64_t{1} << x0) - 1;
  const std::uint64_t through_x1 = x1 == 63 ? ~std::uint64_t{0} : (std::uint64_t{2} << x1) - 1;
  return mask & through_x1 & ~below_x0;
}

}  // namespace

void run_tile(const TileJob& job, int tile, TileScratch& ts) {
  const ColorTarget& target = job.target;
  const int size = job.tile_size;
  const int tx = tile % job.tiles_x, ty = tile / job.tiles_x;
  const int x0 = tx * size, y0 = ty * size;
  const int w = std::min(size, target.width - x0), h = std::min(size, target.height - y0);
  // Interpolation planes are relative to the corner of the kMaxTileSize block holding
  // the tile (tile sizes divide kMaxTileSize), not to the tile's own corner: the same
  // origin whatever the tile size, so the same rounding. (bx, by) is the tile's offset
  // in its block.
  const int ox = x0 - x0 % kMaxTileSize, oy = y0 - y0 % kMaxTileSize;
  const int bx = x0 - ox, by = y0 - oy;
  if (job.depth_only) {
    load_depth(job, x0, y0, w, h, ts);
  } else {
    load_tile(job, x0, y0, w, h, ts);
  }

  // Visibility: depth test every covered sample, remember the winning triangle. A
  // triangle's id is its position in the tile's traversal of the bins (the same in both
  // passes), so that after coverage one pass over the tile's ids tells which triangles
  // won any pixel; shading skips the rest (hidden, back of the scene, or covering no
  // pixel centre) without scanning their rows.
  std::uint32_t item = 0;
  for (int ci = 0; ci < job.chunk_count; ++ci) {
    const ChunkView& chunk = job.chunks[ci];
    const std::uint32_t begin = chunk.bin_offsets[tile], end = chunk.bin_offsets[tile + 1];
    if (begin == end) continue;
    const TileState& s = job.states[chunk.state];
    const bool test = s.depth_test, write = s.depth_test && s.depth_write;
    const CoverFn cover_fn = cover_for(s.depth_func);
    for (std::uint32_t bi = begin; bi < end; ++bi) {
      const std::uint16_t local = chunk.bin_items[bi];
      const Record& r = chunk.records[local];
      const std::uint32_t id = item++;
      const int px0 = std::max(r.min_x, x0), px1 = std::min(r.max_x, x0 + w - 1);
      const int py0 = std::max(r.min_y, y0), py1 = std::min(r.max_y, y0 + h - 1);
      if (px0 > px1 || py0 > py1) continue;
      const Edges e = edges_of(r);
      const float inv_area = 1.0f / static_cast<float>(e.area);
      const float dz1 = r.z[1] - r.z[0], dz2 = r.z[2] - r.z[0];
      cover_fn(e, r, test, write, inv_area, dz1, dz2, px0, px1, py0, py1, x0, y0, ts.depth, ts.id, id);
    }
  }

  if (job.depth_only) {
    for (int y = 0; y < h; ++y)
      std::memcpy(job.depth + static_cast<std::size_t>(y0 + y) * target.width + x0, ts.depth + y * kTileStride,
                  sizeof(float) * static_cast<std::size_t>(w));
    return;
  }
  std::uint8_t* const won_any = ts.won;  // a local: byte stores may alias anything
  if (item > 0) std::memset(won_any, 0, item);
  for (int y = 0; y < h; ++y) {
    const std::uint32_t* ids = ts.id + y * kTileStride;
    for (int x = 0; x < w; ++x)
      if (ids[x] != kNoTriangle) won_any[ids[x]] = 1;
  }

  // Shading: each visible pixel once, a run of same-triangle pixels in a row at a time.
  // Per-pixel lighting runs in packets of one state and side.
  ShadeScratch& k = ts.shade;
  const Layouts& lay = layouts();
  int packet = 0;
  std::uint32_t packet_state = 0;
  bool packet_back = false;
  auto flush = [&] {
    if (packet == 0) return;
    const TileState& s = job.states[packet_state];
    ShadePoints pts = points_of(k, packet);
    const Material& material = packet_back ? s.back : s.front;
    const ColorMaterial cm = packet_back ? s.color_material_back : s.color_material_front;
    if (s.shadows) pts.visibility = shadow_factors(*s.shadows, k, packet);
    shade_or_hook(s.shader, *s.lighting, material, cm, pts, terms_of(k));
    if (job.ambient_occlusion && !s.shader) occlude_ambient(job, x0, y0, material, cm, packet, ts.packet_pixel, k);
    if (s.textures && job.output == RenderOutput::kColor) {
      // Primary colour into amb (and alpha), the colour added after texturing into spe.
      for (int i = 0; i < packet; ++i) {
        const PointColors p = point_colors(k, i, s.separate_specular, job.output);
        for (int c = 0; c < 3; ++c) {
          k.amb[c][i] = p.primary[c];
          k.spe[c][i] = p.secondary[c];
        }
      }
      float* prim[4] = {k.amb[0], k.amb[1], k.amb[2], k.alpha};
      float* spec[3] = {k.spe[0], k.spe[1], k.spe[2]};
      texture_fragments(*s.textures, material.emission, packet, prim, spec, k.u, k.v, k.dudx, k.dvdx, k.dudy,
                        k.dvdy, ts.packet_pixel, ts.color);
    } else {
      combine(k, packet, s.separate_specular, job.output, ts.packet_pixel, ts.color);
    }
    packet = 0;
  };

  Planes planes;
  const Record* planes_for = nullptr;
  const int* planes_layout = nullptr;
  int planes_count = 0;
  // Planes depend only on the record and the attributes: rows of the same triangle
  // reuse them.
  auto planes_of = [&](const Record& r, const int* layout, int count) {
    if (planes_for != &r || planes_layout != layout || planes_count != count) {
      make_planes(r, ox, oy, layout, count, planes);
      planes_for = &r;
      planes_layout = layout;
      planes_count = count;
    }
  };
  float scratch[kMaxAttributes][kMaxTileSize];
  float* rows[kMaxAttributes];
  // Texture coordinates and derivatives of a run (shading per vertex or face).
  float run_uv[6][kMaxTileSize];
  float zero_spec[3][kMaxTileSize] = {};
  // Textures a run: prim and spec as the texture stage takes them, uv from the planes'
  // attribute a_u; writes `out`.
  auto texture_run = [&](const TileState& s, Vec3 emission, int a_u, int start, int py, int n, float* const* prim,
                         float* const* spec, float(*out)[4]) {
    eval_uv(planes, a_u, start + bx, py + by, n, run_uv[0], run_uv[1], run_uv[2], run_uv[3], run_uv[4],
            run_uv[5]);
    texture_fragments(*s.textures, emission, n, prim, spec, run_uv[0], run_uv[1], run_uv[2], run_uv[3],
                      run_uv[4], run_uv[5], nullptr, out);
  };
  // Shade triangle by triangle, in submission order, over the pixels each one won: the
  // interpolation planes are made once per triangle and tile. The order does not change
  // any value (each pixel is computed on its own), so images stay bit-identical.
  item = 0;
  for (int ci = 0; ci < job.chunk_count; ++ci) {
    const ChunkView& chunk = job.chunks[ci];
    const std::uint32_t begin = chunk.bin_offsets[tile], end = chunk.bin_offsets[tile + 1];
    const std::uint32_t state_index = chunk.state;
    const TileState& s = job.states[state_index];
    for (std::uint32_t bi = begin; bi < end; ++bi) {
      const std::uint32_t id = item++;
      if (!won_any[id]) continue;
      const std::uint16_t local = chunk.bin_items[bi];
      const Record& r = chunk.records[local];
      const int rx0 = std::max(r.min_x, x0) - x0, rx1 = std::min(r.max_x, x0 + w - 1) - x0;
      const int ry0 = std::max(r.min_y, y0) - y0, ry1 = std::min(r.max_y, y0 + h - 1) - y0;
      for (int py = ry0; py <= ry1; ++py) {
        const int i0 = py * kTileStride;
        std::uint64_t won = pixels_won(ts.id + i0, id, rx0, rx1);
        while (won != 0) {
          // The next run of pixels this triangle won in the row.
          const int start = std::countr_zero(won);
          const int n = std::countr_one(won >> start);
          won &= n == 64 ? 0 : ~(((std::uint64_t{1} << n) - 1) << start);
          float(*out)[4] = ts.color + i0 + start;

          if (job.output == RenderOutput::kDepth) {
            for (int j = 0; j < n; ++j) {
              const float d = clamp01(ts.depth[i0 + start + j]);
              out[j][0] = out[j][1] = out[j][2] = d;
              out[j][3] = 1.0f;
            }
            continue;
          }
          if (job.output == RenderOutput::kNormal) {
            for (int a = 0; a < 3; ++a) rows[a] = scratch[a];
            planes_of(r, lay.normal, 3);
            eval_planes(planes, start + bx, py + by, n, rows);
            const float sign = r.back && s.two_sided ? -1.0f : 1.0f;
            for (int j = 0; j < n; ++j) {
              float nx = scratch[0][j], ny = scratch[1][j], nz = scratch[2][j];
              unit_or_zero(nx, ny, nz, sign);
              out[j][0] = nx * 0.5f + 0.5f;
              out[j][1] = ny * 0.5f + 0.5f;
              out[j][2] = nz * 0.5f + 0.5f;
              out[j][3] = 1.0f;
            }
            continue;
          }
          const bool textured = s.textures && job.output == RenderOutput::kColor;
          if (!s.lit && textured) {
            for (int a = 0; a < 4; ++a) rows[a] = scratch[a];
            planes_of(r, lay.unlit, 6);
            eval_planes(planes, start + bx, py + by, n, rows, 4);  // the colour; uv below
            float* prim[4] = {scratch[0], scratch[1], scratch[2], scratch[3]};
            float* spec[3] = {zero_spec[0], zero_spec[1], zero_spec[2]};
            texture_run(s, Vec3{}, 4, start, py, n, prim, spec, out);
            continue;
          }
          if (!s.lit && s.shading != ShadingMode::kFlat) {
            for (int a = 0; a < 4; ++a) rows[a] = scratch[a];
            planes_of(r, lay.unlit, 4);
            eval_planes(planes, start + bx, py + by, n, rows);
            const bool colour = job.output == RenderOutput::kColor;
            for (int j = 0; j < n; ++j)
              for (int ch = 0; ch < 4; ++ch) out[j][ch] = colour ? clamp01(scratch[ch][j]) : 0.0f;
            continue;
          }
          const bool back = r.back && s.two_sided;
          if (s.shading != ShadingMode::kPhong) {
            // Per-face or per-vertex colours: primary RGBA in scratch[0..3], the colour
            // added after texturing (separate specular) in scratch[4..6].
            const bool flat = s.shading == ShadingMode::kFlat;
            if (flat) {
              for (int ch = 0; ch < 4; ++ch)
                for (int j = 0; j < n; ++j) scratch[ch][j] = chunk.flat[local].color[ch];
              for (int ch = 0; ch < 3; ++ch)
                for (int j = 0; j < n; ++j) scratch[4 + ch][j] = chunk.flat[local].spec[ch];
              if (textured) planes_of(r, lay.uv, 2);
            } else {
              for (int a = 0; a < 7; ++a) rows[a] = scratch[a];
              planes_of(r, back ? lay.gouraud_back : lay.gouraud_front, textured ? 9 : 7);
              eval_planes(planes, start + bx, py + by, n, rows, 7);  // the colours; uv below
            }
            if (job.ambient_occlusion && s.lit && job.output != RenderOutput::kDiffuse &&
                job.output != RenderOutput::kSpecular) {
              // a_m: the material's, or the vertex colour under colour material.
              const ColorMaterial cm = back ? s.color_material_back : s.color_material_front;
              const float* am[3] = {nullptr, nullptr, nullptr};
              if (cm == ColorMaterial::kAmbient || cm == ColorMaterial::kAmbientAndDiffuse) {
                Planes colour;
                make_planes(r, ox, oy, lay.unlit, 4, colour);
                float* crow[4] = {scratch[8], scratch[9], scratch[10], scratch[11]};
                eval_planes(colour, start + bx, py + by, n, crow);
                for (int c = 0; c < 3; ++c) am[c] = scratch[8 + c];
              }
              occlude_primary(job, x0 + start, y0 + py, n, (back ? s.back : s.front).ambient, s.scene_ambient, am,
                              scratch);
            }
            if (textured) {
              float* prim[4] = {scratch[0], scratch[1], scratch[2], scratch[3]};
              float* spec[3] = {scratch[4], scratch[5], scratch[6]};
              texture_run(s, s.lit ? (back ? s.back : s.front).emission : Vec3{}, flat ? 0 : 7, start, py, n, prim,
                          spec, out);
            } else {
              for (int j = 0; j < n; ++j) {
                for (int ch = 0; ch < 3; ++ch) out[j][ch] = clamp01(scratch[ch][j] + scratch[4 + ch][j]);
                out[j][3] = clamp01(scratch[3][j]);
              }
            }
            continue;
          }
          // Phong: interpolate position, normal and colour; renormalize; light per pixel.
          const bool maps = s.textures != nullptr;
          const bool bumps = maps && s.textures->perturbs_normals();
          planes_of(r, lay.phong, bumps ? Layouts::kPhongTangent : (maps ? Layouts::kPhongUv : Layouts::kPhong));
          float tangent[4][kMaxTileSize];
          int done = 0;
          while (done < n) {
            if (packet > 0 &&
                (packet_state != state_index || packet_back != back || packet == ShadeScratch::kCapacity))
              flush();
            packet_state = state_index;
            packet_back = back;
            const int m = std::min(n - done, ShadeScratch::kCapacity - packet);
            float* dst[16] = {k.px + packet,     k.py + packet,     k.pz + packet,     k.nx + packet,
                              k.ny + packet,     k.nz + packet,     k.col[0] + packet, k.col[1] + packet,
                              k.col[2] + packet, k.col[3] + packet, k.u + packet,      k.v + packet,
                              tangent[0],       tangent[1],       tangent[2],       tangent[3]};
            eval_planes(planes, start + done + bx, py + by, m, dst);
            const float sign = back ? -1.0f : 1.0f;
            float* __restrict nxp = k.nx + packet;
            float* __restrict nyp = k.ny + packet;
            float* __restrict nzp = k.nz + packet;
            for (int j = 0; j < m; ++j) unit_or_zero(nxp[j], nyp[j], nzp[j], sign);
            if (maps) {
              eval_uv(planes, 10, start + done + bx, py + by, m, k.u + packet, k.v + packet, k.dudx + packet,
                      k.dvdx + packet, k.dudy + packet, k.dvdy + packet);
              if (bumps)
                perturb_normals(*s.textures, m, nxp, nyp, nzp, tangent[0], tangent[1], tangent[2], tangent[3],
                                k.u + packet, k.v + packet, k.dudx + packet, k.dvdx + packet, k.dudy + packet,
                                k.dvdy + packet);
            }
            for (int j = 0; j < m; ++j)
              ts.packet_pixel[packet + j] = static_cast<std::uint16_t>(i0 + start + done + j);
            packet += m;
            done += m;
          }
        }
      }
    }
  }
  flush();
  store_tile(job, x0, y0, w, h, ts);
}

}  // namespace softlight::raster::SOFTLIGHT_ISA
