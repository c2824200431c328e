// Scene file keys for area lights, global illumination and energy conservation, and the
// lint warnings (docs/scene-format.md). Columns are counted as in scene_file_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "softlight/error.hpp"
#include "softlight/scene_file.hpp"

namespace softlight {
namespace {

constexpr const char* kName = "test.json";

SceneFile parse(const std::string& text) { return parse_scene(text, kName, "/scenes"); }

::testing::AssertionResult fails_at(const std::string& text, int line, int column,
                                    const std::string& message) {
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

TEST(SceneFileAreaLights, RectangleAndDisc) {
  const SceneFile f = parse(R"({
  "lights": [
    {"type": "area", "position": [0, 3, 0], "half_u": [1, 0, 0], "half_v": [0, 0, 0.5],
     "diffuse": [2, 1, 0.5], "attenuation": [0, 0, 1], "samples": [4, 6], "seed": 7},
    {"type": "area", "shape": "disc", "position": [1, 2, 3], "normal": [0, -2, 0], "radius": 0.25,
     "samples": 5}
  ]
})");
  ASSERT_EQ(f.scene.lights.size(), 2u);
  const auto& r = std::get<AreaLight>(f.scene.lights[0]);
  EXPECT_EQ(r.shape, AreaShape::kRectangle);
  EXPECT_EQ(r.center, (Vec3{0, 3, 0}));
  EXPECT_EQ(r.half_u, (Vec3{1, 0, 0}));
  EXPECT_EQ(r.half_v, (Vec3{0, 0, 0.5f}));
  EXPECT_EQ(r.color.diffuse, (Vec3{2, 1, 0.5f}));
  EXPECT_EQ(r.color.specular, (Vec3{1, 1, 1}));  // the light default
  EXPECT_EQ(r.attenuation.quadratic, 1.0f);
  EXPECT_EQ(r.samples_u, 4);
  EXPECT_EQ(r.samples_v, 6);
  EXPECT_EQ(r.seed, 7u);
  const auto& d = std::get<AreaLight>(f.scene.lights[1]);
  EXPECT_EQ(d.shape, AreaShape::kDisc);
  EXPECT_EQ(d.normal, (Vec3{0, -2, 0}));
  EXPECT_EQ(d.radius, 0.25f);
  EXPECT_EQ(d.samples_u, 5);
  EXPECT_EQ(d.samples_v, 5);
  EXPECT_EQ(d.seed, 1u);
}

TEST(SceneFileAreaLights, Errors) {
  // Columns: the offending value (65; the second edge), or the key that does not apply.
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "area", "position": [0, 0, 0], "half_u": [1, 0, 0], "half_v": [0, 0, 1], "samples": 65}
  ]
})",
                       3, 98, R"("samples" must be between 1 and 64 (got 65))"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "area", "position": [0, 0, 0], "half_u": [1, 0, 0], "half_v": [2, 0, 0]}
  ]
})",
                       3, 76, R"("half_u" and "half_v" must be non-zero and not parallel)"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "area", "position": [0, 0, 0], "radius": 1, "half_u": [1, 0, 0], "half_v": [0, 0, 1]}
  ]
})",
                       3, 45, R"("radius" does not apply to a rectangle area light)"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "area", "shape": "disc", "position": [0, 0, 0], "radius": 1}
  ]
})",
                       3, 5, R"(a disc area light needs "normal")"));
  EXPECT_TRUE(fails_at(R"({
  "lights": [
    {"type": "point", "position": [0, 0, 0], "samples": 4}
  ]
})",
                       3, 46, R"("samples" does not apply to a point light)"));
}

TEST(SceneFileGlobalIllumination, KeysAndDefaults) {
  SceneFile f = parse(R"({"global_illumination": {}})");
  EXPECT_TRUE(f.scene.global_illumination.enabled);
  EXPECT_EQ(f.scene.global_illumination.vpl_count, 256);
  EXPECT_EQ(f.scene.global_illumination.clamp, 0.25f);
  EXPECT_FALSE(f.scene.global_illumination.bounce);
  EXPECT_EQ(f.scene.global_illumination.seed, 1u);
  f = parse(R"({"global_illumination": {"enabled": false, "vpl_count": 64, "clamp": 0.5, "bounce": true,
                "seed": 9}})");
  EXPECT_FALSE(f.scene.global_illumination.enabled);
  EXPECT_EQ(f.scene.global_illumination.vpl_count, 64);
  EXPECT_EQ(f.scene.global_illumination.clamp, 0.5f);
  EXPECT_TRUE(f.scene.global_illumination.bounce);
  EXPECT_EQ(f.scene.global_illumination.seed, 9u);
  EXPECT_FALSE(parse("{}").scene.global_illumination.enabled);
  // '{' 1, "global_illumination" 2..22, ':' 23, ' ' 24, '{' 25, "vpl_count" 26..36, ':' 37, value 39.
  EXPECT_TRUE(fails_at(R"({"global_illumination": {"vpl_count": 5000}})", 1, 39,
                       R"("vpl_count" must be between 1 and 4096 (got 5000))"));
  EXPECT_TRUE(
      fails_at(R"({"global_illumination": {"clamp": 0}})", 1, 35, R"("clamp" must be positive (got 0))"));
  EXPECT_TRUE(fails_at(R"({"global_illumination": {"count": 5}})", 1, 26,
                       R"(unknown key "count" in global_illumination; did you mean "vpl_count"?)"));
}

