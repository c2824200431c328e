// The scene file format (docs/scene-format.md): every key lands in the right field,
// every default, and every error names the offending value's line and column.
//
// Scenes are written inline as raw strings whose first line is the opening brace, so
// a value's position can be read off the text; the comment beside each error case
// says how the column was counted (columns are 1-based and count bytes).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include "softlight/error.hpp"
#include "softlight/scene.hpp"
#include "softlight/scene_file.hpp"

namespace softlight {

void PrintTo(const Vec3& v, std::ostream* os) { *os << "[" << v.x << ", " << v.y << ", " << v.z << "]"; }
void PrintTo(const Vec4& v, std::ostream* os) {
  *os << "[" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << "]";
}

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr const char* kName = "test.json";
const std::string kData = std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/scenes/";

SceneFile parse(const std::string& text) { return parse_scene(text, kName, "/scenes"); }

// Parsing `text` fails with exactly `message` at line:column of test.json.
::testing::AssertionResult fails_at(const std::string& text, int line, int column, const std::string& message) {
  try {
    parse(text);
  } catch (const InputError& e) {
    if (e.file() == kName && e.line() == line && e.column() == column && e.what() == message)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got     " << e.describe() << "\nwanted  " << kName << ":" << line
                                         << ":" << column << ": error: " << message;
  }
  return ::testing::AssertionFailure() << "parsed without an error";
}

// The error parsing `text` throws (the test fails if there is none).
InputError error_of(const std::string& text, const std::string& name = kName, const std::string& base = "/scenes") {
  try {
    parse_scene(text, name, base);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error";
  return InputError("");
}

bool same_mesh(const Mesh& a, const Mesh& b) {
  if (a.positions.size() != b.positions.size() || a.normals.size() != b.normals.size() ||
      a.indices != b.indices)
    return false;
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    if (!(a.positions[i] == b.positions[i])) return false;
  for (std::size_t i = 0; i < a.normals.size(); ++i)
    if (!(a.normals[i] == b.normals[i])) return false;
  return true;
}

Mesh flat(Mesh m) {
  generate_flat_normals(m);
  return m;
}
Mesh smooth(Mesh m) {
  generate_smooth_normals(m);
  return m;
}

void expect_matrix_eq(const Mat4& a, const Mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_EQ(a.m[c][r], b.m[c][r]) << "column " << c << " row " << r;
}

// ---------------------------------------------------------------------------------
// Keys map to fields

TEST(SceneFileKeys, Image) {
  const SceneFile f = parse(R"({
  "image": {"width": 320, "height": 200, "background": [0.1, 0.2, 0.3], "gamma": "srgb"}
})");
  EXPECT_EQ(f.options.width, 320);
  EXPECT_EQ(f.options.height, 200);
  EXPECT_EQ(f.options.background, (Vec4{0.1f, 0.2f, 0.3f, 1.0f}));  // alpha defaults to 1
  EXPECT_EQ(f.options.gamma, Gamma::kSrgb);

  const SceneFile g = parse(R"({"image": {"background": [1, 2, 0.5, 0.25], "gamma": "linear"}})");
  EXPECT_EQ(g.options.background, (Vec4{1, 2, 0.5f, 0.25f}));  // > 1 is allowed (HDR)
  EXPECT_EQ(g.options.gamma, Gamma::kLinear);
}

TEST(SceneFileKeys, PerspectiveCamera) {
  const SceneFile f = parse(R"({
  "camera": {"type": "perspective", "position": [1, 2, 6], "target": [0, 1, 0], "up": [0, 0, 1],
             "fov_y": 60, "near": 0.5, "far": 50}
})");
  const Camera& c = f.scene.camera;
  EXPECT_EQ(c.projection, Projection::kPerspective);
  EXPECT_EQ(c.position, (Vec3{1, 2, 6}));
  EXPECT_EQ(c.target, (Vec3{0, 1, 0}));
  EXPECT_EQ(c.up, (Vec3{0, 0, 1}));
  EXPECT_EQ(c.fov_y_degrees, 60.0f);
  EXPECT_EQ(c.near_plane, 0.5f);
  EXPECT_EQ(c.far_plane, 50.0f);
}

TEST(SceneFileKeys, OrthographicCamera) {
  const SceneFile f = parse(R"({"camera": {"type": "orthographic", "height": 7.5, "position": [0, 0, 10]}})");
  EXPECT_EQ(f.scene.camera.projection, Projection::kOrthographic);
  EXPECT_EQ(f.scene.camera.height, 7.5f);
  EXPECT_EQ(f.scene.camera.position, (Vec3{0, 0, 10}));
}

TEST(SceneFileKeys, Shading) {
  const SceneFile f = parse(R"({
  "shading": {"mode": "gouraud", "reflection": "phong", "viewer": "infinite", "two_sided": true,
              "separate_specular": true, "cull": "back", "flat_point": "provoking"}
})");
  EXPECT_EQ(f.options.shading, ShadingMode::kGouraud);
  EXPECT_EQ(f.options.reflection, Reflection::kPhong);
  EXPECT_EQ(f.options.viewer, Viewer::kInfinite);
  EXPECT_TRUE(f.options.two_sided);
  EXPECT_TRUE(f.options.separate_specular);
  EXPECT_EQ(f.options.cull, CullMode::kBack);
  EXPECT_EQ(f.options.flat_point, FlatPoint::kProvokingVertex);
}

TEST(SceneFileKeys, EveryShadingValue) {
  auto shading = [](const std::string& body) { return parse(R"({"shading": {)" + body + "}}").options; };
  EXPECT_EQ(shading(R"("mode": "flat")").shading, ShadingMode::kFlat);
  EXPECT_EQ(shading(R"("mode": "gouraud")").shading, ShadingMode::kGouraud);
  EXPECT_EQ(shading(R"("mode": "phong")").shading, ShadingMode::kPhong);
  EXPECT_EQ(shading(R"("reflection": "phong")").reflection, Reflection::kPhong);
  EXPECT_EQ(shading(R"("reflection": "blinn-phong")").reflection, Reflection::kBlinnPhong);
  EXPECT_EQ(shading(R"("viewer": "local")").viewer, Viewer::kLocal);
  EXPECT_EQ(shading(R"("viewer": "infinite")").viewer, Viewer::kInfinite);
  EXPECT_FALSE(shading(R"("two_sided": false)").two_sided);
  EXPECT_FALSE(shading(R"("separate_specular": false)").separate_specular);
  EXPECT_EQ(shading(R"("cull": "none")").cull, CullMode::kNone);
  EXPECT_EQ(shading(R"("cull": "back")").cull, CullMode::kBack);
  EXPECT_EQ(shading(R"("cull": "front")").cull, CullMode::kFront);
  EXPECT_EQ(shading(R"("flat_point": "centroid")").flat_point, FlatPoint::kCentroid);
  EXPECT_EQ(shading(R"("flat_point": "provoking")").flat_point, FlatPoint::kProvokingVertex);
}

TEST(SceneFileKeys, Ambient) {
  EXPECT_EQ(parse(R"({"ambient": [0.1, 0.25, 3]})").scene.ambient, (Vec3{0.1f, 0.25f, 3}));
}

