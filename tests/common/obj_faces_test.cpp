// OBJ faces of more than three corners: convex ones keep tinyobjloader's triangles (checked against
// tinyobjloader itself), concave ones are ear cut into triangles that tile them (exact areas, no two
// overlapping), faces that cross themselves keep tinyobjloader's triangles with a warning.
#include <gtest/gtest.h>

#include <tiny_obj_loader.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/geometry/geometry_test_util.h"
#include "common/geometry/polygon2d.h"
#include "common/geometry/predicates.h"
#include "common/geometry/triangle2d.h"
#include "common/scene/load/face_triangulation.h"
#include "common/scene/load/obj_loader.h"
#include "common/scene/load/tinyobj_triangulation.h"
#include "support/test_support.h"

namespace rastray {
namespace {
using geometry::test::Q;
using geometry::test::Rng;

using Face = std::vector<glm::dvec3>;

std::string obj_text(const std::vector<Face>& faces) {
  std::ostringstream o;
  o.precision(17);
  for (const Face& f : faces)
    for (const glm::dvec3& p : f) o << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  size_t next = 1;
  for (const Face& f : faces) {
    o << 'f';
    for (size_t k = 0; k < f.size(); ++k) o << ' ' << next++;
    o << '\n';
  }
  return o.str();
}

// tinyobjloader's own triangles (config.triangulate) for the faces, as position triples.
std::vector<std::array<glm::vec3, 3>> tinyobjloader_triangles(const std::string& text) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  EXPECT_TRUE(reader.ParseFromString(text, "", config)) << reader.Error();
  const std::vector<float>& v = reader.GetAttrib().vertices;
  std::vector<std::array<glm::vec3, 3>> out;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& ids = shape.mesh.indices;
    for (size_t i = 0; i + 2 < ids.size(); i += 3) {
      std::array<glm::vec3, 3> t;
      for (int k = 0; k < 3; ++k) {
        const float* p = &v[3 * size_t(ids[i + k].vertex_index)];
        t[k] = glm::vec3(p[0], p[1], p[2]);
      }
      out.push_back(t);
    }
  }
  return out;
}

// The triangles of the faces as tinyobj_triangles cuts them, from the same float positions.
std::vector<std::array<glm::vec3, 3>> reproduced_triangles(const std::string& text) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  EXPECT_TRUE(reader.ParseFromString(text, "", config)) << reader.Error();
  const std::vector<float>& v = reader.GetAttrib().vertices;
  std::vector<std::array<glm::vec3, 3>> out;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    size_t first = 0;
    for (unsigned char n : shape.mesh.num_face_vertices) {
      std::vector<glm::vec3> corners;
      for (size_t k = 0; k < n; ++k) {
        const float* p = &v[3 * size_t(shape.mesh.indices[first + k].vertex_index)];
        corners.emplace_back(p[0], p[1], p[2]);
      }
      for (const auto& t : tinyobj_triangles(corners)) out.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
      first += n;
    }
  }
  return out;
}

// A polygon in a random plane, somewhere: convex (points on an ellipse), star-shaped (usually
// concave) or random points (usually crossing itself).
Face random_face(Rng& rng, int kind, int n) {
  std::vector<double> ang(n);
  for (double& a : ang) a = rng.uniform(0, 6.283185307179586);
  std::sort(ang.begin(), ang.end());
  glm::dvec3 u = rng.unit3(), w = glm::normalize(glm::cross(u, rng.unit3())), origin = rng.vec3(-5, 5);
  double scale = std::pow(10.0, rng.uniform(-3, 2));
  Face f;
  for (int i = 0; i < n; ++i) {
    glm::dvec2 q = kind == 0   ? glm::dvec2(2 * std::cos(ang[i]), std::sin(ang[i]))
                   : kind == 1 ? rng.uniform(0.3, 1) * glm::dvec2(std::cos(ang[i]), std::sin(ang[i]))
                               : rng.vec2(-1, 1);
    f.push_back(origin + scale * (q.x * u + q.y * w));
  }
  if (rng.integer(0, 1)) std::reverse(f.begin(), f.end());
  return f;
}

// The reproduction gives tinyobjloader's triangles exactly, in order, for quads and larger faces of
// every kind (convex, concave, crossing itself; near and far from the origin, whose position its ear
// test depends on).
TEST(ObjFaces, TinyobjTriangulationIsTinyobjloaders) {
  Rng rng(15);
  std::vector<Face> faces;
  for (int i = 0; i < 3000; ++i) faces.push_back(random_face(rng, i % 3, rng.integer(4, 12)));
  std::string text = obj_text(faces);
  std::vector<std::array<glm::vec3, 3>> theirs = tinyobjloader_triangles(text), ours = reproduced_triangles(text);
  ASSERT_GT(theirs.size(), 3000u * 2);
  ASSERT_EQ(ours.size(), theirs.size());
  size_t differ = 0;
  for (size_t t = 0; t < ours.size(); ++t) differ += ours[t] != theirs[t];
  EXPECT_EQ(differ, 0u);
}

