#include "raster/pipeline.hpp"

#include <algorithm>
#include <bit>
#include <atomic>
#include <cmath>
#include <cstring>
#include <deque>
#include <string>

#include "core/cpu.hpp"
#include "core/thread_pool.hpp"
#include "raster/pipeline_internal.hpp"
#include "raster/shadow_lookup.hpp"
#include "softlight/error.hpp"

namespace softlight {

using namespace raster;

namespace {

VertexOut lerp(const VertexOut& a, const VertexOut& b, float t) {
  VertexOut r;
  const float* pa = reinterpret_cast<const float*>(&a);
  const float* pb = reinterpret_cast<const float*>(&b);
  float* pr = reinterpret_cast<float*>(&r);
  for (int i = 0; i < kVertexFloats; ++i) pr[i] = pa[i] + (pb[i] - pa[i]) * t;
  return r;
}

// Per-vertex (and per-face) colours, each clamped, as GL clamps lit vertex colours
// before interpolation.
[[gnu::always_inline]] inline void vertex_colors(const ShadeScratch& k, int i, bool separate_specular,
                                                 RenderOutput output, float* primary, float* secondary) {
  const PointColors p = point_colors(k, i, separate_specular, output);
  for (int c = 0; c < 4; ++c) primary[c] = clamp01(p.primary[c]);
  for (int c = 0; c < 3; ++c) secondary[c] = clamp01(p.secondary[c]);
}

int vertices_per(Primitive p) { return p == Primitive::kTriangles ? 3 : (p == Primitive::kLines ? 2 : 1); }

// Points and lines are flat-shaded at their provoking vertex whatever FlatPoint says.
bool flat_at_vertex(const DrawState& s, Primitive p) {
  return s.flat_point == FlatPoint::kProvokingVertex || p != Primitive::kTriangles;
}

bool needs_vertex_lighting(const DrawState& s, Primitive p) {
  return s.lit &&
         (s.shading == ShadingMode::kGouraud || (s.shading == ShadingMode::kFlat && flat_at_vertex(s, p)));
}

// Shades the n points of `k` (positions, normals and colours filled) as side `side` of
// the state (0 front, 1 back): its material and colour material, its shadows and its
// shader.
void shade_side(const DrawState& s, int side, ShadeScratch& k, int n) {
  const Material& material = side == 0 ? s.front : s.back;
  ShadePoints points = points_of(k, n);
  if (s.shadows && !s.shader) points.visibility = shadow_factors(*s.shadows, k, n);
  shade_or_hook(s.shader.get(), s.lighting_model(), material, side == 0 ? s.color_material : s.back_color(), points,
                terms_of(k));
}

// Lights vertices [begin, end) of `out` (positions and normals already filled).
void light_vertices(const DrawState& s, RenderOutput output, VertexOut* out, int count, ShadeScratch& k) {
  for (int side = 0; side < (s.two_sided ? 2 : 1); ++side) {
    const float sign = side == 0 ? 1.0f : -1.0f;
    for (int base = 0; base < count; base += ShadeScratch::kCapacity) {
      int n = std::min(ShadeScratch::kCapacity, count - base);
      for (int i = 0; i < n; ++i) {
        const VertexOut& v = out[base + i];
        k.px[i] = v.eye[0];
        k.py[i] = v.eye[1];
        k.pz[i] = v.eye[2];
        k.nx[i] = sign * v.normal[0];
        k.ny[i] = sign * v.normal[1];
        k.nz[i] = sign * v.normal[2];
        for (int c = 0; c < 4; ++c) k.col[c][i] = v.color[c];
      }
      shade_side(s, side, k, n);
      for (int i = 0; i < n; ++i) {
        VertexOut& v = out[base + i];
        vertex_colors(k, i, s.separate_specular, output, side == 0 ? v.lit : v.back_lit,
                      side == 0 ? v.lit_spec : v.back_lit_spec);
      }
    }
  }
}

// run_vertices writes or zeroes each of VertexOut's fields by name: a new field must be
// added there too.
static_assert(kVertexFloats == 4 + 3 + 3 + 4 + 4 + 3 + 4 + 3 + 2 + 4, "VertexOut changed: see run_vertices");

void run_vertices(const Frame& frame, const Draw& draw, int begin, int end, VertexOut* out,
                  ShadeScratch& scratch) {
  const DrawState& s = frame.states[draw.state];
  const DrawGeometry& g = draw.geometry;
  const Mat4& m = draw.eye_from_model;
  const float det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                    m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                    m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
  const bool mirrored = det < 0.0f;
  for (int i = begin; i < end; ++i) {
    VertexOut& v = out[i - begin];
    // Every field is written below or zeroed here (plain stores: a memset of the whole
    // vertex first cost more than the transforms).
    std::fill(v.lit, v.lit + 4, 0.0f);
    std::fill(v.lit_spec, v.lit_spec + 3, 0.0f);
    std::fill(v.back_lit, v.back_lit + 4, 0.0f);
    std::fill(v.back_lit_spec, v.back_lit_spec + 3, 0.0f);
    std::fill(v.uv, v.uv + 2, 0.0f);
    std::fill(v.tangent, v.tangent + 4, 0.0f);
    Vec4 eye = draw.eye_from_model * (g.positions.empty() ? to_vec4(g.positions3[i], 1.0f) : g.positions[i]);
    Vec4 clip = frame.clip_from_eye * eye;
    v.clip[0] = clip.x;
    v.clip[1] = clip.y;
    v.clip[2] = clip.z;
    v.clip[3] = clip.w;
    // Lighting uses the eye-space point (x/w, y/w, z/w) (GL 2.1 section 2.14.1).
    float inv_w = eye.w != 0.0f ? 1.0f / eye.w : 1.0f;
    v.eye[0] = eye.x * inv_w;
    v.eye[1] = eye.y * inv_w;
    v.eye[2] = eye.z * inv_w;
    Vec3 n = draw.eye_from_model_normal * (g.normals.empty() ? s.normal : g.normals[i]);
    n = n * s.normal_scale;
    v.normal[0] = n.x;
    v.normal[1] = n.y;
    v.normal[2] = n.z;
    Vec4 c = g.colors.empty() ? s.color : g.colors[i];
    v.color[0] = c.x;
    v.color[1] = c.y;
    v.color[2] = c.z;
    v.color[3] = c.w;
    if (!g.texcoords.empty()) {
      const Vec4 t = draw.texture_matrix * Vec4{g.texcoords[i].x, g.texcoords[i].y, 0.0f, 1.0f};
      const float inv_q = t.w != 0.0f ? 1.0f / t.w : 1.0f;
      v.uv[0] = t.x * inv_q;
      v.uv[1] = t.y * inv_q;
    }
    if (!g.tangents.empty()) {
      const Vec4 t = g.tangents[i];
      const Vec4 e = draw.eye_from_model * Vec4{t.x, t.y, t.z, 0.0f};
      v.tangent[0] = e.x;
      v.tangent[1] = e.y;
      v.tangent[2] = e.z;
      // A mirroring transform flips cross(normal, tangent): the handedness flips with it.
      v.tangent[3] = (t.w < 0.0f) != mirrored ? -1.0f : 1.0f;
    }
  }
  // Normalized in a loop of their own: the square roots and divisions of independent
  // vertices overlap there.
  if (s.normalize_normals)
    for (int i = 0; i < end - begin; ++i) {
      const Vec3 n = normalize(Vec3{out[i].normal[0], out[i].normal[1], out[i].normal[2]});
      out[i].normal[0] = n.x;
      out[i].normal[1] = n.y;
      out[i].normal[2] = n.z;
    }
  if (needs_vertex_lighting(s, g.primitive)) light_vertices(s, frame.output, out, end - begin, scratch);
}

// ---------------------------------------------------------------------------------------
// Clipping. Planes in clip space, each as a dot product with (x, y, z, w) that must be
// >= 0 inside: near and far (-w <= z <= w), the guard band for x and y, and w > 0
// (which only matters for projections that can put points on the eye plane).

struct ClipPlanes {
  float plane[7][4];
  static constexpr int kCount = 7;
};

// The guard band is kGuardBandPixels around the target (not the viewport, which a GL
// program may place anywhere and make any size), so window coordinates of unclipped
// vertices always fit the fixed-point range. x_ndc in [x_lo, x_hi] becomes the planes
// x - x_lo w >= 0 and x_hi w - x >= 0; the same for y.
ClipPlanes make_clip_planes(double x_lo, double x_hi, double y_lo, double y_hi) {
  const auto f = [](double v) { return static_cast<float>(v); };
  return {{{0, 0, 1, 1},
           {0, 0, -1, 1},
           {-1, 0, 0, f(x_hi)},
           {1, 0, 0, f(-x_lo)},
           {0, -1, 0, f(y_hi)},
           {0, 1, 0, f(-y_lo)},
           {0, 0, 0, 1}}};
}

inline float plane_distance(const float* p, const float* clip) {
  return p[0] * clip[0] + p[1] * clip[1] + p[2] * clip[2] + p[3] * clip[3];
}

// Distance to the w > 0 plane, offset so that w exactly 0 counts as outside.
inline float distance_to(const ClipPlanes& planes, int k, const float* clip) {
  float d = plane_distance(planes.plane[k], clip);
  return k == 6 ? d - 1e-30f : d;
}

unsigned outcode(const ClipPlanes& planes, const float* clip) {
  unsigned code = 0;
  for (int k = 0; k < ClipPlanes::kCount; ++k)
    if (!(distance_to(planes, k, clip) >= 0.0f)) code |= 1u << k;
  return code;
}

// ---------------------------------------------------------------------------------------
// Triangle setup and binning.

// A chunk of up to kTrianglesPerChunk consecutive primitives of one draw, and the range
// [lo, hi) of vertex indices they use.
struct ChunkDesc {
  std::uint32_t draw;
  int first, count;
  std::uint32_t lo, hi;
  std::uint32_t group;  // VertexGroup of its batch
};

// Vertices [lo, hi) of a draw, computed for one batch at `offset` in the batch's arrays.
struct VertexGroup {
  std::uint32_t draw, lo, hi;
  std::size_t offset;
};

// Consecutive chunks set up, binned and rasterized together, and their vertex groups.
struct Batch {
  std::size_t chunk_begin, chunk_end, group_begin, group_end;
};

struct Chunk {
  std::uint32_t draw = 0;
  int first = 0, count = 0;  // triangles of the draw
  const VertexGroup* group = nullptr;
  std::vector<Record> records;
  std::vector<FlatRecord> flat;  // flat-shaded draws: one per record
  std::deque<VertexOut> clipped;  // vertices made by clipping (stable addresses)
  std::vector<std::uint32_t> bin_offsets;
  std::vector<std::uint16_t> bin_items;
};

constexpr int kTrianglesPerChunk = 2048;
constexpr unsigned kNonFinite = 0x80;  // outcode bit: a coordinate is NaN or infinite
constexpr int kVerticesPerChunk = 1024;
// A clipped triangle becomes at most 7 sub-triangles: 2048 * 7 < 2^16 records.
constexpr std::uint32_t kMaxChunks = 1u << 16;

struct SetupContext {
  const Frame* frame;
  const DrawState* state;
  int target_width, target_height;
  float vp_x, vp_y, vp_w, vp_h;
  int scissor_x0, scissor_y0, scissor_x1, scissor_y1;  // raster space, exclusive max
  int tile_size;
  int tiles_x;
  bool polygon = true;  // false for the quads of points and lines: no facing, no culling
};

// Flat colours of one source triangle, for both sides.
struct FlatColors {
  float front[4], front_spec[3], back[4], back_spec[3];
};

// A vertex in window space: fixed-point raster position (y down), window depth, 1/w.
struct ScreenVertex {
  std::int32_t x, y;
  float z, inv_w;
};

// Rounds half away from zero, like lround, without a library call. The guard band
// keeps values far inside +-2^29; the clamp (which also maps NaN to the low end) only
// guards against float rounding at its edge, so the conversion is always defined and
// edge-function products stay below 2^61.
inline std::int32_t round_to_fixed(float v) {
  constexpr float kLimit = 536870912.0f;  // 2^29
  v = v > -kLimit ? (v < kLimit ? v : kLimit) : -kLimit;
  return static_cast<std::int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f);
}

ScreenVertex to_screen(const SetupContext& ctx, const float* clip) {
  ScreenVertex sv;
  const float inv_w = 1.0f / clip[3];
  const float nx = clip[0] * inv_w, ny = clip[1] * inv_w, nz = clip[2] * inv_w;
  const float fx = ctx.vp_x + (nx + 1.0f) * 0.5f * ctx.vp_w;
  const float y_up = ctx.vp_y + (ny + 1.0f) * 0.5f * ctx.vp_h;
  const float fy = static_cast<float>(ctx.target_height) - y_up;
  const Viewport& vp = ctx.frame->viewport;
  sv.z = vp.depth_near + (vp.depth_far - vp.depth_near) * (nz + 1.0f) * 0.5f;
  sv.inv_w = inv_w;
  sv.x = round_to_fixed(fx * static_cast<float>(kOne));
  sv.y = round_to_fixed(fy * static_cast<float>(kOne));
  return sv;
}

void setup_screen_triangle(const SetupContext& ctx, const ScreenVertex* sv[3], const VertexOut* v[3],
                           const FlatColors* flat, Chunk& chunk);

void setup_triangle(const SetupContext& ctx, const VertexOut* a, const VertexOut* b, const VertexOut* c,
                    const FlatColors* flat, Chunk& chunk) {
  const VertexOut* v[3] = {a, b, c};
  const ScreenVertex s[3] = {to_screen(ctx, a->clip), to_screen(ctx, b->clip), to_screen(ctx, c->clip)};
  const ScreenVertex* sv[3] = {&s[0], &s[1], &s[2]};
  setup_screen_triangle(ctx, sv, v, flat, chunk);
}

// Whether any pixel centre in the record's pixel range is inside it, by the tile
// stage's rule (edges_of).
bool covers_a_sample(const Record& r) {
  const Edges e = edges_of(r);
  for (int py = r.min_y; py <= r.max_y; ++py)
    for (int px = r.min_x; px <= r.max_x; ++px) {
      const std::int64_t sx = std::int64_t(px) * kOne + kHalf, sy = std::int64_t(py) * kOne + kHalf;
      const std::int64_t e0 = e.a[0] * sx + e.b[0] * sy + e.c[0], e1 = e.a[1] * sx + e.b[1] * sy + e.c[1],
                         e2 = e.a[2] * sx + e.b[2] * sy + e.c[2];
      if ((e0 | e1 | e2) >= 0) return true;
    }
  return false;
}

void setup_screen_triangle(const SetupContext& ctx, const ScreenVertex* sv[3], const VertexOut* v[3],
                           const FlatColors* flat, Chunk& chunk) {
  Record r;
  for (int i = 0; i < 3; ++i) {
    r.x[i] = sv[i]->x;
    r.y[i] = sv[i]->y;
    r.z[i] = sv[i]->z;
    r.inv_w[i] = sv[i]->inv_w;
    r.v[i] = v[i];
  }
  // Twice the signed area in raster space (y down); GL's window space has y up, so a
  // counter-clockwise triangle there has a negative area here.
  std::int64_t area = (std::int64_t(r.x[1]) - r.x[0]) * (std::int64_t(r.y[2]) - r.y[0]) -
                      (std::int64_t(r.x[2]) - r.x[0]) * (std::int64_t(r.y[1]) - r.y[0]);
  if (area == 0) return;
  const DrawState& s = *ctx.state;
  bool ccw_in_gl = area < 0;
  bool front = !ctx.polygon || ccw_in_gl == s.front_ccw;
  if (ctx.polygon && ((s.cull == CullMode::kBack && !front) || (s.cull == CullMode::kFront && front))) return;
  r.back = !front;
  if (area < 0) {  // orient so that area > 0 and all edge functions are positive inside
    std::swap(r.x[1], r.x[2]);
    std::swap(r.y[1], r.y[2]);
    std::swap(r.z[1], r.z[2]);
    std::swap(r.inv_w[1], r.inv_w[2]);
    std::swap(r.v[1], r.v[2]);
  }
  std::int64_t min_x = std::min({r.x[0], r.x[1], r.x[2]});
  std::int64_t max_x = std::max({r.x[0], r.x[1], r.x[2]});
  std::int64_t min_y = std::min({r.y[0], r.y[1], r.y[2]});
  std::int64_t max_y = std::max({r.y[0], r.y[1], r.y[2]});
  // Pixel p's sample is at (p + 1/2): the first pixel with a sample >= min. kOne is a
  // power of two, so floor division is an arithmetic shift.
  r.min_x = static_cast<std::int32_t>(
      std::max<std::int64_t>((min_x - kHalf + kOne - 1) >> kSubpixelBits, ctx.scissor_x0));
  r.min_y = static_cast<std::int32_t>(
      std::max<std::int64_t>((min_y - kHalf + kOne - 1) >> kSubpixelBits, ctx.scissor_y0));
  r.max_x =
      static_cast<std::int32_t>(std::min<std::int64_t>((max_x - kHalf) >> kSubpixelBits, ctx.scissor_x1 - 1));
  r.max_y =
      static_cast<std::int32_t>(std::min<std::int64_t>((max_y - kHalf) >> kSubpixelBits, ctx.scissor_y1 - 1));
  if (r.min_x > r.max_x || r.min_y > r.max_y) return;
  // Small triangles (most of a dense mesh's) often cover no pixel centre at all: with
  // at most 4 candidate pixels, test them here and drop the triangle if none is inside,
  // before it costs binning and a tile's coverage pass.
  if ((std::int64_t(r.max_x) - r.min_x + 1) * (std::int64_t(r.max_y) - r.min_y + 1) <= 4 && !covers_a_sample(r))
    return;
  if (ctx.polygon && (s.polygon_offset_factor != 0.0f || s.polygon_offset_units != 0.0f)) {
    // glPolygonOffset: the depth plane's largest slope in pixels, times the factor, plus
    // units of the smallest resolvable depth difference (2^-24 for these float depths).
    const double x0 = r.x[0], y0 = r.y[0];
    const double ex1 = (r.x[1] - x0) / kOne, ey1 = (r.y[1] - y0) / kOne;
    const double ex2 = (r.x[2] - x0) / kOne, ey2 = (r.y[2] - y0) / kOne;
    const double dz1 = double(r.z[1]) - r.z[0], dz2 = double(r.z[2]) - r.z[0];
    const double det = ex1 * ey2 - ex2 * ey1;
    const double dzdx = (dz1 * ey2 - dz2 * ey1) / det, dzdy = (dz2 * ex1 - dz1 * ex2) / det;
    const double offset = s.polygon_offset_factor * std::max(std::fabs(dzdx), std::fabs(dzdy)) +
                          s.polygon_offset_units * (1.0 / 16777216.0);
    if (std::isfinite(offset))
      for (float& z : r.z) z = static_cast<float>(z + offset);
  }
  if (flat) {
    const float* col = r.back && s.two_sided ? flat->back : flat->front;
    const float* spec = r.back && s.two_sided ? flat->back_spec : flat->front_spec;
    FlatRecord f;
    std::copy(col, col + 4, f.color);
    std::copy(spec, spec + 3, f.spec);
    chunk.flat.push_back(f);
  }
  chunk.records.push_back(r);
}

// Clips a triangle that crosses planes `planes_hit` and sets up the pieces.
void clip_and_setup(const SetupContext& ctx, const ClipPlanes& planes, unsigned planes_hit,
                    const VertexOut* a, const VertexOut* b, const VertexOut* c, const FlatColors* flat,
                    Chunk& chunk) {
  // Sutherland-Hodgman on a polygon of at most 3 + 7 vertices.
  const VertexOut* poly[2][12];
  int count = 3;
  poly[0][0] = a;
  poly[0][1] = b;
  poly[0][2] = c;
  int cur = 0;
  for (int k = 0; k < ClipPlanes::kCount && count >= 3; ++k) {
    if (!(planes_hit & (1u << k))) continue;
    int out = 0;
    for (int i = 0; i < count; ++i) {
      const VertexOut* p = poly[cur][i];
      const VertexOut* q = poly[cur][(i + 1) % count];
      float dp = distance_to(planes, k, p->clip), dq = distance_to(planes, k, q->clip);
      bool p_in = dp >= 0.0f, q_in = dq >= 0.0f;
      if (p_in) poly[1 - cur][out++] = p;
      if (p_in != q_in) {
        // Interpolate from the inside vertex towards the outside one, so the new vertex
        // is the same whichever way the shared edge is walked (no cracks).
        const VertexOut* in = p_in ? p : q;
        const VertexOut* ov = p_in ? q : p;
        float din = p_in ? dp : dq, dout = p_in ? dq : dp;
        float t = din / (din - dout);
        chunk.clipped.push_back(lerp(*in, *ov, t));
        poly[1 - cur][out++] = &chunk.clipped.back();
      }
    }
    count = out;
    cur = 1 - cur;
  }
  for (int i = 1; i + 1 < count; ++i) {
    // Fan from the last vertex keeps the provoking (last) vertex of the source
    // triangle in every piece when it was not clipped away.
    setup_triangle(ctx, poly[cur][i - 1], poly[cur][i], poly[cur][count - 1], flat, chunk);
  }
}

// Lights the flat faces of a chunk: once per triangle, at the centroid with the
// geometric face normal, or by taking the provoking vertex's lit colours.
// `verts` holds the draw's vertices from index `lo` on.
void flat_colors(const DrawState& s, RenderOutput output, const Draw& draw, const VertexOut* verts,
                 std::uint32_t lo, int first, int count, std::vector<FlatColors>& out, ShadeScratch& k) {
  out.resize(count);
  const auto& idx = draw.geometry.indices;
  const int n_verts = vertices_per(draw.geometry.primitive);
  if (!s.lit) {
    for (int t = 0; t < count; ++t) {
      const VertexOut& pv = verts[idx[n_verts * (first + t) + n_verts - 1] - lo];
      FlatColors& f = out[t];
      for (int c = 0; c < 4; ++c) f.front[c] = f.back[c] = pv.color[c];
      for (int c = 0; c < 3; ++c) f.front_spec[c] = f.back_spec[c] = 0.0f;
    }
    return;
  }
  if (flat_at_vertex(s, draw.geometry.primitive)) {
    for (int t = 0; t < count; ++t) {
      const VertexOut& pv = verts[idx[n_verts * (first + t) + n_verts - 1] - lo];
      FlatColors& f = out[t];
      std::copy(pv.lit, pv.lit + 4, f.front);
      std::copy(pv.lit_spec, pv.lit_spec + 3, f.front_spec);
      std::copy(pv.back_lit, pv.back_lit + 4, f.back);
      std::copy(pv.back_lit_spec, pv.back_lit_spec + 3, f.back_spec);
    }
    return;
  }
  for (int side = 0; side < (s.two_sided ? 2 : 1); ++side) {
    for (int base = 0; base < count; base += ShadeScratch::kCapacity) {
      int n = std::min(ShadeScratch::kCapacity, count - base);
      for (int i = 0; i < n; ++i) {
        const std::uint32_t* tri = &idx[3 * (first + base + i)];
        const VertexOut& v0 = verts[tri[0] - lo];
        const VertexOut& v1 = verts[tri[1] - lo];
        const VertexOut& v2 = verts[tri[2] - lo];
        Vec3 p0{v0.eye[0], v0.eye[1], v0.eye[2]}, p1{v1.eye[0], v1.eye[1], v1.eye[2]},
            p2{v2.eye[0], v2.eye[1], v2.eye[2]};
        Vec3 normal = normalize(cross(p1 - p0, p2 - p0));
        // Agree with the vertex normals, so a mesh wound the other way round from its
        // normals is still lit from the side its normals face.
        Vec3 vsum{v0.normal[0] + v1.normal[0] + v2.normal[0], v0.normal[1] + v1.normal[1] + v2.normal[1],
                  v0.normal[2] + v1.normal[2] + v2.normal[2]};
        if (dot(normal, vsum) < 0.0f) normal = -normal;
        if (side == 1) normal = -normal;
        Vec3 centroid = (p0 + p1 + p2) * (1.0f / 3.0f);
        k.px[i] = centroid.x;
        k.py[i] = centroid.y;
        k.pz[i] = centroid.z;
        k.nx[i] = normal.x;
        k.ny[i] = normal.y;
        k.nz[i] = normal.z;
        for (int c = 0; c < 4; ++c) k.col[c][i] = (v0.color[c] + v1.color[c] + v2.color[c]) * (1.0f / 3.0f);
      }
      shade_side(s, side, k, n);
      for (int i = 0; i < n; ++i) {
        FlatColors& f = out[base + i];
        vertex_colors(k, i, s.separate_specular, output, side == 0 ? f.front : f.back,
                      side == 0 ? f.front_spec : f.back_spec);
      }
    }
  }
  if (!s.two_sided) {
    for (auto& f : out) {
      std::copy(f.front, f.front + 4, f.back);
      std::copy(f.front_spec, f.front_spec + 3, f.back_spec);
    }
  }
}

// Points and lines become quads in clip space (GL's non-antialiased rules, GL 2.1
// sections 3.3 and 3.4.2): a point is a square of the rounded size centred on the
// vertex; a line is a parallelogram whose short sides are vertical for x-major lines and
// horizontal otherwise, of the rounded width. The corners carry their endpoint's
// attributes, so interpolation along the line stays perspective-correct.
VertexOut offset_in_pixels(const SetupContext& ctx, const VertexOut& v, float dx, float dy) {
  VertexOut r = v;
  r.clip[0] += dx * 2.0f / ctx.vp_w * v.clip[3];
  r.clip[1] += dy * 2.0f / ctx.vp_h * v.clip[3];
  return r;
}

template <typename Emit>
void expand_point(const SetupContext& ctx, const VertexOut& v, Chunk& chunk, Emit emit) {
  const float* c = v.clip;
  // A point whose centre is outside the view volume is discarded entirely.
  if (!(c[3] > 0.0f) || std::fabs(c[0]) > c[3] || std::fabs(c[1]) > c[3] || std::fabs(c[2]) > c[3]) return;
  const float h = std::max(1.0f, std::round(ctx.state->point_size)) * 0.5f;
  chunk.clipped.push_back(offset_in_pixels(ctx, v, -h, -h));
  const VertexOut* a = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, v, h, -h));
  const VertexOut* b = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, v, h, h));
  const VertexOut* d = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, v, -h, h));
  const VertexOut* e = &chunk.clipped.back();
  emit(a, b, d);
  emit(a, d, e);
}

