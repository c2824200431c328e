// Texture maps from scene files and MTL files: keys, paths relative to the file,
// colour spaces by output gamma, errors with the position of the offending value.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "softlight/error.hpp"
#include "softlight/mesh_io.hpp"
#include "tools/model_scene.hpp"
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

// A side x side grey PNG of value v: 256 x 256 is about 1.4 MB of texels with mips.
void write_grey_png(const fs::path& path, std::uint8_t v, int side) {
  Image im(side, side, PixelFormat::kRgba8);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) im.set_pixel(x, y, {v / 255.0f, v / 255.0f, v / 255.0f, 1});
  write_png(im, path.string());
}

// Sets SOFTLIGHT_MEMORY_LIMIT (see src/core/memory.hpp) for one scope.
class MemoryLimit {
 public:
  explicit MemoryLimit(std::uint64_t bytes) {
    if (const char* old = std::getenv("SOFTLIGHT_MEMORY_LIMIT")) old_ = old;
    setenv("SOFTLIGHT_MEMORY_LIMIT", std::to_string(bytes).c_str(), 1);
  }
  ~MemoryLimit() {
    if (old_)
      setenv("SOFTLIGHT_MEMORY_LIMIT", old_->c_str(), 1);
    else
      unsetenv("SOFTLIGHT_MEMORY_LIMIT");
  }
  MemoryLimit(const MemoryLimit&) = delete;
  MemoryLimit& operator=(const MemoryLimit&) = delete;

 private:
  std::optional<std::string> old_;
};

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

// One file named by several materials, by several maps of one material, and by
// spellings of its path that differ only lexically is one texture: the scene's
// objects hold the same Texture. Each copy of an 8192 x 8192 map would cost 1.4 GB.
TEST(SceneTextures, OneFileIsOneTextureHoweverItIsNamed) {
  const fs::path dir = folder("shared");
  write_grey_png(dir / "a.png", 100);
  fs::create_directories(dir / "sub");
  spit(dir / "scene.json", R"({
  "image": {"gamma": "srgb"},
  "materials": {
    "m1": {"diffuse_map": "a.png", "specular_map": "a.png", "normal_map": "a.png"},
    "m2": {"diffuse_map": "./a.png"},
    "m3": {"diffuse_map": ".//a.png", "alpha_map": "sub/../a.png"}
  },
  "objects": [{"sphere": {}, "material": "m1"}, {"cube": {}, "material": "m2"}, {"cube": {}, "material": "m3"}]
})");
  const SceneFile f = load_scene_file((dir / "scene.json").string());
  ASSERT_EQ(f.scene.objects.size(), 3u);
  const MaterialMaps& m1 = f.scene.objects[0].maps;
  const Texture* colour = m1.diffuse.texture.get();
  ASSERT_NE(colour, nullptr);
  EXPECT_EQ(m1.specular.texture.get(), colour);
  EXPECT_EQ(f.scene.objects[1].maps.diffuse.texture.get(), colour);
  EXPECT_EQ(f.scene.objects[2].maps.diffuse.texture.get(), colour);
  // A data map of the same file is decoded differently (not from sRGB): its own
  // texture, itself shared.
  const Texture* data = m1.normal.texture.get();
  ASSERT_NE(data, nullptr);
  EXPECT_NE(data, colour);
  EXPECT_EQ(f.scene.objects[2].maps.alpha.texture.get(), data);
}

// MTL materials naming one file share it: within a part (map_Kd and map_Ks), across
// the parts of a model given one cache (load_part_maps, scene_for_model), and with
// the scene file's own maps when the model is a scene's mesh.
TEST(SceneTextures, MtlMaterialsNamingOneFileShareIt) {
  const fs::path dir = folder("mtl_shared");
  write_grey_png(dir / "kd.png", 200);
  spit(dir / "m.mtl", "newmtl a\nmap_Kd kd.png\nmap_Ks kd.png\nnewmtl b\nmap_Kd ./kd.png\n");
  spit(dir / "m.obj",
       "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
       "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 2/2 4/4 3/3\n");
  const Model model = load_model((dir / "m.obj").string());
  ASSERT_EQ(model.parts.size(), 2u);

  const MaterialMaps alone = load_part_maps(model.parts[0], ColorSpace::kLinear);
  ASSERT_TRUE(alone.diffuse.on());
  EXPECT_EQ(alone.specular.texture.get(), alone.diffuse.texture.get());

  TextureCache cache;
  const MaterialMaps a = load_part_maps(model.parts[0], ColorSpace::kLinear, &cache);
  const MaterialMaps b = load_part_maps(model.parts[1], ColorSpace::kLinear, &cache);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.memory_bytes(), a.diffuse.texture->memory_bytes());
  EXPECT_EQ(b.diffuse.texture.get(), a.diffuse.texture.get());

  const Scene viewed = scene_for_model(model, 1.0f);
  ASSERT_EQ(viewed.objects.size(), 2u);
  EXPECT_EQ(viewed.objects[0].maps.diffuse.texture.get(), viewed.objects[1].maps.diffuse.texture.get());

  spit(dir / "scene.json", R"({"materials": {"t": {"diffuse_map": "kd.png"}},
  "objects": [{"mesh": "m.obj"}, {"sphere": {}, "material": "t"}]})");
  const SceneFile f = load_scene_file((dir / "scene.json").string());
  ASSERT_EQ(f.scene.objects.size(), 3u);
  const Texture* t = f.scene.objects[2].maps.diffuse.texture.get();
  EXPECT_EQ(f.scene.objects[0].maps.diffuse.texture.get(), t);
  EXPECT_EQ(f.scene.objects[1].maps.diffuse.texture.get(), t);
}

