// Rendering what was issued: pending clears and draws become one Frame for
// softlight::Pipeline, written into the program's OSMesa buffer. Also glClear,
// glReadPixels, glPixelStore, glFlush and glFinish.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

#include "core/clamp.hpp"
#include "gl/api.hpp"
#include "gl/commands.hpp"
#include "softlight/error.hpp"

namespace softlight::gl {

int Context::bytes_per_pixel() const {
  if (buffer_type == GL_FLOAT) return 16;
  return format == ColorFormat::kRgb || format == ColorFormat::kBgr ? 3 : 4;
}

ColorTarget Context::color_target() const {
  ColorTarget t;
  t.width = width;
  t.height = height;
  const std::ptrdiff_t row_bytes = std::ptrdiff_t(row_length > 0 ? row_length : width) * bytes_per_pixel();
  // The pipeline's row 0 is the top of the picture. With OSMESA_Y_UP (the default)
  // the buffer's row 0 is the bottom: start at its last row and walk back.
  if (y_up) {
    t.data = static_cast<std::uint8_t*>(buffer) + row_bytes * (height - 1);
    t.row_stride = -row_bytes;
  } else {
    t.data = static_cast<std::uint8_t*>(buffer);
    t.row_stride = row_bytes;
  }
  if (buffer_type == GL_FLOAT) {
    t.format = TargetFormat::kRgba32f;
  } else {
    switch (format) {
      case ColorFormat::kRgba: t.format = TargetFormat::kRgba8; break;
      case ColorFormat::kBgra: t.format = TargetFormat::kBgra8; break;
      case ColorFormat::kArgb: t.format = TargetFormat::kArgb8; break;
      case ColorFormat::kRgb: t.format = TargetFormat::kRgb8; break;
      case ColorFormat::kBgr: t.format = TargetFormat::kBgr8; break;
    }
  }
  t.gamma = Gamma::kLinear;
  t.clamp = clamp_float;
  return t;
}

void Context::flush() {
  if (!has_pending()) return;
  if (!buffer || width < 1 || height < 1) {
    discard_issued();
    return;
  }
  Frame frame;
  frame.output = RenderOutput::kColor;
  frame.clip_from_eye = projection.top();
  frame.viewport.x = viewport[0];
  frame.viewport.y = viewport[1];
  frame.viewport.width = viewport[2];
  frame.viewport.height = viewport[3];
  frame.viewport.depth_near = depth_range[0];
  frame.viewport.depth_far = depth_range[1];
  frame.clear_color = pending_clear_color;
  frame.clear_color_value = pending_clear_color_value;
  frame.clear_depth = pending_clear_depth;
  frame.clear_depth_value = pending_clear_depth_value;
  frame.clear_rect = pending_clear_rect;
  // A zero-sized viewport draws nothing (the engine reads 0 as "the whole target").
  if (viewport[2] > 0 && viewport[3] > 0) {
    frame.states = std::move(frame_states);
    frame.draws.reserve(draws.size());
    for (const PendingDraw& p : draws) {
      Draw d;
      d.geometry.primitive = p.primitive;
      if (p.block) {
        const RetainedBlock& b = *p.block;
        d.geometry.positions = b.positions;
        d.geometry.normals = b.normals;
        d.geometry.colors = b.colors;
        d.geometry.texcoords = b.texcoords;
        d.geometry.indices = p.retained_indices;
        d.texture_matrix = p.texture_matrix;
        d.eye_from_model = p.eye_from_model;
        d.eye_from_model_normal = normal_matrix(p.eye_from_model);
        d.state = p.state;
        frame.draws.push_back(d);
        continue;
      }
      d.geometry.positions = std::span<const Vec4>(positions.data() + p.first_vertex, p.vertex_count);
      d.geometry.normals = std::span<const Vec3>(normals.data() + p.first_vertex, p.vertex_count);
      d.geometry.colors = std::span<const Vec4>(colors.data() + p.first_vertex, p.vertex_count);
      d.geometry.texcoords = std::span<const Vec2>(texcoords.data() + p.first_vertex, p.vertex_count);
      d.geometry.indices = std::span<const std::uint32_t>(indices.data() + p.first_index, p.index_count);
      d.texture_matrix = p.texture_matrix;
      d.eye_from_model = p.eye_from_model;
      d.eye_from_model_normal = normal_matrix(p.eye_from_model);
      d.state = p.state;
      frame.draws.push_back(d);
    }
  }
  if (!pipeline) pipeline = std::make_unique<Pipeline>();
  try {
    pipeline->render(frame, color_target(), depth.data());
  } catch (const std::bad_alloc&) {
    set_error(GL_OUT_OF_MEMORY);
  } catch (const LimitError&) {
    // The engine rejects frames beyond its limits; GL has no other error for it.
    set_error(GL_OUT_OF_MEMORY);
  } catch (...) {
    // A bug, which the entry point reports (dispatch.cpp); what was issued is dropped
    // all the same, so the context stays usable.
    discard_issued();
    throw;
  }
  discard_issued();
}

void Context::discard_issued() {
  // A primitive still open (OSMesa calls, which may come between glBegin and glEnd,
  // flush) keeps its vertices, moved to the front, so glEnd assembles all it was given.
  const std::size_t open_from = in_begin_end ? begin_first : positions.size();
  auto keep_open = [open_from](auto& v) { v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(open_from)); };
  keep_open(positions);
  keep_open(normals);
  keep_open(colors);
  keep_open(texcoords);
  keep_open(edge_flags);
  begin_first = 0;
  indices.clear();
  draws.clear();
  retained_vertices = 0;
  frame_states.clear();
  snapshot_serial = 0;
  pending_clear_color = pending_clear_depth = false;
  pending_clear_rect = {};
}

