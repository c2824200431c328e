// The state of one GL context (GL 2.1 specification, chapter 6 state tables) and the
// draws it has issued but not yet rendered. The GL layer is a front end (DESIGN.md):
// this state becomes the engine's lights, materials and draws in a Frame, which
// softlight::Pipeline renders into the program's OSMesa buffer.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "raster/frame.hpp"
#include "raster/pipeline.hpp"
#include "softlight/texture.hpp"

namespace softlight::gl {

// Implementation limits (GL_MAX_* queries).
constexpr int kMaxLights = 8;
constexpr int kModelviewStackDepth = 32;
// Mesa's depths, which programs written against it rely on (GL's minimum is 2).
constexpr int kProjectionStackDepth = 32;
constexpr int kTextureStackDepth = 10;
// glPushAttrib and glPushClientAttrib stacks (GL_MAX_ATTRIB_STACK_DEPTH,
// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), as Mesa.
constexpr int kAttribStackDepth = 16;
constexpr int kClientAttribStackDepth = 16;
constexpr int kMaxListNesting = 64;
constexpr int kMaxViewportSide = kMaxImageSide;
// Display lists of one context (or of contexts sharing lists) may hold this many
// bytes of recorded commands; beyond it a command raises GL_OUT_OF_MEMORY and the
// list being compiled stops growing.
constexpr std::size_t kListMemoryCap = std::size_t(256) << 20;
// One list the program calls (glCallList, or each name of a glCallLists outside a
// list) replays at most this many bytes of lists, counting every list it calls, to
// any depth, each time that list runs, and each run as at least kListRunMinimumBytes.
// Without it nesting multiplies work without bound: 64 lists each calling the next
// twice, or one list calling itself twice, replay 2^64 lists. A list that would go
// beyond it is not run: the call raises GL_OUT_OF_MEMORY and runs no more lists. It is
// 16 times kListMemoryCap, so a scene list may call models' lists as many times as it
// likes while their sizes add up to 4 GiB (a list called directly always runs in full),
// and at most 2^20 lists run per call.
constexpr std::size_t kListReplayCap = std::size_t(16) * kListMemoryCap;
constexpr std::size_t kListRunMinimumBytes = 4096;
// Retained geometry of display lists (lists.cpp) beyond this many bytes is not kept;
// those blocks replay through their commands.
constexpr std::size_t kRetainedMemoryCap = std::size_t(256) << 20;
// Pending vertices that force a flush, to bound the memory of a long frame.
constexpr std::size_t kFlushVertexCount = std::size_t(1) << 20;
// The same for vertices that display lists' retained geometry references. They cost
// no copy, and every flush is a full pipeline pass, so the bound is far higher. (The
// pipeline bounds its own memory for a frame, drawing it in batches: Frame::batch_bytes.)
constexpr std::size_t kFlushRetainedVertexCount = std::size_t(1) << 22;
// Widths and point sizes the rasterizer accepts (GL_*_RANGE queries); larger
// requests are clamped to the maximum when drawing.
constexpr float kMaxPointSize = 64.0f;
constexpr float kMaxLineWidth = 64.0f;
// GL_MAX_TEXTURE_SIZE: the engine's largest texture side. Images of more than
// kMaxTextureTexels texels are refused with GL_OUT_OF_MEMORY.
constexpr int kMaxTextureSize = kMaxTextureSide;
// Levels glTexImage2D accepts: 0 .. log2(kMaxTextureSize).
constexpr int kMaxTextureLevel = kMaxTextureLevels - 1;

// One light's parameters as GL stores them (GL 2.1 table 6.11): position and spot
// direction already in eye space, transformed by the modelview matrix current when
// they were set.
struct LightState {
  Vec4 ambient{0, 0, 0, 1};
  Vec4 diffuse{0, 0, 0, 1};   // light 0: (1, 1, 1, 1)
  Vec4 specular{0, 0, 0, 1};  // light 0: (1, 1, 1, 1)
  Vec4 position{0, 0, 1, 0};
  Vec3 spot_direction{0, 0, -1};
  float spot_exponent = 0;
  float spot_cutoff = 180;
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  bool enabled = false;
};

// A material as GL stores it (GL 2.1 table 6.10), alpha included.
struct MaterialState {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  Vec4 specular{0, 0, 0, 1};
  Vec4 emission{0, 0, 0, 1};
  float shininess = 0;
};

// One client-side vertex array (glVertexPointer and friends). Index arrays have size
// 1; edge-flag arrays size 1 and type GL_UNSIGNED_BYTE (a GLboolean each).
struct ArrayState {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // as given; 0 means tightly packed
  const void* pointer = nullptr;
};

struct MatrixStack {
  MatrixStack() : matrices(1) {}
  std::vector<Mat4> matrices;  // back() is the top; starts with the identity
  int max_depth = 1;
  Mat4& top() { return matrices.back(); }
  const Mat4& top() const { return matrices.back(); }
};

// The geometry of one glBegin ... glEnd of a display list whose body holds only
// vertex attributes, assembled when the list is compiled so that replay hands the
// engine these arrays instead of re-issuing every vertex (lists.cpp). Immutable once
// built; draws referencing it share ownership until they are flushed.
struct RetainedBlock {
  GLenum mode = GL_POINTS;
  Primitive primitive = Primitive::kTriangles;
  std::vector<Vec4> positions;
  // Empty when the block never sets the attribute: its vertices then take the value
  // current at replay, which the draw's state carries.
  std::vector<Vec3> normals;
  std::vector<Vec4> colors;
  std::vector<Vec2> texcoords;
  // Filled polygons, lines or points of `mode` as end() orders them (provoking vertex
  // last); GL_QUADS splits differently under flat shading, so it keeps both orders.
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> flat_indices;
  // Blocks compiled from vertex arrays (glDrawArrays, glDrawElements) have no commands
  // in their list: the vertex of each element in order, to replay them as commands
  // (left empty when it would be the same as `indices`).
  std::vector<std::uint32_t> order;
  // The current values the block's commands leave behind.
  bool sets_normal = false, sets_color = false, sets_texcoord = false;
  Vec3 last_normal{0, 0, 1};
  Vec4 last_color{1, 1, 1, 1};
  Vec4 last_texcoord{0, 0, 0, 1};
  std::size_t bytes() const {
    return positions.size() * sizeof(Vec4) + normals.size() * sizeof(Vec3) + colors.size() * sizeof(Vec4) +
           texcoords.size() * sizeof(Vec2) +
           (indices.size() + flat_indices.size() + order.size()) * sizeof(std::uint32_t);
  }
};

// One texture image as glTexImage2D specified it (GL 2.1 table 6.23), its texels
// already expanded to RGBA the way the engine stores them (texture.hpp).
struct TextureLevelState {
  TextureImage image;  // width and height 0: not specified
  GLint internal_format = 1;
  TextureBaseFormat base = TextureBaseFormat::kLuminance;
  bool specified() const { return image.width > 0 && image.height > 0; }
};

// A texture object (GL 2.1 section 3.8.12): its images and parameters (table 6.22),
// and the engine texture built from them when a draw first needs it. The built
// texture is immutable and shared with the frames that sample it, so respecifying or
// deleting the object before they are rendered changes nothing they see.
struct TextureObject {
  GLuint name = 0;
  bool bound = false;  // glIsTexture: a name is a texture once it has been bound
  // GL_TEXTURE_1D or GL_TEXTURE_2D once first bound (0 before, and for the default
  // textures); binding it to the other target is GL_INVALID_OPERATION (section 3.8.12).
  // A 1D texture's images are width x 1.
  GLenum target = 0;
  std::array<TextureLevelState, kMaxTextureLevels> levels;
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
  Vec4 border_color{0, 0, 0, 0};
  float priority = 1.0f;
  // The engine texture of the images, for a mipmapped (all levels) or a level-0-only
  // minification filter; reset by every image change.
  std::shared_ptr<const TextureSource> built;
  bool built_mipmapped = false;
  bool built_valid = false;  // `built` is current (null: incomplete)
};

// The texture objects of a context and of contexts sharing its display lists, by
// name. Name 0 is each context's own default texture (Context::default_texture).
struct TextureStore {
  std::unordered_map<GLuint, std::shared_ptr<TextureObject>> objects;
  // Names glGenTextures returned that are not yet objects (not yet bound).
  std::unordered_set<GLuint> reserved;
  // Where glGenTextures starts looking for an unused name: one past the last name it
  // returned, so that generating k names one call at a time costs O(k), not O(k^2).
  // Names below it freed by glDeleteTextures are found again once the search wraps.
  GLuint next_name = 1;
  // Bumped by every change to a texture object, so that contexts sharing the objects
  // take a new draw-state snapshot when one they may sample changes.
  std::atomic<std::uint64_t> generation{0};
};

// A recorded display list: commands as a tagged vector of 32-bit words (lists.cpp),
// and the blocks of it that replay as retained geometry.
struct DisplayList {
  std::vector<std::uint32_t> words;
  struct Retained {
    std::uint32_t begin_word = 0;  // offset of the block's kBegin header
    std::uint32_t end_word = 0;    // offset just past its kEnd
    std::shared_ptr<const RetainedBlock> block;
  };
  std::vector<Retained> retained;  // in word order
  std::size_t retained_bytes = 0;
  // Pixel data of glTexImage2D / glTexSubImage2D commands, unpacked to RGBA when the
  // list was compiled; commands refer to them by index.
  std::vector<std::shared_ptr<const std::vector<Vec4>>> images;
  std::size_t image_bytes = 0;
  // Geometry of glDrawArrays / glDrawElements compiled into the list (Op::kRetained
  // refers to it by index).
  std::vector<std::shared_ptr<const RetainedBlock>> blocks;
  std::size_t block_bytes = 0;
  // What the list counts against kListMemoryCap.
  std::size_t bytes() const { return words.size() * sizeof(std::uint32_t) + image_bytes + block_bytes; }
};

// The display lists of a context, shared by contexts created with a share list.
struct ListStore {
  std::mutex mutex;
  std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists;
  std::size_t bytes = 0;  // recorded bytes of all lists, against kListMemoryCap
  // Bytes of all lists' retained geometry, against a cap of their own so that
  // retaining never makes recording run out of memory sooner.
  std::size_t retained_bytes = 0;
  // Texture objects are shared along with the lists, under the same mutex.
  TextureStore textures;
};

// A draw issued since the last flush; the Frame's Draw is built from it at flush time,
// when the vertex arrays below no longer move.
struct PendingDraw {
  Primitive primitive = Primitive::kTriangles;
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::uint32_t first_index = 0, index_count = 0;
  std::uint32_t state = 0;  // index into Context::frame_states
  Mat4 eye_from_model;
  Mat4 texture_matrix = Mat4::identity();
  // Set for a display list's retained geometry: the vertices are the block's arrays
  // and the indices `retained_indices`, not the context's arenas.
  std::shared_ptr<const RetainedBlock> block;
  std::span<const std::uint32_t> retained_indices;
};

// Evaluators (GL 1.1 section 5.1, table 6.23). Maps are indexed by their target's
// offset from GL_MAP1_COLOR_4 (1D) or GL_MAP2_COLOR_4 (2D): colour, index, normal,
// texture coordinates 1 to 4, vertex 3, vertex 4.
constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER, as Mesa
constexpr int kEvalMapCount = 9;
// Values per control point of each map index.
constexpr int kEvalMapComponents[kEvalMapCount] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

// One map's control points, packed: k floats per point, for a 2D map point (i, j) (i
// along u) at (i * vorder + j) * k. A 1D map has vorder 1 and the domain [v1, v2]
// unused.
struct EvalMap {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<float> points;
};
// The enables of the maps and GL_AUTO_NORMAL, which the eval and enable attribute
// groups save.
struct EvalEnables {
  std::array<bool, kEvalMapCount> map1{}, map2{};
  bool auto_normal = false;
};
// glMapGrid1 and glMapGrid2 (the eval group).
struct EvalGrids {
  int un1 = 1;
  float u1_1 = 0, u2_1 = 1;
  int un2 = 1, vn2 = 1;
  float u1_2 = 0, u2_2 = 1, v1_2 = 0, v2_2 = 1;
};
// The initial maps: order 1 with the control point of table 6.23 ((1, 1, 1, 1) colour,
// index 1, normal (0, 0, 1), texture coordinates and vertices (0, 0, 0, 1) cut to k).
std::array<EvalMap, kEvalMapCount> initial_eval_maps();

enum class ColorFormat { kRgba, kBgra, kArgb, kRgb, kBgr };

struct Context;
// One glPushAttrib or glPushClientAttrib: the state of the groups it saved, as closures
// that write it back (attrib.cpp), run in reverse order by the pop.
struct AttribRecord {
  GLbitfield mask = 0;
  std::vector<std::function<void(Context&)>> restores;
};

struct Context {
  explicit Context(ColorFormat format, int depth_bits, int stencil_bits, int accum_bits,
                   std::shared_ptr<ListStore> lists);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // ---- errors (GL 2.1 section 2.5): the first error is kept until glGetError.
  GLenum error = GL_NO_ERROR;
  void set_error(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }

