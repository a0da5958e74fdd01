// The exact oracle (scripts/exact_hits.py, mpmath and exact rationals) seen from a test: queries written with
// every double as a hex float, so the script takes the very numbers the C++ side used, and its answers read
// back. And grazing rays: a fan of rays through one eye that straddles a shape's silhouette within a given
// angle, built as a camera so the referee's pixel rays are the fan.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/scene/scene.h"
#include "support/test_support.h"

namespace rastray::test {

inline std::string hex(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%a", v);
  return s;
}
inline std::string hex(const glm::dvec3& v) { return hex(v.x) + " " + hex(v.y) + " " + hex(v.z); }

// The shape as the oracle's query line names it (exact_hits.py's docstring).
inline std::string oracle_shape(const AnalyticShape& s) {
  if (auto* t = std::get_if<geometry::Torus>(&s.shape))
    return "torus " + hex(t->center) + " " + hex(t->axis) + " " + hex(t->major) + " " + hex(t->minor);
  if (auto* c = std::get_if<geometry::Cylinder>(&s.shape))
    return "cylinder " + hex(c->p0) + " " + hex(c->p1) + " " + hex(c->radius) + (c->caps ? " 1" : " 0");
  const auto& c = std::get<geometry::Capsule>(s.shape);
  return "capsule " + hex(c.p0) + " " + hex(c.p1) + " " + hex(c.radius);
}
// The first t in (t_min, t_max) of the ray o + t d; of the segment from p to the light l (o = p, d = l - p).
inline std::string ray_query(const AnalyticShape& s, const geometry::Ray& r, double t_min, double t_max) {
  return oracle_shape(s) + " ray " + hex(r.origin) + " " + hex(r.dir) + " " + hex(t_min) + " " + hex(t_max);
}
inline std::string segment_query(const AnalyticShape& s, const glm::dvec3& p, const glm::dvec3& l, double t_min,
                                 double t_max) {
  return oracle_shape(s) + " segment " + hex(p) + " " + hex(l) + " " + hex(t_min) + " " + hex(t_max);
}

// The exact first t of each query (the double nearest it), nothing for a miss. Fails the test when the
// script cannot run (python3-mpmath is in scripts/setup.sh's packages).
inline std::vector<std::optional<double>> run_oracle(const std::vector<std::string>& queries) {
  const auto dir = temp_dir();
  const auto in = dir / "queries.txt", out = dir / "answers.txt";
  {
    std::ofstream f(in);
    for (const std::string& q : queries) f << q << "\n";
  }
  const std::string cmd = "/usr/bin/python3 \"" + (source_dir() / "scripts" / "exact_hits.py").string() + "\" \"" +
                          in.string() + "\" \"" + out.string() + "\"";
  std::vector<std::optional<double>> answers;
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "the oracle did not run: " << cmd << " (needs Debian's python3-mpmath: scripts/setup.sh)";
    return answers;
  }
  std::ifstream f(out);
  for (std::string line; std::getline(f, line);) {
    std::istringstream words(line);
    std::string kind, t;
    words >> kind >> t;
    answers.push_back(kind == "hit" ? std::optional<double>(std::strtod(t.c_str(), nullptr)) : std::nullopt);
  }
  EXPECT_EQ(answers.size(), queries.size()) << "the oracle's answers in " << out;
  return answers;
}

// |a - b| in units of the spacing of doubles at b.
inline double ulps_between(double a, double b) {
  return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

// A camera at `eye` whose image, `width` pixels by 1, spans `half_angle` radians either side of the direction
// u, across it toward n (unit, perpendicular to u): its pixel rays are a fan straddling the tangent ray u.
// The target is `reach` along u, so that rounding eye + reach u moves the fan by far less than its spacing.
inline Camera grazing_camera(const glm::dvec3& eye, const glm::dvec3& u, const glm::dvec3& n, double half_angle,
                             int width, double reach) {
  Camera c;
  c.eye = eye;
  c.target = eye + reach * u;
  c.up = glm::cross(n, u);  // CameraFrame's right = forward x up = n
  c.width = width;
  c.height = 1;
  // tan(fovy / 2) * aspect = tan(half_angle): the image's half width, aspect = width
  c.fovy_deg = 2 * std::atan(std::tan(half_angle) / width) * 180 / M_PI;
  c.near_plane = 1e-3 * reach;
  c.far_plane = 1e3 * reach;
  return c;
}

// The unit direction from e to the tangent point of the circle (centre m, radius rho) in the plane of e, m and
// w (a direction in that plane), on w's side; and that plane's unit normal to the tangent, for the fan.
struct Tangent {
  glm::dvec3 u, n;
};
inline Tangent circle_tangent(const glm::dvec3& e, const glm::dvec3& m, double rho, const glm::dvec3& w) {
  const glm::dvec3 to = m - e;
  const double dist = glm::length(to);
  const glm::dvec3 f = to / dist;
  const glm::dvec3 side = glm::normalize(w - glm::dot(w, f) * f);  // in the plane, perpendicular to f
  const double s = rho / dist, c = std::sqrt(1 - s * s);  // sin and cos of the angle between f and the tangent
  const glm::dvec3 u = c * f + s * side;
  return {u, glm::normalize(side - glm::dot(side, u) * u)};
}

}  // namespace rastray::test
