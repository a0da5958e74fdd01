// The quartic in t whose roots are where the line o + t d meets a torus (torus.h's implicit function along
// the line): with p = o + t d in the torus frame (axis z), |p|^2 = a t^2 + b t + c, the distance to the axis
// squared x^2 + y^2 = a' t^2 + b' t + c', and K = R^2 - r^2,
//   (a t^2 + b t + c + K)^2 - 4 R^2 (a' t^2 + b' t + c') = 0.
// Far from the torus the coefficients are large and cancel; ray_torus therefore restarts the parameter
// at the bounding sphere first (pass that point as o and the restart distance is added back by the caller).
#pragma once
#include "common/geometry/ray.h"
#include "common/geometry/torus.h"

namespace rastray::geometry {

// coeff[0..4]: the quartic's coefficients, lowest power first (poly_eval's order); coeff[4] = (d.d)^2.
// poly_eval(coeff, 4, t) == torus_implicit(torus, o + t d) up to rounding.
void torus_quartic(const Ray& ray, const Torus& torus, double coeff[5]);

}  // namespace rastray::geometry
