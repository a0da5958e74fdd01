#include "common/scene/load/obj_validate.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/scene/scene_extent.h"
#include "common/util/errors.h"
#include "common/util/line_tokenizer.h"

namespace rastray {

namespace {

// Statements of the OBJ format rastray does not draw (points, lines, free-form geometry, ...).
const std::set<std::string_view> kUndrawnStatements = {
    "l",          "p",         "vp",    "cstype", "deg",    "bmat",   "step", "curv",  "curv2",    "surf",     "parm",
    "trim",       "hole",      "scrv",  "sp",     "end",    "con",    "mg",   "bevel", "c_interp", "d_interp", "lod",
    "shadow_obj", "trace_obj", "ctech", "stech",  "maplib", "usemap", "vw",   "t",     "call",     "csh"};

// MTL statements rastray's shading does not use but whose arguments are numbers, and the texture
// statements whose options (-s, -o, -bm, ...) are numbers. Their numbers are not read, yet a NaN or an
// infinity among them is refused, as in every other number rastray reads: the file is broken there.
const std::set<std::string_view> kUnusedMtlNumbers = {"Ka", "Ke", "Tf", "d",   "Tr",    "Ni",     "illum",    "Pr",
                                                      "Pm", "Ps", "Pc", "Pcr", "aniso", "anisor", "sharpness"};
bool is_texture_statement(std::string_view k) {
  return k.substr(0, 4) == "map_" || k == "bump" || k == "disp" || k == "decal" || k == "refl" || k == "norm";
}

// The first token from `from` up to (not including) `end` that is spelled as a number but is NaN, infinite
// or beyond the float range; the problem goes to `problem`. Names and option flags are not numbers.
size_t non_finite_number(const std::vector<std::string_view>& tokens, size_t from, size_t end, std::string& problem) {
  for (size_t i = from; i < end; ++i) {
    double value = 0;
    std::string why = parse_real(tokens[i], value);
    if (why == "is not finite" || why == "is out of range for a 32-bit float") {
      problem = why;
      return i;
    }
  }
  return end;
}

// Counts of the statements ignored, said once at the end with the first line of each kind.
struct Ignored {
  int count = 0, first_line = 0;
  std::string first;
  void add(int line, std::string_view keyword) {
    if (count++ == 0) {
      first_line = line;
      first = std::string(keyword);
    }
  }
};

struct Counts {
  int32_t v = 0, vt = 0, vn = 0;
};

std::string join(const std::vector<std::string_view>& tokens, size_t from) {
  std::string out;
  for (size_t i = from; i < tokens.size(); ++i) {
    if (i > from) out += ' ';
    out += tokens[i];
  }
  return out;
}

class ObjScanner {
 public:
  ObjScanner(std::string file) : file_(std::move(file)) {}

  ObjScan run(std::string_view bytes, const std::function<void(const ObjCounts&)>& counted) {
    std::string_view text = checked_text(bytes, file_, "OBJ");
    // Pass 1: how many of each vertex kind the file defines (positive indices may point forward), and its faces'
    // corners, for the memory estimate.
    ObjCounts counts;
    counts.bytes = bytes.size();
    for_each_line(text, [&](const TextLine& line) {
      if (line.tokens.empty()) return;
      std::string_view k = line.tokens[0];
      if (k == "v")
        ++total_.v;
      else if (k == "vt")
        ++total_.vt;
      else if (k == "vn")
        ++total_.vn;
      else if (k == "f" || k == "fo")
        count_face(line.tokens, counts);
    });
    counts.positions = uint64_t(total_.v), counts.texcoords = uint64_t(total_.vt), counts.normals = uint64_t(total_.vn);
    if (counted) counted(counts);
    // Pass 2: check each statement and write what tinyobjloader is to parse: all vertex data first,
    // then the elements. tinyobjloader triangulates a group's faces when the group ends, and drops
    // a face whose vertices are not read yet; OBJ lets positive indices point further down.
    for_each_line(text, [&](const TextLine& line) { statement(line); });
    scan_.text = std::move(vertex_text_) + element_text_;
    if (scan_.faces == 0) {
      if (total_.v == 0) throw InputError(file_ + ": no vertices and no faces, expected OBJ 'v' and 'f' lines");
      throw InputError(file_ + ": no faces, expected at least one 'f' line");
    }
    if (undrawn_.count > 0)
      scan_.warnings.push_back(where(file_, undrawn_.first_line) + ": " + std::to_string(undrawn_.count) +
                               " statement(s) rastray does not draw were ignored (first: '" + undrawn_.first +
                               "'); only faces are rendered");
    if (unknown_.count > 0)
      scan_.warnings.push_back(where(file_, unknown_.first_line) + ": " + std::to_string(unknown_.count) +
                               " unknown statement(s) ignored (first: " + quoted(unknown_.first) + ")");
    return std::move(scan_);
  }

