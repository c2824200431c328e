// glBegin/glEnd, the current vertex attributes and vertex arrays, and primitive
// assembly: GL's ten primitive modes become the engine's triangle, line and point
// index lists, ordered so the provoking vertex of GL 2.1 table 2.12 comes last.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "gl/api.hpp"
#include "gl/commands.hpp"
#include "raster/facing.hpp"

namespace softlight::gl {

bool is_primitive_mode(GLenum mode) { return mode <= GL_POLYGON; }

namespace {

bool same_matrix(const Mat4& a, const Mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Appends a draw of `local` indices (relative to first_vertex), merging it into the
// previous draw when the two can be one (same primitive, state and transform, and
// vertices that follow on).
void add_draw(Context& c, Primitive primitive, std::uint32_t first_vertex, std::uint32_t vertex_count,
              const std::vector<std::uint32_t>& local, std::uint32_t state) {
  if (local.empty()) return;
  const Mat4& mv = c.modelview.top();
  if (!c.draws.empty()) {
    PendingDraw& last = c.draws.back();
    if (!last.block && last.primitive == primitive && last.state == state && same_matrix(last.eye_from_model, mv) &&
        same_matrix(last.texture_matrix, c.texture.top()) &&
        last.first_vertex + last.vertex_count == first_vertex &&
        last.first_index + last.index_count == c.indices.size()) {
      const std::uint32_t offset = first_vertex - last.first_vertex;
      for (std::uint32_t i : local) c.indices.push_back(i + offset);
      last.vertex_count += vertex_count;
      last.index_count += static_cast<std::uint32_t>(local.size());
      return;
    }
  }
  PendingDraw d;
  d.primitive = primitive;
  d.first_vertex = first_vertex;
  d.vertex_count = vertex_count;
  d.first_index = static_cast<std::uint32_t>(c.indices.size());
  d.index_count = static_cast<std::uint32_t>(local.size());
  d.state = state;
  d.eye_from_model = mv;
  d.texture_matrix = c.texture.top();
  c.indices.insert(c.indices.end(), local.begin(), local.end());
  c.draws.push_back(d);
}

// Calls fn(p, k) for every polygon of a polygon-class mode, with its k vertices (local
// indices) in boundary order and rotated so that the provoking vertex is p[k - 1]
// (GL 2.1 table 2.12: the last vertex of each triangle and of each quad, the first
// of a polygon). `seq(i)` is the local index of the i-th vertex of the primitive.
template <class Seq, class Fn>
void for_each_polygon(GLenum mode, std::uint32_t n, Seq seq, Fn fn) {
  std::uint32_t p[4] = {0, 0, 0, 0};
  switch (mode) {
    case GL_TRIANGLES:
      for (std::uint32_t k = 0; k + 3 <= n; k += 3) {
        p[0] = seq(k), p[1] = seq(k + 1), p[2] = seq(k + 2);
        fn(p, 3);
      }
      break;
    case GL_TRIANGLE_STRIP:
      // Every other triangle is (v1, v0, v2) so that all keep the strip's winding.
      for (std::uint32_t k = 0; k + 3 <= n; ++k) {
        p[0] = seq(k + (k & 1)), p[1] = seq(k + 1 - (k & 1)), p[2] = seq(k + 2);
        fn(p, 3);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (std::uint32_t k = 0; k + 3 <= n; ++k) {
        p[0] = seq(0), p[1] = seq(k + 1), p[2] = seq(k + 2);
        fn(p, 3);
      }
      break;
    case GL_QUADS:
      for (std::uint32_t k = 0; k + 4 <= n; k += 4) {
        p[0] = seq(k), p[1] = seq(k + 1), p[2] = seq(k + 2), p[3] = seq(k + 3);
        fn(p, 4);
      }
      break;
    case GL_QUAD_STRIP:
      // Quad i has boundary v2i, v2i+1, v2i+3, v2i+2 and provoking vertex v2i+3.
      for (std::uint32_t k = 0; k + 4 <= n; k += 2) {
        p[0] = seq(k + 2), p[1] = seq(k), p[2] = seq(k + 1), p[3] = seq(k + 3);
        fn(p, 4);
      }
      break;
    case GL_POLYGON: {
      if (n < 3) break;
      std::vector<std::uint32_t> poly(n);
      for (std::uint32_t i = 1; i < n; ++i) poly[i - 1] = seq(i);
      poly[n - 1] = seq(0);
      fn(poly.data(), static_cast<int>(n));
      break;
    }
    default: break;
  }
}

// Window-space facing of polygons (GL 2.1 section 2.14.1, equation 2.6), for
// glPolygonMode with GL_LINE or GL_POINT (whose edges and vertices the engine never
// culls) and for glCullFace(GL_FRONT_AND_BACK), decided by the engine's setup rule
// (faces_front) on the clip coordinates its vertex stage will compute: eye space first,
// then clip space, with the viewport and buffer the draw is flushed with (a change of
// either flushes first).
struct Facing {
  std::vector<Vec4> clip;
  std::vector<Vec4> polygon;
  WindowMapping window;
  bool ccw_front = true;
  void prepare(const Context& c, std::uint32_t first, std::uint32_t count) {
    const Mat4& eye_from_model = c.modelview.top();
    const Mat4& clip_from_eye = c.projection.top();
    clip.resize(count);
    for (std::uint32_t i = 0; i < count; ++i)
      clip[i] = clip_from_eye * (eye_from_model * c.positions[first + i]);
    window.viewport.x = c.viewport[0];
    window.viewport.y = c.viewport[1];
    window.viewport.width = c.viewport[2];
    window.viewport.height = c.viewport[3];
    window.target_width = c.width;
    window.target_height = c.height;
    ccw_front = c.front_face == GL_CCW;
  }
  bool front(const std::uint32_t* p, int k) {
    polygon.resize(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) polygon[std::size_t(i)] = clip[p[i]];
    return faces_front(polygon, window, ccw_front);
  }
};

// Appends the triangles of a filled polygon with the k vertices p (provoking vertex
// last): fans whose triangles all end with the provoking vertex. Independent quads
// are split along the diagonal from vertex 0 to 2 when they are not flat shaded
// (`quads_02`), as Mesa splits them, so Gouraud colours interpolate over the same
// triangles; flat shading needs the provoking vertex in both halves (diagonal 1 to 3).
void fill_polygon(std::vector<std::uint32_t>& tris, bool quads_02, const std::uint32_t* p, int k) {
  if (quads_02) {
    tris.insert(tris.end(), {p[0], p[1], p[2], p[0], p[2], p[3]});
    return;
  }
  for (int i = 0; i + 2 < k; ++i) tris.insert(tris.end(), {p[i], p[i + 1], p[k - 1]});
}

// The index list of `mode` over the n vertices seq(0..n-1) when every polygon is
// filled: points, segments or triangles, whichever the mode makes. Both end() and
// retained display-list geometry use it, so the two order indices alike.
template <class Seq>
void fill_only_indices(GLenum mode, std::uint32_t n, Seq seq, bool flat, std::vector<std::uint32_t>& out) {
  switch (mode) {
    case GL_POINTS:
      for (std::uint32_t i = 0; i < n; ++i) out.push_back(seq(i));
      break;
    case GL_LINES:
      for (std::uint32_t i = 0; i + 2 <= n; i += 2) out.insert(out.end(), {seq(i), seq(i + 1)});
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      // Segment i joins vertices i and i + 1 and is provoked by i + 1; the loop's
      // closing segment runs from the last vertex to the first, provoked by the first.
      for (std::uint32_t i = 0; i + 1 < n; ++i) out.insert(out.end(), {seq(i), seq(i + 1)});
      if (mode == GL_LINE_LOOP && n >= 2) out.insert(out.end(), {seq(n - 1), seq(0)});
      break;
    default: {
      const bool quads_02 = mode == GL_QUADS && !flat;
      for_each_polygon(mode, n, seq, [&](const std::uint32_t* p, int k) { fill_polygon(out, quads_02, p, k); });
      break;
    }
  }
}

Primitive primitive_of(GLenum mode) {
  switch (mode) {
    case GL_POINTS: return Primitive::kPoints;
    case GL_LINES: case GL_LINE_STRIP: case GL_LINE_LOOP: return Primitive::kLines;
    default: return Primitive::kTriangles;
  }
}

// Turns the primitives of `mode` over the `n` vertices seq(0..n-1) (local to the
// vertices [first, first + count) of the arena) into draws.
template <class Seq>
void assemble(Context& c, GLenum mode, std::uint32_t first, std::uint32_t count, std::uint32_t n, Seq seq) {
  std::vector<std::uint32_t> tris, lines, points;
  const bool flat = c.shade_model == GL_FLAT;
  switch (mode) {
    case GL_POINTS: fill_only_indices(mode, n, seq, flat, points); break;
    case GL_LINES:
    case GL_LINE_STRIP:
    case GL_LINE_LOOP: fill_only_indices(mode, n, seq, flat, lines); break;
    default: {
      const bool fill_only = c.polygon_mode[0] == GL_FILL && c.polygon_mode[1] == GL_FILL;
      const bool cull_all = c.cull_face && c.cull_face_mode == GL_FRONT_AND_BACK;
      if (fill_only && cull_all) return;
      if (fill_only) {
        fill_only_indices(mode, n, seq, flat, tris);
        break;
      }
      const bool quads_02 = mode == GL_QUADS && !flat;
      auto fill = [&](const std::uint32_t* p, int k) { fill_polygon(tris, quads_02, p, k); };
      // GL 1.1 section 3.5.4: an edge is drawn, in line mode, and its starting vertex,
      // in point mode, when that vertex's edge flag is true. Flags mark the edges of
      // independent triangles, quads and polygons; every edge of a strip or fan is a
      // boundary edge (section 2.6.2).
      const bool flagged = mode == GL_TRIANGLES || mode == GL_QUADS || mode == GL_POLYGON;
      auto boundary = [&](std::uint32_t v) { return !flagged || c.edge_flags[first + v] != 0; };
      Facing facing;
      facing.prepare(c, first, count);
      for_each_polygon(mode, n, seq, [&](const std::uint32_t* p, int k) {
        const bool front = facing.front(p, k);
        if (c.cull_face && (cull_all || (c.cull_face_mode == GL_BACK) != front)) return;
        switch (c.polygon_mode[front ? 0 : 1]) {
          case GL_FILL: fill(p, k); break;
          case GL_LINE:
            for (int i = 0; i < k; ++i)
              if (boundary(p[i])) lines.insert(lines.end(), {p[i], p[(i + 1) % k]});
            break;
          default:
            for (int i = 0; i < k; ++i)
              if (boundary(p[i])) points.push_back(p[i]);
            break;
        }
      });
      break;
    }
  }
  if (tris.empty() && lines.empty() && points.empty()) return;
  const std::uint32_t state = c.draw_state_index();
  add_draw(c, Primitive::kTriangles, first, count, tris, state);
  add_draw(c, Primitive::kLines, first, count, lines, state);
  add_draw(c, Primitive::kPoints, first, count, points, state);
}

void push_vertex(Context& c, const Vec4& p, const Vec3& n, const Vec4& col, const Vec4& t, bool edge) {
  c.positions.push_back(p);
  c.normals.push_back(n);
  c.colors.push_back(col);
  c.texcoords.push_back({t.x, t.y});
  c.edge_flags.push_back(edge ? 1 : 0);
}

void drop_vertices(Context& c, std::size_t keep) {
  c.positions.resize(keep);
  c.normals.resize(keep);
  c.colors.resize(keep);
  c.texcoords.resize(keep);
  c.edge_flags.resize(keep);
}

void maybe_flush(Context& c) {
  if (c.positions.size() >= kFlushVertexCount) c.flush();
}

}  // namespace

namespace {

// Merges vertices of a retained block whose attributes are equal bit for bit into one,
// returning for each recorded vertex the index of the one it became. Lighting and
// every other per-vertex result is a function of the attributes and of state that is
// constant over a block, so the merged geometry renders the same picture; but a
// glDrawElements compiled into a list records every element it selects, so a mesh
// whose vertices are shared by six triangles would otherwise be lit and transformed
// six times per replay and stored six times over.
std::vector<std::uint32_t> merge_equal_vertices(RetainedBlock& b) {
  const std::size_t n = b.positions.size();
  const bool normals = !b.normals.empty(), colors = !b.colors.empty(), texcoords = !b.texcoords.empty();
  auto same = [&](std::size_t i, std::size_t j) {
    return std::memcmp(&b.positions[i], &b.positions[j], sizeof(Vec4)) == 0 &&
           (!normals || std::memcmp(&b.normals[i], &b.normals[j], sizeof(Vec3)) == 0) &&
           (!colors || std::memcmp(&b.colors[i], &b.colors[j], sizeof(Vec4)) == 0) &&
           (!texcoords || std::memcmp(&b.texcoords[i], &b.texcoords[j], sizeof(Vec2)) == 0);
  };
  auto hash = [&](std::size_t i) {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the attributes' bytes
    auto mix = [&h](const void* p, std::size_t size) {
      const auto* bytes = static_cast<const unsigned char*>(p);
      for (std::size_t k = 0; k < size; ++k) h = (h ^ bytes[k]) * 0x100000001b3ull;
    };
    mix(&b.positions[i], sizeof(Vec4));
    if (normals) mix(&b.normals[i], sizeof(Vec3));
    if (colors) mix(&b.colors[i], sizeof(Vec4));
    if (texcoords) mix(&b.texcoords[i], sizeof(Vec2));
    return h ^ (h >> 29);
  };
  // Open addressing over a power-of-two table at most half full; slots hold the index
  // of a kept vertex plus one.
  std::size_t slots = 16;
  while (slots < 2 * n) slots *= 2;
  std::vector<std::uint32_t> table(slots, 0);
  std::vector<std::uint32_t> remap(n);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t s = hash(i) & (slots - 1);
    while (table[s] != 0 && !same(table[s] - 1, i)) s = (s + 1) & (slots - 1);
    if (table[s] != 0) {
      remap[i] = table[s] - 1;
      continue;
    }
    // Keep vertex i at position `kept` (never past i, so moving it down loses nothing
    // not yet read).
    b.positions[kept] = b.positions[i];
    if (normals) b.normals[kept] = b.normals[i];
    if (colors) b.colors[kept] = b.colors[i];
    if (texcoords) b.texcoords[kept] = b.texcoords[i];
    table[s] = static_cast<std::uint32_t>(kept + 1);
    remap[i] = static_cast<std::uint32_t>(kept++);
  }
  b.positions.resize(kept);
  if (normals) b.normals.resize(kept);
  if (colors) b.colors.resize(kept);
  if (texcoords) b.texcoords.resize(kept);
  return remap;
}

}  // namespace

namespace {

// A retained block's primitive and index lists for the vertex sequence `order` (the
// block's vertex of each recorded vertex in turn).
void index_retained(RetainedBlock& b, const std::vector<std::uint32_t>& order) {
  const auto n = static_cast<std::uint32_t>(order.size());
  auto seq = [&order](std::uint32_t i) { return order[i]; };
  b.primitive = primitive_of(b.mode);
  b.indices.clear();
  b.flat_indices.clear();
  fill_only_indices(b.mode, n, seq, false, b.indices);
  if (b.mode == GL_QUADS) fill_only_indices(b.mode, n, seq, true, b.flat_indices);
}

}  // namespace

void assemble_retained(RetainedBlock& b) { index_retained(b, merge_equal_vertices(b)); }

void replay_elements(Context& c, const RetainedBlock& b) {
  begin(c, b.mode);
  for (std::uint32_t v : b.order.empty() ? b.indices : b.order) {
    if (b.sets_normal) set_normal(c, b.normals[v]);
    if (b.sets_color) set_color(c, b.colors[v]);
    if (b.sets_texcoord) set_texcoord(c, {b.texcoords[v].x, b.texcoords[v].y, 0.0f, 1.0f});
    vertex(c, b.positions[v]);
  }
  // Vertices take (s, t) only; r and q of the last element stay current.
  if (b.sets_texcoord) set_texcoord(c, b.last_texcoord);
  end(c);
}

bool draw_retained(Context& c, const std::shared_ptr<const RetainedBlock>& block) {
  const RetainedBlock& b = *block;
  // Non-filled polygons need window-space facing per polygon, and a primitive already
  // open takes the block's vertices as its own: both go through the commands.
  if (c.in_begin_end) return false;
  const bool polygons = b.primitive == Primitive::kTriangles;
  if (polygons && (c.polygon_mode[0] != GL_FILL || c.polygon_mode[1] != GL_FILL)) return false;
  // Vertices without texture coordinates of their own take the current ones, which
  // the draw state does not carry: textured, they go through the commands.
  if (b.texcoords.empty() && c.texturing()) return false;
  // The current values end with the block's last ones, and end() would snapshot the
  // state after all of them (colour material included).
  if (b.sets_normal) set_normal(c, b.last_normal);
  if (b.sets_color) set_color(c, b.last_color);
  if (b.sets_texcoord) set_texcoord(c, b.last_texcoord);
  if (polygons && c.cull_face && c.cull_face_mode == GL_FRONT_AND_BACK) return true;
  const std::vector<std::uint32_t>& idx = b.mode == GL_QUADS && c.shade_model == GL_FLAT ? b.flat_indices : b.indices;
  if (idx.empty()) return true;
  // Before the state snapshot: a flush drops the frame's snapshots.
  if (c.retained_vertices + b.positions.size() > kFlushRetainedVertexCount && !c.draws.empty()) c.flush();
  c.retained_vertices += b.positions.size();
  std::uint32_t state = c.draw_state_index();
  // Vertices without their own normal or colour take the state's, which must be the
  // current one; snapshots are not renewed for a new current normal or colour alone.
  auto stale = [&](const DrawState& s) {
    return (b.normals.empty() && std::memcmp(&s.normal, &c.normal, sizeof c.normal) != 0) ||
           (b.colors.empty() && std::memcmp(&s.color, &c.color, sizeof c.color) != 0);
  };
  if (stale(c.frame_states[state])) {
    c.state_changed();
    state = c.draw_state_index();
  }
  PendingDraw d;
  d.primitive = b.primitive;
  d.vertex_count = static_cast<std::uint32_t>(b.positions.size());
  d.index_count = static_cast<std::uint32_t>(idx.size());
  d.state = state;
  d.eye_from_model = c.modelview.top();
  d.texture_matrix = c.texture.top();
  d.block = block;
  d.retained_indices = idx;
  c.draws.push_back(std::move(d));
  return true;
}

// ---------------------------------------------------------------------------------------
// glBegin / glEnd and the current attributes.

void begin(Context& c, GLenum mode) {
  if (c.in_begin_end) return c.set_error(GL_INVALID_OPERATION);
  if (!is_primitive_mode(mode)) return c.set_error(GL_INVALID_ENUM);
  c.in_begin_end = true;
  c.begin_mode = mode;
  c.begin_first = static_cast<std::uint32_t>(c.positions.size());
}

void end(Context& c) {
  if (!c.in_begin_end) return c.set_error(GL_INVALID_OPERATION);
  c.in_begin_end = false;
  const std::uint32_t first = c.begin_first;
  const std::uint32_t count = static_cast<std::uint32_t>(c.positions.size()) - first;
  const std::size_t indices_before = c.indices.size();
  assemble(c, c.begin_mode, first, count, count, [](std::uint32_t i) { return i; });
  // Vertices of incomplete or culled primitives are not kept.
  if (c.indices.size() == indices_before) drop_vertices(c, first);
  maybe_flush(c);
}

void vertex(Context& c, Vec4 p) {
  // A vertex outside glBegin/glEnd has no effect (GL 2.1 section 2.6.3).
  if (!c.in_begin_end) return;
  push_vertex(c, p, c.normal, c.color, c.texcoord, c.edge_flag);
}

void set_normal(Context& c, Vec3 n) { c.normal = n; }

void set_color(Context& c, Vec4 col) {
  c.color = col;
  if (c.color_material) c.apply_color_material();
}

void set_texcoord(Context& c, Vec4 t) { c.texcoord = t; }

void set_index(Context& c, float index) { c.index = index; }

void set_edge_flag(Context& c, bool flag) { c.edge_flag = flag; }

// ---------------------------------------------------------------------------------------
// Vertex arrays.

namespace {

template <class T>
float read_as(const unsigned char* p, bool normalize_ints) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::is_integral_v<T>) {
    if (normalize_ints) return normalized(v);
  }
  return static_cast<float>(v);
}

int type_size(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

// Reads `a.size` components of element i into out (which holds the defaults).
void fetch(const ArrayState& a, GLint i, bool normalize_ints, float* out) {
  const int comp = type_size(a.type);
  const std::ptrdiff_t stride = a.stride ? a.stride : comp * a.size;
  const unsigned char* p = static_cast<const unsigned char*>(a.pointer) + stride * static_cast<std::ptrdiff_t>(i);
  for (int k = 0; k < a.size; ++k, p += comp) {
    switch (a.type) {
      case GL_BYTE: out[k] = read_as<GLbyte>(p, normalize_ints); break;
      case GL_UNSIGNED_BYTE: out[k] = read_as<GLubyte>(p, normalize_ints); break;
      case GL_SHORT: out[k] = read_as<GLshort>(p, normalize_ints); break;
      case GL_UNSIGNED_SHORT: out[k] = read_as<GLushort>(p, normalize_ints); break;
      case GL_INT: out[k] = read_as<GLint>(p, normalize_ints); break;
      case GL_UNSIGNED_INT: out[k] = read_as<GLuint>(p, normalize_ints); break;
      case GL_FLOAT: out[k] = read_as<GLfloat>(p, false); break;
      case GL_DOUBLE: out[k] = read_as<GLdouble>(p, false); break;
      default: break;
    }
  }
}

struct Element {
  Vec4 position{0, 0, 0, 1};
  Vec3 normal;
  Vec4 color;
  Vec4 texcoord;
  float index = 1;
  bool edge_flag = true;
};

// The attributes of array element i: from the enabled arrays, else the current values
// (GL 2.1 section 2.8, ArrayElement).
Element element(const Context& c, GLint i) {
  Element e;
  e.normal = c.normal;
  e.color = c.color;
  e.texcoord = c.texcoord;
  e.index = c.index;
  e.edge_flag = c.edge_flag;
  if (c.vertex_array.enabled && c.vertex_array.pointer) {
    float v[4] = {0, 0, 0, 1};
    fetch(c.vertex_array, i, false, v);
    e.position = {v[0], v[1], v[2], v[3]};
  }
  if (c.normal_array.enabled && c.normal_array.pointer) {
    float v[3] = {0, 0, 0};
    fetch(c.normal_array, i, true, v);
    e.normal = {v[0], v[1], v[2]};
  }
  if (c.color_array.enabled && c.color_array.pointer) {
    float v[4] = {0, 0, 0, 1};
    fetch(c.color_array, i, true, v);
    e.color = {v[0], v[1], v[2], v[3]};
  }
  if (c.texcoord_array.enabled && c.texcoord_array.pointer) {
    float v[4] = {0, 0, 0, 1};
    fetch(c.texcoord_array, i, false, v);
    e.texcoord = {v[0], v[1], v[2], v[3]};
  }
  if (c.index_array.enabled && c.index_array.pointer) fetch(c.index_array, i, false, &e.index);
  if (c.edge_flag_array.enabled && c.edge_flag_array.pointer) {
    float flag = 1;
    fetch(c.edge_flag_array, i, false, &flag);
    e.edge_flag = flag != 0.0f;
  }
  return e;
}

bool have_vertices(const Context& c) { return c.vertex_array.enabled && c.vertex_array.pointer; }

// Compiling glArrayElement, glDrawArrays or glDrawElements into a display list
// records the vertices they select (GL 2.1 section 5.4).
void record_element(Context& c, GLint i) {
  if (i < 0) return;  // see array_element
  const Element e = element(c, i);
  if (c.normal_array.enabled) record(c, Op::kNormal, {W(e.normal.x), W(e.normal.y), W(e.normal.z)});
  if (c.color_array.enabled)
    record(c, Op::kColor, {W(e.color.x), W(e.color.y), W(e.color.z), W(e.color.w)});
  if (c.texcoord_array.enabled)
    record(c, Op::kTexCoord, {W(e.texcoord.x), W(e.texcoord.y), W(e.texcoord.z), W(e.texcoord.w)});
  if (c.index_array.enabled) record(c, Op::kIndex, {W(e.index)});
  if (c.edge_flag_array.enabled) record(c, Op::kEdgeFlag, {W(e.edge_flag ? 1u : 0u)});
  if (have_vertices(c))
    record(c, Op::kVertex, {W(e.position.x), W(e.position.y), W(e.position.z), W(e.position.w)});
}

void array_element(Context& c, GLint i) {
  // GL leaves an element outside the arrays undefined; one before their start can only
  // read memory that is not the program's, so a negative index issues nothing.
  if (i < 0) return;
  const Element e = element(c, i);
  if (c.normal_array.enabled) set_normal(c, e.normal);
  if (c.color_array.enabled) set_color(c, e.color);
  if (c.texcoord_array.enabled) set_texcoord(c, e.texcoord);
  if (c.index_array.enabled) c.index = e.index;
  if (c.edge_flag_array.enabled) c.edge_flag = e.edge_flag;
  if (have_vertices(c)) vertex(c, e.position);
}

std::uint32_t read_index(const void* indices, GLenum type, GLsizei k) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return static_cast<const GLubyte*>(indices)[k];
    case GL_UNSIGNED_SHORT: {
      GLushort v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 2 * std::size_t(k), 2);
      return v;
    }
    default: {
      GLuint v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 4 * std::size_t(k), 4);
      return v;
    }
  }
}

}  // namespace

