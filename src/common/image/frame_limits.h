// How large an image may be rendered: refused before anything is allocated, saying what it would need.
// Shared by --size and a JSON scene's camera, so both refuse the same sizes.
#pragma once
#include <string>

namespace rastray {

inline constexpr long long kMaxImageSide = 65536;
// Two framebuffers, the z-buffer, visibility and output images: about 100 bytes a pixel at the most.
inline constexpr double kFrameBytesPerPixel = 100;
inline constexpr double kMaxFrameBytes = 16e9;

// "" when a width x height frame fits, else what is wrong: a side over kMaxImageSide, or
// "would need about 26.8 GB (limit 16 GB, ...)".
std::string frame_size_problem(long long width, long long height);

}  // namespace rastray
