// The GLSL in shaders/, found at run time or built in. Lookup order for a shader file `name`:
//   1. $RASTRAY_SHADER_DIR/name, when that variable is set (a missing file there is an error);
//   2. <source dir>/shaders/name, when the source tree's shaders/ folder exists (a missing file is an error);
//   3. the copy compiled into the binary (CMake reads shaders/ into a generated header at configure time),
//      so that an installed rastray runs without the source tree.
#pragma once
#include <string>
#include <vector>

namespace rastray::glref {

struct ShaderText {
  std::string name;  // e.g. "scene.frag"
  std::string text;
  std::string origin;  // the file it was read from, or "built-in"
};

// Where to look, in order; empty means "not set". The defaults are $RASTRAY_SHADER_DIR and
// <source dir>/shaders (build::kSourceDir).
struct ShaderSearch {
  std::string env_dir;
  std::string source_dir;
};
ShaderSearch default_shader_search();

// Throws std::runtime_error naming the folder searched when the shader is missing there.
ShaderText load_shader(const std::string& name, const ShaderSearch& search = default_shader_search());
// The built-in copy, or nullptr when no shader of that name was compiled in.
const std::string* builtin_shader(const std::string& name);
std::vector<std::string> builtin_shader_names();

}  // namespace rastray::glref
