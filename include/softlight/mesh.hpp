// Indexed triangle meshes, normal generation and procedural shapes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "softlight/math.hpp"

namespace softlight {

// An indexed triangle mesh. `indices` holds three vertex indices per triangle, wound
// counter-clockwise when seen from the front. `normals`, `texcoords` and `colors` are
// either empty or hold one entry per position.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> texcoords;
  std::vector<Vec4> colors;
  std::vector<std::uint32_t> indices;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
  // Throws InputError when attribute sizes disagree or an index is out of range.
  void validate() const;
};

enum class NormalWeighting {
  kArea,   // each face contributes its unnormalized cross product (weight = 2 * area)
  kAngle,  // each face contributes its unit normal times the corner angle at the vertex
};

// Replaces the normals with smooth per-vertex normals: the weighted average of the
// normals of the faces that share each vertex (by index, so vertices duplicated at a
// seam keep separate normals), normalized. Degenerate faces contribute nothing; a
// vertex whose sum cancels takes the normal of its first non-degenerate face, and a
// vertex with none gets (0, 0, 1).
void generate_smooth_normals(Mesh& mesh, NormalWeighting weighting = NormalWeighting::kArea);
// Makes the mesh flat-shaded: every triangle gets its own three vertices, each with
// the face normal normalize((p1 - p0) x (p2 - p0)). Texcoords and colours are kept.
void generate_flat_normals(Mesh& mesh);

// Per-vertex tangents for normal and bump maps: xyz the direction of increasing u on
// the surface, made orthogonal to the vertex normal and normalized; w = +1 or -1 the
// handedness, so that bitangent = w * cross(normal, tangent) points along increasing v.
// Face tangents come from the positions and texture coordinates of each triangle
// (the solution of dp = T du + B dv over its edges), summed per vertex by index. A
// vertex without a usable tangent (no texture coordinates, or degenerate uv) gets any
// unit vector orthogonal to its normal, w = +1. Needs normals; texcoords may be empty
// (then every vertex gets such a fallback).
std::vector<Vec4> generate_tangents(const Mesh& mesh);

// Procedural shapes, centred on the origin, with smooth normals (flat for the cube's
// faces and the caps) and texture coordinates in [0, 1] with v = 0 at the bottom (the
// OpenGL convention): u grows counter-clockwise around +y, v grows with y. Invalid
// arguments (too few segments, non-positive or non-finite sizes, more than 2^26
// vertices) throw InputError.
Mesh make_uv_sphere(float radius, int segments, int rings);
// A plane in y = 0 facing +y, size_x by size_z, split into div_x by div_z quads.
Mesh make_plane(float size_x, float size_z, int div_x, int div_z);
Mesh make_cube(float size);
// Cylinder and cone along y, from y = -height/2 to +height/2, with caps.
Mesh make_cylinder(float radius, float height, int segments);
Mesh make_cone(float radius, float height, int segments);
// Torus in the xz plane: major radius to the tube's centre, minor radius of the tube
// (a minor radius >= the major one gives a self-intersecting spindle torus).
Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments);

}  // namespace softlight