template <typename Emit>
void expand_line(const SetupContext& ctx, const VertexOut& v0, const VertexOut& v1, Chunk& chunk, Emit emit) {
  // Clip the segment at the near, far and w > 0 planes first, so both ends project.
  float t0 = 0.0f, t1 = 1.0f;
  const float planes[3][4] = {{0, 0, 1, 1}, {0, 0, -1, 1}, {0, 0, 0, 1}};
  for (const auto& p : planes) {
    float d0 = plane_distance(p, v0.clip), d1 = plane_distance(p, v1.clip);
    if (p[3] == 1 && p[2] == 0) d0 -= 1e-30f, d1 -= 1e-30f;
    if (d0 < 0 && d1 < 0) return;
    if (d0 < 0) t0 = std::max(t0, d0 / (d0 - d1));
    if (d1 < 0) t1 = std::min(t1, d0 / (d0 - d1));
  }
  if (t0 >= t1) return;
  const VertexOut a = t0 > 0 ? lerp(v0, v1, t0) : v0;
  const VertexOut b = t1 < 1 ? lerp(v0, v1, t1) : v1;
  const float dx = (b.clip[0] / b.clip[3] - a.clip[0] / a.clip[3]) * ctx.vp_w;
  const float dy = (b.clip[1] / b.clip[3] - a.clip[1] / a.clip[3]) * ctx.vp_h;
  const float h = std::max(1.0f, std::round(ctx.state->line_width)) * 0.5f;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const float ox = x_major ? 0.0f : h, oy = x_major ? h : 0.0f;
  chunk.clipped.push_back(offset_in_pixels(ctx, a, -ox, -oy));
  const VertexOut* a0 = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, a, ox, oy));
  const VertexOut* a1 = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, b, ox, oy));
  const VertexOut* b1 = &chunk.clipped.back();
  chunk.clipped.push_back(offset_in_pixels(ctx, b, -ox, -oy));
  const VertexOut* b0 = &chunk.clipped.back();
  emit(a0, a1, b1);
  emit(a0, b1, b0);
}

