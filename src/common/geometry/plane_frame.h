// The lecture's planar coordinate system: a plane through `origin` with orthonormal axes u, w in it and
// n normal to it. A ray s + t l written in those coordinates (s' = coordinates of s, l' = of l) meets the
// plane where its n-coordinate is zero: s'_n + t l'_n = 0, so t = -s'_n / l'_n. Near parallel l'_n is
// tiny and t's relative error grows like eps / |cos| (plane.h says when line_plane calls it parallel).
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

struct PlaneFrame {
  glm::dvec3 origin{0};
  glm::dvec3 u{1, 0, 0}, w{0, 1, 0}, n{0, 0, 1};  // orthonormal, right-handed: u x w == n
};

// The frame of the plane through `origin` with normal `normal` (any length, not zero): n = normal / |normal|,
// u along the world axis least aligned with n projected into the plane, w = n x u.
PlaneFrame plane_frame(const glm::dvec3& origin, const glm::dvec3& normal);

// A point's coordinates (along u, w, n) relative to the frame's origin, and a direction's.
glm::dvec3 frame_point(const PlaneFrame& f, const glm::dvec3& p);
glm::dvec3 frame_direction(const PlaneFrame& f, const glm::dvec3& v);

struct FrameRay {
  glm::dvec3 s{0}, l{0};  // s' and l': the ray's origin and direction in frame coordinates
  double t = 0;  // -s'_n / l'_n: infinite or NaN when l'_n is zero (no parallel threshold here)
};
// The ray s + t l in the frame and its plane parameter, by the lecture's formula as it stands.
FrameRay ray_in_plane_frame(const PlaneFrame& f, const glm::dvec3& s, const glm::dvec3& l);

}  // namespace rastray::geometry
