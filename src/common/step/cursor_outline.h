// What a cursor outlines on screen: a triangle, a sphere or a box, projected by the camera.
#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/step/loop_cursor.h"

namespace rastray {

// A world point in pixel coordinates (x right, y down), or nothing when it is not beyond the near plane.
std::optional<glm::dvec2> project_to_screen(const CameraFrame& cam, const glm::dvec3& p);

// The edges of a closed polygon; an edge is left out unless both its ends project.
void outline_polygon(const CameraFrame& cam, std::span<const glm::dvec3> points, std::vector<ScreenSegment>& out);
// The twelve edges of an axis-aligned box.
void outline_box(const CameraFrame& cam, const glm::dvec3& lo, const glm::dvec3& hi, std::vector<ScreenSegment>& out);
// A sphere's silhouette, approximately: the circle of its radius facing the camera.
void outline_sphere(const CameraFrame& cam, const glm::dvec3& centre, double radius, std::vector<ScreenSegment>& out);
// Scene primitive `prim`: its triangle, or its sphere.
void outline_primitive(const Scene& scene, const CameraFrame& cam, uint32_t prim, std::vector<ScreenSegment>& out);

}  // namespace rastray
