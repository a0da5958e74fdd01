// What proves that a hidden staging area is one this program made (docs/robustness.md, "What the next run
// recovers, and what it leaves alone"). A name can be copied and a file can be forged, so the proof is what
// an archive, a copy or another user cannot bring along: the area's own device and inode, the device and
// inode of the folder it stages for, the user who made it, and a random 128-bit token that is both the end
// of its name and a line of its manifest. A committing area's manifest also lists every file staged in it
// with its size, inode and a checksum of its bytes.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rastray {

// A file's identity on this machine: the device and the inode (what stat(2) says).
struct FileId {
  uint64_t dev = 0, ino = 0;
  bool operator==(const FileId&) const = default;
};

// A 64-bit checksum of a file's bytes, to see that a staged file is still the one written (the area's
// identity above is what no copy can forge; this only catches a file changed since). XXH64 with seed 0
// (Yann Collet's xxHash: four lanes of a multiply-rotate round over 32-byte stripes, then a final mix),
// about 9 GB/s here, so the 8 MB of a 1024x768 compare cost about a millisecond.
class ContentHash {
 public:
  void add(const void* data, size_t size);
  uint64_t value() const;

 private:
  void round(const unsigned char* stripe);
  uint64_t lanes_[4] = {0x60ea27eeadc0b5d6ull, 0xc2b2ae3d27d4eb4full, 0, 0x61c8864e7a143579ull};
  unsigned char tail_[32] = {};
  size_t tail_size_ = 0;
  uint64_t total_ = 0;
};
uint64_t content_hash(const void* data, size_t size);

struct StagedFile {
  std::string name;  // a plain file name in the folder (no '/', not "." or "..")
  uint64_t size = 0, ino = 0, hash = 0;
};

struct StagingManifest {
  std::string token;  // 32 lowercase hex digits: 128 random bits, also the end of the area's name
  FileId area, folder;  // the area itself, and the folder it stages for
  uint64_t uid = 0;  // the user who made it
  bool committing = false;  // its files are being moved in (then `files` lists them)
  std::vector<StagedFile> files;
};

inline constexpr const char* kManifestName = "manifest";  // inside the area
inline constexpr size_t kTokenDigits = 32;

// 128 random bits (getrandom(2)) as 32 lowercase hex digits.
std::string random_token();
bool is_token(std::string_view text);
// A name a folder may hold that the manifest may list: not empty, not "." or "..", no '/' and no NUL.
bool plain_file_name(std::string_view name);

std::string manifest_text(const StagingManifest& m);
// The manifest written as `text`, or nothing with `problem` saying what is wrong with it. Every line must be
// one manifest_text writes: an unknown or repeated line, a name that is not plain or a bad number refuses it.
std::optional<StagingManifest> parse_manifest(std::string_view text, std::string& problem);

}  // namespace rastray
