#include "viewer/gl/frame_textures.h"

namespace rastray::viewer::gl {

namespace {
Texture allocate(GLint internal_format, GLenum format, GLenum type, int width, int height) {
  Texture t = Texture::make();
  glBindTexture(GL_TEXTURE_2D, t.get());
  // Data textures are read with texelFetch; nearest keeps integer textures complete.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, nullptr);
  return t;
}
}  // namespace

void FrameTextures::resize(int width, int height) {
  if (width == width_ && height == height_ && color_) return;
  width_ = width;
  height_ = height;
  color_ = allocate(GL_RGB32F, GL_RGB, GL_FLOAT, width, height);
  depth_ = allocate(GL_R32F, GL_RED, GL_FLOAT, width, height);
  prim_ = allocate(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, width, height);
}

void FrameTextures::upload_rows(const FrameBuffer& frame, int y0, int y1) {
  if (frame.width != width_ || frame.height != height_ || y1 <= y0) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const size_t first = size_t(y0) * width_;
  const int rows = y1 - y0;
  glBindTexture(GL_TEXTURE_2D, color_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, width_, rows, GL_RGB, GL_FLOAT, frame.color.data() + first);
  glBindTexture(GL_TEXTURE_2D, depth_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, width_, rows, GL_RED, GL_FLOAT, frame.depth.data() + first);
  glBindTexture(GL_TEXTURE_2D, prim_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, width_, rows, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.prim.data() + first);
}

}  // namespace rastray::viewer::gl
