#include "glref/gl_program.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "glref/shader_library.h"

namespace rastray::glref {

namespace {
// The text with `defines` inserted after its first line (the #version line, which must come first).
std::string with_defines(const std::string& text, const std::string& defines) {
  if (defines.empty()) return text;
  size_t end = text.find('\n');
  if (end == std::string::npos) return text + "\n" + defines;
  return text.substr(0, end + 1) + defines + text.substr(end + 1);
}

GLuint compile(const GlApi& gl, GLenum stage, const ShaderText& source, const std::string& defines) {
  std::string text = with_defines(source.text, defines);
  const char* p = text.c_str();
  GLuint shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &p, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(size_t(std::max(length, 1)));
    gl.GetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error("gl: shader " + source.origin + " does not compile: " + std::string(log.data()));
  }
  return shader;
}
}  // namespace

Program::Program(const GlApi& gl, const std::string& vertex_file, const std::string& fragment_file,
                 const std::string& defines)
    : gl_(gl) {
  ShaderText vs = load_shader(vertex_file), fs = load_shader(fragment_file);
  origin_ = vs.origin == "built-in" && fs.origin == "built-in" ? "built-in" : vs.origin + ", " + fs.origin;
  GLuint v = compile(gl, GL_VERTEX_SHADER, vs, defines);
  GLuint f = 0;
  try {
    f = compile(gl, GL_FRAGMENT_SHADER, fs, defines);
  } catch (...) {
    gl.DeleteShader(v);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, v);
  gl.AttachShader(id_, f);
  gl.LinkProgram(id_);
  gl.DeleteShader(v);  // flagged; freed with the program
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(size_t(std::max(length, 1)));
    gl.GetProgramInfoLog(id_, GLsizei(log.size()), nullptr, log.data());
    gl.DeleteProgram(id_);
    throw std::runtime_error("gl: " + vertex_file + " + " + fragment_file + " do not link: " + std::string(log.data()));
  }
}

Program::~Program() { gl_.DeleteProgram(id_); }

}  // namespace rastray::glref