TEST(SceneFileKeys, Lights) {
  const SceneFile f = parse(R"({
  "lights": [
    {"type": "directional", "direction": [-1, -1, -1], "ambient": [0.1, 0.1, 0.1],
     "diffuse": [1, 0.5, 0.25], "specular": [0.5, 0.5, 0.5]},
    {"type": "point", "position": [2, 3, 1], "diffuse": [0.8, 0.8, 0.8], "attenuation": [1, 0, 0.05]},
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 10,
     "attenuation": [0.5, 0.25, 0]}
  ]
})");
  ASSERT_EQ(f.scene.lights.size(), 3u);
  const auto& d = std::get<DirectionalLight>(f.scene.lights[0]);
  EXPECT_EQ(d.direction, (Vec3{-1, -1, -1}));  // where the light travels, as given
  EXPECT_EQ(d.color.ambient, (Vec3{0.1f, 0.1f, 0.1f}));
  EXPECT_EQ(d.color.diffuse, (Vec3{1, 0.5f, 0.25f}));
  EXPECT_EQ(d.color.specular, (Vec3{0.5f, 0.5f, 0.5f}));

  const auto& p = std::get<PointLight>(f.scene.lights[1]);
  EXPECT_EQ(p.position, (Vec3{2, 3, 1}));
  EXPECT_EQ(p.color.diffuse, (Vec3{0.8f, 0.8f, 0.8f}));
  EXPECT_EQ(p.attenuation.constant, 1.0f);
  EXPECT_EQ(p.attenuation.linear, 0.0f);
  EXPECT_EQ(p.attenuation.quadratic, 0.05f);

  const auto& s = std::get<SpotLight>(f.scene.lights[2]);
  EXPECT_EQ(s.position, (Vec3{0, 4, 0}));
  EXPECT_EQ(s.direction, (Vec3{0, -1, 0}));
  EXPECT_EQ(s.cutoff_degrees, 30.0f);
  EXPECT_EQ(s.exponent, 10.0f);
  EXPECT_EQ(s.attenuation.constant, 0.5f);
  EXPECT_EQ(s.attenuation.linear, 0.25f);
  EXPECT_EQ(s.attenuation.quadratic, 0.0f);
}

TEST(SceneFileKeys, LightDefaults) {
  const SceneFile f = parse(R"({
  "lights": [
    {"type": "directional", "direction": [0, -1, 0]},
    {"type": "point", "position": [0, 0, 0]},
    {"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1]}
  ]
})");
  const LightColors defaults;
  for (const Light& l : f.scene.lights) {
    const LightColors& c = std::visit([](const auto& x) -> const LightColors& { return x.color; }, l);
    EXPECT_EQ(c.ambient, (Vec3{0, 0, 0}));
    EXPECT_EQ(c.diffuse, (Vec3{1, 1, 1}));
    EXPECT_EQ(c.specular, (Vec3{1, 1, 1}));
    EXPECT_EQ(c.diffuse, defaults.diffuse);
  }
  const auto& p = std::get<PointLight>(f.scene.lights[1]);
  EXPECT_EQ(p.attenuation.constant, 1.0f);
  EXPECT_EQ(p.attenuation.linear, 0.0f);
  EXPECT_EQ(p.attenuation.quadratic, 0.0f);
  const auto& s = std::get<SpotLight>(f.scene.lights[2]);
  EXPECT_EQ(s.cutoff_degrees, SpotLight{}.cutoff_degrees);  // 45
  EXPECT_EQ(s.exponent, 0.0f);
  EXPECT_EQ(s.attenuation.quadratic, 0.0f);
}

TEST(SceneFileKeys, SpotCutoff180MeansNoCone) {
  const SceneFile f =
      parse(R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "cutoff": 180}]})");
  EXPECT_EQ(std::get<SpotLight>(f.scene.lights[0]).cutoff_degrees, 180.0f);
}

TEST(SceneFileKeys, AttenuationPresets) {
  const SceneFile f = parse(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": "none"},
    {"type": "point", "position": [0, 0, 0], "attenuation": {"linear": 10}},
    {"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "attenuation": {"inverse_square": 4}}
  ]
})");
  const Attenuation none = std::get<PointLight>(f.scene.lights[0]).attenuation;
  EXPECT_EQ(none.constant, 1.0f);
  EXPECT_EQ(none.linear, 0.0f);
  EXPECT_EQ(none.quadratic, 0.0f);
  const Attenuation linear = std::get<PointLight>(f.scene.lights[1]).attenuation;
  EXPECT_EQ(linear.constant, 1.0f);
  EXPECT_EQ(linear.linear, 0.1f);  // 1 / range
  EXPECT_EQ(linear.quadratic, 0.0f);
  const Attenuation square = std::get<SpotLight>(f.scene.lights[2]).attenuation;
  EXPECT_EQ(square.constant, 1.0f);
  EXPECT_EQ(square.linear, 0.0f);
  EXPECT_EQ(square.quadratic, 0.0625f);  // 1 / range^2
}

TEST(SceneFileKeys, NamedAndInlineMaterials) {
  const SceneFile f = parse(R"({
  "materials": {
    "red": {"ambient": [0.2, 0, 0], "diffuse": [0.8, 0.1, 0.1], "specular": [1, 1, 1],
            "shininess": 64, "emission": [0, 0.5, 2]},
    "glass": {"diffuse": [0.1, 0.2, 0.3, 0.4]}
  },
  "objects": [
    {"cube": {}, "material": "red"},
    {"cube": {}, "material": {"diffuse": [0.5, 0.5, 0.5], "shininess": 128}},
    {"cube": {}, "material": "glass", "back_material": "red"},
    {"cube": {}, "back_material": {"emission": [1, 0, 0]}}
  ]
})");
  ASSERT_EQ(f.scene.objects.size(), 4u);
  const Material& red = f.scene.objects[0].material;
  EXPECT_EQ(red.ambient, (Vec3{0.2f, 0, 0}));
  EXPECT_EQ(red.diffuse, (Vec4{0.8f, 0.1f, 0.1f, 1}));
  EXPECT_EQ(red.specular, (Vec3{1, 1, 1}));
  EXPECT_EQ(red.shininess, 64.0f);
  EXPECT_EQ(red.emission, (Vec3{0, 0.5f, 2}));  // values > 1 are allowed
  EXPECT_FALSE(f.scene.objects[0].back_material.has_value());

  const Material& grey = f.scene.objects[1].material;
  EXPECT_EQ(grey.diffuse, (Vec4{0.5f, 0.5f, 0.5f, 1}));
  EXPECT_EQ(grey.shininess, 128.0f);
  EXPECT_EQ(grey.ambient, Material{}.ambient);  // unset keys keep the defaults

  EXPECT_EQ(f.scene.objects[2].material.diffuse, (Vec4{0.1f, 0.2f, 0.3f, 0.4f}));
  ASSERT_TRUE(f.scene.objects[2].back_material.has_value());
  EXPECT_EQ(f.scene.objects[2].back_material->shininess, 64.0f);

  ASSERT_TRUE(f.scene.objects[3].back_material.has_value());
  EXPECT_EQ(f.scene.objects[3].back_material->emission, (Vec3{1, 0, 0}));
}

TEST(SceneFileKeys, MaterialDefaultsAreOpenGls) {
  const SceneFile f = parse(R"({"materials": {"plain": {}}, "objects": [{"cube": {}, "material": "plain"}, {"cube": {}}]})");
  for (const Object& o : f.scene.objects) {
    EXPECT_EQ(o.material.ambient, (Vec3{0.2f, 0.2f, 0.2f}));
    EXPECT_EQ(o.material.diffuse, (Vec4{0.8f, 0.8f, 0.8f, 1}));
    EXPECT_EQ(o.material.specular, (Vec3{0, 0, 0}));
    EXPECT_EQ(o.material.emission, (Vec3{0, 0, 0}));
    EXPECT_EQ(o.material.shininess, 0.0f);
  }
}

TEST(SceneFileKeys, MaterialsMayFollowObjects) {
  const SceneFile f = parse(R"({"objects": [{"cube": {}, "material": "m"}], "materials": {"m": {"shininess": 5}}})");
  EXPECT_EQ(f.scene.objects[0].material.shininess, 5.0f);
}

