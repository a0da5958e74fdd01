// Ray-triangle in three methods x two precisions, and the watertight acceptance test.
//
// The acceptance test shoots rays from outside a closed mesh exactly at points on shared edges
// (lerps of the two edge vertices, in double) and at shared vertices, and counts, among the
// triangles around the target, false misses (none hit) and double hits (two or more hit) for each
// method and precision. The watertight method with its tie rule must give zero of both.
//
// Default: 200 000 rays (a few seconds at most). RASTRAY_LONG=1 runs the full 10 million the
// acceptance criterion names:  RASTRAY_LONG=1 ./build/tests/rastray_tests_common --gtest_filter='GeometryWatertight*'
#include "common/geometry/ray_triangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <limits>

#include "common/geometry/geometry_test_util.h"

namespace rastray::geometry {
namespace {
using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(GeometryRayTriangle, HandCasesAllMethods) {
  const glm::dvec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  for (auto method : {RayTriangleMethod::Planar, RayTriangleMethod::MollerTrumbore, RayTriangleMethod::Watertight})
    for (auto precision : {Precision::Float, Precision::Double}) {
      RayTriangleTest test{method, precision};
      SCOPED_TRACE(int(method) * 2 + int(precision));
      auto h = test(Ray{{0.25, 0.5, 2}, {0, 0, -1}}, p0, p1, p2, 0, kInf);
      ASSERT_TRUE(h);
      EXPECT_NEAR(h->t, 2, 1e-6);  // float methods: a few float ulps of 2
      EXPECT_NEAR(h->b1, 0.25, 1e-6);  // likewise a few float ulps
      EXPECT_NEAR(h->b2, 0.5, 1e-6);
      EXPECT_TRUE(test(Ray{{0.25, 0.5, -2}, {0, 0, 1}}, p0, p1, p2, 0, kInf));  // from behind: no culling
      EXPECT_FALSE(test(Ray{{0.75, 0.5, 2}, {0, 0, -1}}, p0, p1, p2, 0, kInf));  // outside the hypotenuse
      EXPECT_FALSE(test(Ray{{0.25, 0.5, 2}, {0, 0, 1}}, p0, p1, p2, 0, kInf));  // pointing away
      EXPECT_FALSE(test(Ray{{0.25, 0.5, 2}, {0, 0, -1}}, p0, p1, p2, 0, 1.5));  // beyond t_max
      EXPECT_FALSE(test(Ray{{-1, 0.5, 0}, {1, 0, 0}}, p0, p1, p2, 0, kInf));  // in the plane
      EXPECT_FALSE(test(Ray{{0.25, 0.5, 2}, {0, 0, -1}}, p0, p1, {2, 0, 0}, 0, kInf));  // degenerate
      // docs/stiff_cases.md, case 14: a triangle of side 2e-4 (det ~ 1e-8) is lost by an absolute det epsilon of 1e-6.
      const double s = 2e-4;
      EXPECT_TRUE(test(Ray{{s / 4, s / 4, 1}, {0, 0, -1}}, p0, {s, 0, 0}, {0, s, 0}, 0, kInf));
    }
}

// The closed mesh: the surface of a cube [-1, 1]^3 cut into an n x n grid per face, each cell two
// triangles with alternating diagonals (vertices of valence 4, 6 and 8), wound outward; optionally
// each vertex pushed to the unit sphere (no two neighbours coplanar) and the whole moved by an
// offset. A vertex's position depends only on its integer lattice point, so shared vertices are
// bitwise equal in every triangle; positions are rounded to float so both precisions test the same
// triangles.
constexpr int kGrid = 8;
constexpr int kMaxVerts = (kGrid + 1) * (kGrid + 1) * (kGrid + 1);
constexpr int kTris = 12 * kGrid * kGrid;
constexpr int kMaxFan = 12;

struct Mesh {
  std::array<glm::dvec3, kMaxVerts> pos;
  std::array<std::array<int, 3>, kTris> tri;
  std::array<std::array<int, kMaxFan>, kMaxVerts> fan;  // triangles around each vertex
  std::array<int, kMaxVerts> fan_size{};
  std::array<int, (kGrid + 1) * (kGrid + 1) * (kGrid + 1)> id;
  int verts = 0;

