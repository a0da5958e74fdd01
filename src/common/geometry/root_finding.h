// How the raycaster finds the roots of a higher-order surface (the torus's quartic along the ray): the
// lecture's last slide, "numerical root finding, a bounding primitive first, or tessellate".
//   closed-form  Ferrari's quartic with Cardano's cubic, in double: exact in exact arithmetic, cancels in double
//   isolate      the derivative's roots split the chord into monotone pieces, one root each (polynomial.h);
//                a critical point within rounding of zero is a tangent root (the default: it never misses one)
//   sturm        a Sturm sequence counts the roots in an interval; bisect until each is alone, then polish
//   newton       Newton's method from the bounding volume's entry, no isolation: may land on a far root or none
//   march        sphere tracing with the surface's distance function, at most max_steps steps
// Every finder works on the ray in the torus's own frame scaled to unit size (torus.h), so none depends on the
// scene's unit. The bound clips the ray first: the quartic is solved only on the bounding volume's chord
// (restarted at its entry, so the coefficients stay small), and a ray that misses the volume costs no root
// finding at all.
#pragma once

namespace rastray::geometry {

enum class RootFinder { Isolate, ClosedForm, Sturm, Newton, March };
enum class RootBound { None, Sphere, Box };

struct RootFinding {
  RootFinder method = RootFinder::Isolate;
  RootBound bound = RootBound::Sphere;
  double tolerance = 1e-12;  // stop when the root is known to this fraction of the bounded chord's length
  int max_steps = 256;  // newton iterations, march steps

  bool operator==(const RootFinding&) const = default;
};

// What one ray's root finding did (for counting; optional everywhere).
struct RootStats {
  bool bound_rejected = false;  // the ray missed the bounding volume: no polynomial was formed
  int steps = 0;  // iterations spent: bisections + Newton steps, or march steps
};

}  // namespace rastray::geometry
