// Data shared by the pipeline's front half (pipeline.cpp: vertices, clipping, setup,
// binning) and its back half (tile_kernel.inl: visibility, shading, store), which is
// compiled once per instruction set.
//
// Plain data lives here, and code only as static functions. Code that both halves
// would inline must never be an ordinary inline function: one compiled with AVX-512 in
// one translation unit and without in another is one symbol to the linker, which may
// keep the AVX-512 copy for everyone; a static function is a separate copy per unit.
#pragma once

#include <cstdint>
#include <type_traits>

#include "core/clamp.hpp"
#include "lighting/lighting.hpp"
#include "raster/frame.hpp"
#include "raster/pipeline.hpp"

namespace softlight::raster {

// Vertex stage output: plain floats, so clipping can interpolate it as an array.
struct VertexOut {
  float clip[4];
  float eye[3];       // eye-space position (divided by w)
  float normal[3];    // eye-space normal (normalized if the state asks)
  float color[4];     // the vertex colour as given (unlit drawing, colour material)
  float lit[4];       // Gouraud / provoking vertex: front colour, clamped (primary)
  float lit_spec[3];  // front secondary colour (separate specular), clamped
  float back_lit[4];  // the same for back faces under two-sided lighting
  float back_lit_spec[3];
  float uv[2];       // texture coordinates after the texture matrix
  float tangent[4];  // eye-space tangent (xyz) and handedness (w), for normal and bump maps
};
constexpr int kVertexFloats = sizeof(VertexOut) / sizeof(float);
static_assert(sizeof(VertexOut) == kVertexFloats * sizeof(float));

// A triangle ready to rasterize.
struct Record {
  std::int32_t x[3], y[3];  // raster space (y down), fixed point, area > 0 in this order
  float z[3];               // window depth
  float inv_w[3];           // 1 / clip w
  const VertexOut* v[3];
  std::int32_t min_x, min_y, max_x, max_y;  // pixels whose centres may be covered
  bool back;
};

// Flat shading: a record's face colour (front or back as it faces), kept beside the
// records of flat-shaded draws only, so that the others' records stay small.
struct FlatRecord {
  float color[4];
  float spec[3];
};

constexpr std::int64_t kOne = 1 << kSubpixelBits;
constexpr std::int64_t kHalf = kOne / 2;
constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

// A record's edge functions: E_k(x, y) = a_k * x + b_k * y + c_k for edge k (vertices
// k+1 -> k+2), >= 0 inside after the fill-rule bias, at fixed-point sample positions
// (pixel p's sample at p * kOne + kHalf). The one coverage rule of the tile stage and
// of setup's sub-pixel test. Static (internal linkage): the per-ISA kernels each get
// their own copy, never one compiled for another instruction set.
struct Edges {
  std::int64_t a[3], b[3], c[3];
  std::int64_t area;
};

[[gnu::always_inline]] static inline Edges edges_of(const Record& r) {
  Edges e;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int64_t dx = std::int64_t(r.x[j]) - r.x[i], dy = std::int64_t(r.y[j]) - r.y[i];
    // E(p) = dx * (p.y - y_i) - dy * (p.x - x_i); edge (i -> j) is a top or left edge
    // (raster space, positive area) when dy < 0, or dy == 0 and dx > 0.
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    e.a[k] = -dy;
    e.b[k] = dx;
    e.c[k] = dy * r.x[i] - dx * r.y[i] + (top_left ? 0 : -1);
  }
  e.area = (std::int64_t(r.x[1]) - r.x[0]) * (std::int64_t(r.y[2]) - r.y[0]) -
           (std::int64_t(r.x[2]) - r.x[0]) * (std::int64_t(r.y[1]) - r.y[0]);
  return e;
}

// What the tile stage needs of a DrawState, flattened.
struct TileState {
  const LightingModel* lighting;
  const DrawTextures* textures;  // null when the draw has no texture on
  const LightShadows* shadows;  // null when no light casts shadows
  const SurfaceShader* shader;                     // DrawState::shader
  Material front, back;
  Vec3 scene_ambient;  // a_scene
  ColorMaterial color_material_front, color_material_back;
  ShadingMode shading;
  DepthTest depth_func;
  bool lit, two_sided, separate_specular, depth_test, depth_write;
};

