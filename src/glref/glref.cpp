#include "glref/glref.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <stdexcept>

#include "common/shading/drawn_triangles.h"
#include "glref/gl_context.h"
#include "glref/gl_depth.h"
#include "glref/gl_objects.h"
#include "glref/gl_program.h"
#include "glref/gl_scene_mesh.h"
#include "glref/gl_shadow_maps.h"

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
    for (const glm::dvec3& p : t.p) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  return triangles.empty() ? 1.0 : std::max(0.5 * glm::length(hi - lo), 1e-12);
}

// The vertex array of the scene mesh: attributes 0..4 as scene.vert declares them.
struct MeshOnGpu {
  GlObject vao, vbo;
  MeshOnGpu(const GlApi& gl, const SceneMesh& mesh);
};

MeshOnGpu::MeshOnGpu(const GlApi& gl, const SceneMesh& mesh) : vao(make_vertex_array(gl)), vbo(make_buffer(gl)) {
  gl.BindVertexArray(vao.id());
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo.id());
  gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(GlVertex)), mesh.vertices.data(),
                GL_STATIC_DRAW);
  auto attribute = [&](GLuint index, GLint size, size_t offset) {
    gl.EnableVertexAttribArray(index);
    gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, sizeof(GlVertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(GlVertex, position));
  attribute(1, 3, offsetof(GlVertex, normal));
  attribute(2, 2, offsetof(GlVertex, uv));
  attribute(3, 3, offsetof(GlVertex, face_normal));
  gl.EnableVertexAttribArray(4);  // the prim id, an integer attribute
  gl.VertexAttribIPointer(4, 1, GL_UNSIGNED_INT, sizeof(GlVertex),
                          reinterpret_cast<const void*>(offsetof(GlVertex, prim)));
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

// The frame (and shadow map) sizes against this GL's largest renderbuffer and viewport.
void check_size_limits(const GlApi& gl, const Camera& c, const RenderOptions& options) {
  GLint max_size = 0, max_viewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  int limit = std::min({max_size, max_viewport[0], max_viewport[1]});
  if (c.width > limit || c.height > limit || shadow_map_size(options, c) > limit)
    throw std::runtime_error("gl: " + std::to_string(c.width) + "x" + std::to_string(c.height) + " (shadow maps " +
                             std::to_string(shadow_map_size(options, c)) + ") exceeds this GL's limit of " +
                             std::to_string(limit) + " per side");
}

// The scene on the GPU: the raster's own triangle list (so both draw the same sphere tessellation), its mesh
// in a vertex array, the textures, and the scene's shader program; uploaded in that order.
struct SceneOnGpu {
  std::vector<RasterTriangle> triangles;
  SceneMesh mesh;
  MeshOnGpu buffers;
  std::vector<GlObject> textures;
  Program program;
  SceneOnGpu(const GlApi& gl, const Scene& scene, const CameraFrame& cam, const RenderOptions& options)
      : triangles(raster_triangles(scene, cam, options)),
        mesh(build_scene_mesh(scene, triangles)),
        buffers(gl, mesh),
        textures(upload_textures(gl, scene, options.texture_filter)),
        program(gl, "scene.vert", "scene.frag",
                "#define MAX_LIGHTS " + std::to_string(std::max<size_t>(1, scene.lights.size())) + "\n") {}
};

// The main pass's render targets: linear colour, primitive id, and a 32-bit float depth buffer.
struct MainTargets {
  GlObject fbo, color, prim, depth;
  explicit MainTargets(const GlApi& gl)
      : fbo(make_framebuffer(gl)),
        color(make_renderbuffer(gl)),
        prim(make_renderbuffer(gl)),
        depth(make_renderbuffer(gl)) {}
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
  p.set("u_shadow_normal_offset", float(options.shadow_normal_offset));
  p.set("u_shadow_maps", 0);
  p.set("u_texture", 1);
}

// The main pass's targets bound and attached, cleared to the background, no primitive and the far depth;
// the depth test on.
void prepare_main_targets(const GlApi& gl, const MainTargets& targets, const Scene& scene) {
  const Camera& c = scene.camera;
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
}

// The program in use with the camera, the ambient, the lights and the shadow maps (texture unit 0); unit 1
// left active for the materials' textures.
void bind_inputs(const GlApi& gl, const Program& program, const Scene& scene, const CameraFrame& cam,
                 const ShadowMaps& maps, const RenderOptions& options) {
  program.use();
  program.set("u_view_projection", glm::mat4(projection_matrix(cam) * view_matrix(cam)));
  program.set("u_eye", glm::vec3(cam.eye));
  program.set("u_ambient", scene.ambient);
  program.set("u_vertex_normals", !scene.normals.empty());
  set_lights(program, scene, maps, options);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D_ARRAY, maps.texture.id());
  gl.ActiveTexture(GL_TEXTURE1);
}

