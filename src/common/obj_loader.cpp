#include "common/obj_loader.h"

#include <cmath>
#include <map>
#include <set>
#include <tiny_obj_loader.h>

#include "common/errors.h"
#include "common/input_file.h"
#include "common/obj_validate.h"
#include "common/scene_builder.h"
#include "common/text_lines.h"

namespace rastray {

namespace {

// Each distinct (position, normal, uv) index triple becomes one vertex.
struct IndexKey {
  int v, n, t;
  bool operator<(const IndexKey& o) const { return std::tie(v, n, t) < std::tie(o.v, o.n, o.t); }
};

// The checked text of every material library the OBJ names, joined; missing ones are warnings.
struct Libraries {
  std::string text;
  std::set<std::string> materials;
  std::string names;  // for messages: "a.mtl, b.mtl"
};

Libraries read_libraries(const ObjScan& scan, const std::filesystem::path& obj_path, std::vector<std::string>& warnings) {
  Libraries libs;
  std::set<std::filesystem::path> seen;
  const std::string file = obj_path.string();
  for (const ObjLibrary& lib : scan.libraries) {
    std::filesystem::path path = obj_path.parent_path() / lib.name;
    if (!seen.insert(path).second) continue;
    if (std::optional<std::string> why = missing_or_unreadable(path)) {
      warnings.push_back(where(file, lib.line) + ": material library " + path.string() + ": " + *why +
                         "; its materials are drawn in the default grey");
      continue;
    }
    MtlScan mtl = scan_mtl(read_input_file(path, "an MTL material library", kMaxObjFileBytes), path.string());
    libs.text += mtl.text;
    libs.materials.insert(mtl.materials.begin(), mtl.materials.end());
    warnings.insert(warnings.end(), mtl.warnings.begin(), mtl.warnings.end());
    libs.names += (libs.names.empty() ? "" : ", ") + lib.name;
  }
  return libs;
}

}  // namespace

void append_obj(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world, int material_override) {
  const std::string file = path.string();
  ObjScan scan = scan_obj(read_input_file(path, "an OBJ mesh", kMaxObjFileBytes), file);
  scene.input_files.push_back(file);
  scene.warnings.insert(scene.warnings.end(), scan.warnings.begin(), scan.warnings.end());
  Libraries libs = read_libraries(scan, path, scene.warnings);
  for (const ObjLibrary& lib : scan.libraries) scene.input_files.push_back((path.parent_path() / lib.name).string());
  // Materials used but not defined: one warning for all of them (a missing library already said why).
  std::vector<const ObjLibrary*> undefined;
  for (const ObjLibrary& use : scan.material_uses)
    if (!libs.materials.count(use.name)) undefined.push_back(&use);
  bool library_lost = libs.names.empty() && !scan.libraries.empty();
  if (material_override < 0 && !undefined.empty() && !library_lost) {
    std::string more = undefined.size() > 1 ? " (and " + std::to_string(undefined.size() - 1) + " more)" : "";
    scene.warnings.push_back(where(file, undefined[0]->line) + ": usemtl " + printable(undefined[0]->name) + more + ": " +
                             (libs.names.empty() ? "no mtllib names a material library" : "not defined in " + libs.names) +
                             "; those faces are drawn in the default grey");
  }

  // tinyobjloader parses only the checked text; one mtllib line (first, so every usemtl finds its
  // material) stands for all the libraries, whose checked text is passed beside it.
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  std::string obj_text = (libs.text.empty() ? "" : "mtllib materials.mtl\n") + scan.text;
  if (!reader.ParseFromString(obj_text, libs.text, config)) {
    std::string err = reader.Error();
    for (char& c : err) if (c == '\n') c = ' ';
    while (!err.empty() && err.back() == ' ') err.pop_back();
    throw InputError(file + ": could not be parsed as OBJ (" + (err.empty() ? "tinyobjloader failed" : err) + ")");
  }
  // tinyobjloader's warnings are about what the scan already checked or said; they are not repeated.
  const tinyobj::attrib_t& attrib = reader.GetAttrib();

  // Materials from the .mtl; textures through stb_image, loaded once per file name.
  std::vector<int> material_ids;
  std::map<std::string, int> texture_ids;
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    Material mat;
    mat.name = m.name;
    mat.diffuse = glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
    mat.specular = glm::vec3(m.specular[0], m.specular[1], m.specular[2]);
    mat.shininess = m.shininess > 0 ? float(m.shininess) : 32.0f;
    if (!m.diffuse_texname.empty() && material_override < 0) {
      std::filesystem::path tex_path = path.parent_path() / m.diffuse_texname;
      scene.input_files.push_back(tex_path.string());
      auto it = texture_ids.find(tex_path.string());
      if (it == texture_ids.end()) {
        std::optional<Texture> texture = load_optional_texture(tex_path, file + ": material " + printable(m.name), scene.warnings);
        int id = -1;
        if (texture) {
          scene.textures.push_back(std::move(*texture));
          id = int(scene.textures.size()) - 1;
        }
        it = texture_ids.emplace(tex_path.string(), id).first;
      }
      mat.texture = it->second;
    }
    scene.materials.push_back(mat);
    material_ids.push_back(int(scene.materials.size()) - 1);
  }