TEST(SceneFileKeys, Shapes) {
  const SceneFile f = parse(R"({
  "objects": [
    {"sphere": {"radius": 2, "segments": 12, "rings": 5}},
    {"plane": {"size": [10, 4], "divisions": [3, 2]}},
    {"plane": {"size": 6, "divisions": 4}},
    {"cube": {"size": 3}},
    {"cylinder": {"radius": 0.5, "height": 3, "segments": 9}},
    {"cone": {"radius": 1.5, "height": 2.5, "segments": 7}},
    {"torus": {"major_radius": 2, "minor_radius": 0.5, "major_segments": 10, "minor_segments": 6}}
  ]
})");
  ASSERT_EQ(f.scene.objects.size(), 7u);
  EXPECT_TRUE(same_mesh(*f.scene.objects[0].mesh, make_uv_sphere(2, 12, 5)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[1].mesh, make_plane(10, 4, 3, 2)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[2].mesh, make_plane(6, 6, 4, 4)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[3].mesh, make_cube(3)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[4].mesh, make_cylinder(0.5f, 3, 9)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[5].mesh, make_cone(1.5f, 2.5f, 7)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[6].mesh, make_torus(2, 0.5f, 10, 6)));
}

TEST(SceneFileKeys, ShapeDefaults) {
  const SceneFile f = parse(R"({
  "objects": [
    {"sphere": {}}, {"sphere": {"segments": 10}}, {"plane": {}}, {"cube": {}},
    {"cylinder": {}}, {"cone": {}}, {"torus": {}}
  ]
})");
  ASSERT_EQ(f.scene.objects.size(), 7u);
  // Each default shape fills the cube [-1, 1]^3 (the plane its y = 0 square).
  EXPECT_TRUE(same_mesh(*f.scene.objects[0].mesh, make_uv_sphere(1, 32, 16)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[1].mesh, make_uv_sphere(1, 10, 5)));  // rings = segments / 2
  EXPECT_TRUE(same_mesh(*f.scene.objects[2].mesh, make_plane(2, 2, 1, 1)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[3].mesh, make_cube(2)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[4].mesh, make_cylinder(1, 2, 32)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[5].mesh, make_cone(1, 2, 32)));
  EXPECT_TRUE(same_mesh(*f.scene.objects[6].mesh, make_torus(0.75f, 0.25f, 32, 16)));
  for (const Object& o : f.scene.objects) expect_matrix_eq(o.world_from_model, Mat4::identity());
}

TEST(SceneFileKeys, Normals) {
  const SceneFile f = parse(R"({
  "objects": [
    {"sphere": {"segments": 8}, "normals": "flat"},
    {"cube": {}, "normals": "smooth"},
    {"sphere": {"segments": 8}}
  ]
})");
  EXPECT_TRUE(same_mesh(*f.scene.objects[0].mesh, flat(make_uv_sphere(1, 8, 4))));
  EXPECT_TRUE(same_mesh(*f.scene.objects[1].mesh, smooth(make_cube(2))));
  EXPECT_TRUE(same_mesh(*f.scene.objects[2].mesh, make_uv_sphere(1, 8, 4)));
  // Same shape, different normals: two meshes.
  EXPECT_NE(f.scene.objects[0].mesh, f.scene.objects[2].mesh);
}

TEST(SceneFileKeys, IdenticalShapesShareOneMesh) {
  const SceneFile f = parse(R"({"objects": [{"sphere": {"radius": 2}}, {"sphere": {"radius": 2}}, {"sphere": {}}]})");
  EXPECT_EQ(f.scene.objects[0].mesh, f.scene.objects[1].mesh);
  EXPECT_NE(f.scene.objects[0].mesh, f.scene.objects[2].mesh);
}

TEST(SceneFileKeys, TransformIsTranslateRotateScale) {
  const SceneFile f = parse(R"({
  "objects": [
    {"cube": {}, "transform": {"translate": [1, 2, 3], "rotate": [0, 1, 0, 30], "scale": [2, 3, 4]}},
    {"cube": {}, "transform": {"scale": 2}},
    {"cube": {}, "transform": {"rotate": [0, 0, 2, 90]}}
  ]
})");
  const Mat4& m = f.scene.objects[0].world_from_model;
  expect_matrix_eq(m, translate({1, 2, 3}) * rotate(30, {0, 1, 0}) * scale({2, 3, 4}));
  // Scale first: (1,0,0) -> (2,0,0); then 30 degrees about +y (right-handed, x towards
  // -z): (2 cos 30, 0, -2 sin 30) = (1.732, 0, -1); then translate: (2.732, 2, 2).
  const Vec3 p = m.transform_point({1, 0, 0});
  EXPECT_NEAR(p.x, 1 + 2 * std::cos(radians(30)), 1e-5);
  EXPECT_NEAR(p.y, 2, 1e-5);
  EXPECT_NEAR(p.z, 3 - 2 * std::sin(radians(30)), 1e-5);

  expect_matrix_eq(f.scene.objects[1].world_from_model, scale({2, 2, 2}));
  // The axis need not be unit length.
  const Vec3 q = f.scene.objects[2].world_from_model.transform_point({1, 0, 0});
  EXPECT_NEAR(q.x, 0, 1e-6);
  EXPECT_NEAR(q.y, 1, 1e-6);
}

TEST(SceneFileKeys, TransformMatrixIsRowMajor) {
  const SceneFile f = parse(R"({
  "objects": [
    {"cube": {}, "transform": {"matrix": [2, 0, 0, 5,
                                          0, 3, 0, 6,
                                          0, 0, 4, 7,
                                          0, 0, 0, 1]}}
  ]
})");
  const Mat4& m = f.scene.objects[0].world_from_model;
  EXPECT_EQ(m.transform_point({0, 0, 0}), (Vec3{5, 6, 7}));  // the last column translates
  EXPECT_EQ(m.transform_point({1, 1, 1}), (Vec3{7, 9, 11}));
  const float rows[16] = {2, 0, 0, 5, 0, 3, 0, 6, 0, 0, 4, 7, 0, 0, 0, 1};
  expect_matrix_eq(m, Mat4::from_row_major(rows));
}

TEST(SceneFileKeys, NegativeScaleMirrors) {
  const SceneFile f = parse(R"({"objects": [{"cube": {}, "transform": {"scale": [-1, 1, 1]}}]})");
  EXPECT_EQ(f.scene.objects[0].world_from_model.transform_point({1, 0, 0}), (Vec3{-1, 0, 0}));
}

// ---------------------------------------------------------------------------------
// Defaults

TEST(SceneFileDefaults, EmptyObject) {
  const SceneFile f = parse("{}");
  const RenderOptions defaults;
  EXPECT_EQ(f.options.width, 960);  // the file format's default, not RenderOptions'
  EXPECT_EQ(f.options.height, 540);
  EXPECT_EQ(f.options.shading, defaults.shading);
  EXPECT_EQ(f.options.shading, ShadingMode::kPhong);
  EXPECT_EQ(f.options.reflection, Reflection::kBlinnPhong);
  EXPECT_EQ(f.options.viewer, Viewer::kLocal);
  EXPECT_EQ(f.options.flat_point, FlatPoint::kCentroid);
  EXPECT_FALSE(f.options.two_sided);
  EXPECT_FALSE(f.options.separate_specular);
  EXPECT_EQ(f.options.cull, CullMode::kNone);
  EXPECT_EQ(f.options.background, (Vec4{0, 0, 0, 1}));
  EXPECT_EQ(f.options.gamma, Gamma::kLinear);
  EXPECT_EQ(f.options.format, defaults.format);
  EXPECT_EQ(f.options.threads, defaults.threads);

  const Camera camera;
  EXPECT_EQ(f.scene.camera.projection, Projection::kPerspective);
  EXPECT_EQ(f.scene.camera.position, camera.position);
  EXPECT_EQ(f.scene.camera.target, camera.target);
  EXPECT_EQ(f.scene.camera.up, camera.up);
  EXPECT_EQ(f.scene.camera.fov_y_degrees, 45.0f);
  EXPECT_EQ(f.scene.camera.near_plane, 0.1f);
  EXPECT_EQ(f.scene.camera.far_plane, 100.0f);
  EXPECT_EQ(f.scene.camera.height, camera.height);

  EXPECT_EQ(f.scene.ambient, (Vec3{0.2f, 0.2f, 0.2f}));
  EXPECT_TRUE(f.scene.lights.empty());
  EXPECT_TRUE(f.scene.objects.empty());
}