 private:
  static void count_face(const std::vector<std::string_view>& tokens, ObjCounts& counts) {
    ++counts.faces;
    for (size_t i = 1; i < tokens.size() && tokens[i].front() != '#'; ++i) {
      ++counts.corners;
      counts.plain_corners += tokens[i].find('/') == std::string_view::npos;
      counts.relative_indices += uint64_t(std::count(tokens[i].begin(), tokens[i].end(), '-'));
    }
  }

  [[noreturn]] void fail(const TextLine& line, const std::string& what) const {
    throw InputError(where(file_, line.number) + ": " + what);
  }

  // A vertex farther out than the scene may reach (scene_extent.h); its numbers have been checked.
  void within_extent(const TextLine& line, const std::vector<std::string_view>& tokens) {
    for (size_t i = 1; i <= 3; ++i) {
      double value = 0;
      parse_real(tokens[i], value);
      if (!within_scene_extent(value))
        fail(line, "v: " + quoted(tokens[i]) + " is too far out, expected x y z " + kSceneExtentText);
    }
  }

  // Checks `count_min`..`count_max` numbers after the keyword; writes `keep` of them (defaults for missing ones).
  void numbers(const TextLine& line, std::vector<std::string_view> tokens, size_t count_min, size_t count_max,
               size_t keep, const char* expected) {
    size_t given = tokens.size() - 1;
    std::string keyword(tokens[0]);
    if (given < count_min || given > count_max)
      fail(line, keyword + ": expected " + expected + ", got " + std::to_string(given) + " number(s)");
    for (size_t i = 1; i < tokens.size(); ++i) {
      double value = 0;
      std::string problem = parse_real(tokens[i], value);
      if (!problem.empty()) fail(line, keyword + ": " + quoted(tokens[i]) + " " + problem + ", expected " + expected);
    }
    vertex_text_ += keyword;
    for (size_t i = 1; i <= keep; ++i) {
      vertex_text_ += ' ';
      vertex_text_ += i < tokens.size() ? std::string(tokens[i]) : "0";
    }
    vertex_text_ += '\n';
  }

