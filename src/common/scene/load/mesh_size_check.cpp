#include "common/scene/load/mesh_size_check.h"

#include <charconv>
#include <cstdint>
#include <optional>
#include <sstream>
#include <vector>

#include "common/scene/load/gltf_check.h"
#include "common/scene/load/ply_structure_check.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

uint32_t little_endian32(const std::string& b, size_t at) {
  return uint32_t(uint8_t(b[at])) | uint32_t(uint8_t(b[at + 1])) << 8 | uint32_t(uint8_t(b[at + 2])) << 16 |
         uint32_t(uint8_t(b[at + 3])) << 24;
}

std::string count_text(uint64_t n) { return std::to_string(n); }

// A decimal count of at most 18 digits (so sums and products below stay far from overflow), or nullopt.
std::optional<uint64_t> parse_count(const std::string& token) {
  uint64_t v = 0;
  if (token.empty() || token.size() > 18) return std::nullopt;
  auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return v;
}

// Assimp takes an STL as binary when 84 + 50 n bytes is exactly its size (n: the count at byte 80), else as
// ASCII when its first word is "solid". Anything else is refused here with what the header says.
void check_stl(const std::string& bytes, const std::string& file) {
  if (bytes.size() >= 84 && 84 + 50 * uint64_t(little_endian32(bytes, 80)) == bytes.size()) return;
  size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && bytes.compare(first, 5, "solid") == 0) return;
  if (bytes.size() < 84)
    throw InputError(file + ": " + count_text(bytes.size()) +
                     " bytes, shorter than a binary STL's 84-byte header, and not an ASCII STL (no \"solid\")");
  uint64_t n = little_endian32(bytes, 80);
  throw InputError(file + ": a binary STL whose header declares " + count_text(n) + " triangles (" +
                   count_text(84 + 50 * n) + " bytes), but the file has " + count_text(bytes.size()) + " bytes");
}

// After the OFF keyword (and comments), the vertex and face counts: a vertex takes at least 6 bytes
// ("0 0 0\n"), a face at least 2.
void check_off(const std::string& bytes, const std::string& file) {
  std::istringstream in(bytes.substr(0, std::min<size_t>(bytes.size(), 4096)));
  std::string word;
  if (!(in >> word) || word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0) return;
  std::vector<std::string> counts;
  while (counts.size() < 2 && in >> word) {
    if (word[0] == '#') {
      std::getline(in, word);
      continue;
    }
    counts.push_back(word);
  }
  if (counts.size() < 2) return;
  std::optional<uint64_t> vertices = parse_count(counts[0]), faces = parse_count(counts[1]);
  if (!vertices || !faces)
    throw InputError(file + ": OFF header: the vertex and face counts " + shortened(counts[0]) + " " +
                     shortened(counts[1]) + " are not whole numbers of at most 18 digits");
  uint64_t needed = 6 * *vertices + 2 * *faces;
  if (needed > bytes.size())
    throw InputError(file + ": the OFF header declares " + count_text(*vertices) + " vertices and " +
                     count_text(*faces) + " faces (at least " + count_text(needed) + " bytes), but the file has " +
                     count_text(bytes.size()) + " bytes");
}

// A .glb: a 12-byte header (magic, version, total length) and chunks of (length, type, data).
void check_glb(const std::string& bytes, const std::string& file) {
  if (bytes.size() < 12 || bytes.compare(0, 4, "glTF") != 0)
    throw InputError(file + ": not a binary glTF (expected the 12-byte header starting with \"glTF\")");
  uint64_t total = little_endian32(bytes, 8);
  if (total > bytes.size())
    throw InputError(file + ": the .glb header declares " + count_text(total) + " bytes, but the file has " +
                     count_text(bytes.size()) + " (truncated?)");
  for (uint64_t at = 12; at + 8 <= total;) {
    uint64_t length = little_endian32(bytes, at);
    if (at + 8 + length > total)
      throw InputError(file + ": a .glb chunk at byte " + count_text(at) + " declares " + count_text(length) +
                       " bytes, past the file's " + count_text(total));
    if (at == 12 && bytes.compare(16, 4, "JSON") == 0) check_gltf_json(bytes.substr(20, length), file);
    at += 8 + length;
  }
}

}  // namespace

void check_declared_sizes(const std::string& bytes, const std::string& extension, const std::string& file) {
  if (extension == ".stl") check_stl(bytes, file);
  if (extension == ".ply" && bytes.compare(0, 3, "ply") == 0) check_ply_structure(bytes, file);
  if (extension == ".off") check_off(bytes, file);
  if (extension == ".glb") check_glb(bytes, file);
  if (extension == ".gltf") check_gltf_json(bytes, file);
}

}  // namespace rastray