void bin_chunk(const SetupContext& ctx, Chunk& chunk) {
  const int tiles_x = ctx.tiles_x, size = ctx.tile_size;
  const int tiles_y = (ctx.target_height + size - 1) / size;
  // Tile sizes are powers of two and records' pixel ranges lie in the target (>= 0):
  // shifts, not divisions.
  const int shift = std::countr_zero(static_cast<unsigned>(size));
  chunk.bin_offsets.assign(static_cast<std::size_t>(tiles_x) * tiles_y + 1, 0);
  for (const Record& r : chunk.records)
    for (int ty = r.min_y >> shift; ty <= r.max_y >> shift; ++ty)
      for (int tx = r.min_x >> shift; tx <= r.max_x >> shift; ++tx)
        ++chunk.bin_offsets[ty * tiles_x + tx + 1];
  for (std::size_t i = 1; i < chunk.bin_offsets.size(); ++i) chunk.bin_offsets[i] += chunk.bin_offsets[i - 1];
  chunk.bin_items.resize(chunk.bin_offsets.back());
  std::vector<std::uint32_t> fill(chunk.bin_offsets.begin(), chunk.bin_offsets.end() - 1);
  for (std::size_t i = 0; i < chunk.records.size(); ++i) {
    const Record& r = chunk.records[i];
    for (int ty = r.min_y >> shift; ty <= r.max_y >> shift; ++ty)
      for (int tx = r.min_x >> shift; tx <= r.max_x >> shift; ++tx)
        chunk.bin_items[fill[ty * tiles_x + tx]++] = static_cast<std::uint16_t>(i);
  }
}

}  // namespace

