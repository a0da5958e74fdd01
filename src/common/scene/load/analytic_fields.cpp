#include "common/scene/load/analytic_fields.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/scene/scene_extent.h"

namespace rastray {

namespace {
// A point within the scene's extent.
glm::dvec3 point(JsonFields& f, const std::string& key) {
  glm::dvec3 p = f.required_vec3(key);
  if (!within_scene_extent(p)) f.fail(key, std::string("coordinates ") + kSceneExtentText);
  return p;
}
double radius(JsonFields& f, const std::string& key) {
  double r = f.required_number(key);
  if (!(r > 0) || !within_scene_extent(r)) f.fail(key, std::string("a number > 0 ") + kSceneExtentText);
  return r;
}
}  // namespace

geometry::Torus read_torus(JsonFields& f) {
  geometry::Torus t;
  t.center = point(f, "center");
  glm::dvec3 axis = f.vec3("axis", glm::dvec3(0, 1, 0));
  double largest = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  if (!(largest > 0)) f.fail("axis", "a non-zero direction");
  t.axis = glm::normalize(axis / largest);  // scaled first: the length of a tiny axis would underflow
  t.major = radius(f, "major_radius");
  t.minor = radius(f, "minor_radius");
  return t;
}

geometry::Cylinder read_cylinder(JsonFields& f) {
  geometry::Cylinder c;
  c.p0 = point(f, "a");
  c.p1 = point(f, "b");
  // The axis's length is a square root of squares: below 1e-150 they underflow to 0.
  if (!(glm::length(c.p1 - c.p0) > 1e-150)) f.fail("b", "a point more than 1e-150 from a");
  c.radius = radius(f, "radius");
  c.caps = f.boolean("caps", true);
  return c;
}

geometry::Capsule read_capsule(JsonFields& f) {
  geometry::Capsule c;
  c.p0 = point(f, "a");
  c.p1 = point(f, "b");
  c.radius = radius(f, "radius");
  return c;
}

}  // namespace rastray
