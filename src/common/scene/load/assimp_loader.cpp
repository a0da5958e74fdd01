#include "common/scene/load/assimp_loader.h"

#include "common/image/file_bytes.h"
#include "common/scene/load/mesh_format_name.h"
#include "common/scene/load/mesh_reply.h"
#include "common/scene/load/mesh_size_check.h"
#include "common/scene/load/texture_file.h"
#include "common/scene/scene_builder.h"
#include "common/scene/scene_extent.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/line_tokenizer.h"
#include "common/util/reply_format.h"

namespace rastray {

namespace {

// Assimp runs in rastray-import (src/import/); what it gives back is checked by read_mesh_reply, and any
// other end of the child (a signal, a limit, a malformed reply) is one line naming the file.
ImportedMesh import_in_child(const std::filesystem::path& path, bool read_materials, uint64_t texture_bytes_used,
                             const ChildLimits& limits) {
  const std::string file = path.string();
  ChildPath child = child_path(path);
  std::vector<std::string> args{"mesh", child.open.string(), read_materials ? "materials" : "no-materials",
                                std::to_string(texture_bytes_used)};
  ChildRun run = run_sandboxed(importer_executable(), args, limits, kMaxMeshReplyBytes);
  auto failed = [&](const std::string& why) {
    return InputError(file + ": the " + mesh_format_name(lower_extension(path)) +
                      " importer (Assimp) failed on it: " + why);
  };
  if (run.end != ChildRun::End::Exited || run.exit_code != 0) throw failed(child_failure(run, limits));
  try {
    ImportedMesh mesh = read_mesh_reply(run.reply, texture_bytes_used);
    for (std::string& w : mesh.warnings) w = child.shown(w);
    for (std::string& f : mesh.input_files) f = child.shown(f);
    return mesh;
  } catch (const BadReply& e) {
    throw failed("a malformed reply (" + printable(e.what()) + ")");
  } catch (const InputError& e) {
    throw InputError(child.shown(e.what()));
  }
}

// The imported textures and materials join the scene's; each triangle's material becomes a scene index.
void add_materials(Scene& scene, ImportedMesh& imported, int fallback) {
  uint64_t used = texture_bytes(scene.textures);
  std::vector<int> texture_ids;
  for (ImportedTexture& t : imported.textures) {
    used = charge_texture(used, t.srgb.width, t.srgb.height, t.name);
    scene.textures.push_back(linear_texture(t.name, t.srgb));
    texture_ids.push_back(int(scene.textures.size()) - 1);
  }
  std::vector<int> material_ids;
  for (const ImportedMaterial& m : imported.materials) {
    Material mat;
    mat.name = m.name;
    mat.diffuse = m.diffuse;
    mat.specular = glm::vec3(0);
    mat.texture = m.texture < 0 ? -1 : texture_ids[size_t(m.texture)];
    scene.materials.push_back(mat);
    material_ids.push_back(int(scene.materials.size()) - 1);
  }
  for (int& m : imported.mesh.materials) m = m < 0 ? fallback : material_ids[size_t(m)];
}

}  // namespace

void append_assimp_mesh(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world,
                        int material_override, const ChildLimits& limits) {
  const std::string file = path.string();
  const std::string ext = lower_extension(path);
  check_declared_sizes(read_input_file(path, "a " + mesh_format_name(ext) + " mesh", kMaxMeshFileBytes), ext, file);
  scene.input_files.push_back(file);
  bool gltf = ext == ".gltf" || ext == ".glb";  // PLY, STL, OFF: the default grey (mesh_reply.h)
  ImportedMesh imported = import_in_child(path, material_override < 0 && gltf, texture_bytes(scene.textures), limits);
  for (const std::string& f : imported.input_files) scene.input_files.push_back(f);
  for (const std::string& w : imported.warnings) scene.warnings.push_back(w);
  add_materials(scene, imported, material_override < 0 ? 0 : material_override);

  MeshData& mesh = imported.mesh;
  if (mesh.triangles.empty()) throw InputError(file + ": no triangles in it");
  for (const glm::dvec3& p : mesh.positions)
    if (!within_scene_extent(glm::dvec3(to_world * glm::dvec4(p, 1.0))))
      throw InputError(file +
                       ": a vertex lands too far out after the node transforms and the mesh's transform, "
                       "expected every vertex " +
                       std::string(kSceneExtentText));
  // Meshes without normals get area-weighted ones, as OBJ faces without vn do.
  std::vector<glm::vec3> computed = area_weighted_normals(mesh.positions, mesh.triangles);
  for (size_t v = 0; v < mesh.normals.size(); ++v)
    if (mesh.normals[v] == glm::vec3(0)) mesh.normals[v] = computed[v];
  append_mesh(scene, mesh, to_world, 0);
}

}  // namespace rastray
