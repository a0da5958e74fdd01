#include "common/geometry/torus_quartic.h"

namespace rastray::geometry {

void torus_quartic(const Ray& ray, const Torus& torus, double coeff[5]) {
  glm::dvec3 o = ray.origin - torus.center, d = ray.dir;
  double oz = glm::dot(o, torus.axis), dz = glm::dot(d, torus.axis);  // along the axis
  double R2 = torus.major * torus.major, r2 = torus.minor * torus.minor;
  // G = |p|^2 - R^2 - r^2 = a t^2 + b t + g, and the quartic G^2 + 4 R^2 (z^2 - r^2), z = oz + t dz
  double a = glm::dot(d, d), b = 2 * glm::dot(o, d), g = glm::dot(o, o) - (R2 + r2);
  double r4 = 4 * R2;
  coeff[4] = a * a;
  coeff[3] = 2 * a * b;
  coeff[2] = b * b + 2 * a * g + r4 * dz * dz;
  coeff[1] = 2 * b * g + 2 * r4 * oz * dz;
  coeff[0] = g * g + r4 * (oz - torus.minor) * (oz + torus.minor);
}

}  // namespace rastray::geometry
