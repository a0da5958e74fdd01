// An OSMesa context for offscreen rendering: no window, no GPU (Mesa's llvmpipe). Rendering goes to
// framebuffer objects; the context's own 1x1 buffer only makes it current.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "glref/gl_api.h"
#include "glref/osmesa_library.h"

namespace rastray::glref {

class OffscreenContext {
 public:
  // Creates the context (RGBA, a 32-bit depth request, no stencil or accumulation) and makes it current on
  // the calling thread; throws std::runtime_error when OSMesa cannot, or the GL lacks 3.3 or glClipControl.
  OffscreenContext();
  // Releases the context from this thread and destroys it.
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  const GlApi& gl() const { return gl_; }
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version() const;  // GL_VERSION
  int default_depth_bits() const;  // GL_DEPTH_BITS of the context's own (default) framebuffer
  bool has_extension(const char* name) const;
  // Throws std::runtime_error naming `what` when GL has recorded an error.
  void check(const char* what) const;

 private:
  OsMesaLibrary osmesa_;  // opened, not linked (osmesa_library.h)
  OSMesaContext context_ = nullptr;
  std::vector<uint8_t> buffer_;  // the 1x1 RGBA colour buffer OSMesaMakeCurrent requires
  GlApi gl_{};
};

}  // namespace rastray::glref
