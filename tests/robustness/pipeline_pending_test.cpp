// Known bugs found by the fuzzers and the robustness tests that are not fixed yet, as
// tests to enable once they are. Not built (see tests/robustness/CMakeLists.txt); to enable, add this file to
// robustness_gl_test's sources and move the inputs under
// tests/data/regress/pending/<target>/ to tests/data/regress/<target>/ so that ctest
// and scripts/fuzz.sh replay them. PendingGl fails under scripts/sanitize.sh (UBSan)
// only; in an uninstrumented build its undefined behaviour usually goes unnoticed.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

// HostileGeometry.ProjectiveMatricesGivingWZeroAndNegative with a steep last row: a
// model matrix making w = v x + w0 with v = 1e6 or 1e30 puts w = 0 inside the sphere, and
// the triangles clipped at w > 0 then interpolate non-finite normals and depths. The
// colour output hides them (shading clamps NaN to 0), but RenderOutput::kNormal writes
// NaN pixels (src/raster/tile_kernel.inl: the normal is scaled by 1 / sqrt(len2), which
// is 0 for an infinite len2, giving inf * 0) and RenderOutput::kDepth NaN ones (window
// depths outside [0, 1] reach depth_to_grey in src/scene/render.cpp).
TEST(PendingPipeline, SteepProjectiveMatricesGiveFiniteNormalAndDepthOutputs) {
  for (float v : {1e6f, 1e30f}) {
    for (float w0 : {0.0f, -1.0f, 1.0f}) {
      Scene scene;
      scene.camera.position = {0, 0, 3};
      scene.lights.push_back(DirectionalLight{});
      Mat4 m = Mat4::identity();
      m.m[0][3] = v;
      m.m[3][3] = w0;
      scene.add(make_uv_sphere(1.0f, 16, 8), Material{}, m);
      for (RenderOutput output : {RenderOutput::kNormal, RenderOutput::kDepth}) {
        RenderOptions o;
        o.width = 48;
        o.height = 36;
        o.format = PixelFormat::kRgba32f;
        o.output = output;
        const Image image = render(scene, o);
        int bad = 0;
        for (int y = 0; y < image.height(); ++y)
          for (int x = 0; x < image.width(); ++x) {
            const Vec4 p = image.pixel(x, y);
            for (float c : {p.x, p.y, p.z, p.w}) bad += !(c >= 0.0f && c <= 1.0f);
          }
        EXPECT_EQ(bad, 0) << "w = " << v << " x + " << w0 << ", output " << static_cast<int>(output);
      }
    }
  }
}

// fuzz_gl, in the GL front end: glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, v) converts
// the float to GLenum before checking it (src/gl/state.cpp, the
// GL_LIGHT_MODEL_COLOR_CONTROL case of the light-model setter): a negative, huge or NaN
// v is undefined behaviour ("-7.0625 is outside the range of representable values of
// type 'unsigned int'", also "-108" and "nan"). It must be GL_INVALID_ENUM, changing
// nothing. Inputs: tests/data/regress/pending/gl/light_model_color_control_*.
TEST(PendingGl, LightModelColorControlOutOfRangeFloatIsInvalidEnum) {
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

}  // namespace
