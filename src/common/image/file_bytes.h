// What every image format's reader and writer share: reading a whole file safely, the size check done
// before anything is allocated, messages that name the file, and the atomic write of one file.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rastray {

// Largest image accepted from a file header (2^28 pixels), checked before allocating.
inline constexpr uint64_t kMaxImagePixels = uint64_t(1) << 28;

// Throws InputError "<path>: <what>".
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what);
std::string name_of(const std::filesystem::path& path);
// The bytes of a regular file no larger than any accepted image could need.
std::vector<uint8_t> read_bytes(const std::filesystem::path& path);
// Refuses a header's size unless each side and the product are within kMaxImagePixels.
void check_size(const std::filesystem::path& path, int64_t width, int64_t height);
std::string lower_extension(const std::filesystem::path& path);

// A result set of one file (common/util/output_set.h): written in full to a hidden staging folder beside
// `path`, then renamed over it. A missing or unwritable folder is an InputError; a failure while
// writing (a full disk) is a runtime_error; either way `path` is left as it was.
void write_file_atomically(const std::filesystem::path& path, const void* data, size_t size);

}  // namespace rastray
