#include "cli/grade/rendition.h"

#include <algorithm>
#include <cstdlib>

#include "common/image/srgb.h"

namespace rastray::cli::grade {

Rendition rendition_of(const FrameBuffer& frame) {
  Rendition r;
  r.width = frame.width;
  r.height = frame.height;
  r.prim.assign(frame.prim.begin(), frame.prim.end());
  r.srgb = encode_srgb(frame);
  r.depth.assign(frame.depth.begin(), frame.depth.end());
  r.shadowed = frame.shadowed;
  return r;
}

Rendition flipped_rows(const Rendition& r) {
  Rendition f = r;
  const size_t w = size_t(r.width);
  for (int y = 0; y < r.height; ++y) {
    const size_t to = size_t(y) * w, from = size_t(r.height - 1 - y) * w;
    std::copy_n(r.prim.begin() + from, w, f.prim.begin() + to);
    std::copy_n(r.depth.begin() + from, w, f.depth.begin() + to);
    std::copy_n(r.shadowed.begin() + from, w, f.shadowed.begin() + to);
    std::copy_n(r.srgb.rgb.begin() + 3 * from, 3 * w, f.srgb.rgb.begin() + 3 * to);
  }
  return f;
}

int colour_distance(glm::u8vec3 a, glm::u8vec3 b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

}  // namespace rastray::cli::grade