TEST(SceneFileDefaults, EmptySections) {
  const SceneFile f = parse(R"({"image": {}, "camera": {}, "shading": {}, "lights": [], "materials": {}, "objects": []})");
  EXPECT_EQ(f.options.width, 960);
  EXPECT_EQ(f.options.height, 540);
  EXPECT_EQ(f.scene.camera.position, Camera{}.position);
}

TEST(SceneFileDefaults, OrthographicCameraHeight) {
  EXPECT_EQ(parse(R"({"camera": {"type": "orthographic"}})").scene.camera.height, 2.0f);
}

// ---------------------------------------------------------------------------------
// Malformed JSON: the position of the syntax error

TEST(SceneFileSyntax, MissingValue) {
  // Line 2: two spaces, "image" at 3..9, ':' 10, ' ' 11, '{' 12, "width" 13..19,
  // ':' 20, ' ' 21, '}' 22.
  EXPECT_TRUE(fails_at(R"({
  "image": {"width": }
})", 2, 22, "syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal"));
}

TEST(SceneFileSyntax, TrailingComma) {
  // '[' at 14, "0.1" at 15, 20, 25, the last ',' at 28 and ']' at 29.
  const InputError e = error_of(R"({
  "ambient": [0.1, 0.1, 0.1,]
})");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 29);
  EXPECT_THAT(e.what(), StartsWith("syntax error"));
  EXPECT_THAT(e.what(), HasSubstr("unexpected ']'"));
}

TEST(SceneFileSyntax, UnterminatedString) {
  // The string opens at column 12; the text ends after 'c' at column 15.
  const InputError e = error_of("{\n  \"image\": \"abc");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 16);
  EXPECT_THAT(e.what(), HasSubstr("missing closing quote"));
}

TEST(SceneFileSyntax, EmptyText) {
  const InputError e = error_of("");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 1);
  EXPECT_THAT(e.what(), HasSubstr("unexpected end of input"));
}

TEST(SceneFileSyntax, TrailingContent) {
  EXPECT_TRUE(fails_at("{}\n{}", 2, 1, "syntax error while parsing value - unexpected '{'; expected end of input"));
}

TEST(SceneFileSyntax, BadLiteral) {
  // "two_sided" at 15..25, ':' 26, ' ' 27, "tru" 28..30, '}' 31: the lexer fails on '}'.
  const InputError e = error_of(R"({
  "shading": {"two_sided": tru}
})");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 31);
  EXPECT_THAT(e.what(), HasSubstr("invalid literal"));
}

TEST(SceneFileSyntax, CommentsAreNotJson) {
  const InputError e = error_of("{\n  // a comment\n}");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
}

TEST(SceneFileSyntax, NumberBeyondDouble) {
  // '[' at 14, 1e400 at 15.
  EXPECT_TRUE(fails_at(R"({
  "ambient": [1e400, 0, 0]
})", 2, 15, "number 1e400 is out of range"));
}

TEST(SceneFileSyntax, ByteOrderMarkAndCrLf) {
  // The BOM is skipped; "\r\n" ends lines. Line 2: "ambient" at 3..11, ':' 12, ' ' 13, 5 at 14.
  EXPECT_TRUE(fails_at("\xEF\xBB\xBF{\r\n  \"ambient\": 5\r\n}", 2, 14,
                       "\"ambient\" must be an RGB array of 3 numbers (got 5)"));
  EXPECT_EQ(parse("\xEF\xBB\xBF{\"ambient\": [1, 1, 1]}").scene.ambient, (Vec3{1, 1, 1}));
}

TEST(SceneFileSyntax, InvalidUtf8IsShownEscaped) {
  // '{' 0, "a" 1..3, ':' 4, ' ' 5, '"' 6, the 0xFF byte at 7 (col 8).
  const InputError e = error_of("{\"a\": \"\xFF\"}");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 8);
  EXPECT_THAT(e.what(), HasSubstr("ill-formed UTF-8 byte"));
  EXPECT_THAT(e.what(), HasSubstr("\\xFF"));
  EXPECT_THAT(e.what(), Not(HasSubstr("\xFF")));
}

TEST(SceneFileSyntax, RootMustBeAnObject) {
  EXPECT_TRUE(fails_at("[1, 2]", 1, 1, "a scene file must be a JSON object (got an array)"));
  EXPECT_TRUE(fails_at("\n  42", 2, 3, "a scene file must be a JSON object (got 42)"));
}

// ---------------------------------------------------------------------------------
// Unknown and duplicate keys

TEST(SceneFileKeysErrors, UnknownKeySuggestsTheClosest) {
  // Line 3: four spaces, "red" at 5..9, ':' 10, ' ' 11, '{' 12, the key at 13.
  EXPECT_TRUE(fails_at(R"({
  "materials": {
    "red": {"difuse": [1, 0, 0]}
  }
})", 3, 13, R"(unknown key "difuse" in material; did you mean "diffuse"?)"));
  EXPECT_TRUE(fails_at(R"({"objets": []})", 1, 2, R"(unknown key "objets" in scene; did you mean "objects"?)"));
  // '{' 0, "camera" 1..8, ':' 9, ' ' 10, '{' 11, "fov" at 12 (col 13).
  EXPECT_TRUE(fails_at(R"({"camera": {"fov": 60}})", 1, 13, R"(unknown key "fov" in camera; did you mean "fov_y"?)"));
  EXPECT_TRUE(fails_at(R"({"objects": [{"cube": {}, "transform": {"rotation": [0, 1, 0, 5]}}]})", 1, 41,
                       R"(unknown key "rotation" in transform; did you mean "rotate"?)"));
  EXPECT_TRUE(fails_at(R"({"shading": {"Mode": "flat"}})", 1, 14, R"(unknown key "Mode" in shading; did you mean "mode"?)"));
}

TEST(SceneFileKeysErrors, UnknownKeyWithoutNearMatchListsTheKeys) {
  EXPECT_TRUE(fails_at(R"({"camera": {"zoom": 2}})", 1, 13,
                       R"(unknown key "zoom" in camera; expected "type", "position", "target", "up", "fov_y", )"
                       R"("height", "near" or "far")"));
}

TEST(SceneFileKeysErrors, ControlCharactersInKeysAreEscaped) {
  // The key holds a newline (written "\n" in the JSON); the message shows it as \u000a.
  EXPECT_THAT(error_of(R"({"a\nb": 1})").what(), StartsWith(R"(unknown key "a\u000ab" in scene)"));
}

TEST(SceneFileKeysErrors, UnknownKeysInEverySection) {
  EXPECT_THAT(error_of(R"({"image": {"widht": 5}})").what(), HasSubstr(R"(in image; did you mean "width"?)"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "point", "positon": [0, 0, 0]}]})").what(),
              HasSubstr(R"(unknown key "positon" in light; did you mean "position"?)"));
  EXPECT_THAT(error_of(R"({"objects": [{"cube": {}, "materail": "x"}]})").what(),
              HasSubstr(R"(in object; did you mean "material"?)"));
  EXPECT_THAT(error_of(R"({"objects": [{"sphere": {"radious": 2}}]})").what(),
              HasSubstr(R"(unknown key "radious" in sphere; did you mean "radius"?)"));
  EXPECT_THAT(error_of(R"({"objects": [{"torus": {"minor": 2}}]})").what(),
              HasSubstr(R"(in torus; did you mean "minor_radius"?)"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "point", "position": [0, 0, 0], "attenuation": {"linar": 5}}]})")
                  .what(),
              HasSubstr(R"(in attenuation; did you mean "linear"?)"));
}

