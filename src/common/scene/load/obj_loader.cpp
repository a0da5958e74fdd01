#include "common/scene/load/obj_loader.h"

#include <tiny_obj_loader.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "common/scene/load/face_triangulation.h"
#include "common/scene/load/obj_memory.h"
#include "common/scene/load/obj_validate.h"
#include "common/scene/scene_builder.h"
#include "common/scene/scene_extent.h"
#include "common/scene/scene_memory.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/line_tokenizer.h"
#include "common/util/warnings.h"

namespace rastray {

namespace {

// Each distinct (position, normal, uv) index triple becomes one vertex.
struct IndexKey {
  int v, n, t;
  bool operator<(const IndexKey& o) const { return std::tie(v, n, t) < std::tie(o.v, o.n, o.t); }
};

// Each distinct (position, normal, uv) index triple of tinyobjloader's becomes one vertex of the mesh.
struct FaceCorners {
  FaceCorners(const tinyobj::attrib_t& a, const std::string& f, MeshData& m) : attrib(a), file(f), mesh(m) {}
  const tinyobj::attrib_t& attrib;
  const std::string& file;
  MeshData& mesh;
  std::map<IndexKey, uint32_t> vertex_of;
  std::vector<glm::vec3> scratch;
  bool has_normals = true, has_uvs = true;  // every corner so far has one

  // The float positions of a face's `n` corners.
  std::span<const glm::vec3> positions(const tinyobj::index_t* ix, size_t n) {
    scratch.clear();
    for (size_t k = 0; k < n; ++k) scratch.push_back(position(ix[k]));
    return scratch;
  }

  glm::vec3 position(const tinyobj::index_t& ix) const {
    // The scan resolved and bounded every index; this guards the invariant, not user input.
    if (ix.vertex_index < 0 || size_t(3 * size_t(ix.vertex_index) + 2) >= attrib.vertices.size())
      throw std::logic_error(file + ": tinyobjloader returned vertex index " + std::to_string(ix.vertex_index) +
                             " of " + std::to_string(attrib.vertices.size() / 3));
    const float* p = &attrib.vertices[3 * size_t(ix.vertex_index)];
    return glm::vec3(p[0], p[1], p[2]);
  }

