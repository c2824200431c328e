// Geometry that breaks rasterizers, through softlight::render (the C++ API):
// non-finite and huge positions, normals and matrices, w = 0, degenerate and sliver
// triangles, triangles crossing the near plane at grazing angles, and image sizes
// from 1x1 to the maximum. None may crash, hang, or give NaN or out-of-range pixels;
// and within the guard band, coverage must be exactly what the fixed-point edge
// functions with the top-left rule give, computed here in 128-bit integers.
#include <gtest/gtest.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "softlight/render.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Values a coordinate, normal component or matrix entry may take in these tests.
const std::vector<float> kHostileValues = {kNaN,  kInf,   -kInf,   FLT_MAX, -FLT_MAX, 1e30f, -1e30f,
                                           1e6f,  -1e6f,  30000.f, -30000.f, 0.0f,    -0.0f, 1e-30f,
                                           1e-45f, 16384.f, -16385.f};

// Every pixel finite and within [0, 1] (the shaded colour is clamped).
void expect_valid_pixels(const Image& image, const std::string& what) {
  int bad = 0;
  float example = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Vec4 p = image.pixel(x, y);
      for (float c : {p.x, p.y, p.z, p.w})
        if (!(c >= 0.0f && c <= 1.0f)) {
          ++bad;
          example = c;
        }
    }
  EXPECT_EQ(bad, 0) << what << ": channels NaN or outside [0, 1], such as " << example;
}

Scene lit_scene() {
  Scene scene;
  scene.camera.position = {0, 0, 3};
  DirectionalLight sun;
  sun.direction = {0.3f, -0.5f, -1.0f};
  scene.lights.push_back(sun);
  PointLight lamp;
  lamp.position = {1, 1, 1};
  lamp.attenuation = Attenuation{1, 0.5f, 0.25f};
  scene.lights.push_back(lamp);
  SpotLight spot;
  spot.position = {0, 0, 2};
  spot.direction = {0, 0, -1};
  spot.cutoff_degrees = 30;
  spot.exponent = 4;
  scene.lights.push_back(spot);
  return scene;
}

Material shiny() {
  Material m;
  m.diffuse = {0.7f, 0.3f, 0.2f, 1};
  m.specular = {1, 1, 1};
  m.shininess = 32;
  return m;
}

// Renders in every shading mode, both output formats and a few switches.
void render_everything(const Scene& scene, const std::string& what, int width = 48, int height = 36) {
  for (ShadingMode shading : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
    for (bool two_sided : {false, true}) {
      RenderOptions o;
      o.width = width;
      o.height = height;
      o.threads = 2;
      o.shading = shading;
      o.two_sided = two_sided;
      o.format = PixelFormat::kRgba32f;
      o.flat_point = two_sided ? FlatPoint::kProvokingVertex : FlatPoint::kCentroid;
      o.reflection = two_sided ? Reflection::kPhong : Reflection::kBlinnPhong;
      const auto start = std::chrono::steady_clock::now();
      const Image image = render(scene, o);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_LT(seconds, 30.0) << what;
      expect_valid_pixels(image, what);
      for (RenderOutput output : {RenderOutput::kNormal, RenderOutput::kDepth, RenderOutput::kSpecular}) {
        o.output = output;
        expect_valid_pixels(render(scene, o), what + " (debug output " + std::to_string(static_cast<int>(output)) + ")");
      }
    }
  }
}

// One mesh: an ordinary triangle and a fan of triangles each with one hostile vertex.
Mesh hostile_position_mesh(float v) {
  Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2};
  const Vec3 variants[] = {{v, 0, 0}, {0, v, 0}, {0, 0, v}, {v, v, v}, {v, -v, 0.5f}};
  for (Vec3 p : variants) {
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({-0.5f, -0.5f, 0});
    m.positions.push_back({0.5f, -0.5f, 0});
    m.positions.push_back(p);
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  generate_smooth_normals(m);
  return m;
}

TEST(HostileGeometry, NonFiniteAndHugePositions) {
  for (float v : kHostileValues) {
    Scene scene = lit_scene();
    scene.add(hostile_position_mesh(v), shiny());
    render_everything(scene, "position " + std::to_string(v));
  }
}