namespace api {

// ---- glBegin / glEnd
void glBegin(Context& c, GLenum mode) {
  SL_RECORD(Op::kBegin, W(mode));
  begin(c, mode);
}
void glEnd(Context& c) {
  SL_RECORD(Op::kEnd);
  end(c);
}

// ---- vertices, normals, colours and texture coordinates in all their forms
namespace {
inline void cmd_vertex(Context& c, float x, float y, float z, float w) {
  SL_RECORD(Op::kVertex, W(x), W(y), W(z), W(w));
  if (!c.in_begin_end) return;
  push_vertex(c, {x, y, z, w}, c.normal, c.color, c.texcoord, c.edge_flag);
}
inline void cmd_normal(Context& c, float x, float y, float z) {
  SL_RECORD(Op::kNormal, W(x), W(y), W(z));
  c.normal = {x, y, z};
}
inline void cmd_color(Context& c, float r, float g, float b, float a) {
  SL_RECORD(Op::kColor, W(r), W(g), W(b), W(a));
  set_color(c, {r, g, b, a});
}
inline void cmd_texcoord(Context& c, float s, float t, float r, float q) {
  SL_RECORD(Op::kTexCoord, W(s), W(t), W(r), W(q));
  c.texcoord = {s, t, r, q};
}
inline void cmd_index(Context& c, float index) {
  SL_RECORD(Op::kIndex, W(index));
  set_index(c, index);
}
inline void cmd_edge_flag(Context& c, bool flag) {
  SL_RECORD(Op::kEdgeFlag, W(flag ? 1u : 0u));
  set_edge_flag(c, flag);
}
template <class T>
float f(T v) {
  return static_cast<float>(v);
}
template <class T>
float n(T v) {
  return normalized(v);
}
}  // namespace

#define SL_VERTEX_FORMS(suffix, T)                                                                   \
  void glVertex2##suffix(Context& c, T x, T y) { cmd_vertex(c, f(x), f(y), 0, 1); }                   \
  void glVertex3##suffix(Context& c, T x, T y, T z) { cmd_vertex(c, f(x), f(y), f(z), 1); }            \
  void glVertex4##suffix(Context& c, T x, T y, T z, T w) { cmd_vertex(c, f(x), f(y), f(z), f(w)); }    \
  void glVertex2##suffix##v(Context& c, const T* v) {                                                 \
    if (v) cmd_vertex(c, f(v[0]), f(v[1]), 0, 1);                                                     \
  }                                                                                                   \
  void glVertex3##suffix##v(Context& c, const T* v) {                                                 \
    if (v) cmd_vertex(c, f(v[0]), f(v[1]), f(v[2]), 1);                                               \
  }                                                                                                   \
  void glVertex4##suffix##v(Context& c, const T* v) {                                                 \
    if (v) cmd_vertex(c, f(v[0]), f(v[1]), f(v[2]), f(v[3]));                                         \
  }