TEST(SceneFileKeysErrors, DuplicateKey) {
  EXPECT_TRUE(fails_at(R"({
  "ambient": [0, 0, 0],
  "ambient": [1, 1, 1]
})", 3, 3, R"(duplicate key "ambient")"));
  // In a nested object, after other keys: four spaces, '{' 5, "sphere" 6..13, ':' 14,
  // ' ' 15, '{' 16, "radius" 17..24, ':' 25, ' ' 26, '1' 27, ',' 28, ' ' 29, the second
  // "radius" at 30.
  EXPECT_TRUE(fails_at(R"({"objects": [
    {"sphere": {"radius": 1, "radius": 2}}
  ]})", 2, 30, R"(duplicate key "radius")"));
}

TEST(SceneFileKeysErrors, LightKeyOfAnotherType) {
  // '{' 5, "type" 6..11, ':' 12, ' ' 13, "point" 14..20, ',' 21, ' ' 22, "position" 23..32,
  // ':' 33, ' ' 34, the array 35..43, ',' 44, ' ' 45, "cutoff" at 46.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "cutoff": 10}
  ]
})", 3, 46, R"("cutoff" does not apply to a point light)"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "directional", "direction": [0, 0, 1], "position": [0, 0, 0]}]})")
                  .what(),
              HasSubstr(R"("position" does not apply to a directional light)"));
}

// ---------------------------------------------------------------------------------
// Wrong types

TEST(SceneFileTypes, WrongTypes) {
  // '{' 12, "width" 13..19, ':' 20, ' ' 21, the value at 22.
  EXPECT_TRUE(fails_at(R"({
  "image": {"width": "960"}
})", 2, 22, R"("width" must be a number (got "960"))"));
  EXPECT_TRUE(fails_at(R"({
  "image": {"width": 3.5}
})", 2, 22, R"("width" must be an integer (got 3.5))"));
  // '{' 14, "two_sided" 15..25, ':' 26, ' ' 27, the value at 28.
  EXPECT_TRUE(fails_at(R"({
  "shading": {"two_sided": "yes"}
})", 2, 28, R"("two_sided" must be true or false (got "yes"))"));
  // '{' 0, "image" 1..7, ':' 8, ' ' 9, '{' 10, "background" 11..22, ':' 23, ' ' 24, '[' at 25.
  EXPECT_TRUE(fails_at(R"({"image": {"background": [1, 2]}})", 1, 26,
                       R"("background" must be an RGB or RGBA array of 3 or 4 numbers (got an array of 2))"));
  // '[' 12, '0' 13, ',' 14, ' ' 15, "x" at 16.
  EXPECT_TRUE(fails_at(R"({"ambient": [0, "x", 0]})", 1, 17,
                       R"("ambient" must be an RGB array of 3 numbers (got "x" at index 1))"));
  EXPECT_TRUE(fails_at(R"({"image": null})", 1, 11, R"("image" must be an object (got null))"));
  EXPECT_TRUE(fails_at(R"({"lights": {}})", 1, 12, R"("lights" must be an array (got an object))"));
  EXPECT_TRUE(fails_at(R"({"objects": [true]})", 1, 14, R"(each of "objects" must be an object (got true))"));
  EXPECT_TRUE(fails_at(R"({"lights": [[]]})", 1, 13, R"(each of "lights" must be an object (got an array))"));
  EXPECT_TRUE(fails_at(R"({"materials": {"m": 3}})", 1, 21, R"("m" must be a material object (got 3))"));
  EXPECT_TRUE(fails_at(R"({"objects": [{"cube": 2}]})", 1, 23, R"("cube" must be an object (got 2))"));
  // "material" at 26..35, ':' 36, ' ' 37, the value at 38.
  EXPECT_TRUE(fails_at(R"({"objects": [{"cube": {}, "material": 7}]})", 1, 39,
                       R"("material" must be a material name or a material object (got 7))"));
}

TEST(SceneFileTypes, EnumerationValues) {
  // '{' 12, "mode" 13..18, ':' 19, ' ' 20, the value at 21.
  EXPECT_TRUE(fails_at(R"({"shading": {"mode": "phnog"}})", 1, 22,
                       R"("mode" must be "flat", "gouraud" or "phong" (got "phnog"))"));
  EXPECT_THAT(error_of(R"({"image": {"gamma": 2.2}})").what(), HasSubstr(R"("gamma" must be "linear" or "srgb" (got 2.2))"));
  EXPECT_THAT(error_of(R"({"camera": {"type": "fisheye"}})").what(),
              HasSubstr(R"("type" must be "perspective" or "orthographic" (got "fisheye"))"));
  EXPECT_THAT(error_of(R"({"shading": {"cull": "both"}})").what(),
              HasSubstr(R"("cull" must be "none", "back" or "front")"));
  EXPECT_THAT(error_of(R"({"shading": {"reflection": "blinn"}})").what(),
              HasSubstr(R"("reflection" must be "phong" or "blinn-phong")"));
  EXPECT_THAT(error_of(R"({"shading": {"viewer": "far"}})").what(),
              HasSubstr(R"("viewer" must be "local" or "infinite")"));
  EXPECT_THAT(error_of(R"({"shading": {"flat_point": "first"}})").what(),
              HasSubstr(R"("flat_point" must be "centroid" or "provoking")"));
  // '{' 5, "cube" 6..11, ':' 12, ' ' 13, "{}" 14..15, ',' 16, ' ' 17, "normals" 18..26, ':' 27,
  // ' ' 28, the value at 29.
  EXPECT_TRUE(fails_at(R"({"objects": [
    {"cube": {}, "normals": "smoth"}
  ]})", 2, 29, R"("normals" must be "flat" or "smooth" (got "smoth"))"));
}

// ---------------------------------------------------------------------------------
// Out-of-range values

TEST(SceneFileRanges, ImageSize) {
  EXPECT_TRUE(fails_at(R"({
  "image": {"width": 0}
})", 2, 22, R"("width" must be between 1 and 16384 (got 0))"));
  // '{' 12, "height" 13..20, ':' 21, ' ' 22, the value at 23.
  EXPECT_TRUE(fails_at(R"({
  "image": {"height": 16385}
})", 2, 23, R"("height" must be between 1 and 16384 (got 16385))"));
  EXPECT_EQ(parse(R"({"image": {"width": 16384, "height": 1}})").options.width, kMaxImageSide);
}

TEST(SceneFileRanges, Colours) {
  // Line 3: '{' 12, "diffuse" 13..21, ':' 22, ' ' 23, '[' 24, 0.5 at 25..27, ',' 28,
  // ' ' 29, -0.5 at 30.
  EXPECT_TRUE(fails_at(R"({
  "materials": {
    "red": {"diffuse": [0.5, -0.5, 0]}
  }
})", 3, 30, R"("diffuse" components must be >= 0 (got -0.5))"));
  // '[' 24, then 1 at 25, 28, 31 and the alpha at 34.
  EXPECT_TRUE(fails_at(R"({
  "materials": {
    "red": {"diffuse": [1, 1, 1, 2]}
  }
})", 3, 34, R"("diffuse" alpha must be between 0 and 1 (got 2))"));
  EXPECT_THAT(error_of(R"({"materials": {"m": {"specular": [1, 1, 1, 1]}}})").what(),
              HasSubstr(R"("specular" must be an RGB array of 3 numbers (got an array of 4))"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "point", "position": [0, 0, 0], "diffuse": [-1, 0, 0]}]})").what(),
              HasSubstr(R"("diffuse" components must be >= 0 (got -1))"));
  EXPECT_THAT(error_of(R"({"image": {"background": [0, 0, 0, -0.5]}})").what(),
              HasSubstr(R"("background" alpha must be between 0 and 1 (got -0.5))"));
}

