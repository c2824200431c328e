// The PLY reader through load_model, as `softlight render model.ply` reads it.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight::fuzz;
  const std::string path =
      write_scratch("model.ply", std::string_view(reinterpret_cast<const char*>(data), size));
  fuzz_model_file(path);
  return 0;
}