  uint32_t vertex(const tinyobj::index_t& ix) {
    if (ix.normal_index < 0) has_normals = false;
    if (ix.texcoord_index < 0) has_uvs = false;
    IndexKey key{ix.vertex_index, ix.normal_index, ix.texcoord_index};
    auto [it, fresh] = vertex_of.emplace(key, uint32_t(mesh.positions.size()));
    if (!fresh) return it->second;
    mesh.positions.push_back(glm::dvec3(position(ix)));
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
    return it->second;
  }
};

// The checked text of every material library the OBJ names, joined; missing ones are warnings.
struct Libraries {
  std::string text;
  std::set<std::string> materials;
  std::string names;  // for messages: "a.mtl, b.mtl"
};

Libraries read_libraries(const ObjScan& scan, const std::filesystem::path& obj_path, std::vector<std::string>& warnings,
                         const MemoryBudget& budget) {
  Libraries libs;
  std::set<std::filesystem::path> seen;
  const std::string file = obj_path.string();
  RepeatedWarning missing("missing or unreadable material libraries (their materials are drawn in the default grey)");
  for (const ObjLibrary& lib : scan.libraries) {
    std::filesystem::path path = obj_path.parent_path() / lib.name;
    if (!seen.insert(path).second) continue;
    if (std::optional<std::string> why = missing_or_unreadable(path)) {
      missing.add(where(file, lib.line) + ": material library " + path.string() + ": " + *why +
                  "; its materials are drawn in the default grey");
      continue;
    }
    // Read, scanned and joined: about three times its size, with what the libraries before it hold.
    budget.check(bytes_times(file_bytes_of(path), 3), path.string(), "to read", libs.text.size());
    MtlScan mtl = scan_mtl(read_input_file(path, "an MTL material library", kMaxObjFileBytes), path.string());
    libs.text += mtl.text;
    libs.materials.insert(mtl.materials.begin(), mtl.materials.end());
    warnings.insert(warnings.end(), mtl.warnings.begin(), mtl.warnings.end());
    libs.names += (libs.names.empty() ? "" : ", ") + lib.name;
  }
  missing.flush_into(warnings, file);
  return libs;
}

// The textures of the materials some face uses, each file read once; -1 for a material without one (or
// with a missing one, a warning). Their sizes are charged to the texture memory limit first, from the
// files' headers, so a texture that would pass it is refused before anything is decoded.
std::vector<int> load_used_textures(const std::vector<tinyobj::material_t>& materials, const std::vector<bool>& used,
                                    const std::filesystem::path& obj_path, Scene& scene, const MemoryBudget& budget) {
  const std::string file = obj_path.string();
  auto texture_path = [&](size_t m) { return obj_path.parent_path() / materials[m].diffuse_texname; };
  std::map<std::filesystem::path, int> ids;  // -1: missing; else, until loaded, 0
  std::vector<std::filesystem::path> wanted;
  RepeatedWarning missing("missing or unreadable textures (their materials use their diffuse colour)");
  uint64_t bytes = texture_bytes(scene.textures);
  TextureBudget memory(budget, scene_bytes(scene));
  for (size_t m = 0; m < materials.size(); ++m) {
    if (!used[m] || materials[m].diffuse_texname.empty() || !ids.emplace(texture_path(m), -1).second) continue;
    if (std::optional<std::string> warning =
            missing_texture_warning(texture_path(m), file + ": material " + shortened(materials[m].name))) {
      missing.add(*warning);
      continue;
    }
    ImageSize size = texture_file_size(texture_path(m));
    bytes = charge_texture(bytes, size.width, size.height, texture_path(m).string());
    memory.charge(size.width, size.height, file_bytes_of(texture_path(m)), texture_path(m).string());
    wanted.push_back(texture_path(m));
  }
  missing.flush_into(scene.warnings, file);
  for (const std::filesystem::path& path : wanted) {
    scene.textures.push_back(load_texture_file(path));
    ids[path] = int(scene.textures.size()) - 1;
  }
  std::vector<int> texture_of(materials.size(), -1);
  for (size_t m = 0; m < materials.size(); ++m)
    if (used[m] && !materials[m].diffuse_texname.empty()) texture_of[m] = ids[texture_path(m)];
  return texture_of;
}

}  // namespace

namespace {

// Materials used but not defined: one warning for all of them (a missing library already said why).
void warn_undefined_materials(const ObjScan& scan, const Libraries& libs, const std::string& file,
                              int material_override, Scene& scene) {
  std::vector<const ObjLibrary*> undefined;
  for (const ObjLibrary& use : scan.material_uses)
    if (!libs.materials.count(use.name)) undefined.push_back(&use);
  bool library_lost = libs.names.empty() && !scan.libraries.empty();
  if (material_override < 0 && !undefined.empty() && !library_lost) {
    std::string more = undefined.size() > 1 ? " (and " + std::to_string(undefined.size() - 1) + " more)" : "";
    scene.warnings.push_back(
        where(file, undefined[0]->line) + ": usemtl " + shortened(undefined[0]->name) + more + ": " +
        (libs.names.empty() ? "no mtllib names a material library" : "not defined in " + libs.names) +
        "; those faces are drawn in the default grey");
  }
}

// tinyobjloader parses only the checked text; one mtllib line (first, so every usemtl finds its
// material) stands for all the libraries, whose checked text is passed beside it.
void parse_checked(const ObjScan& scan, const Libraries& libs, const std::string& file, tinyobj::ObjReader& reader) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // faces are cut here (face_triangulation.h)
  config.vertex_color = false;
  std::string obj_text = (libs.text.empty() ? "" : "mtllib materials.mtl\n") + scan.text;
  if (!reader.ParseFromString(obj_text, libs.text, config)) {
    std::string err = reader.Error();
    for (char& c : err)
      if (c == '\n') c = ' ';
    while (!err.empty() && err.back() == ' ') err.pop_back();
    throw InputError(file + ": could not be parsed as OBJ (" + (err.empty() ? "tinyobjloader failed" : err) + ")");
  }
}

// Materials from the .mtl; the textures of those some face uses (none with an override) through stb_image.
// Returns the scene's material index of each of the file's materials.
std::vector<int> add_materials(const tinyobj::ObjReader& reader, const std::filesystem::path& path,
                               int material_override, Scene& scene, const MemoryBudget& budget) {
  const std::vector<tinyobj::material_t>& materials = reader.GetMaterials();
  std::vector<bool> used(materials.size(), false);
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (int mid : shape.mesh.material_ids)
      if (material_override < 0 && mid >= 0 && size_t(mid) < used.size()) used[mid] = true;
  std::vector<int> texture_of = load_used_textures(materials, used, path, scene, budget);
  std::vector<int> material_ids;
  for (size_t i = 0; i < materials.size(); ++i) {
    const tinyobj::material_t& m = materials[i];
    Material mat;
    mat.name = m.name;
    mat.diffuse = glm::vec3(m.diffuse[0], m.diffuse[1], m.diffuse[2]);
    mat.specular = glm::vec3(m.specular[0], m.specular[1], m.specular[2]);
    mat.shininess = m.shininess > 0 ? float(m.shininess) : 32.0f;
    mat.texture = texture_of[i];
    // Named textures are inputs whether or not they are read: no output may overwrite one.
    if (!m.diffuse_texname.empty()) scene.input_files.push_back((path.parent_path() / m.diffuse_texname).string());
    scene.materials.push_back(mat);
    material_ids.push_back(int(scene.materials.size()) - 1);
  }
  return material_ids;
}

// What loading the OBJ needs, said in the refusal.
std::string load_words(const ObjCounts& c) {
  return "to load (" + std::to_string(c.positions) + " vertices, " + std::to_string(c.faces) + " faces)";
}

// Refuses, before the mesh is built, an OBJ whose mesh would pass the budget: checked with the bound on its distinct
// corners when that fits (obj_memory.h), else with their exact count, from the parsed index triples sorted (12
// bytes a corner for a moment, less than what tinyobjloader's parse has just freed).
void check_build_memory(const tinyobj::ObjReader& reader, const ObjCounts& c, uint64_t text, const std::string& file,
                        const MemoryBudget& budget, uint64_t held) {
  if (budget.allows(bytes_plus(held, obj_build_bytes(c, text, obj_distinct_bound(c))))) return;
  std::vector<std::array<int, 3>> corners;
  corners.reserve(c.corners);
  for (const tinyobj::shape_t& shape : reader.GetShapes())
    for (const tinyobj::index_t& ix : shape.mesh.indices)
      corners.push_back({ix.vertex_index, ix.normal_index, ix.texcoord_index});
  std::sort(corners.begin(), corners.end());
  const uint64_t distinct = uint64_t(std::unique(corners.begin(), corners.end()) - corners.begin());
  corners = {};
  budget.check(obj_build_bytes(c, text, distinct), file, load_words(c), held);
}

// Every face cut into triangles (face_triangulation.h), in file order, with its material.
struct FaceCutter {
  const ObjScan& scan;
  const std::string& file;
  const std::vector<int>& material_ids;
  int material_override;
};

void cut_faces(const tinyobj::ObjReader& reader, const FaceCutter& c, FaceCorners& corners, MeshData& mesh,
               RepeatedWarning& not_simple) {
  const ObjScan& scan = c.scan;
  const std::string& file = c.file;
  const std::vector<int>& material_ids = c.material_ids;
  const int material_override = c.material_override;
  size_t face = 0, polygon = 0;  // the file's face, and its next face of more than three corners
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& ids = shape.mesh.indices;
    size_t first = 0;
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face) {
      // tinyobjloader counts corners in a byte; the scan has the true count of every larger face.
      bool large = polygon < scan.polygons.size() && scan.polygons[polygon].face == face;
      size_t n = large ? size_t(scan.polygons[polygon].corners) : 3;
      if (uint8_t(n) != shape.mesh.num_face_vertices[f] || first + n > ids.size())
        throw std::logic_error(file + ": tinyobjloader's face " + std::to_string(face) + " is not the scan's");
      int mid = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
      int material = material_override >= 0                            ? material_override
                     : (mid >= 0 && size_t(mid) < material_ids.size()) ? material_ids[mid]
                                                                       : 0;
      FaceTriangles cut = triangulate_face(corners.positions(&ids[first], n));
      if (cut.cut == FaceCut::NotSimple)
        not_simple.add(where(file, scan.polygons[polygon].line) + ": f: a face of " + std::to_string(n) +
                       " vertices crosses itself or has no area; it is cut as tinyobjloader cuts it, and its "
                       "triangles may overlap");
      for (const std::array<int, 3>& t : cut.triangles) {
        glm::uvec3 tri;
        for (int k = 0; k < 3; ++k) tri[k] = corners.vertex(ids[first + t[k]]);  // new vertices in corner order
        mesh.triangles.push_back(tri);
        mesh.materials.push_back(material);
      }
      first += n;
      polygon += large;
    }
    if (first != ids.size()) throw std::logic_error(file + ": tinyobjloader's faces do not use all its indices");
  }
}

}  // namespace

