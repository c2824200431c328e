// Procedural shapes.
//
// Conventions shared by every shape here:
// - Angles around the y axis run counter-clockwise seen from +y (right-handed about +y):
//   the direction at angle phi is (cos phi, 0, -sin phi), so phi = 0 is +x and
//   phi = 90 degrees is -z. Texture u grows with phi and v grows with y, which makes a
//   texture read upright and unmirrored when the surface is seen from outside.
// - Triangles are wound counter-clockwise seen from outside: (p1 - p0) x (p2 - p0)
//   points the same way as the vertex normals.
// - Seams (u = 0 and u = 1) duplicate vertices so texcoords can differ; the duplicates
//   get bit-identical positions (angle 2 pi is evaluated as angle 0), so the surface is
//   watertight by position and rasterizes without cracks.
// - Trigonometry is done in double and rounded to float once.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <utility>

#include "softlight/error.hpp"
#include "softlight/mesh.hpp"

namespace softlight {

namespace {

constexpr double kPiD = 3.14159265358979323846;
// Beyond this a shape is almost certainly a mistake, and the mesh would need gigabytes.
constexpr std::int64_t kMaxShapeVertices = std::int64_t{1} << 26;

std::string format_float(float v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void require_size(const char* function, const char* argument, float value) {
  if (!(std::isfinite(value) && value > 0.0f)) {
    throw InputError(std::string(function) + ": " + argument +
                     " must be positive and finite, got " + format_float(value));
  }
}

void require_count(const char* function, const char* argument, int value, int minimum) {
  if (value < minimum) {
    throw InputError(std::string(function) + ": " + argument + " must be at least " +
                     std::to_string(minimum) + ", got " + std::to_string(value));
  }
}

// `arguments` names the counts responsible, e.g. "segments 5000 and rings 20000".
void require_vertex_budget(const char* function, const std::string& arguments,
                           std::int64_t vertices) {
  if (vertices > kMaxShapeVertices) {
    throw InputError(std::string(function) + ": " + arguments + " would make " +
                     std::to_string(vertices) + " vertices, more than the limit of " +
                     std::to_string(kMaxShapeVertices));
  }
}

struct CosSin {
  double c = 1, s = 0;
};

// The arguments of a shape round the y axis (cylinder, cone): positive finite radius
// and height, at least 3 segments, and `vertex_count` within the vertex budget.
void require_round_shape(const char* function, float radius, float height, int segments,
                         std::int64_t vertex_count) {
  require_size(function, "radius", radius);
  require_size(function, "height", height);
  require_count(function, "segments", segments, 3);
  require_vertex_budget(function, "segments " + std::to_string(segments), vertex_count);
}

// cos and sin of the angle 2 pi k / n. k == n gives exactly the k == 0 values, so the
// two vertices of a seam coincide bit for bit.
CosSin circle_point(std::int64_t k, std::int64_t n) {
  if (k % n == 0) return {1.0, 0.0};
  const double angle = 2.0 * kPiD * static_cast<double>(k) / static_cast<double>(n);
  return {std::cos(angle), std::sin(angle)};
}

// Direction (cos phi, 0, -sin phi) scaled by `radius`, at height y.
Vec3 around_y(CosSin cs, double radius, double y) {
  return {static_cast<float>(radius * cs.c), static_cast<float>(y),
          static_cast<float>(-radius * cs.s)};
}

Vec3 to_float(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

float ratio(std::int64_t k, std::int64_t n) {
  return static_cast<float>(static_cast<double>(k) / static_cast<double>(n));
}

class MeshBuilder {
 public:
  MeshBuilder(std::int64_t vertices, std::int64_t triangles) {
    mesh_.positions.reserve(static_cast<std::size_t>(vertices));
    mesh_.normals.reserve(static_cast<std::size_t>(vertices));
    mesh_.texcoords.reserve(static_cast<std::size_t>(vertices));
    mesh_.indices.reserve(static_cast<std::size_t>(triangles) * 3);
  }
  std::uint32_t vertex(Vec3 position, Vec3 normal, Vec2 uv) {
    mesh_.positions.push_back(position);
    mesh_.normals.push_back(normal);
    mesh_.texcoords.push_back(uv);
    return static_cast<std::uint32_t>(mesh_.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.push_back(a);
    mesh_.indices.push_back(b);
    mesh_.indices.push_back(c);
  }
  // The quad a-b-c-d, counter-clockwise seen from its front.
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

// A disc cap at height y: a centre and `segments` rim vertices, flat normals facing up
// (+y) or down, texcoords by planar projection (seen from outside, u runs along +x;
// seen from above, -z is up the texture, seen from below +z is). The rim runs
// counter-clockwise seen from outside.
void add_cap(MeshBuilder& b, std::int64_t seg, double r, double y, bool up) {
  const Vec3 normal{0, up ? 1.0f : -1.0f, 0};
  const float v_sign = up ? -0.5f : 0.5f;
  const std::uint32_t centre = b.vertex(to_float(0, y, 0), normal, {0.5f, 0.5f});
  for (std::int64_t j = 0; j < seg; ++j) {
    const CosSin cs = circle_point(j, seg);
    const Vec3 unit = around_y(cs, 1.0, 0.0);
    b.vertex(around_y(cs, r, y), normal, {0.5f + 0.5f * unit.x, 0.5f + v_sign * unit.z});
  }
  for (std::int64_t j = 0; j < seg; ++j) {
    const auto a = static_cast<std::uint32_t>(centre + 1 + j);
    const auto next = static_cast<std::uint32_t>(centre + 1 + (j + 1) % seg);
    if (up) {
      b.triangle(centre, a, next);
    } else {
      b.triangle(centre, next, a);
    }
  }
}

}  // namespace

// Ring 0 is the south pole (y = -radius, v = 0) and ring `rings` the north pole (v = 1);
// ring i sits at polar angle pi * i / rings from the south pole. Each pole has one
// vertex per segment, with u at the segment's middle, so every pole triangle has its own
// texcoords; the degenerate half of each pole quad is not emitted.
// Vertices: 2 * segments + (rings - 1) * (segments + 1); triangles: 2 * segments * (rings - 1).
Mesh make_uv_sphere(float radius, int segments, int rings) {
  constexpr const char* kFn = "make_uv_sphere";
  require_size(kFn, "radius", radius);
  require_count(kFn, "segments", segments, 3);
  require_count(kFn, "rings", rings, 2);
  const std::int64_t seg = segments, rng = rings;
  const std::int64_t vertex_count = 2 * seg + (rng - 1) * (seg + 1);
  require_vertex_budget(
      kFn, "segments " + std::to_string(segments) + " and rings " + std::to_string(rings),
      vertex_count);

  MeshBuilder b(vertex_count, 2 * seg * (rng - 1));
  const double r = radius;

  const std::uint32_t south = 0;
  for (std::int64_t j = 0; j < seg; ++j) {
    b.vertex({0, -radius, 0}, {0, -1, 0}, {ratio(2 * j + 1, 2 * seg), 0.0f});
  }
  const std::uint32_t first_ring = static_cast<std::uint32_t>(seg);
  for (std::int64_t i = 1; i < rng; ++i) {
    // The upper half mirrors the lower half exactly, and an equator ring is exactly at
    // y = 0, so the sphere is symmetric bit for bit.
    const std::int64_t mirror = std::min(i, rng - i);
    double height, radial;
    if (2 * mirror == rng) {
      height = 0.0;
      radial = 1.0;
    } else {
      const double theta = kPiD * static_cast<double>(mirror) / static_cast<double>(rng);
      height = -std::cos(theta);
      radial = std::sin(theta);
      if (mirror != i) height = -height;
    }
    for (std::int64_t j = 0; j <= seg; ++j) {
      const CosSin cs = circle_point(j, seg);
      const double nx = radial * cs.c, ny = height, nz = -radial * cs.s;
      b.vertex(to_float(r * nx, r * ny, r * nz), to_float(nx, ny, nz),
               {ratio(j, seg), ratio(i, rng)});
    }
  }
  const std::uint32_t north = static_cast<std::uint32_t>(seg + (rng - 1) * (seg + 1));
  for (std::int64_t j = 0; j < seg; ++j) {
    b.vertex({0, radius, 0}, {0, 1, 0}, {ratio(2 * j + 1, 2 * seg), 1.0f});
  }

  // Vertex of ring i (1 <= i < rings) at segment j (0 <= j <= segments).
  auto at = [&](std::int64_t i, std::int64_t j) {
    return static_cast<std::uint32_t>(first_ring + (i - 1) * (seg + 1) + j);
  };
  for (std::int64_t j = 0; j < seg; ++j) {
    b.triangle(south + static_cast<std::uint32_t>(j), at(1, j + 1), at(1, j));
  }
  for (std::int64_t i = 1; i + 1 < rng; ++i) {
    for (std::int64_t j = 0; j < seg; ++j) {
      // Going east (j + 1) then north (i + 1) is counter-clockwise seen from outside.
      b.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  for (std::int64_t j = 0; j < seg; ++j) {
    b.triangle(at(rng - 1, j), at(rng - 1, j + 1), north + static_cast<std::uint32_t>(j));
  }
  return b.take();
}

// Vertex (i, k) sits at x = size_x * (i / div_x - 1/2), z = size_z * (k / div_z - 1/2),
// with u = i / div_x and v = 1 - k / div_z: seen from above with -z pointing up the
// screen, u runs right and v runs up.
Mesh make_plane(float size_x, float size_z, int div_x, int div_z) {
  constexpr const char* kFn = "make_plane";
  require_size(kFn, "size_x", size_x);
  require_size(kFn, "size_z", size_z);
  require_count(kFn, "div_x", div_x, 1);
  require_count(kFn, "div_z", div_z, 1);
  const std::int64_t nx = div_x, nz = div_z;
  const std::int64_t vertex_count = (nx + 1) * (nz + 1);
  require_vertex_budget(
      kFn, "div_x " + std::to_string(div_x) + " and div_z " + std::to_string(div_z), vertex_count);

  MeshBuilder b(vertex_count, 2 * nx * nz);
  for (std::int64_t k = 0; k <= nz; ++k) {
    const double fz = static_cast<double>(k) / static_cast<double>(nz);
    for (std::int64_t i = 0; i <= nx; ++i) {
      const double fx = static_cast<double>(i) / static_cast<double>(nx);
      b.vertex(to_float(size_x * (fx - 0.5), 0.0, size_z * (fz - 0.5)), {0, 1, 0},
               {static_cast<float>(fx), ratio(nz - k, nz)});
    }
  }
  auto at = [&](std::int64_t i, std::int64_t k) {
    return static_cast<std::uint32_t>(k * (nx + 1) + i);
  };
  for (std::int64_t k = 0; k < nz; ++k) {
    for (std::int64_t i = 0; i < nx; ++i) {
      // Seen from +y, +x then -z is counter-clockwise: (+x) x (-z) = +y.
      b.quad(at(i, k + 1), at(i + 1, k + 1), at(i + 1, k), at(i, k));
    }
  }
  return b.take();
}

// Each face has its own four vertices. A face with normal n spans tangent t (u) and
// bitangent b (v) chosen with t x b = n, so the corners -t-b, +t-b, +t+b, -t+b run
// counter-clockwise seen from outside; side faces have v pointing up (+y).
Mesh make_cube(float size) {
  require_size("make_cube", "size", size);
  struct Face {
    Vec3 n, t, b;
  };
  static constexpr Face kFaces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  static constexpr float kCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const float h = size * 0.5f;
  MeshBuilder b(24, 12);
  for (const Face& f : kFaces) {
    std::uint32_t v[4];
    for (int c = 0; c < 4; ++c) {
      const float st = kCorner[c][0], sb = kCorner[c][1];
      v[c] =
          b.vertex((f.n + f.t * st + f.b * sb) * h, f.n, {0.5f * (st + 1.0f), 0.5f * (sb + 1.0f)});
    }
    b.quad(v[0], v[1], v[2], v[3]);
  }
  return b.take();
}

// Side: two rows of segments + 1 vertices (bottom then top) with radial normals, u =
// segment / segments, v = 0 at the bottom and 1 at the top. Caps: a centre and
// `segments` rim vertices each, flat normals, texcoords by planar projection (seen
// from outside, u runs along +x). Vertices: 4 * segments + 4; triangles: 4 * segments.
Mesh make_cylinder(float radius, float height, int segments) {
  const std::int64_t seg = segments;
  const std::int64_t vertex_count = 4 * seg + 4;
  require_round_shape("make_cylinder", radius, height, segments, vertex_count);

  MeshBuilder b(vertex_count, 4 * seg);
  const double r = radius, y_top = 0.5 * static_cast<double>(height), y_bottom = -y_top;

  const std::uint32_t side = 0;
  for (int row = 0; row < 2; ++row) {
    const double y = row == 0 ? y_bottom : y_top;
    for (std::int64_t j = 0; j <= seg; ++j) {
      const CosSin cs = circle_point(j, seg);
      b.vertex(around_y(cs, r, y), around_y(cs, 1.0, 0.0),
               {ratio(j, seg), static_cast<float>(row)});
    }
  }
  for (std::int64_t j = 0; j < seg; ++j) {
    const auto bottom = static_cast<std::uint32_t>(side + j);
    const auto top = static_cast<std::uint32_t>(side + seg + 1 + j);
    b.quad(bottom, bottom + 1, top + 1, top);
  }

  add_cap(b, seg, r, y_top, true);
  add_cap(b, seg, r, y_bottom, false);
  return b.take();
}

// Side: a base row of segments + 1 vertices, and one apex vertex per segment (the apex
// has no single normal; each copy takes the true cone normal at its segment's middle
// angle, so shading across a side triangle matches a smooth cone). The cone's outward
// normal at angle phi:
// the profile runs from (radius, -height/2) to (0, height/2) in (distance from axis, y),
// direction (-radius, height); perpendicular and outward is (height, radius), so
// n = (height cos phi, radius, -height sin phi) / sqrt(height^2 + radius^2).
// Base cap: centre and `segments` rim vertices, normal -y.
// Vertices: 3 * segments + 2; triangles: 2 * segments.
Mesh make_cone(float radius, float height, int segments) {
  const std::int64_t seg = segments;
  const std::int64_t vertex_count = 3 * seg + 2;
  require_round_shape("make_cone", radius, height, segments, vertex_count);

  MeshBuilder b(vertex_count, 2 * seg);
  const double r = radius, h = height, y_apex = 0.5 * h, y_base = -y_apex;
  const double slant = std::sqrt(h * h + r * r);
  const double n_radial = h / slant, n_up = r / slant;
  auto side_normal = [&](CosSin cs) { return to_float(n_radial * cs.c, n_up, -n_radial * cs.s); };

  const std::uint32_t base_row = 0;
  for (std::int64_t j = 0; j <= seg; ++j) {
    const CosSin cs = circle_point(j, seg);
    b.vertex(around_y(cs, r, y_base), side_normal(cs), {ratio(j, seg), 0.0f});
  }
  const auto apex_row = static_cast<std::uint32_t>(seg + 1);
  for (std::int64_t j = 0; j < seg; ++j) {
    const CosSin mid = circle_point(2 * j + 1, 2 * seg);
    b.vertex(to_float(0, y_apex, 0), side_normal(mid), {ratio(2 * j + 1, 2 * seg), 1.0f});
  }
  for (std::int64_t j = 0; j < seg; ++j) {
    const auto a = static_cast<std::uint32_t>(base_row + j);
    b.triangle(a, a + 1, static_cast<std::uint32_t>(apex_row + j));
  }

  add_cap(b, seg, r, y_base, false);
  return b.take();
}

// Vertex (j, k): major angle phi_j = 2 pi j / major_segments around y, minor angle
// psi_k = 2 pi k / minor_segments around the tube, psi = 0 on the outer equator and
// growing upward first. With e = (cos phi, 0, -sin phi):
//   normal = cos psi e + sin psi y,  position = major_radius e + minor_radius normal.
// u = j / major_segments, v = k / minor_segments; both seams duplicate vertices.
// A minor radius at or above the major radius gives a self-intersecting (spindle) torus,
// which is still a valid mesh, so it is allowed.
Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  constexpr const char* kFn = "make_torus";
  require_size(kFn, "major_radius", major_radius);
  require_size(kFn, "minor_radius", minor_radius);
  if (!std::isfinite(major_radius + minor_radius)) {
    throw InputError(std::string(kFn) + ": major_radius + minor_radius overflows float");
  }
  require_count(kFn, "major_segments", major_segments, 3);
  require_count(kFn, "minor_segments", minor_segments, 3);
  const std::int64_t nj = major_segments, nk = minor_segments;
  const std::int64_t vertex_count = (nj + 1) * (nk + 1);
  require_vertex_budget(kFn,
                        "major_segments " + std::to_string(major_segments) +
                            " and minor_segments " + std::to_string(minor_segments),
                        vertex_count);

  MeshBuilder b(vertex_count, 2 * nj * nk);
  const double big = major_radius, small = minor_radius;
  for (std::int64_t j = 0; j <= nj; ++j) {
    const CosSin phi = circle_point(j, nj);
    for (std::int64_t k = 0; k <= nk; ++k) {
      const CosSin psi = circle_point(k, nk);
      const double distance = big + small * psi.c;  // from the y axis
      b.vertex(around_y(phi, distance, small * psi.s), around_y(phi, psi.c, psi.s),
               {ratio(j, nj), ratio(k, nk)});
    }
  }
  auto at = [&](std::int64_t j, std::int64_t k) {
    return static_cast<std::uint32_t>(j * (nk + 1) + k);
  };
  for (std::int64_t j = 0; j < nj; ++j) {
    for (std::int64_t k = 0; k < nk; ++k) {
      // East (j + 1) then along the tube (k + 1) is counter-clockwise seen from outside.
      b.quad(at(j, k), at(j + 1, k), at(j + 1, k + 1), at(j, k + 1));
    }
  }
  return b.take();
}

}  // namespace softlight
