// Texture maps from scene files and MTL files: keys, paths relative to the file,
// colour spaces by output gamma, errors with the position of the offending value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"
#include "softlight/png.hpp"
#include "softlight/scene_file.hpp"

namespace {

using namespace softlight;
namespace fs = std::filesystem;

fs::path folder(const std::string& name) {
  const fs::path dir = fs::path(SOFTLIGHT_TEST_OUTPUT_DIR) / "scene_textures" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A 2 x 2 PNG whose every pixel is the 8-bit value v (grey).
void write_grey_png(const fs::path& path, std::uint8_t v) {
  Image im(2, 2, PixelFormat::kRgba8);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) im.set_pixel(x, y, {v / 255.0f, v / 255.0f, v / 255.0f, 1});
  write_png(im, path.string());
}

void spit(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

const char* kScene = R"({
  "materials": {
    "tex": {"diffuse": [1, 1, 1], "diffuse_map": "grey.png", "normal_map": "flat.png",
            "bump_scale": 2, "texture_filter": "nearest", "texture_wrap": "clamp"}
  },
  "objects": [{"sphere": {"radius": 1}, "material": "tex"}]
})";

TEST(SceneTextures, MaterialMapsLoadRelativeToTheSceneFile) {
  const fs::path dir = folder("keys");
  write_grey_png(dir / "grey.png", 188);
  write_grey_png(dir / "flat.png", 128);
  spit(dir / "scene.json", kScene);
  const SceneFile f = load_scene_file((dir / "scene.json").string());
  ASSERT_EQ(f.scene.objects.size(), 1u);
  const MaterialMaps& maps = f.scene.objects[0].maps;
  ASSERT_TRUE(maps.diffuse.on());
  ASSERT_TRUE(maps.normal.on());
  EXPECT_FALSE(maps.bump.on());
  EXPECT_EQ(maps.bump_scale, 2.0f);
  EXPECT_EQ(maps.diffuse.sampler.min_filter, TextureFilter::kNearest);
  EXPECT_EQ(maps.diffuse.sampler.wrap_s, TextureWrap::kClampToEdge);
  // Linear output: the colour map is used as stored.
  EXPECT_FLOAT_EQ(maps.diffuse.texture->level(0).texel(0, 0).x, 188 / 255.0f);
}

TEST(SceneTextures, ColourMapsAreDecodedFromSrgbForAnSrgbOutputAndDataMapsNever) {
  const fs::path dir = folder("srgb");
  write_grey_png(dir / "grey.png", 188);
  write_grey_png(dir / "flat.png", 128);
  spit(dir / "scene.json", kScene);
  for (int pass = 0; pass < 2; ++pass) {
    const SceneFile f = pass == 0 ? load_scene_file((dir / "scene.json").string(), Gamma::kSrgb)
                                  : parse_scene(std::string(kScene).insert(1, R"("image": {"gamma": "srgb"},)"),
                                                "inline", dir.string());
    const MaterialMaps& maps = f.scene.objects[0].maps;
    // sRGB 188/255 = 0.737 decodes to 0.5029 linear.
    EXPECT_NEAR(maps.diffuse.texture->level(0).texel(0, 0).x, 0.5029f, 1e-3f) << pass;
    EXPECT_FLOAT_EQ(maps.normal.texture->level(0).texel(0, 0).x, 128 / 255.0f) << pass;
  }
}

TEST(SceneTextures, MissingOrBadTextureFilesAreErrorsAtTheirValue) {
  const fs::path dir = folder("missing");
  spit(dir / "not_an_image.png", "hello");
  for (const char* file : {"nowhere.png", "not_an_image.png"}) {
    const std::string text = std::string("{\n\"materials\": {\"m\": {\n  \"diffuse_map\": \"") + file +
                             "\"}},\n\"objects\": [{\"sphere\": {}, \"material\": \"m\"}]}";
    try {
      parse_scene(text, "scene.json", dir.string());
      FAIL() << file;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
  try {
    parse_scene(R"({"materials": {"m": {"texture_filter": "cubic"}}})", "scene.json", dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trilinear"), std::string::npos) << e.what();
  }
}

TEST(SceneTextures, MtlMapsReachTheMeshParts) {
  const fs::path dir = folder("mtl");
  write_grey_png(dir / "kd.png", 200);
  write_grey_png(dir / "n.png", 128);
  write_grey_png(dir / "h.png", 50);
  write_grey_png(dir / "ke.png", 10);
  write_grey_png(dir / "d.png", 255);
  write_grey_png(dir / "ks.png", 100);
  spit(dir / "m.mtl",
       "newmtl a\nKd 1 1 1\nmap_Kd kd.png\nmap_Ks ks.png\nmap_Ke ke.png\nmap_d d.png\nnorm n.png\n"
       "bump -bm 3 h.png\n");
  spit(dir / "m.obj",
       "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl a\nf 1/1 2/2 3/3\n");
  const Model model = load_model((dir / "m.obj").string());
  ASSERT_EQ(model.parts.size(), 1u);
  const MaterialMaps maps = load_part_maps(model.parts[0], ColorSpace::kLinear);
  EXPECT_TRUE(maps.diffuse.on() && maps.specular.on() && maps.emission.on() && maps.alpha.on() &&
              maps.normal.on() && maps.bump.on());
  EXPECT_EQ(maps.bump_scale, 3.0f);
  EXPECT_FLOAT_EQ(maps.diffuse.texture->level(0).texel(1, 1).x, 200 / 255.0f);
  EXPECT_FLOAT_EQ(maps.bump.texture->level(0).texel(1, 1).x, 50 / 255.0f);

  // A scene naming the OBJ gets the maps; a missing map file is an error at "mesh".
  spit(dir / "scene.json", "{\"objects\": [\n {\"mesh\": \"m.obj\"}]}");
  const SceneFile f = load_scene_file((dir / "scene.json").string());
  EXPECT_TRUE(f.scene.objects.at(0).maps.diffuse.on());
  fs::remove(dir / "ks.png");
  try {
    load_scene_file((dir / "scene.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("ks.png"), std::string::npos) << e.what();
  }
}

}  // namespace