struct Pipeline::Impl {
  explicit Impl(int threads) : pool(threads) {}
  ThreadPool pool;
  std::vector<std::unique_ptr<TileScratch>> tile_scratch;
  std::vector<std::unique_ptr<ShadeScratch>> shade_scratch;
  // The frame's chunks, their batches and the batches' vertex groups.
  std::vector<ChunkDesc> chunk_descs;
  std::vector<Batch> batches;
  std::vector<VertexGroup> groups;
  // One batch's vertex outputs, window positions of unclipped vertices and clip outcodes
  // (kNonFinite), group after group.
  std::vector<VertexOut> vertices;
  std::vector<ScreenVertex> screen;
  std::vector<std::uint8_t> codes;
  std::vector<Chunk> chunks;  // one batch's
  std::vector<int> run_tiles;
  std::vector<std::uint32_t> tile_items;  // per tile: records binned to it in the batch
  std::vector<std::vector<FlatColors>> flat_scratch;
  std::vector<std::vector<std::uint8_t>> won_storage;  // per worker: TileScratch::won

  std::vector<TileState> tile_states;
  std::vector<ChunkView> chunk_views;
  TileFn tile_kernel = generic::run_tile;  // the selected instruction set's, set per frame

  void render(const Frame& frame, const ColorTarget& color, float* depth);
  void make_batches(std::size_t budget);
  template <class Progress>
  void run_batch(const Frame& frame, const SetupContext& ctx, const ClipPlanes& planes, const Batch& batch,
                 TileJob& job, bool all_tiles, Progress progress);
  void encode_float_target(const ColorTarget& t);
};