void clear_color(Context& c, Vec4 v) {
  c.clear_color = {clamp01(v.x), clamp01(v.y), clamp01(v.z), clamp01(v.w)};
}

void clear_depth(Context& c, double d) { c.clear_depth = static_cast<float>(clamp01(d)); }

void clear(Context& c, GLbitfield mask) {
  constexpr GLbitfield kValid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~kValid) return c.set_error(GL_INVALID_VALUE);
  const bool color = (mask & GL_COLOR_BUFFER_BIT) != 0;
  // The depth write mask applies to clears too (GL 2.1 section 4.2.3).
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) != 0 && c.depth_bits > 0 && c.depth_mask;
  if (!color && !depth) return;
  WindowRect rect;
  if (c.scissor_test) {
    rect = {c.scissor[0], c.scissor[1], c.scissor[2], c.scissor[3]};
    // Clip to the buffer here: an empty rectangle means "everything" to the engine.
    const int x0 = std::max(rect.x, 0), y0 = std::max(rect.y, 0);
    const int x1 = std::min<long long>(static_cast<long long>(rect.x) + rect.width, c.width);
    const int y1 = std::min<long long>(static_cast<long long>(rect.y) + rect.height, c.height);
    if (x1 <= x0 || y1 <= y0) return;
    rect = {x0, y0, x1 - x0, y1 - y0};
    if (x0 == 0 && y0 == 0 && x1 == c.width && y1 == c.height) rect = {};
  }
  // A clear is the start of the next Frame: render what came before it, and any
  // earlier clear it cannot be merged with.
  const bool same_rect = rect.x == c.pending_clear_rect.x && rect.y == c.pending_clear_rect.y &&
                         rect.width == c.pending_clear_rect.width && rect.height == c.pending_clear_rect.height;
  if (!c.draws.empty() || (c.has_pending() && !same_rect)) c.flush();
  if (color) {
    c.pending_clear_color = true;
    c.pending_clear_color_value = c.clear_color;
  }
  if (depth) {
    c.pending_clear_depth = true;
    c.pending_clear_depth_value = c.clear_depth;
  }
  c.pending_clear_rect = rect;
}

namespace {

// Index of a pixel-store parameter in Context::pack / unpack.
int pixel_store_slot(GLenum pname, bool& pack) {
  pack = true;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: return 0;
    case GL_PACK_LSB_FIRST: return 1;
    case GL_PACK_ROW_LENGTH: return 2;
    case GL_PACK_SKIP_ROWS: return 3;
    case GL_PACK_SKIP_PIXELS: return 4;
    case GL_PACK_ALIGNMENT: return 5;
    default: break;
  }
  pack = false;
  switch (pname) {
    case GL_UNPACK_SWAP_BYTES: return 0;
    case GL_UNPACK_LSB_FIRST: return 1;
    case GL_UNPACK_ROW_LENGTH: return 2;
    case GL_UNPACK_SKIP_ROWS: return 3;
    case GL_UNPACK_SKIP_PIXELS: return 4;
    case GL_UNPACK_ALIGNMENT: return 5;
    default: return -1;
  }
}

