#include "common/scene/load/ply_structure_check.h"

#include <algorithm>
#include <cctype>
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

// Lines as Assimp 5.2 splits them (IOStreamBuffer::getNextLine): a line ends at CR, LF, NUL or form feed,
// so CRLF, LF and a lone CR all end one; when a line starts on such a byte, everything up to and including the
// next LF is skipped first (CRLF's LF, an empty line, but also "x" in CR CR x LF). A last line without its line
// end is not read. Assimp reads a file in 1 MiB blocks and that skip does not stop at a block's end: it reads
// past its buffer, which is refused here; so is reading past the file's end, where Assimp returns empty lines
// for ever (a header cut short hung it).
bool is_line_end(char c) { return c == '\r' || c == '\n' || c == '\0' || c == '\f'; }

struct AssimpLines {
  static constexpr size_t kBlock = size_t(1) << 20;
  const std::string& bytes;
  const std::string& file;
  size_t at = 0;
  int number = 0;
  bool unterminated = false;  // the file's last line has no line end

  // The next line, or false when Assimp would read no more.
  bool next(std::string& line) {
    if (at >= bytes.size()) return false;
    if (is_line_end(bytes[at])) {
      size_t block_end = (at / kBlock + 1) * kBlock;
      while (at < bytes.size() && bytes[at] != '\n')
        if (++at == block_end && bytes.size() > kBlock)
          throw InputError(file + ": PLY line " + std::to_string(number + 1) + ": a CR, NUL or form feed at a 1 MiB " +
                           "boundary, where Assimp 5.2 reads past its buffer (save the file with LF line ends)");
      if (at >= bytes.size()) return false;
      if (++at >= bytes.size()) return false;
    }
    size_t start = at;
    while (at < bytes.size() && !is_line_end(bytes[at])) ++at;
    if (at >= bytes.size()) {
      unterminated = true;
      return false;
    }
    line.assign(bytes, start, at - start);
    ++at;
    ++number;
    return true;
  }
  // For messages about data that is missing.
  std::string last_line_note() const {
    return unterminated ? " (its last line has no line end, and Assimp 5.2 does not read such a line)" : "";
  }
};

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The count Assimp's strtoul10 reads at the start of a word (0 without digits).
uint64_t leading_count(const std::string& word) {
  uint64_t n = 0;
  for (char c : word) {
    if (c < '0' || c > '9') break;
    n = (n * 10 + uint64_t(c - '0')) & 0xffffffffu;  // an unsigned int, as Assimp's
  }
  return n;
}

// Assimp takes a comment before the first element (outside an element's property lines) as an element: of
// as many instances as the number in it (the third word after an element name such as "vertex", else the
// second). One that names a number would eat that many lines of the data.
void check_outer_comment(const std::vector<std::string>& w, const std::string& where, const std::string& line) {
  static const char* kNames[] = {"vertex", "face", "tristrips", "edge", "material", "TextureFile"};
  bool named = w.size() > 1 && std::find(std::begin(kNames), std::end(kNames), w[1]) != std::end(kNames);
  uint64_t n = named ? (w.size() > 2 ? leading_count(w[2]) : 0) : (w.size() > 1 ? leading_count(w[1]) : 0);
  if (n > 0)
    throw InputError(where + ": " + shortened(line) + ": Assimp 5.2 reads a comment here as an element of " +
                     std::to_string(n) + " instances; expected a comment without that number");
}

// One header line at a time; `where` is "file: PLY header line N". `in_element`: the line follows an element
// line and its property lines (Assimp skips a property line anywhere else).
void parse_header_line(const std::string& line, const std::string& where, PlyHeader& h, bool& in_element) {
  std::vector<std::string> w = words(line);
  w.resize(std::max<size_t>(w.size(), 1));
  auto fail = [&](const std::string& expected) {
    throw InputError(where + ": " + shortened(line) + ": expected " + expected);
  };
  const std::string& keyword = w[0];
  if (keyword == "comment") {
    if (!in_element) check_outer_comment(w, where, line);
    return;
  }
  if (keyword == "element") {
    uint64_t n = 0;
    const std::string b = w.size() > 2 ? w[2] : "";
    auto [end, ec] = std::from_chars(b.data(), b.data() + b.size(), n);
    if (w.size() != 3 || b.size() > 18 || ec != std::errc() || end != b.data() + b.size())
      fail("element NAME COUNT, a whole count of at most 18 digits");
    h.elements.push_back({w[1], n, {}});
    in_element = true;
    return;
  }
  if (keyword == "property") {
    if (h.elements.empty()) fail("an element line before the first property");
    if (!in_element) fail("a property line right after its element's other property lines (Assimp skips it here)");
    PlyProperty p;
    if (w.size() > 1 && w[1] == "list") {
      if (w.size() != 5) fail("property list COUNT_TYPE TYPE NAME, with an integer count type");
      p = {w[4], true, ply_type(w[2]), ply_type(w[3])};
      if (!p.count.integer || !p.item.bytes) fail("property list COUNT_TYPE TYPE NAME, with an integer count type");
    } else {
      if (w.size() != 3) fail("property TYPE NAME, with a PLY type");
      p = {w[2], false, {}, ply_type(w[1])};
      if (!p.item.bytes) fail("property TYPE NAME, with a PLY type");
    }
    h.elements.back().properties.push_back(p);
    return;
  }
  // Any other line is skipped, as Assimp skips it (Blender 2.47 wrote its comment without the keyword); it ends
  // the element's property lines.
  in_element = false;
}

