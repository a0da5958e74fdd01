// PNG files through stb_image and stb_image_write (linked as system libraries). Writing linear colour
// encodes it to sRGB first; reading accepts any PNG, converted to 8-bit RGBA: the file's structure and header
// are checked here, the pixels decoded in rastray-import (image_decoder.h).
#pragma once
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "common/image/image8.h"

namespace rastray {

void write_png(const std::filesystem::path& path, const Image8& image);
void write_png(const std::filesystem::path& path, const ImageRGBA8& image);
void write_png(const std::filesystem::path& path, int width, int height, std::span<const glm::vec3> linear_rgb);
ImageRGBA8 read_png(const std::filesystem::path& path);
// The bytes of a PNG, for writing several files as one result set (common/util/output_set.h).
std::vector<uint8_t> png_bytes(const Image8& image);

}  // namespace rastray
