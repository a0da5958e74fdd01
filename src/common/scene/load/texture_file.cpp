#include "common/scene/load/texture_file.h"

#include <stb/stb_image.h>
#include <algorithm>
#include <cmath>

#include "common/image/image_decoder.h"
#include "common/image/png_header_check.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/line_tokenizer.h"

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
  if (w <= 0 || h <= 0)
    throw InputError(path.string() + ": the image is " + size_text(w, h) + ", expected at least 1x1");
  if (w > kMaxTextureSide || h > kMaxTextureSide)
    throw InputError(path.string() + ": the image is " + size_text(w, h) + ", larger than the texture limit of " +
                     size_text(kMaxTextureSide, kMaxTextureSide));
}

// The name of an image format from its first bytes, for messages ("a GIF image").
std::string format_name(const std::string& b) {
  auto starts = [&](std::string_view magic) { return b.compare(0, magic.size(), magic) == 0; };
  if (starts("\x89PNG")) return "a PNG image";
  if (starts("\xFF\xD8\xFF")) return "a JPEG image";
  if (starts("GIF87a") || starts("GIF89a")) return "a GIF image";
  if (starts("BM")) return "a BMP image";
  if (starts("8BPS")) return "a PSD image";
  if (starts("#?RADIANCE") || starts("#?RGBE")) return "an HDR image";
  if (starts("RIFF") && b.compare(8, 4, "WEBP") == 0) return "a WebP image";
  if (starts("II*") || starts("MM\0*")) return "a TIFF image";
  return "a file of unknown format";
}

// The file's bytes and the size its header states, after every check that needs no decoding.
struct CheckedImage {
  std::string bytes;
  ImageSize size;
};

// `path` names the image in messages (a file, or "model.glb: texture 0" for one inside a mesh file).
CheckedImage check_image(std::string file_bytes, const std::filesystem::path& path) {
  CheckedImage image{std::move(file_bytes), {}};
  const std::string& bytes = image.bytes;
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
  int channels = 0;
  if (!stbi_info_from_memory(data, int(bytes.size()), &image.size.width, &image.size.height, &channels)) {
    const char* why = stbi_failure_reason();
    throw InputError(path.string() + ": " + format_name(bytes) + " that cannot be read (" +
                     (why && *why ? printable(why) : "unknown format") + "), expected a PNG or JPEG texture");
  }
  check_texture_size(path, image.size.width, image.size.height);
  return image;
}

CheckedImage read_checked_image(const std::filesystem::path& path) {
  return check_image(read_input_file(path, "an image", kMaxTextureFileBytes), path);
}

// The decoder's answer for a checked image as 8-bit sRGB, wherever it ran.
Image8 srgb_pixels(DecodedImage decoded, const CheckedImage& image, const std::filesystem::path& path) {
  if (!decoded.failure.empty())
    // stb names an unknown PNG chunk by its four raw bytes: printable keeps the message on one line.
    throw InputError(path.string() + ": " + format_name(image.bytes) + " that cannot be decoded (" +
                     printable(decoded.failure) + "), expected a PNG or JPEG texture");
  check_texture_size(path, decoded.width, decoded.height);
  if (decoded.width != image.size.width || decoded.height != image.size.height)
    throw InputError(path.string() + ": decoded as " + size_text(decoded.width, decoded.height) +
                     ", but its header says " + size_text(image.size.width, image.size.height));
  Image8 out;
  out.width = decoded.width;
  out.height = decoded.height;
  out.rgb = std::move(decoded.pixels);
  return out;
}

Image8 decode_here(const CheckedImage& image, const std::filesystem::path& path) {
  const auto* data = reinterpret_cast<const uint8_t*>(image.bytes.data());
  return srgb_pixels(decode_image_here(data, image.bytes.size(), 3), image, path);
}

// An image in memory gets the file limit too, checked before the copy check_image keeps.
void check_image_bytes(const std::string& bytes, const std::string& name) {
  if (bytes.size() > kMaxTextureFileBytes)
    throw InputError(name + ": " + byte_size_text(bytes.size()) + " of image data, more than the limit of " +
                     byte_size_text(kMaxTextureFileBytes));
}

}  // namespace

ImageSize texture_file_size(const std::filesystem::path& path) { return read_checked_image(path).size; }

Texture load_texture_file(const std::filesystem::path& path) {
  CheckedImage image = read_checked_image(path);
  return linear_texture(path.filename().string(), srgb_pixels(decode_image_in_child(path, 3), image, path));
}

Image8 load_texture_file_here(const std::filesystem::path& path) { return decode_here(read_checked_image(path), path); }

ImageSize texture_bytes_size(const std::string& bytes, const std::string& name) {
  check_image_bytes(bytes, name);
  return check_image(bytes, name).size;
}

Image8 decode_texture_bytes_here(const std::string& bytes, const std::string& name) {
  check_image_bytes(bytes, name);
  return decode_here(check_image(bytes, name), name);
}

Texture linear_texture(const std::string& name, const Image8& srgb) {
  Texture t;
  t.name = name;
  t.width = srgb.width;
  t.height = srgb.height;
  t.texels.resize(size_t(srgb.width) * size_t(srgb.height));
  const uint8_t* p = srgb.rgb.data();
  for (size_t i = 0; i < t.texels.size(); ++i)
    t.texels[i] = glm::vec3(srgb_to_linear(p[3 * i] / 255.0f), srgb_to_linear(p[3 * i + 1] / 255.0f),
                            srgb_to_linear(p[3 * i + 2] / 255.0f));
  return t;
}

uint64_t texture_bytes(const std::vector<Texture>& textures) {
  uint64_t total = 0;
  for (const Texture& t : textures) total += uint64_t(t.width) * uint64_t(t.height) * kTextureBytesPerTexel;
  return total;
}

uint64_t charge_texture(uint64_t used, long long width, long long height, const std::string& what) {
  uint64_t bytes = uint64_t(width) * uint64_t(height) * kTextureBytesPerTexel;  // sides <= 8192: no overflow
  if (used + bytes > kMaxTextureBytes)
    throw InputError(what + ": a " + size_text(width, height) + " texture needs " + byte_size_text(bytes) +
                     ", and with the " + byte_size_text(used) +
                     " of the scene's other textures that passes the texture memory limit of " +
                     byte_size_text(kMaxTextureBytes));
  return used + bytes;
}

void TextureBudget::charge(long long width, long long height, uint64_t file_bytes, const std::string& what) {
  const uint64_t texels = uint64_t(width) * uint64_t(height);  // sides <= kMaxTextureSide: no overflow
  texels_ += texels * kTextureBytesPerTexel;
  decode_ = std::max(decode_, bytes_plus(texels * kTextureDecodeBytesPerTexel, file_bytes));
  budget_.check(texels_ + decode_, what + ": a " + size_text(width, height) + " texture",
                "to decode and keep with the scene's other new textures", held_);
}

uint64_t file_bytes_of(const std::filesystem::path& path) {
  std::error_code error;
  const uintmax_t bytes = std::filesystem::file_size(path, error);
  return error ? 0 : uint64_t(bytes);
}

std::optional<std::string> missing_texture_warning(const std::filesystem::path& path, const std::string& used_by) {
  std::optional<std::string> why = missing_or_unreadable(path);
  if (!why) return std::nullopt;
  return used_by + ": texture " + path.string() + ": " + *why + "; the material uses its diffuse colour instead";
}

}  // namespace rastray
