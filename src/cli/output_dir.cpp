#include "cli/output_dir.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

#include "common/errors.h"

namespace rastray::cli {

namespace {
void check_writable(const std::filesystem::path& dir, const std::string& name) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(name + ": the folder cannot be written (" + std::strerror(errno) + ")");
}
}  // namespace

void prepare_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.empty()) throw InputError("--out: expected a folder name");
  if (std::filesystem::is_directory(dir, ec)) return check_writable(dir, dir.string());
  if (std::filesystem::exists(dir, ec)) throw InputError(dir.string() + ": exists and is not a folder");
  std::filesystem::path parent = dir.has_parent_path() ? dir.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError(dir.string() + ": cannot create it, its parent folder " + parent.string() + " does not exist");
  if (!std::filesystem::create_directory(dir, ec))
    throw InputError(dir.string() + ": cannot create the folder (" + ec.message() + ")");
}

void check_output_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file.string() + ": is a folder, expected a file name");
  std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder, ec))
    throw InputError(file.string() + ": its folder " + folder.string() + " does not exist");
  check_writable(folder, file.string());
}

}  // namespace rastray::cli
