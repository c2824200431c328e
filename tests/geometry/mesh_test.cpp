#include "softlight/mesh.hpp"

#include <gtest/gtest.h>

#include "mesh_checks.hpp"

namespace softlight {
namespace {

using test::expect_input_error;

// Two triangles over four vertices, with every attribute present.
Mesh quad_mesh() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(MeshValidate, AcceptsCompleteMesh) { EXPECT_NO_THROW(quad_mesh().validate()); }

TEST(MeshValidate, AcceptsEmptyAttributesAndEmptyMesh) {
  Mesh m = quad_mesh();
  m.normals.clear();
  m.texcoords.clear();
  m.colors.clear();
  EXPECT_NO_THROW(m.validate());
  EXPECT_NO_THROW(Mesh{}.validate());
}

TEST(MeshValidate, AcceptsNonFinitePositions) {
  Mesh m = quad_mesh();
  m.positions[2] = {NAN, INFINITY, 0};
  EXPECT_NO_THROW(m.validate());
}

TEST(MeshValidate, CountsAgree) {
  const Mesh m = quad_mesh();
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.triangle_count(), 2u);
}

TEST(MeshValidate, RejectsNormalCountMismatch) {
  Mesh m = quad_mesh();
  m.normals.push_back({0, 0, 1});
  expect_input_error([&] { m.validate(); }, {"mesh has 5 normals for 4 positions"});
}

TEST(MeshValidate, RejectsTexcoordCountMismatch) {
  Mesh m = quad_mesh();
  m.texcoords.pop_back();
  expect_input_error([&] { m.validate(); }, {"mesh has 3 texcoords for 4 positions"});
}

TEST(MeshValidate, RejectsColorCountMismatch) {
  Mesh m = quad_mesh();
  m.colors.resize(1);
  expect_input_error([&] { m.validate(); }, {"mesh has 1 colors for 4 positions"});
}

TEST(MeshValidate, RejectsIndexCountNotMultipleOfThree) {
  Mesh m = quad_mesh();
  m.indices.push_back(0);
  expect_input_error([&] { m.validate(); }, {"index count 7 is not a multiple of 3"});
}

TEST(MeshValidate, RejectsOutOfRangeIndex) {
  Mesh m = quad_mesh();
  m.indices[4] = 4;  // one past the last vertex, in triangle 1
  expect_input_error([&] { m.validate(); },
                     {"triangle 1 uses vertex 4 but the mesh has 4 vertices"});
}

TEST(MeshValidate, RejectsIndicesIntoEmptyMesh) {
  Mesh m;
  m.indices = {0, 0, 0};
  expect_input_error([&] { m.validate(); },
                     {"triangle 0 uses vertex 0 but the mesh has 0 vertices"});
}

TEST(MeshValidate, RejectsHugeIndex) {
  Mesh m = quad_mesh();
  m.indices[0] = 0xFFFFFFFFu;
  expect_input_error([&] { m.validate(); }, {"vertex 4294967295"});
}

}  // namespace
}  // namespace softlight
