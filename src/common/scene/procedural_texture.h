// Textures made here, not downloaded: a checkerboard and a labelled UV grid.
#pragma once
#include "common/scene/texture.h"

namespace rastray {

// size x size texels, `squares` squares per side, alternating colours a and b (linear RGB).
Texture checker_texture(int size, int squares, glm::vec3 a, glm::vec3 b);
// A UV test grid: hue varies with u, brightness with v, dark grid lines every 1/cells.
Texture uv_grid_texture(int size, int cells);

}  // namespace rastray