  void build(bool sphere, const glm::dvec3& offset) {
    id.fill(-1);
    fan_size.fill(0);
    verts = 0;
    auto vertex = [&](glm::ivec3 l) {
      int key = (l.x * (kGrid + 1) + l.y) * (kGrid + 1) + l.z;
      if (id[key] < 0) {
        glm::dvec3 p = glm::dvec3(l) * (2.0 / kGrid) - 1.0;
        if (sphere) p = glm::normalize(p);
        pos[verts] = glm::dvec3(glm::vec3(p + offset));
        id[key] = verts++;
      }
      return id[key];
    };
    int t = 0;
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int u = 0; u < kGrid; ++u)
          for (int v = 0; v < kGrid; ++v) {
            auto corner = [&](int du, int dv) {
              glm::ivec3 l;
              l[a] = side * kGrid, l[b] = u + du, l[c] = v + dv;
              return vertex(l);
            };
            int q[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};  // ccw seen along +a
            std::array<int, 3> t0, t1;
            if ((u + v) % 2)
              t0 = {q[0], q[1], q[2]}, t1 = {q[0], q[2], q[3]};
            else
              t0 = {q[0], q[1], q[3]}, t1 = {q[1], q[2], q[3]};
            if (side == 0) std::swap(t0[1], t0[2]), std::swap(t1[1], t1[2]);  // outward on the -a face
            for (const auto& tr : {t0, t1}) {
              tri[t] = tr;
              for (int k : tr) fan[k][fan_size[k]++] = t;
              ++t;
            }
          }
      }
  }
  glm::dvec3 normal(int t) const {
    return glm::cross(pos[tri[t][1]] - pos[tri[t][0]], pos[tri[t][2]] - pos[tri[t][0]]);
  }
};

enum Variant { kPlanarF, kPlanarD, kMollerF, kMollerD, kWatertightF, kWatertightD, kNoTieF, kNoTieD, kVariants };
constexpr const char* kVariantName[kVariants] = {
    "planar float",     "planar double",     "Moller-Trumbore float",         "Moller-Trumbore double",
    "watertight float", "watertight double", "watertight float, no tie rule", "watertight double, no tie rule"};

bool hit(Variant v, const Ray& r, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  switch (v) {
    case kPlanarF:
      return ray_triangle_planar<float>(r, a, b, c, 0, kInf).has_value();
    case kPlanarD:
      return ray_triangle_planar<double>(r, a, b, c, 0, kInf).has_value();
    case kMollerF:
      return ray_triangle_moller<float>(r, a, b, c, 0, kInf).has_value();
    case kMollerD:
      return ray_triangle_moller<double>(r, a, b, c, 0, kInf).has_value();
    case kWatertightF:
      return ray_triangle_watertight<float>(r, a, b, c, 0, kInf, true).has_value();
    case kWatertightD:
      return ray_triangle_watertight<double>(r, a, b, c, 0, kInf, true).has_value();
    case kNoTieF:
      return ray_triangle_watertight<float>(r, a, b, c, 0, kInf, false).has_value();
    case kNoTieD:
      return ray_triangle_watertight<double>(r, a, b, c, 0, kInf, false).has_value();
    default:
      return false;
  }
}

// Counts per variant: [edge / vertex target][false miss / double hit].
struct Counts {
  long long rays[2] = {0, 0};
  long long bad[kVariants][2][2] = {};
};

// Shoots `n` rays at mesh `m`, half at edge points, half at vertices, adding to `counts`.
void shoot(const Mesh& m, Rng& rng, long long n, Counts& counts) {
  for (long long i = 0; i < n; ++i) {
    int kind = int(i & 1);  // 0: edge, 1: vertex
    glm::dvec3 target;
    std::array<int, 2 * kMaxFan> cand;
    int nc = 0;
    auto add_fan = [&](int v) {
      for (int k = 0; k < m.fan_size[v]; ++k)
        if (std::find(cand.begin(), cand.begin() + nc, m.fan[v][k]) == cand.begin() + nc) cand[nc++] = m.fan[v][k];
    };
    if (kind == 0) {
      int t = rng.integer(0, kTris - 1), e = rng.integer(0, 2);
      int v0 = m.tri[t][e], v1 = m.tri[t][(e + 1) % 3];
      double lambda = rng.uniform(0, 1);
      target = m.pos[v0] + lambda * (m.pos[v1] - m.pos[v0]);  // on the edge up to one rounding
      add_fan(v0);
      add_fan(v1);
    } else {
      int v = rng.integer(0, m.verts - 1);
      target = m.pos[v];
      add_fan(v);
    }
    // A direction in front of every candidate triangle (so the ray crosses the patch once, at the
    // target), from outside, at distance 0.5 - 3.
    glm::dvec3 dir;
    for (int tries = 0;; ++tries) {
      dir = rng.unit3();
      bool front = true;
      for (int k = 0; k < nc && front; ++k) front = glm::dot(dir, glm::normalize(m.normal(cand[k]))) > 0.2;
      if (front) break;
      if (tries > 1000) return;  // cannot happen on this convex mesh; guards the loop
    }
    glm::dvec3 origin = glm::dvec3(glm::vec3(target + rng.uniform(0.5, 3) * dir));
    Ray ray{origin, target - origin};
    ++counts.rays[kind];
    for (int v = 0; v < kVariants; ++v) {
      int hits = 0;
      for (int k = 0; k < nc; ++k) {
        const auto& tr = m.tri[cand[k]];
        hits += hit(Variant(v), ray, m.pos[tr[0]], m.pos[tr[1]], m.pos[tr[2]]);
      }
      counts.bad[v][kind][0] += hits == 0;
      counts.bad[v][kind][1] += hits >= 2;
    }
  }
}

void print_counts(const char* title, const Counts& c) {
  std::printf("  %s (%lld edge rays, %lld vertex rays), per million:\n", title, c.rays[0], c.rays[1]);
  std::printf("    %-32s %12s %12s %12s %12s\n", "method", "edge miss", "edge double", "vertex miss", "vertex double");
  for (int v = 0; v < kVariants; ++v) {
    double pm[4];
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j) pm[k * 2 + j] = 1e6 * double(c.bad[v][k][j]) / double(std::max(1LL, c.rays[k]));
    std::printf("    %-32s %12.0f %12.0f %12.0f %12.0f\n", kVariantName[v], pm[0], pm[1], pm[2], pm[3]);
  }
}

TEST(GeometryWatertight, SharedEdgesAndVertices) {
  const long long total = test::long_run() ? 10'000'000 : 200'000;
  static Mesh mesh;  // static: ~100 KB, kept off the stack
  Counts at_origin, offset;
  Rng rng(91);
  for (int config = 0; config < 4; ++config) {
    bool sphere = config % 2, far = config >= 2;
    mesh.build(sphere, far ? glm::dvec3(100, 50, 25) : glm::dvec3(0));
    shoot(mesh, rng, total / 4, far ? offset : at_origin);
  }
  print_counts("cube grid + sphere, centred at the origin", at_origin);
  print_counts("the same meshes moved to (100, 50, 25)", offset);
  for (const Counts* c : {&at_origin, &offset})
    for (Variant v : {kWatertightF, kWatertightD})
      for (int kind = 0; kind < 2; ++kind) {
        char what[96];  // a stack buffer: the test allocates nothing itself
        std::snprintf(what, sizeof what, "%s, %s rays", kVariantName[v], kind ? "vertex" : "edge");
        SCOPED_TRACE(what);
        EXPECT_EQ(c->bad[v][kind][0], 0);  // no false miss
        EXPECT_EQ(c->bad[v][kind][1], 0);  // no double hit, thanks to the tie rule
      }
}

// RayTriangleTest dispatches to the templates (same answers) and costs about what they do; printed.
TEST(GeometryWatertight, DispatchMatchesAndTimingPrinted) {
  static Mesh mesh;
  mesh.build(true, glm::dvec3(0));
  constexpr int kRays = 512;
  static std::array<Ray, kRays> rays;
  Rng rng(92);
  for (auto& r : rays) {
    glm::dvec3 target = rng.unit3() * 0.9;
    r.origin = rng.unit3() * 3.0;
    r.dir = target - r.origin;
  }
  const RayTriangleMethod methods[3] = {RayTriangleMethod::Planar, RayTriangleMethod::MollerTrumbore,
                                        RayTriangleMethod::Watertight};
  int mismatches = 0;
  std::printf("  ns per ray-triangle test (sphere mesh, scalar, in cache):");
  for (int m = 0; m < 3; ++m)
    for (int p = 0; p < 2; ++p) {
      RayTriangleTest test{methods[m], p ? Precision::Double : Precision::Float};
      Variant v = Variant(m * 2 + p);
      long long count = 0;
      double ns = 1e30;
      for (int rep = 0; rep < 5; ++rep) {  // the fastest of 5 passes (load only ever slows a pass down)
        long long calls = 0;
        auto t0 = std::chrono::steady_clock::now();
        for (const Ray& r : rays)
          for (int t = 0; t < kTris; t += 3, ++calls) {
            const auto& tr = mesh.tri[t];
            count += test(r, mesh.pos[tr[0]], mesh.pos[tr[1]], mesh.pos[tr[2]], 0, kInf).has_value();
          }
        ns = std::min(ns,
                      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / calls);
      }
      for (int i = 0; i < 64; ++i)
        for (int t = 0; t < kTris; t += 7) {
          const auto& tr = mesh.tri[t];
          mismatches += test(rays[i], mesh.pos[tr[0]], mesh.pos[tr[1]], mesh.pos[tr[2]], 0, kInf).has_value() !=
                        hit(v, rays[i], mesh.pos[tr[0]], mesh.pos[tr[1]], mesh.pos[tr[2]]);
        }
      std::printf(" %s %.1f%s", kVariantName[v], ns, count < 0 ? "!" : ";");
    }
  std::printf("\n");
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace rastray::geometry