SL_VERTEX_FORMS(s, GLshort)
SL_VERTEX_FORMS(i, GLint)
SL_VERTEX_FORMS(f, GLfloat)
SL_VERTEX_FORMS(d, GLdouble)

// Integer normals are signed normalized (GL 2.1 table 2.9).
#define SL_NORMAL_FORMS(suffix, T)                                                                   \
  void glNormal3##suffix(Context& c, T x, T y, T z) { cmd_normal(c, n(x), n(y), n(z)); }               \
  void glNormal3##suffix##v(Context& c, const T* v) {                                                 \
    if (v) cmd_normal(c, n(v[0]), n(v[1]), n(v[2]));                                                  \
  }
SL_NORMAL_FORMS(b, GLbyte)
SL_NORMAL_FORMS(s, GLshort)
SL_NORMAL_FORMS(i, GLint)
SL_NORMAL_FORMS(f, GLfloat)
SL_NORMAL_FORMS(d, GLdouble)

#define SL_COLOR_FORMS(suffix, T)                                                                    \
  void glColor3##suffix(Context& c, T r, T g, T b) { cmd_color(c, n(r), n(g), n(b), 1); }              \
  void glColor4##suffix(Context& c, T r, T g, T b, T a) { cmd_color(c, n(r), n(g), n(b), n(a)); }      \
  void glColor3##suffix##v(Context& c, const T* v) {                                                  \
    if (v) cmd_color(c, n(v[0]), n(v[1]), n(v[2]), 1);                                                \
  }                                                                                                   \
  void glColor4##suffix##v(Context& c, const T* v) {                                                  \
    if (v) cmd_color(c, n(v[0]), n(v[1]), n(v[2]), n(v[3]));                                          \
  }