// The format line, which Assimp reads as the second line and nowhere else.
void parse_format(const std::string& line, const std::string& where, PlyHeader& h) {
  std::vector<std::string> w = words(line);
  const char* expected = "the format line, format ascii|binary_little_endian|binary_big_endian 1.0";
  if (w.size() != 3 || w[0] != "format" || w[2] != "1.0") throw InputError(where + ": expected " + expected);
  if (w[1] == "ascii")
    h.format = PlyFormat::Text;
  else if (w[1] == "binary_little_endian")
    h.format = PlyFormat::LittleEndian;
  else if (w[1] == "binary_big_endian")
    h.format = PlyFormat::BigEndian;
  else
    throw InputError(where + ": expected " + expected);
}

PlyHeader parse_header(AssimpLines& lines, const std::string& file) {
  PlyHeader h;
  bool in_element = false;
  std::string line;
  for (;;) {
    // Assimp 5.2 reads a header cut before end_header forever (its stream buffer never reports the end).
    if (!lines.next(line))
      throw InputError(file + ": the PLY header has no end_header line (the file is cut short?)" +
                       lines.last_line_note());
    std::string where = file + ": PLY header line " + std::to_string(lines.number);
    if (lines.number == 1) {
      // Assimp checks three letters of the first line, in either case ("PLY" too), and nothing after them.
      if (line.size() < 3 || std::tolower(uint8_t(line[0])) != 'p' || std::tolower(uint8_t(line[1])) != 'l' ||
          std::tolower(uint8_t(line[2])) != 'y')
        throw InputError(where + ": expected \"ply\"");
      continue;
    }
    if (lines.number == 2) {
      parse_format(line, where, h);
      continue;
    }
    std::vector<std::string> w = words(line);
    if (!w.empty() && w[0] == "end_header") break;
    parse_header_line(line, where, h, in_element);
  }
  for (const PlyElement& e : h.elements)
    if (e.count > 0 && e.properties.empty())
      throw InputError(file + ": PLY element " + shortened(e.name) + " has " + std::to_string(e.count) +
                       " instances but no properties");
  h.body = lines.at;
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

// The body read value by value: text one line per element instance, as Assimp reads it (values split by
// spaces and tabs, the rest of a line ignored), binary in the file's byte order from the byte after
// end_header's line end.
struct BodyReader {
  AssimpLines& lines;
  PlyFormat format;
  size_t at;  // binary: the next byte; text: the next value in `line`
  std::string line;
  const std::string& file() const { return lines.file; }

  [[noreturn]] void ends_inside(const PlyElement& e, uint64_t i) const {
    throw InputError(file() + ": the PLY data ends inside " + shortened(e.name) + " " + std::to_string(i) + " of the " +
                     std::to_string(e.count) + " its header declares" + lines.last_line_note());
  }
  // Text: the instance's line; false at the end.
  bool start_instance() {
    if (format != PlyFormat::Text) return true;
    at = 0;
    return lines.next(line);
  }
  // The next value as a signed integer when `type` is an integer type (else 0), nullopt at the end.
  std::optional<long long> next(const PlyType& type) {
    if (format == PlyFormat::Text) return next_text(type);
    const std::string& bytes = lines.bytes;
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
  std::optional<long long> next_text(const PlyType& type) {
    size_t start = line.find_first_not_of(" \t", at);
    if (start == std::string::npos)
      throw InputError(file() + ": PLY line " + std::to_string(lines.number) + ": " + shortened(line) +
                       ": the line ends before the values its header declares (Assimp reads one element a line)");
    at = std::min(line.size(), line.find_first_of(" \t", start));
    if (!type.integer) return 0;
    long long v = 0;
    auto [end, ec] = std::from_chars(line.data() + start, line.data() + at, v);
    if (ec != std::errc() || end != line.data() + at)
      throw InputError(file() + ": PLY data: " + quoted(std::string_view(line).substr(start, at - start)) +
                       " is not a whole number where the header declares an integer");
    return v;
  }
};

void check_list(BodyReader& body, const PlyElement& e, const PlyProperty& p, uint64_t i, long long vertices) {
  const std::string& file = body.file();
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

}  // namespace

void check_ply_structure(const std::string& bytes, const std::string& file) {
  AssimpLines lines{bytes, file};
  PlyHeader h = parse_header(lines, file);
  const long long vertices = (long long)vertex_count(h);
  BodyReader body{lines, h.format, h.body, {}};
  for (const PlyElement& e : h.elements) {
    // Each instance takes at least one byte, so a count past the body's size is refused before the walk.
    if (e.count > bytes.size() - h.body)
      throw InputError(file + ": the PLY header declares " + std::to_string(e.count) + " " + shortened(e.name) +
                       " elements, but " + std::to_string(bytes.size() - h.body) + " bytes follow the header");
    for (uint64_t i = 0; i < e.count; ++i) {
      if (!body.start_instance()) body.ends_inside(e, i);
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (!body.next(p.item)) body.ends_inside(e, i);
          continue;
        }
        check_list(body, e, p, i, vertices);
      }
    }
  }
}

}  // namespace rastray
