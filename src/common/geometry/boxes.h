// Axis-aligned boxes: point inside, box-box overlap (closed; exact comparisons) and the ray-box slab
// test (Kay & Kajiya 1986) made NaN-safe and conservative as in pbrt-v4 (Pharr, Jakob & Humphreys,
// "Physically Based Rendering", 4th ed., section 6.1.2 / 6.8): a direction component that is zero
// never multiplies 0 by infinity, and t_far is enlarged by 2 gamma(3) so rounding never loses a hit.
// docs/stiff_cases.md, case 4.
#pragma once
#include <glm/glm.hpp>
#include <optional>

#include "common/geometry/ray.h"

namespace rastray::geometry {

struct Box2 {
  glm::dvec2 lo{0}, hi{0};
};
struct Box3 {
  glm::dvec3 lo{0}, hi{0};
};

// Is p inside the closed box?
bool point_in_box(const glm::dvec2& p, const Box2& b);
bool point_in_box(const glm::dvec3& p, const Box3& b);
// Do the closed boxes share a point? (Interval overlap on every axis.)
bool boxes_overlap(const Box2& a, const Box2& b);
bool boxes_overlap(const Box3& a, const Box3& b);

struct SlabHit {
  double t_near = 0, t_far = 0;  // the ray's parameter range inside the box, clipped to [t_min, t_max]
};
// Where the ray o + t d, t in [t_min, t_max], is inside the closed box. Conservative for t_min >= 0:
// a ray that truly meets the box is never reported missing; a miss by less than the rounding error
// (relative 2 gamma(3) in t) may be reported as a hit. A ray parallel to a slab is inside or outside
// that slab by its origin alone (a ray in a face's plane counts as touching).
std::optional<SlabHit> ray_box(const Ray& ray, const Box3& box, double t_min, double t_max);
// The same with a precomputed 1 / ray.dir (infinite components where dir is zero), for BVH loops.
std::optional<SlabHit> ray_box(const Ray& ray, const glm::dvec3& inv_dir, const Box3& box, double t_min, double t_max);
// The textbook slab test, for comparison: 0 * inf = NaN on a slab, the sign of a zero direction
// decides hits, and rounding loses grazing hits.
std::optional<SlabHit> ray_box_naive(const Ray& ray, const Box3& box, double t_min, double t_max);

}  // namespace rastray::geometry
