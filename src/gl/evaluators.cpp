// Evaluators (GL 1.1 section 5.1): polynomial maps from a domain coordinate u (1D) or
// (u, v) (2D) to vertex attributes, evaluated as Bernstein polynomials of the
// normalized coordinate u' = (u - u1) / (u2 - u1), and the grids and meshes that issue
// those evaluations in the loops the spec gives as their equivalent code.
#include <array>
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "gl/api.hpp"
#include "gl/commands.hpp"

namespace softlight::gl {

std::array<EvalMap, kEvalMapCount> initial_eval_maps() {
  // Per map index: colour, index, normal, texture coordinates 1 to 4, vertex 3, vertex 4.
  constexpr float kInitial[kEvalMapCount][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0},
                                                {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
                                                {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
  std::array<EvalMap, kEvalMapCount> maps;
  for (int m = 0; m < kEvalMapCount; ++m)
    maps[std::size_t(m)].points.assign(kInitial[m], kInitial[m] + kEvalMapComponents[m]);
  return maps;
}

namespace {

// Map indices (offsets from GL_MAP1_COLOR_4 and GL_MAP2_COLOR_4).
constexpr int kColorMap = 0, kIndexMap = 1, kNormalMap = 2, kTexCoord1Map = 3, kVertex3Map = 7,
              kVertex4Map = 8;

// The index of a map target of dimension `dims`, or -1.
int map_index(GLenum target, int dims) {
  const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  return target >= first && target < first + kEvalMapCount ? static_cast<int>(target - first) : -1;
}

// The map a target names, of either dimension; null for any other target.
EvalMap* map_of(Context& c, GLenum target, int* k) {
  for (int dims = 1; dims <= 2; ++dims) {
    const int m = map_index(target, dims);
    if (m < 0) continue;
    *k = kEvalMapComponents[m];
    return &(dims == 1 ? c.eval_map1 : c.eval_map2)[std::size_t(m)];
  }
  return nullptr;
}

// The Bernstein polynomials of degree n = order - 1 at t, B_i^n(t) = C(n, i) t^i
// (1 - t)^(n - i), and their derivatives d/dt B_i^n = n (B_(i-1)^(n-1) - B_i^(n-1)),
// built by the recurrence B_i^n = (1 - t) B_i^(n-1) + t B_(i-1)^(n-1).
struct Basis {
  std::array<double, kMaxEvalOrder> b{}, db{};
};
Basis basis(int order, double t) {
  Basis r;
  const int n = order - 1;
  std::array<double, kMaxEvalOrder> lower{};  // degree n - 1
  lower[0] = 1;
  for (int degree = 1; degree < n; ++degree)
    for (int i = degree; i >= 0; --i)
      lower[std::size_t(i)] = (1 - t) * lower[std::size_t(i)] + (i > 0 ? t * lower[std::size_t(i - 1)] : 0);
  if (n == 0) {
    r.b[0] = 1;
    return r;
  }
  for (int i = 0; i <= n; ++i) {
    const double below = i > 0 ? lower[std::size_t(i - 1)] : 0, here = i < n ? lower[std::size_t(i)] : 0;
    r.b[std::size_t(i)] = (1 - t) * here + t * below;
    r.db[std::size_t(i)] = n * (below - here);
  }
  return r;
}

// A map's value (and, for 2D maps, its partial derivatives in u' and v') at (u, v).
struct Evaluated {
  double value[4] = {0, 0, 0, 0}, du[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0};
};
Evaluated evaluate(const EvalMap& map, int k, float u, float v) {
  const Basis bu = basis(map.uorder, (double(u) - map.u1) / (double(map.u2) - map.u1));
  const Basis bv = basis(map.vorder, (double(v) - map.v1) / (double(map.v2) - map.v1));
  Evaluated e;
  for (int i = 0; i < map.uorder; ++i)
    for (int j = 0; j < map.vorder; ++j) {
      const float* p = &map.points[std::size_t((i * map.vorder + j) * k)];
      const double w = bu.b[std::size_t(i)] * bv.b[std::size_t(j)];
      const double wu = bu.db[std::size_t(i)] * bv.b[std::size_t(j)];
      const double wv = bu.b[std::size_t(i)] * bv.db[std::size_t(j)];
      for (int x = 0; x < k; ++x) {
        e.value[x] += w * p[x];
        e.du[x] += wu * p[x];
        e.dv[x] += wv * p[x];
      }
    }
  return e;
}

Vec4 as_vec4(const Evaluated& e, int k, float fill_w) {
  return {float(e.value[0]), k > 1 ? float(e.value[1]) : 0.0f, k > 2 ? float(e.value[2]) : 0.0f,
          k > 3 ? float(e.value[3]) : fill_w};
}

// GL_AUTO_NORMAL: n = (dp/du x dp/dv) / |...|. For a 4-component map p is (x, y, z) / w,
// whose derivative is (dxyz w - xyz dw) / w^2; the common positive factor 1 / w^2 of
// both derivatives does not change the normalized cross product, so it is left out.
Vec3 auto_normal(const Evaluated& e, int k) {
  double du[3], dv[3];
  for (int x = 0; x < 3; ++x) {
    du[x] = k == 4 ? e.du[x] * e.value[3] - e.value[x] * e.du[3] : e.du[x];
    dv[x] = k == 4 ? e.dv[x] * e.value[3] - e.value[x] * e.dv[3] : e.dv[x];
  }
  double n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0)
    for (double& x : n) x /= len;
  return {float(n[0]), float(n[1]), float(n[2])};
}

// Evaluates the enabled maps of dimension `dims` and issues their values as the
// commands they stand for, the vertex last. The generated colour, index, normal and
// texture coordinates are used for this vertex only: the current values are not
// updated (section 5.1), so they are put back after it.
void eval_coord(Context& c, int dims, float u, float v) {
  const std::array<bool, kEvalMapCount>& on = dims == 1 ? c.eval_enables.map1 : c.eval_enables.map2;
  const std::array<EvalMap, kEvalMapCount>& maps = dims == 1 ? c.eval_map1 : c.eval_map2;
  // Only an enabled vertex map issues a vertex; without one nothing is issued at all.
  const int vertex_map = on[kVertex4Map] ? kVertex4Map : on[kVertex3Map] ? kVertex3Map : -1;
  if (vertex_map < 0) return;
  const Vec4 color = c.color, texcoord = c.texcoord;
  const Vec3 normal = c.normal;
  const float index = c.index;
  if (on[kIndexMap]) set_index(c, float(evaluate(maps[kIndexMap], 1, u, v).value[0]));
  if (on[kColorMap]) set_color(c, as_vec4(evaluate(maps[kColorMap], 4, u, v), 4, 1));
  const int k_vertex = kEvalMapComponents[vertex_map];
  const Evaluated position = evaluate(maps[std::size_t(vertex_map)], k_vertex, u, v);
  if (dims == 2 && c.eval_enables.auto_normal) {
    set_normal(c, auto_normal(position, k_vertex));
  } else if (on[kNormalMap]) {
    const Evaluated n = evaluate(maps[kNormalMap], 3, u, v);
    set_normal(c, {float(n.value[0]), float(n.value[1]), float(n.value[2])});
  }
  // Of several texture coordinate maps, the one with the most coordinates is used.
  for (int m = kTexCoord1Map + 3; m >= kTexCoord1Map; --m) {
    if (!on[std::size_t(m)]) continue;
    const int k = kEvalMapComponents[m];
    set_texcoord(c, as_vec4(evaluate(maps[std::size_t(m)], k, u, v), k, 1));
    break;
  }
  vertex(c, as_vec4(position, k_vertex, 1));
  c.normal = normal;
  c.texcoord = texcoord;
  c.index = index;
  if (on[kColorMap]) set_color(c, color);
}

// Checks a map's target, domains and orders (the glMap1/glMap2 reference pages; a 1D
// map passes v1 = 0, v2 = 1, vorder = 1): the GL error, or GL_NO_ERROR. `k` receives
// the values per point.
GLenum check_map(GLenum target, int dims, double u1, double u2, GLint uorder, double v1, double v2,
                 GLint vorder, int* k) {
  const int m = map_index(target, dims);
  if (m < 0) return GL_INVALID_ENUM;
  *k = kEvalMapComponents[m];
  if (u1 == u2 || v1 == v2) return GL_INVALID_VALUE;
  if (uorder < 1 || uorder > kMaxEvalOrder || vorder < 1 || vorder > kMaxEvalOrder) return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

// Copies the control points, spaced by the strides (in values), into a packed array.
template <class T>
std::shared_ptr<std::vector<float>> pack_points(const T* points, int k, GLint ustride, GLint uorder,
                                                GLint vstride, GLint vorder) {
  auto packed = std::make_shared<std::vector<float>>();
  packed->reserve(std::size_t(uorder * vorder * k));
  for (GLint i = 0; i < uorder; ++i)
    for (GLint j = 0; j < vorder; ++j)
      for (int x = 0; x < k; ++x)
        packed->push_back(
            static_cast<float>(points[std::size_t(i) * ustride + std::size_t(j) * vstride + x]));
  return packed;
}

// A list holds the packed points as Vec4 values (k floats each, padded), so they can be
// kept as the list's pixel data is.
std::shared_ptr<const std::vector<Vec4>> as_list_data(const std::vector<float>& packed) {
  auto data = std::make_shared<std::vector<Vec4>>((packed.size() + 3) / 4);
  for (std::size_t i = 0; i < packed.size(); ++i) (&(*data)[i / 4].x)[i % 4] = packed[i];
  return data;
}

// glMap1 and glMap2 (a 1D map has vorder 1): the points are copied now, with the
// strides given, for the list being compiled and for executing.
template <class T>
void map_call(Context& c, GLenum target, int dims, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2,
              GLint vstride, GLint vorder, const T* points) {
  int k = 0;
  GLenum error = check_map(target, dims, u1, u2, uorder, v1, v2, vorder, &k);
  if (error == GL_NO_ERROR && (ustride < k || (dims == 2 && vstride < k))) error = GL_INVALID_VALUE;
  std::shared_ptr<std::vector<float>> packed;
  if (error == GL_NO_ERROR && points)
    packed = pack_points(points, k, ustride, uorder, dims == 2 ? vstride : 0, vorder);
  if (c.recording()) {
    // An invalid call is recorded without points and raises its error when executed;
    // a bad stride, which the list does not keep, as an order of 0 (the same error).
    if (error == GL_INVALID_VALUE) uorder = 0;
    const std::uint32_t data = packed ? record_image(c, as_list_data(*packed)) : kNoImage;
    if (dims == 1)
      record(c, Op::kMap1,
             {W(target), W(float(u1)), W(float(u2)), W(static_cast<std::uint32_t>(uorder)), W(data)});
    else
      record(c, Op::kMap2,
             {W(target), W(float(u1)), W(float(u2)), W(static_cast<std::uint32_t>(uorder)), W(float(v1)),
              W(float(v2)), W(static_cast<std::uint32_t>(vorder)), W(data)});
    if (!c.executing()) return;
  }
  if (error != GL_NO_ERROR) return c.set_error(error);
  const float* p = packed ? packed->data() : nullptr;
  if (dims == 1)
    map1(c, target, float(u1), float(u2), uorder, p);
  else
    map2(c, target, float(u1), float(u2), uorder, float(v1), float(v2), vorder, p);
}

// Defines a map from packed points after checking it as glMap does.
void define_map(Context& c, GLenum target, int dims, float u1, float u2, GLint uorder, float v1, float v2,
                GLint vorder, const float* points) {
  int k = 0;
  if (const GLenum error = check_map(target, dims, u1, u2, uorder, v1, v2, vorder, &k); error != GL_NO_ERROR)
    return c.set_error(error);
  if (!points) return;
  EvalMap& map = (dims == 1 ? c.eval_map1 : c.eval_map2)[std::size_t(map_index(target, dims))];
  map = {
      uorder, vorder, u1, u2, v1, v2, std::vector<float>(points, points + std::size_t(uorder * vorder * k))};
}

// The grid coordinate of step i of n from a to b: i * ((b - a) / n) + a, in floats
// as the spec's equivalent code writes it.
float grid_at(GLint i, float a, float b, GLint n) {
  return static_cast<float>(i) * ((b - a) / static_cast<float>(n)) + a;
}

template <class T>
void get_map(Context& c, GLenum target, GLenum query, T* v) {
  int k = 0;
  const EvalMap* map = map_of(c, target, &k);
  if (!map) return c.set_error(GL_INVALID_ENUM);
  const bool two_d = map_index(target, 2) >= 0;
  auto put = [](float x) {
    if constexpr (std::is_integral_v<T>)
      return static_cast<T>(std::lround(x));
    else
      return static_cast<T>(x);
  };
  switch (query) {
    case GL_COEFF:
      for (std::size_t i = 0; i < map->points.size(); ++i) v[i] = put(map->points[i]);
      break;
    case GL_ORDER:
      v[0] = static_cast<T>(map->uorder);
      if (two_d) v[1] = static_cast<T>(map->vorder);
      break;
    case GL_DOMAIN:
      v[0] = put(map->u1);
      v[1] = put(map->u2);
      if (two_d) {
        v[2] = put(map->v1);
        v[3] = put(map->v2);
      }
      break;
    default:
      c.set_error(GL_INVALID_ENUM);
  }
}

}  // namespace

bool* eval_enable_flag(Context& c, GLenum cap) {
  if (cap == GL_AUTO_NORMAL) return &c.eval_enables.auto_normal;
  if (const int m = map_index(cap, 1); m >= 0) return &c.eval_enables.map1[std::size_t(m)];
  if (const int m = map_index(cap, 2); m >= 0) return &c.eval_enables.map2[std::size_t(m)];
  return nullptr;
}

void map1(Context& c, GLenum target, float u1, float u2, GLint order, const float* points) {
  define_map(c, target, 1, u1, u2, order, 0, 1, 1, points);
}

void map2(Context& c, GLenum target, float u1, float u2, GLint uorder, float v1, float v2, GLint vorder,
          const float* points) {
  define_map(c, target, 2, u1, u2, uorder, v1, v2, vorder, points);
}

void map_grid1(Context& c, GLint un, float u1, float u2) {
  if (un <= 0) return c.set_error(GL_INVALID_VALUE);
  c.eval_grids.un1 = un;
  c.eval_grids.u1_1 = u1;
  c.eval_grids.u2_1 = u2;
}

void map_grid2(Context& c, GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  if (un <= 0 || vn <= 0) return c.set_error(GL_INVALID_VALUE);
  EvalGrids& g = c.eval_grids;
  g.un2 = un;
  g.u1_2 = u1;
  g.u2_2 = u2;
  g.vn2 = vn;
  g.v1_2 = v1;
  g.v2_2 = v2;
}

void eval_coord1(Context& c, float u) { eval_coord(c, 1, u, 0); }
void eval_coord2(Context& c, float u, float v) { eval_coord(c, 2, u, v); }

void eval_point1(Context& c, GLint i) {
  const EvalGrids& g = c.eval_grids;
  eval_coord1(c, grid_at(i, g.u1_1, g.u2_1, g.un1));
}

void eval_point2(Context& c, GLint i, GLint j) {
  const EvalGrids& g = c.eval_grids;
  eval_coord2(c, grid_at(i, g.u1_2, g.u2_2, g.un2), grid_at(j, g.v1_2, g.v2_2, g.vn2));
}

// GL 1.1 section 5.1: glEvalMesh1 is glBegin(GL_POINTS or GL_LINE_STRIP), glEvalPoint1
// for i = i1 .. i2, glEnd.
void eval_mesh1(Context& c, GLenum mode, GLint i1, GLint i2) {
  if (mode != GL_POINT && mode != GL_LINE) return c.set_error(GL_INVALID_ENUM);
  begin(c, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  for (GLint i = i1; i <= i2; ++i) eval_point1(c, i);
  end(c);
}

// glEvalMesh2, as the spec's equivalent code: GL_FILL is one quad strip per row
// j = j1 .. j2 - 1 of the grid, each holding the points (i, j) and (i, j + 1) for
// i = i1 .. i2; GL_LINE a line strip along u for each j, then one along v for each i;
// GL_POINT every point in one glBegin(GL_POINTS), row by row.
void eval_mesh2(Context& c, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  switch (mode) {
    case GL_FILL:
      for (GLint j = j1; j < j2; ++j) {
        begin(c, GL_QUAD_STRIP);
        for (GLint i = i1; i <= i2; ++i) {
          eval_point2(c, i, j);
          eval_point2(c, i, j + 1);
        }
        end(c);
      }
      break;
    case GL_LINE:
      for (GLint j = j1; j <= j2; ++j) {
        begin(c, GL_LINE_STRIP);
        for (GLint i = i1; i <= i2; ++i) eval_point2(c, i, j);
        end(c);
      }
      for (GLint i = i1; i <= i2; ++i) {
        begin(c, GL_LINE_STRIP);
        for (GLint j = j1; j <= j2; ++j) eval_point2(c, i, j);
        end(c);
      }
      break;
    case GL_POINT:
      begin(c, GL_POINTS);
      for (GLint j = j1; j <= j2; ++j)
        for (GLint i = i1; i <= i2; ++i) eval_point2(c, i, j);
      end(c);
      break;
    default:
      c.set_error(GL_INVALID_ENUM);
  }
}

namespace api {

void glMap1f(Context& c, GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
             const GLfloat* points) {
  map_call<GLfloat>(c, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points);
}
void glMap1d(Context& c, GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
             const GLdouble* points) {
  map_call<GLdouble>(c, target, 1, u1, u2, stride, order, 0, 1, 0, 1, points);
}
void glMap2f(Context& c, GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1,
             GLfloat v2, GLint vstride, GLint vorder, const GLfloat* points) {
  map_call<GLfloat>(c, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void glMap2d(Context& c, GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
             GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  map_call<GLdouble>(c, target, 2, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void glGetMapfv(Context& c, GLenum target, GLenum query, GLfloat* v) { get_map(c, target, query, v); }
void glGetMapdv(Context& c, GLenum target, GLenum query, GLdouble* v) { get_map(c, target, query, v); }
void glGetMapiv(Context& c, GLenum target, GLenum query, GLint* v) { get_map(c, target, query, v); }

void glEvalCoord1f(Context& c, GLfloat u) {
  SL_RECORD(Op::kEvalCoord1, W(u));
  eval_coord1(c, u);
}
void glEvalCoord1d(Context& c, GLdouble u) { glEvalCoord1f(c, static_cast<float>(u)); }
void glEvalCoord1fv(Context& c, const GLfloat* u) { glEvalCoord1f(c, u[0]); }
void glEvalCoord1dv(Context& c, const GLdouble* u) { glEvalCoord1f(c, static_cast<float>(u[0])); }
void glEvalCoord2f(Context& c, GLfloat u, GLfloat v) {
  SL_RECORD(Op::kEvalCoord2, W(u), W(v));
  eval_coord2(c, u, v);
}
void glEvalCoord2d(Context& c, GLdouble u, GLdouble v) {
  glEvalCoord2f(c, static_cast<float>(u), static_cast<float>(v));
}
void glEvalCoord2fv(Context& c, const GLfloat* u) { glEvalCoord2f(c, u[0], u[1]); }
void glEvalCoord2dv(Context& c, const GLdouble* u) {
  glEvalCoord2f(c, static_cast<float>(u[0]), static_cast<float>(u[1]));
}

void glMapGrid1f(Context& c, GLint un, GLfloat u1, GLfloat u2) {
  SL_RECORD(Op::kMapGrid1, W(static_cast<std::uint32_t>(un)), W(u1), W(u2));
  map_grid1(c, un, u1, u2);
}
void glMapGrid1d(Context& c, GLint un, GLdouble u1, GLdouble u2) {
  glMapGrid1f(c, un, static_cast<float>(u1), static_cast<float>(u2));
}
void glMapGrid2f(Context& c, GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  SL_RECORD(Op::kMapGrid2, W(static_cast<std::uint32_t>(un)), W(u1), W(u2), W(static_cast<std::uint32_t>(vn)),
            W(v1), W(v2));
  map_grid2(c, un, u1, u2, vn, v1, v2);
}
void glMapGrid2d(Context& c, GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  glMapGrid2f(c, un, static_cast<float>(u1), static_cast<float>(u2), vn, static_cast<float>(v1),
              static_cast<float>(v2));
}

void glEvalPoint1(Context& c, GLint i) {
  SL_RECORD(Op::kEvalPoint1, W(static_cast<std::uint32_t>(i)));
  eval_point1(c, i);
}
void glEvalPoint2(Context& c, GLint i, GLint j) {
  SL_RECORD(Op::kEvalPoint2, W(static_cast<std::uint32_t>(i)), W(static_cast<std::uint32_t>(j)));
  eval_point2(c, i, j);
}
void glEvalMesh1(Context& c, GLenum mode, GLint i1, GLint i2) {
  SL_RECORD(Op::kEvalMesh1, W(mode), W(static_cast<std::uint32_t>(i1)), W(static_cast<std::uint32_t>(i2)));
  eval_mesh1(c, mode, i1, i2);
}
void glEvalMesh2(Context& c, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  SL_RECORD(Op::kEvalMesh2, W(mode), W(static_cast<std::uint32_t>(i1)), W(static_cast<std::uint32_t>(i2)),
            W(static_cast<std::uint32_t>(j1)), W(static_cast<std::uint32_t>(j2)));
  eval_mesh2(c, mode, i1, i2, j1, j2);
}

}  // namespace api
}  // namespace softlight::gl