// Loads OBJ text through the loader (identity transform): the scene's triangles as position triples.
Scene load_obj_text(const std::string& text, const std::string& name = "faces.obj") {
  std::filesystem::path path = test::temp_dir() / name;
  std::ofstream(path) << text;
  Scene scene;
  append_obj(scene, path, glm::dmat4(1.0), -1);
  return scene;
}

std::vector<std::array<glm::vec3, 3>> scene_triangles(const Scene& s) {
  std::vector<std::array<glm::vec3, 3>> out;
  for (const Triangle& t : s.triangles) out.push_back({s.positions[t.v[0]], s.positions[t.v[1]], s.positions[t.v[2]]});
  return out;
}

// Convex quads and pentagons (and larger) load into the triangles tinyobjloader made of them before.
TEST(ObjFaces, ConvexFacesKeepTinyobjloadersTriangles) {
  Rng rng(16);
  std::vector<Face> faces;
  for (int i = 0; i < 600; ++i) faces.push_back(random_face(rng, 0, 4 + i % 5));
  faces.push_back({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});  // a unit square, both diagonals equal
  std::string text = obj_text(faces);
  Scene s = load_obj_text(text);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(scene_triangles(s), tinyobjloader_triangles(text));
}

// Twice the signed area of a polygon (shoelace), exactly.
Q area2_q(const std::vector<glm::dvec2>& p) {
  Q s = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const glm::dvec2 &a = p[i], &b = p[(i + 1) % p.size()];
    s += Q(a.x) * Q(b.y) - Q(a.y) * Q(b.x);
  }
  return s;
}

// Tiles: every triangle wound like the face (exact), no two overlapping, areas adding up to the face's.
void expect_tiles(const std::vector<glm::dvec2>& face, const std::vector<std::array<glm::dvec2, 3>>& tris) {
  Q face_area = area2_q(face), sum = 0;
  int w = face_area.sign(), reversed = 0, overlaps = 0;
  if (w < 0) face_area = -face_area;
  for (size_t a = 0; a < tris.size(); ++a) {
    Q t = geometry::test::orient2d_q(tris[a][0], tris[a][1], tris[a][2]);
    reversed += t.sign() * w < 0;
    sum += t.sign() < 0 ? Q(-t) : t;
    for (size_t b = a + 1; b < tris.size(); ++b)
      overlaps += geometry::triangle_interiors_overlap_2d(tris[a][0], tris[a][1], tris[a][2], tris[b][0], tris[b][1],
                                                          tris[b][2]);
  }
  EXPECT_EQ(reversed, 0);
  EXPECT_EQ(overlaps, 0);
  EXPECT_EQ(sum, face_area);
}

// No two non-adjacent edges meet (exact rationals): the polygon is simple.
bool simple_q(const std::vector<glm::dvec2>& p) {
  size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1) && geometry::test::segments_intersect_q(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        return false;
  return true;
}

