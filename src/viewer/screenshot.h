// Saving the whole window: glReadPixels of the back buffer (rows bottom-up in GL, flipped to top-down),
// written as a PNG, with a JSON sidecar beside it (FILE.json for FILE.png) that says where the panels are,
// so tests and slides can crop them exactly.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/image/image_io.h"

namespace rastray::viewer {

// The current framebuffer's pixels (call after drawing, before swapping), row 0 at the top.
Image8 read_framebuffer(int width, int height);
// The sidecar's path: the PNG's with the extension .json.
std::filesystem::path sidecar_path(const std::filesystem::path& png);
// Writes the PNG and the sidecar as one result set (common/util/output_set.h): both new, or both as they were.
// `inputs` are the run's input files, which neither may replace.
void write_screenshot(const std::filesystem::path& png, const Image8& image, const nlohmann::json& sidecar,
                      const std::vector<std::string>& inputs);

}  // namespace rastray::viewer
