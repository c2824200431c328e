// glTF 2.0: input starting with the GLB magic "glTF" is model.glb as it is; otherwise
// the part before the first NUL is model.gltf and the rest is data.bin, so buffers
// may be data: URIs or the external file "data.bin".
#include <cstring>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight::fuzz;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.substr(0, 4) == "glTF") {
    fuzz_model_file(write_scratch("model.glb", bytes));
    return 0;
  }
  const std::size_t nul = bytes.find('\0');
  write_scratch("data.bin", nul == std::string_view::npos ? std::string_view() : bytes.substr(nul + 1));
  fuzz_model_file(write_scratch("model.gltf", bytes.substr(0, nul)));
  return 0;
}
