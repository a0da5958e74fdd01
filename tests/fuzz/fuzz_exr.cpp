// The EXR depth reader (rastray diff --depth-a/--depth-b with .exr): read_exr on the input as a file.
#include <cstddef>
#include <cstdint>

#include "common/image/image_io.h"
#include "common/util/errors.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace rastray;
  std::filesystem::path path = fuzz::scratch_dir() / "depth.exr";
  fuzz::write_file(path, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    DepthImage depth = read_exr(path);
    if (depth.width <= 0 || depth.height <= 0) fuzz::invariant_failed("an empty depth image was accepted");
    if (depth.depth.size() != size_t(depth.width) * size_t(depth.height)) fuzz::invariant_failed("depth size");
  } catch (const InputError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos)
      fuzz::invariant_failed(std::string("multi-line error: ") + e.what());
  }
  return 0;
}
