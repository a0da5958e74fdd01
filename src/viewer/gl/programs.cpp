#include "viewer/gl/programs.h"

namespace rastray::viewer::gl {

Programs::Programs()
    : display("display.vert", "display.frag"),
      depth("display.vert", "viewer_depth.frag"),
      prim("display.vert", "viewer_prim.frag"),
      heatmap("display.vert", "heatmap.frag"),
      color_diff("display.vert", "viewer_color_diff.frag"),
      mismatch("display.vert", "viewer_mismatch.frag") {}

}  // namespace rastray::viewer::gl
