#include "common/scene/load/ply_structure_check.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <vector>

#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

struct PlyType {
  int bytes = 0;  // 0: not a PLY type
  bool integer = false, is_signed = false;
};

PlyType ply_type(const std::string& name) {
  if (name == "char" || name == "int8") return {1, true, true};
  if (name == "uchar" || name == "uint8") return {1, true, false};
  if (name == "short" || name == "int16") return {2, true, true};
  if (name == "ushort" || name == "uint16") return {2, true, false};
  if (name == "int" || name == "int32") return {4, true, true};
  if (name == "uint" || name == "uint32") return {4, true, false};
  if (name == "float" || name == "float32") return {4, false, true};
  if (name == "double" || name == "float64") return {8, false, true};
  return {};
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType count, item;  // count: a list's length type; item: the value (or list entry) type
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { Text, LittleEndian, BigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Text;
  std::vector<PlyElement> elements;
  size_t body = 0;  // offset of the first byte after end_header's line
};

// One header line at a time; `where` is "file: PLY header line N".
void parse_header_line(const std::string& line, const std::string& where, PlyHeader& h, bool& has_format) {
  std::istringstream in(line);
  std::string keyword, a, b, c, extra;
  in >> keyword >> a >> b >> c >> extra;
  auto fail = [&](const std::string& expected) {
    throw InputError(where + ": " + shortened(line) + ": expected " + expected);
  };
  if (keyword == "comment" || keyword == "obj_info") return;
  if (keyword == "format") {
    if (b != "1.0" || !c.empty()) fail("format ascii|binary_little_endian|binary_big_endian 1.0");
    if (a == "ascii")
      h.format = PlyFormat::Text;
    else if (a == "binary_little_endian")
      h.format = PlyFormat::LittleEndian;
    else if (a == "binary_big_endian")
      h.format = PlyFormat::BigEndian;
    else
      fail("format ascii|binary_little_endian|binary_big_endian 1.0");
    has_format = true;
    return;
  }
  if (keyword == "element") {
    uint64_t n = 0;
    auto [end, ec] = std::from_chars(b.data(), b.data() + b.size(), n);
    if (a.empty() || b.empty() || b.size() > 18 || ec != std::errc() || end != b.data() + b.size() || !c.empty())
      fail("element NAME COUNT, a whole count of at most 18 digits");
    h.elements.push_back({a, n, {}});
    return;
  }
  if (keyword == "property") {
    if (h.elements.empty()) fail("an element line before the first property");
    PlyProperty p;
    if (a == "list") {
      p = {extra, true, ply_type(b), ply_type(c)};
      if (!p.count.integer || !p.item.bytes || extra.empty())
        fail("property list COUNT_TYPE TYPE NAME, with an integer count type");
    } else {
      p = {b, false, {}, ply_type(a)};
      if (!p.item.bytes || b.empty() || !c.empty()) fail("property TYPE NAME, with a PLY type");
    }
    h.elements.back().properties.push_back(p);
    return;
  }
  // Any other line is skipped, as Assimp skips it (Blender 2.47 wrote its comment without the keyword).
}

PlyHeader parse_header(const std::string& bytes, const std::string& file) {
  PlyHeader h;
  bool has_format = false;
  size_t at = 0;
  for (int number = 1;; ++number) {
    size_t end = bytes.find('\n', at);
    // Assimp 5.2 reads a header cut before end_header forever (its stream buffer never reports the end).
    if (end == std::string::npos)
      throw InputError(file + ": the PLY header has no end_header line (the file is cut short?)");
    std::string line = bytes.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at = end + 1;
    std::string where = file + ": PLY header line " + std::to_string(number);
    if (number == 1) {
      if (line != "ply") throw InputError(where + ": expected \"ply\"");
      continue;
    }
    if (line == "end_header") break;
    parse_header_line(line, where, h, has_format);
  }
  if (!has_format) throw InputError(file + ": the PLY header has no format line");
  for (const PlyElement& e : h.elements)
    if (e.count > 0 && e.properties.empty())
      throw InputError(file + ": PLY element " + shortened(e.name) + " has " + std::to_string(e.count) +
                       " instances but no properties");
  h.body = at;
  return h;
}

// A face's vertex indices must name vertices: Assimp copies the vertices faces name.
bool is_face_index_list(const PlyElement& e, const PlyProperty& p) {
  return e.name == "face" && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
}

uint64_t vertex_count(const PlyHeader& h) {
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") return e.count;
  return 0;
}

// The body read value by value: text as whitespace-separated tokens, binary in the file's byte order.
struct BodyReader {
  const std::string& bytes;
  const std::string& file;
  PlyFormat format;
  size_t at;

  [[noreturn]] void ends_inside(const PlyElement& e, uint64_t i) const {
    throw InputError(file + ": the PLY data ends inside " + shortened(e.name) + " " + std::to_string(i) + " of the " +
                     std::to_string(e.count) + " its header declares");
  }
  // The next value as a signed integer when `type` is an integer type (else 0), nullopt at the end.
  std::optional<long long> next(const PlyType& type) {
    if (format == PlyFormat::Text) {
      size_t start = bytes.find_first_not_of(" \t\r\n", at);
      if (start == std::string::npos) return std::nullopt;
      at = std::min(bytes.size(), bytes.find_first_of(" \t\r\n", start));
      if (!type.integer) return 0;
      long long v = 0;
      auto [end, ec] = std::from_chars(bytes.data() + start, bytes.data() + at, v);
      if (ec != std::errc() || end != bytes.data() + at)
        throw InputError(file + ": PLY data: " + quoted(std::string_view(bytes).substr(start, at - start)) +
                         " is not a whole number where the header declares an integer");
      return v;
    }
    if (bytes.size() - at < size_t(type.bytes)) return std::nullopt;
    unsigned char raw[8] = {};
    std::memcpy(raw, bytes.data() + at, size_t(type.bytes));
    at += size_t(type.bytes);
    if (!type.integer) return 0;
    uint64_t u = 0;
    for (int k = 0; k < type.bytes; ++k) {
      int from = format == PlyFormat::LittleEndian ? type.bytes - 1 - k : k;
      u = u << 8 | raw[from];
    }
    if (type.is_signed && type.bytes < 8 && (u >> (8 * type.bytes - 1)) & 1) u |= ~0ull << (8 * type.bytes);
    return (long long)u;
  }
};

}  // namespace