  MeshData mesh;
  std::map<IndexKey, uint32_t> vertex_of;
  bool has_normals = !attrib.normals.empty(), has_uvs = !attrib.texcoords.empty();
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& ids = shape.mesh.indices;
    for (size_t f = 0; f + 2 < ids.size(); f += 3) {
      glm::uvec3 tri;
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t& ix = ids[f + k];
        // The scan resolved and bounded every index; this guards the invariant, not user input.
        if (ix.vertex_index < 0 || size_t(3 * size_t(ix.vertex_index) + 2) >= attrib.vertices.size())
          throw std::logic_error(file + ": tinyobjloader returned vertex index " + std::to_string(ix.vertex_index) +
                                 " of " + std::to_string(attrib.vertices.size() / 3));
        if (ix.normal_index < 0) has_normals = false;
        if (ix.texcoord_index < 0) has_uvs = false;
        IndexKey key{ix.vertex_index, ix.normal_index, ix.texcoord_index};
        auto [it, fresh] = vertex_of.emplace(key, uint32_t(mesh.positions.size()));
        if (fresh) {
          const float* p = &attrib.vertices[3 * size_t(ix.vertex_index)];
          mesh.positions.push_back(glm::dvec3(p[0], p[1], p[2]));
          glm::vec3 n(0);
          if (ix.normal_index >= 0 && 3 * size_t(ix.normal_index) + 2 < attrib.normals.size())
            n = glm::vec3(attrib.normals[3 * size_t(ix.normal_index)], attrib.normals[3 * size_t(ix.normal_index) + 1],
                          attrib.normals[3 * size_t(ix.normal_index) + 2]);
          mesh.normals.push_back(n);
          glm::vec2 uv(0);
          if (ix.texcoord_index >= 0 && 2 * size_t(ix.texcoord_index) + 1 < attrib.texcoords.size())
            uv = glm::vec2(attrib.texcoords[2 * size_t(ix.texcoord_index)],
                           attrib.texcoords[2 * size_t(ix.texcoord_index) + 1]);
          mesh.uvs.push_back(uv);
        }
        tri[k] = it->second;
      }
      mesh.triangles.push_back(tri);
      int mid = f / 3 < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f / 3] : -1;
      int material = material_override >= 0 ? material_override
                     : (mid >= 0 && size_t(mid) < material_ids.size()) ? material_ids[mid]
                                                                      : 0;
      mesh.materials.push_back(material);
    }
  }
  if (mesh.triangles.empty()) throw InputError(file + ": no faces left after triangulation");
  // Finite and in float range by the scan; a transform can still overflow them (JSON scenes).
  for (const glm::dvec3& p : mesh.positions) {
    glm::dvec3 w = glm::dvec3(to_world * glm::dvec4(p, 1.0));
    if (!fits_float(w.x) || !fits_float(w.y) || !fits_float(w.z))
      throw InputError(file + ": a vertex lands outside the float range after the mesh's transform");
  }
  if (!has_normals) mesh.normals = area_weighted_normals(mesh.positions, mesh.triangles);
  if (!has_uvs) mesh.uvs.clear();
  append_mesh(scene, mesh, to_world, 0);
}

}  // namespace rastray
