// Draws one full-viewport triangle (shaders/display.vert) with a fragment shader into an RGBA8 texture:
// how a frame's colour, depth, ids or the diff of two frames become an image ImGui can show.
#pragma once
#include <functional>

#include "common/image/image8.h"
#include "viewer/gl/gl_handles.h"
#include "viewer/gl/shader_program.h"

namespace rastray::viewer::gl {

class ImageTarget {
 public:
  // (Re)allocates when the size changes.
  void resize(int width, int height);
  // Binds the target, runs `set_uniforms` with `program` in use, draws, restores the default framebuffer.
  // display.vert's u_flip_y is set so that ImGui, which puts uv (0,0) at the top-left, shows row 0 on top.
  void draw(const ShaderProgram& program, const std::function<void()>& set_uniforms);
  // Replaces the content with `image` (its size: call resize first), computed on the CPU instead of drawn.
  // Its row 0 becomes texel row 0, which ImGui shows on top, as draw() arranges for the shaders' images.
  void upload(const Image8& image);
  // The content as an image (row 0: texel row 0, what ImGui shows on top).
  Image8 read() const;
  // Magnification/minification filter for showing: nearest at 1:1 and up, linear when shown smaller.
  void set_filter(bool smooth);

  GLuint texture() const { return texture_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_ = 0, height_ = 0;
  bool smooth_ = false;
  Texture texture_;
  Framebuffer fbo_;
  VertexArray empty_vao_;  // the core profile needs one bound, even with no attributes
};

// Binds `texture` to texture unit `unit` and points sampler uniform `name` at it.
void bind_sampler(const ShaderProgram& program, const char* name, int unit, GLuint texture);

}  // namespace rastray::viewer::gl