TEST(SceneFileRanges, NumbersBeyondFloat) {
  // '[' 12, '0' 13, ',' 14, ' ' 15, 1e39 at 16 (col 17).
  EXPECT_TRUE(fails_at(R"({"ambient": [0, 1e39, 0]})", 1, 17, R"("ambient" is out of the float range (got 1e+39))"));
  EXPECT_THAT(error_of(R"({"camera": {"far": -1e300}})").what(), HasSubstr("out of the float range"));
}

TEST(SceneFileRanges, Shininess) {
  // Line 3: '{' 12, "shininess" 13..23, ':' 24, ' ' 25, the value at 26.
  EXPECT_TRUE(fails_at(R"({
  "materials": {
    "red": {"shininess": 200}
  }
})", 3, 26, R"("shininess" must be between 0 and 128 (got 200))"));
  EXPECT_THAT(error_of(R"({"materials": {"m": {"shininess": -1}}})").what(),
              HasSubstr(R"("shininess" must be between 0 and 128 (got -1))"));
}

TEST(SceneFileRanges, SpotCutoffAndExponent) {
  // Line 4: five spaces, "cutoff" 6..13, ':' 14, ' ' 15, the value at 16.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0],
     "cutoff": 120}
  ]
})", 4, 16, R"("cutoff" must be between 0 and 90, or 180 (got 120))"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0],
     "cutoff": -5}
  ]
})", 4, 16, R"("cutoff" must be between 0 and 90, or 180 (got -5))"));
  // "exponent" 6..15, ':' 16, ' ' 17, the value at 18.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0],
     "exponent": 129}
  ]
})", 4, 18, R"("exponent" must be between 0 and 128 (got 129))"));
}

TEST(SceneFileRanges, Attenuation) {
  // Line 3: "attenuation" at 46..58, ':' 59, ' ' 60, '[' 61, '1' 62, ',' 63, ' ' 64, -1 at 65.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": [1, -1, 0]}
  ]
})", 3, 65, R"("attenuation" coefficients must be >= 0 (got -1))"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": [0, 0, 0]}
  ]
})", 3, 61, R"("attenuation" must not be all zero)"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": "quadratic"}
  ]
})", 3, 61,
                       R"("attenuation" must be [k0, k1, k2], "none", {"linear": range} or )"
                       R"({"inverse_square": range} (got "quadratic"))"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": {"linear": 1, "inverse_square": 2}}
  ]
})", 3, 61, R"("attenuation" needs exactly one of "linear" or "inverse_square")"));
  // '{' 61, "linear" 62..69, ':' 70, ' ' 71, the value at 72.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "attenuation": {"linear": 0}}
  ]
})", 3, 72, R"("linear" must be positive (got 0))"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "point", "position": [0, 0, 0], "attenuation": {"inverse_square": 1e-30}}]})")
                  .what(),
              HasSubstr(R"("inverse_square" range is too small (got 1e-30))"));
}

TEST(SceneFileRanges, ZeroLengthDirection) {
  // '{' 5, "type" 6..11, ':' 12, ' ' 13, "directional" 14..26, ',' 27, ' ' 28,
  // "direction" 29..39, ':' 40, ' ' 41, '[' at 42.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "directional", "direction": [0, 0, 0]}
  ]
})", 3, 42, R"("direction" must not be zero-length)"));
  EXPECT_THAT(error_of(R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, 1e-30, 0]}]})").what(),
              HasSubstr(R"("direction" is too short or too long to normalize)"));
}

TEST(SceneFileRanges, Camera) {
  // Line 2: "camera" 3..10, ':' 11, ' ' 12, '{' 13, "type" 14..19, ':' 20, ' ' 21,
  // "orthographic" 22..35, ',' 36, ' ' 37, "fov_y" at 38.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"type": "orthographic", "fov_y": 30}
})", 2, 38, R"("fov_y" applies only to a perspective camera)"));
  EXPECT_TRUE(fails_at(R"({
  "camera": {"height": 4}
})", 2, 14, R"("height" applies only to an orthographic camera)"));
  // "fov_y" 14..20, ':' 21, ' ' 22, the value at 23.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"fov_y": 180}
})", 2, 23, R"("fov_y" must be greater than 0 and less than 180 (got 180))"));
  EXPECT_TRUE(fails_at(R"({
  "camera": {"fov_y": 0}
})", 2, 23, R"("fov_y" must be greater than 0 and less than 180 (got 0))"));
  // "near" 14..19, ':' 20, ' ' 21, the value at 22.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"near": 0}
})", 2, 22, R"("near" must be positive (got 0))"));
  // ... '1' 22, ',' 23, ' ' 24, "far" 25..29, ':' 30, ' ' 31, 0.5 at 32.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"near": 1, "far": 0.5}
})", 2, 32, R"("far" must be greater than "near" (got 0.5, near 1))"));
  EXPECT_TRUE(fails_at(R"({
  "camera": {"near": 200}
})", 2, 22, R"("near" must be less than "far" (got 200, far 100))"));
  EXPECT_TRUE(fails_at(R"({
  "camera": {"type": "orthographic", "height": -2}
})", 2, 48, R"("height" must be positive (got -2))"));
}

TEST(SceneFileRanges, CameraUpAndTarget) {
  // "position" 14..23, ':' 24, ' ' 25, the array 26..34, ',' 35, ' ' 36, "up" 37..40,
  // ':' 41, ' ' 42, '[' at 43.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"position": [0, 5, 0], "up": [0, 2, 0]}
})", 2, 43, R"("up" must not be zero or parallel to the view direction (from "position" to "target"))"));
  EXPECT_TRUE(fails_at(R"({
  "camera": {"position": [0, 5, 0], "up": [0, 0, 0]}
})", 2, 43, R"("up" must not be zero or parallel to the view direction (from "position" to "target"))"));
  // Looking straight down with the default up: reported at "position" (no "target").
  EXPECT_TRUE(fails_at(R"({
  "camera": {"position": [0, 5, 0]}
})", 2, 26, R"(the view direction is parallel to the default "up" [0, 1, 0]; give the camera an "up")"));
  // "target" 37..44, ':' 45, ' ' 46, '[' at 47.
  EXPECT_TRUE(fails_at(R"({
  "camera": {"position": [1, 2, 3], "target": [1, 2, 3]}
})", 2, 47, R"(camera "target" must differ from "position" (both are [1, 2, 3]))"));
}

TEST(SceneFileRanges, ShapeSizesAndCounts) {
  // Line 3: '{' 5, "sphere" 6..13, ':' 14, ' ' 15, '{' 16, "radius" 17..24, ':' 25,
  // ' ' 26, -1 at 27.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"sphere": {"radius": -1}}
  ]
})", 3, 27, R"("radius" must be positive (got -1))"));
  // "segments" 17..26, ':' 27, ' ' 28, the value at 29.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"sphere": {"segments": 2}}
  ]
})", 3, 29, R"("segments" must be between 3 and 67108864 (got 2))"));
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"sphere": {"segments": 8.5}}
  ]
})", 3, 29, R"("segments" must be an integer (got 8.5))"));
  // '{' 5, "plane" 6..12, ':' 13, ' ' 14, '{' 15, "divisions" 16..26, ':' 27, ' ' 28,
  // '[' 29, '4' 30, ',' 31, ' ' 32, '0' at 33.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"plane": {"divisions": [4, 0]}}
  ]
})", 3, 33, R"("divisions" must be between 1 and 67108864 (got 0))"));
  EXPECT_THAT(error_of(R"({"objects": [{"plane": {"size": [1, 2, 3]}}]})").what(),
              HasSubstr(R"("size" must be a number or an array [x, z] of 2 numbers (got an array))"));
  EXPECT_THAT(error_of(R"({"objects": [{"cube": {"size": 0}}]})").what(), HasSubstr(R"("size" must be positive (got 0))"));
  EXPECT_THAT(error_of(R"({"objects": [{"torus": {"minor_segments": 1}}]})").what(),
              HasSubstr(R"("minor_segments" must be between 3 and 67108864 (got 1))"));
  EXPECT_THAT(error_of(R"({"objects": [{"cone": {"height": -3}}]})").what(),
              HasSubstr(R"("height" must be positive (got -3))"));
  EXPECT_THAT(error_of(R"({"objects": [{"cylinder": {"segments": 1e9}}]})").what(),
              HasSubstr(R"("segments" must be between 3 and 67108864 (got 1000000000))"));
}

