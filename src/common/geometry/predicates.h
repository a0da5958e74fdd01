// Orientation predicates with an exact sign: a floating-point filter with Shewchuk's first-stage
// error bound, falling back to exact expansion arithmetic when the filter cannot decide.
// J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
// Predicates", Discrete & Computational Geometry 18(3), 1997 (bounds ccwerrboundA, o3derrboundA).
// Signs follow Shewchuk: orient2d > 0 when a, b, c turn counterclockwise; orient3d > 0 when d lies
// below the plane through a, b, c, i.e. a, b, c appear counterclockwise seen from above (from the
// side opposite d). Exact for every finite input whose products neither overflow nor underflow.
#pragma once
#include <glm/glm.hpp>

namespace rastray::geometry {

// Sign (-1, 0, +1) of det[a - c; b - c]: which side of line ab point c lies on (+1: left, ccw).
int orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
// Sign (-1, 0, +1) of det[a - d; b - d; c - d]: which side of plane abc point d lies on.
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// The plain double determinants, no filter: fast, but the sign is wrong near degeneracy.
double orient2d_naive(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
double orient3d_naive(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// The exact paths alone (what the filtered predicates fall back to), for tests and timing.
int orient2d_exact(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c);
int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// Counters of how often the filters fell back to exact arithmetic (per thread, for tests).
struct PredicateStats {
  long long orient2d_calls = 0, orient2d_exact = 0;
  long long orient3d_calls = 0, orient3d_exact = 0;
};
PredicateStats& predicate_stats();

}  // namespace rastray::geometry
