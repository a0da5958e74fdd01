// The intersection lab's pages, in the lecture's order, by the short names `--tab lab:NAME` takes. No GL or
// ImGui here: the CLI checks the names with it in every build.
#pragma once
#include <array>
#include <string_view>

namespace rastray::viewer {

inline constexpr std::array<std::string_view, 16> kLabPages = {
    "interval", "earcut",     "tritri2d", "rayplane", "raytri",  "raysphere", "raybox",  "raytorus",
    "planeplane", "tritri3d", "boxbox",   "spheresphere", "tetra", "polyhedron", "capsule", "bounds"};

inline bool is_lab_page(std::string_view name) {
  for (std::string_view p : kLabPages)
    if (p == name) return true;
  return false;
}

}  // namespace rastray::viewer