Pipeline::Pipeline(int threads) : impl_(std::make_unique<Impl>(threads)) {}
Pipeline::~Pipeline() = default;
int Pipeline::threads() const { return impl_->pool.size(); }

void Pipeline::render(const Frame& frame, const ColorTarget& color, float* depth) {
  impl_->render(frame, color, depth);
}

namespace {

TileFn tile_kernel_for(Isa isa) {
  switch (isa) {
    case Isa::kAvx512: return avx512::run_tile;
    case Isa::kAvx2: return avx2::run_tile;
    case Isa::kGeneric: break;
  }
  return generic::run_tile;
}

TileState tile_state_of(const DrawState& s) {
  TileState t;
  t.lighting = &s.lighting_model();
  t.textures = s.textures.any() ? &s.textures : nullptr;
  t.shadows = s.shadows.get();
  t.shader = s.shader.get();
  if (s.shader) t.textures = nullptr, t.shadows = nullptr;
  t.front = s.front;
  t.back = s.back;
  t.color_material_front = s.color_material;
  t.color_material_back = s.back_color();
  t.scene_ambient = s.lighting_model().scene_ambient;
  t.shading = s.shading;
  t.depth_func = s.depth_func;
  t.lit = s.lit;
  t.two_sided = s.two_sided;
  t.separate_specular = s.separate_specular;
  t.depth_test = s.depth_test;
  t.depth_write = s.depth_write;
  return t;
}

}  // namespace

