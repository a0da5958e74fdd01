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
#include "compare/side.h"

namespace rastray {

// Where the two sides show different primitives (or one none), the referee (referee.h) says what the pixel's
// camera ray exactly hits; where they show the same primitive at depths further apart than both sides'
// rounding (depth_bound.h), it gives the exact depth. The class says why the wrong side differs, by what
// that side is (side.h): a class that needs a tessellation, a depth buffer format or float vertices is given
// only where the wrong side has one.
enum class MismatchClass : uint8_t {
  None,  // the pixels agree
  FillRuleEdge,  // the exact answer is an edge tie and both show a candidate: the tie rules differ
  DepthTie,  // the exact answer is a depth tie (two planes exactly equal there) and both show a candidate
  EdgeRounding,  // within 1/16 px of the deciding edge: a side's edge arithmetic got it wrong
  DepthRounding,  // both cover it at depths within 1e-6: a side's depth arithmetic ordered them wrong
  DepthQuantization,  // a side with a depth buffer format (raster's float/reversed/int24 z, gl) ordered them wrong
  FloatTransform,  // a side that transforms its vertices in float (gl): their rounding moved the surface
  Clipping,  // one side's surface is at the near or far plane
  // Same surface, same depth, another colour: the two shadow tests decided otherwise. Which side is right
  // comes from the pixel's shadow rays traced again exactly (shadow_truth.h):
  ShadowAcne,  // one side dark where the point is lit, no shadow edge near: the surface shadowed itself
  LightLeak,  // one side lit where an occluder blocks the light, no shadow edge near
  ShadowEdge,  // an exact shadow edge runs within 3 pixels: the two draw the outline elsewhere
  Tessellation,  // a curved surface, and the wrong side draws it as triangles (raster, gl)
  RootFinding,  // a curved surface, and the wrong side's root finder put the hit elsewhere (or missed it)
  FloatArithmetic,  // the wrong side's ray test (or edge functions) in float, away from any edge: its rounding
  Traversal,  // a raycaster in exact arithmetic missed or added a primitive far from every edge: its traversal
  Other,  // none of the above
  Count
};

inline constexpr std::array<const char*, size_t(MismatchClass::Count)> kMismatchNames = {
    "none",           "fill_rule_edge",     "depth_tie",       "edge_rounding",
    "depth_rounding", "depth_quantization", "float_transform", "clipping",
    "shadow_acne",    "light_leak",         "shadow_edge",     "tessellation",
    "root_finding",   "float_arithmetic",   "traversal",       "other"};

// What kind of disagreement a pixel is: what the referee judged there.
enum class Disagreement : uint8_t {
  None,
  Coverage,  // one side shows a primitive, the other none
  Primitive,  // both show one, different ones
  Depth,  // the same primitive, at depths further apart than both sides' rounding bounds
  Shadow,  // the same primitive at the same depth, in other colours
  Count
};
inline constexpr const char* kDisagreementNames[] = {"none", "coverage", "primitive", "depth", "shadow"};

struct MismatchReport {
  std::vector<MismatchClass> pixel;  // per pixel
  std::vector<Verdict> verdict;  // per pixel: which side the referee (or the exact shadow rays) favours
  std::vector<Disagreement> kind;  // per pixel
  std::array<uint64_t, size_t(MismatchClass::Count)> count{};
  std::array<uint64_t, size_t(Verdict::Count)> verdicts{};  // pixels by verdict
  // favours[class][verdict]: how each class's pixels were judged.
  std::array<std::array<uint64_t, size_t(Verdict::Count)>, size_t(MismatchClass::Count)> favours{};
  // Of the shadow pixels (acne, leak, edge), how many each side got wrong against the exact shadow rays.
  uint64_t shadow_wrong_left = 0, shadow_wrong_right = 0;
  // by_kind[kind][verdict]: the verdicts of each kind of disagreement.
  std::array<std::array<uint64_t, size_t(Verdict::Count)>, size_t(Disagreement::Count)> by_kind{};
  // Pixels where both show the same primitive at depths apart by more than both rounding bounds.
  uint64_t depth_mismatch = 0;
  SideFacts sides;  // what the classes were told of the two sides
};
// diff.referee of summary.json: the pixels by verdict.
nlohmann::json referee_json(const MismatchReport& report);
// diff.referee_by_kind: {"coverage": {"left_right": ..., ...}, "primitive": ..., "depth": ..., "shadow": ...}.
nlohmann::json referee_by_kind_json(const MismatchReport& report);

// Classifies every pixel where a and b (both of `scene` through its camera, rendered by the sides `sides`
// describes) differ; `threads` as RenderOptions::threads (0: all cores).
MismatchReport classify_mismatches(const Scene& scene, const FrameBuffer& a, const FrameBuffer& b,
                                   const SideFacts& sides, int threads = 0);
nlohmann::json to_json(const MismatchReport& report);
// The categorical overlay: agreeing pixels as dimmed grey of a, each class in its own colour, with a legend.
Image8 mismatch_overlay(const MismatchReport& report, const FrameBuffer& a);
glm::u8vec3 mismatch_color(MismatchClass c);

}  // namespace rastray
