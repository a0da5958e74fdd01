// The JSON scene format (documented in the README): camera, materials, textures, meshes, spheres, lights.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <sstream>

#include "common/image/frame_limits.h"
#include "common/scene/load/analytic_fields.h"
#include "common/scene/load/json_fields.h"
#include "common/scene/load/json_memory.h"
#include "common/scene/load/mesh_file.h"
#include "common/scene/load/obj_loader.h"
#include "common/scene/load/scene_loader.h"
#include "common/scene/load/texture_file.h"
#include "common/scene/procedural_texture.h"
#include "common/scene/scene_builder.h"
#include "common/scene/scene_extent.h"
#include "common/scene/scene_memory.h"
#include "common/scene/shapes.h"
#include "common/util/errors.h"
#include "common/util/input_file.h"
#include "common/util/line_tokenizer.h"
#include "common/util/warnings.h"

namespace rastray {

namespace {

// Line and column of a byte offset, for syntax errors.
std::string line_column(const std::string& text, size_t offset) {
  int line = 1, col = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

// Largest procedural texture side, and most triangles one procedural shape may make.
constexpr int kMaxProceduralTextureSide = 4096;
constexpr long long kMaxShapeTriangles = 1ll << 22;

bool fits_float3(const glm::dvec3& v) { return fits_float(v.x) && fits_float(v.y) && fits_float(v.z); }

struct SceneParser {
  const std::filesystem::path base_dir;
  const std::string file;
  const MemoryBudget budget;  // the run's, for the camera's frame (allocated once the document is gone)
  const MemoryBudget while_parsing;  // the same, holding the document: for meshes, shapes and textures
  Scene scene;
  std::map<std::string, int> material_ids;

  std::filesystem::path resolve(JsonFields& f, const std::string& key, const std::string& p) const {
    if (p.empty() || p.find('\0') != std::string::npos) f.fail(key, "a file name");
    std::filesystem::path path(p);
    return path.is_absolute() ? path : base_dir / path;
  }

  // An integer in [lo, hi], else an error naming the field and the range.
  int integer_in(JsonFields& f, const std::string& key, int fallback, int lo, int hi) {
    int v = f.integer(key, fallback);
    if (v < lo || v > hi) f.fail(key, "an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    return v;
  }

  // A material's texture, made or read only once the geometry shows the material is used (texture_file.h).
  struct PendingTexture {
    int material = -1;
    std::string material_field;  // "scene.json: materials.wood", for messages
    std::filesystem::path path;  // a texture file, or else
    std::string procedural;  // "checker" or "uv_grid"
    int size = 0, divisions = 0;  // squares or cells
    glm::vec3 color_a{0}, color_b{0};
  };
  std::vector<PendingTexture> pending;

  // Checks a material's "texture" field now, so a bad one is refused whether or not it is used.
  PendingTexture texture(JsonFields& material, const std::string& material_name) {
    PendingTexture p{int(scene.materials.size()), file + ": materials." + material_name, {}, {}, 0, 0, {}, {}};
    const nlohmann::json& v = material.raw("texture");
    if (v.is_string()) {
      p.path = resolve(material, "texture", v.get<std::string>());
      scene.input_files.push_back(p.path.string());
      return p;
    }
    JsonFields f(v, file, "materials." + material_name + ".texture", scene.warnings);
    p.procedural = f.string("procedural", "");
    if (p.procedural != "checker" && p.procedural != "uv_grid") f.fail("procedural", "\"checker\" or \"uv_grid\"");
    // Sizes are checked before anything is allocated; a grid needs at least one texel per cell.
    p.size = integer_in(f, "size", 256, 1, kMaxProceduralTextureSide);
    if (p.procedural == "checker") {
      p.divisions = integer_in(f, "squares", 8, 1, p.size);
      p.color_a = glm::vec3(f.vec3("color_a", glm::dvec3(0.9)));
      p.color_b = glm::vec3(f.vec3("color_b", glm::dvec3(0.15)));
    } else {
      p.divisions = integer_in(f, "cells", 8, 1, p.size);
    }
    f.finish();
    return p;
  }

  void materials(const nlohmann::json& v) {
    if (v.is_null()) return;
    if (!v.is_object())
      throw InputError(file + ": materials: expected an object of named materials, got " + json_type_name(v));
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string name = shortened(it.key());  // for messages: a key can be megabytes long
      JsonFields f(*it, file, "materials." + name, scene.warnings);
      Material m;
      m.name = it.key();
      m.diffuse = glm::vec3(f.vec3("diffuse", glm::dvec3(0.8)));
      m.specular = glm::vec3(f.vec3("specular", glm::dvec3(0.0)));
      m.shininess = float(f.number("shininess", 32));
      if (m.shininess < 0) f.fail("shininess", "a number >= 0");
      if (f.has("texture")) pending.push_back(texture(f, name));
      f.finish();
      scene.materials.push_back(m);
      material_ids[it.key()] = int(scene.materials.size()) - 1;
    }
  }

  // The textures of the materials some triangle or sphere uses: their sizes are charged to the texture
  // memory limit first (files from their headers), then they are read or made. Each file is read once.
  void load_used_textures() {
    std::vector<bool> used(scene.materials.size(), false);
    for (const Triangle& t : scene.triangles)
      if (t.material >= 0 && size_t(t.material) < used.size()) used[t.material] = true;
    for (const Sphere& s : scene.spheres)
      if (s.material >= 0 && size_t(s.material) < used.size()) used[s.material] = true;
    for (const AnalyticShape& s : scene.analytic)
      if (s.material >= 0 && size_t(s.material) < used.size()) used[s.material] = true;
    uint64_t bytes = texture_bytes(scene.textures);
    TextureBudget memory(while_parsing, scene_bytes(scene));
    RepeatedWarning missing("missing or unreadable textures (their materials use their diffuse colour)");
    std::map<std::filesystem::path, bool> present;  // each file once
    std::vector<const PendingTexture*> wanted;
    for (const PendingTexture& p : pending) {
      if (!used[p.material]) continue;
      if (!p.procedural.empty()) {
        bytes = charge_texture(bytes, p.size, p.size, p.material_field + ".texture");
        memory.charge(p.size, p.size, 0, p.material_field + ".texture");
      } else if (auto [it, first] = present.emplace(p.path, false); first) {
        std::optional<std::string> warning = missing_texture_warning(p.path, p.material_field);
        if (warning) {
          missing.add(*warning);
          continue;
        }
        ImageSize size = texture_file_size(p.path);
        bytes = charge_texture(bytes, size.width, size.height, p.path.string());
        memory.charge(size.width, size.height, file_bytes_of(p.path), p.path.string());
        it->second = true;
      } else if (!it->second) {
        continue;  // missing, said once
      }
      wanted.push_back(&p);
    }
    missing.flush_into(scene.warnings, file);
    std::map<std::filesystem::path, int> file_ids;
    for (const PendingTexture* p : wanted) {
      int id = int(scene.textures.size());
      if (!p->procedural.empty()) {
        scene.textures.push_back(procedural_texture(*p));
      } else if (auto [it, first] = file_ids.emplace(p->path, id); first) {
        scene.textures.push_back(load_texture_file(p->path));
      } else {
        id = it->second;
      }
      scene.materials[p->material].texture = id;
    }
  }

  static Texture procedural_texture(const PendingTexture& p) {
    if (p.procedural == "checker") return checker_texture(p.size, p.divisions, p.color_a, p.color_b);
    return uv_grid_texture(p.size, p.divisions);
  }

  int material_ref(JsonFields& f, const std::string& key, int fallback) {
    if (!f.has(key)) return fallback;
    std::string name = f.string(key, "");
    auto it = material_ids.find(name);
    if (it == material_ids.end()) throw InputError(f.field(key) + ": no material named '" + shortened(name) + "'");
    return it->second;
  }

  // translate, rotate (axis-angle: [x, y, z, degrees] or a list of them), scale (number or 3).
  glm::dmat4 transform(JsonFields& f) {
    glm::dmat4 m(1.0);
    const nlohmann::json& t = f.raw("transform");
    if (t.is_null()) return m;
    JsonFields tf(t, file, f.field("transform").substr(file.size() + 2), scene.warnings);
    glm::dvec3 translate = tf.vec3("translate", glm::dvec3(0));
    glm::dvec3 scale = tf.vec3("scale", glm::dvec3(1));
    m = glm::translate(m, translate);
    const nlohmann::json& r = tf.raw("rotate");
    if (!r.is_null()) {
      if (!r.is_array()) tf.fail("rotate", "[x, y, z, degrees] or a list of them");
      bool single = !r.empty() && r[0].is_number();
      std::vector<nlohmann::json> rotations =
          single ? std::vector<nlohmann::json>{r} : r.get<std::vector<nlohmann::json>>();
      for (const auto& rot : rotations) {
        if (!rot.is_array() || rot.size() != 4) tf.fail("rotate", "[x, y, z, degrees] or a list of them");
        for (const auto& x : rot)
          if (!x.is_number() || !fits_float(x.get<double>())) tf.fail("rotate", "finite numbers");
        glm::dvec3 axis(rot[0].get<double>(), rot[1].get<double>(), rot[2].get<double>());
        if (glm::length(axis) == 0) tf.fail("rotate", "a non-zero axis");
        m = glm::rotate(m, glm::radians(rot[3].get<double>()), glm::normalize(axis));
      }
    }
    m = glm::scale(m, scale);
    if (glm::determinant(glm::dmat3(m)) == 0) tf.fail("scale", "non-zero scale");
    tf.finish();
    return m;
  }

  MeshData inline_mesh(JsonFields& f, const std::string& where) {
    MeshData mesh;
    const nlohmann::json& pos = f.raw("positions");
    const nlohmann::json& tris = f.raw("triangles");
    if (!pos.is_array()) f.fail("positions", "an array of [x, y, z]");
    if (!tris.is_array()) f.fail("triangles", "an array of [i, j, k]");
    for (size_t i = 0; i < pos.size(); ++i) {
      const auto& p = pos[i];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
        throw InputError(f.field("positions") + "[" + std::to_string(i) + "]: expected [x, y, z]");
      glm::dvec3 v(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      if (!within_scene_extent(v))
        throw InputError(f.field("positions") + "[" + std::to_string(i) + "]: expected finite numbers " +
                         kSceneExtentText);
      mesh.positions.push_back(v);
    }
    for (size_t i = 0; i < tris.size(); ++i) {
      const auto& t = tris[i];
      bool ok = t.is_array() && t.size() == 3;
      for (int k = 0; ok && k < 3; ++k) ok = t[k].is_number_unsigned() && t[k].get<uint64_t>() < mesh.positions.size();
      if (!ok)
        throw InputError(f.field("triangles") + "[" + std::to_string(i) + "]: expected 3 indices below " +
                         std::to_string(mesh.positions.size()));
      mesh.triangles.push_back({t[0].get<uint32_t>(), t[1].get<uint32_t>(), t[2].get<uint32_t>()});
    }
    const nlohmann::json& uvs = f.raw("uvs");
    if (!uvs.is_null()) {
      if (!uvs.is_array() || uvs.size() != mesh.positions.size()) f.fail("uvs", "one [u, v] per position");
      for (const auto& uv : uvs) {
        if (!uv.is_array() || uv.size() != 2 || !uv[0].is_number() || !uv[1].is_number() ||
            !fits_float(uv[0].get<double>()) || !fits_float(uv[1].get<double>()))
          f.fail("uvs", "[u, v] pairs of finite numbers");
        mesh.uvs.push_back(glm::vec2(uv[0].get<float>(), uv[1].get<float>()));
      }
    }
    const nlohmann::json& normals = f.raw("normals");
    if (!normals.is_null()) {
      if (!normals.is_array() || normals.size() != mesh.positions.size())
        f.fail("normals", "one [x, y, z] per position");
      for (const auto& n : normals) {
        if (!n.is_array() || n.size() != 3 || !n[0].is_number() || !n[1].is_number() || !n[2].is_number() ||
            !fits_float3(glm::dvec3(n[0].get<double>(), n[1].get<double>(), n[2].get<double>())))
          f.fail("normals", "[x, y, z] triples of finite numbers");
        mesh.normals.push_back(glm::vec3(n[0].get<float>(), n[1].get<float>(), n[2].get<float>()));
      }
    }
    return mesh;
  }

  // Refuses a shape that would make more than kMaxShapeTriangles, before making it.
  void check_triangle_budget(JsonFields& f, const std::string& key, long long triangles) {
    if (triangles > kMaxShapeTriangles)
      throw InputError(f.field(key) + ": this would make " + std::to_string(triangles) +
                       " triangles, more than the limit of " + std::to_string(kMaxShapeTriangles) + " for one shape");
    while_parsing.check(uint64_t(triangles) * kShapeBytesPerTriangle, f.field(key),  // json_memory.h
                        "for its " + std::to_string(triangles) + " triangles", scene_bytes(scene));
  }

  MeshData shape(JsonFields& f, const std::string& kind) {
    if (kind == "box") return shapes::box(f.vec3("size", glm::dvec3(1)));
    if (kind == "torus") {
      double major = f.number("major_radius", 1), minor = f.number("minor_radius", 0.35);
      int n = integer_in(f, "major_segments", 48, 3, 4096), m = integer_in(f, "minor_segments", 24, 3, 4096);
      check_triangle_budget(f, "major_segments", 2ll * n * m);
      return shapes::torus(major, minor, n, m);
    }
    if (kind == "quad")
      return shapes::quad(f.required_vec3("corner"), f.required_vec3("u"), f.required_vec3("v"),
                          f.number("uv_scale", 1));
    if (kind == "grid") {
      int cells = integer_in(f, "cells", 8, 1, 4096);
      check_triangle_budget(f, "cells", 2ll * cells * cells);
      return shapes::grid(cells, f.number("size", 1));
    }
    if (kind == "uv_sphere") {
      glm::dvec3 center = f.vec3("center", glm::dvec3(0));
      double radius = f.number("radius", 1);
      int segments = integer_in(f, "segments", 32, 3, 4096);
      check_triangle_budget(f, "segments", 2ll * segments * segments);
      return shapes::uv_sphere(center, radius, segments);
    }
    f.fail("shape", "\"box\", \"torus\", \"quad\", \"grid\" or \"uv_sphere\"");
  }

  // A shape or transform that sends a vertex beyond the scene's extent (or makes normals infinite) is refused:
  // positions are checked in double before they are stored as float, normals after.
  void check_positions(JsonFields& f, const MeshData& mesh, const glm::dmat4& to_world) {
    for (const glm::dvec3& p : mesh.positions)
      if (!within_scene_extent(glm::dvec3(to_world * glm::dvec4(p, 1.0))))
        f.fail(f.has("shape") && !f.has("transform") ? "shape" : "transform",
               std::string("a shape and transform that keep every vertex ") + kSceneExtentText);
  }
  void check_normals(JsonFields& f, size_t first) {
    for (size_t i = first; i < scene.normals.size(); ++i)
      if (!fits_float3(glm::dvec3(scene.normals[i])))
        f.fail("transform", "a transform with an invertible, finite scale (the normals came out infinite)");
  }

  void meshes(const nlohmann::json& v) {
    if (v.is_null()) return;
    if (!v.is_array()) throw InputError(file + ": meshes: expected an array, got " + json_type_name(v));
    for (size_t i = 0; i < v.size(); ++i) {
      std::string where = "meshes[" + std::to_string(i) + "]";
      JsonFields f(v[i], file, where, scene.warnings);
      int material = material_ref(f, "material", -1);
      glm::dmat4 to_world = transform(f);
      size_t first = scene.positions.size();
      const uint32_t first_triangle = uint32_t(scene.triangles.size());
      if (f.has("mesh") || f.has("obj")) {
        // "obj" is the older name of "mesh"; either names a file of any mesh format (mesh_file.h).
        if (f.has("mesh") && f.has("obj")) f.fail("obj", "either \"mesh\" or its older name \"obj\", not both");
        const std::string key = f.has("mesh") ? "mesh" : "obj";
        std::filesystem::path mesh_path = resolve(f, key, f.string(key, ""));
        if (std::optional<std::string> why = missing_or_unreadable(mesh_path))
          throw InputError(f.field(key) + ": " + mesh_path.string() + ": " + *why);
        // Under "obj" a file of another extension is read as OBJ, as it always was.
        if (!is_mesh_file(mesh_path) && key == "obj")
          append_obj(scene, mesh_path, to_world, material, while_parsing);
        else if (!is_mesh_file(mesh_path))
          f.fail(key, std::string("the path of ") + kMeshFileKinds);
        else
          append_mesh_file(scene, mesh_path, to_world, material, while_parsing);
      } else {
        MeshData mesh = f.has("shape") ? shape(f, f.string("shape", "")) : inline_mesh(f, where);
        check_positions(f, mesh, to_world);
        append_mesh(scene, mesh, to_world, material < 0 ? 0 : material);
      }
      check_normals(f, first);
      if (scene.triangles.size() > first_triangle)
        scene.meshes.push_back({first_triangle, uint32_t(scene.triangles.size() - first_triangle)});
      f.finish();
    }
  }

  void spheres(const nlohmann::json& v) {
    if (v.is_null()) return;
    if (!v.is_array()) throw InputError(file + ": spheres: expected an array, got " + json_type_name(v));
    for (size_t i = 0; i < v.size(); ++i) {
      JsonFields f(v[i], file, "spheres[" + std::to_string(i) + "]", scene.warnings);
      Sphere s;
      s.center = glm::vec3(f.required_vec3("center"));
      s.radius = float(f.required_number("radius"));
      if (!(s.radius > 0)) f.fail("radius", "a number > 0 (and above 1e-38)");
      if (!within_scene_extent(glm::dvec3(s.center))) f.fail("center", std::string("coordinates ") + kSceneExtentText);
      if (!within_scene_extent(s.radius)) f.fail("radius", std::string("a radius ") + kSceneExtentText);
      s.material = material_ref(f, "material", 0);
      f.finish();
      scene.spheres.push_back(s);
    }
  }

  // tori, cylinders, capsules: each entry of the array `key` read by `one` (analytic_fields.h).
  template <class Read>
  void analytic_shapes(const nlohmann::json& v, const std::string& key, Read one) {
    if (v.is_null()) return;
    if (!v.is_array()) throw InputError(file + ": " + key + ": expected an array, got " + json_type_name(v));
    for (size_t i = 0; i < v.size(); ++i) {
      JsonFields f(v[i], file, key + "[" + std::to_string(i) + "]", scene.warnings);
      AnalyticShape s{one(f), 0};
      s.material = material_ref(f, "material", 0);
      f.finish();
      scene.analytic.push_back(s);
    }
  }

  void lights(const nlohmann::json& v) {
    if (v.is_null()) return;
    if (!v.is_array()) throw InputError(file + ": lights: expected an array, got " + json_type_name(v));
    for (size_t i = 0; i < v.size(); ++i) {
      JsonFields f(v[i], file, "lights[" + std::to_string(i) + "]", scene.warnings);
      PointLight l;
      l.position = glm::vec3(f.required_vec3("position"));
      if (!within_scene_extent(glm::dvec3(l.position)))
        f.fail("position", std::string("coordinates ") + kSceneExtentText);
      l.color = glm::vec3(f.vec3("color", glm::dvec3(1)));
      l.casts_shadows = f.boolean("shadows", true);
      f.finish();
      scene.lights.push_back(l);
    }
  }

  void camera(const nlohmann::json& v) {
    JsonFields f(v, file, "camera", scene.warnings);
    Camera& c = scene.camera;
    c.eye = f.required_vec3("eye");
    c.target = f.required_vec3("target");
    c.up = f.vec3("up", glm::dvec3(0, 1, 0));
    c.fovy_deg = f.number("fovy", 45);
    c.width = f.integer("width", 640);
    c.height = f.integer("height", 480);
    c.near_plane = f.number("near", 0.1);
    c.far_plane = f.number("far", 1000);
    if (!(c.fovy_deg > 0 && c.fovy_deg < 180)) f.fail("fovy", "degrees between 0 and 180");
    if (std::string problem = frame_size_problem(c.width, c.height, budget); !problem.empty())
      throw InputError(f.field("width") + ": " + std::to_string(c.width) + "x" + std::to_string(c.height) + ": " +
                       problem);
    if (!(c.near_plane > 0 && c.far_plane > c.near_plane)) f.fail("near", "0 < near < far");
    if (!within_scene_extent(c.eye)) f.fail("eye", std::string("coordinates ") + kSceneExtentText);
    if (!within_scene_extent(c.target)) f.fail("target", std::string("coordinates ") + kSceneExtentText);
    glm::dvec3 view = c.target - c.eye;
    if (!(glm::length(view) > 0)) f.fail("target", "a point different from eye");
    if (!(glm::length(c.up) > 0)) f.fail("up", "a non-zero direction");
    if (!(glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) >= 1e-9)) {
      auto text = [](glm::dvec3 v) { return nlohmann::json::array({v.x, v.y, v.z}).dump(); };
      throw InputError(f.field("up") + ": expected a direction not parallel to the view (target - eye = " + text(view) +
                       "), got " + text(c.up) + (f.has("up") ? "" : " (the default)"));
    }
    f.finish();
  }

  void parse(const nlohmann::json& root) {
    JsonFields f(root, file, "", scene.warnings);
    scene.materials.push_back(Material{});  // material 0: the default grey
    material_ids["default"] = 0;
    materials(f.raw("materials"));
    meshes(f.raw("meshes"));
    spheres(f.raw("spheres"));
    analytic_shapes(f.raw("tori"), "tori", read_torus);
    analytic_shapes(f.raw("cylinders"), "cylinders", read_cylinder);
    analytic_shapes(f.raw("capsules"), "capsules", read_capsule);
    lights(f.raw("lights"));
    load_used_textures();
    scene.ambient = glm::vec3(f.vec3("ambient", glm::dvec3(0.05)));
    scene.background = glm::vec3(f.vec3("background", glm::dvec3(0.0)));
    scene.name = f.string("name", scene.name);
    if (f.has("camera")) {
      camera(f.raw("camera"));
    } else {
      frame_bare_mesh(scene, 640, 480);
    }
    f.finish();
    if (scene.triangles.empty() && scene.spheres.empty() && scene.analytic.empty())
      throw InputError(file + (scene.degenerate_triangles > 0
                                   ? ": every triangle has zero area and there are no spheres or other shapes"
                                   : ": the scene has no triangles, spheres, tori, cylinders or capsules"));
    finish_scene(scene);
  }
};

}  // namespace

Scene parse_scene_json(const std::string& bytes, const std::filesystem::path& base_dir, const std::string& origin,
                       const MemoryBudget& budget) {
  std::string text(checked_text(bytes, origin, "JSON"));  // no UTF-16, no binary, no byte-order mark
  const MemoryBudget while_parsing = check_json_memory(bytes.size(), text, origin, budget);  // json_memory.h
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string msg = e.what();
    size_t colon = msg.find("syntax error");
    msg = colon == std::string::npos ? msg : msg.substr(colon);
    // nlohmann quotes what it last read, which can be a whole megabyte-long string: shortened.
    size_t quote = msg.find("last read: '"), end = msg.rfind('\'');
    if (quote != std::string::npos && end > quote + 12)
      msg = msg.substr(0, quote + 12) + shortened(std::string_view(msg).substr(quote + 12, end - quote - 12)) +
            msg.substr(end);
    throw InputError(origin + ": " + line_column(text, e.byte > 0 ? e.byte - 1 : 0) + ": JSON " + printable(msg));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double ("number overflow parsing '1e999'"): find it to say where.
    std::string msg = e.what();
    size_t open = msg.find('\''), close = msg.rfind('\'');
    std::string number = open != std::string::npos && close > open ? msg.substr(open + 1, close - open - 1) : "";
    size_t at = number.empty() ? std::string::npos : text.find(number);
    throw InputError(origin + ": " + (at == std::string::npos ? "" : line_column(text, at) + ": ") + "the number " +
                     shortened(number) + " is out of range, expected a finite number");
  }
  SceneParser parser{base_dir, origin, budget, while_parsing, Scene{}, {}, {}};
  parser.scene.name = std::filesystem::path(origin).stem().string();
  parser.parse(root);
  limit_warnings(parser.scene.warnings, origin);
  return std::move(parser.scene);
}

}  // namespace rastray
