// Ray-torus: first the bounding sphere (radius R + r: a quadratic, cheap), then the quartic along the ray,
// restarted at the sphere's entry so its coefficients are well scaled, its real roots isolated and refined
// (polynomial_roots). The inset graphs the quartic over the sphere's t range with the roots marked. The
// stiff preset is a thin torus (r/R = 0.01) whose tube the ray crosses between two samples of a 32-step
// march over [0, 20]: the march sees no sign change; the root finder does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/geometry/polynomial.h"
#include "common/geometry/ray_sphere.h"
#include "common/geometry/textbook.h"
#include "common/geometry/torus.h"
#include "common/geometry/torus_quartic.h"
#include "viewer/lab/lab_pages.h"

namespace rastray::viewer {

namespace {
using namespace lab;
namespace g = geometry;
constexpr int kMarchSteps = 32;
constexpr double kMarchEnd = 20;

struct TorusSolve {
  std::optional<glm::dvec2> sphere;  // the bounding sphere's t range
  double coeff[5] = {0, 0, 0, 0, 0};  // the quartic in t' = t - entry
  double roots[4] = {0, 0, 0, 0};  // in t (entry added back)
  int count = 0;
};

class RayTorusPage final : public LabPage {
 public:
  RayTorusPage() { reset(); }
  const char* name() const override { return "raytorus"; }
  const char* title() const override { return "Ray-torus: bounding sphere, then the quartic"; }
  const char* function() const override {
    return "ray_sphere_roots, torus_quartic, polynomial_roots, ray_torus, march_sign_change";
  }
  const char* stiff_text() const override { return "a thin torus (r/R = 0.01): a 32-step march steps over the tube"; }
  void look(View3d& v) const override { v.look(glm::dvec3(0), stiff_on ? 10 : 18); }
  void reset() override {
    major_ = 3;
    minor_ = 1;
    o_ = {-8, 1.5, 2.5};
    d_ = {1, 0.05, -0.3};
  }
  void stiff() override {
    major_ = 2;
    minor_ = 0.02;
    o_ = {-10.3, 2, 0.015};  // crosses the tube for t in [10.07, 10.53], between two samples
    d_ = {1, 0, 0};
  }

  void draw_3d(View3d& v) override {
    for (double z : {-minor_, minor_}) v.circle({0, 0, z}, {0, 0, 1}, major_, kShapeA);
    v.circle({0, 0, 0}, {0, 0, 1}, major_ - minor_, kShapeA);
    v.circle({0, 0, 0}, {0, 0, 1}, major_ + minor_, kShapeA);
    for (int k = 0; k < 8; ++k) {
      double a = std::numbers::pi * k / 4;
      glm::dvec3 radial(std::cos(a), std::sin(a), 0);
      v.circle(major_ * radial, glm::dvec3(-radial.y, radial.x, 0), minor_, kShapeA);
    }
    v.sphere({0, 0, 0}, major_ + minor_, kGuide);
    TorusSolve s = solve();
    v.line(o_, o_ + kMarchEnd * d_, kRay, 1.5f);
    for (int i = 0; i < s.count; ++i) v.marker(o_ + s.roots[i] * d_, kHit);
    v.radius_handle("R", {0, 0, 0}, major_, {0, -1, 0}, kShapeA);
    v.handle("o", o_, kRay);
    v.direction_handle("d", o_, d_, kRay);
    graph(v, s);
  }

  void draw_numbers(Readout& r) override {
    r.input("R", major_);
    r.input("r", minor_);
    r.input("o", o_);
    r.input("d", d_);
    float minor = float(minor_);
    if (ImGui::SliderFloat("tube radius r", &minor, 0.005f, 2.0f, "%.3f", ImGuiSliderFlags_Logarithmic)) minor_ = minor;
    TorusSolve s = solve();
    auto hit = g::ray_torus(g::Ray{o_, d_}, torus(), 0, 1e30);
    r.answer("hit", hit.has_value(), "the ray hits the torus", "the ray misses the torus");
    r.heading("1. bounding sphere, radius R + r (the cheap test)");
    if (!s.sphere) {
      r.missing("sphere entry", "the sphere is missed: no quartic needed");
      return;
    }
    r.number("sphere entry t", s.sphere->x);
    r.number("sphere exit t", s.sphere->y);
    r.heading("2. the quartic in t' = t - entry, c4 t'^4 + ... + c0");
    const char* names[] = {"c0", "c1", "c2", "c3", "c4"};
    for (int i = 4; i >= 0; --i) r.number(names[i], s.coeff[i]);
    r.integer("roots in the sphere", s.count);
    nlohmann::json roots = nlohmann::json::array();
    for (int i = 0; i < s.count; ++i) {
      char key[16];
      std::snprintf(key, sizeof key, "root %d", i);
      ImGui::Text("%-22s %s", key, format_number(s.roots[i]).c_str());
      roots.push_back(s.roots[i]);
    }
    r.raw("roots", roots);
    if (hit)
      r.number("torus hit t", *hit);
    else
      r.missing("torus hit t", "miss");
    r.heading("naive: march 32 steps over t in [0, 20], look for a sign change");
    int step = march();
    r.integer("march: first change after step", step);
    r.flag("march finds a root", step >= 0);
  }

