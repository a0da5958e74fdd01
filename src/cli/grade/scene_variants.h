// The scene as a student's loop sees it after a mistake that removes or keeps geometry: back faces culled, a
// triangle that crosses the near plane dropped whole, or no near plane at all. The exact referee then answers
// for that scene (truth.h), so the hypothesis is as exact as the truth itself. Primitive ids never change: a
// removed triangle is moved behind the eye, where no camera ray meets it.
#pragma once
#include <cstdint>
#include <vector>

#include "common/scene/scene.h"

namespace rastray::cli::grade {

// The triangles seen from behind: wound clockwise as seen from the eye (front faces are counter-clockwise, as
// OpenGL's default; docs/grading.md).
std::vector<uint32_t> back_facing_triangles(const Scene& scene);
// The triangles with some vertex in front of the near plane (eye depth >= near) and some behind it.
std::vector<uint32_t> near_crossing_triangles(const Scene& scene);
// `scene` with `removed` moved behind the eye (ids kept); the shadows of the copy are not used.
Scene without_triangles(const Scene& scene, const std::vector<uint32_t>& removed);
// `scene` with the near plane moved to `fraction` of its distance: the parts a loop without clipping draws.
Scene with_near_plane_scaled(const Scene& scene, double fraction);

}  // namespace rastray::cli::grade
