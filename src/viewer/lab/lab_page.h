// One page of the intersection lab: a lecture step's configuration with handles (on a 2D canvas or in a
// 3D view), and beside it the quantities the lecture names, computed by the geometry library, through a
// Readout (drawn and recorded for the screenshot's sidecar). Each page is its own *_page.cpp.
#pragma once
#include <glm/glm.hpp>

#include "viewer/lab/readout.h"
#include "viewer/lab/view3d.h"
#include "viewer/playground/canvas.h"

namespace rastray::viewer {

class LabPage {
 public:
  virtual ~LabPage() = default;
  virtual const char* name() const = 0;  // short, lower case: `--tab lab:NAME` (kLabPages in viewer.h)
  virtual const char* title() const = 0;
  virtual const char* function() const = 0;  // the geometry library's functions it shows
  virtual void reset() = 0;  // the default configuration
  virtual void stiff() = 0;  // the stiff preset: where the naive formula fails
  virtual const char* stiff_text() const = 0;  // what the stiff preset shows, one sentence

  // 2D pages draw on a Canvas (showing [-extent, extent]); 3D pages in a View3d framed by look().
  virtual bool three_d() const { return true; }
  virtual double extent() const { return 7.5; }
  virtual void look(View3d& view) const { view.look(glm::dvec3(0), 22); }
  virtual void draw_2d(Canvas&) {}
  virtual void draw_3d(View3d&) {}
  virtual void draw_numbers(Readout& r) = 0;  // mono font pushed
  bool stiff_on = false;  // set by the tab with the preset
};

namespace lab {
inline constexpr ImU32 kShapeA = IM_COL32(255, 165, 40, 255);
inline constexpr ImU32 kShapeB = IM_COL32(90, 200, 255, 255);
inline constexpr ImU32 kFillA = IM_COL32(255, 165, 40, 50);
inline constexpr ImU32 kFillB = IM_COL32(90, 200, 255, 50);
inline constexpr ImU32 kPoint = IM_COL32(120, 230, 120, 255);
inline constexpr ImU32 kRay = IM_COL32(240, 240, 110, 255);
inline constexpr ImU32 kHit = IM_COL32(255, 80, 80, 255);
inline constexpr ImU32 kGuide = IM_COL32(200, 200, 210, 110);
inline constexpr ImU32 kAxisU = IM_COL32(230, 90, 90, 255);
inline constexpr ImU32 kAxisW = IM_COL32(90, 210, 90, 255);
inline constexpr ImU32 kAxisN = IM_COL32(110, 140, 255, 255);
}  // namespace lab

}  // namespace rastray::viewer
