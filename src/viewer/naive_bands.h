// The two naive loops a few rows at a time, so a panel can show the rows that are done while the rest are
// rendering. Each is its render_naive's own band structure (rows in parallel, every primitive for each
// row's pixels) with bands of one row, calling the same loop bodies (raytrace/pixel_loop.h,
// raster/naive_loop.h): the finished frame is render_naive's, bit for bit.
// The naive rasterizer's rows are shown with every light reaching them until finish(), which, after the
// last row, runs its shadow pass and shades every pixel again, as render_naive does.
#pragma once
#include <optional>
#include <vector>

#include "common/scene/camera.h"
#include "common/image/framebuffer.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/render_options.h"
#include "common/scene/scene.h"

namespace rastray::viewer {

class NaiveBands {
 public:
  // `renderer` is "raster-naive" or "raytrace-naive". The scene must outlive this.
  NaiveBands(const Scene& scene, const RenderOptions& options, bool rasterizer);
  static bool handles(const std::string& renderer) { return renderer == "raster-naive" || renderer == "raytrace-naive"; }

  // Renders rows [y0, y1), in parallel (options.threads), adding their counts to the frame's.
  void render_rows(int y0, int y1);
  void finish();  // after the last row: the rasterizer's shadow pass and shading; nothing for the raycaster
  const FrameBuffer& frame() const { return frame_; }
  int rows_per_chunk() const { return workers_; }

 private:
  const Scene& scene_;
  RenderOptions options_;
  bool rasterizer_;
  CameraFrame cam_;
  Features features_;
  int workers_;
  FrameBuffer frame_;
  std::vector<std::optional<PrimitiveHit>> best_;  // the naive rasterizer's z-buffer, in ray parameter t
};

}  // namespace rastray::viewer
