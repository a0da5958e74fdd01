#include "common/scene/analytic_shape.h"

#include <cmath>

namespace rastray {

namespace {
// How far a circle of radius r around the unit axis a reaches along world axis k: r sqrt(1 - a_k^2).
glm::dvec3 disc_reach(const glm::dvec3& a, double r) {
  return r * glm::sqrt(glm::max(glm::dvec3(0), glm::dvec3(1) - a * a));
}
}  // namespace

std::optional<double> intersect_shape(const AnalyticShape& shape, const geometry::Ray& ray, double t_min, double t_max,
                                      const geometry::RootFinding& finding, geometry::RootStats* stats) {
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape))
    return geometry::ray_torus(ray, *t, t_min, t_max, finding, stats);
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) {
    auto hit = geometry::ray_cylinder(ray, *c, t_min, t_max);
    return hit ? std::optional<double>(hit->t) : std::nullopt;
  }
  return geometry::ray_capsule(ray, std::get<geometry::Capsule>(shape.shape), t_min, t_max);
}

std::optional<double> intersect_shape_reference(const AnalyticShape& shape, const geometry::Ray& ray, double t_min,
                                                double t_max) {
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape)) return geometry::ray_torus_reference(ray, *t, t_min, t_max);
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) {
    auto hit = geometry::ray_cylinder_reference(ray, *c, t_min, t_max);
    return hit ? std::optional<double>(hit->t) : std::nullopt;
  }
  return geometry::ray_capsule_reference(ray, std::get<geometry::Capsule>(shape.shape), t_min, t_max);
}

glm::dvec3 shape_normal(const AnalyticShape& shape, const glm::dvec3& p) {
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape)) return geometry::torus_normal(*t, p);
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) return geometry::cylinder_normal(*c, p);
  return geometry::capsule_normal(std::get<geometry::Capsule>(shape.shape), p);
}

geometry::Box3 shape_box(const AnalyticShape& shape) {
  if (auto* t = std::get_if<geometry::Torus>(&shape.shape)) {
    // The big circle's reach plus the tube's radius in every direction.
    glm::dvec3 reach = disc_reach(glm::normalize(t->axis), t->major) + t->minor;
    return {t->center - reach, t->center + reach};
  }
  if (auto* c = std::get_if<geometry::Cylinder>(&shape.shape)) {
    glm::dvec3 reach = disc_reach(glm::normalize(c->p1 - c->p0), c->radius);  // the end discs
    return {glm::min(c->p0, c->p1) - reach, glm::max(c->p0, c->p1) + reach};
  }
  const auto& c = std::get<geometry::Capsule>(shape.shape);
  return {glm::min(c.p0, c.p1) - c.radius, glm::max(c.p0, c.p1) + c.radius};
}

const char* shape_kind(const AnalyticShape& shape) {
  if (std::holds_alternative<geometry::Torus>(shape.shape)) return "torus";
  if (std::holds_alternative<geometry::Cylinder>(shape.shape)) return "cylinder";
  return "capsule";
}

}  // namespace rastray
