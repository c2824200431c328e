// OSMesa contexts: creation and binding rules, every colour format and the placement
// of pixels under OSMESA_Y_UP and OSMESA_ROW_LENGTH, the buffer queries, the
// procedure table, and contexts on several threads at once.
#include <cstring>
#include <thread>

#include "gl/gl_fixture.hpp"

namespace softlight::test {
namespace {

// An asymmetric picture: clear to blue, then a red quad over the lower-left quadrant
// (window coordinates, y up) of a w x h buffer.
void draw_marker(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor4f(1, 0, 0, 0.5f);
  glBegin(GL_QUADS);
  glVertex2i(0, 0);
  glVertex2i(w / 2, 0);
  glVertex2i(w / 2, h / 2);
  glVertex2i(0, h / 2);
  glEnd();
  glFinish();
}

struct FormatCase {
  GLenum format;
  int bpp;
  int r, g, b, a;  // byte offsets of the channels, -1 when absent
};

TEST(OSMesa, EveryFormatPlacesPixelsAsYUpAndRowLengthSay) {
  const FormatCase cases[] = {
      {OSMESA_RGBA, 4, 0, 1, 2, 3}, {OSMESA_BGRA, 4, 2, 1, 0, 3}, {OSMESA_ARGB, 4, 1, 2, 3, 0},
      {OSMESA_RGB, 3, 0, 1, 2, -1}, {OSMESA_BGR, 3, 2, 1, 0, -1},
  };
  const int w = 8, h = 6;
  for (const FormatCase& fc : cases) {
    for (int y_up = 0; y_up <= 1; ++y_up) {
      for (int row_length : {0, 11}) {
        OSMesaContext ctx = OSMesaCreateContextExt(fc.format, 16, 0, 0, nullptr);
        ASSERT_NE(ctx, nullptr);
        const int stride_px = row_length ? row_length : w;
        std::vector<std::uint8_t> buf(static_cast<std::size_t>(stride_px) * h * fc.bpp, 0x77);
        ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h));
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        if (row_length) OSMesaPixelStore(OSMESA_ROW_LENGTH, row_length);
        GLint v = -1;
        OSMesaGetIntegerv(OSMESA_Y_UP, &v);
        EXPECT_EQ(v, y_up);
        OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
        EXPECT_EQ(v, row_length);
        OSMesaGetIntegerv(OSMESA_FORMAT, &v);
        EXPECT_EQ(v, static_cast<GLint>(fc.format));
        draw_marker(w, h);
        for (int y = 0; y < h; ++y) {
          // Buffer row of window row y.
          const int row = y_up ? y : h - 1 - y;
          for (int x = 0; x < stride_px; ++x) {
            const std::uint8_t* p = buf.data() + (static_cast<std::size_t>(row) * stride_px + x) * fc.bpp;
            if (x >= w) {  // row padding is never written
              for (int k = 0; k < fc.bpp; ++k) EXPECT_EQ(p[k], 0x77);
              continue;
            }
            const bool red = x < w / 2 && y < h / 2;
            SCOPED_TRACE(::testing::Message() << "format " << fc.format << " y_up " << y_up << " row_length "
                                              << row_length << " at " << x << "," << y);
            EXPECT_EQ(p[fc.r], red ? 255 : 0);
            EXPECT_EQ(p[fc.g], 0);
            EXPECT_EQ(p[fc.b], red ? 0 : 255);
            if (fc.a >= 0) {
              EXPECT_EQ(p[fc.a], red ? 128 : 255);
            }
          }
        }
        // glReadPixels reads the same picture whatever the buffer's layout.
        std::uint8_t px[4] = {};
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        EXPECT_EQ(px[0], 255);
        EXPECT_EQ(px[2], 0);
        glReadPixels(w - 1, h - 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        EXPECT_EQ(px[0], 0);
        EXPECT_EQ(px[2], 255);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx);
      }
    }
  }
}

TEST(OSMesa, FloatBuffers) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  const int w = 4, h = 4;
  std::vector<float> buf(w * h * 4, -1.0f);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_FLOAT, w, h));
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, GL_FLOAT);
  glGetIntegerv(GL_RED_BITS, &v);
  EXPECT_EQ(v, 32);
  draw_marker(w, h);
  // Row 0 is the bottom: pixel (0, 0) is red with alpha 0.5, exactly.
  EXPECT_EQ(buf[0], 1.0f);
  EXPECT_EQ(buf[2], 0.0f);
  EXPECT_EQ(buf[3], 0.5f);
  EXPECT_EQ(buf[(w * h - 1) * 4 + 2], 1.0f);
  float px[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  EXPECT_EQ(px[3], 0.5f);
  // Float buffers only come in RGBA.
  OSMesaContext bgra = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, nullptr);
  EXPECT_FALSE(OSMesaMakeCurrent(bgra, buf.data(), GL_FLOAT, w, h));
  EXPECT_EQ(OSMesaGetCurrentContext(), ctx);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(bgra);
  OSMesaDestroyContext(ctx);
}

