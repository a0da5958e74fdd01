// The scene model both loops consume: world-space triangles, spheres, materials, lights, camera.
// Immutable once loaded; everything downstream takes `const Scene&`.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "common/geometry/cylinder_capsule.h"
#include "common/geometry/torus.h"
#include "common/scene/camera.h"
#include "common/scene/texture.h"

namespace rastray {

struct Material {
  std::string name = "default";
  glm::vec3 diffuse{0.8f};
  glm::vec3 specular{0.0f};
  float shininess = 32.0f;
  int texture = -1;  // index into Scene::textures, or -1
};

struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  bool casts_shadows = true;
};

struct Sphere {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
  int material = 0;
};

// A torus, a cylinder or a capsule: the raycaster solves it (the torus by root finding), the rasterizer and
// the GL reference draw a tessellation of it, as they do for spheres.
struct AnalyticShape {
  std::variant<geometry::Torus, geometry::Cylinder, geometry::Capsule> shape;
  int material = 0;
  bool operator==(const AnalyticShape&) const = default;
};

// One triangle: indices into the scene's vertex arrays and a material.
struct Triangle {
  uint32_t v[3];
  int material = 0;
};

// One object of the scene: a run of consecutive triangles (one mesh entry of the scene file). The object-bound
// rungs of the acceleration ladder test its bounding sphere or box before its triangles.
struct MeshRange {
  uint32_t first = 0, count = 0;
};

// What a scene uses; renderers skip the stages it does not.
struct Features {
  bool textures = false;
  bool vertex_normals = false;  // false: flat shading from the geometric normal
  bool uvs = false;
  bool shadows = false;  // any light that casts shadows
  bool spheres = false;
  bool analytic = false;  // tori, cylinders, capsules
  bool specular = false;
};

struct Scene {
  std::string name;
  std::vector<glm::vec3> positions;  // world space
  std::vector<glm::vec3> normals;  // per vertex, empty when the scene has none
  std::vector<glm::vec2> uvs;  // per vertex, empty when the scene has none
  std::vector<Triangle> triangles;
  std::vector<Sphere> spheres;
  std::vector<AnalyticShape> analytic;
  std::vector<MeshRange> meshes;  // the triangles' objects, in order; triangles in none form one more object
  std::vector<Material> materials;  // never empty
  std::vector<Texture> textures;
  std::vector<PointLight> lights;
  Camera camera;
  glm::vec3 ambient{0.05f};
  glm::vec3 background{0.0f};
  int degenerate_triangles = 0;  // dropped at load (zero area)
  std::vector<uint32_t> degenerate_inputs;  // their numbers among all input triangles, in load order
  std::vector<uint32_t> input_index;  // per kept triangle: its number among all input triangles
  std::vector<std::string> warnings;  // said at load: unknown fields, missing textures, ...
  std::vector<std::string> input_files;  // every file the load read or named: scene, OBJs, .mtl, textures

  // Primitive ids: triangles are 0..T-1, sphere s is T+s, analytic shape a is T+S+a.
  uint32_t sphere_prim(size_t s) const { return uint32_t(triangles.size() + s); }
  uint32_t analytic_prim(size_t a) const { return uint32_t(triangles.size() + spheres.size() + a); }
  size_t primitive_count() const { return triangles.size() + spheres.size() + analytic.size(); }
  bool is_triangle(uint32_t prim) const { return prim < triangles.size(); }
  // The sphere or analytic shape primitive `prim` is, or null when it is another kind.
  const Sphere* sphere_of(uint32_t prim) const {
    return prim >= triangles.size() && prim - triangles.size() < spheres.size() ? &spheres[prim - triangles.size()]
                                                                                : nullptr;
  }
  const AnalyticShape* analytic_of(uint32_t prim) const {
    size_t first = triangles.size() + spheres.size();
    return prim >= first && prim - first < analytic.size() ? &analytic[prim - first] : nullptr;
  }
  Features features() const;
};

// The stage names a renderer skipped because the scene does not need them.
std::vector<std::string> skipped_stages(const Features& f);
std::vector<std::string> feature_names(const Features& f);

}  // namespace rastray
