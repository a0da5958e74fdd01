// The bench row of the rasterizer's primary pass: the visibility alone (triangle set-up and the camera's
// z-buffer pass: no shadow maps, no shading), beside our raycaster's primary rays on the same scene and camera.
#pragma once
#include "cli/bench/suite.h"

namespace rastray::bench {

// Adds the row "raster-primary" to out; its peer is our own primary rays (the "primary" row's time when out
// already holds it, else timed here), so its ratio is raster primary pass / raytrace primary rays.
void raster_primary_row(const Scene& scene, const SuiteOptions& o, SceneBench& out);

}  // namespace rastray::bench
