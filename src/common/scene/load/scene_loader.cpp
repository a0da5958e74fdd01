#include "common/image/file_bytes.h"
#include "common/scene/load/scene_loader.h"

#include <cmath>
#include <limits>

#include "common/scene/analytic_shape.h"
#include "common/scene/load/mesh_file.h"
#include "common/scene/scene_builder.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/warnings.h"
#include "rastray/default_scene_json.h"

namespace rastray {

namespace {
constexpr uint64_t kMaxSceneFileBytes = 256ull << 20;
}  // namespace

Scene load_scene(const std::filesystem::path& path, const MemoryBudget& budget) {
  std::string ext = lower_extension(path);
  if (is_mesh_file(path)) {
    Scene scene;
    scene.name = path.stem().string();
    scene.materials.push_back(Material{});
    append_mesh_file(scene, path, glm::dmat4(1.0), -1, budget);
    if (scene.triangles.empty())
      throw InputError(path.string() + ": every face has zero area (" + std::to_string(scene.degenerate_triangles) +
                       " dropped), nothing to draw");
    finish_scene(scene);
    frame_bare_mesh(scene, 640, 480);
    limit_warnings(scene.warnings, path.string());
    return scene;
  }
  if (ext != ".json") throw InputError(path.string() + ": expected a .json scene or " + kMeshFileKinds);
  Scene scene = parse_scene_json(read_input_file(path, "a JSON scene", kMaxSceneFileBytes), path.parent_path(),
                                 path.string(), budget);
  scene.input_files.push_back(path.string());
  return scene;
}

Scene default_scene() { return parse_scene_json(kDefaultSceneJson, ".", "default scene"); }

void frame_bare_mesh(Scene& scene, int width, int height) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::vec3& p : scene.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  for (const Sphere& s : scene.spheres) {
    lo = glm::min(lo, glm::dvec3(s.center) - double(s.radius));
    hi = glm::max(hi, glm::dvec3(s.center) + double(s.radius));
  }
  for (const AnalyticShape& s : scene.analytic) {
    geometry::Box3 box = shape_box(s);
    lo = glm::min(lo, box.lo);
    hi = glm::max(hi, box.hi);
  }
  if (!(lo.x <= hi.x)) lo = hi = glm::dvec3(0);
  Camera& c = scene.camera;
  c.fovy_deg = 45.0;
  c.up = glm::dvec3(0, 1, 0);
  c.target = 0.5 * (lo + hi);  // the bounding-box centre
  double r = 0.5 * glm::length(hi - lo);  // half the diagonal
  if (r == 0) r = 1;
  double distance = r / std::sin(glm::radians(c.fovy_deg) / 2);  // the bounding sphere fills the view
  c.eye = c.target + glm::normalize(glm::dvec3(0.3, 0.4, 1.0)) * distance;
  c.near_plane = std::max(1e-3 * r, distance - 2 * r);
  c.far_plane = distance + 2 * r;
  c.width = width;
  c.height = height;
  scene.lights = {PointLight{glm::vec3(c.eye), glm::vec3(1), true}};
}

void resize_camera(Scene& scene, int width, int height) {
  scene.camera.width = width;
  scene.camera.height = height;
}

Features Scene::features() const {
  Features f;
  for (const Material& m : materials) {
    if (m.texture >= 0) f.textures = true;
    if (m.specular != glm::vec3(0) && m.shininess > 0) f.specular = true;
  }
  f.textures = f.textures && !uvs.empty();
  f.vertex_normals = !normals.empty();
  f.uvs = !uvs.empty();
  for (const PointLight& l : lights) f.shadows = f.shadows || l.casts_shadows;
  f.spheres = !spheres.empty();
  f.analytic = !analytic.empty();
  return f;
}

std::vector<std::string> feature_names(const Features& f) {
  std::vector<std::string> names;
  if (f.textures) names.push_back("textures");
  if (f.vertex_normals) names.push_back("vertex_normals");
  if (f.uvs) names.push_back("uvs");
  if (f.shadows) names.push_back("shadows");
  if (f.spheres) names.push_back("spheres");
  if (f.analytic) names.push_back("analytic_surfaces");
  if (f.specular) names.push_back("specular");
  return names;
}

std::vector<std::string> skipped_stages(const Features& f) {
  std::vector<std::string> skipped;
  if (!f.textures) skipped.push_back("texture sampling");
  if (!f.vertex_normals) skipped.push_back("normal interpolation (flat shading)");
  if (!f.uvs) skipped.push_back("uv interpolation");
  if (!f.shadows) skipped.push_back("shadows (no shadow map, no shadow rays)");
  if (!f.spheres) skipped.push_back("spheres (no tessellation, no ray-sphere tests)");
  if (!f.analytic) skipped.push_back("tori, cylinders, capsules (no root finding)");
  if (!f.specular) skipped.push_back("specular highlights");
  return skipped;
}

}  // namespace rastray
