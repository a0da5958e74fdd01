// What every loop asks of an analytic shape (torus, cylinder, capsule), whatever its kind: where a ray meets
// it, the same by the accuracy reference, and a box that holds it.
#pragma once
#include <optional>

#include "common/geometry/boxes.h"
#include "common/geometry/root_finding.h"
#include "common/scene/scene.h"

namespace rastray {

// The nearest t in (t_min, t_max) where the ray meets the shape: the torus by `finding`, the cylinder and
// capsule by their quadratics (closed form is exact enough there: a quadratic's stable roots).
std::optional<double> intersect_shape(const AnalyticShape& shape, const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RootFinding& finding = {}, geometry::RootStats* stats = nullptr);
// The same polished in double-double: the accuracy reference (ray_torus_reference, ray_cylinder_reference,
// ray_capsule_reference), correctly rounded on the grazing rays of tests/stress/exact_oracle_test.cpp.
std::optional<double> intersect_shape_reference(const AnalyticShape& shape, const geometry::Ray& ray, double t_min,
                                                double t_max);
// The outward unit normal at p (a point on, or near, the surface).
glm::dvec3 shape_normal(const AnalyticShape& shape, const glm::dvec3& p);
// The smallest axis-aligned box holding the shape, in double (not padded).
geometry::Box3 shape_box(const AnalyticShape& shape);
// Its kind as the scene file names it: "torus", "cylinder", "capsule".
const char* shape_kind(const AnalyticShape& shape);

}  // namespace rastray