void check_tile_size(int size) {
  if (size == 0) return;
  if (size < kMinTileSize || size > kMaxTileSize || (size & (size - 1)) != 0)
    throw InputError("tile size " + std::to_string(size) + " is not a power of two from " +
                     std::to_string(kMinTileSize) + " to " + std::to_string(kMaxTileSize));
}

void Pipeline::Impl::render(const Frame& frame, const ColorTarget& target, float* depth) {
  if (target.width < 1 || target.height < 1 || target.width > kMaxImageSide || target.height > kMaxImageSide)
    throw LimitError("render target size is outside 1.." + std::to_string(kMaxImageSide));
  check_tile_size(frame.tile_size);
  // Decided here, before any worker runs, so that a refused SOFTLIGHT_ISA is reported
  // once and every kernel of the frame runs the same set.
  tile_kernel = tile_kernel_for(selected_isa());
  const int threads = pool.size();
  while (static_cast<int>(shade_scratch.size()) < threads)
    shade_scratch.push_back(std::make_unique<ShadeScratch>());
  while (static_cast<int>(tile_scratch.size()) < threads)
    tile_scratch.push_back(std::make_unique<TileScratch>());
  flat_scratch.resize(threads);
  won_storage.resize(static_cast<std::size_t>(threads));

  // Every draw's attributes and indices are checked before anything is drawn, and each
  // chunk of primitives gets the range of vertices it uses (one pass over the indices).
  std::size_t chunk_count = 0;
  for (const Draw& d : frame.draws) {
    if (d.state >= frame.states.size()) throw Error("draw refers to a missing state");
    const DrawGeometry& g = d.geometry;
    const std::size_t nv = g.vertex_count();
    if ((!g.normals.empty() && g.normals.size() != nv) || (!g.colors.empty() && g.colors.size() != nv) ||
        (!g.texcoords.empty() && g.texcoords.size() != nv) || (!g.tangents.empty() && g.tangents.size() != nv) ||
        g.indices.size() % vertices_per(g.primitive) != 0)
      throw Error("draw has inconsistent vertex attributes");
    chunk_count += (g.indices.size() / vertices_per(g.primitive) + kTrianglesPerChunk - 1) / kTrianglesPerChunk;
  }
  if (chunk_count > kMaxChunks)
    throw LimitError("frame has more than " + std::to_string(std::size_t(kMaxChunks) * kTrianglesPerChunk) +
                     " triangles");
  chunk_descs.clear();
  for (std::size_t d = 0; d < frame.draws.size(); ++d) {
    const DrawGeometry& g = frame.draws[d].geometry;
    const int per = vertices_per(g.primitive);
    const int nt = static_cast<int>(g.indices.size() / per);
    const std::size_t nv = g.vertex_count();
    for (int b = 0; b < nt; b += kTrianglesPerChunk) {
      const int count = std::min(kTrianglesPerChunk, nt - b);
      const std::uint32_t* idx = g.indices.data() + static_cast<std::size_t>(per) * b;
      std::uint32_t lo = idx[0], hi = idx[0];
      for (int i = 1; i < per * count; ++i) {
        lo = std::min(lo, idx[i]);
        hi = std::max(hi, idx[i]);
      }
      if (hi >= nv) throw Error("draw index out of range");
      chunk_descs.push_back({static_cast<std::uint32_t>(d), b, count, lo, hi + 1, 0});
    }
  }
  make_batches(frame.batch_bytes == 0 ? kDefaultBatchBytes : frame.batch_bytes);
  SetupContext ctx;
  ctx.frame = &frame;
  ctx.target_width = target.width;
  ctx.target_height = target.height;
  const Viewport& vp = frame.viewport;
  const int vw = vp.width > 0 ? vp.width : target.width;
  const int vh = vp.height > 0 ? vp.height : target.height;
  ctx.vp_x = static_cast<float>(vp.x);
  ctx.vp_y = static_cast<float>(vp.y);
  ctx.vp_w = static_cast<float>(vw);
  ctx.vp_h = static_cast<float>(vh);
  // Scissor to the viewport, in raster space (y down), in 64 bits: a GL viewport may
  // lie anywhere.
  const auto clamp_to = [](std::int64_t v, int hi) { return static_cast<int>(std::clamp<std::int64_t>(v, 0, hi)); };
  const std::int64_t vx = vp.x, vy = vp.y, th = target.height;
  ctx.scissor_x0 = clamp_to(vx, target.width);
  ctx.scissor_x1 = clamp_to(vx + vw, target.width);
  ctx.scissor_y0 = clamp_to(th - (vy + vh), target.height);
  ctx.scissor_y1 = clamp_to(th - vy, target.height);
  ctx.tile_size = frame.tile_size == 0 ? kDefaultTileSize : frame.tile_size;
  ctx.tiles_x = (target.width + ctx.tile_size - 1) / ctx.tile_size;
  // Window x = vp.x + (x_ndc + 1) vw / 2 within [-G, W + G]; window y (up) likewise.
  const double guard = kGuardBandPixels;
  const ClipPlanes planes = make_clip_planes(
      (-guard - vx) * 2.0 / vw - 1.0, (target.width + guard - vx) * 2.0 / vw - 1.0,
      (-guard - vy) * 2.0 / vh - 1.0, (target.height + guard - vy) * 2.0 / vh - 1.0);

  tile_states.clear();
  for (const DrawState& st : frame.states) tile_states.push_back(tile_state_of(st));
  TileJob job;
  job.states = tile_states.data();
  job.target = target;
  job.depth = depth;
  job.tile_size = ctx.tile_size;
  job.ambient_occlusion = frame.ambient_occlusion;
  job.depth_only = frame.depth_only;
  job.tiles_x = ctx.tiles_x;
  job.output = frame.output;
  job.clear_color_value = frame.clear_color_value;
  job.clear_depth_value = frame.clear_depth_value;
  job.clear_rect = frame.clear_rect;
  const int tiles_y = (target.height + ctx.tile_size - 1) / ctx.tile_size;
  const int tile_count = ctx.tiles_x * tiles_y;
  const bool several = batches.size() > 1;
  const bool raw_float = several && target.format == TargetFormat::kRgba32f && target.gamma == Gamma::kSrgb;
  for (std::size_t b = 0; b < batches.size(); ++b) {
    const bool first = b == 0, last = b + 1 == batches.size();
    // The first batch clears and visits every tile; later ones only the tiles their
    // triangles touch, and only their depths and the pixels they win.
    job.clear_color = first && frame.clear_color;
    job.clear_depth = first && frame.clear_depth;
    job.float_encoded_store = !raw_float;
    job.whole_tile = first;
    run_batch(frame, ctx, planes, batches[b], job, first, [&](int done, int in_batch) {
      if (!frame.progress) return;
      // Tiles of all batches, each batch counting as a whole frame's tiles.
      const std::int64_t per = tile_count, all = per * static_cast<std::int64_t>(batches.size());
      const std::int64_t at = per * static_cast<std::int64_t>(b) + (in_batch > 0 ? done * per / in_batch : per);
      const std::int64_t scale = all > (1 << 30) ? all / (1 << 30) + 1 : 1;  // int range
      frame.progress(static_cast<int>(at / scale), static_cast<int>(all / scale));
    });
    if (last && raw_float) encode_float_target(target);
  }
}

