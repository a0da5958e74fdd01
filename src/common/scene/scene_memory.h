// What a scene holds in memory, for the memory budget's checks (common/util/memory_budget.h): every check of
// a later allocation adds it, so the budget bounds the run's total and not each allocation alone.
#pragma once
#include <cstdint>

#include "common/scene/scene.h"

namespace rastray {

// Bytes of the scene's arrays (by capacity) and textures; names, warnings and file lists are left out (small).
uint64_t scene_bytes(const Scene& scene);

}  // namespace rastray
