// Owning handles for GL object names (textures, buffers, framebuffers, ...): deleted when they go out of
// scope, which must be while their context is still current.
#pragma once
#include <utility>

#include "glref/gl_api.h"

namespace rastray::glref {

class GlObject {
 public:
  using GenFn = void(APIENTRYP)(GLsizei, GLuint*);
  using DeleteFn = void(APIENTRYP)(GLsizei, const GLuint*);

  GlObject(GenFn gen, DeleteFn del) : delete_(del) { gen(1, &id_); }
  ~GlObject() {
    if (id_) delete_(1, &id_);
  }
  GlObject(GlObject&& o) noexcept : id_(std::exchange(o.id_, 0)), delete_(o.delete_) {}
  GlObject& operator=(GlObject&&) = delete;
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
  DeleteFn delete_;
};

inline GlObject make_texture(const GlApi& gl) { return {gl.GenTextures, gl.DeleteTextures}; }
inline GlObject make_buffer(const GlApi& gl) { return {gl.GenBuffers, gl.DeleteBuffers}; }
inline GlObject make_framebuffer(const GlApi& gl) { return {gl.GenFramebuffers, gl.DeleteFramebuffers}; }
inline GlObject make_renderbuffer(const GlApi& gl) { return {gl.GenRenderbuffers, gl.DeleteRenderbuffers}; }
inline GlObject make_vertex_array(const GlApi& gl) { return {gl.GenVertexArrays, gl.DeleteVertexArrays}; }
inline GlObject make_query(const GlApi& gl) { return {gl.GenQueries, gl.DeleteQueries}; }

}  // namespace rastray::glref