// Concave faces on an integer grid in the plane z = 0 (exact in float), one per file so that no flat
// ear is dropped unnoticed: ear cut into n - 2 triangles that tile the face. Among them, a dart whose
// shorter diagonal runs outside it: tinyobjloader's two triangles overlapped.
TEST(ObjFaces, ConcaveFacesBecomeTrianglesThatTileThem) {
  std::vector<std::vector<glm::dvec2>> faces = {
      {{0, 0}, {2, 1}, {4, 0}, {2, 6}},  // the dart
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
      {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};
  Rng rng(17);
  while (faces.size() < 60) {  // star-shaped, usually concave
    int n = rng.integer(5, 14);
    std::vector<double> ang(n);
    for (double& a : ang) a = rng.uniform(0, 6.283185307179586);
    std::sort(ang.begin(), ang.end());
    std::vector<glm::dvec2> f;
    for (double a : ang) f.push_back(glm::round(rng.uniform(3, 40) * glm::dvec2(std::cos(a), std::sin(a))));
    if (std::unique(f.begin(), f.end()) != f.end() || f.front() == f.back()) continue;
    if (!geometry::is_convex_polygon(f) && simple_q(f)) faces.push_back(f);  // rounding may make it cross itself
  }
  int ear_cut = 0;
  for (size_t i = 0; i < faces.size(); ++i) {
    std::vector<glm::dvec2>& f = faces[i];
    if (i % 2) std::reverse(f.begin(), f.end());
    Face face;
    for (const glm::dvec2& p : f) face.push_back({p.x, p.y, 0});
    Scene s = load_obj_text(obj_text({face}));
    EXPECT_TRUE(s.warnings.empty()) << i << ": " << (s.warnings.empty() ? "" : s.warnings[0]);
    std::vector<glm::vec3> corners(face.begin(), face.end());
    ear_cut += triangulate_face(corners).cut == FaceCut::EarCut;
    std::vector<std::array<glm::dvec2, 3>> tris;
    for (const auto& t : scene_triangles(s)) tris.push_back({glm::dvec2(t[0]), glm::dvec2(t[1]), glm::dvec2(t[2])});
    EXPECT_LE(tris.size(), f.size() - 2) << i;  // n - 2, less the flat ears append_mesh drops
    expect_tiles(f, tris);
  }
  EXPECT_EQ(ear_cut, int(faces.size()));
  // The dart: tinyobjloader's triangles were wound both ways (they overlap).
  std::vector<glm::vec3> dart = {{0, 0, 0}, {2, 1, 0}, {4, 0, 0}, {2, 6, 0}};
  auto old = tinyobj_triangles(dart);
  int signs = 0;
  for (const auto& t : old)
    signs += geometry::orient2d(glm::dvec2(dart[t[0]]), glm::dvec2(dart[t[1]]), glm::dvec2(dart[t[2]]));
  EXPECT_EQ(signs, 0);
}

// Debian's assimp-testmodels: a ring drawn as one face of 66 corners, its hole joined to the outside by
// a bridge walked both ways. tinyobjloader made 44 overlapping triangles of it (filling the hole, leaving
// gaps); now 64 triangles tile it.
TEST(ObjFaces, AssimpConcavePolygonTilesTheRing) {
  const std::filesystem::path path = "/usr/share/assimp/models/OBJ/concave_polygon.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed (assimp-testmodels)";
  Scene s;
  append_obj(s, path, glm::dmat4(1.0), -1);
  EXPECT_TRUE(s.warnings.empty());
  ASSERT_EQ(s.triangles.size(), 64u);
  // The face lies in the plane x = -1.146: (y, z) is the projection.
  std::vector<glm::dvec2> face;
  std::ifstream in(path);
  std::vector<glm::dvec2> v;
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::string k;
    l >> k;
    if (k == "v") {
      glm::vec3 p;
      l >> p.x >> p.y >> p.z;
      v.emplace_back(p.y, p.z);
    } else if (k == "f") {
      for (std::string c; l >> c;) face.push_back(v[std::stoi(c) - 1]);
    }
  }
  ASSERT_EQ(face.size(), 66u);
  std::vector<std::array<glm::dvec2, 3>> tris;
  for (const auto& t : scene_triangles(s)) {
    for (const glm::vec3& p : t) EXPECT_EQ(p.x, -1.146f);
    tris.push_back({glm::dvec2(t[0].y, t[0].z), glm::dvec2(t[1].y, t[1].z), glm::dvec2(t[2].y, t[2].z)});
  }
  expect_tiles(face, tris);
}

// A bow tie and a pentagram cross themselves: ear cutting cannot tile them, so they keep tinyobjloader's
// triangles, and one warning line names the first few and counts the rest.
TEST(ObjFaces, FacesCrossingThemselvesKeepTinyobjloadersTrianglesAndWarn) {
  std::vector<Face> faces;
  for (int i = 0; i < 5; ++i) {
    double z = i;
    faces.push_back({{0, 0, z}, {2, 2, z}, {2, 0, z}, {0, 2, z}});  // bow tie
    Face star;
    for (int k = 0; k < 5; ++k) star.push_back({std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5), z});
    faces.push_back(star);
  }
  std::string text = obj_text(faces);
  Scene s = load_obj_text(text, "crossing.obj");
  EXPECT_EQ(scene_triangles(s), tinyobjloader_triangles(text));
  ASSERT_EQ(s.warnings.size(), 4u);
  // The faces are on lines 46 to 55 (45 vertex lines first).
  EXPECT_NE(s.warnings[0].find("crossing.obj:46: f: a face of 4 vertices crosses itself or has no area"),
            std::string::npos)
      << s.warnings[0];
  EXPECT_NE(s.warnings[1].find("crossing.obj:47: f: a face of 5 vertices"), std::string::npos) << s.warnings[1];
  EXPECT_NE(s.warnings[3].find("and 7 more faces that cross themselves"), std::string::npos) << s.warnings[3];
}

// A face of more corners than tinyobjloader's byte counts (300 here) is still cut whole.
TEST(ObjFaces, FaceOfMoreThan255Corners) {
  Face f;
  for (int k = 0; k < 300; ++k) {
    double a = k * 6.283185307179586 / 300, r = k % 2 ? 10 : 7;  // a star: concave
    f.push_back({std::round(r * std::cos(a) * 64) / 64, std::round(r * std::sin(a) * 64) / 64, 0});
  }
  Scene s = load_obj_text(obj_text({f, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}}));
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.triangles.size(), 298u + 1u);
}

}  // namespace
}  // namespace rastray