SL_COLOR_FORMS(b, GLbyte)
SL_COLOR_FORMS(s, GLshort)
SL_COLOR_FORMS(i, GLint)
SL_COLOR_FORMS(f, GLfloat)
SL_COLOR_FORMS(d, GLdouble)
SL_COLOR_FORMS(ub, GLubyte)
SL_COLOR_FORMS(us, GLushort)
SL_COLOR_FORMS(ui, GLuint)

#define SL_TEXCOORD_FORMS(suffix, T)                                                                 \
  void glTexCoord1##suffix(Context& c, T s) { cmd_texcoord(c, f(s), 0, 0, 1); }                        \
  void glTexCoord2##suffix(Context& c, T s, T t) { cmd_texcoord(c, f(s), f(t), 0, 1); }                \
  void glTexCoord3##suffix(Context& c, T s, T t, T r) { cmd_texcoord(c, f(s), f(t), f(r), 1); }        \
  void glTexCoord4##suffix(Context& c, T s, T t, T r, T q) { cmd_texcoord(c, f(s), f(t), f(r), f(q)); } \
  void glTexCoord1##suffix##v(Context& c, const T* v) {                                               \
    if (v) cmd_texcoord(c, f(v[0]), 0, 0, 1);                                                         \
  }                                                                                                   \
  void glTexCoord2##suffix##v(Context& c, const T* v) {                                               \
    if (v) cmd_texcoord(c, f(v[0]), f(v[1]), 0, 1);                                                   \
  }                                                                                                   \
  void glTexCoord3##suffix##v(Context& c, const T* v) {                                               \
    if (v) cmd_texcoord(c, f(v[0]), f(v[1]), f(v[2]), 1);                                             \
  }                                                                                                   \
  void glTexCoord4##suffix##v(Context& c, const T* v) {                                               \
    if (v) cmd_texcoord(c, f(v[0]), f(v[1]), f(v[2]), f(v[3]));                                       \
  }
