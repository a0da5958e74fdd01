#include "viewer/drawn_pixels.h"

#include <algorithm>
#include <numeric>

namespace rastray::viewer {

std::vector<uint8_t> drawn_pixels(const LoopCursor& cursor) {
  const FrameBuffer& f = cursor.frame();
  const size_t n = size_t(f.width) * f.height;
  if (cursor.done()) return std::vector<uint8_t>(n, 1);
  std::vector<uint8_t> drawn(n, 0);
  const CursorPosition at = cursor.position();
  if (cursor.loop().find("raytrace") != std::string::npos) {  // "raytrace-naive", "your trace (raytrace)"
    // Pixel order (scan order): the ones finished.
    std::fill_n(drawn.begin(), std::min<uint64_t>(at.outer, n), uint8_t(1));
    return drawn;
  }
  if (at.phase == CursorPhase::Finish) return std::vector<uint8_t>(n, 1);  // visibility is final
  for (size_t i = 0; i < n; ++i) drawn[i] = f.covered(i);  // triangle order: covered so far
  return drawn;
}

std::vector<uint8_t> drawn_by_both(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  std::vector<uint8_t> both(std::min(a.size(), b.size()));
  for (size_t i = 0; i < both.size(); ++i) both[i] = a[i] && b[i];
  return both;
}

FrameBuffer kept_pixels(const FrameBuffer& frame, const std::vector<uint8_t>& keep) {
  const int n = int(std::accumulate(keep.begin(), keep.end(), size_t(0)));
  FrameBuffer out(n, 1);
  out.shadows_recorded = frame.shadows_recorded;
  int j = 0;
  for (size_t i = 0; i < keep.size() && i < frame.color.size(); ++i) {
    if (!keep[i]) continue;
    out.color[size_t(j)] = frame.color[i];
    out.depth[size_t(j)] = frame.depth[i];
    out.prim[size_t(j)] = frame.prim[i];
    out.shadowed[size_t(j)] = frame.shadowed[i];
    ++j;
  }
  return out;
}

void paint_not_drawn(Image8& image, const std::vector<uint8_t>& drawn) {
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const size_t i = size_t(y) * image.width + x;
      if (i < drawn.size() && !drawn[i]) image.set(x, y, (x + y) % 2 ? kNotDrawnColour2 : kNotDrawnColour);
    }
}

}  // namespace rastray::viewer