// Splits the frame's chunks into batches whose vertex outputs and records fit `budget`
// bytes (a batch holds at least one chunk whatever its size).
void Pipeline::Impl::make_batches(std::size_t budget) {
  constexpr std::size_t kVertexBytes = sizeof(VertexOut) + sizeof(ScreenVertex) + 1;
  constexpr std::size_t kTriangleBytes = sizeof(Record) + 2 * sizeof(std::uint16_t);
  batches.clear();
  groups.clear();
  Batch cur{0, 0, 0, 0};
  std::size_t nverts = 0, triangles = 0;
  for (std::size_t ci = 0; ci < chunk_descs.size(); ++ci) {
    ChunkDesc& c = chunk_descs[ci];
    bool extend = cur.group_end > cur.group_begin && groups.back().draw == c.draw;
    std::size_t added = c.hi - c.lo;
    if (extend) {
      const VertexGroup& g = groups.back();
      added = (std::max(g.hi, c.hi) - std::min(g.lo, c.lo)) - (g.hi - g.lo);
    }
    if (cur.chunk_end > cur.chunk_begin &&
        (nverts + added) * kVertexBytes + (triangles + c.count) * kTriangleBytes > budget) {
      batches.push_back(cur);
      cur = {ci, ci, groups.size(), groups.size()};
      nverts = triangles = 0;
      extend = false;
      added = c.hi - c.lo;
    }
    if (extend) {
      VertexGroup& g = groups.back();
      g.lo = std::min(g.lo, c.lo);
      g.hi = std::max(g.hi, c.hi);
    } else {
      groups.push_back({c.draw, c.lo, c.hi, 0});
      cur.group_end = groups.size();
    }
    c.group = static_cast<std::uint32_t>(groups.size() - 1);
    nverts += added;
    triangles += static_cast<std::size_t>(c.count);
    cur.chunk_end = ci + 1;
  }
  batches.push_back(cur);  // the only one, empty, for a frame without primitives
}

