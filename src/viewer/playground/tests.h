// The playground's tests, one factory each (each in its own file).
#pragma once
#include <memory>

#include "viewer/playground/playground_test.h"

namespace rastray::viewer {

std::unique_ptr<PlaygroundTest> make_segments_test();
std::unique_ptr<PlaygroundTest> make_boxes_test();
std::unique_ptr<PlaygroundTest> make_circles_test();
std::unique_ptr<PlaygroundTest> make_triangles_test();
std::unique_ptr<PlaygroundTest> make_polygons_test();

}  // namespace rastray::viewer
