#include "common/scene/load/mesh_size_check.h"

#include <charconv>
#include <cstdint>
#include <optional>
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

// Where Assimp 5.2's OFF reader (OFFLoader.cpp) finds the counts: it skips blanks, line ends (CR or LF) and
// whole lines starting with '#' before each token, takes the optional prefixes ST, C, N, 4, n and "OFF" (or
// no keyword at all, when the file starts with the counts), a dimension after "n", then the vertex and face
// counts as runs of digits. A NUL ends its reading.
struct OffTokens {
  const std::string& b;
  size_t at = 0;

  char peek(size_t ahead = 0) const { return at + ahead < b.size() ? b[at + ahead] : '\0'; }
  void skip_blanks() {
    while (peek() == ' ' || peek() == '\t' || peek() == '\r' || peek() == '\n') ++at;
  }
  void skip_line() {
    while (at < b.size() && peek() != '\r' && peek() != '\n' && peek() != '\0') ++at;
    while (peek() == '\r' || peek() == '\n') ++at;
  }
  void next_token() {
    skip_blanks();
    while (at < b.size() && (peek() == '#' || peek() == '\n' || peek() == '\r')) {
      skip_line();
      skip_blanks();
    }
  }
  bool take(char c) {
    if (peek() != c) return false;
    ++at;
    return true;
  }
  std::string digits() {
    size_t from = at;
    while (peek() >= '0' && peek() <= '9') ++at;
    return b.substr(from, at - from);
  }
};

// The counts against the file's size: a vertex takes at least 6 bytes ("0 0 0\n"), a face at least 2.
void check_off(const std::string& bytes, const std::string& file) {
  OffTokens t{bytes};
  t.next_token();
  if (t.peek() == 'S' && t.peek(1) == 'T') t.at += 2;
  t.take('C');
  t.take('N');
  t.take('4');
  bool dimension = t.take('n');
  if (t.peek() == 'O' && t.peek(1) == 'F' && t.peek(2) == 'F') t.at += 3;
  t.next_token();
  if (dimension) {
    t.digits();
    t.next_token();
  }
  std::string v = t.digits();
  t.next_token();
  std::string f = t.digits();
  if (v.empty() || f.empty()) return;  // Assimp reads 0 and says there are no vertices or faces
  std::optional<uint64_t> vertices = parse_count(v), faces = parse_count(f);
  if (!vertices || !faces)
    throw InputError(file + ": OFF header: the vertex and face counts " + shortened(v) + " " + shortened(f) +
                     " are not whole numbers of at most 18 digits");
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
  if (uint32_t version = little_endian32(bytes, 4); version != 2)
    throw InputError(file + ": a binary glTF of version " + count_text(version) +
                     (version == 1 ? " (glTF 1.0 is not read)" : "") + ", expected 2 (glTF 2.0)");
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
  if (extension == ".ply" && !bytes.empty()) check_ply_structure(bytes, file);  // an empty one: Assimp says so
  if (extension == ".off") check_off(bytes, file);
  if (extension == ".glb") check_glb(bytes, file);
  if (extension == ".gltf") check_gltf_json(bytes, file);
}

}  // namespace rastray
