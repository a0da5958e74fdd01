// How far a side's depth may lie from the exact depth by rounding alone, so that two sides showing the same
// primitive are told apart only where their depths differ by more than both bounds (and the reference's own
// error) together. Higham's gamma(n) = n u / (1 - n u) bounds n roundings in a row (rounding_bound.h):
//   stored       the frame holds depth as a float: u_float * depth;
//   hit point    gamma(32, u) * (magnitude + extent), with u the side's arithmetic (float for a float ray
//                test and for gl's vertex shader, double otherwise), magnitude the hit point's or the eye's
//                largest coordinate, extent the primitive's size -- the same chain the shadow rays' offset
//                bounds (shading/surface.cpp: 24 roundings for a ray test, a few for the point), with headroom;
//                divided by the cosine of incidence: a point off the surface by e moves along the ray by
//                e / cos;
//   root         a raycaster's curved surface: its finder stops within root-tolerance times the chord of
//                the surface (root_finding.h), the chord being the primitive's size at most (plus the eye's
//                distance without a bounding volume); divided by the cosine too (sphere tracing stops that
//                close to the surface, not along the ray);
//   depth buffer gl reads its depth back from a float window depth z = f (d - n) / (d (f - n)): half a float
//                ulp of z (2^-25 at most) is d^2 (f - n) / (n f) 2^-25 in eye depth.
// The reference (referee.h) is computed in double: its error is the hit-point term at u = 2^-53.
#pragma once
#include "common/scene/camera.h"
#include "compare/referee.h"
#include "compare/side.h"

namespace rastray {

// The bound of `side`'s depth at a pixel whose exact hit is `e` (on a curved surface when `curved`).
double depth_rounding_bound(const SideDescription& side, const ExactDepth& e, bool curved, const CameraFrame& cam);
// The reference's own error at that hit.
double reference_depth_error(const ExactDepth& e);

}  // namespace rastray
