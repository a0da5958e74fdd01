#include "common/scene/load/mesh_reply.h"

#include <cmath>

#include "common/scene/load/texture_file.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"
#include "common/util/reply_format.h"

namespace rastray {

namespace {

// The layout, in order: vertex count, triangle count; positions (3 doubles each), normals (3 floats each),
// a uv flag and uvs (2 floats each), triangles (3 uint32 each), their materials (int32 each); materials (a
// name, 3 floats, a texture index); textures (a name, width, height, RGB bytes); warnings; input files.

struct MaterialFields {
  float r, g, b;
  int32_t texture;
};

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void read_geometry(ReplyReader& r, MeshData& m) {
  uint64_t vertices = r.count(kMaxImportedVertices, 3 * sizeof(double), "the vertex count");
  uint64_t triangles = r.count(kMaxImportedTriangles, 3 * sizeof(uint32_t), "the triangle count");
  m.positions = r.array<glm::dvec3>(vertices, "the positions");
  m.normals = r.array<glm::vec3>(vertices, "the normals");
  if (uint32_t uvs = r.u32("the uv flag"); uvs > 1)
    throw BadReply("a uv flag of " + std::to_string(uvs));
  else if (uvs == 1)
    m.uvs = r.array<glm::vec2>(vertices, "the uvs");
  m.triangles = r.array<glm::uvec3>(triangles, "the triangles");
  m.materials = r.array<int>(triangles, "the triangles' materials");
  for (const glm::dvec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw BadReply("a position not finite");
  for (const glm::vec3& n : m.normals)
    if (!finite3(n)) throw BadReply("a normal not finite");
  for (const glm::vec2& uv : m.uvs)
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) throw BadReply("a uv not finite");
  for (const glm::uvec3& t : m.triangles)
    if (t.x >= vertices || t.y >= vertices || t.z >= vertices) throw BadReply("a triangle names a missing vertex");
}

void read_materials(ReplyReader& r, ImportedMesh& out) {
  uint64_t n = r.count(kMaxImportedMaterials, sizeof(uint32_t) + sizeof(MaterialFields), "the material count");
  for (uint64_t i = 0; i < n; ++i) {
    ImportedMaterial m;
    m.name = shortened(r.text(kMaxReplyText, "a material's name"));
    MaterialFields f = r.array<MaterialFields>(1, "a material")[0];
    m.diffuse = glm::vec3(f.r, f.g, f.b);
    m.texture = f.texture;
    if (!finite3(m.diffuse)) throw BadReply("a material's colour not finite");
    out.materials.push_back(m);
  }
}

void read_textures(ReplyReader& r, ImportedMesh& out, uint64_t texture_bytes_used) {
  uint64_t n = r.count(kMaxImportedMaterials, 3 * sizeof(uint32_t), "the texture count");
  uint64_t used = texture_bytes_used;
  for (uint64_t i = 0; i < n; ++i) {
    ImportedTexture t;
    t.name = printable(r.text(kMaxReplyText, "a texture's name"));
    uint32_t w = r.u32("a texture's width"), h = r.u32("a texture's height");
    if (w == 0 || h == 0 || w > uint32_t(kMaxTextureSide) || h > uint32_t(kMaxTextureSide))
      throw BadReply("a texture of " + std::to_string(w) + "x" + std::to_string(h));
    used = charge_texture(used, w, h, t.name);  // the child charged it too; an InputError if not
    t.srgb.width = int(w);
    t.srgb.height = int(h);
    t.srgb.rgb = r.array<uint8_t>(uint64_t(w) * h * 3, "a texture's pixels");
    out.textures.push_back(std::move(t));
  }
}

std::vector<std::string> read_texts(ReplyReader& r, const char* what) {
  uint64_t n = r.count(kMaxImportedTexts, sizeof(uint32_t), what);
  std::vector<std::string> texts;
  for (uint64_t i = 0; i < n; ++i) texts.push_back(printable(r.text(kMaxReplyText, what)));
  return texts;
}

void write_texts(ReplyWriter& w, const std::vector<std::string>& texts) {
  w.u64(texts.size());
  for (const std::string& t : texts) w.text(t);
}

}  // namespace

void write_mesh_reply(int fd, const ImportedMesh& in) {
  ReplyWriter w(fd, ReplyKind::Mesh);
  const MeshData& m = in.mesh;
  w.u64(m.positions.size());
  w.u64(m.triangles.size());
  w.array(m.positions);
  w.array(m.normals);
  w.u32(m.uvs.empty() ? 0 : 1);
  if (!m.uvs.empty()) w.array(m.uvs);
  w.array(m.triangles);
  w.array(m.materials);
  w.u64(in.materials.size());
  for (const ImportedMaterial& mat : in.materials) {
    w.text(mat.name);
    MaterialFields f{mat.diffuse.r, mat.diffuse.g, mat.diffuse.b, mat.texture};
    w.bytes(&f, sizeof f);
  }
  w.u64(in.textures.size());
  for (const ImportedTexture& t : in.textures) {
    w.text(t.name);
    w.u32(uint32_t(t.srgb.width));
    w.u32(uint32_t(t.srgb.height));
    w.array(t.srgb.rgb);
  }
  write_texts(w, in.warnings);
  write_texts(w, in.input_files);
  w.finish();
}

ImportedMesh read_mesh_reply(std::string_view reply, uint64_t texture_bytes_used) {
  ReplyReader r(reply);
  ReplyKind kind = r.header();
  if (kind == ReplyKind::InputError) throw InputError(printable(r.text(kMaxReplyText, "the message")));
  if (kind != ReplyKind::Mesh) throw BadReply("not a mesh reply");
  ImportedMesh out;
  read_geometry(r, out.mesh);
  read_materials(r, out);
  read_textures(r, out, texture_bytes_used);
  out.warnings = read_texts(r, "the warnings");
  out.input_files = read_texts(r, "the input files");
  r.expect_end();
  for (int m : out.mesh.materials)
    if (m < -1 || m >= int(out.materials.size())) throw BadReply("a triangle names a missing material");
  for (const ImportedMaterial& m : out.materials)
    if (m.texture < -1 || m.texture >= int(out.textures.size())) throw BadReply("a material names a missing texture");
  return out;
}

}  // namespace rastray
