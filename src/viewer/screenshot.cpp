#include "viewer/screenshot.h"

#include <algorithm>

#include "common/util/output_set.h"
#include "viewer/gl/gl_include.h"

namespace rastray::viewer {

Image8 read_framebuffer(int width, int height) {
  Image8 image(width, height);
  std::vector<uint8_t> bottom_up(size_t(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  const size_t row = size_t(width) * 3;
  for (int y = 0; y < height; ++y)  // GL's row 0 is the bottom one
    std::copy_n(bottom_up.data() + size_t(height - 1 - y) * row, row, image.rgb.data() + size_t(y) * row);
  return image;
}

std::filesystem::path sidecar_path(const std::filesystem::path& png) {
  std::filesystem::path p = png;
  return p.replace_extension(".json");
}

void write_screenshot(const std::filesystem::path& png, const Image8& image, const nlohmann::json& sidecar,
                      const std::vector<std::string>& inputs) {
  OutputSet set(inputs);  // the picture and its sidecar: both new, or both as they were
  set.add(png, png_bytes(image));
  set.add(sidecar_path(png), sidecar.dump(2) + "\n");
  set.commit();
}

}  // namespace rastray::viewer
