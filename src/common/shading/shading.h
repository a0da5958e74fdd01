// Blinn-Phong shading: the one function every renderer calls for a visible point.
#pragma once
#include <glm/glm.hpp>
#include <span>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"
#include "common/shading/surface.h"

namespace rastray {

// Colour of `hit` seen from `eye`. light_visible[i] is 1 when light i reaches the point (0 in shadow),
// decided by the renderer's own loop: shadow rays or a shadow map.
glm::vec3 shade(const Scene& scene, const SurfaceHit& hit, const glm::dvec3& eye, std::span<const float> light_visible,
                TextureFilter filter);

// The diffuse colour at a hit: material colour times texture, when there is one.
glm::vec3 albedo(const Scene& scene, const SurfaceHit& hit, TextureFilter filter);

}  // namespace rastray
