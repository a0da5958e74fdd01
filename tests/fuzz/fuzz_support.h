// What the fuzz targets share: a private scratch folder (one per fuzzing process) for inputs that the
// code under test reads from files, and splitting one input into several files.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rastray::fuzz {

// A fresh folder under $TMPDIR (else /dev/shm, else /tmp), created on first use, removed at exit.
const std::filesystem::path& scratch_dir();

// Writes bytes to `path`, replacing it.
void write_file(const std::filesystem::path& path, std::string_view bytes);

// Splits `data` at each occurrence of `separator` (at most max_parts parts).
std::vector<std::string_view> split(const uint8_t* data, size_t size, std::string_view separator, size_t max_parts);

// Aborts with a message: a broken invariant is a finding, like a crash.
[[noreturn]] void invariant_failed(const std::string& what);

}  // namespace rastray::fuzz
