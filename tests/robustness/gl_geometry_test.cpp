// Geometry that breaks rasterizers, through the GL API (an OSMesa context): hostile
// vertices, normals and matrices, w = 0 and +-30000 w, every primitive type; nothing
// may be written outside the viewport (checked on a larger buffer whose border keeps
// its initial bytes), no NaN may reach a float buffer, and sizes go from 1x1 to the
// maximum. Also the GL limits: display-list memory (256 MiB) and glReadPixels offsets
// beyond 2^32 bytes.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
const std::vector<float> kHostile = {kNaN, kInf, -kInf, FLT_MAX, -FLT_MAX, 1e30f, -1e30f, 1e6f, -1e6f,
                                     30000.f, -30000.f, 0.0f, 1e-30f, 1e-45f};

const GLenum kModes[] = {GL_POINTS,         GL_LINES,     GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES,
                         GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,  GL_QUAD_STRIP, GL_POLYGON};

// A lit, depth-tested state with big points and wide lines, so every path is taken.
void lit_state(int variant) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  const GLfloat spot_pos[] = {0, 0, 2, 1}, spot_dir[] = {0, 0, -1};
  glLightfv(GL_LIGHT1, GL_POSITION, spot_pos);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_dir);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.5f);
  const GLfloat spec[] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glShadeModel(variant % 3 == 0 ? GL_FLAT : (variant % 3 == 1 ? GL_SMOOTH : GL_PHONG_WIN));
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, variant & 1);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, variant & 2 ? 1 : 0);
  if (variant & 4) {
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  }
  glPointSize(variant & 1 ? 64.0f : 3.0f);
  glLineWidth(variant & 2 ? 64.0f : 2.0f);
  glPolygonMode(GL_FRONT_AND_BACK, variant & 8 ? GL_LINE : GL_FILL);
}

void perspective() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50, 4.0 / 3.0, 0.1, 100);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 0, 3, 0, 0, 0, 0, 1, 0);
}

// Each primitive type with one hostile coordinate among ordinary ones, as 3D and as
// homogeneous vertices (v as w, w = 0, w < 0 and +-30000 w).
void draw_hostile(float v) {
  for (GLenum mode : kModes) {
    glBegin(mode);
    const float pts[6][3] = {{-1, -1, 0}, {1, -1, 0}, {v, 0.5f, 0}, {0, 1, v}, {-0.5f, v, 0.2f}, {0.8f, 0.8f, 0}};
    for (int i = 0; i < 6; ++i) {
      glColor4f(v, 0.5f, 1, 1);
      glNormal3f(i == 2 ? v : 0, i == 3 ? v : 0, i == 4 ? 0 : 1);
      glVertex3fv(pts[i]);
    }
    glEnd();
    glBegin(mode);
    glVertex4f(-1, -1, 0, 1);
    glVertex4f(30000, 0, 0, v);
    glVertex4f(1, 1, 0, 0);
    glVertex4f(v, v, v, v);
    glVertex4f(-30000, 30000, 0, 1);
    glVertex4f(0.5f, -0.5f, 0, -1);
    glEnd();
  }
}

struct Context {
  OSMesaContext ctx;
  explicit Context(GLenum format = OSMESA_RGBA) : ctx(OSMesaCreateContextExt(format, 24, 0, 0, nullptr)) {}
  ~Context() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

TEST(GlHostileGeometry, NothingIsWrittenOutsideTheViewport) {
  // A 96 x 80 buffer; the viewport is its 64 x 48 middle. Primitives are clipped to
  // the view volume, and softlight also keeps wide points and lines inside the
  // viewport, so the border must keep its initial bytes whatever is drawn.
  constexpr int kW = 96, kH = 80, kX = 16, kY = 12, kVw = 64, kVh = 48;
  constexpr std::uint8_t kCanary = 0x5a;
  Context c;
  std::vector<std::uint8_t> buffer(kW * kH * 4, kCanary);
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, buffer.data(), GL_UNSIGNED_BYTE, kW, kH));
  glViewport(kX, kY, kVw, kVh);
  for (int variant = 0; variant < 16; ++variant) {
    perspective();
    lit_state(variant);
    for (float v : kHostile) draw_hostile(v);
    glFinish();
  }
  // Hostile matrices too.
  for (float v : kHostile) {
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1};
    for (int k = 0; k < 16; k += 3) {
      m[k] = v;
      glMatrixMode(GL_MODELVIEW);
      glLoadMatrixf(m);
      GLUquadric* q = gluNewQuadric();
      gluSphere(q, 1, 8, 6);
      gluDeleteQuadric(q);
    }
  }
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  int changed = 0, inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool in_viewport = x >= kX && x < kX + kVw && y >= kY && y < kY + kVh;
      const std::uint8_t* p = &buffer[(static_cast<std::size_t>(y) * kW + x) * 4];
      const bool untouched = p[0] == kCanary && p[1] == kCanary && p[2] == kCanary && p[3] == kCanary;
      if (!in_viewport && !untouched) ++changed;
      if (in_viewport && !untouched) ++inside;
    }
  EXPECT_EQ(changed, 0) << "pixels outside the viewport were written";
  EXPECT_GT(inside, 100) << "the ordinary parts of the primitives were drawn";
}