TEST(HostileGeometry, NonFiniteAndZeroNormals) {
  for (float v : kHostileValues) {
    Scene scene = lit_scene();
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {1, 1, 0}};
    m.normals = {{v, 0, 0}, {0, v, v}, {0, 0, 0}, {v, v, v}};
    m.indices = {0, 1, 2, 1, 3, 2};
    scene.add(m, shiny());
    render_everything(scene, "normal " + std::to_string(v));
  }
}

TEST(HostileGeometry, NonFiniteAndHugeMatrices) {
  for (float v : kHostileValues) {
    for (int entry = 0; entry < 16; entry += 5) {
      Scene scene = lit_scene();
      Mat4 m = Mat4::identity();
      m.m[entry / 4][entry % 4] = v;
      scene.add(make_uv_sphere(0.8f, 12, 6), shiny(), m);
      render_everything(scene, "matrix entry " + std::to_string(entry) + " = " + std::to_string(v));
    }
  }
}

TEST(HostileGeometry, ProjectiveMatricesGivingWZeroAndNegative) {
  // The model matrix's last row makes w = v x + w0: homogeneous positions at infinity
  // (w = 0 inside the sphere) and behind the eye (w < 0), so clipping at w > 0 creates
  // vertices with w near 0. (v = 1e6 and 1e30: ExtremeMatrices.*)
  for (float v : {1.0f, -1.0f, 30.0f}) {
    for (float w0 : {0.0f, 1e-30f, -1.0f, 1.0f}) {
      Scene scene = lit_scene();
      Mat4 m = Mat4::identity();
      m.m[0][3] = v;
      m.m[3][3] = w0;
      scene.add(make_uv_sphere(1.0f, 16, 8), shiny(), m);
      scene.add(make_plane(4, 4, 3, 3), shiny(), m * rotate(90, {1, 0, 0}));
      render_everything(scene, "w = " + std::to_string(v) + " x + " + std::to_string(w0));
    }
  }
}

TEST(HostileGeometry, DegenerateAndSliverTriangles) {
  Scene scene = lit_scene();
  Mesh m;
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  };
  tri({0, 0, 0}, {0, 0, 0}, {0, 0, 0});               // a point
  tri({-1, -1, 0}, {0, 0, 0}, {1, 1, 0});             // collinear
  tri({-1, 0, 0}, {1, 0, 0}, {1, 1e-7f, 0});          // sliver thinner than a sub-pixel
  tri({-1.5f, -1, 0}, {1.5f, 1, 0}, {1.5f, 1.0001f, 0});  // long diagonal sliver
  tri({0, -1, 0}, {1e-6f, 1, 0}, {0, 1, 0});          // vertical needle
  tri({-1, -1, -1}, {-1, -1, 1}, {-1, -0.999f, 0});   // edge-on to the camera
  generate_smooth_normals(m);
  scene.add(m, shiny());
  render_everything(scene, "degenerate triangles");
}

TEST(HostileGeometry, TrianglesCrossingTheNearPlaneAtGrazingAngles) {
  Scene scene = lit_scene();
  scene.camera.position = {0, 0, 0};
  scene.camera.target = {0, 0, -1};
  scene.camera.near_plane = 0.1f;
  Mesh m;
  // Nearly parallel to the view direction, from behind the eye to far in front, and
  // almost touching the near plane edge-on.
  for (int i = 0; i < 16; ++i) {
    const float e = std::ldexp(1.0f, -2 * i);
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {{-1, -0.01f, 5}, {1, -0.01f - e, 5}, {0, -0.01f, -1000}});
    m.positions.insert(m.positions.end(), {{-0.05f, -0.05f, -0.1f + e}, {0.05f, -0.05f, -0.1f - e}, {0, 0.05f, -0.1f}});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base + 3, base + 4, base + 5});
  }
  generate_smooth_normals(m);
  scene.add(m, shiny());
  render_everything(scene, "near-plane grazing");
}

