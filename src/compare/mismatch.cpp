#include "compare/mismatch.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "common/geometry/ray_triangle.h"
#include "common/image/srgb.h"
#include "common/scene/camera.h"
#include "common/shading/primitive_hit.h"
#include "common/shading/shading.h"
#include "common/util/parallel.h"
#include "compare/mismatch_pixel.h"
#include "compare/shadow_truth.h"

namespace rastray {

namespace {

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

// "A shadow edge near": the exact visibility changes within this many pixels (a 7 x 7 block). A shadow map
// draws an outline up to a few texels off, and where the light grazes a surface a texel covers several
// pixels: on the default scene at 1024x768 the outline errors reach 3 pixels (at 2, 13 of them were left as
// light leaks on the outline; at 3, none).
constexpr int kEdgeReach = 3;
constexpr uint8_t kUntested = 2;  // a light the point faces away from (or that casts no shadow)

struct Context {
  const Scene& scene;
  Features features;
  CameraFrame cam;
  const FrameBuffer &a, &b;
  // Built only when a pixel needs them (boxes of every primitive): nothing to pay where the sides agree.
  std::optional<ShadowTruth> truth;
  std::optional<VisibilityReferee> referee;
};

// The exact surface point at a pixel centre (the pixel's ray against its primitive, in double).
struct ExactPoint {
  SurfaceHit surface;
  glm::dvec3 p;
};
std::optional<ExactPoint> exact_point(const Context& k, uint32_t prim, int x, int y) {
  geometry::Ray ray{k.cam.eye, k.cam.direction(x + 0.5, y + 0.5)};
  geometry::RayTriangleTest test{RayTriangleMethod::Watertight, Precision::Double};
  std::optional<PrimitiveHit> hit = intersect_primitive(k.scene, test, prim, ray, 0, INFINITY);
  if (!hit) return std::nullopt;
  return ExactPoint{surface_at(k.scene, *hit, ray, k.cam), ray.origin + hit->t * ray.dir};
}

// The exact visibility of every light at pixel (x, y) (where both sides show one primitive), into `out`:
// 1 lit, 0 blocked, kUntested when the light needs no shadow test there.
void exact_visibility(const Context& k, int x, int y, uint8_t* out) {
  size_t n = k.scene.lights.size(), i = k.a.index(x, y);
  std::fill(out, out + n, kUntested);
  uint32_t prim = k.a.prim[i];
  if (prim == kNoPrim || prim != k.b.prim[i]) return;
  std::optional<ExactPoint> e = exact_point(k, prim, x, y);
  if (!e) return;
  for (size_t l = 0; l < n; ++l)
    if (needs_shadow_test(k.scene, k.features, e->surface, l)) out[l] = k.truth->blocked(e->surface, l) ? 0 : 1;
}

struct ShadowVerdict {
  MismatchClass c = MismatchClass::None;
  int wrong = -1;  // for shadow classes: 0 the left side, 1 the right side
};

// Same primitive, same depth, another colour (`vis`: the exact visibility of every pixel near it). The
// exact shadow rays at the pixel centre give the right colour; the side farther from it is wrong. Dark
// where the point is lit is acne, lit where it is blocked a leak, unless the exact visibility of a light
// changes within kEdgeReach pixels: then an exact shadow edge runs there, and the sides draw it elsewhere.
ShadowVerdict classify_shadow(const Context& k, const std::vector<uint8_t>& vis, int x, int y) {
  const size_t n = k.scene.lights.size(), i = k.a.index(x, y);
  const uint8_t* here = &vis[i * n];
  std::optional<ExactPoint> e = exact_point(k, k.a.prim[i], x, y);
  if (!e || std::all_of(here, here + n, [](uint8_t v) { return v == kUntested; })) return {MismatchClass::Other};
  std::vector<float> visible(n);
  for (size_t l = 0; l < n; ++l) visible[l] = here[l] == 0 ? 0.0f : 1.0f;
  glm::vec3 right = shade(k.scene, e->surface, k.cam.eye, visible, TextureFilter::Bilinear);
  int ea = color_difference(k.a.color[i], right), eb = color_difference(k.b.color[i], right);
  if (ea == eb) return {MismatchClass::Other};
  int wrong = ea > eb ? 0 : 1;
  const glm::vec3 &w = wrong == 0 ? k.a.color[i] : k.b.color[i], &r = wrong == 0 ? k.b.color[i] : k.a.color[i];
  for (int ny = std::max(0, y - kEdgeReach); ny <= std::min(k.a.height - 1, y + kEdgeReach); ++ny) {
    for (int nx = std::max(0, x - kEdgeReach); nx <= std::min(k.a.width - 1, x + kEdgeReach); ++nx) {
      const uint8_t* there = &vis[k.a.index(nx, ny) * n];
      for (size_t l = 0; l < n; ++l)
        if (here[l] != kUntested && there[l] != kUntested && here[l] != there[l])
          return {MismatchClass::ShadowEdge, wrong};
    }
  }
  return {luminance(w) < luminance(r) ? MismatchClass::ShadowAcne : MismatchClass::LightLeak, wrong};
}

// Rows [0, height) in parallel.
void for_rows(int height, int threads, const std::function<void(int)>& row) {
  parallel_for(size_t(height), 1, threads, [&](size_t y0, size_t y1, int) {
    for (size_t y = y0; y < y1; ++y) row(int(y));
  });
}

}  // namespace

MismatchReport classify_mismatches(const Scene& scene, const FrameBuffer& a, const FrameBuffer& b,
                                   const SideFacts& sides, int threads) {
  const CameraFrame cam(scene.camera);
  Context k{scene, scene.features(), cam, a, b, std::nullopt, std::nullopt};
  if (a.prim != b.prim || a.depth != b.depth) k.referee.emplace(scene, cam);
  const PixelContext pixel{scene, k.cam, a, b, sides, k.referee ? &*k.referee : nullptr};
  MismatchReport r;
  r.sides = sides;
  const size_t pixels = a.prim.size(), lights = scene.lights.size();
  r.pixel.assign(pixels, MismatchClass::None);
  r.verdict.assign(pixels, Verdict::None);
  r.kind.assign(pixels, Disagreement::None);
  std::vector<uint8_t> shadow(pixels, 0), needed(pixels, 0), vis(pixels * lights, kUntested);
  std::vector<int8_t> wrong(pixels, -1);
  // 1. Every class but the shadow ones; the shadow pixels are marked.
  for_rows(a.height, threads, [&](int y) {
    for (int x = 0; x < a.width; ++x) {
      bool s = false;
      Judged j = judge_visibility(pixel, x, y, s);
      r.pixel[a.index(x, y)] = j.c;
      r.verdict[a.index(x, y)] = j.verdict;
      r.kind[a.index(x, y)] = s ? Disagreement::Shadow : j.kind;
      shadow[a.index(x, y)] = s;
    }
  });
  // 2. The exact visibility of the lights at the shadow pixels and their neighbours (rays against every
  // primitive: only where needed).
  if (std::find(shadow.begin(), shadow.end(), uint8_t(1)) != shadow.end()) k.truth.emplace(scene);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (shadow[a.index(x, y)])
        for (int ny = std::max(0, y - kEdgeReach); ny <= std::min(a.height - 1, y + kEdgeReach); ++ny)
          for (int nx = std::max(0, x - kEdgeReach); nx <= std::min(a.width - 1, x + kEdgeReach); ++nx)
            needed[a.index(nx, ny)] = 1;
  for_rows(a.height, threads, [&](int y) {
    for (int x = 0; x < a.width; ++x)
      if (needed[a.index(x, y)] && lights > 0) exact_visibility(k, x, y, &vis[a.index(x, y) * lights]);
  });
  // 3. The shadow pixels decided.
  for_rows(a.height, threads, [&](int y) {
    for (int x = 0; x < a.width; ++x) {
      if (!shadow[a.index(x, y)]) continue;
      ShadowVerdict v = classify_shadow(k, vis, x, y);
      r.pixel[a.index(x, y)] = v.c;
      wrong[a.index(x, y)] = int8_t(v.wrong);
      if (v.wrong >= 0) r.verdict[a.index(x, y)] = v.wrong == 0 ? Verdict::RightRight : Verdict::LeftRight;
    }
  });
  for (size_t i = 0; i < pixels; ++i) {
    ++r.count[size_t(r.pixel[i])];
    ++r.verdicts[size_t(r.verdict[i])];
    ++r.favours[size_t(r.pixel[i])][size_t(r.verdict[i])];
    ++r.by_kind[size_t(r.kind[i])][size_t(r.verdict[i])];
    r.depth_mismatch += r.kind[i] == Disagreement::Depth;
    r.shadow_wrong_left += wrong[i] == 0;
    r.shadow_wrong_right += wrong[i] == 1;
  }
  return r;
}

nlohmann::json to_json(const MismatchReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) j[kMismatchNames[c]] = report.count[c];
  j["shadow_wrong_side"] = {{"left", report.shadow_wrong_left}, {"right", report.shadow_wrong_right}};
  // Each class's pixels by verdict (classes with pixels only).
  nlohmann::json favours = nlohmann::json::object();
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) {
    if (report.count[c] == 0) continue;
    nlohmann::json f = nlohmann::json::object();
    for (size_t v = 1; v < size_t(Verdict::Count); ++v) f[kVerdictNames[v]] = report.favours[c][v];
    favours[kMismatchNames[c]] = f;
  }
  j["favours"] = favours;
  j["sides"] = {{"left", to_json(report.sides.left)}, {"right", to_json(report.sides.right)}};
  return j;
}

nlohmann::json referee_json(const MismatchReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t v = 1; v < size_t(Verdict::Count); ++v) j[kVerdictNames[v]] = report.verdicts[v];
  return j;
}

nlohmann::json referee_by_kind_json(const MismatchReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t k = 1; k < size_t(Disagreement::Count); ++k) {
    nlohmann::json v = nlohmann::json::object();
    for (size_t d = 1; d < size_t(Verdict::Count); ++d) v[kVerdictNames[d]] = report.by_kind[k][d];
    j[kDisagreementNames[k]] = v;
  }
  return j;
}

}  // namespace rastray
