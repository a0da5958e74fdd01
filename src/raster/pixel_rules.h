// The fast rasterizer's pixel-loop variants, taken from RenderOptions: edge-function arithmetic, the top-left
// tie rule, perspective-correct or affine interpolation, the depth buffer's format. The defaults are the robust
// configuration; the shadow maps always draw with them.
#pragma once
#include "common/shading/render_options.h"

namespace rastray::raster {

struct PixelRules {
  EdgeFunctions edges = EdgeFunctions::Double;
  bool top_left = true;  // only the set-up reads it: off marks every edge as "a zero counts"
  bool perspective = true;
  DepthFormat depth = DepthFormat::EyeDouble;

  // Does the pixel body differ from the default one? (The tie rule is set-up only.)
  bool default_body() const { return edges == EdgeFunctions::Double && perspective && depth == DepthFormat::EyeDouble; }
  // Does the depth test need a stored key beside the eye depth?
  bool keyed() const { return depth != DepthFormat::EyeDouble; }
};

inline PixelRules pixel_rules(const RenderOptions& o) {
  return {o.edge_functions, o.top_left_rule, o.perspective_correct, o.depth_format};
}

}  // namespace rastray::raster
