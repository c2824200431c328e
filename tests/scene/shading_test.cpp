// The three shading modes through the C++ API: where the equation is evaluated.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "softlight/scene.hpp"

namespace softlight {
namespace {

// A coarse sphere (8 segments, 6 rings: 96 faces) under one directional light, seen
// head-on by an orthographic camera so the image is easy to reason about.
Scene coarse_sphere_scene(Vec3 specular, float shininess) {
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 0, 5};
  s.camera.height = 2.4f;
  s.ambient = {0.1f, 0.1f, 0.1f};
  Material m;
  m.ambient = {1, 1, 1};
  m.diffuse = {0.7f, 0.7f, 0.7f, 1};
  m.specular = specular;
  m.shininess = shininess;
  s.add(make_uv_sphere(1.0f, 8, 6), m);
  DirectionalLight sun;
  sun.direction = {-0.3f, -0.4f, -1.0f};
  s.lights.push_back(sun);
  return s;
}

RenderOptions options(ShadingMode mode, int size = 128) {
  RenderOptions o;
  o.width = size;
  o.height = size;
  o.shading = mode;
  o.threads = 2;
  return o;
}

std::set<std::tuple<int, int, int>> distinct_colours(const Image& img) {
  std::set<std::tuple<int, int, int>> out;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const std::uint8_t* p = img.row(y) + 4 * x;
      out.insert({p[0], p[1], p[2]});
    }
  return out;
}

TEST(Shading, FlatShadingGivesOneColourPerFace) {
  Scene s = coarse_sphere_scene({0, 0, 0}, 0);
  Image flat = render(s, options(ShadingMode::kFlat, 256));
  Image gouraud = render(s, options(ShadingMode::kGouraud, 256));
  // At most one colour per face (96) plus the background; Gouraud blends across
  // faces and has several times more.
  const std::size_t flat_colours = distinct_colours(flat).size();
  EXPECT_LE(flat_colours, 97u);
  EXPECT_GT(distinct_colours(gouraud).size(), 3 * flat_colours);
}

TEST(Shading, FlatFaceColourIsTheEquationAtTheCentroid) {
  // One large triangle facing the camera, lit by a point light off to one side: flat
  // shading must give every pixel the value at the centroid with the face normal.
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 0, 5};
  s.camera.height = 4;
  s.ambient = {0, 0, 0};
  Mesh tri;
  tri.positions = {{-1.5f, -1, 0}, {1.5f, -1, 0}, {0, 1.5f, 0}};
  tri.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  tri.indices = {0, 1, 2};
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {1, 1, 1, 1};
  s.add(tri, m);
  PointLight p;
  p.position = {3, 0, 1};
  s.lights.push_back(p);
  Image img = render(s, options(ShadingMode::kFlat));
  // Centroid (0, -1/6, 0). L = normalize((3, 1/6, 1)); N.L = 1 / |(3, 1/6, 1)|
  // = 1 / sqrt(9 + 1/36 + 1) = 0.315789...; diffuse = 0.3158 -> 8 bits: 81.
  const double expected = 1.0 / std::sqrt(9.0 + 1.0 / 36.0 + 1.0);
  const int expected8 = static_cast<int>(expected * 255.0 + 0.5);
  int covered = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      int r = img.row(y)[4 * x];
      if (r == 0) continue;
      EXPECT_EQ(r, expected8) << x << "," << y;
      ++covered;
    }
  EXPECT_GT(covered, 2000);
}

