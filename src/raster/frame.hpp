// A Frame is what the pipeline consumes (DESIGN.md, "Layers and data flow"): the
// projection, and an ordered list of draws, each with its geometry, transforms and a
// snapshot of the state it was issued with. The scene front end and the GL front end
// both build Frames; neither holds rendering code of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "lighting/lighting.hpp"
#include "raster/texture_source.hpp"
#include "softlight/image.hpp"
#include "softlight/material.hpp"
#include "softlight/math.hpp"
#include "softlight/raster.hpp"
#include "softlight/sampler.hpp"
#include "softlight/shading.hpp"

namespace softlight {

// A rectangle in GL window coordinates: lower-left corner (x, y), y up.
struct WindowRect {
  int x = 0, y = 0;
  int width = 0, height = 0;
};

// One texture as a draw samples it; the draw shares the texture's ownership.
struct TextureBinding {
  std::shared_ptr<const TextureSource> texture;  // null: this map is off
  SamplerState sampler;
  float lod_bias = 0.0f;  // added to the level of detail (GL_TEXTURE_LOD_BIAS)
  bool on() const { return texture != nullptr; }
};

// The textures of a draw, applied per pixel in every shading mode (texture
// coordinates are interpolated perspective-correct), in this order:
//   primary  = (lit or vertex) colour, with emission e replaced by e * emission texel
//   primary  = tex_env(color_env, clamp(primary), color texel)    (GL's texturing)
//   alpha   *= alpha texel's red channel
//   specular = specular * specular texel (RGB); needs separate specular to be kept apart
//   result   = clamp(primary + specular)
// `normal` (tangent-space RGB, 0.5 = 0) and `bump` (height in the red channel) change
// the shading normal; they need per-pixel lighting and tangents (DrawGeometry) and
// are ignored in Gouraud and flat shading, which light the vertex normals.
struct DrawTextures {
  TextureBinding color;  // GL_TEXTURE_2D, or a material's diffuse map (map_Kd)
  TexEnvMode color_env = TexEnvMode::kModulate;
  TextureBinding specular;  // map_Ks
  TextureBinding emission;  // map_Ke
  TextureBinding alpha;     // map_d
  TextureBinding normal;    // normal map
  TextureBinding bump;      // bump (height) map, map_Bump
  float bump_scale = 1.0f;  // height difference between neighbouring texels, times this
  bool any() const {
    return color.on() || specular.on() || emission.on() || alpha.on() || normal.on() || bump.on();
  }
  bool perturbs_normals() const { return normal.on() || bump.on(); }
};

// A depth map seen from a light: window depths in [0, 1] of the nearest surface, as
// the pipeline renders them (row 0 at the top).
struct ShadowMap {
  Mat4 clip_from_eye;  // the camera's eye space to the map's clip space
  int size = 0;        // size x size texels
  std::vector<float> depth;
  bool perspective = false;  // spot and point lights; orthographic for directional ones
  float near_plane = 0.0f, far_plane = 1.0f;  // of the map's projection (light-space distances)
  float texel_world = 0.0f;  // orthographic: a texel's side in eye-space units
  float tan_half_fov = 0.0f;  // perspective: a texel's side is 2 z tan / size at distance z
};

// The shadow of one light: one map (directional, spot) or six (a point light's cube,
// faces +x, -x, +y, -y, +z, -z of `axes`).
struct LightShadow {
  std::vector<ShadowMap> maps;
  Vec3 position_eye{0, 0, 0};  // point lights: the light in the camera's eye space
  Vec3 axes[6];                // point lights: each face's axis in the camera's eye space
  float bias = 0.0f;           // constant depth bias in eye-space units along the light's view
  float bias_texels = 0.0f;    // plus this many texel footprints at the receiving point
  float normal_offset = 0.0f;  // receivers move this many texels along their normal
  int pcf = 3;                 // percentage-closer filter: pcf x pcf bilinear taps
};

// The shadows of a frame's lights, one entry per light (null: the light casts none).
using LightShadows = std::vector<std::shared_ptr<const LightShadow>>;

// Everything about how a draw is lit and tested that is fixed for the whole draw. A
// state owns or shares what it refers to (lights, textures, shadows, shader), so a
// frame holds everything its draws use until it is rendered.
struct DrawState {
  // Lights already in eye space, shared by the draws that use them (null: no lights,
  // GL's default scene ambient). lighting_model() reads it.
  std::shared_ptr<const LightingModel> lighting;
  const LightingModel& lighting_model() const {
    static const LightingModel kNone;
    return lighting ? *lighting : kNone;
  }
  Material front;
  Material back;  // used for back faces when two_sided
  bool lit = true;  // false: the vertex colour as it is (glDisable(GL_LIGHTING))
  ShadingMode shading = ShadingMode::kPhong;
  FlatPoint flat_point = FlatPoint::kCentroid;
  bool two_sided = false;
  bool separate_specular = false;
  ColorMaterial color_material = ColorMaterial::kNone;
  // Colour material of back faces under two-sided lighting (glColorMaterial(GL_FRONT,
  // ...) leaves the back material alone); unset means the same as the front.
  std::optional<ColorMaterial> back_color_material;
  ColorMaterial back_color() const { return back_color_material.value_or(color_material); }
  CullMode cull = CullMode::kNone;
  // Which window-space winding is the front: counter-clockwise in GL's y-up window
  // coordinates (glFrontFace(GL_CCW)) unless false.
  bool front_ccw = true;
  bool depth_test = true;
  DepthTest depth_func = DepthTest::kLess;
  bool depth_write = true;
  bool normalize_normals = true;  // renormalize transformed normals (GL_NORMALIZE)
  float normal_scale = 1.0f;      // uniform factor applied to transformed normals (GL_RESCALE_NORMAL)
  Vec4 color{1, 1, 1, 1};         // the colour of vertices that have none
  Vec3 normal{0, 0, 1};           // the normal of vertices that have none (model space)
  float point_size = 1.0f;        // points: side of the square, in pixels (glPointSize)
  float line_width = 1.0f;        // lines: width in pixels (glLineWidth)
  bool scissor_test = false;      // discard pixels outside `scissor` (GL_SCISSOR_TEST)
  WindowRect scissor;
  DrawTextures textures;
  // Shadows: null, or one entry per light of `lighting` (null: the light casts none).
  std::shared_ptr<const LightShadows> shadows;
  // Replaces the lighting equation for this draw (include/softlight/shader.hpp); null
  // for the equation itself.
  std::shared_ptr<const SurfaceShader> shader;
  // glPolygonOffset: window depth += factor * max(|dz/dx|, |dz/dy|) + units * 2^-24 for
  // triangles (shadow maps use the factor as their slope-scaled bias).
  float polygon_offset_factor = 0.0f, polygon_offset_units = 0.0f;
};

enum class Primitive {
  kTriangles,  // indices three at a time; flat shading's provoking vertex is the third
  kLines,      // indices two at a time (segments); the provoking vertex is the second
  kPoints,     // one index per point
};

// Non-owning views of a draw's vertex data. `positions` holds (x, y, z, w) in model
// space; `normals`, `colors` and `texcoords` are empty or one per position. Primitives
// are `indices` taken as `primitive` says; front ends turn strips, fans, quads and
// polygons into these, ordering indices so the provoking vertex comes last. Points and
// lines are rasterized as squares and parallelograms (GL's non-antialiased rules),
// are never culled and always count as front-facing.
struct DrawGeometry {
  Primitive primitive = Primitive::kTriangles;
  std::span<const Vec4> positions;
  // Alternatively (x, y, z) with w = 1, when `positions` is empty.
  std::span<const Vec3> positions3;
  std::size_t vertex_count() const { return positions.empty() ? positions3.size() : positions.size(); }
  std::span<const Vec3> normals;
  std::span<const Vec4> colors;
  std::span<const Vec2> texcoords;
  // Per-vertex tangents for normal and bump maps: xyz along increasing u in model
  // space, w = +1 or -1 the handedness (bitangent = w * cross(normal, tangent)).
  // Empty, or one per position.
  std::span<const Vec4> tangents;
  std::span<const std::uint32_t> indices;
};

struct Draw {
  DrawGeometry geometry;
  Mat4 eye_from_model;
  Mat3 eye_from_model_normal;  // inverse-transpose of eye_from_model's upper 3x3
  // Applied to (u, v, 0, 1) per vertex, then divided by its w (GL's texture matrix).
  Mat4 texture_matrix = Mat4::identity();
  std::uint32_t state = 0;     // index into Frame::states
};

struct Viewport {
  int x = 0, y = 0;           // lower-left corner in GL window coordinates (y up)
  int width = 0, height = 0;  // 0 means the whole target
  float depth_near = 0.0f, depth_far = 1.0f;  // glDepthRange
};

struct Frame {
  RenderOutput output = RenderOutput::kColor;
  // Called after each finished tile with (tiles done, tiles in all), from worker
  // threads (the callee synchronizes). May be empty.
  std::function<void(int, int)> progress;
  Mat4 clip_from_eye;
  Viewport viewport;
  std::vector<DrawState> states;
  std::vector<Draw> draws;
  // What the draws' geometry views point into (meshes, generated normals and tangents),
  // held by the frame until it is rendered, as a front end records it.
  std::vector<std::shared_ptr<const void>> resources;
  bool clear_color = true;
  Vec4 clear_color_value{0, 0, 0, 1};
  bool clear_depth = true;
  float clear_depth_value = 1.0f;
  // Clears touch only this rectangle when it is not empty (glClear under the scissor test).
  WindowRect clear_rect;
  // Ambient occlusion: when set, width * height factors in [0, 1] for the target's
  // pixels (row 0 at the top) that scale the ambient term of every pixel shaded per
  // pixel (emission is left alone). Pixels shaded per vertex or per face take
  // colour - (1 - factor) a_m a_scene, the scene-ambient part of their colour.
  const float* ambient_occlusion = nullptr;
  // Visibility only: depth is tested and written, colour is neither read nor written
  // (the ColorTarget's data may be null). Shadow maps are rendered this way.
  bool depth_only = false;
  // Screen tile side in pixels; 0 means kDefaultTileSize (raster/pipeline.hpp lists the
  // sizes allowed: 8, 16, 32, 64). The image does not depend on it.
  int tile_size = 0;
  // Memory the front half may hold at once for vertex outputs and triangle records, in
  // bytes; 0 means kDefaultBatchBytes (raster/pipeline.hpp). A frame needing more is
  // drawn in batches of consecutive triangles, each set up, binned and rasterized
  // before the next. The image does not depend on it.
  std::size_t batch_bytes = 0;
};

// Pixel layouts the pipeline can write (OSMesa's formats among them).
enum class TargetFormat { kRgba8, kBgra8, kArgb8, kRgb8, kBgr8, kRgba32f };

// Where a target format keeps a pixel: bpp bytes; channel k of an 8-bit format in byte
// order[k] (order[3] < 0: no alpha); the float format as four floats, RGBA. The one
// table of the tile stage's stores and the GL layer's reads. layout_of is static: the
// per-ISA kernels use it (the rule at the top of raster/pipeline_internal.hpp).
struct PixelLayout {
  int bpp;
  int order[4];
};

static constexpr PixelLayout layout_of(TargetFormat f) {
  switch (f) {
    case TargetFormat::kRgba8: return {4, {0, 1, 2, 3}};
    case TargetFormat::kBgra8: return {4, {2, 1, 0, 3}};
    case TargetFormat::kArgb8: return {4, {1, 2, 3, 0}};
    case TargetFormat::kRgb8: return {3, {0, 1, 2, -1}};
    case TargetFormat::kBgr8: return {3, {2, 1, 0, -1}};
    case TargetFormat::kRgba32f: break;
  }
  return {16, {0, 1, 2, 3}};
}

// Where a frame's colours go. Row 0 of `data` is the top of the picture; a bottom-up
// buffer passes its last row and a negative stride.
struct ColorTarget {
  std::uint8_t* data = nullptr;
  int width = 0, height = 0;
  std::ptrdiff_t row_stride = 0;  // bytes from one row to the next (down the picture)
  TargetFormat format = TargetFormat::kRgba8;
  Gamma gamma = Gamma::kLinear;
  bool clamp = true;  // float targets: clamp to [0, 1]
};

}  // namespace softlight