// The scene draw: every run of triangles with its material, counted by a GL_SAMPLES_PASSED query (returned,
// read back later); finished before it returns.
GlObject draw_scene(const GlApi& gl, const SceneOnGpu& gpu, const Scene& scene) {
  const Program& program = gpu.program;
  GlObject samples = make_query(gl);
  gl.BeginQuery(GL_SAMPLES_PASSED, samples.id());
  for (const DrawRun& run : gpu.mesh.runs) {
    const Material& m = scene.materials[size_t(run.material)];
    program.set("u_diffuse", m.diffuse);
    program.set("u_specular", m.specular);
    program.set("u_shininess", m.shininess);
    program.set("u_has_texture", m.texture >= 0);
    if (m.texture >= 0) gl.BindTexture(GL_TEXTURE_2D, gpu.textures[size_t(m.texture)].id());
    program.set("u_is_sphere", run.sphere >= 0);
    if (run.sphere >= 0) program.set("u_sphere_center", scene.spheres[size_t(run.sphere)].center);
    gl.DrawArrays(GL_TRIANGLES, run.first_triangle * 3, run.triangle_count * 3);
  }
  gl.EndQuery(GL_SAMPLES_PASSED);
  gl.Finish();
  return samples;
}

// What the read-back found besides the frame: the depth attachment's format and the covered depth range.
struct DepthRead {
  GLint bits = 0, type = 0;
  double z_min = INFINITY, z_max = 0;
};

// Read back into `frame` (made at the camera's size): memory row 0 is window row 0, which the projection made
// the image's top row. Colour and eye depth where a primitive was drawn; depth_tests_passed from `samples`.
DepthRead read_back(const OffscreenContext& context, const CameraFrame& cam, const GlObject& samples,
                    FrameBuffer& frame) {
  const GlApi& gl = context.gl();
  const int w = frame.width, h = frame.height;
  const size_t pixels = size_t(w) * h;
  std::vector<float> rgba(pixels * 4), depth(pixels);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT1);
  gl.ReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.prim.data());
  gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  context.check("reading the frame back");
  DepthRead d;
  gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                                         &d.bits);
  gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE,
                                         &d.type);
  GLuint64 passed = 0;
  gl.GetQueryObjectui64v(samples.id(), GL_QUERY_RESULT, &passed);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

  const double n = cam.near_plane, f = cam.far_plane;
  for (size_t i = 0; i < pixels; ++i) {
    if (frame.prim[i] == kNoPrim) continue;
    frame.color[i] = {rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2]};
    double z = eye_depth(depth[i], n, f);  // z = n f / (f - d (f - n))
    frame.depth[i] = float(z);
    d.z_min = std::min(d.z_min, z);
    d.z_max = std::max(d.z_max, z);
  }
  frame.counters.depth_tests_passed = passed;
  return d;
}

