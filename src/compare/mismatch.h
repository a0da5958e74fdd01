// Why two frames differ, pixel by pixel: each disagreeing pixel gets one class, so a class can see the
// cause and not only the place.
#pragma once
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image_io.h"
#include "common/scene/scene.h"
#include "compare/referee.h"

namespace rastray {

// Where the two sides show different primitives, the referee (referee.h) says what the pixel's camera ray
// exactly hits, and the class says why a side differs from it:
enum class MismatchClass : uint8_t {
  None,  // the pixels agree
  FillRuleEdge,  // the exact answer is a tie: the ray passes exactly through an edge, the tie rules differ
  DepthTie,  // the exact answer is a tie: two planes exactly equal there, the lower-id rule was not applied
  EdgeRounding,  // not a tie, but within 1/16 px of the deciding edge: a side's edge arithmetic got it wrong
  DepthRounding,  // not a tie, both cover it at depths within 1e-6: a side's depth arithmetic ordered them wrong
  DepthQuantization,  // the same primitive at depths further apart than float rounding (the depth format)
  FloatTransform,  // the same, with a side that transforms its vertices in float (gl): their rounding moved it
  Clipping,  // one side's surface is at the near or far plane
  // Same surface, same depth, another colour: the two shadow tests decided otherwise. Which side is right
  // comes from the pixel's shadow rays traced again exactly (shadow_truth.h):
  ShadowAcne,  // one side dark where the point is lit, no shadow edge near: the surface shadowed itself
  LightLeak,  // one side lit where an occluder blocks the light, no shadow edge near
  ShadowEdge,  // an exact shadow edge runs within 3 pixels: the two draw the outline elsewhere
  Tessellation,  // a sphere, torus, cylinder or capsule: the rasterizer's tessellation against the analytic surface
  Other,  // none of the above
  Count
};

inline constexpr std::array<const char*, size_t(MismatchClass::Count)> kMismatchNames = {
    "none",        "fill_rule_edge", "depth_tie",   "edge_rounding", "depth_rounding", "depth_quantization",
    "float_transform", "clipping",   "shadow_acne", "light_leak",    "shadow_edge",    "tessellation",
    "other"};

// What the classifier knows of the two sides beyond their frames.
struct SideFacts {
  bool left_float_vertices = false, right_float_vertices = false;  // the vertex transform runs in float (gl)
};

struct MismatchReport {
  std::vector<MismatchClass> pixel;  // per pixel
  std::vector<Verdict> verdict;  // per pixel: which side the referee (or the exact shadow rays) favours
  std::array<uint64_t, size_t(MismatchClass::Count)> count{};
  std::array<uint64_t, size_t(Verdict::Count)> verdicts{};  // pixels by verdict
  // favours[class][verdict]: how each class's pixels were judged.
  std::array<std::array<uint64_t, size_t(Verdict::Count)>, size_t(MismatchClass::Count)> favours{};
  // Of the shadow pixels (acne, leak, edge), how many each side got wrong against the exact shadow rays.
  uint64_t shadow_wrong_left = 0, shadow_wrong_right = 0;
};
// diff.referee of summary.json: the pixels by verdict.
nlohmann::json referee_json(const MismatchReport& report);

// Classifies every pixel where a and b (both of `scene` through its camera) differ; `threads` as
// RenderOptions::threads (0: all cores).
MismatchReport classify_mismatches(const Scene& scene, const FrameBuffer& a, const FrameBuffer& b, int threads = 0,
                                   SideFacts sides = {});
nlohmann::json to_json(const MismatchReport& report);
// The categorical overlay: agreeing pixels as dimmed grey of a, each class in its own colour, with a legend.
Image8 mismatch_overlay(const MismatchReport& report, const FrameBuffer& a);
glm::u8vec3 mismatch_color(MismatchClass c);

}  // namespace rastray
