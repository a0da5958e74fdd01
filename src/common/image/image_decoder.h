// Decoding a user's image (a texture, `rastray diff`'s PNG inputs) with stb_image, in rastray-import rather
// than in rastray (common/util/sandboxed_child.h): the header checks stay in front, in rastray, where their
// messages are better (png_header_check.h, texture_file.h); the decoding, where a damaged file can crash or
// blow up, runs in the child, and its pixels come back through the reply format (reply_format.h).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "common/util/sandboxed_child.h"

namespace rastray {

struct DecodedImage {
  int width = 0, height = 0, channels = 0;  // channels: 3 (RGB) or 4 (RGBA), as asked for
  std::vector<uint8_t> pixels;  // row 0 at the top
  std::string failure;  // non-empty: stb_image refused the bytes, and why ("bad zlib header")
};

// Largest reply: 2^28 pixels of 4 bytes, the largest image any reader accepts (file_bytes.h).
inline constexpr uint64_t kMaxImageReplyBytes = (1ull << 30) + 4096;

// stb_image in this process: only rastray-import calls it.
DecodedImage decode_image_here(const uint8_t* data, size_t size, int channels);

// stb_image on the file at `path` in rastray-import. A child that crashes, runs out of its limits or gives a
// malformed reply is an InputError "<path>: the image decoder (stb_image) failed on it: <why>".
DecodedImage decode_image_in_child(const std::filesystem::path& path, int channels, const ChildLimits& limits = {});

// The reply of rastray-import's image mode, and its checked reading (BadReply when malformed).
void write_image_reply(int fd, const DecodedImage& image);
DecodedImage read_image_reply(std::string_view reply, int channels);

}  // namespace rastray
