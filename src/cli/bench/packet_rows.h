// `rastray bench`'s packet rows: the same primary rays as the "primary" row, traced eight neighbouring
// pixels of a row at a time: ours through Bvh::closest_packet, Embree's through rtcIntersect8 and
// rtcIntersect16 (its packet API, flagged coherent).
#pragma once
#include <string>
#include <vector>

#include "cli/bench/rays.h"
#include "cli/bench/suite.h"
#include "cli/peers/embree_peer.h"
#include "raytrace/bvh.h"

namespace rastray::bench {

// What the packet rows need from the ray rows: the scene, our BVH, Embree's scene (null when not built:
// embree_note says why) and the per-worker counters.
struct PacketBench {
  const Scene& scene;
  const SuiteOptions& o;
  int threads;
  const geometry::RayTriangleTest& test;
  const raytrace::Bvh& bvh;
  const peers::EmbreeScene* embree;
  const std::string& embree_note;
  std::vector<PaddedCounters>& counters;
};

// Rows "primary-packets" (ours against rtcIntersect8) and "primary-packets16" (ours against rtcIntersect16),
// when wanted. single_prim: the single-ray wide path's primitive per pixel, which ours must give too.
void packet_rows(const PacketBench& b, const std::vector<uint32_t>& single_prim, SceneBench& out);

}  // namespace rastray::bench