  // ---- the OSMesa surface
  ColorFormat format;
  int depth_bits, stencil_bits, accum_bits;
  void* buffer = nullptr;
  GLenum buffer_type = 0;
  int width = 0, height = 0;
  int row_length = 0;  // OSMESA_ROW_LENGTH in pixels; 0: the buffer width
  bool y_up = true;    // OSMESA_Y_UP: row 0 of the buffer is the bottom of the picture
  bool clamp_float = false;  // OSMesaColorClamp
  bool ever_current = false;
  std::vector<float> depth;  // width * height window depths, row 0 at the top
  std::vector<std::uint8_t> depth_export;  // OSMesaGetDepthBuffer's copy
  std::unique_ptr<Pipeline> pipeline;
  ColorTarget color_target() const;
  int bytes_per_pixel() const;

  // ---- transformation state (table 6.5)
  GLenum matrix_mode = GL_MODELVIEW;
  MatrixStack modelview, projection, texture;
  MatrixStack& current_stack();
  int viewport[4] = {0, 0, 0, 0};
  float depth_range[2] = {0, 1};
  bool normalize = false, rescale_normal = false;

  // ---- current values (table 6.3)
  Vec4 color{1, 1, 1, 1};
  Vec3 normal{0, 0, 1};
  Vec4 texcoord{0, 0, 0, 1};
  // Colour index and edge flag (GL 1.1 table 6.5). The index is stored as given, as a
  // float; an RGBA context draws nothing differently for it.
  float index = 1;
  bool edge_flag = true;

