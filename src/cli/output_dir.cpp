#include "cli/output_dir.h"

#include <unistd.h>
#include <cerrno>
#include <cstring>

#include "common/util/errors.h"

namespace rastray::cli {

namespace {
void check_writable(const std::filesystem::path& dir, const std::string& name) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(name + ": the folder cannot be written (" + std::strerror(errno) + ")");
}

std::filesystem::path folder_of(const std::filesystem::path& p) {
  return p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
}

// The nearest of `folder` and its ancestors that exists; empty when none does.
std::filesystem::path nearest_existing(const std::filesystem::path& folder) {
  std::error_code ec;
  for (std::filesystem::path p = folder; !p.empty(); p = p.parent_path()) {
    if (std::filesystem::exists(std::filesystem::symlink_status(p, ec))) return p;
    if (p == p.parent_path()) break;
  }
  return {};
}
}  // namespace

std::string folder_problem(const std::filesystem::path& folder) {
  std::error_code ec;
  if (std::filesystem::is_directory(folder, ec)) return "";
  std::filesystem::path found = nearest_existing(folder);
  if (found.empty() || std::filesystem::is_directory(found, ec)) return "does not exist";
  const char* what = std::filesystem::is_regular_file(found, ec) ? "a file" : "not a folder (a device, FIFO or socket)";
  if (found == folder) return std::string("is ") + what + (what[0] == 'a' ? ", not a folder" : "");
  return "runs through " + found.string() + ", which is " + what + (what[0] == 'a' ? ", not a folder" : "");
}

void check_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.empty()) throw InputError("--out: expected a folder name");
  if (std::filesystem::is_directory(dir, ec)) return check_writable(dir, dir.string());
  if (std::filesystem::exists(std::filesystem::symlink_status(dir, ec)))
    throw InputError(dir.string() + ": exists and is not a folder");
  std::filesystem::path parent = folder_of(dir);
  if (std::string problem = folder_problem(parent); !problem.empty()) {
    if (problem == "does not exist")
      throw InputError(dir.string() + ": cannot create it, its parent folder " + parent.string() + " does not exist");
    throw InputError(dir.string() + ": cannot create it, its parent " + parent.string() + " " + problem);
  }
  if (::access(parent.c_str(), W_OK | X_OK) != 0)
    throw InputError(dir.string() + ": cannot create it in " + parent.string() + " (" + std::strerror(errno) + ")");
}

void check_output_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file.string() + ": is a folder, expected a file name");
  std::filesystem::path folder = folder_of(file);
  if (std::string problem = folder_problem(folder); !problem.empty())
    throw InputError(file.string() + ": its folder " + folder.string() + " " + problem);
  check_writable(folder, file.string());
}

}  // namespace rastray::cli
