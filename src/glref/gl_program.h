// A linked GLSL program from two shader files (shader_library.h finds them), with its uniforms by name.
#pragma once
#include <glm/glm.hpp>
#include <string>

#include "glref/gl_api.h"

namespace rastray::glref {

class Program {
 public:
  // Compiles and links; `defines` (e.g. "#define MAX_LIGHTS 4\n") go right after each #version line.
  // Throws std::runtime_error naming the file and quoting the compiler's log.
  Program(const GlApi& gl, const std::string& vertex_file, const std::string& fragment_file,
          const std::string& defines = "");
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  void use() const { gl_.UseProgram(id_); }
  // Where the files came from ("built-in" or a path), for the run's notes.
  const std::string& origin() const { return origin_; }

  // Uniform setters; a name the linker optimized away is ignored (location -1), as GL does.
  void set(const char* name, int v) const { gl_.Uniform1i(location(name), v); }
  void set(const char* name, unsigned v) const { gl_.Uniform1ui(location(name), v); }
  void set(const char* name, bool v) const { gl_.Uniform1i(location(name), v ? 1 : 0); }
  void set(const char* name, float v) const { gl_.Uniform1f(location(name), v); }
  void set(const char* name, const glm::vec3& v) const { gl_.Uniform3fv(location(name), 1, &v.x); }
  void set(const char* name, const glm::mat4& m) const { gl_.UniformMatrix4fv(location(name), 1, GL_FALSE, &m[0][0]); }
  void set_array(const char* name, const glm::vec3* v, int count) const {
    gl_.Uniform3fv(location(name), count, &v->x);
  }
  void set_array(const char* name, const int* v, int count) const { gl_.Uniform1iv(location(name), count, v); }

 private:
  GLint location(const char* name) const { return gl_.GetUniformLocation(id_, name); }
  const GlApi& gl_;
  GLuint id_ = 0;
  std::string origin_;
};

}  // namespace rastray::glref
