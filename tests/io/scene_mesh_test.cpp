// Scene files with "mesh" objects: paths resolve against the scene file's folder, each
// part of the model becomes an object, and mesh errors name both files.
//
// tests/data/scenes/models/two_parts.obj holds two triangles in z = 0, the first with
// material "red" (Kd 1 0 0), the second with "green" (Kd 0 1 0).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "softlight/error.hpp"
#include "softlight/scene.hpp"
#include "softlight/scene_file.hpp"

namespace softlight {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kData = std::string(SOFTLIGHT_SOURCE_DIR) + "/tests/data/scenes/";

SceneFile parse(const std::string& text) { return parse_scene(text, "test.json", kData); }

InputError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without an error";
  return InputError("");
}

TEST(SceneMesh, EachPartIsAnObjectWithItsOwnMaterial) {
  // Loaded from the file, so "models/two_parts.obj" resolves against its folder
  // whatever the working directory is.
  const SceneFile f = load_scene_file(kData + "with_mesh.json");
  ASSERT_EQ(f.scene.objects.size(), 2u);
  EXPECT_EQ(f.scene.objects[0].material.diffuse, (Vec4{1, 0, 0, 1}));
  EXPECT_EQ(f.scene.objects[1].material.diffuse, (Vec4{0, 1, 0, 1}));
  for (const Object& o : f.scene.objects) {
    ASSERT_TRUE(o.mesh);
    EXPECT_EQ(o.mesh->triangle_count(), 1u);
    EXPECT_EQ(o.world_from_model.transform_point({0, 0, 0}), (Vec3{0, 0, -1}));  // the transform applies to all
  }
}

TEST(SceneMesh, ObjectMaterialOverridesEveryPart) {
  const SceneFile f = parse(R"({
  "materials": {"blue": {"diffuse": [0, 0, 1]}},
  "objects": [
    {"mesh": "models/two_parts.obj", "material": "blue", "back_material": {"emission": [1, 1, 0]}}
  ]
})");
  ASSERT_EQ(f.scene.objects.size(), 2u);
  for (const Object& o : f.scene.objects) {
    EXPECT_EQ(o.material.diffuse, (Vec4{0, 0, 1, 1}));
    ASSERT_TRUE(o.back_material.has_value());
    EXPECT_EQ(o.back_material->emission, (Vec3{1, 1, 0}));
  }
}

TEST(SceneMesh, NormalsAreRegeneratedForEveryPart) {
  const SceneFile f = parse(R"({"objects": [{"mesh": "models/two_parts.obj", "normals": "flat"}]})");
  ASSERT_EQ(f.scene.objects.size(), 2u);
  for (const Object& o : f.scene.objects) {
    // Flat: three vertices of its own per triangle, each with the face normal; the
    // triangles are counter-clockwise seen from +z.
    ASSERT_EQ(o.mesh->vertex_count(), 3u);
    for (const Vec3& n : o.mesh->normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
  }
}

TEST(SceneMesh, ObjectsNamingOneFileShareItsMeshes) {
  const SceneFile f = parse(R"({
  "objects": [
    {"mesh": "models/two_parts.obj"},
    {"mesh": "models/two_parts.obj", "transform": {"translate": [5, 0, 0]}},
    {"mesh": "models/two_parts.obj", "normals": "smooth"}
  ]
})");
  ASSERT_EQ(f.scene.objects.size(), 6u);
  EXPECT_EQ(f.scene.objects[0].mesh, f.scene.objects[2].mesh);
  EXPECT_EQ(f.scene.objects[1].mesh, f.scene.objects[3].mesh);
  EXPECT_NE(f.scene.objects[0].mesh, f.scene.objects[4].mesh);  // other normals, other mesh
}

TEST(SceneMesh, MeshErrorsNameBothFiles) {
  // The scene position is the path's (line 1: '{' 13, "mesh" 14..19, ':' 20, ' ' 21, the
  // path at 22, column 23); the message carries the mesh file's own line.
  const InputError e = error_of(R"({"objects": [{"mesh": "models/broken.obj"}]})");
  EXPECT_EQ(e.file(), "test.json");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 23);
  EXPECT_THAT(e.what(), StartsWith(R"(cannot load mesh "models/broken.obj": )"));
  EXPECT_THAT(e.what(), HasSubstr(kData + "models/broken.obj:3"));
}

TEST(SceneMesh, UnsupportedExtension) {
  EXPECT_THAT(error_of(R"({"objects": [{"mesh": "full.json"}]})").what(), HasSubstr("unsupported mesh format"));
}

TEST(SceneMesh, RendersWithTheMesh) {
  SceneFile f = parse(R"({
  "camera": {"position": [1.5, 0.5, 3], "target": [1.5, 0.5, 0]},
  "lights": [{"type": "directional", "direction": [0, 0, -1]}],
  "objects": [{"mesh": "models/two_parts.obj"}]
})");
  f.options.width = 64;
  f.options.height = 36;
  const Image image = render(f.scene, f.options);
  int reddish = 0, greenish = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Vec4 p = image.pixel(x, y);
      reddish += p.x > 0.5f && p.y < 0.5f;
      greenish += p.y > 0.5f && p.x < 0.5f;
    }
  EXPECT_GT(reddish, 0);
  EXPECT_GT(greenish, 0);
}

}  // namespace
}  // namespace softlight
