// Pixel-by-pixel comparison of two renders: coverage, primitive ids, depth and colour.
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>

#include "common/image/framebuffer.h"
#include "common/image/image_io.h"

namespace rastray {

struct DiffReport {
  uint64_t pixels = 0;  // width * height
  bool coverage_known = true;  // false when two plain images are compared without depth
  bool prim_known = true;  // false unless both inputs carry primitive ids
  uint64_t covered_a = 0, covered_b = 0;
  uint64_t coverage_mismatch = 0;  // hit in one input, miss in the other
  uint64_t prim_mismatch = 0;  // both hit, different primitive ids
  uint64_t depth_compared = 0;  // pixels hit in both: the depth statistics run over these
  struct {
    double mean = 0, rms = 0, max = 0, p99 = 0;
  } depth_abs;  // |da - db|
  struct {
    double mean = 0, max = 0;
  } depth_rel;  // |da - db| / max(|da|, |db|)
  struct {
    double max = 0, psnr = 0;
  } color;  // on 8-bit sRGB: max |ca - cb| over channels; PSNR in dB
};

// Both framebuffers must have the same size (else InputError). A pixel is hit where its
// primitive id is not kNoPrim; a hit pixel with a non-finite depth differs by +inf (never NaN).
// Depth statistics are 0 when no pixel is hit in both; PSNR is +inf when the colours are equal.
DiffReport diff(const FrameBuffer& a, const FrameBuffer& b);

// Two 8-bit sRGB images, optionally with depth (a pixel is hit where its depth is finite).
// Without depth, coverage and primitive fields are 0 and coverage_known is false.
// Sizes must agree (else InputError); pass both depths or neither.
DiffReport diff(const Image8& a, const Image8& b, const DepthImage* depth_a = nullptr,
                const DepthImage* depth_b = nullptr);

// {pixels, covered_a, covered_b, coverage_known, prim_known, coverage_mismatch, prim_mismatch,
//  depth_abs {mean, rms, max, p99}, depth_rel {mean, max}, color {max, psnr}}.
// An infinite value is written as the string "inf" (PSNR of identical images); NaN never occurs.
nlohmann::json to_json(const DiffReport& report);

}  // namespace rastray
