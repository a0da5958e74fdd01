// What loading an OBJ holds at its peak, estimated from the scan's first-pass counts (obj_validate.h) before the
// checked text is made and tinyobjloader parses it. An OBJ of small faces takes about 25 times its size (a
// million `f 1 2 3` lines: 8 MB of text, 196 MB loaded), so the 1 GiB file limit alone does not bound it.
#pragma once
#include <cstdint>

#include "common/scene/load/obj_validate.h"

namespace rastray {

// An upper bound in bytes: the file and the scan's text; tinyobjloader's arrays, its faces while it parses and
// the text's copies it makes; then the loader's vertices (one per distinct corner), triangles and the scene's
// share. Vectors are counted at up to twice their size, as growth by doubling leaves them.
uint64_t obj_load_bytes(const ObjCounts& counts);

}  // namespace rastray
