// What the two shadow-map renderers (the software rasterizer's and the GL reference's) share: the size of
// a cube face and the six 90-degree cameras at the light, so both sample the same texels.
#pragma once
#include <glm/glm.hpp>

#include "common/scene/camera.h"
#include "common/shading/render_options.h"

namespace rastray {

// Texels per cube-face side: the option, or (0: automatic) one per frame pixel along the larger side,
// within 256..2048.
int shadow_map_size(const RenderOptions& options, const Camera& camera);

// Face `face` (0..5: +x, -x, +y, -y, +z, -z) of the cube around `light`: a square 90-degree camera.
CameraFrame cube_face_camera(const glm::dvec3& light, int face, int size, double near_plane, double far_plane = 1e30);

}  // namespace rastray
