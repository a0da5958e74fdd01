// The raycaster's acceleration structure against the run's memory budget (common/util/memory_budget.h), checked at
// the entry points before it is built: the structure's internals are bvh_build.cpp's and accel/'s.
#pragma once
#include <cstdint>

#include "common/scene/scene.h"
#include "common/shading/render_options.h"

namespace rastray::raytrace {

// Bytes per primitive while the structure is built and used: the build's references (bounds and centroid),
// the binary nodes and primitive list, and the 4-wide BVH collapsed from them. Measured: 4194304 triangles of a
// grid, raytrace's peak 543 MB against 150 MB for the scene and 7 MB for the frame, about 92 bytes a primitive.
inline constexpr uint64_t kAccelBytesPerPrimitive = 128;

// Throws InputError naming the scene's primitives and --accel when building options.accel over `scene` would pass
// options.memory with the scene and its frame buffers.
void check_accel_memory(const Scene& scene, const RenderOptions& options);

}  // namespace rastray::raytrace