 private:
  g::Torus torus() const { return g::Torus{{0, 0, 0}, {0, 0, 1}, major_, minor_}; }
  TorusSolve solve() const {
    TorusSolve s;
    s.sphere = g::ray_sphere_roots(g::Ray{o_, d_}, {0, 0, 0}, major_ + minor_);
    if (!s.sphere) return s;
    double entry = std::max(s.sphere->x, 0.0);
    g::torus_quartic(g::Ray{o_ + entry * d_, d_}, torus(), s.coeff);  // restarted at the entry point
    if (s.sphere->y > entry) s.count = g::polynomial_roots(s.coeff, 4, 0, s.sphere->y - entry, s.roots);
    for (int i = 0; i < s.count; ++i) s.roots[i] += entry;
    return s;
  }
  int march() const {
    double c[5];
    g::torus_quartic(g::Ray{o_, d_}, torus(), c);
    return g::march_sign_change(c, 4, 0, kMarchEnd, kMarchSteps);
  }
  // The quartic over the sphere's range, on a signed log scale, in the view's lower right corner.
  void graph(View3d& v, const TorusSolve& s) const {
    if (!s.sphere) return;
    ImDrawList* dl = v.draw_list();
    ImVec2 size(v.size().x * 0.42f, v.size().y * 0.3f);
    ImVec2 lo(v.min().x + v.size().x - size.x - 10, v.min().y + v.size().y - size.y - 10);
    ImVec2 hi(lo.x + size.x, lo.y + size.y);
    dl->AddRectFilled(lo, hi, IM_COL32(10, 10, 14, 230));
    dl->AddRect(lo, hi, IM_COL32(120, 120, 135, 255));
    double t0 = std::max(s.sphere->x, 0.0), t1 = std::max(s.sphere->y, t0 + 1e-9);
    auto y_of = [](double f) { return std::copysign(std::log10(1 + std::abs(f)), f); };
    double range = 1e-9;
    constexpr int kSamples = 200;
    double ys[kSamples + 1];
    for (int i = 0; i <= kSamples; ++i) {
      ys[i] = y_of(g::poly_eval(s.coeff, 4, (t1 - t0) * i / kSamples));
      range = std::max(range, std::abs(ys[i]));
    }
    auto to_screen = [&](double t, double y) {
      return ImVec2(lo.x + float((t - t0) / (t1 - t0)) * size.x,
                    lo.y + size.y * 0.5f - float(y / range) * size.y * 0.45f);
    };
    dl->AddLine(to_screen(t0, 0), to_screen(t1, 0), IM_COL32(120, 120, 135, 255));
    for (int i = 0; i < kSamples; ++i)
      dl->AddLine(to_screen(t0 + (t1 - t0) * i / kSamples, ys[i]),
                  to_screen(t0 + (t1 - t0) * (i + 1) / kSamples, ys[i + 1]), kRay, 1.5f * v.ui_scale());
    for (int i = 0; i < s.count; ++i) dl->AddCircleFilled(to_screen(s.roots[i], 0), 4 * v.ui_scale(), kHit);
    char label[96];
    std::snprintf(label, sizeof label, "quartic along the ray, t in [%.4g, %.4g]", t0, t1);
    dl->AddText(ImVec2(lo.x + 4, lo.y + 2), IM_COL32(200, 200, 210, 255), label);
  }
  double major_ = 3, minor_ = 1;
  glm::dvec3 o_, d_;
};
}  // namespace

std::unique_ptr<LabPage> make_raytorus_page() { return std::make_unique<RayTorusPage>(); }

}  // namespace rastray::viewer
