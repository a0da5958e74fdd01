#include "common/image/file_bytes.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "common/util/errors.h"
#include "common/util/output_set.h"

namespace rastray {

std::string name_of(const std::filesystem::path& path) { return path.string(); }

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw InputError(name_of(path) + ": " + what);
}

std::vector<uint8_t> read_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a folder, expected a file");
  // A FIFO or device (/dev/zero, /dev/stdin) would block or never end: only regular files are read,
  // and none larger than the largest image accepted could need.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    fail(path, "is not a regular file (a device, FIFO or socket), expected an image file");
  if (std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > (kMaxImagePixels * 16 + (1u << 20)))
    fail(path, "is " + std::to_string(size) + " bytes, larger than any image accepted");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return bytes;
}

void check_size(const std::filesystem::path& path, int64_t width, int64_t height) {
  // Each side before the product: 2^32 x 2^32 is 2^64, which wraps to 0 in 64 bits. With both sides
  // at most 2^28 the product is at most 2^56 and exact.
  bool sides_fit = width > 0 && height > 0 && uint64_t(width) <= kMaxImagePixels && uint64_t(height) <= kMaxImagePixels;
  if (!sides_fit || uint64_t(width) * uint64_t(height) > kMaxImagePixels)
    fail(path, "absurd image size " + std::to_string(width) + "x" + std::to_string(height) + " (at most 2^28 pixels)");
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void write_file_atomically(const std::filesystem::path& path, const void* data, size_t size) {
  OutputSet set;
  set.add(path, data, size);
  set.commit();
}

}  // namespace rastray
