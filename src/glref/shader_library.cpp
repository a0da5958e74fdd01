#include "glref/shader_library.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "rastray/build_features.h"
#include "rastray/builtin_shaders.h"

namespace rastray::glref {

namespace {
const std::map<std::string, std::string>& builtins() {
  static const std::map<std::string, std::string> table = [] {
    std::map<std::string, std::string> t;
    for (const auto& s : builtin::kShaders) t[s.name] = s.text;
    return t;
  }();
  return table;
}

ShaderText read_from(const std::filesystem::path& dir, const std::string& name, const std::string& why) {
  std::filesystem::path file = dir / name;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("gl: shader " + name + " not found: no " + file.string() + " (" + why + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  return {name, ss.str(), file.string()};
}
}  // namespace

ShaderSearch default_shader_search() {
  const char* env = std::getenv("RASTRAY_SHADER_DIR");
  return {env ? env : "", (std::filesystem::path(build::kSourceDir) / "shaders").string()};
}

ShaderText load_shader(const std::string& name, const ShaderSearch& search) {
  if (!search.env_dir.empty())
    return read_from(search.env_dir, name,
                     "searched because RASTRAY_SHADER_DIR is set; unset it to use the built-in copies");
  std::error_code ec;
  if (!search.source_dir.empty() && std::filesystem::is_directory(search.source_dir, ec))
    return read_from(search.source_dir, name,
                     "the source tree's shaders folder; set RASTRAY_SHADER_DIR to look elsewhere");
  if (const std::string* text = builtin_shader(name)) return {name, *text, "built-in"};
  throw std::runtime_error("gl: shader " + name + " not found: not built in, no folder " + search.source_dir +
                           ", and RASTRAY_SHADER_DIR is not set");
}

const std::string* builtin_shader(const std::string& name) {
  auto it = builtins().find(name);
  return it == builtins().end() ? nullptr : &it->second;
}

std::vector<std::string> builtin_shader_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : builtins()) names.push_back(name);
  return names;
}

}  // namespace rastray::glref
