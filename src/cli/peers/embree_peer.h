// Embree 3 as the raycaster's peer in `rastray bench`: the scene's triangles (and its analytic spheres,
// as Embree sphere points) in one Embree scene, queried one ray at a time (rtcIntersect1, rtcOccluded1),
// the same single-ray queries our BVH answers, or in packets of 8 or 16 coherent rays (rtcIntersect8,
// rtcIntersect16). Without Embree in the build every call says so.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "common/geometry/ray.h"
#include "common/scene/scene.h"

namespace rastray::peers {

// Up to 16 rays for a packet query: ray i is rays[i] over (t_min[i], t_max[i]).
struct PeerRays {
  const geometry::Ray* rays;
  const double* t_min;
  const double* t_max;
  int count;
};

// True when this build links Embree; embree_version() is then e.g. "3.13.5", otherwise a reason.
bool embree_available();
std::string embree_version();

// An Embree device limited to `threads` worker threads (for its builds; queries run on the caller's threads).
class EmbreeDevice {
 public:
  explicit EmbreeDevice(int threads);
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  void* handle() const { return device_; }

 private:
  void* device_ = nullptr;
};

// One committed Embree scene. Construction copies the vertices into Embree's buffers and commits: the build
// `rastray bench` times against our BVH's.
class EmbreeScene {
 public:
  EmbreeScene(const EmbreeDevice& device, const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit in (t_min, t_max): our primitive id (triangles 0..T-1, spheres T+s) or kNoPrim.
  // The ray is rounded to float, which is all Embree takes.
  uint32_t intersect(const geometry::Ray& ray, double t_min, double t_max) const;
  // intersect() for each of the packet's rays, through rtcIntersect8 (size 8) or rtcIntersect16 (size 16),
  // flagged coherent; count <= size, the unused slots invalid. prim[i]: ray i's primitive or kNoPrim.
  void intersect_packet(int size, const PeerRays& packet, uint32_t* prim) const;
  // Any hit in (t_min, t_max).
  bool occluded(const geometry::Ray& ray, double t_min, double t_max) const;

 private:
  void* scene_ = nullptr;
  uint32_t sphere_base_ = 0;  // our id of Embree's sphere primitive 0
  unsigned sphere_geometry_ = ~0u;
};

}  // namespace rastray::peers