TEST(GlHostileGeometry, ScissorKeepsEverythingInsideItsBox) {
  constexpr int kW = 64, kH = 64;
  Context c;
  std::vector<std::uint8_t> buffer(kW * kH * 4, 0x33);
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, buffer.data(), GL_UNSIGNED_BYTE, kW, kH));
  glEnable(GL_SCISSOR_TEST);
  glScissor(20, 24, 10, 8);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  perspective();
  lit_state(3);
  for (float v : kHostile) draw_hostile(v);
  glFinish();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (x >= 20 && x < 30 && y >= 24 && y < 32) continue;
      const std::uint8_t* p = &buffer[(static_cast<std::size_t>(y) * kW + x) * 4];
      ASSERT_TRUE(p[0] == 0x33 && p[1] == 0x33 && p[2] == 0x33 && p[3] == 0x33) << "pixel " << x << ", " << y;
    }
}

TEST(GlHostileGeometry, FloatBufferGetsNoNaN) {
  constexpr int kW = 40, kH = 30;
  Context c;
  std::vector<float> buffer(kW * kH * 4, 0.0f);
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, buffer.data(), GL_FLOAT, kW, kH));
  for (GLboolean clamp : {GL_FALSE, GL_TRUE}) {
    OSMesaColorClamp(clamp);
    for (int variant = 0; variant < 16; variant += 3) {
      glClearColor(0.1f, 0.2f, 0.3f, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      perspective();
      lit_state(variant);
      for (float v : kHostile) {
        const GLfloat bad_light[] = {v, v, v, v};
        glLightfv(GL_LIGHT0, GL_DIFFUSE, bad_light);
        glLightfv(GL_LIGHT0, GL_POSITION, bad_light);
        draw_hostile(v);
      }
      glFinish();
      int nan = 0;
      for (float f : buffer) nan += std::isnan(f);
      EXPECT_EQ(nan, 0) << "variant " << variant << " clamp " << int(clamp);
    }
  }
  // Unlit colours are not clamped in an unclamped float buffer, but stay finite.
  OSMesaColorClamp(GL_FALSE);
  glDisable(GL_LIGHTING);
  glColor4f(kNaN, kInf, -kInf, kNaN);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glFinish();
  for (float f : buffer) ASSERT_FALSE(std::isnan(f));
}

TEST(GlHostileGeometry, ViewportsFromOnePixelToTheMaximum) {
  Context c;
  // 1x1 buffer, and viewports far larger than the buffer and far outside it.
  std::uint8_t one[4] = {0, 0, 0, 0};
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, one, GL_UNSIGNED_BYTE, 1, 1));
  const GLint viewports[][4] = {{0, 0, 1, 1},          {0, 0, 16384, 16384},    {-16384, -16384, 16384, 16384},
                                {-8191, -8191, 16384, 16384}, {1, 1, 1, 1},     {0, 0, 0, 0},
                                {1000000, 0, 5, 5},    {-1000000, -1000000, 16384, 16384}};
  for (const auto& vp : viewports) {
    glViewport(vp[0], vp[1], vp[2], vp[3]);
    perspective();
    lit_state(1);
    GLUquadric* q = gluNewQuadric();
    gluSphere(q, 1, 16, 8);
    gluDeleteQuadric(q);
    for (float v : {kNaN, 1e30f, 30000.0f}) draw_hostile(v);
    glFinish();
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // The maximum buffer, 16384 x 16384 RGB (768 MiB), with a tiny scene.
  std::vector<std::uint8_t> big(std::size_t{16384} * 16384 * 3, 0);
  Context rgb(OSMESA_RGB);
  ASSERT_TRUE(OSMesaMakeCurrent(rgb.ctx, big.data(), GL_UNSIGNED_BYTE, 16384, 16384));
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_LIGHTING);
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(1, 1);
  glEnd();
  glFinish();
  // Bottom-right corner (row 0 is the bottom) is inside the triangle, top-left is not.
  const std::uint8_t* bottom_right = &big[(16383) * 3];
  const std::uint8_t* top_left = &big[(std::size_t{16383} * 16384) * 3];
  EXPECT_EQ(bottom_right[0], 255);
  EXPECT_EQ(top_left[2], 255);
  EXPECT_EQ(top_left[0], 0);
  GLint max_dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_dims);
  EXPECT_EQ(max_dims[0], 16384);
  EXPECT_FALSE(OSMesaMakeCurrent(rgb.ctx, big.data(), GL_UNSIGNED_BYTE, 16385, 1));
}