// The distinct textures of one scene are budgeted together: with room for one 256 x 256
// texture and a half, a second file is refused by name, while more names of the first
// cost nothing.
TEST(SceneTextures, TexturesOfOneSceneShareAMemoryBudget) {
  const fs::path dir = folder("budget");
  write_grey_png(dir / "a.png", 10, 256);
  write_grey_png(dir / "b.png", 20, 256);
  const std::uint64_t one = load_texture((dir / "a.png").string(), ColorSpace::kLinear).memory_bytes();
  ASSERT_GT(one, 1u << 20);  // 256 x 256 x 16 bytes and the mips: enough to dwarf the rest
  const MemoryLimit limit(one * 3 / 2);

  TextureCache cache;
  const auto a = cache.load((dir / "a.png").string(), ColorSpace::kLinear);
  EXPECT_EQ(cache.load((dir / "." / "a.png").string(), ColorSpace::kLinear), a);
  try {
    cache.load((dir / "b.png").string(), ColorSpace::kLinear);
    FAIL() << "over budget, but loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "b.png").string()) << e.describe();
    EXPECT_NE(std::string(e.what()).find("memory"), std::string::npos) << e.describe();
  }
  EXPECT_EQ(cache.size(), 1u);  // the refused texture is not kept
  EXPECT_EQ(cache.memory_bytes(), one);

  spit(dir / "scene.json",
       "{\"materials\": {\"a\": {\"diffuse_map\": \"a.png\", \"bump_map\": \"./a.png\"},\n"
       "  \"b\": {\"diffuse_map\": \"b.png\"}}}");
  try {
    load_scene_file((dir / "scene.json").string());
    FAIL() << "over budget, but loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.describe();
    EXPECT_NE(std::string(e.what()).find("b.png"), std::string::npos) << e.describe();
    EXPECT_NE(std::string(e.what()).find("memory"), std::string::npos) << e.describe();
  }
  // The same budget covers MTL maps: two parts with two files.
  spit(dir / "m.mtl", "newmtl a\nmap_Kd a.png\nnewmtl b\nmap_Kd b.png\n");
  spit(dir / "m.obj",
       "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
       "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 2/2 4/4 3/3\n");
  const Model model = load_model((dir / "m.obj").string());
  EXPECT_THROW(scene_for_model(model, 1.0f), InputError);
}

// An object's maps apply to both of its sides, so a "back_material" cannot carry any:
// they used to be dropped without a word.
TEST(SceneTextures, BackMaterialWithTextureMapsIsRefused) {
  const fs::path dir = folder("back");
  write_grey_png(dir / "a.png", 100);
  for (const char* key : {"\"diffuse_map\": \"a.png\"", "\"bump_scale\": 2", "\"texture_wrap\": \"clamp\""}) {
    const std::string text = std::string("{\"objects\": [\n  {\"sphere\": {}, \"material\": {},\n") +
                             "   \"back_material\": {\"diffuse\": [1, 0, 0], " + key + "}}]}";
    try {
      parse_scene(text, "scene.json", dir.string());
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "scene.json");
      EXPECT_EQ(e.line(), 3) << e.describe();
      EXPECT_EQ(e.column(), 44) << e.describe();  // the key
      EXPECT_NE(std::string(e.what()).find("texture maps apply to both sides; give them in \"material\""),
                std::string::npos)
          << e.describe();
    }
  }
  const std::string named =
      R"({"materials": {"tex": {"diffuse_map": "a.png"}, "plain": {"diffuse": [1, 0, 0]}},
"objects": [{"sphere": {}, "back_material": "tex"}]})";
  try {
    parse_scene(named, "scene.json", dir.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.describe();
    EXPECT_NE(std::string(e.what()).find("\"tex\" has texture maps"), std::string::npos) << e.describe();
  }
  // Plain back materials, and maps given in "material", are fine.
  const SceneFile f = parse_scene(R"({"materials": {"tex": {"diffuse_map": "a.png"}, "plain": {}},
"objects": [{"sphere": {}, "material": "tex", "back_material": "plain"}]})",
                                  "scene.json", dir.string());
  EXPECT_TRUE(f.scene.objects.at(0).maps.diffuse.on());
  EXPECT_TRUE(f.scene.objects.at(0).back_material.has_value());
}

// MTL "-bm" has the scene file's bump_scale bound.
TEST(SceneTextures, MtlBumpMultiplierIsBoundedLikeBumpScale) {
  const fs::path dir = folder("bm");
  const std::string obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
  spit(dir / "m.obj", obj);
  for (const char* ok : {"1000", "-1000", "0.5"}) {
    spit(dir / "m.mtl", std::string("newmtl a\nKd 1 1 1\nbump -bm ") + ok + " h.png\n");
    EXPECT_FLOAT_EQ(load_model((dir / "m.obj").string()).parts.at(0).bump_multiplier, std::stof(ok));
  }
  for (const char* bad : {"1000.5", "-1e6", "3e38"}) {
    spit(dir / "m.mtl", std::string("newmtl a\nKd 1 1 1\nbump -bm ") + bad + " h.png\n");
    try {
      load_model((dir / "m.obj").string());
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), (dir / "m.mtl").string()) << e.describe();
      EXPECT_EQ(e.line(), 3) << e.describe();
      EXPECT_NE(std::string(e.what()).find("between -1000 and 1000"), std::string::npos) << e.describe();
    }
  }
}

}  // namespace
