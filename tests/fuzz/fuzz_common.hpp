// Shared pieces of the fuzz targets: a scratch folder for readers whose API takes
// file names, the rule for which exceptions are acceptable, and a small render of
// whatever was accepted, so fuzzed geometry also exercises the pipeline.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "softlight/error.hpp"
#include "softlight/image.hpp"
#include "softlight/mesh_io.hpp"
#include "tools/model_scene.hpp"
#include "softlight/scene.hpp"
#include "softlight/texture.hpp"

namespace softlight::fuzz {

// One folder per process under /dev/shm (memory, so the file round trip costs a few
// microseconds) or TMPDIR; its files are rewritten for every input.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path base = "/dev/shm";
    if (!std::filesystem::is_directory(base)) base = std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("softlight-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Removed at exit so that runs of many processes (fork mode, CI) leave nothing.
    static struct Cleanup {
      std::filesystem::path path;
      ~Cleanup() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
      }
    } cleanup{d};
    return d;
  }();
  return dir;
}

inline std::string write_scratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = scratch_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
    std::abort();
  }
  return p.string();
}

// With SOFTLIGHT_FUZZ_VERBOSE set, refusals are printed (to see what a seed reaches).
inline bool verbose() {
  static const bool on = std::getenv("SOFTLIGHT_FUZZ_VERBOSE") != nullptr;
  return on;
}

// Bad input must come back as a softlight::Error (InputError, or LimitError for sizes);
// anything else (std::out_of_range, a JSON library exception, bad_alloc from an
// unchecked count) is a bug the fuzzer should report, so it aborts.
template <typename F>
bool accepts(F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    if (verbose()) std::fprintf(stderr, "fuzz: refused: %s\n", e.what());
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: escaped exception (not softlight::Error): %s\n", e.what());
    std::abort();
  }
}

inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz: check failed: %s\n", what);
    std::abort();
  }
}

// Renders at a few pixels in float format and checks every pixel is finite: shaded
// colours are clamped to [0, 1], the background may be any colour >= 0, and NaN or
// infinity would mean a non-finite value reached the output.
inline void render_and_check(const Scene& scene, RenderOptions options) {
  options.width = 24;
  options.height = 18;
  options.threads = 1;
  options.format = PixelFormat::kRgba32f;
  options.progress = nullptr;
  Image image;
  if (!accepts([&] { image = render(scene, options); })) return;
  if (verbose()) std::fprintf(stderr, "fuzz: rendered %zu objects, %zu lights\n", scene.objects.size(), scene.lights.size());
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const Vec4 p = image.pixel(x, y);
      for (float c : {p.x, p.y, p.z, p.w}) require(std::isfinite(c), "non-finite pixel");
    }
}

// Above this many triangles a model is only loaded, not rendered: it keeps each input
// fast, and the pipeline gets large inputs from the robustness tests.
constexpr std::size_t kMaxRenderedTriangles = 200000;

// A small texture standing in for every map a fuzzed file names: 4 x 4 texels of
// varying colour and alpha (so alpha, bump and normal maps have gradients), mipmapped
// down to 1 x 1 like a loaded file.
inline std::shared_ptr<const Texture> fixture_texture() {
  static const std::shared_ptr<const Texture> texture = [] {
    Image image(4, 4, PixelFormat::kRgba8);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        image.set_pixel(x, y, {x / 3.0f, y / 3.0f, (x + y) % 2 ? 1.0f : 0.25f, (x * y) / 9.0f});
    return std::make_shared<const Texture>(Texture::from_image(image, ColorSpace::kLinear));
  }();
  return texture;
}

// Mesh readers go through load_model, as the command does, with limits that keep one
// input within the fuzzer's memory cap, then render what loaded. Texture files the
// model names (MTL maps, glTF images) are not read: a fuzzed map line can name any
// file of the machine, and texture decoding has its own target. Each named map gets
// the fixture texture instead, so textured shading still sees the fuzzed texture
// coordinates and bump multiplier.
inline void fuzz_model_file(const std::string& path) {
  MeshLimits limits;
  limits.max_triangles = std::size_t{1} << 22;
  limits.max_vertices = std::size_t{1} << 22;
  Model model;
  if (!accepts([&] { model = load_model(path, limits); })) return;
  require(!model.parts.empty(), "load_model returned no parts");
  std::vector<MaterialMaps> maps(model.parts.size());
  for (std::size_t i = 0; i < model.parts.size(); ++i) {
    MeshPart& part = model.parts[i];
    for (const Vec3& p : part.mesh.positions)
      require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "non-finite position accepted");
    require(std::isfinite(part.bump_multiplier), "non-finite bump multiplier accepted");
    const std::pair<std::string*, TextureMap*> named[] = {
        {&part.diffuse_map, &maps[i].diffuse}, {&part.specular_map, &maps[i].specular},
        {&part.emission_map, &maps[i].emission}, {&part.alpha_map, &maps[i].alpha},
        {&part.normal_map, &maps[i].normal}, {&part.bump_map, &maps[i].bump}};
    for (const auto& [file, map] : named) {
      if (file->empty()) continue;
      require(std::filesystem::path(*file).is_absolute(), "texture path is not absolute");
      map->texture = fixture_texture();
      file->clear();
    }
    maps[i].bump_scale = part.bump_multiplier;
  }
  if (model.triangle_count() > kMaxRenderedTriangles) return;
  Scene scene;
  if (!accepts([&] { scene = scene_for_model(model, 4.0f / 3.0f); })) return;
  require(scene.objects.size() == maps.size(), "scene_for_model: one object per part");
  for (std::size_t i = 0; i < maps.size(); ++i) scene.objects[i].maps = maps[i];
  render_and_check(scene, RenderOptions{});
}

}  // namespace softlight::fuzz
