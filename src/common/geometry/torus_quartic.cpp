#include "common/geometry/torus_quartic.h"

namespace rastray::geometry {

void torus_quartic(const Ray& ray, const Torus& torus, double coeff[5]) {
  glm::dvec3 o = ray.origin - torus.center, d = ray.dir;
  double oz = glm::dot(o, torus.axis), dz = glm::dot(d, torus.axis);  // along the axis
  double a = glm::dot(d, d), b = 2 * glm::dot(o, d), c = glm::dot(o, o);  // |p|^2
  double a2 = a - dz * dz, b2 = b - 2 * oz * dz, c2 = c - oz * oz;  // x^2 + y^2: |p|^2 minus the axis part
  double k = c + torus.major * torus.major - torus.minor * torus.minor;  // c + R^2 - r^2
  double r4 = 4 * torus.major * torus.major;
  coeff[4] = a * a;  // (a t^2 + b t + k)^2 expanded, minus 4 R^2 (a2 t^2 + b2 t + c2)
  coeff[3] = 2 * a * b;
  coeff[2] = b * b + 2 * a * k - r4 * a2;
  coeff[1] = 2 * b * k - r4 * b2;
  coeff[0] = k * k - r4 * c2;
}

}  // namespace rastray::geometry