TEST(SceneFileShading, EnergyConserving) {
  EXPECT_FALSE(parse("{}").options.energy_conserving);
  EXPECT_TRUE(parse(R"({"shading": {"energy_conserving": true}})").options.energy_conserving);
}

TEST(SceneFileLint, CleanSceneHasNoWarnings) {
  const SceneFile f = parse(R"({
  "materials": {"red": {"ambient": [0.1, 0.05, 0.05], "diffuse": [0.6, 0.1, 0.1], "specular": [0.3, 0.3, 0.3],
                        "shininess": 32}},
  "lights": [{"type": "point", "position": [0, 4, 0], "diffuse": [5, 5, 5]}],
  "global_illumination": {"bounce": false},
  "objects": [{"sphere": {}, "material": "red"}]
})");
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front().message;
}

TEST(SceneFileLint, MaterialReflectingMoreThanItReceives) {
  // The name "hot" starts at column 17 of line 2; the inline material's key at 16 of line 3.
  // The inline one sums to (1, 1, 1.1): only blue is over.
  const SceneFile f = parse(R"({
  "materials": {"hot": {"ambient": [0.3, 0.1, 0.1], "diffuse": [0.8, 0.5, 0.2], "specular": [0.2, 0.2, 0.2], "shininess": 8}},
  "objects": [{"material": {"diffuse": [1, 1, 1], "ambient": [0, 0, 0.1]}, "cube": {}}]
})");
  ASSERT_EQ(f.warnings.size(), 2u);
  EXPECT_EQ(f.warnings[0].line, 2);
  EXPECT_EQ(f.warnings[0].column, 17);
  EXPECT_EQ(
      f.warnings[0].message,
      R"(material "hot" reflects more light than it receives: ambient + diffuse + specular exceeds 1 in red 1.3)");
  EXPECT_EQ(f.warnings[1].line, 3);
  EXPECT_EQ(f.warnings[1].column, 16);
  EXPECT_EQ(f.warnings[1].message,
            "inline material reflects more light than it receives: ambient + diffuse + specular exceeds 1 in "
            "blue 1.1");
}

TEST(SceneFileLint, SpecularWithShininessZero) {
  const SceneFile f = parse(R"({
  "materials": {"m": {"ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0.2, 0.2, 0.2], "shininess": 0},
                "n": {"ambient": [0, 0, 0], "diffuse": [0.5, 0.5, 0.5], "specular": [0.2, 0.2, 0.2]}}
})");
  ASSERT_EQ(f.warnings.size(), 2u);
  // At the "shininess" key where it is written, else at the material's name.
  EXPECT_EQ(f.warnings[0].line, 2);
  EXPECT_EQ(f.warnings[0].column, 102);
  EXPECT_THAT(f.warnings[0].message,
              ::testing::StartsWith(R"(material "m" has a specular colour with shininess 0)"));
  EXPECT_EQ(f.warnings[1].line, 3);
  EXPECT_EQ(f.warnings[1].column, 17);
}

TEST(SceneFileLint, BounceWithSceneAmbient) {
  SceneFile f = parse(R"({"global_illumination": {"bounce": true}})");
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_EQ(f.warnings[0].column, 26);
  EXPECT_EQ(
      f.warnings[0].message,
      R"("bounce" computes the indirect light that the scene "ambient" (0.2, 0.2, 0.2, the default) already )"
      "stands for: with both, indirect light is counted twice");
  EXPECT_TRUE(parse(R"({"ambient": [0, 0, 0], "global_illumination": {"bounce": true}})").warnings.empty());
  EXPECT_TRUE(parse(R"({"global_illumination": {"bounce": true, "enabled": false}})").warnings.empty());
}

}  // namespace
}  // namespace softlight
