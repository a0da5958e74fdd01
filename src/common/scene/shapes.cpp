#include "common/scene/shapes.h"

#include <cmath>
#include <numbers>

namespace rastray::shapes {

namespace {
constexpr double kPi = std::numbers::pi;
}

MeshData quad(glm::dvec3 c, glm::dvec3 u, glm::dvec3 v, double uv_scale) {
  MeshData m;
  m.positions = {c, c + u, c + u + v, c + v};
  glm::vec3 n = glm::vec3(glm::normalize(glm::cross(u, v)));
  m.normals = {n, n, n, n};
  float s = float(uv_scale);
  m.uvs = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

MeshData box(glm::dvec3 size) {
  MeshData m;
  glm::dvec3 h = size * 0.5;
  // Each face: corner, edge u, edge v with u x v pointing outward.
  const glm::dvec3 faces[6][3] = {
      {{-h.x, -h.y, h.z}, {size.x, 0, 0}, {0, size.y, 0}},  // +z
      {{h.x, -h.y, -h.z}, {-size.x, 0, 0}, {0, size.y, 0}},  // -z
      {{h.x, -h.y, h.z}, {0, 0, -size.z}, {0, size.y, 0}},  // +x
      {{-h.x, -h.y, -h.z}, {0, 0, size.z}, {0, size.y, 0}},  // -x
      {{-h.x, h.y, h.z}, {size.x, 0, 0}, {0, 0, -size.z}},  // +y
      {{-h.x, -h.y, -h.z}, {size.x, 0, 0}, {0, 0, size.z}},  // -y
  };
  for (const auto& f : faces) {
    MeshData q = quad(f[0], f[1], f[2]);
    uint32_t base = uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), q.positions.begin(), q.positions.end());
    m.normals.insert(m.normals.end(), q.normals.begin(), q.normals.end());
    m.uvs.insert(m.uvs.end(), q.uvs.begin(), q.uvs.end());
    for (glm::uvec3 t : q.triangles) m.triangles.push_back(t + glm::uvec3(base));
  }
  return m;
}

MeshData torus(double R, double r, int nu, int nv) {
  MeshData m;
  // (nu+1) x (nv+1) vertices so the uv seam has its own vertices; positions on the seam coincide.
  for (int i = 0; i <= nu; ++i) {
    double u = 2 * kPi * (i % nu) / nu;
    for (int j = 0; j <= nv; ++j) {
      double v = 2 * kPi * (j % nv) / nv;
      glm::dvec3 ring(std::cos(u), 0, std::sin(u));  // direction of the tube centre
      glm::dvec3 n = ring * std::cos(v) + glm::dvec3(0, std::sin(v), 0);
      m.positions.push_back(ring * R + n * r);
      m.normals.push_back(glm::vec3(n));
      m.uvs.push_back(glm::vec2(float(i) / nu * 4.0f, float(j) / nv));
    }
  }
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      uint32_t a = i * (nv + 1) + j, b = (i + 1) * (nv + 1) + j;
      m.triangles.push_back({a, a + 1, b});
      m.triangles.push_back({b, a + 1, b + 1});
    }
  }
  return m;
}

MeshData uv_sphere(glm::dvec3 center, double radius, int segments) {
  MeshData m;
  int rings = std::max(2, segments / 2), sectors = std::max(3, segments);
  for (int i = 0; i <= rings; ++i) {
    double theta = kPi * i / rings;  // polar angle from +y
    for (int j = 0; j <= sectors; ++j) {
      double phi = 2 * kPi * (j % sectors) / sectors;
      glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      if (i == 0 || i == rings) n = glm::dvec3(0, i == 0 ? 1 : -1, 0);  // exact poles
      m.positions.push_back(center + radius * n);
      m.normals.push_back(glm::vec3(n));
      m.uvs.push_back(glm::vec2(float(j) / sectors, 1.0f - float(i) / rings));
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sectors; ++j) {
      uint32_t a = i * (sectors + 1) + j, b = (i + 1) * (sectors + 1) + j;
      if (i != 0) m.triangles.push_back({a, b, a + 1});
      if (i != rings - 1) m.triangles.push_back({a + 1, b, b + 1});
    }
  }
  return m;
}

size_t uv_sphere_triangles(int segments) {
  const size_t rings = size_t(std::max(2, segments / 2)), sectors = size_t(std::max(3, segments));
  return 2 * sectors * (rings - 1);  // two a quad, but one in the rings at the poles
}

MeshData grid(int n, double size) {
  MeshData m;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      m.positions.push_back({size * (double(j) / n - 0.5), 0.0, size * (double(i) / n - 0.5)});
      m.normals.push_back({0, 1, 0});
      m.uvs.push_back({float(j) / n, float(i) / n});
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      uint32_t a = i * (n + 1) + j, b = a + n + 1;
      m.triangles.push_back({a, b, a + 1});
      m.triangles.push_back({a + 1, b, b + 1});
    }
  }
  return m;
}

}  // namespace rastray::shapes
