#include "glref/glref.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "glref/gl_context.h"
#include "glref/gl_depth.h"
#include "glref/gl_objects.h"
#include "glref/gl_program.h"
#include "glref/gl_scene_mesh.h"
#include "glref/gl_shadow_maps.h"
#include "common/shading/drawn_triangles.h"

namespace rastray::glref {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// Half the diagonal of the triangles' bounding box, as the raster's shadow near plane uses it.
double scene_radius(const std::vector<RasterTriangle>& triangles) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const RasterTriangle& t : triangles)
    for (const glm::dvec3& p : t.p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  return triangles.empty() ? 1.0 : std::max(0.5 * glm::length(hi - lo), 1e-12);
}

// The vertex array of the scene mesh: attributes 0..4 as scene.vert declares them.
void upload_mesh(const GlApi& gl, const SceneMesh& mesh, const GlObject& vao, const GlObject& vbo) {
  gl.BindVertexArray(vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo.id());
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(GlVertex)), mesh.vertices.data(), GL_STATIC_DRAW);
  auto attribute = [&](GLuint index, GLint size, size_t offset) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(GlVertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(GlVertex, position));
  attribute(1, 3, offsetof(GlVertex, normal));
  attribute(2, 2, offsetof(GlVertex, uv));
  attribute(3, 3, offsetof(GlVertex, face_normal));
  gl.EnableVertexAttribArray(4);  // the prim id, an integer attribute
  gl.VertexAttribIPointer(4, 1, GL_UNSIGNED_INT, sizeof(GlVertex), reinterpret_cast<const void*>(offsetof(GlVertex, prim)));
}

// Each scene texture as linear RGB32F (no sRGB conversion anywhere), rows top first, wrap-around,
// the filter of the options (GL_LINEAR is the raster's bilinear: texel centres at +0.5; no mipmaps).
std::vector<GlObject> upload_textures(const GlApi& gl, const Scene& scene, TextureFilter filter) {
  std::vector<GlObject> textures;
  GLint mode = filter == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR;
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (const Texture& t : scene.textures) {
    textures.push_back(make_texture(gl));
    gl.BindTexture(GL_TEXTURE_2D, textures.back().id());
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, t.width, t.height, 0, GL_RGB, GL_FLOAT, t.texels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mode);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mode);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  }
  return textures;
}

// The main pass's render targets: linear colour, primitive id, and a 32-bit float depth buffer.
struct MainTargets {
  GlObject fbo, color, prim, depth;
  explicit MainTargets(const GlApi& gl)
      : fbo(make_framebuffer(gl)), color(make_renderbuffer(gl)), prim(make_renderbuffer(gl)), depth(make_renderbuffer(gl)) {}
};

void attach(const GlApi& gl, const GlObject& rb, GLenum format, GLenum attachment, int w, int h) {
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb.id());
  gl.RenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb.id());
}

void set_lights(const Program& p, const Scene& scene, const ShadowMaps& maps, const RenderOptions& options) {
  std::vector<glm::vec3> positions, colors;
  for (const PointLight& l : scene.lights) {
    positions.push_back(l.position);
    colors.push_back(l.color);
  }
  int n = int(scene.lights.size());
  p.set("u_light_count", n);
  if (n > 0) {
    p.set_array("u_light_position", positions.data(), n);
    p.set_array("u_light_color", colors.data(), n);
    p.set_array("u_light_shadow_layer", maps.first_layer.data(), n);
  }
  glm::vec3 right[6], up[6], forward[6];
  for (int f = 0; f < 6; ++f) {
    right[f] = glm::vec3(maps.faces[f].right);
    up[f] = glm::vec3(maps.faces[f].up);
    forward[f] = glm::vec3(maps.faces[f].forward);
  }
  p.set_array("u_face_right", right, 6);
  p.set_array("u_face_up", up, 6);
  p.set_array("u_face_forward", forward, 6);
  p.set("u_shadow_size", maps.size);
  p.set("u_shadow_bias", float(options.shadow_bias));
  p.set("u_shadow_maps", 0);
  p.set("u_texture", 1);
}

}  // namespace

