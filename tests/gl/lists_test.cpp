// Display lists (GL 2.1 section 5.4): names, compile modes, replay, nesting and its
// limit, deletion, glCallLists with the list base and every name type.
#include <cstdint>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

std::vector<float> clear_color() {
  std::vector<float> v(4);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, v.data());
  return v;
}

TEST(GlLists, GenIsAndDelete) {
  GlContext gl;
  const GLuint first = glGenLists(3);
  ASSERT_NE(first, 0u);
  // Generated names are empty lists already.
  for (GLuint k = 0; k < 3; ++k) EXPECT_TRUE(glIsList(first + k));
  EXPECT_FALSE(glIsList(first + 3));
  EXPECT_EQ(glGenLists(0), 0u);
  const GLuint next = glGenLists(2);
  EXPECT_GE(next, first + 3);
  glDeleteLists(first, 2);
  EXPECT_FALSE(glIsList(first));
  EXPECT_FALSE(glIsList(first + 1));
  EXPECT_TRUE(glIsList(first + 2));
  // Freed names are reused.
  EXPECT_EQ(glGenLists(2), first);
  glDeleteLists(1, 0x7FFFFFFF);  // a huge range is fine
  EXPECT_FALSE(glIsList(first + 2));
  EXPECT_FALSE(glIsList(next));
  glCallList(12345);  // an unknown list does nothing
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlLists, CompileRecordsWithoutExecuting) {
  GlContext gl;
  glNewList(5, GL_COMPILE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLint v = 0;
  glGetIntegerv(GL_LIST_INDEX, &v);
  EXPECT_EQ(v, 5);
  glGetIntegerv(GL_LIST_MODE, &v);
  EXPECT_EQ(v, GL_COMPILE);
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glEnable(GL_LIGHTING);
  glNewList(6, GL_COMPILE);  // nested glNewList
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glEndList();
  EXPECT_EQ(clear_color(), (std::vector<float>{0, 0, 0, 0}));
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
  EXPECT_TRUE(glIsList(5));
  glCallList(5);
  EXPECT_EQ(clear_color(), (std::vector<float>{0.25f, 0.5f, 0.75f, 1}));
  EXPECT_TRUE(glIsEnabled(GL_LIGHTING));
}

TEST(GlLists, CompileAndExecuteDoesBoth) {
  GlContext gl;
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glShadeModel(GL_FLAT);
  glTranslatef(1, 0, 0);
  glEndList();
  GLint v = 0;
  glGetIntegerv(GL_SHADE_MODEL, &v);
  EXPECT_EQ(v, GL_FLAT);
  glShadeModel(GL_SMOOTH);
  glCallList(1);
  glGetIntegerv(GL_SHADE_MODEL, &v);
  EXPECT_EQ(v, GL_FLAT);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 2.0f);  // translated once when compiled, once when called
}

TEST(GlLists, ErrorsHappenWhenTheListRuns) {
  GlContext gl;
  glNewList(1, GL_COMPILE);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100);
  glEndList();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCallList(1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  // Commands that are not allowed between glBegin and glEnd fail there, from lists too.
  glNewList(2, GL_COMPILE);
  glEnable(GL_LIGHTING);
  glEndList();
  glBegin(GL_POINTS);
  glCallList(2);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
}

TEST(GlLists, NestingAndItsLimit) {
  GlContext gl;
  // List 1 calls itself: execution stops at GL_MAX_LIST_NESTING (64) levels.
  glNewList(1, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(1);
  glEndList();
  glCallList(1);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 64.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  // A list calls another one; redefining the callee changes what the caller does.
  glLoadIdentity();
  glNewList(2, GL_COMPILE);
  glScalef(2, 2, 2);
  glEndList();
  glNewList(3, GL_COMPILE);
  glCallList(2);
  glCallList(2);
  glEndList();
  glCallList(3);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 4.0f);
  glNewList(2, GL_COMPILE);
  glScalef(3, 3, 3);
  glEndList();
  glLoadIdentity();
  glCallList(3);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 9.0f);
  glDeleteLists(2, 1);
  glLoadIdentity();
  glCallList(3);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 1.0f);
}

float translation_x() {
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  return m[12];
}