// The front half of one batch (vertex stage, clipping, setup and binning), then the tile
// stage over the tiles it touches (every tile when `all_tiles`).
template <class Progress>
void Pipeline::Impl::run_batch(const Frame& frame, const SetupContext& ctx, const ClipPlanes& planes,
                               const Batch& batch, TileJob& job, bool all_tiles, Progress progress) {
  // 1. Vertex stage, in pieces of kVerticesPerChunk across the batch's vertex groups.
  // Vertices inside every clip plane also get their window position here, once,
  // rather than once per triangle that uses them.
  std::size_t total = 0;
  for (std::size_t gi = batch.group_begin; gi < batch.group_end; ++gi) {
    groups[gi].offset = total;
    total += groups[gi].hi - groups[gi].lo;
  }
  // Grown to the size asked for, not doubled: these are the front half's biggest arrays.
  if (vertices.size() < total) {
    vertices = std::vector<VertexOut>(total);
    screen = std::vector<ScreenVertex>(total);
    codes = std::vector<std::uint8_t>(total);
  }
  struct VertexJob {
    const VertexGroup* group;
    std::uint32_t begin, end;
  };
  std::vector<VertexJob> vjobs;
  for (std::size_t gi = batch.group_begin; gi < batch.group_end; ++gi)
    for (std::uint32_t v = groups[gi].lo; v < groups[gi].hi; v += kVerticesPerChunk)
      vjobs.push_back({&groups[gi], v, std::min<std::uint32_t>(groups[gi].hi, v + kVerticesPerChunk)});
  pool.parallel_for(static_cast<int>(vjobs.size()), [&](int j, int worker) {
    const VertexJob& vj = vjobs[j];
    const std::size_t at = vj.group->offset + (vj.begin - vj.group->lo);
    VertexOut* v = vertices.data() + at;
    run_vertices(frame, frame.draws[vj.group->draw], static_cast<int>(vj.begin), static_cast<int>(vj.end), v,
                 *shade_scratch[worker]);
    for (std::uint32_t i = 0; i < vj.end - vj.begin; ++i) {
      bool finite = true;
      for (float f : v[i].clip) finite = finite && std::isfinite(f);
      const unsigned code = finite ? outcode(planes, v[i].clip) : kNonFinite;
      codes[at + i] = static_cast<std::uint8_t>(code);
      if (code == 0) screen[at + i] = to_screen(ctx, v[i].clip);
    }
  });

  // 2. Clipping, setup and binning, in chunks of triangles.
  const std::size_t batch_chunks = batch.chunk_end - batch.chunk_begin;
  if (chunks.size() < batch_chunks) chunks.resize(batch_chunks);
  for (std::size_t i = 0; i < batch_chunks; ++i) {
    const ChunkDesc& c = chunk_descs[batch.chunk_begin + i];
    chunks[i].draw = c.draw;
    chunks[i].first = c.first;
    chunks[i].count = c.count;
    chunks[i].group = &groups[c.group];
  }
  pool.parallel_for(static_cast<int>(batch_chunks), [&](int ci, int worker) {
    Chunk& chunk = chunks[ci];
    chunk.records.clear();
    chunk.records.reserve(static_cast<std::size_t>(chunk.count));  // one per triangle unless clipped
    chunk.flat.clear();
    chunk.clipped.clear();
    const Draw& draw = frame.draws[chunk.draw];
    SetupContext local = ctx;
    local.state = &frame.states[draw.state];
    // The group's vertices, from index lo on.
    const std::uint32_t lo = chunk.group->lo;
    const VertexOut* verts = vertices.data() + chunk.group->offset;
    const std::uint8_t* code = codes.data() + chunk.group->offset;
    const ScreenVertex* sv = screen.data() + chunk.group->offset;
    std::vector<FlatColors>& flat = flat_scratch[worker];
    const bool is_flat = local.state->shading == ShadingMode::kFlat;
    if (is_flat)
      flat_colors(*local.state, frame.output, draw, verts, lo, chunk.first, chunk.count, flat,
                  *shade_scratch[worker]);
    const auto& idx = draw.geometry.indices;
    const Primitive prim = draw.geometry.primitive;
    local.polygon = prim == Primitive::kTriangles;
    if (local.state->scissor_test) {
      const WindowRect& r = local.state->scissor;
      const std::int64_t rx = r.x, ry = r.y, th = ctx.target_height;
      local.scissor_x0 = static_cast<int>(std::max<std::int64_t>(local.scissor_x0, rx));
      local.scissor_x1 = static_cast<int>(std::min<std::int64_t>(local.scissor_x1, rx + r.width));
      local.scissor_y0 = static_cast<int>(std::max<std::int64_t>(local.scissor_y0, th - (ry + r.height)));
      local.scissor_y1 = static_cast<int>(std::min<std::int64_t>(local.scissor_y1, th - ry));
    }
    auto emit = [&](const VertexOut* a, const VertexOut* b, const VertexOut* c, const FlatColors* fc) {
      unsigned ca = outcode(planes, a->clip), cb = outcode(planes, b->clip), cc = outcode(planes, c->clip);
      if (ca & cb & cc) return;  // all outside one plane
      if ((ca | cb | cc) == 0)
        setup_triangle(local, a, b, c, fc, chunk);
      else
        clip_and_setup(local, planes, ca | cb | cc, a, b, c, fc, chunk);
    };
    const int n_verts = vertices_per(prim);
    for (int t = 0; t < chunk.count; ++t) {
      const std::uint32_t* prim_idx = &idx[n_verts * (chunk.first + t)];
      if (prim == Primitive::kTriangles) {
        // Fast path: all three inside every plane, window positions already known.
        const std::uint32_t i0 = prim_idx[0] - lo, i1 = prim_idx[1] - lo, i2 = prim_idx[2] - lo;
        const unsigned any = code[i0] | code[i1] | code[i2];
        if (any & kNonFinite) continue;
        const FlatColors* fc = is_flat ? &flat[t] : nullptr;
        const VertexOut* v[3] = {&verts[i0], &verts[i1], &verts[i2]};
        if (any == 0) {
          const ScreenVertex* s3[3] = {&sv[i0], &sv[i1], &sv[i2]};
          setup_screen_triangle(local, s3, v, fc, chunk);
        } else if ((code[i0] & code[i1] & code[i2]) == 0) {
          clip_and_setup(local, planes, any, v[0], v[1], v[2], fc, chunk);
        }
        continue;
      }
      const VertexOut* v[3] = {};
      bool finite = true;
      for (int k = 0; k < n_verts; ++k) {
        v[k] = &verts[prim_idx[k] - lo];
        for (float f : v[k]->clip) finite = finite && std::isfinite(f);
      }
      if (!finite) continue;
      const FlatColors* fc = is_flat ? &flat[t] : nullptr;
      if (prim == Primitive::kLines)
        expand_line(local, *v[0], *v[1], chunk,
                    [&](const VertexOut* a, const VertexOut* b, const VertexOut* c) { emit(a, b, c, fc); });
      else
        expand_point(local, *v[0], chunk,
                     [&](const VertexOut* a, const VertexOut* b, const VertexOut* c) { emit(a, b, c, fc); });
    }
    bin_chunk(local, chunk);
  });

  // 3. Tiles: visibility, shading, store.
  chunk_views.clear();
  std::size_t records = 0;
  for (std::size_t i = 0; i < batch_chunks; ++i) {
    const Chunk& ch = chunks[i];
    if (ch.records.empty()) continue;
    records += ch.records.size();
    chunk_views.push_back(
        {ch.records.data(), ch.flat.empty() ? nullptr : ch.flat.data(), ch.bin_offsets.data(), ch.bin_items.data(),
         frame.draws[ch.draw].state});
  }
  job.chunks = chunk_views.data();
  job.chunk_count = static_cast<int>(chunk_views.size());
  // A tile visits at most every record of the batch once.
  const int threads = pool.size();
  for (int t = 0; t < threads; ++t) {
    if (won_storage[t].size() < records) won_storage[t].resize(records);
    tile_scratch[t]->won = won_storage[t].data();
  }
  const int tiles_y = (ctx.target_height + ctx.tile_size - 1) / ctx.tile_size;
  const int tile_count = ctx.tiles_x * tiles_y;
  // The tiles to run, those with the most triangles first, so that no long tile is
  // left to the end of the batch while the other threads wait.
  run_tiles.clear();
  tile_items.assign(static_cast<std::size_t>(tile_count), 0);
  for (const ChunkView& c : chunk_views)
    for (int t = 0; t < tile_count; ++t) tile_items[t] += c.bin_offsets[t + 1] - c.bin_offsets[t];
  for (int t = 0; t < tile_count; ++t)
    if (all_tiles || tile_items[t] > 0) run_tiles.push_back(t);
  // (std::sort with the tile as the tie-break: std::stable_sort's buffer trips a
  // sanitizer false positive with clang and libstdc++ 12.)
  std::sort(run_tiles.begin(), run_tiles.end(), [&](int a, int b) {
    return tile_items[a] != tile_items[b] ? tile_items[a] > tile_items[b] : a < b;
  });
  std::atomic<int> tiles_done{0};
  const int in_batch = static_cast<int>(run_tiles.size());
  pool.parallel_for(in_batch, [&](int i, int worker) {
    tile_kernel(job, run_tiles[i], *tile_scratch[worker]);
    progress(tiles_done.fetch_add(1, std::memory_order_relaxed) + 1, in_batch);
  });
  if (in_batch == 0) progress(0, 0);
}

// A float sRGB target drawn in several batches holds linear light until the end: the
// encoding the tile stage's store applies, once, over the whole target.
void Pipeline::Impl::encode_float_target(const ColorTarget& t) {
  pool.parallel_for(t.height, [&](int y, int) {
    float* p = reinterpret_cast<float*>(t.data + y * t.row_stride);
    for (int x = 0; x < t.width; ++x) {
      gamma_encode(t.gamma, p + 4 * x);
      store_pixel<TargetFormat::kRgba32f>(p + 4 * x, t.clamp, reinterpret_cast<std::uint8_t*>(p + 4 * x));
    }
  });
}

}  // namespace softlight
