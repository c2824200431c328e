// glRect (GL 1.1 section 2.9), glInterleavedArrays (section 2.8, table 2.5), edge
// flags (sections 2.6.2 and 3.5.4) and the colour-index entry points an RGBA context
// accepts as Mesa does: values, queries, errors, display lists and what is drawn.
#include <cstdint>
#include <vector>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

const void* get_pointer(GLenum pname) {
  GLvoid* p = reinterpret_cast<GLvoid*>(std::uintptr_t(1));
  glGetPointerv(pname, &p);
  return p;
}

const std::array<int, 4> kBlack{0, 0, 0, 0};
const std::array<int, 4> kWhite{255, 255, 255, 255};

// ---- glRect

TEST(GlRect, FillsTheRectangleInEveryForm) {
  GlContext gl;
  gl.pixel_projection();
  glRecti(2, 2, 6, 6);
  const GLshort s1[2] = {10, 2}, s2[2] = {14, 6};
  glRectsv(s1, s2);
  glRectf(18.0f, 2.0f, 22.0f, 6.0f);
  const GLdouble d1[2] = {30, 6}, d2[2] = {26, 2};  // corners in either order
  glRectdv(d1, d2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  for (int x : {4, 12, 20, 28}) EXPECT_EQ(gl.rgba(x, 4), kWhite) << x;
  for (int x : {8, 16, 24}) EXPECT_EQ(gl.rgba(x, 4), kBlack) << x;
  EXPECT_EQ(gl.rgba(4, 8), kBlack);
}

TEST(GlRect, IsAPolygonOfFourVerticesInTheSpecOrder) {
  GlContext gl;
  gl.pixel_projection();
  // The vertices go (x1, y1), (x2, y1), (x2, y2), (x1, y2): with x2 < x1 the polygon is
  // clockwise, so culling back faces removes it.
  glEnable(GL_CULL_FACE);
  glRectf(10, 2, 2, 10);
  EXPECT_EQ(gl.rgba(6, 6), kBlack);
  glRectf(2, 2, 10, 10);
  EXPECT_EQ(gl.rgba(6, 6), kWhite);
  // The first vertex provokes a polygon's flat colour; all share the current colour,
  // and z is 0 (inside the near and far planes of glOrtho(..., -1, 1)).
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glColor3f(1, 0, 0);
  glRectd(20, 20, 28, 28);
  EXPECT_EQ(gl.rgba(24, 24), (std::array<int, 4>{255, 0, 0, 255}));
}

TEST(GlRect, ErrorBetweenBeginAndEndAndCompiledAsItsVertices) {
  GlContext gl;
  gl.pixel_projection();
  glBegin(GL_TRIANGLES);
  glRecti(0, 0, 8, 8);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(gl.rgba(4, 4), kBlack);
  glNewList(1, GL_COMPILE);
  glRecti(0, 0, 8, 8);
  glEndList();
  EXPECT_EQ(gl.rgba(4, 4), kBlack);
  glCallList(1);
  EXPECT_EQ(gl.rgba(4, 4), kWhite);
  // Compiled as its vertices: the rectangle in a list is drawn with the colour and
  // modelview current at replay.
  glColor3f(0, 1, 0);
  glTranslatef(10, 10, 0);
  glCallList(1);
  EXPECT_EQ(gl.rgba(14, 14), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// ---- glInterleavedArrays

// GL 1.1 table 2.5, as the expected array state: texture coordinate size (0: disabled),
// colour size and type, normal, vertex size, and the offsets and element size in bytes.
struct Row {
  GLenum format;
  int st, sc;
  GLenum tc;
  bool en;
  int sv, pc, pn, pv, s;
};
constexpr int kF = sizeof(GLfloat), kC = 4 * sizeof(GLubyte);  // table 2.5's f and c
const Row kTable25[] = {
    {GL_V2F, 0, 0, 0, false, 2, 0, 0, 0, 2 * kF},
    {GL_V3F, 0, 0, 0, false, 3, 0, 0, 0, 3 * kF},
    {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, kC, kC + 2 * kF},
    {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, kC, kC + 3 * kF},
    {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 3 * kF, 6 * kF},
    {GL_N3F_V3F, 0, 0, 0, true, 3, 0, 0, 3 * kF, 6 * kF},
    {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 4 * kF, 7 * kF, 10 * kF},
    {GL_T2F_V3F, 2, 0, 0, false, 3, 0, 0, 2 * kF, 5 * kF},
    {GL_T4F_V4F, 4, 0, 0, false, 4, 0, 0, 4 * kF, 8 * kF},
    {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * kF, 0, kC + 2 * kF, kC + 5 * kF},
    {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 2 * kF, 0, 5 * kF, 8 * kF},
    {GL_T2F_N3F_V3F, 2, 0, 0, true, 3, 0, 2 * kF, 5 * kF, 8 * kF},
    {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 2 * kF, 6 * kF, 9 * kF, 12 * kF},
    {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 4 * kF, 8 * kF, 11 * kF, 15 * kF},
};

void check_row(const Row& r, const unsigned char* base, GLsizei stride) {
  const GLsizei str = stride ? stride : r.s;
  EXPECT_FALSE(glIsEnabled(GL_EDGE_FLAG_ARRAY));
  EXPECT_FALSE(glIsEnabled(GL_INDEX_ARRAY));
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), r.st > 0);
  if (r.st > 0) {
    EXPECT_EQ(get_int(GL_TEXTURE_COORD_ARRAY_SIZE), r.st);
    EXPECT_EQ(get_int(GL_TEXTURE_COORD_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(get_int(GL_TEXTURE_COORD_ARRAY_STRIDE), str);
    EXPECT_EQ(get_pointer(GL_TEXTURE_COORD_ARRAY_POINTER), base);
  }
  EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), r.sc > 0);
  if (r.sc > 0) {
    EXPECT_EQ(get_int(GL_COLOR_ARRAY_SIZE), r.sc);
    EXPECT_EQ(get_int(GL_COLOR_ARRAY_TYPE), GLint(r.tc));
    EXPECT_EQ(get_int(GL_COLOR_ARRAY_STRIDE), str);
    EXPECT_EQ(get_pointer(GL_COLOR_ARRAY_POINTER), base + r.pc);
  }
  EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), r.en);
  if (r.en) {
    EXPECT_EQ(get_int(GL_NORMAL_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(get_int(GL_NORMAL_ARRAY_STRIDE), str);
    EXPECT_EQ(get_pointer(GL_NORMAL_ARRAY_POINTER), base + r.pn);
  }
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(get_int(GL_VERTEX_ARRAY_SIZE), r.sv);
  EXPECT_EQ(get_int(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(get_int(GL_VERTEX_ARRAY_STRIDE), str);
  EXPECT_EQ(get_pointer(GL_VERTEX_ARRAY_POINTER), base + r.pv);
}

TEST(GlInterleavedArrays, EveryFormatSetsTheArraysOfTable25) {
  GlContext gl;
  static unsigned char data[256];
  for (const Row& r : kTable25) {
    SCOPED_TRACE(r.format);
    for (GLsizei stride : {0, 64}) {
      // Every array enabled first, so the format's disables are seen too.
      for (GLenum a : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                       GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY})
        glEnableClientState(a);
      glInterleavedArrays(r.format, stride, data + 8);
      EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
      check_row(r, data + 8, stride);
    }
  }
}

TEST(GlInterleavedArrays, ErrorsChangeNothing) {
  GlContext gl;
  static unsigned char data[64];
  glInterleavedArrays(GL_C3F_V3F, 0, data);
  glInterleavedArrays(GL_RGBA, 0, data + 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glInterleavedArrays(GL_V2F, -4, data + 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  // Both wrong: the stride is checked first, as in Mesa.
  glInterleavedArrays(GL_RGBA, -1, data + 4);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  check_row(kTable25[4], data, 0);
  glBegin(GL_POINTS);
  glInterleavedArrays(GL_V2F, 0, data + 4);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  check_row(kTable25[4], data, 0);
}

TEST(GlInterleavedArrays, ClientStateIsNotCompiledIntoLists) {
  GlContext gl;
  static unsigned char data[64];
  glNewList(1, GL_COMPILE);
  glInterleavedArrays(GL_T2F_V3F, 0, data);
  glEndList();
  check_row(kTable25[7], data, 0);
  glInterleavedArrays(GL_V3F, 0, data + 4);
  glCallList(1);
  check_row(kTable25[1], data + 4, 0);
}

TEST(GlInterleavedArrays, DrawsWithUnsignedByteAndFloatColours) {
  GlContext gl;
  gl.pixel_projection();
  struct C4ubV2f {
    GLubyte c[4];
    GLfloat v[2];
  };
  const C4ubV2f quad[4] = {{{255, 0, 0, 255}, {2, 2}},
                           {{255, 0, 0, 255}, {14, 2}},
                           {{255, 0, 0, 255}, {14, 14}},
                           {{255, 0, 0, 255}, {2, 14}}};
  static_assert(sizeof(C4ubV2f) == 12);
  glInterleavedArrays(GL_C4UB_V2F, 0, quad);
  glDrawArrays(GL_QUADS, 0, 4);
  const GLfloat c3f_v3f[4][6] = {
      {0, 0, 1, 18, 18, 0}, {0, 0, 1, 30, 18, 0}, {0, 0, 1, 30, 30, 0}, {0, 0, 1, 18, 30, 0}};
  glInterleavedArrays(GL_C3F_V3F, 0, c3f_v3f);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_EQ(gl.rgba(8, 8), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(gl.rgba(24, 24), (std::array<int, 4>{0, 0, 255, 255}));
}

// ---- edge flags

TEST(GlEdgeFlags, DefaultsQueriesAndCommands) {
  GlContext gl;
  EXPECT_EQ(get_int(GL_EDGE_FLAG), GL_TRUE);
  EXPECT_FALSE(glIsEnabled(GL_EDGE_FLAG_ARRAY));
  EXPECT_EQ(get_int(GL_EDGE_FLAG_ARRAY_STRIDE), 0);
  EXPECT_EQ(get_pointer(GL_EDGE_FLAG_ARRAY_POINTER), nullptr);
  glEdgeFlag(GL_FALSE);
  EXPECT_EQ(get_int(GL_EDGE_FLAG), GL_FALSE);
  const GLboolean t = GL_TRUE;
  glBegin(GL_POINTS);  // allowed between glBegin and glEnd
  glEdgeFlagv(&t);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_int(GL_EDGE_FLAG), GL_TRUE);
  // Compiled into lists.
  glNewList(1, GL_COMPILE);
  glEdgeFlag(GL_FALSE);
  glEndList();
  EXPECT_EQ(get_int(GL_EDGE_FLAG), GL_TRUE);
  glCallList(1);
  EXPECT_EQ(get_int(GL_EDGE_FLAG), GL_FALSE);
}

TEST(GlEdgeFlags, PointerAndEnableAndErrors) {
  GlContext gl;
  static const GLboolean flags[4] = {1, 0, 1, 1};
  glEdgeFlagPointer(3, flags);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(glIsEnabled(GL_EDGE_FLAG_ARRAY));
  EXPECT_EQ(get_int(GL_EDGE_FLAG_ARRAY_STRIDE), 3);
  EXPECT_EQ(get_pointer(GL_EDGE_FLAG_ARRAY_POINTER), flags);
  glEdgeFlagPointer(-1, flags + 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(get_int(GL_EDGE_FLAG_ARRAY_STRIDE), 3);
  EXPECT_EQ(get_pointer(GL_EDGE_FLAG_ARRAY_POINTER), flags);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  EXPECT_FALSE(glIsEnabled(GL_EDGE_FLAG_ARRAY));
}

// A square with pixel-centred corners (4.5, 4.5) to (27.5, 27.5) in line mode: its
// edges start at v0 (bottom), v1 (right), v2 (top) and v3 (left).
const float kSquare[4][2] = {{4.5f, 4.5f}, {27.5f, 4.5f}, {27.5f, 27.5f}, {4.5f, 27.5f}};
bool bottom(GlContext& gl) { return gl.rgba(16, 4) == kWhite; }
bool right(GlContext& gl) { return gl.rgba(27, 16) == kWhite; }
bool top(GlContext& gl) { return gl.rgba(16, 27) == kWhite; }
bool left(GlContext& gl) { return gl.rgba(4, 16) == kWhite; }

// The square as one primitive of `mode` with v1, which starts the right edge, flagged
// as not starting a boundary edge.
void square_without_v1(GLenum mode) {
  glBegin(mode);
  glVertex2fv(kSquare[0]);
  glEdgeFlag(GL_FALSE);
  glVertex2fv(kSquare[1]);
  glEdgeFlag(GL_TRUE);
  glVertex2fv(kSquare[2]);
  glVertex2fv(kSquare[3]);
  glEnd();
}

TEST(GlEdgeFlags, LineModeSkipsEdgesStartingAtNonBoundaryVertices) {
  for (GLenum mode : {GLenum(GL_QUADS), GLenum(GL_POLYGON)}) {
    SCOPED_TRACE(mode);
    GlContext gl;
    gl.pixel_projection();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    square_without_v1(mode);
    EXPECT_TRUE(bottom(gl));
    EXPECT_FALSE(right(gl));
    EXPECT_TRUE(top(gl));
    EXPECT_TRUE(left(gl));
  }
}

TEST(GlEdgeFlags, TrianglesTakeTheirFlagsAndStripsIgnoreThem) {
  GlContext gl;
  gl.pixel_projection();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  // Two independent triangles whose shared diagonal is flagged off in both: the
  // square's outline alone, as a quad would draw.
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_TRUE);
  glVertex2fv(kSquare[0]);
  glVertex2fv(kSquare[1]);
  glEdgeFlag(GL_FALSE);
  glVertex2fv(kSquare[2]);
  glEdgeFlag(GL_TRUE);
  glVertex2fv(kSquare[2]);
  glVertex2fv(kSquare[3]);
  glEdgeFlag(GL_FALSE);
  glVertex2fv(kSquare[0]);
  glEnd();
  EXPECT_TRUE(bottom(gl) && right(gl) && top(gl) && left(gl));
  EXPECT_EQ(gl.rgba(16, 16), kBlack);  // on the diagonal
  // A fan with every flag false still draws every edge (section 2.6.2).
  glClear(GL_COLOR_BUFFER_BIT);
  glEdgeFlag(GL_FALSE);
  glBegin(GL_TRIANGLE_FAN);
  for (const auto& v : kSquare) glVertex2fv(v);
  glEnd();
  EXPECT_TRUE(bottom(gl) && right(gl) && top(gl) && left(gl));
  EXPECT_EQ(gl.rgba(16, 16), kWhite);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_QUAD_STRIP);
  glVertex2fv(kSquare[0]);
  glVertex2fv(kSquare[1]);
  glVertex2fv(kSquare[3]);
  glVertex2fv(kSquare[2]);
  glEnd();
  EXPECT_TRUE(bottom(gl) && right(gl) && top(gl) && left(gl));
}

TEST(GlEdgeFlags, PointModeSkipsNonBoundaryVertices) {
  GlContext gl;
  gl.pixel_projection();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  square_without_v1(GL_QUADS);
  EXPECT_EQ(gl.rgba(4, 4), kWhite);
  EXPECT_EQ(gl.rgba(27, 4), kBlack);
  EXPECT_EQ(gl.rgba(27, 27), kWhite);
  EXPECT_EQ(gl.rgba(4, 27), kWhite);
}

TEST(GlEdgeFlags, ArraysListsAndFilledPolygons) {
  GlContext gl;
  gl.pixel_projection();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  static const GLboolean flags[4] = {GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE};
  glVertexPointer(2, GL_FLOAT, 0, kSquare);
  glEdgeFlagPointer(0, flags);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_TRUE(bottom(gl) && right(gl) && left(gl));
  EXPECT_FALSE(top(gl));
  // Compiled into a list, the elements keep their flags.
  glNewList(1, GL_COMPILE);
  glDrawArrays(GL_QUADS, 0, 4);
  glEndList();
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(1);
  EXPECT_TRUE(bottom(gl) && right(gl) && left(gl));
  EXPECT_FALSE(top(gl));
  // glEdgeFlag compiled inside a glBegin block of a list.
  glNewList(2, GL_COMPILE);
  glBegin(GL_POLYGON);
  glEdgeFlag(GL_FALSE);
  glVertex2fv(kSquare[0]);
  glEdgeFlag(GL_TRUE);
  glVertex2fv(kSquare[1]);
  glVertex2fv(kSquare[2]);
  glVertex2fv(kSquare[3]);
  glEnd();
  glEndList();
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(2);
  EXPECT_FALSE(bottom(gl));
  EXPECT_TRUE(right(gl) && top(gl) && left(gl));
  // Filled polygons ignore the flags.
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glCallList(2);
  EXPECT_EQ(gl.rgba(16, 16), kWhite);
}

// ---- colour index entry points in an RGBA context (values checked against Mesa's
// libOSMesa)

TEST(GlColorIndex, DefaultsAndQueries) {
  GlContext gl;
  EXPECT_EQ(get_int(GL_CURRENT_INDEX), 1);
  EXPECT_EQ(get_int(GL_INDEX_CLEAR_VALUE), 0);
  EXPECT_EQ(get_int(GL_INDEX_WRITEMASK), -1);
  EXPECT_EQ(get_float(GL_INDEX_WRITEMASK), -1.0f);
  EXPECT_FALSE(glIsEnabled(GL_INDEX_ARRAY));
  EXPECT_EQ(get_int(GL_INDEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(get_int(GL_INDEX_ARRAY_STRIDE), 0);
  EXPECT_EQ(get_pointer(GL_INDEX_ARRAY_POINTER), nullptr);
  EXPECT_EQ(get_int(GL_INDEX_BITS), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(GlColorIndex, EveryFormSetsTheCurrentIndex) {
  GlContext gl;
  glIndexf(2.6f);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 2.6f);
  EXPECT_EQ(get_int(GL_CURRENT_INDEX), 3);  // rounded to the nearest integer
  glIndexub(200);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 200.0f);  // not normalized
  glIndexd(-3.5);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), -3.5f);
  glIndexs(-7);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), -7.0f);
  glIndexi(70000);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 70000.0f);
  const GLshort s = 11;
  const GLint i = 12;
  const GLfloat fl = 13.25f;
  const GLdouble d = 14.5;
  const GLubyte ub = 15;
  glIndexsv(&s);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 11.0f);
  glIndexiv(&i);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 12.0f);
  glIndexfv(&fl);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 13.25f);
  glIndexdv(&d);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 14.5f);
  glBegin(GL_POINTS);  // allowed between glBegin and glEnd
  glIndexubv(&ub);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 15.0f);
  glNewList(1, GL_COMPILE);
  glIndexi(4);
  glEndList();
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 15.0f);
  glCallList(1);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 4.0f);
}

