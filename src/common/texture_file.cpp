#include "common/texture_file.h"

#include <cmath>
#include <memory>
#include <stb/stb_image.h>

#include "common/errors.h"
#include "common/input_file.h"
#include "common/png_check.h"
#include "common/text_lines.h"

namespace rastray {

namespace {

// sRGB-encoded 8-bit to linear (IEC 61966-2-1).
float srgb_to_linear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

constexpr uint64_t kMaxTextureFileBytes = 512ull << 20;

uint32_t big_endian32(const std::string& b, size_t at) {
  return uint32_t(uint8_t(b[at])) << 24 | uint32_t(uint8_t(b[at + 1])) << 16 | uint32_t(uint8_t(b[at + 2])) << 8 |
         uint32_t(uint8_t(b[at + 3]));
}

std::string size_text(long long w, long long h) { return std::to_string(w) + "x" + std::to_string(h); }

void check_texture_size(const std::filesystem::path& path, long long w, long long h) {
  if (w <= 0 || h <= 0) throw InputError(path.string() + ": the image is " + size_text(w, h) + ", expected at least 1x1");
  if (w > kMaxTextureSide || h > kMaxTextureSide)
    throw InputError(path.string() + ": the image is " + size_text(w, h) + ", larger than the texture limit of " +
                     size_text(kMaxTextureSide, kMaxTextureSide));
}

}  // namespace

Texture load_texture_file(const std::filesystem::path& path) {
  std::string bytes = read_input_file(path, "an image", kMaxTextureFileBytes);
  if (bytes.empty()) throw InputError(path.string() + ": empty file, expected an image");
  // A PNG states its size in the IHDR chunk: report 0x0 and huge sizes exactly, before decoding.
  static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() >= 8 && bytes.compare(0, 8, kPngSignature) == 0) {
    if (bytes.size() >= 24 && bytes.compare(12, 4, "IHDR") == 0)
      check_texture_size(path, big_endian32(bytes, 16), big_endian32(bytes, 20));
    std::string problem = png_structure_problem(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    if (!problem.empty()) throw InputError(path.string() + ": " + problem);
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data, int(bytes.size()), &w, &h, &channels)) {
    const char* why = stbi_failure_reason();
    throw InputError(path.string() + ": not a readable image (" + (why ? printable(why) : "unknown format") + ")");
  }
  check_texture_size(path, w, h);
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(data, int(bytes.size()), &w, &h, &channels, 3),
                                                    stbi_image_free);
  if (!pixels) {
    const char* why = stbi_failure_reason();
    // stb names an unknown PNG chunk by its four raw bytes: printable keeps the message on one line.
    throw InputError(path.string() + ": corrupt image (" + (why ? printable(why) : "unknown") + ")");
  }
  check_texture_size(path, w, h);
  Texture t;
  t.name = path.filename().string();
  t.width = w;
  t.height = h;
  t.texels.resize(size_t(w) * h);
  const stbi_uc* p = pixels.get();
  for (size_t i = 0; i < t.texels.size(); ++i)
    t.texels[i] = glm::vec3(srgb_to_linear(p[3 * i] / 255.0f), srgb_to_linear(p[3 * i + 1] / 255.0f),
                            srgb_to_linear(p[3 * i + 2] / 255.0f));
  return t;
}

std::optional<Texture> load_optional_texture(const std::filesystem::path& path, const std::string& used_by,
                                             std::vector<std::string>& warnings) {
  if (std::optional<std::string> why = missing_or_unreadable(path)) {
    warnings.push_back(used_by + ": texture " + path.string() + ": " + *why + "; the material uses its diffuse colour instead");
    return std::nullopt;
  }
  return load_texture_file(path);
}

}  // namespace rastray
