// OBJ with its MTL: the input up to the first NUL byte is model.obj, the rest is
// model.mtl (seeds say `mtllib model.mtl`). Without a NUL there is no MTL file, which
// exercises the missing-library error.
#include <cstring>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight::fuzz;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = bytes.find('\0');
  std::error_code ignored;
  std::filesystem::remove(scratch_dir() / "model.mtl", ignored);
  if (nul != std::string_view::npos) write_scratch("model.mtl", bytes.substr(nul + 1));
  const std::string obj = write_scratch("model.obj", bytes.substr(0, nul));
  fuzz_model_file(obj);
  return 0;
}
