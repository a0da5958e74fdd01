#include "cli/grade/scene_export.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/scene/camera.h"
#include "common/util/errors.h"
#include "common/util/output_set.h"

namespace rastray::cli::grade {

namespace {

std::string num(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", double(v));
  return b;
}
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
template <class V>
std::string nums(const V& v) {
  std::string s;
  for (int i = 0; i < V::length(); ++i) s += (i ? " " : "") + num(v[i]);
  return s;
}
template <class V>
nlohmann::json arr(const V& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < V::length(); ++i) a.push_back(v[i]);
  return a;
}

// A texture's texels as a colour PFM ("PF", little-endian: scale -1, rows bottom to top as the format says).
std::vector<uint8_t> texture_pfm(const Texture& t) {
  std::string header = "PF\n" + std::to_string(t.width) + " " + std::to_string(t.height) + "\n-1\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  for (int y = t.height - 1; y >= 0; --y)
    for (int x = 0; x < t.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float v = t.texel(x, y)[c];
        const auto* p = reinterpret_cast<const uint8_t*>(&v);  // x86-64 and ARM64: little-endian
        bytes.insert(bytes.end(), p, p + 4);
      }
  return bytes;
}

std::string texture_file(size_t k) { return "texture_" + std::to_string(k) + ".pfm"; }

nlohmann::json camera_json(const Scene& s) {
  const Camera& c = s.camera;
  const CameraFrame f(c);
  return {{"eye", arr(c.eye)},
          {"target", arr(c.target)},
          {"up", arr(c.up)},
          {"fovy_degrees", c.fovy_deg},
          {"width", c.width},
          {"height", c.height},
          {"near", c.near_plane},
          {"far", c.far_plane},
          {"basis", {{"right", arr(f.right)}, {"up", arr(f.up)}, {"forward", arr(f.forward)}}},
          {"tan_half_fovy", f.tan_half_fovy},
          {"aspect", f.aspect},
          {"pixel_centre", "pixel (x, y) is sampled at (x + 0.5, y + 0.5); x right, y down, row 0 at the top"},
          {"ray",
           "direction = forward + ndc_x * tan_half_fovy * aspect * right + ndc_y * tan_half_fovy * up, "
           "ndc_x = 2 (x + 0.5) / width - 1, ndc_y = 1 - 2 (y + 0.5) / height"}};
}

nlohmann::json conventions_json() {
  return {{"depth", "eye depth: dot(p - eye, forward), positive in front; +inf where nothing is hit"},
          {"primitive_ids", "triangles 0 .. T-1 in this file's order, then spheres T, T+1, ...; none: -1"},
          {"ties",
           "a pixel centre exactly on an edge belongs to the triangle that contains the point moved an "
           "infinitesimal step right (then down); equal depths go to the lower id"},
          {"shading",
           "ambient * kd + sum over lights reaching the point and facing it of light.color * (kd (n.l) "
           "+ ks max(0, n.h)^shininess), h = normalize(l + v); n faces the viewer; kd = diffuse * "
           "texture(uv), nearest texel: x = floor(frac(u) W), y = floor((1 - frac(v)) H)"},
          {"shadows", "a light reaches a point when no primitive meets the segment from the point to the light"},
          {"colour", "linear RGB, written to the PNG encoded to sRGB (IEC 61966-2-1), rounded, clamped"}};
}

nlohmann::json scene_json(const Scene& s) {
  nlohmann::json j;
  j["format"] = "rastray-export 1";
  j["camera"] = camera_json(s);
  j["conventions"] = conventions_json();
  j["ambient"] = arr(s.ambient);
  j["background"] = arr(s.background);
  for (size_t m = 0; m < s.materials.size(); ++m) {
    const Material& mat = s.materials[m];
    j["materials"].push_back(
        {{"id", m},
         {"name", mat.name},
         {"diffuse", arr(mat.diffuse)},
         {"specular", arr(mat.specular)},
         {"shininess", mat.shininess},
         {"texture", mat.texture < 0 ? nlohmann::json(nullptr) : nlohmann::json(texture_file(size_t(mat.texture)))}});
  }
  for (const PointLight& l : s.lights)
    j["lights"].push_back({{"position", arr(l.position)}, {"color", arr(l.color)}, {"shadows", l.casts_shadows}});
  j["triangles"] = nlohmann::json::array();
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const Triangle& tri = s.triangles[t];
    nlohmann::json e = {{"id", t}, {"material", tri.material}};
    for (uint32_t v : tri.v) {
      e["positions"].push_back(arr(s.positions[v]));
      if (!s.normals.empty()) e["normals"].push_back(arr(s.normals[v]));
      if (!s.uvs.empty()) e["uvs"].push_back(arr(s.uvs[v]));
    }
    j["triangles"].push_back(e);
  }
  j["spheres"] = nlohmann::json::array();
  for (size_t k = 0; k < s.spheres.size(); ++k)
    j["spheres"].push_back({{"id", s.sphere_prim(k)},
                            {"center", arr(s.spheres[k].center)},
                            {"radius", s.spheres[k].radius},
                            {"material", s.spheres[k].material}});
  return j;
}

