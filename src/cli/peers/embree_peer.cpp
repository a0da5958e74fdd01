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

bool EmbreeScene::occluded(const geometry::Ray& ray, double t_min, double t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = embree_ray(ray, t_min, t_max);
  rtcOccluded1(static_cast<RTCScene>(scene_), &context, &r);
  return r.tfar < 0;  // Embree marks an occluded ray with tfar = -inf
}

}  // namespace rastray::peers
