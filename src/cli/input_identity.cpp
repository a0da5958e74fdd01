#include "cli/input_identity.h"

#include <sys/stat.h>

#include "common/util/errors.h"

namespace rastray::cli {

namespace {

// The input that `output` is, or nullptr.
const std::string* input_at(const std::filesystem::path& output, const InputFiles& inputs) {
  for (const std::string& input : inputs)
    if (!input.empty() && same_file(output, input)) return &input;
  return nullptr;
}

[[noreturn]] void refuse(const std::string& what, const std::string& input) {
  throw InputError(what + "is the input " + input + " (it would be overwritten)");
}

}  // namespace

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuse_output_onto_input(const std::string& option, const std::string& output, const InputFiles& inputs) {
  if (output.empty()) return;
  if (const std::string* input = input_at(output, inputs)) refuse(option + " " + output + ": ", *input);
}

void refuse_folder_onto_input(const std::string& option, const std::string& dir,
                              const std::function<bool(const std::string&)>& written, const InputFiles& inputs) {
  std::error_code ec;
  if (dir.empty() || !std::filesystem::is_directory(dir, ec)) return;  // a folder still to be made holds no input
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (!written(entry.path().filename().string())) continue;
    if (const std::string* input = input_at(entry.path(), inputs))
      refuse(option + " " + dir + ": " + entry.path().string() + " ", *input);
  }
}

void refuse_folder_onto_input(const std::string& option, const std::string& dir, const std::vector<std::string>& names,
                              const InputFiles& inputs) {
  if (dir.empty()) return;
  for (const std::string& name : names) {
    std::filesystem::path file = std::filesystem::path(dir) / name;
    if (const std::string* input = input_at(file, inputs))
      refuse(option + " " + dir + ": " + file.string() + " ", *input);
  }
}

}  // namespace rastray::cli
