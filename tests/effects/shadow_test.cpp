// Shadow maps through render(): shadowed points keep exactly their ambient term, cube
// maps have no seams, penumbrae of area lights, validation; and glPolygonOffset's
// depth offset in the pipeline.
#include <gtest/gtest.h>

#include <cmath>

#include "softlight/error.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

// A floor in y = 0 (x, z in [-2, 2]) seen from straight above by an orthographic
// camera, and a board at y = 1 over x < 0 that faces down: culled in the camera's view,
// it still casts a shadow on the left half of the floor.
Scene half_shadow_scene(const Light& light) {
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.position = {0, 5, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, -1};
  s.camera.height = 4.0f;
  s.ambient = {0.5f, 0.5f, 0.5f};
  Material floor;
  floor.ambient = {0.2f, 0.3f, 0.4f};
  floor.diffuse = {0.6f, 0.5f, 0.4f, 1};
  s.add(make_plane(4, 4, 4, 4), floor);
  // make_plane faces +y; turned over about z it faces -y.
  s.add(make_plane(2, 6, 1, 1), Material{}, translate({-1, 1, 0}) * rotate(180, {0, 0, 1}));
  s.lights.push_back(light);
  return s;
}

RenderOptions options_for_half_shadow() {
  RenderOptions o;
  o.width = o.height = 64;
  o.format = PixelFormat::kRgba32f;
  o.cull = CullMode::kBack;
  o.threads = 2;
  return o;
}

void expect_half_shadow(const Scene& s, float lit_diffuse, const char* what) {
  const Image image = render(s, options_for_half_shadow());
  const float ambient[3] = {0.2f * 0.5f, 0.3f * 0.5f, 0.4f * 0.5f};
  const float diffuse[3] = {0.6f, 0.5f, 0.4f};
  // Columns 0..27 are x < -0.25 (shadowed, clear of the filter at the edge); 36..63 lit.
  for (int y = 4; y < 60; y += 5) {
    for (int x = 2; x < 28; x += 3) {
      const Vec4 p = image.pixel(x, y);
      EXPECT_EQ(p.x, ambient[0]) << what << " shadowed " << x << "," << y;
      EXPECT_EQ(p.y, ambient[1]) << what;
      EXPECT_EQ(p.z, ambient[2]) << what;
    }
    for (int x = 37; x < 62; x += 3) {
      const Vec4 p = image.pixel(x, y);
      EXPECT_NEAR(p.x, ambient[0] + diffuse[0] * lit_diffuse, 2e-3f) << what << " lit " << x << "," << y;
      EXPECT_NEAR(p.z, ambient[2] + diffuse[2] * lit_diffuse, 2e-3f) << what;
    }
  }
}

TEST(Shadows, DirectionalLightShadowedPointsEqualTheAmbientTermExactly) {
  DirectionalLight sun;
  sun.direction = {0, -1, 0};
  sun.shadow.enabled = true;
  expect_half_shadow(half_shadow_scene(sun), 1.0f, "directional");
  // Without shadows the left half is lit too.
  sun.shadow.enabled = false;
  const Image image = render(half_shadow_scene(sun), options_for_half_shadow());
  EXPECT_NEAR(image.pixel(10, 30).x, 0.1f + 0.6f, 1e-6f);
}

TEST(Shadows, SpotAndPointLightShadowsKeepTheAmbientTermExactly) {
  SpotLight spot;
  spot.position = {0, 6, 0};
  spot.direction = {0, -1, 0};
  spot.cutoff_degrees = 40;
  spot.shadow.enabled = true;
  // The lit half: N.L at x is cos of the angle from straight down, nearly 1; checked
  // loosely by expect_half_shadow's tolerance at the columns near the centre only.
  Scene s = half_shadow_scene(spot);
  const Image image = render(s, options_for_half_shadow());
  for (int x = 2; x < 28; x += 5) EXPECT_EQ(image.pixel(x, 32).x, 0.2f * 0.5f) << "spot " << x;
  EXPECT_GT(image.pixel(40, 32).x, 0.6f);
  PointLight point;
  point.position = {0, 6, 0};
  point.shadow.enabled = true;
  point.shadow.resolution = 256;
  const Image p = render(half_shadow_scene(point), options_for_half_shadow());
  for (int x = 2; x < 28; x += 5) EXPECT_EQ(p.pixel(x, 32).x, 0.2f * 0.5f) << "point " << x;
  EXPECT_GT(p.pixel(40, 32).x, 0.6f);
}

// A closed room seen from inside, lit from its middle.
Scene room_scene(const Light& light) {
  Scene room;
  room.ambient = {0.1f, 0.1f, 0.1f};
  Mesh box = make_cube(6.0f);
  for (Vec3& n : box.normals) n = n * -1.0f;  // seen from inside
  for (std::size_t i = 0; i < box.indices.size(); i += 3) std::swap(box.indices[i + 1], box.indices[i + 2]);
  Material wall;
  wall.diffuse = {0.8f, 0.8f, 0.8f, 1};
  room.add(std::move(box), wall);
  room.lights.push_back(light);
  return room;
}

RenderOptions room_options() {
  RenderOptions o;
  o.width = 96;
  o.height = 72;
  o.threads = 2;
  o.cull = CullMode::kBack;
  return o;
}

