// What rastray-import hands back for one mesh file (PLY, STL, OFF, glTF 2.0): the flattened mesh in the file's
// space (every node's transform applied, triangles only), its glTF materials and their textures as 8-bit sRGB,
// and the warnings and companion files of the import. Written by the child, read and checked by rastray
// (assimp_loader.cpp), in the reply format of common/util/reply_format.h.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/image/image8.h"
#include "common/scene/scene_builder.h"

namespace rastray {

struct ImportedMaterial {
  std::string name;
  glm::vec3 diffuse{0.8f};
  int texture = -1;  // index into ImportedMesh::textures, or -1
};

struct ImportedTexture {
  std::string name;
  Image8 srgb;  // sRGB-encoded, as the file holds it; rastray makes it linear
};

struct ImportedMesh {
  // mesh.materials: per triangle, an index into `materials`, or -1 for the caller's material. mesh.normals:
  // one per position, zero where the file has none (rastray computes those); mesh.uvs: empty or one each.
  MeshData mesh;
  std::vector<ImportedMaterial> materials;
  std::vector<ImportedTexture> textures;
  std::vector<std::string> warnings;
  std::vector<std::string> input_files;  // the files read besides the mesh (a glTF's .bin and images)
};

// Most vertices one mesh file may give (3 per triangle of the most triangles), materials and texts.
inline constexpr uint64_t kMaxImportedVertices = 3ull << 24;
inline constexpr uint64_t kMaxImportedTriangles = 1ull << 24;
inline constexpr uint64_t kMaxImportedMaterials = 1u << 16;
inline constexpr uint64_t kMaxImportedTexts = 1u << 16;
// Largest reply accepted: every array at its limit would be about 2.5 GiB, far past what a 2 GiB child could
// build; 3 GiB leaves room and still bounds what the parent reads.
inline constexpr uint64_t kMaxMeshReplyBytes = 3ull << 30;

void write_mesh_reply(int fd, const ImportedMesh& mesh);

// The reply checked field by field: counts within the limits above and within the bytes received, every
// index in range, every number finite, every texture within kMaxTextureSide and the texture memory limit
// given `texture_bytes_used` by the scene already. Throws BadReply; an InputError reply is thrown as
// InputError (its text made one line).
ImportedMesh read_mesh_reply(std::string_view reply, uint64_t texture_bytes_used);

}  // namespace rastray