  // One face corner "v", "v/vt", "v//vn" or "v/vt/vn", each index resolved to a 1-based positive one.
  std::string corner(const TextLine& line, std::string_view ref) {
    std::string_view parts[3];
    int count = 0;
    size_t start = 0;
    for (size_t i = 0; i <= ref.size(); ++i) {
      if (i == ref.size() || ref[i] == '/') {
        if (count == 3) fail(line, "f: " + quoted(ref) + " has more than 3 parts, expected v, v/vt, v//vn or v/vt/vn");
        parts[count++] = ref.substr(start, i - start);
        start = i + 1;
      }
    }
    bool shape_ok = !parts[0].empty() && !(count == 2 && parts[1].empty()) && !(count == 3 && parts[2].empty());
    if (!shape_ok) fail(line, "f: " + quoted(ref) + " is not a face corner, expected v, v/vt, v//vn or v/vt/vn");
    const char* names[3] = {"vertex", "texture coordinate", "normal"};
    const int32_t totals[3] = {total_.v, total_.vt, total_.vn};
    const int32_t above[3] = {seen_.v, seen_.vt, seen_.vn};
    std::string out;
    for (int k = 0; k < count; ++k) {
      if (k > 0) out += '/';
      if (parts[k].empty()) continue;  // v//vn
      int32_t index = 0;
      std::string problem = parse_int32(parts[k], index);
      if (!problem.empty()) fail(line, "f: " + std::string(names[k]) + " index " + quoted(parts[k]) + " " + problem);
      if (index == 0)
        fail(line, "f: " + std::string(names[k]) +
                       " index 0, expected an index from 1 (OBJ counts from 1) or a negative relative one");
      int64_t absolute = index > 0 ? index : int64_t(above[k]) + index + 1;
      if (index > 0 && index > totals[k])
        fail(line, "f: " + std::string(names[k]) + " " + std::to_string(index) + " does not exist, the file has " +
                       std::to_string(totals[k]));
      if (index < 0 && absolute < 1)
        fail(line, "f: relative " + std::string(names[k]) + " " + std::to_string(index) +
                       " reaches before the first, only " + std::to_string(above[k]) + " are defined above this line");
      out += std::to_string(absolute);
    }
    return out;
  }

  void face(const TextLine& line, const std::vector<std::string_view>& tokens) {
    size_t corners = tokens.size() - 1;
    if (corners < 3) fail(line, "f: a face needs at least 3 vertices, got " + std::to_string(corners));
    if (corners > size_t(kMaxFaceVertices))
      fail(line, "f: a face of " + std::to_string(corners) + " vertices, at most " + std::to_string(kMaxFaceVertices) +
                     " are supported (triangulate it first)");
    element_text_ += 'f';
    for (size_t i = 1; i < tokens.size(); ++i) element_text_ += ' ' + corner(line, tokens[i]);
    element_text_ += '\n';
    if (corners > 3) scan_.polygons.push_back({scan_.faces, line.number, int(corners)});
    ++scan_.faces;
  }

  void statement(const TextLine& line) {
    std::vector<std::string_view> tokens = line.tokens;
    std::string_view keyword = tokens.empty() ? std::string_view() : tokens[0];
    if (!keyword.empty() && keyword[0] != '#') {
      if (keyword == "v") {
        drop_comment(tokens);
        // x y z, optionally w (rational curves) or r g b (vertex colours): rastray keeps x y z.
        if (tokens.size() - 1 == 5) fail(line, "v: expected x y z (optionally w, or r g b), got 5 numbers");
        numbers(line, tokens, 3, 6, 3, "x y z (optionally w, or r g b)");
        within_extent(line, tokens);
        ++seen_.v;
      } else if (keyword == "vt") {
        drop_comment(tokens);
        numbers(line, tokens, 1, 3, 2, "u [v [w]]");
        ++seen_.vt;
      } else if (keyword == "vn") {
        drop_comment(tokens);
        numbers(line, tokens, 3, 3, 3, "x y z");
        ++seen_.vn;
      } else if (keyword == "f" || keyword == "fo") {
        drop_comment(tokens);
        face(line, tokens);
      } else if (keyword == "o" || keyword == "g") {
        element_text_ += std::string(keyword) + (tokens.size() > 1 ? " " + join(tokens, 1) : "") + "\n";
      } else if (keyword == "usemtl") {
        if (tokens.size() < 2) fail(line, "usemtl: expected a material name");
        std::string name(tokens[1]);
        if (used_.insert(name).second) scan_.material_uses.push_back({line.number, name});
        element_text_ += "usemtl " + name + "\n";
      } else if (keyword == "mtllib") {
        drop_comment(tokens);
        if (tokens.size() < 2) fail(line, "mtllib: expected a material library file name");
        for (size_t i = 1; i < tokens.size(); ++i) scan_.libraries.push_back({line.number, std::string(tokens[i])});
      } else if (keyword == "s") {
        // Smoothing groups: rastray computes its own normals where the file has none.
      } else if (kUndrawnStatements.count(keyword)) {
        undrawn_.add(line.number, keyword);
      } else {
        unknown_.add(line.number, keyword);
      }
    }
  }

