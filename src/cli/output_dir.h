// Where outputs go, checked before any rendering so a bad --out costs nothing.
#pragma once
#include <filesystem>

namespace rastray::cli {
// The --out folder: created when its parent exists; refused (InputError) when it cannot be created
// or written, or exists and is not a folder.
void prepare_output_dir(const std::filesystem::path& dir);
// An output file's folder exists and can be written, and the file itself is not a folder.
void check_output_file(const std::filesystem::path& file);
}  // namespace rastray::cli
