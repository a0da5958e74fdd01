#include "import/checked_io_system.h"

#include <assimp/MemoryIOWrapper.h>
#include <sys/stat.h>
#include <cstring>

#include "common/scene/load/assimp_loader.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"

namespace rastray {

bool CheckedIOSystem::Exists(const char* file) const {
  struct stat info {};
  if (!file || ::stat(file, &info) != 0) return false;
  if (!S_ISREG(info.st_mode)) {
    if (refused.empty()) refused = std::string(file) + ": not a regular file";
    return false;
  }
  return true;
}

Assimp::IOStream* CheckedIOSystem::Open(const char* file, const char* mode) {
  if (!file || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) return nullptr;
  std::string bytes;
  try {
    bytes = read_input_file(file, "a mesh or one of its files", kMaxMeshFileBytes);
  } catch (const InputError& e) {
    std::string why = e.what();
    if (why.find("no such file") == std::string::npos && refused.empty()) refused = why;
    return nullptr;
  }
  opened.push_back(file);
  auto* copy = new uint8_t[bytes.size() + 1];  // the stream owns it; +1: never a zero-length new[]
  std::memcpy(copy, bytes.data(), bytes.size());
  return new Assimp::MemoryIOStream(copy, bytes.size(), true);
}

void CheckedIOSystem::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace rastray
