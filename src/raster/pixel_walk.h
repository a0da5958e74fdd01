// Which pixels of a rectangle (a triangle's box, or its box within a tile) the fast rasterizer's pixel body
// visits: all of them, or only those of blocks the edge functions cannot rule out (RasterTraversal). Every
// walk visits a superset of the covered pixels, so the visibility buffer does not depend on the walk.
#pragma once
#include <algorithm>

#include "common/image/counters.h"
#include "raster/triangle_setup.h"

namespace rastray::raster {

inline constexpr int kBlockSize = 8;  // the hierarchical walk's blocks within a tile (kTileSize / 4)

// A rectangle of pixels, inclusive.
struct PixelRect {
  int x0, y0, x1, y1;
};

// Can no pixel centre of `r` be covered by `t` (the default double edge functions)? True when for some edge
// the value at all four corner centres is below -2 * edge_bound. An edge function is affine, so inside the
// rectangle it is at most its largest corner value; the rounded values differ from the affine one by a few
// units of rounding of extent^2, far below edge_bound (>= 512 such units, triangle_setup.cpp), so every
// centre inside rounds below -edge_bound: decided as rounded (not near the edge), outside. Counts the four
// corner evaluations (three edges each) in k.block_tests. Not inlined: it runs once a block, and inlined into
// the pixel loop it would crowd the pixel body's own inlining out.
[[gnu::noinline]] inline bool rect_outside(const ScreenTriangle& t, const PixelRect& r, Counters& k) {
  k.block_tests += 4;
  const Coverage c[4] = {coverage(t, {r.x0 + 0.5, r.y0 + 0.5}), coverage(t, {r.x1 + 0.5, r.y0 + 0.5}),
                         coverage(t, {r.x0 + 0.5, r.y1 + 0.5}), coverage(t, {r.x1 + 0.5, r.y1 + 0.5})};
  const double limit = -2.0 * double(t.edge_bound);
  for (int i = 0; i < 3; ++i)
    if (c[0].e[i] < limit && c[1].e[i] < limit && c[2].e[i] < limit && c[3].e[i] < limit) return true;
  return false;
}

// Every pixel of r, rows top to bottom: visit(x, y).
template <class Visit>
inline void walk_rect(const PixelRect& r, Visit visit) {
  for (int y = r.y0; y <= r.y1; ++y)
    for (int x = r.x0; x <= r.x1; ++x) visit(x, y);
}

// r skipped whole when the edge functions rule it out, else every pixel.
template <class Visit>
inline void walk_rect_rejecting(const ScreenTriangle& t, const PixelRect& r, Counters& k, Visit visit) {
  if (!rect_outside(t, r, k)) walk_rect(r, visit);
}

// Coarse to fine: r (within one tile) rejected whole (unless it lies in one block), else its kBlockSize
// blocks (on the screen's block grid) each rejected or walked pixel by pixel.
template <class Visit>
inline void walk_hierarchical(const ScreenTriangle& t, const PixelRect& r, Counters& k, Visit visit) {
  const bool one_block = r.x0 / kBlockSize == r.x1 / kBlockSize && r.y0 / kBlockSize == r.y1 / kBlockSize;
  if (!one_block && rect_outside(t, r, k)) return;  // one block: its own test below is the same
  for (int by = r.y0 / kBlockSize * kBlockSize; by <= r.y1; by += kBlockSize)
    for (int bx = r.x0 / kBlockSize * kBlockSize; bx <= r.x1; bx += kBlockSize) {
      const PixelRect b{std::max(bx, r.x0), std::max(by, r.y0), std::min(bx + kBlockSize - 1, r.x1),
                        std::min(by + kBlockSize - 1, r.y1)};
      walk_rect_rejecting(t, b, k, visit);
    }
}

}  // namespace rastray::raster
