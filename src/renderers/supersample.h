// Several samples per pixel for any renderer: the scene rendered at s times the size in each direction
// (an s x s grid of samples inside each pixel), colour averaged; depth and primitive ids come from a
// one-sample pass at the pixel centres, so coverage and depth keep the pixel-centre convention.
#pragma once
#include "renderers/renderers.h"

namespace rastray {

// options.samples_per_pixel must be a square (4, 16, 64, ...); time_s covers both passes.
RenderRun render_supersampled(const std::string& name, const Scene& scene, const RenderOptions& options);

}  // namespace rastray
