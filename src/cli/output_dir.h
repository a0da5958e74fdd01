// The --out folder: created when its parent exists; otherwise a clear InputError.
#pragma once
#include <filesystem>

namespace rastray::cli {
void prepare_output_dir(const std::filesystem::path& dir);
}
