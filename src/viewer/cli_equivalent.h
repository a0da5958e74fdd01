// The command line that computes what the side-by-side tab shows outside the viewer: `rastray compare` with
// the same scene, renderers, frame size and each side's settings, or, while stepping, `rastray step` for each
// side at its cursor's position. The sidecar gives it, so a test (or a student) can check that the viewer's
// numbers, in any layout, are the command line's.
#pragma once
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/shading/render_options.h"

namespace rastray::viewer {

struct CliState {
  std::string scene;  // the scene's file; empty: the built-in scene
  std::array<std::string, 2> renderers;
  std::array<RenderOptions, 2> options;
  glm::ivec2 frame{0};
  // While stepping: each side's cursor position (outer iterations done, inner ones into the next).
  std::array<std::optional<std::pair<uint64_t, uint64_t>>, 2> cursor;
};

// {"compare": [args...]} (the words after `rastray`), or while stepping {"step": [[left args], [right args]]}
// (null for a side with no cursor). The camera is not in them: the sidecar's "camera" gives it.
nlohmann::json cli_equivalent(const CliState& s);

}  // namespace rastray::viewer
