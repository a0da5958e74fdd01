// The quartic in t whose roots are where the line o + t d meets a torus (torus.h's implicit function along
// the line). With p = o + t d in the torus frame (axis z), |p|^2 = a t^2 + b t + c and K = R^2 - r^2 the
// textbook form is (|p|^2 + K)^2 - 4 R^2 (x^2 + y^2); the same polynomial is formed here as
//   G^2 + 4 R^2 (z^2 - r^2),  G = |p|^2 - R^2 - r^2 = a t^2 + b t + (c - R^2 - r^2),
// whose terms near the tube are of the size R^2 r^2 of the quartic itself, where the textbook's are 4 R^4 and
// cancel: for a thin tube (r << R) its constant term lost (R / r)^2 of its digits (measured: the isolate
// finder's median error on r / R = 1e-4 from 3 600 to 170 ulps, docs/analytic_surfaces.md).
// Far from the torus the coefficients are large and cancel all the same; ray_torus therefore restarts the
// parameter at the bounding volume first (pass that point as o and the restart distance is added back by the
// caller), in the torus's frame scaled to unit size.
#pragma once
#include "common/geometry/ray.h"
#include "common/geometry/torus.h"

namespace rastray::geometry {

// coeff[0..4]: the quartic's coefficients, lowest power first (poly_eval's order); coeff[4] = (d.d)^2.
// poly_eval(coeff, 4, t) == torus_implicit(torus, o + t d) up to rounding.
void torus_quartic(const Ray& ray, const Torus& torus, double coeff[5]);

}  // namespace rastray::geometry
