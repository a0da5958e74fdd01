// `rastray accuracy --roots`: the lecture's last slide measured. On a scene's tori, cylinders and capsules,
// every root finder of the raycaster and every tessellation level of the rasterizer against a double-double
// reference root per pixel: depth error and silhouette error against run time, one plot ("root finding or
// tessellate"), and the root finders on the stiff tori (rays grazing the inner equator, thin tori, a torus 1e5
// from the origin, one view at the scales 1e-6, 1 and 1e6 and moved 1e5 away).
#pragma once
#include <string>

#include "common/util/memory_budget.h"

namespace rastray::cli {

struct RootsArgs {
  std::string scene, out, size;
  int threads = 2;
  bool json = false;
  MemoryBudget memory;  // --memory-budget
};

int run_roots(const RootsArgs& args);

}  // namespace rastray::cli
