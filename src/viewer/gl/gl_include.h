// The one place that includes OpenGL and GLFW, in the order that works: epoxy first, then GLFW told not
// to bring its own GL header (GLFW_INCLUDE_NONE; otherwise glext.h typedefs clash with epoxy's).
#pragma once
#include <epoxy/gl.h>
#ifndef GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_NONE
#endif
#include <GLFW/glfw3.h>
