#include "cli/accuracy/stiff_tori.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <utility>

#include "common/geometry/axis_frame.h"

namespace rastray::cli {

namespace {
// Rays from `eye` toward points near the torus's tube: its surface, a little inside and a little outside.
std::vector<geometry::Ray> rays_at(const geometry::Torus& t, const glm::dvec3& eye, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI), offset(-1.2, 1.2);
  const auto [e1, e2] = geometry::axis_frame(t.axis);
  std::vector<geometry::Ray> rays;
  for (int i = 0; i < count; ++i) {
    double u = angle(rng), v = angle(rng), k = offset(rng);  // k r from the tube's centre circle
    glm::dvec3 ring = std::cos(u) * e1 + std::sin(u) * e2;
    glm::dvec3 p = t.center + t.major * ring + k * t.minor * (std::cos(v) * ring + std::sin(v) * t.axis);
    rays.push_back({eye, p - eye});
  }
  return rays;
}
}  // namespace

std::vector<StiffTorusCase> stiff_tori() {
  std::vector<StiffTorusCase> cases;
  {
    StiffTorusCase c{"inner_equator",
                     "rays along the axis at R - r + delta, delta 1e-12..1e-2 and -1e-6: a tangent "
                     "(double) root and two roots closer than the tolerance",
                     {{0, 0, 0}, {0, 0, 1}, 1.0, 0.25},
                     {}};
    for (int k = -12; k <= -2; ++k)
      for (double sign : {1.0, -1.0})
        for (int turn = 0; turn < 8; ++turn) {
          double rho = 0.75 + sign * std::pow(10.0, k), a = turn * M_PI / 4;
          c.rays.push_back({{rho * std::cos(a), rho * std::sin(a), -3}, {0, 0, 1}});
        }
    cases.push_back(c);
  }
  {
    geometry::Torus thin{{0, 0, 0}, {0, 0, 1}, 1.0, 1e-3};
    cases.push_back({"thin", "r / R = 1e-3, rays from (0, -2.5, 1.5) at the tube and just beside it", thin,
                     rays_at(thin, {0, -2.5, 1.5}, 2000, 7)});
  }
  {
    geometry::Torus thin{{0, 0, 0}, {0, 0, 1}, 1.0, 1e-4};
    cases.push_back({"thin_1e-4", "r / R = 1e-4, rays from (0, -2.5, 1.5) at the tube and just beside it", thin,
                     rays_at(thin, {0, -2.5, 1.5}, 2000, 7)});
  }
  {
    geometry::Torus far{{1e5, 1e5, 0}, {0, 0, 1}, 1.0, 0.25};
    cases.push_back({"far_1e5", "the torus 1e5 from the origin, rays from 3 units beside it", far,
                     rays_at(far, far.center + glm::dvec3(0, -2.5, 1.5), 2000, 11)});
  }
  // One view (torus.json's ring seen from its camera) at three scales about the origin and moved 1e5 away:
  // the same rays each time, scaled or moved with the torus, so a scale-free finder gives the same hits.
  const geometry::Torus ring{{-0.55, 0.75, 0}, glm::normalize(glm::dvec3(0, 0.5, 0.866)), 0.75, 0.28};
  const glm::dvec3 eye(0, 2.4, 4.2);
  const std::pair<double, const char*> scales[] = {{1e-6, "1e-6"}, {1.0, "1"}, {1e6, "1e6"}};
  for (const auto& [scale, label] : scales) {
    geometry::Torus t{ring.center * scale, ring.axis, ring.major * scale, ring.minor * scale};
    cases.push_back({std::string("view_") + label, std::string("torus.json's ring from its eye, scaled by ") + label, t,
                     rays_at(t, eye * scale, 2000, 13)});
  }
  {
    const glm::dvec3 offset(1e5);
    geometry::Torus t{ring.center + offset, ring.axis, ring.major, ring.minor};
    cases.push_back(
        {"view_offset_1e5", "the same view moved by 1e5 along every axis", t, rays_at(t, eye + offset, 2000, 13)});
  }
  return cases;
}

FinderOnCase run_finder(const StiffTorusCase& c, const geometry::RootFinding& finding) {
  FinderOnCase out;
  out.rays = int(c.rays.size());
  std::vector<std::optional<double>> found(c.rays.size());
  auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < c.rays.size(); ++i) found[i] = geometry::ray_torus(c.rays[i], c.torus, 0, INFINITY, finding);
  out.time_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
                double(std::max<size_t>(1, c.rays.size()));
  std::vector<double> ulps;  // of the right roots
  for (size_t i = 0; i < c.rays.size(); ++i) {
    std::optional<double> ref = geometry::ray_torus_reference(c.rays[i], c.torus, 0, INFINITY);
    out.reference_hits += ref.has_value();
    if (ref && !found[i]) ++out.missed;
    if (!ref && found[i]) ++out.false_hits;
    if (!ref || !found[i]) continue;
    double diff = std::abs(*found[i] - *ref);
    if (diff > 1e-6 * *ref) {
      ++out.wrong_root;
      continue;
    }
    double ulp = std::nextafter(*ref, INFINITY) - *ref;
    ulps.push_back(diff / ulp);
  }
  if (!ulps.empty()) {
    std::sort(ulps.begin(), ulps.end());
    out.median_ulps = ulps[ulps.size() / 2];
    out.max_ulps = ulps.back();
  }
  return out;
}

}  // namespace rastray::cli