TEST(OSMesa, BadCallsFailAsMesaDocuments) {
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContext(0x1234, nullptr), nullptr);
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int v3[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(v3, nullptr), nullptr);
  const int bad[] = {0x999, 1, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(bad, nullptr), nullptr);
  const int ok[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(ok, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<std::uint8_t> buf(4 * 16 * 16);
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, nullptr, GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 0, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, -1));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16385, 1));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_SHORT, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(nullptr, buf.data(), GL_UNSIGNED_BYTE, 16, 16));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 0);
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v);
  EXPECT_EQ(v, 16384);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v);
  EXPECT_EQ(v, 16384);
  GLint w, h, f;
  void* p = &v;
  EXPECT_FALSE(OSMesaGetColorBuffer(ctx, &w, &h, &f, &p));  // not bound to a buffer yet
  EXPECT_EQ(p, nullptr);
  EXPECT_FALSE(OSMesaGetDepthBuffer(nullptr, &w, &h, &f, &p));
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // no current context: nothing happens
  OSMesaColorClamp(GL_TRUE);
  OSMesaDestroyContext(nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16));
  OSMesaPixelStore(OSMESA_ROW_LENGTH, -1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  OSMesaPixelStore(0x999, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  // Destroying the current context leaves none current.
  OSMesaDestroyContext(ctx);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OSMesa, ColorAndDepthBuffers) {
  GlContext gl(8, 4, OSMESA_RGBA, 24);
  GLint w = 0, h = 0, f = 0;
  void* p = nullptr;
  ASSERT_TRUE(OSMesaGetColorBuffer(gl.ctx, &w, &h, &f, &p));
  EXPECT_EQ(w, 8);
  EXPECT_EQ(h, 4);
  EXPECT_EQ(f, OSMESA_RGBA);
  EXPECT_EQ(p, gl.buffer.data());
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 8);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
  EXPECT_EQ(v, 4);
  // Depth 0.5 over the bottom half (z = 0 maps to 0.5 with the default depth range).
  gl.pixel_projection();
  glEnable(GL_DEPTH_TEST);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glBegin(GL_QUADS);
  glVertex3f(0, 0, 0);
  glVertex3f(8, 0, 0);
  glVertex3f(8, 2, 0);
  glVertex3f(0, 2, 0);
  glEnd();
  GLint bpv = 0;
  ASSERT_TRUE(OSMesaGetDepthBuffer(gl.ctx, &w, &h, &bpv, &p));
  EXPECT_EQ(bpv, 4);
  const auto* d = static_cast<const std::uint32_t*>(p);
  // Like Mesa: row 0 is the bottom, 24-bit values in 32-bit words. The engine
  // interpolates depth in single precision, a few units in the last place of 24 bits.
  EXPECT_NEAR(static_cast<double>(d[0]), 0x800000, 64);
  EXPECT_EQ(d[8 * 3 + 7], 0xFFFFFFu);
  float z = 0;
  glReadPixels(3, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  EXPECT_NEAR(z, 0.5f, 4e-6);
  // A context without a depth buffer has none to give, and none to read.
  GlContext nodepth(4, 4, OSMESA_RGBA, 0);
  EXPECT_FALSE(OSMesaGetDepthBuffer(nodepth.ctx, &w, &h, &bpv, &p));
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetIntegerv(GL_DEPTH_BITS, &v);
  EXPECT_EQ(v, 0);
}

TEST(OSMesa, ProcAddressesAreTheEntryPoints) {
  EXPECT_EQ(OSMesaGetProcAddress("glEnable"), reinterpret_cast<OSMESAproc>(&glEnable));
  EXPECT_EQ(OSMesaGetProcAddress("glVertex3f"), reinterpret_cast<OSMESAproc>(&glVertex3f));
  EXPECT_EQ(OSMesaGetProcAddress("gluSphere"), reinterpret_cast<OSMESAproc>(&gluSphere));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"), reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(""), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
}

TEST(OSMesa, ReadPixelsPackState) {
  GlContext gl(4, 4);
  draw_marker(4, 4);
  // GL_RGB rows of 3 pixels are 9 bytes, padded to 12 by the default alignment of 4.
  std::vector<std::uint8_t> out(64, 0xAA);
  glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 255);           // (0, 0) red
  EXPECT_EQ(out[2], 0);
  EXPECT_EQ(out[9], 0xAA);          // padding untouched
  EXPECT_EQ(out[12], 255);          // (0, 1) red
  EXPECT_EQ(out[12 + 6 + 2], 255);  // (2, 1) blue
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 5);
  std::fill(out.begin(), out.end(), 0xAA);
  glReadPixels(0, 0, 2, 2, GL_BGRA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[2], 255);  // BGRA: red is byte 2
  EXPECT_EQ(out[3], 128);
  EXPECT_EQ(out[8], 0xAA);  // row length 5 pixels: bytes 8..19 untouched
  EXPECT_EQ(out[20 + 2], 255);
  // Pixels outside the buffer are left as they are.
  std::fill(out.begin(), out.end(), 0xAA);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(-1, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 0xAA);
  EXPECT_EQ(out[4], 255);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// glReadPixels of a buffer in its own layout copies rows; in any other it converts each