void pixel_store(Context& c, GLenum pname, GLint value) {
  bool pack = false;
  const int slot = pixel_store_slot(pname, pack);
  if (slot < 0) return c.set_error(GL_INVALID_ENUM);
  if (slot == 5 && value != 1 && value != 2 && value != 4 && value != 8) return c.set_error(GL_INVALID_VALUE);
  if (slot >= 2 && slot <= 4 && value < 0) return c.set_error(GL_INVALID_VALUE);
  if (slot <= 1) value = value != 0;
  (pack ? c.pack : c.unpack)[slot] = value;
}

// The colour of window pixel (x, y) (y up) as floats.
void read_color(const Context& c, const ColorTarget& t, int x, int y, float* rgba) {
  const PixelLayout layout = layout_of(t.format);
  const std::uint8_t* p = t.data + t.row_stride * (c.height - 1 - y) + layout.bpp * x;
  if (t.format == TargetFormat::kRgba32f) {
    std::memcpy(rgba, p, 16);
    return;
  }
  for (int k = 0; k < 4; ++k) rgba[k] = layout.order[k] < 0 ? 1.0f : p[layout.order[k]] / 255.0f;
}

}  // namespace

std::vector<Vec4> read_framebuffer(Context& c, GLint x, GLint y, GLsizei width, GLsizei height) {
  std::vector<Vec4> out(std::size_t(std::max(width, 0)) * std::size_t(std::max(height, 0)), Vec4{0, 0, 0, 0});
  if (out.empty() || !c.buffer) return out;
  c.flush();
  const ColorTarget t = c.color_target();
  for (GLsizei j = 0; j < height; ++j) {
    const long long wy = static_cast<long long>(y) + j;
    if (wy < 0 || wy >= c.height) continue;
    for (GLsizei i = 0; i < width; ++i) {
      const long long wx = static_cast<long long>(x) + i;
      if (wx < 0 || wx >= c.width) continue;
      float rgba[4] = {0, 0, 0, 0};
      read_color(c, t, static_cast<int>(wx), static_cast<int>(wy), rgba);
      // Texture images hold [0, 1] (an unclamped GL_FLOAT buffer may hold more).
      out[std::size_t(j) * std::size_t(width) + std::size_t(i)] = {clamp01(rgba[0]), clamp01(rgba[1]),
                                                                   clamp01(rgba[2]), clamp01(rgba[3])};
    }
  }
  return out;
}

