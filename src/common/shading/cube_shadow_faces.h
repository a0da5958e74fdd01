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

// Refuses shadow maps before they are allocated when they would pass options.memory on top of `held` bytes: `kept`
// texels of float depth over all the lights' faces, and one face of `largest` texels rendered at a time (a double
// depth and a 4-byte triangle index a texel). The message names --shadow-map-size (or the automatic size) and the
// lights: "--shadow-map-size 8192 with 8 lights needs about 12.0 GiB of shadow maps, over the memory budget ...".
void check_shadow_map_memory(const RenderOptions& options, int size, size_t lights, uint64_t kept, uint64_t largest,
                             uint64_t held);
// Whether such maps fit (the same estimate, no message).
bool shadow_maps_fit(const RenderOptions& options, uint64_t kept, uint64_t largest, uint64_t held);

// Face `face` (0..5: +x, -x, +y, -y, +z, -z) of the cube around `light`: a square 90-degree camera.
CameraFrame cube_face_camera(const glm::dvec3& light, int face, int size, double near_plane, double far_plane = 1e30);

}  // namespace rastray