TEST(Shading, GouraudAndPhongAgreeAtVertices) {
  // Diffuse only (smooth across the face). At each vertex Gouraud's colour is the
  // equation at the vertex, and so is Phong's; sampled at the pixel that contains the
  // vertex, the two differ only by the change over half a pixel.
  Scene s = coarse_sphere_scene({0, 0, 0}, 0);
  const int size = 512;
  Image gouraud = render(s, options(ShadingMode::kGouraud, size));
  Image phong = render(s, options(ShadingMode::kPhong, size));
  const Mesh& mesh = *s.objects[0].mesh;
  int checked = 0;
  for (const Vec3& p : mesh.positions) {
    if (p.z < 0.3f) continue;  // visible, and away from the silhouette
    // Orthographic, height 2.4 over `size` pixels, camera on +z looking at the origin.
    float px = (p.x / 1.2f * 0.5f + 0.5f) * size, py = (0.5f - p.y / 1.2f * 0.5f) * size;
    int x = std::clamp(static_cast<int>(px), 0, size - 1), y = std::clamp(static_cast<int>(py), 0, size - 1);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(gouraud.row(y)[4 * x + c], phong.row(y)[4 * x + c], 3) << "vertex at " << px << "," << py;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(Shading, PhongShowsTheSpotLightThatGouraudMisses) {
  // The lecture's figure: a floor of two large triangles under a narrow spot light
  // aimed between the vertices. All four vertices are outside the cone, so Gouraud
  // interpolates unlit vertex colours and shows no pool of light at all; Phong
  // evaluates per pixel and shows it.
  Scene s;
  s.camera.position = {0, 6, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, -1};
  s.camera.fov_y_degrees = 60;
  s.ambient = {0, 0, 0};
  Material floor;
  floor.ambient = {0.1f, 0.1f, 0.1f};
  floor.diffuse = {0.9f, 0.9f, 0.9f, 1};
  s.add(make_plane(6, 6, 1, 1), floor);
  SpotLight spot;
  spot.position = {0.5f, 3, 0.5f};
  spot.direction = {0, -1, 0};
  spot.cutoff_degrees = 15;
  s.lights.push_back(spot);
  Image gouraud = render(s, options(ShadingMode::kGouraud));
  Image phong = render(s, options(ShadingMode::kPhong));
  int max_g = 0, max_p = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      max_g = std::max<int>(max_g, gouraud.row(y)[4 * x]);
      max_p = std::max<int>(max_p, phong.row(y)[4 * x]);
    }
  // Under the light: N.L = 1 and spot = 1, so 0.9 -> 230 (plus no ambient).
  EXPECT_GE(max_p, 225);
  EXPECT_EQ(max_g, 0);
}

TEST(Shading, PhongHighlightInsideALargeTriangle) {
  // A specular highlight centred inside a face: Phong peaks near s_m s_i, while
  // Gouraud, interpolating vertex colours far from the highlight, stays dim.
  Scene s = coarse_sphere_scene({1, 1, 1}, 80);
  s.objects[0].material.diffuse = {0.2f, 0.2f, 0.2f, 1};
  s.objects[0].material.ambient = {0, 0, 0};
  Image gouraud = render(s, options(ShadingMode::kGouraud));
  Image phong = render(s, options(ShadingMode::kPhong));
  int max_g = 0, max_p = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      max_g = std::max<int>(max_g, gouraud.row(y)[4 * x + 1]);
      max_p = std::max<int>(max_p, phong.row(y)[4 * x + 1]);
    }
  EXPECT_GE(max_p, 240);
  EXPECT_LT(max_g, max_p - 60);
}

TEST(Shading, TwoSidedLightingUsesTheBackMaterial) {
  // A plane facing away from the camera (its front is +y, the camera is below it).
  // One-sided: the back face is lit with the front normal pointing away from the light
  // below, so only ambient remains. Two-sided: it is lit with the flipped normal and
  // the back material (blue).
  Scene s;
  s.camera.position = {0, -4, 0};
  s.camera.up = {0, 0, -1};
  s.ambient = {0, 0, 0};
  Material front, back;
  front.ambient = {0, 0, 0};
  front.diffuse = {1, 0, 0, 1};
  back.ambient = {0, 0, 0};
  back.diffuse = {0, 0, 1, 1};
  Object& o = s.add(make_plane(4, 4, 1, 1), front);
  o.back_material = back;
  DirectionalLight up;
  up.direction = {0, 1, 0};  // travelling upwards: lights the underside
  s.lights.push_back(up);
  RenderOptions opt = options(ShadingMode::kPhong);
  Image one = render(s, opt);
  opt.two_sided = true;
  Image two = render(s, opt);
  const std::uint8_t* p1 = one.row(64) + 4 * 64;
  const std::uint8_t* p2 = two.row(64) + 4 * 64;
  EXPECT_EQ(p1[0], 0);
  EXPECT_EQ(p1[2], 0);
  EXPECT_EQ(p2[0], 0);
  EXPECT_EQ(p2[2], 255);  // N.L = 1, d_m = 1
}

TEST(Shading, BackFaceCulling) {
  Scene s = coarse_sphere_scene({0, 0, 0}, 0);
  RenderOptions o = options(ShadingMode::kPhong);
  o.cull = CullMode::kFront;  // leaves only the inside of the far half
  Image img = render(s, o);
  // The far hemisphere's inside faces the camera through the culled front; it is lit
  // with normals pointing away from the viewer, so only ambient shows: 0.1 -> 26.
  const std::uint8_t* centre = img.row(64) + 4 * 64;
  EXPECT_EQ(centre[0], 26);
  o.cull = CullMode::kBack;
  Image front = render(s, o);
  EXPECT_GT(front.row(64)[4 * 64], 100);
}

}  // namespace
}  // namespace softlight