namespace api {

void glClearColor(Context& c, GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  SL_RECORD(Op::kClearColor, W(r), W(g), W(b), W(a));
  clear_color(c, {r, g, b, a});
}

void glClearDepth(Context& c, GLclampd d) {
  SL_RECORD(Op::kClearDepth, W(static_cast<float>(d)));
  clear_depth(c, d);
}

void glClear(Context& c, GLbitfield mask) {
  SL_RECORD(Op::kClear, W(mask));
  clear(c, mask);
}

void glPixelStorei(Context& c, GLenum pname, GLint param) { pixel_store(c, pname, param); }

void glPixelStoref(Context& c, GLenum pname, GLfloat param) {
  // Booleans are true when nonzero; integers round (GL 2.1 section 3.6.1).
  if (pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST || pname == GL_UNPACK_SWAP_BYTES ||
      pname == GL_UNPACK_LSB_FIRST)
    return pixel_store(c, pname, param != 0.0f);
  // NaN and values beyond GLint's range are refused as a negative value would be.
  const bool in_range = param > -2147483648.0f && param < 2147483648.0f;
  pixel_store(c, pname, in_range ? static_cast<GLint>(std::lround(param)) : -1);
}

void glFlush(Context& c) { c.flush(); }
void glFinish(Context& c) { c.flush(); }

void glReadPixels(Context& c, GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  GLvoid* pixels) {
  if (width < 0 || height < 0) return c.set_error(GL_INVALID_VALUE);
  int components = 0;
  switch (format) {
    case GL_RGBA: case GL_BGRA: components = 4; break;
    case GL_RGB: case GL_BGR: components = 3; break;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT:
      components = 1;
      break;
    case GL_LUMINANCE_ALPHA: components = 2; break;
    default: return c.set_error(GL_INVALID_ENUM);
  }
  int component_bytes = 0;
  switch (type) {
    case GL_UNSIGNED_BYTE: component_bytes = 1; break;
    case GL_FLOAT: component_bytes = 4; break;
    default: return c.set_error(GL_INVALID_ENUM);
  }
  if (format == GL_DEPTH_COMPONENT && c.depth_bits == 0) return c.set_error(GL_INVALID_OPERATION);
  if (!pixels || width == 0 || height == 0 || !c.buffer) return;
  c.flush();
  // Pack state (GL 2.1 section 4.3.2): rows of row_length (or width) groups, each row
  // starting at a multiple of the alignment; skips move the start.
  const std::size_t group = std::size_t(components) * component_bytes;
  const std::size_t row_groups = c.pack[2] > 0 ? std::size_t(c.pack[2]) : std::size_t(width);
  const std::size_t align = static_cast<std::size_t>(c.pack[5]);
  const std::size_t row_bytes = (row_groups * group + align - 1) / align * align;
  unsigned char* base = static_cast<unsigned char*>(pixels) + std::size_t(c.pack[3]) * row_bytes +
                        std::size_t(c.pack[4]) * group;
  const ColorTarget t = c.color_target();
  const bool depth_read = format == GL_DEPTH_COMPONENT;
  // Reading the buffer in its own layout (the common glReadPixels of an RGBA8 buffer as
  // GL_RGBA / GL_UNSIGNED_BYTE) copies rows: the general path below would convert each
  // byte to a float and back, which gives the same byte (v / 255 * 255 rounds to v).
  const bool same_layout =
      (type == GL_UNSIGNED_BYTE && ((format == GL_RGBA && t.format == TargetFormat::kRgba8) ||
                                    (format == GL_BGRA && t.format == TargetFormat::kBgra8) ||
                                    (format == GL_RGB && t.format == TargetFormat::kRgb8) ||
                                    (format == GL_BGR && t.format == TargetFormat::kBgr8))) ||
      (type == GL_FLOAT && format == GL_RGBA && t.format == TargetFormat::kRgba32f);
  if (same_layout) {
    const long long x0 = std::max<long long>(x, 0), x1 = std::min<long long>(static_cast<long long>(x) + width, c.width);
    for (int j = 0; j < height && x0 < x1; ++j) {
      const long long wy = static_cast<long long>(y) + j;
      if (wy < 0 || wy >= c.height) continue;
      const std::uint8_t* src = t.data + t.row_stride * (c.height - 1 - wy) + std::size_t(x0) * group;
      unsigned char* out = base + std::size_t(j) * row_bytes + std::size_t(x0 - x) * group;
      std::memcpy(out, src, std::size_t(x1 - x0) * group);
    }
    return;
  }
  for (int j = 0; j < height; ++j) {
    const long long wy = static_cast<long long>(y) + j;
    if (wy < 0 || wy >= c.height) continue;  // outside the buffer: left as it is
    unsigned char* out_row = base + std::size_t(j) * row_bytes;
    for (int i = 0; i < width; ++i) {
      const long long wx = static_cast<long long>(x) + i;
      if (wx < 0 || wx >= c.width) continue;
      float v[4];
      if (depth_read) {
        v[0] = c.depth[std::size_t(c.height - 1 - wy) * c.width + std::size_t(wx)];
      } else {
        float rgba[4];
        read_color(c, t, static_cast<int>(wx), static_cast<int>(wy), rgba);
        switch (format) {
          case GL_RGBA: std::copy(rgba, rgba + 4, v); break;
          case GL_RGB: std::copy(rgba, rgba + 3, v); break;
          case GL_BGRA: v[0] = rgba[2], v[1] = rgba[1], v[2] = rgba[0], v[3] = rgba[3]; break;
          case GL_BGR: v[0] = rgba[2], v[1] = rgba[1], v[2] = rgba[0]; break;
          case GL_RED: v[0] = rgba[0]; break;
          case GL_GREEN: v[0] = rgba[1]; break;
          case GL_BLUE: v[0] = rgba[2]; break;
          case GL_ALPHA: v[0] = rgba[3]; break;
          // Luminance is the sum R + G + B, clamped (GL 2.1 section 4.3.2).
          case GL_LUMINANCE: v[0] = std::min(rgba[0] + rgba[1] + rgba[2], 1.0f); break;
          case GL_LUMINANCE_ALPHA: v[0] = std::min(rgba[0] + rgba[1] + rgba[2], 1.0f), v[1] = rgba[3]; break;
          default: break;
        }
      }
      unsigned char* out = out_row + std::size_t(i) * group;
      for (int k = 0; k < components; ++k) {
        if (type == GL_FLOAT) {
          std::memcpy(out + 4 * k, &v[k], 4);
        } else {
          out[k] = to_unorm8(v[k]);
        }
      }
    }
  }
}

}  // namespace api
}  // namespace softlight::gl
