// A glTF document's JSON checked for what crashes Assimp 5.2 before Assimp reads it (found by
// fuzz_mesh_formats): only the fields below; the rest is Assimp's to check, and it says what is wrong.
#pragma once
#include <cstdint>
#include <string>

namespace rastray {

// Most nodes a glTF's scenes may place, counting a node shared by several parents once per path.
inline constexpr uint64_t kMaxNodePlacements = 1ull << 20;
// Deepest nesting of JSON arrays and objects (Assimp's parser recursed until its stack overflowed).
inline constexpr int kMaxJsonDepth = 256;
// Longest data: URI header, "data:image/png;base64," (Assimp keeps its offsets in single bytes).
inline constexpr size_t kMaxDataUriHeader = 100;

// The JSON of a .gltf, or of a .glb's first chunk. Throws InputError naming `file` when it nests deeper than
// kMaxJsonDepth, is not valid JSON in UTF-8 (as the spec asks; Assimp's parser takes ill-formed UTF-8), is
// not glTF 2.0 (asset.version), has a data: URI without TYPE/SUBTYPE or an absolute path as a uri, a strip or
// fan too short for one face, or an image's mimeType is not
// "image/png" or "image/jpeg" (the two the spec allows; Assimp read past a null pointer on one without a '/'),
// a primitive is a line loop (mode 2, on which Assimp read through a null pointer), or an accessor reaches
// past its buffer view or a view past its buffer (where Assimp read past the buffer's end), or the scenes
// place more than kMaxNodePlacements nodes or nest them deeper than kMaxNodeDepth.
void check_gltf_json(const std::string& json, const std::string& file);

}  // namespace rastray