// The same, one record a line: a keyword, then numbers (and a file name for textures).
std::string scene_text(const Scene& s) {
  const Camera& c = s.camera;
  const CameraFrame f(c);
  std::string t = "# rastray export 1: one record a line, a keyword then its numbers (docs/grading.md)\n";
  t += "counts " + std::to_string(s.materials.size()) + " " + std::to_string(s.lights.size()) + " " +
       std::to_string(s.triangles.size()) + " " + std::to_string(s.spheres.size()) + "\n";
  t += "image " + std::to_string(c.width) + " " + std::to_string(c.height) + "\n";
  t += "eye " + nums(c.eye) + "\n";
  t += "right " + nums(f.right) + "\nup " + nums(f.up) + "\nforward " + nums(f.forward) + "\n";
  t += "tan_half_fovy " + num(f.tan_half_fovy) + "\naspect " + num(f.aspect) + "\n";
  t += "near_far " + num(c.near_plane) + " " + num(c.far_plane) + "\n";
  t += "ambient " + nums(s.ambient) + "\nbackground " + nums(s.background) + "\n";
  for (const Material& m : s.materials)
    t += "material " + nums(m.diffuse) + " " + nums(m.specular) + " " + num(m.shininess) + " " +
         (m.texture < 0 ? std::string("none") : texture_file(size_t(m.texture))) + "\n";
  for (const PointLight& l : s.lights)
    t += "light " + nums(l.position) + " " + nums(l.color) + " " + (l.casts_shadows ? "1" : "0") + "\n";
  // triangle MATERIAL, then per vertex: x y z  nx ny nz  u v (normal 0 0 0 and uv 0 0 when the scene has none)
  for (const Triangle& tri : s.triangles) {
    t += "triangle " + std::to_string(tri.material);
    for (uint32_t v : tri.v) {
      t += "  " + nums(s.positions[v]);
      t += " " + (s.normals.empty() ? std::string("0 0 0") : nums(s.normals[v]));
      t += " " + (s.uvs.empty() ? std::string("0 0") : nums(s.uvs[v]));
    }
    t += "\n";
  }
  for (const Sphere& sp : s.spheres)
    t += "sphere " + std::to_string(sp.material) + " " + nums(sp.center) + " " + num(sp.radius) + "\n";
  return t;
}

}  // namespace

void check_exportable(const Scene& scene, const std::string& name) {
  if (!scene.analytic.empty())
    throw InputError(name +
                     ": the scene has a torus, cylinder or capsule; export writes triangles and spheres "
                     "only (draw the shape as a mesh, e.g. a \"shape\" entry, to export it)");
}

void write_export(const Scene& scene, const std::filesystem::path& out, const std::vector<std::string>& inputs) {
  OutputSet set(inputs);
  set.create_folder(out);
  set.add(out / "scene.json", scene_json(scene).dump(1) + "\n");
  set.add(out / "scene.txt", scene_text(scene));
  for (size_t k = 0; k < scene.textures.size(); ++k) set.add(out / texture_file(k), texture_pfm(scene.textures[k]));
  set.commit();
}

}  // namespace rastray::cli::grade
