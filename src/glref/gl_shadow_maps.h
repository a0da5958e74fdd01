// Cube shadow maps drawn by GL: for each shadowing light six 90-degree faces, each storing the eye depth
// along its axis (as src/raster/shadow_map.cpp stores it) in one layer of an R32F texture array.
#pragma once
#include <array>
#include <vector>

#include "common/scene/camera.h"
#include "common/scene/scene.h"
#include "common/shading/cube_shadow_faces.h"  // shadow_map_size, cube_face_camera: the raster's, shared
#include "common/shading/render_options.h"
#include "glref/gl_objects.h"
#include "glref/gl_program.h"

namespace rastray::glref {

struct ShadowMaps {
  explicit ShadowMaps(const GlApi& gl) : texture(make_texture(gl)) {}
  GlObject texture;  // GL_TEXTURE_2D_ARRAY, R32F; one 1x1 layer when no light casts shadows
  int size = 1;
  int lights = 0;  // how many lights have maps
  std::vector<int> first_layer;  // per scene light: its +x face's layer (then -x, +y, -y, +z, -z), or -1
  std::array<CameraFrame, 6> faces;  // the face frames (their axes; the eye is set per light)
  double seconds = 0;
};

// Draws the maps of every light that casts shadows (none when `needed` is false). `vertex_count` vertices of
// the bound vertex array are drawn; `scene_radius` sets the near plane (1e-5 of it, as the raster does).
ShadowMaps render_shadow_maps(const GlApi& gl, const Scene& scene, const RenderOptions& options, bool needed,
                              int vertex_count, double scene_radius);

}  // namespace rastray::glref
