// Display lists replay glBegin ... glEnd blocks of vertex attributes as retained
// geometry: the pictures and the current values they leave must be those of issuing
// the same commands immediately, whatever the state at replay.
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

constexpr int kSide = 64;

// A small lit sphere as vertex arrays, indexed as triangles.
struct Sphere {
  std::vector<float> positions, normals, colors;
  std::vector<GLuint> indices;
  Sphere(int segments, int rings) {
    for (int r = 0; r <= rings; ++r) {
      const float phi = 3.14159265f * r / rings;
      for (int s = 0; s <= segments; ++s) {
        const float theta = 2 * 3.14159265f * s / segments;
        const float x = std::sin(phi) * std::cos(theta), y = std::cos(phi), z = std::sin(phi) * std::sin(theta);
        positions.insert(positions.end(), {0.6f * x, 0.6f * y, 0.6f * z});
        normals.insert(normals.end(), {x, y, z});
        colors.insert(colors.end(), {0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z, 1.0f});
      }
    }
    for (int r = 0; r < rings; ++r)
      for (int s = 0; s < segments; ++s) {
        const GLuint a = r * (segments + 1) + s, b = a + segments + 1;
        indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
  }
};

void setup_view() {
  glViewport(0, 0, kSide, kSide);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat light[4] = {1, 2, 3, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  const GLfloat spec[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
}

void set_diffuse(float r, float g, float b) {
  const GLfloat d[4] = {r, g, b, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
}

// The geometry blocks the tests draw, each issued immediately when called.
void sphere_elements(const Sphere& s, bool with_colors) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  if (with_colors) glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s.positions.data());
  glNormalPointer(GL_FLOAT, 0, s.normals.data());
  glColorPointer(4, GL_FLOAT, 0, s.colors.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(s.indices.size()), GL_UNSIGNED_INT, s.indices.data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

// Quads, a strip and a fan with a normal and colour per vertex, ending with values
// set after the last vertex.
void quads_and_strips() {
  glBegin(GL_QUADS);
  glNormal3f(0, 0, 1);
  glColor3f(1, 0, 0);
  glVertex3f(-0.5f, -0.5f, 0);
  glColor3f(0, 1, 0);
  glVertex3f(0.0f, -0.5f, 0);
  glNormal3f(0.3f, 0, 0.95f);
  glColor3f(0, 0, 1);
  glVertex3f(0.0f, 0.0f, 0);
  glColor3f(1, 1, 0);
  glVertex3f(-0.5f, 0.0f, 0);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  glNormal3f(0, 0.2f, 0.98f);
  glColor3f(0.2f, 0.9f, 0.4f);
  for (int i = 0; i < 6; ++i) {
    glColor3f(0.1f * i, 0.9f - 0.1f * i, 0.5f);
    glVertex3f(0.05f + 0.08f * i, (i & 1) ? 0.4f : 0.1f, -0.1f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0, 0, 1);
  glColor3f(0.9f, 0.3f, 0.6f);
  glVertex3f(0.3f, -0.3f, 0);
  for (int i = 0; i <= 5; ++i) {
    glNormal3f(0.1f * i, 0, 1);
    glVertex3f(0.3f + 0.25f * std::cos(0.5f * i), -0.3f + 0.25f * std::sin(0.5f * i), 0);
  }
  glNormal3f(0.5f, 0.5f, 0.7f);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glEnd();
}

// Lines and points, unlit, with colours only: their normal is the current one.
void lines_and_points() {
  glBegin(GL_LINE_LOOP);
  glColor3f(1, 1, 1);
  glVertex3f(-0.6f, 0.5f, 0);
  glVertex3f(-0.2f, 0.6f, 0);
  glColor3f(0, 1, 1);
  glVertex3f(-0.4f, 0.3f, 0);
  glEnd();
  glBegin(GL_POINTS);
  glColor3f(1, 0, 1);
  glVertex3f(0.5f, 0.5f, 0);
  glVertex3f(0.55f, 0.45f, 0);
  glEnd();
}

// Renders `frame` once with its blocks issued immediately and once through display
// lists holding them, and expects the same picture.
void expect_same_pictures(const std::function<void(const std::function<void(int)>&)>& frame,
                          const std::vector<std::function<void()>>& blocks) {
  std::vector<std::uint8_t> pictures[2];
  for (int pass = 0; pass < 2; ++pass) {
    GlContext gl(kSide, kSide);
    setup_view();
    const GLuint base = glGenLists(static_cast<GLsizei>(blocks.size()));
    if (pass == 1) {
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        glNewList(base + static_cast<GLuint>(i), GL_COMPILE);
        blocks[i]();
        glEndList();
      }
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    frame([&](int i) {
      if (pass == 0) {
        blocks[static_cast<std::size_t>(i)]();
      } else {
        glCallList(base + static_cast<GLuint>(i));
      }
    });
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    pictures[pass] = gl.buffer;
  }
  ASSERT_EQ(pictures[0].size(), pictures[1].size());
  std::size_t differing = 0, lit = 0;
  for (std::size_t i = 0; i < pictures[0].size(); ++i) {
    differing += pictures[0][i] != pictures[1][i];
    lit += i % 4 != 3 && pictures[0][i] > 40;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(lit, 0u);  // the scene drew something
}

TEST(GlRetainedLists, SpheresUnderMatricesMaterialsAndShadingModels) {
  const Sphere sphere(16, 8);
  for (GLenum shading : {GLenum(GL_SMOOTH), GLenum(GL_FLAT), GLenum(GL_PHONG_WIN)}) {
    SCOPED_TRACE(shading);
    expect_same_pictures(
        [&](const std::function<void(int)>& draw) {
          glShadeModel(shading);
          glTranslatef(0, 0, -3);
          for (int k = 0; k < 4; ++k) {
            glPushMatrix();
            glTranslatef(-0.6f + 0.4f * k, 0.3f * (k & 1), -0.5f * k);
            glRotatef(30.0f * k, 0.3f, 1, 0);
            glScalef(0.5f + 0.2f * k, 0.6f, 0.6f);
            set_diffuse(0.2f * k, 0.8f - 0.15f * k, 0.5f);
            draw(0);
            glPopMatrix();
          }
        },
        {[&] { sphere_elements(sphere, false); }});
  }
}

TEST(GlRetainedLists, ColorMaterialAndPerVertexColours) {
  const Sphere sphere(12, 6);
  for (GLenum shading : {GLenum(GL_SMOOTH), GLenum(GL_FLAT)}) {
    SCOPED_TRACE(shading);
    expect_same_pictures(
        [&](const std::function<void(int)>& draw) {
          glShadeModel(shading);
          glTranslatef(0, 0, -2);
          glEnable(GL_COLOR_MATERIAL);
          glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
          glPushMatrix();
          glTranslatef(-0.4f, 0, -1);
          draw(0);  // the sphere's colours feed the material
          glPopMatrix();
          draw(1);  // ends with a colour after its last vertex
          glColor3f(0.3f, 0.9f, 0.2f);
          glPushMatrix();
          glTranslatef(0.4f, 0.2f, -1);
          glScalef(0.5f, 0.5f, 0.5f);
          draw(2);  // no colours: the current colour and the material it made
          glPopMatrix();
          glDisable(GL_COLOR_MATERIAL);
          glDisable(GL_LIGHTING);
          glNormal3f(0, 1, 0);
          draw(3);
        },
        {[&] { sphere_elements(sphere, true); }, [] { quads_and_strips(); },
         [&] { sphere_elements(sphere, false); }, [] { lines_and_points(); }});
  }
}

TEST(GlRetainedLists, StateAtReplayDecides) {
  expect_same_pictures(
      [&](const std::function<void(int)>& draw) {
        glTranslatef(0, 0, -1.5f);
        draw(0);
        // Outlined polygons and culling of both faces are decided per polygon at replay.
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glTranslatef(0.1f, 0.1f, -0.2f);
        draw(0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT_AND_BACK);
        glTranslatef(-0.3f, 0, 0);
        draw(0);
        glCullFace(GL_BACK);
        glTranslatef(0, -0.3f, 0);
        draw(0);
        glDisable(GL_CULL_FACE);
        // A list replayed inside glBegin/glEnd adds its vertices to the open primitive.
        glBegin(GL_TRIANGLES);
        glVertex3f(0.5f, 0.5f, 0);
        draw(1);
        glEnd();
        glGetError();  // the list's own glBegin and glEnd fail there
      },
      {[] { quads_and_strips(); },
       [] {
         glBegin(GL_LINES);
         glVertex3f(0.6f, 0.6f, 0);
         glVertex3f(0.6f, 0.2f, 0);
         glEnd();
       }});
}

TEST(GlRetainedLists, VerticesBeforeTheFirstAttributeTakeTheCurrentValue) {
  expect_same_pictures(
      [&](const std::function<void(int)>& draw) {
        glTranslatef(0, 0, -1.5f);
        glDisable(GL_LIGHTING);
        glShadeModel(GL_SMOOTH);
        glColor3f(0.9f, 0.1f, 0.1f);
        draw(0);
        glColor3f(0.1f, 0.1f, 0.9f);
        glTranslatef(0.2f, 0.2f, 0);
        draw(0);
      },
      {[] {
        glBegin(GL_TRIANGLES);
        glVertex3f(-0.5f, -0.5f, 0);  // the current colour at replay
        glColor3f(0, 1, 0);
        glVertex3f(0.3f, -0.5f, 0);
        glVertex3f(-0.1f, 0.3f, 0);
        glEnd();
      }});
}

TEST(GlRetainedLists, CurrentValuesAfterReplayAreTheLastOnes) {
  GlContext gl(kSide, kSide);
  setup_view();
  glNewList(1, GL_COMPILE);
  quads_and_strips();
  glEndList();
  glNewList(2, GL_COMPILE);
  lines_and_points();
  glEndList();
  GLfloat expect_normal[3], expect_color[4], normal[3], color[4];
  quads_and_strips();
  glGetFloatv(GL_CURRENT_NORMAL, expect_normal);
  glGetFloatv(GL_CURRENT_COLOR, expect_color);
  glNormal3f(0, 0, 1);
  glColor3f(0, 0, 0);
  glCallList(1);
  glGetFloatv(GL_CURRENT_NORMAL, normal);
  glGetFloatv(GL_CURRENT_COLOR, color);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(normal[i], expect_normal[i]);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(color[i], expect_color[i]);
  EXPECT_FLOAT_EQ(normal[0], 0.5f);
  EXPECT_FLOAT_EQ(color[2], 0.75f);
  // A block without normals leaves the current normal alone.
  glNormal3f(0.25f, 0.5f, 1);
  glCallList(2);
  glGetFloatv(GL_CURRENT_NORMAL, normal);
  glGetFloatv(GL_CURRENT_COLOR, color);
  EXPECT_EQ(normal[0], 0.25f);
  EXPECT_EQ(normal[1], 0.5f);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[1], 0.0f);
  EXPECT_EQ(color[2], 1.0f);
  // Colour material follows the last colour of the list.
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glCallList(1);
  GLfloat diffuse[4];
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(diffuse[i], expect_color[i]);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A 5 x 4 grid of vertices with a normal, colour and (s, t, r, q) texture coordinate
// each, as arrays, drawn in `mode` by glDrawElements over `count` of its indices (a
// zig-zag through the grid) or by glDrawArrays.
struct ArrayGrid {
  std::vector<float> positions, normals, colors, texcoords;
  std::vector<GLuint> indices;
  ArrayGrid() {
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 5; ++x) {
        positions.insert(positions.end(), {-0.5f + 0.25f * x, -0.45f + 0.3f * y + 0.02f * x, -0.05f * y});
        normals.insert(normals.end(), {0.1f * x - 0.2f, 0.1f * y - 0.15f, 1.0f});
        colors.insert(colors.end(), {0.2f * x, 0.3f * y, 1.0f - 0.1f * x, 1.0f});
        texcoords.insert(texcoords.end(), {0.25f * x, 0.3f * y, 0.5f, 2.0f});
      }
    // Each row pair as a zig-zag (top, bottom, top, ...), so every mode draws something.
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 5; ++x) indices.insert(indices.end(), {GLuint(y * 5 + x), GLuint((y + 1) * 5 + x)});
  }
};

// Compiled into a list, glDrawArrays and glDrawElements record what glBegin, one
// glArrayElement per element and glEnd would (GL 2.1 section 5.4): issued immediately,
// outside a list, the block is those commands, the reference the list must match
// (an immediate glDrawElements leaves the current values indeterminate instead).
void array_block(const ArrayGrid& g, GLenum mode, GLsizei count, bool draw_arrays) {
  GLint compiling = 0;
  glGetIntegerv(GL_LIST_INDEX, &compiling);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, g.positions.data());
  glNormalPointer(GL_FLOAT, 0, g.normals.data());
  glColorPointer(4, GL_FLOAT, 0, g.colors.data());
  glTexCoordPointer(4, GL_FLOAT, 0, g.texcoords.data());
  if (!compiling) {
    glBegin(mode);
    for (GLsizei k = 0; k < count; ++k) glArrayElement(draw_arrays ? k : static_cast<GLint>(g.indices[k]));
    glEnd();
  } else if (draw_arrays) {
    glDrawArrays(mode, 0, count);
  } else {
    glDrawElements(mode, count, GL_UNSIGNED_INT, g.indices.data());
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

// glDrawElements and glDrawArrays compiled into a list become retained geometry
// without commands of their own; replayed under any state, and through the commands
// their elements stand for when the state needs those (outlines), they draw what the
// arrays drew. (Inside glBegin/glEnd the arrays themselves draw nothing, an error, while
// the list's elements join the open primitive: StateAtReplayDecides covers that.)
TEST(GlRetainedLists, VertexArraysInEveryModeUnderAnyStateAtReplay) {
  static const ArrayGrid grid;
  for (GLenum mode : {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                      GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON})
    for (GLsizei count : {GLsizei(28), GLsizei(30)}) {  // 30: whole triangles, lines and quads; 28 leaves some over
      SCOPED_TRACE("mode " + std::to_string(mode) + ", " + std::to_string(count) + " elements");
      expect_same_pictures(
          [&](const std::function<void(int)>& draw) {
            glTranslatef(0, 0, -1.5f);
            glPointSize(3);
            draw(0);
            glShadeModel(GL_FLAT);
            glTranslatef(0.05f, 0.1f, -0.1f);
            draw(1);
            glShadeModel(GL_SMOOTH);
            glEnable(GL_COLOR_MATERIAL);
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            glTranslatef(-0.1f, -0.05f, -0.1f);
            draw(0);
            // Outlines go through the elements' commands: colours, normals and all.
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glTranslatef(0.1f, -0.1f, -0.2f);
            draw(0);
            glDisable(GL_COLOR_MATERIAL);
            glTranslatef(0.05f, 0.05f, 0);
            draw(1);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT_AND_BACK);
            draw(1);
            glDisable(GL_CULL_FACE);
          },
          {[count, mode] { array_block(grid, mode, count, false); },
           [count, mode] { array_block(grid, mode, count, true); }});
    }
}

TEST(GlRetainedLists, VertexArraysLeaveTheLastElementsValuesCurrent) {
  static const ArrayGrid grid;
  GlContext gl(kSide, kSide);
  setup_view();
  glNewList(1, GL_COMPILE);
  array_block(grid, GL_TRIANGLE_STRIP, 30, false);
  glEndList();
  GLfloat expect[3][4], got[3][4];
  array_block(grid, GL_TRIANGLE_STRIP, 30, false);
  glGetFloatv(GL_CURRENT_NORMAL, expect[0]);
  glGetFloatv(GL_CURRENT_COLOR, expect[1]);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, expect[2]);
  glNormal3f(0, 0, 1);
  glColor3f(0, 0, 0);
  glTexCoord4f(0, 0, 0, 1);
  glCallList(1);
  glGetFloatv(GL_CURRENT_NORMAL, got[0]);
  glGetFloatv(GL_CURRENT_COLOR, got[1]);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, got[2]);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(got[0][i], expect[0][i]) << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got[1][i], expect[1][i]) << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got[2][i], expect[2][i]) << i;
  EXPECT_EQ(got[2][3], 2.0f);  // q of the last element, which vertices do not keep
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A mesh whose elements, recorded one by one as commands (normal, colour, vertex),
// would overflow list memory fits as retained geometry: each vertex is kept once.
TEST(GlRetainedLists, AMeshBiggerThanListMemoryAsCommandsCompilesAsGeometry) {
  constexpr int kGrid = 1000;  // 10^6 vertices, 6 x 999^2 = 6 M elements
  std::vector<float> positions, normals, colors;
  positions.reserve(3 * kGrid * kGrid);
  for (int y = 0; y < kGrid; ++y)
    for (int x = 0; x < kGrid; ++x) {
      positions.insert(positions.end(), {-0.5f + float(x) / kGrid, -0.5f + float(y) / kGrid, 0.0f});
      normals.insert(normals.end(), {0, 0, 1});
      colors.insert(colors.end(), {float(x) / kGrid, float(y) / kGrid, 0.5f, 1.0f});
    }
  std::vector<GLuint> indices;
  indices.reserve(6u * (kGrid - 1) * (kGrid - 1));
  for (int y = 0; y + 1 < kGrid; ++y)
    for (int x = 0; x + 1 < kGrid; ++x) {
      const GLuint a = GLuint(y * kGrid + x), b = a + 1, c = a + kGrid, d = c + 1;
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  // As commands: 6 M elements x 14 words (normal 4, colour 5, vertex 5) = 336 MB.
  static_assert(6ull * 999 * 999 * 14 * 4 > (256ull << 20));
  GlContext gl(kSide, kSide);
  setup_view();
  glDisable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  glColorPointer(4, GL_FLOAT, 0, colors.data());
  glNewList(1, GL_COMPILE);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, indices.data());
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  positions = {};  // the list holds its own copy
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTranslatef(0, 0, -1.5f);
  glCallList(1);
  // The sheet's colour at the centre of the view: (0.5, 0.5, 0.5) from the colours.
  const std::array<int, 4> centre = gl.rgba(kSide / 2, kSide / 2);
  EXPECT_NEAR(centre[0], 128, 2);
  EXPECT_NEAR(centre[1], 128, 2);
  EXPECT_NEAR(centre[2], 128, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softlight::test
