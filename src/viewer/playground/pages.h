// The playground's pages, one factory each (each in its own *_page.cpp). A page shows one intersection
// test of the geometry library (the class names say which test: BoxesTest, ...), not a unit test.
#pragma once
#include <memory>

#include "viewer/playground/playground_page.h"

namespace rastray::viewer {

std::unique_ptr<PlaygroundTest> make_segments_test();
std::unique_ptr<PlaygroundTest> make_boxes_test();
std::unique_ptr<PlaygroundTest> make_circles_test();
std::unique_ptr<PlaygroundTest> make_triangles_test();
std::unique_ptr<PlaygroundTest> make_polygons_test();

}  // namespace rastray::viewer