  // ---- lighting (tables 6.9 to 6.11)
  bool lighting = false;
  GLenum shade_model = GL_SMOOTH;
  bool color_material = false;
  GLenum color_material_face = GL_FRONT_AND_BACK;
  GLenum color_material_mode = GL_AMBIENT_AND_DIFFUSE;
  Vec4 light_model_ambient{0.2f, 0.2f, 0.2f, 1.0f};
  bool local_viewer = false, two_side = false;
  GLenum color_control = GL_SINGLE_COLOR;
  MaterialState material[2];  // front, back
  LightState lights[kMaxLights];
  // Writes the current colour into the material properties glColorMaterial names
  // (GL 2.1 section 2.14.3), while GL_COLOR_MATERIAL is enabled.
  void apply_color_material();

  // ---- rasterization and per-fragment state (tables 6.12, 6.14, 6.19)
  float point_size = 1, line_width = 1;
  bool cull_face = false;
  GLenum cull_face_mode = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum polygon_mode[2] = {GL_FILL, GL_FILL};  // front, back
  // glPolygonOffset and its three enables (table 6.14). Only the fill enable reaches
  // the engine, which offsets triangles alone (docs/gl-support.md).
  float polygon_offset_factor = 0, polygon_offset_units = 0;
  bool polygon_offset_fill = false, polygon_offset_line = false, polygon_offset_point = false;
  bool scissor_test = false;
  int scissor[4] = {0, 0, 0, 0};
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_mask = true;
  bool dither = true;  // accepted, no effect (8-bit output is not dithered)
  Vec4 clear_color{0, 0, 0, 0};
  float clear_depth = 1;
  // glClearIndex (truncated to an integer, as Mesa stores it) and glIndexMask: kept for
  // queries and the attribute stack; an RGBA buffer has no index to clear or mask.
  GLuint clear_index = 0;
  GLuint index_mask = 0xFFFFFFFFu;
  GLenum hints[6] = {GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE};

