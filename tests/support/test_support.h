// Helpers shared by the tests: paths, running the CLI, temporary folders.
#pragma once
#include <filesystem>
#include <string>

namespace rastray::test {

std::filesystem::path source_dir();
std::filesystem::path asset(const std::string& relative);  // under assets/
// A fresh empty folder under the build tree, named after the running test.
std::filesystem::path temp_dir();

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};
// Runs the rastray CLI with the given arguments (a shell-quoted string).
CommandResult run_cli(const std::string& args);

}  // namespace rastray::test
