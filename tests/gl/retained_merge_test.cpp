// Retained display-list blocks merge vertices whose attributes are equal bit for bit,
// so a glDrawElements compiled into a list keeps its shared vertices shared: the
// indices must select exactly the attributes that were recorded, in the same order.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gl/commands.hpp"

namespace softlight::gl {
namespace {

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

// A 3x3 grid of vertices (2x2 cells), recorded as GL_TRIANGLES the way a compiled
// glDrawElements records it: one vertex per element, shared corners repeated.
RetainedBlock grid_block(bool with_colors) {
  RetainedBlock b;
  b.mode = GL_TRIANGLES;
  b.sets_normal = true;
  b.sets_color = with_colors;
  auto vertex = [&](int x, int y) {
    b.positions.push_back({float(x), float(y), 0, 1});
    b.normals.push_back({0, 0, 1});
    if (with_colors) b.colors.push_back({x * 0.5f, y * 0.5f, 0, 1});
  };
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) {
      vertex(x, y), vertex(x + 1, y), vertex(x + 1, y + 1);
      vertex(x, y), vertex(x + 1, y + 1), vertex(x, y + 1);
    }
  return b;
}

TEST(GlRetainedMerge, SharedVerticesOfTrianglesAreStoredOnce) {
  for (bool colors : {false, true}) {
    const RetainedBlock recorded = grid_block(colors);
    RetainedBlock b = recorded;
    assemble_retained(b);
    EXPECT_EQ(b.positions.size(), 9u);
    EXPECT_EQ(b.normals.size(), 9u);
    EXPECT_EQ(b.colors.size(), colors ? 9u : 0u);
    ASSERT_EQ(b.indices.size(), recorded.positions.size());
    for (std::size_t k = 0; k < b.indices.size(); ++k) {
      const std::uint32_t i = b.indices[k];
      ASSERT_LT(i, b.positions.size());
      EXPECT_TRUE(same_bits(&b.positions[i], &recorded.positions[k], sizeof(Vec4))) << k;
      EXPECT_TRUE(same_bits(&b.normals[i], &recorded.normals[k], sizeof(Vec3))) << k;
      if (colors) {
        EXPECT_TRUE(same_bits(&b.colors[i], &recorded.colors[k], sizeof(Vec4))) << k;
      }
    }
  }
}

TEST(GlRetainedMerge, VerticesDifferingInAnyAttributeOrBitStayApart) {
  RetainedBlock b;
  b.mode = GL_POINTS;
  b.sets_normal = b.sets_color = b.sets_texcoord = true;
  auto vertex = [&](Vec4 p, Vec3 n, Vec4 c, Vec2 t) {
    b.positions.push_back(p), b.normals.push_back(n), b.colors.push_back(c), b.texcoords.push_back(t);
  };
  const Vec4 p{1, 2, 3, 1};
  const Vec3 n{0, 0, 1};
  const Vec4 c{1, 1, 1, 1};
  const Vec2 t{0.25f, 0.5f};
  vertex(p, n, c, t);
  vertex(p, {0, 1, 0}, c, t);          // another normal
  vertex(p, n, {1, 0, 1, 1}, t);       // another colour
  vertex(p, n, c, {0.25f, 0.75f});     // another texture coordinate
  vertex({1, 2, 3, 2}, n, c, t);       // another w
  vertex({-0.0f, 2, 3, 1}, n, c, t);   // -0 and 0 differ in bits
  vertex({0.0f, 2, 3, 1}, n, c, t);
  vertex(p, n, c, t);                  // the first one again
  assemble_retained(b);
  EXPECT_EQ(b.positions.size(), 7u);
  EXPECT_EQ(b.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 0}));
}

TEST(GlRetainedMerge, QuadsKeepBothSplitsOverMergedVertices) {
  // Two quads sharing an edge, recorded with the shared corners repeated.
  RetainedBlock b;
  b.mode = GL_QUADS;
  for (float x : {0.0f, 1.0f}) {
    for (Vec4 v : {Vec4{x, 0, 0, 1}, Vec4{x + 1, 0, 0, 1}, Vec4{x + 1, 1, 0, 1}, Vec4{x, 1, 0, 1}}) b.positions.push_back(v);
  }
  assemble_retained(b);
  EXPECT_EQ(b.positions.size(), 6u);
  // Smooth: diagonal 0-2; flat: the provoking (last) vertex in both halves.
  EXPECT_EQ(b.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2}));
  ASSERT_EQ(b.flat_indices.size(), 12u);
  EXPECT_EQ(b.flat_indices[2], 3u);
  EXPECT_EQ(b.flat_indices[5], 3u);
  EXPECT_EQ(b.flat_indices[8], 2u);
  EXPECT_EQ(b.flat_indices[11], 2u);
}

}  // namespace
}  // namespace softlight::gl