TEST(SceneFileRanges, ShapeFunctionErrorsAreReportedAtTheShape) {
  // make_uv_sphere refuses more than 2^26 vertices; the error names the sphere, whose
  // '{' is at column 16.
  const InputError e = error_of(R"({
  "objects": [
    {"sphere": {"segments": 20000, "rings": 20000}}
  ]
})");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 16);
  EXPECT_THAT(e.what(), StartsWith(R"("sphere": segments 20000 and rings 20000 would make )"));
}

TEST(SceneFileRanges, Transform) {
  // Line 3: '{' 5, "cube" 6..11, ':' 12, ' ' 13, "{}" 14..15, ',' 16, ' ' 17,
  // "transform" 18..28, ':' 29, ' ' 30, '{' 31, "scale" 32..38, ':' 39, ' ' 40, '2' 41,
  // ',' 42, ' ' 43, "matrix" at 44.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"scale": 2, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}}
  ]
})", 3, 44, R"("matrix" cannot be combined with "translate", "rotate" or "scale")"));
  // Here "translate" comes second: "matrix" 32..39, ':' 40, ' ' 41, the array 42..77
  // ('[', four groups of 7 characters with ", " between them, ']'), ',' 78, ' ' 79,
  // "translate" at 80.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "translate": [0, 0, 0]}}
  ]
})", 3, 80, R"("matrix" cannot be combined with "translate", "rotate" or "scale")"));
  // "matrix" 32..39, ':' 40, ' ' 41, '[' at 42.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]}}
  ]
})", 3, 42, R"("matrix" is singular)"));
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0]}}
  ]
})", 3, 42, R"("matrix" must be an array of 16 numbers (row-major) (got an array of 15))"));
  // Nearly flat: the third column (1, 1, 1e-9) lies within 1e-9 of the plane of the
  // first two, so |det| / (product of column lengths) = 1e-9 / sqrt(2), below 1e-7.
  EXPECT_THAT(error_of(R"({"objects": [{"cube": {}, "transform": {"matrix": [1,0,1,0, 0,1,1,0, 0,0,1e-9,0, 0,0,0,1]}}]})")
                  .what(),
              HasSubstr(R"("matrix" is singular)"));
  // A tiny but well-shaped scale is not singular: the measure ignores column lengths.
  EXPECT_NO_THROW(parse(R"({"objects": [{"cube": {}, "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1e-9,0, 0,0,0,1]}}]})"));
  EXPECT_THAT(error_of(R"({"objects": [{"cube": {}, "transform": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 1e39,0,0,1]}}]})")
                  .what(),
              HasSubstr(R"("matrix" is out of the float range (got 1e+39))"));
  // "scale" 32..38, ':' 39, ' ' 40, the value at 41.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"scale": 0}}
  ]
})", 3, 41, R"("scale" must not be zero)"));
  // '[' 41, '1' 42, ',' 43, ' ' 44, '0' at 45.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"scale": [1, 0, 1]}}
  ]
})", 3, 45, R"("scale" components must not be zero)"));
  // "rotate" 32..39, ':' 40, ' ' 41, '[' at 42.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"rotate": [0, 0, 0, 30]}}
  ]
})", 3, 42, R"("rotate" axis must not be zero-length)"));
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"cube": {}, "transform": {"rotate": [0, 1, 0]}}
  ]
})", 3, 42, R"("rotate" must be an array [x, y, z, degrees] of 4 numbers (got an array of 3))"));
}

// ---------------------------------------------------------------------------------
// Missing keys, shapes and names

TEST(SceneFileMissing, LightKeysAtTheLight) {
  // The light's '{' is at line 3, column 5.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "spot", "position": [0, 4, 0]}
  ]
})", 3, 5, R"(a spot light needs "direction")"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "spot", "direction": [0, -1, 0]}
  ]
})", 3, 5, R"(a spot light needs "position")"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point"}
  ]
})", 3, 5, R"(a point light needs "position")"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "directional", "diffuse": [1, 1, 1]}
  ]
})", 3, 5, R"(a directional light needs "direction")"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"direction": [0, -1, 0]}
  ]
})", 3, 5, R"(light has no "type" ("directional", "point" or "spot"))"));
  // '{' 5, "type" 6..11, ':' 12, ' ' 13, the value at 14.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "sun"}
  ]
})", 3, 14, R"("type" must be "directional", "point" or "spot" (got "sun"))"));
}

TEST(SceneFileMissing, ObjectShape) {
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"material": {"diffuse": [1, 0, 0]}}
  ]
})", 3, 5,
                       R"(object has no shape; give one of "mesh", "sphere", "plane", "cube", "cylinder", )"
                       R"("cone" or "torus")"));
  // '{' 5, "sphere" 6..13, ':' 14, ' ' 15, "{}" 16..17, ',' 18, ' ' 19, "cube" at 20.
  EXPECT_TRUE(fails_at(R"({
  "objects": [
    {"sphere": {}, "cube": {}}
  ]
})", 3, 20, R"(an object has exactly one shape (got "sphere" and "cube"))"));
}

TEST(SceneFileMissing, UnknownMaterial) {
  // Line 4: '{' 5, "cube" 6..11, ':' 12, ' ' 13, "{}" 14..15, ',' 16, ' ' 17,
  // "material" 18..27, ':' 28, ' ' 29, the name at 30.
  EXPECT_TRUE(fails_at(R"({
  "materials": {"blue": {}},
  "objects": [
    {"cube": {}, "material": "bleu"}
  ]
})", 4, 30, R"(unknown material "bleu"; did you mean "blue"?)"));
  // '{' 13, "cube" 14..19, ':' 20, ' ' 21, "{}" 22..23, ',' 24, ' ' 25, "material" 26..35,
  // ':' 36, ' ' 37, the name at 38.
  EXPECT_TRUE(fails_at(R"({"objects": [{"cube": {}, "material": "red"}]})", 1, 39,
                       R"(unknown material "red" (the scene has no "materials"))"));
  EXPECT_THAT(error_of(R"({"materials": {"red": {}}, "objects": [{"cube": {}, "back_material": "green"}]})").what(),
              HasSubstr(R"(unknown material "green")"));
  EXPECT_THAT(error_of(R"({"materials": {"": {}}})").what(), HasSubstr("a material name must not be empty"));
}

// ---------------------------------------------------------------------------------
// Limits

TEST(SceneFileLimits, Nesting) {
  // '{' is level 1; the 64 '[' start at offset 6 and the 64th (level 65) is at offset 69.
  const std::string deep = R"({"a": )" + std::string(64, '[') + std::string(64, ']') + "}";
  EXPECT_TRUE(fails_at(deep, 1, 70, "arrays and objects are nested deeper than 64 levels"));
  // 64 levels parse; the scene then refuses the unknown key.
  const std::string ok = R"({"a": )" + std::string(63, '[') + std::string(63, ']') + "}";
  EXPECT_TRUE(fails_at(ok, 1, 2, R"(unknown key "a" in scene; expected "image", "camera", "shading", "ambient", )"
                                 R"("lights", "materials" or "objects")"));
}