TEST(HostileGeometry, ImageSizesFromOnePixelToTheMaximum) {
  Scene scene = lit_scene();
  scene.add(make_uv_sphere(1, 24, 12), shiny());
  for (auto [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {1, 7}, {7, 1}, {63, 65}, {65, 63}, {1, 16384}, {16384, 1}}) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.threads = 2;
    o.format = PixelFormat::kRgba32f;
    expect_valid_pixels(render(scene, o), std::to_string(w) + "x" + std::to_string(h));
  }
  // The maximum, with a tiny scene: 16384 x 16384 x 4 bytes (1 GiB) plus its depth.
  RenderOptions o;
  o.width = o.height = kMaxImageSide;
  o.threads = 2;
  const Image big = render(scene, o);
  ASSERT_EQ(big.width(), kMaxImageSide);
  const Vec4 centre = big.pixel(kMaxImageSide / 2, kMaxImageSide / 2);
  EXPECT_GT(centre.x, 0.05f) << "the sphere covers the centre";
  EXPECT_EQ(big.pixel(0, 0).x, 0.0f) << "the corner is background";
}

// ---- exact coverage ---------------------------------------------------------------
//
// With an orthographic camera 256 units high over a 256 x 256 image, looking down -z
// from z = 1, every step from a model position to a window position is exact in
// float for positions that are multiples of 1/256 below 2^15 in magnitude: the view
// matrix is a translation by -1 in z, the projection scales by 2^-7, and the viewport
// transform adds 1 and scales by 128. So the fixed-point vertices (1/256 pixel) the
// rasterizer snaps to are exactly the positions given here, and its coverage can be
// compared pixel by pixel with the edge functions evaluated here in 128-bit integers:
// pixel (x, y) is covered when, at its centre (x + 1/2, y + 1/2) in raster space (y
// down), every edge function is > 0, or = 0 on a top or left edge (D3D10/GL top-left
// rule, as src/raster/pipeline.cpp states it).

constexpr int kSide = 256;

struct FixedTriangle {
  std::int64_t x[3], y[3];  // raster space, 1/256 pixel, y down
};

std::vector<bool> exact_coverage(const FixedTriangle& t) {
  using i128 = __int128;
  std::vector<bool> covered(kSide * kSide, false);
  i128 x[3] = {t.x[0], t.x[1], t.x[2]}, y[3] = {t.y[0], t.y[1], t.y[2]};
  i128 area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (area == 0) return covered;
  if (area < 0) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
  }
  for (int py = 0; py < kSide; ++py)
    for (int px = 0; px < kSide; ++px) {
      const i128 sx = i128(px) * 256 + 128, sy = i128(py) * 256 + 128;
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const i128 dx = x[j] - x[i], dy = y[j] - y[i];
        const i128 e = dx * (sy - y[i]) - dy * (sx - x[i]);
        const bool top_left = dy < 0 || (dy == 0 && dx > 0);
        inside = e > 0 || (e == 0 && top_left);
      }
      covered[py * kSide + px] = inside;
    }
  return covered;
}

// The model position whose window position is (raster x, raster y) / 256.
Vec3 model_position(std::int64_t fx, std::int64_t fy) {
  return {static_cast<float>(fx) / 256.0f - 128.0f, 128.0f - static_cast<float>(fy) / 256.0f, 0.0f};
}

std::vector<bool> rendered_coverage(const FixedTriangle& t, int threads) {
  Scene scene;
  scene.camera.projection = Projection::kOrthographic;
  scene.camera.height = static_cast<float>(kSide);
  scene.camera.position = {0, 0, 1};
  scene.camera.target = {0, 0, 0};
  scene.ambient = {0, 0, 0};
  Mesh m;
  for (int i = 0; i < 3; ++i) m.positions.push_back(model_position(t.x[i], t.y[i]));
  m.normals.assign(3, Vec3{0, 0, 1});
  m.indices = {0, 1, 2};
  Material white;
  white.ambient = {0, 0, 0};
  white.diffuse = {0, 0, 0, 1};
  white.emission = {1, 1, 1};
  scene.add(m, white);
  RenderOptions o;
  o.width = o.height = kSide;
  o.threads = threads;
  const Image image = render(scene, o);
  std::vector<bool> covered(kSide * kSide);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) covered[y * kSide + x] = image.row(y)[4 * x] == 255;
  return covered;
}

