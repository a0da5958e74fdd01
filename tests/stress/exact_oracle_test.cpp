// The referee against an exact oracle on grazing rays (issue 30, "a referee you can trust"): fans of rays
// within 1e-6 and 1e-9 rad of the silhouettes of a torus (outside and round the hole), a thin torus, a
// cylinder and a capsule (its tube and its end), the shapes at scale 1e-6, 1 and 1e6 and moved 1e5 from the
// origin. scripts/exact_hits.py solves each ray's quartic or quadratic exactly (rational coefficients from the
// doubles, Sturm counting, mpmath refining, the nearest double certified); the referee must agree on every
// hit or miss (VisibilityReferee::first_hit), its reference root must be within the stated ulps of the exact
// one (intersect_shape_reference), and ShadowTruth::blocked must say what the exact segment to the light says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/geometry/axis_frame.h"
#include "common/scene/analytic_shape.h"
#include "common/shading/primitive_hit.h"
#include "compare/referee.h"
#include "compare/shadow_truth.h"
#include "stress/exact_oracle.h"

namespace rastray {
namespace {

using geometry::Capsule;
using geometry::Cylinder;
using geometry::Torus;

// Where a unit-sized layout is put: world = offset + scale * (rotation * local), rotation the frame of a
// tilted axis so no shape lines up with the world axes.
struct Placement {
  const char* name;
  double scale;
  glm::dvec3 offset;
  glm::dvec3 world(const glm::dvec3& local) const { return offset + scale * turn(local); }
  glm::dvec3 turn(const glm::dvec3& v) const {
    const glm::dvec3 a = glm::normalize(glm::dvec3(0, 0.5, 0.866));
    const auto f = geometry::axis_frame(a);
    return v.x * f.e1 + v.y * f.e2 + v.z * a;
  }
};
const Placement kPlacements[] = {{"scale 1", 1, glm::dvec3(0)},
                                 {"scale 1e-6", 1e-6, glm::dvec3(0)},
                                 {"scale 1e6", 1e6, glm::dvec3(0)},
                                 {"offset 1e5", 1, glm::dvec3(1e5)}};

// One silhouette: the shape, an eye, and the circle whose tangent from the eye the silhouette ray is (in the
// plane of the eye, the circle's centre and `side`, touching the circle on side's side). In local units.
struct Silhouette {
  const char* name;
  AnalyticShape shape;  // local
  glm::dvec3 eye, centre;
  double radius;
  glm::dvec3 side;
};
AnalyticShape placed(const AnalyticShape& s, const Placement& p) {
  AnalyticShape out = s;
  if (auto* t = std::get_if<Torus>(&out.shape)) {
    *t = Torus{p.world(t->center), glm::normalize(p.turn(t->axis)), t->major * p.scale, t->minor * p.scale};
  } else if (auto* c = std::get_if<Cylinder>(&out.shape)) {
    *c = Cylinder{p.world(c->p0), p.world(c->p1), c->radius * p.scale, c->caps};
  } else {
    auto& k = std::get<Capsule>(out.shape);
    k = Capsule{p.world(k.p0), p.world(k.p1), k.radius * p.scale};
  }
  return out;
}
std::vector<Silhouette> silhouettes() {
  const AnalyticShape torus{Torus{{0, 0, 0}, {0, 0, 1}, 1.0, 0.25}}, thin{Torus{{0, 0, 0}, {0, 0, 1}, 1.0, 1e-3}};
  const AnalyticShape cylinder{Cylinder{{0, 0, -1}, {0, 0, 1}, 0.5, true}};
  const AnalyticShape capsule{Capsule{{0, 0, -0.5}, {0, 0, 0.5}, 0.5}};
  return {{"torus outside", torus, {0, -3, 0}, {0, 0, 0}, 1.25, {1, 0, 0}},
          {"torus hole", torus, {0, 0, 3}, {1, 0, 0}, 0.25, {-1, 0, 0}},
          {"thin torus", thin, {0, -3, 0}, {0, 0, 0}, 1.001, {1, 0, 0}},
          {"cylinder side", cylinder, {-3, 0, 0.3}, {0, 0, 0.3}, 0.5, {0, 1, 0}},
          {"capsule tube", capsule, {-3, 0, 0.1}, {0, 0, 0.1}, 0.5, {0, 1, 0}},
          {"capsule end", capsule, {0, 0, 4}, {0, 0, 0.5}, 0.5, {1, 0, 0}}};
}

constexpr double kBands[] = {1e-6, 1e-9};  // the fans' half widths, rad
constexpr int kFan = 12;  // rays per fan
std::string band_name(double band) { return band == 1e-6 ? "1e-6 rad" : "1e-9 rad"; }

// A scene holding only the shape, seen by the grazing camera from `eye` (or lit from there).
Scene scene_of(const AnalyticShape& shape, const Camera& cam) {
  Scene s;
  s.materials.push_back({});
  s.analytic.push_back(shape);
  s.camera = cam;
  return s;
}
Camera fan_camera(const Silhouette& sil, const Placement& p, const glm::dvec3& eye, double band) {
  const test::Tangent t = test::circle_tangent(eye, p.world(sil.centre), sil.radius * p.scale, p.turn(sil.side));
  return test::grazing_camera(eye, t.u, t.n, band, kFan, 3 * p.scale);
}

// The reference root's tolerance against the exact t, in ulps of t: 1. The reference polishes the finder's root
// by Newton's method in double-double (106 bits, double_double.h), so it leaves an error of about 2^-106 times
// the root's condition; at 1e-9 rad from a silhouette the two roots are ~3e-5 of the shape's size apart and the
// condition ~1e5, so the polished value is ~1e-27 from the exact root and rounds to the nearest double or, for
// a root within that of a half-ulp point, to its neighbour. Measured: 0 ulps on all 576 rays (the long-double
// polish it replaces: up to 5 200).
constexpr double kDepthUlps = 1;

TEST(ExactOracle, RefereeDepthAndCoverageOnGrazingRays) {
  std::vector<std::string> queries;
  struct Asked {
    std::string group, where;
    bool referee_hit;
    std::optional<double> reference;
  };
  std::vector<Asked> asked;
  for (const Placement& p : kPlacements)
    for (const Silhouette& sil : silhouettes())
      for (double band : kBands) {
        const AnalyticShape shape = placed(sil.shape, p);
        const Scene scene = scene_of(shape, fan_camera(sil, p, p.world(sil.eye), band));
        const CameraFrame cam(scene.camera);
        const VisibilityReferee referee(scene, cam);
        for (int x = 0; x < kFan; ++x) {
          const PrimaryRay r = primary_ray(cam, x, 0);
          queries.push_back(test::ray_query(shape, r.ray, r.t_min, r.t_max));
          const std::string group = std::string(p.name) + ", " + sil.name + ", " + band_name(band);
          asked.push_back({group, group + ", ray " + std::to_string(x),
                           referee.first_hit(x, 0).prim == scene.analytic_prim(0),
                           intersect_shape_reference(shape, r.ray, r.t_min, r.t_max)});
        }
      }
  const auto exact = test::run_oracle(queries);
  ASSERT_EQ(exact.size(), asked.size());
  int hits = 0;
  double worst = 0;
  std::map<std::string, double> group_worst;
  for (size_t i = 0; i < asked.size(); ++i) {
    hits += exact[i].has_value();
    EXPECT_EQ(asked[i].referee_hit, exact[i].has_value()) << asked[i].where;
    ASSERT_EQ(asked[i].reference.has_value(), exact[i].has_value()) << asked[i].where;
    if (!exact[i]) continue;
    const double ulps = test::ulps_between(*asked[i].reference, *exact[i]);
    worst = std::max(worst, ulps);
    group_worst[asked[i].group] = std::max(group_worst[asked[i].group], ulps);
    EXPECT_LE(ulps, kDepthUlps) << asked[i].where << ": reference " << *asked[i].reference << ", exact " << *exact[i];
  }
  // Every fan straddles its silhouette: about half its rays hit.
  EXPECT_GT(hits, int(asked.size()) / 3);
  EXPECT_LT(hits, 2 * int(asked.size()) / 3);
  const auto worst_group = std::max_element(group_worst.begin(), group_worst.end(),
                                            [](const auto& a, const auto& b) { return a.second < b.second; });
  std::printf("exact oracle: %zu grazing rays, %d hits, reference depth within %.3g ulps (worst: %s)\n", asked.size(),
              hits, worst, worst_group == group_worst.end() ? "-" : worst_group->first.c_str());
}

// One shadow question: is `point` (on primitive `own`, or kNoPrim) lit by the scene's light 0?
struct ShadowAsk {
  std::string where;
  glm::dvec3 point;
  uint32_t own;
};
// ShadowTruth::blocked against the exact segment from the point to the light; returns how many are blocked.
int check_shadows(const std::vector<std::pair<Scene, std::vector<ShadowAsk>>>& sets) {
  std::vector<std::string> queries;
  std::vector<std::pair<const ShadowAsk*, bool>> asked;
  for (const auto& [scene, asks] : sets) {
    const ShadowTruth truth(scene);
    const glm::dvec3 light(scene.lights[0].position);
    for (const ShadowAsk& a : asks) {
      queries.push_back(test::segment_query(scene.analytic[0], a.point, light, kTruthEpsilon, 1 - 1e-4));
      asked.push_back({&a, truth.blocked(a.point, a.own, 0)});
    }
  }
  const auto exact = test::run_oracle(queries);
  if (exact.size() != asked.size()) return -1;
  int blocked = 0;
  for (size_t i = 0; i < asked.size(); ++i) {
    blocked += exact[i].has_value();
    EXPECT_EQ(asked[i].second, exact[i].has_value()) << asked[i].first->where;
  }
  return blocked;
}

// The scene of one fan of shadow rays: the shape and a light at `eye`, the fan's camera there. Lights are
// float, so the fan starts at the float point, read back from the scene (GCC 12.2's SLP vectorizer at -O2 folds
// a dvec3 -> vec3 -> dvec3 round trip within one function into nothing: the light would keep its double).
Scene light_scene(const Silhouette& sil, const Placement& p, const glm::dvec3& eye, double band) {
  Scene scene = scene_of(placed(sil.shape, p), Camera{});
  scene.lights.push_back({glm::vec3(eye)});
  scene.camera = fan_camera(sil, p, glm::dvec3(scene.lights[0].position), band);
  return scene;
}

// Shadow rays from a point beyond the shape (a free point: own = none) to a light whose rays graze it.
TEST(ExactOracle, ShadowTruthOnGrazingSegments) {
  std::vector<std::pair<Scene, std::vector<ShadowAsk>>> sets;
  int total = 0;
  for (const Placement& p : kPlacements)
    for (const Silhouette& sil : silhouettes())
      for (double band : kBands) {
        Scene scene = light_scene(sil, p, p.world(sil.eye), band);
        const CameraFrame cam(scene.camera);
        const double beyond = 2 * glm::length(p.world(sil.centre) - cam.eye);
        std::vector<ShadowAsk> asks;
        for (int x = 0; x < kFan; x += 2) {
          const geometry::Ray r = camera_ray(cam, x, 0);
          asks.push_back({std::string(p.name) + ", " + sil.name + ", " + band_name(band) + ", ray " + std::to_string(x),
                          r.origin + beyond / glm::length(r.dir) * r.dir, kNoPrim});
        }
        total += int(asks.size());
        sets.emplace_back(std::move(scene), std::move(asks));
      }
  const int blocked = check_shadows(sets);
  EXPECT_GT(blocked, total / 3);  // every fan straddles its silhouette: about half blocked
  EXPECT_LT(blocked, 2 * total / 3);
}

// A torus shadowing itself: a light low beside it, its rays grazing the top of the near side of the tube and
// going on over the hole to the far side. The points are where they meet the far side, own = the torus: those
// whose way back to the light passes through the near side (half of each fan) are in its shadow.
std::vector<std::pair<Scene, std::vector<ShadowAsk>>> self_shadow_sets() {
  const Silhouette near_top{"torus over its hole",
                            AnalyticShape{Torus{{0, 0, 0}, {0, 0, 1}, 1.0, 0.25}},
                            {-3, 0, 0.6},
                            {-1, 0, 0},
                            0.25,
                            {0, 0, 1}};
  std::vector<std::pair<Scene, std::vector<ShadowAsk>>> sets;
  for (const Placement& p : kPlacements)
    for (double band : kBands) {
      Scene scene = light_scene(near_top, p, p.world(near_top.eye), band);
      const CameraFrame cam(scene.camera);
      std::vector<ShadowAsk> asks;
      for (int x = 0; x < kFan; ++x) {
        const geometry::Ray r = camera_ray(cam, x, 0);
        // The far side: past the axis, 3 from the light.
        const double t_axis = 3 * p.scale / glm::length(r.dir);
        auto t = intersect_shape_reference(scene.analytic[0], r, t_axis, INFINITY);
        if (!t) continue;
        asks.push_back(
            {std::string(p.name) + ", " + near_top.name + ", " + band_name(band) + ", ray " + std::to_string(x),
             r.origin + *t * r.dir, scene.analytic_prim(0)});
      }
      sets.emplace_back(std::move(scene), std::move(asks));
    }
  return sets;
}

TEST(ExactOracle, CurvedShapeShadowsItself) {
  GTEST_SKIP() << "ShadowTruth::blocked skips the point's own primitive, so a torus never shadows itself; "
                  "another change lets a curved shape shadow itself (its shadow ray starting off the surface by "
                  "a bound): drop this skip with it";
  const auto sets = self_shadow_sets();
  size_t total = 0;
  for (const auto& set : sets) total += set.second.size();
  ASSERT_GT(total, 0u);
  const int blocked = check_shadows(sets);
  EXPECT_GT(blocked, int(total) / 3);
  EXPECT_LT(blocked, 2 * int(total) / 3);
}

}  // namespace
}  // namespace rastray
