// The variants `rastray accuracy` runs: every option of the two loops that trades error for time.
#pragma once
#include <string>
#include <vector>

#include "common/shading/render_options.h"

namespace rastray::cli {

struct Variant {
  std::string label;  // short, for the plot
  std::string renderer;  // raster, raytrace, ...
  RenderOptions options;
};

// The variants for one run; `naive` adds the two naive loops (slow: every pixel times every primitive).
std::vector<Variant> accuracy_variants(const RenderOptions& base, bool naive);

}  // namespace rastray::cli