SL_TEXCOORD_FORMS(s, GLshort)
SL_TEXCOORD_FORMS(i, GLint)
SL_TEXCOORD_FORMS(f, GLfloat)
SL_TEXCOORD_FORMS(d, GLdouble)

// Colour indexes are not normalized: the value is the index (GL 1.1 section 2.7).
#define SL_INDEX_FORMS(suffix, T)                                                                    \
  void glIndex##suffix(Context& c, T i) { cmd_index(c, f(i)); }                                       \
  void glIndex##suffix##v(Context& c, const T* v) {                                                   \
    if (v) cmd_index(c, f(v[0]));                                                                     \
  }
SL_INDEX_FORMS(s, GLshort)
SL_INDEX_FORMS(i, GLint)
SL_INDEX_FORMS(f, GLfloat)
SL_INDEX_FORMS(d, GLdouble)
SL_INDEX_FORMS(ub, GLubyte)

void glEdgeFlag(Context& c, GLboolean flag) { cmd_edge_flag(c, flag != GL_FALSE); }
void glEdgeFlagv(Context& c, const GLboolean* flag) {
  if (flag) cmd_edge_flag(c, *flag != GL_FALSE);
}

// GL 1.1 section 2.9: Rect(x1, y1, x2, y2) is exactly Begin(POLYGON), Vertex2(x1, y1),
// Vertex2(x2, y1), Vertex2(x2, y2), Vertex2(x1, y2), End; so it is compiled into a
// display list as those commands.
namespace {
void rect(Context& c, float x1, float y1, float x2, float y2) {
  glBegin(c, GL_POLYGON);
  cmd_vertex(c, x1, y1, 0, 1);
  cmd_vertex(c, x2, y1, 0, 1);
  cmd_vertex(c, x2, y2, 0, 1);
  cmd_vertex(c, x1, y2, 0, 1);
  glEnd(c);
}
}  // namespace
#define SL_RECT_FORMS(suffix, T)                                                                     \
  void glRect##suffix(Context& c, T x1, T y1, T x2, T y2) { rect(c, f(x1), f(y1), f(x2), f(y2)); }     \
  void glRect##suffix##v(Context& c, const T* v1, const T* v2) {                                      \
    if (v1 && v2) rect(c, f(v1[0]), f(v1[1]), f(v2[0]), f(v2[1]));                                    \
  }
