// Where outputs go, checked before any rendering so a bad --out costs nothing. Nothing is created here:
// a result set (common/util/output_set.h) makes a missing --out folder when it writes, and removes it again
// if it fails.
#pragma once
#include <filesystem>
#include <string>

namespace rastray::cli {
// The --out folder: an existing folder that can be written, or a new one whose parent is such a folder.
// Otherwise an InputError that says what is in the way.
void check_output_dir(const std::filesystem::path& dir);
// An output file's folder exists and can be written, and the file itself is not a folder.
void check_output_file(const std::filesystem::path& file);
// Why `folder` cannot hold files: "does not exist", "is a file, not a folder", "runs through a/b, which is
// a file, not a folder"; empty when it is a folder.
std::string folder_problem(const std::filesystem::path& folder);
}  // namespace rastray::cli