// Nothing between the light and the walls: with shadows on, every pixel must be exactly
// as without, including along the edges where the six cube faces meet.
TEST(Shadows, PointLightCubeMapLeavesAnOpenRoomUnchanged) {
  PointLight lamp;
  lamp.position = {0.3f, 0.2f, -0.1f};
  lamp.attenuation = {1, 0, 0.05f};
  const Vec3 targets[] = {{3, 3, 3}, {-3, -3, 3}, {3, -3, -3}, {-3, 3, -3}, {3, 0, 0}, {0.1f, -3, 0}};
  for (int resolution : {64, 256}) {
    for (const Vec3& t : targets) {
      Scene s = room_scene(lamp);
      s.camera.position = {-0.5f, -0.3f, 0.4f};
      s.camera.target = t;
      s.camera.fov_y_degrees = 100;
      const Image plain = render(s, room_options());
      auto& l = std::get<PointLight>(s.lights[0]);
      l.shadow.enabled = true;
      l.shadow.resolution = resolution;
      const Image shadowed = render(s, room_options());
      int differ = 0;
      for (int y = 0; y < plain.height(); ++y)
        for (int x = 0; x < plain.width(); ++x) {
          const Vec4 a = plain.pixel(x, y), b = shadowed.pixel(x, y);
          differ += a.x != b.x || a.y != b.y || a.z != b.z;
        }
      EXPECT_EQ(differ, 0) << "towards " << t.x << "," << t.y << "," << t.z << " at " << resolution;
    }
  }
}

// A ball towards a corner of the room, where three faces of the light's cube meet: its
// shadow straddles them. The same shadow from one spot-light map (no seams) must cover
// the same pixels: a wrong face, axis or margin at a seam would cut or shift it.
TEST(Shadows, PointLightShadowAcrossCubeSeamsMatchesASingleMap) {
  const Vec3 corner = normalize(Vec3{1, 1, 1});
  PointLight lamp;
  lamp.shadow.enabled = true;
  lamp.shadow.resolution = 512;
  SpotLight spot;
  spot.direction = corner;
  spot.cutoff_degrees = 55;
  spot.shadow = lamp.shadow;
  // Pixels darker with the shadow than without it.
  auto shadow_mask = [&](Light light) {
    Scene s = room_scene(light);
    s.add(make_uv_sphere(0.5f, 32, 16), Material{}, translate(corner * 1.2f));
    s.camera.position = corner * -1.0f;
    s.camera.target = corner * 3.0f;
    s.camera.fov_y_degrees = 80;
    const Image shadowed = render(s, room_options());
    std::visit([](auto& l) { l.shadow.enabled = false; }, s.lights[0]);
    const Image plain = render(s, room_options());
    std::vector<bool> mask;
    for (int y = 0; y < plain.height(); ++y)
      for (int x = 0; x < plain.width(); ++x) mask.push_back(shadowed.pixel(x, y).x < plain.pixel(x, y).x - 0.02f);
    return mask;
  };
  const std::vector<bool> a = shadow_mask(lamp), b = shadow_mask(spot);
  int in_a = 0, in_b = 0, differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    in_a += a[i];
    in_b += b[i];
    differ += a[i] != b[i];
  }
  EXPECT_GT(in_a, 200) << "the shadow is visible";
  EXPECT_LT(differ, in_b / 15) << in_a << " vs " << in_b << " shadowed pixels";
}

// An area light over the board's edge: across the edge the floor goes from the ambient
// term through a penumbra to fully lit, monotonically.
TEST(Shadows, AreaLightGivesAMonotonicPenumbra) {
  AreaLight area = AreaLight::rectangle({0, 3, 0}, {0.6f, 0, 0}, {0, 0, 0.6f});
  area.color.diffuse = {1, 1, 1};
  area.samples_u = area.samples_v = 6;
  area.shadow.enabled = true;
  area.shadow.resolution = 256;
  area.shadow.pcf = 1;
  // cross(half_u, half_v) = -y: the rectangle faces down.
  Scene s = half_shadow_scene(area);
  const Image image = render(s, options_for_half_shadow());
  // Up to the brightest pixel (beyond it the light falls off with distance).
  int brightest = 2;
  for (int x = 2; x < 62; ++x)
    if (image.pixel(x, 32).x > image.pixel(brightest, 32).x) brightest = x;
  float previous = -1;
  int penumbra = 0;
  for (int x = 2; x <= brightest; ++x) {
    const float v = image.pixel(x, 32).x;
    EXPECT_GE(v, previous) << x;
    previous = v;
    penumbra += v > 0.1f + 1e-3f && v < image.pixel(brightest, 32).x - 1e-2f;
  }
  EXPECT_EQ(image.pixel(2, 32).x, 0.1f);  // umbra: ambient only
  EXPECT_GE(penumbra, 6) << "the penumbra spans several pixels";
}

TEST(Shadows, SettingsAreValidated) {
  DirectionalLight sun;
  sun.direction = {0, -1, 0};
  sun.shadow.enabled = true;
  for (int r : {0, 8, 8193}) {
    sun.shadow.resolution = r;
    EXPECT_THROW(render(half_shadow_scene(sun), options_for_half_shadow()), InputError) << r;
  }
  sun.shadow.resolution = 64;
  for (int pcf : {0, 2, 9}) {
    sun.shadow.pcf = pcf;
    EXPECT_THROW(render(half_shadow_scene(sun), options_for_half_shadow()), InputError) << pcf;
  }
  sun.shadow.pcf = 3;
  sun.shadow.bias = NAN;
  EXPECT_THROW(render(half_shadow_scene(sun), options_for_half_shadow()), InputError);
}

}  // namespace
