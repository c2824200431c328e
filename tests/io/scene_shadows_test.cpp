// "shadow" of lights in scene files: true/false or an object, ranges and errors with
// the position of the offending value.
#include <gtest/gtest.h>

#include "softlight/error.hpp"
#include "softlight/scene_file.hpp"

namespace {

using namespace softlight;

SceneFile parse(const std::string& light) {
  return parse_scene("{\"lights\": [\n" + light + "\n]}", "s.json", ".");
}

const Shadow& shadow_of(const SceneFile& f) {
  return std::visit([](const auto& l) -> const Shadow& { return l.shadow; }, f.scene.lights.at(0));
}

TEST(SceneShadows, TrueFalseAndObjects) {
  EXPECT_FALSE(shadow_of(parse(R"({"type": "point", "position": [0, 1, 0]})")).enabled);
  EXPECT_TRUE(shadow_of(parse(R"({"type": "point", "position": [0, 1, 0], "shadow": true})")).enabled);
  EXPECT_FALSE(shadow_of(parse(R"({"type": "point", "position": [0, 1, 0], "shadow": false})")).enabled);
  const Shadow s = shadow_of(parse(
      R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
          "shadow": {"resolution": 512, "bias": 0.01, "slope_bias": 3, "normal_offset": 0.5, "pcf": 5}})"));
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.resolution, 512);
  EXPECT_FLOAT_EQ(s.bias, 0.01f);
  EXPECT_FLOAT_EQ(s.slope_bias, 3.0f);
  EXPECT_FLOAT_EQ(s.normal_offset, 0.5f);
  EXPECT_EQ(s.pcf, 5);
  EXPECT_FALSE(shadow_of(parse(R"({"type": "directional", "direction": [0, -1, 0],
                                   "shadow": {"enabled": false, "resolution": 64}})"))
                   .enabled);
  const SceneFile area = parse(R"({"type": "area", "position": [0, 2, 0], "half_u": [1, 0, 0],
                                   "half_v": [0, 0, 1], "shadow": {"resolution": 128}})");
  EXPECT_TRUE(shadow_of(area).enabled);
}

void expect_error(const std::string& light, int line, const std::string& text) {
  try {
    parse(light);
    FAIL() << light;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(SceneShadows, BadValuesNameTheirPosition) {
  expect_error(R"({"type": "point", "position": [0, 1, 0], "shadow": "yes"})", 2, "shadow");
  expect_error("{\"type\": \"point\", \"position\": [0, 1, 0],\n \"shadow\": {\"pcf\": 4}}", 3, "pcf");
  expect_error("{\"type\": \"point\", \"position\": [0, 1, 0],\n \"shadow\": {\"resolution\": 8}}", 3,
               "resolution");
  expect_error("{\"type\": \"point\", \"position\": [0, 1, 0],\n \"shadow\": {\"resolution\": 9000}}", 3,
               "resolution");
  expect_error("{\"type\": \"point\", \"position\": [0, 1, 0],\n \"shadow\": {\"bias\": -1}}", 3, "bias");
  expect_error("{\"type\": \"point\", \"position\": [0, 1, 0],\n \"shadow\": {\"resoluton\": 64}}", 3,
               "did you mean \"resolution\"");
}

}  // namespace
