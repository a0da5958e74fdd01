#include "common/image/exr_header_check.h"

#include <cstring>

#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

// A NUL-terminated string at `at`, at most `limit` bytes long; npos when the NUL is missing.
size_t string_end(const uint8_t* bytes, size_t size, size_t at, size_t limit) {
  for (size_t i = at; i < size && i - at <= limit; ++i)
    if (bytes[i] == 0) return i;
  return std::string::npos;
}

}  // namespace

std::string exr_header_problem(const uint8_t* bytes, size_t size) {
  if (size < 8) return "truncated EXR: " + std::to_string(size) + " bytes";
  if (!(bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01))
    return "not an EXR (no EXR magic number)";
  bool multipart_or_deep = (bytes[5] & 0x18) != 0;  // version flags: bit 11 deep, bit 12 multi-part
  if (multipart_or_deep) return "";
  const size_t kMaxName = 255;  // long names (flag bit 10) allow 255, short ones 31
  size_t at = 8;
  while (true) {
    if (at >= size) return "bad EXR header: it ends before the end of its attributes";
    if (bytes[at] == 0) return "";  // the header's terminating NUL
    size_t name_end = string_end(bytes, size, at, kMaxName);
    if (name_end == std::string::npos)
      return "bad EXR header: an attribute name at byte " + std::to_string(at) + " has no end";
    std::string name(reinterpret_cast<const char*>(bytes + at), name_end - at);
    size_t type_end = string_end(bytes, size, name_end + 1, kMaxName);
    if (type_end == std::string::npos)
      return "bad EXR header: the type of attribute " + printable(name) + " has no end";
    size_t length_at = type_end + 1;
    if (size - length_at < 4) return "bad EXR header: attribute " + printable(name) + " is cut short";
    uint32_t length = uint32_t(bytes[length_at]) | uint32_t(bytes[length_at + 1]) << 8 |
                      uint32_t(bytes[length_at + 2]) << 16 | uint32_t(bytes[length_at + 3]) << 24;
    size_t data_at = length_at + 4;
    if (length > size - data_at)
      return "bad EXR header: attribute " + printable(name) + " claims " + std::to_string(length) + " bytes, " +
             std::to_string(size - data_at) + " remain";
    if (name == "tiles" && length != 9)
      return "bad EXR header: the tiles attribute has " + std::to_string(length) + " bytes, expected 9";
    // tinyexr copies these into a buffer of `length` bytes and reads them with strlen.
    if ((name == "name" || name == "type") && length > 0 && std::memchr(bytes + data_at, 0, length) == nullptr)
      return "bad EXR header: the " + name + " attribute is not a NUL-terminated string";
    at = data_at + length;
  }
}

}  // namespace rastray
