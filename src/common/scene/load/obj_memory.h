// What loading an OBJ holds at its peak, estimated from the scan's first-pass counts (obj_validate.h) before the
// checked text is made and tinyobjloader parses it. An OBJ of small faces takes about 25 times its size (2.5
// million `f 1 2 3` lines: 20 MB of text, 500 MB loaded), so the 1 GiB file limit alone does not bound it.
#pragma once
#include <cstdint>

#include "common/scene/load/obj_validate.h"

namespace rastray {

// Upper bounds in bytes, vectors counted at up to twice their size (as growth by doubling leaves them), and up
// to three times for the arrays whose last growth may be the peak. Up to tinyobjloader's result: the file and
// the scan's text; tinyobjloader's arrays, its faces while it parses and the copies of the text it parses.
uint64_t obj_parse_bytes(const ObjCounts& counts);
// Then the loader's mesh, on top of what tinyobjloader keeps: one vertex per distinct (position, uv, normal)
// corner, `distinct` of them, and the triangles, each with the scene's share. `text` is the scan's text.
uint64_t obj_build_bytes(const ObjCounts& counts, uint64_t text, uint64_t distinct);
// The most distinct corners the counts allow: a corner naming a position alone is one of the positions; one with
// a uv or a normal may be new every time.
uint64_t obj_distinct_bound(const ObjCounts& counts);
// The most the scan's text can be: every statement as written, but negative indices written out (up to 9 bytes
// more each) and a lone `vt u` given its v.
uint64_t obj_text_bound(const ObjCounts& counts);
// The whole load's bound from the counts alone: the larger of the two phases, with the distinct corners' bound.
uint64_t obj_load_bytes(const ObjCounts& counts);

}  // namespace rastray
