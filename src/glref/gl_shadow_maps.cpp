#include "glref/gl_shadow_maps.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "common/shading/cube_shadow_faces.h"
#include "common/shading/drawn_triangles.h"
#include "glref/gl_depth.h"

namespace rastray::glref {

namespace {
std::string hex(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x", v);
  return buf;
}
}  // namespace

ShadowMaps render_shadow_maps(const GlApi& gl, const Scene& scene, const RenderOptions& options, bool needed,
                              int vertex_count, double scene_radius) {
  auto start = std::chrono::steady_clock::now();
  ShadowMaps maps(gl);
  maps.first_layer.assign(scene.lights.size(), -1);
  for (size_t l = 0; needed && l < scene.lights.size(); ++l)
    if (scene.lights[l].casts_shadows) maps.first_layer[l] = 6 * maps.lights++;
  maps.size = maps.lights > 0 ? shadow_map_size(options, scene.camera) : 1;
  double near_plane = 1e-5 * scene_radius;
  for (int f = 0; f < 6; ++f) maps.faces[f] = cube_face_camera(glm::dvec3(0), f, maps.size, near_plane);
  // Mesa's: six float layers a light and one float depth buffer (counted like one face rendered at a time).
  const uint64_t face = uint64_t(maps.size) * uint64_t(maps.size);
  check_shadow_map_memory(options, maps.size, size_t(maps.lights), 6 * face * uint64_t(maps.lights), face,
                          scene_and_frame_bytes(scene));

  gl.BindTexture(GL_TEXTURE_2D_ARRAY, maps.texture.id());
  gl.TexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, maps.size, maps.size, std::max(1, 6 * maps.lights), 0, GL_RED,
                GL_FLOAT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
  if (maps.lights == 0) return maps;

  Program program(gl, "shadow.vert", "shadow.frag");
  GlObject fbo = make_framebuffer(gl), depth = make_renderbuffer(gl);
  gl.BindRenderbuffer(GL_RENDERBUFFER, depth.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, maps.size, maps.size);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo.id());
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.id());
  GLenum draw_buffer = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &draw_buffer);
  gl.Viewport(0, 0, maps.size, maps.size);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_GREATER);  // reversed z: larger d is nearer; equal d keeps the first drawn (lower prim id)
  program.use();
  const float empty[4] = {std::numeric_limits<float>::max(), 0, 0, 0};  // nothing there: never shadows
  const float far_depth = 0.0f;
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    if (maps.first_layer[l] < 0) continue;
    glm::dvec3 light(scene.lights[l].position);
    for (int f = 0; f < 6; ++f) {
      CameraFrame face = cube_face_camera(light, f, maps.size, near_plane);
      gl.FramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, maps.texture.id(), 0, maps.first_layer[l] + f);
      if (GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error(
            "gl: the shadow-map framebuffer (R32F layer + DEPTH_COMPONENT32F) is incomplete: status 0x" + hex(status));
      gl.ClearBufferfv(GL_COLOR, 0, empty);
      gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
      program.set("u_view_projection", glm::mat4(reversed_projection(face) * view_matrix(face)));
      program.set("u_light", glm::vec3(light));
      program.set("u_forward", glm::vec3(face.forward));
      gl.DrawArrays(GL_TRIANGLES, 0, vertex_count);
    }
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Finish();
  maps.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return maps;
}

}  // namespace rastray::glref