SL_RECT_FORMS(s, GLshort)
SL_RECT_FORMS(i, GLint)
SL_RECT_FORMS(f, GLfloat)
SL_RECT_FORMS(d, GLdouble)

// ---- vertex arrays
void glEnableClientState(Context& c, GLenum array) {
  ArrayState* a = c.client_array(array);
  if (!a) return c.set_error(GL_INVALID_ENUM);
  a->enabled = true;
}
void glDisableClientState(Context& c, GLenum array) {
  ArrayState* a = c.client_array(array);
  if (!a) return c.set_error(GL_INVALID_ENUM);
  a->enabled = false;
}

namespace {
void set_pointer(Context& c, ArrayState& a, GLint size, GLenum type, GLsizei stride, const GLvoid* pointer,
                 bool size_ok, bool type_ok) {
  // The glVertexPointer family's reference pages: a bad size or negative stride is
  // GL_INVALID_VALUE, a bad type GL_INVALID_ENUM.
  if (!size_ok || stride < 0) return c.set_error(GL_INVALID_VALUE);
  if (!type_ok) return c.set_error(GL_INVALID_ENUM);
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
}
}  // namespace

void glVertexPointer(Context& c, GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.vertex_array, size, type, stride, pointer, size >= 2 && size <= 4,
              type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE);
}
void glNormalPointer(Context& c, GLenum type, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.normal_array, 3, type, stride, pointer, true,
              type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE);
}
void glColorPointer(Context& c, GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.color_array, size, type, stride, pointer, size == 3 || size == 4, type_size(type) > 0);
}
void glTexCoordPointer(Context& c, GLint size, GLenum type, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.texcoord_array, size, type, stride, pointer, size >= 1 && size <= 4,
              type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE);
}

// Index types of the glIndexPointer reference page (no GL_BYTE, no GL_UNSIGNED_SHORT).
void glIndexPointer(Context& c, GLenum type, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.index_array, 1, type, stride, pointer, true,
              type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
                  type == GL_DOUBLE);
}
void glEdgeFlagPointer(Context& c, GLsizei stride, const GLvoid* pointer) {
  set_pointer(c, c.edge_flag_array, 1, GL_UNSIGNED_BYTE, stride, pointer, true, true);
}

