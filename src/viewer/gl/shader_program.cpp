#include "viewer/gl/shader_program.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "rastray/viewer_shaders.h"

namespace rastray::viewer::gl {

const char* builtin_shader(const std::string& name) {
  for (const auto& s : builtin::kShaders)
    if (name == s.name) return s.text;
  throw std::runtime_error("viewer: shader " + name + " was not compiled in (is it in shaders/? re-run cmake)");
}

namespace {
std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(size_t(std::max(length, 1)));
  if (is_program)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  return std::string(log.data());
}

GLuint compile(GLenum stage, const std::string& file) {
  const char* text = builtin_shader(file);
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = info_log(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error("viewer: shaders/" + file + " does not compile: " + log);
  }
  return shader;
}
}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex_file, const std::string& fragment_file)
    : program_(Program::make()) {
  GLuint vs = compile(GL_VERTEX_SHADER, vertex_file);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_file);
  glAttachShader(program_.get(), vs);
  glAttachShader(program_.get(), fs);
  glLinkProgram(program_.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
  if (!ok)
    throw std::runtime_error("viewer: shaders/" + vertex_file + " + " + fragment_file +
                             " do not link: " + info_log(program_.get(), true));
}

}  // namespace rastray::viewer::gl