// What this run was, first the implementation and the depth it got and what that means here.
std::vector<std::string> depth_notes(const OffscreenContext& context, const CameraFrame& cam, const DepthRead& d) {
  std::vector<std::string> notes;
  const double n = cam.near_plane, f = cam.far_plane;
  notes.push_back("GL_RENDERER " + context.renderer() + "; GL_VERSION " + context.version());
  notes.push_back("depth: " + std::to_string(d.bits) + "-bit " + (d.type == GL_FLOAT ? "float" : "fixed-point") +
                  " FBO attachment (GL_DEPTH_COMPONENT32F); the OSMesa context's own buffer, asked for 32 bits, has " +
                  std::to_string(context.default_depth_bits()) + " (GL_DEPTH_BITS) and is not used");
  notes.push_back(format("eye depth from window depth: z = n f / (f - d (f - n)), n = %g, f = %g", n, f));
  if (d.z_max > 0) {
    double near_step = depth_step(d.z_min, n, f), far_step = depth_step(d.z_max, n, f);
    notes.push_back(
        format("depth quantization (one float step of d): %.3g at the nearest covered depth %.4g (relative %.2g) "
               "to %.3g at the farthest %.4g (relative %.2g)",
               near_step, d.z_min, near_step / d.z_min, far_step, d.z_max, far_step / d.z_max));
  }
  return notes;
}

// Then what was drawn and how: shadows, spheres, shaders, threads.
void add_scene_notes(const Scene& scene, const RenderOptions& options, const SceneOnGpu& gpu, const ShadowMaps& maps,
                     std::vector<std::string>& notes) {
  if (maps.lights > 0)
    notes.push_back("shadows: GL cube shadow maps, " + std::to_string(maps.size) + "^2 per face, " +
                    std::to_string(maps.lights) + " light(s); relative bias " + format("%g", options.shadow_bias) +
                    " and a " + format("%g", options.shadow_normal_offset) + "-texel normal offset, as the raster's");
  else
    notes.push_back("shadows: none (the scene has no shadowing light)");
  if (!scene.spheres.empty() || !scene.analytic.empty())
    notes.push_back("spheres, tori, cylinders, capsules: drawn as the raster's tessellation (" +
                    std::to_string(gpu.triangles.size() - scene.triangles.size()) +
                    " triangles), shaded with the analytic normal (a shape's at its vertices, interpolated)");
  notes.push_back("shaders: " + gpu.program.origin());
  if (options.threads > 0)
    notes.push_back("threads: Mesa runs its own (llvmpipe reads LP_NUM_THREADS from the environment), not --threads");
}

}  // namespace

GlFrame render(const Scene& scene, const RenderOptions& options) {
  const Camera& c = scene.camera;
  const CameraFrame cam(c);
  auto start = Clock::now();

  // Context and program set-up: the context, the size check, the scene uploaded, its program compiled.
  OffscreenContext context;
  const GlApi& gl = context.gl();
  check_size_limits(gl, c, options);
  gl.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // d = z_clip / w_clip directly (gl_depth.h)
  const SceneOnGpu gpu(gl, scene, cam, options);
  context.check("uploading the scene");
  const double setup_s = since(start);

  const ShadowMaps maps = render_shadow_maps(gl, scene, options, scene.features().shadows,
                                             int(gpu.mesh.vertices.size()), scene_radius(gpu.triangles));
  context.check("drawing the shadow maps");

  auto main_start = Clock::now();
  MainTargets targets(gl);
  prepare_main_targets(gl, targets, scene);
  bind_inputs(gl, gpu.program, scene, cam, maps, options);
  const GlObject samples = draw_scene(gl, gpu, scene);
  context.check("drawing the scene");
  const double main_s = since(main_start);

  auto read_start = Clock::now();
  GlFrame out;
  out.frame = FrameBuffer(c.width, c.height, scene.background);
  out.frame.shadows_recorded = false;  // the fragment shader's shadow tests are not read back
  const DepthRead depth = read_back(context, cam, samples, out.frame);
  out.frame.counters.triangles_setup = gpu.triangles.size();
  const double read_s = since(read_start);

  out.notes = depth_notes(context, cam, depth);
  add_scene_notes(scene, options, gpu, maps, out.notes);
  out.notes.push_back(
      format("time: context, upload and shader compile %.3f s, shadow maps %.3f s, main pass %.3f s, read back %.3f s",
             setup_s, maps.seconds, main_s, read_s));
  out.notes.push_back(
      "counters: depth_tests_passed is GL_SAMPLES_PASSED, triangles_setup the triangles drawn; GL reports no others");
  return out;
}

}  // namespace rastray::glref