GlFrame render(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  const CameraFrame cam(c);
  const Features features = scene.features();
  GlFrame out;
  auto start = Clock::now();

  OffscreenContext context;
  const GlApi& gl = context.gl();
  GLint max_size = 0, max_viewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  int limit = std::min({max_size, max_viewport[0], max_viewport[1]});
  if (c.width > limit || c.height > limit || shadow_map_size(options, c) > limit)
    throw std::runtime_error("gl: " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                             " (shadow maps " + std::to_string(shadow_map_size(options, c)) + ") exceeds this GL's limit of " +
                             std::to_string(limit) + " per side");
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // d = z_clip / w_clip directly (gl_depth.h)

  // Geometry: the raster's own triangle list, so both draw the same sphere tessellation.
  std::vector<RasterTriangle> triangles = raster_triangles(scene, cam, options);
  SceneMesh mesh = build_scene_mesh(scene, triangles);
  GlObject vao = make_vertex_array(gl), vbo = make_buffer(gl);
  upload_mesh(gl, mesh, vao, vbo);
  std::vector<GlObject> textures = upload_textures(gl, scene, options.texture_filter);
  Program program(gl, "scene.vert", "scene.frag",
                  "#define MAX_LIGHTS " + std::to_string(std::max<size_t>(1, scene.lights.size())) + "\n");
  context.check("uploading the scene");
  double setup_s = since(start);

  ShadowMaps maps = render_shadow_maps(gl, scene, options, features.shadows, int(mesh.vertices.size()),
                                       scene_radius(triangles));
  context.check("drawing the shadow maps");

  // Main pass.
  auto main_start = Clock::now();
  MainTargets targets(gl);
  gl.BindFramebuffer(GL_FRAMEBUFFER, targets.fbo.id());
  attach(gl, targets.color, GL_RGBA32F, GL_COLOR_ATTACHMENT0, c.width, c.height);
  attach(gl, targets.prim, GL_R32UI, GL_COLOR_ATTACHMENT1, c.width, c.height);
  attach(gl, targets.depth, GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT, c.width, c.height);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("gl: the main framebuffer (RGBA32F + R32UI + DEPTH_COMPONENT32F) is incomplete");
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, buffers);
  gl.Viewport(0, 0, c.width, c.height);
  const float background[4] = {scene.background.r, scene.background.g, scene.background.b, 1.0f};
  const GLuint no_prim[4] = {kNoPrim, 0, 0, 0};
  const float far_depth = 1.0f;
  gl.ClearBufferfv(GL_COLOR, 0, background);
  gl.ClearBufferuiv(GL_COLOR, 1, no_prim);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);  // an equal depth keeps the first drawn: the lower prim id, as the raster's tie rule

  program.use();
  program.set("u_view_projection", glm::mat4(projection_matrix(cam) * view_matrix(cam)));
  program.set("u_eye", glm::vec3(cam.eye));
  program.set("u_ambient", scene.ambient);
  program.set("u_vertex_normals", !scene.normals.empty());
  set_lights(program, scene, maps, options);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, maps.texture.id());
  gl.ActiveTexture(GL_TEXTURE1);
  GlObject samples = make_query(gl);
  gl.BeginQuery(GL_SAMPLES_PASSED, samples.id());
  for (const DrawRun& run : mesh.runs) {
    const Material& m = scene.materials[size_t(run.material)];
    program.set("u_diffuse", m.diffuse);
    program.set("u_specular", m.specular);
    program.set("u_shininess", m.shininess);
    program.set("u_has_texture", m.texture >= 0);
    if (m.texture >= 0) gl.BindTexture(GL_TEXTURE_2D, textures[size_t(m.texture)].id());
    program.set("u_is_sphere", run.sphere >= 0);
    if (run.sphere >= 0) program.set("u_sphere_center", scene.spheres[size_t(run.sphere)].center);
    gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
  }
  gl.EndQuery(GL_SAMPLES_PASSED);
  gl.Finish();
  context.check("drawing the scene");
  double main_s = since(main_start);

  // Read back: memory row 0 is window row 0, which the projection made the image's top row.
  auto read_start = Clock::now();
  const size_t pixels = size_t(c.width) * c.height;
  std::vector<float> rgba(pixels * 4), depth(pixels);
  FrameBuffer& frame = out.frame;
  frame = FrameBuffer(c.width, c.height, scene.background);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, c.width, c.height, GL_RGBA, GL_FLOAT, rgba.data());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
  gl.ReadPixels(0, 0, c.width, c.height, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.prim.data());
  gl.ReadPixels(0, 0, c.width, c.height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  context.check("reading the frame back");
  GLint depth_bits = 0, depth_type = 0;
  gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
  gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &depth_type);
  GLuint64 passed = 0;
  gl.GetQueryObjectui64v(samples.id(), GL_QUERY_RESULT, &passed);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

  const double n = cam.near_plane, f = cam.far_plane;
  double z_min = INFINITY, z_max = 0;
  for (size_t i = 0; i < pixels; ++i) {
    if (frame.prim[i] == kNoPrim) continue;
    frame.color[i] = {rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2]};
    double z = eye_depth(depth[i], n, f);  // z = n f / (f - d (f - n))
    frame.depth[i] = float(z);
    z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
  }
  frame.counters.depth_tests_passed = passed;
  frame.counters.triangles_setup = triangles.size();
  double read_s = since(read_start);

  // What this run was: the implementation, the depth it got and what that means here.
  std::vector<std::string>& notes = out.notes;
  notes.push_back("GL_RENDERER " + context.renderer() + "; GL_VERSION " + context.version());
  notes.push_back("depth: " + std::to_string(depth_bits) + "-bit " + (depth_type == GL_FLOAT ? "float" : "fixed-point") +
                  " FBO attachment (GL_DEPTH_COMPONENT32F); the OSMesa context's own buffer, asked for 32 bits, has " +
                  std::to_string(context.default_depth_bits()) + " (GL_DEPTH_BITS) and is not used");
  notes.push_back(format("eye depth from window depth: z = n f / (f - d (f - n)), n = %g, f = %g", n, f));
  if (z_max > 0) {
    double near_step = depth_step(z_min, n, f), far_step = depth_step(z_max, n, f);
    notes.push_back(format("depth quantization (one float step of d): %.3g at the nearest covered depth %.4g (relative %.2g) "
                           "to %.3g at the farthest %.4g (relative %.2g)",
                           near_step, z_min, near_step / z_min, far_step, z_max, far_step / z_max));
  }
  if (maps.lights > 0)
    notes.push_back("shadows: GL cube shadow maps, " + std::to_string(maps.size) + "^2 per face, " +
                    std::to_string(maps.lights) + " light(s); relative bias " + format("%g", options.shadow_bias) +
                    " and a 1.5-texel normal offset, as the raster's");
  else
    notes.push_back("shadows: none (the scene has no shadowing light)");
  if (!scene.spheres.empty())
    notes.push_back("spheres: drawn as the raster's tessellation (" + std::to_string(triangles.size() - scene.triangles.size()) +
                    " triangles), shaded with the analytic normal");
  notes.push_back("shaders: " + program.origin());
  if (options.threads > 0)
    notes.push_back("threads: Mesa runs its own (llvmpipe reads LP_NUM_THREADS from the environment), not --threads");
  notes.push_back(format("time: context, upload and shader compile %.3f s, shadow maps %.3f s, main pass %.3f s, read back %.3f s",
                         setup_s, maps.seconds, main_s, read_s));
  notes.push_back("counters: depth_tests_passed is GL_SAMPLES_PASSED, triangles_setup the triangles drawn; GL reports no others");
  return out;
}

}  // namespace rastray::glref
