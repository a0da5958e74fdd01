#include "renderers/side_description.h"

namespace rastray {

SideDescription side_description(const RendererEntry& entry, const RenderOptions& options) {
  return {entry.side, options};
}

SideDescription side_description(std::string_view renderer, const RenderOptions& options) {
  return side_description(renderer_named(renderer), options);
}

}  // namespace rastray