// pixel. Both must give the bytes the buffer holds (every value 0..255 occurs), placed by
// the pack state, with pixels outside the buffer left alone.
TEST(OSMesa, ReadPixelsReturnsTheBufferBytesInEveryPath) {
  const int w = 37, h = 9;  // odd sizes: rows not multiples of the alignment
  for (GLenum buffer_format : {GLenum(OSMESA_RGBA), GLenum(OSMESA_BGRA), GLenum(OSMESA_RGB)}) {
    GlContext gl(w, h, buffer_format);
    const int bpp = buffer_format == OSMESA_RGB ? 3 : 4;
    for (std::size_t i = 0; i < gl.buffer.size(); ++i) gl.buffer[i] = static_cast<std::uint8_t>(i * 7 + i / 5);
    // Channel c of window pixel (x, y) as the buffer stores it (y up: row 0 at the bottom).
    auto stored = [&](int x, int y, int c) -> int {
      const std::uint8_t* p = gl.buffer.data() + (std::size_t(y) * w + x) * bpp;
      if (c == 3) return bpp == 4 ? p[3] : 255;
      return buffer_format == OSMESA_BGRA ? p[2 - c] : p[c];
    };
    struct Read {
      GLenum format;
      int components;
      int order[4];  // buffer channel of each output component
    };
    for (const Read& read : {Read{GL_RGBA, 4, {0, 1, 2, 3}}, Read{GL_BGRA, 4, {2, 1, 0, 3}},
                             Read{GL_RGB, 3, {0, 1, 2, 0}}, Read{GL_BGR, 3, {2, 1, 0, 0}}}) {
      // A window partly outside the buffer, with row length, skips and alignment.
      const int x = -2, y = 3, rw = w - 3, rh = h;  // columns -2..31, rows 3..11 (9..11 outside)
      const int row_length = rw + 3, skip_rows = 1, skip_pixels = 2, alignment = 8;
      glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
      glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
      glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels);
      glPixelStorei(GL_PACK_ALIGNMENT, alignment);
      const std::size_t row_bytes = (std::size_t(row_length) * read.components + alignment - 1) / alignment * alignment;
      std::vector<std::uint8_t> out(row_bytes * (rh + skip_rows + 1), 0xA5);
      glReadPixels(x, y, rw, rh, read.format, GL_UNSIGNED_BYTE, out.data());
      ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
      int checked = 0;
      for (int j = 0; j < rh; ++j)
        for (int i = 0; i < rw; ++i) {
          const int wx = x + i, wy = y + j;
          const std::uint8_t* o = out.data() + (j + skip_rows) * row_bytes + (i + skip_pixels) * read.components;
          for (int k = 0; k < read.components; ++k) {
            const bool inside = wx >= 0 && wx < w && wy >= 0 && wy < h;
            const int expected = inside ? stored(wx, wy, read.order[k]) : 0xA5;
            ASSERT_EQ(o[k], expected) << "buffer format " << buffer_format << ", read format " << read.format
                                      << ", pixel " << wx << "," << wy << " component " << k;
            checked += inside;
          }
        }
      EXPECT_EQ(checked, (rw + x) * (h - y) * read.components);
      // Bytes before the first row the skips address are not written.
      EXPECT_EQ(out[0], 0xA5);
    }
    for (GLenum pname : {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS}) glPixelStorei(pname, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
  }
}

