// The file system Assimp sees in rastray-import: every file it asks about or opens (the mesh, a glTF's .bin
// files and images) must be a regular file within kMaxMeshFileBytes. Exists() only stats (Assimp's own
// opened the file, and a FIFO hung it there); Open() reads the whole file the way rastray reads every
// input (read_input_file: stat first, then open without blocking, fstat again) and hands Assimp a memory
// stream. Why one was refused is kept for the error, which Assimp would only give as "unable to open".
#pragma once
#include <assimp/IOSystem.hpp>
#include <string>
#include <vector>

namespace rastray {

class CheckedIOSystem : public Assimp::IOSystem {
 public:
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;

  mutable std::string refused;  // the first refusal, as "PATH: why"
  std::vector<std::string> opened;  // every file read, for the inputs no output may overwrite
};

}  // namespace rastray
