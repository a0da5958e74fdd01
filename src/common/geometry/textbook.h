// The textbook forms of a few tests, kept to be compared with the robust ones (the viewer's intersection lab
// shows them side by side): each is the formula as a slide writes it, and each fails on a case the robust
// version handles (named below; tests/common/geometry/textbook_test.cpp shows every failure).
#pragma once
#include <glm/glm.hpp>

#include "common/geometry/interval.h"

namespace rastray::geometry {

// Midpoint (lo + hi) / 2 and radius (hi - lo) / 2, rounded to nearest: unlike to_mid_radius the derived
// interval may not contain the original, so touching intervals can come out apart.
template <class T>
MidRadius<T> to_mid_radius_textbook(const Interval<T>& i) {
  return {(i.lo + i.hi) / 2, (i.hi - i.lo) / 2};
}

// |c1 - c2|^2 <= (r1 + r2)^2 in float (3D): both sides overflow to inf near 1.8e19, and inf <= inf.
bool spheres_overlap_textbook(const glm::vec3& c1, float r1, const glm::vec3& c2, float r2);

// The closest distance of the segments p0p1 and q0q1 by the lines' closest points, clamped to the segments,
// without a parallel branch: parallel segments divide 0 by 0 and give NaN.
double segment_distance_textbook(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                                 const glm::dvec3& q1);

// A fixed-step march for a root of the polynomial c[0..n] on [t0, t1]: the first of `steps` equal steps over
// which its sign changes (0-based), or -1. A root pair closer together than a step is stepped over.
int march_sign_change(const double* c, int n, double t0, double t1, int steps);

}  // namespace rastray::geometry
