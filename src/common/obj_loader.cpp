#include "common/obj_loader.h"

#include <cmath>
#include <map>
#include <tiny_obj_loader.h>
#include <stb/stb_image.h>

#include "common/errors.h"
#include "common/scene_builder.h"

namespace rastray {

namespace {

// sRGB-encoded 8-bit to linear (IEC 61966-2-1).
float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

constexpr long long kMaxTexturePixels = 1ll << 26;  // 8192 x 8192

// Each distinct (position, normal, uv) index triple becomes one vertex.
struct IndexKey {
  int v, n, t;
  bool operator<(const IndexKey& o) const { return std::tie(v, n, t) < std::tie(o.v, o.n, o.t); }
};

}  // namespace

Texture load_texture_file(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  if (!stbi_info(path.string().c_str(), &w, &h, &channels)) {
    const char* why = stbi_failure_reason();
    throw InputError(path.string() + ": not a readable image (" + (why ? why : "unknown") + ")");
  }
  if (w <= 0 || h <= 0) throw InputError(path.string() + ": image is " + std::to_string(w) + "x" + std::to_string(h));
  if ((long long)w * h > kMaxTexturePixels)
    throw InputError(path.string() + ": texture is " + std::to_string(w) + "x" + std::to_string(h) +
                     ", larger than the limit of 8192x8192 texels");
  unsigned char* data = stbi_load(path.string().c_str(), &w, &h, &channels, 3);
  if (!data) {
    const char* why = stbi_failure_reason();
    throw InputError(path.string() + ": corrupt image (" + (why ? why : "unknown") + ")");
  }
  Texture t;
  t.name = path.filename().string();
  t.width = w;
  t.height = h;
  t.texels.resize(size_t(w) * h);
  for (size_t i = 0; i < t.texels.size(); ++i)
    t.texels[i] = glm::vec3(srgb_to_linear(data[3 * i] / 255.0f), srgb_to_linear(data[3 * i + 1] / 255.0f),
                            srgb_to_linear(data[3 * i + 2] / 255.0f));
  stbi_image_free(data);
  return t;
}

void append_obj(Scene& scene, const std::filesystem::path& path, const glm::dmat4& to_world, int material_override) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw InputError(file + ": no such file");
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = path.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file, config)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n')) err.pop_back();
    throw InputError(file + ": " + (err.empty() ? "could not be parsed as OBJ" : err));
  }
  for (const std::string& w : {reader.Warning()}) {
    if (!w.empty()) {
      std::string line = w;
      while (!line.empty() && line.back() == '\n') line.pop_back();
      scene.warnings.push_back(file + ": " + line);
    }
  }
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
    if (!m.diffuse_texname.empty()) {
      std::filesystem::path tex_path = path.parent_path() / m.diffuse_texname;
      auto it = texture_ids.find(tex_path.string());
      if (it == texture_ids.end()) {
        try {
          scene.textures.push_back(load_texture_file(tex_path));
          it = texture_ids.emplace(tex_path.string(), int(scene.textures.size()) - 1).first;
        } catch (const InputError& e) {
          // A missing texture should not stop a class: keep the diffuse colour and say so.
          scene.warnings.push_back(std::string(e.what()) + " (material '" + m.name + "' uses its diffuse colour)");
          it = texture_ids.emplace(tex_path.string(), -1).first;
        }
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
        if (ix.vertex_index < 0 || size_t(3 * ix.vertex_index + 2) >= attrib.vertices.size())
          throw InputError(file + ": face in '" + shape.name + "' refers to vertex " +
                           std::to_string(ix.vertex_index + 1) + " of " + std::to_string(attrib.vertices.size() / 3));
        if (ix.normal_index < 0) has_normals = false;
        if (ix.texcoord_index < 0) has_uvs = false;
        IndexKey key{ix.vertex_index, ix.normal_index, ix.texcoord_index};
        auto [it, fresh] = vertex_of.emplace(key, uint32_t(mesh.positions.size()));
        if (fresh) {
          const float* p = &attrib.vertices[3 * ix.vertex_index];
          glm::dvec3 pos(p[0], p[1], p[2]);
          if (!std::isfinite(pos.x) || !std::isfinite(pos.y) || !std::isfinite(pos.z))
            throw InputError(file + ": vertex " + std::to_string(ix.vertex_index + 1) + " is not finite");
          mesh.positions.push_back(pos);
          glm::vec3 n(0);
          if (ix.normal_index >= 0 && size_t(3 * ix.normal_index + 2) < attrib.normals.size())
            n = glm::vec3(attrib.normals[3 * ix.normal_index], attrib.normals[3 * ix.normal_index + 1],
                          attrib.normals[3 * ix.normal_index + 2]);
          mesh.normals.push_back(n);
          glm::vec2 uv(0);
          if (ix.texcoord_index >= 0 && size_t(2 * ix.texcoord_index + 1) < attrib.texcoords.size())
            uv = glm::vec2(attrib.texcoords[2 * ix.texcoord_index], attrib.texcoords[2 * ix.texcoord_index + 1]);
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
  if (mesh.triangles.empty()) throw InputError(file + ": no faces");
  if (!has_normals) mesh.normals = area_weighted_normals(mesh.positions, mesh.triangles);
  if (!has_uvs) mesh.uvs.clear();
  append_mesh(scene, mesh, to_world, 0);
}

}  // namespace rastray
