#include "support/test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace rastray::test {

std::filesystem::path source_dir() { return RASTRAY_SOURCE_DIR; }
std::filesystem::path asset(const std::string& relative) { return source_dir() / "assets" / relative; }

std::filesystem::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "unnamed";
  for (char& c : name)
    if (c == '/') c = '_';
  auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CommandResult run_cli(const std::string& args) {
  auto dir = std::filesystem::path(RASTRAY_BINARY_DIR) / "test_output" / "cli_capture";
  std::filesystem::create_directories(dir);
  static int counter = 0;
  std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  auto out = dir / ("out_" + tag), err = dir / ("err_" + tag);
  std::string cmd = std::string("\"") + RASTRAY_CLI + "\" " + args + " >\"" + out.string() + "\" 2>\"" + err.string() +
                    "\" </dev/null";
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace rastray::test
