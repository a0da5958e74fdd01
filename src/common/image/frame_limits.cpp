#include "common/image/frame_limits.h"

#include <algorithm>
#include <cstdio>

namespace rastray {

uint64_t frame_bytes(long long width, long long height) {
  return bytes_times(bytes_times(uint64_t(std::max(width, 0ll)), uint64_t(std::max(height, 0ll))),
                     uint64_t(kFrameBytesPerPixel));
}

std::string frame_size_problem(long long width, long long height, const MemoryBudget& budget) {
  if (width <= 0 || height <= 0) return "width and height must be at least 1";
  if (width > kMaxImageSide || height > kMaxImageSide)
    return "a side of " + std::to_string(std::max(width, height)) + " pixels, over the limit of " +
           std::to_string(kMaxImageSide);
  double need = double(width) * double(height) * kFrameBytesPerPixel;
  if (need <= kMaxFrameBytes) {
    if (budget.allows(frame_bytes(width, height))) return "";
    return "would need about " + memory_text(frame_bytes(width, height)) + " of frame buffers (about " +
           std::to_string(int(kFrameBytesPerPixel)) + " bytes a pixel), over the memory budget of " +
           memory_text(budget.bytes()) + " (--memory-budget)";
  }
  char text[160];
  std::snprintf(text, sizeof text, "would need about %.1f GB (limit %.0f GB, about %.0f bytes a pixel)", need / 1e9,
                kMaxFrameBytes / 1e9, kFrameBytesPerPixel);
  return text;
}

}  // namespace rastray