  // ---- pixel store (table 6.17): pack[] and unpack[] hold swap bytes, lsb first,
  // row length, skip rows, skip pixels, alignment.
  int pack[6] = {0, 0, 0, 0, 0, 4};
  int unpack[6] = {0, 0, 0, 0, 0, 4};

  // ---- texturing (tables 6.20 to 6.22)
  bool texture_1d = false;
  bool texture_2d = false;
  // Each target's texture 0 is this context's own (default_texture for GL_TEXTURE_2D);
  // a null binding means that default texture.
  TextureObject default_texture, default_texture_1d;
  std::shared_ptr<TextureObject> bound_texture;     // GL_TEXTURE_2D
  std::shared_ptr<TextureObject> bound_texture_1d;  // GL_TEXTURE_1D
  TextureObject& texture_2d_object() { return bound_texture ? *bound_texture : default_texture; }
  TextureObject& texture_1d_object() { return bound_texture_1d ? *bound_texture_1d : default_texture_1d; }
  // The texture bound to `target` (GL_TEXTURE_1D or GL_TEXTURE_2D); null for any other.
  TextureObject* texture_object(GLenum target) {
    return target == GL_TEXTURE_2D ? &texture_2d_object() : target == GL_TEXTURE_1D ? &texture_1d_object() : nullptr;
  }
  // The proxy images of GL_PROXY_TEXTURE_1D ([0]) and GL_PROXY_TEXTURE_2D ([1]): sizes
  // and formats only (GL 1.1 section 3.8.1), all 0 where a request did not fit.
  std::array<TextureLevelState, kMaxTextureLevels> proxy_levels[2];
  // The texture draws sample: GL_TEXTURE_2D's when it is enabled, else GL_TEXTURE_1D's
  // when that is (GL 1.1 section 3.8.10), else null.
  TextureObject* enabled_texture() {
    return texture_2d ? &texture_2d_object() : texture_1d ? &texture_1d_object() : nullptr;
  }
  GLenum tex_env_mode = GL_MODULATE;
  Vec4 tex_env_color{0, 0, 0, 0};
  // True when draws issued now are textured (enabled_texture() is complete).
  bool texturing();
  // Fills s.textures from the texturing state (state.cpp); locks the texture store.
  void attach_textures(DrawState& s);

