#include "glref/gl_images.h"

#include <stdexcept>
#include <vector>

#include "common/image/heatmap.h"
#include "common/util/errors.h"
#include "glref/gl_context.h"
#include "glref/gl_objects.h"
#include "glref/gl_program.h"

namespace rastray::glref {

namespace {

// How texels are stored on the GPU (internal_format) and how the uploaded data is laid out (format, type).
struct TexelFormat {
  GLint internal_format;
  GLenum format, type;
};
constexpr TexelFormat kRgbFloat{GL_RGB32F, GL_RGB, GL_FLOAT};
constexpr TexelFormat kRedFloat{GL_R32F, GL_RED, GL_FLOAT};
constexpr TexelFormat kRedUint{GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT};

// A texture of `frame`-sized texels, rows top first, sampled with texelFetch (nearest, no mipmaps).
GlObject texture(const GlApi& gl, GLenum unit, const TexelFormat& f, int w, int h, const void* data) {
  GlObject t = make_texture(gl);
  gl.ActiveTexture(unit);
  gl.BindTexture(GL_TEXTURE_2D, t.id());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TexImage2D(GL_TEXTURE_2D, 0, f.internal_format, w, h, 0, f.format, f.type, data);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return t;
}

// Draws display.vert's full-viewport triangle with `program` into a w x h RGBA8 target and reads it back.
// u_flip_y puts texel row 0 at window row 0, which glReadPixels returns first: row 0 on top in the result.
Image8 draw_full_screen(const OffscreenContext& context, const Program& program, int w, int h) {
  const GlApi& gl = context.gl();
  GlObject fbo = make_framebuffer(gl), color = make_renderbuffer(gl), vao = make_vertex_array(gl);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  gl.BindRenderbuffer(GL_RENDERBUFFER, color.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("gl: the RGBA8 image framebuffer is incomplete");
  GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, w, h);
  gl.BindVertexArray(vao.id());
  program.use();
  program.set("u_flip_y", true);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<uint8_t> rgba(size_t(w) * h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  context.check("drawing an image");
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  Image8 out(w, h);
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = rgba[i * 4 + c];
  return out;
}

}  // namespace

Image8 display_image(const FrameBuffer& frame) {
  OffscreenContext context;
  const GlApi& gl = context.gl();
  Program program(gl, "display.vert", "display.frag");
  GlObject image = texture(gl, GL_TEXTURE0, kRgbFloat, frame.width, frame.height, frame.color.data());
  program.use();
  program.set("u_image", 0);
  return draw_full_screen(context, program, frame.width, frame.height);
}

Image8 heatmap_image(const FrameBuffer& a, const FrameBuffer& b, double scale) {
  if (a.width != b.width || a.height != b.height) throw InputError("heatmap: framebuffers differ in size");
  if (!(scale > 0)) scale = auto_heatmap_scale(a, b);
  OffscreenContext context;
  const GlApi& gl = context.gl();
  Program program(gl, "display.vert", "heatmap.frag");
  const int w = a.width, h = a.height;
  GlObject depth_a = texture(gl, GL_TEXTURE0, kRedFloat, w, h, a.depth.data());
  GlObject depth_b = texture(gl, GL_TEXTURE1, kRedFloat, w, h, b.depth.data());
  GlObject prim_a = texture(gl, GL_TEXTURE2, kRedUint, w, h, a.prim.data());
  GlObject prim_b = texture(gl, GL_TEXTURE3, kRedUint, w, h, b.prim.data());
  program.use();
  program.set("u_depth_a", 0);
  program.set("u_depth_b", 1);
  program.set("u_prim_a", 2);
  program.set("u_prim_b", 3);
  program.set("u_has_prims", true);
  program.set("u_scale", float(scale));
  return draw_full_screen(context, program, w, h);
}

}  // namespace rastray::glref
