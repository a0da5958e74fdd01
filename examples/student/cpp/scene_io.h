// The boring half of the assignment, given to you: read the scene `rastray export` wrote (scene.txt and its
// texture_K.pfm files), and write what `rastray grade` reads (image.png, prim.png, depth.pfm, shadow.png,
// trace.jsonl). Standard library only. Your loops are in student.cpp.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace student {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3 mul(Vec3 a, Vec3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline Vec3 normalize(Vec3 a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

struct Texture {
  int width = 0, height = 0;
  std::vector<Vec3> texels;  // linear RGB, row 0 at the top
  // Nearest texel, as the export's conventions say: x = floor(frac(u) W), y = floor((1 - frac(v)) H).
  Vec3 sample(double u, double v) const {
    int x = int(std::floor((u - std::floor(u)) * width)), y = int(std::floor((1 - (v - std::floor(v))) * height));
    x = (x % width + width) % width;
    y = (y % height + height) % height;
    return texels[size_t(y) * width + x];
  }
};

struct Material {
  Vec3 diffuse, specular;
  double shininess = 0;
  int texture = -1;
};
struct Light {
  Vec3 position, color;
  bool shadows = true;
};
struct Triangle {
  Vec3 p[3], n[3];
  double u[3] = {}, v[3] = {};
  int material = 0;
};

struct Scene {
  int width = 0, height = 0;
  Vec3 eye, right, up, forward;
  double tan_half_fovy = 0, aspect = 1, near_plane = 0, far_plane = 0;
  Vec3 ambient, background;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Light> lights;
  std::vector<Triangle> triangles;  // primitive id = index
};

inline Texture read_texture_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  double scale = 0;
  Texture t;
  in >> magic >> t.width >> t.height >> scale;
  in.get();  // the one whitespace byte after the header
  if (magic != "PF" || t.width <= 0 || t.height <= 0) throw std::runtime_error(path + ": not a colour PFM");
  t.texels.resize(size_t(t.width) * t.height);
  for (int y = t.height - 1; y >= 0; --y)  // PFM rows go bottom to top
    for (int x = 0; x < t.width; ++x) {
      float c[3];
      in.read(reinterpret_cast<char*>(c), sizeof c);  // little-endian (scale -1), as x86 and ARM are
      t.texels[size_t(y) * t.width + x] = {c[0], c[1], c[2]};
    }
  if (!in) throw std::runtime_error(path + ": truncated");
  return t;
}

inline Vec3 read_vec(std::istream& in) {
  Vec3 v;
  in >> v.x >> v.y >> v.z;
  return v;
}

// scene.txt: one record a line, a keyword then its numbers (docs/grading.md).
inline Scene read_scene(const std::string& folder) {
  std::ifstream in(folder + "/scene.txt");
  if (!in) throw std::runtime_error(folder + "/scene.txt: cannot be opened");
  Scene s;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::string key;
    if (!(w >> key) || key[0] == '#') continue;
    if (key == "image") w >> s.width >> s.height;
    if (key == "eye") s.eye = read_vec(w);
    if (key == "right") s.right = read_vec(w);
    if (key == "up") s.up = read_vec(w);
    if (key == "forward") s.forward = read_vec(w);
    if (key == "tan_half_fovy") w >> s.tan_half_fovy;
    if (key == "aspect") w >> s.aspect;
    if (key == "near_far") w >> s.near_plane >> s.far_plane;
    if (key == "ambient") s.ambient = read_vec(w);
    if (key == "background") s.background = read_vec(w);
    if (key == "material") {
      Material m;
      std::string texture;
      m.diffuse = read_vec(w);
      m.specular = read_vec(w);
      w >> m.shininess >> texture;
      if (texture != "none") {
        m.texture = int(s.textures.size());
        s.textures.push_back(read_texture_pfm(folder + "/" + texture));
      }
      s.materials.push_back(m);
    }
    if (key == "light") {
      Light l;
      int shadows = 1;
      l.position = read_vec(w);
      l.color = read_vec(w);
      w >> shadows;
      l.shadows = shadows != 0;
      s.lights.push_back(l);
    }
    if (key == "triangle") {
      Triangle t;
      w >> t.material;
      for (int k = 0; k < 3; ++k) {
        t.p[k] = read_vec(w);
        t.n[k] = read_vec(w);
        w >> t.u[k] >> t.v[k];
      }
      s.triangles.push_back(t);
    }
    if (key == "sphere") throw std::runtime_error("scene.txt: spheres are not part of this assignment");
    if (!w && key != "#") throw std::runtime_error("scene.txt: bad line: " + line);
  }
  return s;
}

// What the loops fill, one entry a pixel, row 0 at the top.
struct Frame {
  int width = 0, height = 0;
  std::vector<Vec3> color;  // linear RGB
  std::vector<double> depth;  // eye depth, +inf where nothing is hit
  std::vector<int64_t> prim;  // -1 where nothing is hit
  std::vector<uint8_t> shadowed;  // bit l: light l blocked
  Frame(int w, int h, Vec3 background)
      : width(w),
        height(h),
        color(size_t(w) * h, background),
        depth(size_t(w) * h, INFINITY),
        prim(size_t(w) * h, -1),
        shadowed(size_t(w) * h, 0) {}
};

