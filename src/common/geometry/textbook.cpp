#include "common/geometry/textbook.h"

#include <algorithm>

#include "common/geometry/polynomial.h"

namespace rastray::geometry {

bool spheres_overlap_textbook(const glm::vec3& c1, float r1, const glm::vec3& c2, float r2) {
  glm::vec3 d = c1 - c2;
  return glm::dot(d, d) <= (r1 + r2) * (r1 + r2);
}

double segment_distance_textbook(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                                 const glm::dvec3& q1) {
  glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  double a = glm::dot(d1, d1), b = glm::dot(d1, d2), c = glm::dot(d1, r), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = std::clamp((b * f - c * e) / (a * e - b * b), 0.0, 1.0);  // the lines' closest point on p's line
  double t = std::clamp((b * s + f) / e, 0.0, 1.0);  // q's point closest to it
  return glm::length(p0 + s * d1 - (q0 + t * d2));
}

int march_sign_change(const double* c, int n, double t0, double t1, int steps) {
  double prev = poly_eval(c, n, t0);
  for (int i = 1; i <= steps; ++i) {
    double f = poly_eval(c, n, t0 + (t1 - t0) * i / steps);
    if ((f < 0) != (prev < 0)) return i - 1;
    prev = f;
  }
  return -1;
}

}  // namespace rastray::geometry