void append_obj(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world, int material_override,
                const MemoryBudget& budget) {
  const std::string file = path.string();
  // The memory it takes is estimated (obj_memory.h) on top of the scene it joins: the file before it is read, the
  // parse from the scan's first pass before the checked text is made, the mesh before it is built.
  const uint64_t held = scene_bytes(scene);
  budget.check(file_bytes_of(path), file, "to read", held);
  ObjCounts counts;
  auto check_memory = [&](const ObjCounts& c) {
    counts = c;
    budget.check(obj_parse_bytes(c), file, load_words(c), held);
  };
  ObjScan scan = scan_obj(read_input_file(path, "an OBJ mesh", kMaxObjFileBytes), file, check_memory);
  const MemoryBudget loading = budget.holding(obj_parse_bytes(counts));  // what libraries and textures come on top of
  scene.input_files.push_back(file);
  scene.warnings.insert(scene.warnings.end(), scan.warnings.begin(), scan.warnings.end());
  Libraries libs = read_libraries(scan, path, scene.warnings, loading);
  for (const ObjLibrary& lib : scan.libraries) scene.input_files.push_back((path.parent_path() / lib.name).string());
  warn_undefined_materials(scan, libs, file, material_override, scene);
  tinyobj::ObjReader reader;
  parse_checked(scan, libs, file, reader);
  check_build_memory(reader, counts, scan.text.size(), file, budget, held);
  // tinyobjloader's warnings are about what the scan already checked or said; they are not repeated.
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  std::vector<int> material_ids = add_materials(reader, path, material_override, scene, loading);

  MeshData mesh;
  FaceCorners corners(attrib, file, mesh);
  RepeatedWarning not_simple("faces that cross themselves or have no area (cut as tinyobjloader cuts them)");
  cut_faces(reader, FaceCutter{scan, file, material_ids, material_override}, corners, mesh, not_simple);
  not_simple.flush_into(scene.warnings, file);
  bool has_normals = corners.has_normals && !attrib.normals.empty();
  bool has_uvs = corners.has_uvs && !attrib.texcoords.empty();
  if (mesh.triangles.empty()) throw InputError(file + ": no faces left after triangulation");
  // Within the scene's extent by the scan; a transform can still move them out (JSON scenes).
  for (const glm::dvec3& p : mesh.positions) {
    if (!within_scene_extent(glm::dvec3(to_world * glm::dvec4(p, 1.0))))
      throw InputError(file + ": a vertex lands too far out after the mesh's transform, expected every vertex " +
                       kSceneExtentText);
  }
  if (!has_normals) mesh.normals = area_weighted_normals(mesh.positions, mesh.triangles);
  if (!has_uvs) mesh.uvs.clear();
  append_mesh(scene, mesh, to_world, 0);
}

}  // namespace rastray
