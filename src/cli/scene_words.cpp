#include "cli/scene_words.h"

#include <variant>
#include <vector>

namespace rastray::cli {

namespace {
// 12 345 678: thin spaces would not survive every terminal; plain spaces group the digits.
std::string grouped(size_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(size_t(i), " ");
  return s;
}

std::string count(size_t n, const std::string& one, const std::string& many) {
  return grouped(n) + " " + (n == 1 ? one : many);
}

std::string joined(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}
}  // namespace

std::string scene_has_words(const Scene& scene) {
  std::vector<std::string> parts;
  size_t objects = scene.meshes.size();
  uint32_t in_meshes = 0;
  for (const MeshRange& m : scene.meshes) in_meshes += m.count;
  if (in_meshes < scene.triangles.size()) ++objects;  // the triangles in no mesh form one more object
  parts.push_back(count(scene.triangles.size(), "triangle", "triangles") +
                  (objects > 1 ? " in " + grouped(objects) + " objects" : ""));
  parts.push_back(scene.spheres.empty() ? "no spheres" : count(scene.spheres.size(), "sphere", "spheres"));
  size_t tori = 0, cylinders = 0, capsules = 0;
  for (const AnalyticShape& a : scene.analytic) {
    tori += std::holds_alternative<geometry::Torus>(a.shape);
    cylinders += std::holds_alternative<geometry::Cylinder>(a.shape);
    capsules += std::holds_alternative<geometry::Capsule>(a.shape);
  }
  if (scene.analytic.empty()) parts.push_back("no analytic shapes");
  if (tori) parts.push_back(count(tori, "analytic torus", "analytic tori"));
  if (cylinders) parts.push_back(count(cylinders, "analytic cylinder", "analytic cylinders"));
  if (capsules) parts.push_back(count(capsules, "analytic capsule", "analytic capsules"));
  size_t casting = 0;
  for (const PointLight& l : scene.lights) casting += l.casts_shadows;
  parts.push_back(count(scene.lights.size(), "light", "lights") +
                  (casting ? ", " + grouped(casting) + " casting shadows" : ", none casting shadows"));
  const Features f = scene.features();
  if (f.vertex_normals) parts.push_back("vertex normals");
  if (f.uvs) parts.push_back("texture coordinates");
  if (f.textures) parts.push_back("textures");
  if (f.specular) parts.push_back("specular materials");
  return joined(parts, ", ");
}

std::string left_out_words(const Scene& scene) {
  const Features f = scene.features();
  std::vector<std::string> parts;
  if (!f.textures) parts.push_back("texture sampling (no textured material with texture coordinates)");
  if (!f.vertex_normals) parts.push_back("normal interpolation (no vertex normals: flat shading)");
  if (!f.uvs) parts.push_back("uv interpolation (no texture coordinates)");
  if (!f.shadows) parts.push_back("shadows (no light casts them: no shadow map, no shadow rays)");
  if (!f.spheres) parts.push_back("spheres (none: no sphere tessellation, no ray-sphere tests)");
  if (!f.analytic)
    parts.push_back("root finding (no torus, cylinder or capsule given as an equation; a curved mesh is triangles)");
  if (!f.specular) parts.push_back("specular highlights (no specular material)");
  return parts.empty() ? "nothing" : joined(parts, "; ");
}

}  // namespace rastray::cli
