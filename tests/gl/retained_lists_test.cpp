// Display lists replay glBegin ... glEnd blocks of vertex attributes as retained
// geometry: the pictures and the current values they leave must be those of issuing
// the same commands immediately, whatever the state at replay.
#include <cmath>
#include <cstdint>
#include <functional>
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

}  // namespace
}  // namespace softlight::test
