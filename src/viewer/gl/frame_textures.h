// A FrameBuffer on the GPU: linear colour (RGB32F), eye depth (R32F, +inf where missed) and primitive ids
// (R32UI, 0xFFFFFFFF where missed). Texel row 0 is image row 0 (the top), as the display shaders expect.
#pragma once
#include "common/image/framebuffer.h"
#include "viewer/gl/gl_handles.h"

namespace rastray::viewer::gl {

class FrameTextures {
 public:
  // (Re)allocates for a w x h frame when the size changes; the content is then undefined until uploaded.
  void resize(int width, int height);
  // Copies rows [y0, y1) of `frame` (same size as the textures) to the GPU.
  void upload_rows(const FrameBuffer& frame, int y0, int y1);
  void upload(const FrameBuffer& frame) {
    resize(frame.width, frame.height);
    upload_rows(frame, 0, frame.height);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint color() const { return color_.get(); }
  GLuint depth() const { return depth_.get(); }
  GLuint prim() const { return prim_.get(); }

 private:
  int width_ = 0, height_ = 0;
  Texture color_, depth_, prim_;
};

}  // namespace rastray::viewer::gl
