// The Embree peer in a build without Embree (RASTRAY_EMBREE off or not found): every use says so.
#include <stdexcept>

#include "cli/peers/embree_peer.h"

namespace rastray::peers {

namespace {
[[noreturn]] void unavailable() { throw std::runtime_error(embree_version()); }
}  // namespace

bool embree_available() { return false; }
std::string embree_version() {
  return "embree unavailable: not found when this build was configured (install libembree-dev)";
}

EmbreeDevice::EmbreeDevice(int) { unavailable(); }
EmbreeDevice::~EmbreeDevice() = default;
EmbreeScene::EmbreeScene(const EmbreeDevice&, const Scene&) { unavailable(); }
EmbreeScene::~EmbreeScene() = default;
uint32_t EmbreeScene::intersect(const geometry::Ray&, double, double) const { unavailable(); }
void EmbreeScene::intersect_packet(int, const PeerRays&, uint32_t*) const { unavailable(); }
bool EmbreeScene::occluded(const geometry::Ray&, double, double) const { unavailable(); }

}  // namespace rastray::peers
