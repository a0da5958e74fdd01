#include "import/assimp_mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <cmath>

#include "common/image/file_bytes.h"
#include "common/scene/load/assimp_loader.h"
#include "common/scene/load/mesh_format_name.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"
#include "import/assimp_materials.h"
#include "import/checked_io_system.h"

namespace rastray {

namespace {

// Assimp's error string on one line, without its trailing newline or dot.
std::string assimp_reason(const char* error) {
  std::string why = printable(error ? error : "");
  while (!why.empty() && (why.back() == '.' || why.back() == ' ')) why.pop_back();
  return why.empty() ? "Assimp gave no reason" : why;
}

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) g[c][r] = m[r][c];  // Assimp stores rows, glm columns
  return g;
}

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// One placement of one mesh: the node tree's product of transforms down to the node that names it.
struct Instance {
  unsigned mesh;
  glm::dmat4 to_file;
};

struct NodeWalk {
  const aiScene& ai;
  const std::string& file;
  std::vector<const aiNode*> path;  // the current node's ancestors and itself
  std::vector<Instance> instances;
  uint64_t triangles = 0, vertices = 0;  // of every instance so far, for the limits

  void visit(const aiNode* node, const glm::dmat4& parent) {
    if (!node) return;
    for (const aiNode* up : path)
      if (up == node) throw InputError(file + ": node " + shortened(node->mName.C_Str()) + " is its own ancestor");
    if (path.size() >= size_t(kMaxNodeDepth))
      throw InputError(file + ": the node tree is deeper than " + std::to_string(kMaxNodeDepth) + " levels");
    glm::dmat4 to_file = parent * to_glm(node->mTransformation);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!std::isfinite(to_file[c][r]))
          throw InputError(file + ": node " + shortened(node->mName.C_Str()) + ": its transform is not finite");
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      unsigned m = node->mMeshes[i];
      if (m >= ai.mNumMeshes || !ai.mMeshes[m])
        throw InputError(file + ": node " + shortened(node->mName.C_Str()) + " names mesh " + std::to_string(m) +
                         " of " + std::to_string(ai.mNumMeshes));
      triangles += ai.mMeshes[m]->mNumFaces;
      vertices += ai.mMeshes[m]->mNumVertices;
      if (triangles > kMaxMeshFileTriangles)
        throw InputError(file + ": its nodes place more than " + std::to_string(kMaxMeshFileTriangles) +
                         " faces, the limit for one mesh file");
      if (vertices > kMaxImportedVertices)
        throw InputError(file + ": its nodes place more than " + std::to_string(kMaxImportedVertices) +
                         " vertices, the limit for one mesh file");
      instances.push_back({m, to_file});
    }
    path.push_back(node);
    for (unsigned i = 0; i < node->mNumChildren; ++i) visit(node->mChildren[i], to_file);
    path.pop_back();
  }
};

// The per-vertex arrays of one aiMesh, checked finite, appended in file space; its triangles after them.
struct MeshAppender {
  const std::string& file;
  const std::vector<int>& material_ids;  // per Assimp material: an imported material, or -1
  MeshData& mesh;
  bool any_uvs = false;
  size_t other_faces = 0;  // points and lines, skipped

  [[noreturn]] void not_finite(const aiMesh& m, unsigned v, const char* what) const {
    throw InputError(file + ": mesh " + shortened(m.mName.C_Str()) + ", vertex " + std::to_string(v) + ": " + what +
                     " is not finite");
  }

