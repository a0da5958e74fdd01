#include "common/image/depth_file.h"

#include "common/image/file_bytes.h"

namespace rastray {

DepthImage depth_image(const FrameBuffer& fb) { return {fb.width, fb.height, {fb.depth.begin(), fb.depth.end()}}; }

std::vector<uint8_t> depth_bytes(const std::filesystem::path& path, const DepthImage& depth) {
  std::string ext = lower_extension(path);
  if (ext == ".pfm") return pfm_bytes(path, depth);
  if (ext == ".exr") return exr_bytes(path, depth);
  fail(path, "unknown depth format \"" + ext + "\" (expected .pfm or .exr)");
}

void write_depth(const std::filesystem::path& path, const DepthImage& depth) {
  std::vector<uint8_t> bytes = depth_bytes(path, depth);
  write_file_atomically(path, bytes.data(), bytes.size());
}

DepthImage read_depth(const std::filesystem::path& path) {
  std::string ext = lower_extension(path);
  if (ext == ".pfm") return read_pfm(path);
  if (ext == ".exr") return read_exr(path);
  fail(path, "unknown depth format \"" + ext + "\" (expected .pfm or .exr)");
}

}  // namespace rastray
