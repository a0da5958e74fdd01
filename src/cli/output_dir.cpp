#include "cli/output_dir.h"

#include "common/errors.h"

namespace rastray::cli {

void prepare_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (std::filesystem::exists(dir, ec)) throw InputError(dir.string() + ": exists and is not a folder");
  std::filesystem::path parent = dir.has_parent_path() ? dir.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError(dir.string() + ": cannot create it, its parent folder " + parent.string() + " does not exist");
  if (!std::filesystem::create_directory(dir, ec))
    throw InputError(dir.string() + ": cannot create the folder (" + ec.message() + ")");
}

}  // namespace rastray::cli