// ---- writing: PNG without compression (stored deflate blocks), PFM, the trace -------------------------------

inline uint32_t crc32(const uint8_t* p, size_t n, uint32_t c = 0xFFFFFFFFu) {
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c;
}

inline void write_png(const std::string& path, int w, int h, const std::vector<uint8_t>& rgb) {
  std::vector<uint8_t> raw;  // each row: filter byte 0, then its RGB
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + size_t(y) * w * 3, rgb.begin() + size_t(y + 1) * w * 3);
  }
  std::vector<uint8_t> z = {0x78, 0x01};  // zlib header, then stored blocks of at most 65535 bytes
  for (size_t at = 0; at < raw.size() || at == 0;) {
    size_t n = std::min<size_t>(65535, raw.size() - at);
    z.push_back(at + n == raw.size() ? 1 : 0);
    z.insert(z.end(), {uint8_t(n), uint8_t(n >> 8), uint8_t(~n), uint8_t(~n >> 8)});
    z.insert(z.end(), raw.begin() + at, raw.begin() + at + n);
    at += n;
    if (n == 0) break;
  }
  uint32_t a = 1, b = 0;  // Adler-32 of the raw bytes
  for (uint8_t v : raw) a = (a + v) % 65521, b = (b + a) % 65521;
  for (int s : {24, 16, 8, 0}) z.push_back(uint8_t(((b << 16) | a) >> s));
  std::ofstream out(path, std::ios::binary);
  auto be32 = [&](uint32_t v) {
    for (int s : {24, 16, 8, 0}) out.put(char(v >> s));
  };
  auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
    be32(uint32_t(data.size()));
    std::vector<uint8_t> td(type, type + 4);
    td.insert(td.end(), data.begin(), data.end());
    out.write(reinterpret_cast<const char*>(td.data()), std::streamsize(td.size()));
    be32(crc32(td.data(), td.size()) ^ 0xFFFFFFFFu);
  };
  out.write("\x89PNG\r\n\x1a\n", 8);
  std::vector<uint8_t> ihdr;
  for (uint32_t v : {uint32_t(w), uint32_t(h)})
    for (int s : {24, 16, 8, 0}) ihdr.push_back(uint8_t(v >> s));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB
  chunk("IHDR", ihdr);
  chunk("IDAT", z);
  chunk("IEND", {});
}

// Linear [0, 1] to 8-bit sRGB (IEC 61966-2-1), rounded.
inline uint8_t srgb(double v) {
  v = v < 0 ? 0 : v > 1 ? 1 : v;
  double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
  return uint8_t(std::lround(e * 255));
}

inline void write_image(const std::string& path, const Frame& f) {
  std::vector<uint8_t> rgb;
  for (const Vec3& c : f.color) rgb.insert(rgb.end(), {srgb(c.x), srgb(c.y), srgb(c.z)});
  write_png(path, f.width, f.height, rgb);
}

// prim.png: the id + 1 as a 24-bit colour (red the high byte), black where nothing is hit.
inline void write_prim(const std::string& path, const Frame& f) {
  std::vector<uint8_t> rgb;
  for (int64_t p : f.prim) {
    uint32_t code = uint32_t(p + 1);
    rgb.insert(rgb.end(), {uint8_t(code >> 16), uint8_t(code >> 8), uint8_t(code)});
  }
  write_png(path, f.width, f.height, rgb);
}

inline void write_depth(const std::string& path, const Frame& f) {
  std::ofstream out(path, std::ios::binary);
  out << "Pf\n" << f.width << " " << f.height << "\n-1\n";
  for (int y = f.height - 1; y >= 0; --y)
    for (int x = 0; x < f.width; ++x) {
      float d = float(f.depth[size_t(y) * f.width + x]);
      out.write(reinterpret_cast<const char*>(&d), 4);
    }
}

inline void write_shadow(const std::string& path, const Frame& f) {
  std::vector<uint8_t> rgb;
  for (uint8_t b : f.shadowed) rgb.insert(rgb.end(), {b, b, b});
  write_png(path, f.width, f.height, rgb);
}

// trace.jsonl: one line a ray test.
struct Trace {
  std::ofstream out;
  bool on = false;
  void event(int64_t outer, int64_t inner, int x, int y, int64_t prim, double t, bool accepted) {
    if (!on) return;
    char b[200];
    std::snprintf(b, sizeof b,
                  "{\"outer\":%lld,\"inner\":%lld,\"x\":%d,\"y\":%d,\"prim\":%lld,\"t\":%.17g,\"accepted\":%s}\n",
                  (long long)outer, (long long)inner, x, y, (long long)prim, std::isfinite(t) ? t : -1.0,
                  accepted ? "true" : "false");
    out << b;
  }
};

}  // namespace student