  std::string file_;
  ObjScan scan_;
  std::string vertex_text_, element_text_;  // what tinyobjloader parses, vertex data first
  Counts total_, seen_;
  std::set<std::string> used_;
  Ignored undrawn_, unknown_;
};

}  // namespace

ObjScan scan_obj(std::string_view bytes, const std::string& file,
                 const std::function<void(const ObjCounts&)>& counted) {
  return ObjScanner(file).run(bytes, counted);
}

MtlScan scan_mtl(std::string_view bytes, const std::string& file) {
  MtlScan scan;
  std::string_view text = checked_text(bytes, file, "MTL");
  bool in_material = false;
  Ignored orphans;
  for_each_line(text, [&](const TextLine& line) {
    std::vector<std::string_view> tokens = line.tokens;
    std::string_view keyword = tokens.empty() ? std::string_view() : tokens[0];
    auto fail = [&](const std::string& what) { throw InputError(where(file, line.number) + ": " + what); };
    if (keyword == "newmtl") {
      if (tokens.size() < 2) fail("newmtl: expected a material name");
      scan.materials.emplace_back(tokens[1]);
      scan.text += "newmtl " + std::string(tokens[1]);
      in_material = true;
    } else if (keyword == "Kd" || keyword == "Ks" || keyword == "Ns") {
      drop_comment(tokens);
      std::string k(keyword);
      bool colour = keyword != "Ns";
      size_t given = tokens.size() - 1;
      const char* expected = colour ? "r g b (or one number for all three)" : "one number";
      if (given == 0 || given > (colour ? 3u : 1u) || (colour && given == 2))
        fail(k + ": expected " + expected + ", got " + std::to_string(given) + " value(s)");
      for (size_t i = 1; i < tokens.size(); ++i) {
        double value = 0;
        std::string problem = parse_real(tokens[i], value);
        if (!problem.empty()) fail(k + ": " + quoted(tokens[i]) + " " + problem + ", expected " + expected);
      }
      if (!in_material) {
        orphans.add(line.number, keyword);
      } else {
        // One number stands for r = g = b (tinyobjloader would read it as r 0 0).
        std::string r(tokens[1]);
        scan.text += k + " " + (given == 1 && colour ? r + " " + r + " " + r : join(tokens, 1));
      }
    } else if (keyword == "map_Kd") {
      drop_comment(tokens);
      if (tokens.size() < 2) fail("map_Kd: expected a texture file name");
      if (!in_material)
        orphans.add(line.number, keyword);
      else
        scan.text += "map_Kd " + join(tokens, 1);
    }
    // Everything else (Ka, Ke, d, illum, bump, ...) is not used by rastray's shading; its numbers are checked.
    if (kUnusedMtlNumbers.count(keyword) || is_texture_statement(keyword)) {
      drop_comment(tokens);
      size_t end = is_texture_statement(keyword) ? tokens.size() - 1 : tokens.size();  // a texture's file name is last
      std::string problem;
      if (size_t bad = non_finite_number(tokens, 1, end, problem); bad < end)
        fail(std::string(keyword) + ": " + quoted(tokens[bad]) + " " + problem + ", expected a finite number (" +
             std::string(keyword) + " is not used, but no number may be NaN or infinite)");
    }
    scan.text += '\n';
  });
  if (orphans.count > 0)
    scan.warnings.push_back(where(file, orphans.first_line) + ": " + std::to_string(orphans.count) +
                            " material statement(s) before the first newmtl were ignored");
  return scan;
}

}  // namespace rastray
