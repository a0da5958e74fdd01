// The Embree peer, built when CMake found Embree 3 (RASTRAY_EMBREE).
#include "cli/peers/embree_peer.h"

#include <embree3/rtcore.h>
#include <cstring>
#include <stdexcept>
#include <string>

#include "common/image/framebuffer.h"

namespace rastray::peers {

bool embree_available() { return true; }

std::string embree_version() {
  return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
         std::to_string(RTC_VERSION_PATCH);
}

EmbreeDevice::EmbreeDevice(int threads) {
  std::string config = "threads=" + std::to_string(threads);
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw std::runtime_error("embree: rtcNewDevice failed");
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(static_cast<RTCDevice>(device_)); }

EmbreeScene::EmbreeScene(const EmbreeDevice& device, const Scene& scene) {
  RTCDevice dev = static_cast<RTCDevice>(device.handle());
  RTCScene s = rtcNewScene(dev);
  scene_ = s;
  if (!scene.triangles.empty()) {
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    // A buffer Embree allocates itself has the slack its 16-byte vertex loads need after the last vertex.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), scene.positions.size()));
    std::memcpy(v, scene.positions.data(), scene.positions.size() * sizeof(glm::vec3));
    auto* index = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                 3 * sizeof(uint32_t), scene.triangles.size()));
    for (size_t t = 0; t < scene.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) index[3 * t + k] = scene.triangles[t].v[k];
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(s, g, 0);  // geometry 0: primID is our triangle id
    rtcReleaseGeometry(g);
  }
  if (!scene.spheres.empty()) {
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* p = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), scene.spheres.size()));
    for (size_t i = 0; i < scene.spheres.size(); ++i) {
      const Sphere& sp = scene.spheres[i];
      float c[4] = {sp.center.x, sp.center.y, sp.center.z, sp.radius};
      std::memcpy(p + 4 * i, c, sizeof c);
    }
    rtcCommitGeometry(g);
    sphere_geometry_ = 1;
    rtcAttachGeometryByID(s, g, sphere_geometry_);
    rtcReleaseGeometry(g);
    sphere_base_ = uint32_t(scene.triangles.size());
  }
  rtcCommitScene(s);  // the BVH build
  if (rtcGetDeviceError(dev) != RTC_ERROR_NONE) throw std::runtime_error("embree: building the scene failed");
}

EmbreeScene::~EmbreeScene() { rtcReleaseScene(static_cast<RTCScene>(scene_)); }

namespace {
RTCRay embree_ray(const geometry::Ray& ray, double t_min, double t_max) {
  RTCRay r;
  r.org_x = float(ray.origin.x);
  r.org_y = float(ray.origin.y);
  r.org_z = float(ray.origin.z);
  r.dir_x = float(ray.dir.x);
  r.dir_y = float(ray.dir.y);
  r.dir_z = float(ray.dir.z);
  r.tnear = float(t_min);
  r.tfar = float(t_max);
  r.time = 0;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  return r;
}
}  // namespace

uint32_t EmbreeScene::intersect(const geometry::Ray& ray, double t_min, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = embree_ray(ray, t_min, t_max);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(static_cast<RTCScene>(scene_), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return kNoPrim;
  return rh.hit.geomID == sphere_geometry_ ? sphere_base_ + rh.hit.primID : rh.hit.primID;
}

namespace {
// rtcIntersect8 / rtcIntersect16 on the packet: the rays as embree_ray rounds them, unused slots invalid.
template <int N, class Packet, class Intersect>
void intersect_n(RTCScene scene, uint32_t sphere_geometry, uint32_t sphere_base, const PeerRays& in, uint32_t* prim,
                 Intersect intersect) {
  alignas(64) int valid[N];
  alignas(64) Packet rh;
  for (int i = 0; i < N; ++i) {
    valid[i] = i < in.count ? -1 : 0;
    RTCRay r = i < in.count ? embree_ray(in.rays[i], in.t_min[i], in.t_max[i]) : embree_ray({}, 0, 0);
    rh.ray.org_x[i] = r.org_x, rh.ray.org_y[i] = r.org_y, rh.ray.org_z[i] = r.org_z, rh.ray.tnear[i] = r.tnear;
    rh.ray.dir_x[i] = r.dir_x, rh.ray.dir_y[i] = r.dir_y, rh.ray.dir_z[i] = r.dir_z, rh.ray.time[i] = 0;
    rh.ray.tfar[i] = r.tfar, rh.ray.mask[i] = ~0u, rh.ray.id[i] = 0, rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // camera rays of neighbouring pixels
  intersect(valid, scene, &context, &rh);
  for (int i = 0; i < in.count; ++i) {
    const unsigned g = rh.hit.geomID[i];
    prim[i] = g == RTC_INVALID_GEOMETRY_ID ? kNoPrim
              : g == sphere_geometry       ? sphere_base + rh.hit.primID[i]
                                           : rh.hit.primID[i];
  }
}
}  // namespace

void EmbreeScene::intersect_packet(int size, const PeerRays& packet, uint32_t* prim) const {
  RTCScene s = static_cast<RTCScene>(scene_);
  if (size == 8)
    intersect_n<8, RTCRayHit8>(s, sphere_geometry_, sphere_base_, packet, prim, rtcIntersect8);
  else
    intersect_n<16, RTCRayHit16>(s, sphere_geometry_, sphere_base_, packet, prim, rtcIntersect16);
}

bool EmbreeScene::occluded(const geometry::Ray& ray, double t_min, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = embree_ray(ray, t_min, t_max);
  rtcOccluded1(static_cast<RTCScene>(scene_), &context, &r);
  return r.tfar < 0;  // Embree marks an occluded ray with tfar = -inf
}

}  // namespace rastray::peers
