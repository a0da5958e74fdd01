// A loop a few rows at a time, so a panel can show the rows that are done while the rest render. The
// finished frame is the renderer's own, bit for bit: the rows run the loop's own band structure.
#pragma once
#include "common/image/framebuffer.h"

namespace rastray {

class ProgressiveRows {
 public:
  virtual ~ProgressiveRows() = default;
  // Renders rows [y0, y1), in parallel (options.threads), adding their counts to the frame's.
  virtual void render_rows(int y0, int y1) = 0;
  virtual void finish() = 0;  // after the last row (the naive rasterizer: its shadow pass and shading)
  virtual const FrameBuffer& frame() const = 0;
  virtual int rows_per_chunk() const = 0;  // rows worth rendering at a time: one per worker
};

}  // namespace rastray
