// One page of the geometry playground, showing one intersection test: shapes with handles on the canvas,
// the library's answer, and the quantities it is computed from. Each page is its own *_page.cpp; the tab
// lists them.
#pragma once
#include <imgui.h>
#include <glm/glm.hpp>
#include <string>

#include "viewer/playground/canvas.h"

namespace rastray::viewer {

class PlaygroundTest {
 public:
  virtual ~PlaygroundTest() = default;
  virtual const char* name() const = 0;
  virtual const char* function() const = 0;  // the geometry library's function(s) it shows
  virtual void reset() = 0;  // the shapes back to their starting place
  virtual void draw_shapes(Canvas& canvas) = 0;
  virtual void draw_numbers() = 0;  // the answer and the quantities (mono font pushed)
};

namespace playground {

inline constexpr ImU32 kShapeA = IM_COL32(255, 165, 40, 255);
inline constexpr ImU32 kShapeB = IM_COL32(90, 200, 255, 255);
inline constexpr ImU32 kFillA = IM_COL32(255, 165, 40, 50);
inline constexpr ImU32 kFillB = IM_COL32(90, 200, 255, 50);
inline constexpr ImU32 kPoint = IM_COL32(120, 230, 120, 255);
inline constexpr ImU32 kHit = IM_COL32(255, 80, 80, 255);
inline constexpr ImU32 kGuide = IM_COL32(200, 200, 210, 90);

// The answer in large coloured words: green for yes, red for no.
void answer(bool yes, const char* yes_text, const char* no_text);
// "name  value" lines.
void number(const char* name, double value);
// A determinant (plain double) and its exact sign (orient2d): + when the point is left of the directed line.
void sign(const char* name, double naive_value, int exact_sign);
std::string format_point(const glm::dvec2& p);

}  // namespace playground

}  // namespace rastray::viewer
