#include "common/image/frame_limits.h"

#include <algorithm>
#include <cstdio>

namespace rastray {

std::string frame_size_problem(long long width, long long height) {
  if (width <= 0 || height <= 0) return "width and height must be at least 1";
  if (width > kMaxImageSide || height > kMaxImageSide)
    return "a side of " + std::to_string(std::max(width, height)) + " pixels, over the limit of " +
           std::to_string(kMaxImageSide);
  double need = double(width) * double(height) * kFrameBytesPerPixel;
  if (need <= kMaxFrameBytes) return "";
  char text[160];
  std::snprintf(text, sizeof text, "would need about %.1f GB (limit %.0f GB, about %.0f bytes a pixel)", need / 1e9,
                kMaxFrameBytes / 1e9, kFrameBytesPerPixel);
  return text;
}

}  // namespace rastray
