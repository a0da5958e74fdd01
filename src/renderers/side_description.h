// The description of one side of a comparison that compare's mismatch classes need (compare/side.h): its
// registry entry's kind of visibility with the options it was rendered with.
#pragma once
#include <string_view>

#include "common/shading/render_options.h"
#include "compare/side.h"
#include "renderers/registry.h"

namespace rastray {

SideDescription side_description(const RendererEntry& entry, const RenderOptions& options);
// By name; throws InputError for a name this build does not have (renderer_named).
SideDescription side_description(std::string_view renderer, const RenderOptions& options);

}  // namespace rastray
