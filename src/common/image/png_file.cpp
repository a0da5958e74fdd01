#include "common/image/png_file.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <cstring>
#include <string>

#include "common/image/file_bytes.h"
#include "common/image/image_decoder.h"
#include "common/image/png_header_check.h"
#include "common/image/srgb.h"
#include "common/util/line_tokenizer.h"  // printable, quoted: stb names unknown chunks by raw bytes

namespace rastray {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

std::vector<uint8_t> encode_png(int width, int height, int channels, const uint8_t* pixels, size_t size) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("cannot write an empty image as PNG");
  if (size != size_t(width) * height * channels)
    throw std::invalid_argument("PNG: pixel buffer does not match the image size");
  std::vector<uint8_t> encoded;
  if (!stbi_write_png_to_func(append_bytes, &encoded, width, height, channels, pixels, width * channels))
    throw std::runtime_error("PNG encoding failed");
  return encoded;
}

}  // namespace

std::vector<uint8_t> png_bytes(const Image8& image) {
  return encode_png(image.width, image.height, 3, image.rgb.data(), image.rgb.size());
}

void write_png(const std::filesystem::path& path, const Image8& image) {
  std::vector<uint8_t> bytes = png_bytes(image);
  write_file_atomically(path, bytes.data(), bytes.size());
}

void write_png(const std::filesystem::path& path, const ImageRGBA8& image) {
  std::vector<uint8_t> bytes = encode_png(image.width, image.height, 4, image.rgba.data(), image.rgba.size());
  write_file_atomically(path, bytes.data(), bytes.size());
}

void write_png(const std::filesystem::path& path, int width, int height, std::span<const glm::vec3> linear_rgb) {
  write_png(path, encode_srgb(width, height, linear_rgb));
}

ImageRGBA8 read_png(const std::filesystem::path& path) {
  std::vector<uint8_t> bytes = read_bytes(path);
  static constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) fail(path, "not a PNG (no PNG signature)");
  if (bytes.size() > size_t(INT32_MAX)) fail(path, "file too large");
  // Chunks that claim more bytes than the file holds would make stb allocate what they claim.
  if (std::string problem = png_structure_problem(bytes.data(), bytes.size()); !problem.empty()) fail(path, problem);
  int w = 0, h = 0, channels = 0;
  // Read the header first so an absurd size is refused before stb allocates.
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels))
    fail(path, "not a PNG or unreadable (stb: " + printable(stbi_failure_reason()) + ")");
  check_size(path, w, h);
  // The decoding runs in rastray-import (image_decoder.h): a damaged PNG that passed the checks above can
  // only take that child down.
  DecodedImage decoded = decode_image_in_child(path, 4);
  if (!decoded.failure.empty()) fail(path, "not a PNG or unreadable (stb: " + decoded.failure + ")");
  if (decoded.width != w || decoded.height != h)
    fail(path, "decoded as " + std::to_string(decoded.width) + "x" + std::to_string(decoded.height) +
                   ", but its header says " + std::to_string(w) + "x" + std::to_string(h) + " (changed while read?)");
  ImageRGBA8 image{w, h, std::move(decoded.pixels)};
  return image;
}

}  // namespace rastray