// Lists first .. first + levels - 1 each call the next `calls` times; the list after
// them translates x by 1. Calls the first from the identity and returns how many times
// the last ran.
float call_tree(GLuint first, GLuint levels, int calls) {
  for (GLuint k = first; k < first + levels; ++k) {
    glNewList(k, GL_COMPILE);
    for (int call = 0; call < calls; ++call) glCallList(k + 1);
    glEndList();
  }
  glNewList(first + levels, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glEndList();
  glLoadIdentity();
  glCallList(first);
  return translation_x();
}

TEST(GlLists, NestingThatMultipliesStopsAtTheReplayCap) {
  GlContext gl;
  // List 1 translates and calls itself twice: 2^64 - 1 runs within the nesting limit,
  // which would never end. One call replays at most 4 GiB of lists, counting each run
  // as at least 4 KiB: this list is 32 bytes (the translation's four words, each call's
  // two), so 2^20 runs fit; the next is refused with GL_OUT_OF_MEMORY and no further
  // list runs.
  glNewList(1, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(1);
  glCallList(1);
  glEndList();
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCallList(1);
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_EQ(translation_x(), 1048576.0f);  // 2^20 runs
  // Each list glCallLists names starts afresh.
  glLoadIdentity();
  const GLubyte twice[] = {1, 1};
  glCallLists(2, GL_UNSIGNED_BYTE, twice);
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_EQ(translation_x(), 2097152.0f);  // 2 x 2^20 runs

  // Without a cycle: lists 10 to 72 each call the next twice, so list 73 would run
  // 2^63 times within the nesting limit. 2^20 runs fit; in a depth-first walk of a
  // binary tree about half the runs are leaves: list 73 runs between 2^19 - 31 and
  // 2^19 times.
  const float runs = call_tree(10, 63, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_GT(runs, 524288.0f - 64);
  EXPECT_LE(runs, 524288.0f);

  // Nesting that stays within the cap runs in full: lists 80 to 88 call the next four
  // times, so list 89 runs 4^9 times (349,525 runs in all).
  EXPECT_EQ(call_tree(80, 9, 4), 262144.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlLists, AListMayCallListsMoreThanTheListMemoryInAll) {
  // A scene list instancing a model: list 2 (a 1 MiB texture image and a translation)
  // called 300 times by list 1 replays 300 MiB, more than the lists may hold (256 MiB),
  // and must run in full.
  GlContext gl;
  std::vector<GLubyte> pixels(512 * 512 * 4, 128);
  glNewList(2, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 512, 512, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  glTranslatef(1, 0, 0);
  glEndList();
  glNewList(1, GL_COMPILE);
  for (int i = 0; i < 300; ++i) glCallList(2);
  glEndList();
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glLoadIdentity();
  glCallList(1);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(translation_x(), 300.0f);
}

TEST(GlLists, CallListsAddsTheListBaseForEveryType) {
  GlContext gl;
  // List 10 + k translates x by 2^k.
  for (int k = 0; k < 4; ++k) {
    glNewList(10 + k, GL_COMPILE);
    glTranslatef(static_cast<float>(1 << k), 0, 0);
    glEndList();
  }
  glListBase(10);
  auto run = [](GLenum type, const void* names, GLsizei n) {
    glLoadIdentity();
    glCallLists(n, type, names);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    return m[12];
  };
  const GLubyte ub[] = {0, 2};
  const GLbyte b[] = {1, 3};
  const GLushort us[] = {0, 1, 2};
  const GLshort s[] = {3};
  const GLuint ui[] = {0, 3};
  const GLint i[] = {1, 2};
  const GLfloat f[] = {2.0f, 3.0f};
  const GLubyte two[] = {0, 1, 0, 3};      // names 1 and 3
  const GLubyte three[] = {0, 0, 2};       // name 2
  const GLubyte four[] = {0, 0, 0, 3};     // name 3
  EXPECT_EQ(run(GL_UNSIGNED_BYTE, ub, 2), 5.0f);
  EXPECT_EQ(run(GL_BYTE, b, 2), 10.0f);
  EXPECT_EQ(run(GL_UNSIGNED_SHORT, us, 3), 7.0f);
  EXPECT_EQ(run(GL_SHORT, s, 1), 8.0f);
  EXPECT_EQ(run(GL_UNSIGNED_INT, ui, 2), 9.0f);
  EXPECT_EQ(run(GL_INT, i, 2), 6.0f);
  EXPECT_EQ(run(GL_FLOAT, f, 2), 12.0f);
  EXPECT_EQ(run(GL_2_BYTES, two, 2), 10.0f);
  EXPECT_EQ(run(GL_3_BYTES, three, 1), 4.0f);
  EXPECT_EQ(run(GL_4_BYTES, four, 1), 8.0f);
  GLint base = 0;
  glGetIntegerv(GL_LIST_BASE, &base);
  EXPECT_EQ(base, 10);
  // Compiled glCallLists store the names; the base in force when the list runs applies.
  glNewList(20, GL_COMPILE);
  glCallLists(1, GL_UNSIGNED_BYTE, ub);
  glEndList();
  glListBase(11);
  glLoadIdentity();
  glCallList(20);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 2.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlLists, GeometryAndArraysReplay) {
  GlContext gl(16, 16);
  gl.pixel_projection();
  glClearColor(0, 0, 0, 1);
  // Immediate-mode geometry in a list.
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glBegin(GL_QUADS);
  glVertex2f(0, 0);
  glVertex2f(8, 0);
  glVertex2f(8, 16);
  glVertex2f(0, 16);
  glEnd();
  glEndList();
  // glDrawArrays in a list records the vertices it reads at compile time.
  GLfloat verts[] = {8, 0, 16, 0, 16, 16, 8, 16};
  GLubyte colors[] = {0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glNewList(2, GL_COMPILE);
  glDrawArrays(GL_QUADS, 0, 4);
  glEndList();
  verts[0] = verts[2] = verts[4] = verts[6] = -100;  // changing the arrays later has no effect
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(gl.rgba(4, 8), (std::array<int, 4>{0, 0, 0, 255}));  // nothing drawn while compiling
  glCallList(1);
  glCallList(2);
  EXPECT_EQ(gl.rgba(4, 8), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(12, 8), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlLists, ListsAreSharedWithTheShareContext) {
  GlContext a;
  glNewList(7, GL_COMPILE);
  glShadeModel(GL_FLAT);
  glEndList();
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, a.ctx);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<std::uint8_t> buf(4 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(b, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_TRUE(glIsList(7));
  glCallList(7);
  GLint v = 0;
  glGetIntegerv(GL_SHADE_MODEL, &v);
  EXPECT_EQ(v, GL_FLAT);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(glIsList(7));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(b);
  OSMesaDestroyContext(c);
}

}  // namespace
}  // namespace softlight::test

namespace softlight::test {
namespace {

// A white triangle over the lower-left half of the buffer, given in three calls, with
// `between` run after its second vertex.
template <class Between>
std::vector<std::uint8_t> triangle_with(Between between) {
  GlContext g(16, 16);
  g.pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(16, 0);
  between(g);
  glVertex2f(0, 16);
  glEnd();
  glFinish();
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  return g.buffer;
}

// OSMesa calls are not GL commands: a program may make them between glBegin and glEnd,
// and the ones that flush (reading the buffer, making the context current again) keep
// the open primitive's vertices.
TEST(GlBeginEnd, FlushingOsmesaCallsKeepTheOpenPrimitive) {
  const auto plain = triangle_with([](GlContext&) {});
  ASSERT_EQ(plain[0], 255);  // the triangle is there at all
  const auto read = triangle_with([](GlContext&) {
    GLint w, h, format;
    void* buffer;
    OSMesaGetColorBuffer(OSMesaGetCurrentContext(), &w, &h, &format, &buffer);
  });
  EXPECT_EQ(read, plain);
  const auto rebound = triangle_with([](GlContext& g) { g.make_current(); });
  EXPECT_EQ(rebound, plain);
}

// glDrawArrays is not allowed between glBegin and glEnd (section 2.6.3); compiled into
// a list, it is still an error when the list runs there, and leaves the open primitive
// as it was.
TEST(GlBeginEnd, CompiledDrawArraysInsideBeginEndIsAnError) {
  const auto plain = triangle_with([](GlContext&) {});
  GlContext g(16, 16);
  g.pixel_projection();
  static const GLfloat kPoints[] = {4, 4, 8, 4, 4, 8};
  const GLuint list = glGenLists(1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, kPoints);
  glNewList(list, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEndList();
  glDisableClientState(GL_VERTEX_ARRAY);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(16, 0);
  glCallList(list);
  glVertex2f(0, 16);
  glEnd();
  EXPECT_EQ(glGetError(), GL_INVALID_OPERATION);
  glFinish();
  EXPECT_EQ(glGetError(), GL_NO_ERROR);
  EXPECT_EQ(g.buffer, plain);
}

}  // namespace
}  // namespace softlight::test
