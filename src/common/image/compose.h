// Panels side by side, each under a label band: "raster | raytrace | depth diff".
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "common/image/image_io.h"

namespace rastray {

// Panels left to right, tops aligned, a small dark gap between them; above each panel a dark
// band with its label in white, the font scaled with the tallest panel (shrunk to fit the panel).
Image8 side_by_side(const std::vector<std::pair<std::string, Image8>>& panels);

}  // namespace rastray