TEST(GlColorIndex, ClearIndexAndIndexMask) {
  GlContext gl;
  glClearIndex(3.7f);
  EXPECT_EQ(get_int(GL_INDEX_CLEAR_VALUE), 3);  // Mesa keeps it as an integer
  EXPECT_EQ(get_float(GL_INDEX_CLEAR_VALUE), 3.0f);
  glIndexMask(0xF0F0F0F0u);
  EXPECT_EQ(get_int(GL_INDEX_WRITEMASK), static_cast<GLint>(0xF0F0F0F0u));
  glIndexMask(7);
  EXPECT_EQ(get_int(GL_INDEX_WRITEMASK), 7);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_INDEX_WRITEMASK, &b);
  EXPECT_EQ(b, GL_TRUE);
  glNewList(1, GL_COMPILE);
  glClearIndex(9);
  glIndexMask(1);
  glEndList();
  EXPECT_EQ(get_int(GL_INDEX_CLEAR_VALUE), 3);
  glCallList(1);
  EXPECT_EQ(get_int(GL_INDEX_CLEAR_VALUE), 9);
  EXPECT_EQ(get_int(GL_INDEX_WRITEMASK), 1);
  glBegin(GL_POINTS);
  glClearIndex(5);
  glIndexMask(5);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(get_int(GL_INDEX_CLEAR_VALUE), 9);
  EXPECT_EQ(get_int(GL_INDEX_WRITEMASK), 1);
}