// A frame without a clear loads the buffer into its tiles and stores it back: every
// byte value of every format must survive where nothing is drawn, and a scissored clear
// must change exactly its rectangle.
TEST(OSMesa, FramesKeepEveryByteTheyDoNotDraw) {
  const int w = 70, h = 67;  // more than one tile each way, with partial tiles
  for (GLenum format : {GLenum(OSMESA_RGBA), GLenum(OSMESA_BGRA), GLenum(OSMESA_ARGB), GLenum(OSMESA_RGB),
                        GLenum(OSMESA_BGR)}) {
    GlContext gl(w, h, format);
    const int bpp = format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
    for (std::size_t i = 0; i < gl.buffer.size(); ++i) gl.buffer[i] = static_cast<std::uint8_t>(i * 13 + i / 7);
    const std::vector<std::uint8_t> before = gl.buffer;
    gl.pixel_projection();
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);  // covers pixel (1, 1) only
    glVertex2f(1.2f, 1.2f);
    glVertex2f(1.8f, 1.2f);
    glVertex2f(1.5f, 1.8f);
    glEnd();
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 20, 5, 3);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    int changed = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t at = (std::size_t(y) * w + x) * bpp;
        const bool drawn = x == 1 && y == 1;
        const bool cleared = x >= 40 && x < 45 && y >= 20 && y < 23;
        for (int k = 0; k < bpp; ++k) {
          if (drawn) {
            continue;
          } else if (cleared) {
            ASSERT_EQ(gl.buffer[at + k], 0) << format << " at " << x << "," << y;
          } else {
            ASSERT_EQ(gl.buffer[at + k], before[at + k]) << format << " at " << x << "," << y << " byte " << k;
          }
        }
        changed += std::memcmp(&gl.buffer[at], &before[at], bpp) != 0;
      }
    EXPECT_GE(changed, 1) << "the triangle drew nothing";
  }
}

// Renders a lit sphere in a colour of its own; the same picture whatever else runs.
std::vector<std::uint8_t> render_scene(int which) {
  const int w = 96, h = 72;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  std::vector<std::uint8_t> buf(w * h * 4);
  if (!OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h)) return {};
  glClearColor(0.1f * which, 0.2f, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45, double(w) / h, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  const GLfloat diffuse[4] = {which == 0 ? 1.0f : 0.2f, 0.5f, which == 0 ? 0.2f : 1.0f, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glShadeModel(which == 0 ? GL_SMOOTH : GL_PHONG_WIN);
  GLUquadric* q = gluNewQuadric();
  for (int i = 0; i < 20; ++i) {
    glPushMatrix();
    glTranslatef(0.1f * i - 1.0f, 0, -0.1f * i);
    gluSphere(q, 1, 24 + which, 16);
    glPopMatrix();
  }
  gluDeleteQuadric(q);
  glFinish();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return buf;
}

TEST(OSMesa, ContextsOnTwoThreadsRenderConcurrently) {
  const std::vector<std::uint8_t> a = render_scene(0), b = render_scene(1);
  ASSERT_FALSE(a.empty());
  ASSERT_NE(a, b);
  for (int round = 0; round < 3; ++round) {
    std::vector<std::uint8_t> ta, tb;
    std::thread t1([&] { ta = render_scene(0); });
    std::thread t2([&] { tb = render_scene(1); });
    t1.join();
    t2.join();
    EXPECT_EQ(ta, a);
    EXPECT_EQ(tb, b);
  }
  // The current context is per thread.
  GlContext gl;
  OSMesaContext seen = gl.ctx;
  std::thread([&] { seen = OSMesaGetCurrentContext(); }).join();
  EXPECT_EQ(seen, nullptr);
  EXPECT_EQ(OSMesaGetCurrentContext(), gl.ctx);
}

TEST(OSMesa, SwitchingBuffersRendersIntoTheRightOne) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<std::uint8_t> one(4 * 4 * 4, 0), two(4 * 4 * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, one.data(), GL_UNSIGNED_BYTE, 4, 4));
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // pending until a flush
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, two.data(), GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_EQ(one[0], 255);  // flushed into the first buffer at the switch
  EXPECT_EQ(two[0], 0);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  EXPECT_EQ(two[1], 255);
  EXPECT_EQ(one[1], 0);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

}  // namespace
}  // namespace softlight::test
