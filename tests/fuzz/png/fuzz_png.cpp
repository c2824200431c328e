// decode_png on arbitrary bytes: any result must be a well-formed image within the
// documented size limit.
#include "fuzz_common.hpp"
#include "softlight/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softlight;
  using namespace softlight::fuzz;
  Image image;
  if (!accepts([&] { image = decode_png(data, size, "fuzz.png"); })) return 0;
  require(image.width() >= 1 && image.width() <= kMaxImageSide, "width out of range");
  require(image.height() >= 1 && image.height() <= kMaxImageSide, "height out of range");
  require(image.format() == PixelFormat::kRgba8, "decode_png gives RGBA8");
  // Touch the last byte: the buffer really has height rows.
  volatile std::uint8_t last = image.row(image.height() - 1)[image.row_bytes() - 1];
  (void)last;
  return 0;
}