  // ---- evaluators (table 6.23)
  std::array<EvalMap, kEvalMapCount> eval_map1 = initial_eval_maps(), eval_map2 = initial_eval_maps();
  EvalEnables eval_enables;
  EvalGrids eval_grids;

  // ---- vertex arrays (table 6.6)
  ArrayState vertex_array, normal_array, color_array, texcoord_array;
  ArrayState index_array{false, 1, GL_FLOAT, 0, nullptr};
  ArrayState edge_flag_array{false, 1, GL_UNSIGNED_BYTE, 0, nullptr};
  // The client array a GL name stands for (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY,
  // GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY); null
  // for any other name.
  ArrayState* client_array(GLenum array) {
    switch (array) {
      case GL_VERTEX_ARRAY: return &vertex_array;
      case GL_NORMAL_ARRAY: return &normal_array;
      case GL_COLOR_ARRAY: return &color_array;
      case GL_TEXTURE_COORD_ARRAY: return &texcoord_array;
      case GL_INDEX_ARRAY: return &index_array;
      case GL_EDGE_FLAG_ARRAY: return &edge_flag_array;
      default: return nullptr;
    }
  }
  const ArrayState* client_array(GLenum array) const { return const_cast<Context*>(this)->client_array(array); }

  // ---- attribute stacks (GL 1.1 section 6.1.14): each entry restores the groups it
  // saved (attrib.cpp).
  std::vector<AttribRecord> attrib_stack, client_attrib_stack;

