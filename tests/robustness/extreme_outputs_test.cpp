// Outputs stay finite and in range under matrices that push the pipeline's arithmetic
// to its limits (docs/robustness.md, "Geometry that breaks rasterizers").
#include <gtest/gtest.h>

#include "softlight/error.hpp"
#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

// A model matrix making w = v x + w0 with v = 1e6 or 1e30 puts w = 0 inside the sphere,
// and the triangles clipped at w > 0 then interpolate non-finite normals and window
// depths outside [0, 1]. Every output (colour, terms, normal, depth) stays in [0, 1].
TEST(ExtremeMatrices, SteepProjectiveMatricesGiveFiniteOutputs) {
  for (float v : {1e6f, 1e30f}) {
    for (float w0 : {0.0f, -1.0f, 1.0f}) {
      Scene scene;
      scene.camera.position = {0, 0, 3};
      scene.lights.push_back(DirectionalLight{});
      Mat4 m = Mat4::identity();
      m.m[0][3] = v;
      m.m[3][3] = w0;
      scene.add(make_uv_sphere(1.0f, 16, 8), Material{}, m);
      for (ShadingMode shading : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
      for (RenderOutput output : {RenderOutput::kColor, RenderOutput::kAmbient, RenderOutput::kDiffuse,
                                    RenderOutput::kSpecular, RenderOutput::kNormal, RenderOutput::kDepth}) {
        RenderOptions o;
        o.width = 48;
        o.height = 36;
        o.format = PixelFormat::kRgba32f;
        o.output = output;
        o.shading = shading;
        const Image image = render(scene, o);
        int bad = 0;
        for (int y = 0; y < image.height(); ++y)
          for (int x = 0; x < image.width(); ++x) {
            const Vec4 p = image.pixel(x, y);
            for (float c : {p.x, p.y, p.z, p.w}) bad += !(c >= 0.0f && c <= 1.0f);
          }
        EXPECT_EQ(bad, 0) << "w = " << v << " x + " << w0 << ", output " << static_cast<int>(output)
                          << ", shading " << static_cast<int>(shading);
      }
    }
  }
}

}  // namespace

namespace {

using namespace softlight;

// The tile size (8, 16, 32 or 64) is checked before anything is rendered, and no allowed size changes a
// pixel (the demos are compared byte for byte in robustness_cli_test).
TEST(TileSize, OnlyPowersOfTwoFromEightToSixtyFourAreAccepted) {
  Scene scene;
  scene.camera.position = {0, 0, 3};
  PointLight lamp;
  lamp.position = {1, 2, 3};
  scene.lights.push_back(lamp);
  scene.add(make_uv_sphere(1.0f, 24, 12), Material{});
  RenderOptions o;
  o.width = 100;
  o.height = 70;
  o.threads = 2;
  const Image reference = render(scene, o);
  for (int size : {8, 16, 32, 64}) {
    o.tile_size = size;
    const Image image = render(scene, o);
    int differing = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const Vec4 a = image.pixel(x, y), b = reference.pixel(x, y);
        differing += a.x != b.x || a.y != b.y || a.z != b.z || a.w != b.w;
      }
    EXPECT_EQ(differing, 0) << "tile size " << size;
  }
  for (int size : {-8, 1, 4, 7, 12, 24, 48, 65, 72, 128}) {
    o.tile_size = size;
    EXPECT_THROW(render(scene, o), InputError) << size;
  }
}

}  // namespace