  void add_vertices(const aiMesh& m, const glm::dmat4& to_file) {
    glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(to_file)));  // inverse transpose
    bool normals = m.HasNormals(), uvs = m.HasTextureCoords(0);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      if (!finite(m.mVertices[v])) not_finite(m, v, "its position");
      const aiVector3D& p = m.mVertices[v];
      mesh.positions.push_back(glm::dvec3(to_file * glm::dvec4(p.x, p.y, p.z, 1.0)));
      glm::vec3 n(0);  // zero: computed by rastray
      if (normals) {
        if (!finite(m.mNormals[v])) not_finite(m, v, "its normal");
        glm::dvec3 w = normal_matrix * glm::dvec3(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
        if (std::isfinite(glm::length(w)) && glm::length(w) > 0) n = glm::vec3(glm::normalize(w));
      }
      mesh.normals.push_back(n);
      glm::vec2 uv(0);
      if (uvs) {
        if (!finite(m.mTextureCoords[0][v])) not_finite(m, v, "its texture coordinate");
        uv = glm::vec2(m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y);
      }
      mesh.uvs.push_back(uv);
    }
    any_uvs = any_uvs || uvs;
  }

  void add(const aiMesh& m, const glm::dmat4& to_file) {
    const uint32_t base = uint32_t(mesh.positions.size());
    add_vertices(m, to_file);
    int mat = material_ids.empty() ? -1 : material_ids.at(m.mMaterialIndex);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) {
        ++other_faces;
        continue;
      }
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= m.mNumVertices)
          throw InputError(file + ": mesh " + shortened(m.mName.C_Str()) + ", face " + std::to_string(f) + ": vertex " +
                           std::to_string(face.mIndices[k]) + " does not exist, the mesh has " +
                           std::to_string(m.mNumVertices));
      mesh.triangles.push_back(glm::uvec3(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]));
      mesh.materials.push_back(mat);
    }
  }
};

const aiScene* import(Assimp::Importer& importer, const std::filesystem::path& path, ImportedMesh& out) {
  auto* io = new CheckedIOSystem;  // the importer owns it
  importer.SetIOHandler(io);
  const aiScene* ai = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  const std::string file = path.string();
  for (const std::string& opened : io->opened)
    if (opened != file) out.input_files.push_back(opened);
  if (!io->refused.empty()) throw InputError(file + ": " + io->refused);
  if (!ai)
    throw InputError(file + ": could not be read as " + mesh_format_name(lower_extension(path)) + " (" +
                     assimp_reason(importer.GetErrorString()) + ")");
  if (!ai->mRootNode || (ai->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || ai->mNumMeshes == 0)
    throw InputError(file + ": no meshes in it (" + mesh_format_name(lower_extension(path)) + " read by Assimp)");
  return ai;
}

// Which of the file's materials some placed mesh uses.
std::vector<bool> used_materials(const aiScene& ai, const std::vector<Instance>& instances, const std::string& file) {
  std::vector<bool> used(ai.mNumMaterials, false);
  for (const Instance& i : instances) {
    unsigned m = ai.mMeshes[i.mesh]->mMaterialIndex;
    if (m >= ai.mNumMaterials)
      throw InputError(file + ": mesh " + std::to_string(i.mesh) + " names material " + std::to_string(m) + " of " +
                       std::to_string(ai.mNumMaterials));
    used[m] = true;
  }
  return used;
}

}  // namespace

ImportedMesh import_assimp_mesh(const std::filesystem::path& path, bool read_materials, uint64_t texture_bytes_used) {
  const std::string file = path.string();
  ImportedMesh out;
  Assimp::Importer importer;
  const aiScene& ai = *import(importer, path, out);

  NodeWalk walk{ai, file, {}, {}, 0, 0};
  walk.visit(ai.mRootNode, glm::dmat4(1.0));
  std::vector<int> material_ids;
  if (read_materials)
    material_ids = add_assimp_materials(ai, used_materials(ai, walk.instances, file), path, texture_bytes_used, out);

  MeshAppender appender{file, material_ids, out.mesh};
  for (const Instance& i : walk.instances) appender.add(*ai.mMeshes[i.mesh], i.to_file);
  if (out.mesh.triangles.empty())
    throw InputError(file + ": no triangles in it" +
                     (appender.other_faces ? " (" + std::to_string(appender.other_faces) + " points or lines)" : ""));
  if (appender.other_faces)
    out.warnings.push_back(file + ": " + std::to_string(appender.other_faces) +
                           " points and lines skipped (only triangles are drawn)");
  if (!appender.any_uvs) out.mesh.uvs.clear();
  return out;
}

}  // namespace rastray