void expect_same_coverage(const FixedTriangle& t, const std::string& what) {
  const std::vector<bool> want = exact_coverage(t), got = rendered_coverage(t, 2);
  int wrong = 0, first = -1;
  for (int i = 0; i < kSide * kSide; ++i)
    if (want[i] != got[i]) {
      if (first < 0) first = i;
      ++wrong;
    }
  EXPECT_EQ(wrong, 0) << what << ": first wrong pixel (" << first % kSide << ", " << first / kSide << "), triangle ("
                      << t.x[0] << ", " << t.y[0] << ") (" << t.x[1] << ", " << t.y[1] << ") (" << t.x[2] << ", "
                      << t.y[2] << ") in 1/256 pixel";
}

// The guard band: vertices may lie up to 16384 pixels beyond each edge of the viewport
// (kGuardBandPixels in src/raster/pipeline.hpp) before any clipping happens.
constexpr std::int64_t kGuard = 16384 * 256;

TEST(ExactCoverage, RandomTrianglesSpanningTheGuardBand) {
  std::mt19937_64 rng(20261212);
  // Inside the guard band, excluding its last pixel so that float rounding of the band
  // itself does not decide whether a triangle is clipped.
  std::uniform_int_distribution<std::int64_t> coord(-kGuard + 256, kSide * 256 + kGuard - 256);
  std::uniform_int_distribution<std::int64_t> near(-2048, kSide * 256 + 2048);
  for (int n = 0; n < 60; ++n) {
    FixedTriangle t;
    for (int i = 0; i < 3; ++i) {
      // Mix of far (guard band) and near vertices, so edges cross the image at all angles.
      const bool far = (n + i) % 3 != 0;
      t.x[i] = far ? coord(rng) : near(rng);
      t.y[i] = far ? coord(rng) : near(rng);
    }
    expect_same_coverage(t, "random triangle " + std::to_string(n));
  }
}

TEST(ExactCoverage, GuardBandCornersAndAxisAlignedEdges) {
  const std::int64_t lo = -kGuard + 256, hi = kSide * 256 + kGuard - 256, mid = kSide * 128;
  const std::vector<FixedTriangle> cases = {
      {{lo, hi, lo}, {lo, lo, hi}},                  // the whole band, one triangle
      {{hi, lo, hi}, {hi, hi, lo}},                  // the opposite half, shared diagonal
      {{lo, hi, mid}, {mid, mid, mid + 1}},          // a sliver one sub-pixel high across the band
      {{mid, mid + 1, mid}, {lo, hi, hi}},           // a vertical sliver across the band
      {{lo, hi, hi}, {128 * 256, 128 * 256, 129 * 256}},  // horizontal edge exactly on pixel centres
      {{128 * 256 + 128, 128 * 256 + 128, hi}, {lo, hi, mid}},  // vertical edge through a column of centres
  };
  for (std::size_t i = 0; i < cases.size(); ++i) expect_same_coverage(cases[i], "case " + std::to_string(i));
}

TEST(ExactCoverage, SharedEdgesAcrossTheGuardBandCoverEveryPixelOnce) {
  // Two triangles sharing a long edge through the image: each pixel centre is covered
  // by exactly one of them, as the top-left rule promises.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> coord(-kGuard + 256, kSide * 256 + kGuard - 256);
  for (int n = 0; n < 10; ++n) {
    const std::int64_t ax = coord(rng), ay = -kGuard + 256, bx = coord(rng), by = kSide * 256 + kGuard - 256;
    const FixedTriangle left{{ax, bx, -kGuard + 256}, {ay, by, kSide * 128}};
    const FixedTriangle right{{ax, bx, kSide * 256 + kGuard - 256}, {ay, by, kSide * 128}};
    const std::vector<bool> l = rendered_coverage(left, 2), r = rendered_coverage(right, 1);
    int twice = 0, never = 0;
    for (int i = 0; i < kSide * kSide; ++i) {
      twice += l[i] && r[i];
      never += !l[i] && !r[i];
    }
    EXPECT_EQ(twice, 0) << "pair " << n;
    EXPECT_EQ(never, 0) << "pair " << n;
  }
}

}  // namespace