// A chunk's setup triangles and its bins (records per tile, CSR).
struct ChunkView {
  const Record* records;
  const FlatRecord* flat;  // one per record for flat-shaded draws, else null
  const std::uint32_t* bin_offsets;  // tiles + 1
  const std::uint16_t* bin_items;
  std::uint32_t state;  // index into TileJob::states
};

struct TileJob {
  const TileState* states;
  const ChunkView* chunks;
  int chunk_count;
  ColorTarget target;
  float* depth;
  int tile_size;  // side of a tile in pixels, <= kMaxTileSize
  bool depth_only;  // Frame::depth_only
  const float* ambient_occlusion;  // Frame::ambient_occlusion
  int tiles_x;
  RenderOutput output;
  bool clear_color, clear_depth;
  Vec4 clear_color_value;
  float clear_depth_value;
  WindowRect clear_rect;
  // Float targets only: whether the store applies the target's encoding (sRGB,
  // clamping). A frame drawn in several batches keeps a float target in raw linear light
  // between them and encodes it once at the end, so that the picture does not depend on
  // the batching. (Colour is loaded only by a frame's first batch, whole_tile, when the
  // target still holds its encoding.)
  bool float_encoded_store = true;
  // False for the later batches of a frame: colour is neither loaded nor stored except
  // for the pixels the batch's triangles win (there is no blending: every other pixel
  // keeps the colour it has).
  bool whole_tile = true;
};

// Structure-of-arrays space for one call of the lighting kernel: a packet of up to
// kCapacity points.
struct ShadeScratch {
  static constexpr int kCapacity = 256;
  float px[kCapacity], py[kCapacity], pz[kCapacity];
  float nx[kCapacity], ny[kCapacity], nz[kCapacity];
  float col[4][kCapacity];
  float amb[3][kCapacity], dif[3][kCapacity], spe[3][kCapacity], alpha[kCapacity];
  // Texture coordinates and their screen-space derivatives, for textured draws.
  float u[kCapacity], v[kCapacity], dudx[kCapacity], dvdx[kCapacity], dudy[kCapacity], dvdy[kCapacity];
  // Shadow factors of the points, kCapacity per light, and a pointer per light.
  std::vector<float> visibility;
  std::vector<const float*> visibility_of;
};

// fn(std::integral_constant<TargetFormat, f>{}): code for a target format chosen once
// (per row or tile), not per pixel.
template <class Fn>
[[gnu::always_inline]] static inline void for_format(TargetFormat f, Fn&& fn) {
  switch (f) {
    case TargetFormat::kRgba8: return fn(std::integral_constant<TargetFormat, TargetFormat::kRgba8>{});
    case TargetFormat::kBgra8: return fn(std::integral_constant<TargetFormat, TargetFormat::kBgra8>{});
    case TargetFormat::kArgb8: return fn(std::integral_constant<TargetFormat, TargetFormat::kArgb8>{});
    case TargetFormat::kRgb8: return fn(std::integral_constant<TargetFormat, TargetFormat::kRgb8>{});
    case TargetFormat::kBgr8: return fn(std::integral_constant<TargetFormat, TargetFormat::kBgr8>{});
    case TargetFormat::kRgba32f: return fn(std::integral_constant<TargetFormat, TargetFormat::kRgba32f>{});
  }
}


// A target's encoding of a linear RGBA colour: the one rule of every path that writes a
// target (a tile's store, the pixels a later batch wins, a float target encoded at the
// end of its frame). Two steps, so that a tile can take the first as one pass:
// 1. an sRGB target's RGB through the sRGB transfer function;
[[gnu::always_inline]] static inline void gamma_encode(Gamma gamma, float* rgba) {
  if (gamma == Gamma::kSrgb)
    for (int k = 0; k < 3; ++k) rgba[k] = srgb_encode(rgba[k]);
}