  // ---- glBegin / glEnd
  bool in_begin_end = false;
  GLenum begin_mode = GL_POINTS;
  std::uint32_t begin_first = 0;  // first vertex of the primitive in positions

  // ---- display lists (table 6.37 and section 5.4)
  std::shared_ptr<ListStore> list_store;
  GLuint list_base = 0;
  GLuint compiling_list = 0;  // 0: not compiling
  GLenum compiling_mode = 0;
  std::vector<std::uint32_t> compiling_words;
  std::vector<std::shared_ptr<const std::vector<Vec4>>> compiling_images;
  std::size_t compiling_image_bytes = 0;
  std::vector<std::shared_ptr<const RetainedBlock>> compiling_blocks;
  std::size_t compiling_block_bytes = 0;
  bool compiling_overflowed = false;
  int list_depth = 0;  // nesting of glCallList execution
  // Bytes of lists the outermost list being called has replayed, nested lists
  // included, against kListReplayCap; stopped once a list did not fit.
  std::size_t list_replay_bytes = 0;
  bool list_replay_stopped = false;
  // True when a command must be recorded into the list being compiled.
  bool recording() const { return compiling_list != 0 && list_depth == 0; }
  // True when a command must also be executed (not compiling, or compile and execute).
  bool executing() const { return compiling_list == 0 || compiling_mode == GL_COMPILE_AND_EXECUTE || list_depth > 0; }

  // ---- draws since the last flush
  std::vector<Vec4> positions;
  std::vector<Vec3> normals;
  std::vector<Vec4> colors;
  std::vector<Vec2> texcoords;
  // Each vertex's edge flag: only glPolygonMode(GL_LINE / GL_POINT) reads them, when
  // the front end turns polygons into edges and vertices.
  std::vector<std::uint8_t> edge_flags;
  std::vector<std::uint32_t> indices;
  std::vector<PendingDraw> draws;
  std::size_t retained_vertices = 0;  // of the draws that reference retained geometry
  std::vector<DrawState> frame_states;
  std::uint64_t state_serial = 1;        // bumped by every change that a DrawState holds
  std::uint64_t snapshot_serial = 0;     // serial of frame_states.back()
  std::uint64_t snapshot_texture_generation = 0;  // TextureStore::generation seen by it
  bool pending_clear_color = false, pending_clear_depth = false;
  Vec4 pending_clear_color_value{0, 0, 0, 0};
  float pending_clear_depth_value = 1;
  WindowRect pending_clear_rect;

  void state_changed() { ++state_serial; }
  // The index in frame_states of a snapshot of the current draw state.
  std::uint32_t draw_state_index();
  DrawState make_draw_state() const;
  // Renders pending clears and draws into the buffer (flush.cpp).
  void flush();
  // Drops the issued vertices, draws, their state snapshots and pending clears.
  void discard_issued();
  // Flushes before a change of state that the whole Frame shares (projection,
  // viewport, depth range), so draws already issued keep the old value.
  void frame_state_changing() {
    if (!draws.empty()) flush();
  }
  bool has_pending() const { return !draws.empty() || pending_clear_color || pending_clear_depth; }
};

// The context current on the calling thread, or null.
Context* current_context();
void set_current_context(Context* c);

// Converts signed and unsigned integer components to floats as GL 2.1 table 2.9 says.
inline float normalized(GLbyte v) { return (2.0f * v + 1.0f) / 255.0f; }
inline float normalized(GLubyte v) { return v / 255.0f; }
inline float normalized(GLshort v) { return (2.0f * v + 1.0f) / 65535.0f; }
inline float normalized(GLushort v) { return v / 65535.0f; }
inline float normalized(GLint v) { return static_cast<float>((2.0 * v + 1.0) / 4294967295.0); }
inline float normalized(GLuint v) { return static_cast<float>(v / 4294967295.0); }
inline float normalized(GLfloat v) { return v; }
inline float normalized(GLdouble v) { return static_cast<float>(v); }

}  // namespace softlight::gl
