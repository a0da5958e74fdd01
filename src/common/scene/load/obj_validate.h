// A line-by-line check of OBJ text before tinyobjloader sees it. tinyobjloader is lenient: it reads
// "1.2.3" or "abc" as some number, drops short faces and forgives indices past the end. This scan
// refuses them with "file.obj:LINE: what was expected" and hands tinyobjloader only the statements
// it checked (v, vt, vn, f, o, g, usemtl), with every face index made absolute and positive and all
// vertex data ahead of the faces.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace rastray {

// Most corners one face may have: ear cutting (face_triangulation.h) is quadratic to cubic in them.
inline constexpr int kMaxFaceVertices = 1024;

struct ObjLibrary {
  int line = 0;
  std::string name;  // as written after mtllib, relative to the OBJ's folder
};

// A face of more than three corners (tinyobjloader counts a face's corners in a byte, so the loader
// takes them from here), and the line it came from, for warnings about it.
struct ObjPolygon {
  size_t face = 0;  // its place among all the file's faces
  int line = 0;
  int corners = 0;
};

struct ObjScan {
  std::string text;  // the checked statements: v, vt, vn first, then o, g, usemtl, f
  std::vector<ObjLibrary> libraries;  // mtllib names, in order
  std::vector<ObjLibrary> material_uses;  // the first usemtl line of each material name
  std::vector<std::string> warnings;  // one line each, "file.obj:LINE: ..."
  std::vector<ObjPolygon> polygons;  // the faces of more than three corners, in order
  size_t faces = 0;
};

// What the file holds, counted by the scan's first pass before anything is kept: the loader estimates the
// memory of loading it from these (obj_memory.h), and may refuse the file then.
struct ObjCounts {
  uint64_t bytes = 0;  // the file's
  uint64_t positions = 0, texcoords = 0, normals = 0;  // v, vt, vn statements
  uint64_t faces = 0, corners = 0;  // f statements and their corners
  uint64_t plain_corners = 0;  // corners naming a position alone (no texture coordinate, no normal)
  uint64_t relative_indices = 0;  // negative indices, which the scan writes out in full (up to 9 bytes longer)
};

// Throws InputError naming the file and line of the first problem. `counted`, when given, sees the counts
// after the first pass (and may throw, to stop before the checked text is made).
ObjScan scan_obj(std::string_view bytes, const std::string& file,
                 const std::function<void(const ObjCounts&)>& counted = {});

// The same for a .mtl: newmtl, Kd, Ks, Ns and map_Kd are checked and kept; the rest is not used, but a
// NaN, infinity or beyond-float number in Ka, d, Ni, ... or in a texture statement's options is refused.
struct MtlScan {
  std::string text;
  std::vector<std::string> materials;  // newmtl names, in order
  std::vector<std::string> warnings;
};
MtlScan scan_mtl(std::string_view bytes, const std::string& file);

}  // namespace rastray
