// The PNG inputs of rastray diff: read_png on the input as a file, then diff() of the image against
// itself (must be identical) and against its negative (every channel must differ unless it is 127.5).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "compare/diff.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  std::filesystem::path path = fuzz::scratch_dir() / "input.png";
  fuzz::write_file(path, std::string_view(reinterpret_cast<const char*>(data), size));
  ImageRGBA8 png;
  try {
    png = read_png(path);
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos)
      fuzz::invariant_failed(std::string("multi-line error: ") + e.what());
    return 0;
  }
  if (png.width <= 0 || png.height <= 0 || png.rgba.size() != size_t(png.width) * png.height * 4)
    fuzz::invariant_failed("read_png returned an inconsistent image");
  Image8 a = drop_alpha(png), negative = a;
  for (uint8_t& c : negative.rgb) c = uint8_t(255 - c);
  DiffReport same = diff(a, a);
  if (same.color.max != 0 || !std::isinf(same.color.psnr) || same.pixels != uint64_t(a.width) * a.height)
    fuzz::invariant_failed("an image differs from itself");
  DiffReport other = diff(a, negative);
  if (other.color.max < 1 || std::isnan(other.color.psnr)) fuzz::invariant_failed("an image equals its negative");
  return 0;
}
