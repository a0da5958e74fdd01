#include "glref/gl_context.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace rastray::glref {

OffscreenContext::OffscreenContext() : osmesa_(open_osmesa()), buffer_(4, 0) {
  // 32 depth bits asked for the context's own buffer; the renderer's depth is an FBO attachment anyway.
  context_ = osmesa_.CreateContextExt(OSMESA_RGBA, 32, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("gl: OSMesaCreateContextExt failed (is Mesa's libOSMesa working?)");
  if (!osmesa_.MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    osmesa_.DestroyContext(context_);
    throw std::runtime_error("gl: OSMesaMakeCurrent failed");
  }
  try {
    gl_ = load_gl_api(osmesa_.GetProcAddress);
    int major = 0, minor = 0;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) throw std::runtime_error("gl: OpenGL 3.3 needed, got " + version());
    if (major * 10 + minor < 45 && !has_extension("GL_ARB_clip_control"))
      throw std::runtime_error("gl: glClipControl needed (OpenGL 4.5 or GL_ARB_clip_control), got " + version());
  } catch (...) {
    osmesa_.MakeCurrent(nullptr, nullptr, 0, 0, 0);
    osmesa_.DestroyContext(context_);
    throw;
  }
}

OffscreenContext::~OffscreenContext() {
  osmesa_.MakeCurrent(nullptr, nullptr, 0, 0, 0);
  osmesa_.DestroyContext(context_);
}

bool OffscreenContext::has_extension(const char* name) const {
  GLint count = 0;
  gl_.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const GLubyte* e = gl_.GetStringi(GL_EXTENSIONS, GLuint(i));
    if (e && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
  }
  return false;
}

std::string OffscreenContext::renderer() const {
  const GLubyte* s = gl_.GetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "?";
}

std::string OffscreenContext::version() const {
  const GLubyte* s = gl_.GetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "?";
}

int OffscreenContext::default_depth_bits() const {
  GLint bits = 0, bound = 0;
  gl_.GetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.GetIntegerv(GL_DEPTH_BITS, &bits);  // a compatibility-profile query, about the default framebuffer
  gl_.BindFramebuffer(GL_FRAMEBUFFER, GLuint(bound));
  return bits;
}

void OffscreenContext::check(const char* what) const {
  GLenum e = gl_.GetError();
  if (e == GL_NO_ERROR) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "gl: %s failed (GL error 0x%04x)", what, unsigned(e));
  throw std::runtime_error(buf);
}

}  // namespace rastray::glref