namespace {
// One row of GL 1.1 table 2.5: which arrays a format enables, their sizes, the colour
// type, and the offsets (in bytes) of each part and the whole element's size.
struct InterleavedFormat {
  GLenum format;
  int texcoord_size, color_size, vertex_size;  // 0: the array is disabled
  GLenum color_type;
  bool normal;
  int color_offset, normal_offset, vertex_offset, element_size;
};
constexpr int kF = sizeof(GLfloat);
constexpr int kC4ub = 4 * sizeof(GLubyte);  // table 2.5's c: four bytes, a multiple of a float's size
constexpr InterleavedFormat kInterleavedFormats[] = {
    {GL_V2F, 0, 0, 2, 0, false, 0, 0, 0, 2 * kF},
    {GL_V3F, 0, 0, 3, 0, false, 0, 0, 0, 3 * kF},
    {GL_C4UB_V2F, 0, 4, 2, GL_UNSIGNED_BYTE, false, 0, 0, kC4ub, kC4ub + 2 * kF},
    {GL_C4UB_V3F, 0, 4, 3, GL_UNSIGNED_BYTE, false, 0, 0, kC4ub, kC4ub + 3 * kF},
    {GL_C3F_V3F, 0, 3, 3, GL_FLOAT, false, 0, 0, 3 * kF, 6 * kF},
    {GL_N3F_V3F, 0, 0, 3, 0, true, 0, 0, 3 * kF, 6 * kF},
    {GL_C4F_N3F_V3F, 0, 4, 3, GL_FLOAT, true, 0, 4 * kF, 7 * kF, 10 * kF},
    {GL_T2F_V3F, 2, 0, 3, 0, false, 0, 0, 2 * kF, 5 * kF},
    {GL_T4F_V4F, 4, 0, 4, 0, false, 0, 0, 4 * kF, 8 * kF},
    {GL_T2F_C4UB_V3F, 2, 4, 3, GL_UNSIGNED_BYTE, false, 2 * kF, 0, kC4ub + 2 * kF, kC4ub + 5 * kF},
    {GL_T2F_C3F_V3F, 2, 3, 3, GL_FLOAT, false, 2 * kF, 0, 5 * kF, 8 * kF},
    {GL_T2F_N3F_V3F, 2, 0, 3, 0, true, 0, 2 * kF, 5 * kF, 8 * kF},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, GL_FLOAT, true, 2 * kF, 6 * kF, 9 * kF, 12 * kF},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 4, GL_FLOAT, true, 4 * kF, 8 * kF, 11 * kF, 15 * kF},
};
// The pointer `offset` bytes past p, computed on the address: p may be null or any
// value the program chose, which pointer arithmetic could not promise to keep.
const void* offset_pointer(const void* p, int offset) {
  return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(p) + static_cast<std::uintptr_t>(offset));
}
void set_array(ArrayState& a, bool enabled, GLint size, GLenum type, GLsizei stride, const void* pointer) {
  a.enabled = enabled;
  if (!enabled) return;
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = pointer;
}
}  // namespace

// GL 1.1 section 2.8: client state only, so never compiled into a display list.
void glInterleavedArrays(Context& c, GLenum format, GLsizei stride, const GLvoid* pointer) {
  if (stride < 0) return c.set_error(GL_INVALID_VALUE);
  const InterleavedFormat* f = nullptr;
  for (const InterleavedFormat& row : kInterleavedFormats)
    if (row.format == format) f = &row;
  if (!f) return c.set_error(GL_INVALID_ENUM);
  const GLsizei str = stride != 0 ? stride : f->element_size;
  c.edge_flag_array.enabled = false;
  c.index_array.enabled = false;
  set_array(c.texcoord_array, f->texcoord_size > 0, f->texcoord_size, GL_FLOAT, str, pointer);
  set_array(c.color_array, f->color_size > 0, f->color_size, f->color_type, str,
            offset_pointer(pointer, f->color_offset));
  set_array(c.normal_array, f->normal, 3, GL_FLOAT, str, offset_pointer(pointer, f->normal_offset));
  set_array(c.vertex_array, true, f->vertex_size, GL_FLOAT, str, offset_pointer(pointer, f->vertex_offset));
}

void glArrayElement(Context& c, GLint i) {
  if (c.recording()) {
    record_element(c, i);
    if (!c.executing()) return;
  }
  array_element(c, i);
}