TEST(GlHostileGeometry, ViewportsAtTheEndsOfTheIntRangeDrawNothing) {
  // GL 1.1 puts no bound on the viewport's x and y; the pipeline's scissor arithmetic
  // must not overflow for them (fuzz_gl found it did: tests/data/regress/gl/viewport_*).
  Context c;
  std::vector<std::uint8_t> buffer(32 * 32 * 4, 0x11);
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, buffer.data(), GL_UNSIGNED_BYTE, 32, 32));
  const GLint cases[][2] = {{0, INT_MIN + 2}, {INT_MIN, 0}, {INT_MAX - 10, 0}, {0, INT_MAX - 10}, {INT_MIN, INT_MIN},
                            {INT_MAX, INT_MAX}};
  for (const auto& vp : cases) {
    glViewport(vp[0], vp[1], 16384, 16384);
    glPointSize(64);
    for (GLenum mode : {GL_TRIANGLES, GL_POINTS, GL_LINES}) {
      glBegin(mode);
      glVertex2f(-1, -1);
      glVertex2f(1, -1);
      glVertex2f(0, 1);
      glEnd();
    }
    glFinish();
  }
  for (std::uint8_t b : buffer) ASSERT_EQ(b, 0x11) << "a viewport far outside the buffer drew into it";
}

std::uint64_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * 4096;
}

TEST(GlLimits, DisplayListMemoryStopsAt256MiB) {
  Context c;
  std::vector<std::uint8_t> buffer(8 * 8 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, buffer.data(), GL_UNSIGNED_BYTE, 8, 8));
  const GLuint list = glGenLists(1);
  const std::uint64_t before = resident_bytes();
  glNewList(list, GL_COMPILE);
  GLenum error = GL_NO_ERROR;
  std::uint64_t calls = 0;
  // Each vertex is at least 16 bytes of list; 2^25 calls are 512 MiB at that size.
  for (; calls < (1u << 25) && error == GL_NO_ERROR; ++calls) {
    glVertex3f(static_cast<float>(calls), 0, 0);
    if ((calls & 0xFFFF) == 0) error = glGetError();
  }
  glEndList();
  if (error == GL_NO_ERROR) error = glGetError();
  EXPECT_EQ(error, static_cast<GLenum>(GL_OUT_OF_MEMORY)) << "after " << calls << " calls";
  const std::uint64_t grown = resident_bytes() - std::min(before, resident_bytes());
  EXPECT_LT(grown, std::uint64_t{256 + 64} << 20) << "lists grew past their cap";
  // The context is still usable, and deleting the list frees it.
  glDeleteLists(list, 1);
  EXPECT_EQ(glIsList(list), GL_FALSE);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlLimits, ReadPixelsAddressesBeyondFourGiBWithoutOverflow) {
  // Reading a 16384 x 16384 float RGBA rectangle (4 GiB) whose only pixel inside the
  // 1x1 buffer is its last: that pixel lands at byte offset 2^32 - 16, which a 32-bit
  // width x height x bytes-per-pixel product would wrap to a small number. The
  // destination is address space reserved without memory (MAP_NORESERVE); only the
  // touched pages are committed.
  Context c;
  float px[4] = {0, 0, 0, 0};
  ASSERT_TRUE(OSMesaMakeCurrent(c.ctx, px, GL_FLOAT, 1, 1));
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const std::size_t bytes = std::size_t{16384} * 16384 * 16;
  void* map = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(map, MAP_FAILED);
  auto* out = static_cast<float*>(map);
  glReadPixels(-16383, -16383, 16384, 16384, GL_RGBA, GL_FLOAT, out);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const float* last = out + (bytes / sizeof(float)) - 4;
  EXPECT_EQ(last[0], 0.25f);
  EXPECT_EQ(last[2], 0.75f);
  EXPECT_EQ(out[0], 0.0f) << "nothing written at the start";
  munmap(map, bytes);
}

// Found by fuzz_gl: glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, v) with a negative, huge
// or NaN v once converted the float to GLenum before checking it (undefined behaviour,
// reported by UBSan). It is GL_INVALID_ENUM, changing nothing. Inputs:
// tests/data/regress/gl/light_model_color_control_*.
TEST(GlFloatParameters, LightModelColorControlOutOfRangeFloatIsInvalidEnum) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<std::uint8_t> buffer(4 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  for (float v : {-7.0625f, -1.0f, -108.0f, 1e30f, 5e9f, -1e30f, std::numeric_limits<float>::quiet_NaN()}) {
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, v);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM)) << v;
    const GLfloat fv[4] = {v, 0, 0, 0};
    glLightModelfv(GL_LIGHT_MODEL_COLOR_CONTROL, fv);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM)) << v;
  }
  GLint mode = 0;
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &mode);
  EXPECT_EQ(mode, GL_SINGLE_COLOR);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}


// glPixelStoref rounds its value to an integer; NaN and values beyond GLint's range are
// GL_INVALID_VALUE rather than an undefined conversion.
TEST(GlFloatParameters, PixelStorefOutOfRangeIsInvalidValue) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<std::uint8_t> buffer(4 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4));
  for (float v : {1e30f, -1e30f, 3e9f, std::numeric_limits<float>::quiet_NaN()}) {
    glPixelStoref(GL_UNPACK_ROW_LENGTH, v);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE)) << v;
  }
  glPixelStoref(GL_UNPACK_ROW_LENGTH, 7.4f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint row = 0;
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
  EXPECT_EQ(row, 7);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace
