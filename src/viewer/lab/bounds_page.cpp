// Bounding volumes around a small mesh (an icosahedron, one vertex draggable): the box (min and max) and
// the sphere (Ritter or box-centred, radius rounded up so every vertex is inside exactly). The cheap test
// first: of many random rays, how many the sphere and the box reject before any triangle is tested, and
// that no ray that hits a triangle is rejected. The stiff preset moves the mesh 1e8 away from the rays'
// origins: the textbook quadratic as the cheap sphere test (B^2 - 4AC cancels) then rejects rays that hit.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/geometry/bounding.h"
#include "common/geometry/boxes.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/ray_sphere_textbook.h"
#include "common/geometry/ray_triangle.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;
constexpr int kRays = 2000;

struct RayCounts {
  int sphere_rejects = 0, box_rejects = 0, textbook_rejects = 0;
  int hits = 0, hits_rejected = 0, hits_lost_textbook = 0;
};

class BoundsPage final : public LabPage {
 public:
  BoundsPage() { reset(); }
  const char* name() const override { return "bounds"; }
  const char* title() const override { return "Bounding sphere and box around a small mesh"; }
  const char* function() const override {
    return "bounding_box, bounding_sphere, ray_box, ray_sphere_roots, ray_sphere_textbook";
  }
  const char* stiff_text() const override {
    return "the mesh 1e8 from the rays' origins: the textbook sphere test loses hits";
  }
  void look(View3d& v) const override { v.look(offset_, 22); }
  void reset() override { build({0, 0, 0}); }
  void stiff() override { build({1e8, 0, 0}); }

  void draw_3d(View3d& v) override {
    for (const auto& f : faces_) v.triangle(points_[f[0]], points_[f[1]], points_[f[2]], kShapeA, kFillA);
    g::BoundingSphere s = g::bounding_sphere(points_);
    g::Box3 b = g::bounding_box(points_);
    v.sphere(s.center, s.radius, kShapeB);
    v.box(b.lo, b.hi, kPoint);
    v.handle("v0", points_[0], kShapeA);
  }

  void draw_numbers(Readout& r) override {
    for (size_t i = 0; i < points_.size(); ++i) r.input(indexed("v", i).c_str(), points_[i]);
    g::BoundingSphere s = g::bounding_sphere(points_);
    g::Box3 b = g::bounding_box(points_);
    RayCounts c = count_rays(s, b);
    r.answer("no hit lost", c.hits_rejected == 0, "the cheap tests lost no hit", "a bound lost a hit");
    r.heading("the bounds");
    r.vec("box lo", b.lo);
    r.vec("box hi", b.hi);
    r.vec("sphere centre", s.center);
    r.number("sphere radius", s.radius);
    r.heading("2000 random rays (seeded), the cheap test first");
    r.integer("rays", kRays);
    r.integer("rejected by the sphere", c.sphere_rejects);
    r.integer("rejected by the box", c.box_rejects);
    r.integer("hit a triangle", c.hits);
    r.integer("hits a bound rejected", c.hits_rejected);
    r.heading("the textbook quadratic as the cheap sphere test (naive)");
    r.integer("rejected, textbook", c.textbook_rejects);
    r.integer("hits lost, textbook", c.hits_lost_textbook);
    int outside = 0;
    for (const auto& p : points_) outside += !g::point_in_sphere(p, s);
    r.integer("vertices outside sphere", outside);
  }

 private:
  void build(const glm::dvec3& offset) {
    offset_ = offset;
    const double phi = (1 + std::sqrt(5.0)) / 2;
    points_.clear();
    for (int i = 0; i < 4; ++i) {  // the icosahedron: (0, +-1, +-phi) and its cyclic permutations
      double a = i & 1 ? -1 : 1, b = i & 2 ? -phi : phi;
      points_.push_back(offset + 2.5 * glm::dvec3(0, a, b));
      points_.push_back(offset + 2.5 * glm::dvec3(a, b, 0));
      points_.push_back(offset + 2.5 * glm::dvec3(b, 0, a));
    }
    faces_.clear();  // every triple of mutually nearest vertices (edge length 2 * 2.5)
    for (size_t i = 0; i < 12; ++i)
      for (size_t j = i + 1; j < 12; ++j)
        for (size_t k = j + 1; k < 12; ++k)
          if (edge(i, j) && edge(j, k) && edge(i, k)) faces_.push_back({i, j, k});
  }
  bool edge(size_t i, size_t j) const { return std::abs(glm::length(points_[i] - points_[j]) - 5.0) < 1e-3; }
  RayCounts count_rays(const g::BoundingSphere& s, const g::Box3& b) const {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1);
    RayCounts c;
    for (int i = 0; i < kRays; ++i) {
      glm::dvec3 from = glm::dvec3(u(rng), u(rng), u(rng)) * 12.0;  // about the world's origin
      glm::dvec3 to = offset_ + glm::dvec3(u(rng), u(rng), u(rng)) * 6.0;
      g::Ray ray{from, to - from};
      bool in_sphere = g::ray_sphere_roots(ray, s.center, s.radius).has_value();
      bool in_box = g::ray_box(ray, b, 0, 1e30).has_value();
      g::SphereQuadratic q = g::ray_sphere_textbook(ray, s.center, s.radius);
      bool in_textbook = q.disc >= 0;
      bool hit = false;
      for (const auto& f : faces_)
        hit = hit || g::ray_triangle_watertight<double>(ray, points_[f[0]], points_[f[1]], points_[f[2]], 0, 1e30);
      c.sphere_rejects += !in_sphere;
      c.box_rejects += !in_box;
      c.hits += hit;
      c.hits_rejected += hit && (!in_sphere || !in_box);
      c.textbook_rejects += !in_textbook;
      c.hits_lost_textbook += hit && !in_textbook;
    }
    return c;
  }
  glm::dvec3 offset_{0};
  std::vector<glm::dvec3> points_;
  std::vector<std::array<size_t, 3>> faces_;
};
}  // namespace

std::unique_ptr<LabPage> make_bounds_page() { return std::make_unique<BoundsPage>(); }

}  // namespace rastray::viewer
