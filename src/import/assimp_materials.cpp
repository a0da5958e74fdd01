#include "import/assimp_materials.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <assimp/texture.h>
#include <cmath>
#include <map>
#include <optional>

#include "common/scene/load/texture_file.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

std::string material_name(const aiMaterial& m, size_t index) {
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == aiReturn_SUCCESS && name.length > 0) return shortened(name.C_Str());
  return std::to_string(index);
}

// glTF's baseColorFactor where there is one, else the diffuse colour; a non-finite one is an error.
glm::vec3 diffuse_colour(const aiMaterial& m, const std::string& where) {
  aiColor4D c(0.8f, 0.8f, 0.8f, 1.0f);
  if (m.Get(AI_MATKEY_BASE_COLOR, c) != aiReturn_SUCCESS) m.Get(AI_MATKEY_COLOR_DIFFUSE, c);
  glm::vec3 rgb(c.r, c.g, c.b);
  if (!std::isfinite(rgb.x) || !std::isfinite(rgb.y) || !std::isfinite(rgb.z))
    throw InputError(where + ": the base colour is not finite");
  return rgb;
}

// The base colour texture's path (glTF's baseColorTexture, else the diffuse texture), or "" for none.
std::string texture_path(const aiMaterial& m) {
  aiString path;
  if (m.GetTexture(aiTextureType_BASE_COLOR, 0, &path) == aiReturn_SUCCESS && path.length > 0) return path.C_Str();
  if (m.GetTexture(aiTextureType_DIFFUSE, 0, &path) == aiReturn_SUCCESS && path.length > 0) return path.C_Str();
  return "";
}

// An embedded texture: compressed (PNG/JPEG bytes, mHeight == 0) decoded like a file, or raw BGRA8 texels.
Image8 embedded_texture(const aiTexture& t, const std::string& name, uint64_t& bytes) {
  if (t.mHeight == 0) {
    std::string data(reinterpret_cast<const char*>(t.pcData), t.mWidth);
    ImageSize size = texture_bytes_size(data, name);
    bytes = charge_texture(bytes, size.width, size.height, name);
    return decode_texture_bytes_here(data, name);
  }
  if (t.mWidth > unsigned(kMaxTextureSide) || t.mHeight > unsigned(kMaxTextureSide))
    throw InputError(name + ": an embedded texture of " + std::to_string(t.mWidth) + "x" + std::to_string(t.mHeight) +
                     ", larger than the texture limit");
  bytes = charge_texture(bytes, t.mWidth, t.mHeight, name);
  Image8 out;
  out.width = int(t.mWidth);
  out.height = int(t.mHeight);
  for (size_t i = 0; i < size_t(t.mWidth) * t.mHeight; ++i) {
    out.rgb.push_back(t.pcData[i].r);
    out.rgb.push_back(t.pcData[i].g);
    out.rgb.push_back(t.pcData[i].b);
  }
  return out;
}

// The texture of one material: embedded, or a file beside the mesh. -1 when there is none or it is missing
// (a warning); each texture is loaded once (`loaded` maps its path to the imported texture index).
int load_texture(const aiScene& ai, const std::string& tex, const std::filesystem::path& path, uint64_t& bytes,
                 std::map<std::string, int>& loaded, ImportedMesh& out) {
  if (auto it = loaded.find(tex); it != loaded.end()) return it->second;
  const std::string file = path.string();
  int id = -1;
  if (const aiTexture* embedded = ai.GetEmbeddedTexture(tex.c_str())) {
    std::string name = file + ": embedded texture " + shortened(tex);
    Image8 image = embedded_texture(*embedded, name, bytes);
    out.textures.push_back({std::filesystem::path(name).filename().string(), std::move(image)});
    id = int(out.textures.size()) - 1;
  } else if (!tex.empty() && tex[0] == '*') {
    throw InputError(file + ": texture " + shortened(tex) + ": no such embedded texture");
  } else {
    std::filesystem::path image = path.parent_path() / tex;
    out.input_files.push_back(image.string());
    if (std::optional<std::string> warning = missing_texture_warning(image, file)) {
      out.warnings.push_back(*warning);
    } else {
      ImageSize size = texture_file_size(image);
      bytes = charge_texture(bytes, size.width, size.height, image.string());
      out.textures.push_back({image.filename().string(), load_texture_file_here(image)});
      id = int(out.textures.size()) - 1;
    }
  }
  loaded[tex] = id;
  return id;
}

}  // namespace

std::vector<int> add_assimp_materials(const aiScene& ai, const std::vector<bool>& used,
                                      const std::filesystem::path& path, uint64_t texture_bytes_used,
                                      ImportedMesh& out) {
  std::vector<int> ids(ai.mNumMaterials, -1);
  std::map<std::string, int> loaded;
  uint64_t bytes = texture_bytes_used;
  for (unsigned i = 0; i < ai.mNumMaterials && i < used.size(); ++i) {
    if (!used[i] || !ai.mMaterials[i]) continue;
    const aiMaterial& m = *ai.mMaterials[i];
    ImportedMaterial mat;
    mat.name = material_name(m, i);
    mat.diffuse = diffuse_colour(m, path.string() + ": material " + mat.name);
    if (std::string tex = texture_path(m); !tex.empty()) mat.texture = load_texture(ai, tex, path, bytes, loaded, out);
    out.materials.push_back(mat);
    ids[i] = int(out.materials.size()) - 1;
  }
  return ids;
}

}  // namespace rastray
