// The stiff tori of `rastray accuracy --roots`: ray sets where a root finder can fail, each ray with its
// double-double reference root, and how each finder does on them.
#pragma once
#include <string>
#include <vector>

#include "common/geometry/ray.h"
#include "common/geometry/root_finding.h"
#include "common/geometry/torus.h"

namespace rastray::cli {

struct StiffTorusCase {
  std::string name, what;
  geometry::Torus torus;
  std::vector<geometry::Ray> rays;
};

// Grazing the inner equator (rays along the axis at R - r + delta), thin tori (r / R = 1e-3 and 1e-4), the
// default torus 1e5 from the origin seen from a camera beside it, and one view at the scales 1e-6, 1 and 1e6
// and moved 1e5 from the origin.
std::vector<StiffTorusCase> stiff_tori();

struct FinderOnCase {
  int rays = 0, reference_hits = 0;
  int missed = 0;  // the reference hits, the finder does not
  int false_hits = 0;  // the finder hits where the reference misses
  int wrong_root = 0;  // both hit, but not the same root (relative difference above 1e-6)
  double median_ulps = 0, max_ulps = 0;  // over the right roots, in double ulps of the reference t
  double time_ns = 0;  // per ray
};

FinderOnCase run_finder(const StiffTorusCase& c, const geometry::RootFinding& finding);

}  // namespace rastray::cli
