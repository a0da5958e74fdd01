#include "common/scene/load/obj_memory.h"

#include <algorithm>

#include "common/util/memory_budget.h"

namespace rastray {

namespace {
// tinyobjloader's float positions, uvs and normals (up to three times their size at their last growth), and per
// corner an index triple (12 bytes, 24 with spare capacity) in the shape, per face 9 bytes (18).
uint64_t tinyobj_kept(const ObjCounts& c) {
  const uint64_t attrib =
      bytes_plus(bytes_times(c.positions, 36), bytes_plus(bytes_times(c.texcoords, 24), bytes_times(c.normals, 36)));
  return bytes_plus(attrib, bytes_plus(bytes_times(c.corners, 24), bytes_times(c.faces, 18)));
}
}  // namespace

uint64_t obj_text_bound(const ObjCounts& c) {
  return bytes_plus(c.bytes, bytes_plus(bytes_times(c.relative_indices, 9), bytes_times(c.texcoords, 2)));
}

uint64_t obj_parse_bytes(const ObjCounts& c) {
  const uint64_t text = obj_text_bound(c);
  // The scan holds the file, its two halves of text and their concatenation (and 16 bytes a large face).
  const uint64_t scanning = bytes_plus(c.bytes, bytes_plus(bytes_times(text, 2), bytes_times(c.faces, 16)));
  // tinyobjloader parses a copy of the text through a string stream (three texts), and holds each face as a
  // face_t (32 bytes, 64 with spare capacity) with its own corner list (12 bytes a corner and a block header).
  const uint64_t faces = bytes_plus(bytes_times(c.faces, 80), bytes_times(c.corners, 12));
  return std::max(scanning, bytes_plus(bytes_times(text, 3), bytes_plus(tinyobj_kept(c), faces)));
}

uint64_t obj_build_bytes(const ObjCounts& c, uint64_t text, uint64_t distinct) {
  // Per distinct corner: a map node (64 bytes), the mesh's double position, float normal and uv (44, 88 with spare
  // capacity), area-weighted normals (36) and the scene's float vertex (32, 64). Per triangle (a face of n corners
  // makes n - 2): the mesh's indices and material (16, 32) and the scene's triangle and input index (20, 40).
  const uint64_t triangles = c.corners - std::min(c.corners, 2 * c.faces);
  const uint64_t mesh = bytes_plus(bytes_times(distinct, 252), bytes_times(triangles, 72));
  return bytes_plus(bytes_plus(text, tinyobj_kept(c)), mesh);
}

uint64_t obj_distinct_bound(const ObjCounts& c) {
  const uint64_t with_uv_or_normal = c.corners - std::min(c.corners, c.plain_corners);
  const uint64_t combinations = bytes_times(c.positions, bytes_times(c.texcoords + 1, c.normals + 1));
  return std::min(c.plain_corners, c.positions) + std::min(with_uv_or_normal, combinations);
}

uint64_t obj_load_bytes(const ObjCounts& c) {
  return std::max(obj_parse_bytes(c), obj_build_bytes(c, obj_text_bound(c), obj_distinct_bound(c)));
}

}  // namespace rastray
