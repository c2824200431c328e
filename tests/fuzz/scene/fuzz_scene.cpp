// Scene files through parse_scene, then a small render of what was accepted.
//
// Relative mesh and texture paths resolve in the scratch folder, which holds the
// fixtures written below: a small OBJ (tetra.obj), a textured quad whose MTL names
// every kind of map (textured.obj), PNG textures, and files the readers must refuse
// without blocking or reading without end: a FIFO, a symlink to /dev/zero, a folder,
// an empty file. An absolute path or a ".." component could make an input read any
// file of the machine (up to the 256 MiB texture and 2 GiB mesh limits), so inputs
// naming one are skipped, except the special files in kSpecialFiles, which check the
// same refusals on the real devices and /proc files.
//
// Renders are 24 x 18 (render_and_check); area-light samples, VPLs and anti-aliasing
// samples multiply the lighting work per pixel, so bound_work caps their product
// before rendering.
#include <sys/stat.h>

#include <algorithm>
#include <variant>

#include "fuzz_common.hpp"
#include "io/scene_json.hpp"
#include "softlight/png.hpp"
#include "softlight/scene_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace softlight;

constexpr std::string_view kSpecialFiles[] = {"/dev/zero", "/dev/null", "/dev/urandom", "/proc/self/mem",
                                              "/proc/self/maps", "/dev", "/"};

void write_fixtures() {
  using softlight::fuzz::write_scratch;
  const fs::path& dir = softlight::fuzz::scratch_dir();
  write_scratch("tetra.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  write_scratch("textured.obj",
                "mtllib textured.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                "vt 0 0\nvt 2 0\nvt 2 2\nvt 0 2\nvn 0 0 1\nusemtl all_maps\n"
                "f 1/1/1 2/2/1 3/3/1 4/4/1\n");
  write_scratch("textured.mtl",
                "newmtl all_maps\nKd 0.8 0.8 0.8\nKs 0.5 0.5 0.5\nNs 32\nKe 0.1 0.1 0.1\n"
                "map_Kd tex.png\nmap_Ks -s 2 2 1 tex.png\nmap_Ke odd.png\nmap_d tex.png\n"
                "norm tex.png\nbump -bm 0.5 odd.png\n");
  Image square(4, 4, PixelFormat::kRgba8), odd(3, 5, PixelFormat::kRgba8);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) square.set_pixel(x, y, {x / 3.0f, y / 3.0f, 0.5f, (x + y) / 6.0f});
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 3; ++x) odd.set_pixel(x, y, {0.5f, x / 2.0f, y / 4.0f, 1.0f});
  const std::vector<std::uint8_t> square_png = encode_png(square), odd_png = encode_png(odd);
  write_scratch("tex.png", std::string_view(reinterpret_cast<const char*>(square_png.data()), square_png.size()));
  write_scratch("odd.png", std::string_view(reinterpret_cast<const char*>(odd_png.data()), odd_png.size()));
  write_scratch("empty.png", "");
  write_scratch("not_an_image.png", "P3 1 1 255 0 0 0\n");
  std::error_code ignored;
  fs::create_directory(dir / "dir.png", ignored);
  for (const char* name : {"fifo.png", "fifo.obj"}) {
    const fs::path fifo = dir / name;
    if (::mkfifo(fifo.c_str(), 0600) != 0 && !fs::is_fifo(fifo)) {
      std::fprintf(stderr, "fuzz: cannot make the FIFO %s\n", fifo.c_str());
      std::abort();
    }
  }
  for (const char* name : {"zero.png", "zero.obj"}) fs::create_symlink("/dev/zero", dir / name, ignored);
}

const std::string& base_dir() {
  static const std::string dir = [] {
    write_fixtures();
    return softlight::fuzz::scratch_dir().string();
  }();
  return dir;
}

// Whether every string of the document that could be a path stays in the scratch
// folder (or is one of kSpecialFiles). Malformed JSON passes: parse_scene reports it.
bool paths_stay_inside(std::string_view text) {
  using namespace softlight::scene_json;
  Document doc;
  try {
    doc = parse(text, "fuzz.json");
  } catch (const softlight::Error&) {
    return true;
  }
  auto inside = [&](const Node& n, auto&& self) -> bool {
    if (n.kind == Kind::kString) {
      const std::string_view s = doc.string(n);
      const fs::path p(std::string(s.substr(0, s.find('\0'))));
      if (p.is_absolute()) return std::find(std::begin(kSpecialFiles), std::end(kSpecialFiles), s) != std::end(kSpecialFiles);
      for (const fs::path& part : p)
        if (part == "..") return false;
      return true;
    }
    if (n.kind != Kind::kArray && n.kind != Kind::kObject) return true;
    for (std::uint32_t i = 0; i < n.count; ++i)
      if (!self(doc.child(n, i), self)) return false;
    return true;
  };
  return inside(doc.root(), inside);
}

// Lights each pixel sample evaluates: area lights count their samples, and global
// illumination adds up to vpl_count VPLs (twice with bounce).
std::size_t light_work(const Scene& scene) {
  std::size_t lights = 0;
  for (const Light& l : scene.lights) {
    if (const auto* area = std::get_if<AreaLight>(&l))
      lights += static_cast<std::size_t>(std::max(area->samples_u, 1)) * static_cast<std::size_t>(std::max(area->samples_v, 1));
    else
      ++lights;
  }
  const GlobalIllumination& gi = scene.global_illumination;
  if (gi.enabled) lights += static_cast<std::size_t>(std::max(gi.vpl_count, 1)) * (gi.bounce ? 2 : 1);
  return lights;
}

// About 4096 light evaluations per pixel (a 24 x 18 render of 4096 lights takes well
// under a second with the sanitizers): beyond that, first the area-light samples and
// VPLs are lowered, then anti-aliasing is turned off; false if it is still beyond.
constexpr std::size_t kMaxLightsPerPixel = 4096;
constexpr std::size_t kMaxSampledTriangles = 400000;  // triangles x anti-aliasing samples

bool bound_work(SceneFile& file, std::size_t triangles) {
  Scene& scene = file.scene;
  RenderOptions& options = file.options;
  const auto samples = [&] { return static_cast<std::size_t>(std::max(options.samples, 1)); };
  if (light_work(scene) * samples() > kMaxLightsPerPixel) {
    for (Light& l : scene.lights)
      if (auto* area = std::get_if<AreaLight>(&l)) {
        area->samples_u = std::min(area->samples_u, 4);
        area->samples_v = std::min(area->samples_v, 4);
      }
    scene.global_illumination.vpl_count = std::min(scene.global_illumination.vpl_count, 32);
  }
  if (light_work(scene) * samples() > kMaxLightsPerPixel || triangles * samples() > kMaxSampledTriangles)
    options.samples = 1;
  return light_work(scene) <= kMaxLightsPerPixel;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight::fuzz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string& dir = base_dir();
  if (!paths_stay_inside(text)) {
    if (verbose()) std::fprintf(stderr, "fuzz: skipped: a path leaves the scratch folder\n");
    return 0;
  }
  SceneFile file;
  if (!accepts([&] { file = parse_scene(text, "fuzz.json", dir); })) return 0;
  std::size_t triangles = 0;
  for (const Object& o : file.scene.objects) triangles += o.mesh ? o.mesh->triangle_count() : 0;
  if (triangles > kMaxRenderedTriangles) return 0;
  if (!bound_work(file, triangles)) return 0;
  render_and_check(file.scene, file.options);
  return 0;
}
