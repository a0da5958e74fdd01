// A linked GLSL program from the shaders compiled into the viewer (shaders/*.vert, *.frag), by file name.
#pragma once
#include <string>

#include "viewer/gl/gl_handles.h"

namespace rastray::viewer::gl {

// The text of a built-in shader file ("display.vert"); throws std::runtime_error naming it when absent.
const char* builtin_shader(const std::string& name);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Compiles and links; throws std::runtime_error with the GL info log, naming the files.
  ShaderProgram(const std::string& vertex_file, const std::string& fragment_file);

  void use() const { glUseProgram(program_.get()); }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_.get(), name); }
  void set(const char* name, int v) const { glUniform1i(uniform(name), v); }
  void set(const char* name, float v) const { glUniform1f(uniform(name), v); }
  void set(const char* name, float x, float y) const { glUniform2f(uniform(name), x, y); }
  void set(const char* name, float x, float y, float z) const { glUniform3f(uniform(name), x, y, z); }
  bool valid() const { return bool(program_); }

 private:
  Program program_;
};

}  // namespace rastray::viewer::gl
