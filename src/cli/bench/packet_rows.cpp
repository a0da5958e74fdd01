#include "cli/bench/packet_rows.h"

#include <algorithm>
#include <cstdio>

#include "cli/cli_common.h"

namespace rastray::bench {

namespace {

// Up to 16 rays of one row, for Embree's packets.
struct PeerPacket {
  static constexpr int kSize = 16;
  geometry::Ray ray[kSize];
  double t_min[kSize], t_max[kSize];
  int count = 0;
};

// primary_visibility in packets: each row's pixels `size` (at most Packet::kSize) at a time, the last packet of
// a row perhaps shorter; closest(packet, worker, prim) fills prim[0..packet.count-1].
template <class Packet, class ClosestPacket>
void packet_visibility(const Scene& scene, int threads, int size, std::vector<uint32_t>& prim,
                       ClosestPacket&& closest) {
  const CameraFrame cam(scene.camera);
  const int width = scene.camera.width;
  prim.assign(size_t(width) * scene.camera.height, kNoPrim);
  parallel_for(size_t(scene.camera.height), 1, threads, [&](size_t y0, size_t y1, int worker) {
    Packet packet;
    for (size_t y = y0; y < y1; ++y)
      for (int x0 = 0; x0 < width; x0 += size) {
        packet.count = std::min(size, width - x0);
        for (int i = 0; i < packet.count; ++i) {
          packet.ray[i] = camera_ray(cam, x0 + i, int(y));
          double forward = glm::dot(packet.ray[i].dir, cam.forward);  // t * forward = eye depth
          packet.t_min[i] = cam.near_plane / forward;
          packet.t_max[i] = cam.far_plane / forward;
        }
        closest(packet, worker, &prim[y * width + size_t(x0)]);
      }
  });
}

std::string differ_text(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b, const char* what) {
  size_t differ = 0, covered = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    differ += a[i] != b[i];
    covered += a[i] != kNoPrim;
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "%zu pixels (%.4f%%) see another primitive in %s", differ,
                100.0 * double(differ) / double(std::max<size_t>(covered, 1)), what);
  return buf;
}

}  // namespace

void packet_rows(const PacketBench& b, const std::vector<uint32_t>& single_prim, SceneBench& out) {
  const SuiteOptions& o = b.o;
  if (!o.wants("primary-packets") && !o.wants("primary-packets16")) return;
  cli::progress("bench: primary rays in packets");
  auto ours = [&](const raytrace::RayPacket& packet, int worker, uint32_t* prim) {
    std::optional<PrimitiveHit> hits[raytrace::RayPacket::kSize];
    b.bvh.closest_packet(packet, b.test, hits, b.counters[size_t(worker)].counters);
    for (int i = 0; i < packet.count; ++i) prim[i] = hits[i] ? hits[i]->prim : kNoPrim;
  };
  Row row{"primary-packets",
          "primary rays, packets of 8",
          "raytrace BVH packets of 8",
          {},
          {},
          "embree rtcIntersect8",
          {},
          {},
          b.embree_note,
          ""};
  std::vector<uint32_t> ours_prim, peer_prim;
  const int n = raytrace::RayPacket::kSize;
  row.ours_time = measure(o.warmup, o.runs,
                          [&] { packet_visibility<raytrace::RayPacket>(b.scene, b.threads, n, ours_prim, ours); });
  if (o.one_thread && b.threads > 1)
    row.ours_1t =
        measure(o.warmup, o.runs, [&] { packet_visibility<raytrace::RayPacket>(b.scene, 1, n, ours_prim, ours); });
  row.note = ours_prim == single_prim ? "the same primitive at every pixel as the single-ray wide path"
                                      : "DIFFERS from the single-ray wide path (a bug: the two paths must agree)";
  Row row16{"primary-packets16",
            "primary rays, peer packets of 16",
            "raytrace BVH packets of 8",
            row.ours_time,
            row.ours_1t,
            "embree rtcIntersect16",
            {},
            {},
            b.embree_note,
            ""};
  if (b.embree) {
    for (Row* r : {&row, &row16}) {
      const int size = r == &row ? 8 : 16;
      auto peer = [&](const PeerPacket& p, int, uint32_t* prim) {
        b.embree->intersect_packet(size, peers::PeerRays{p.ray, p.t_min, p.t_max, p.count}, prim);
      };
      r->peer_time =
          measure(o.warmup, o.runs, [&] { packet_visibility<PeerPacket>(b.scene, b.threads, size, peer_prim, peer); });
      if (o.one_thread && b.threads > 1)
        r->peer_1t =
            measure(o.warmup, o.runs, [&] { packet_visibility<PeerPacket>(b.scene, 1, size, peer_prim, peer); });
      r->note += std::string(r == &row ? "; " : "") + differ_text(ours_prim, peer_prim, "Embree's packets");
    }
  }
  out.rows.push_back(row);
  out.rows.push_back(row16);
}

}  // namespace rastray::bench
