// The compare tab's colours: each side's, and the overlays' (pin, hover, stepping cursor).
#pragma once
#include <imgui.h>

namespace rastray::viewer {

inline constexpr ImU32 kLeftColour = IM_COL32(255, 165, 40, 255);
inline constexpr ImU32 kRightColour = IM_COL32(90, 200, 255, 255);
inline constexpr ImU32 kPinColour = IM_COL32(255, 255, 255, 255);
inline constexpr ImU32 kHoverColour = IM_COL32(255, 255, 255, 140);
inline constexpr ImU32 kStepPixelColour = IM_COL32(255, 60, 60, 255);
inline constexpr ImU32 kStepBoxColour = IM_COL32(255, 255, 120, 110);
inline constexpr ImU32 kStructureColour = IM_COL32(235, 235, 235, 120);  // a tile (a node: viridis by visits)
inline constexpr ImU32 kStructureEnteredColour = IM_COL32(255, 80, 210, 255);  // one the probed ray enters

inline ImU32 side_colour(int side) { return side == 0 ? kLeftColour : kRightColour; }

}  // namespace rastray::viewer
