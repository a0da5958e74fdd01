#include "compare/mismatch.h"

#include <algorithm>
#include <cmath>

#include "common/scene/camera.h"
#include "common/image/font.h"

namespace rastray {

namespace {

constexpr double kEdgePixels = 1e-3;    // "on an edge": closer than this to it, in pixels
constexpr double kTieRelative = 1e-6;   // "the same depth": relative difference below float rounding x 8
constexpr int kColorSteps = 2;          // "the same colour": within two 8-bit steps

// The pixel-space distance from the pixel centre to the nearest edge of triangle `t`, or +inf when the
// triangle is behind the eye.
double edge_distance_px(const Scene& scene, const CameraFrame& cam, uint32_t t, int x, int y) {
  if (t >= scene.triangles.size()) return INFINITY;
  glm::dvec2 s[3];
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 e = cam.to_eye(glm::dvec3(scene.positions[scene.triangles[t].v[k]]));
    double z = -e.z;
    if (z <= 0) return INFINITY;
    s[k] = {(e.x / (z * cam.tan_half_fovy * cam.aspect) + 1.0) * 0.5 * cam.width,
            (1.0 - e.y / (z * cam.tan_half_fovy)) * 0.5 * cam.height};
  }
  glm::dvec2 p(x + 0.5, y + 0.5);
  double best = INFINITY;
  for (int k = 0; k < 3; ++k) {
    glm::dvec2 a = s[k], b = s[(k + 1) % 3], ab = b - a;
    double len2 = glm::dot(ab, ab);
    double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;  // nearest point on the segment
    best = std::min(best, glm::length(p - (a + u * ab)));
  }
  return best;
}

bool is_sphere(const Scene& scene, uint32_t prim) { return prim != kNoPrim && prim >= scene.triangles.size(); }

int color_difference(const glm::vec3& a, const glm::vec3& b) {
  int m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(int(srgb_encode(a[k])) - int(srgb_encode(b[k]))));
  return m;
}

MismatchClass classify(const Scene& scene, const CameraFrame& cam, const FrameBuffer& a, const FrameBuffer& b, int x,
                       int y) {
  size_t i = a.index(x, y);
  uint32_t pa = a.prim[i], pb = b.prim[i];
  bool ha = pa != kNoPrim, hb = pb != kNoPrim;
  if (!ha && !hb) return MismatchClass::None;
  if (is_sphere(scene, pa) || is_sphere(scene, pb)) {
    bool differs = pa != pb || std::abs(a.depth[i] - b.depth[i]) > kTieRelative * std::abs(a.depth[i]) ||
                   color_difference(a.color[i], b.color[i]) > kColorSteps;
    return differs ? MismatchClass::Tessellation : MismatchClass::None;
  }
  if (ha != hb) {
    // Covered on one side only: the covering surface at a clip plane, or a pixel centre on its edge.
    float z = ha ? a.depth[i] : b.depth[i];
    uint32_t p = ha ? pa : pb;
    if (z <= cam.near_plane * (1 + 1e-3) || z >= cam.far_plane * (1 - 1e-3)) return MismatchClass::Clipping;
    if (edge_distance_px(scene, cam, p, x, y) < kEdgePixels) return MismatchClass::FillRuleEdge;
    return MismatchClass::Other;
  }
  double da = a.depth[i], db = b.depth[i];
  bool same_depth = std::abs(da - db) <= kTieRelative * std::max(std::abs(da), std::abs(db));
  if (pa != pb) {
    if (edge_distance_px(scene, cam, pa, x, y) < kEdgePixels && edge_distance_px(scene, cam, pb, x, y) < kEdgePixels)
      return MismatchClass::FillRuleEdge;
    return same_depth ? MismatchClass::DepthTie : MismatchClass::Other;
  }
  if (!same_depth) return MismatchClass::DepthQuantization;
  if (color_difference(a.color[i], b.color[i]) > kColorSteps) return MismatchClass::ShadowTolerance;
  return MismatchClass::None;
}

}  // namespace

MismatchReport classify_mismatches(const Scene& scene, const FrameBuffer& a, const FrameBuffer& b) {
  CameraFrame cam(scene.camera);
  MismatchReport r;
  r.pixel.assign(a.prim.size(), MismatchClass::None);
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      MismatchClass c = classify(scene, cam, a, b, x, y);
      r.pixel[a.index(x, y)] = c;
      ++r.count[size_t(c)];
    }
  }
  return r;
}

nlohmann::json to_json(const MismatchReport& report) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) j[kMismatchNames[c]] = report.count[c];
  return j;
}

glm::u8vec3 mismatch_color(MismatchClass c) {
  switch (c) {
    case MismatchClass::FillRuleEdge: return {255, 220, 0};
    case MismatchClass::DepthTie: return {0, 200, 255};
    case MismatchClass::DepthQuantization: return {60, 90, 255};
    case MismatchClass::Clipping: return {255, 120, 0};
    case MismatchClass::ShadowTolerance: return {0, 230, 90};
    case MismatchClass::Tessellation: return {255, 0, 220};
    case MismatchClass::Other: return {255, 40, 40};
    default: return {0, 0, 0};
  }
}

Image8 mismatch_overlay(const MismatchReport& report, const FrameBuffer& a) {
  // The legend is as wide as its widest label ("depth_quantization 123456" at the frame's text scale).
  const int scale = std::max(1, a.height / 300), line = 14 * scale, x0 = a.width + 8 * scale;
  std::vector<std::string> labels(static_cast<size_t>(MismatchClass::Count));
  int legend_w = text_width("mismatch classes", scale) + 16 * scale;
  for (size_t c = 1; c < labels.size(); ++c) {
    labels[c] = std::string(kMismatchNames[c]) + " " + std::to_string(report.count[c]);
    legend_w = std::max(legend_w, 14 * scale + text_width(labels[c], scale) + 16 * scale);
  }
  Image8 img(a.width + legend_w, std::max(a.height, 200), glm::u8vec3(32));
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      size_t i = a.index(x, y);
      MismatchClass c = report.pixel[i];
      if (c != MismatchClass::None) {
        img.set(x, y, mismatch_color(c));
      } else {
        // Agreeing pixels: the left image's luminance, dimmed, so the classes stand out.
        glm::vec3 col = a.color[i];
        uint8_t g = uint8_t(srgb_encode(0.2126f * col.r + 0.7152f * col.g + 0.0722f * col.b) / 3 + 20);
        img.set(x, y, {g, g, g});
      }
    }
  }
  draw_text(img, x0, 6 * scale, "mismatch classes", {255, 255, 255}, scale);
  for (size_t c = 1; c < size_t(MismatchClass::Count); ++c) {
    int y = 6 * scale + int(c) * line + 4 * scale;
    img.fill_rect(x0, y, 10 * scale, 10 * scale, mismatch_color(MismatchClass(c)));
    draw_text(img, x0 + 14 * scale, y + scale, labels[c], {230, 230, 230}, scale);
  }
  return img;
}

}  // namespace rastray