namespace {

// Compiles elements seq(0..count-1) of the arrays into the list being compiled as one
// retained block, each element's attributes fetched once: the block that recording the
// elements as commands (glBegin, each element's attributes and vertex, glEnd) would
// make when the list ends, without holding every element's commands and attributes
// meanwhile (a 1 M-triangle mesh compiled 250 MB that way). False, having recorded
// nothing, when the elements are better recorded as commands: no vertex array, an
// index beyond GLint (issues nothing), an index range much wider than the elements, or
// no room in list memory.
template <class Seq>
bool compile_elements(Context& c, GLenum mode, GLsizei count, Seq seq) {
  if (!have_vertices(c) || count <= 0 || c.compiling_overflowed) return false;
  // Blocks carry no index or edge flag per vertex: those elements go as commands.
  if (c.index_array.enabled || c.edge_flag_array.enabled) return false;
  std::uint32_t lo = 0xFFFFFFFFu, hi = 0;
  for (GLsizei k = 0; k < count; ++k) {
    const std::uint32_t i = seq(k);
    lo = std::min(lo, i);
    hi = std::max(hi, i);
  }
  if (hi > 0x7FFFFFFFu) return false;
  const std::uint64_t range = std::uint64_t(hi) - lo + 1;
  if (range > 4 * std::uint64_t(count) + 65536) return false;
  // What building the block needs at least (its order or indices, a position per
  // distinct element, the element-to-vertex table) must fit in list memory: the
  // commands then run out of it the way they always have.
  const std::uint64_t least = 4 * std::uint64_t(count) + sizeof(Vec4) * std::min<std::uint64_t>(range, count) + 4 * range;
  if (least > kListMemoryCap) return false;
  auto b = std::make_shared<RetainedBlock>();
  b->mode = mode;
  b->sets_normal = c.normal_array.enabled;
  b->sets_color = c.color_array.enabled;
  b->sets_texcoord = c.texcoord_array.enabled;
  // Each element's first occurrence becomes a vertex, in the order of the elements, as
  // recording them would have kept it.
  constexpr std::uint32_t kUnseen = 0xFFFFFFFFu;
  std::vector<std::uint32_t> vertex_of(range, kUnseen);
  b->order.resize(static_cast<std::size_t>(count));
  // Sized once (a mesh's vertices are mostly distinct), not grown by doubling.
  const std::size_t most = std::min<std::uint64_t>(range, static_cast<std::uint64_t>(count));
  b->positions.reserve(most);
  if (b->sets_normal) b->normals.reserve(most);
  if (b->sets_color) b->colors.reserve(most);
  if (b->sets_texcoord) b->texcoords.reserve(most);
  for (GLsizei k = 0; k < count; ++k) {
    const std::uint32_t i = seq(k);
    std::uint32_t& v = vertex_of[i - lo];
    if (v == kUnseen) {
      v = static_cast<std::uint32_t>(b->positions.size());
      const Element e = element(c, static_cast<GLint>(i));
      b->positions.push_back(e.position);
      if (b->sets_normal) b->normals.push_back(e.normal);
      if (b->sets_color) b->colors.push_back(e.color);
      if (b->sets_texcoord) b->texcoords.push_back({e.texcoord.x, e.texcoord.y});
    }
    b->order[static_cast<std::size_t>(k)] = v;
  }
  vertex_of = {};
  const Element last = element(c, static_cast<GLint>(seq(count - 1)));
  b->last_normal = last.normal;
  b->last_color = last.color;
  b->last_texcoord = last.texcoord;
  // Elements whose attributes are equal bit for bit become one vertex, as they would.
  const std::vector<std::uint32_t> remap = merge_equal_vertices(*b);
  for (std::uint32_t& v : b->order) v = remap[v];
  // Independent triangles, lines or points of whole primitives list their elements as
  // they come: the order serves as the indices.
  const int per = mode == GL_TRIANGLES ? 3 : (mode == GL_LINES ? 2 : (mode == GL_POINTS ? 1 : 0));
  if (per > 0 && count % per == 0) {
    b->primitive = primitive_of(mode);
    b->indices = std::move(b->order);
    b->order = {};
  } else {
    index_retained(*b, b->order);
  }
  b->positions.shrink_to_fit();
  b->normals.shrink_to_fit();
  b->colors.shrink_to_fit();
  b->texcoords.shrink_to_fit();
  b->indices.shrink_to_fit();
  b->flat_indices.shrink_to_fit();
  return record_block(c, std::move(b));
}

// Draws elements seq(0..count-1) of the arrays as primitives of `mode`.
template <class Seq>
void draw_elements(Context& c, GLenum mode, GLsizei count, Seq seq) {
  if (c.recording()) {
    if (!compile_elements(c, mode, count, seq)) {
      record(c, Op::kBegin, {W(mode)});
      for (GLsizei k = 0; k < count; ++k) record_element(c, static_cast<GLint>(seq(k)));
      record(c, Op::kEnd, {});
    }
    if (!c.executing()) return;
  }
  if (!have_vertices(c) || count == 0) return;
  const std::uint32_t first = static_cast<std::uint32_t>(c.positions.size());
  for (GLsizei k = 0; k < count; ++k) {
    const Element e = element(c, static_cast<GLint>(seq(k)));
    push_vertex(c, e.position, e.normal, e.color, e.texcoord, e.edge_flag);
  }
  const std::size_t indices_before = c.indices.size();
  const auto n = static_cast<std::uint32_t>(count);
  assemble(c, mode, first, n, n, [](std::uint32_t i) { return i; });
  if (c.indices.size() == indices_before) drop_vertices(c, first);
  maybe_flush(c);
}
}  // namespace

void glDrawArrays(Context& c, GLenum mode, GLint first, GLsizei count) {
  if (!is_primitive_mode(mode)) return c.set_error(GL_INVALID_ENUM);
  if (count < 0 || first < 0) return c.set_error(GL_INVALID_VALUE);
  draw_elements(c, mode, count, [first](GLsizei k) { return static_cast<std::uint32_t>(first + k); });
}

void glDrawElements(Context& c, GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  if (!is_primitive_mode(mode)) return c.set_error(GL_INVALID_ENUM);
  if (count < 0) return c.set_error(GL_INVALID_VALUE);
  if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
    return c.set_error(GL_INVALID_ENUM);
  if (!indices || count == 0) return;
  if (c.recording() || !have_vertices(c)) {
    draw_elements(c, mode, count, [&](GLsizei k) { return read_index(indices, type, k); });
    return;
  }
  // Convert each referenced vertex once: elements [lo, hi] of the arrays become the
  // draw's vertices, and the indices are rebased. A sparse index range (few indices
  // spread over a huge range) converts per index instead.
  std::uint32_t lo = 0xFFFFFFFFu, hi = 0;
  for (GLsizei k = 0; k < count; ++k) {
    const std::uint32_t i = read_index(indices, type, k);
    lo = std::min(lo, i);
    hi = std::max(hi, i);
  }
  const std::uint64_t range = std::uint64_t(hi) - lo + 1;
  if (range > 4 * std::uint64_t(count) + 65536 || range > 0x7FFFFFFFu) {
    draw_elements(c, mode, count, [&](GLsizei k) { return read_index(indices, type, k); });
    return;
  }
  const std::uint32_t first = static_cast<std::uint32_t>(c.positions.size());
  for (std::uint64_t i = lo; i <= hi; ++i) {
    const Element e = element(c, static_cast<GLint>(i));
    push_vertex(c, e.position, e.normal, e.color, e.texcoord, e.edge_flag);
  }
  const std::size_t indices_before = c.indices.size();
  assemble(c, mode, first, static_cast<std::uint32_t>(range), static_cast<std::uint32_t>(count),
           [&](std::uint32_t k) { return read_index(indices, type, static_cast<GLsizei>(k)) - lo; });
  if (c.indices.size() == indices_before) drop_vertices(c, first);
  maybe_flush(c);
}

}  // namespace api
}  // namespace softlight::gl
