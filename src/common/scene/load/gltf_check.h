// A glTF document's JSON checked for what crashes Assimp 5.2 before Assimp reads it (found by
// fuzz_mesh_formats): only the fields below; the rest is Assimp's to check, and it says what is wrong.
#pragma once
#include <cstdint>
#include <string>

namespace rastray {

// Most nodes a glTF's scenes may place, counting a node shared by several parents once per path.
inline constexpr uint64_t kMaxNodePlacements = 1ull << 20;

// The JSON of a .gltf, or of a .glb's first chunk. Throws InputError naming `file` when it is not valid
// JSON in UTF-8 (as the spec asks; Assimp's parser takes ill-formed UTF-8), or an image's mimeType is not
// "image/png" or "image/jpeg" (the two the spec allows; Assimp read past a null pointer on one without a '/'),
// a primitive is a line loop (mode 2, on which Assimp read through a null pointer), or an accessor reaches
// past its buffer view or a view past its buffer (where Assimp read past the buffer's end), or the scenes
// place more than kMaxNodePlacements nodes or nest them deeper than kMaxNodeDepth.
void check_gltf_json(const std::string& json, const std::string& file);

}  // namespace rastray
