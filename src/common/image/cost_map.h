// Where a frame's work went: per pixel, how many tests each kind of work spent there (RenderOptions::cost_map).
// The raycasters count their primary ray's primitive tests and node (or cell) visits, and those of its shadow
// rays, apart; the rasterizers count edge-function (coverage) tests and depth tests at the pixel, so overdraw
// shows. Work done at no pixel (the shadow maps' passes, whole-block tests) is kept in `elsewhere`, so that
// the maps plus `elsewhere` sum exactly to the frame's counters.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/image/counters.h"
#include "common/util/huge_page_allocator.h"

namespace rastray {

enum class CostKind : uint8_t { PrimaryTests, PrimaryNodes, ShadowTests, ShadowNodes, EdgeTests, DepthTests };
inline constexpr int kCostKinds = 6;
// The names summary.json and the file names use.
inline constexpr std::array<std::string_view, kCostKinds> kCostKindNames = {
    "primary_tests", "primary_nodes", "shadow_tests", "shadow_nodes", "edge_tests", "depth_tests"};

// One count per pixel, on whole huge pages when large (a 1024x1024 map is 4 MB: two faults, not a thousand).
using CountPerPixel = std::vector<uint32_t, OnHugePages<uint32_t>>;

struct CostMap {
  int width = 0, height = 0;
  // Per kind, one count per pixel; empty for a kind this renderer does not count.
  std::array<CountPerPixel, kCostKinds> per_pixel;
  Counters elsewhere;  // work at no pixel: the counters minus the maps' sums

  bool recorded() const {
    for (const auto& v : per_pixel)
      if (!v.empty()) return true;
    return false;
  }
  CountPerPixel& of(CostKind k) { return per_pixel[size_t(k)]; }
  const CountPerPixel& of(CostKind k) const { return per_pixel[size_t(k)]; }
  // Allocates kind k's map, all zero.
  CountPerPixel& start(CostKind k) {
    auto& v = of(k);
    v.assign(size_t(width) * height, 0);
    return v;
  }
};

}  // namespace rastray