TEST(SceneFileLimits, Lights) {
  // One light per line from line 2, so light n (1-based) starts at line n + 1, column 1.
  auto lights = [](std::size_t n) {
    std::string text = "{\"lights\": [\n";
    for (std::size_t i = 0; i < n; ++i)
      text += std::string(i ? ",\n" : "") + R"({"type": "point", "position": [0, 0, 0]})";
    return text + "\n]}";
  };
  EXPECT_EQ(parse(lights(kMaxSceneLights)).scene.lights.size(), kMaxSceneLights);
  EXPECT_TRUE(fails_at(lights(kMaxSceneLights + 1), 4098, 1, "more than 4096 lights"));
}

TEST(SceneFileLimits, Objects) {
  std::string text = "{\"objects\": [\n";
  for (std::size_t i = 0; i <= kMaxSceneObjects; ++i) text += std::string(i ? ",\n" : "") + R"({"cube": {}})";
  text += "\n]}";
  EXPECT_TRUE(fails_at(text, 100002, 1, "more than 100000 objects"));
}

TEST(SceneFileLimits, TextSize) {
  const std::string big(kMaxSceneFileBytes + 1, ' ');
  const InputError e = error_of(big);
  EXPECT_EQ(e.file(), kName);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(std::string(e.what()), "scene file is larger than 64 MiB (67108865 bytes)");
}

TEST(SceneFileLimits, ValueCount) {
  // 2^23 values at most; the root array is the first, so element 2^23 - 1 is one too
  // many. Element i sits at offset 1 + 2 i.
  const std::size_t n = std::size_t{1} << 23;
  std::string text = "[";
  for (std::size_t i = 0; i < n; ++i) text += i ? ",0" : "0";
  text += "]";
  EXPECT_TRUE(fails_at(text, 1, static_cast<int>(2 * (n - 1) + 2), "more than 8388608 values in the file"));
}

// ---------------------------------------------------------------------------------
// Mesh paths (loading itself is tested in scene_mesh_test)

TEST(SceneFileMesh, RelativePathsResolveAgainstBaseDir) {
  // '{' 13, "mesh" 14..19, ':' 20, ' ' 21, the path at 22 (col 23).
  const InputError e = error_of(R"({"objects": [{"mesh": "models/missing.obj"}]})", "scene.json", "/no/such/dir");
  EXPECT_EQ(e.file(), "scene.json");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 23);
  EXPECT_THAT(e.what(), StartsWith(R"(cannot load mesh "models/missing.obj": )"));
  EXPECT_THAT(e.what(), HasSubstr("/no/such/dir/models/missing.obj"));
}

TEST(SceneFileMesh, AbsolutePathsStayAbsolute) {
  const InputError e = error_of(R"({"objects": [{"mesh": "/elsewhere/m.obj"}]})", "scene.json", "/no/such/dir");
  EXPECT_THAT(e.what(), HasSubstr("/elsewhere/m.obj"));
  EXPECT_THAT(e.what(), Not(HasSubstr("/no/such/dir")));
}

TEST(SceneFileMesh, PathMustBeAString) {
  EXPECT_TRUE(fails_at(R"({"objects": [{"mesh": 3}]})", 1, 23, R"("mesh" must be a string (got 3))"));
  EXPECT_TRUE(fails_at(R"({"objects": [{"mesh": ""}]})", 1, 23, R"("mesh" must not be empty)"));
}

// ---------------------------------------------------------------------------------
// Files

TEST(SceneFileLoad, FullExampleParsesAndRenders) {
  SceneFile f = load_scene_file(kData + "full.json");
  EXPECT_EQ(f.options.width, 960);
  EXPECT_EQ(f.options.height, 540);
  EXPECT_EQ(f.scene.lights.size(), 3u);
  ASSERT_EQ(f.scene.objects.size(), 2u);
  EXPECT_EQ(f.scene.objects[0].material.shininess, 64.0f);
  EXPECT_EQ(f.scene.objects[1].material.diffuse, (Vec4{0.5f, 0.5f, 0.5f, 1}));

  f.options.width = 64;
  f.options.height = 36;
  Image image;
  ASSERT_NO_THROW(image = render(f.scene, f.options));
  ASSERT_EQ(image.width(), 64);
  ASSERT_EQ(image.height(), 36);
  int lit = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (!(image.pixel(x, y) == f.options.background)) ++lit;
  // The sphere (radius 1 at distance ~6.3 with a 45 degree field of view) and the plane
  // below it cover a good part of the frame.
  EXPECT_GT(lit, 64 * 36 / 10);
}

TEST(SceneFileLoad, InlineFullExampleRenders) {
  SceneFile f = parse(R"({
  "image":   {"width": 960, "height": 540, "background": [0, 0, 0], "gamma": "linear"},
  "camera":  {"type": "perspective", "position": [0, 2, 6], "target": [0, 0, 0], "up": [0, 1, 0],
              "fov_y": 45, "near": 0.1, "far": 100},
  "shading": {"mode": "phong", "reflection": "blinn-phong", "viewer": "local", "two_sided": false},
  "ambient": [0.1, 0.1, 0.1],
  "lights": [
    {"type": "directional", "direction": [-1, -1, -1], "diffuse": [1, 1, 1], "specular": [1, 1, 1]},
    {"type": "point", "position": [2, 3, 1], "diffuse": [0.8, 0.8, 0.8], "attenuation": [1, 0, 0.05]},
    {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "cutoff": 30, "exponent": 10}
  ],
  "materials": {
    "red": {"ambient": [0.2, 0, 0], "diffuse": [0.8, 0.1, 0.1], "specular": [1, 1, 1],
            "shininess": 64, "emission": [0, 0, 0]}
  },
  "objects": [
    {"sphere": {"radius": 1, "segments": 64}, "material": "red",
     "transform": {"translate": [0, 0, 0], "rotate": [0, 1, 0, 30], "scale": 1}},
    {"plane": {"size": [10, 10], "divisions": [16, 16]}, "material": {"diffuse": [0.5, 0.5, 0.5]},
     "transform": {"translate": [0, -1, 0]}},
    {"torus": {}, "transform": {"translate": [2, 0, 0]}, "normals": "flat"}
  ]
})");
  f.options.width = 64;
  f.options.height = 36;
  const Image image = render(f.scene, f.options);
  // The centre pixel sees the red sphere: red dominates.
  const Vec4 centre = image.pixel(32, 18);
  EXPECT_GT(centre.x, centre.y);
  EXPECT_GT(centre.x, centre.z);
  EXPECT_GT(centre.x, 0.1f);
}

TEST(SceneFileLoad, ErrorsNameTheFileAsGiven) {
  const std::string path = kData + "bad_cutoff.json";
  try {
    load_scene_file(path);
    FAIL() << "loaded without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    // Line 5 of the file: six spaces, "cutoff" 7..14, ':' 15, ' ' 16, the value at 17.
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 17);
    EXPECT_EQ(std::string(e.what()), R"("cutoff" must be between 0 and 90, or 180 (got 95))");
  }
}

TEST(SceneFileLoad, MeshPathsResolveAgainstTheFilesFolder) {
  try {
    load_scene_file(kData + "missing_mesh.json");
    FAIL() << "loaded without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_THAT(e.what(), HasSubstr(kData + "models/does_not_exist.obj"));
  }
}

TEST(SceneFileLoad, MissingFile) {
  const std::string path = kData + "no_such_scene.json";
  try {
    load_scene_file(path);
    FAIL() << "loaded without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), StartsWith("cannot read scene file"));
  }
}

TEST(SceneFileLoad, OversizedFileIsRefusedBeforeReading) {
  const std::filesystem::path dir = std::filesystem::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "scene_file_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / "huge.json";
  { std::ofstream(path) << "{}"; }
  std::filesystem::resize_file(path, kMaxSceneFileBytes + 1);  // sparse: costs no disk
  try {
    load_scene_file(path.string());
    FAIL() << "loaded without an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(std::string(e.what()), "scene file is larger than 64 MiB (67108865 bytes)");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace softlight
