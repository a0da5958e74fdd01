#include "common/image/png_header_check.h"

#include <cstring>

#include "common/util/line_tokenizer.h"

namespace rastray {

std::string png_structure_problem(const uint8_t* bytes, size_t size) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return "not a PNG (no PNG signature)";
  size_t at = 8;
  bool first = true;
  while (true) {
    // Each chunk: 4-byte big-endian length, 4-byte type, the data, a 4-byte CRC.
    if (size - at < 8) return "truncated PNG: it ends at byte " + std::to_string(size) + " before its IEND chunk";
    uint32_t length =
        uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 | uint32_t(bytes[at + 2]) << 8 | bytes[at + 3];
    std::string type = printable(std::string_view(reinterpret_cast<const char*>(bytes + at + 4), 4));
    if (first && type != "IHDR") return "corrupt PNG: the first chunk is " + type + ", expected IHDR";
    first = false;
    size_t remaining = size - at - 8;
    if (length > 0x7fffffffu || size_t(length) + 4 > remaining)
      return "truncated PNG: the " + type + " chunk at byte " + std::to_string(at) + " needs " +
             std::to_string(length) + " + 4 bytes (data and CRC), the file has " + std::to_string(remaining) + " left";
    if (type == "IEND") return "";
    at += 8 + size_t(length) + 4;
  }
}

}  // namespace rastray
