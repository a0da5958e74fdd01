// How large an image may be rendered: refused before anything is allocated, saying what it would need.
// Shared by --size and a JSON scene's camera, so both refuse the same sizes.
#pragma once
#include <cstdint>
#include <string>

#include "common/util/memory_budget.h"

namespace rastray {

inline constexpr long long kMaxImageSide = 65536;
// Two framebuffers, the z-buffer, visibility and output images: about 100 bytes a pixel at the most.
inline constexpr double kFrameBytesPerPixel = 100;
inline constexpr double kMaxFrameBytes = 16e9;

// The frame buffers of a width x height frame: kFrameBytesPerPixel a pixel.
uint64_t frame_bytes(long long width, long long height);

// "" when a width x height frame fits, else what is wrong: a side over kMaxImageSide,
// "would need about 26.8 GB (limit 16 GB, ...)", or more than the run's memory budget: "would need about
// 3.7 GiB of frame buffers (about 100 bytes a pixel), over the memory budget of 1.0 GiB (--memory-budget)".
std::string frame_size_problem(long long width, long long height, const MemoryBudget& budget = {});

}  // namespace rastray
