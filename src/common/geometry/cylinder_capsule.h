// Ray against a finite capped cylinder, and capsule against capsule. The cylinder's side is the
// quadratic |(o - p0)_perp + t d_perp|^2 = r^2 solved stably as for spheres (discriminant as
// (r - |l|)(r + |l|), l the closest approach to the axis; root q = -(b + sign(b) sqrt)), then the two
// cap discs. Capsules meet iff their axis segments come within r1 + r2: closest points of two
// segments after Ericson, "Real-Time Collision Detection", 2005, section 5.1.9.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

// The cylinder of radius `radius` around the segment p0p1, closed by two discs (or an open tube, caps false).
struct Cylinder {
  glm::dvec3 p0{0}, p1{0, 0, 1};
  double radius = 1;
  bool caps = true;
  bool operator==(const Cylinder&) const = default;
};
enum class CylinderPart { Side, Cap0, Cap1 };
struct CylinderHit {
  double t = 0;
  CylinderPart part = CylinderPart::Side;
};
// The nearest t in (t_min, t_max) where the ray meets the cylinder's surface, and which part it hit.
std::optional<CylinderHit> ray_cylinder(const Ray& ray, const Cylinder& cyl, double t_min, double t_max);

// The same hit with its t polished by Newton's method in double-double on the part's equation (double_double.h):
// the accuracy reference, within about an ulp of the exact root even for a grazing ray.
std::optional<CylinderHit> ray_cylinder_reference(const Ray& ray, const Cylinder& cyl, double t_min, double t_max);

// The point of the cylinder's surface nearest p (side or cap), and the outward unit normal there.
glm::dvec3 cylinder_project(const Cylinder& cyl, const glm::dvec3& p);
glm::dvec3 cylinder_normal(const Cylinder& cyl, const glm::dvec3& p);

// All points within `radius` of the segment p0p1.
struct Capsule {
  glm::dvec3 p0{0}, p1{0};
  double radius = 0;
  bool operator==(const Capsule&) const = default;
};
// The nearest t in (t_min, t_max) where the ray meets the capsule's surface: the open tube's quadratic,
// then the two end spheres' (each only where it is not inside the tube).
std::optional<double> ray_capsule(const Ray& ray, const Capsule& cap, double t_min, double t_max);
// The same t polished in double-double on its part's equation: the accuracy reference.
std::optional<double> ray_capsule_reference(const Ray& ray, const Capsule& cap, double t_min, double t_max);
// The point of the capsule's surface nearest p: out from the segment's nearest point by the radius; its normal.
glm::dvec3 capsule_project(const Capsule& cap, const glm::dvec3& p);
glm::dvec3 capsule_normal(const Capsule& cap, const glm::dvec3& p);
struct SegmentClosest {
  double s = 0, t = 0;  // closest points p0 + s (p1 - p0) and q0 + t (q1 - q0), s, t in [0, 1]
  glm::dvec3 c0{0}, c1{0};
  double dist2 = 0;  // |c0 - c1|^2
};
// The closest points of the segments p0p1 and q0q1 (either may have zero length).
SegmentClosest closest_points_segments(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                                       const glm::dvec3& q1);
// Do the closed capsules share a point? (Floating point: ties within rounding of touching may go either way.)
bool capsules_intersect(const Capsule& a, const Capsule& b);

}  // namespace rastray::geometry
