// The camera as GL matrices, and GL's window depth d back to eye-space depth.
//
// Main pass (glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), depth test GL_LESS, cleared to 1):
//   eye space: x right, y up, z toward the viewer; depth z = -z_eye > 0 (CameraFrame::depth_of)
//   x_clip = x / (tan(fovy/2) aspect),  y_clip = -y / tan(fovy/2)   (y negated: GL's window row 0 is the
//            image's top row, so memory order, pixel centres and the top-left tie rule match the raster)
//   w_clip = z,  z_clip = f (z - n) / (f - n)   =>   d = z_clip / w_clip = f (z - n) / (z (f - n))  in [0, 1]
//   inverse: d z (f - n) = f z - f n   =>   z = n f / (f - d (f - n))
// Window x = (x_ndc + 1) W / 2 and y = (y_ndc + 1) H / 2 are then exactly the raster's screen position.
// d is stored in a 32-bit float depth buffer: near d = 1 a step of d is 2^-24, an eye-depth step of
//   dz = z^2 (f - n) / (n f) * 2^-24, i.e. a relative step of about (z / n) 2^-24 (depth_step below).
//
// Shadow faces (same clip control, GL_GREATER, cleared to 0): reversed z without a far plane,
//   z_clip = n, w_clip = z   =>   d = n / z,  a float's relative precision at every depth.
#pragma once
#include <glm/glm.hpp>

#include "common/scene/camera.h"

namespace rastray::glref {

// World to eye space: rows right, up, -forward, then the eye moved to the origin.
glm::dmat4 view_matrix(const CameraFrame& cam);
// Eye to clip space of the main pass (above), y negated.
glm::dmat4 projection_matrix(const CameraFrame& cam);
// Eye to clip space of a shadow face: reversed z, no far plane, y negated.
glm::dmat4 reversed_projection(const CameraFrame& face);

// d(z) = f (z - n) / (z (f - n)) and its inverse z(d) = n f / (f - d (f - n)).
double window_depth(double z, double near_plane, double far_plane);
double eye_depth(double d, double near_plane, double far_plane);
// The eye-depth step at depth z: z(next float after d(z)) - z(d(z)), d rounded to float as stored.
double depth_step(double z, double near_plane, double far_plane);

}  // namespace rastray::glref
