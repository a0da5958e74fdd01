#include "cli/accuracy/stiff_tori.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <random>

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
    StiffTorusCase c{"inner_equator", "rays along the axis at R - r + delta, delta 1e-12..1e-2 and -1e-6: a tangent "
                                      "(double) root and two roots closer than the tolerance",
                     {{0, 0, 0}, {0, 0, 1}, 1.0, 0.25}, {}};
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
    geometry::Torus far{{1e5, 1e5, 0}, {0, 0, 1}, 1.0, 0.25};
    cases.push_back({"far_1e5", "the torus 1e5 from the origin, rays from 3 units beside it", far,
                     rays_at(far, far.center + glm::dvec3(0, -2.5, 1.5), 2000, 11)});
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
    out.max_ulps = std::max(out.max_ulps, diff / ulp);
  }
  return out;
}

}  // namespace rastray::cli
