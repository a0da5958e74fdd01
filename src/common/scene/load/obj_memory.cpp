#include "common/scene/load/obj_memory.h"

#include <algorithm>

#include "common/util/memory_budget.h"

namespace rastray {

uint64_t obj_load_bytes(const ObjCounts& c) {
  // The scan's text: every statement as written, but negative indices written out (up to 9 bytes more each) and a
  // lone `vt u` given its v. The scan holds the file, its two halves of text and their concatenation.
  const uint64_t text = bytes_plus(c.bytes, bytes_plus(bytes_times(c.relative_indices, 9), bytes_times(c.texcoords, 2)));
  const uint64_t scanning = bytes_plus(c.bytes, bytes_plus(bytes_times(text, 2), bytes_times(c.faces, 16)));
  // tinyobjloader: float positions, uvs and normals; per corner an index triple (12 bytes) in the shape and, while
  // it parses, in its face's own list; per face a face_t (32 bytes, 64 with spare capacity) and its list's heap
  // block header, and then 9 bytes in the shape. It parses a copy of the text through a string stream (two more).
  const uint64_t attrib =
      bytes_plus(bytes_times(c.positions, 24), bytes_plus(bytes_times(c.texcoords, 16), bytes_times(c.normals, 24)));
  const uint64_t shape = bytes_plus(bytes_times(c.corners, 24), bytes_times(c.faces, 18));
  const uint64_t faces = bytes_plus(bytes_times(c.faces, 80), bytes_times(c.corners, 12));
  const uint64_t parsing = bytes_plus(bytes_plus(bytes_times(text, 3), attrib), bytes_plus(shape, faces));
  // The loader: one vertex per distinct (position, uv, normal) corner, which needs a corner naming a new position,
  // uv or normal: a map node (64 bytes), double position, float normal and uv (44, 88 with spare capacity), the
  // area-weighted normals (36) and the scene's float vertex (32, 64); per triangle (a face of n corners makes n - 2)
  // the mesh's indices and material (16, 32) and the scene's triangle and input index (20, 40).
  const uint64_t uv_or_normal = c.corners - std::min(c.corners, c.plain_corners);
  const uint64_t combinations = bytes_times(c.positions, bytes_times(c.texcoords + 1, c.normals + 1));
  const uint64_t distinct = std::min(c.plain_corners, c.positions) + std::min(uv_or_normal, combinations);
  const uint64_t triangles = c.corners - std::min(c.corners, 2 * c.faces);
  const uint64_t building = bytes_plus(bytes_plus(text, bytes_plus(attrib, shape)),
                                       bytes_plus(bytes_times(distinct, 252), bytes_times(triangles, 72)));
  return std::max({scanning, parsing, building});
}

}  // namespace rastray