// 2. the format's storage at p: 8-bit channels rounded (clamped first) into their bytes;
//    floats as they are, clamped to [0, 1] when `clamp` (ColorTarget::clamp).
template <TargetFormat kFormat>
[[gnu::always_inline]] static inline void store_pixel(const float* rgba, bool clamp, std::uint8_t* p) {
  if constexpr (kFormat == TargetFormat::kRgba32f) {
    float* f = reinterpret_cast<float*>(p);
    for (int k = 0; k < 4; ++k) f[k] = clamp ? clamp01(rgba[k]) : rgba[k];
  } else {
    constexpr PixelLayout layout = layout_of(kFormat);
    for (int k = 0; k < 4; ++k)
      if (layout.order[k] >= 0) p[layout.order[k]] = unorm8(rgba[k]);
  }
}

// The colours the terms of point i of a shaded packet make (GL 2.1 sections 2.14.1 and
// 3.9): the primary colour is ambient + diffuse, plus specular unless separate specular
// keeps that apart as the secondary colour; alpha is the terms' alpha. A debug output
// (RenderOutput kAmbient, kDiffuse, kSpecular) is its one term as the primary colour,
// alpha 1, no secondary. Unclamped: GL clamps where the colours are used, a vertex or a
// face each colour before interpolation, a pixel as pixel_channel does.
struct PointColors {
  float primary[4];
  float secondary[3];
};

[[gnu::always_inline]] static inline PointColors point_colors(const ShadeScratch& k, int i, bool separate_specular,
                                                              RenderOutput output) {
  PointColors p;
  if (output == RenderOutput::kAmbient || output == RenderOutput::kDiffuse || output == RenderOutput::kSpecular) {
    const float(*term)[ShadeScratch::kCapacity] =
        output == RenderOutput::kAmbient ? k.amb : (output == RenderOutput::kDiffuse ? k.dif : k.spe);
    for (int c = 0; c < 3; ++c) {
      p.primary[c] = term[c][i];
      p.secondary[c] = 0.0f;
    }
    p.primary[3] = 1.0f;
    return p;
  }
  for (int c = 0; c < 3; ++c) {
    const float lit = k.amb[c][i] + k.dif[c][i];
    p.primary[c] = separate_specular ? lit : lit + k.spe[c][i];
    p.secondary[c] = separate_specular ? k.spe[c][i] : 0.0f;
  }
  p.primary[3] = k.alpha[i];
  return p;
}

// A pixel's colour channel: the primary colour clamped (a textured pixel is textured
// there, texture_fragments), then with separate specular the secondary added and the sum
// clamped (without, there is no secondary colour).
[[gnu::always_inline]] static inline float pixel_channel(float primary, float secondary, bool separate_specular) {
  return separate_specular ? clamp01(clamp01(primary) + secondary) : clamp01(primary);
}

// Tile scratch is laid out for the largest tile: pixel (x, y) of a tile at
// y * kTileStride + x whatever the tile size.
constexpr int kTileStride = kMaxTileSize;
constexpr int kTilePixels = kTileStride * kMaxTileSize;

struct TileScratch {
  float depth[kTilePixels];
  std::uint32_t id[kTilePixels];
  float color[kTilePixels][4];
  ShadeScratch shade;
  std::uint16_t packet_pixel[ShadeScratch::kCapacity];
  // Per triangle of the tile's traversal: whether it won a pixel (run_tile). Room for
  // every record of the frame, provided by the pipeline (plain data here: no library
  // templates are instantiated in the per-ISA kernels).
  std::uint8_t* won = nullptr;
};

using TileFn = void (*)(const TileJob& job, int tile, TileScratch& scratch);

#define SOFTLIGHT_DECLARE_TILE_KERNEL(isa)                           \
  namespace isa {                                                    \
  void run_tile(const TileJob& job, int tile, TileScratch& scratch); \
  }
SOFTLIGHT_DECLARE_TILE_KERNEL(generic)
SOFTLIGHT_DECLARE_TILE_KERNEL(avx2)
SOFTLIGHT_DECLARE_TILE_KERNEL(avx512)
#undef SOFTLIGHT_DECLARE_TILE_KERNEL

}  // namespace softlight::raster
