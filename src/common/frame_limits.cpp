#include "common/frame_limits.h"

#include <cstdio>

namespace rastray {

std::string frame_size_problem(long long width, long long height) {
  if (width <= 0 || height <= 0) return "width and height must be at least 1";
  double need = double(width) * double(height) * kFrameBytesPerPixel;
  if (need <= kMaxFrameBytes && width <= kMaxImageSide && height <= kMaxImageSide) return "";
  char text[160];
  std::snprintf(text, sizeof text, "would need about %.1f GB (limit %.0f GB, sides up to %lld)", need / 1e9,
                kMaxFrameBytes / 1e9, kMaxImageSide);
  return text;
}

}  // namespace rastray
