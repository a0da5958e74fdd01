#include "glref/gl_scene_mesh.h"

#include "common/scene/analytic_shape.h"
#include "common/shading/surface.h"

namespace rastray::glref {

namespace {
void store(float* out, const glm::dvec3& v) {
  out[0] = float(v.x);
  out[1] = float(v.y);
  out[2] = float(v.z);
}
void store(float* out, const glm::vec3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
}  // namespace

SceneMesh build_scene_mesh(const Scene& scene, const std::vector<RasterTriangle>& triangles) {
  SceneMesh mesh;
  mesh.vertices.resize(triangles.size() * 3);
  for (size_t i = 0; i < triangles.size(); ++i) {
    const RasterTriangle& t = triangles[i];
    glm::dvec3 cross = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    double length = glm::length(cross);
    glm::dvec3 face = length > 0 ? cross / length : glm::dvec3(0);  // a sphere's pole triangles may be slivers
    int material = t.sphere >= 0     ? scene.spheres[size_t(t.sphere)].material
                   : t.analytic >= 0 ? scene.analytic[size_t(t.analytic)].material
                                     : scene.triangles[t.prim].material;
    for (int k = 0; k < 3; ++k) {
      GlVertex& v = mesh.vertices[i * 3 + k];
      store(v.position, t.p[k]);
      store(v.face_normal, glm::vec3(face));
      store(v.normal, glm::vec3(face));
      v.uv[0] = v.uv[1] = 0;
      v.prim = t.prim;
      if (t.analytic >= 0) {
        // The shape's own normal at the vertex, taken a thousandth of the way in toward the triangle's centre:
        // a vertex on a cylinder's rim is on the side and on the cap, and the triangle says which it belongs to.
        // Its uv the same way: on the texture's seam the triangle says which side's u the vertex takes.
        glm::dvec3 inside = t.p[k] + 1e-3 * ((t.p[0] + t.p[1] + t.p[2]) / 3.0 - t.p[k]);
        SurfaceHit at = analytic_surface(scene, size_t(t.analytic), inside, inside);
        store(v.normal, glm::vec3(shape_normal(scene.analytic[size_t(t.analytic)], inside)));
        v.uv[0] = at.uv.x;
        v.uv[1] = at.uv.y;
      } else if (t.sphere < 0) {
        uint32_t index = scene.triangles[t.prim].v[k];
        if (!scene.normals.empty()) store(v.normal, scene.normals[index]);
        if (!scene.uvs.empty()) {
          v.uv[0] = scene.uvs[index].x;
          v.uv[1] = scene.uvs[index].y;
        }
      }
    }
    // A new run where the material or the sphere changes.
    DrawRun* last = mesh.runs.empty() ? nullptr : &mesh.runs.back();
    if (last && last->material == material && last->sphere == t.sphere) {
      ++last->triangle_count;
    } else {
      mesh.runs.push_back({int(i), 1, material, t.sphere});
    }
  }
  return mesh;
}

}  // namespace rastray::glref
