// A context bound to a buffer of its own, for GL tests.
#pragma once

#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace softlight::test {

struct GlContext {
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> buffer;
  int width, height;

  explicit GlContext(int w = 32, int h = 32, GLenum format = OSMESA_RGBA, GLint depth_bits = 24)
      : width(w), height(h) {
    ctx = OSMesaCreateContextExt(format, depth_bits, 0, 0, nullptr);
    const int bpp = format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
    buffer.assign(static_cast<std::size_t>(w) * h * bpp, 0);
    if (ctx) make_current();
  }
  ~GlContext() {
    if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  bool make_current() { return OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE; }
  // RGBA of window pixel (x, y), y up (row 0 of the buffer is the bottom).
  std::array<int, 4> rgba(int x, int y) {
    glFinish();
    const std::uint8_t* p = buffer.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
  }
  // Window coordinates map to pixels one to one: x, y in [0, width] x [0, height].
  void pixel_projection() {
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width, 0, height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
};

// Single-value queries (the first of a query's values); -999 where the call wrote
// nothing.
// Room for the largest query (a matrix, 16 values), so a query of several values
// (GL_MAP2_GRID_SEGMENTS, GL_VIEWPORT) writes inside it.
inline GLint get_int(GLenum pname) {
  GLint v[16];
  for (GLint& x : v) x = -999;
  glGetIntegerv(pname, v);
  return v[0];
}
inline float get_float(GLenum pname) {
  GLfloat v[16];
  for (GLfloat& x : v) x = -999;
  glGetFloatv(pname, v);
  return v[0];
}
inline GLint tex_parameter_of(GLenum target, GLenum pname) {
  GLint v = -999;
  glGetTexParameteriv(target, pname, &v);
  return v;
}
inline GLint tex_level_parameter_of(GLenum target, GLint level, GLenum pname) {
  GLint v = -999;
  glGetTexLevelParameteriv(target, level, pname, &v);
  return v;
}

inline std::array<int, 4> rgb255(float r, float g, float b, float a = 1) {
  auto q = [](float v) { return static_cast<int>(v * 255.0f + 0.5f); };
  return {q(r), q(g), q(b), q(a)};
}

}  // namespace softlight::test
