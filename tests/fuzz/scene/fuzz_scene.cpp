// Scene files through parse_scene, then a small render of what was accepted. Mesh
// paths resolve in the scratch folder, which holds one small OBJ (tetra.obj) so that
// the mesh path is reachable too.
#include "fuzz_common.hpp"
#include "softlight/scene_file.hpp"

namespace {

const std::string& base_dir() {
  static const std::string dir = [] {
    softlight::fuzz::write_scratch("tetra.obj",
                                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                   "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
    return softlight::fuzz::scratch_dir().string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight;
  using namespace softlight::fuzz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SceneFile file;
  if (!accepts([&] { file = parse_scene(text, "fuzz.json", base_dir()); })) return 0;
  std::size_t triangles = 0;
  for (const Object& o : file.scene.objects) triangles += o.mesh ? o.mesh->triangle_count() : 0;
  if (triangles > kMaxRenderedTriangles) return 0;
  render_and_check(file.scene, file.options);
  return 0;
}
