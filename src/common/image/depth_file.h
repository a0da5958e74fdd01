// Depth files: ".pfm" (grayscale "Pf", little-endian, bottom row first; own code) or ".exr" (one FLOAT
// channel "Z", through tinyexr), chosen by extension. Bad files throw InputError naming the file.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "common/image/framebuffer.h"
#include "common/image/image8.h"

namespace rastray {

DepthImage depth_image(const FrameBuffer& fb);

void write_depth(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_depth(const std::filesystem::path& path);
void write_pfm(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_pfm(const std::filesystem::path& path);  // accepts either byte order
void write_exr(const std::filesystem::path& path, const DepthImage& depth);
DepthImage read_exr(const std::filesystem::path& path);  // channel "Z", else "R"/"Y", else the only one

// The bytes of a depth file in the format `path`'s extension names (.pfm or .exr), for writing several files
// as one result set (common/util/output_set.h).
std::vector<uint8_t> depth_bytes(const std::filesystem::path& path, const DepthImage& depth);
std::vector<uint8_t> pfm_bytes(const std::filesystem::path& path, const DepthImage& depth);
std::vector<uint8_t> exr_bytes(const std::filesystem::path& path, const DepthImage& depth);

// What both formats check: the buffer matches its size (a programming error), and every value is a depth
// (+inf where nothing is hit; NaN and -inf are refused, or diff would count them as uncovered pixels).
void check_depth_buffer(const std::filesystem::path& path, const DepthImage& depth);
void check_depth_values(const std::filesystem::path& path, const DepthImage& depth);

}  // namespace rastray