void check_ply_structure(const std::string& bytes, const std::string& file) {
  PlyHeader h = parse_header(bytes, file);
  const long long vertices = (long long)vertex_count(h);
  BodyReader body{bytes, file, h.format, h.body};
  for (const PlyElement& e : h.elements) {
    // Each instance takes at least one byte, so a count past the body's size is refused before the walk.
    if (e.count > bytes.size() - h.body)
      throw InputError(file + ": the PLY header declares " + std::to_string(e.count) + " " + shortened(e.name) +
                       " elements, but " + std::to_string(bytes.size() - h.body) + " bytes follow the header");
    for (uint64_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (!body.next(p.item)) body.ends_inside(e, i);
          continue;
        }
        std::optional<long long> n = body.next(p.count);
        if (!n) body.ends_inside(e, i);
        if (*n < 0)
          throw InputError(file + ": PLY " + shortened(e.name) + " " + std::to_string(i) + ": a list of " +
                           std::to_string(*n) + " values");
        // Assimp's triangulation aborts on a face of no vertices (an assertion, found by fuzz_mesh_formats).
        if (is_face_index_list(e, p) && *n < 3)
          throw InputError(file + ": PLY face " + std::to_string(i) + ": a face needs at least 3 vertices, got " +
                           std::to_string(*n));
        for (long long k = 0; k < *n; ++k) {
          std::optional<long long> v = body.next(p.item);
          if (!v) body.ends_inside(e, i);
          if (is_face_index_list(e, p) && (*v < 0 || *v >= vertices))
            throw InputError(file + ": PLY face " + std::to_string(i) + ": vertex " + std::to_string(*v) +
                             " does not exist, the file has " + std::to_string(vertices));
        }
      }
    }
  }
}

}  // namespace rastray
