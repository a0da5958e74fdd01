// What every renderer fills: linear colour, eye-space depth, primitive id, and counters.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <limits>
#include <vector>

#include "common/image/cost_map.h"
#include "common/image/counters.h"
#include "common/image/stage_times.h"
#include "common/util/huge_page_allocator.h"

namespace rastray {

inline constexpr uint32_t kNoPrim = 0xFFFFFFFFu;
inline constexpr float kNoDepth = std::numeric_limits<float>::infinity();

struct FrameBuffer {
  int width = 0, height = 0;
  // On whole huge pages when large (common/util/huge_page_allocator.h): a 1024x1024 frame's first touch is
  // ten 2 MB faults, not 5 000 of 4 KB.
  std::vector<glm::vec3, OnHugePages<glm::vec3>> color;  // linear RGB
  std::vector<float, OnHugePages<float>> depth;  // eye-space depth, +inf where nothing is hit
  std::vector<uint32_t, OnHugePages<uint32_t>> prim;  // primitive id, kNoPrim where nothing is hit
  Counters counters;
  CostMap cost;  // per-pixel work, only when RenderOptions::cost_map asked for it
  // Per pixel, bit l set when light l is blocked there (the first 8 lights): what the shadow diff shows.
  // shadows_recorded is false for a renderer that cannot say (gl).
  std::vector<uint8_t> shadowed;
  bool shadows_recorded = true;
  StageTimes stages;  // the renderer's stages, in order (render_with adds what falls between them)

  FrameBuffer() = default;
  FrameBuffer(int w, int h, glm::vec3 background = glm::vec3(0)) : width(w), height(h) {
    cost.width = w;
    cost.height = h;
    const size_t n = size_t(w) * h;
    color.assign(n, background);
    depth.assign(n, kNoDepth);
    prim.assign(n, kNoPrim);
    shadowed.assign(n, 0);
  }

  size_t index(int x, int y) const { return size_t(y) * width + x; }
  // Records which lights the shading at pixel i saw blocked (visible[l] == 0).
  template <class Visible>
  void set_shadowed(size_t i, const Visible& visible) {
    uint8_t bits = 0;
    for (size_t l = 0; l < visible.size() && l < 8; ++l) bits |= uint8_t(visible[l] == 0.0f) << l;
    shadowed[i] = bits;
  }
  bool covered(size_t i) const { return prim[i] != kNoPrim; }
  size_t covered_count() const {
    size_t n = 0;
    for (uint32_t p : prim) n += p != kNoPrim;
    return n;
  }
};

}  // namespace rastray