TEST(GlColorIndex, IndexPointerTypesAndErrors) {
  GlContext gl;
  static const GLshort indices[4] = {5, 6, 7, 8};
  for (GLenum type : {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE}) {
    glIndexPointer(type, 0, indices);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << type;
    EXPECT_EQ(get_int(GL_INDEX_ARRAY_TYPE), GLint(type));
  }
  glIndexPointer(GL_SHORT, 2, indices);
  for (GLenum type : {GL_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_RGBA}) {
    glIndexPointer(type, 4, indices + 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << type;
  }
  glIndexPointer(GL_INT, -2, indices + 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(get_int(GL_INDEX_ARRAY_TYPE), GL_SHORT);
  EXPECT_EQ(get_int(GL_INDEX_ARRAY_STRIDE), 2);
  EXPECT_EQ(get_pointer(GL_INDEX_ARRAY_POINTER), indices);
  glEnableClientState(GL_INDEX_ARRAY);
  EXPECT_TRUE(glIsEnabled(GL_INDEX_ARRAY));
  // glArrayElement takes the element's index as the current one (section 2.8).
  glIndexPointer(GL_SHORT, 0, indices);
  glArrayElement(2);
  EXPECT_EQ(get_float(GL_CURRENT_INDEX), 7.0f);
  glDisableClientState(GL_INDEX_ARRAY);
  EXPECT_FALSE(glIsEnabled(GL_INDEX_ARRAY));
}

TEST(GlColorIndex, DrawsNothingDifferent) {
  GlContext a, b;
  for (GlContext* gl : {&a, &b}) {
    gl->make_current();
    gl->pixel_projection();
    if (gl == &b) {
      glIndexi(5);
      glClearIndex(2);
      glIndexMask(0);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.5f, 0.25f, 1);
    glRecti(4, 4, 20, 20);
    glFinish();
  }
  EXPECT_EQ(a.buffer, b.buffer);
}

}  // namespace
}  // namespace softlight::test
