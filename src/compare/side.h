// What the mismatch classes must know of each side of a comparison beyond its frame: how it decides what a
// pixel shows and in what arithmetic. compare/ sits below the renderers, so the caller describes each side
// (renderers/side_description.h builds it from the registry entry and the side's options) and the classes
// read only this: a raycaster against a raycaster can then never be told apart by "tessellation".
#pragma once
#include <nlohmann/json.hpp>

#include "common/shading/render_options.h"

namespace rastray {

// How a side decides visibility.
enum class SideKind : uint8_t {
  Rasterizer,  // edge functions and a z-buffer; curved surfaces drawn as a tessellation
  RayCaster,  // a ray test per pixel (the raycasters and the naive rasterizer): curved surfaces by their roots
  Gl,  // Mesa: vertices transformed in float, a float depth buffer read back, curved surfaces tessellated
};

struct SideDescription {
  SideKind kind = SideKind::RayCaster;
  RenderOptions options;  // what the side was rendered with (a rasterizer ignores the ray tests' fields)

  bool tessellates() const { return kind != SideKind::RayCaster; }
  bool float_vertices() const { return kind == SideKind::Gl; }
  // Its depth test compares a stored value coarser than the double eye depth (raster's float, reversed float
  // or 24-bit z; gl's float window depth).
  bool depth_format() const {
    return kind == SideKind::Gl || (kind == SideKind::Rasterizer && options.depth_format != DepthFormat::EyeDouble);
  }
  // Its hit or coverage arithmetic runs in float: a float ray test, float edge functions, gl's vertex shader.
  bool float_arithmetic() const {
    if (kind == SideKind::RayCaster) return options.precision == Precision::Float;
    return kind == SideKind::Gl || options.edge_functions == EdgeFunctions::Float;
  }
  // The unit roundoff of the arithmetic that places its hit points (float: 2^-24, double: 2^-53). Float edge
  // functions move only coverage: the rasterizer's depth is interpolated in double.
  double point_roundoff() const;
};

struct SideFacts {
  SideDescription left, right;
};

// {"kind": "rasterizer"|"raycaster"|"gl", "tessellates", "float_arithmetic", "depth_format", "root_finder"}.
nlohmann::json to_json(const SideDescription& side);

}  // namespace rastray
